//! The background overfitting thread: its own copy of each model, one shape
//! at a time, its progress in [`Jobs`] for the page and its results on disk.

use super::models::LoadedModels;
use neuform_data::prepare::PreparedShape;
use neuform_method::overfit::{OverfitOptions, OverfitTarget};
use neuform_method::MethodError;
use serde::Serialize;
use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::{mpsc, Arc, Mutex};

/// Overfitting progress of one shape, as the page shows it.
#[derive(Clone, Serialize, Debug, PartialEq)]
#[serde(tag = "state", rename_all = "lowercase")]
pub enum JobStatus {
    Queued,
    Running { step: usize, steps: usize },
    Done { seconds: f64 },
    Failed { error: String },
}

pub type Jobs = Arc<Mutex<HashMap<String, JobStatus>>>;

/// A shape to overfit.
pub(super) struct Job {
    /// The shape's name, the key of its [`Jobs`] entry.
    pub shape: String,
    pub prepared: Arc<PreparedShape>,
    /// Where the overfitted file goes.
    pub path: PathBuf,
    /// The folder of the generalizable model to start from.
    pub model: PathBuf,
    /// Its model's options ([`EngineOptions::method_for`](super::EngineOptions::method_for)).
    pub overfit: OverfitOptions,
}

/// The background overfitting thread, with its own copy of each model.
pub struct Overfitter {
    sender: mpsc::Sender<Job>,
}

impl Overfitter {
    pub(super) fn start(jobs: Jobs) -> anyhow::Result<Self> {
        let (sender, receiver) = mpsc::channel::<Job>();
        let precision = neuform_model::precision::current();
        std::thread::Builder::new().name("neuform-overfit".into()).spawn(move || {
            // The caller's precision (`neuform --precision`): it is per thread.
            neuform_model::precision::set(precision);
            let mut models = LoadedModels::default();
            for Job { shape, prepared, path, model, overfit } in receiver {
                let set = |s: JobStatus| {
                    jobs.lock().unwrap().insert(shape.clone(), s);
                };
                let generalizable = match models.get(&model) {
                    Ok(g) => g,
                    Err(e) => {
                        tracing::error!("{shape}: the overfitting thread cannot load the model: {e}");
                        set(JobStatus::Failed { error: format!("the model cannot be loaded: {e}") });
                        continue;
                    }
                };
                let steps = overfit.steps;
                set(JobStatus::Running { step: 0, steps });
                let target = OverfitTarget::from_prepared(&prepared, generalizable.vs.device());
                let result = neuform_method::overfit(generalizable, &target, &overfit, |step, _| {
                    set(JobStatus::Running { step: step + 1, steps })
                })
                .and_then(|o| {
                    if let Some(parent) = path.parent() {
                        std::fs::create_dir_all(parent).map_err(|e| MethodError::file(parent, e))?;
                    }
                    o.save(&path)?;
                    Ok(o.record.seconds)
                });
                match result {
                    Ok(seconds) => {
                        tracing::info!("{shape}: overfitted in {seconds:.1} s -> {}", path.display());
                        set(JobStatus::Done { seconds });
                    }
                    Err(error) => {
                        tracing::error!("{shape}: overfitting failed: {error}");
                        set(JobStatus::Failed { error: error.to_string() });
                    }
                }
            }
        })?;
        Ok(Self { sender })
    }

    pub(super) fn queue(&self, job: Job) {
        let _ = self.sender.send(job);
    }
}
