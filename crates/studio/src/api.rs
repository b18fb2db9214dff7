//! The HTTP API (JSON in, JSON or a binary mesh out) and the page's files.
//! Every error is a 4xx or 5xx with `{"error": message, "code": ...}`,
//! which the page shows as it is.

use crate::engine::{Cancel, CompositionSpec, Engine, EngineError, ExtractSpec, SaveSpec, ShapeInfo};
use crate::paths::{DataRoot, PathError};
use axum::body::Bytes;
use axum::extract::{DefaultBodyLimit, Query, State};
use axum::http::{header, HeaderValue, StatusCode};
use axum::response::{IntoResponse, Response};
use axum::routing::{get, post};
use axum::{Json, Router};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::sync::{Arc, Mutex};

/// Request bodies above this are refused (413): the largest real one, an
/// edit list of a few hundred edits, is a few tens of kilobytes.
pub const BODY_LIMIT: usize = 256 * 1024;

#[derive(Debug)]
pub struct ApiError {
    pub status: StatusCode,
    pub code: &'static str,
    pub message: String,
}

impl ApiError {
    pub fn bad_request(message: String) -> Self {
        Self { status: StatusCode::BAD_REQUEST, code: "bad_request", message }
    }
    pub fn unprocessable(message: String) -> Self {
        Self { status: StatusCode::UNPROCESSABLE_ENTITY, code: "invalid", message }
    }
    pub fn forbidden(message: String) -> Self {
        Self { status: StatusCode::FORBIDDEN, code: "forbidden", message }
    }
    pub fn not_found(message: String) -> Self {
        Self { status: StatusCode::NOT_FOUND, code: "not_found", message }
    }
    pub fn conflict(code: &'static str, message: String) -> Self {
        Self { status: StatusCode::CONFLICT, code, message }
    }
    pub fn internal(message: String) -> Self {
        Self { status: StatusCode::INTERNAL_SERVER_ERROR, code: "internal", message }
    }
}

impl From<EngineError> for ApiError {
    fn from(e: EngineError) -> Self {
        let message = e.to_string();
        match e {
            EngineError::Invalid(_) => Self::unprocessable(message),
            EngineError::NotReady(_) => Self::conflict("not_ready", message),
            EngineError::Superseded => Self::conflict("superseded", message),
            EngineError::NotFound(_) => Self::not_found(message),
            EngineError::Forbidden(_) => Self::forbidden(message),
            EngineError::Internal(_) => Self::internal(message),
        }
    }
}

impl From<PathError> for ApiError {
    fn from(e: PathError) -> Self {
        EngineError::from(e).into()
    }
}

impl IntoResponse for ApiError {
    fn into_response(self) -> Response {
        (self.status, Json(serde_json::json!({ "error": self.message, "code": self.code }))).into_response()
    }
}

/// A JSON body parsed by serde with its message kept (axum's own extractor
/// answers with plain text the page could not show as well).
fn parse<T: serde::de::DeserializeOwned>(body: &Bytes) -> Result<T, ApiError> {
    serde_json::from_slice(body).map_err(|e| ApiError::bad_request(format!("invalid request: {e}")))
}

/// What the page needs to know about the server.
#[derive(Clone, Debug, Serialize)]
pub struct PageConfig {
    pub preview_resolution: usize,
    pub refined_resolution: usize,
    pub max_resolution: usize,
    pub overfit_steps: usize,
    pub model: String,
    pub categories: Vec<String>,
    /// The largest mesh file `/api/import` takes, in MiB.
    pub import_limit_mib: usize,
}

pub struct AppState {
    pub root: DataRoot,
    pub engine: Engine,
    pub config: PageConfig,
    /// Served on a loopback address: requests must name it by a loopback name.
    pub loopback: bool,
    /// The newest request of each channel, to cancel when a newer one arrives.
    channels: Mutex<HashMap<String, Cancel>>,
}

impl AppState {
    pub fn new(root: DataRoot, engine: Engine, config: PageConfig, loopback: bool) -> Self {
        Self { root, engine, config, loopback, channels: Default::default() }
    }
}

type Shared = State<Arc<AppState>>;

pub fn router(state: Arc<AppState>) -> Router {
    Router::new()
        .route("/api/config", get(config))
        .route("/api/shapes", get(shapes))
        .route("/api/thumbnail", get(thumbnail))
        .route("/api/procedural", post(procedural))
        // Mesh uploads: their own limit, checked by the handler (a message, not a bare 413).
        .route("/api/import", post(import).layer(DefaultBodyLimit::disable()))
        .route("/api/open", post(open))
        .route("/api/jobs", get(jobs))
        .route("/api/extract", post(extract))
        .route("/api/save", post(save))
        .route("/api/file", get(file))
        .fallback(crate::assets::serve)
        .layer(DefaultBodyLimit::max(BODY_LIMIT))
        .layer(axum::middleware::from_fn_with_state(state.clone(), same_origin))
        .with_state(state)
}

/// The Studio serves its own page only. A request that another site's page
/// makes (its `Origin` is not this server; browsers send it on every POST,
/// simple `text/plain` ones included) is refused before it can save or
/// import anything, and on loopback a `Host` that is not a loopback name is
/// refused before anything is read: DNS rebinding points another site's
/// name at 127.0.0.1, and its page could then read this server as its own.
/// Clients that are not browsers send no `Origin` and are let through.
/// POSTs other than an import must say they are JSON: a cross-site form or
/// `text/plain` request cannot, without a preflight this server never grants.
async fn same_origin(
    State(s): Shared,
    request: axum::extract::Request,
    next: axum::middleware::Next,
) -> Result<Response, ApiError> {
    let headers = request.headers();
    let host = headers.get(header::HOST).map(|h| h.to_str().unwrap_or("\u{0}"));
    if s.loopback {
        if let Some(h) = host {
            let name = if h.starts_with('[') {
                h.split(']').next().map(|n| format!("{n}]"))
            } else {
                h.split(':').next().map(str::to_string)
            };
            if !matches!(name.as_deref(), Some("localhost" | "127.0.0.1" | "[::1]")) {
                return Err(ApiError::forbidden(format!(
                    "host {h:?}: the Studio answers only to its loopback address"
                )));
            }
        }
    }
    if let Some(origin) = headers.get(header::ORIGIN) {
        let same = host.is_some_and(|h| origin.as_bytes() == format!("http://{h}").as_bytes());
        if !same {
            return Err(ApiError::forbidden(format!(
                "a request from {:?}: the Studio answers its own page only",
                String::from_utf8_lossy(origin.as_bytes())
            )));
        }
    }
    let json = headers
        .get(header::CONTENT_TYPE)
        .and_then(|v| v.to_str().ok())
        .is_some_and(|v| v.split(';').next().is_some_and(|t| t.trim().eq_ignore_ascii_case("application/json")));
    if request.method() == axum::http::Method::POST && request.uri().path() != "/api/import" && !json {
        return Err(ApiError {
            status: StatusCode::UNSUPPORTED_MEDIA_TYPE,
            code: "not_json",
            message: "the API takes JSON: send Content-Type: application/json".into(),
        });
    }
    Ok(next.run(request).await)
}

async fn config(State(s): Shared) -> Json<PageConfig> {
    Json(s.config.clone())
}

#[derive(Serialize)]
struct GalleryEntry {
    shape: String,
    category: String,
}

async fn shapes(State(s): Shared) -> Result<Json<Vec<GalleryEntry>>, ApiError> {
    let root = s.root.clone();
    let list = blocking(move || {
        Ok(root
            .shapes()
            .into_iter()
            .map(|shape| {
                let meta: Option<serde_json::Value> = std::fs::read(root.path().join(&shape).join("meta.json"))
                    .ok()
                    .and_then(|b| serde_json::from_slice(&b).ok());
                let category = meta.and_then(|m| m["model_cat"].as_str().map(str::to_lowercase)).unwrap_or_default();
                GalleryEntry { shape, category }
            })
            .collect())
    })
    .await?;
    Ok(Json(list))
}

#[derive(Deserialize)]
struct ShapeQuery {
    shape: String,
}

/// A picture of the shape's parts, rendered once and cached.
async fn thumbnail(State(s): Shared, Query(q): Query<ShapeQuery>) -> Result<Response, ApiError> {
    let root = s.root.clone();
    let png = blocking(move || {
        let dir = root.shape_dir(&q.shape)?;
        let bad = |e: String| ApiError::unprocessable(format!("{}: {e}", q.shape));
        let hash = neuform_data::prepare::source_hash(&dir, &Default::default()).map_err(|e| bad(e.to_string()))?;
        let path =
            root.cache_dir().join("thumbs").join(format!("{}-{hash:016x}.png", crate::paths::file_stem(&q.shape)));
        if let Ok(bytes) = std::fs::read(&path) {
            return Ok(bytes);
        }
        let shape = neuform_data::partnet::read_shape(&dir).map_err(|e| bad(e.to_string()))?;
        let mut scene = neuform_geometry::render::Scene::default();
        scene.add_mesh_by_part(&shape.mesh());
        let view = neuform_geometry::render::View::SHEET[0];
        let img = neuform_geometry::render::render_view(&scene, view, 160);
        std::fs::create_dir_all(path.parent().unwrap()).map_err(|e| ApiError::internal(e.to_string()))?;
        neuform_geometry::render::write_png(&path, &img).map_err(|e| ApiError::internal(e.to_string()))?;
        std::fs::read(&path).map_err(|e| ApiError::internal(e.to_string()))
    })
    .await?;
    Ok(([(header::CONTENT_TYPE, "image/png")], png).into_response())
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ProceduralSpec {
    category: String,
    seed: u64,
}

/// One of the categories the page offers (procedural shapes, imports).
fn check_category(s: &AppState, category: &str) -> Result<(), ApiError> {
    if !s.config.categories.iter().any(|c| c == category) {
        return Err(ApiError::unprocessable(format!(
            "unknown category {category:?}: expected one of {}",
            s.config.categories.join(", ")
        )));
    }
    Ok(())
}

/// Makes (or finds) the procedural shape `<category>-<seed>` in the data folder.
async fn procedural(State(s): Shared, body: Bytes) -> Result<Json<serde_json::Value>, ApiError> {
    let spec: ProceduralSpec = parse(&body)?;
    check_category(&s, &spec.category)?;
    if spec.seed > 1_000_000_000 {
        return Err(ApiError::unprocessable(format!("seed {} is too large (at most 1000000000)", spec.seed)));
    }
    let root = s.root.clone();
    let shape = blocking(move || {
        let name = neuform_data::synth::shape_name(&spec.category, spec.seed);
        if !root.path().join(&name).join("meta.json").is_file() {
            neuform_data::synth::synth_shape(&spec.category, spec.seed, root.path(), 160)
                .map_err(|e| ApiError::unprocessable(e.to_string()))?;
        }
        Ok(name)
    })
    .await?;
    Ok(Json(serde_json::json!({ "shape": shape })))
}

/// The mesh formats the page imports: those that carry parts in one file
/// (a glTF's buffers in other files could not come with an upload).
pub const IMPORT_FORMATS: [&str; 3] = ["glb", "obj", "ply"];

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct ImportQuery {
    /// The uploaded file's name: its extension gives the format, its stem the shape's name.
    file: String,
    category: String,
}

/// Imports an uploaded part-segmented mesh (the body) into the data folder
/// as a new shape folder named after the file (`neuform data import`'s
/// rules), and answers its name and what its parts were named.
async fn import(
    State(s): Shared,
    Query(q): Query<ImportQuery>,
    body: axum::body::Body,
) -> Result<Json<serde_json::Value>, ApiError> {
    let ext = std::path::Path::new(&q.file).extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
    if !IMPORT_FORMATS.contains(&ext.as_str()) {
        return Err(ApiError::unprocessable(format!(
            "{:?} is not a mesh file the Studio imports: {} (with parts as objects, groups, nodes or a face property `part`)",
            q.file,
            IMPORT_FORMATS.join(", ")
        )));
    }
    check_category(&s, &q.category)?;
    let limit = s.config.import_limit_mib.saturating_mul(1 << 20);
    let bytes = axum::body::to_bytes(body, limit).await.map_err(|_| ApiError {
        status: StatusCode::PAYLOAD_TOO_LARGE,
        code: "too_large",
        message: format!(
            "{:?} is larger than the Studio's import limit of {} MiB (neuform studio --import-limit-mib)",
            q.file, s.config.import_limit_mib
        ),
    })?;
    let root = s.root.clone();
    let answer = blocking(move || {
        let stem =
            std::path::Path::new(&q.file).file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        let mut base: String = crate::paths::file_stem(&stem).chars().take(48).collect();
        if base.trim_matches('_').is_empty() {
            base = "imported".into();
        }
        let name = (1..)
            .map(|k| if k == 1 { base.clone() } else { format!("{base}-{k}") })
            .find(|n| !root.path().join(n).exists())
            .expect("a free name");
        // The upload keeps its name in a private folder, so that errors name the user's file.
        let internal = |e: std::io::Error| ApiError::internal(format!("cannot keep the upload: {e}"));
        let tmp = tempfile::Builder::new().prefix(".import-").tempdir_in(root.cache_dir()).map_err(internal)?;
        let file = tmp.path().join(format!("{base}.{ext}"));
        std::fs::write(&file, &bytes).map_err(internal)?;
        let options = neuform_data::import::ImportOptions::new(&q.category);
        let report = neuform_data::import::import_shape(&file, &root.path().join(&name), &options).map_err(|e| {
            let message = e.to_string().replace(&format!("{}/", tmp.path().display()), "");
            ApiError::unprocessable(message.replace(&format!("{base}.{ext}"), &q.file))
        })?;
        Ok(serde_json::json!({ "shape": name, "parts": report.parts }))
    })
    .await?;
    Ok(Json(answer))
}

async fn open(State(s): Shared, body: Bytes) -> Result<Json<ShapeInfo>, ApiError> {
    let q: ShapeQuery = parse(&body)?;
    s.root.shape_dir(&q.shape)?;
    Ok(Json(s.engine.open(q.shape).await?))
}

async fn jobs(State(s): Shared) -> Json<serde_json::Value> {
    let jobs = s.engine.jobs.lock().unwrap().clone();
    Json(serde_json::json!({ "jobs": jobs, "pending": s.engine.pending.load(std::sync::atomic::Ordering::Relaxed) }))
}

/// Cancels its request when dropped before `done`: the client went away
/// (axum drops the handler's future), so nobody waits for the mesh.
struct CancelOnDrop {
    cancel: Cancel,
    done: bool,
}

impl Drop for CancelOnDrop {
    fn drop(&mut self) {
        if !self.done {
            self.cancel.cancel();
        }
    }
}

async fn extract(State(s): Shared, body: Bytes) -> Result<Response, ApiError> {
    let spec: ExtractSpec = parse(&body)?;
    check_composition(&s, &spec.composition)?;
    let cancel = Cancel::default();
    if let Some(channel) = &spec.channel {
        if channel.len() > 64 {
            return Err(ApiError::unprocessable("channel names are at most 64 characters".into()));
        }
        let mut channels = s.channels.lock().unwrap();
        if let Some(old) = channels.insert(channel.clone(), cancel.clone()) {
            old.cancel();
        }
    }
    let mut guard = CancelOnDrop { cancel: cancel.clone(), done: false };
    let result = s.engine.extract(spec.clone(), cancel.clone()).await;
    guard.done = true;
    if let Some(channel) = &spec.channel {
        let mut channels = s.channels.lock().unwrap();
        if channels.get(channel).is_some_and(|c| Arc::ptr_eq(&c.0, &cancel.0)) {
            channels.remove(channel);
        }
    }
    let payload = result?;
    let mut response = payload.to_bytes().into_response();
    response.headers_mut().insert(header::CONTENT_TYPE, HeaderValue::from_static("application/octet-stream"));
    Ok(response)
}

async fn save(State(s): Shared, body: Bytes) -> Result<Json<serde_json::Value>, ApiError> {
    let spec: SaveSpec = parse(&body)?;
    check_composition(&s, &spec.composition)?;
    crate::paths::check_name(&spec.name)?;
    let files = s.engine.save(spec).await?;
    Ok(Json(serde_json::json!({ "files": files })))
}

/// Shapes inside the data folder, and bounds on the lists' lengths (each
/// edit is checked for NaN, zero or absurd scales by the edit module).
fn check_composition(s: &AppState, c: &CompositionSpec) -> Result<(), ApiError> {
    for shape in c.shapes() {
        s.root.shape_dir(shape)?;
    }
    if c.edits.len() > 1000 || c.swaps.len() > 16 {
        return Err(ApiError::unprocessable(format!(
            "{} edits and {} swaps: at most 1000 and 16",
            c.edits.len(),
            c.swaps.len()
        )));
    }
    Ok(())
}

#[derive(Deserialize)]
struct FileQuery {
    path: String,
}

/// A file of the data folder, as a download.
async fn file(State(s): Shared, Query(q): Query<FileQuery>) -> Result<Response, ApiError> {
    let path = s.root.resolve(&q.path)?;
    if !path.is_file() {
        return Err(ApiError::not_found(format!("{:?} is not a file", q.path)));
    }
    let bytes = tokio::fs::read(&path).await.map_err(|e| ApiError::internal(e.to_string()))?;
    let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let safe: String =
        name.chars().map(|c| if c.is_ascii_alphanumeric() || "-_.".contains(c) { c } else { '_' }).collect();
    let disposition = HeaderValue::from_str(&format!("attachment; filename=\"{safe}\"")).expect("a header-safe name");
    Ok((
        [
            (header::CONTENT_TYPE, HeaderValue::from_static(crate::assets::mime(&name))),
            (header::CONTENT_DISPOSITION, disposition),
        ],
        bytes,
    )
        .into_response())
}

async fn blocking<T: Send + 'static>(f: impl FnOnce() -> Result<T, ApiError> + Send + 'static) -> Result<T, ApiError> {
    tokio::task::spawn_blocking(f).await.map_err(|e| ApiError::internal(format!("the task failed: {e}")))?
}
