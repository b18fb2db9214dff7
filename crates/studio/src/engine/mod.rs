//! The engine: one thread that owns the generalizable models (one per
//! category, [`Models`]) and every open
//! shape's networks, and answers the requests that need them (open,
//! extract, save) one at a time. One thread because libtorch tensors cannot
//! be shared between threads, and because two extractions at once on a
//! laptop's cores would each take twice as long: a newer request cancels an
//! older one of its channel instead (see [`Cancel`]).
//!
//! Overfitting runs beside it on a second thread with its own copy of the
//! model ([`overfitter`]); its results land on disk ([`cache`]), keyed by a
//! content hash of the model, the shape's files and the options, and the
//! engine loads them when a request first needs them. The engine's requests
//! and answers are its own ([`requests`], [`payload`], [`EngineError`]): it
//! knows nothing of HTTP.

pub mod cache;
mod error;
mod models;
mod options;
pub mod overfitter;
pub mod payload;
pub mod requests;

pub use error::EngineError;
use models::LoadedModels;
pub use models::Models;
pub use options::EngineOptions;
use overfitter::Overfitter;
pub use overfitter::{JobStatus, Jobs};
pub use payload::{MeshHeader, MeshPayload};
pub use requests::{CompositionSpec, ExtractSpec, PartInfo, SaveSpec, ShapeInfo};

use crate::paths::DataRoot;
use glam::DVec3;
use neuform_geometry::marching::BatchField;
use neuform_method::compose::{ComposedPart, Variant};
use neuform_method::edit::mirror_partner;
use neuform_method::overfit::{untrained, OverfitOptions, OverfitTarget};
use neuform_method::{output, Composition, MethodDefaults, Overfitted, Policy};
use neuform_model::checkpoint::LoadedModel;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{mpsc, Arc};
use tokio::sync::oneshot;

/// A request's cancellation flag: set when a newer request arrives on the
/// same channel, or when the client goes away (the guard is dropped).
#[derive(Clone, Default)]
pub struct Cancel(pub Arc<AtomicBool>);

impl Cancel {
    pub fn cancel(&self) {
        self.0.store(true, Ordering::Relaxed);
    }
    pub fn is_cancelled(&self) -> bool {
        self.0.load(Ordering::Relaxed)
    }
}

pub enum Request {
    Open { shape: String, reply: oneshot::Sender<Result<ShapeInfo, EngineError>> },
    Extract { spec: ExtractSpec, cancel: Cancel, reply: oneshot::Sender<Result<MeshPayload, EngineError>> },
    Save { spec: SaveSpec, reply: oneshot::Sender<Result<Vec<String>, EngineError>> },
}

struct OpenShape {
    info: ShapeInfo,
    /// The state before overfitting: every variant is the generalizable network.
    untrained: Overfitted,
    fitted: Option<Overfitted>,
    overfit_path: PathBuf,
    /// Its generalizable model's folder (a key of `EngineState::models`).
    model: PathBuf,
}

/// The handle the web server talks to.
#[derive(Clone)]
pub struct Engine {
    sender: mpsc::Sender<Request>,
    pub jobs: Jobs,
    /// Requests waiting or running: a burst of edits shows here.
    pub pending: Arc<AtomicUsize>,
}

impl Engine {
    /// Loads the model on the engine thread and starts the overfitter.
    pub fn start(root: DataRoot, options: EngineOptions) -> anyhow::Result<Self> {
        let jobs: Jobs = Default::default();
        let overfitter = Overfitter::start(jobs.clone())?;
        let (sender, receiver) = mpsc::channel::<Request>();
        let (ready_tx, ready_rx) = mpsc::channel::<Result<(), neuform_model::ModelError>>();
        let pending = Arc::new(AtomicUsize::new(0));
        let (jobs2, pending2) = (jobs.clone(), pending.clone());
        let precision = neuform_model::precision::current();
        std::thread::Builder::new().name("neuform-engine".into()).spawn(move || {
            // The caller's precision (`neuform --precision`): it is per thread.
            neuform_model::precision::set(precision);
            // The fallback model now, so that a broken one fails the start;
            // the others when a shape of their category is first opened.
            let mut models = LoadedModels::default();
            match models.get(&options.models.fallback()) {
                Ok(_) => {
                    let _ = ready_tx.send(Ok(()));
                }
                Err(e) => {
                    let _ = ready_tx.send(Err(e));
                    return;
                }
            }
            let mut state = EngineState {
                root,
                options,
                models,
                methods: HashMap::new(),
                shapes: HashMap::new(),
                jobs: jobs2,
                overfitter,
            };
            for request in receiver {
                // A panic in one request (a bug) answers that request with
                // a 500 when its reply is dropped; the engine goes on.
                let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| state.handle(request)));
                pending2.fetch_sub(1, Ordering::Relaxed);
            }
        })?;
        ready_rx.recv().map_err(|_| anyhow::anyhow!("the engine thread died while loading the model"))??;
        Ok(Self { sender, jobs, pending })
    }

    async fn ask<T>(
        &self,
        make: impl FnOnce(oneshot::Sender<Result<T, EngineError>>) -> Request,
    ) -> Result<T, EngineError> {
        let (tx, rx) = oneshot::channel();
        self.pending.fetch_add(1, Ordering::Relaxed);
        if self.sender.send(make(tx)).is_err() {
            self.pending.fetch_sub(1, Ordering::Relaxed);
            return Err(EngineError::Internal("the engine has stopped".into()));
        }
        rx.await.unwrap_or_else(|_| {
            Err(EngineError::Internal("the request failed inside the engine (see the server's log)".into()))
        })
    }

    pub async fn open(&self, shape: String) -> Result<ShapeInfo, EngineError> {
        self.ask(|reply| Request::Open { shape, reply }).await
    }

    pub async fn extract(&self, spec: ExtractSpec, cancel: Cancel) -> Result<MeshPayload, EngineError> {
        self.ask(|reply| Request::Extract { spec, cancel, reply }).await
    }

    pub async fn save(&self, spec: SaveSpec) -> Result<Vec<String>, EngineError> {
        self.ask(|reply| Request::Save { spec, reply }).await
    }
}

struct EngineState {
    root: DataRoot,
    options: EngineOptions,
    /// The generalizable models loaded so far.
    models: LoadedModels,
    /// Each loaded model folder's overfitting and blending options, read once
    /// ([`EngineOptions::method_for`]), as its weights are.
    methods: HashMap<PathBuf, (OverfitOptions, MethodDefaults)>,
    shapes: HashMap<String, OpenShape>,
    jobs: Jobs,
    overfitter: Overfitter,
}

/// A marching-cubes field that stops evaluating (answers "outside", so the
/// coarse-to-fine driver refines nothing more) once its request is cancelled.
struct CancellableField<'a> {
    inner: &'a dyn BatchField,
    cancel: &'a Cancel,
}

impl BatchField for CancellableField<'_> {
    fn evaluate(&self, points: &[DVec3], out: &mut [f64]) {
        if self.cancel.is_cancelled() {
            out.fill(1.0);
        } else {
            self.inner.evaluate(points, out);
        }
    }
}

impl EngineState {
    fn handle(&mut self, request: Request) {
        match request {
            Request::Open { shape, reply } => {
                let _ = reply.send(self.open(&shape).map(|s| s.info.clone()));
            }
            Request::Extract { spec, cancel, reply } => {
                if cancel.is_cancelled() {
                    let _ = reply.send(Err(EngineError::Superseded));
                    return;
                }
                let _ = reply.send(self.extract(&spec, &cancel));
            }
            Request::Save { spec, reply } => {
                let _ = reply.send(self.save(&spec));
            }
        }
    }

    /// Both cores for the engine while nothing is being overfitted, one
    /// while something is (the overfitter has the other). libtorch's OpenMP
    /// pool size is the calling thread's setting, so this leaves the
    /// overfitting thread at its one.
    fn use_idle_cores(&self) {
        let busy =
            self.jobs.lock().unwrap().values().any(|j| matches!(j, JobStatus::Queued | JobStatus::Running { .. }));
        let threads = if busy { 1 } else { self.options.threads };
        if tch::get_num_threads() != threads as i32 {
            tch::set_num_threads(threads as i32);
        }
    }

    /// The overfitting options and the method options of the model in `dir`.
    fn method_for(&mut self, dir: &Path) -> Result<(OverfitOptions, MethodDefaults), EngineError> {
        if let Some(m) = self.methods.get(dir) {
            return Ok(m.clone());
        }
        let m = self.options.method_for(dir)?;
        self.methods.insert(dir.to_path_buf(), m.clone());
        Ok(m)
    }

    /// Prepares (or loads the prepared) shape and queues its overfitting
    /// unless the cache already holds it.
    fn open(&mut self, shape: &str) -> Result<&OpenShape, EngineError> {
        if !self.shapes.contains_key(shape) {
            let (prepared, source_hash) = cache::prepared(&self.root, shape)?;
            let model = self.options.models.dir_for(&prepared.category);
            let (overfit, method) = self.method_for(&model)?;
            let generalizable = self.models.get(&model).map_err(|e| EngineError::Internal(e.to_string()))?;
            let target = OverfitTarget::from_prepared(&prepared, generalizable.vs.device());
            let untrained = untrained(generalizable, &target, &overfit)?;
            drop(target);
            let overfit_path = cache::overfit_path(&self.root, shape, &generalizable.hash, source_hash, &overfit);
            let info = ShapeInfo {
                shape: shape.to_string(),
                id: prepared.id.clone(),
                category: prepared.category.clone(),
                model: model.display().to_string(),
                method_summary: method.summary(),
                method,
                parts: parts_info(&neuform_method::compose::parts_of(&untrained), &[shape]),
            };
            let prepared = Arc::new(prepared);
            let fitted = Overfitted::load_matching(&overfit_path, generalizable, &prepared, &overfit);
            let status =
                if let Some(o) = &fitted { JobStatus::Done { seconds: o.record.seconds } } else { JobStatus::Queued };
            let mut jobs = self.jobs.lock().unwrap();
            let known = jobs.get(shape).is_some_and(|s| !matches!(s, JobStatus::Failed { .. }));
            if fitted.is_some() || !known {
                jobs.insert(shape.to_string(), status);
            }
            drop(jobs);
            if fitted.is_none() && !known {
                self.overfitter.queue(overfitter::Job {
                    shape: shape.to_string(),
                    prepared: prepared.clone(),
                    path: overfit_path.clone(),
                    model: model.clone(),
                    overfit,
                });
            }
            self.shapes.insert(shape.to_string(), OpenShape { info, untrained, fitted, overfit_path, model });
        }
        let entry = self.shapes.get_mut(shape).expect("inserted above");
        if entry.fitted.is_none() && matches!(self.jobs.lock().unwrap().get(shape), Some(JobStatus::Done { .. })) {
            match Overfitted::load(&entry.overfit_path, self.models.loaded(&entry.model)) {
                Ok(o) => entry.fitted = Some(o),
                Err(e) => tracing::error!("{shape}: the overfitted file cannot be read: {e}"),
            }
        }
        Ok(self.shapes.get(shape).expect("inserted above"))
    }

    /// The networks a request may use for `shape`: the overfitted ones, or,
    /// for the generalizable view while overfitting runs, the untrained copy.
    fn networks(&mut self, shape: &str, need_fitted: bool) -> Result<(), EngineError> {
        let entry = self.open(shape)?;
        if need_fitted && entry.fitted.is_none() {
            let status = self.jobs.lock().unwrap().get(shape).cloned();
            let what = match status {
                Some(JobStatus::Running { step, steps }) => format!("being overfitted ({step}/{steps} steps)"),
                Some(JobStatus::Failed { error }) => format!("not overfitted: {error}"),
                _ => "waiting to be overfitted".into(),
            };
            return Err(EngineError::NotReady(format!("{shape} is {what}; the generalizable view works meanwhile")));
        }
        Ok(())
    }

    fn composition<'a>(&'a self, spec: &CompositionSpec, fitted: bool) -> Result<Composition<'a>, EngineError> {
        let pick = |shape: &str| -> &'a Overfitted {
            let e = &self.shapes[shape];
            if fitted {
                e.fitted.as_ref().expect("checked by networks()")
            } else {
                &e.untrained
            }
        };
        let (generalizable, policy) = self.model_of(spec)?;
        let spec = spec.map(|shape| pick(shape));
        Ok(Composition::from_spec(generalizable, &spec, policy)?)
    }

    /// The one generalizable model of the (opened) shapes of `spec`, and its
    /// blending policy: NeuForm blends each overfitted network with the
    /// model it was overfitted from, so a mix of shapes with different
    /// models has no meaning.
    fn model_of(&self, spec: &CompositionSpec) -> Result<(&LoadedModel, Policy), EngineError> {
        let mut shapes = spec.shapes();
        let first = shapes.next().expect("a composition has its recipient");
        let model = &self.shapes[first].model;
        if let Some(other) = shapes.find(|s| self.shapes[*s].model != *model) {
            return Err(EngineError::Invalid(format!(
                "{first} is edited with the model {} and {other} with {}: a mix takes parts from shapes of one model \
                 (start the Studio with --model to give every shape the same one)",
                model.display(),
                self.shapes[other].model.display()
            )));
        }
        Ok((self.models.loaded(model), self.shapes[first].info.method.policy))
    }

    /// Opens every shape of `spec` (checking that they are overfitted unless
    /// the view is the generalizable one); true when all are overfitted. The
    /// generalizable view uses the overfitted shapes' frozen latents when
    /// they are ready (the same latents either way), else the untrained copies.
    fn prepare_request(&mut self, spec: &CompositionSpec, variant: Variant) -> Result<bool, EngineError> {
        let shapes: Vec<&String> = spec.shapes().collect();
        for shape in &shapes {
            self.networks(shape, variant != Variant::Generalizable)?;
        }
        Ok(shapes.iter().all(|s| self.shapes[*s].fitted.is_some()))
    }

    fn extract(&mut self, spec: &ExtractSpec, cancel: &Cancel) -> Result<MeshPayload, EngineError> {
        let variant: Variant = spec.variant.parse().map_err(EngineError::Invalid)?;
        if !(8..=self.options.max_resolution).contains(&spec.resolution) {
            return Err(EngineError::Invalid(format!(
                "resolution {} must lie in 8..={}",
                spec.resolution, self.options.max_resolution
            )));
        }
        let fitted = self.prepare_request(&spec.composition, variant)?;
        let comp = self.composition(&spec.composition, fitted)?;
        self.use_idle_cores();
        let start = std::time::Instant::now();
        let field = comp.field(variant);
        let extract = if spec.preview { output::extract_preview } else { output::extract };
        let (mesh, stats) = extract(&CancellableField { inner: &field, cancel }, comp.extent(), spec.resolution);
        if cancel.is_cancelled() {
            return Err(EngineError::Superseded);
        }
        let lambda = mesh.vertices.iter().map(|&v| comp.lambda(v) as f32).collect();
        let cuboids = comp.cuboids();
        let vertex_parts = mesh.vertices.iter().map(|&v| output::nearest_cuboid(&cuboids, v)).collect();
        let header = MeshHeader {
            variant: variant.name().into(),
            resolution: spec.resolution,
            seconds: start.elapsed().as_secs_f64(),
            evaluations: stats.evaluations,
            vertices: mesh.vertices.len(),
            faces: mesh.faces.len(),
            parts: self.composition_parts(&spec.composition, &comp),
            fitted,
        };
        tracing::info!(
            "{} {} at {}^3: {} faces in {:.2} s",
            spec.composition.recipient,
            header.variant,
            spec.resolution,
            header.faces,
            header.seconds
        );
        Ok(MeshPayload { header, mesh, lambda, vertex_parts })
    }

    fn composition_parts(&self, spec: &CompositionSpec, comp: &Composition) -> Vec<PartInfo> {
        parts_info(comp.parts(), &spec.shapes().map(String::as_str).collect::<Vec<_>>())
    }

    /// Writes the edit file (and the mix recipe), and the mesh in GLB and
    /// OBJ, into `<shape>/studio/<name>/`; returns their paths in the data folder.
    fn save(&mut self, spec: &SaveSpec) -> Result<Vec<String>, EngineError> {
        crate::paths::check_name(&spec.name)?;
        let variant: Variant = spec.variant.parse().map_err(EngineError::Invalid)?;
        let fitted = self.prepare_request(&spec.composition, variant)?;
        let comp = self.composition(&spec.composition, fitted)?;
        let saves_rel = format!("{}/studio", spec.composition.recipient);
        let dir_rel = format!("{saves_rel}/{}", spec.name);
        let io = |e: std::io::Error| EngineError::Internal(format!("writing {dir_rel}: {e}"));
        std::fs::create_dir_all(self.root.path().join(&saves_rel)).map_err(io)?;
        // Resolved through symbolic links: a `studio` folder linked out of the data folder is refused.
        let saves = self.root.resolve(&saves_rel)?;
        let internal = |e: neuform_geometry::GeometryError| EngineError::Internal(e.to_string());
        // Written whole, then renamed into place: saving again under a name
        // replaces the older save as a whole (another variant's meshes go too).
        let folder = neuform_geometry::FolderWriter::new(&saves.join(&spec.name)).map_err(internal)?;
        let dir = folder.path();
        let mut written = Vec::new();
        let edits = spec.composition.edit_file();
        neuform_geometry::write_atomic(&dir.join("edit.toml"), edits.to_toml().as_bytes()).map_err(internal)?;
        written.push(format!("{dir_rel}/edit.toml"));
        if !spec.composition.swaps.is_empty() {
            self.write_recipe(spec, dir, &dir_rel)?;
            written.push(format!("{dir_rel}/mix.toml"));
        }
        let (mut mesh, _) = output::extract(&comp.field(variant), comp.extent(), self.options.save_resolution);
        output::label_by_nearest(&mut mesh, &comp.cuboids());
        let stem = variant.name();
        for ext in ["glb", "obj"] {
            neuform_geometry::io::write_mesh(&dir.join(format!("{stem}.{ext}")), &mesh).map_err(internal)?;
            written.push(format!("{dir_rel}/{stem}.{ext}"));
        }
        folder.commit().map_err(internal)?;
        tracing::info!("saved {}", written.join(", "));
        Ok(written)
    }

    /// A recipe `neuform mix --recipe` reads (the edits included), naming
    /// the cached overfitted files.
    fn write_recipe(&self, spec: &SaveSpec, dir: &Path, dir_rel: &str) -> Result<(), EngineError> {
        let recipe = spec.composition.map(|shape| self.shapes[shape].overfit_path.clone());
        let toml = toml::to_string_pretty(&recipe).map_err(|e| EngineError::Internal(e.to_string()))?;
        let text = format!(
            "# Made by NeuForm Studio. In the data folder, `neuform mix --recipe {dir_rel}/mix.toml --out DIR`\n\
             # redoes the mix and the edits (whose part indices are the mixed shape's).\n{toml}"
        );
        neuform_geometry::write_atomic(&dir.join("mix.toml"), text.as_bytes())
            .map_err(|e| EngineError::Internal(e.to_string()))?;
        Ok(())
    }
}

/// The page's view of composed parts; `shapes` names the composition's
/// shapes (the recipient, then each swap's donor).
fn parts_info(parts: &[ComposedPart], shapes: &[&str]) -> Vec<PartInfo> {
    let cuboids: Vec<neuform_geometry::Cuboid> = parts.iter().map(|p| *p.cuboid()).collect();
    parts
        .iter()
        .enumerate()
        .map(|(i, p)| PartInfo {
            name: p.name().to_string(),
            center: p.cuboid().center.to_array(),
            size: p.cuboid().size.to_array(),
            rotation: p.cuboid().rotation.to_cols_array(),
            source: (shapes[p.source().shape].to_string(), p.source().part),
            from: p.source(),
            changed: p.changed(),
            partner: mirror_partner(&cuboids, i).filter(|&j| j != i),
        })
        .collect()
}
