//! `neuform eval`: the paper's measurements as commands. Each writes
//! `report.md` (tables), `scores.json` (every number and the settings) and
//! PNG sheets of the cases into one folder; the same seed gives the same
//! numbers.

use crate::data::{bars, progress};
use crate::method::{model_for, overfit_with_progress};
use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use neuform_data::prepare::PreparedShape;
use neuform_geometry::render::write_png;
use neuform_geometry::TriMesh;
use neuform_method::compose::Variant;
use neuform_method::edit::EditCases;
use neuform_method::evaluate::{
    edited_target, hard_edits, pick_edit, score_edit, score_reconstruction, score_undo, CaseScores, EvalOptions,
    GeneratedShape, Regions, VariantScores,
};
use neuform_method::output;
use neuform_method::overfit::{OverfitOptions, Overfitted};
use neuform_method::{BlendMode, Composition, Policy};
use neuform_model::checkpoint::LoadedModel;
use serde::Serialize;
use std::path::{Path, PathBuf};

#[derive(Subcommand)]
pub enum EvalCommand {
    /// The paper's Table 1 protocol: shapes overfitted and reconstructed as they are;
    /// generalizable, overfitted and NeuForm against the prepared ground truth.
    Reconstruct(EvalArgs),
    /// Edits: `--protocol generator` scores procedural edits against their exact edited
    /// ground truth; `--protocol inverse` (works on PartNet) overfits the edited
    /// configuration and undoes the edit (supplement, Table S1).
    Edit(EditEvalArgs),
    /// Ablations on edits: direct occupancy blending, f^x-only and f^o-only blending,
    /// the `changed` policy, and the kernel radius.
    Ablate(EvalArgs),
}

#[derive(Args, Clone)]
pub struct EvalArgs {
    /// A folder of shape folders in PartNet's layout (real, or procedural from `neuform data synth`).
    #[arg(long)]
    data: PathBuf,
    /// How many shapes (the first by name).
    #[arg(long, default_value_t = 5)]
    count: usize,
    /// The generalizable model. Default: the shipped one for the category.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Output folder: report.md, scores.json, a PNG per case, the overfitted files (reused when they match).
    #[arg(long)]
    out: PathBuf,
    /// Overfitting steps per shape.
    #[arg(long, default_value_t = OverfitOptions::default().steps)]
    steps: usize,
    /// Marching-cubes resolution of the scored meshes.
    #[arg(long, default_value_t = 128)]
    resolution: usize,
    /// Every sample count (the paper's by default) times this: below 1 for quick runs.
    #[arg(long, default_value_t = 1.0)]
    sample_fraction: f64,
    /// Marching-cubes resolution of a procedural truth's surface.
    #[arg(long, default_value_t = 128)]
    truth_resolution: usize,
    /// Seed of every sample drawn.
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Shapes evaluated at once, each on one libtorch thread (1: one shape at
    /// a time on all of libtorch's threads). At equal libtorch thread counts
    /// (OMP_NUM_THREADS=1) the numbers do not depend on it.
    #[arg(long, default_value_t = 1)]
    jobs: usize,
    /// Edits and ablations: which built-in edits each shape gets. `mild`: one
    /// per shape, cycling through the category's list (legs 1.3x, back 1.25x,
    /// ...); `hard`: every applicable one of the harder list (legs 1.5x and
    /// 1.7x, back 1.3x taller, back up 0.12 and tilted 12 degrees, seat 1.3x
    /// wider, arms apart; table legs 1.5x, top 1.3x; lamp pole 1.5x, shade 1.3x).
    #[arg(long, value_enum, default_value_t = EditSet::Mild)]
    edit_set: EditSet,
    /// Edits and ablations: a file of labelled edit cases instead of the
    /// built-in ones; every case whose parts a shape has is scored on it.
    /// `[[case]]` with `label = "..."` and `[[case.edit]]` entries in the
    /// format of `neuform edit`'s files.
    #[arg(long)]
    edits: Option<PathBuf>,
    #[arg(long)]
    cuda: bool,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum EditSet {
    Mild,
    Hard,
}

#[derive(Args)]
pub struct EditEvalArgs {
    #[command(flatten)]
    common: EvalArgs,
    /// generator (procedural shapes only) or inverse (any shapes).
    #[arg(long, default_value = "generator")]
    protocol: String,
}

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

#[derive(Clone, Copy, PartialEq, Eq)]
enum Protocol {
    Reconstruct,
    Generator,
    Inverse,
    Ablate,
}

impl Protocol {
    fn title(self) -> &'static str {
        match self {
            Protocol::Reconstruct => "Reconstruction (the paper's Table 1 protocol)",
            Protocol::Generator => "Edits of procedural shapes against their exact edited ground truth",
            Protocol::Inverse => {
                "Edits by the inverse protocol (overfit the edited configuration, undo the edit; supplement Table S1)"
            }
            Protocol::Ablate => "Ablations on procedural edits (exact edited ground truth)",
        }
    }
}

#[derive(Serialize)]
struct Report {
    protocol: String,
    model: String,
    model_hash: String,
    category: String,
    overfit: OverfitOptions,
    options: EvalOptions,
    cases: Vec<CaseScores>,
    overfit_seconds: Vec<(String, f64)>,
    /// Per variant: mean IoU, CD, EMD, SDF.
    mean: Vec<(String, [Regions; 4])>,
    /// Per variant: loose pieces and reach over the cases.
    structure: Vec<(String, Structure)>,
}

/// Whether the parts hold together: over a variant's cases, how many have
/// more pieces than their truth, and how far edited parts reach.
#[derive(Serialize)]
struct Structure {
    cases: usize,
    /// Cases whose mesh has more pieces than the truth's surface.
    loose_cases: usize,
    /// Cases with at least one edited part (reach is defined).
    reach_cases: usize,
    /// Mean and largest |worst reach| over those cases.
    mean_abs_reach: f64,
    max_abs_reach: f64,
    /// Cases with a part covered less than half, those parts in all, and the
    /// truth parts they are counted among.
    lost_part_cases: usize,
    lost_parts: usize,
    parts: usize,
    /// The mean of every part's coverage.
    mean_coverage: f64,
}

impl Structure {
    fn of(scores: &[(&CaseScores, &VariantScores)]) -> Self {
        let reach: Vec<f64> =
            scores.iter().filter(|(_, v)| !v.reach.is_empty()).map(|(_, v)| v.worst_reach().abs()).collect();
        Structure {
            cases: scores.len(),
            loose_cases: scores.iter().filter(|(c, v)| v.pieces > c.truth_pieces).count(),
            reach_cases: reach.len(),
            mean_abs_reach: if reach.is_empty() { f64::NAN } else { reach.iter().sum::<f64>() / reach.len() as f64 },
            max_abs_reach: reach.iter().copied().fold(f64::NAN, f64::max),
            lost_part_cases: scores.iter().filter(|(_, v)| v.lost_parts > 0).count(),
            lost_parts: scores.iter().map(|(_, v)| v.lost_parts).sum(),
            parts: scores.iter().map(|(_, v)| v.coverage.iter().filter(|c| c.is_finite()).count()).sum(),
            mean_coverage: neuform_method::evaluate::finite_mean(
                scores.iter().flat_map(|(_, v)| v.coverage.iter().copied()),
            ),
        }
    }
}

/// The parts a variant lost (coverage below half), as `index name (coverage)`, or `-`.
fn lost_names(c: &CaseScores, v: &VariantScores) -> String {
    let lost: Vec<String> =
        v.lost().map(|(i, x)| format!("{i} {} ({x:.2})", c.part_names.get(i).map_or("?", String::as_str))).collect();
    if lost.is_empty() {
        "-".into()
    } else {
        lost.join(", ")
    }
}

/// Loads the overfitted file at `path` when it was made with this model,
/// these options and this part set; otherwise overfits `target` and saves it.
fn cached_overfit(
    generalizable: &LoadedModel,
    prepared: &PreparedShape,
    options: &OverfitOptions,
    path: &Path,
) -> Result<Overfitted> {
    if let Some(o) = Overfitted::load_matching(path, generalizable, prepared, options) {
        return Ok(o);
    }
    let o = overfit_with_progress(generalizable, prepared, options)?;
    o.save(path)?;
    Ok(o)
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

/// The paper's own figures (PartNet chairs), printed as a labelled reference.
#[allow(clippy::approx_constant)] // 0.318 is the paper's number, not 1/pi
fn paper_rows(p: Protocol) -> &'static [(&'static str, [f64; 9])] {
    // Joint CD, EMD, SDF; non-joint CD, EMD, SDF; all CD, EMD, SDF.
    match p {
        Protocol::Reconstruct => &[
            ("paper: generalizable", [0.390, 84.27, 2.109, 0.523, 117.81, 5.208, 0.457, 101.04, 3.659]),
            ("paper: overfitted", [0.318, 78.54, 2.198, 0.157, 80.45, 2.644, 0.238, 79.50, 2.471]),
            ("paper: NeuForm", [0.253, 78.05, 1.814, 0.334, 88.53, 2.538, 0.293, 83.29, 2.176]),
        ],
        _ => &[
            ("paper: generalizable", [0.052, 48.07, 0.745, 0.042, 72.31, 1.751, 0.047, 60.19, 1.248]),
            ("paper: overfitted", [0.110, 64.89, 1.159, 0.020, 69.12, 0.687, 0.065, 67.00, 0.923]),
            ("paper: NeuForm", [0.052, 49.72, 0.642, 0.019, 62.66, 0.684, 0.036, 56.19, 0.663]),
        ],
    }
}

fn run_protocol(a: &EvalArgs, protocol: Protocol) -> Result<()> {
    let dirs = shape_dirs(&a.data, a.count)?;
    let first = neuform_data::partnet::read_shape(&dirs[0])?;
    let category = first.category.clone();
    let generalizable = model_for(&a.model, &category, a.cuda)?;
    let overfit_options = OverfitOptions { steps: a.steps, ..Default::default() };
    if !(a.sample_fraction > 0.0 && a.sample_fraction <= 1.0) {
        bail!("--sample-fraction {} must lie in (0, 1]", a.sample_fraction);
    }
    let options = EvalOptions {
        resolution: a.resolution,
        truth_resolution: a.truth_resolution,
        seed: a.seed,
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
    let ctx = ShapeContext {
        a,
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

/// What every shape's evaluation shares.
struct ShapeContext<'a> {
    a: &'a EvalArgs,
    protocol: Protocol,
    category: &'a str,
    overfit_options: &'a OverfitOptions,
    options: &'a EvalOptions,
    variants: &'a [Variant],
    cases: Option<&'a EditCases>,
}

impl ShapeContext<'_> {
    /// The labelled edits a shape is scored on (see `--edit-set` and `--edits`).
    fn edits_for(&self, k: usize, prepared: &PreparedShape) -> Vec<(String, neuform_method::EditFile)> {
        let names = &prepared.part_names;
        match (self.cases, self.a.edit_set) {
            (Some(cases), _) => cases.applicable(names),
            (None, EditSet::Hard) => hard_edits(self.category, names, &prepared.cuboids),
            (None, EditSet::Mild) => {
                pick_edit(self.category, names, k).map(|(l, e)| vec![(l.to_string(), e)]).unwrap_or_default()
            }
        }
    }
}

struct ShapeResult {
    cases: Vec<CaseScores>,
    overfit_seconds: (String, f64),
}

/// Overfits (or loads) and scores the `k`-th shape; `None` when it is skipped.
fn eval_shape(ctx: &ShapeContext, generalizable: &LoadedModel, k: usize, dir: &Path) -> Result<Option<ShapeResult>> {
    let ShapeContext { a, protocol, category, overfit_options, options, variants, .. } = *ctx;
    let mut seconds;
    let shape = neuform_data::partnet::read_shape(dir)?;
    if shape.category != category {
        bail!("{}: a {} among {}s; one category per run", dir.display(), shape.category, category);
    }
    let prepared = neuform_data::prepare::prepare_shape(&shape, &Default::default())?;
    if prepared.cuboids.len() > generalizable.config.model.max_parts {
        bars().suspend(|| {
            tracing::warn!(
                "{}: {} parts, more than the model's {}; skipped",
                prepared.id,
                prepared.cuboids.len(),
                generalizable.config.model.max_parts
            )
        });
        return Ok(None);
    }
    let overfit_path = |suffix: &str| a.out.join("overfits").join(format!("{}{suffix}.safetensors", prepared.id));
    let mut scored: Vec<CaseScores> = Vec::new();
    match protocol {
        Protocol::Reconstruct => {
            let o = cached_overfit(generalizable, &prepared, overfit_options, &overfit_path(""))?;
            seconds = o.record.seconds;
            scored.push(score_reconstruction(generalizable, &o, &prepared, variants, options)?);
            picture(
                generalizable,
                &o,
                None,
                Some(prepared.surface.clone()),
                a.resolution,
                &a.out.join(format!("{}.png", prepared.id)),
            )?;
        }
        Protocol::Generator | Protocol::Ablate => {
            let Some(procedural) = shape.procedural.clone() else {
                bail!("{}: not a procedural shape; use --protocol inverse for other shapes", dir.display())
            };
            let edits = ctx.edits_for(k, &prepared);
            if edits.is_empty() {
                no_edit_applies(&prepared, category);
                return Ok(None);
            }
            let o = cached_overfit(generalizable, &prepared, overfit_options, &overfit_path(""))?;
            seconds = o.record.seconds;
            let generated = GeneratedShape { prepared: &prepared, procedural: &procedural };
            for (j, (label, edit)) in edits.iter().enumerate() {
                scored.push(score_edit(generalizable, &o, generated, (label, edit), variants, options)?);
                if protocol == Protocol::Ablate {
                    scored.extend(ablations(generalizable, &o, generated, (label, edit), options)?);
                }
                let (_, edited) = Composition::edit(generalizable, &o, edit, Policy::All)?;
                picture(
                    generalizable,
                    &o,
                    Some(edit),
                    Some(generated.truth_mesh(&edited.maps, a.truth_resolution)),
                    a.resolution,
                    &a.out.join(picture_name(&prepared.id, j, edits.len())),
                )?;
            }
        }
        Protocol::Inverse => {
            let edits = ctx.edits_for(k, &prepared);
            if edits.is_empty() {
                no_edit_applies(&prepared, category);
                return Ok(None);
            }
            seconds = 0.0;
            for (j, (label, edit)) in edits.iter().enumerate() {
                let edited = edit.apply(&prepared.cuboids, &prepared.part_names)?;
                let target_shape = edited_target(&prepared, &edited);
                let suffix = if edits.len() == 1 { "-edited".to_string() } else { format!("-edited-{j}") };
                let o = cached_overfit(generalizable, &target_shape, overfit_options, &overfit_path(&suffix))?;
                seconds += o.record.seconds;
                scored.push(score_undo(
                    generalizable,
                    &o,
                    &prepared,
                    &edited,
                    &format!("undo {label}"),
                    variants,
                    options,
                )?);
                // The edited shape's overfitted network, its parts back where they were.
                let comp = Composition::placed(generalizable, &o, &prepared.cuboids, &edited.changed, Policy::All)?;
                sheet_of(
                    &comp,
                    Some(prepared.surface.clone()),
                    a.resolution,
                    &a.out.join(picture_name(&prepared.id, j, edits.len())),
                )?;
            }
        }
    }
    bars().suspend(|| {
        for c in &scored {
            for v in &c.variants {
                tracing::info!("{} ({}) {:<26} CD x100 {:.3} / {:.3}  EMD {:.1} / {:.1}  SDF x100 {:.3} / {:.3}  IoU {:.3} / {:.3}  (joint / non-joint)", c.shape, c.edit, v.variant, v.chamfer_x100.joint, v.chamfer_x100.non_joint, v.emd.joint, v.emd.non_joint, v.sdf_x100.joint, v.sdf_x100.non_joint, v.iou.joint, v.iou.non_joint);
            }
        }
    });
    Ok(Some(ShapeResult { cases: scored, overfit_seconds: (prepared.id.clone(), seconds) }))
}

fn no_edit_applies(prepared: &PreparedShape, category: &str) {
    bars().suspend(|| {
        tracing::warn!(
            "{}: none of the {category} edits applies (parts: {})",
            prepared.id,
            prepared.part_names.join(", ")
        )
    });
}

/// `<shape>.png` for a shape's only case, `<shape>-<k>.png` for its k-th of several.
fn picture_name(id: &str, k: usize, of: usize) -> String {
    if of == 1 {
        format!("{id}.png")
    } else {
        format!("{id}-{k}.png")
    }
}

/// The ablations beyond blending modes: the `changed` policy, and the
/// blending field's kernel radius (the networks keep the rho they were
/// trained with; only lambda's radius changes).
fn ablations(
    generalizable: &LoadedModel,
    o: &Overfitted,
    shape: GeneratedShape,
    (label, edit): (&str, &neuform_method::EditFile),
    options: &EvalOptions,
) -> Result<Vec<CaseScores>> {
    let prepared = shape.prepared;
    let mut out = Vec::new();
    // Regions are split by the standard field (policy all, the model's rho) for every row.
    let (standard, edited) = Composition::edit(generalizable, o, edit, Policy::All)?;
    let truth_shape = shape.edited_truth(&edited.maps);
    let rows: [(&str, Policy, Option<f64>); 3] = [
        ("neuform (policy changed)", Policy::Changed, None),
        ("neuform (blending rho 0.2)", Policy::All, Some(0.2)),
        ("neuform (blending rho 0.5)", Policy::All, Some(0.5)),
    ];
    for (name, policy, rho) in rows {
        let (mut comp, _) = Composition::edit(generalizable, o, edit, policy)?;
        if let Some(r) = rho {
            comp.field.rho = r;
        }
        let mut rng = neuform_method::evaluate::case_rng(options, &prepared.id);
        let truth = neuform_method::evaluate::Truth::procedural(
            &truth_shape,
            options.truth_resolution,
            options.volume_points,
            &mut rng,
        );
        let mut scores = neuform_method::evaluate::score(
            &comp,
            &standard.field,
            &truth,
            &[Variant::NeuForm(BlendMode::Parameters)],
            options,
            &mut rng,
        )?;
        scores[0].variant = name.into();
        out.push(CaseScores {
            shape: prepared.id.clone(),
            edit: label.into(),
            changed_parts: Vec::new(),
            joint_fraction: f64::NAN,
            truth_pieces: truth.surface.pieces(neuform_method::evaluate::PIECE_MIN_AREA_SHARE),
            part_names: comp.names(),
            variants: scores,
        });
    }
    Ok(out)
}

/// A case's picture: truth, generalizable, NeuForm, overfitted (meshes at 96^3).
fn picture(
    generalizable: &LoadedModel,
    o: &Overfitted,
    edit: Option<&neuform_method::EditFile>,
    truth: Option<TriMesh>,
    resolution: usize,
    path: &Path,
) -> Result<()> {
    let comp = match edit {
        Some(e) => Composition::edit(generalizable, o, e, Policy::All)?.0,
        None => Composition::unedited(generalizable, o, Policy::All)?,
    };
    sheet_of(&comp, truth, resolution, path)
}

fn sheet_of(comp: &Composition, truth: Option<TriMesh>, resolution: usize, path: &Path) -> Result<()> {
    let mut meshes: Vec<TriMesh> = Vec::new();
    if let Some(mut t) = truth {
        output::label_by_nearest(&mut t, &comp.cuboids());
        meshes.push(t);
    }
    for v in [Variant::Generalizable, Variant::NeuForm(BlendMode::Parameters), Variant::Overfitted] {
        let (mut m, _) = output::extract(&comp.field(v), comp.extent(), resolution.min(96));
        output::label_by_nearest(&mut m, &comp.cuboids());
        meshes.push(m);
    }
    let refs: Vec<&TriMesh> = meshes.iter().collect();
    write_png(path, &output::comparison_sheet(&refs, &comp.cuboids(), 256))?;
    Ok(())
}

fn markdown(r: &Report, protocol: Protocol) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let o = &r.options;
    let _ = writeln!(s, "# {}: {}s\n", r.protocol, r.category);
    let _ = writeln!(
        s,
        "Model `{}` (hash {}); {} cases; overfitting {} steps; meshes at {}^3. Joint regions: lambda >= 0.5 (policy `all`); \"all\" = the unweighted mean of the two regions. CD: mean squared nearest-neighbour distance both ways, summed, x10^2, on up to {} / {} surface samples (non-joint / joint). EMD: sum of matched distances over {} points per region. SDF: mean absolute error x10^2 at up to {} / {} points drawn like the training queries, both sides measured as the distance to their surface signed by inside/outside. IoU at the same points. Ablation rows are split into regions by the same (policy `all`) field.\n",
        r.model, r.model_hash, r.cases.len(), r.overfit.steps, o.resolution, o.chamfer_non_joint, o.chamfer_joint, o.emd_points, o.sdf_non_joint, o.sdf_joint
    );
    let _ = writeln!(s, "## Mean over cases\n\n| variant | joint CD | joint EMD | joint SDF | non-joint CD | non-joint EMD | non-joint SDF | all CD | all EMD | all SDF | IoU joint | IoU non-joint |\n|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (v, [iou, cd, emd, sdf]) in &r.mean {
        let _ = writeln!(
            s,
            "| {v} | {:.3} | {:.2} | {:.3} | {:.3} | {:.2} | {:.3} | {:.3} | {:.2} | {:.3} | {:.3} | {:.3} |",
            cd.joint,
            emd.joint,
            sdf.joint,
            cd.non_joint,
            emd.non_joint,
            sdf.non_joint,
            cd.all,
            emd.all,
            sdf.all,
            iou.joint,
            iou.non_joint
        );
    }
    let undefined = neuform_method::evaluate::undefined_rows(&r.cases);
    if !undefined.is_empty() {
        let _ = writeln!(
            s,
            "\nLeft out of these means: {} case rows with an undefined figure (a region without points): {}.",
            undefined.len(),
            undefined.join("; ")
        );
    }
    let _ = writeln!(
        s,
        "\n## Do the parts hold?\n\nLoose: cases whose mesh has more connected pieces (each at least {:.1}% of the mesh's area) than the truth's surface. Reach: per edited part and axis of its edited cuboid, how far the output's extent falls short of the truth's (positive) or overshoots it (negative), at the worse end; per case the worst part and axis. Coverage: per part, the fraction of the truth part's surface samples within 0.01 (or one marching-cubes cell, if coarser) of the output's surface; a part covered less than half is lost.\n\n| variant | cases | loose cases | cases with edited parts | mean abs reach | max abs reach | mean part coverage | cases with a lost part | lost parts (of all) |\n|---|---|---|---|---|---|---|---|---|",
        100.0 * neuform_method::evaluate::PIECE_MIN_AREA_SHARE
    );
    for (v, st) in &r.structure {
        let _ = writeln!(
            s,
            "| {v} | {} | {} | {} | {:.4} | {:.4} | {:.3} | {} | {} ({}) |",
            st.cases,
            st.loose_cases,
            st.reach_cases,
            st.mean_abs_reach,
            st.max_abs_reach,
            st.mean_coverage,
            st.lost_part_cases,
            st.lost_parts,
            st.parts
        );
    }
    let _ = writeln!(s, "\nReference, not ours: the paper's figures on PartNet chairs ({}), trained at width 512 for 33 hours:\n\n| paper's row | joint CD | joint EMD | joint SDF | non-joint CD | non-joint EMD | non-joint SDF | all CD | all EMD | all SDF |\n|---|---|---|---|---|---|---|---|---|---|", if protocol == Protocol::Reconstruct { "Table 1" } else { "Table S1, edits by the inverse protocol" });
    for (name, v) in paper_rows(protocol) {
        let _ = writeln!(s, "| {name} | {} |", v.iter().map(|x| format!("{x}")).collect::<Vec<_>>().join(" | "));
    }
    let _ = writeln!(s, "\n## Cases\n\n| shape | case | joint fraction | variant | CD joint | CD non-joint | EMD joint | EMD non-joint | SDF joint | SDF non-joint | IoU joint | IoU non-joint | pieces (truth) | worst reach | lost parts |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for c in &r.cases {
        for v in &c.variants {
            let _ = writeln!(
                s,
                "| {} | {} | {:.2} | {} | {:.3} | {:.3} | {:.1} | {:.1} | {:.3} | {:.3} | {:.3} | {:.3} | {} ({}) | {:.4} | {} |",
                c.shape,
                c.edit,
                c.joint_fraction,
                v.variant,
                v.chamfer_x100.joint,
                v.chamfer_x100.non_joint,
                v.emd.joint,
                v.emd.non_joint,
                v.sdf_x100.joint,
                v.sdf_x100.non_joint,
                v.iou.joint,
                v.iou.non_joint,
                v.pieces,
                c.truth_pieces,
                v.worst_reach(),
                lost_names(c, v)
            );
        }
    }
    let _ = writeln!(s, "\nPictures: `<shape>.png`, columns truth, generalizable, NeuForm, overfitted (meshes at 96^3); rows three-quarter and side view.\n\nOverfitting seconds per shape:");
    for (id, secs) in &r.overfit_seconds {
        let _ = writeln!(s, "- {id}: {secs:.1} s");
    }
    s
}
