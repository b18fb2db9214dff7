//! Consistent outward orientation of triangle soups, so that winding
//! numbers mean inside/outside.
//!
//! Many PartNet (ShapeNet) meshes are double-sided: every triangle appears
//! twice with opposite windings, and the winding number of such a soup is 0
//! everywhere. Others mix inward and outward faces. We (1) drop the second
//! copy of every triangle, whatever its winding; (2) ask a voxel flood fill
//! where outside is: voxels touched by the surface are walls, the voxels
//! reachable from the grid's border are outside, and each triangle gets
//! votes from a few points spread over it (is the point just in front of it
//! outside and the one behind not, or the reverse?); (3) make windings
//! agree across manifold edges and turn each connected component the way
//! the sum of its votes says, or, where the fill saw nothing (a part whose
//! inside the fill leaked into), so that it encloses a positive volume (as
//! trimesh's `fix_normals` does). This is the idea
//! of Huang et al.'s Manifold (the paper's watertight step) used only to
//! orient, so that the geometry itself is left untouched.

use crate::mesh::TriMesh;
use glam::DVec3;
use std::collections::{HashSet, VecDeque};

/// Returns the soup without duplicate triangles and with faces turned so
/// that their normals point outside. `resolution` is the number of voxels
/// along the longest side of the bounding box.
pub fn orient_outward(mesh: &TriMesh, resolution: usize) -> TriMesh {
    let mut out = without_duplicate_faces(mesh);
    if out.faces.is_empty() {
        return out;
    }
    let grid = VoxelGrid::new(&out, resolution);
    let outside = grid.flood_outside(&out);
    let h = grid.voxel * 1.5;
    // Each face's evidence: + where its normal points outside, - where it
    // points in, 0 where the fill cannot tell (both sides alike).
    let evidence: Vec<i32> = (0..out.faces.len())
        .map(|f| {
            let [a, b, c] = out.triangle(f);
            let n = out.face_area_normal(f).normalize_or_zero();
            // Points spread on the triangle: a large triangle may be half
            // inside another part, and its centroid alone may lie there.
            let m = (a + b + c) / 3.0;
            let probes = [
                m,
                (m + a) * 0.5,
                (m + b) * 0.5,
                (m + c) * 0.5,
                (a + b + m * 2.0) * 0.25,
                (b + c + m * 2.0) * 0.25,
                (c + a + m * 2.0) * 0.25,
            ];
            probes
                .iter()
                .map(|&p| match (grid.is_outside(&outside, p + n * h), grid.is_outside(&outside, p - n * h)) {
                    (true, false) => 1,
                    (false, true) => -1,
                    _ => 0,
                })
                .sum()
        })
        .collect();
    // Make windings agree across manifold edges, component by component,
    // then turn each component the way its evidence (or, lacking any, its
    // enclosed volume) says.
    let (components, flipped) = consistent_components(&out);
    for comp in components {
        let vote: i64 = comp.iter().map(|&f| if flipped[f] { -evidence[f] as i64 } else { evidence[f] as i64 }).sum();
        let volume: f64 = comp
            .iter()
            .map(|&f| {
                let [a, b, c] = out.triangle(f);
                let v = a.dot(b.cross(c)) / 6.0;
                if flipped[f] {
                    -v
                } else {
                    v
                }
            })
            .sum();
        let turn = if vote != 0 { vote < 0 } else { volume < 0.0 };
        for &f in &comp {
            if flipped[f] != turn {
                let [i, j, k] = out.faces[f];
                out.faces[f] = [i, k, j];
            }
        }
    }
    out
}

/// Groups faces into edge-connected components (through edges shared by
/// exactly two faces) and says which faces must be flipped to agree with
/// their component's first face.
fn consistent_components(mesh: &TriMesh) -> (Vec<Vec<usize>>, Vec<bool>) {
    use std::collections::HashMap;
    // Weld by exact position: soups often repeat vertices.
    let mut ids: HashMap<[u64; 3], u32> = HashMap::new();
    let vid: Vec<u32> = mesh
        .vertices
        .iter()
        .map(|p| {
            let n = ids.len() as u32;
            *ids.entry([p.x.to_bits(), p.y.to_bits(), p.z.to_bits()]).or_insert(n)
        })
        .collect();
    let face_v = |f: usize| mesh.faces[f].map(|i| vid[i as usize]);
    let mut edges: HashMap<(u32, u32), Vec<usize>> = HashMap::new();
    for f in 0..mesh.faces.len() {
        let v = face_v(f);
        for e in 0..3 {
            let (a, b) = (v[e], v[(e + 1) % 3]);
            edges.entry((a.min(b), a.max(b))).or_default().push(f);
        }
    }
    let has_directed = |f: usize, a: u32, b: u32| {
        let v = face_v(f);
        (0..3).any(|e| v[e] == a && v[(e + 1) % 3] == b)
    };
    let mut flipped = vec![false; mesh.faces.len()];
    let mut seen = vec![false; mesh.faces.len()];
    let mut components = Vec::new();
    for start in 0..mesh.faces.len() {
        if seen[start] {
            continue;
        }
        seen[start] = true;
        let mut comp = vec![start];
        let mut queue = VecDeque::from([start]);
        while let Some(f) = queue.pop_front() {
            let v = face_v(f);
            for e in 0..3 {
                // The edge as f, in its final orientation, runs it.
                let (mut a, mut b) = (v[e], v[(e + 1) % 3]);
                if flipped[f] {
                    std::mem::swap(&mut a, &mut b);
                }
                let shared = &edges[&(a.min(b), a.max(b))];
                if shared.len() != 2 {
                    continue;
                }
                let g = if shared[0] == f { shared[1] } else { shared[0] };
                if seen[g] {
                    continue;
                }
                seen[g] = true;
                // A neighbour must run the shared edge the other way.
                flipped[g] = has_directed(g, a, b);
                comp.push(g);
                queue.push_back(g);
            }
        }
        components.push(comp);
    }
    (components, flipped)
}

/// Drops every repeat of a triangle (same three vertex positions, in any
/// order and winding), keeping the first.
pub fn without_duplicate_faces(mesh: &TriMesh) -> TriMesh {
    let key = |p: DVec3| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
    let mut seen: HashSet<[[u64; 3]; 3]> = HashSet::with_capacity(mesh.faces.len());
    mesh.filter_faces(|f| {
        let mut k = mesh.triangle(f).map(key);
        k.sort_unstable();
        seen.insert(k)
    })
}

struct VoxelGrid {
    origin: DVec3,
    voxel: f64,
    dims: [usize; 3],
}

impl VoxelGrid {
    fn new(mesh: &TriMesh, resolution: usize) -> Self {
        let b = mesh.aabb();
        let voxel = b.extent().max_element().max(1e-9) / resolution as f64;
        // Two voxels of margin so that the border is outside.
        let origin = b.min - DVec3::splat(2.0 * voxel);
        let dims = ((b.extent() / voxel).ceil().as_uvec3().to_array()).map(|d| d as usize + 5);
        Self { origin, voxel, dims }
    }

    fn index(&self, p: DVec3) -> Option<usize> {
        let q = ((p - self.origin) / self.voxel).floor();
        if q.min_element() < 0.0 {
            return None;
        }
        let (i, j, k) = (q.x as usize, q.y as usize, q.z as usize);
        (i < self.dims[0] && j < self.dims[1] && k < self.dims[2]).then(|| i + self.dims[0] * (j + self.dims[1] * k))
    }

    fn is_outside(&self, outside: &[bool], p: DVec3) -> bool {
        self.index(p).is_none_or(|i| outside[i])
    }

    /// Walls from points sampled on every triangle at half-voxel spacing,
    /// then a 6-connected flood fill of the free voxels from a corner.
    fn flood_outside(&self, mesh: &TriMesh) -> Vec<bool> {
        let total = self.dims[0] * self.dims[1] * self.dims[2];
        let mut wall = vec![false; total];
        let step = self.voxel * 0.5;
        for f in 0..mesh.faces.len() {
            let [a, b, c] = mesh.triangle(f);
            let longest = (b - a).length().max((c - b).length()).max((a - c).length());
            let n = (longest / step).ceil().max(1.0) as usize;
            for i in 0..=n {
                for j in 0..=(n - i) {
                    let (u, v) = (i as f64 / n as f64, j as f64 / n as f64);
                    if let Some(k) = self.index(a + (b - a) * u + (c - a) * v) {
                        wall[k] = true;
                    }
                }
            }
        }
        let mut outside = vec![false; total];
        let mut queue = VecDeque::from([0usize]);
        outside[0] = true;
        let [nx, ny, nz] = self.dims;
        while let Some(i) = queue.pop_front() {
            let (x, y, z) = (i % nx, (i / nx) % ny, i / (nx * ny));
            let mut visit = |j: usize| {
                if !outside[j] && !wall[j] {
                    outside[j] = true;
                    queue.push_back(j);
                }
            };
            if x > 0 {
                visit(i - 1);
            }
            if x + 1 < nx {
                visit(i + 1);
            }
            if y > 0 {
                visit(i - nx);
            }
            if y + 1 < ny {
                visit(i + nx);
            }
            if z > 0 {
                visit(i - nx * ny);
            }
            if z + 1 < nz {
                visit(i + nx * ny);
            }
        }
        outside
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::box_mesh;
    use crate::winding::WindingNumber;

    #[test]
    fn double_sided_and_flipped_soups_become_outward() {
        let b = box_mesh(DVec3::splat(-1.0), DVec3::splat(1.0), 0);
        // Double-sided: every face twice, once reversed. Its winding number is 0.
        let mut double = b.clone();
        let reversed = TriMesh { faces: b.faces.iter().map(|f| [f[0], f[2], f[1]]).collect(), ..b.clone() };
        double.append(&reversed);
        assert!(WindingNumber::new(&double).winding_number(DVec3::ZERO).abs() < 1e-9);
        let fixed = orient_outward(&double, 32);
        assert_eq!(fixed.faces.len(), 12);
        assert!((WindingNumber::new(&fixed).winding_number(DVec3::ZERO) - 1.0).abs() < 1e-6);
        // Half the faces turned inward.
        let mut mixed = b.clone();
        for f in mixed.faces.iter_mut().step_by(2) {
            *f = [f[0], f[2], f[1]];
        }
        let fixed = orient_outward(&mixed, 32);
        assert!((fixed.signed_volume() - 8.0).abs() < 1e-9);
        // A second box inside-out, interpenetrating the first.
        let mut two = b.clone();
        let inner = box_mesh(DVec3::new(0.5, -0.5, -0.5), DVec3::new(2.0, 0.5, 0.5), 1);
        two.append(&TriMesh { faces: inner.faces.iter().map(|f| [f[0], f[2], f[1]]).collect(), ..inner });
        // Its face inside the first box has inside on both sides and keeps
        // its wrong winding, which costs a little winding but not the label.
        let w = WindingNumber::new(&orient_outward(&two, 48));
        assert!(w.winding_number(DVec3::new(1.5, 0.0, 0.0)) >= 0.5, "the protruding part is inside");
        assert!(w.winding_number(DVec3::new(0.0, 0.0, 0.0)) >= 0.5);
        assert!(w.winding_number(DVec3::new(1.5, 0.9, 0.0)).abs() < 0.1);
        assert!(w.winding_number(DVec3::new(3.0, 0.0, 0.0)).abs() < 0.1);
    }
}
