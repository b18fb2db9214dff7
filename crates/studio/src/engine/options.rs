//! The engine's settings, which its overfitter thread shares.

use neuform_method::OverfitOptions;
use std::path::{Path, PathBuf};

/// Which generalizable model a shape is edited with.
#[derive(Clone, Debug)]
pub enum Models {
    /// One model for every shape (`neuform studio --model`).
    One(PathBuf),
    /// `folder/<category>` for a shape of that category where it holds a
    /// model, else `folder/<fallback>` (the shipped models: a lamp gets
    /// the lamp model, a category without one the chair model). A chair
    /// model scores IoU 0.34 on held-out lamps where the lamp model scores
    /// 0.77 (`models/lamp/TRAINING.md`): one model for all would not do.
    PerCategory { folder: PathBuf, fallback: String },
}

impl Models {
    /// The model folder for a shape of `category`.
    pub fn dir_for(&self, category: &str) -> PathBuf {
        match self {
            Models::One(dir) => dir.clone(),
            Models::PerCategory { folder, fallback } => {
                let own = folder.join(category);
                if is_model(&own) {
                    own
                } else {
                    folder.join(fallback)
                }
            }
        }
    }

    /// The model used where no category has its own; it must exist.
    pub fn fallback(&self) -> PathBuf {
        match self {
            Models::One(dir) => dir.clone(),
            Models::PerCategory { folder, fallback } => folder.join(fallback),
        }
    }

    /// For the page and the log.
    pub fn describe(&self) -> String {
        match self {
            Models::One(dir) => dir.display().to_string(),
            Models::PerCategory { folder, fallback } => {
                format!("{}/<category> per shape ({fallback} where a category has none)", folder.display())
            }
        }
    }
}

/// A folder holding a model's weights.
pub fn is_model(dir: &Path) -> bool {
    dir.join("model.safetensors").is_file()
}

/// Settings shared by the engine and the overfitter.
#[derive(Clone)]
pub struct EngineOptions {
    pub models: Models,
    pub overfit: OverfitOptions,
    pub max_resolution: usize,
    pub save_resolution: usize,
    /// libtorch threads for extraction while nothing is being overfitted.
    pub threads: usize,
}
