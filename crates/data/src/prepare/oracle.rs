//! What a shape's samples are measured against: the exact SDF of a
//! procedural shape, or a mesh's winding number and watertight surface.

use crate::procedural::shape::Evaluator;
use glam::DVec3;
use neuform_geometry::distance::SurfaceDistance;
use neuform_geometry::winding::WindingNumber;

/// Inside/outside, distance and part ownership of a normalised shape.
pub(super) trait Oracle: Sync {
    fn sdf(&self, p: DVec3) -> f64;
    fn gradient(&self, p: DVec3) -> DVec3;
    /// The part whose own geometry is nearest to `p`.
    fn nearest_part(&self, p: DVec3) -> usize;
}

pub(super) struct ProceduralOracle<'a> {
    pub(super) eval: Evaluator<'a>,
}

impl Oracle for ProceduralOracle<'_> {
    fn sdf(&self, p: DVec3) -> f64 {
        self.eval.sdf(p)
    }
    fn gradient(&self, p: DVec3) -> DVec3 {
        self.eval.gradient(p)
    }
    fn nearest_part(&self, p: DVec3) -> usize {
        self.eval.sdf_and_nearest(p).1
    }
}

/// Meshes: the sign from the winding number of the part soups, the
/// distance from the watertight surface, ownership from the soup's labels.
pub(super) struct MeshOracle {
    pub(super) winding: WindingNumber,
    pub(super) soup: SurfaceDistance,
    pub(super) soup_labels: Vec<u32>,
    pub(super) surface: SurfaceDistance,
}

impl Oracle for MeshOracle {
    fn sdf(&self, p: DVec3) -> f64 {
        let d = self.surface.unsigned_distance(p);
        if self.winding.winding_number(p) >= 0.5 {
            -d
        } else {
            d
        }
    }
    fn gradient(&self, p: DVec3) -> DVec3 {
        let c = self.surface.closest(p);
        if self.winding.winding_number(p) >= 0.5 {
            -c.gradient
        } else {
            c.gradient
        }
    }
    fn nearest_part(&self, p: DVec3) -> usize {
        self.soup_labels[self.soup.closest(p).face as usize] as usize
    }
}
