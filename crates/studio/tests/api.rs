//! Every endpoint of the Studio's API, in process (tower's `oneshot` on the
//! router), with the shipped chair model, procedural chairs made through the
//! API and a few overfitting steps.

use axum::body::Body;
use axum::http::{Request, StatusCode};
use axum::Router;
use http_body_util::BodyExt;
use neuform_studio::{app, StudioOptions};
use serde_json::{json, Value};
use std::path::Path;
use std::time::{Duration, Instant};
use tower::ServiceExt;

fn options(data: &Path) -> StudioOptions {
    StudioOptions {
        data: data.to_path_buf(),
        cache: None,
        models: neuform_studio::engine::Models::PerCategory {
            folder: Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models"),
            fallback: "chair".into(),
        },
        host: "127.0.0.1".parse().unwrap(),
        port: 0,
        overfit_steps: 6,
        preview_resolution: 24,
        refined_resolution: 32,
        threads: 1,
        import_limit_mib: 1,
        method: neuform_method::MethodOverrides::default(),
        latent_steps: 0,
    }
}

async fn call(app: &Router, method: &str, uri: &str, body: Option<Vec<u8>>) -> (StatusCode, Vec<u8>) {
    let request = Request::builder()
        .method(method)
        .uri(uri)
        .header("content-type", "application/json")
        .body(body.map(Body::from).unwrap_or_else(Body::empty))
        .unwrap();
    let response = app.clone().oneshot(request).await.unwrap();
    let status = response.status();
    (status, response.into_body().collect().await.unwrap().to_bytes().to_vec())
}

async fn get(app: &Router, uri: &str) -> (StatusCode, Vec<u8>) {
    call(app, "GET", uri, None).await
}

async fn post(app: &Router, uri: &str, body: Value) -> (StatusCode, Vec<u8>) {
    call(app, "POST", uri, Some(serde_json::to_vec(&body).unwrap())).await
}

fn json_of(bytes: &[u8]) -> Value {
    serde_json::from_slice(bytes).unwrap_or_else(|e| panic!("{e}: {}", String::from_utf8_lossy(bytes)))
}

/// The error message of a 4xx, checked to be the API's JSON form.
fn error_of(status: StatusCode, bytes: &[u8], want: u16) -> String {
    assert_eq!(status.as_u16(), want, "{}", String::from_utf8_lossy(bytes));
    json_of(bytes)["error"].as_str().expect("an error message").to_string()
}

/// The header of a mesh answer (`NFM1`, length, JSON, arrays), checked against the arrays' sizes.
fn mesh_header(bytes: &[u8]) -> Value {
    assert_eq!(&bytes[..4], b"NFM1", "{}", String::from_utf8_lossy(&bytes[..bytes.len().min(300)]));
    let n = u32::from_le_bytes(bytes[4..8].try_into().unwrap()) as usize;
    let h = json_of(&bytes[8..8 + n]);
    let (nv, nf) = (h["vertices"].as_u64().unwrap() as usize, h["faces"].as_u64().unwrap() as usize);
    assert!(nf > 100, "{h}");
    assert_eq!(bytes.len(), 8 + n + nv * 20 + nf * 12);
    // Every face index names a vertex.
    let faces = &bytes[8 + n + nv * 20..];
    assert!(faces.chunks_exact(4).all(|c| (u32::from_le_bytes(c.try_into().unwrap()) as usize) < nv));
    h
}

fn extract(shape: &str, edits: Value, variant: &str, resolution: usize) -> Value {
    json!({ "composition": { "recipient": shape, "edit": edits }, "variant": variant, "resolution": resolution })
}

async fn wait_overfitted(app: &Router, shape: &str) {
    let start = Instant::now();
    loop {
        let (_, b) = get(app, "/api/jobs").await;
        let jobs = json_of(&b);
        match jobs["jobs"][shape]["state"].as_str() {
            Some("done") => return,
            Some("failed") => panic!("{jobs}"),
            _ => {}
        }
        assert!(start.elapsed() < Duration::from_secs(300), "{jobs}");
        tokio::time::sleep(Duration::from_millis(200)).await;
    }
}

/// The tests of this binary run one at a time: resident memory is the
/// process's, and the burst test's check that it stays flat would otherwise
/// count the other test's allocations (CI failed on that once: +74 MiB).
static ONE_AT_A_TIME: tokio::sync::Mutex<()> = tokio::sync::Mutex::const_new(());

fn rss_kib() -> u64 {
    let s = std::fs::read_to_string("/proc/self/status").unwrap();
    s.lines().find(|l| l.starts_with("VmRSS:")).and_then(|l| l.split_whitespace().nth(1)).unwrap().parse().unwrap()
}

/// A Studio over a fresh data folder (with `secret.txt` beside it, which
/// must never be served) holding the procedural chairs of `seeds`. Keep
/// `tmp` bound (`tmp: _tmp`): dropping it deletes the folder.
struct Studio {
    tmp: tempfile::TempDir,
    data: std::path::PathBuf,
    app: Router,
}

async fn studio(seeds: &[u64]) -> Studio {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    std::fs::create_dir_all(&data).unwrap();
    std::fs::write(tmp.path().join("secret.txt"), "not yours").unwrap();
    let app = app(&options(&data)).unwrap();
    for &seed in seeds {
        let (s, b) = post(&app, "/api/procedural", json!({ "category": "chair", "seed": seed })).await;
        assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    }
    Studio { tmp, data, app }
}

/// Opens `shape` and waits for its overfitting; its parts as `open` gives them.
async fn opened(app: &Router, shape: &str) -> Value {
    let (s, b) = post(app, "/api/open", json!({ "shape": shape })).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    wait_overfitted(app, shape).await;
    json_of(&b)
}

fn longer_legs() -> Value {
    json!([{ "parts": ["leg"], "scale": [1.0, 1.4, 1.0], "pivot": "top" }])
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_page_its_libraries_and_config_are_served_and_nothing_outside() {
    let _alone = ONE_AT_A_TIME.lock().await;
    let Studio { app, tmp: _tmp, .. } = studio(&[]).await;
    let (s, page) = get(&app, "/").await;
    assert_eq!(s, StatusCode::OK);
    assert!(String::from_utf8_lossy(&page).contains("importmap"));
    assert_eq!(get(&app, "/vendor/three/build/three.module.js").await.0, StatusCode::OK);
    assert_eq!(get(&app, "/vendor/three/examples/jsm/controls/TransformControls.js").await.0, StatusCode::OK);
    assert_eq!(get(&app, "/../../secret.txt").await.0, StatusCode::NOT_FOUND);
    let (s, b) = get(&app, "/api/config").await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(json_of(&b)["refined_resolution"], 32);
    assert_eq!(json_of(&get(&app, "/api/shapes").await.1), json!([]));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn procedural_shapes_are_made_listed_and_pictured_and_bad_requests_refused() {
    let _alone = ONE_AT_A_TIME.lock().await;
    let Studio { app, tmp: _tmp, .. } = studio(&[]).await;
    let (s, b) = post(&app, "/api/procedural", json!({ "category": "chair", "seed": 3 })).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    assert_eq!(json_of(&b)["shape"], "chair-000003");
    let (s, b) = post(&app, "/api/procedural", json!({ "category": "chair", "seed": 23 })).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let (s, b) = post(&app, "/api/procedural", json!({ "category": "spaceship", "seed": 1 })).await;
    assert!(error_of(s, &b, 422).contains("spaceship"));
    let (s, b) = post(&app, "/api/procedural", json!({ "category": "chair", "seed": 1u64 << 40 })).await;
    assert!(error_of(s, &b, 422).contains("too large"));
    let (s, b) = call(&app, "POST", "/api/procedural", Some(b"{not json".to_vec())).await;
    assert!(error_of(s, &b, 400).contains("invalid request"));
    let (s, b) = post(&app, "/api/procedural", json!({ "category": "chair", "seed": 1, "colour": "red" })).await;
    assert!(error_of(s, &b, 400).contains("colour"));
    let (s, _) = call(&app, "POST", "/api/procedural", Some(vec![b' '; neuform_studio::api::BODY_LIMIT + 1])).await;
    assert_eq!(s, StatusCode::PAYLOAD_TOO_LARGE);
    let shapes = json_of(&get(&app, "/api/shapes").await.1);
    assert_eq!(shapes.as_array().unwrap().len(), 2, "{shapes}");
    assert_eq!(shapes[0]["category"], "chair");
    let (s, png) = get(&app, "/api/thumbnail?shape=chair-000003").await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(&png[1..4], b"PNG");
    assert_eq!(get(&app, "/api/thumbnail?shape=..%2Fsecret.txt").await.0, StatusCode::FORBIDDEN);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn opening_refuses_paths_out_of_the_data_folder_and_reports_the_parts() {
    let _alone = ONE_AT_A_TIME.lock().await;
    let Studio { data, app, tmp: _tmp } = studio(&[3]).await;
    for (shape, code) in [
        ("../secret.txt", 403),
        ("/etc", 403),
        ("chair-000003/../../secret.txt", 403),
        ("nothing-here", 404),
        (".neuform-studio", 404),
    ] {
        let (s, b) = post(&app, "/api/open", json!({ "shape": shape })).await;
        error_of(s, &b, code);
    }
    let (s, b) = post(&app, "/api/open", json!({ "shape": "chair-000003" })).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let info = json_of(&b);
    let names: Vec<&str> = info["parts"].as_array().unwrap().iter().map(|p| p["name"].as_str().unwrap()).collect();
    assert!(names.contains(&"leg") && names.contains(&"chair_back"), "{names:?}");
    let leg = names.iter().position(|n| *n == "leg").unwrap();
    assert!(info["parts"][leg]["partner"].is_u64(), "a leg has a mirror partner: {info}");
    // A shape that breaks after it was listed: a clear 4xx, and the server goes on.
    post(&app, "/api/procedural", json!({ "category": "chair", "seed": 5 })).await;
    std::fs::remove_dir_all(data.join("chair-000005/objs")).unwrap();
    let (s, b) = post(&app, "/api/open", json!({ "shape": "chair-000005" })).await;
    assert!(s.is_client_error(), "{s}");
    assert!(!error_of(s, &b, s.as_u16()).is_empty());
    wait_overfitted(&app, "chair-000003").await;
    let (s, _) = post(&app, "/api/extract", extract("chair-000003", json!([]), "neuform", 24)).await;
    assert_eq!(s, StatusCode::OK);
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn every_view_extracts_and_an_edit_changes_the_mesh_and_its_parts() {
    let _alone = ONE_AT_A_TIME.lock().await;
    let Studio { app, tmp: _tmp, .. } = studio(&[3]).await;
    let (s, b) = post(&app, "/api/open", json!({ "shape": "chair-000003" })).await;
    assert_eq!(s, StatusCode::OK);
    let info = json_of(&b);
    // While overfitting runs, the generalizable view works.
    let (s, b) = post(&app, "/api/extract", extract("chair-000003", json!([]), "generalizable", 24)).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(mesh_header(&b)["variant"], "generalizable");
    wait_overfitted(&app, "chair-000003").await;
    let mut before = None;
    for variant in ["neuform", "overfitted", "generalizable"] {
        let (s, b) = post(&app, "/api/extract", extract("chair-000003", json!([]), variant, 24)).await;
        assert_eq!(s, StatusCode::OK, "{variant}: {}", String::from_utf8_lossy(&b));
        assert_eq!(mesh_header(&b)["fitted"], true);
        if variant == "neuform" {
            before = Some(b);
        }
    }
    let mut preview = extract("chair-000003", json!([]), "neuform", 24);
    preview["preview"] = json!(true);
    let (s, b) = post(&app, "/api/extract", preview).await;
    assert_eq!(s, StatusCode::OK);
    mesh_header(&b);
    let leg = info["parts"].as_array().unwrap().iter().position(|p| p["name"] == "leg").unwrap();
    let (s, b) = post(&app, "/api/extract", extract("chair-000003", longer_legs(), "neuform", 24)).await;
    assert_eq!(s, StatusCode::OK);
    let h = mesh_header(&b);
    assert_ne!(Some(&b), before.as_ref());
    assert_eq!(h["parts"][leg]["changed"], true);
    let leg_height = |h: &Value| h["parts"][leg]["size"][1].as_f64().unwrap();
    assert!((leg_height(&h) - 1.4 * leg_height(&info)).abs() < 1e-6);
}

/// lambda at each vertex of a mesh answer.
fn vertex_lambda(bytes: &[u8]) -> Vec<f32> {
    let n = u32::from_le_bytes(bytes[4..8].try_into().unwrap()) as usize;
    let nv = mesh_header(bytes)["vertices"].as_u64().unwrap() as usize;
    let start = 8 + n + nv * 12;
    bytes[start..start + nv * 4].chunks_exact(4).map(|c| f32::from_le_bytes(c.try_into().unwrap())).collect()
}

/// `--policy changed` (and `--joint-threshold`) reach the engine: with no
/// edit no joint is handed to the generalizable network, after one the
/// edited legs' joints are; the default policy blends every joint.
#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn the_policy_option_decides_which_joints_blend() {
    let _alone = ONE_AT_A_TIME.lock().await;
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    std::fs::create_dir_all(&data).unwrap();
    let method = neuform_method::MethodOverrides {
        policy: Some(neuform_method::Policy::Changed),
        joint_threshold: Some(2.0),
        ..Default::default()
    };
    let changed = StudioOptions { method, ..options(&data) };
    let server = app(&changed).unwrap();
    let (s, _) = post(&server, "/api/procedural", json!({ "category": "chair", "seed": 3 })).await;
    assert_eq!(s, StatusCode::OK);
    opened(&server, "chair-000003").await;
    let lambda = |b: &[u8]| vertex_lambda(b).into_iter().fold(0.0f32, f32::max);
    let (s, b) = post(&server, "/api/extract", extract("chair-000003", json!([]), "neuform", 24)).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(lambda(&b), 0.0, "no edit, no changed joint");
    let (s, b) = post(&server, "/api/extract", extract("chair-000003", longer_legs(), "neuform", 24)).await;
    assert_eq!(s, StatusCode::OK);
    assert!(lambda(&b) > 0.5, "the stretched legs' joints blend: max lambda {}", lambda(&b));
    drop(server);
    let server = app(&options(&data)).unwrap();
    // Overfitted again (other options, another cache entry), and waited
    // for: a process that exits while libtorch runs on another thread may
    // crash in libtorch's teardown.
    opened(&server, "chair-000003").await;
    let (s, b) = post(&server, "/api/extract", extract("chair-000003", json!([]), "neuform", 24)).await;
    assert_eq!(s, StatusCode::OK);
    assert!(lambda(&b) > 0.5, "policy all blends every joint: max lambda {}", lambda(&b));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn bad_edits_and_requests_are_refused_with_a_message() {
    let _alone = ONE_AT_A_TIME.lock().await;
    let Studio { app, tmp: _tmp, .. } = studio(&[3]).await;
    opened(&app, "chair-000003").await;
    for (edits, want) in [
        (json!([{ "parts": ["wing"], "translate": [0.1, 0, 0] }]), "wing"),
        (json!([{ "parts": [99], "translate": [0.1, 0, 0] }]), "99"),
        (json!([{ "parts": [1], "scale": [0, 1, 1] }]), "greater than 0"),
        (json!([{ "parts": [1], "scale": [1e9, 1, 1] }]), "absurd"),
        (json!([{ "parts": [1], "rotate": { "axis": [0, 0, 0], "degrees": 10 } }]), "axis"),
        (json!([{ "parts": [1] }]), "nothing to do"),
    ] {
        let (s, b) = post(&app, "/api/extract", extract("chair-000003", edits, "neuform", 24)).await;
        assert!(error_of(s, &b, 422).contains(want), "{want}: {}", String::from_utf8_lossy(&b));
    }
    let (s, b) = call(&app, "POST", "/api/extract", Some(br#"{"composition":{"recipient":"chair-000003","edit":[{"parts":[1],"translate":[NaN,0,0]}]},"variant":"neuform","resolution":24}"#.to_vec())).await;
    error_of(s, &b, 400);
    let (s, b) = post(&app, "/api/extract", extract("chair-000003", json!([]), "sideways", 24)).await;
    assert!(error_of(s, &b, 422).contains("sideways"));
    let (s, b) = post(&app, "/api/extract", extract("chair-000003", json!([]), "neuform", 2)).await;
    assert!(error_of(s, &b, 422).contains("resolution"));
    let (s, b) = post(&app, "/api/extract", extract("../secret.txt", json!([]), "neuform", 24)).await;
    error_of(s, &b, 403);
    // An edit that sends a part far away is refused before any grid is made
    // (a move of 1e12 asked for 25 GB and aborted the server).
    for far in [
        json!({ "parts": [0], "translate": [1e12, 0.0, 0.0] }),
        json!({ "parts": [0], "scale": [1000.0, 1000.0, 1000.0] }),
    ] {
        let (s, b) = post(&app, "/api/extract", extract("chair-000003", json!([far]), "neuform", 24)).await;
        assert!(error_of(s, &b, 422).contains("would reach"), "{far}");
    }
    let many: Vec<Value> = (0..120).map(|_| json!({ "parts": [0], "scale": [1.2, 1.2, 1.2] })).collect();
    let (s, b) = post(&app, "/api/extract", extract("chair-000003", json!(many), "neuform", 24)).await;
    assert!(error_of(s, &b, 422).contains("would reach"));
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_mix_marks_the_donors_parts_and_refuses_parts_the_donor_lacks() {
    let _alone = ONE_AT_A_TIME.lock().await;
    let Studio { app, tmp: _tmp, .. } = studio(&[3, 23]).await;
    opened(&app, "chair-000003").await;
    opened(&app, "chair-000023").await;
    let mix = |parts: Value| json!({ "composition": { "recipient": "chair-000003", "swap": [{ "donor": "chair-000023", "parts": parts, "replace": ["chair_back"] }], "edit": longer_legs() }, "variant": "neuform", "resolution": 24 });
    let (s, b) = post(&app, "/api/extract", mix(json!(["chair_back"]))).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let h = mesh_header(&b);
    let donor_parts: Vec<&Value> =
        h["parts"].as_array().unwrap().iter().filter(|p| p["source"][0] == "chair-000023").collect();
    assert_eq!(donor_parts.len(), 1);
    assert_eq!(donor_parts[0]["name"], "chair_back");
    assert_eq!(donor_parts[0]["from"], json!({ "shape": 1, "part": donor_parts[0]["source"][1] }));
    let (s, b) = post(&app, "/api/extract", mix(json!(["propeller"]))).await;
    assert!(error_of(s, &b, 422).contains("propeller"));
    // Each shape gets its category's shipped model; a mix across models is refused.
    let (s, b) = post(&app, "/api/procedural", json!({ "category": "lamp", "seed": 0 })).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let lamp = opened(&app, "lamp-000000").await;
    assert!(lamp["model"].as_str().unwrap().ends_with("models/lamp"), "{lamp}");
    let chair = json_of(&post(&app, "/api/open", json!({ "shape": "chair-000003" })).await.1);
    assert!(chair["model"].as_str().unwrap().ends_with("models/chair"), "{chair}");
    // Each with its own model's method.toml (the lamp model's: the chair model's options, and mining).
    let chair_method = json!({ "joint_threshold": 1.0, "policy": "narrowed", "kept_ends": 0.0, "mined_points": 0 });
    assert_eq!(chair["method"], chair_method, "{chair}");
    let lamp_method = json!({ "joint_threshold": 1.0, "policy": "narrowed", "kept_ends": 0.0, "mined_points": 256 });
    assert_eq!(lamp["method"], lamp_method, "{lamp}");
    let (s, b) = post(&app, "/api/extract", extract("lamp-000000", json!([]), "neuform", 24)).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let across = json!({ "composition": { "recipient": "chair-000003", "swap": [{ "donor": "lamp-000000", "parts": ["lamp_unit"], "replace": ["chair_back"] }] }, "variant": "generalizable", "resolution": 24 });
    let (s, b) = post(&app, "/api/extract", across).await;
    let message = error_of(s, &b, 422);
    assert!(message.contains("lamp-000000") && message.contains("one model"), "{message}");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_save_writes_what_the_cli_reads_and_refuses_bad_names_and_links_out() {
    let _alone = ONE_AT_A_TIME.lock().await;
    let Studio { tmp, data, app } = studio(&[3, 23]).await;
    opened(&app, "chair-000003").await;
    opened(&app, "chair-000023").await;
    let save = |name: &str| json!({ "composition": { "recipient": "chair-000003", "edit": longer_legs(), "swap": [{ "donor": "chair-000023", "parts": ["chair_back"], "replace": ["chair_back"] }] }, "variant": "neuform", "name": name });
    let (s, b) = post(&app, "/api/save", save("longer-legs")).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let files: Vec<String> =
        json_of(&b)["files"].as_array().unwrap().iter().map(|f| f.as_str().unwrap().to_string()).collect();
    assert_eq!(
        files,
        ["edit.toml", "mix.toml", "neuform.glb", "neuform.obj"].map(|f| format!("chair-000003/studio/longer-legs/{f}"))
    );
    let edit = neuform_method::EditFile::read(&data.join(&files[0])).unwrap();
    assert_eq!(serde_json::to_value(&edit.edits).unwrap()[0]["scale"], json!([1.0, 1.4, 1.0]));
    let recipe = std::fs::read_to_string(data.join(&files[1])).unwrap();
    assert!(recipe.contains("[[swap]]") && recipe.contains(".safetensors"), "{recipe}");
    let glb = std::fs::read(data.join(&files[2])).unwrap();
    assert_eq!(&glb[..4], b"glTF");
    let (s, b) = get(&app, &format!("/api/file?path={}", files[3])).await;
    assert_eq!(s, StatusCode::OK);
    assert!(String::from_utf8_lossy(&b).starts_with("# ") || String::from_utf8_lossy(&b).contains("\nv "));
    for bad in ["..%2Fsecret.txt", "%2Fetc%2Fpasswd", "chair-000003%2F..%2F..%2Fsecret.txt", "chair-000003"] {
        let (s, b) = get(&app, &format!("/api/file?path={bad}")).await;
        assert!(s.is_client_error(), "{bad}: {s} {}", String::from_utf8_lossy(&b));
        assert!(!String::from_utf8_lossy(&b).contains("not yours"));
    }
    for bad in ["../evil", "a/b", "", "x y"] {
        let (s, b) = post(&app, "/api/save", save(bad)).await;
        assert!(error_of(s, &b, 422).contains("name"), "{bad}");
    }
    assert!(!tmp.path().join("evil").exists());
    // Saving again under a name replaces the save whole: another variant's
    // meshes do not stay beside the new ones.
    let mut other = save("longer-legs");
    other["variant"] = json!("overfitted");
    let (s, b) = post(&app, "/api/save", other).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let mut kept: Vec<String> = std::fs::read_dir(data.join("chair-000003/studio/longer-legs"))
        .unwrap()
        .flatten()
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    kept.sort();
    assert_eq!(kept, ["edit.toml", "mix.toml", "overfitted.glb", "overfitted.obj"]);
    // A `studio` folder linked out of the data folder is not written through.
    let outside = tmp.path().join("outside");
    std::fs::create_dir_all(&outside).unwrap();
    std::os::unix::fs::symlink(&outside, data.join("chair-000023/studio")).unwrap();
    let mut linked = save("linked");
    linked["composition"] = json!({ "recipient": "chair-000023", "edit": [] });
    let (s, b) = post(&app, "/api/save", linked).await;
    assert!(error_of(s, &b, 403).contains("not a path inside the data folder"));
    assert_eq!(std::fs::read_dir(&outside).unwrap().count(), 0, "nothing written outside");
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn a_newer_request_cancels_a_stale_one_and_a_burst_leaves_the_server_responsive() {
    let _alone = ONE_AT_A_TIME.lock().await;
    let Studio { app, tmp: _tmp, .. } = studio(&[3]).await;
    opened(&app, "chair-000003").await;
    let on_channel = |resolution: usize, dx: f64| {
        let mut r =
            extract("chair-000003", json!([{ "parts": [0], "translate": [dx, 0.0, 0.0] }]), "neuform", resolution);
        r["channel"] = json!("view");
        r
    };

    // A slow request, then a newer one on its channel: the first is dropped.
    let slow = tokio::spawn({
        let app = app.clone();
        let body = on_channel(160, 0.01);
        async move { post(&app, "/api/extract", body).await }
    });
    // The newer request is sent once the engine holds the slow one (not
    // after a fixed sleep, which a loaded machine can outlast).
    let t = Instant::now();
    while json_of(&get(&app, "/api/jobs").await.1)["pending"] == 0 {
        assert!(!slow.is_finished(), "the slow request was answered before a newer one could replace it");
        assert!(t.elapsed() < Duration::from_secs(60), "the slow request never reached the engine");
        tokio::time::sleep(Duration::from_millis(10)).await;
    }
    let (s, b) = post(&app, "/api/extract", on_channel(24, 0.02)).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let (s, b) = slow.await.unwrap();
    assert_eq!(error_of(s, &b, 409), "a newer request of this channel replaced this one");

    // A burst of 100 edits on one channel, as fast as they come: the last
    // one is answered with a mesh, the server answers other requests in the
    // meantime, nothing is left queued, and memory stays flat from one burst to the next.
    let mut rss = Vec::new();
    for round in 0..2 {
        let mut tasks = Vec::new();
        let burst = Instant::now();
        for k in 0..100 {
            let app = app.clone();
            let body = on_channel(24, 0.001 * k as f64);
            tasks.push(tokio::spawn(async move { post(&app, "/api/extract", body).await }));
            tokio::task::yield_now().await;
        }
        let t = Instant::now();
        let (s, _) = get(&app, "/api/jobs").await;
        assert_eq!(s, StatusCode::OK);
        let answered_in = t.elapsed();
        let mut ok = 0;
        for task in tasks {
            let (s, b) = task.await.unwrap();
            match s.as_u16() {
                200 => ok += 1,
                409 => {}
                other => panic!("{other}: {}", String::from_utf8_lossy(&b)),
            }
        }
        assert!(ok >= 1, "round {round}: no request was answered with a mesh");
        // A server blocked behind the burst answers only when the burst is
        // done; one that is not answers well before, however loaded the
        // machine (the bound scales with the burst, with 3 s for a fast one).
        let whole_burst = burst.elapsed();
        assert!(
            answered_in < Duration::from_secs(3).max(whole_burst / 2),
            "the server stalled during a burst: {answered_in:?} of a {whole_burst:?} burst"
        );
        // The engine counts a request done just after answering it.
        let t = Instant::now();
        while json_of(&get(&app, "/api/jobs").await.1)["pending"] != 0 {
            assert!(t.elapsed() < Duration::from_secs(60), "requests left queued after the burst");
            tokio::time::sleep(Duration::from_millis(20)).await;
        }
        rss.push(rss_kib());
    }
    assert!(rss[1] < rss[0] + 64 * 1024, "resident memory grew from {} KiB to {} KiB over a burst", rss[0], rss[1]);
}

/// A chair of boxes as a designer's OBJ: one group per part, named as a modeller would.
fn designer_obj() -> Vec<u8> {
    use neuform_geometry::{mesh::TriMesh, DVec3};
    let mut m = TriMesh::axis_aligned_box(DVec3::new(-0.25, 0.40, -0.25), DVec3::new(0.25, 0.45, 0.25), 0);
    m.append(&TriMesh::axis_aligned_box(DVec3::new(-0.25, 0.45, -0.25), DVec3::new(0.25, 0.95, -0.2), 1));
    for (k, (x, z)) in [(-0.2, -0.2), (0.2, -0.2), (-0.2, 0.2), (0.2, 0.2)].into_iter().enumerate() {
        let (lo, hi) = (DVec3::new(x - 0.03, 0.0, z - 0.03), DVec3::new(x + 0.03, 0.4, z + 0.03));
        m.append(&TriMesh::axis_aligned_box(lo, hi, 2 + k as u32));
    }
    let mut text = String::from_utf8(neuform_geometry::io::obj_to_bytes(&m)).unwrap();
    for (k, name) in ["Seat", "Backrest", "Leg.001", "Leg.002", "Leg.003", "Leg.004"].iter().enumerate() {
        text = text.replace(&format!("g part_{k}\n"), &format!("g {name}\n"));
    }
    text.into_bytes()
}

#[tokio::test(flavor = "multi_thread", worker_threads = 2)]
async fn an_uploaded_mesh_imports_as_a_new_shape_and_bad_uploads_get_a_message() {
    let _alone = ONE_AT_A_TIME.lock().await;
    let Studio { app, tmp: _tmp, .. } = studio(&[]).await;
    let upload = |file: &str, bytes: Vec<u8>| {
        let app = app.clone();
        let uri = format!("/api/import?file={file}&category=chair");
        async move { call(&app, "POST", &uri, Some(bytes)).await }
    };
    let (s, b) = upload("my%20chair.obj", designer_obj()).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let answer = json_of(&b);
    assert_eq!(answer["shape"], "my_chair");
    assert_eq!(answer["parts"][1], json!({ "source": "Backrest", "name": "chair_back" }));
    // The same file again gets a new name; both are in the gallery, and the shape opens.
    let (s, b) = upload("my%20chair.obj", designer_obj()).await;
    assert_eq!(s, StatusCode::OK);
    assert_eq!(json_of(&b)["shape"], "my_chair-2");
    let shapes = json_of(&get(&app, "/api/shapes").await.1);
    assert_eq!(shapes.as_array().unwrap().len(), 2, "{shapes}");
    let (s, b) = post(&app, "/api/open", json!({ "shape": "my_chair" })).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let names: Vec<String> =
        json_of(&b)["parts"].as_array().unwrap().iter().map(|p| p["name"].as_str().unwrap().to_string()).collect();
    assert_eq!(names.iter().filter(|n| *n == "leg").count(), 4, "{names:?}");

    // Refused with a message naming the user's file (not the server's copy of it).
    let (s, b) = upload("notes.txt", b"hello".to_vec()).await;
    assert!(error_of(s, &b, 422).contains("not a mesh file the Studio imports"));
    let (s, b) = upload("broken.glb", b"glTF not really".to_vec()).await;
    let e = error_of(s, &b, 422);
    assert!(e.starts_with("broken.glb: malformed glTF"), "{e}");
    let one_part = String::from_utf8(designer_obj()).unwrap().replace("g Backrest\n", "").replace("g Leg.00", "# ");
    let (s, b) = upload("one.obj", one_part.into_bytes()).await;
    assert!(error_of(s, &b, 422).contains("one part"));
    let (s, b) = upload("huge.obj", vec![b'#'; (1 << 20) + 1]).await;
    assert!(error_of(s, &b, 413).contains("import limit of 1 MiB"));
    let (s, b) = call(&app, "POST", "/api/import?file=a.obj&category=spaceship", Some(designer_obj())).await;
    assert!(error_of(s, &b, 422).contains("spaceship"));
    assert_eq!(json_of(&get(&app, "/api/shapes").await.1).as_array().unwrap().len(), 2, "nothing left by the refusals");

    // Another site's page cannot drive the server: a simple text/plain POST
    // from its origin is refused, and so is a foreign Host (DNS rebinding);
    // the Studio's own page, by any loopback name, is answered.
    let with = |method: &str, uri: &str, headers: &[(&str, &str)], body: Vec<u8>| {
        let mut r = Request::builder().method(method).uri(uri);
        for (k, v) in headers {
            r = r.header(*k, *v);
        }
        let request = r.body(Body::from(body)).unwrap();
        let app = app.clone();
        async move {
            let response = app.oneshot(request).await.unwrap();
            let status = response.status();
            (status, response.into_body().collect().await.unwrap().to_bytes().to_vec())
        }
    };
    let evil = [("host", "127.0.0.1:8080"), ("origin", "http://evil.example"), ("content-type", "text/plain")];
    let (s, b) = with("POST", "/api/import?file=evil.obj&category=chair", &evil, designer_obj()).await;
    assert!(error_of(s, &b, 403).contains("evil.example"));
    let (s, b) = with("GET", "/api/shapes", &[("host", "evil.example:8080")], vec![]).await;
    assert!(error_of(s, &b, 403).contains("loopback"));
    let (s, _) = with("GET", "/api/shapes", &[("host", "localhost:8080")], vec![]).await;
    assert_eq!(s, StatusCode::OK);
    let plain = [("content-type", "text/plain")];
    let body = serde_json::to_vec(&json!({ "category": "chair", "seed": 4 })).unwrap();
    let (s, b) = with("POST", "/api/procedural", &plain, body).await;
    assert!(error_of(s, &b, 415).contains("application/json"));
    let own = [("host", "127.0.0.1:8080"), ("origin", "http://127.0.0.1:8080")];
    let (s, b) = with("POST", "/api/import?file=own.obj&category=chair", &own, designer_obj()).await;
    assert_eq!(s, StatusCode::OK, "{}", String::from_utf8_lossy(&b));
    let shapes = json_of(&get(&app, "/api/shapes").await.1);
    assert_eq!(
        shapes,
        json!([{ "shape": "my_chair", "category": "chair" }, { "shape": "my_chair-2", "category": "chair" }, { "shape": "own", "category": "chair" }])
    );
}
