//! `neuform eval`: the paper's measurements as commands.

use crate::data::progress;
use crate::method::{model_for, overfit_with_progress};
use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use neuform_geometry::render::write_png;
use neuform_method::compose::Variant;
use neuform_method::evaluate::{pick_edit, score_edit, truth_mesh, CaseScores, EvalOptions, Regions};
use neuform_method::output;
use neuform_method::overfit::{OverfitOptions, Overfitted};
use neuform_method::{BlendMode, Composition, Policy};
use serde::Serialize;
use std::path::{Path, PathBuf};

#[derive(Subcommand)]
pub enum EvalCommand {
    /// Edits of procedural shapes scored against their exact edited ground truth:
    /// IoU and Chamfer distance of NeuForm, the generalizable and the overfitted
    /// network, in joint and non-joint regions.
    Edit(EditEvalArgs),
}

#[derive(Args)]
pub struct EditEvalArgs {
    /// A folder of procedural shapes (`neuform data synth`), all of one category.
    #[arg(long)]
    data: PathBuf,
    /// How many shapes (the first by name).
    #[arg(long, default_value_t = 5)]
    count: usize,
    /// The generalizable model. Default: the shipped one for the category.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Output folder: report.md, scores.json, one PNG per case, overfitted files.
    #[arg(long)]
    out: PathBuf,
    /// Overfitting steps per shape.
    #[arg(long, default_value_t = OverfitOptions::default().steps)]
    steps: usize,
    /// Also score the ablations (occupancy blending, f^x only, f^o only).
    #[arg(long)]
    ablations: bool,
    /// Marching-cubes resolution of the scored meshes.
    #[arg(long, default_value_t = 128)]
    resolution: usize,
    #[arg(long)]
    cuda: bool,
}

pub fn run(c: EvalCommand) -> Result<()> {
    match c {
        EvalCommand::Edit(a) => run_edit(a),
    }
}

#[derive(Serialize)]
struct EditEvalReport {
    model: String,
    model_hash: String,
    category: String,
    overfit: OverfitOptions,
    options: EvalOptions,
    cases: Vec<CaseScores>,
    overfit_seconds: Vec<(String, f64)>,
    mean: Vec<(String, Regions, Regions)>,
}

/// Loads the cached overfitted file of a shape when it was made with the
/// same model and options, or overfits again.
fn cached_overfit(general: &neuform_model::checkpoint::LoadedModel, shape: &neuform_data::prepare::PreparedShape, options: &OverfitOptions, path: &Path) -> Result<Overfitted> {
    if let Ok(o) = Overfitted::load(path, general) {
        if o.record.options == *options && o.check_shape(&shape.id, &shape.cuboids).is_ok() {
            return Ok(o);
        }
    }
    let o = overfit_with_progress(general, shape, options)?;
    o.save(path).map_err(anyhow::Error::msg)?;
    Ok(o)
}

fn run_edit(a: EditEvalArgs) -> Result<()> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(&a.data)
        .with_context(|| format!("listing {}", a.data.display()))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("procedural.json").exists())
        .collect();
    dirs.sort();
    dirs.truncate(a.count);
    if dirs.is_empty() {
        bail!("{} holds no procedural shapes (make some with `neuform data synth`)", a.data.display());
    }
    std::fs::create_dir_all(a.out.join("overfits"))?;
    let first = neuform_data::partnet::read_shape(&dirs[0])?;
    let category = first.category.clone();
    let general = model_for(&a.model, &category, a.cuda)?;
    let overfit_options = OverfitOptions { steps: a.steps, ..Default::default() };
    let options = EvalOptions { resolution: a.resolution, ..Default::default() };
    let mut variants = vec![Variant::Generalizable, Variant::Overfitted, Variant::NeuForm(BlendMode::Parameters)];
    if a.ablations {
        variants.extend([Variant::NeuForm(BlendMode::Occupancy), Variant::NeuForm(BlendMode::QueryOnly), Variant::NeuForm(BlendMode::OccupancyOnly)]);
    }
    let mut cases = Vec::new();
    let mut overfit_seconds = Vec::new();
    let bar = progress(dirs.len() as u64, "eval edit");
    for (k, dir) in dirs.iter().enumerate() {
        let shape = neuform_data::partnet::read_shape(dir)?;
        if shape.category != category {
            bail!("{}: a {} among {}s; one category per run", dir.display(), shape.category, category);
        }
        let procedural = shape.procedural.clone().ok_or_else(|| anyhow::anyhow!("{}: no generator parameters", dir.display()))?;
        let prepared = neuform_data::prepare::prepare_shape(&shape, &Default::default())?;
        let Some((label, edit)) = pick_edit(&category, &prepared.part_names, k) else {
            bar.suspend(|| tracing::warn!("{}: none of the {category} edits applies (parts: {})", prepared.id, prepared.part_names.join(", ")));
            continue;
        };
        let o = bar.suspend(|| cached_overfit(&general, &prepared, &overfit_options, &a.out.join("overfits").join(format!("{}.safetensors", prepared.id))))?;
        overfit_seconds.push((prepared.id.clone(), o.record.seconds));
        let scores = score_edit(&general, &o, &prepared, &procedural, label, &edit, &variants, &options).map_err(anyhow::Error::msg)?;
        // A picture: truth, generalizable, NeuForm, overfitted.
        let (comp, edited) = Composition::edit(&general, &o, &edit, Policy::All).map_err(anyhow::Error::msg)?;
        let mut truth = truth_mesh(&procedural, &prepared, &edited.maps, 128);
        output::label_by_nearest(&mut truth, &comp.cuboids);
        let mut meshes = vec![truth];
        for v in [Variant::Generalizable, Variant::NeuForm(BlendMode::Parameters), Variant::Overfitted] {
            let (mut m, _) = output::extract(&comp.field(v), 96);
            output::label_by_nearest(&mut m, &comp.cuboids);
            meshes.push(m);
        }
        let refs: Vec<&neuform_geometry::TriMesh> = meshes.iter().collect();
        write_png(&a.out.join(format!("{}.png", prepared.id)), &output::comparison_sheet(&refs, &comp.cuboids, 256))?;
        bar.suspend(|| {
            for v in &scores.variants {
                tracing::info!("{} ({label}) {:<24} IoU joint {:.3} non-joint {:.3} | CD x100 joint {:.3} non-joint {:.3}", prepared.id, v.variant, v.iou.joint, v.iou.non_joint, v.chamfer_x100.joint, v.chamfer_x100.non_joint);
            }
        });
        cases.push(scores);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let mean: Vec<(String, Regions, Regions)> = variants
        .iter()
        .map(|v| {
            let pick = |f: &dyn Fn(&neuform_method::evaluate::VariantScores) -> Regions| -> Vec<Regions> { cases.iter().flat_map(|c| c.variants.iter().filter(|s| s.variant == v.name()).map(f)).collect() };
            (v.name().to_string(), Regions::mean(&pick(&|s| s.iou)), Regions::mean(&pick(&|s| s.chamfer_x100)))
        })
        .collect();
    let report = EditEvalReport { model: general.dir.display().to_string(), model_hash: general.hash.clone(), category: category.clone(), overfit: overfit_options, options, cases, overfit_seconds, mean };
    neuform_geometry::write_atomic(&a.out.join("scores.json"), &serde_json::to_vec_pretty(&report)?)?;
    let md = markdown(&report);
    neuform_geometry::write_atomic(&a.out.join("report.md"), md.as_bytes())?;
    println!("{md}");
    Ok(())
}

fn markdown(r: &EditEvalReport) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "# Edits of procedural {}s against the exact edited ground truth\n", r.category);
    let _ = writeln!(s, "Model `{}` (hash {}); {} shapes; overfitting {} steps; meshes at {}^3. IoU at {} uniform + {} near-surface points; Chamfer distance (mean squared, both ways, x10^2) between up to {} / {} surface samples per mesh in non-joint / joint regions. Joint = lambda >= 0.5 (policy `all`); \"all\" = the unweighted mean of the two regions.\n",
        r.model, r.model_hash, r.cases.len(), r.overfit.steps, r.options.resolution, r.options.iou_uniform_points, r.options.iou_near_points, r.options.chamfer_non_joint, r.options.chamfer_joint);
    let _ = writeln!(s, "## Mean over shapes\n\n| variant | IoU joint | IoU non-joint | IoU all | CD joint | CD non-joint | CD all |\n|---|---|---|---|---|---|---|");
    for (v, i, c) in &r.mean {
        let _ = writeln!(s, "| {v} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} | {:.3} |", i.joint, i.non_joint, i.all, c.joint, c.non_joint, c.all);
    }
    let _ = writeln!(s, "\n## Cases\n\n| shape | edit | changed parts | joint fraction | variant | IoU joint | IoU non-joint | CD joint | CD non-joint |\n|---|---|---|---|---|---|---|---|---|");
    for c in &r.cases {
        for v in &c.variants {
            let _ = writeln!(s, "| {} | {} | {} | {:.2} | {} | {:.3} | {:.3} | {:.3} | {:.3} |", c.shape, c.edit, c.changed_parts.len(), c.joint_fraction, v.variant, v.iou.joint, v.iou.non_joint, v.chamfer_x100.joint, v.chamfer_x100.non_joint);
        }
    }
    let _ = writeln!(s, "\nPictures: `<shape>.png`, columns truth, generalizable, NeuForm, overfitted (meshes at 96^3); rows three-quarter and side view.\n\nOverfitting seconds per shape:");
    for (id, secs) in &r.overfit_seconds {
        let _ = writeln!(s, "- {id}: {secs:.1} s");
    }
    s
}
