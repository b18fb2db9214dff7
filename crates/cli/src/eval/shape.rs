//! One shape of an evaluation: overfitted (or loaded from the cache),
//! scored on the protocol's cases, pictured.

use super::args::{EditSet, EvalArgs, Protocol};
use crate::data::bars;
use crate::method::overfit_with_progress;
use anyhow::{bail, Result};
use neuform_data::prepare::{prepare_shape, PrepareOptions, PreparedShape};
use neuform_geometry::render::write_png;
use neuform_geometry::TriMesh;
use neuform_method::compose::Variant;
use neuform_method::edit::EditCases;
use neuform_method::evaluate::{
    edited_target, hard_edits, pick_edit, score_edit, score_reconstruction, score_undo, CaseScores, EvalOptions,
    GeneratedShape,
};
use neuform_method::output;
use neuform_method::overfit::{OverfitOptions, Overfitted};
use neuform_method::{BlendMode, Composition, Policy};
use neuform_model::checkpoint::LoadedModel;
use std::path::Path;

/// Loads the overfitted file at `path` when it was made with this model,
/// these options and this part set; otherwise overfits `target` and saves it.
fn cached_overfit(
    generalizable: &LoadedModel,
    prepared: &PreparedShape,
    options: &OverfitOptions,
    path: &Path,
) -> Result<Overfitted> {
    if let Some(overfitted) = Overfitted::load_matching(path, generalizable, prepared, options) {
        return Ok(overfitted);
    }
    let overfitted = overfit_with_progress(generalizable, prepared, options)?;
    overfitted.save(path)?;
    Ok(overfitted)
}

/// What every shape's evaluation shares.
pub(super) struct ShapeContext<'a> {
    pub(super) a: &'a EvalArgs,
    pub(super) protocol: Protocol,
    pub(super) category: &'a str,
    pub(super) overfit_options: &'a OverfitOptions,
    pub(super) options: &'a EvalOptions,
    pub(super) variants: &'a [Variant],
    pub(super) cases: Option<&'a EditCases>,
    /// How the samples that overfitting trains on are drawn.
    pub(super) sampling: &'a PrepareOptions,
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

pub(super) struct ShapeResult {
    pub(super) cases: Vec<CaseScores>,
    pub(super) overfit_seconds: (String, f64),
}

/// Overfits (or loads) and scores the `k`-th shape; `None` when it is skipped.
pub(super) fn eval_shape(
    ctx: &ShapeContext,
    generalizable: &LoadedModel,
    k: usize,
    dir: &Path,
) -> Result<Option<ShapeResult>> {
    let ShapeContext { a, protocol, category, overfit_options, options, variants, .. } = *ctx;
    let mut seconds;
    let shape = neuform_data::partnet::read_shape(dir)?;
    if shape.category != category {
        bail!("{}: a {} among {}s; one category per run", dir.display(), shape.category, category);
    }
    // Scored on the paper's samples; overfitted on the asked-for ones.
    let prepared = prepare_shape(&shape, &PrepareOptions::paper())?;
    let resampled =
        (*ctx.sampling != PrepareOptions::paper()).then(|| prepare_shape(&shape, ctx.sampling)).transpose()?;
    let train = resampled.as_ref().unwrap_or(&prepared);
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
            let overfitted = cached_overfit(generalizable, train, overfit_options, &overfit_path(""))?;
            seconds = overfitted.record.seconds;
            scored.push(score_reconstruction(generalizable, &overfitted, &prepared, variants, options)?);
            picture(
                generalizable,
                &overfitted,
                None,
                options.policy,
                Some(prepared.surface.clone()),
                a,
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
            let overfitted = cached_overfit(generalizable, train, overfit_options, &overfit_path(""))?;
            seconds = overfitted.record.seconds;
            let generated = GeneratedShape { prepared: &prepared, procedural: &procedural };
            for (j, (label, edit)) in edits.iter().enumerate() {
                scored.push(score_edit(generalizable, &overfitted, generated, (label, edit), variants, options)?);
                if protocol == Protocol::Ablate {
                    scored.extend(ablations(generalizable, &overfitted, generated, (label, edit), options)?);
                }
                let (_, edited) = Composition::edit(generalizable, &overfitted, edit, Policy::All)?;
                picture(
                    generalizable,
                    &overfitted,
                    Some(edit),
                    options.policy,
                    Some(generated.truth_mesh(&edited.maps, a.truth_resolution)),
                    a,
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
                let target_shape = edited_target(train, &edited);
                let suffix = if edits.len() == 1 { "-edited".to_string() } else { format!("-edited-{j}") };
                let overfitted = cached_overfit(generalizable, &target_shape, overfit_options, &overfit_path(&suffix))?;
                seconds += overfitted.record.seconds;
                scored.push(score_undo(
                    generalizable,
                    &overfitted,
                    &prepared,
                    &edited,
                    &format!("undo {label}"),
                    variants,
                    options,
                )?);
                // The edited shape's overfitted network, its parts back where they were.
                let comp = Composition::placed(
                    generalizable,
                    &overfitted,
                    &prepared.cuboids,
                    &edited.changed,
                    options.policy,
                )?;
                sheet_of(
                    &comp,
                    Some(prepared.surface.clone()),
                    a,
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
    overfitted: &Overfitted,
    shape: GeneratedShape,
    (label, edit): (&str, &neuform_method::EditFile),
    options: &EvalOptions,
) -> Result<Vec<CaseScores>> {
    let prepared = shape.prepared;
    let mut out = Vec::new();
    // Regions are split by the standard field (policy all, the model's rho) for every row.
    let (standard, edited) = Composition::edit(generalizable, overfitted, edit, Policy::All)?;
    let truth_shape = shape.edited_truth(&edited.maps);
    let rows: [(&str, Policy, Option<f64>); 3] = [
        ("neuform (policy changed)", Policy::Changed, None),
        ("neuform (blending rho 0.2)", Policy::All, Some(0.2)),
        ("neuform (blending rho 0.5)", Policy::All, Some(0.5)),
    ];
    for (name, policy, rho) in rows {
        let (mut comp, _) = Composition::edit(generalizable, overfitted, edit, policy)?;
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
            truth_reach: Vec::new(),
            variants: scores,
        });
    }
    Ok(out)
}

/// The finest meshes of a case's picture: a finer grid costs seconds per
/// case and shows nothing more at the picture's size.
pub(super) const PICTURE_RESOLUTION: usize = 96;

/// A case's picture: truth, generalizable, NeuForm (blending with the
/// run's `policy`, as it is scored), overfitted (meshes at the run's
/// resolution, at most [`PICTURE_RESOLUTION`] unless `--meshes` asks for
/// the meshes themselves).
fn picture(
    generalizable: &LoadedModel,
    overfitted: &Overfitted,
    edit: Option<&neuform_method::EditFile>,
    policy: Policy,
    truth: Option<TriMesh>,
    a: &EvalArgs,
    path: &Path,
) -> Result<()> {
    let comp = match edit {
        Some(e) => Composition::edit(generalizable, overfitted, e, policy)?.0,
        None => Composition::unedited(generalizable, overfitted, policy)?,
    };
    sheet_of(&comp, truth, a, path)
}

/// The picture at `path`; with `--meshes`, also the meshes in it under
/// `OUT/meshes/`, named after the picture: `<case>-truth.obj` and one per
/// variant, extracted at the run's resolution as the scored meshes are.
fn sheet_of(comp: &Composition, truth: Option<TriMesh>, a: &EvalArgs, path: &Path) -> Result<()> {
    let mut meshes: Vec<(&str, TriMesh)> = Vec::new();
    if let Some(mut t) = truth {
        output::label_by_nearest(&mut t, &comp.cuboids());
        meshes.push(("truth", t));
    }
    let resolution = if a.meshes { a.resolution } else { a.resolution.min(PICTURE_RESOLUTION) };
    for v in [Variant::Generalizable, Variant::NeuForm(BlendMode::Parameters), Variant::Overfitted] {
        let (mut m, _) = output::extract(&comp.field(v), comp.extent(), resolution);
        output::label_by_nearest(&mut m, &comp.cuboids());
        meshes.push((v.name(), m));
    }
    if a.meshes {
        let dir = a.out.join("meshes");
        std::fs::create_dir_all(&dir)?;
        let case = path.file_stem().and_then(|s| s.to_str()).unwrap_or("case");
        for (name, m) in &meshes {
            neuform_geometry::io::write_mesh(&dir.join(format!("{case}-{name}.obj")), m)?;
        }
    }
    let refs: Vec<&TriMesh> = meshes.iter().map(|(_, m)| m).collect();
    write_png(path, &output::comparison_sheet(&refs, &comp.cuboids(), 256))?;
    Ok(())
}
