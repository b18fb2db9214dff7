//! Closest points, unsigned distances and their gradients to a mesh (parry3d).

use crate::mesh::TriMesh;
use crate::{GeometryError, Result};
use glam::DVec3;
use parry3d_f64::query::PointQueryWithLocation;
use parry3d_f64::shape::TriMesh as ParryMesh;

/// The nearest surface point to a query, and what it lies on.
#[derive(Clone, Copy, Debug)]
pub struct Closest {
    pub point: DVec3,
    pub distance: f64,
    /// The face the closest point is on.
    pub face: u32,
    /// Unit gradient of the unsigned distance, `(q - point) / distance`
    /// (the face normal where `q` is on the surface).
    pub gradient: DVec3,
}

/// Closest-point queries on a triangle mesh. Degenerate faces are dropped
/// before building (they have no closest point of their own), and face ids
/// are mapped back to the input's.
pub struct SurfaceDistance {
    mesh: ParryMesh,
    face_ids: Vec<u32>,
    normals: Vec<DVec3>,
}

impl SurfaceDistance {
    pub fn new(mesh: &TriMesh) -> Result<Self> {
        let scale = mesh.aabb().extent().max_element().max(f64::MIN_POSITIVE);
        let eps = 1e-14 * scale * scale;
        let face_ids: Vec<u32> =
            (0..mesh.faces.len() as u32).filter(|&f| mesh.face_area_normal(f as usize).length() > eps).collect();
        if face_ids.is_empty() {
            return Err(GeometryError::Degenerate("a mesh without surface area has no distance field".into()));
        }
        let faces: Vec<[u32; 3]> = face_ids.iter().map(|&f| mesh.faces[f as usize]).collect();
        let normals = face_ids.iter().map(|&f| mesh.face_area_normal(f as usize).normalize()).collect();
        let parry = ParryMesh::new(mesh.vertices.clone(), faces)
            .map_err(|e| GeometryError::Degenerate(format!("cannot index the mesh for distance queries: {e:?}")))?;
        Ok(Self { mesh: parry, face_ids, normals })
    }

    pub fn closest(&self, q: DVec3) -> Closest {
        let (proj, (local_face, _)) = self.mesh.project_local_point_and_get_location(q, false);
        let point = proj.point;
        let diff = q - point;
        let distance = diff.length();
        let normal = self.normals[local_face as usize];
        let gradient = if distance > 1e-12 { diff / distance } else { normal };
        Closest { point, distance, face: self.face_ids[local_face as usize], gradient }
    }

    pub fn unsigned_distance(&self, q: DVec3) -> f64 {
        self.closest(q).distance
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::box_mesh;

    #[test]
    fn distance_and_gradient_to_a_box() {
        let m = box_mesh(DVec3::splat(-1.0), DVec3::splat(1.0), 0);
        let d = SurfaceDistance::new(&m).unwrap();
        let c = d.closest(DVec3::new(3.0, 0.2, 0.1));
        assert!((c.distance - 2.0).abs() < 1e-12);
        assert!((c.gradient - DVec3::X).length() < 1e-12);
        let c = d.closest(DVec3::new(2.0, 2.0, 0.0));
        assert!((c.distance - 2f64.sqrt()).abs() < 1e-12);
        // Inside: the distance to the nearest face, gradient pointing inward.
        let c = d.closest(DVec3::new(0.0, 0.7, 0.0));
        assert!((c.distance - 0.3).abs() < 1e-12);
        assert!((c.gradient + DVec3::Y).length() < 1e-9);
        assert!(m.triangle(c.face as usize).iter().all(|v| (v.y - 1.0).abs() < 1e-12));
    }
}
