//! `neuform eval`: the paper's measurements as commands. Each writes
//! `report.md` (tables), `scores.json` (every number and the settings) and
//! PNG sheets of the cases into one folder; the same seed gives the same
//! numbers.
//!
//! `shape` overfits and scores one shape by a protocol; `report` gathers
//! the cases into the report's tables.

mod args;
mod report;
mod shape;

pub use args::EvalCommand;
use args::{EvalArgs, Protocol};
use report::{markdown, Report, Structure};
use shape::{eval_shape, ShapeContext, ShapeResult};

use crate::data::progress;
use crate::method::model_for;
use anyhow::{bail, Context, Result};
use neuform_data::prepare::PrepareOptions;
use neuform_method::compose::Variant;
use neuform_method::edit::EditCases;
use neuform_method::evaluate::{CaseScores, EvalOptions, Regions, VariantScores};
use neuform_method::overfit::OverfitOptions;
use neuform_method::{BlendMode, MethodDefaults};
use std::path::{Path, PathBuf};

pub fn run(c: EvalCommand) -> Result<()> {
    match c {
        EvalCommand::Reconstruct(a) => run_protocol(&a, Protocol::Reconstruct),
        EvalCommand::Edit(a) => match a.protocol.as_str() {
            "generator" => run_protocol(&a.common, Protocol::Generator),
            "inverse" => run_protocol(&a.common, Protocol::Inverse),
            other => bail!("unknown --protocol {other:?}: expected generator or inverse"),
        },
        EvalCommand::Ablate(a) => run_protocol(&a, Protocol::Ablate),
    }
}

fn shape_dirs(data: &Path, count: usize) -> Result<Vec<PathBuf>> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(data)
        .with_context(|| format!("listing {}", data.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("meta.json").exists())
        .collect();
    dirs.sort();
    dirs.truncate(count);
    if dirs.is_empty() {
        bail!("{} holds no shape folders in PartNet's layout (make some with `neuform data synth`)", data.display());
    }
    Ok(dirs)
}

fn run_protocol(a: &EvalArgs, protocol: Protocol) -> Result<()> {
    let dirs = shape_dirs(&a.data, a.count)?;
    let first = neuform_data::partnet::read_shape(&dirs[0])?;
    let category = first.category.clone();
    let generalizable = model_for(&a.model, &category, a.cuda)?;
    let defaults = MethodDefaults::read(&generalizable.dir)?.overridden(a.method.overrides())?;
    if !(0.0..1.0).contains(&a.joint_distillation) {
        bail!("--joint-distillation {} must lie in [0, 1)", a.joint_distillation);
    }
    if !(0.0..=1.0).contains(&a.uniform_fraction) {
        bail!("--uniform-fraction {} must lie in [0, 1]", a.uniform_fraction);
    }
    let overfit_options = defaults.applied(OverfitOptions {
        steps: a.steps,
        joint_distillation: a.joint_distillation,
        distilled_from: a.distilled_from,
        uniform_fraction: a.uniform_fraction,
        empty_points: a.empty_points,
        latent_steps: a.latent_steps,
        latent_learning_rate: a.latent_learning_rate,
        learning_rate: a.learning_rate,
        ..Default::default()
    });
    if !(a.latent_learning_rate.is_finite() && a.latent_learning_rate > 0.0) {
        bail!("--latent-learning-rate {}: give a step size above 0", a.latent_learning_rate);
    }
    if a.exact_row && protocol != Protocol::Generator {
        bail!("--exact-row scores the exact edited shape, which only generator edits of procedural shapes have (`neuform eval edit`, `--protocol generator`)");
    }
    if !(a.sample_fraction > 0.0 && a.sample_fraction <= 1.0) {
        bail!("--sample-fraction {} must lie in (0, 1]", a.sample_fraction);
    }
    let options = EvalOptions {
        resolution: a.resolution,
        truth_resolution: a.truth_resolution,
        seed: a.seed,
        policy: defaults.policy,
        exact_row: a.exact_row,
        ..Default::default()
    }
    .scaled(a.sample_fraction);
    let mut variants = vec![Variant::Generalizable, Variant::Overfitted, Variant::NeuForm(BlendMode::Parameters)];
    if protocol == Protocol::Ablate {
        variants.extend([
            Variant::NeuForm(BlendMode::Occupancy),
            Variant::NeuForm(BlendMode::QueryOnly),
            Variant::NeuForm(BlendMode::OccupancyOnly),
        ]);
    }
    let cases = match &a.edits {
        Some(_) if protocol == Protocol::Reconstruct => bail!("--edits is for `eval edit` and `eval ablate`"),
        Some(path) => Some(EditCases::read(path)?),
        None => None,
    };
    std::fs::create_dir_all(a.out.join("overfits"))?;
    if a.jobs == 0 {
        bail!("--jobs must be at least 1");
    }
    if a.jobs > 1 {
        // One libtorch thread per worker: workers with libtorch's default
        // pool each spin a thread per core and slow each other many times over.
        tch::set_num_threads(1);
    }
    let bar = progress(dirs.len() as u64, "eval");
    let sampling = a.sampling.apply(PrepareOptions::overfitting())?;
    let ctx = ShapeContext {
        a,
        sampling: &sampling,
        protocol,
        category: &category,
        overfit_options: &overfit_options,
        options: &options,
        variants: &variants,
        cases: cases.as_ref(),
    };
    // libtorch tensors cannot be shared between threads, so each worker
    // loads its own copy of the model (megabytes) and takes the next shape.
    // Each shape's numbers depend only on its own seeds, so which worker
    // runs it changes nothing; results are put back in folder order.
    let next = std::sync::atomic::AtomicUsize::new(0);
    let results: Vec<std::sync::Mutex<Option<Result<Option<ShapeResult>>>>> =
        dirs.iter().map(|_| Default::default()).collect();
    let (model_dir, device) = (generalizable.dir.clone(), generalizable.vs.device());
    // Precision is per thread (`neuform --precision`): the workers take the caller's.
    let precision = neuform_model::precision::current();
    std::thread::scope(|scope| -> Result<()> {
        let workers: Vec<_> = (0..a.jobs.min(dirs.len()))
            .map(|_| {
                let (ctx, next, results, bar, dirs, model_dir) = (&ctx, &next, &results, &bar, &dirs, &model_dir);
                scope.spawn(move || -> Result<()> {
                    neuform_model::precision::set(precision);
                    let generalizable = neuform_model::checkpoint::load_model(model_dir, device)?;
                    loop {
                        let k = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        if k >= dirs.len() {
                            return Ok(());
                        }
                        *results[k].lock().unwrap() = Some(eval_shape(ctx, &generalizable, k, &dirs[k]));
                        bar.inc(1);
                    }
                })
            })
            .collect();
        for w in workers {
            w.join().map_err(|_| anyhow::anyhow!("an evaluation worker panicked"))??;
        }
        Ok(())
    })?;
    bar.finish_and_clear();
    let mut cases = Vec::new();
    let mut overfit_seconds = Vec::new();
    for r in results {
        if let Some(r) = r.into_inner().unwrap().expect("every shape was taken by a worker")? {
            cases.extend(r.cases);
            overfit_seconds.push(r.overfit_seconds);
        }
    }
    let mut names: Vec<String> = Vec::new();
    for c in &cases {
        for v in &c.variants {
            if !names.contains(&v.variant) {
                names.push(v.variant.clone());
            }
        }
    }
    let mean = names
        .iter()
        .map(|name| {
            let pick = |f: &dyn Fn(&VariantScores) -> Regions| -> Regions {
                Regions::mean(
                    &cases
                        .iter()
                        .flat_map(|c| c.variants.iter().filter(|s| &s.variant == name).map(f))
                        .collect::<Vec<_>>(),
                )
            };
            (name.clone(), [pick(&|s| s.iou), pick(&|s| s.chamfer_x100), pick(&|s| s.emd), pick(&|s| s.sdf_x100)])
        })
        .collect();
    let structure = names
        .iter()
        .map(|name| {
            let of: Vec<(&CaseScores, &VariantScores)> = cases
                .iter()
                .flat_map(|c| c.variants.iter().filter(|v| &v.variant == name).map(move |v| (c, v)))
                .collect();
            (name.clone(), Structure::of(&of))
        })
        .collect();
    let report = Report {
        protocol: protocol.title().into(),
        model: generalizable.dir.display().to_string(),
        model_hash: generalizable.hash.clone(),
        category,
        overfit: overfit_options,
        sampling: sampling.clone(),
        options,
        cases,
        overfit_seconds,
        mean,
        structure,
    };
    neuform_geometry::write_atomic(&a.out.join("scores.json"), &serde_json::to_vec_pretty(&report)?)?;
    let md = markdown(&report, protocol);
    neuform_geometry::write_atomic(&a.out.join("report.md"), md.as_bytes())?;
    println!("{md}");
    Ok(())
}
