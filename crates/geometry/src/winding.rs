//! Fast generalized winding numbers (Jacobson et al. 2013; Barill et al.
//! 2018) for robust inside/outside on triangle soups.
//!
//! PartNet parts are open, interpenetrating soups: a closest-point sign test
//! flips wherever the nearest triangle faces the wrong way or a hole is
//! nearby, while the winding number degrades gracefully (it is 1 inside a
//! closed surface, 0 outside, and near 1/2 at a hole). We evaluate it with a
//! bounding-volume hierarchy: far clusters of triangles are replaced by a
//! second-order expansion about their area centroid (dipole plus moment),
//! near ones summed exactly as solid angles. No crate offers this, so it is written here.

use crate::mesh::TriMesh;
use glam::{DMat3, DVec3};
use rayon::prelude::*;

const LEAF_SIZE: usize = 8;
/// A cluster is treated as a dipole once the query is `ACCURACY` radii away.
/// With second-order terms, 3 keeps the error near 1e-2 (measured by
/// `neuform bench --which winding` on a procedural chair: 1.4e-2 at most
/// over 200 random points; first-order terms alone gave 8e-2), far from
/// the 1/2 threshold that inside/outside uses.
const ACCURACY: f64 = 3.0;

struct Node {
    /// Area-weighted centroid of the cluster.
    center: DVec3,
    /// Sum of area-weighted normals (half cross products).
    normal_sum: DVec3,
    /// Second-order moment `sum_t (c_t - center) (a_t n_t)^T` over the
    /// cluster's triangles (centroid `c_t`, area-weighted normal `a_t n_t`).
    moment: DMat3,
    /// Radius of the ball about `center` that holds every vertex.
    radius: f64,
    /// Either `[first, count]` of a leaf's triangles, or children indices.
    first: u32,
    count: u32,
    left: u32,
    right: u32,
}

/// A winding-number evaluator built once per mesh.
pub struct WindingNumber {
    triangles: Vec<[DVec3; 3]>,
    nodes: Vec<Node>,
}

/// Solid angle of triangle `t` seen from `q` (Van Oosterom and Strackee 1983),
/// signed by orientation.
pub fn solid_angle(t: &[DVec3; 3], q: DVec3) -> f64 {
    let a = t[0] - q;
    let b = t[1] - q;
    let c = t[2] - q;
    let (la, lb, lc) = (a.length(), b.length(), c.length());
    let num = a.dot(b.cross(c));
    let den = la * lb * lc + a.dot(b) * lc + b.dot(c) * la + c.dot(a) * lb;
    2.0 * num.atan2(den)
}

impl WindingNumber {
    pub fn new(mesh: &TriMesh) -> Self {
        let triangles: Vec<[DVec3; 3]> = (0..mesh.faces.len()).map(|f| mesh.triangle(f)).collect();
        let mut order: Vec<u32> = (0..triangles.len() as u32).collect();
        let centroids: Vec<DVec3> = triangles.iter().map(|t| (t[0] + t[1] + t[2]) / 3.0).collect();
        let mut nodes = Vec::with_capacity(2 * triangles.len() / LEAF_SIZE + 1);
        if !triangles.is_empty() {
            build(&triangles, &centroids, &mut order, 0, &mut nodes);
        }
        let triangles = order.iter().map(|&i| triangles[i as usize]).collect();
        Self { triangles, nodes }
    }

    /// The winding number at `q`: about 1 inside, 0 outside.
    pub fn winding_number(&self, q: DVec3) -> f64 {
        if self.nodes.is_empty() {
            return 0.0;
        }
        let mut total = 0.0;
        let mut stack = [0u32; 64];
        let mut top = 1;
        while top > 0 {
            top -= 1;
            let node = &self.nodes[stack[top] as usize];
            let d = node.center - q;
            let dist = d.length();
            if dist > ACCURACY * node.radius {
                // Taylor expansion of the kernel r / |r|^3 about the
                // cluster's centre (Barill et al. 2018), to second order:
                // the dipole term plus tr(J M), J the kernel's Jacobian.
                let r2 = dist * dist;
                let inv3 = 1.0 / (r2 * dist);
                let dipole = node.normal_sum.dot(d) * inv3;
                let m = &node.moment;
                let trace = m.x_axis.x + m.y_axis.y + m.z_axis.z;
                let second = trace * inv3 - 3.0 * d.dot(*m * d) * inv3 / r2;
                total += dipole + second;
                continue;
            }
            if node.count > 0 {
                let tris = &self.triangles[node.first as usize..(node.first + node.count) as usize];
                total += tris.iter().map(|t| solid_angle(t, q)).sum::<f64>();
            } else {
                stack[top] = node.left;
                stack[top + 1] = node.right;
                top += 2;
            }
        }
        total / (4.0 * std::f64::consts::PI)
    }

    /// Winding numbers of many points, in parallel.
    pub fn winding_numbers(&self, points: &[DVec3]) -> Vec<f64> {
        points.par_iter().with_min_len(256).map(|&q| self.winding_number(q)).collect()
    }

    /// `true` where the winding number is at least 1/2.
    pub fn inside(&self, points: &[DVec3]) -> Vec<bool> {
        points.par_iter().with_min_len(256).map(|&q| self.winding_number(q) >= 0.5).collect()
    }

    /// Winding numbers by exact summation over every triangle (slow; for tests
    /// and to check the approximation).
    pub fn winding_number_exact(&self, q: DVec3) -> f64 {
        self.triangles.iter().map(|t| solid_angle(t, q)).sum::<f64>() / (4.0 * std::f64::consts::PI)
    }
}

fn build(tris: &[[DVec3; 3]], centroids: &[DVec3], order: &mut [u32], first: usize, nodes: &mut Vec<Node>) -> u32 {
    let index = nodes.len() as u32;
    // Dipole terms: area-weighted normal sum and area centroid.
    let mut normal_sum = DVec3::ZERO;
    let mut weighted = DVec3::ZERO;
    let mut area = 0.0;
    let mut cmin = DVec3::INFINITY;
    let mut cmax = DVec3::NEG_INFINITY;
    for &i in order.iter() {
        let t = &tris[i as usize];
        let an = 0.5 * (t[1] - t[0]).cross(t[2] - t[0]);
        let a = an.length();
        normal_sum += an;
        weighted += centroids[i as usize] * a;
        area += a;
        cmin = cmin.min(centroids[i as usize]);
        cmax = cmax.max(centroids[i as usize]);
    }
    let center = if area > 0.0 { weighted / area } else { (cmin + cmax) * 0.5 };
    let radius =
        order.iter().flat_map(|&i| tris[i as usize].iter()).map(|v| (*v - center).length()).fold(0.0, f64::max);
    let mut moment = DMat3::ZERO;
    for &i in order.iter() {
        let t = &tris[i as usize];
        let an = 0.5 * (t[1] - t[0]).cross(t[2] - t[0]);
        let off = centroids[i as usize] - center;
        moment += DMat3::from_cols(off * an.x, off * an.y, off * an.z);
    }
    nodes.push(Node { center, normal_sum, moment, radius, first: first as u32, count: 0, left: 0, right: 0 });
    if order.len() <= LEAF_SIZE {
        nodes[index as usize].count = order.len() as u32;
        return index;
    }
    let axis = (cmax - cmin).max_position();
    let mid = order.len() / 2;
    order.select_nth_unstable_by(mid, |&a, &b| centroids[a as usize][axis].total_cmp(&centroids[b as usize][axis]));
    let (lo, hi) = order.split_at_mut(mid);
    let left = build(tris, centroids, lo, first, nodes);
    let right = build(tris, centroids, hi, first + mid, nodes);
    nodes[index as usize].left = left;
    nodes[index as usize].right = right;
    index
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use crate::mesh::tests::box_mesh;
    use rand::{RngExt, SeedableRng};

    /// A closed UV sphere with `n` rings.
    pub fn sphere(center: DVec3, r: f64, n: usize) -> TriMesh {
        let mut v = vec![center + DVec3::Y * r];
        for i in 1..n {
            let th = std::f64::consts::PI * i as f64 / n as f64;
            for j in 0..2 * n {
                let ph = std::f64::consts::PI * j as f64 / n as f64;
                v.push(center + r * DVec3::new(th.sin() * ph.cos(), th.cos(), th.sin() * ph.sin()));
            }
        }
        v.push(center - DVec3::Y * r);
        let m = 2 * n as u32;
        let ring = |i: u32, j: u32| 1 + i * m + (j % m);
        let mut f = Vec::new();
        for j in 0..m {
            f.push([0, ring(0, j + 1), ring(0, j)]);
        }
        for i in 0..(n as u32 - 2) {
            for j in 0..m {
                f.push([ring(i, j), ring(i, j + 1), ring(i + 1, j + 1)]);
                f.push([ring(i, j), ring(i + 1, j + 1), ring(i + 1, j)]);
            }
        }
        let last = v.len() as u32 - 1;
        for j in 0..m {
            f.push([last, ring(n as u32 - 2, j), ring(n as u32 - 2, j + 1)]);
        }
        TriMesh::new(v, f, 0)
    }

    fn random_points(n: usize, seed: u64) -> Vec<DVec3> {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
        (0..n)
            .map(|_| DVec3::new(rng.random_range(-1.5..1.5), rng.random_range(-1.5..1.5), rng.random_range(-1.5..1.5)))
            .collect()
    }

    #[test]
    fn closed_mesh_is_one_inside_zero_outside() {
        let s = sphere(DVec3::ZERO, 1.0, 24);
        assert!(s.signed_volume() > 0.0, "sphere fixture is outward");
        let w = WindingNumber::new(&s);
        let mut wrong = 0;
        for q in random_points(3000, 2) {
            let r = q.length();
            if (r - 1.0).abs() < 0.02 {
                continue; // the polygonal sphere differs from the round one there
            }
            let wn = w.winding_number(q);
            let exact = w.winding_number_exact(q);
            // Measured: 0.033 at worst, near the centre of this coarse
            // sphere, where all clusters sit at the kernel's tolerance.
            assert!((wn - exact).abs() < 0.04, "fast {wn} exact {exact} at {q}");
            if (wn >= 0.5) != (r < 1.0) {
                wrong += 1;
            }
        }
        assert_eq!(wrong, 0);
    }

    #[test]
    fn holed_mesh_degrades_gracefully() {
        // A box with its top removed: deep inside, the winding number stays
        // near 1; far outside, near 0; at the hole, near 1/2.
        let b = box_mesh(DVec3::splat(-1.0), DVec3::splat(1.0), 0);
        let holed = b.filter_faces(|f| {
            let t = b.triangle(f);
            !(t.iter().all(|v| (v.y - 1.0).abs() < 1e-12))
        });
        assert_eq!(holed.faces.len(), 10);
        let w = WindingNumber::new(&holed);
        assert!(w.winding_number(DVec3::new(0.0, -0.5, 0.0)) > 0.6);
        assert!(w.winding_number(DVec3::new(0.0, -3.0, 0.0)).abs() < 0.05);
        let at_hole = w.winding_number(DVec3::new(0.0, 1.0, 0.0));
        assert!((at_hole - 0.5).abs() < 0.05, "{at_hole}");
    }

    #[test]
    fn interpenetrating_parts_union_inside() {
        // Two overlapping closed spheres as one soup: the winding number is 2
        // in the overlap, 1 in either alone, 0 outside. `>= 1/2` gives the union.
        let mut soup = sphere(DVec3::new(-0.3, 0.0, 0.0), 0.6, 16);
        soup.append(&sphere(DVec3::new(0.3, 0.0, 0.0), 0.6, 16));
        let w = WindingNumber::new(&soup);
        assert!((w.winding_number(DVec3::ZERO) - 2.0).abs() < 0.02);
        assert!((w.winding_number(DVec3::new(-0.7, 0.0, 0.0)) - 1.0).abs() < 0.02);
        let mut wrong = 0;
        for q in random_points(2000, 5) {
            let d0 = (q - DVec3::new(-0.3, 0.0, 0.0)).length() - 0.6;
            let d1 = (q - DVec3::new(0.3, 0.0, 0.0)).length() - 0.6;
            let d = d0.min(d1);
            if d.abs() < 0.03 {
                continue;
            }
            if w.inside(&[q])[0] != (d < 0.0) {
                wrong += 1;
            }
        }
        assert_eq!(wrong, 0);
    }
}
