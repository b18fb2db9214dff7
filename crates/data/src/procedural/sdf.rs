//! Signed-distance building blocks of procedural parts: primitives in a
//! part's local frame, fine surface detail, placement (the part's transform,
//! which edits change), and the smooth union that forms joints.
//!
//! Distances here are exact for the plain primitives and Lipschitz-bounded
//! (never more than the true distance, gradient norm at most 1) once detail,
//! non-uniform scale or blending enter: the sign, and so the occupancy, is
//! always exact, and marching cubes may refine by distance safely.

use glam::{DMat3, DVec2, DVec3};
use neuform_geometry::cuboid::box_signed_distance;
use serde::{Deserialize, Serialize};

/// A solid in a part's local frame.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Primitive {
    /// A box with rounded (bevelled) edges: `half` sizes include the rounding.
    RoundBox { half: DVec3, radius: f64 },
    /// A capped cone along y (a cylinder when the radii agree), optionally
    /// turned: its radius swells by `turn_amplitude * sin(turn_frequency * y)`.
    Cylinder { half_height: f64, radius_bottom: f64, radius_top: f64, turn_amplitude: f64, turn_frequency: f64 },
    /// A ring in the xz plane.
    Torus { major: f64, minor: f64 },
    /// A hollow frustum along y with walls `thickness` thick (lamp shades).
    Shell { half_height: f64, radius_bottom: f64, radius_top: f64, thickness: f64 },
    /// A bent sheet: a circular arc in the xz plane of chord `2 half_chord`
    /// along x, bulging by `sagitta` (at most `half_chord`) towards -z, drawn
    /// `thickness` thick (round at its edges) and extruded `2 half_length`
    /// along y; it fills a box of depth `sagitta + thickness`, centred. Real
    /// chairs' backs and arms are often such sheets and bars inside a much
    /// deeper cuboid, which a box filling the cuboid never teaches.
    BentSheet { half_chord: f64, sagitta: f64, thickness: f64, half_length: f64 },
}

impl Primitive {
    /// Half sizes of a local axis-aligned box that holds the solid (and
    /// any detail of a few millimetres).
    pub fn half_extent(&self) -> DVec3 {
        match *self {
            Primitive::RoundBox { half, .. } => half,
            Primitive::Cylinder { half_height, radius_bottom, radius_top, turn_amplitude, .. } => {
                let r = radius_bottom.max(radius_top) + turn_amplitude.abs();
                DVec3::new(r, half_height, r)
            }
            Primitive::Torus { major, minor } => DVec3::new(major + minor, minor, major + minor),
            Primitive::Shell { half_height, radius_bottom, radius_top, thickness } => {
                let r = radius_bottom.max(radius_top) + thickness;
                DVec3::new(r, half_height + thickness, r)
            }
            Primitive::BentSheet { half_chord, sagitta, thickness, half_length } => {
                DVec3::new(half_chord + thickness * 0.5, half_length, (sagitta + thickness) * 0.5)
            }
        }
    }

    pub fn distance(&self, p: DVec3) -> f64 {
        match *self {
            Primitive::RoundBox { half, radius } => {
                let r = radius.min(half.min_element());
                box_signed_distance(p, half - DVec3::splat(r)) - r
            }
            Primitive::Cylinder { half_height, radius_bottom, radius_top, turn_amplitude, turn_frequency } => {
                let turn = turn_amplitude * (turn_frequency * p.y).sin();
                let d = capped_cone(p, half_height, radius_bottom + turn, radius_top + turn);
                // The swelling tilts the wall by at most amplitude x frequency.
                d / (1.0 + (turn_amplitude * turn_frequency).abs())
            }
            Primitive::Torus { major, minor } => {
                DVec2::new(DVec2::new(p.x, p.z).length() - major, p.y).length() - minor
            }
            Primitive::Shell { half_height, radius_bottom, radius_top, thickness } => {
                capped_cone_open(p, half_height, radius_bottom, radius_top).abs() - thickness * 0.5
            }
            Primitive::BentSheet { half_chord, sagitta, thickness, half_length } => {
                let across = arc_distance(DVec2::new(p.x, p.z), half_chord, sagitta) - thickness * 0.5;
                let along = p.y.abs() - half_length;
                let outside = DVec2::new(across.max(0.0), along.max(0.0)).length();
                outside + across.max(along).min(0.0)
            }
        }
    }
}

/// Exact distance in the plane to the arc through `(±a, s/2)` and `(0, -s/2)`
/// (`0 < s <= a`, so at most a half circle: a point outside the arc's wedge
/// is nearest to an end).
fn arc_distance(q: DVec2, a: f64, s: f64) -> f64 {
    let s = s.clamp(1e-9, a.max(1e-9));
    let r = (a * a + s * s) / (2.0 * s);
    let v = q - DVec2::new(0.0, r - s * 0.5);
    // Angles from the apex direction (-z), against the ends' angle.
    let angle = v.x.abs().atan2(-v.y);
    let end_angle = a.atan2(r - s);
    if angle <= end_angle {
        (v.length() - r).abs()
    } else {
        (DVec2::new(q.x.abs(), q.y) - DVec2::new(a, s * 0.5)).length()
    }
}

/// Exact distance to a capped cone along y (Quilez).
fn capped_cone(p: DVec3, h: f64, r1: f64, r2: f64) -> f64 {
    let q = DVec2::new(DVec2::new(p.x, p.z).length(), p.y);
    let k1 = DVec2::new(r2, h);
    let k2 = DVec2::new(r2 - r1, 2.0 * h);
    let ca = DVec2::new(q.x - q.x.min(if q.y < 0.0 { r1 } else { r2 }), q.y.abs() - h);
    let t = ((k1 - q).dot(k2) / k2.dot(k2)).clamp(0.0, 1.0);
    let cb = q - k1 + k2 * t;
    let s = if cb.x < 0.0 && ca.y < 0.0 { -1.0 } else { 1.0 };
    s * ca.dot(ca).min(cb.dot(cb)).sqrt()
}

/// Unsigned distance to the lateral surface of a frustum (no caps), signed
/// by the side: used to build shells.
fn capped_cone_open(p: DVec3, h: f64, r1: f64, r2: f64) -> f64 {
    let q = DVec2::new(DVec2::new(p.x, p.z).length(), p.y);
    let a = DVec2::new(r1, -h);
    let b = DVec2::new(r2, h);
    let ab = b - a;
    let t = ((q - a).dot(ab) / ab.dot(ab)).clamp(0.0, 1.0);
    (q - (a + ab * t)).length()
}

/// A primitive placed inside its part (parts such as a slatted back are
/// several primitives joined hard, since PartNet counts them as one part).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Element {
    pub primitive: Primitive,
    pub offset: DVec3,
    /// Rotation of the element in the part's frame (columns are its axes).
    pub rotation: DMat3,
}

impl Element {
    pub fn at(primitive: Primitive, offset: DVec3) -> Self {
        Self { primitive, offset, rotation: DMat3::IDENTITY }
    }

    pub fn distance(&self, p: DVec3) -> f64 {
        self.primitive.distance(self.rotation.transpose() * (p - self.offset))
    }

    /// Corners of a box in the part's frame that holds the element.
    pub fn bound_corners(&self) -> [DVec3; 8] {
        let h = self.primitive.half_extent();
        std::array::from_fn(|k| {
            let s = DVec3::new(
                if k & 1 != 0 { 1.0 } else { -1.0 },
                if k & 2 != 0 { 1.0 } else { -1.0 },
                if k & 4 != 0 { 1.0 } else { -1.0 },
            );
            self.offset + self.rotation * (s * h)
        })
    }
}

/// Fine surface detail: a displacement of the part's distance by a pattern
/// with per-shape random frequency and phase, fixed in the part's frame so
/// that it moves, turns and stretches with the part under an edit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case")]
pub enum Detail {
    None,
    /// Parallel grooves across `axis` (0, 1, 2): `amplitude * sin(freq * p[axis] + phase)`.
    Grooves {
        axis: usize,
        amplitude: f64,
        frequency: f64,
        phase: f64,
    },
    /// A carved relief, a product of sines over two axes.
    Carving {
        axes: [usize; 2],
        amplitude: f64,
        frequency: [f64; 2],
        phase: [f64; 2],
    },
    /// Rings around a turned part (y axis), sharpened so they read as beads.
    Beads {
        amplitude: f64,
        frequency: f64,
        phase: f64,
    },
}

impl Detail {
    /// The displacement at `p` (positive carves in).
    pub fn displacement(&self, p: DVec3) -> f64 {
        match *self {
            Detail::None => 0.0,
            Detail::Grooves { axis, amplitude, frequency, phase } => amplitude * (frequency * p[axis] + phase).sin(),
            Detail::Carving { axes, amplitude, frequency, phase } => {
                amplitude * (frequency[0] * p[axes[0]] + phase[0]).sin() * (frequency[1] * p[axes[1]] + phase[1]).sin()
            }
            Detail::Beads { amplitude, frequency, phase } => {
                let s = (frequency * p.y + phase).sin();
                amplitude * (s * s * s)
            }
        }
    }

    /// An upper bound of the displacement's gradient norm, to keep the
    /// displaced distance Lipschitz.
    pub fn slope(&self) -> f64 {
        match *self {
            Detail::None => 0.0,
            Detail::Grooves { amplitude, frequency, .. } => (amplitude * frequency).abs(),
            Detail::Carving { amplitude, frequency, .. } => amplitude.abs() * frequency[0].hypot(frequency[1]),
            Detail::Beads { amplitude, frequency, .. } => 3.0 * (amplitude * frequency).abs(),
        }
    }
}

/// Smooth union of distances (the log-sum-exp smooth minimum, which unlike
/// the polynomial one does not depend on the order of the parts), with blend
/// radius `k`: where two parts meet, the surface grows a fillet about `k`
/// wide. It is not local: within a few `k` of any other part the surface
/// swells by `k ln(1 + sum exp(-(d_i - m) / k))`, so moving a part away from
/// its neighbours (an edit) changes its free ends too; only beyond them is
/// a lone part left as it is.
pub fn smooth_union(distances: &[f64], k: f64) -> f64 {
    let m = distances.iter().copied().fold(f64::INFINITY, f64::min);
    if !m.is_finite() || k <= 0.0 {
        return m;
    }
    let s: f64 = distances.iter().map(|d| (-(d - m) / k).exp()).sum();
    m - k * s.ln()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn primitives_have_the_right_zero_sets() {
        let b = Primitive::RoundBox { half: DVec3::new(0.5, 0.2, 0.1), radius: 0.02 };
        assert!((b.distance(DVec3::new(0.5, 0.0, 0.0))).abs() < 1e-12);
        assert!((b.distance(DVec3::new(0.7, 0.0, 0.0)) - 0.2).abs() < 1e-12);
        let c = Primitive::Cylinder {
            half_height: 0.5,
            radius_bottom: 0.1,
            radius_top: 0.1,
            turn_amplitude: 0.0,
            turn_frequency: 0.0,
        };
        assert!((c.distance(DVec3::new(0.3, 0.0, 0.0)) - 0.2).abs() < 1e-12);
        assert!((c.distance(DVec3::new(0.0, 0.7, 0.0)) - 0.2).abs() < 1e-12);
        assert!(c.distance(DVec3::ZERO) < 0.0);
        let t = Primitive::Torus { major: 0.3, minor: 0.05 };
        assert!(t.distance(DVec3::new(0.3, 0.0, 0.0)) < 0.0 && t.distance(DVec3::ZERO) > 0.0);
        let s = Primitive::Shell { half_height: 0.2, radius_bottom: 0.3, radius_top: 0.15, thickness: 0.01 };
        assert!(s.distance(DVec3::ZERO) > 0.0, "a shell is hollow");
        assert!(s.distance(DVec3::new(0.225, 0.0, 0.0)) < 0.0, "its wall is solid");
        let b = Primitive::BentSheet { half_chord: 0.2, sagitta: 0.05, thickness: 0.02, half_length: 0.3 };
        assert!((b.distance(DVec3::new(0.0, 0.0, -0.025)) + 0.01).abs() < 1e-12, "the apex is mid-sheet");
        assert!((b.distance(DVec3::new(0.2, 0.1, 0.025)) + 0.01).abs() < 1e-12, "so are the ends");
        assert!((b.distance(DVec3::new(0.0, 0.0, 0.1)) - (0.125 - 0.01)).abs() < 1e-12, "hollow side");
        assert!((b.distance(DVec3::new(0.0, 0.5, -0.025)) - 0.2).abs() < 1e-12, "beyond its length");
        assert!((b.distance(DVec3::new(0.3, 0.0, 0.025)) - 0.09).abs() < 1e-12, "beyond an end");
        let h = b.half_extent();
        assert!((h.z - 0.035).abs() < 1e-12 && (h.x - 0.21).abs() < 1e-12);
    }

    /// The bent sheet's distance is exact: its slope is 1 wherever it is
    /// differentiable, and never more.
    #[test]
    fn the_bent_sheet_distance_has_slope_one() {
        use rand::{RngExt, SeedableRng};
        let b = Primitive::BentSheet { half_chord: 0.25, sagitta: 0.12, thickness: 0.03, half_length: 0.2 };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let e = 1e-6;
        for _ in 0..2000 {
            let p = DVec3::new(rng.random_range(-0.4..0.4), rng.random_range(-0.4..0.4), rng.random_range(-0.4..0.4));
            let g = DVec3::new(
                b.distance(p + DVec3::X * e) - b.distance(p - DVec3::X * e),
                b.distance(p + DVec3::Y * e) - b.distance(p - DVec3::Y * e),
                b.distance(p + DVec3::Z * e) - b.distance(p - DVec3::Z * e),
            ) / (2.0 * e);
            assert!(g.length() < 1.0 + 1e-4, "slope {} at {p}", g.length());
        }
    }

    #[test]
    fn smooth_union_fills_joints_only() {
        assert_eq!(smooth_union(&[0.3, 5.0], 0.02), 0.3 - 0.02 * (1.0 + (-(4.7f64) / 0.02).exp()).ln());
        assert!((smooth_union(&[0.0, 10.0], 0.02)).abs() < 1e-12, "a lone surface stays put");
        assert!((smooth_union(&[0.0, 0.0], 0.02) + 0.02 * 2f64.ln()).abs() < 1e-12, "where two meet, it fills");
        assert!(smooth_union(&[0.1, 0.2, 0.3], 0.02) < 0.1);
        let a = smooth_union(&[0.1, 0.2, 0.3], 0.05);
        let b = smooth_union(&[0.3, 0.1, 0.2], 0.05);
        assert!((a - b).abs() < 1e-15, "order-free");
    }
}
