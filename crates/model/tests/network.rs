//! The network's contract, on tiny models and tiny data made here.

mod common;
use common::{random_parts, serial, tiny};

use neuform_data::partnet::read_shape;
use neuform_data::prepare::{prepare_shape, PrepareOptions};
use neuform_data::synth::synth_shape;
use neuform_model::adam::Adam;
use neuform_model::checkpoint::TrainState;
use neuform_model::checkpoint::{self, Checkpoint};
use neuform_model::dataset::TrainShape;
use neuform_model::network::{half_sizes, NeuFormNet, PartSet};
use neuform_model::train::{self, batch_loss};
use neuform_model::{Config, ModelConfig, PartFrames, TrainConfig};
use tch::{nn, Device, Kind, Tensor};

fn net(seed: i64) -> (nn::VarStore, NeuFormNet) {
    net_in(seed, PartFrames::Unscaled)
}

fn net_in(seed: i64, frames: PartFrames) -> (nn::VarStore, NeuFormNet) {
    tch::manual_seed(seed);
    let vs = nn::VarStore::new(Device::Cpu);
    let net = NeuFormNet::new(&vs.root(), &ModelConfig { frames, ..tiny() });
    (vs, net)
}

#[test]
fn tensor_shapes_for_1_to_12_parts() {
    let _serial = serial();
    let (_vs, net) = net(0);
    for n in 1..=12 {
        let parts = random_parts(n, 50);
        let ctx = net.context(&parts);
        assert_eq!(ctx.latents.size(), [n, 32]);
        assert_eq!(ctx.attention.len(), 2);
        assert_eq!(ctx.attention[0].readout.size(), [n, ctx.attention[0].heads * n, 32]);
        let x = Tensor::rand([300, 3], (Kind::Float, Device::Cpu)) * 2.0 - 1.0;
        let logits = net.logits(&ctx, &x);
        assert_eq!(logits.size(), [300]);
        assert!(bool::try_from(logits.isfinite().all()).unwrap());
    }
}

#[test]
fn sparse_aggregation_equals_the_dense_sum() {
    for frames in [PartFrames::Unscaled, PartFrames::Scaled] {
        sparse_equals_dense(frames);
    }
}

fn sparse_equals_dense(frames: PartFrames) {
    let _serial = serial();
    let (_vs, net) = net_in(1, frames);
    let parts = random_parts(7, 64);
    let ctx = net.context(&parts);
    let x = Tensor::rand([2000, 3], (Kind::Float, Device::Cpu)) * 2.4 - 1.2;
    let sparse = net.logits(&ctx, &x);
    let dense = net.logits_dense(&ctx, &x);
    let diff = (&sparse - &dense).abs().max().double_value(&[]);
    assert!(diff < 1e-5, "{frames:?}: max difference {diff}");
    // Far from every cuboid, no part contributes: f^o sees the zero vector.
    let far = Tensor::from_slice(&[9.0f32, 9.0, 9.0]).view([1, 3]);
    let zero = net.occupancy.forward(&Tensor::zeros([1, 32], (Kind::Float, Device::Cpu)));
    assert!((net.logits(&ctx, &far) - zero).abs().max().double_value(&[]) < 1e-7);
}

#[test]
fn permuting_parts_changes_nothing() {
    let _serial = serial();
    let (_vs, net) = net_in(2, PartFrames::Scaled);
    let parts = random_parts(6, 40);
    let perm = Tensor::from_slice(&[3i64, 0, 5, 1, 4, 2]);
    let permuted = PartSet::new(parts.cuboids.index_select(0, &perm), parts.points.index_select(0, &perm));
    let x = Tensor::rand([500, 3], (Kind::Float, Device::Cpu)) * 2.0 - 1.0;
    let a = net.logits(&net.context(&parts), &x);
    let b = net.logits(&net.context(&permuted), &x);
    let diff = (a - b).abs().max().double_value(&[]);
    assert!(diff < 1e-4, "max difference {diff}");
}

fn tiny_dataset(n: u64) -> Vec<TrainShape> {
    let tmp = tempfile::tempdir().unwrap();
    let opts = PrepareOptions { part_points: 256, uniform_points: 2000, near_points: 2000, ..Default::default() };
    (0..n)
        .map(|s| {
            let dir = synth_shape("lamp", s, tmp.path(), 40).unwrap();
            let p = prepare_shape(&read_shape(&dir).unwrap(), &opts).unwrap();
            TrainShape::new(&p, Device::Cpu)
        })
        .collect()
}

fn tiny_train_config() -> Config {
    Config {
        model: tiny(),
        train: TrainConfig {
            learning_rate: 1e-3,
            epochs: 2,
            batch_shapes: 2,
            query_points: 512,
            encoder_points: 128,
            validation_shapes: 1,
            validation_points: 1000,
            checkpoint_every: 0,
            threads: 0,
            ..Default::default()
        },
    }
}

#[test]
fn one_training_step_lowers_the_loss() {
    let _serial = serial();
    let data = tiny_dataset(2);
    let config = tiny_train_config();
    let (vs, net) = net(3);
    let mut adam = Adam::new(&vs, &[]);
    let shapes: Vec<&TrainShape> = data.iter().collect();
    let before = batch_loss(&net, &shapes, &config, 0);
    adam.zero_grad();
    before.backward();
    // Adam's first step moves every weight by about the learning rate.
    adam.step(1e-4);
    let after = tch::no_grad(|| batch_loss(&net, &shapes, &config, 0));
    assert!(
        after.double_value(&[]) < before.double_value(&[]),
        "{} -> {}",
        before.double_value(&[]),
        after.double_value(&[])
    );
}

#[test]
fn save_load_round_trip_and_bad_checkpoints() {
    let _serial = serial();
    let tmp = tempfile::tempdir().unwrap();
    let config = tiny_train_config();
    let (vs, net) = net(4);
    checkpoint::save_model(tmp.path(), &config, &vs).unwrap();
    let ck = Checkpoint::open(tmp.path()).unwrap();
    let mut vs2 = nn::VarStore::new(Device::Cpu);
    tch::manual_seed(99);
    let net2 = NeuFormNet::new(&vs2.root(), &ck.config.model);
    ck.load_weights(&mut vs2).unwrap();
    let parts = random_parts(5, 30);
    let x = Tensor::rand([400, 3], (Kind::Float, Device::Cpu)) * 2.0 - 1.0;
    for (n, v) in vs.variables() {
        let w = &vs2.variables()[&n];
        assert_eq!((&v - w).abs().max().double_value(&[]), 0.0, "{n}");
    }
    let (ca, cb) = (net.context(&parts), net2.context(&parts));
    assert_eq!((&ca.latents - &cb.latents).abs().max().double_value(&[]), 0.0, "latents");
    let a = net.logits(&ca, &x);
    let b = net2.logits(&cb, &x);
    let a2 = net.logits(&ca, &x);
    assert_eq!((&a - &a2).abs().max().double_value(&[]), 0.0, "repeat");
    assert_eq!((a - b).abs().max().double_value(&[]), 0.0);
    // Another config's network refuses these weights.
    let mut other = nn::VarStore::new(Device::Cpu);
    let _n = NeuFormNet::new(&other.root(), &ModelConfig { width: 64, heads: 4, ..tiny() });
    let (file, _) = refused_file(ck.load_weights(&mut other).unwrap_err());
    assert_eq!(file, "model.safetensors");
    // Weights with a NaN (a diverged run's) are refused, naming the tensor.
    tch::no_grad(|| {
        let mut vars = vs.variables();
        let (name, v) = vars.iter_mut().next().unwrap();
        let _ = v.get(0).fill_(f64::NAN);
        let _ = name;
    });
    checkpoint::save_model(tmp.path(), &config, &vs).unwrap();
    let (file, message) = refused_file(ck.load_weights(&mut vs2).unwrap_err());
    assert!(file == "model.safetensors" && message.contains("NaN"), "{file}: {message}");
    // A corrupt file is an error, not a crash.
    std::fs::write(tmp.path().join("model.safetensors"), b"not weights").unwrap();
    assert_eq!(refused_file(ck.load_weights(&mut vs2).unwrap_err()).0, "model.safetensors");
    std::fs::write(tmp.path().join("config.toml"), "[model]\nwidth = 'x'\n").unwrap();
    assert!(Checkpoint::open(tmp.path()).is_err());
}

#[test]
fn resume_equals_uninterrupted_training() {
    let _serial = serial();
    let data = tiny_dataset(3);
    let clone = |d: &[TrainShape]| {
        d.iter()
            .map(|s| TrainShape {
                id: s.id.clone(),
                edited_from: s.edited_from.clone(),
                cuboids: s.cuboids.copy(),
                part_points: s.part_points.copy(),
                point_half_sizes: s.point_half_sizes.copy(),
                uniform: s.uniform.copy(),
                uniform_occupancy: s.uniform_occupancy.copy(),
                near: s.near.copy(),
                near_occupancy: s.near_occupancy.copy(),
            })
            .collect::<Vec<_>>()
    };
    let mut config = tiny_train_config();
    config.train.batch_shapes = 1;
    config.train.epochs = 2;
    let a = tempfile::tempdir().unwrap();
    let full = train::train(clone(&data), &config, a.path(), train::Start::Fresh, |_| {}).unwrap();
    // Stopped after three steps (mid-epoch), then resumed.
    let c = tempfile::tempdir().unwrap();
    let partial = train_steps(clone(&data), &config, c.path(), 3);
    assert_eq!(partial.step, 3);
    let resumed = train::train(clone(&data), &config, c.path(), train::Start::Resume, |_| {}).unwrap();
    assert_eq!(resumed.step, full.step);
    let (wa, wc) = (weights_by_name(a.path()), weights_by_name(c.path()));
    assert_eq!(wa.len(), wc.len());
    for ((na, ta), (nc, tc)) in wa.iter().zip(&wc) {
        assert_eq!(na, nc);
        assert_eq!((ta - tc).abs().max().double_value(&[]), 0.0, "{na} differs after resume");
    }
    assert_eq!(full.curve.len(), resumed.curve.len());
    for (x, y) in full.curve.iter().zip(&resumed.curve) {
        assert_eq!(x.train_loss, y.train_loss);
        assert_eq!(x.validation_iou, y.validation_iou);
    }
}

#[test]
fn weights_from_the_other_frames_initialise_but_do_not_resume() {
    let _serial = serial();
    let config = tiny_train_config();
    let unscaled = tempfile::tempdir().unwrap();
    train_steps(tiny_dataset(2), &config, unscaled.path(), 1);
    let mut scaled = config.clone();
    scaled.model.frames = PartFrames::Scaled;
    scaled.train.max_steps = 1;
    // At learning rate 0 the weights it ends with are the ones it started from.
    scaled.train.learning_rate = 0.0;
    let out = tempfile::tempdir().unwrap();
    let start = train::Start::Init(unscaled.path().to_path_buf());
    let state = train::train(tiny_dataset(2), &scaled, out.path(), start, |_| {}).unwrap();
    assert!(state.initialised_from.is_some());
    let (first, then) = (weights_by_name(unscaled.path()), weights_by_name(out.path()));
    assert_eq!(first.len(), then.len());
    for ((na, ta), (nb, tb)) in first.iter().zip(&then) {
        assert_eq!(na, nb);
        assert_eq!((ta - tb).abs().max().double_value(&[]), 0.0, "{na} was not taken from the unscaled weights");
    }
    // Resuming needs the very same config, and other settings never mix.
    let err = train::train(tiny_dataset(2), &scaled, unscaled.path(), train::Start::Resume, |_| {}).err().unwrap();
    assert!(err.to_string().contains("differs"), "{err}");
    let mut wider = scaled.clone();
    wider.model.width *= 2;
    let start = train::Start::Init(unscaled.path().to_path_buf());
    let err = train::train(tiny_dataset(2), &wider, tempfile::tempdir().unwrap().path(), start, |_| {}).err().unwrap();
    assert!(err.to_string().contains("differs"), "{err}");
}

#[test]
fn an_annealed_run_ends_with_its_cosine() {
    let _serial = serial();
    let mut config = tiny_train_config();
    config.train.max_steps = 0;
    config.train.time_limit_minutes = 0.0;
    config.train.epochs = 1000;
    config.train.warmup_steps = 2;
    config.train.cosine_steps = 5;
    let out = tempfile::tempdir().unwrap();
    let mut rates = Vec::new();
    let state = train::train(tiny_dataset(2), &config, out.path(), train::Start::Fresh, |e| {
        if let train::Event::Step(s) = e {
            rates.push(train::learning_rate(&config.train, s.epoch, s.step - 1));
        }
    })
    .unwrap();
    assert_eq!(state.step, 5, "the run stops where the anneal ends");
    assert_eq!(rates.len(), 5);
    assert!(rates[0] < rates[1], "warm-up: {rates:?}");
    assert!(rates[4] < rates[2] && rates[4] > 0.0, "annealing: {rates:?}");
}

/// A checkpoint's weights, sorted by name.
fn weights_by_name(dir: &std::path::Path) -> Vec<(String, Tensor)> {
    let mut w = Tensor::read_safetensors(dir.join("model.safetensors")).unwrap();
    w.sort_by(|x, y| x.0.cmp(&y.0));
    w
}

/// Trains for exactly `steps` steps, leaving a checkpoint there.
fn train_steps(data: Vec<TrainShape>, config: &Config, out: &std::path::Path, steps: u64) -> TrainState {
    let mut c = config.clone();
    c.train.max_steps = steps;
    train::train(data, &c, out, train::Start::Fresh, |_| {}).unwrap()
}

#[test]
fn the_shipped_models_load_and_a_damaged_copy_is_refused() {
    // Weights scaled by 50 loaded without a word and gave an 8-triangle
    // mesh; the shipped models' state.json names their files' hashes.
    let models = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
    for category in ["table", "lamp"] {
        assert!(checkpoint::load_model(&models.join(category), Device::Cpu).is_ok(), "models/{category}");
    }
    let shipped = models.join("chair");
    let generalizable = checkpoint::load_model(&shipped, Device::Cpu).unwrap();
    let tmp = tempfile::tempdir().unwrap();
    for f in ["config.toml", "state.json"] {
        std::fs::copy(shipped.join(f), tmp.path().join(f)).unwrap();
    }
    let scaled: Vec<(String, Tensor)> = Tensor::read_safetensors(shipped.join("model.safetensors"))
        .unwrap()
        .into_iter()
        .map(|(n, t)| (n, t * 50.0))
        .collect();
    Tensor::write_safetensors(&scaled, tmp.path().join("model.safetensors")).unwrap();
    let (file, message) = refused_file(checkpoint::load_model(tmp.path(), Device::Cpu).err().unwrap());
    assert!(file == "model.safetensors" && message.contains("is not the file state.json names"), "{message}");
    // Its own weights under an edited config (another rho loaded the same
    // tensors and reconstructed garbage) are refused too.
    std::fs::copy(shipped.join("model.safetensors"), tmp.path().join("model.safetensors")).unwrap();
    let text = std::fs::read_to_string(shipped.join("config.toml")).unwrap();
    assert!(text.contains("rho = 0.35"), "{text}");
    std::fs::write(tmp.path().join("config.toml"), text.replace("rho = 0.35", "rho = 0.5")).unwrap();
    let (file, message) = refused_file(checkpoint::load_model(tmp.path(), Device::Cpu).err().unwrap());
    assert!(file == "config.toml" && message.contains("is not the file state.json names"), "{message}");
    // The same weights under another rho are another network: another hash,
    // so overfitted files of the one are not taken for the other's.
    let mut config = generalizable.config.model.clone();
    config.rho = 0.5;
    assert_ne!(checkpoint::content_hash(&generalizable.vs, &config), generalizable.hash);
    assert_eq!(checkpoint::content_hash(&generalizable.vs, &generalizable.config.model), generalizable.hash);
}

/// The name of the file a [`ModelError::File`] refuses, and why; panics on
/// any other error.
fn refused_file(e: neuform_model::ModelError) -> (String, String) {
    match e {
        neuform_model::ModelError::File { path, message } => {
            (path.file_name().unwrap().to_string_lossy().into_owned(), message)
        }
        other => panic!("not a refused file: {other}"),
    }
}

#[test]
fn an_edited_configuration_takes_its_originals_point_frames() {
    use neuform_data::edited::EditedConfiguration;
    use neuform_data::prepare::{prepare_all, EditedVariants, PreparedShape};
    let tmp = tempfile::tempdir().unwrap();
    let dir = synth_shape("lamp", 0, tmp.path(), 40).unwrap();
    let opts = PrepareOptions { part_points: 64, uniform_points: 500, near_points: 500, ..Default::default() };
    let taller = |p: &PreparedShape, _seed: u64| {
        let cuboids = p.cuboids.iter().map(|c| c.scaled_local(glam::DVec3::new(1.0, 1.4, 1.0))).collect();
        Some(EditedConfiguration { cuboids, description: "every part 1.4x along its y".into() })
    };
    let variants = EditedVariants { per_shape: 1, sample: &taller };
    let out = tmp.path().join("prepared");
    prepare_all(std::slice::from_ref(&dir), &out, &opts, Some(&variants), &|| ()).unwrap();
    let shapes = neuform_model::dataset::load_dir(&out, Device::Cpu, 16).unwrap();
    let original = shapes.iter().find(|s| s.edited_from.is_none()).unwrap();
    let edited = shapes.iter().find(|s| s.edited_from.is_some()).unwrap();
    assert_eq!(edited.point_half_sizes, original.point_half_sizes, "its points are the original's");
    assert_eq!(original.point_half_sizes, half_sizes(&original.cuboids));
    let own = half_sizes(&edited.cuboids);
    assert!((own - &edited.point_half_sizes).abs().max().double_value(&[]) > 0.01, "not its own cuboids'");

    // Without its original, the folder is refused rather than read wrongly.
    std::fs::remove_dir_all(out.join(&original.id)).unwrap();
    let err = neuform_model::dataset::load_dir(&out, Device::Cpu, 16).err().unwrap().to_string();
    assert!(err.contains("not its original"), "{err}");
}

#[test]
fn the_frames_are_written_only_when_scaled() {
    // Unscaled configs keep the text (and so the content hash) of models
    // made before the option existed.
    let unscaled = Config { model: ModelConfig::small(), train: TrainConfig::default() };
    assert!(!unscaled.to_toml().contains("frames"));
    let scaled = Config { model: ModelConfig { frames: PartFrames::Scaled, ..ModelConfig::small() }, ..unscaled };
    let text = scaled.to_toml();
    assert!(text.contains("frames = \"scaled\""), "{text}");
    assert_eq!(Config::from_toml(&text).unwrap(), scaled);
}

#[test]
fn the_encoder_records_only_its_pooled_points_and_gets_the_plain_gradients() {
    let _serial = serial();
    for frames in [PartFrames::Unscaled, PartFrames::Scaled] {
        let (vs, net) = net_in(5, frames);
        let parts = random_parts(6, 300);
        let weights = Tensor::randn([6, 32], (Kind::Float, Device::Cpu));
        let grads = |encode: &dyn Fn() -> Tensor| {
            for v in vs.trainable_variables() {
                let mut g = v.grad();
                if g.defined() {
                    let _ = g.zero_();
                }
            }
            let g = encode();
            (&g * &weights).sum(Kind::Float).backward();
            let grads: Vec<Tensor> = vs
                .trainable_variables()
                .iter()
                .map(|v| {
                    let g = v.grad();
                    if g.defined() {
                        g.copy()
                    } else {
                        g
                    }
                })
                .collect();
            (g.detach(), grads)
        };
        let (fast, fast_grads) = grads(&|| net.encode_parts(&parts.points, &parts.point_half_sizes));
        let (plain, plain_grads) = grads(&|| net.encode_parts_plain(&parts.points, &parts.point_half_sizes));
        let close = |a: &Tensor, b: &Tensor| {
            let scale = b.abs().max().double_value(&[]).max(1e-6);
            (a - b).abs().max().double_value(&[]) / scale
        };
        assert!(close(&fast, &plain) < 1e-5, "{frames:?}: features differ by {}", close(&fast, &plain));
        let mut reached = 0;
        for (f, p) in fast_grads.iter().zip(&plain_grads) {
            if !p.defined() {
                continue;
            }
            assert!(close(f, p) < 1e-5, "{frames:?}: a gradient differs by {} of its scale", close(f, p));
            reached += 1;
        }
        // The point layers and both head layers.
        assert!(reached >= 2 * (tiny().encoder_layers.len() + 2), "{reached} gradients compared");
        let unrecorded = tch::no_grad(|| net.encode_parts(&parts.points, &parts.point_half_sizes));
        assert!(close(&unrecorded, &plain) < 1e-6);
    }
}
