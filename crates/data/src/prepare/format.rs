//! What a prepared shape holds, the options that make it, and the
//! normalised frame it lives in.

use glam::{DAffine3, DVec3};
use neuform_geometry::cuboid::Cuboid;
use neuform_geometry::mesh::TriMesh;
use serde::{Deserialize, Serialize};

/// Version of the sample format; bump it when the contents change meaning.
pub const FORMAT_VERSION: u32 = 1;

/// Smallest cuboid side (normalised units): a flat part (a seat modelled as
/// one sheet) gets this thickness rather than a zero that no local frame
/// could divide by.
pub const MIN_CUBOID_SIDE: f64 = 0.01;

/// How much a cuboid is grown (each side, as a share of its size) for the
/// near-surface set's in-cuboid points: a little beyond the faces, where a
/// part's end meets its neighbour.
pub const CUBOID_SHARE_GROWTH: f64 = 0.1;

/// [`PrepareOptions::near_part_share`]'s default. Where a part ends is
/// learnt from the points near its end, and by area a table's leg gets a
/// few per cent of them: the overfitted feet ended a little off, and a
/// 1.5x stretch about the legs' tops put them up to 0.037 past the truth's.
/// A quarter split over the parts took the stretched legs of the fresh
/// tables within 1/64 in 4 cases of 6 instead of 1 and left the chairs'
/// and lamps' edits as they were, beyond noise (README, "Near-surface
/// points split over the parts").
pub const DEFAULT_NEAR_PART_SHARE: f64 = 0.25;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct PrepareOptions {
    pub seed: u64,
    /// Redo shapes that are up to date.
    #[serde(skip)]
    pub force: bool,
    /// Surface plus volume points per part (half each).
    pub part_points: usize,
    pub uniform_points: usize,
    pub near_points: usize,
    /// Standard deviations of the near-surface offsets, in equal shares
    /// (the paper: one, 0.05). Smaller ones put points inside and just
    /// outside parts thinner than 0.05, which one wide Gaussian mostly
    /// jumps over.
    pub near_sigmas: Vec<f64>,
    /// The share of the near-surface points spread equally over the parts'
    /// pieces of the surface; the rest are spread by area (the paper: all by
    /// area), which leaves a foot or a thin rail a few dozen points. A
    /// quarter by default ([`DEFAULT_NEAR_PART_SHARE`]).
    pub near_part_share: f64,
    /// The share of the near-surface set drawn instead uniformly inside the
    /// parts' cuboids (grown by [`CUBOID_SHARE_GROWTH`]), equally over the
    /// parts (the paper: none). Where a part does not fill its box (a rail
    /// over a splat, spindles, a curved sheet in a deep box) the empty
    /// inside of the box is where the generalizable network must learn
    /// that the part is not its box, and the surface-bound sets put few
    /// points there. Left out of the serialised options when 0, so that
    /// samples prepared before it keep their source hash.
    #[serde(default, skip_serializing_if = "is_zero")]
    pub near_cuboid_share: f64,
    /// Marching-cubes resolution of the watertight surface of mesh shapes.
    pub surface_resolution: usize,
}

fn is_zero(x: &f64) -> bool {
    *x == 0.0
}

impl Default for PrepareOptions {
    fn default() -> Self {
        Self {
            seed: 0,
            force: false,
            part_points: 5000,
            uniform_points: 50_000,
            near_points: 50_000,
            near_sigmas: vec![0.05],
            near_part_share: DEFAULT_NEAR_PART_SHARE,
            near_cuboid_share: 0.0,
            surface_resolution: 128,
        }
    }
}

/// Near-surface query points of a shape that is to be overfitted
/// ([`PrepareOptions::overfitting`]): four times a training set's.
pub const OVERFITTING_NEAR_POINTS: usize = 200_000;

impl PrepareOptions {
    /// The samples of a shape that is to be overfitted (the Studio, the demo,
    /// the shapes `neuform eval` overfits): [`Default`]'s with
    /// [`OVERFITTING_NEAR_POINTS`] near-surface points. Overfitting draws
    /// every one of its steps from this one shape's set: from 50,000 the
    /// overfitted network learns the set more than the shape (more steps
    /// raise its IoU on the set and its error at fresh points), and four
    /// times as many points lower its error at fresh points and NeuForm's
    /// (README, "More near-surface points to overfit on"). A training set has many shapes,
    /// each drawn a few thousand points at a time, and keeps the default.
    pub fn overfitting() -> Self {
        Self { near_points: OVERFITTING_NEAR_POINTS, ..Self::default() }
    }

    /// The paper's sampling: near-surface offsets of one standard deviation
    /// (0.05), spread by area. The evaluation measures on these samples
    /// whatever the overfitting was given, so that figures stay comparable.
    pub fn paper() -> Self {
        Self { near_sigmas: vec![0.05], near_part_share: 0.0, near_cuboid_share: 0.0, ..Self::default() }
    }

    /// Why these options cannot make samples, if they cannot.
    pub fn check(&self) -> Result<(), String> {
        if self.near_points == 0 {
            return Err("near-surface points: give at least one".into());
        }
        if self.uniform_points == 0 {
            return Err("uniform points: give at least one".into());
        }
        if self.near_sigmas.is_empty() || self.near_sigmas.iter().any(|s| !(s.is_finite() && *s > 0.0)) {
            return Err(format!("near-surface sigmas {:?}: give one or more positive numbers", self.near_sigmas));
        }
        if !(0.0..=1.0).contains(&self.near_part_share) {
            return Err(format!("near-surface part share {}: give a number in [0, 1]", self.near_part_share));
        }
        if !(0.0..=1.0).contains(&self.near_cuboid_share) || self.near_part_share + self.near_cuboid_share > 1.0 {
            return Err(format!(
                "near-surface cuboid share {}: give a number in [0, 1] that with the part share {} makes at most 1",
                self.near_cuboid_share, self.near_part_share
            ));
        }
        Ok(())
    }
}

/// Query points with their ground truth.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Queries {
    pub points: Vec<[f32; 3]>,
    pub sdf: Vec<f32>,
    pub occupancy: Vec<u8>,
}

/// Everything training needs of one shape, in the normalised frame.
#[derive(Clone, Debug, PartialEq)]
pub struct PreparedShape {
    pub id: String,
    pub category: String,
    /// `procedural` or `partnet`.
    pub source: String,
    pub part_names: Vec<String>,
    /// `x_normalised = scale * (x - center)`.
    pub center: [f64; 3],
    pub scale: f64,
    pub cuboids: Vec<Cuboid>,
    /// Per part: points as (local position, local SDF gradient).
    pub part_points: Vec<Vec<[f32; 6]>>,
    pub uniform: Queries,
    pub near: Queries,
    /// The watertight surface, a part label per face (`surface.ply`).
    pub surface: TriMesh,
    /// For an edited training configuration ([`crate::edited`]): the id of
    /// the shape whose part points it keeps.
    pub edited_from: Option<String>,
}

impl PreparedShape {
    /// A hash of the labelled query points (uniform and near-surface):
    /// what overfitting trains on, so that a network overfitted to other
    /// samples of the same shape is not taken for this one's.
    pub fn samples_hash(&self) -> u64 {
        let mut bytes = Vec::new();
        for q in [&self.uniform, &self.near] {
            for (x, o) in q.points.iter().zip(&q.occupancy) {
                x.iter().for_each(|v| bytes.extend_from_slice(&v.to_le_bytes()));
                bytes.push(*o);
            }
        }
        neuform_geometry::fnv1a(&bytes)
    }
}

/// The normalisation of a shape from its part meshes' bounding box.
pub fn normalisation(mesh: &TriMesh) -> (DVec3, f64) {
    let b = mesh.aabb();
    (b.center(), 2.0 / b.extent().max_element())
}

/// The normalisation as a map: `x_n = scale * (x - center)`.
pub fn normaliser(center: DVec3, scale: f64) -> DAffine3 {
    DAffine3::from_scale(DVec3::splat(scale)) * DAffine3::from_translation(-center)
}
