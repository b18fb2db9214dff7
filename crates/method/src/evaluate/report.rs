//! The scores of a case, per variant and region, and the settings they
//! were measured with.

use super::measures::{Reach, LOST_PART_COVERAGE};
use crate::Policy;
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
    /// The two regions and their unweighted mean.
    pub(crate) fn new(joint: f64, non_joint: f64) -> Self {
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
    /// [`PIECE_MIN_AREA_SHARE`](super::PIECE_MIN_AREA_SHARE) of its area (compare with the case's
    /// `truth_pieces`: more means a part came loose or a stub floats).
    #[serde(default)]
    pub pieces: usize,
    /// Per edited part and axis, how far the output falls short of the
    /// truth's extent (see [`Reach`]).
    #[serde(default)]
    pub reach: Vec<Reach>,
    /// Per part (by index): the fraction of the truth part's surface the
    /// output covers (see [`part_coverage`](super::part_coverage)); NaN for a part the truth's
    /// surface does not show.
    #[serde(default)]
    pub coverage: Vec<f64>,
    /// Per part: its coverage over the truth part's surface samples inside
    /// the joint regions alone (see [`joint_coverage`](super::joint_coverage)); NaN where the
    /// part has too few samples there. A back whose thin uprights stop
    /// short of the seat keeps its coverage but not this.
    #[serde(default)]
    pub joint_coverage: Vec<f64>,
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

    /// The parts whose joint surface is covered less than
    /// [`LOST_PART_COVERAGE`], with that coverage: a part come apart where
    /// it meets a neighbour, though it may be there elsewhere.
    pub fn cut_joints(&self) -> impl Iterator<Item = (usize, f64)> + '_ {
        self.joint_coverage.iter().copied().enumerate().filter(|&(_, c)| c < LOST_PART_COVERAGE)
    }

    /// The largest shortfall or overshoot over every edited part and axis
    /// (0 when nothing was edited).
    pub fn worst_reach(&self) -> f64 {
        worst_of(self.reach.iter())
    }

    /// [`worst_reach`](Self::worst_reach) over the stretched axes alone
    /// (`None` when the edit stretched nothing: it only moved or turned).
    pub fn worst_stretched_reach(&self) -> Option<f64> {
        worst_stretched_of(&self.reach)
    }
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
    /// The truth's own [`Reach`] against its edited cuboids' faces (from its
    /// mesh's vertices): where the exact edited part does not fill its
    /// cuboid (a fillet stretched with it, an end hidden inside a
    /// neighbour), a network that follows its cuboids cannot reach the
    /// truth's extent. Empty when nothing was edited.
    #[serde(default)]
    pub truth_reach: Vec<Reach>,
    pub variants: Vec<VariantScores>,
}

impl CaseScores {
    /// The truth's largest shortfall or overshoot of its edited cuboids'
    /// faces (0 when nothing was edited).
    pub fn truth_worst_reach(&self) -> f64 {
        worst_of(self.truth_reach.iter())
    }

    /// Whether every stretched axis of the truth ends within
    /// [`REACH_TOLERANCE`](super::REACH_TOLERANCE) of its edited cuboid's
    /// faces (`None` when the edit stretched nothing, or a report from
    /// before the figure was kept).
    pub fn truth_fills_stretched(&self) -> Option<bool> {
        worst_stretched_of(&self.truth_reach).map(|w| w.abs() <= super::REACH_TOLERANCE)
    }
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
    /// The blending field's policy for NeuForm's composition; the regions
    /// are split by policy `all` whatever it is, so rows compare alike.
    #[serde(default = "policy_all")]
    pub policy: Policy,
    /// Generator edits: also score the exact edited shape meshed as the
    /// variants are, as a row named [`EXACT_ROW`](super::EXACT_ROW): what
    /// a network that is exactly right would score at this resolution and
    /// sample count, the floor under every other row (a mesh's cells and
    /// a finite sampling of its surface cost something even when the
    /// field is exact).
    #[serde(default)]
    pub exact_row: bool,
}

fn policy_all() -> Policy {
    Policy::All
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
            policy: Policy::All,
            exact_row: false,
        }
    }
}

/// The signed value of largest magnitude of the reaches' worse ends (0 for none).
fn worst_of<'a>(reach: impl Iterator<Item = &'a Reach>) -> f64 {
    reach.map(Reach::worst).fold(0.0, |a, b| if b.abs() > a.abs() { b } else { a })
}

/// [`worst_of`] over the stretched axes alone, `None` when none was stretched.
fn worst_stretched_of(reach: &[Reach]) -> Option<f64> {
    let stretched = reach.iter().filter(|r| r.stretched);
    stretched.clone().next().is_some().then(|| worst_of(stretched))
}
