//! An indexed triangle mesh with a part label per face.

use crate::error::{GeometryError, Result};
use glam::DVec3;

/// Pieces of a mesh smaller than this share of its area are not counted as
/// pieces (marching-cubes specks); a chair leg is about 1-3% of a chair's area.
pub const PIECE_MIN_AREA_SHARE: f64 = 0.002;

/// Indexed triangles with one part label per face. A PartNet shape is one
/// such mesh whose labels say which part each triangle came from; a mesh
/// with a single part has every label 0.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct TriMesh {
    pub vertices: Vec<DVec3>,
    pub faces: Vec<[u32; 3]>,
    /// `face_parts[f]` is the part of face `f`; same length as `faces`.
    pub face_parts: Vec<u32>,
}

/// An axis-aligned bounding box.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Aabb {
    pub min: DVec3,
    pub max: DVec3,
}

impl Aabb {
    pub const EMPTY: Aabb = Aabb { min: DVec3::INFINITY, max: DVec3::NEG_INFINITY };

    pub fn from_points<'a>(points: impl IntoIterator<Item = &'a DVec3>) -> Self {
        points.into_iter().fold(Self::EMPTY, |b, p| b.grow(*p))
    }

    pub fn grow(self, p: DVec3) -> Self {
        Self { min: self.min.min(p), max: self.max.max(p) }
    }

    pub fn union(self, o: Aabb) -> Self {
        Self { min: self.min.min(o.min), max: self.max.max(o.max) }
    }

    pub fn center(&self) -> DVec3 {
        (self.min + self.max) * 0.5
    }

    pub fn extent(&self) -> DVec3 {
        self.max - self.min
    }

    pub fn is_empty(&self) -> bool {
        self.min.x > self.max.x
    }

    /// Whether `p` lies in the box, its faces included.
    pub fn contains(&self, p: DVec3) -> bool {
        p.cmpge(self.min).all() && p.cmple(self.max).all()
    }
}

impl TriMesh {
    /// A mesh whose faces all belong to part `part`.
    pub fn new(vertices: Vec<DVec3>, faces: Vec<[u32; 3]>, part: u32) -> Self {
        let face_parts = vec![part; faces.len()];
        Self { vertices, faces, face_parts }
    }

    /// A closed, outward-oriented axis-aligned box (12 triangles), every
    /// face labelled `part`.
    pub fn axis_aligned_box(min: DVec3, max: DVec3, part: u32) -> TriMesh {
        let v: Vec<DVec3> = (0..8)
            .map(|k| {
                DVec3::new(
                    if k & 1 != 0 { max.x } else { min.x },
                    if k & 2 != 0 { max.y } else { min.y },
                    if k & 4 != 0 { max.z } else { min.z },
                )
            })
            .collect();
        let quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]];
        let faces = quads.iter().flat_map(|q| [[q[0], q[1], q[2]], [q[0], q[2], q[3]]]).collect();
        TriMesh::new(v, faces, part)
    }

    /// Checks indices, label count and finiteness; `what` names the mesh in errors.
    pub fn validate(&self, what: &str) -> Result<()> {
        let bad = |message: String| GeometryError::Format { path: what.to_string(), message };
        if self.face_parts.len() != self.faces.len() {
            return Err(bad(format!("{} faces but {} part labels", self.faces.len(), self.face_parts.len())));
        }
        if let Some(v) = self.vertices.iter().position(|v| !v.is_finite()) {
            return Err(bad(format!("vertex {v} is not finite")));
        }
        let n = self.vertices.len() as u32;
        if let Some(f) = self.faces.iter().position(|f| f.iter().any(|&i| i >= n)) {
            return Err(bad(format!("face {f} indexes a vertex beyond the {n} vertices")));
        }
        Ok(())
    }

    pub fn triangle(&self, f: usize) -> [DVec3; 3] {
        let [a, b, c] = self.faces[f];
        [self.vertices[a as usize], self.vertices[b as usize], self.vertices[c as usize]]
    }

    /// The face's normal scaled by twice its area (zero for a degenerate face).
    pub fn face_area_normal(&self, f: usize) -> DVec3 {
        let [a, b, c] = self.triangle(f);
        (b - a).cross(c - a)
    }

    pub fn face_area(&self, f: usize) -> f64 {
        0.5 * self.face_area_normal(f).length()
    }

    pub fn area(&self) -> f64 {
        (0..self.faces.len()).map(|f| self.face_area(f)).sum()
    }

    pub fn aabb(&self) -> Aabb {
        Aabb::from_points(&self.vertices)
    }

    /// The part labels present, sorted.
    pub fn parts(&self) -> Vec<u32> {
        let mut p = self.face_parts.clone();
        p.sort_unstable();
        p.dedup();
        p
    }

    /// Appends `other`, keeping its labels.
    pub fn append(&mut self, other: &TriMesh) {
        let offset = self.vertices.len() as u32;
        self.vertices.extend_from_slice(&other.vertices);
        self.faces.extend(other.faces.iter().map(|f| f.map(|i| i + offset)));
        self.face_parts.extend_from_slice(&other.face_parts);
    }

    /// The faces with label `part`, with only the vertices they use.
    pub fn part_submesh(&self, part: u32) -> TriMesh {
        self.filter_faces(|f| self.face_parts[f] == part)
    }

    /// The faces for which `keep` holds, with only the vertices they use.
    pub fn filter_faces(&self, mut keep: impl FnMut(usize) -> bool) -> TriMesh {
        let mut remap = vec![u32::MAX; self.vertices.len()];
        let mut out = TriMesh::default();
        for f in 0..self.faces.len() {
            if !keep(f) {
                continue;
            }
            let face = self.faces[f].map(|i| {
                let r = &mut remap[i as usize];
                if *r == u32::MAX {
                    *r = out.vertices.len() as u32;
                    out.vertices.push(self.vertices[i as usize]);
                }
                *r
            });
            out.faces.push(face);
            out.face_parts.push(self.face_parts[f]);
        }
        out
    }

    /// Applies `map` to every vertex. `map` must preserve orientation (a
    /// similarity with positive scale), or the winding will be inverted.
    pub fn map_vertices(&mut self, map: impl Fn(DVec3) -> DVec3) {
        for v in &mut self.vertices {
            *v = map(*v);
        }
    }

    /// Per-vertex normals: area-weighted sums of the adjacent face normals.
    pub fn vertex_normals(&self) -> Vec<DVec3> {
        let mut n = vec![DVec3::ZERO; self.vertices.len()];
        for (f, face) in self.faces.iter().enumerate() {
            let an = self.face_area_normal(f);
            for &i in face {
                n[i as usize] += an;
            }
        }
        n.iter().map(|v| v.normalize_or_zero()).collect()
    }

    /// Removes faces with (near) zero area, which carry no surface and upset
    /// normals and closest-point queries.
    pub fn without_degenerate_faces(&self) -> TriMesh {
        let scale = self.aabb().extent().max_element().max(f64::MIN_POSITIVE);
        let eps = 1e-14 * scale * scale;
        self.filter_faces(|f| self.face_area_normal(f).length() > eps)
    }

    /// The areas of the mesh's connected components (faces that share a
    /// vertex index are connected; meshes from marching cubes and the
    /// readers weld their vertices), largest first.
    pub fn component_areas(&self) -> Vec<f64> {
        let mut parent: Vec<u32> = (0..self.vertices.len() as u32).collect();
        fn root(parent: &mut [u32], mut v: u32) -> u32 {
            while parent[v as usize] != v {
                parent[v as usize] = parent[parent[v as usize] as usize];
                v = parent[v as usize];
            }
            v
        }
        for f in &self.faces {
            let a = root(&mut parent, f[0]);
            for &v in &f[1..] {
                let b = root(&mut parent, v);
                if a != b {
                    parent[b as usize] = a;
                }
            }
        }
        let mut area = std::collections::HashMap::<u32, f64>::new();
        for (k, f) in self.faces.iter().enumerate() {
            *area.entry(root(&mut parent, f[0])).or_default() += self.face_area(k);
        }
        let mut areas: Vec<f64> = area.into_values().collect();
        areas.sort_by(|a, b| b.total_cmp(a));
        areas
    }

    /// Connected pieces whose area is at least `min_fraction` (e.g.
    /// [`PIECE_MIN_AREA_SHARE`]) of the whole
    /// mesh's: a leg stub or a floating back counts, a speck of noise does not.
    pub fn pieces(&self, min_fraction: f64) -> usize {
        let areas = self.component_areas();
        let total: f64 = areas.iter().sum();
        areas.iter().filter(|&&a| a >= min_fraction * total && a > 0.0).count()
    }

    /// The signed volume enclosed (positive for a closed, outward-oriented mesh).
    pub fn signed_volume(&self) -> f64 {
        (0..self.faces.len())
            .map(|f| {
                let [a, b, c] = self.triangle(f);
                a.dot(b.cross(c)) / 6.0
            })
            .sum()
    }
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;

    /// A closed, outward-oriented axis-aligned box mesh (12 triangles).
    pub fn box_mesh(min: DVec3, max: DVec3, part: u32) -> TriMesh {
        TriMesh::axis_aligned_box(min, max, part)
    }

    #[test]
    fn box_mesh_is_closed_and_outward() {
        let m = box_mesh(DVec3::splat(-1.0), DVec3::splat(1.0), 0);
        assert!((m.signed_volume() - 8.0).abs() < 1e-12);
        assert!((m.area() - 24.0).abs() < 1e-12);
        m.validate("box").unwrap();
    }

    #[test]
    fn pieces_count_components_above_an_area_share() {
        // Two separate boxes (areas 24 and 6) and a tiny one (area 6e-4).
        let mut m = box_mesh(DVec3::splat(-1.0), DVec3::splat(1.0), 0);
        m.append(&box_mesh(DVec3::splat(2.0), DVec3::splat(3.0), 1));
        m.append(&box_mesh(DVec3::splat(5.0), DVec3::splat(5.01), 2));
        let areas = m.component_areas();
        assert_eq!(areas.len(), 3);
        assert!((areas[0] - 24.0).abs() < 1e-9 && (areas[1] - 6.0).abs() < 1e-9);
        assert_eq!(m.pieces(0.01), 2);
        assert_eq!(m.pieces(0.5), 1);
        assert_eq!(m.pieces(0.0), 3);
        assert_eq!(TriMesh::default().pieces(0.01), 0);
    }

    #[test]
    fn submesh_and_append_keep_labels() {
        let mut m = box_mesh(DVec3::ZERO, DVec3::ONE, 0);
        m.append(&box_mesh(DVec3::splat(2.0), DVec3::splat(3.0), 5));
        assert_eq!(m.parts(), vec![0, 5]);
        let p = m.part_submesh(5);
        assert_eq!(p.faces.len(), 12);
        assert_eq!(p.vertices.len(), 8);
        assert!((p.signed_volume() - 1.0).abs() < 1e-12);
        let mut bad = m.clone();
        bad.faces[0][0] = 99;
        assert!(bad.validate("bad").is_err());
    }
}
