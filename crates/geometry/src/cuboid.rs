//! Oriented cuboids `C_i = (v_i, e_i, o_i)`: the part annotation of NeuForm
//! (paper, "Shape parameters").

use glam::{DAffine3, DMat3, DVec3};
use serde::{Deserialize, Serialize};

/// An oriented box: centre `v`, full side lengths `e` along its own axes, and
/// an orientation `o` whose columns are those axes in world coordinates.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Cuboid {
    pub center: DVec3,
    /// Full side lengths (not half sizes) along the local x, y, z axes.
    pub size: DVec3,
    /// Rotation from local to world: column k is local axis k in world space.
    pub rotation: DMat3,
}

impl Cuboid {
    pub fn axis_aligned(center: DVec3, size: DVec3) -> Self {
        Self { center, size, rotation: DMat3::IDENTITY }
    }

    /// `T^{-1}_C(x)`: world point to the cuboid's local frame (centred, unscaled).
    pub fn world_to_local(&self, x: DVec3) -> DVec3 {
        self.rotation.transpose() * (x - self.center)
    }

    /// `T_C(x)`: local point to world.
    pub fn local_to_world(&self, x: DVec3) -> DVec3 {
        self.rotation * x + self.center
    }

    /// A local direction (a gradient or normal) to world.
    pub fn local_dir_to_world(&self, d: DVec3) -> DVec3 {
        self.rotation * d
    }

    /// A world direction to local.
    pub fn world_dir_to_local(&self, d: DVec3) -> DVec3 {
        self.rotation.transpose() * d
    }

    /// Exact signed distance `d^s_i(x, C_i)` from `x` to the box surface,
    /// negative inside (the quantity the triweight kernel of Eq. 4 takes).
    pub fn signed_distance(&self, x: DVec3) -> f64 {
        box_signed_distance(self.world_to_local(x), self.size * 0.5)
    }

    pub fn volume(&self) -> f64 {
        self.size.x * self.size.y * self.size.z
    }

    /// The eight corners in world space, in the order (x, y, z) bits: corner
    /// `k` has local sign `+` on axis `a` when bit `a` of `k` is set.
    pub fn corners(&self) -> [DVec3; 8] {
        let h = self.size * 0.5;
        std::array::from_fn(|k| {
            let s = DVec3::new(
                if k & 1 != 0 { 1.0 } else { -1.0 },
                if k & 2 != 0 { 1.0 } else { -1.0 },
                if k & 4 != 0 { 1.0 } else { -1.0 },
            );
            self.local_to_world(s * h)
        })
    }

    /// The twelve edges as pairs of corner indices into [`Cuboid::corners`].
    pub const EDGES: [(usize, usize); 12] =
        [(0, 1), (2, 3), (4, 5), (6, 7), (0, 2), (1, 3), (4, 6), (5, 7), (0, 4), (1, 5), (2, 6), (3, 7)];

    /// The continuous 6-d orientation code: the first two columns of the
    /// rotation (Zhou et al. 2019), which unlike Euler angles has no jumps.
    pub fn orientation_6d(&self) -> [f64; 6] {
        let a = self.rotation.x_axis;
        let b = self.rotation.y_axis;
        [a.x, a.y, a.z, b.x, b.y, b.z]
    }

    /// The 12 numbers that describe the cuboid to a network and in sample
    /// files: centre (3), size (3), 6-d orientation code (6).
    pub fn code(&self) -> [f64; 12] {
        let r = self.orientation_6d();
        [
            self.center.x,
            self.center.y,
            self.center.z,
            self.size.x,
            self.size.y,
            self.size.z,
            r[0],
            r[1],
            r[2],
            r[3],
            r[4],
            r[5],
        ]
    }

    /// The cuboid a [`Cuboid::code`] describes.
    pub fn from_code(c: [f64; 12]) -> Self {
        Self {
            center: DVec3::new(c[0], c[1], c[2]),
            size: DVec3::new(c[3], c[4], c[5]),
            rotation: Self::rotation_from_6d([c[6], c[7], c[8], c[9], c[10], c[11]]),
        }
    }

    /// Rebuilds a rotation from a 6-d code by Gram-Schmidt.
    pub fn rotation_from_6d(code: [f64; 6]) -> DMat3 {
        let a = DVec3::new(code[0], code[1], code[2]).normalize();
        let b = DVec3::new(code[3], code[4], code[5]);
        let b = (b - a * a.dot(b)).normalize();
        DMat3::from_cols(a, b, a.cross(b))
    }

    /// A canonical form of the same box: axes permuted and signed so that the
    /// rotation is proper and as close to the identity as the box allows.
    /// Boxes from a fitting algorithm have arbitrary axis order; canonical
    /// boxes make the 6-d code comparable across shapes.
    pub fn canonical(&self) -> Self {
        let axes = [self.rotation.x_axis, self.rotation.y_axis, self.rotation.z_axis];
        let sizes = [self.size.x, self.size.y, self.size.z];
        let mut used = [false; 3];
        let mut new_axes = [DVec3::ZERO; 3];
        let mut new_sizes = [0.0; 3];
        // Greedy: for each world axis, take the unused box axis most aligned with it.
        for w in 0..3 {
            let world = DVec3::AXES[w];
            let (k, _) = (0..3)
                .filter(|&k| !used[k])
                .map(|k| (k, axes[k].dot(world).abs()))
                .fold((usize::MAX, -1.0), |best, c| if c.1 > best.1 { c } else { best });
            used[k] = true;
            let sign = if axes[k].dot(world) < 0.0 { -1.0 } else { 1.0 };
            new_axes[w] = axes[k] * sign;
            new_sizes[w] = sizes[k];
        }
        // Keep it a proper rotation: fix the third axis from the first two.
        new_axes[2] = new_axes[0].cross(new_axes[1]);
        Self {
            center: self.center,
            size: DVec3::from_array(new_sizes),
            rotation: DMat3::from_cols(new_axes[0], new_axes[1], new_axes[2]),
        }
    }

    /// The cuboid moved by `t`.
    pub fn translated(&self, t: DVec3) -> Self {
        Self { center: self.center + t, ..*self }
    }

    /// The cuboid scaled about its centre by `s` along its own axes.
    pub fn scaled_local(&self, s: DVec3) -> Self {
        Self { size: self.size * s, ..*self }
    }

    /// The affine map that carries this cuboid onto `target`: local frame to
    /// local frame, stretching each local axis by the ratio of sizes. This
    /// is how an edit of a cuboid moves the geometry of its part.
    pub fn affine_to(&self, target: &Cuboid) -> DAffine3 {
        let stretch = DMat3::from_diagonal(target.size / self.size.max(DVec3::splat(1e-12)));
        let linear = target.rotation * stretch * self.rotation.transpose();
        DAffine3 { matrix3: linear, translation: target.center - linear * self.center }
    }

    /// The cuboid rotated about its centre by the world rotation `r`.
    pub fn rotated(&self, r: DMat3) -> Self {
        Self { rotation: r * self.rotation, ..*self }
    }
}

/// The smallest singular value of `m`: the least factor by which `m`
/// stretches any vector, which bounds how a map changes distances.
pub fn min_singular_value(m: DMat3) -> f64 {
    let eig = parry3d_f64::math::SymmetricEigen3::new(m.transpose() * m);
    eig.eigenvalues.min_element().max(0.0).sqrt()
}

/// Exact signed distance from a local point `p` to an axis-aligned box of
/// half sizes `h` centred at the origin.
pub fn box_signed_distance(p: DVec3, h: DVec3) -> f64 {
    let q = p.abs() - h;
    let outside = q.max(DVec3::ZERO).length();
    let inside = q.max_element().min(0.0);
    outside + inside
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::{RngExt, SeedableRng};

    fn random_rotation(rng: &mut impl rand::Rng) -> DMat3 {
        let axis = DVec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0))
            .normalize();
        DMat3::from_axis_angle(axis, rng.random_range(-3.0..3.0))
    }

    /// Brute force: distance to the boundary as the minimum over a dense
    /// sampling of the six faces, signed by an inside test in local space.
    fn brute_force(c: &Cuboid, x: DVec3) -> f64 {
        let n = 60;
        let h = c.size * 0.5;
        let mut best = f64::INFINITY;
        for axis in 0..3 {
            let (u, v) = ((axis + 1) % 3, (axis + 2) % 3);
            for sign in [-1.0, 1.0] {
                for i in 0..=n {
                    for j in 0..=n {
                        let mut p = DVec3::ZERO;
                        p[axis] = sign * h[axis];
                        p[u] = -h[u] + 2.0 * h[u] * i as f64 / n as f64;
                        p[v] = -h[v] + 2.0 * h[v] * j as f64 / n as f64;
                        best = best.min((c.local_to_world(p) - x).length());
                    }
                }
            }
        }
        let l = c.world_to_local(x);
        let inside = l.x.abs() < h.x && l.y.abs() < h.y && l.z.abs() < h.z;
        if inside {
            -best
        } else {
            best
        }
    }

    #[test]
    fn signed_distance_matches_brute_force() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(7);
        for _ in 0..8 {
            let c = Cuboid {
                center: DVec3::new(rng.random_range(-0.5..0.5), rng.random_range(-0.5..0.5), 0.1),
                size: DVec3::new(rng.random_range(0.1..1.0), rng.random_range(0.1..1.0), rng.random_range(0.1..1.0)),
                rotation: random_rotation(&mut rng),
            };
            for _ in 0..20 {
                let x =
                    DVec3::new(rng.random_range(-1.2..1.2), rng.random_range(-1.2..1.2), rng.random_range(-1.2..1.2));
                let exact = c.signed_distance(x);
                let brute = brute_force(&c, x);
                // The face grid spacing bounds the brute-force error.
                let tol = c.size.max_element() / 60.0;
                assert!((exact - brute).abs() <= tol, "exact {exact} brute {brute}");
                assert!(exact.abs() <= brute.abs() + 1e-12, "the exact distance is never above a sampled one");
            }
        }
    }

    #[test]
    fn affine_between_cuboids_maps_corners_and_singular_values() {
        let a = Cuboid {
            center: DVec3::new(0.1, 0.2, 0.3),
            size: DVec3::new(0.2, 0.4, 0.6),
            rotation: DMat3::from_rotation_y(0.4),
        };
        let b = Cuboid {
            center: DVec3::new(-0.3, 0.0, 0.5),
            size: DVec3::new(0.4, 0.4, 0.3),
            rotation: DMat3::from_rotation_x(1.1),
        };
        let m = a.affine_to(&b);
        for (p, q) in a.corners().iter().zip(b.corners()) {
            assert!((m.transform_point3(*p) - q).length() < 1e-12);
        }
        assert!((min_singular_value(m.matrix3) - 0.5).abs() < 1e-9, "the 0.6 side shrank to 0.3");
        assert!((min_singular_value(DMat3::from_diagonal(DVec3::new(3.0, 0.25, 2.0))) - 0.25).abs() < 1e-12);
    }

    #[test]
    fn transforms_round_trip_and_6d_code() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let c = Cuboid {
            center: DVec3::new(0.3, -0.2, 0.5),
            size: DVec3::new(0.2, 0.4, 0.6),
            rotation: random_rotation(&mut rng),
        };
        let x = DVec3::new(0.1, 0.7, -0.4);
        assert!((c.local_to_world(c.world_to_local(x)) - x).length() < 1e-12);
        let r = Cuboid::rotation_from_6d(c.orientation_6d());
        assert!((r - c.rotation).abs().to_cols_array().iter().all(|v| *v < 1e-12));
        let k = c.canonical();
        assert!((k.rotation.determinant() - 1.0).abs() < 1e-9);
        assert!((k.volume() - c.volume()).abs() < 1e-12);
        for _ in 0..50 {
            let p = DVec3::new(rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0), rng.random_range(-1.0..1.0));
            assert!((k.signed_distance(p) - c.signed_distance(p)).abs() < 1e-9, "canonical form is the same box");
        }
    }
}
