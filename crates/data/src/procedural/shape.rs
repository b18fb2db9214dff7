//! A procedural shape: parts with their own SDFs, joined by a smooth union.
//! It is its own exact ground truth, before and after an edit.

use super::sdf::{smooth_union, Detail, Element};
use glam::{DAffine3, DVec3};
use neuform_geometry::cuboid::min_singular_value;
use neuform_geometry::mesh::Aabb;
use serde::{Deserialize, Serialize};

/// One part: solids in the part's frame, their detail, and where the part
/// sits (`transform`, local to world, which an edit changes).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProceduralPart {
    /// PartNet node names from the first hierarchy level to the leaf, such
    /// as `["chair_base", "regular_leg_base", "leg"]`.
    pub hierarchy: Vec<String>,
    pub elements: Vec<Element>,
    pub detail: Detail,
    pub transform: DAffine3,
}

impl ProceduralPart {
    pub fn new(hierarchy: &[&str], elements: Vec<Element>, detail: Detail, transform: DAffine3) -> Self {
        Self { hierarchy: hierarchy.iter().map(|s| s.to_string()).collect(), elements, detail, transform }
    }

    /// The leaf's name (`leg`, `back_hard_surface`, ...).
    pub fn name(&self) -> &str {
        self.hierarchy.last().map(String::as_str).unwrap_or("part")
    }

    /// Signed distance (Lipschitz-bounded) to this part alone, in world space.
    pub fn distance(&self, p: DVec3) -> f64 {
        let local = self.transform.inverse().transform_point3(p);
        self.distance_local(local) * min_singular_value(self.transform.matrix3)
    }

    fn distance_local(&self, local: DVec3) -> f64 {
        let d = self.elements.iter().map(|e| e.distance(local)).fold(f64::INFINITY, f64::min);
        (d + self.detail.displacement(local)) / (1.0 + self.detail.slope())
    }

    /// A world box that holds the part.
    pub fn bounds(&self) -> Aabb {
        let mut b = Aabb::EMPTY;
        for e in &self.elements {
            for c in e.bound_corners() {
                b = b.grow(self.transform.transform_point3(c));
            }
        }
        b
    }
}

/// A whole procedural shape, with everything needed to evaluate its exact
/// SDF anywhere and to regenerate it after an edit.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ProceduralShape {
    pub category: String,
    pub seed: u64,
    /// Blend radius `k` of the smooth union (metres), the size of fillets.
    pub blend: f64,
    pub parts: Vec<ProceduralPart>,
}

/// Precomputed inverses and scale bounds of the parts, for fast evaluation
/// of many points.
pub struct Evaluator<'a> {
    shape: &'a ProceduralShape,
    inverse: Vec<DAffine3>,
    scale: Vec<f64>,
}

impl<'a> Evaluator<'a> {
    pub fn new(shape: &'a ProceduralShape) -> Self {
        let inverse = shape.parts.iter().map(|p| p.transform.inverse()).collect();
        let scale = shape.parts.iter().map(|p| min_singular_value(p.transform.matrix3)).collect();
        Self { shape, inverse, scale }
    }

    /// Distances to each part, in part order.
    pub fn part_distances(&self, p: DVec3, out: &mut Vec<f64>) {
        out.clear();
        for (i, part) in self.shape.parts.iter().enumerate() {
            out.push(part.distance_local(self.inverse[i].transform_point3(p)) * self.scale[i]);
        }
    }

    /// The shape's SDF: the smooth union of the parts (negative inside).
    pub fn sdf(&self, p: DVec3) -> f64 {
        let mut d = Vec::with_capacity(self.shape.parts.len());
        self.part_distances(p, &mut d);
        smooth_union(&d, self.shape.blend)
    }

    /// The SDF and the part nearest to `p` (the part whose own distance is
    /// smallest: PartNet parts are the pieces of surface nearest to them).
    pub fn sdf_and_nearest(&self, p: DVec3) -> (f64, usize) {
        let mut d = Vec::with_capacity(self.shape.parts.len());
        self.part_distances(p, &mut d);
        let nearest = d.iter().enumerate().fold((0, f64::INFINITY), |b, (i, &v)| if v < b.1 { (i, v) } else { b }).0;
        (smooth_union(&d, self.shape.blend), nearest)
    }

    /// Central-difference gradient of the SDF (unit length where defined).
    pub fn gradient(&self, p: DVec3) -> DVec3 {
        let h = 1e-4;
        let g = DVec3::new(
            self.sdf(p + DVec3::X * h) - self.sdf(p - DVec3::X * h),
            self.sdf(p + DVec3::Y * h) - self.sdf(p - DVec3::Y * h),
            self.sdf(p + DVec3::Z * h) - self.sdf(p - DVec3::Z * h),
        );
        g.normalize_or_zero()
    }
}

impl ProceduralShape {
    pub fn evaluator(&self) -> Evaluator<'_> {
        Evaluator::new(self)
    }

    pub fn bounds(&self) -> Aabb {
        self.parts.iter().fold(Aabb::EMPTY, |b, p| b.union(p.bounds()))
    }

    /// The shape with part `i` moved by the world affine map `maps[i]`
    /// (applied after its current transform): the exact ground truth of an
    /// edit. Detail is fixed in the part's frame, so it moves with the part;
    /// the smooth union is re-formed, so joints adapt.
    pub fn with_part_maps(&self, maps: &[(usize, DAffine3)]) -> Self {
        let mut out = self.clone();
        for &(i, m) in maps {
            out.parts[i].transform = m * out.parts[i].transform;
        }
        out
    }

    /// The same shape with every part mapped by `m` (a similarity): used to
    /// move a shape into the normalised frame.
    pub fn mapped(&self, m: DAffine3) -> Self {
        let mut out = self.clone();
        let s = min_singular_value(m.matrix3);
        for p in &mut out.parts {
            p.transform = m * p.transform;
        }
        out.blend *= s;
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::procedural::generate;
    use rand::{RngExt, SeedableRng};

    #[test]
    fn identity_edit_reproduces_the_shape() {
        let s = generate("chair", 3).unwrap();
        let maps: Vec<(usize, DAffine3)> = (0..s.parts.len()).map(|i| (i, DAffine3::IDENTITY)).collect();
        let e = s.with_part_maps(&maps);
        let (a, b) = (s.evaluator(), e.evaluator());
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(1);
        let bounds = s.bounds();
        for _ in 0..2000 {
            let p = neuform_geometry::sampling::uniform_in_box(bounds.min, bounds.max, &mut rng);
            assert_eq!(a.sdf(p), b.sdf(p));
        }
    }

    /// The invariant the hierarchical marching cubes rely on: the SDF's
    /// slope is at most 1 (detail, non-uniform scale and the smooth union
    /// included), on every category and on edited shapes.
    #[test]
    fn the_sdf_has_slope_at_most_one() {
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        for category in crate::procedural::CATEGORIES {
            for seed in 0..6 {
                let s = generate(category, seed).unwrap();
                // A stretch of part 0, as an edit makes: non-uniform scale.
                let stretched = s.with_part_maps(&[(0, DAffine3::from_scale(DVec3::new(1.0, 1.6, 0.8)))]);
                for shape in [&s, &stretched] {
                    let e = shape.evaluator();
                    let b = shape.bounds();
                    for _ in 0..1500 {
                        let p = neuform_geometry::sampling::uniform_in_box(b.min, b.max, &mut rng);
                        let dir = DVec3::new(
                            rng.random_range(-1.0..1.0),
                            rng.random_range(-1.0..1.0),
                            rng.random_range(-1.0..1.0),
                        );
                        let q = p + dir.normalize_or(DVec3::X) * rng.random_range(1e-3..0.05);
                        let slope = (e.sdf(p) - e.sdf(q)).abs() / (p - q).length();
                        assert!(slope <= 1.0 + 1e-6, "{category} {seed}: slope {slope} between {p} and {q}");
                    }
                }
            }
        }
    }

    #[test]
    fn a_moved_part_carries_its_detail() {
        // Find a chair whose back has detail, and lift the back by 10 cm.
        let (s, back) = (0..50)
            .filter_map(|seed| {
                let s = generate("chair", seed).unwrap();
                let back = s.parts.iter().position(|p| p.hierarchy[0] == "chair_back")?;
                (!matches!(s.parts[back].detail, Detail::None)).then_some((s, back))
            })
            .next()
            .unwrap();
        let t = DVec3::new(0.0, 0.1, 0.0);
        let e = s.with_part_maps(&[(back, DAffine3::from_translation(t))]);
        let (a, b) = (s.evaluator(), e.evaluator());
        let part = &s.parts[back];
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(2);
        let (mut checked, mut varied) = (0, 0.0f64);
        let mut last: Option<f64> = None;
        let (mut da, mut db) = (Vec::new(), Vec::new());
        for _ in 0..4000 {
            // Points near the top half of the back, where no other part is near.
            let local =
                DVec3::new(rng.random_range(-0.12..0.12), rng.random_range(0.0..0.3), rng.random_range(-0.05..0.05));
            let p = part.transform.transform_point3(local);
            a.part_distances(p, &mut da);
            b.part_distances(p + t, &mut db);
            // The part's own distance moved exactly with it, detail included.
            assert!((da[back] - db[back]).abs() < 1e-12);
            let others = |d: &[f64]| {
                d.iter().enumerate().filter(|(i, _)| *i != back).map(|(_, d)| *d).fold(f64::INFINITY, f64::min)
            };
            if others(&da).min(others(&db)) > 12.0 * s.blend && da[back].abs() < 0.01 {
                // Away from joints (before and after), the union's surface
                // moved with it too, up to the blend's exp(-12) tail.
                assert!((a.sdf(p) - b.sdf(p + t)).abs() < 1e-6);
                checked += 1;
                if let Some(l) = last {
                    varied = varied.max((da[back] - l).abs());
                }
                last = Some(da[back]);
            }
        }
        assert!(checked > 50, "enough points away from joints ({checked})");
        assert!(varied > 0.0);
        // At the old place, the back is gone.
        let p = part.transform.transform_point3(DVec3::new(0.0, 0.2, 0.0));
        assert!(a.sdf(p) < 0.0 && b.sdf(p) > a.sdf(p));
    }
}
