//! The paper's measurements (Section "Results", "Metrics"; supplement,
//! "Quantitative Evaluation of Shape Edits") on compositions:
//!
//! - reconstruction: a shape overfitted and evaluated as it is, against its
//!   prepared watertight surface and signed distances;
//! - procedural edits: the generator re-forms the shape with each part
//!   moved by its edit (detail moves with the part, joints re-form), so the
//!   true edited surface exists, which PartNet cannot give;
//! - the inverse protocol (works on PartNet): overfit to the edited
//!   configuration, with ground truth made by moving each part's samples,
//!   then undo the edit and compare with the original shape.
//!
//! Per variant (generalizable, overfitted, NeuForm and the ablations): IoU,
//! Chamfer distance (x10^2), EMD (sum over 1024 matched points) and SDF
//! absolute error (x10^2), each split into joint regions (`lambda >= 0.5`
//! of the composition's blending field, policy `all`) and the rest; "all" is
//! the unweighted mean of the two.

use crate::compose::{Composition, Variant};
use crate::edit::{Edit, EditFile, EditedParts, PartRef, Pivot};
use crate::error::MethodError;
use crate::output;
use crate::overfit::Overfitted;
use crate::Policy;
use glam::{DAffine3, DVec3};
use neuform_data::prepare::PreparedShape;
use neuform_data::procedural::ProceduralShape;
use neuform_geometry::distance::SurfaceDistance;
use neuform_geometry::metrics::{chamfer, earth_movers, iou};
use neuform_geometry::sampling::{sample_surface, standard_normal, uniform_in_box};
use neuform_geometry::{Cuboid, TriMesh};
use neuform_model::checkpoint::LoadedModel;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// A figure split by region.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Regions {
    pub joint: f64,
    pub non_joint: f64,
    /// The unweighted mean of the two.
    pub all: f64,
}

impl Regions {
    fn new(joint: f64, non_joint: f64) -> Self {
        Self { joint, non_joint, all: 0.5 * (joint + non_joint) }
    }

    /// The mean over cases, each region over the cases where it is defined.
    pub fn mean(items: &[Regions]) -> Regions {
        let m = |f: fn(&Regions) -> f64| finite_mean(items.iter().map(f));
        Regions { joint: m(|r| r.joint), non_joint: m(|r| r.non_joint), all: m(|r| r.all) }
    }
}

/// The mean of the finite values (NaN where there are none): figures of
/// regions without points are left out ([`undefined_rows`] names them).
pub fn finite_mean(values: impl IntoIterator<Item = f64>) -> f64 {
    let (sum, n) = values.into_iter().filter(|x| x.is_finite()).fold((0.0, 0usize), |(s, n), x| (s + x, n + 1));
    if n == 0 {
        f64::NAN
    } else {
        sum / n as f64
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct VariantScores {
    pub variant: String,
    pub iou: Regions,
    /// Chamfer distance (mean squared, both ways, summed), x10^2 as the paper reports it.
    pub chamfer_x100: Regions,
    /// Earth Mover's distance: the sum of matched distances over 1024 points.
    pub emd: Regions,
    /// Mean absolute signed-distance error, x10^2.
    pub sdf_x100: Regions,
    /// Connected pieces of the extracted mesh with at least
    /// [`PIECE_MIN_AREA_SHARE`] of its area (compare with the case's
    /// `truth_pieces`: more means a part came loose or a stub floats).
    #[serde(default)]
    pub pieces: usize,
    /// Per edited part and axis, how far the output falls short of the
    /// truth's extent (see [`Reach`]).
    #[serde(default)]
    pub reach: Vec<Reach>,
    /// Per part (by index): the fraction of the truth part's surface the
    /// output covers (see [`part_coverage`]); NaN for a part the truth's
    /// surface does not show.
    #[serde(default)]
    pub coverage: Vec<f64>,
    /// Parts covered less than [`LOST_PART_COVERAGE`]: a vanished caster
    /// base, a leg that stops half way.
    #[serde(default)]
    pub lost_parts: usize,
    pub triangles: usize,
    pub seconds: f64,
}

impl VariantScores {
    /// The parts covered less than [`LOST_PART_COVERAGE`], with their coverage.
    pub fn lost(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.coverage.iter().copied().enumerate().filter(|&(_, c)| c < LOST_PART_COVERAGE)
    }

    /// The largest shortfall or overshoot over every edited part and axis
    /// (0 when nothing was edited).
    pub fn worst_reach(&self) -> f64 {
        self.reach.iter().map(Reach::worst).fold(0.0, |a, b| if b.abs() > a.abs() { b } else { a })
    }
}

pub use neuform_geometry::mesh::PIECE_MIN_AREA_SHARE;

/// A part covered less than this is counted lost.
pub const LOST_PART_COVERAGE: f64 = 0.5;

/// Truth surface samples the coverage is measured on (the first of the
/// shuffled ones: a part with 0.5% of the area still gets about 100).
const COVERAGE_POINTS: usize = 20_000;

/// Per part label of the truth's surface samples: the fraction lying
/// within `within` of the output surface (`None`: the output is empty).
/// Labels with no sample get NaN.
pub fn part_coverage(
    truth: &[DVec3],
    truth_parts: &[u32],
    output: Option<&SurfaceDistance>,
    parts: usize,
    within: f64,
) -> Vec<f64> {
    let mut hits = vec![0usize; parts];
    let mut all = vec![0usize; parts];
    for (p, &label) in truth.iter().zip(truth_parts) {
        let Some(k) = all.get_mut(label as usize) else { continue };
        *k += 1;
        if output.is_some_and(|s| s.unsigned_distance(*p) <= within) {
            hits[label as usize] += 1;
        }
    }
    hits.iter().zip(&all).map(|(&h, &n)| if n == 0 { f64::NAN } else { h as f64 / n as f64 }).collect()
}

/// How far the output of an edited part reaches along one local axis of its
/// edited cuboid, against the truth: at each end, the truth's extremity
/// minus the output's, measured outwards (positive: the output stops short,
/// as a stretched leg that ends above the floor; negative: it overshoots).
/// A part's points are the surface samples whose nearest cuboid it is.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Reach {
    pub part: usize,
    pub axis: usize,
    pub short_low: f64,
    pub short_high: f64,
}

impl Reach {
    /// The end that is further off, signed.
    pub fn worst(&self) -> f64 {
        if self.short_low.abs() >= self.short_high.abs() {
            self.short_low
        } else {
            self.short_high
        }
    }
}

/// The (part, local axis) pairs an edit changed: the axes of the edited
/// cuboid along which its size changed or its centre moved, and every axis
/// of a turned one.
pub fn edited_axes(comp: &Composition) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    for (i, part) in comp.parts().iter().enumerate() {
        let Some(o) = part.origin().map(|j| &comp.original[j]) else { continue };
        if !part.changed() {
            continue;
        }
        let c = part.cuboid();
        let turned = (c.rotation - o.rotation).abs().to_cols_array().iter().any(|v| *v > 1e-6);
        let moved = c.world_dir_to_local(c.center - o.center);
        for k in 0..3 {
            if turned || (c.size[k] - o.size[k]).abs() > 1e-6 || moved[k].abs() > 1e-6 {
                out.push((i, k));
            }
        }
    }
    out
}

/// The extent `[min, max]` along local axis `axis` of `cuboid` of the
/// points whose nearest cuboid is `part`.
fn part_extent(points: &[DVec3], nearest: &[u32], part: usize, cuboid: &Cuboid, axis: usize) -> Option<(f64, f64)> {
    let along =
        points.iter().zip(nearest).filter(|(_, &n)| n as usize == part).map(|(&p, _)| cuboid.world_to_local(p)[axis]);
    along.fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
    })
}

/// [`Reach`] of `output` surface points (with their nearest cuboids among
/// `cuboids`) on each (part, axis) of `axes`, against the `truth` surface
/// points (likewise), or where there is no truth (PartNet, the Studio)
/// against the faces of the edited cuboid. A part the output lost entirely
/// falls short by the whole extent.
pub fn reach(
    output: (&[DVec3], &[u32]),
    truth: Option<(&[DVec3], &[u32])>,
    cuboids: &[Cuboid],
    axes: &[(usize, usize)],
) -> Vec<Reach> {
    axes.iter()
        .filter_map(|&(part, axis)| {
            let c = &cuboids[part];
            let want = match truth {
                Some((points, nearest)) => part_extent(points, nearest, part, c, axis)?,
                None => (-0.5 * c.size[axis], 0.5 * c.size[axis]),
            };
            let got = part_extent(output.0, output.1, part, c, axis).unwrap_or((want.1, want.0));
            Some(Reach { part, axis, short_low: got.0 - want.0, short_high: want.1 - got.1 })
        })
        .collect()
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CaseScores {
    pub shape: String,
    pub edit: String,
    pub changed_parts: Vec<String>,
    /// Fraction of the IoU points in joint regions.
    pub joint_fraction: f64,
    /// Connected pieces of the truth's surface (see [`VariantScores::pieces`]).
    #[serde(default)]
    pub truth_pieces: usize,
    /// The composition's part names, by index (what coverage is indexed by).
    #[serde(default)]
    pub part_names: Vec<String>,
    pub variants: Vec<VariantScores>,
}

/// The case rows with an undefined figure (a region without points gives
/// NaN, which [`Regions::mean`] leaves out), as `shape / case / variant:
/// figures`, so that a report can say what its means are over.
pub fn undefined_rows(cases: &[CaseScores]) -> Vec<String> {
    let mut out = Vec::new();
    for c in cases {
        for v in &c.variants {
            let mut bad = Vec::new();
            for (figure, r) in [("IoU", v.iou), ("CD", v.chamfer_x100), ("EMD", v.emd), ("SDF", v.sdf_x100)] {
                for (region, x) in [("joint", r.joint), ("non-joint", r.non_joint)] {
                    if !x.is_finite() {
                        bad.push(format!("{region} {figure}"));
                    }
                }
            }
            if !bad.is_empty() {
                out.push(format!("{} / {} / {}: {}", c.shape, c.edit, v.variant, bad.join(", ")));
            }
        }
    }
    out
}

/// How many samples and how fine the meshes are (the paper's counts by default).
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EvalOptions {
    pub resolution: usize,
    /// Marching-cubes resolution of a procedural truth's surface.
    pub truth_resolution: usize,
    /// Volume points with true signed distances, drawn like the training
    /// queries (12.5% uniform, 87.5% near the surface), before the split.
    pub volume_points: usize,
    /// At most this many per region for the SDF error (paper: 25k / 5k).
    pub sdf_non_joint: usize,
    pub sdf_joint: usize,
    /// Surface samples per mesh, before the split into regions.
    pub surface_points: usize,
    /// At most this many per region and surface (paper: 30k away from joints, 10k near).
    pub chamfer_non_joint: usize,
    pub chamfer_joint: usize,
    /// Points per region and surface for the EMD (paper: 1024).
    pub emd_points: usize,
    pub seed: u64,
}

impl EvalOptions {
    /// Every sample count times `f` (at least 16 each): for quick runs.
    pub fn scaled(self, f: f64) -> Self {
        let s = |n: usize| ((n as f64 * f).round() as usize).max(16);
        Self {
            volume_points: s(self.volume_points),
            sdf_non_joint: s(self.sdf_non_joint),
            sdf_joint: s(self.sdf_joint),
            surface_points: s(self.surface_points),
            chamfer_non_joint: s(self.chamfer_non_joint),
            chamfer_joint: s(self.chamfer_joint),
            emd_points: s(self.emd_points),
            ..self
        }
    }
}

impl Default for EvalOptions {
    fn default() -> Self {
        Self {
            resolution: 128,
            truth_resolution: 128,
            volume_points: 100_000,
            sdf_non_joint: 25_000,
            sdf_joint: 5_000,
            surface_points: 120_000,
            chamfer_non_joint: 30_000,
            chamfer_joint: 10_000,
            emd_points: 1024,
            seed: 0,
        }
    }
}

/// The edits the generator's shapes are scored on, by category: named,
/// each applicable when the shape has the parts it names.
pub fn generator_edits(category: &str) -> Vec<(&'static str, EditFile)> {
    let e = |parts: &[&str], f: &dyn Fn(&mut Edit)| {
        let mut edit =
            Edit { parts: parts.iter().map(|p| PartRef::Name(p.to_string())).collect(), ..Default::default() };
        f(&mut edit);
        edit
    };
    let file = |edits: Vec<Edit>| EditFile { edits };
    match category {
        "chair" => vec![
            (
                "longer legs",
                file(vec![e(&["leg"], &|x| {
                    x.scale = Some([1.0, 1.3, 1.0]);
                    x.pivot = Pivot::Named("top".into());
                })]),
            ),
            (
                "taller back",
                file(vec![e(&["chair_back"], &|x| {
                    x.scale = Some([1.0, 1.25, 1.0]);
                    x.pivot = Pivot::Named("bottom".into());
                })]),
            ),
            ("wider seat and back", file(vec![e(&["chair_seat", "chair_back"], &|x| x.scale = Some([1.2, 1.0, 1.0]))])),
            ("back raised", file(vec![e(&["chair_back"], &|x| x.translate = Some([0.0, 0.08, 0.0]))])),
        ],
        "table" => vec![
            (
                "longer legs",
                file(vec![e(&["leg"], &|x| {
                    x.scale = Some([1.0, 1.3, 1.0]);
                    x.pivot = Pivot::Named("top".into());
                })]),
            ),
            ("wider top", file(vec![e(&["table_top"], &|x| x.scale = Some([1.25, 1.0, 1.15]))])),
            (
                "taller sides",
                file(vec![e(&["vertical_side_panel"], &|x| {
                    x.scale = Some([1.0, 1.25, 1.0]);
                    x.pivot = Pivot::Named("top".into());
                })]),
            ),
            (
                "thicker top",
                file(vec![e(&["table_top"], &|x| {
                    x.scale = Some([1.0, 1.6, 1.0]);
                    x.pivot = Pivot::Named("bottom".into());
                })]),
            ),
        ],
        "lamp" => vec![
            (
                "taller pole",
                file(vec![e(&["lamp_body"], &|x| {
                    x.scale = Some([1.0, 1.3, 1.0]);
                    x.pivot = Pivot::Named("bottom".into());
                })]),
            ),
            ("bigger shade", file(vec![e(&["lamp_unit"], &|x| x.scale = Some([1.25, 1.25, 1.25]))])),
        ],
        _ => Vec::new(),
    }
}

/// The harder edits (stronger stretches, moves and turns, several per
/// shape) that a user makes in the Studio: each applicable one is scored
/// on every shape. `cuboids` and `names` are the shape's, so that a
/// mirrored pair (arms) can be moved apart.
pub fn hard_edits(category: &str, names: &[String], cuboids: &[Cuboid]) -> Vec<(String, EditFile)> {
    let by_name = |parts: &[&str]| parts.iter().map(|p| PartRef::Name(p.to_string())).collect::<Vec<_>>();
    let stretch = |parts: &[&str], scale: [f64; 3], pivot: &str| Edit {
        parts: by_name(parts),
        scale: Some(scale),
        pivot: Pivot::Named(pivot.into()),
        ..Default::default()
    };
    let one = |label: &str, e: Edit| (label.to_string(), EditFile { edits: vec![e] });
    let mut out = match category {
        "chair" => vec![
            one("legs 1.5x", stretch(&["leg"], [1.0, 1.5, 1.0], "top")),
            one("legs 1.7x", stretch(&["leg"], [1.0, 1.7, 1.0], "top")),
            one("back 1.3x taller", stretch(&["chair_back"], [1.0, 1.3, 1.0], "bottom")),
            one(
                "back up 0.12, tilted 12 degrees",
                Edit {
                    parts: by_name(&["chair_back"]),
                    translate: Some([0.0, 0.12, 0.0]),
                    rotate: Some(crate::edit::Rotation { axis: [1.0, 0.0, 0.0], degrees: -12.0 }),
                    pivot: Pivot::Named("bottom".into()),
                    ..Default::default()
                },
            ),
            one("seat 1.3x wider", stretch(&["chair_seat"], [1.3, 1.0, 1.0], "center")),
        ],
        "table" => vec![
            one("legs 1.5x", stretch(&["leg"], [1.0, 1.5, 1.0], "top")),
            one("top 1.3x", stretch(&["table_top"], [1.3, 1.0, 1.3], "center")),
        ],
        "lamp" => vec![
            one("pole 1.5x", stretch(&["lamp_body"], [1.0, 1.5, 1.0], "bottom")),
            one("shade 1.3x", stretch(&["lamp_unit"], [1.3, 1.3, 1.3], "center")),
        ],
        _ => Vec::new(),
    };
    // Arms moved apart: the arm on the +x side outwards, its mirror partner the mirrored way.
    if category == "chair" {
        let arm = (0..names.len())
            .filter(|&i| names[i] == "chair_arm" && i < cuboids.len() && cuboids[i].center.x > 0.0)
            .max_by(|&a, &b| cuboids[a].center.x.total_cmp(&cuboids[b].center.x));
        if let Some(i) = arm.filter(|&i| crate::edit::mirror_partner(cuboids, i).is_some_and(|j| j != i)) {
            out.push(one(
                "arms 0.08 further apart",
                Edit {
                    parts: vec![PartRef::Index(i)],
                    translate: Some([0.08, 0.0, 0.0]),
                    symmetric: true,
                    ..Default::default()
                },
            ));
        }
    }
    out.retain(|(_, f)| f.edits.iter().all(|e| crate::edit::resolve(&e.parts, names).is_ok()));
    out
}

/// The `k`-th applicable generator edit for a shape with parts `names`
/// (cycling through the category's list).
pub fn pick_edit(category: &str, names: &[String], k: usize) -> Option<(&'static str, EditFile)> {
    let applicable: Vec<_> = generator_edits(category)
        .into_iter()
        .filter(|(_, f)| {
            f.edits.iter().all(|e| e.parts.iter().all(|p| matches!(p, PartRef::Name(n) if names.contains(n))))
        })
        .collect();
    if applicable.is_empty() {
        return None;
    }
    let i = k % applicable.len();
    applicable.into_iter().nth(i)
}

/// The exact edited shape, in the normalised frame: part `i` moved by
/// `maps[i]` (normalised-frame maps, as [`EditFile::apply`] gives them).
pub use neuform_data::edited::edited_shape as edited_truth;

fn split<T: Copy>(items: &[T], joint: &[bool], want_joint: bool, cap: usize) -> Vec<T> {
    items.iter().zip(joint).filter(|(_, &j)| j == want_joint).map(|(p, _)| *p).take(cap).collect()
}

/// What a composition is scored against: a watertight surface and points
/// with their true signed distances (negative inside).
pub struct Truth {
    pub surface: TriMesh,
    pub volume: Vec<(DVec3, f64)>,
}

/// Signed distances as the metric compares them: the distance to `surface`,
/// with the given inside/outside. Procedural SDFs are Lipschitz bounds (below
/// the true distance once detail or the smooth union enter), and predicted
/// ones are distances to a mesh: truth and prediction are measured alike.
fn mesh_signed(surface: &TriMesh, points: &[(DVec3, bool)]) -> Vec<(DVec3, f64)> {
    let distance = SurfaceDistance::new(surface).ok();
    points
        .iter()
        .map(|&(p, inside)| {
            let d = distance.as_ref().map_or(f64::NAN, |s| s.unsigned_distance(p));
            (p, if inside { -d } else { d })
        })
        .collect()
}

impl Truth {
    /// A procedural shape's exact truth: its surface by marching cubes of
    /// the exact SDF, and volume points drawn like the training queries.
    pub fn procedural(shape: &ProceduralShape, resolution: usize, points: usize, rng: &mut ChaCha8Rng) -> Self {
        let surface = neuform_data::synth::labelled_surface(shape, resolution);
        let eval = shape.evaluator();
        let uniform = points / 8;
        let mut pts: Vec<DVec3> =
            (0..uniform).map(|_| uniform_in_box(DVec3::splat(-1.0), DVec3::splat(1.0), rng)).collect();
        for s in sample_surface(&surface, points - uniform, rng) {
            pts.push(s.point + DVec3::new(standard_normal(rng), standard_normal(rng), standard_normal(rng)) * 0.05);
        }
        let signs: Vec<(DVec3, bool)> = pts.into_iter().map(|p| (p, eval.sdf(p) < 0.0)).collect();
        let volume = mesh_signed(&surface, &signs);
        Self { surface, volume }
    }

    /// A prepared shape's truth: its watertight surface, and its own query
    /// points (uniform and near-surface, mixed 1:7 as training draws them).
    pub fn prepared(p: &PreparedShape, points: usize, rng: &mut ChaCha8Rng) -> Self {
        use rand::RngExt;
        let pick = |q: &neuform_data::prepare::Queries, k: usize, rng: &mut ChaCha8Rng| -> Vec<(DVec3, f64)> {
            (0..k.min(q.points.len()))
                .map(|_| {
                    let i = rng.random_range(0..q.points.len());
                    let x = q.points[i];
                    (DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64), q.sdf[i] as f64)
                })
                .collect()
        };
        let mut volume = pick(&p.uniform, points / 8, rng);
        volume.extend(pick(&p.near, points - points / 8, rng));
        let signs: Vec<(DVec3, bool)> = volume.into_iter().map(|(x, d)| (x, d < 0.0)).collect();
        Self { surface: p.surface.clone(), volume: mesh_signed(&p.surface, &signs) }
    }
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
    let nearest = |points: &[DVec3]| -> Vec<u32> {
        if axes.is_empty() {
            return Vec::new();
        }
        points.iter().map(|&p| output::nearest_cuboid(&cuboids, p)).collect()
    };
    let truth_nearest = nearest(&truth_surface);
    let mut out = Vec::new();
    for &v in variants {
        let start = std::time::Instant::now();
        let logits: Vec<f64> = points.chunks(crate::compose::BATCH).flat_map(|c| comp.logits(c, v)).collect();
        let inside: Vec<bool> = logits.iter().map(|&l| l > 0.0).collect();
        let region_iou = |want: bool| {
            iou(&split(&inside, &joint, want, usize::MAX), &split(&truth_inside, &joint, want, usize::MAX))
        };
        tracing::debug!("{}: logits {:.1} s", v.name(), start.elapsed().as_secs_f64());
        let (mesh, _) = output::extract(&comp.field(v), comp.extent(), options.resolution);
        tracing::debug!("{}: mesh {:.1} s", v.name(), start.elapsed().as_secs_f64());
        let mut surface: Vec<DVec3> =
            sample_surface(&mesh, options.surface_points, rng).into_iter().map(|s| s.point).collect();
        surface.shuffle(rng);
        let surface_joint: Vec<bool> = surface.iter().map(|&p| mask.is_joint(p)).collect();
        let region_cd = |want: bool, cap: usize| {
            100.0
                * chamfer(&split(&surface, &surface_joint, want, cap), &split(&truth_surface, &truth_joint, want, cap))
        };
        // EMD between equally many points of each surface in the region,
        // scaled to the paper's 1024 when a region holds fewer.
        let region_emd = |want: bool| {
            let a = split(&surface, &surface_joint, want, options.emd_points);
            let b = split(&truth_surface, &truth_joint, want, options.emd_points);
            let m = a.len().min(b.len());
            if m == 0 {
                f64::NAN
            } else {
                earth_movers(&a[..m], &b[..m]).0 * options.emd_points as f64 / m as f64
            }
        };
        // Predicted signed distance: distance to the predicted surface, signed by the field.
        let distance = if mesh.faces.is_empty() { None } else { SurfaceDistance::new(&mesh).ok() };
        let region_sdf = |want: bool, cap: usize| {
            let idx: Vec<usize> = (0..points.len()).filter(|&i| joint[i] == want).take(cap).collect();
            if idx.is_empty() {
                return f64::NAN;
            }
            let err: f64 = idx
                .iter()
                .map(|&i| {
                    let d = distance.as_ref().map_or(f64::NAN, |s| s.unsigned_distance(points[i]));
                    let predicted = if inside[i] { -d } else { d };
                    (predicted - truth_sdf[i]).abs()
                })
                .sum();
            100.0 * err / idx.len() as f64
        };
        let iou = Regions::new(region_iou(true), region_iou(false));
        let chamfer_x100 =
            Regions::new(region_cd(true, options.chamfer_joint), region_cd(false, options.chamfer_non_joint));
        tracing::debug!("{}: chamfer {:.1} s", v.name(), start.elapsed().as_secs_f64());
        let emd = Regions::new(region_emd(true), region_emd(false));
        tracing::debug!("{}: emd {:.1} s", v.name(), start.elapsed().as_secs_f64());
        let sdf_x100 = Regions::new(region_sdf(true, options.sdf_joint), region_sdf(false, options.sdf_non_joint));
        tracing::debug!("{}: sdf {:.1} s", v.name(), start.elapsed().as_secs_f64());
        let reach = reach((&surface, &nearest(&surface)), Some((&truth_surface, &truth_nearest)), &cuboids, &axes);
        let coverage =
            part_coverage(&truth_surface[..covered], &truth_parts[..covered], distance.as_ref(), cuboids.len(), within);
        let mut scores = VariantScores {
            variant: v.name().into(),
            iou,
            chamfer_x100,
            emd,
            sdf_x100,
            pieces: mesh.pieces(PIECE_MIN_AREA_SHARE),
            reach,
            coverage,
            lost_parts: 0,
            triangles: mesh.faces.len(),
            seconds: start.elapsed().as_secs_f64(),
        };
        scores.lost_parts = scores.lost().count();
        out.push(scores);
    }
    Ok(out)
}

fn case_rng(options: &EvalOptions, id: &str) -> ChaCha8Rng {
    ChaCha8Rng::seed_from_u64(options.seed ^ neuform_geometry::fnv1a(id.as_bytes()))
}

fn case(comp: &Composition, truth: &Truth, id: &str, label: &str, variants: Vec<VariantScores>) -> CaseScores {
    CaseScores {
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

/// Scores the reconstruction of a prepared shape (the paper's Table 1 protocol).
pub fn score_reconstruction(
    generalizable: &LoadedModel,
    overfit: &Overfitted,
    prepared: &PreparedShape,
    variants: &[Variant],
    options: &EvalOptions,
) -> Result<CaseScores, MethodError> {
    overfit.check_shape(&prepared.id, &prepared.cuboids)?;
    let comp = Composition::unedited(generalizable, overfit, Policy::All)?;
    let mut rng = case_rng(options, &prepared.id);
    let truth = Truth::prepared(prepared, options.volume_points, &mut rng);
    let scores = score(&comp, &comp.field, &truth, variants, options, &mut rng)?;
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
    let (comp, edited) = Composition::edit(generalizable, overfit, edit, Policy::All)?;
    let mut rng = case_rng(options, &prepared.id);
    let start = std::time::Instant::now();
    let truth =
        Truth::procedural(&shape.edited_truth(&edited.maps), options.truth_resolution, options.volume_points, &mut rng);
    tracing::debug!("{}: truth {:.1} s", prepared.id, start.elapsed().as_secs_f64());
    let scores = score(&comp, &comp.field, &truth, variants, options, &mut rng)?;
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
    let comp = Composition::placed(generalizable, overfit, &original.cuboids, &edited.changed, Policy::All)?;
    let mut rng = case_rng(options, &original.id);
    let truth = Truth::prepared(original, options.volume_points, &mut rng);
    let scores = score(&comp, &comp.field, &truth, variants, options, &mut rng)?;
    Ok(case(&comp, &truth, &original.id, label, scores))
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A stretched leg (cuboid y in [0, 1]) whose output stops 0.1 above the
    /// floor and overshoots the top by 0.02, against a truth that fills it.
    #[test]
    fn reach_measures_shortfall_and_overshoot() {
        let leg = Cuboid::axis_aligned(DVec3::new(0.0, 0.5, 0.0), DVec3::new(0.1, 1.0, 0.1));
        let seat = Cuboid::axis_aligned(DVec3::new(0.0, 1.5, 0.0), DVec3::new(1.0, 0.1, 1.0));
        let cuboids = [leg, seat];
        let column = |lo: f64, hi: f64| -> Vec<DVec3> {
            (0..=100).map(|k| DVec3::new(0.05, lo + (hi - lo) * k as f64 / 100.0, 0.0)).collect()
        };
        let nearest = |p: &[DVec3]| -> Vec<u32> { p.iter().map(|&x| output::nearest_cuboid(&cuboids, x)).collect() };
        let truth = column(0.0, 1.0);
        let output = column(0.1, 1.02);
        let (tn, on) = (nearest(&truth), nearest(&output));
        let r = reach((&output, &on), Some((&truth, &tn)), &cuboids, &[(0, 1)]);
        assert_eq!(r.len(), 1);
        assert!((r[0].short_low - 0.1).abs() < 1e-9, "{r:?}");
        assert!((r[0].short_high + 0.02).abs() < 1e-9, "{r:?}");
        assert!((r[0].worst() - 0.1).abs() < 1e-9);
        // Without a truth, against the cuboid's faces (y = 0 and y = 1).
        let r = reach((&output, &on), None, &cuboids, &[(0, 1)]);
        assert!((r[0].short_low - 0.1).abs() < 1e-9 && (r[0].short_high + 0.02).abs() < 1e-9, "{r:?}");
        // A part the output lost falls short by its whole extent.
        let r = reach((&[], &[]), None, &cuboids, &[(0, 1)]);
        assert!((r[0].short_low - 1.0).abs() < 1e-9 && (r[0].short_high - 1.0).abs() < 1e-9, "{r:?}");
    }

    /// A seat and a leg in the truth; the output has the seat and the top
    /// third of the leg: the seat is covered, the leg lost (a third).
    #[test]
    fn coverage_finds_a_part_the_output_lost() {
        let seat = TriMesh::axis_aligned_box(DVec3::new(-0.5, 0.4, -0.5), DVec3::new(0.5, 0.5, 0.5), 0);
        let leg = TriMesh::axis_aligned_box(DVec3::new(-0.05, -0.5, -0.05), DVec3::new(0.05, 0.4, 0.05), 1);
        let mut truth = seat.clone();
        truth.append(&leg);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let samples = sample_surface(&truth, 20_000, &mut rng);
        let points: Vec<DVec3> = samples.iter().map(|s| s.point).collect();
        let parts: Vec<u32> = samples.iter().map(|s| truth.face_parts[s.face as usize]).collect();
        let mut output = seat.clone();
        output.append(&TriMesh::axis_aligned_box(DVec3::new(-0.05, 0.1, -0.05), DVec3::new(0.05, 0.4, 0.05), 0));
        let distance = SurfaceDistance::new(&output).unwrap();
        let c = part_coverage(&points, &parts, Some(&distance), 3, 0.01);
        assert!(c[0] > 0.98, "{c:?}");
        // The leg's side walls above y = 0.1 and its top cap: about a third of its area.
        assert!((0.25..0.4).contains(&c[1]), "{c:?}");
        assert!(c[2].is_nan(), "a part without samples is undefined, not lost");
        assert_eq!(c.iter().filter(|&&x| x < LOST_PART_COVERAGE).count(), 1);
        assert_eq!(part_coverage(&points, &parts, None, 2, 0.01), [0.0, 0.0], "an empty output covers nothing");
    }

    #[test]
    fn undefined_figures_are_named_not_averaged_silently() {
        let defined = Regions::new(0.5, 0.7);
        let scores = |iou: Regions| VariantScores {
            variant: "neuform".into(),
            iou,
            chamfer_x100: defined,
            emd: defined,
            sdf_x100: defined,
            pieces: 1,
            reach: vec![],
            coverage: vec![],
            lost_parts: 0,
            triangles: 0,
            seconds: 0.0,
        };
        let case = |shape: &str, iou: Regions| CaseScores {
            shape: shape.into(),
            edit: "legs".into(),
            changed_parts: vec![],
            joint_fraction: 0.0,
            truth_pieces: 1,
            part_names: vec![],
            variants: vec![scores(iou)],
        };
        let cases = [case("a", defined), case("b", Regions::new(f64::NAN, 0.9))];
        assert_eq!(undefined_rows(&cases), ["b / legs / neuform: joint IoU"]);
        assert_eq!(Regions::mean(&[cases[0].variants[0].iou, cases[1].variants[0].iou]).joint, 0.5);
    }
}
