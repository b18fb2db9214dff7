//! What an output is compared with: the exact edited procedural shape, or
//! a prepared shape's watertight surface and query points.

use glam::DVec3;
use neuform_data::prepare::PreparedShape;
use neuform_data::procedural::ProceduralShape;
use neuform_geometry::distance::SurfaceDistance;
use neuform_geometry::sampling::{sample_surface, standard_normal, uniform_in_box};
use neuform_geometry::TriMesh;
use rand_chacha::ChaCha8Rng;

/// The exact edited shape, in the normalised frame: part `i` moved by
/// `maps[i]` (normalised-frame maps, as [`crate::EditFile::apply`] gives them).
pub use neuform_data::edited::edited_shape as edited_truth;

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
