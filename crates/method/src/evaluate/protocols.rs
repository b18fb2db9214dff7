//! Scoring a composition by region, and the three protocols:
//! reconstruction, generator edits (exact truth), the inverse protocol.

use super::measures::{
    edited_axes, joint_coverage, near_output, part_coverage, reach, EditedAxis, COVERAGE_POINTS, PIECE_MIN_AREA_SHARE,
};
use super::report::{CaseScores, EvalOptions, Regions, VariantScores};
use super::truth::{edited_truth, Truth};
use crate::compose::{Composition, Variant};
use crate::edit::{EditFile, EditedParts};
use crate::error::MethodError;
use crate::output;
use crate::overfit::Overfitted;
use crate::Policy;
use glam::{DAffine3, DVec3};
use neuform_data::prepare::PreparedShape;
use neuform_data::procedural::ProceduralShape;
use neuform_geometry::distance::SurfaceDistance;
use neuform_geometry::metrics::{chamfer, earth_movers, iou};
use neuform_geometry::sampling::sample_surface;
use neuform_geometry::{Cuboid, TriMesh};
use neuform_model::checkpoint::LoadedModel;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

fn split<T: Copy>(items: &[T], joint: &[bool], want_joint: bool, cap: usize) -> Vec<T> {
    items.iter().zip(joint).filter(|(_, &j)| j == want_joint).map(|(p, _)| *p).take(cap).collect()
}

/// Scores `variants` of a composition against `truth`, split into regions
/// by `mask` (the composition's own field, except in ablations of the field,
/// which must be split as the others are).
pub fn score(
    comp: &Composition,
    mask: &crate::BlendingField,
    truth: &Truth,
    variants: &[Variant],
    options: &EvalOptions,
    rng: &mut ChaCha8Rng,
) -> Result<Vec<VariantScores>, MethodError> {
    Scoring::new(comp, mask, truth, options, rng).variants(variants, rng)
}

/// The name of the row [`EvalOptions::exact_row`] adds.
pub const EXACT_ROW: &str = "exact";

/// What every output of one case is scored with: the truth's points,
/// samples and labels, drawn once, so that every variant (and the exact
/// row) is measured on the same draws.
struct Scoring<'a> {
    comp: &'a Composition<'a>,
    mask: &'a crate::BlendingField,
    options: &'a EvalOptions,
    points: Vec<DVec3>,
    truth_sdf: Vec<f64>,
    truth_inside: Vec<bool>,
    joint: Vec<bool>,
    truth_surface: Vec<DVec3>,
    truth_parts: Vec<u32>,
    truth_joint: Vec<bool>,
    truth_nearest: Vec<u32>,
    truth_vertices: &'a [DVec3],
    truth_vertex_nearest: Option<Vec<u32>>,
    covered: usize,
    within: f64,
    axes: Vec<EditedAxis>,
    cuboids: Vec<Cuboid>,
}

impl<'a> Scoring<'a> {
    fn new(
        comp: &'a Composition<'a>,
        mask: &'a crate::BlendingField,
        truth: &'a Truth,
        options: &'a EvalOptions,
        rng: &mut ChaCha8Rng,
    ) -> Self {
        use rand::seq::SliceRandom;
        let points: Vec<DVec3> = truth.volume.iter().map(|v| v.0).collect();
        let truth_sdf: Vec<f64> = truth.volume.iter().map(|v| v.1).collect();
        let truth_inside: Vec<bool> = truth_sdf.iter().map(|&d| d < 0.0).collect();
        let joint: Vec<bool> = points.iter().map(|&p| mask.is_joint(p)).collect();
        let mut truth_samples: Vec<(DVec3, u32)> = sample_surface(&truth.surface, options.surface_points, rng)
            .into_iter()
            .map(|s| (s.point, truth.surface.face_parts[s.face as usize]))
            .collect();
        truth_samples.shuffle(rng);
        let truth_surface: Vec<DVec3> = truth_samples.iter().map(|s| s.0).collect();
        let truth_parts: Vec<u32> = truth_samples.iter().map(|s| s.1).collect();
        let covered = COVERAGE_POINTS.min(truth_surface.len());
        // Within 0.01, or one cell of the extraction grid where that is coarser:
        // a kept part then counts as covered at any resolution.
        let within = 0.01f64.max(2.0 * output::NORMALISED_EXTENT / options.resolution.max(1) as f64);
        let truth_joint: Vec<bool> = truth_surface.iter().map(|&p| mask.is_joint(p)).collect();
        let axes = edited_axes(comp);
        let cuboids = comp.cuboids();
        let truth_nearest = reach_labels(&cuboids, &axes, &truth_surface);
        // For the debug log's reach from mesh vertices (below): the truth's side,
        // the same for every variant.
        let truth_vertex_nearest =
            tracing::enabled!(tracing::Level::DEBUG).then(|| reach_labels(&cuboids, &axes, &truth.surface.vertices));
        Self {
            comp,
            mask,
            options,
            points,
            truth_sdf,
            truth_inside,
            joint,
            truth_surface,
            truth_parts,
            truth_joint,
            truth_nearest,
            truth_vertices: &truth.surface.vertices,
            truth_vertex_nearest,
            covered,
            within,
            axes,
            cuboids,
        }
    }

    /// Each variant's occupancy at the volume points and its mesh, scored.
    fn variants(&self, variants: &[Variant], rng: &mut ChaCha8Rng) -> Result<Vec<VariantScores>, MethodError> {
        let mut out = Vec::new();
        for &v in variants {
            let start = std::time::Instant::now();
            let comp = self.comp;
            let logits: Vec<f64> = self.points.chunks(crate::compose::BATCH).flat_map(|c| comp.logits(c, v)).collect();
            let inside: Vec<bool> = logits.iter().map(|&l| l > 0.0).collect();
            tracing::debug!("{}: logits {:.1} s", v.name(), start.elapsed().as_secs_f64());
            let (mesh, _) = output::extract(&comp.field(v), comp.extent(), self.options.resolution);
            tracing::debug!("{}: mesh {:.1} s", v.name(), start.elapsed().as_secs_f64());
            out.push(self.output(v.name(), &inside, &mesh, start, rng));
        }
        Ok(out)
    }

    /// The exact shape itself meshed as the variants are (same grid,
    /// extraction and refinement), inside where its SDF is negative:
    /// what every measure gives a network that is exactly right, at this
    /// resolution and sample count ([`EvalOptions::exact_row`]).
    fn exact(&self, shape: &ProceduralShape, rng: &mut ChaCha8Rng) -> VariantScores {
        let start = std::time::Instant::now();
        let eval = shape.evaluator();
        let field = |p: DVec3| eval.sdf(p);
        let (mesh, _) = output::extract(&field, self.comp.extent(), self.options.resolution);
        self.output(EXACT_ROW, &self.truth_inside, &mesh, start, rng)
    }

    /// Scores one output: its inside/outside at the volume points and its mesh.
    fn output(
        &self,
        name: &str,
        inside: &[bool],
        mesh: &TriMesh,
        start: std::time::Instant,
        rng: &mut ChaCha8Rng,
    ) -> VariantScores {
        use rand::seq::SliceRandom;
        let Self { mask, options, points, joint, truth_surface, truth_joint, cuboids, axes, .. } = self;
        let region_iou = |want: bool| {
            iou(&split(inside, joint, want, usize::MAX), &split(&self.truth_inside, joint, want, usize::MAX))
        };
        let mut surface: Vec<DVec3> =
            sample_surface(mesh, options.surface_points, rng).into_iter().map(|s| s.point).collect();
        surface.shuffle(rng);
        let surface_joint: Vec<bool> = surface.iter().map(|&p| mask.is_joint(p)).collect();
        let region_cd = |want: bool, cap: usize| {
            let (output, truth) =
                (split(&surface, &surface_joint, want, cap), split(truth_surface, truth_joint, want, cap));
            self.log_chamfer(name, if want { "joint" } else { "non-joint" }, &output, &truth);
            100.0 * chamfer(&output, &truth)
        };
        // EMD between equally many points of each surface in the region,
        // scaled to the paper's 1024 when a region holds fewer.
        let region_emd = |want: bool| {
            let a = split(&surface, &surface_joint, want, options.emd_points);
            let b = split(truth_surface, truth_joint, want, options.emd_points);
            let m = a.len().min(b.len());
            if m == 0 {
                f64::NAN
            } else {
                earth_movers(&a[..m], &b[..m]).0 * options.emd_points as f64 / m as f64
            }
        };
        // Predicted signed distance: distance to the predicted surface, signed by the field.
        let distance = if mesh.faces.is_empty() { None } else { SurfaceDistance::new(mesh).ok() };
        let sdf_error = |i: usize| {
            let d = distance.as_ref().map_or(f64::NAN, |s| s.unsigned_distance(points[i]));
            let predicted = if inside[i] { -d } else { d };
            (predicted - self.truth_sdf[i]).abs()
        };
        let region_sdf = |want: bool, cap: usize| {
            let idx: Vec<usize> = (0..points.len()).filter(|&i| joint[i] == want).take(cap).collect();
            if idx.is_empty() {
                return f64::NAN;
            }
            100.0 * idx.iter().map(|&i| sdf_error(i)).sum::<f64>() / idx.len() as f64
        };
        let iou = Regions::new(region_iou(true), region_iou(false));
        let chamfer_x100 =
            Regions::new(region_cd(true, options.chamfer_joint), region_cd(false, options.chamfer_non_joint));
        tracing::debug!("{name}: chamfer {:.1} s", start.elapsed().as_secs_f64());
        let emd = Regions::new(region_emd(true), region_emd(false));
        tracing::debug!("{name}: emd {:.1} s", start.elapsed().as_secs_f64());
        let sdf_x100 = Regions::new(region_sdf(true, options.sdf_joint), region_sdf(false, options.sdf_non_joint));
        tracing::debug!("{name}: sdf {:.1} s", start.elapsed().as_secs_f64());
        self.log_sdf_by_lambda(name, inside, &sdf_error);
        let surface_nearest = reach_labels(cuboids, axes, &surface);
        let reach = reach((&surface, &surface_nearest), Some((truth_surface, &self.truth_nearest)), cuboids, axes);
        if let Some(tn) = &self.truth_vertex_nearest {
            self.log_reach(name, &reach, mesh, tn, (&surface, &surface_nearest));
        }
        let covered = self.covered;
        let near = near_output(&truth_surface[..covered], distance.as_ref(), self.within);
        let coverage = part_coverage(&self.truth_parts[..covered], &near, cuboids.len());
        let joint_coverage =
            joint_coverage(&self.truth_parts[..covered], &near, &truth_joint[..covered], cuboids.len());
        let mut scores = VariantScores {
            variant: name.into(),
            iou,
            chamfer_x100,
            emd,
            sdf_x100,
            pieces: mesh.pieces(PIECE_MIN_AREA_SHARE),
            reach,
            coverage,
            joint_coverage,
            lost_parts: 0,
            triangles: mesh.faces.len(),
            seconds: start.elapsed().as_secs_f64(),
        };
        scores.lost_parts = scores.lost().count();
        scores
    }

    /// The SDF error by blending factor over every volume point
    /// (`RUST_LOG=neuform_method=debug`): a point's error is the distance to
    /// the nearest output surface, so a joint band that one network leaves
    /// untrained shows in the bins beside it, which the two regions' means
    /// do not tell apart. Then the same split by whether the field's side of
    /// a point agrees with the truth's: a point on the wrong side away from
    /// the output's mesh (a blob of the field that no surface encloses)
    /// costs its whole distance twice over.
    fn log_sdf_by_lambda(&self, name: &str, inside: &[bool], sdf_error: &dyn Fn(usize) -> f64) {
        if !tracing::enabled!(tracing::Level::DEBUG) {
            return;
        }
        // Each error is a distance query on the output mesh: taken once here
        // for the three lines below.
        let errors: Vec<f64> = (0..self.points.len()).map(sdf_error).collect();
        const BINS: [(&str, f64); 5] =
            [("0", 1e-9), ("(0, 0.1)", 0.1), ("[0.1, 0.5)", 0.5), ("[0.5, 0.9)", 0.9), ("[0.9, 1]", f64::INFINITY)];
        let mut sums = [(0usize, 0.0f64); BINS.len()];
        for (p, &e) in self.points.iter().zip(&errors) {
            let lambda = self.mask.lambda(*p);
            let k = BINS.iter().position(|&(_, below)| lambda < below).unwrap_or(BINS.len() - 1);
            sums[k].0 += 1;
            sums[k].1 += e;
        }
        let line: Vec<String> = BINS
            .iter()
            .zip(sums)
            .map(|((label, _), (n, sum))| format!("{label} {n} points {:.3}", 100.0 * sum / n.max(1) as f64))
            .collect();
        tracing::debug!("{name}: SDF error x100 by lambda: {}", line.join(", "));
        let mut sides = [(0usize, 0.0f64); 2];
        for ((&side, &truth_side), &e) in inside.iter().zip(&self.truth_inside).zip(&errors) {
            let k = usize::from(side != truth_side);
            sides[k].0 += 1;
            sides[k].1 += e;
        }
        let total = (sides[0].1 + sides[1].1).max(f64::MIN_POSITIVE);
        let [(agree, agree_sum), (wrong, wrong_sum)] = sides;
        tracing::debug!(
            "{name}: SDF error x100 on the truth's side {agree} points {:.3}, on the wrong side {wrong} points {:.3} ({:.0}% of the error)",
            100.0 * agree_sum / agree.max(1) as f64,
            100.0 * wrong_sum / wrong.max(1) as f64,
            100.0 * wrong_sum / total
        );
        let mut worst: Vec<usize> = (0..errors.len()).collect();
        worst.sort_by(|&a, &b| errors[b].total_cmp(&errors[a]));
        let worst: Vec<String> = worst
            .iter()
            .take(5)
            .map(|&i| {
                let p = self.points[i];
                format!("({:.2}, {:.2}, {:.2}) truth {:.3} error {:.3}", p.x, p.y, p.z, self.truth_sdf[i], errors[i])
            })
            .collect();
        tracing::debug!("{name}: largest SDF errors: {}", worst.join("; "));
    }

    /// A region's Chamfer distance taken apart (`RUST_LOG=neuform_method=debug`),
    /// from the samples it is measured on: its two directions, how much of
    /// each the farthest 1% of samples hold, and where the five farthest
    /// lie. A figure made of a few far samples is a flap or a speck; one
    /// spread over all is an offset.
    fn log_chamfer(&self, name: &str, region: &str, output: &[DVec3], truth: &[DVec3]) {
        if !tracing::enabled!(tracing::Level::DEBUG) {
            return;
        }
        let direction = |from: &[DVec3], to: &[DVec3]| {
            let d = neuform_geometry::metrics::squared_nearest(from, to);
            let sum: f64 = d.iter().sum();
            let mut order: Vec<usize> = (0..d.len()).collect();
            order.sort_by(|&a, &b| d[b].total_cmp(&d[a]));
            let top: f64 = order.iter().take(d.len().div_ceil(100)).map(|&i| d[i]).sum();
            let worst: Vec<String> = order
                .iter()
                .take(5)
                .map(|&i| format!("({:.2}, {:.2}, {:.2}) {:.3}", from[i].x, from[i].y, from[i].z, d[i].sqrt()))
                .collect();
            format!(
                "{:.3} ({:.0}% in the farthest 1%; farthest {})",
                100.0 * sum / d.len().max(1) as f64,
                100.0 * top / sum.max(f64::MIN_POSITIVE),
                worst.join(", ")
            )
        };
        tracing::debug!(
            "{name}: {region} CD x100, output to truth {}; truth to output {}",
            direction(output, truth),
            direction(truth, output)
        );
    }

    /// The debug log's reach from the two meshes' vertices beside the one
    /// from surface samples, and where each end that misses comes from.
    fn log_reach(
        &self,
        name: &str,
        reach: &[super::measures::Reach],
        mesh: &TriMesh,
        truth_vertex_nearest: &[u32],
        (surface, surface_nearest): (&[DVec3], &[u32]),
    ) {
        let Self { cuboids, axes, .. } = self;
        // The same reach from the two meshes' vertices, which every part
        // end has however little area it holds: where it differs from the
        // sampled reach, the surface samples miss the ends.
        let (tv, ov) = (self.truth_vertices, &mesh.vertices);
        let by_vertex = super::measures::reach(
            (ov, &reach_labels(cuboids, axes, ov)),
            Some((tv, truth_vertex_nearest)),
            cuboids,
            axes,
        );
        // Matched by (part, axis): a part without truth samples has no
        // reach, so the two lists need not line up.
        for r in reach {
            let Some(b) = by_vertex.iter().find(|b| (b.part, b.axis) == (r.part, r.axis)) else { continue };
            tracing::debug!(
                "{name}: part {} axis {} reach {:.4} / {:.4} from samples, {:.4} / {:.4} from vertices",
                r.part,
                r.axis,
                r.short_low,
                r.short_high,
                b.short_low,
                b.short_high
            );
        }
        for r in reach.iter().filter(|r| r.worst().abs() > super::measures::REACH_TOLERANCE) {
            tracing::debug!(
                "{name}: part {} axis {} off by {:.4}: {}",
                r.part,
                r.axis,
                r.worst(),
                super::measures::reach_detail(
                    (surface, surface_nearest),
                    (&self.truth_surface, &self.truth_nearest),
                    cuboids,
                    r
                )
            );
        }
    }
}

/// The random draws of one shape's case: the same for every variant and
/// every row of an ablation.
pub fn case_rng(options: &EvalOptions, id: &str) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(options.seed ^ neuform_geometry::fnv1a(id.as_bytes()))
}

/// Each point's nearest cuboid, which [`reach`] assigns points to parts
/// by; none where the edit changed no axis (there is no reach to measure).
fn reach_labels(cuboids: &[Cuboid], axes: &[EditedAxis], points: &[DVec3]) -> Vec<u32> {
    if axes.is_empty() {
        return Vec::new();
    }
    points.iter().map(|&p| output::nearest_cuboid(cuboids, p)).collect()
}

fn case(comp: &Composition, truth: &Truth, id: &str, label: &str, variants: Vec<VariantScores>) -> CaseScores {
    // From the truth mesh's vertices, not surface samples: no random draw,
    // so every other figure stays what it was.
    let axes = edited_axes(comp);
    let cuboids = comp.cuboids();
    let vertices = &truth.surface.vertices;
    let nearest = reach_labels(&cuboids, &axes, vertices);
    CaseScores {
        truth_reach: reach((vertices, &nearest), None, &cuboids, &axes),
        shape: id.into(),
        edit: label.into(),
        changed_parts: comp.changed_labels(),
        joint_fraction: truth.volume.iter().filter(|v| comp.field.is_joint(v.0)).count() as f64
            / truth.volume.len().max(1) as f64,
        truth_pieces: truth.surface.pieces(PIECE_MIN_AREA_SHARE),
        part_names: comp.names(),
        variants,
    }
}

/// The field that splits a case into joint and non-joint regions: the
/// composition's own under policy `all`, whatever policy NeuForm blends
/// with, so that every variant and policy is measured on the same regions.
fn regions_of(comp: &Composition) -> crate::BlendingField {
    let mut field = comp.field.clone();
    field.policy = Policy::All;
    field
}

/// Scores the reconstruction of a prepared shape (the paper's Table 1 protocol).
pub fn score_reconstruction(
    generalizable: &LoadedModel,
    overfit: &Overfitted,
    prepared: &PreparedShape,
    variants: &[Variant],
    options: &EvalOptions,
) -> Result<CaseScores, MethodError> {
    overfit.check_shape(&prepared.id, &prepared.cuboids)?;
    let comp = Composition::unedited(generalizable, overfit, options.policy)?;
    let mut rng = case_rng(options, &prepared.id);
    let truth = Truth::prepared(prepared, options.volume_points, &mut rng);
    let scores = score(&comp, &regions_of(&comp), &truth, variants, options, &mut rng)?;
    Ok(case(&comp, &truth, &prepared.id, "reconstruction", scores))
}

/// A procedural shape prepared for the networks, with the generator's
/// parts it was made from: its edits have an exact truth.
#[derive(Clone, Copy)]
pub struct GeneratedShape<'s> {
    pub prepared: &'s PreparedShape,
    pub procedural: &'s ProceduralShape,
}

impl GeneratedShape<'_> {
    /// The generator's shape with each part moved by its part's map.
    pub fn edited_truth(&self, maps: &[DAffine3]) -> ProceduralShape {
        edited_truth(self.procedural, self.prepared, maps)
    }

    /// A mesh's surface for pictures of a case: the true edited shape.
    pub fn truth_mesh(&self, maps: &[DAffine3], resolution: usize) -> TriMesh {
        neuform_data::synth::labelled_surface(&self.edited_truth(maps), resolution)
    }
}

/// Scores one edit (`label`) of one procedural shape against its exact edited truth.
pub fn score_edit(
    generalizable: &LoadedModel,
    overfit: &Overfitted,
    shape: GeneratedShape,
    (label, edit): (&str, &EditFile),
    variants: &[Variant],
    options: &EvalOptions,
) -> Result<CaseScores, MethodError> {
    let GeneratedShape { prepared, procedural } = shape;
    overfit.check_shape(&prepared.id, &prepared.cuboids)?;
    if procedural.parts.len() != prepared.cuboids.len() {
        return Err(MethodError::Evaluation(format!(
            "{}: {} generator parts but {} prepared parts",
            prepared.id,
            procedural.parts.len(),
            prepared.cuboids.len()
        )));
    }
    let (comp, edited) = Composition::edit(generalizable, overfit, edit, options.policy)?;
    let mut rng = case_rng(options, &prepared.id);
    let start = std::time::Instant::now();
    let exact = shape.edited_truth(&edited.maps);
    let truth = Truth::procedural(&exact, options.truth_resolution, options.volume_points, &mut rng);
    tracing::debug!("{}: truth {:.1} s", prepared.id, start.elapsed().as_secs_f64());
    let mask = regions_of(&comp);
    let scoring = Scoring::new(&comp, &mask, &truth, options, &mut rng);
    let mut scores = scoring.variants(variants, &mut rng)?;
    // Last, so that the variants' draws are those of a run without it.
    if options.exact_row {
        scores.push(scoring.exact(&exact, &mut rng));
    }
    Ok(case(&comp, &truth, &prepared.id, label, scores))
}

/// The inverse protocol's overfitting target (supplement, "Quantitative
/// Evaluation of Shape Edits"): the shape in its edited configuration, with
/// ground truth made by moving each part's samples with its part's map.
/// Part points are mapped into the edited cuboids' frames (stretched with
/// the part); query points are mapped with the part whose cuboid is nearest
/// to them and kept only outside the edited configuration's joint regions,
/// where moved labels are right.
pub fn edited_target(p: &PreparedShape, edited: &EditedParts) -> PreparedShape {
    let mut out = p.clone();
    out.cuboids = edited.cuboids.clone();
    for (i, pts) in out.part_points.iter_mut().enumerate() {
        let s = edited.cuboids[i].size / p.cuboids[i].size.max(DVec3::splat(1e-12));
        for q in pts.iter_mut() {
            let g = DVec3::new(q[3] as f64, q[4] as f64, q[5] as f64) / s;
            let g = g.normalize_or_zero();
            *q = [
                (q[0] as f64 * s.x) as f32,
                (q[1] as f64 * s.y) as f32,
                (q[2] as f64 * s.z) as f32,
                g.x as f32,
                g.y as f32,
                g.z as f32,
            ];
        }
    }
    let field = crate::BlendingField::unedited(&edited.cuboids, Policy::All, neuform_geometry::kernel::RHO);
    let move_queries = |q: &neuform_data::prepare::Queries| {
        let mut moved = neuform_data::prepare::Queries::default();
        for ((x, &d), &o) in q.points.iter().zip(&q.sdf).zip(&q.occupancy) {
            let x = DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64);
            let nearest = (0..p.cuboids.len())
                .min_by(|&a, &b| p.cuboids[a].signed_distance(x).total_cmp(&p.cuboids[b].signed_distance(x)))
                .unwrap_or(0);
            let y = edited.maps[nearest].transform_point3(x);
            if field.is_joint(y) {
                continue;
            }
            moved.points.push([y.x as f32, y.y as f32, y.z as f32]);
            moved.sdf.push(d);
            moved.occupancy.push(o);
        }
        moved
    };
    out.uniform = move_queries(&p.uniform);
    out.near = move_queries(&p.near);
    out
}

/// Scores the inverse protocol: `overfit` was made on [`edited_target`];
/// the edit is undone (every part back to its original cuboid) and the
/// result compared with the original prepared shape.
pub fn score_undo(
    generalizable: &LoadedModel,
    overfit: &Overfitted,
    original: &PreparedShape,
    edited: &EditedParts,
    label: &str,
    variants: &[Variant],
    options: &EvalOptions,
) -> Result<CaseScores, MethodError> {
    overfit.check_shape(&original.id, &edited.cuboids)?;
    let comp = Composition::placed(generalizable, overfit, &original.cuboids, &edited.changed, options.policy)?;
    let mut rng = case_rng(options, &original.id);
    let truth = Truth::prepared(original, options.volume_points, &mut rng);
    let scores = score(&comp, &regions_of(&comp), &truth, variants, options, &mut rng)?;
    Ok(case(&comp, &truth, &original.id, label, scores))
}
