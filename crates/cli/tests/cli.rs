//! The command line end to end on tiny data it makes itself.

use std::path::Path;
use std::process::Command;

fn neuform(args: &[&str]) -> (bool, String) {
    neuform_with(args, &[])
}

/// [`neuform`] with extra environment variables.
fn neuform_with(args: &[&str], env: &[(&str, &str)]) -> (bool, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_neuform"))
        .args(args)
        .env("RUST_LOG", "info")
        .envs(env.iter().copied())
        .output()
        .expect("runs");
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
    let (ok, log) = neuform(&[
        "data",
        "synth",
        "--category",
        "chair",
        "--count",
        "2",
        "--seed",
        "5",
        "--out",
        d,
        "--resolution",
        "48",
    ]);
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
    let (ok, log) =
        neuform(&["data", "show", &format!("{d}/chair-000005"), "--png", png.to_str().unwrap(), "--size", "64"]);
    assert!(ok, "{log}");
    assert_eq!(png_size(&png), (256, 64), "four views side by side");
    let png2 = tmp.path().join("prepared.png");
    let (ok, log) =
        neuform(&["data", "show", &format!("{p}/chair-000005"), "--png", png2.to_str().unwrap(), "--size", "64"]);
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
    // A folder whose only shape is broken: skipped with its reason, and the command fails.
    let broken = tmp.path().join("broken").join("shape-0");
    std::fs::create_dir_all(&broken).unwrap();
    std::fs::write(broken.join("meta.json"), r#"{"model_cat": "Chair"}"#).unwrap();
    std::fs::write(broken.join("result.json"), "not json").unwrap();
    let (ok, log) = neuform(&["data", "prepare", &format!("{d}/broken"), "--out", &format!("{d}/broken-out")]);
    assert!(!ok && log.contains("skipped") && log.contains("every one of the 1 shapes was skipped"), "{log}");
    let (ok, log) = neuform(&["--help"]);
    assert!(ok && log.contains("neuform data synth"), "{log}");
}

#[test]
fn train_resume_and_reconstruct_a_tiny_model() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("lamps");
    let prepared = tmp.path().join("prepared");
    let (ok, log) = neuform(&[
        "data",
        "synth",
        "--category",
        "lamp",
        "--count",
        "3",
        "--out",
        data.to_str().unwrap(),
        "--resolution",
        "40",
    ]);
    assert!(ok, "{log}");
    let (ok, log) = neuform(&["data", "prepare", data.to_str().unwrap(), "--out", prepared.to_str().unwrap()]);
    assert!(ok, "{log}");
    let config = tiny_config(tmp.path());
    let model = tmp.path().join("model");
    let args = [
        "train",
        "--data",
        prepared.to_str().unwrap(),
        "--config",
        config.to_str().unwrap(),
        "--out",
        model.to_str().unwrap(),
    ];
    let (ok, log) = neuform(&args);
    assert!(ok, "{log}");
    assert!(log.contains("validation IoU"), "{log}");
    for f in ["model.safetensors", "config.toml", "optimizer.safetensors", "state.json"] {
        assert!(model.join(f).exists(), "{f}");
    }
    // Training again into the same folder without --resume is refused and
    // leaves the checkpoint as it was; --overwrite replaces it.
    let before = std::fs::read(model.join("model.safetensors")).unwrap();
    let (ok, log) = neuform(&args);
    assert!(!ok && log.contains("already holds a checkpoint") && log.contains("--overwrite"), "{log}");
    assert_eq!(std::fs::read(model.join("model.safetensors")).unwrap(), before);
    let mut overwrite = args.to_vec();
    overwrite.push("--overwrite");
    let (ok, log) = neuform(&overwrite);
    assert!(ok, "{log}");
    // Resuming a finished run trains no further and succeeds.
    let mut resume = args.to_vec();
    resume.push("--resume");
    let (ok, log) = neuform(&resume);
    assert!(ok && log.contains("1 epochs"), "{log}");
    // Another config cannot resume this checkpoint.
    let other = tmp.path().join("other.toml");
    std::fs::write(&other, std::fs::read_to_string(&config).unwrap().replace("width = 32", "width = 64")).unwrap();
    let (ok, log) = neuform(&[
        "train",
        "--data",
        prepared.to_str().unwrap(),
        "--config",
        other.to_str().unwrap(),
        "--out",
        model.to_str().unwrap(),
        "--resume",
    ]);
    assert!(!ok && log.contains("differs"), "{log}");

    let shape = std::fs::read_dir(&prepared)
        .unwrap()
        .flatten()
        .map(|e| e.path())
        .find(|p| p.join("samples.safetensors").exists())
        .unwrap();
    let out = tmp.path().join("recon");
    let (ok, log) = neuform(&[
        "reconstruct",
        "--shape",
        shape.to_str().unwrap(),
        "--model",
        model.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
        "--resolution",
        "32",
    ]);
    // A one-epoch tiny model may predict no inside at all; either way the
    // command must end cleanly with a clear message.
    if ok {
        for f in ["reconstruction.obj", "reconstruction.ply", "reconstruction.glb", "reconstruction.png"] {
            assert!(out.join(f).exists(), "{f}");
        }
    } else {
        assert!(log.contains("predicts no inside"), "{log}");
    }
    // A corrupt model is refused with the file named (the previous save's
    // copy, which could stand in for it, damaged too).
    std::fs::write(model.join("model.safetensors"), b"junk").unwrap();
    std::fs::write(model.join("model.safetensors.prev"), b"junk").unwrap();
    let (ok, log) = neuform(&[
        "reconstruct",
        "--shape",
        shape.to_str().unwrap(),
        "--model",
        model.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(!ok && log.contains("model.safetensors"), "{log}");
}

/// Three tiny lamps, prepared, in `dir/prepared`.
fn three_lamps(dir: &Path) -> std::path::PathBuf {
    let data = dir.join("lamps");
    let prepared = dir.join("prepared");
    let synth = ["data", "synth", "--category", "lamp", "--count", "3", "--resolution", "40", "--out"];
    let (ok, log) = neuform(&[&synth[..], &[data.to_str().unwrap()]].concat());
    assert!(ok, "{log}");
    let (ok, log) = neuform(&["data", "prepare", data.to_str().unwrap(), "--out", prepared.to_str().unwrap()]);
    assert!(ok, "{log}");
    prepared
}

#[test]
fn training_killed_again_and_again_resumes_to_the_uninterrupted_weights() {
    let tmp = tempfile::tempdir().unwrap();
    let prepared = three_lamps(tmp.path());
    // A checkpoint after every step: kills land mid-step and mid-save.
    let config = tmp.path().join("every-step.toml");
    let tiny = std::fs::read_to_string(tiny_config(tmp.path())).unwrap();
    std::fs::write(&config, tiny.replace("epochs = 1", "epochs = 4\ncheckpoint_every = 1")).unwrap();
    let train = |out: &Path, extra: &[&str]| {
        let mut c = Command::new(env!("CARGO_BIN_EXE_neuform"));
        c.args(["train", "--data", prepared.to_str().unwrap(), "--config", config.to_str().unwrap()]);
        c.args(["--out", out.to_str().unwrap()]).args(extra).env("OMP_NUM_THREADS", "1");
        c.stdout(std::process::Stdio::null()).stderr(std::process::Stdio::null());
        c
    };
    let whole = tmp.path().join("whole");
    let t = std::time::Instant::now();
    assert!(train(&whole, &[]).status().unwrap().success());
    let run = t.elapsed();
    let state = |dir: &Path| std::fs::read_to_string(dir.join("state.json")).unwrap();
    let step = |s: String| serde_json::from_str::<serde_json::Value>(&s).unwrap()["step"].as_u64().unwrap();

    // --time-limit replaces the config's limit: a tiny one stops after the
    // first step, with a checkpoint; a negative one is refused.
    let limited = tmp.path().join("limited");
    assert!(train(&limited, &["--time-limit", "0.00001"]).status().unwrap().success());
    assert!(
        step(state(&limited)) == 1 && step(state(&whole)) > 1,
        "{} of {}",
        step(state(&limited)),
        step(state(&whole))
    );
    let refused =
        train(&limited, &["--resume", "--time-limit=-1"]).stderr(std::process::Stdio::piped()).output().unwrap();
    assert!(!refused.status.success());
    let why = String::from_utf8_lossy(&refused.stderr);
    assert!(why.contains("--time-limit -1"), "{why}");

    // Killed (SIGKILL) at spread-out moments of the run, resumed each time.
    let killed = tmp.path().join("killed");
    let mut kills = 0;
    for k in 1..=6 {
        let resume = killed.join("state.json").exists();
        let mut child = train(&killed, if resume { &["--resume"] } else { &["--overwrite"] }).spawn().unwrap();
        std::thread::sleep(run.mul_f64(0.12 * k as f64));
        if child.try_wait().unwrap().is_none() {
            child.kill().unwrap();
            kills += 1;
        }
        child.wait().unwrap();
    }
    let resume = killed.join("state.json").exists();
    let log = train(&killed, if resume { &["--resume"] } else { &["--overwrite"] }).output().unwrap();
    assert!(log.status.success());
    assert!(kills >= 3, "only {kills} runs were killed before they finished");
    let read = |dir: &Path| {
        let mut t = tch::Tensor::read_safetensors(dir.join("model.safetensors")).unwrap();
        t.sort_by(|a, b| a.0.cmp(&b.0));
        t
    };
    for ((na, a), (nb, b)) in read(&whole).iter().zip(&read(&killed)) {
        assert_eq!(na, nb);
        assert!(a.equal(b), "{na} differs from the uninterrupted run's after {kills} kills");
    }
    assert_eq!(step(state(&whole)), step(state(&killed)));

    // A checkpoint mixed from two saves (weights its state does not name,
    // here one value changed, and no previous copy) is refused, not resumed.
    let other = read(&killed);
    let _ = other[0].1.get(0).fill_(0.5);
    tch::Tensor::write_safetensors(&other, killed.join("model.safetensors")).unwrap();
    let _ = std::fs::remove_file(killed.join("model.safetensors.prev"));
    let out = train(&killed, &["--resume"]).stderr(std::process::Stdio::piped()).output().unwrap();
    let log = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && log.contains("mixed from two saves"), "{log}");
}

fn tiny_config(dir: &Path) -> std::path::PathBuf {
    let config = dir.join("tiny.toml");
    std::fs::write(
        &config,
        "[model]\nwidth = 32\nencoder_layers = [16, 32]\nmixing_blocks = 1\nquery_blocks = 1\nheads = 4\nffn_ratio = 2\n\
         occupancy_hidden = 32\npositional_w0 = 10.0\nrho = 0.35\nmax_parts = 16\n\n\
         [train]\nepochs = 1\nquery_points = 256\nencoder_points = 64\nvalidation_shapes = 1\nvalidation_points = 500\n",
    )
    .unwrap();
    config
}

/// Chairs 3 and 4 in `dir/chairs`, prepared in `dir/prepared`, and a tiny
/// model trained on them in `dir/model`; returns the model's config file.
fn two_chairs_and_a_tiny_model(dir: &Path) -> std::path::PathBuf {
    let t = |p: &str| dir.join(p).to_str().unwrap().to_string();
    let (ok, log) = neuform(&[
        "data",
        "synth",
        "--category",
        "chair",
        "--count",
        "2",
        "--seed",
        "3",
        "--out",
        &t("chairs"),
        "--resolution",
        "40",
    ]);
    assert!(ok, "{log}");
    let (ok, log) = neuform(&["data", "prepare", &t("chairs"), "--out", &t("prepared")]);
    assert!(ok, "{log}");
    let config = tiny_config(dir);
    let (ok, log) =
        neuform(&["train", "--data", &t("prepared"), "--config", config.to_str().unwrap(), "--out", &t("model")]);
    assert!(ok, "{log}");
    config
}

#[test]
fn overfit_edit_and_mix_with_a_tiny_model_and_refuse_bad_input() {
    let tmp = tempfile::tempdir().unwrap();
    let t = |p: &str| tmp.path().join(p).to_str().unwrap().to_string();
    let config = two_chairs_and_a_tiny_model(tmp.path());
    // A second model of the same config (another seed), to test the hash check.
    let other = config.to_str().unwrap().replace("tiny.toml", "other.toml");
    std::fs::write(&other, std::fs::read_to_string(&config).unwrap() + "seed = 9\n").unwrap();
    let (ok, log) = neuform(&["train", "--data", &t("prepared"), "--config", &other, "--out", &t("other-model")]);
    assert!(ok, "{log}");
    // The second on every point (`--joint-threshold 2`) and to blend with kept
    // ends, the first with the paper's joint regions left out and the uniform stretch.
    for (shape, file, threshold, kept_ends) in
        [("chair-000003", "a.safetensors", "0.5", "0"), ("chair-000004", "b.safetensors", "2", "0.2")]
    {
        let (ok, log) = neuform(&[
            "overfit",
            "--shape",
            &t(&format!("prepared/{shape}")),
            "--model",
            &t("model"),
            "--out",
            &t(file),
            "--steps",
            "8",
            "--joint-threshold",
            threshold,
            "--kept-ends",
            kept_ends,
        ]);
        assert!(ok, "{log}");
        assert!(log.contains("IoU on the training points"), "{log}");
        assert_eq!(log.contains(", 0 joint points left out"), threshold == "2", "{log}");
    }
    std::fs::write(
        tmp.path().join("edit.toml"),
        "[[edit]]\nparts = [\"leg\"]\nscale = [1.0, 1.3, 1.0]\npivot = \"top\"\n",
    )
    .unwrap();
    // `neuform edit` of a.safetensors with the model, `file` and `out` in the test folder.
    let edit_args = |file: &str, out: &str, extra: &[&str]| -> Vec<String> {
        let args =
            ["edit", "--overfit", &t("a.safetensors"), "--edit", &t(file), "--model", &t("model"), "--out", &t(out)]
                .map(String::from);
        args.into_iter().chain(extra.iter().map(|s| s.to_string())).collect()
    };
    let edit_a = |file: &str, out: &str, extra: &[&str]| {
        let args = edit_args(file, out, extra);
        neuform(&args.iter().map(String::as_str).collect::<Vec<_>>())
    };
    let (ok, log) = edit_a("edit.toml", "edit", &["--resolution", "32", "--shape", &t("prepared/chair-000003")]);
    assert!(ok, "{log}");
    for f in [
        "neuform.obj",
        "neuform.ply",
        "neuform.glb",
        "generalizable.obj",
        "overfitted.glb",
        "comparison.png",
        "lambda_surface.png",
        "lambda_slices.png",
        "result.json",
        "edit.toml",
    ] {
        assert!(tmp.path().join("edit").join(f).exists(), "{f}: {log}");
    }
    assert_eq!(png_size(&tmp.path().join("edit/comparison.png")), (3 * 320, 2 * 320), "three columns, two views");
    // Kept ends: `overfit --kept-ends` records them in the file, `edit
    // --kept-ends` blends in their place; the stretched legs' overfitted side
    // shows which was used.
    let overfitted_b = |out: &str, extra: &[&str]| -> Vec<u8> {
        let (b, edit, model, out_dir) = (t("b.safetensors"), t("edit.toml"), t("model"), t(out));
        let mut args = vec!["edit", "--overfit", &b, "--edit", &edit, "--model", &model, "--out", &out_dir];
        args.extend(["--resolution", "32"]);
        args.extend(extra);
        let (ok, log) = neuform(&args);
        assert!(ok, "{log}");
        std::fs::read(tmp.path().join(out).join("overfitted.obj")).unwrap()
    };
    let recorded = overfitted_b("b-recorded", &[]);
    assert_eq!(recorded, overfitted_b("b-given", &["--kept-ends", "0.2"]), "the file's kept ends are 0.2");
    assert_ne!(recorded, overfitted_b("b-uniform", &["--kept-ends", "0"]), "--kept-ends 0 stretches uniformly");
    let (ok, log) = neuform(&[
        "mix",
        "--recipient",
        &t("a.safetensors"),
        "--donor",
        &t("b.safetensors"),
        "--parts",
        "chair_back",
        "--model",
        &t("model"),
        "--out",
        &t("mix"),
        "--resolution",
        "32",
    ]);
    assert!(ok, "{log}");
    assert!(tmp.path().join("mix/neuform.glb").exists() && tmp.path().join("mix/recipe.toml").exists(), "{log}");
    // A mix with edits on top (what the Studio saves): the legs change as well as the back.
    let (ok, log) = neuform(&[
        "mix",
        "--recipe",
        &t("mix/recipe.toml"),
        "--edit",
        &t("edit.toml"),
        "--model",
        &t("model"),
        "--out",
        &t("mix-edit"),
        "--resolution",
        "32",
    ]);
    assert!(ok, "{log}");
    let changed = |dir: &str| -> Vec<String> {
        let r: serde_json::Value =
            serde_json::from_slice(&std::fs::read(tmp.path().join(dir).join("result.json")).unwrap()).unwrap();
        r["changed_parts"].as_array().unwrap().iter().map(|v| v.as_str().unwrap().to_string()).collect()
    };
    let (plain, edited) = (changed("mix"), changed("mix-edit"));
    assert!(
        plain.iter().all(|p| edited.contains(p))
            && edited.iter().filter(|p| p.ends_with(" leg")).count() >= 2
            && !plain.iter().any(|p| p.ends_with(" leg")),
        "{plain:?} -> {edited:?}"
    );

    // Bad input: a clear error before any work, and nothing written.
    for (edit, needle) in [
        ("[[edit]]\nparts = [\"wing\"]\ntranslate = [0.0, 0.1, 0.0]\n", "no part is named \"wing\""),
        ("[[edit]]\nparts = [0]\nscale = [0.0, 1.0, 1.0]\n", "greater than 0"),
        ("[[edit]]\nparts = [0]\ntranslate = [nan, 0.0, 0.0]\n", "not finite"),
        ("[[edit]]\nparts = [99]\ntranslate = [0.0, 0.1, 0.0]\n", "does not exist"),
        ("this is not toml", "not a valid edit file"),
        // Far beyond the shape: its grid would not fit in memory (the process aborted).
        ("[[edit]]\nparts = [0]\ntranslate = [1e12, 0.0, 0.0]\n", "would reach"),
        ("[[edit]]\nparts = [0]\nscale = [1000.0, 1000.0, 1000.0]\n", "at most 2.625 from it"),
    ] {
        std::fs::write(tmp.path().join("bad.toml"), edit).unwrap();
        let (ok, log) = edit_a("bad.toml", "bad-out", &[]);
        assert!(!ok && log.contains(needle), "{edit}: {log}");
        assert!(!tmp.path().join("bad-out").exists(), "{edit}: output written despite the error");
    }
    let (ok, log) = neuform(&[
        "edit",
        "--overfit",
        &t("a.safetensors"),
        "--edit",
        &t("edit.toml"),
        "--model",
        &t("other-model"),
        "--out",
        &t("bad-out"),
    ]);
    assert!(!ok && log.contains("another generalizable model"), "{log}");
    let (ok, log) = neuform(&[
        "edit",
        "--overfit",
        &t("a.safetensors"),
        "--edit",
        &t("edit.toml"),
        "--model",
        &t("model"),
        "--out",
        &t("bad-out"),
        "--shape",
        &t("prepared/chair-000004"),
    ]);
    assert!(!ok && log.contains("was made from shape chair-000003"), "{log}");
    std::fs::write(tmp.path().join("junk.safetensors"), b"junk").unwrap();
    let (ok, log) = neuform(&[
        "edit",
        "--overfit",
        &t("junk.safetensors"),
        "--edit",
        &t("edit.toml"),
        "--model",
        &t("model"),
        "--out",
        &t("bad-out"),
    ]);
    assert!(!ok && log.contains("junk.safetensors"), "{log}");
    let (ok, log) = neuform(&[
        "mix",
        "--recipient",
        &t("a.safetensors"),
        "--donor",
        &t("b.safetensors"),
        "--parts",
        "wing",
        "--model",
        &t("model"),
        "--out",
        &t("bad-out"),
    ]);
    assert!(!ok && log.contains("wing"), "{log}");
    assert!(!tmp.path().join("bad-out").exists());
    let (ok, log) = edit_a("edit.toml", "bad-out", &["--kept-ends", "-1"]);
    assert!(!ok && log.contains("--kept-ends -1: give a length of 0 or more"), "{log}");
    assert!(!tmp.path().join("bad-out").exists());

    // Editing into an existing result folder replaces it whole: nothing of the
    // old result (here a file it never had) is left beside the new one.
    std::fs::write(tmp.path().join("edit/stale.txt"), "from before").unwrap();
    let (ok, log) = edit_a("edit.toml", "edit", &["--resolution", "24"]);
    assert!(ok, "{log}");
    assert!(tmp.path().join("edit/neuform.glb").exists() && !tmp.path().join("edit/stale.txt").exists());
    // A full disk (here: files may not grow past 16 KiB, and the signal
    // that would kill the process ignored, so writes fail as on a full disk):
    // an error naming the path, and the old result as it was.
    let before: Vec<(std::ffi::OsString, Vec<u8>)> = std::fs::read_dir(tmp.path().join("edit"))
        .unwrap()
        .flatten()
        .map(|e| (e.file_name(), std::fs::read(e.path()).unwrap()))
        .collect();
    let args = edit_args("edit.toml", "edit", &["--resolution", "24"]).join(" ");
    let out = Command::new("bash")
        .args(["-c", &format!("trap '' XFSZ; ulimit -f 16; exec \"$0\" {args}"), env!("CARGO_BIN_EXE_neuform")])
        .output()
        .unwrap();
    let log = String::from_utf8_lossy(&out.stderr);
    assert!(!out.status.success() && log.contains(&t("edit")) && log.contains("too large"), "{log}");
    for (name, bytes) in &before {
        assert_eq!(&std::fs::read(tmp.path().join("edit").join(name)).unwrap(), bytes, "{name:?} changed");
    }
    let leftovers: Vec<_> = std::fs::read_dir(tmp.path())
        .unwrap()
        .flatten()
        .filter(|e| e.file_name().to_string_lossy().starts_with('.'))
        .map(|e| e.file_name())
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

#[test]
fn the_demo_runs_on_a_fresh_clone_with_the_shipped_model() {
    let tmp = tempfile::tempdir().unwrap();
    let out = tmp.path().join("demo");
    let (ok, log) = neuform(&[
        "demo",
        "--out",
        out.to_str().unwrap(),
        "--steps",
        "10",
        "--latent-steps",
        "5",
        "--resolution",
        "32",
    ]);
    assert!(ok, "{log}");
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    assert!(report.contains("## Overfitting") && report.contains("| total |"), "{report}");
    for dir in ["reconstruction", "edit", "mix"] {
        for f in ["neuform.obj", "generalizable.ply", "overfitted.glb", "comparison.png", "lambda_slices.png"] {
            assert!(out.join(dir).join(f).exists(), "{dir}/{f}");
        }
    }
    assert!(out.join("edit.toml").exists());
}

#[test]
fn eval_commands_run_on_partnet_layout_folders_and_repeat_exactly() {
    let tmp = tempfile::tempdir().unwrap();
    let t = |p: &str| tmp.path().join(p).to_str().unwrap().to_string();
    two_chairs_and_a_tiny_model(tmp.path());
    let common = |out: &str| {
        vec![
            "--data".to_string(),
            t("chairs"),
            "--count".into(),
            "1".into(),
            "--model".into(),
            t("model"),
            "--out".into(),
            t(out),
            "--steps".into(),
            "3".into(),
            "--resolution".into(),
            "24".into(),
            "--sample-fraction".into(),
            "0.03".into(),
            "--truth-resolution".into(),
            "48".into(),
            // Overfitting's own near-surface set (200,000 by default), small.
            "--near-points".into(),
            "4000".into(),
        ]
    };
    // One libtorch thread per process, as `--jobs 2`'s workers have: the
    // repeats below compare runs whose numbers `--jobs` promises equal only
    // at equal thread counts (a two-thread run can differ in the last bits,
    // as it did once on a loaded machine).
    let run = |args: Vec<String>| {
        let refs: Vec<&str> = args.iter().map(String::as_str).collect();
        neuform_with(&refs, &[("OMP_NUM_THREADS", "1")])
    };
    let scores = |out: &str| -> serde_json::Value {
        let v: serde_json::Value =
            serde_json::from_slice(&std::fs::read(tmp.path().join(out).join("scores.json")).unwrap()).unwrap();
        // Only the metrics: timings differ from run to run.
        serde_json::Value::Array(
            v["cases"]
                .as_array()
                .unwrap()
                .iter()
                .flat_map(|c| {
                    c["variants"]
                        .as_array()
                        .unwrap()
                        .iter()
                        .map(|s| serde_json::json!([s["iou"], s["chamfer_x100"], s["emd"], s["sdf_x100"]]))
                })
                .collect(),
        )
    };
    for (cmd, out, extra) in [
        ("reconstruct", "rec", vec![]),
        ("edit", "gen", vec![]),
        ("edit", "inv", vec!["--protocol", "inverse"]),
        ("ablate", "abl", vec![]),
    ] {
        let mut args = vec!["eval".to_string(), cmd.to_string()];
        args.extend(common(out));
        args.extend(extra.iter().map(|s| s.to_string()));
        let (ok, log) = run(args);
        assert!(ok, "eval {cmd} {extra:?}: {log}");
        let report = std::fs::read_to_string(tmp.path().join(out).join("report.md")).unwrap();
        assert!(report.contains("paper: NeuForm") && report.contains("| neuform |"), "{report}");
        assert!(report.contains("on 4000 near-surface points"), "{report}");
        assert!(tmp.path().join(out).join("chair-000003.png").exists());
    }
    // Overfitting on the joints too, NeuForm blending by the `changed`
    // policy: recorded in the report; the regions stay policy `all`'s, so
    // the generalizable rows equal the default run's.
    let mut args = vec!["eval".to_string(), "edit".to_string()];
    args.extend(common("chg"));
    args.extend(["--policy", "changed", "--joint-threshold", "2"].map(String::from));
    let (ok, log) = run(args);
    assert!(ok, "{log}");
    let read = |out: &str| -> serde_json::Value {
        serde_json::from_slice(&std::fs::read(tmp.path().join(out).join("scores.json")).unwrap()).unwrap()
    };
    let (chg, gen) = (read("chg"), read("gen"));
    assert_eq!(chg["options"]["policy"], "changed");
    assert_eq!(chg["overfit"]["joint_threshold"], 2.0);
    let report = std::fs::read_to_string(tmp.path().join("chg/report.md")).unwrap();
    assert!(report.contains("lambda >= 2 left out; NeuForm blends with policy `changed`"), "{report}");
    let generalizable = |v: &serde_json::Value| v["cases"][0]["variants"][0].clone();
    assert_eq!(generalizable(&chg)["variant"], "generalizable");
    assert_eq!(generalizable(&chg)["iou"], generalizable(&gen)["iou"], "the same regions");
    // The same options asked for by the model folder's `method.toml`, and
    // the command line over it; a bad file is refused by name.
    let asking = tmp.path().join("model-asking");
    std::fs::create_dir_all(&asking).unwrap();
    for f in ["model.safetensors", "config.toml", "optimizer.safetensors", "state.json"] {
        std::fs::copy(tmp.path().join("model").join(f), asking.join(f)).unwrap();
    }
    std::fs::write(asking.join("method.toml"), "joint_threshold = 2.0\npolicy = \"changed\"\n").unwrap();
    let with_model = |out: &str, extra: &[&str]| -> Vec<String> {
        let mut args = vec!["eval".to_string(), "edit".to_string()];
        args.extend(common(out));
        let at = args.iter().position(|a| a == "--model").unwrap() + 1;
        args[at] = asking.to_str().unwrap().to_string();
        args.extend(extra.iter().map(|s| s.to_string()));
        args
    };
    let (ok, log) = run(with_model("asked", &[]));
    assert!(ok, "{log}");
    let asked = read("asked");
    assert_eq!(asked["options"]["policy"], "changed");
    assert_eq!(asked["overfit"]["joint_threshold"], 2.0);
    assert_eq!(scores("asked"), scores("chg"), "the same run as with the options given");
    let (ok, log) = run(with_model("over", &["--policy", "all", "--joint-threshold", "0.5"]));
    assert!(ok, "{log}");
    let over = read("over");
    assert_eq!(over["options"]["policy"], "all");
    assert_eq!(over["overfit"]["joint_threshold"], 0.5);
    std::fs::write(asking.join("method.toml"), "policy = \"sometimes\"\n").unwrap();
    let (ok, log) = run(with_model("bad", &[]));
    assert!(!ok && log.contains("method.toml"), "{log}");
    // The exact row comes after the variants, whose rows stay the plain
    // run's; meshed on their grid, the exact shape scores an IoU of 1 and
    // an SDF error below the (three-step, tiny) networks'.
    let mut args = vec!["eval".to_string(), "edit".to_string()];
    args.extend(common("exact"));
    args.push("--exact-row".into());
    args.push("--meshes".into());
    let (ok, log) = run(args);
    assert!(ok, "{log}");
    let exact = read("exact");
    // `--meshes` writes each case's truth and variant meshes, named after its
    // picture, and they are the meshes scored: as many triangles.
    let cases = exact["cases"].as_array().unwrap();
    for (k, c) in cases.iter().enumerate() {
        let shape = c["shape"].as_str().unwrap();
        let of_shape: Vec<usize> = (0..cases.len()).filter(|&i| cases[i]["shape"] == shape).collect();
        let name = if of_shape.len() == 1 {
            shape.to_string()
        } else {
            format!("{shape}-{}", of_shape.iter().position(|&i| i == k).unwrap())
        };
        assert!(tmp.path().join("exact").join(format!("{name}.png")).is_file(), "{name}.png");
        let triangles = |variant: &str| {
            let obj = std::fs::read_to_string(tmp.path().join("exact/meshes").join(format!("{name}-{variant}.obj")))
                .unwrap_or_else(|e| panic!("{name}-{variant}.obj: {e}"));
            obj.lines().filter(|l| l.starts_with("f ")).count()
        };
        assert!(triangles("truth") > 0);
        for v in c["variants"].as_array().unwrap().iter().filter(|v| v["variant"] != "exact") {
            let variant = v["variant"].as_str().unwrap();
            assert_eq!(triangles(variant) as u64, v["triangles"].as_u64().unwrap(), "{name} {variant}");
        }
    }
    let metrics = |v: &serde_json::Value| serde_json::json!([v["iou"], v["chamfer_x100"], v["emd"], v["sdf_x100"]]);
    for (with, without) in exact["cases"].as_array().unwrap().iter().zip(gen["cases"].as_array().unwrap()) {
        let (with, without) = (with["variants"].as_array().unwrap(), without["variants"].as_array().unwrap());
        assert_eq!(with.len(), without.len() + 1);
        for (a, b) in with.iter().zip(without) {
            assert_eq!(metrics(a), metrics(b), "{}", a["variant"]);
        }
        let row = with.last().unwrap();
        assert_eq!(row["variant"], "exact");
        assert_eq!(row["iou"]["non_joint"], 1.0);
        let sdf = |v: &serde_json::Value| v["sdf_x100"]["all"].as_f64().unwrap();
        assert!(without.iter().all(|v| sdf(row) < sdf(v)), "{row} against {without:?}");
    }
    assert!(std::fs::read_to_string(tmp.path().join("exact/report.md")).unwrap().contains("| exact |"));
    let mut args = vec!["eval".to_string(), "reconstruct".to_string()];
    args.extend(common("bad"));
    args.push("--exact-row".into());
    let (ok, log) = run(args);
    assert!(!ok && log.contains("--exact-row"), "{log}");
    let (ok, log) = run(["eval", "edit"]
        .map(String::from)
        .into_iter()
        .chain(common("bad"))
        .chain(["--joint-threshold", "0"].map(String::from))
        .collect());
    assert!(!ok && log.contains("--joint-threshold 0"), "{log}");
    let mut args = vec!["eval".to_string(), "edit".to_string()];
    args.extend(common("bad"));
    let at = args.iter().position(|a| a == "--near-points").unwrap() + 1;
    args[at] = "0".into();
    let (ok, log) = run(args);
    assert!(!ok && log.contains("near-surface points: give at least one"), "{log}");
    let report = std::fs::read_to_string(tmp.path().join("abl/report.md")).unwrap();
    for row in [
        "neuform-occupancy-blend",
        "neuform-query-only",
        "neuform-occupancy-only",
        "policy changed",
        "blending rho 0.2",
    ] {
        assert!(report.contains(row), "{row}: {report}");
    }
    // The same seed gives the same numbers, overfitting included, and so
    // does evaluating two shapes at once: the first shape's rows of a
    // two-worker run over both chairs equal the one-shape run's.
    let mut args = vec!["eval".to_string(), "reconstruct".to_string()];
    args.extend(common("rec2"));
    args[5] = "2".into(); // --count
    args.extend(["--jobs", "2"].map(String::from));
    let (ok, log) = run(args);
    assert!(ok, "{log}");
    let (one, two) = (scores("rec"), scores("rec2"));
    assert_eq!(two.as_array().unwrap().len(), 2 * one.as_array().unwrap().len());
    assert_eq!(one.as_array().unwrap()[..], two.as_array().unwrap()[..one.as_array().unwrap().len()]);
    let (ok, log) = neuform(&[
        "eval",
        "edit",
        "--data",
        &t("chairs"),
        "--out",
        &t("x"),
        "--protocol",
        "sideways",
        "--model",
        &t("model"),
    ]);
    assert!(!ok && log.contains("sideways"), "{log}");
}
