//! What an output is compared with: the exact edited procedural shape, or
//! a prepared shape's watertight surface, each with fresh volume points.

use glam::DVec3;
use neuform_data::prepare::PreparedShape;
use neuform_data::procedural::ProceduralShape;
use neuform_geometry::distance::SurfaceDistance;
use neuform_geometry::sampling::{sample_surface, standard_normal, uniform_in_box};
use neuform_geometry::winding::WindingNumber;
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
    /// the exact SDF, and fresh volume points signed by the exact SDF.
    pub fn procedural(shape: &ProceduralShape, resolution: usize, points: usize, rng: &mut ChaCha8Rng) -> Self {
        let surface = neuform_data::synth::labelled_surface(shape, resolution);
        let eval = shape.evaluator();
        let signs: Vec<(DVec3, bool)> =
            volume_points(&surface, points, rng).into_iter().map(|p| (p, eval.sdf(p) < 0.0)).collect();
        let volume = mesh_signed(&surface, &signs);
        Self { surface, volume }
    }

    /// A prepared shape's truth: its watertight surface, and fresh volume
    /// points signed by that surface's winding number. Not the shape's own
    /// query points: overfitting (and fitting part features) trains on
    /// those, so an IoU or SDF there would not be a held-out figure.
    pub fn prepared(p: &PreparedShape, points: usize, rng: &mut ChaCha8Rng) -> Self {
        let pts = volume_points(&p.surface, points, rng);
        let inside = WindingNumber::new(&p.surface).inside(&pts);
        let signs: Vec<(DVec3, bool)> = pts.into_iter().zip(inside).collect();
        Self { surface: p.surface.clone(), volume: mesh_signed(&p.surface, &signs) }
    }
}

/// Volume points drawn like the training queries: an eighth uniform in the
/// normalised cube, the rest near `surface` (offsets N(0, 0.05) per axis).
fn volume_points(surface: &TriMesh, points: usize, rng: &mut ChaCha8Rng) -> Vec<DVec3> {
    let uniform = points / 8;
    let mut pts: Vec<DVec3> =
        (0..uniform).map(|_| uniform_in_box(DVec3::splat(-1.0), DVec3::splat(1.0), rng)).collect();
    for s in sample_surface(surface, points - uniform, rng) {
        pts.push(s.point + DVec3::new(standard_normal(rng), standard_normal(rng), standard_normal(rng)) * 0.05);
    }
    pts
}
