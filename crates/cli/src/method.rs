//! `neuform overfit`, `neuform edit` and `neuform mix`, and the result
//! folders they (and `neuform demo`) write.

use crate::data::progress;
use crate::model::{load_model, shipped_model};
use anyhow::{anyhow, bail, Context, Result};
use clap::Args;
use neuform_data::prepare::PreparedShape;
use neuform_geometry::render::write_png;
use neuform_geometry::{FolderWriter, TriMesh};
use neuform_method::compose::{Composition, CompositionSpec, Placement, SwapSpec, Variant};
use neuform_method::edit::{EditFile, PartRef};
use neuform_method::output;
use neuform_method::overfit::{overfit, read_record, OverfitOptions, OverfitTarget, Overfitted};
use neuform_method::{BlendMode, MethodDefaults, MethodOverrides, Policy};
use neuform_model::checkpoint::LoadedModel;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::time::Instant;

#[derive(Args)]
pub struct OverfitArgs {
    /// A prepared shape folder (`neuform data prepare`).
    #[arg(long)]
    shape: PathBuf,
    /// The generalizable model. Default: the shipped one for the shape's category.
    #[arg(long)]
    model: Option<PathBuf>,
    /// The overfitted file to write (safetensors).
    #[arg(long)]
    out: PathBuf,
    /// Optimizer steps (4096 query points each).
    #[arg(long, default_value_t = OverfitOptions::default().steps)]
    steps: usize,
    /// Adam's step size, falling exponentially to a tenth of itself by the last step.
    #[arg(long, default_value_t = OverfitOptions::default().learning_rate)]
    learning_rate: f64,
    #[command(flatten)]
    joint: JointThresholdArg,
    #[command(flatten)]
    ends: KeptEndsArg,
    #[command(flatten)]
    mined: MinedPointsArg,
    /// The share of each step's query points drawn from the joint regions, with the
    /// generalizable network's occupancy as their target instead of the ground truth left
    /// out; 0 leaves the joint regions free, as the paper does.
    #[arg(long, default_value_t = OverfitOptions::default().joint_distillation)]
    joint_distillation: f64,
    /// Only joint points whose blending factor is at least this are distilled
    /// (`--joint-distillation`); the blended band below stays free.
    #[arg(long, default_value_t = OverfitOptions::default().distilled_from)]
    distilled_from: f64,
    /// Query points per step, beyond the prepared samples, where the shape is known to be empty
    /// (outside the box around it, in its parts' cuboids and the extraction cube).
    #[arg(long, default_value_t = OverfitOptions::default().empty_points)]
    empty_points: usize,
    /// Steps of fitting each part's feature vector to the shape first (every weight frozen),
    /// from the encoder's: the paper's auto-decoder alternative. The generalizable network,
    /// NeuForm's joints and every edit then see the fitted features; 0: the encoder's alone.
    #[arg(long, default_value_t = OverfitOptions::default().latent_steps)]
    latent_steps: usize,
    /// Adam's step size for `--latent-steps`.
    #[arg(long, default_value_t = OverfitOptions::default().latent_learning_rate)]
    latent_learning_rate: f64,
    #[arg(long)]
    cuda: bool,
}

pub fn model_for(model: &Option<PathBuf>, category: &str, cuda: bool) -> Result<LoadedModel> {
    let dir = model.clone().unwrap_or_else(|| shipped_model(category));
    if !neuform_model::checkpoint::is_model(&dir) {
        bail!("no model at {} (train one with `neuform train`, or pass --model)", dir.display());
    }
    load_model(&dir, cuda)
}

/// Overfits with a progress bar; returns the result and its seconds.
pub fn overfit_with_progress(
    generalizable: &LoadedModel,
    shape: &PreparedShape,
    options: &OverfitOptions,
) -> Result<Overfitted> {
    let target = OverfitTarget::from_prepared(shape, generalizable.vs.device());
    let bar = progress(options.steps as u64, &format!("overfit {}", shape.id));
    let result = overfit(generalizable, &target, options, |_, loss| {
        bar.inc(1);
        bar.set_message(format!("overfit {} loss {loss:.4}", shape.id));
    })?;
    bar.finish_and_clear();
    let r = &result.record;
    crate::data::bars().suspend(|| tracing::info!(
        "{}: {} steps in {:.1} s, IoU on the training points {:.3}{} -> {:.3} ({} points, {} joint points left out{})",
        r.shape_id,
        r.options.steps,
        r.seconds,
        r.iou_before,
        r.iou_latents_fitted.map(|f| format!(" (part features fitted {} steps: {f:.3})", r.options.latent_steps)).unwrap_or_default(),
        r.iou_after,
        r.training_points,
        r.joint_points_left_out,
        if r.options.mined_points > 0 { format!(", {} mistakes mined", r.mined) } else { String::new() }
    ));
    Ok(result)
}

pub fn run_overfit(a: OverfitArgs) -> Result<()> {
    let shape = neuform_data::prepare::load(&a.shape)?;
    let generalizable = model_for(&a.model, &shape.category, a.cuda)?;
    let overrides = MethodOverrides {
        joint_threshold: a.joint.joint_threshold,
        kept_ends: a.ends.kept_ends,
        mined_points: a.mined.mined_points,
        ..MethodOverrides::default()
    };
    let defaults = MethodDefaults::read(&generalizable.dir)?.overridden(overrides)?;
    let options = defaults.applied(OverfitOptions {
        steps: a.steps,
        learning_rate: a.learning_rate,
        joint_distillation: a.joint_distillation,
        distilled_from: a.distilled_from,
        empty_points: a.empty_points,
        latent_steps: a.latent_steps,
        latent_learning_rate: a.latent_learning_rate,
        ..Default::default()
    });
    let result = overfit_with_progress(&generalizable, &shape, &options)?;
    if let Some(parent) = a.out.parent() {
        std::fs::create_dir_all(parent)?;
    }
    result.save(&a.out)?;
    tracing::info!("wrote {}", a.out.display());
    Ok(())
}

/// The command line's say over how NeuForm overfits and blends, each option
/// described once for every command that takes it; what it leaves out comes
/// from the model folder's `method.toml` ([`MethodDefaults`]).
#[derive(Args, Clone)]
pub(crate) struct MethodArgs {
    #[command(flatten)]
    joint: JointThresholdArg,
    #[command(flatten)]
    blending: PolicyArg,
    #[command(flatten)]
    ends: KeptEndsArg,
    #[command(flatten)]
    mined: MinedPointsArg,
}

impl MethodArgs {
    pub(crate) fn overrides(&self) -> MethodOverrides {
        MethodOverrides {
            joint_threshold: self.joint.joint_threshold,
            policy: self.blending.policy,
            kept_ends: self.ends.kept_ends,
            mined_points: self.mined.mined_points,
        }
    }
}

#[derive(Args, Clone)]
pub(crate) struct MinedPointsArg {
    /// Query points per overfitting step drawn from the network's own mistakes away from the
    /// shape's surface: every 50 steps points are drawn in the box around the shape, and those it
    /// puts inside though they lie outside the shape, at least two surface cells from it, are
    /// trained on as empty from then on. Clears specks of stray surface that no prepared sample
    /// is near. 0 is the paper's sampling. Default: the model folder's `method.toml` (the lamp
    /// model's 256), else 0.
    #[arg(long)]
    mined_points: Option<usize>,
}

#[derive(Args, Clone)]
pub(crate) struct JointThresholdArg {
    /// Overfitting leaves out the training points whose blending factor (policy all) is at
    /// least this: the joint regions, as the paper does (0.5). 1 leaves out only the points
    /// inside another part's cuboid (lambda 1), above 1 none: overfitting the joints keeps thin
    /// parts at joints (README, "Overfitting on every point, measured again"). Default: the
    /// model folder's `method.toml` (the chair model's 1), else the paper's 0.5.
    #[arg(long, allow_negative_numbers = true)]
    joint_threshold: Option<f64>,
}

#[derive(Args, Clone)]
pub(crate) struct PolicyArg {
    /// Which joints the blending field (Eq. 6) hands to the generalizable network. Default: the
    /// model folder's `method.toml` (the chair model's narrowed), else all (the paper's).
    #[arg(long, value_enum)]
    policy: Option<Policy>,
}

#[derive(Args, Clone)]
pub(crate) struct KeptEndsArg {
    /// How far in from each face of a scaled part's cuboid its overfitted side keeps the
    /// original scale when the shape is edited (the part's interior stretches to fit; each end
    /// at most a quarter of the part), e.g. 0.16, where the joint band ends; 0 stretches the
    /// part uniformly, as the paper does. Used only when blending: one overfitted file serves
    /// any. Default: the model folder's `method.toml` (the shipped table model's 0.16), else 0.
    #[arg(long, allow_negative_numbers = true)]
    kept_ends: Option<f64>,
}

/// Options shared by `edit` and `mix`.
#[derive(Args, Clone)]
pub struct ResultArgs {
    /// The generalizable model. Default: the shipped one for the category of the overfitted shape.
    #[arg(long)]
    model: Option<PathBuf>,
    /// Output folder.
    #[arg(long)]
    out: PathBuf,
    #[command(flatten)]
    blending: PolicyArg,
    /// How far in from each face of a scaled part's cuboid the overfitted side keeps the original
    /// scale (0: the uniform stretch), for every overfitted file blended. Default: each file's
    /// own, which `neuform overfit` took from the model folder's `method.toml`.
    #[arg(long, allow_negative_numbers = true)]
    kept_ends: Option<f64>,
    /// What is blended: parameters (NeuForm), query-only, occupancy-only, or occupancy (direct blending of the two fields).
    #[arg(long, value_enum, default_value_t = BlendMode::Parameters)]
    mode: BlendMode,
    /// Marching-cubes resolution.
    #[arg(long, default_value_t = 128)]
    resolution: usize,
    #[arg(long)]
    cuda: bool,
}

impl ResultArgs {
    fn parsed(&self) -> Result<BlendMode> {
        if self.resolution < 16 || self.resolution > 1024 {
            bail!("--resolution {} must lie between 16 and 1024", self.resolution);
        }
        Ok(self.mode)
    }

    /// `overfitted`, blending with `--kept-ends` where one was given.
    fn blending(&self, mut overfitted: Overfitted) -> Result<Overfitted> {
        if let Some(e) = self.kept_ends {
            overfitted.blend_with_kept_ends(e)?;
        }
        Ok(overfitted)
    }

    /// `--policy`, else the one `generalizable`'s folder asks for.
    fn policy(&self, generalizable: &LoadedModel) -> Result<Policy> {
        let overrides = MethodOverrides { policy: self.blending.policy, ..MethodOverrides::default() };
        Ok(MethodDefaults::read(&generalizable.dir)?.overridden(overrides)?.policy)
    }
}

#[derive(Args)]
pub struct EditArgs {
    /// The overfitted file of the shape to edit (`neuform overfit`).
    #[arg(long)]
    overfit: PathBuf,
    /// The edit file (TOML or JSON; see `neuform_method::edit` or the README).
    #[arg(long)]
    edit: PathBuf,
    /// Optionally the prepared shape, to check that the overfitted file is its own.
    #[arg(long)]
    shape: Option<PathBuf>,
    #[command(flatten)]
    result: ResultArgs,
}

/// Loads the model an overfitted file names (or `model`) and the file.
fn load_overfitted(path: &Path, model: &Option<PathBuf>, cuda: bool) -> Result<(LoadedModel, Overfitted)> {
    let record = read_record(path)?;
    let generalizable = model_for(model, &record.category, cuda)?;
    let overfitted = Overfitted::load(path, &generalizable)?;
    Ok((generalizable, overfitted))
}

/// Timings and sizes of one written result.
#[derive(Serialize, Deserialize, Debug, Default, Clone)]
pub struct ResultReport {
    pub parts: usize,
    pub changed_parts: Vec<String>,
    pub policy: String,
    pub mode: String,
    pub resolution: usize,
    /// (variant, triangles, field evaluations, seconds)
    pub meshes: Vec<(String, usize, usize, f64)>,
    pub pictures_seconds: f64,
}

/// Extracts NeuForm's, the generalizable and the overfitted meshes of a
/// composition and writes them with the pictures and the `extra` files
/// into the folder `out`, whole: an older `out` is replaced at the end, never
/// left half old and half new ([`FolderWriter`]).
pub(crate) fn write_result(
    c: &Composition,
    mode: BlendMode,
    resolution: usize,
    out: &Path,
    extra: &[(&str, Vec<u8>)],
) -> Result<(ResultReport, TriMesh)> {
    let folder = FolderWriter::new(out)?;
    // Errors name the folder asked for, not its temporary sibling.
    let written = fill_result(c, mode, resolution, folder.path(), extra)
        .with_context(|| format!("writing the result folder {}", out.display()))?;
    folder.commit()?;
    Ok(written)
}

fn fill_result(
    c: &Composition,
    mode: BlendMode,
    resolution: usize,
    dir: &Path,
    extra: &[(&str, Vec<u8>)],
) -> Result<(ResultReport, TriMesh)> {
    let variants = [Variant::Generalizable, Variant::NeuForm(mode), Variant::Overfitted];
    let mut meshes = Vec::new();
    let mut report = ResultReport {
        parts: c.parts().len(),
        changed_parts: c.changed_labels(),
        policy: c.field.policy.name().into(),
        mode: mode.name().into(),
        resolution,
        ..Default::default()
    };
    let bar = progress(variants.len() as u64, "extract");
    for v in variants {
        bar.set_message(format!("extract {}", v.name()));
        let start = Instant::now();
        let (mut mesh, stats) = output::extract(&c.field(v), c.extent(), resolution);
        let secs = start.elapsed().as_secs_f64();
        if mesh.faces.is_empty() {
            bar.suspend(|| tracing::warn!("{}: the field has no inside", v.name()));
        }
        output::label_by_nearest(&mut mesh, &c.cuboids());
        output::write_formats(dir, v.name(), &mesh)?;
        report.meshes.push((v.name().into(), mesh.faces.len(), stats.evaluations, secs));
        bar.suspend(|| {
            tracing::info!(
                "{}: {} triangles, {} evaluations, {:.1} s",
                v.name(),
                mesh.faces.len(),
                stats.evaluations,
                secs
            )
        });
        meshes.push(mesh);
        bar.inc(1);
    }
    bar.finish_and_clear();
    let start = Instant::now();
    write_png(
        &dir.join("comparison.png"),
        &output::comparison_sheet(&[&meshes[0], &meshes[1], &meshes[2]], &c.cuboids(), 320),
    )?;
    write_png(&dir.join("lambda_surface.png"), &output::lambda_surface(&meshes[1], c, 320))?;
    let center = c.focus();
    write_png(&dir.join("lambda_slices.png"), &output::lambda_slices(c, Variant::NeuForm(mode), center, 256))?;
    report.pictures_seconds = start.elapsed().as_secs_f64();
    neuform_geometry::write_atomic(&dir.join("result.json"), &serde_json::to_vec_pretty(&report)?)?;
    for (name, bytes) in extra {
        neuform_geometry::write_atomic(&dir.join(name), bytes)?;
    }
    let neuform = meshes.swap_remove(1);
    Ok((report, neuform))
}

pub fn run_edit(a: EditArgs) -> Result<()> {
    let mode = a.result.parsed()?;
    let edits = EditFile::read(&a.edit)?;
    let (generalizable, overfitted) = load_overfitted(&a.overfit, &a.result.model, a.result.cuda)?;
    let overfitted = a.result.blending(overfitted)?;
    let policy = a.result.policy(&generalizable)?;
    if let Some(s) = &a.shape {
        let shape = neuform_data::prepare::load(s)?;
        overfitted.check_shape(&shape.id, &shape.cuboids)?;
    }
    let spec = CompositionSpec { edits: edits.edits.clone(), ..CompositionSpec::of(&overfitted) };
    let c = Composition::from_spec(&generalizable, &spec, policy)?;
    let extra = [("edit.toml", edits.to_toml().into_bytes())];
    let (report, _) = write_result(&c, mode, a.result.resolution, &a.result.out, &extra)?;
    tracing::info!(
        "edited {} ({} changed parts) -> {}",
        overfitted.record.shape_id,
        report.changed_parts.len(),
        a.result.out.display()
    );
    Ok(())
}

/// A mix recipe file: the recipient (an overfitted file), its swaps and
/// the edits of the mixed shape.
pub type MixRecipe = CompositionSpec<PathBuf>;

#[derive(Args)]
pub struct MixArgs {
    /// A recipe file (TOML): `recipient = "a.safetensors"`, `[[swap]]`
    /// tables with donor, parts, replace and placement (fit or donor), and
    /// optionally `[[edit]]` tables (as in an edit file) for the mixed shape.
    #[arg(long, conflicts_with_all = ["recipient", "donor"])]
    recipe: Option<PathBuf>,
    /// The recipient's overfitted file (for one swap without a recipe).
    #[arg(long)]
    recipient: Option<PathBuf>,
    /// The donor's overfitted file.
    #[arg(long)]
    donor: Option<PathBuf>,
    /// The donor's parts, by name or index (comma-separated).
    #[arg(long, value_delimiter = ',')]
    parts: Vec<String>,
    /// The recipient's parts they replace. Default: the same names as --parts.
    #[arg(long, value_delimiter = ',')]
    replace: Vec<String>,
    /// fit (into the replaced parts' box) or donor (where they were in the donor).
    #[arg(long, value_enum, default_value_t = Placement::Fit)]
    placement: Placement,
    /// An edit file applied to the mixed shape; its part indices are the mixed
    /// shape's (the recipient's kept parts in order, then the donors' parts).
    /// NeuForm Studio saves such a file beside its mix recipe.
    #[arg(long)]
    edit: Option<PathBuf>,
    #[command(flatten)]
    result: ResultArgs,
}

fn part_refs(v: &[String]) -> Vec<PartRef> {
    v.iter()
        .map(|s| s.trim().parse::<usize>().map(PartRef::Index).unwrap_or_else(|_| PartRef::Name(s.trim().to_string())))
        .collect()
}

impl MixArgs {
    fn recipe(&self) -> Result<MixRecipe> {
        if let Some(p) = &self.recipe {
            let text = std::fs::read_to_string(p).with_context(|| format!("reading {}", p.display()))?;
            return toml::from_str(&text).map_err(|e| anyhow!("{}: not a valid mix recipe: {e}", p.display()));
        }
        let (Some(recipient), Some(donor)) = (&self.recipient, &self.donor) else {
            bail!("give --recipe FILE, or --recipient, --donor and --parts");
        };
        if self.parts.is_empty() {
            bail!("--parts names the donor's parts to take");
        }
        let placement = self.placement;
        let replace = if self.replace.is_empty() { &self.parts } else { &self.replace };
        Ok(MixRecipe {
            recipient: recipient.clone(),
            edits: Vec::new(),
            swaps: vec![SwapSpec {
                donor: donor.clone(),
                parts: part_refs(&self.parts),
                replace: part_refs(replace),
                placement,
            }],
        })
    }
}

pub fn run_mix(a: MixArgs) -> Result<()> {
    let mode = a.result.parsed()?;
    let mut recipe = a.recipe()?;
    if let Some(path) = &a.edit {
        recipe.edits.extend(EditFile::read(path)?.edits);
    }
    let record = read_record(&recipe.recipient)?;
    let generalizable = model_for(&a.result.model, &record.category, a.result.cuda)?;
    let policy = a.result.policy(&generalizable)?;
    let loaded = recipe.try_map(|path| a.result.blending(Overfitted::load(path, &generalizable)?))?;
    let c = Composition::from_spec(&generalizable, &loaded.as_ref(), policy)?;
    let extra = [("recipe.toml", toml::to_string_pretty(&recipe)?.into_bytes())];
    write_result(&c, mode, a.result.resolution, &a.result.out, &extra)?;
    tracing::info!("mixed into {} -> {}", record.shape_id, a.result.out.display());
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    const RECIPE: &str =
        "recipient = \"a.safetensors\"\n\n[[swap]]\ndonor = \"b.safetensors\"\nparts = [\"chair_back\", 3]\n\
                          replace = [\"chair_back\"]\nplacement = \"fit\"\n";

    #[test]
    fn the_recipe_seed_parses() {
        let r: MixRecipe = toml::from_str(RECIPE).unwrap();
        assert_eq!(r.swaps.len(), 1);
    }

    proptest! {
        #![proptest_config(ProptestConfig {
            cases: 1000,
            failure_persistence: None,
            rng_seed: proptest::test_runner::RngSeed::Fixed(20261215),
            ..ProptestConfig::default()
        })]

        /// Mix recipes (`neuform mix --recipe`), cut, spliced and sprinkled
        /// with bytes, parse to a recipe or an error, never a panic.
        #[test]
        fn mix_recipes_answer_any_text(
            cut in 0usize..200,
            insert in prop::collection::vec(any::<u8>(), 0..12),
            at in 0usize..200,
            dup in 0usize..200,
        ) {
            let mut b = RECIPE.as_bytes().to_vec();
            let at = at % (b.len() + 1);
            b.splice(at..at, insert);
            let dup = dup % b.len();
            let piece = b[dup..(dup + 24).min(b.len())].to_vec();
            b.splice(dup..dup, piece);
            b.truncate(b.len() - cut.min(b.len()));
            let _ = toml::from_str::<MixRecipe>(&String::from_utf8_lossy(&b));
        }
    }
}
