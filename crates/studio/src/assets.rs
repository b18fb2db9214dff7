//! The page and its vendored libraries, embedded in the binary so that
//! `neuform studio` works from any folder.

use axum::http::{header, StatusCode, Uri};
use axum::response::{IntoResponse, Response};

macro_rules! asset {
    ($path:literal) => {
        ($path, include_bytes!(concat!(env!("CARGO_MANIFEST_DIR"), "/web/", $path)) as &[u8])
    };
}

const ASSETS: &[(&str, &[u8])] = &[
    asset!("index.html"),
    asset!("app.js"),
    asset!("style.css"),
    asset!("vendor/three/build/three.module.js"),
    asset!("vendor/three/build/three.core.js"),
    asset!("vendor/three/examples/jsm/controls/OrbitControls.js"),
    asset!("vendor/three/examples/jsm/controls/TransformControls.js"),
    asset!("vendor/three/LICENSE"),
];

pub fn mime(name: &str) -> &'static str {
    match name.rsplit('.').next().unwrap_or("") {
        "html" => "text/html; charset=utf-8",
        "js" | "mjs" => "text/javascript; charset=utf-8",
        "css" => "text/css; charset=utf-8",
        "png" => "image/png",
        "json" => "application/json",
        "toml" | "obj" | "md" => "text/plain; charset=utf-8",
        "glb" => "model/gltf-binary",
        "ply" => "application/octet-stream",
        _ => "application/octet-stream",
    }
}

pub async fn serve(uri: Uri) -> Response {
    let path = uri.path().trim_start_matches('/');
    let path = if path.is_empty() { "index.html" } else { path };
    match ASSETS.iter().find(|(p, _)| *p == path) {
        Some((p, bytes)) => ([(header::CONTENT_TYPE, mime(p))], *bytes).into_response(),
        None => (StatusCode::NOT_FOUND, format!("no page at /{path}")).into_response(),
    }
}
