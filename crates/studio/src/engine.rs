//! The engine: one thread that owns the generalizable model and every open
//! shape's networks, and answers the requests that need them (open,
//! extract, save) one at a time. One thread because libtorch tensors cannot
//! be shared between threads, and because two extractions at once on a
//! laptop's cores would each take twice as long: a newer request cancels an
//! older one of its channel instead (see [`Cancel`]).
//!
//! Overfitting runs beside it on a second thread with its own copy of the
//! model ([`Overfitter`]); its results land on disk, keyed by a content hash
//! of the model, the shape's files and the options, and the engine loads
//! them when a request first needs them.

use crate::api::{ApiError, CompositionSpec, ExtractSpec, PartInfo, SaveSpec, ShapeInfo};
use crate::paths::DataRoot;
use glam::DVec3;
use neuform_data::prepare::{PrepareOptions, PreparedShape};
use neuform_geometry::marching::BatchField;
use neuform_geometry::TriMesh;
use neuform_method::compose::{Swap, Variant};
use neuform_method::edit::mirror_partner;
use neuform_method::overfit::{untrained, OverfitTarget};
use neuform_method::{output, BlendMode, Composition, EditFile, OverfitOptions, Overfitted, Policy};
use neuform_model::checkpoint::{load_model, LoadedModel};
use serde::Serialize;
use std::collections::HashMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{mpsc, Arc, Mutex};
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
    Open { shape: String, reply: oneshot::Sender<Result<ShapeInfo, ApiError>> },
    Extract { spec: ExtractSpec, cancel: Cancel, reply: oneshot::Sender<Result<MeshPayload, ApiError>> },
    Save { spec: SaveSpec, reply: oneshot::Sender<Result<Vec<String>, ApiError>> },
}

/// An extracted mesh with what the page draws it with.
pub struct MeshPayload {
    pub header: MeshHeader,
    pub mesh: TriMesh,
    /// lambda(x) at each vertex (1: the generalizable network).
    pub lambda: Vec<f32>,
    /// The nearest part (cuboid) of each vertex.
    pub vertex_parts: Vec<u32>,
}

#[derive(Serialize)]
pub struct MeshHeader {
    pub variant: String,
    pub resolution: usize,
    pub seconds: f64,
    pub evaluations: usize,
    pub vertices: usize,
    pub faces: usize,
    pub parts: Vec<PartInfo>,
    /// Whether the overfitted networks were used (false: generalizable only, while overfitting runs).
    pub fitted: bool,
}

impl MeshPayload {
    /// `NFM1`, the header's length (u32), the header as JSON padded with
    /// spaces to 4 bytes, then little-endian arrays: positions (f32 x 3),
    /// lambda (f32), vertex parts (u32), faces (u32 x 3). Typed arrays in the
    /// page read them without copying.
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut header = serde_json::to_vec(&self.header).expect("the header serialises");
        while !header.len().is_multiple_of(4) {
            header.push(b' ');
        }
        let mut out = Vec::with_capacity(8 + header.len() + self.mesh.vertices.len() * 20 + self.mesh.faces.len() * 12);
        out.extend_from_slice(b"NFM1");
        out.extend_from_slice(&(header.len() as u32).to_le_bytes());
        out.extend_from_slice(&header);
        for v in &self.mesh.vertices {
            for c in v.to_array() {
                out.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        for l in &self.lambda {
            out.extend_from_slice(&l.to_le_bytes());
        }
        for p in &self.vertex_parts {
            out.extend_from_slice(&p.to_le_bytes());
        }
        for f in &self.mesh.faces {
            for i in f {
                out.extend_from_slice(&i.to_le_bytes());
            }
        }
        out
    }
}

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

/// Settings shared by the engine and the overfitter.
#[derive(Clone)]
pub struct EngineOptions {
    pub model_dir: PathBuf,
    pub overfit: OverfitOptions,
    pub max_resolution: usize,
    pub save_resolution: usize,
    /// libtorch threads for extraction while nothing is being overfitted.
    pub threads: usize,
}

struct OpenShape {
    info: ShapeInfo,
    /// The state before overfitting: every variant is the generalizable network.
    untrained: Overfitted,
    fitted: Option<Overfitted>,
    overfit_path: PathBuf,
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
        let overfitter = Overfitter::start(options.clone(), jobs.clone())?;
        let (sender, receiver) = mpsc::channel::<Request>();
        let (ready_tx, ready_rx) = mpsc::channel::<Result<(), String>>();
        let pending = Arc::new(AtomicUsize::new(0));
        let (jobs2, pending2) = (jobs.clone(), pending.clone());
        let precision = neuform_model::precision::current();
        std::thread::Builder::new().name("neuform-engine".into()).spawn(move || {
            // The caller's precision (`neuform --precision`): it is per thread.
            neuform_model::precision::set(precision);
            let general = match load_model(&options.model_dir, tch::Device::Cpu) {
                Ok(g) => {
                    let _ = ready_tx.send(Ok(()));
                    g
                }
                Err(e) => {
                    let _ = ready_tx.send(Err(e));
                    return;
                }
            };
            let mut state = EngineState { root, options, general, shapes: HashMap::new(), jobs: jobs2, overfitter };
            for request in receiver {
                // A panic in one request (a bug) answers that request with
                // a 500 when its reply is dropped; the engine goes on.
                let _ = std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| state.handle(request)));
                pending2.fetch_sub(1, Ordering::Relaxed);
            }
        })?;
        ready_rx
            .recv()
            .map_err(|_| anyhow::anyhow!("the engine thread died while loading the model"))?
            .map_err(anyhow::Error::msg)?;
        Ok(Self { sender, jobs, pending })
    }

    async fn ask<T>(&self, make: impl FnOnce(oneshot::Sender<Result<T, ApiError>>) -> Request) -> Result<T, ApiError> {
        let (tx, rx) = oneshot::channel();
        self.pending.fetch_add(1, Ordering::Relaxed);
        if self.sender.send(make(tx)).is_err() {
            self.pending.fetch_sub(1, Ordering::Relaxed);
            return Err(ApiError::internal("the engine has stopped".into()));
        }
        rx.await.unwrap_or_else(|_| {
            Err(ApiError::internal("the request failed inside the engine (see the server's log)".into()))
        })
    }

    pub async fn open(&self, shape: String) -> Result<ShapeInfo, ApiError> {
        self.ask(|reply| Request::Open { shape, reply }).await
    }

    pub async fn extract(&self, spec: ExtractSpec, cancel: Cancel) -> Result<MeshPayload, ApiError> {
        self.ask(|reply| Request::Extract { spec, cancel, reply }).await
    }

    pub async fn save(&self, spec: SaveSpec) -> Result<Vec<String>, ApiError> {
        self.ask(|reply| Request::Save { spec, reply }).await
    }
}

struct EngineState {
    root: DataRoot,
    options: EngineOptions,
    general: LoadedModel,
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

fn superseded() -> ApiError {
    ApiError::conflict("superseded", "a newer request of this channel replaced this one".into())
}

impl EngineState {
    fn handle(&mut self, request: Request) {
        match request {
            Request::Open { shape, reply } => {
                let _ = reply.send(self.open(&shape).map(|s| s.info.clone()));
            }
            Request::Extract { spec, cancel, reply } => {
                if cancel.is_cancelled() {
                    let _ = reply.send(Err(superseded()));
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

    /// Prepares (or loads the prepared) shape and queues its overfitting
    /// unless the cache already holds it.
    fn open(&mut self, shape: &str) -> Result<&OpenShape, ApiError> {
        if !self.shapes.contains_key(shape) {
            let dir = self.root.shape_dir(shape)?;
            let prepare_options = PrepareOptions::default();
            let bad = |e: neuform_data::DataError| ApiError::unprocessable(format!("{shape}: {e}"));
            let source_hash = neuform_data::prepare::source_hash(&dir, &prepare_options).map_err(bad)?;
            let cache = self
                .root
                .cache_dir()
                .join("prepared")
                .join(format!("{}-{source_hash:016x}", crate::paths::file_stem(shape)));
            let prepared = match neuform_data::prepare::load(&cache) {
                Ok(p) => p,
                Err(_) => {
                    let part_shape = neuform_data::partnet::read_shape(&dir).map_err(bad)?;
                    let p = neuform_data::prepare::prepare_shape(&part_shape, &prepare_options).map_err(bad)?;
                    if let Err(e) = neuform_data::prepare::save(&p, &cache, source_hash) {
                        tracing::warn!("{shape}: cannot cache the prepared shape: {e}");
                    }
                    p
                }
            };
            let target = OverfitTarget::from_prepared(&prepared, self.general.vs.device());
            let untrained =
                untrained(&self.general, &target, &self.options.overfit).map_err(ApiError::unprocessable)?;
            drop(target);
            let key = neuform_geometry::fnv1a(
                format!("{}/{source_hash:016x}/{:?}", self.general.hash, self.options.overfit).as_bytes(),
            );
            let overfit_path = self
                .root
                .cache_dir()
                .join("overfits")
                .join(format!("{}-{key:016x}.safetensors", crate::paths::file_stem(shape)));
            let cuboids = &prepared.cuboids;
            let info = ShapeInfo {
                shape: shape.to_string(),
                id: prepared.id.clone(),
                category: prepared.category.clone(),
                parts: parts_info(
                    cuboids,
                    &prepared.part_names,
                    &(0..cuboids.len()).map(|j| (shape.to_string(), j)).collect::<Vec<_>>(),
                    &vec![false; cuboids.len()],
                ),
            };
            let prepared = Arc::new(prepared);
            let fitted = Overfitted::load(&overfit_path, &self.general).ok().filter(|o| {
                o.record.options == self.options.overfit && o.check_shape(&prepared.id, &prepared.cuboids).is_ok()
            });
            let status =
                if let Some(o) = &fitted { JobStatus::Done { seconds: o.record.seconds } } else { JobStatus::Queued };
            let mut jobs = self.jobs.lock().unwrap();
            let known = jobs.get(shape).is_some_and(|s| !matches!(s, JobStatus::Failed { .. }));
            if fitted.is_some() || !known {
                jobs.insert(shape.to_string(), status);
            }
            drop(jobs);
            if fitted.is_none() && !known {
                self.overfitter.queue(shape.to_string(), prepared.clone(), overfit_path.clone());
            }
            self.shapes.insert(shape.to_string(), OpenShape { info, untrained, fitted, overfit_path });
        }
        let entry = self.shapes.get_mut(shape).expect("inserted above");
        if entry.fitted.is_none() && matches!(self.jobs.lock().unwrap().get(shape), Some(JobStatus::Done { .. })) {
            match Overfitted::load(&entry.overfit_path, &self.general) {
                Ok(o) => entry.fitted = Some(o),
                Err(e) => tracing::error!("{shape}: the overfitted file cannot be read: {e}"),
            }
        }
        Ok(self.shapes.get(shape).expect("inserted above"))
    }

    /// The networks a request may use for `shape`: the overfitted ones, or,
    /// for the generalizable view while overfitting runs, the untrained copy.
    fn networks(&mut self, shape: &str, need_fitted: bool) -> Result<(), ApiError> {
        let entry = self.open(shape)?;
        if need_fitted && entry.fitted.is_none() {
            let status = self.jobs.lock().unwrap().get(shape).cloned();
            let what = match status {
                Some(JobStatus::Running { step, steps }) => format!("being overfitted ({step}/{steps} steps)"),
                Some(JobStatus::Failed { error }) => format!("not overfitted: {error}"),
                _ => "waiting to be overfitted".into(),
            };
            return Err(ApiError::conflict(
                "not_ready",
                format!("{shape} is {what}; the generalizable view works meanwhile"),
            ));
        }
        Ok(())
    }

    fn composition<'a>(&'a self, spec: &CompositionSpec, fitted: bool) -> Result<Composition<'a>, ApiError> {
        let pick = |shape: &str| -> &'a Overfitted {
            let e = &self.shapes[shape];
            if fitted {
                e.fitted.as_ref().expect("checked by networks()")
            } else {
                &e.untrained
            }
        };
        let recipient = pick(&spec.shape);
        let edits = EditFile { edits: spec.edits.clone() };
        let composition = if spec.swaps.is_empty() {
            Composition::edit(&self.general, recipient, &edits, Policy::All).map(|(c, _)| c)
        } else {
            let swaps: Vec<Swap> = spec
                .swaps
                .iter()
                .map(|s| Swap {
                    donor: pick(&s.donor),
                    parts: s.parts.clone(),
                    replace: s.replace.clone(),
                    placement: s.placement,
                })
                .collect();
            Composition::mix(&self.general, recipient, &swaps, Policy::All).and_then(|m| {
                if edits.edits.is_empty() {
                    Ok(m)
                } else {
                    m.edited(&edits, Policy::All).map(|(c, _)| c)
                }
            })
        };
        composition.map_err(ApiError::unprocessable)
    }

    /// Opens every shape of `spec` (checking that they are overfitted unless
    /// the view is the generalizable one); true when all are overfitted. The
    /// generalizable view uses the overfitted shapes' frozen latents when
    /// they are ready (the same latents either way), else the untrained copies.
    fn prepare_request(&mut self, spec: &CompositionSpec, variant: Variant) -> Result<bool, ApiError> {
        let shapes: Vec<&String> = std::iter::once(&spec.shape).chain(spec.swaps.iter().map(|s| &s.donor)).collect();
        for shape in &shapes {
            self.networks(shape, variant != Variant::Generalizable)?;
        }
        Ok(shapes.iter().all(|s| self.shapes[*s].fitted.is_some()))
    }

    fn extract(&mut self, spec: &ExtractSpec, cancel: &Cancel) -> Result<MeshPayload, ApiError> {
        let variant = parse_variant(&spec.variant)?;
        if !(8..=self.options.max_resolution).contains(&spec.resolution) {
            return Err(ApiError::unprocessable(format!(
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
            return Err(superseded());
        }
        let lambda = mesh.vertices.iter().map(|&v| comp.lambda(v) as f32).collect();
        let vertex_parts = mesh.vertices.iter().map(|&v| output::nearest_cuboid(&comp.cuboids, v)).collect();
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
            spec.composition.shape,
            header.variant,
            spec.resolution,
            header.faces,
            header.seconds
        );
        Ok(MeshPayload { header, mesh, lambda, vertex_parts })
    }

    fn composition_parts(&self, spec: &CompositionSpec, comp: &Composition) -> Vec<PartInfo> {
        let shapes: Vec<String> =
            std::iter::once(spec.shape.clone()).chain(spec.swaps.iter().map(|s| s.donor.clone())).collect();
        let sources: Vec<(String, usize)> = comp.sources.iter().map(|&(k, j)| (shapes[k].clone(), j)).collect();
        parts_info(&comp.cuboids, &comp.names, &sources, &comp.changed)
    }

    /// Writes the edit file (and the mix recipe), and the mesh in GLB and
    /// OBJ, into `<shape>/studio/<name>/`; returns their paths in the data folder.
    fn save(&mut self, spec: &SaveSpec) -> Result<Vec<String>, ApiError> {
        crate::paths::check_name(&spec.name)?;
        let variant = parse_variant(&spec.variant)?;
        let fitted = self.prepare_request(&spec.composition, variant)?;
        let comp = self.composition(&spec.composition, fitted)?;
        let saves_rel = format!("{}/studio", spec.composition.shape);
        let dir_rel = format!("{saves_rel}/{}", spec.name);
        let io = |e: std::io::Error| ApiError::internal(format!("writing {dir_rel}: {e}"));
        std::fs::create_dir_all(self.root.path().join(&saves_rel)).map_err(io)?;
        // Resolved through symbolic links: a `studio` folder linked out of the data folder is refused.
        let saves = self.root.resolve(&saves_rel)?;
        let internal = |e: neuform_geometry::GeometryError| ApiError::internal(e.to_string());
        // Written whole, then renamed into place: saving again under a name
        // replaces the older save as a whole (another variant's meshes go too).
        let folder = neuform_geometry::FolderWriter::new(&saves.join(&spec.name)).map_err(internal)?;
        let dir = folder.path();
        let mut written = Vec::new();
        let edits = EditFile { edits: spec.composition.edits.clone() };
        neuform_geometry::write_atomic(&dir.join("edit.toml"), edits.to_toml().as_bytes()).map_err(internal)?;
        written.push(format!("{dir_rel}/edit.toml"));
        if !spec.composition.swaps.is_empty() {
            self.write_recipe(spec, dir, &dir_rel)?;
            written.push(format!("{dir_rel}/mix.toml"));
        }
        let (mut mesh, _) = output::extract(&comp.field(variant), comp.extent(), self.options.save_resolution);
        output::label_by_nearest(&mut mesh, &comp.cuboids);
        let stem = variant.name();
        for ext in ["glb", "obj"] {
            neuform_geometry::io::write_mesh(&dir.join(format!("{stem}.{ext}")), &mesh).map_err(internal)?;
            written.push(format!("{dir_rel}/{stem}.{ext}"));
        }
        folder.commit().map_err(internal)?;
        tracing::info!("saved {}", written.join(", "));
        Ok(written)
    }

    /// A recipe `neuform mix --recipe` reads, naming the cached overfitted files.
    fn write_recipe(&self, spec: &SaveSpec, dir: &Path, dir_rel: &str) -> Result<(), ApiError> {
        let mut text = format!("# Made by NeuForm Studio. In the data folder, `neuform mix --recipe {dir_rel}/mix.toml --edit {dir_rel}/edit.toml --out DIR`\n# redoes the mix and the edits (whose part indices are the mixed shape's).\n");
        text += &format!("recipient = {:?}\n", self.shapes[&spec.composition.shape].overfit_path.display().to_string());
        for s in &spec.composition.swaps {
            let refs = |r: &[neuform_method::edit::PartRef]| serde_json::to_string(r).expect("part refs serialise");
            text += &format!(
                "\n[[swap]]\ndonor = {:?}\nparts = {}\nreplace = {}\nplacement = {:?}\n",
                self.shapes[&s.donor].overfit_path.display().to_string(),
                refs(&s.parts),
                refs(&s.replace),
                format!("{:?}", s.placement).to_lowercase()
            );
        }
        neuform_geometry::write_atomic(&dir.join("mix.toml"), text.as_bytes())
            .map_err(|e| ApiError::internal(e.to_string()))?;
        Ok(())
    }
}

fn parse_variant(name: &str) -> Result<Variant, ApiError> {
    match name {
        "neuform" => Ok(Variant::NeuForm(BlendMode::Parameters)),
        "generalizable" => Ok(Variant::Generalizable),
        "overfitted" => Ok(Variant::Overfitted),
        other => Err(ApiError::unprocessable(format!(
            "unknown variant {other:?}: expected neuform, generalizable or overfitted"
        ))),
    }
}

fn parts_info(
    cuboids: &[neuform_geometry::Cuboid],
    names: &[String],
    sources: &[(String, usize)],
    changed: &[bool],
) -> Vec<PartInfo> {
    cuboids
        .iter()
        .enumerate()
        .map(|(i, c)| PartInfo {
            name: names[i].clone(),
            center: c.center.to_array(),
            size: c.size.to_array(),
            rotation: c.rotation.to_cols_array(),
            source: sources[i].clone(),
            changed: changed[i],
            partner: mirror_partner(cuboids, i).filter(|&j| j != i),
        })
        .collect()
}

/// The background overfitting thread, with its own copy of the model.
pub struct Overfitter {
    sender: mpsc::Sender<(String, Arc<PreparedShape>, PathBuf)>,
}

impl Overfitter {
    fn start(options: EngineOptions, jobs: Jobs) -> anyhow::Result<Self> {
        let (sender, receiver) = mpsc::channel::<(String, Arc<PreparedShape>, PathBuf)>();
        let precision = neuform_model::precision::current();
        std::thread::Builder::new().name("neuform-overfit".into()).spawn(move || {
            // The caller's precision (`neuform --precision`): it is per thread.
            neuform_model::precision::set(precision);
            let general = match load_model(&options.model_dir, tch::Device::Cpu) {
                Ok(g) => g,
                Err(e) => {
                    tracing::error!("the overfitting thread cannot load the model: {e}");
                    return;
                }
            };
            for (shape, prepared, path) in receiver {
                let set = |s: JobStatus| {
                    jobs.lock().unwrap().insert(shape.clone(), s);
                };
                let steps = options.overfit.steps;
                set(JobStatus::Running { step: 0, steps });
                let target = OverfitTarget::from_prepared(&prepared, general.vs.device());
                let result = neuform_method::overfit(&general, &target, &options.overfit, |step, _| {
                    set(JobStatus::Running { step: step + 1, steps })
                })
                .and_then(|o| {
                    if let Some(parent) = path.parent() {
                        std::fs::create_dir_all(parent).map_err(|e| e.to_string())?;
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
                        set(JobStatus::Failed { error });
                    }
                }
            }
        })?;
        Ok(Self { sender })
    }

    fn queue(&self, shape: String, prepared: Arc<PreparedShape>, path: PathBuf) {
        let _ = self.sender.send((shape, prepared, path));
    }
}
