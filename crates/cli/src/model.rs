//! `neuform train` and `neuform reconstruct`.

use anyhow::{bail, Context, Result};
use clap::Args;
use indicatif::{ProgressBar, ProgressStyle};
use neuform_geometry::marching::BatchField;
use neuform_geometry::render::{render_sheet, write_png, Scene};
use neuform_method::output;
use neuform_model::checkpoint::LoadedModel;
use neuform_model::dataset::{load_dir, TrainShape};
use neuform_model::network::{device, NeuFormNet, ShapeContext};
use neuform_model::train::{train, Event, Start};
use neuform_model::{Config, ModelConfig, TrainConfig};
use std::path::PathBuf;
use tch::{Kind, Tensor};

#[derive(Args)]
pub struct TrainArgs {
    /// A folder of prepared shapes (`neuform data prepare`).
    #[arg(long)]
    data: PathBuf,
    /// A TOML file with `[model]` and `[train]` sections. Without it, --preset
    /// and the training defaults (the paper's) are used; the config used is
    /// written beside the checkpoint either way.
    #[arg(long)]
    config: Option<PathBuf>,
    /// small (width 128, the CPU default) or paper (width 512), when no --config.
    #[arg(long, default_value = "small")]
    preset: String,
    /// Checkpoint folder: model.safetensors, config.toml, optimizer.safetensors, state.json.
    #[arg(long)]
    out: PathBuf,
    /// Continue from the checkpoint in --out, bit for bit (optimizer state included).
    #[arg(long, conflicts_with_all = ["overwrite", "init"])]
    resume: bool,
    /// Start from another checkpoint's weights (e.g. `models/chair`; the
    /// model config must be the same) with a fresh optimizer and learning
    /// rate schedule: to continue a trained model on new or edited data.
    /// The checkpoint is only read.
    #[arg(long)]
    init: Option<PathBuf>,
    /// Start afresh even though --out holds a checkpoint, replacing it. Without
    /// --resume or --overwrite an existing checkpoint is refused (pointed at
    /// `models/chair`, training would otherwise replace the shipped model).
    #[arg(long)]
    overwrite: bool,
    /// Stop after this many minutes of training in all, replacing the
    /// config's `time_limit_minutes` (a resumed run counts the minutes
    /// before it): to resume a run for longer with the same config.
    #[arg(long, value_name = "MINUTES")]
    time_limit: Option<f64>,
    /// Train on the GPU when one is available.
    #[arg(long)]
    cuda: bool,
}

pub fn run_train(a: TrainArgs) -> Result<()> {
    if !a.resume && !a.overwrite {
        if let Some(f) = ["model.safetensors", "state.json", "optimizer.safetensors", "config.toml"]
            .iter()
            .find(|f| a.out.join(f).exists())
        {
            bail!(
                "{} already holds a checkpoint ({f}): pass --resume to continue it, --overwrite to replace it, \
                 or another --out",
                a.out.display()
            );
        }
    }
    let mut config = match &a.config {
        Some(p) => Config::from_toml(&std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?)
            .map_err(|e| anyhow::anyhow!("{}: {e}", p.display()))?,
        None => Config {
            model: ModelConfig::preset(&a.preset)
                .ok_or_else(|| anyhow::anyhow!("unknown preset {:?}: expected small or paper", a.preset))?,
            train: TrainConfig::default(),
        },
    };
    if let Some(minutes) = a.time_limit {
        if !(minutes.is_finite() && minutes >= 0.0) {
            bail!("--time-limit {minutes}: give minutes, 0 or more (0: no limit)");
        }
        config.train.time_limit_minutes = minutes;
    }
    let dev = device(a.cuda);
    let shapes = load_dir(&a.data, dev, config.model.max_parts)?;
    tracing::info!(
        "{} shapes on {:?} ({} for validation), width {}",
        shapes.len(),
        dev,
        config.train.validation_shapes,
        config.model.width
    );
    let bar = ProgressBar::new(config.train.epochs as u64);
    bar.set_style(
        ProgressStyle::with_template("epoch {pos}/{len} [{bar:25}] {msg} {elapsed_precise}")
            .unwrap()
            .progress_chars("=> "),
    );
    let mut last_iou = f64::NAN;
    let start = match (a.resume, a.init) {
        (true, _) => Start::Resume,
        (false, Some(dir)) => Start::Init(dir),
        (false, None) => Start::Fresh,
    };
    let state = train(shapes, &config, &a.out, start, |e| match e {
        Event::Step(s) => {
            bar.set_position(s.epoch as u64);
            bar.set_message(format!(
                "step {} loss {:.4} IoU {:.3} {:.0} points/s",
                s.step, s.loss, last_iou, s.points_per_second
            ));
        }
        Event::Epoch(r) => {
            last_iou = r.validation_iou;
            bar.suspend(|| {
                tracing::info!(
                    "epoch {:>4}  step {:>6}  {:>7.0} s  loss {:.4}  validation IoU {:.4}{}  lr {:.2e}",
                    r.epoch,
                    r.step,
                    r.seconds,
                    r.train_loss,
                    r.validation_iou,
                    r.edited_validation_iou.map(|v| format!(" (edited {v:.4})")).unwrap_or_default(),
                    r.learning_rate
                )
            });
        }
    })?;
    bar.finish_and_clear();
    tracing::info!(
        "{} epochs, {} steps, {:.0} s; checkpoint in {}",
        state.epoch,
        state.step,
        state.seconds,
        a.out.display()
    );
    Ok(())
}

/// Loads a model folder, on the GPU when asked for and available.
pub fn load_model(dir: &std::path::Path, cuda: bool) -> Result<LoadedModel> {
    Ok(neuform_model::checkpoint::load_model(dir, device(cuda))?)
}

/// The network's occupancy as a field for marching cubes (negative inside:
/// the negated logit), evaluated in batches without gradients.
pub struct NetworkField<'a> {
    pub net: &'a NeuFormNet,
    pub ctx: &'a ShapeContext,
}

impl BatchField for NetworkField<'_> {
    fn evaluate(&self, points: &[glam::DVec3], out: &mut [f64]) {
        let dev = self.ctx.latents.device();
        for (p, o) in points.chunks(neuform_method::compose::BATCH).zip(out.chunks_mut(neuform_method::compose::BATCH))
        {
            let flat: Vec<f32> = p.iter().flat_map(|v| [v.x as f32, v.y as f32, v.z as f32]).collect();
            let x = Tensor::from_slice(&flat).view([-1, 3]).to(dev);
            let logits = tch::no_grad(|| self.net.logits(self.ctx, &x)).to_kind(Kind::Double).to(tch::Device::Cpu);
            let v: Vec<f64> = Vec::<f64>::try_from(&logits).expect("a 1-d tensor");
            for (oi, vi) in o.iter_mut().zip(v) {
                *oi = -vi;
            }
        }
    }
}

#[derive(Args)]
pub struct ReconstructArgs {
    /// A prepared shape folder (`neuform data prepare`).
    #[arg(long)]
    shape: PathBuf,
    /// A model folder (model.safetensors + config.toml). Default: the shipped
    /// model for the shape's category, `models/<category>`.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Output folder: reconstruction.obj / .ply / .glb and reconstruction.png.
    #[arg(long)]
    out: PathBuf,
    /// Marching-cubes resolution.
    #[arg(long, default_value_t = 128)]
    resolution: usize,
    #[arg(long)]
    cuda: bool,
}

/// The folder of the shipped models, one folder per category.
pub fn shipped_models() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../models")
}

pub fn shipped_model(category: &str) -> PathBuf {
    shipped_models().join(category)
}

pub fn run_reconstruct(a: ReconstructArgs) -> Result<()> {
    let prepared = neuform_data::prepare::load(&a.shape)?;
    let m = crate::method::model_for(&a.model, &prepared.category, a.cuda)?;
    if prepared.cuboids.len() > m.config.model.max_parts {
        bail!(
            "shape {} has {} parts; the model supports {}",
            prepared.id,
            prepared.cuboids.len(),
            m.config.model.max_parts
        );
    }
    let start = std::time::Instant::now();
    let shape = TrainShape::new(&prepared, m.net.query_device());
    let ctx = tch::no_grad(|| m.net.context(&shape.full_part_set()));
    let field = NetworkField { net: &m.net, ctx: &ctx };
    let (mut mesh, stats) = output::extract(&field, output::NORMALISED_EXTENT, a.resolution);
    let secs = start.elapsed().as_secs_f64();
    if mesh.faces.is_empty() {
        bail!("the network predicts no inside for {}", prepared.id);
    }
    output::label_by_nearest(&mut mesh, &prepared.cuboids);
    std::fs::create_dir_all(&a.out)?;
    output::write_formats(&a.out, "reconstruction", &mesh)?;
    let mut scene = Scene::default();
    scene.add_mesh_by_part(&mesh);
    write_png(&a.out.join("reconstruction.png"), &render_sheet(&scene, 320))?;
    tracing::info!(
        "{}: {} triangles, {} field evaluations ({:.1}% of dense) in {:.1} s -> {}",
        prepared.id,
        mesh.faces.len(),
        stats.evaluations,
        100.0 * stats.evaluations as f64 / stats.dense_evaluations as f64,
        secs,
        a.out.display()
    );
    Ok(())
}
