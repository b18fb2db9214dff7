//! The command line end to end on tiny data it makes itself.

use std::path::Path;
use std::process::Command;

fn neuform(args: &[&str]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_neuform")).args(args).env("RUST_LOG", "info").output().expect("runs");
    (out.status.success(), String::from_utf8_lossy(&out.stdout).into_owned() + &String::from_utf8_lossy(&out.stderr))
}

fn png_size(path: &Path) -> (u32, u32) {
    let bytes = std::fs::read(path).unwrap();
    assert_eq!(&bytes[1..4], b"PNG");
    let w = u32::from_be_bytes(bytes[16..20].try_into().unwrap());
    let h = u32::from_be_bytes(bytes[20..24].try_into().unwrap());
    (w, h)
}

#[test]
fn synth_prepare_show() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("chairs");
    let d = data.to_str().unwrap();
    let (ok, log) = neuform(&["data", "synth", "--category", "chair", "--count", "2", "--seed", "5", "--out", d, "--resolution", "48"]);
    assert!(ok, "{log}");
    assert!(data.join("chair-000005/procedural.json").exists());
    assert!(data.join("chair-000006/objs").is_dir());

    let prepared = tmp.path().join("prepared");
    let p = prepared.to_str().unwrap();
    let (ok, log) = neuform(&["data", "prepare", d, "--out", p]);
    assert!(ok, "{log}");
    assert!(log.contains("2 prepared"), "{log}");
    assert!(prepared.join("chair-000005/samples.safetensors").exists());
    let (ok, log) = neuform(&["data", "prepare", d, "--out", p]);
    assert!(ok && log.contains("2 up to date"), "{log}");

    let png = tmp.path().join("chair.png");
    let (ok, log) = neuform(&["data", "show", &format!("{d}/chair-000005"), "--png", png.to_str().unwrap(), "--size", "64"]);
    assert!(ok, "{log}");
    assert_eq!(png_size(&png), (256, 64), "four views side by side");
    let png2 = tmp.path().join("prepared.png");
    let (ok, log) = neuform(&["data", "show", &format!("{p}/chair-000005"), "--png", png2.to_str().unwrap(), "--size", "64"]);
    assert!(ok && log.contains("prepared procedural"), "{log}");
}

#[test]
fn bad_input_gives_clear_errors() {
    let tmp = tempfile::tempdir().unwrap();
    let d = tmp.path().to_str().unwrap();
    let (ok, log) = neuform(&["data", "synth", "--category", "sofa", "--out", d]);
    assert!(!ok && log.contains("unknown category \"sofa\""), "{log}");
    let (ok, log) = neuform(&["data", "show", &format!("{d}/nothing"), "--png", &format!("{d}/x.png")]);
    assert!(!ok && log.contains("nothing"), "{log}");
    let (ok, log) = neuform(&["data", "prepare", d, "--out", &format!("{d}/out")]);
    assert!(!ok && log.contains("no shape folders"), "{log}");
    let (ok, log) = neuform(&["--help"]);
    assert!(ok && log.contains("neuform data synth"), "{log}");
}
