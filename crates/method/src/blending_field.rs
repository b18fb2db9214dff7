//! The blending field `lambda(x)` (paper, Eq. 6): 1 where the generalizable
//! network must decide (joints, and where the configuration changed), 0
//! where the overfitted network is reliable.
//!
//! `lambda(x) = kappa(min over C in S of d(x, C))`, where `S` is a set of
//! cuboids minus `C_min`, the edited cuboid nearest to `x`. The paper's
//! equation and the sentence after it disagree about `S`: the equation
//! reads as the union of the original and the edited part sets, the
//! sentence as the changed cuboids only. Both readings are a [`Policy`];
//! `All` (the equation) is the default.

use glam::{DAffine3, DVec3};
use neuform_geometry::kernel::triweight;
use neuform_geometry::Cuboid;

use crate::edit::PartSource;
use crate::part::ComposedPart;

/// A composed part of the recipient's shape (its own source, index `j`).
fn part(j: usize, cuboid: Cuboid, origin: Option<usize>, changed: bool) -> ComposedPart {
    ComposedPart::new(PartSource { shape: 0, part: j }, cuboid, String::new(), origin, changed)
}

/// The kernel of the distance to the nearest cuboid of a set (infinite
/// when the set is empty: 0).
fn kernel(distance: f64, radius: f64) -> f64 {
    if distance.is_finite() {
        triweight(distance, radius)
    } else {
        0.0
    }
}

/// The kernel radius of [`Policy::Narrowed`] at joints no edit touched, as a
/// share of `rho`: half, a first choice that was not tuned.
pub const NARROWED_RADIUS: f64 = 0.5;

/// Where a point of a changed part was before the edit, as the overfitted
/// side sees it: through the affine map of the part's cuboids (the uniform
/// stretch), or with the scaled part's ends kept at the original scale.
#[derive(Clone, Copy, Debug)]
enum BackMap {
    Affine(DAffine3),
    /// Per local axis, `|u| >= half - ends` moves by the change of half
    /// size and the interior is scaled to fit: the scalar form of
    /// `neuform_model::blend::kept_ends_local`, which the overfitted side applies.
    KeptEnds {
        edited: Cuboid,
        original: Cuboid,
        ends: DVec3,
    },
}

impl BackMap {
    fn apply(&self, x: DVec3) -> DVec3 {
        match self {
            BackMap::Affine(a) => a.transform_point3(x),
            BackMap::KeptEnds { edited, original, ends } => {
                let (half, frozen) = (edited.size * 0.5, original.size * 0.5);
                let u = edited.world_to_local(x);
                let axis = |u: f64, half: f64, frozen: f64, end: f64| {
                    let inner_new = (half - end).max(1e-9);
                    let a = u.abs();
                    let mapped = if a < inner_new { a * (frozen - end) / inner_new } else { a - (half - frozen) };
                    mapped.copysign(u)
                };
                original.local_to_world(DVec3::new(
                    axis(u.x, half.x, frozen.x, ends.x),
                    axis(u.y, half.y, frozen.y, ends.y),
                    axis(u.z, half.z, frozen.z, ends.z),
                ))
            }
        }
    }
}

/// Which cuboids make the set `S` of Eq. 6.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Policy {
    /// Every cuboid of the original and the edited part set (an unchanged one
    /// counts once): the generalizable network at every joint, edited or not.
    #[value(help = "the generalizable network at every joint, edited or not (the paper's equation)")]
    All,
    /// Only joints that involve a changed part (the changed cuboids at
    /// their original and edited places, and every cuboid near a changed
    /// one): with no edit, lambda is 0 everywhere.
    #[value(help = "only the joints of changed (edited or swapped) parts; no edit, no generalizable network")]
    Changed,
    /// `All`, and also where a changed part carries its original joint
    /// bands to: a point whose place before the edit (through the map of
    /// its nearest cuboid that the overfitted side applies: the affine map,
    /// or with kept ends [`BlendingField::with_kept_ends`]) lay
    /// within rho of another original cuboid. Overfitting leaves those
    /// bands out (lambda >= 0.5 there), so after a stretch or a move the
    /// overfitted values there are untrained: a seat widened 1.3x carries
    /// its old leg joints out to its new corners, a stretched leg its
    /// stretcher joint down its length. Not the paper's.
    #[value(help = "all, and where an edited part takes its old joints to, which overfitting left out")]
    Carried,
    /// `Carried` at the joints of changed parts and where they carry their
    /// old joints to; every joint no edit touched with the kernel at half
    /// the radius (`0.5 rho`), so that the generalizable network keeps only
    /// its deepest band. Meant for an overfitted network trained on the
    /// joints too (`joint_threshold` 1): there it is better than the
    /// generalizable network in the joint band but for where lambda is near 1,
    /// inside another part's cuboid, which it never saw (chairs 7000-7003
    /// reconstructed, SDF x10^2 at lambda in [0.5, 0.9): 0.21-0.33 against
    /// 0.29-0.38; in [0.9, 1]: 0.49-1.14 against 0.30-0.45). At a changed
    /// joint the overfitted side is moved with its part and no longer holds,
    /// so the full radius stays there (`Changed` alone gives those joints
    /// to it whole and loses: README, "Joints no edit touched"). Not the
    /// paper's.
    #[value(help = "carried at changed parts' joints, every other joint with half the kernel's radius")]
    Narrowed,
}

impl Policy {
    pub fn name(self) -> &'static str {
        match self {
            Policy::All => "all",
            Policy::Changed => "changed",
            Policy::Carried => "carried",
            Policy::Narrowed => "narrowed",
        }
    }
}

/// The cuboids of an original and an edited (or mixed) part set, which of
/// them changed, and which edited part is which original one.
///
/// `C_min`, the edited cuboid nearest to `x`, is left out of `S` together
/// with its own original place. Eq. 6 read literally keeps the original
/// place, so that wherever a scaled or slightly moved part overlaps where it
/// was, lambda is 1 and the part loses the overfitted detail the method is
/// for (the paper's teaser keeps the edited backrest's detail); a point near
/// only one part, edited or not, is one where "the overfitted occupancy
/// undergoes the same transformation as the nearest cuboid", which is the
/// paper's stated reason for using it there.
#[derive(Clone, Debug)]
pub struct BlendingField {
    original: Vec<Cuboid>,
    original_changed: Vec<bool>,
    edited: Vec<Cuboid>,
    /// `origin[i] = Some(j)`: edited part `i` is original part `j` (changed
    /// or not); `None`: it came from elsewhere (a donor shape).
    origin: Vec<Option<usize>>,
    edited_changed: Vec<bool>,
    /// Per edited part, for [`Policy::Carried`]: the map from its edited
    /// cuboid back to its original one, for changed parts of the original
    /// shape (a donor's part was overfitted in another shape).
    to_original: Vec<Option<(usize, BackMap)>>,
    pub policy: Policy,
    pub rho: f64,
}

impl BlendingField {
    /// The field of `original` edited into `parts` (each knows its origin
    /// and whether it changed). An original part is changed unless an
    /// unchanged composed part comes from it.
    pub fn new(original: &[Cuboid], parts: &[ComposedPart], policy: Policy, rho: f64) -> Self {
        let kept: std::collections::HashSet<usize> =
            parts.iter().filter(|p| !p.changed()).filter_map(|p| p.origin()).collect();
        Self {
            original: original.to_vec(),
            original_changed: (0..original.len()).map(|j| !kept.contains(&j)).collect(),
            edited: parts.iter().map(|p| *p.cuboid()).collect(),
            origin: parts.iter().map(|p| p.origin()).collect(),
            edited_changed: parts.iter().map(|p| p.changed()).collect(),
            to_original: parts
                .iter()
                .map(|p| {
                    let j = p.origin().filter(|&j| p.changed() && p.source() == PartSource { shape: 0, part: j })?;
                    Some((j, BackMap::Affine(p.cuboid().affine_to(original.get(j)?))))
                })
                .collect(),
            policy,
            rho,
        }
    }

    /// The same field where the overfitted side keeps the scaled parts'
    /// ends (`ends[i]`: part `i`'s kept ends per local axis, as
    /// `neuform_model::blend::kept_ends_local` takes them), so that a
    /// changed part's carried joint bands are found where the overfitted
    /// side puts what it learnt there, not where the uniform stretch would.
    ///
    /// Every part takes that map, zero ends included: once any part of a
    /// composition keeps ends the blend runs `kept_ends_local` for all of
    /// them, and with zero ends that is the uniform stretch only inside the
    /// cuboid; beyond a face it moves with the face.
    pub fn with_kept_ends(mut self, ends: &[DVec3]) -> Self {
        for (i, map) in self.to_original.iter_mut().enumerate() {
            if let (Some((j, back)), Some(&e)) = (map.as_mut(), ends.get(i)) {
                *back = BackMap::KeptEnds { edited: self.edited[i], original: self.original[*j], ends: e };
            }
        }
        self
    }

    /// The field of an unedited shape.
    pub fn unedited(cuboids: &[Cuboid], policy: Policy, rho: f64) -> Self {
        let parts: Vec<ComposedPart> = cuboids.iter().enumerate().map(|(j, c)| part(j, *c, Some(j), false)).collect();
        Self::new(cuboids, &parts, policy, rho)
    }

    /// `lambda(x)` in [0, 1].
    pub fn lambda(&self, x: DVec3) -> f64 {
        let d: Vec<f64> = self.edited.iter().map(|c| c.signed_distance(x)).collect();
        let Some(nearest) = (0..d.len()).min_by(|&a, &b| d[a].total_cmp(&d[b])) else { return 0.0 };
        let mut best = f64::INFINITY;
        let mut unchanged = f64::INFINITY;
        let only_changed = matches!(self.policy, Policy::Changed | Policy::Narrowed);
        for (i, &di) in d.iter().enumerate() {
            // `changed` (and `narrowed`'s full radius): a joint counts when
            // either of its two parts changed.
            if i != nearest {
                if !only_changed || self.edited_changed[i] || self.edited_changed[nearest] {
                    best = best.min(di);
                } else {
                    unchanged = unchanged.min(di);
                }
            }
        }
        for (j, c) in self.original.iter().enumerate() {
            if self.original_changed[j] && self.origin[nearest] != Some(j) {
                best = best.min(c.signed_distance(x));
            }
        }
        let mut here = kernel(best, self.rho);
        if self.policy == Policy::Narrowed {
            here = here.max(kernel(unchanged, NARROWED_RADIUS * self.rho));
        }
        match (self.policy, self.to_original[nearest]) {
            (Policy::Carried | Policy::Narrowed, Some((j, back))) => here.max(self.original_joint(j, back.apply(x))),
            _ => here,
        }
    }

    /// The unedited field of the original part set at `x`, a point of its
    /// part `j`: the kernel of the distance to the nearest other cuboid.
    fn original_joint(&self, j: usize, x: DVec3) -> f64 {
        let d = self
            .original
            .iter()
            .enumerate()
            .filter(|&(k, _)| k != j)
            .map(|(_, c)| c.signed_distance(x))
            .fold(f64::INFINITY, f64::min);
        kernel(d, self.rho)
    }

    /// Joint regions, as the metrics split them: `lambda >= 0.5`.
    pub fn is_joint(&self, x: DVec3) -> bool {
        self.lambda(x) >= 0.5
    }

    /// Whether any cuboid changed (with [`Policy::Changed`], lambda is 0 otherwise).
    pub fn has_changes(&self) -> bool {
        self.original_changed.iter().chain(&self.edited_changed).any(|&c| c)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn two_boxes() -> Vec<Cuboid> {
        // Two unit cubes side by side along x, a gap of 0.1 between them.
        vec![
            Cuboid::axis_aligned(DVec3::new(-0.55, 0.0, 0.0), DVec3::ONE),
            Cuboid::axis_aligned(DVec3::new(0.55, 0.0, 0.0), DVec3::ONE),
        ]
    }

    #[test]
    fn unedited_all_policy_is_the_kernel_of_the_second_nearest_cuboid() {
        let c = two_boxes();
        let f = BlendingField::unedited(&c, Policy::All, 0.35);
        // At the gap's middle both cuboids are 0.05 away: kappa(0.05).
        let x = DVec3::new(0.0, 0.0, 0.0);
        assert!((f.lambda(x) - triweight(0.05, 0.35)).abs() < 1e-12);
        // Deep inside the left cube, the right one is 0.6 away: beyond rho.
        assert_eq!(f.lambda(DVec3::new(-0.7, 0.0, 0.0)), 0.0);
        // A hand-computed case: at x = -0.2 (inside the left cube, 0.25 from
        // the right one), lambda = (1 - (0.25/0.35)^2)^3.
        let t: f64 = 0.25 / 0.35;
        assert!((f.lambda(DVec3::new(-0.2, 0.0, 0.0)) - (1.0 - t * t).powi(3)).abs() < 1e-12);
        assert!(f.is_joint(DVec3::new(0.0, 0.0, 0.0)));
        assert!(!f.is_joint(DVec3::new(-0.2, 0.0, 0.0)), "kappa(0.25) = {}", f.lambda(DVec3::new(-0.2, 0.0, 0.0)));
        // The changed policy with no edit is 0 everywhere.
        let g = BlendingField::unedited(&c, Policy::Changed, 0.35);
        assert_eq!(g.lambda(x), 0.0);
        assert!(!g.has_changes());
    }

    /// The right cube moved 2 up: its face towards the left cube is far
    /// from every cuboid now, so `All` gives it the overfitted network; its
    /// place before the move lay 0.15 from the left cube, in a joint band
    /// overfitting left out, and `Carried` gives it the kernel of that.
    #[test]
    fn the_carried_policy_blends_where_a_moved_part_had_its_joints() {
        let c = two_boxes();
        let moved = [c[0], c[1].translated(DVec3::new(0.0, 2.0, 0.0))];
        let parts = [part(0, moved[0], Some(0), false), part(1, moved[1], Some(1), true)];
        let all = BlendingField::new(&c, &parts, Policy::All, 0.35);
        let carried = BlendingField::new(&c, &parts, Policy::Carried, 0.35);
        let face = DVec3::new(0.1, 2.0, 0.0);
        assert_eq!(all.lambda(face), 0.0);
        assert!((carried.lambda(face) - triweight(0.15, 0.35)).abs() < 1e-12, "{}", carried.lambda(face));
        // The moved cube's far side was far from the left cube too.
        assert_eq!(carried.lambda(DVec3::new(0.9, 2.0, 0.0)), 0.0);
        // An unchanged part carries nothing: the two agree on the left cube,
        // at its old joint (now with the empty place of the right cube) too.
        for x in [DVec3::new(-0.9, 0.0, 0.0), DVec3::new(-0.1, 0.0, 0.0)] {
            assert_eq!(carried.lambda(x), all.lambda(x), "{x}");
        }
        // With no edit the two are one field.
        let (a, b) =
            (BlendingField::unedited(&c, Policy::All, 0.35), BlendingField::unedited(&c, Policy::Carried, 0.35));
        for x in [-0.7, -0.2, 0.0, 0.3] {
            assert_eq!(a.lambda(DVec3::new(x, 0.1, 0.0)), b.lambda(DVec3::new(x, 0.1, 0.0)));
        }
    }

    /// The right cube stretched to twice its length along x, its face
    /// towards the left cube staying put. With its ends kept (0.25 of the
    /// original scale at each face, as the overfitted side keeps them), a
    /// point 0.2 inside that face maps back to where it is, so the carried
    /// band is the joint band that was there; the uniform stretch would map
    /// it to 0.1 inside and draw the band out over the stretched part.
    #[test]
    fn kept_ends_carry_the_joint_bands_where_the_overfitted_side_puts_them() {
        let c = two_boxes();
        let stretched = Cuboid::axis_aligned(DVec3::new(1.05, 0.0, 0.0), DVec3::new(2.0, 1.0, 1.0));
        let parts = [part(0, c[0], Some(0), false), part(1, stretched, Some(1), true)];
        let uniform = BlendingField::new(&c, &parts, Policy::Carried, 0.35);
        let kept =
            BlendingField::new(&c, &parts, Policy::Carried, 0.35).with_kept_ends(&[DVec3::ZERO, DVec3::splat(0.25)]);
        let x = DVec3::new(0.25, 0.0, 0.0);
        assert!((kept.lambda(x) - triweight(0.30, 0.35)).abs() < 1e-12, "{}", kept.lambda(x));
        assert!((uniform.lambda(x) - triweight(0.20, 0.35)).abs() < 1e-12, "{}", uniform.lambda(x));
        // Zero ends are the uniform stretch inside the cuboid, but beyond its
        // face the map moves with the face, as the blend's `kept_ends_local`
        // does: 0.1 outside the stretched part's face is 0.1 outside the
        // original's, where the uniform stretch would put it 0.05 outside.
        let none = BlendingField::new(&c, &parts, Policy::Carried, 0.35).with_kept_ends(&[DVec3::ZERO; 2]);
        assert!((none.lambda(x) - uniform.lambda(x)).abs() < 1e-12, "{} {}", none.lambda(x), uniform.lambda(x));
        let beyond = DVec3::new(2.15, 0.0, 0.0);
        let back = none.to_original[1].expect("the stretched part has an original").1.apply(beyond);
        assert!((back - DVec3::new(1.15, 0.0, 0.0)).length() < 1e-12, "{back}");
    }

    /// The field's map back with kept ends is the overfitted side's own
    /// (`kept_ends_local`, in the frozen cuboid's frame), on a turned part
    /// scaled differently along each axis, inside and beyond its faces.
    #[test]
    fn the_kept_ends_map_back_is_the_overfitted_sides() {
        use rand::{RngExt, SeedableRng};
        use tch::Tensor;
        let turn = glam::DMat3::from_rotation_y(0.4) * glam::DMat3::from_rotation_x(-0.3);
        let original = Cuboid { center: DVec3::new(0.1, -0.2, 0.3), size: DVec3::new(0.8, 0.4, 0.6), rotation: turn };
        let edited = Cuboid { center: DVec3::new(0.2, -0.1, 0.25), size: DVec3::new(1.2, 0.3, 0.6), rotation: turn };
        let ends = (original.size.min(edited.size) * 0.25).min(DVec3::splat(0.16));
        let back = BackMap::KeptEnds { edited, original, ends };
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(3);
        let points: Vec<DVec3> = (0..200)
            .map(|_| {
                edited.local_to_world(DVec3::new(
                    rng.random_range(-0.8..0.8),
                    rng.random_range(-0.3..0.3),
                    rng.random_range(-0.4..0.4),
                ))
            })
            .collect();
        let tensor = |v: &[DVec3], shape: &[i64]| {
            Tensor::from_slice(&v.iter().flat_map(|p| p.to_array()).collect::<Vec<f64>>()).view(shape)
        };
        let local: Vec<DVec3> = points.iter().map(|&p| edited.world_to_local(p)).collect();
        let mapped = neuform_model::blend::kept_ends_local(
            &tensor(&local, &[-1, 1, 3]),
            &tensor(&[edited.size * 0.5], &[1, 3]),
            &tensor(&[original.size * 0.5], &[1, 3]),
            &tensor(&[ends], &[1, 3]),
        );
        let mapped = Vec::<f64>::try_from(mapped.view([-1])).unwrap();
        for (i, &p) in points.iter().enumerate() {
            let want = original.local_to_world(DVec3::from_slice(&mapped[3 * i..3 * i + 3]));
            assert!((back.apply(p) - want).length() < 1e-12, "{p}: {} against {want}", back.apply(p));
        }
    }

    /// The right cube moved 2 up beside a third cube that stays: the joint
    /// of the two unchanged cubes gets the half-radius kernel, the moved
    /// cube's joints and the band it carries what `Carried` gives them.
    #[test]
    fn the_narrowed_policy_halves_the_radius_at_joints_no_edit_touched() {
        let mut c = two_boxes();
        c.push(Cuboid::axis_aligned(DVec3::new(-0.55, -1.1, 0.0), DVec3::ONE));
        let moved = [c[0], c[1].translated(DVec3::new(0.0, 2.0, 0.0)), c[2]];
        let parts =
            [part(0, moved[0], Some(0), false), part(1, moved[1], Some(1), true), part(2, moved[2], Some(2), false)];
        let carried = BlendingField::new(&c, &parts, Policy::Carried, 0.35);
        let narrowed = BlendingField::new(&c, &parts, Policy::Narrowed, 0.35);
        // Inside the left cube, 0.15 above the bottom cube: an unchanged joint.
        let unchanged = DVec3::new(-0.55, -0.45, 0.0);
        assert!((carried.lambda(unchanged) - triweight(0.15, 0.35)).abs() < 1e-12);
        assert!((narrowed.lambda(unchanged) - triweight(0.15, NARROWED_RADIUS * 0.35)).abs() < 1e-12);
        assert!(narrowed.lambda(unchanged) < carried.lambda(unchanged));
        // The moved cube's old place, its carried band and the left cube's
        // old joint with it: as `Carried`.
        for x in [DVec3::new(0.55, 0.0, 0.0), DVec3::new(0.1, 2.0, 0.0), DVec3::new(-0.1, 0.3, 0.0)] {
            assert_eq!(narrowed.lambda(x), carried.lambda(x), "{x}");
        }
        // With no edit every joint is one no edit touched.
        let n = BlendingField::unedited(&c, Policy::Narrowed, 0.35);
        assert!((n.lambda(DVec3::new(-0.2, 0.0, 0.0)) - triweight(0.25, NARROWED_RADIUS * 0.35)).abs() < 1e-12);
    }

    #[test]
    fn a_moved_cuboid_calls_the_generalizable_network_where_it_was_and_is() {
        let c = two_boxes();
        let moved = [c[0], c[1].translated(DVec3::new(0.0, 2.0, 0.0))];
        let f = BlendingField::new(
            &c,
            &[part(0, moved[0], Some(0), false), part(1, moved[1], Some(1), true)],
            Policy::Changed,
            0.35,
        );
        assert!(f.has_changes());
        // Where the right cube used to be (now empty), lambda is 1.
        assert_eq!(f.lambda(DVec3::new(0.55, 0.0, 0.0)), 1.0);
        // Inside the moved cube, its old place is far, and it is nearest to itself: 0.
        assert_eq!(f.lambda(DVec3::new(0.55, 2.2, 0.0)), 0.0);
        // Deep in the untouched left cube, nothing changed nearby: 0.
        assert_eq!(f.lambda(DVec3::new(-0.9, 0.0, 0.0)), 0.0);
        // A part stretched where it was keeps its own (overfitted) inside:
        // its original place is not held against it.
        let stretched = [c[0], Cuboid { size: DVec3::new(1.0, 1.6, 1.0), ..c[1] }];
        let g = BlendingField::new(
            &c,
            &[part(0, stretched[0], Some(0), false), part(1, stretched[1], Some(1), true)],
            Policy::Changed,
            0.35,
        );
        assert_eq!(g.lambda(DVec3::new(0.9, 0.0, 0.0)), 0.0);
        // Near its joint with the other cube, the generalizable network decides.
        assert!(g.lambda(DVec3::new(0.1, 0.0, 0.0)) > 0.5);
        // A donor's part standing in for the right cube keeps its inside; a
        // part with no origin does not (the right cube's place counts there).
        let donor = [c[0], Cuboid::axis_aligned(DVec3::new(0.55, 0.0, 0.0), DVec3::splat(0.5))];
        let m = BlendingField::new(
            &c,
            &[part(0, donor[0], Some(0), false), part(1, donor[1], Some(1), true)],
            Policy::Changed,
            0.35,
        );
        assert_eq!(m.lambda(DVec3::new(0.6, 0.0, 0.0)), 0.0);
        let m = BlendingField::new(
            &c,
            &[part(0, donor[0], Some(0), false), part(1, donor[1], None, true)],
            Policy::Changed,
            0.35,
        );
        assert_eq!(m.lambda(DVec3::new(0.6, 0.0, 0.0)), 1.0);
    }
}
