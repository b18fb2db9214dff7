//! Shapes from structures: real part layouts (the leaf cuboids of a
//! ShapeAssembly program, [`crate::shapeassembly`]) named with PartNet's
//! part names and filled with the generator's part geometry, so that the
//! generalizable network trains on the proportions and arrangements of
//! thousands of real shapes with the exact ground truth of procedural ones.
//!
//! Naming is by position, as a person would name the boxes of a chair: the
//! seat is the largest flat box at mid height; below it, upright boxes are
//! legs (a central support when under the seat's middle), boxes on the floor
//! are runners or a pedestal, the others stretchers; above it, boxes at the
//! sides in front of the back are arms and the rest is the back. A table's
//! top is its highest large flat box; below it, upright boxes are legs (or
//! a central support), long boxes just under the top are aprons, wide boxes
//! on the floor a pedestal, the rest stretchers. As in PartNet, a chair's
//! seat and back and a table's top are one part each however many boxes
//! make them, each arm is one part, and every base box is a part.
//!
//! Geometry: each box is filled by a rounded box, or, for long parts, a
//! rounded bar or a cylinder along its longest side, or, for some backs and
//! arms, a sheet or bar bent across it; with the generator's fine detail;
//! parts meet through the generator's smooth union. [`StructureStyle`] holds
//! the choices added after shapes were first trained on, off by default, so
//! that a synthesis command makes the shapes it made before.

use super::furniture::Gen;
use super::sdf::{Element, Primitive};
use super::shape::{ProceduralPart, ProceduralShape};
use crate::shapeassembly::LeafCuboid;
use glam::{DAffine3, DMat3, DVec3};
use neuform_geometry::cuboid::Cuboid;

/// What a leaf box is, in PartNet's names.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Role {
    Seat,
    Back,
    Arm,
    Leg,
    Stretcher,
    Runner,
    CentralSupport,
    Pedestal,
    TableTop,
    Apron,
}

impl Role {
    /// The PartNet hierarchy the part is written under (the selected level's
    /// name is what edits and the evaluation see).
    pub fn hierarchy(self, category: &str) -> &'static [&'static str] {
        let table = category == "table";
        match self {
            Role::Seat => &["chair_seat", "seat_surface", "seat_hard_surface"],
            Role::Back => &["chair_back", "back_surface", "back_hard_surface"],
            Role::Arm => &["chair_arm", "arm_horizontal_bar"],
            Role::Leg if table => &["table_base", "regular_leg_base", "leg"],
            Role::Leg => &["chair_base", "regular_leg_base", "leg"],
            Role::Stretcher if table => &["table_base", "regular_leg_base", "bar_stretcher"],
            Role::Stretcher => &["chair_base", "regular_leg_base", "bar_stretcher"],
            Role::Runner => &["chair_base", "sled_base", "runner"],
            Role::CentralSupport if table => &["table_base", "pedestal_base", "central_support"],
            Role::CentralSupport => &["chair_base", "pedestal_base", "central_support"],
            Role::Pedestal if table => &["table_base", "pedestal_base", "pedestal"],
            Role::Pedestal => &["chair_base", "pedestal_base", "pedestal"],
            Role::TableTop => &["table_top", "tabletop_surface", "board"],
            Role::Apron => &["table_base", "regular_leg_base", "apron"],
        }
    }

    /// The name at the level `select_parts` picks.
    pub fn part_name(self, category: &str) -> &'static str {
        let h = self.hierarchy(category);
        if h[0].ends_with("_base") {
            h[2]
        } else {
            h[0]
        }
    }

    fn elongated(self) -> bool {
        matches!(self, Role::Leg | Role::Stretcher | Role::Runner | Role::CentralSupport | Role::Apron)
    }
}

/// A box's world-axis extent.
fn bounds(c: &Cuboid) -> (DVec3, DVec3) {
    c.corners().iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| (lo.min(*p), hi.max(*p)))
}

/// Names every leaf box of a chair or table structure (see the module's text).
pub fn name_leaves(category: &str, leaves: &[LeafCuboid]) -> Result<Vec<Role>, String> {
    if leaves.is_empty() {
        return Err("the structure has no boxes".into());
    }
    let boxes: Vec<(DVec3, DVec3)> = leaves.iter().map(|l| bounds(&l.cuboid)).collect();
    let floor = boxes.iter().map(|b| b.0.y).fold(f64::INFINITY, f64::min);
    let top = boxes.iter().map(|b| b.1.y).fold(f64::NEG_INFINITY, f64::max);
    let height = (top - floor).max(1e-9);
    let ext = |i: usize| boxes[i].1 - boxes[i].0;
    let centre = |i: usize| (boxes[i].0 + boxes[i].1) * 0.5;
    let flat = |i: usize| ext(i).y < 0.6 * ext(i).x.min(ext(i).z);
    let upright = |i: usize| ext(i).y >= ext(i).x.max(ext(i).z);
    let rel = |y: f64| (y - floor) / height;
    let table = category == "table";
    // The seat (or top): the largest flat box in its height band.
    let band = if table { (0.5, 1.01) } else { (0.15, 0.75) };
    let main = (0..leaves.len())
        .filter(|&i| flat(i) && (band.0..band.1).contains(&rel(centre(i).y)))
        .max_by(|&a, &b| (ext(a).x * ext(a).z).total_cmp(&(ext(b).x * ext(b).z)))
        .ok_or_else(|| format!("no flat box at the height of a {}", if table { "table top" } else { "seat" }))?;
    let (m_lo, m_hi) = boxes[main];
    let (mc, me) = (centre(main), ext(main));
    let over_main = |i: usize| {
        let c = centre(i);
        (c.x - mc.x).abs() <= me.x * 0.5 && (c.z - mc.z).abs() <= me.z * 0.5
    };
    let near_main_height = |i: usize| boxes[i].0.y >= m_lo.y - 0.05 * height && boxes[i].1.y <= m_hi.y + 0.05 * height;
    let central = |i: usize| (centre(i).x - mc.x).abs() < 0.2 * me.x && (centre(i).z - mc.z).abs() < 0.2 * me.z;
    let main_role = if table { Role::TableTop } else { Role::Seat };
    let roles = (0..leaves.len())
        .map(|i| {
            let c = centre(i);
            let e = ext(i);
            if i == main || (flat(i) && over_main(i) && near_main_height(i)) {
                return main_role;
            }
            if c.y < mc.y {
                if upright(i) {
                    return if central(i) { Role::CentralSupport } else { Role::Leg };
                }
                if rel(boxes[i].0.y) < 0.03 {
                    let wide = e.x > 0.3 * me.x && e.z > 0.3 * me.z;
                    return if wide {
                        Role::Pedestal
                    } else if table {
                        Role::Stretcher
                    } else {
                        Role::Runner
                    };
                }
                if table && boxes[i].1.y > m_lo.y - 0.15 * height {
                    return Role::Apron;
                }
                return Role::Stretcher;
            }
            if table {
                // Above a table's top: ornaments and raised parts count as the top.
                return Role::TableTop;
            }
            let side = (c.x - mc.x).abs() > 0.3 * me.x;
            let behind = c.z < mc.z - 0.3 * me.z;
            if side && !behind && rel(c.y) < rel(m_hi.y) + 0.6 * (1.0 - rel(m_hi.y)) {
                Role::Arm
            } else {
                Role::Back
            }
        })
        .collect();
    Ok(roles)
}

/// Geometry choices of [`from_structure`] beyond the first generator's.
/// The default is the first generator's, draw for draw.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct StructureStyle {
    /// A back's top rail (its topmost box, lower than it is deep: real top
    /// rails curve in plan, so their boxes are deep) is bent in plan when it
    /// is bent: a band of the rail's height whose arc spans the box's width
    /// and depth, its ends towards the seat. Without it such a box bends
    /// upwards, a plate as deep as the box, unlike a real curved rail, whose
    /// box the generalizable network fills or leaves empty (README, "The
    /// generalizable backs of real chairs", which counts the chairs it
    /// changes).
    pub curved_rails: bool,
}

/// How much deeper than high a back's box must be to be bent as a curved
/// rail ([`StructureStyle::curved_rails`]).
const RAIL_DEPTH_RATIO: f64 = 1.5;

/// The procedural shape of a named structure: `leaves` (any unit; scaled so
/// that the structure's height becomes `height` metres, floor at y = 0),
/// each filled with part geometry drawn from `seed`.
pub fn from_structure(
    category: &str,
    leaves: &[LeafCuboid],
    roles: &[Role],
    height: f64,
    seed: u64,
    style: StructureStyle,
) -> Result<ProceduralShape, String> {
    if leaves.len() != roles.len() || leaves.is_empty() {
        return Err(format!("{} boxes and {} names", leaves.len(), roles.len()));
    }
    let corners: Vec<DVec3> = leaves.iter().flat_map(|l| l.cuboid.corners()).collect();
    let lo = corners.iter().fold(DVec3::INFINITY, |a, p| a.min(*p));
    let hi = corners.iter().fold(DVec3::NEG_INFINITY, |a, p| a.max(*p));
    let scale = height / (hi.y - lo.y).max(1e-9);
    let shift = DVec3::new(-(lo.x + hi.x) * 0.5, -lo.y, -(lo.z + hi.z) * 0.5);
    let boxes: Vec<Cuboid> = leaves
        .iter()
        .map(|l| Cuboid {
            center: (l.cuboid.center + shift) * scale,
            // Thinner than 8 mm is thinner than anything the meshes resolve.
            size: (l.cuboid.size * scale).max(DVec3::splat(0.008)),
            rotation: l.cuboid.rotation,
        })
        .collect();
    let mut g = Gen::new(seed ^ 0x5745_5255_4354_5552);
    let blend = g.u(0.012, 0.028);
    // Parts: the seat, the back and the top are one part each, an arm one per
    // side, every base box its own.
    let mut groups: Vec<(Role, Vec<usize>)> = Vec::new();
    for (i, &role) in roles.iter().enumerate() {
        let key_side = if role == Role::Arm { boxes[i].center.x.signum() } else { 0.0 };
        let grouped = matches!(role, Role::Seat | Role::Back | Role::TableTop | Role::Arm);
        match groups.iter_mut().find(|(r, members)| {
            grouped && *r == role && (role != Role::Arm || boxes[members[0]].center.x.signum() == key_side)
        }) {
            Some((_, members)) => members.push(i),
            None => groups.push((role, vec![i])),
        }
    }
    let round = g.chance(0.5);
    let mut parts = Vec::with_capacity(groups.len());
    for (role, members) in &groups {
        // The part's frame: its first box's; other boxes are elements placed in it.
        let frame = boxes[members[0]];
        let to_local = DAffine3::from_mat3_translation(frame.rotation, frame.center).inverse();
        let mut elements = Vec::with_capacity(members.len());
        // A curved rail is the part's topmost box.
        let top = members.iter().map(|&i| bounds(&boxes[i]).1.y).fold(f64::NEG_INFINITY, f64::max);
        for &i in members {
            let b = boxes[i];
            let h = b.size * 0.5;
            let thin = h.min_element();
            let long = if h.x >= h.y && h.x >= h.z {
                0
            } else if h.y >= h.z {
                1
            } else {
                2
            };
            let rotation = frame.rotation.transpose() * b.rotation;
            let offset = to_local.transform_point3(b.center);
            let element = if let Some(e) =
                bent_element(&mut g, style.curved_rails && bounds(&b).1.y >= top, *role, &b, offset, rotation)
            {
                e
            } else if role.elongated() && round && *role != Role::Apron {
                // A cylinder along local y, turned onto the box's longest side.
                let onto = match long {
                    0 => DMat3::from_rotation_z(-std::f64::consts::FRAC_PI_2),
                    2 => DMat3::from_rotation_x(std::f64::consts::FRAC_PI_2),
                    _ => DMat3::IDENTITY,
                };
                let cross = [0, 1, 2].iter().filter(|&&k| k != long).map(|&k| h[k]).fold(f64::INFINITY, f64::min);
                Element {
                    primitive: Primitive::Cylinder {
                        half_height: h[long],
                        radius_bottom: cross,
                        radius_top: cross,
                        turn_amplitude: 0.0,
                        turn_frequency: 0.0,
                    },
                    offset,
                    rotation: rotation * onto,
                }
            } else {
                let radius = thin * g.u(0.1, 0.4);
                Element { primitive: Primitive::RoundBox { half: h, radius }, offset, rotation }
            };
            elements.push(element);
        }
        let first = boxes[members[0]].size;
        let thin_axis = (0..3).min_by(|&a, &b| first[a].total_cmp(&first[b])).unwrap_or(1);
        let axes: Vec<usize> = if role.elongated() {
            vec![(0..3).max_by(|&a, &b| first[a].total_cmp(&first[b])).unwrap_or(1)]
        } else {
            (0..3).filter(|&k| k != thin_axis).collect()
        };
        let detail = g.detail(&axes, role.elongated() && round, first.min_element());
        let transform = DAffine3::from_mat3_translation(frame.rotation, frame.center);
        parts.push(ProceduralPart::new(role.hierarchy(category), elements, detail, transform));
    }
    Ok(ProceduralShape { category: category.to_string(), seed, blend, parts })
}

/// A back's or an arm's box filled by a sheet or bar bent across it (a
/// [`Primitive::BentSheet`]), or `None` for the usual filling. Real backs
/// are often a curved sheet a fraction of their cuboid's depth, real arms a
/// bar arching from the back to the front; a generator that fills every box
/// teaches the generalizable network that a part is its box, and on real
/// chairs it then fills the box (issue 13). Backs bend across their width or
/// along their height, either way round (the back's top rail in plan, ends
/// forward, with `curved_rail`: [`StructureStyle::curved_rails`] and the
/// box the part's topmost); arms arch upwards.
fn bent_element(
    g: &mut Gen,
    curved_rail: bool,
    role: Role,
    b: &Cuboid,
    offset: DVec3,
    rotation: DMat3,
) -> Option<Element> {
    let (chance, thickness) = match role {
        Role::Back => (0.55, g.u(0.012, 0.035)),
        Role::Arm => (0.4, g.u(0.02, 0.045)),
        _ => return None,
    };
    let flip = g.chance(0.5);
    if !g.chance(chance) {
        return None;
    }
    let h = b.size * 0.5;
    let vertical = |k: usize| b.rotation.col(k).y;
    let up = (0..3).max_by(|&i, &j| vertical(i).abs().total_cmp(&vertical(j).abs()))?;
    let thin = (0..3).min_by(|&i, &j| h[i].total_cmp(&h[j]))?;
    let (bulge, chord, apex_sign) = match role {
        Role::Back => {
            let across = (0..3).filter(|&k| k != thin).max_by(|&i, &j| h[i].total_cmp(&h[j]))?;
            // Drawn even where a curved rail ignores it, so that every later
            // draw, and so every other box, is the plain style's.
            let drawn_sign = if g.chance(0.5) { 1.0 } else { -1.0 };
            let depth = 3 - thin - across;
            if curved_rail && up == thin && h[depth] > RAIL_DEPTH_RATIO * h[up] {
                // The arc's apex (its -z) away from the seat, so its ends
                // (+z) point forward, to the shape's vertical axis.
                let forward = DVec3::new(-b.center.x, 0.0, -b.center.z);
                let toward = b.rotation.col(depth).dot(forward);
                (depth, across, if toward.abs() > 1e-9 { toward.signum() } else { drawn_sign })
            } else {
                let chord = if up != thin && flip { up } else { across };
                (thin, chord, drawn_sign)
            }
        }
        _ if up == thin => return None,
        // The apex (the arc's -z) upwards in the world.
        _ => (up, 3 - thin - up, -vertical(up).signum()),
    };
    let half_chord = h[chord] - thickness * 0.5;
    if 2.0 * h[bulge] < 1.8 * thickness || half_chord <= thickness {
        return None;
    }
    let sagitta = (2.0 * h[bulge] - thickness).min(half_chord);
    let along = 3 - bulge - chord;
    let axis = |k: usize| DVec3::AXES[k];
    let (x, y, z) = (axis(chord), axis(along), axis(bulge) * apex_sign);
    // A proper rotation: the chord's direction is free (the arc is symmetric).
    let x = if x.cross(y).dot(z) < 0.0 { -x } else { x };
    let onto = DMat3::from_cols(x, y, z);
    Some(Element {
        primitive: Primitive::BentSheet { half_chord, sagitta, thickness, half_length: h[along] },
        offset,
        rotation: rotation * onto,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn leaf(center: [f64; 3], size: [f64; 3]) -> LeafCuboid {
        LeafCuboid {
            cuboid: Cuboid::axis_aligned(DVec3::from_array(center), DVec3::from_array(size)),
            path: vec!["Program_0".into()],
            copy_of: None,
            mirrored: false,
        }
    }

    /// A chair's boxes: seat, four legs, a stretcher, a back of two boxes, two arms.
    fn chair() -> Vec<LeafCuboid> {
        let mut v = vec![leaf([0.0, 0.45, 0.0], [0.5, 0.05, 0.5])];
        for (x, z) in [(-0.22, -0.22), (0.22, -0.22), (-0.22, 0.22), (0.22, 0.22)] {
            v.push(leaf([x, 0.21, z], [0.04, 0.42, 0.04]));
        }
        v.push(leaf([0.0, 0.12, 0.22], [0.44, 0.03, 0.03]));
        v.push(leaf([0.0, 0.8, -0.23], [0.5, 0.3, 0.03]));
        v.push(leaf([0.0, 0.58, -0.23], [0.05, 0.2, 0.03]));
        v.push(leaf([-0.24, 0.6, 0.0], [0.04, 0.04, 0.4]));
        v.push(leaf([0.24, 0.6, 0.0], [0.04, 0.04, 0.4]));
        v
    }

    #[test]
    fn a_chairs_boxes_are_named_as_partnet_names_them() {
        let roles = name_leaves("chair", &chair()).unwrap();
        use Role::*;
        assert_eq!(roles, [Seat, Leg, Leg, Leg, Leg, Stretcher, Back, Back, Arm, Arm]);
        let table = vec![
            leaf([0.0, 0.72, 0.0], [1.2, 0.04, 0.7]),
            leaf([-0.55, 0.35, -0.3], [0.05, 0.7, 0.05]),
            leaf([0.55, 0.35, 0.3], [0.05, 0.7, 0.05]),
            leaf([0.0, 0.66, 0.32], [1.0, 0.08, 0.02]),
            leaf([0.0, 0.15, 0.0], [1.0, 0.03, 0.03]),
            leaf([0.0, 0.01, 0.0], [0.6, 0.02, 0.5]),
        ];
        assert_eq!(name_leaves("table", &table).unwrap(), [TableTop, Leg, Leg, Apron, Stretcher, Pedestal]);
        // No seat: a clear error.
        assert!(name_leaves("chair", &[leaf([0.0, 0.5, 0.0], [0.05, 1.0, 0.05])]).unwrap_err().contains("seat"));
    }

    #[test]
    fn a_structure_becomes_a_shape_that_fills_its_boxes() {
        let leaves = chair();
        let roles = name_leaves("chair", &leaves).unwrap();
        let shape = from_structure("chair", &leaves, &roles, 0.9, 7, StructureStyle::default()).unwrap();
        // Seat, back and each arm are one part; legs and the stretcher one each.
        assert_eq!(shape.parts.len(), 1 + 4 + 1 + 1 + 2);
        assert_eq!(shape.parts.iter().filter(|p| p.hierarchy[0] == "chair_back").count(), 1);
        assert_eq!(shape.parts.iter().filter(|p| p.name() == "leg").count(), 4);
        // Scaled to 0.9 m, on the floor, and every box's centre is inside the shape.
        let b = shape.bounds();
        assert!(b.min.y > -0.02 && (b.max.y - 0.9).abs() < 0.03, "{b:?}");
        let e = shape.evaluator();
        let scale = 0.9 / 0.95;
        let bent = |p: &ProceduralPart| p.elements.iter().any(|e| matches!(e.primitive, Primitive::BentSheet { .. }));
        let any_bent = shape.parts.iter().any(bent);
        for (i, l) in leaves.iter().enumerate() {
            // A bent sheet leaves its box's centre hollow.
            if !(any_bent && matches!(roles[i], Role::Back | Role::Arm)) {
                let c = l.cuboid.center * scale;
                assert!(e.sdf(c) < 0.0, "the centre of {:?} is inside", l.cuboid);
            }
        }
        // Deterministic.
        assert_eq!(from_structure("chair", &leaves, &roles, 0.9, 7, StructureStyle::default()).unwrap(), shape);
    }

    /// Some backs and arms are bent sheets and bars, the rest fill their
    /// boxes, and a bent one stays inside its box and spans it.
    #[test]
    fn backs_and_arms_are_sometimes_bent_within_their_boxes() {
        // The chair with a back deep enough for a curve and arms tall enough for an arch.
        let mut leaves = chair();
        leaves[6] = leaf([0.0, 0.8, -0.23], [0.5, 0.3, 0.1]);
        leaves[7] = leaf([0.0, 0.58, -0.23], [0.05, 0.2, 0.1]);
        leaves[8] = leaf([-0.24, 0.6, 0.0], [0.04, 0.2, 0.4]);
        leaves[9] = leaf([0.24, 0.6, 0.0], [0.04, 0.2, 0.4]);
        let roles = name_leaves("chair", &leaves).unwrap();
        // `from_structure`'s placement: 0.9 m tall, centred in x and z.
        let corners: Vec<DVec3> = leaves.iter().flat_map(|l| l.cuboid.corners()).collect();
        let lo = corners.iter().fold(DVec3::INFINITY, |a, p| a.min(*p));
        let hi = corners.iter().fold(DVec3::NEG_INFINITY, |a, p| a.max(*p));
        let scale = 0.9 / (hi.y - lo.y);
        let shift = DVec3::new(-(lo.x + hi.x) * 0.5, -lo.y, -(lo.z + hi.z) * 0.5);
        let placed: Vec<Cuboid> = leaves
            .iter()
            .map(|l| Cuboid { center: (l.cuboid.center + shift) * scale, size: l.cuboid.size * scale, ..l.cuboid })
            .collect();
        let (mut backs, mut arms) = (0, 0);
        for seed in 0..40 {
            let shape = from_structure("chair", &leaves, &roles, 0.9, seed, StructureStyle::default()).unwrap();
            for part in &shape.parts {
                for el in &part.elements {
                    let Primitive::BentSheet { .. } = el.primitive else { continue };
                    match part.hierarchy[0].as_str() {
                        "chair_back" => backs += 1,
                        "chair_arm" => arms += 1,
                        other => panic!("a {other} was bent"),
                    }
                    let corners = el.bound_corners().map(|c| part.transform.transform_point3(c));
                    let centre = corners.iter().sum::<DVec3>() / 8.0;
                    let the_box = *placed
                        .iter()
                        .min_by(|a, b| (a.center - centre).length().total_cmp(&(b.center - centre).length()))
                        .unwrap();
                    for c in corners {
                        assert!(the_box.signed_distance(c) < 1e-9, "seed {seed}: {c} is outside {the_box:?}");
                    }
                    // It spans its box: its own bound is the box (up to the sheet's round edges).
                    let spread = corners.iter().map(|c| (*c - the_box.center).abs()).fold(DVec3::ZERO, DVec3::max);
                    assert!((spread * 2.0 - the_box.size).abs().max_element() < 1e-9, "seed {seed}");
                }
            }
        }
        // The back has two boxes, so about 40 x 2 x 0.55 bent boxes; the arms 40 x 2 x 0.4.
        assert!((20..70).contains(&backs), "{backs} bent back boxes");
        assert!((12..55).contains(&arms), "{arms} bent arm boxes");
    }

    /// With curved rails a back's rail box (lower than deep) bends in plan:
    /// a band of the rail's height, its arc's ends forward, inside its box
    /// and spanning it; everything else, and every draw, is as without.
    #[test]
    fn curved_rails_bend_in_plan_with_their_ends_forward_and_change_nothing_else() {
        let mut leaves = chair();
        // A top rail 8 cm high and 14 cm deep over a splat (8 cm: every
        // thickness drawn also fits an upward arch, so both bend alike).
        leaves[6] = leaf([0.0, 0.9, -0.2], [0.5, 0.08, 0.14]);
        leaves[7] = leaf([0.0, 0.68, -0.23], [0.12, 0.38, 0.03]);
        let roles = name_leaves("chair", &leaves).unwrap();
        let curved = StructureStyle { curved_rails: true };
        let rail_bend = |shape: &ProceduralShape| {
            let back = shape.parts.iter().find(|p| p.hierarchy[0] == "chair_back").unwrap();
            let el = &back.elements[0];
            matches!(el.primitive, Primitive::BentSheet { .. }).then(|| {
                let world = back.transform.matrix3 * el.rotation;
                (
                    world.col(1),
                    world.col(2),
                    back.transform.transform_point3(el.offset),
                    el.bound_corners().map(|c| back.transform.transform_point3(c)),
                )
            })
        };
        let (mut in_plan, mut upwards) = (0, 0);
        for seed in 0..40 {
            let plain = from_structure("chair", &leaves, &roles, 0.9, seed, StructureStyle::default()).unwrap();
            let bent = from_structure("chair", &leaves, &roles, 0.9, seed, curved).unwrap();
            // The same draws: every part but the back's first element is the same.
            assert_eq!(plain.parts.len(), bent.parts.len());
            assert_eq!(plain.blend, bent.blend);
            for (a, b) in plain.parts.iter().zip(&bent.parts) {
                assert_eq!(a.detail, b.detail, "seed {seed}");
                assert_eq!(a.transform, b.transform, "seed {seed}");
                let skip = usize::from(a.hierarchy[0] == "chair_back");
                assert_eq!(a.elements[skip..], b.elements[skip..], "seed {seed}");
            }
            assert_eq!(rail_bend(&plain).is_some(), rail_bend(&bent).is_some(), "seed {seed}: bent or not alike");
            if let Some((along, _, _, _)) = rail_bend(&plain) {
                // Without: arched upwards, the sheet's length along the depth.
                assert!(along.y.abs() < 1e-9, "seed {seed}: {along}");
                upwards += 1;
            }
            let Some((along, ends, centre, corners)) = rail_bend(&bent) else { continue };
            in_plan += 1;
            // A band standing up, its arc across the width and the depth, its ends forward (+z here).
            assert!((along.y.abs() - 1.0).abs() < 1e-9, "seed {seed}: {along}");
            assert!(ends.z > 0.999 && centre.z < 0.0, "seed {seed}: ends towards {ends} from {centre}");
            let spread = corners.iter().map(|c| (*c - centre).abs()).fold(DVec3::ZERO, DVec3::max) * 2.0;
            // 0.9 / 0.94 of the leaf's size (the rail's top at 0.94): its whole box.
            let size = DVec3::new(0.5, 0.08, 0.14) * (0.9 / 0.94);
            assert!((spread - size).abs().max_element() < 1e-9, "seed {seed}: {spread} against {size}");
        }
        // The back's first box bends with chance 0.55.
        assert!((10..35).contains(&in_plan), "{in_plan} rails bent in plan");
        assert_eq!(in_plan, upwards);
        // Below the back's top (a splat reaching above it) the same box is no rail: it arches upwards.
        leaves[7] = leaf([0.0, 0.72, -0.23], [0.12, 0.5, 0.03]);
        let roles = name_leaves("chair", &leaves).unwrap();
        let mut arched = 0;
        for seed in 0..40 {
            let shape = from_structure("chair", &leaves, &roles, 0.9, seed, curved).unwrap();
            if let Some((along, _, _, _)) = rail_bend(&shape) {
                assert!(along.y.abs() < 1e-9, "seed {seed}: {along}");
                arched += 1;
            }
        }
        assert_eq!(arched, in_plan, "the same draws bend it");
    }

    #[test]
    fn a_program_becomes_a_partnet_folder_and_split_lists_are_honoured() {
        let tmp = tempfile::tempdir().unwrap();
        // A ShapeAssembly data folder: chair/<id>.txt and splits/chair/train.txt.
        let data = tmp.path().join("sa");
        std::fs::create_dir_all(data.join("chair")).unwrap();
        std::fs::create_dir_all(data.join("splits/chair")).unwrap();
        // A connected chair: seat, four legs, a back on the seat, two arms.
        let chair = "Assembly Program_0 {
            bbox = Cuboid(0.6, 1.0, 0.6, True)
            cube0 = Cuboid(0.6, 0.06, 0.6, True)
            cube1 = Cuboid(0.05, 0.45, 0.05, False)
            cube2 = Cuboid(0.05, 0.45, 0.05, False)
            cube3 = Cuboid(0.6, 0.49, 0.05, True)
            cube4 = Cuboid(0.05, 0.2, 0.5, True)
            attach(cube0, bbox, 0.5, 0.0, 0.5, 0.5, 0.45, 0.5)
            squeeze(cube1, bbox, cube0, bot, 0.1, 0.1)
            squeeze(cube2, bbox, cube0, bot, 0.1, 0.9)
            reflect(cube1, X)
            reflect(cube2, X)
            attach(cube3, cube0, 0.5, 0.0, 0.5, 0.5, 1.0, 0.05)
            attach(cube4, cube0, 0.5, 0.0, 0.5, 0.05, 1.0, 0.55)
            reflect(cube4, X)
        }";
        std::fs::write(data.join("chair/101.txt"), chair).unwrap();
        std::fs::write(data.join("chair/102.txt"), crate::shapeassembly::tests::hand_written::ORIENT).unwrap();
        std::fs::write(data.join("splits/chair/train.txt"), "101\n102\n103\n").unwrap();
        let picked = crate::synth::pick_structures(&data, "chair", "train", &["102".into()], 5, 0).unwrap();
        let names: Vec<_> = picked.iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
        assert_eq!(names.len(), 2);
        assert!(names.contains(&"101.txt".to_string()) && !names.contains(&"102.txt".to_string()));
        let out = tmp.path().join("shapes");
        let dir =
            crate::synth::synth_structure(&data.join("chair/101.txt"), "chair", 0, StructureStyle::default(), &out, 64)
                .unwrap();
        assert_eq!(dir.file_name().unwrap(), "chair-sa101");
        let shape = crate::partnet::read_shape(&dir).unwrap();
        let parts: Vec<&str> = shape.parts.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(parts.iter().filter(|p| **p == "leg").count(), 4, "{parts:?}");
        // Four legs, the seat, the back and two arms.
        assert!(parts.contains(&"chair_seat") && parts.contains(&"chair_back") && parts.contains(&"leg"), "{parts:?}");
        assert_eq!(parts.iter().filter(|p| **p == "chair_back").count(), 1, "{parts:?}");
        assert_eq!(parts.iter().filter(|p| **p == "chair_arm").count(), 2, "{parts:?}");
        assert!(shape.procedural.is_some());
        // The hand-written `nested` program places its back's top box above its
        // posts (as the reference executor does): the filled shape falls apart
        // and is refused.
        std::fs::write(data.join("chair/104.txt"), crate::shapeassembly::tests::hand_written::NESTED).unwrap();
        let e =
            crate::synth::synth_structure(&data.join("chair/104.txt"), "chair", 0, StructureStyle::default(), &out, 64)
                .unwrap_err();
        assert!(e.to_string().contains("falls apart"), "{e}");
        // More parts than the models take (a chair on 17 legs) is refused.
        let centipede = "Assembly Program_0 {
            bbox = Cuboid(0.6, 1.0, 0.6, True)
            cube0 = Cuboid(0.6, 0.06, 0.6, True)
            cube1 = Cuboid(0.02, 0.45, 0.05, True)
            cube2 = Cuboid(0.6, 0.49, 0.05, True)
            attach(cube0, bbox, 0.5, 0.0, 0.5, 0.5, 0.45, 0.5)
            squeeze(cube1, bbox, cube0, bot, 0.02, 0.5)
            translate(cube1, X, 16, 0.95)
            attach(cube2, cube0, 0.5, 0.0, 0.5, 0.5, 1.0, 0.05)
        }";
        std::fs::write(data.join("chair/105.txt"), centipede).unwrap();
        let e =
            crate::synth::synth_structure(&data.join("chair/105.txt"), "chair", 0, StructureStyle::default(), &out, 64)
                .unwrap_err();
        assert!(e.to_string().contains("19 parts, more than the models' 16"), "{e}");
        // A table that is only its top has no joints: refused here, as
        // preparing it would be.
        std::fs::create_dir_all(data.join("table")).unwrap();
        let slab = "Assembly Program_0 {
            bbox = Cuboid(1.2, 0.06, 0.8, True)
            cube0 = Cuboid(1.2, 0.06, 0.8, True)
            attach(cube0, bbox, 0.5, 0.0, 0.5, 0.5, 0.0, 0.5)
        }";
        std::fs::write(data.join("table/106.txt"), slab).unwrap();
        let e =
            crate::synth::synth_structure(&data.join("table/106.txt"), "table", 0, StructureStyle::default(), &out, 64)
                .unwrap_err();
        assert!(e.to_string().contains("1 part(s)"), "{e}");
        // A missing program is an error naming it.
        let e =
            crate::synth::synth_structure(&data.join("chair/103.txt"), "chair", 0, StructureStyle::default(), &out, 64)
                .unwrap_err();
        assert!(e.to_string().contains("103.txt"), "{e}");
    }
}
