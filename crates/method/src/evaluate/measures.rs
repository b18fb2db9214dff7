//! What the paper's metrics do not see: whether each part is there
//! (coverage) and whether an edited part reaches its cuboid's faces.

use crate::compose::Composition;
use glam::DVec3;
use neuform_geometry::distance::SurfaceDistance;
use neuform_geometry::Cuboid;
use serde::{Deserialize, Serialize};

pub use neuform_geometry::mesh::PIECE_MIN_AREA_SHARE;

/// A part covered less than this is counted lost.
pub const LOST_PART_COVERAGE: f64 = 0.5;

/// Truth surface samples the coverage is measured on (the first of the
/// shuffled ones: a part with 0.5% of the area still gets about 100).
pub(super) const COVERAGE_POINTS: usize = 20_000;

/// Per truth surface sample: whether it lies within `within` of the output
/// surface (`None`: the output is empty, so none does). Measured once and
/// shared by [`part_coverage`] and [`joint_coverage`]: each is a distance
/// query against the output's mesh.
pub fn near_output(truth: &[DVec3], output: Option<&SurfaceDistance>, within: f64) -> Vec<bool> {
    truth.iter().map(|p| output.is_some_and(|s| s.unsigned_distance(*p) <= within)).collect()
}

/// Per part label of `(label, near)` samples: the share that is near; NaN
/// for a label with fewer than `min_points` samples (and at least one).
fn share_near(samples: impl Iterator<Item = (u32, bool)>, parts: usize, min_points: usize) -> Vec<f64> {
    let mut hits = vec![0usize; parts];
    let mut all = vec![0usize; parts];
    for (label, near) in samples {
        let Some(k) = all.get_mut(label as usize) else { continue };
        *k += 1;
        hits[label as usize] += usize::from(near);
    }
    hits.iter().zip(&all).map(|(&h, &n)| if n < min_points.max(1) { f64::NAN } else { h as f64 / n as f64 }).collect()
}

/// Per part label of the truth's surface samples: the fraction lying near
/// the output surface (`near`, from [`near_output`]). Labels with no sample
/// get NaN.
pub fn part_coverage(truth_parts: &[u32], near: &[bool], parts: usize) -> Vec<f64> {
    share_near(truth_parts.iter().copied().zip(near.iter().copied()), parts, 1)
}

/// A part needs at least this many of the truth's coverage samples inside
/// the joint regions for its joint coverage to be defined: with fewer
/// (a part that barely touches a neighbour) one sample is several percent.
pub const JOINT_COVERAGE_MIN_POINTS: usize = 20;

/// [`part_coverage`] over the truth's samples inside the joint regions
/// (`joint`, one flag per sample) alone, NaN for a part with fewer than
/// [`JOINT_COVERAGE_MIN_POINTS`] there. A thin upright that ends short of
/// the seat it should stand on leaves its part's coverage high (most of
/// the part is there) but not the coverage of the part where it meets the
/// seat, which is what this measures.
pub fn joint_coverage(truth_parts: &[u32], near: &[bool], joint: &[bool], parts: usize) -> Vec<f64> {
    let samples = truth_parts.iter().copied().zip(near.iter().copied()).zip(joint).filter(|(_, &j)| j).map(|(s, _)| s);
    share_near(samples, parts, JOINT_COVERAGE_MIN_POINTS)
}

/// How far the output of an edited part reaches along one local axis of its
/// edited cuboid, against the truth: at each end, the truth's extremity
/// minus the output's, measured outwards (positive: the output stops short,
/// as a stretched leg that ends above the floor; negative: it overshoots).
/// A part's points are the surface samples whose nearest cuboid it is.
#[derive(Clone, Copy, Debug, Serialize, Deserialize, PartialEq)]
pub struct Reach {
    pub part: usize,
    pub axis: usize,
    pub short_low: f64,
    pub short_high: f64,
    /// Whether the edit changed the cuboid's size along this axis (a
    /// stretch), not only moved or turned it (see [`EditedAxis`]).
    #[serde(default)]
    pub stretched: bool,
}

/// How far a stretched part may end from the truth's extent and still
/// count as reaching it: 1/64, one cell of a 128^3 grid across the
/// normalised cube (side 2; issue 11's bar).
pub const REACH_TOLERANCE: f64 = 1.0 / 64.0;

impl Reach {
    /// The end that is further off, signed.
    pub fn worst(&self) -> f64 {
        if self.short_low.abs() >= self.short_high.abs() {
            self.short_low
        } else {
            self.short_high
        }
    }
}

/// One local axis of an edited part's cuboid that its edit changed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct EditedAxis {
    pub part: usize,
    pub axis: usize,
    /// The cuboid's size along the axis changed: the part was stretched (or
    /// shrunk) along it, where the other edited axes were only moved along
    /// or turned. Issue 11's reach bar is on these.
    pub stretched: bool,
}

/// The axes an edit changed: those of the edited cuboid along which its
/// size changed or its centre moved, and every axis of a turned one.
pub fn edited_axes(comp: &Composition) -> Vec<EditedAxis> {
    let mut out = Vec::new();
    for (i, part) in comp.parts().iter().enumerate() {
        let Some(o) = part.origin().map(|j| &comp.original[j]) else { continue };
        if !part.changed() {
            continue;
        }
        let c = part.cuboid();
        let turned = (c.rotation - o.rotation).abs().to_cols_array().iter().any(|v| *v > 1e-6);
        let moved = c.world_dir_to_local(c.center - o.center);
        for k in 0..3 {
            let stretched = (c.size[k] - o.size[k]).abs() > 1e-6;
            if turned || stretched || moved[k].abs() > 1e-6 {
                out.push(EditedAxis { part: i, axis: k, stretched });
            }
        }
    }
    out
}

/// The points whose nearest cuboid is `part`, each with its coordinate
/// along local axis `axis` of `cuboid`.
fn part_points<'p>(
    points: &'p [DVec3],
    nearest: &'p [u32],
    part: usize,
    cuboid: &'p Cuboid,
    axis: usize,
) -> impl Iterator<Item = (f64, DVec3)> + 'p {
    points
        .iter()
        .zip(nearest)
        .filter(move |(_, &n)| n as usize == part)
        .map(move |(&p, _)| (cuboid.world_to_local(p)[axis], p))
}

/// The extent `[min, max]` along local axis `axis` of `cuboid` of the
/// points whose nearest cuboid is `part`.
fn part_extent(points: &[DVec3], nearest: &[u32], part: usize, cuboid: &Cuboid, axis: usize) -> Option<(f64, f64)> {
    part_points(points, nearest, part, cuboid, axis).map(|(v, _)| v).fold(None, |acc, v| match acc {
        None => Some((v, v)),
        Some((lo, hi)) => Some((lo.min(v), hi.max(v))),
    })
}

/// [`Reach`] of `output` surface points (with their nearest cuboids among
/// `cuboids`) on each (part, axis) of `axes`, against the `truth` surface
/// points (likewise), or where there is no truth (PartNet, the Studio)
/// against the faces of the edited cuboid. A part the output lost entirely
/// falls short by the whole extent.
pub fn reach(
    output: (&[DVec3], &[u32]),
    truth: Option<(&[DVec3], &[u32])>,
    cuboids: &[Cuboid],
    axes: &[EditedAxis],
) -> Vec<Reach> {
    axes.iter()
        .filter_map(|&EditedAxis { part, axis, stretched }| {
            let c = &cuboids[part];
            let want = match truth {
                Some((points, nearest)) => part_extent(points, nearest, part, c, axis)?,
                None => (-0.5 * c.size[axis], 0.5 * c.size[axis]),
            };
            let got = part_extent(output.0, output.1, part, c, axis).unwrap_or((want.1, want.0));
            Some(Reach { part, axis, short_low: got.0 - want.0, short_high: want.1 - got.1, stretched })
        })
        .collect()
}

/// Where a [`Reach`] comes from, for the debug log: the cuboid's half size
/// along the axis, the truth's and the output's extents, the output's with
/// its outermost 1% at each end left out, and the world position and
/// nearest cuboid of the output's outermost point at the worse end. A speck
/// or a neighbour's material decides an extent alone; a whole part that
/// stops short moves the trimmed extent with it.
pub fn reach_detail(output: (&[DVec3], &[u32]), truth: (&[DVec3], &[u32]), cuboids: &[Cuboid], r: &Reach) -> String {
    let c = &cuboids[r.part];
    let along = |(points, nearest): (&[DVec3], &[u32])| -> Vec<(f64, DVec3)> {
        let mut v: Vec<(f64, DVec3)> = part_points(points, nearest, r.part, c, r.axis).collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        v
    };
    let (o, t) = (along(output), along(truth));
    let (Some(o_lo), Some(o_hi), Some(t_lo), Some(t_hi)) = (o.first(), o.last(), t.first(), t.last()) else {
        return "no points".into();
    };
    let k = o.len() / 100;
    let low_end = r.short_low.abs() >= r.short_high.abs();
    let extreme = if low_end { o_lo.1 } else { o_hi.1 };
    let second = cuboids
        .iter()
        .enumerate()
        .filter(|&(i, _)| i != r.part)
        .map(|(i, b)| (i, b.signed_distance(extreme)))
        .min_by(|a, b| a.1.total_cmp(&b.1));
    format!(
        "half size {:.4}; truth [{:.4}, {:.4}] ({} points); output [{:.4}, {:.4}] ({} points), 1% trimmed [{:.4}, {:.4}]; \
         outermost at {:?}, {:.4} from its cuboid, next cuboid {:?}",
        0.5 * c.size[r.axis],
        t_lo.0,
        t_hi.0,
        t.len(),
        o_lo.0,
        o_hi.0,
        o.len(),
        o[k].0,
        o[o.len() - 1 - k].0,
        extreme.to_array().map(|v| (v * 1e4).round() / 1e4),
        c.signed_distance(extreme),
        second.map(|(i, d)| (i, (d * 1e4).round() / 1e4)),
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::evaluate::{undefined_rows, CaseScores, Regions, VariantScores};
    use crate::output;
    use neuform_geometry::sampling::sample_surface;
    use neuform_geometry::TriMesh;
    use rand::SeedableRng;
    use rand_chacha::ChaCha8Rng;

    /// A stretched leg (cuboid y in [0, 1]) whose output stops 0.1 above the
    /// floor and overshoots the top by 0.02, against a truth that fills it.
    #[test]
    fn reach_measures_shortfall_and_overshoot() {
        let leg = Cuboid::axis_aligned(DVec3::new(0.0, 0.5, 0.0), DVec3::new(0.1, 1.0, 0.1));
        let seat = Cuboid::axis_aligned(DVec3::new(0.0, 1.5, 0.0), DVec3::new(1.0, 0.1, 1.0));
        let cuboids = [leg, seat];
        let column = |lo: f64, hi: f64| -> Vec<DVec3> {
            (0..=100).map(|k| DVec3::new(0.05, lo + (hi - lo) * k as f64 / 100.0, 0.0)).collect()
        };
        let nearest = |p: &[DVec3]| -> Vec<u32> { p.iter().map(|&x| output::nearest_cuboid(&cuboids, x)).collect() };
        let truth = column(0.0, 1.0);
        let output = column(0.1, 1.02);
        let (tn, on) = (nearest(&truth), nearest(&output));
        let leg_y = EditedAxis { part: 0, axis: 1, stretched: true };
        let r = reach((&output, &on), Some((&truth, &tn)), &cuboids, &[leg_y]);
        assert_eq!(r.len(), 1);
        assert!((r[0].short_low - 0.1).abs() < 1e-9, "{r:?}");
        assert!((r[0].short_high + 0.02).abs() < 1e-9, "{r:?}");
        assert!((r[0].worst() - 0.1).abs() < 1e-9);
        assert!(r[0].stretched, "the axis's stretch is carried into its reach");
        // Without a truth, against the cuboid's faces (y = 0 and y = 1).
        let r = reach((&output, &on), None, &cuboids, &[leg_y]);
        assert!((r[0].short_low - 0.1).abs() < 1e-9 && (r[0].short_high + 0.02).abs() < 1e-9, "{r:?}");
        // A part the output lost falls short by its whole extent.
        let r = reach((&[], &[]), None, &cuboids, &[leg_y]);
        assert!((r[0].short_low - 1.0).abs() < 1e-9 && (r[0].short_high - 1.0).abs() < 1e-9, "{r:?}");
    }

    /// A truth whose stretched leg stops 0.05 inside its cuboid (a fillet
    /// stretched with the cuboid) does not fill it; one within 1/64 does;
    /// an edit that only moved a part says nothing.
    #[test]
    fn a_case_knows_whether_its_truth_fills_its_stretched_cuboids() {
        let r = |short_high: f64, stretched: bool| Reach { part: 0, axis: 1, short_low: 0.001, short_high, stretched };
        let case = |truth_reach: Vec<Reach>| CaseScores {
            shape: "a".into(),
            edit: "legs".into(),
            changed_parts: vec![],
            joint_fraction: 0.0,
            truth_pieces: 1,
            part_names: vec![],
            truth_reach,
            variants: vec![],
        };
        assert_eq!(case(vec![r(0.05, true)]).truth_fills_stretched(), Some(false));
        assert!((case(vec![r(0.05, true)]).truth_worst_reach() - 0.05).abs() < 1e-12);
        assert_eq!(case(vec![r(0.01, true), r(0.2, false)]).truth_fills_stretched(), Some(true));
        assert_eq!(case(vec![r(0.2, false)]).truth_fills_stretched(), None);
        assert_eq!(case(vec![]).truth_fills_stretched(), None);
    }

    /// A speck beyond a leg's foot decides its extent alone; the trimmed
    /// extent the debug log gives beside it stays with the leg.
    #[test]
    fn reach_detail_separates_a_speck_from_the_part() {
        let leg = Cuboid::axis_aligned(DVec3::new(0.0, 0.5, 0.0), DVec3::new(0.1, 1.0, 0.1));
        let cuboids = [leg];
        let mut output: Vec<DVec3> = (0..=200).map(|k| DVec3::new(0.05, k as f64 / 200.0, 0.0)).collect();
        output.push(DVec3::new(0.0, -0.05, 0.0));
        let truth: Vec<DVec3> = (0..=200).map(|k| DVec3::new(0.05, k as f64 / 200.0, 0.0)).collect();
        let (on, tn) = (vec![0u32; output.len()], vec![0u32; truth.len()]);
        let axis = EditedAxis { part: 0, axis: 1, stretched: true };
        let r = reach((&output, &on), Some((&truth, &tn)), &cuboids, &[axis])[0];
        assert!((r.short_low + 0.05).abs() < 1e-9, "the speck overshoots the foot: {r:?}");
        let detail = reach_detail((&output, &on), (&truth, &tn), &cuboids, &r);
        assert!(detail.contains("1% trimmed [-0.4950, 0.4900]"), "{detail}");
        assert!(detail.contains("outermost at [0.0, -0.05, 0.0]"), "{detail}");
    }

    /// A seat and a leg in the truth; the output has the seat and the top
    /// third of the leg: the seat is covered, the leg lost (a third).
    #[test]
    fn coverage_finds_a_part_the_output_lost() {
        let seat = TriMesh::axis_aligned_box(DVec3::new(-0.5, 0.4, -0.5), DVec3::new(0.5, 0.5, 0.5), 0);
        let leg = TriMesh::axis_aligned_box(DVec3::new(-0.05, -0.5, -0.05), DVec3::new(0.05, 0.4, 0.05), 1);
        let mut truth = seat.clone();
        truth.append(&leg);
        let mut rng = ChaCha8Rng::seed_from_u64(1);
        let samples = sample_surface(&truth, 20_000, &mut rng);
        let points: Vec<DVec3> = samples.iter().map(|s| s.point).collect();
        let parts: Vec<u32> = samples.iter().map(|s| truth.face_parts[s.face as usize]).collect();
        let mut output = seat.clone();
        output.append(&TriMesh::axis_aligned_box(DVec3::new(-0.05, 0.1, -0.05), DVec3::new(0.05, 0.4, 0.05), 0));
        let distance = SurfaceDistance::new(&output).unwrap();
        let c = part_coverage(&parts, &near_output(&points, Some(&distance), 0.01), 3);
        assert!(c[0] > 0.98, "{c:?}");
        // The leg's side walls above y = 0.1 and its top cap: about a third of its area.
        assert!((0.25..0.4).contains(&c[1]), "{c:?}");
        assert!(c[2].is_nan(), "a part without samples is undefined, not lost");
        assert_eq!(c.iter().filter(|&&x| x < LOST_PART_COVERAGE).count(), 1);
        assert_eq!(
            part_coverage(&parts, &near_output(&points, None, 0.01), 2),
            [0.0, 0.0],
            "an empty output covers nothing"
        );
    }

    /// A back (two posts and a wide splat between them, one part) standing
    /// on a seat; in the output the splat ends 0.15 above the seat, the
    /// posts reach it. The back keeps most of its surface (coverage well
    /// above a half), but where it meets the seat (the joint region, here
    /// the band 0.1 above the seat) most of it is gone.
    #[test]
    fn joint_coverage_finds_an_upright_that_stops_short_of_the_seat() {
        let seat = TriMesh::axis_aligned_box(DVec3::new(-0.5, -0.1, -0.5), DVec3::new(0.5, 0.0, 0.5), 0);
        let back = |splat_bottom: f64| {
            let mut b = TriMesh::axis_aligned_box(DVec3::new(-0.35, splat_bottom, 0.4), DVec3::new(0.35, 1.0, 0.43), 1);
            for x in [-0.42, 0.42] {
                b.append(&TriMesh::axis_aligned_box(
                    DVec3::new(x - 0.03, 0.0, 0.4),
                    DVec3::new(x + 0.03, 1.0, 0.46),
                    1,
                ));
            }
            b
        };
        let mut truth = seat.clone();
        truth.append(&back(0.0));
        let mut rng = ChaCha8Rng::seed_from_u64(2);
        let samples = sample_surface(&truth, 20_000, &mut rng);
        let points: Vec<DVec3> = samples.iter().map(|s| s.point).collect();
        let parts: Vec<u32> = samples.iter().map(|s| truth.face_parts[s.face as usize]).collect();
        let joint: Vec<bool> = points.iter().map(|p| p.y > -0.15 && p.y < 0.1).collect();
        let mut output = seat.clone();
        output.append(&back(0.15));
        let distance = SurfaceDistance::new(&output).unwrap();
        let near = near_output(&points, Some(&distance), 0.01);
        let whole = part_coverage(&parts, &near, 2);
        assert!(whole[1] > 0.8, "the back is kept: {whole:?}");
        let at_joint = joint_coverage(&parts, &near, &joint, 3);
        assert!(at_joint[0] > 0.98, "the seat's joint band is whole: {at_joint:?}");
        // The posts' feet, the splat's bottom face (on the seat's top) and
        // its lowest 0.01: about two fifths of the back's joint band.
        assert!((0.3..0.5).contains(&at_joint[1]), "the splat's foot is gone: {at_joint:?}");
        assert!(at_joint[2].is_nan(), "a part without joint samples is undefined");
        // Too few joint samples: undefined, not a figure.
        let few: Vec<bool> = joint.iter().enumerate().map(|(i, &j)| j && (parts[i] == 0 || i % 200 == 0)).collect();
        let n = few.iter().zip(&parts).filter(|(&j, &l)| j && l == 1).count();
        assert!(n < JOINT_COVERAGE_MIN_POINTS, "{n}");
        assert!(joint_coverage(&parts, &near, &few, 2)[1].is_nan());
    }

    #[test]
    fn undefined_figures_are_named_not_averaged_silently() {
        let defined = Regions::new(0.5, 0.7);
        let scores = |iou: Regions| VariantScores {
            variant: "neuform".into(),
            iou,
            chamfer_x100: defined,
            emd: defined,
            sdf_x100: defined,
            pieces: 1,
            reach: vec![],
            coverage: vec![],
            joint_coverage: vec![],
            lost_parts: 0,
            triangles: 0,
            seconds: 0.0,
        };
        let case = |shape: &str, iou: Regions| CaseScores {
            shape: shape.into(),
            edit: "legs".into(),
            changed_parts: vec![],
            joint_fraction: 0.0,
            truth_pieces: 1,
            part_names: vec![],
            truth_reach: vec![],
            variants: vec![scores(iou)],
        };
        let cases = [case("a", defined), case("b", Regions::new(f64::NAN, 0.9))];
        assert_eq!(undefined_rows(&cases), ["b / legs / neuform: joint IoU"]);
        assert_eq!(Regions::mean(&[cases[0].variants[0].iou, cases[1].variants[0].iou]).joint, 0.5);
    }
}
