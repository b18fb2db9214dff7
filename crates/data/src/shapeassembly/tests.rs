//! The executor against hand-made expectations, the reference's output
//! and (when present) the shared programs.

use super::*;
use glam::DVec3;
use neuform_geometry::cuboid::Cuboid;

fn run(text: &str) -> Vec<LeafCuboid> {
    Program::parse(text).unwrap().execute().unwrap()
}

fn close(a: DVec3, b: DVec3) -> bool {
    (a - b).length() < 1e-6
}

/// The world extent of a cuboid along the world axes (its corners' box).
fn extent(c: &Cuboid) -> (DVec3, DVec3) {
    c.corners().iter().fold((DVec3::INFINITY, DVec3::NEG_INFINITY), |(lo, hi), p| (lo.min(*p), hi.max(*p)))
}

#[test]
fn one_attach_translates() {
    let leaves = run("Assembly Program_0 {
        bbox = Cuboid(1.0, 2.0, 1.0, True)
        cube0 = Cuboid(0.2, 0.4, 0.2, True)
        attach(cube0, bbox, 0.5, 0.0, 0.5, 0.5, 0.0, 0.5)
    }");
    assert_eq!(leaves.len(), 1);
    let c = &leaves[0].cuboid;
    // Its bottom centre on the bbox's bottom centre (0, -1, 0).
    assert!(close(c.center, DVec3::new(0.0, -0.8, 0.0)), "{}", c.center);
    assert!(close(c.size, DVec3::new(0.2, 0.4, 0.2)));
    assert_eq!(leaves[0].path, ["Program_0", "cube0"]);
}

#[test]
fn a_second_attach_stretches_and_then_orients_a_free_cuboid() {
    // Top to the bbox's top centre, bottom to its bottom centre: the leg
    // grows from 0.5 to the full height 2 (hand-solved: the quadratic's
    // root is 1.5 along the height, none along the others).
    let leaves = run("Assembly Program_0 {
        bbox = Cuboid(2.0, 2.0, 2.0, True)
        cube0 = Cuboid(0.1, 0.5, 0.1, False)
        attach(cube0, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.5)
        attach(cube0, bbox, 0.5, 0.0, 0.5, 0.5, 0.0, 0.5)
    }");
    let c = &leaves[0].cuboid;
    assert!(close(c.center, DVec3::ZERO) && close(c.size, DVec3::new(0.1, 2.0, 0.1)), "{c:?}");
    // Bottom to the bbox's bottom edge at x = 1: stretched to sqrt(5) and
    // turned, its ends on (0, 1, 0) and (1, -1, 0).
    let leaves = run("Assembly Program_0 {
        bbox = Cuboid(2.0, 2.0, 2.0, True)
        cube0 = Cuboid(0.1, 1.0, 0.1, False)
        attach(cube0, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.5)
        attach(cube0, bbox, 0.5, 0.0, 0.5, 1.0, 0.0, 0.5)
    }");
    let c = &leaves[0].cuboid;
    assert!((c.size.y - 5f64.sqrt()).abs() < 1e-6 && close(c.center, DVec3::new(0.5, 0.0, 0.0)), "{c:?}");
    let top = c.local_to_world(DVec3::new(0.0, c.size.y / 2.0, 0.0));
    let bottom = c.local_to_world(DVec3::new(0.0, -c.size.y / 2.0, 0.0));
    assert!(close(top, DVec3::new(0.0, 1.0, 0.0)) && close(bottom, DVec3::new(1.0, -1.0, 0.0)), "{top} {bottom}");
}

#[test]
fn squeeze_spans_between_two_cuboids() {
    let leaves = run("Assembly Program_0 {
        bbox = Cuboid(1.0, 1.0, 1.0, True)
        cube0 = Cuboid(1.0, 0.2, 1.0, True)
        cube1 = Cuboid(0.1, 0.3, 0.1, False)
        attach(cube0, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.5)
        squeeze(cube1, bbox, cube0, bot, 0.25, 0.75)
    }");
    // cube0 fills the top 0.2; cube1 stands on the floor at (u, v) of the
    // bbox's bottom and reaches cube0's underside at (u, v) of its bottom.
    let c = &leaves[1].cuboid;
    let (lo, hi) = extent(c);
    assert!((lo.y + 0.5).abs() < 1e-6 && (hi.y - 0.3).abs() < 1e-6, "{lo} {hi}");
    assert!(close(DVec3::new(c.center.x, 0.0, c.center.z), DVec3::new(-0.25, 0.0, 0.25)), "{}", c.center);
}

#[test]
fn reflect_and_translate_make_copies() {
    let leaves = run("Assembly Program_0 {
        bbox = Cuboid(1.0, 1.0, 1.0, True)
        cube0 = Cuboid(0.1, 0.1, 0.1, True)
        attach(cube0, bbox, 0.0, 0.0, 0.5, 0.0, 0.0, 0.5)
        reflect(cube0, X)
        translate(cube0, Z, 2, 0.4)
    }");
    let centres: Vec<DVec3> = leaves.iter().map(|l| l.cuboid.center).collect();
    // cube0 in the left bottom corner's middle; its mirror image on the
    // right; two copies 0.2 and 0.4 further along z (clamped inside the bbox).
    assert!(close(centres[0], DVec3::new(-0.45, -0.45, 0.0)), "{centres:?}");
    assert!(close(centres[1], DVec3::new(0.45, -0.45, 0.0)), "{centres:?}");
    assert!(close(centres[2], DVec3::new(-0.45, -0.45, 0.2)), "{centres:?}");
    assert!(close(centres[3], DVec3::new(-0.45, -0.45, 0.4)), "{centres:?}");
    assert_eq!(leaves[1].copy_of.as_deref(), Some("cube0"));
    assert!(leaves[1].mirrored && !leaves[2].mirrored);
    assert_eq!(leaves[1].path, ["Program_0", "cube1"]);
}

#[test]
fn a_nested_program_is_placed_into_its_cuboid_and_mirrored_copies_flip_it() {
    // Program_1 (a 0.4 x 1 x 1 side panel with a post at its front) fills
    // the left 0.4 of the bbox, and a mirrored copy fills the right.
    let leaves = run("Assembly Program_0 {
        bbox = Cuboid(2.0, 1.0, 1.0, True)
        Program_1 = Cuboid(0.4, 1.0, 1.0, True)
        attach(Program_1, bbox, 0.0, 0.5, 0.5, 0.0, 0.5, 0.5)
        reflect(Program_1, X)
    }
    Assembly Program_1 {
        bbox = Cuboid(0.4, 1.0, 1.0, True)
        cube0 = Cuboid(0.1, 1.0, 0.1, True)
        attach(cube0, bbox, 0.0, 0.5, 1.0, 0.0, 0.5, 1.0)
    }");
    assert_eq!(leaves.len(), 2);
    // The post at the panel's outer (left) side and front: x = -1 + 0.05, z = 0.45.
    assert!(close(leaves[0].cuboid.center, DVec3::new(-0.95, 0.0, 0.45)), "{:?}", leaves[0]);
    assert_eq!(leaves[0].path, ["Program_0", "Program_1", "cube0"]);
    // The mirrored panel's post at its outer (right) side, still at the front.
    assert!(close(leaves[1].cuboid.center, DVec3::new(0.95, 0.0, 0.45)), "{:?}", leaves[1]);
    assert!(leaves[1].mirrored);
    assert!((leaves[1].cuboid.rotation.determinant() - 1.0).abs() < 1e-9);
}

#[test]
fn bad_programs_are_errors_naming_the_line() {
    let cases = [
        ("Assembly Program_0 {\nbbox = Cuboid(1, 1, 1, True)\nattach(cube9, bbox, 0, 0, 0, 0, 0, 0)\n}", "cube9"),
        ("Assembly Program_0 {\nbbox = Cuboid(1, 1, x, True)\n}", "line 2"),
        ("Assembly Program_0 {\nbbox = Cuboid(1, 1, 1, True)\n", "not closed"),
        ("Assembly Program_0 {\ncube0 = Cuboid(1, 1, 1, True)\n}", "bbox"),
        ("Assembly Program_0 {\nbbox = Cuboid(1, 1, 1, True)\nProgram_4 = Cuboid(1, 1, 1, True)\n}", "Program_4"),
        ("Assembly Program_0 {\nbbox = Cuboid(1, 1, 1, True)\nspin(bbox)\n}", "spin"),
        ("Assembly Program_0 {\nbbox = Cuboid(1, -1, 1, True)\n}", "positive"),
    ];
    for (text, needle) in cases {
        let e = Program::parse(text).and_then(|p| p.execute().map(|_| ())).unwrap_err().to_string();
        assert!(e.contains(needle), "{e:?} should name {needle:?}");
    }
}

/// Checks against real cuboids: the five shared PartNet chairs whose
/// programs are in `../shared/shapeassembly/` (skipped without them).
mod shared_chairs {
    use super::*;
    use crate::partnet::Node;
    use neuform_geometry::mesh::Aabb;
    use neuform_geometry::obb::oriented_bounding_box;
    use std::path::Path;

    const CHAIRS: [&str; 5] = ["2323", "37574", "37989", "43872", "45075"];

    fn shared() -> Option<std::path::PathBuf> {
        let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("../../../shared");
        root.join("shapeassembly/chair").exists().then_some(root)
    }

    fn nodes<'a>(n: &'a Node, out: &mut Vec<&'a Node>) {
        out.push(n);
        for c in &n.children {
            nodes(c, out);
        }
    }

    /// Every node's box (minimum-volume OBB of its meshes), normalised by the
    /// shape's bounding box, with the name of the part (the paper's level) it belongs to.
    fn partnet_boxes(dir: &Path) -> Vec<(String, String, Cuboid)> {
        let roots: Vec<Node> = serde_json::from_slice(&std::fs::read(dir.join("result.json")).unwrap()).unwrap();
        let mut all = Vec::new();
        nodes(&roots[0], &mut all);
        let selected = crate::partnet::select_parts(&roots[0], "chair");
        let part_of = |n: &Node| -> String {
            selected
                .iter()
                .find(|s| {
                    let mut under = Vec::new();
                    nodes(s, &mut under);
                    under.iter().any(|u| u.id == n.id)
                })
                .map(|s| s.name.clone())
                .unwrap_or_else(|| "chair".into())
        };
        let mesh_points = |n: &Node| -> Vec<DVec3> {
            n.all_objs()
                .iter()
                .flat_map(|o| {
                    neuform_geometry::io::read_mesh(&dir.join("objs").join(format!("{o}.obj"))).unwrap().vertices
                })
                .collect()
        };
        let whole = mesh_points(&roots[0]);
        let b = Aabb::from_points(&whole);
        let (c, s) = (b.center(), 2.0 / b.extent().max_element());
        all.iter()
            .skip(1)
            .filter_map(|n| {
                let pts: Vec<DVec3> = mesh_points(n).iter().map(|p| (*p - c) * s).collect();
                Some((n.name.clone(), part_of(n), oriented_bounding_box(&pts)?))
            })
            .collect()
    }

    fn normalised_leaves(path: &Path) -> Vec<LeafCuboid> {
        let mut leaves = Program::parse(&std::fs::read_to_string(path).unwrap()).unwrap().execute().unwrap();
        let corners: Vec<DVec3> = leaves.iter().flat_map(|l| l.cuboid.corners()).collect();
        let b = Aabb::from_points(&corners);
        let (c, s) = (b.center(), 2.0 / b.extent().max_element());
        for l in &mut leaves {
            l.cuboid.center = (l.cuboid.center - c) * s;
            l.cuboid.size *= s;
        }
        leaves
    }

    fn sorted(v: DVec3) -> DVec3 {
        let mut a = v.to_array();
        a.sort_by(f64::total_cmp);
        DVec3::from_array(a)
    }

    #[test]
    fn executed_cuboids_match_the_partnet_cuboids() {
        let Some(root) = shared() else { return };
        let (mut total, mut names) = ((0, 0), (0, 0));
        for id in CHAIRS {
            let leaves = normalised_leaves(&root.join(format!("shapeassembly/chair/{id}.txt")));
            let boxes = partnet_boxes(&root.join(format!("partnet-sample/chair/{id}")));
            let roles = crate::procedural::structure::name_leaves("chair", &leaves).unwrap();
            let mut centre_errors = Vec::new();
            let mut size_errors = Vec::new();
            for (l, role) in leaves.iter().zip(&roles) {
                let (name, part, best) = boxes
                    .iter()
                    .min_by(|a, b| {
                        let cost = |c: &Cuboid| {
                            (c.center - l.cuboid.center).length()
                                + (sorted(c.size) - sorted(l.cuboid.size)).abs().element_sum()
                        };
                        cost(&a.2).total_cmp(&cost(&b.2))
                    })
                    .unwrap();
                let ce = (best.center - l.cuboid.center).length();
                let se = ((sorted(best.size) - sorted(l.cuboid.size)).abs()
                    / sorted(best.size).max(DVec3::splat(0.02)))
                .max_element();
                let ours = role.part_name("chair");
                names.0 += (ours == part) as usize;
                names.1 += 1;
                eprintln!("{id} {:?} -> {name} (part {part}, named {ours}): centre {ce:.3} size {se:.2}", l.path);
                centre_errors.push(ce);
                size_errors.push(se);
            }
            let within = centre_errors.iter().zip(&size_errors).filter(|(c, s)| **c <= 0.03 && **s <= 0.1).count();
            centre_errors.sort_by(f64::total_cmp);
            size_errors.sort_by(f64::total_cmp);
            let median = |v: &[f64]| v[v.len() / 2];
            eprintln!(
                "{id}: {} leaves, {within} within 0.03 (centre) and 10% (size); centre error median {:.3} max {:.3}; \
                 size error median {:.2} max {:.2}",
                leaves.len(),
                median(&centre_errors),
                centre_errors.last().unwrap(),
                median(&size_errors),
                size_errors.last().unwrap()
            );
            // The programs are the authors' fits to PartNet's parts (our executor
            // agrees with theirs, see `reference`): most leaves sit on a part.
            assert!(median(&centre_errors) <= 0.06 && median(&size_errors) <= 0.15, "{id}");
            total.0 += within;
            total.1 += leaves.len();
        }
        eprintln!("{} of {} leaves within 0.03 and 10%", total.0, total.1);
        assert!(total.0 * 2 >= total.1, "{} of {} leaves near a PartNet part", total.0, total.1);
        // Names by position (procedural::structure) against the real names of the parts they match.
        eprintln!("{} of {} leaves named as the PartNet part they match", names.0, names.1);
        assert!(names.0 * 4 >= names.1 * 3, "{} of {} named as PartNet names them", names.0, names.1);
    }
}

/// Hand-written programs (ours, not PartNet's) that exercise every
/// operation: a third attachment that re-orients and scales (`orient`),
/// aligned growth and squeeze (`aligned`), reflected and translated
/// sub-programs (`nested`). The authors' executor's output on them is in
/// `tests/shapeassembly/reference.json`, keyed by these names.
pub(crate) mod hand_written {
    pub(crate) const ORIENT: &str = "Assembly Program_0 {
	bbox = Cuboid(1.0, 1.2, 0.9, True)
	cube0 = Cuboid(0.9, 0.1, 0.8, True)
	cube1 = Cuboid(0.06, 0.5, 0.06, False)
	cube2 = Cuboid(0.05, 0.7, 0.05, False)
	attach(cube0, bbox, 0.5, 0.0, 0.5, 0.5, 0.45, 0.5)
	attach(cube1, cube0, 0.5, 1.0, 0.5, 0.1, 0.0, 0.1)
	attach(cube1, bbox, 0.5, 0.0, 0.5, 0.02, 0.0, 0.03)
	attach(cube1, cube0, 0.0, 0.8, 0.5, 0.2, 0.0, 0.25)
	attach(cube2, cube0, 0.5, 0.0, 0.5, 0.5, 1.0, 0.1)
	attach(cube2, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.0)
	attach(cube2, bbox, 0.3, 0.5, 0.5, 0.45, 0.7, 0.05)
	reflect(cube1, X)
	reflect(cube1, Z)
}";
    pub(crate) const ALIGNED: &str = "Assembly Program_0 {
	bbox = Cuboid(1.2, 1.0, 1.0, True)
	cube0 = Cuboid(0.3, 0.2, 0.3, True)
	cube1 = Cuboid(0.2, 0.2, 0.2, True)
	cube2 = Cuboid(0.1, 0.1, 0.4, True)
	attach(cube0, bbox, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0)
	attach(cube1, bbox, 1.0, 1.0, 1.0, 1.0, 1.0, 1.0)
	attach(cube0, cube1, 1.0, 1.0, 1.0, 0.0, 0.0, 0.0)
	attach(cube2, cube0, 0.5, 0.5, 0.0, 0.5, 0.5, 1.0)
	attach(cube2, cube1, 0.5, 0.5, 1.0, 0.5, 0.5, 0.0)
	squeeze(cube2, bbox, cube1, bot, 0.7, 0.2)
}";
    pub(crate) const NESTED: &str = "Assembly Program_0 {
	bbox = Cuboid(1.0, 1.4, 1.0, True)
	Program_1 = Cuboid(0.9, 0.6, 0.8, True)
	cube1 = Cuboid(0.95, 0.1, 0.9, True)
	Program_2 = Cuboid(0.8, 0.8, 0.2, False)
	Program_3 = Cuboid(0.1, 0.3, 0.7, True)
	attach(Program_1, bbox, 0.5, 0.0, 0.5, 0.5, 0.0, 0.55)
	attach(cube1, Program_1, 0.5, 0.0, 0.5, 0.5, 1.0, 0.5)
	attach(Program_2, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.1)
	attach(Program_2, cube1, 0.5, 0.0, 0.5, 0.5, 1.0, 0.05)
	attach(Program_3, cube1, 0.5, 0.0, 0.5, 0.05, 1.0, 0.55)
	reflect(Program_3, X)
}
Assembly Program_1 {
	bbox = Cuboid(0.9, 0.6, 0.8, True)
	cube0 = Cuboid(0.07, 0.6, 0.07, False)
	cube1 = Cuboid(0.8, 0.05, 0.04, True)
	squeeze(cube0, bbox, bbox, top, 0.05, 0.06)
	attach(cube1, cube0, 0.0, 0.5, 0.5, 1.0, 0.3, 0.5)
	reflect(cube0, X)
	translate(cube0, Z, 1, 0.85)
	translate(cube1, Z, 2, 0.8)
}
Assembly Program_2 {
	bbox = Cuboid(0.8, 0.8, 0.2, True)
	cube0 = Cuboid(0.8, 0.25, 0.15, True)
	cube1 = Cuboid(0.05, 0.55, 0.04, False)
	attach(cube0, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.5)
	squeeze(cube1, bbox, cube0, bot, 0.15, 0.5)
	translate(cube1, X, 3, 0.7)
}
Assembly Program_3 {
	bbox = Cuboid(0.1, 0.3, 0.7, True)
	cube0 = Cuboid(0.1, 0.05, 0.7, True)
	cube1 = Cuboid(0.04, 0.25, 0.04, False)
	attach(cube0, bbox, 0.5, 1.0, 0.5, 0.5, 1.0, 0.5)
	squeeze(cube1, bbox, cube0, bot, 0.2, 0.9)
}";

    /// The program of a `reference.json` key.
    pub(crate) fn program(file: &str) -> Option<&'static str> {
        match file {
            "orient" => Some(ORIENT),
            "aligned" => Some(ALIGNED),
            "nested" => Some(NESTED),
            _ => None,
        }
    }
}

/// Against the reference executor's output: a JSON map from program file
/// name to its leaf cuboids (centre, dims, right and top normals), as
/// `ShapeAssembly.py`'s `hier_execute(..., return_cubes=True)` gives them.
/// [`hand_written`] programs are checked against the committed output; more
/// can be checked with `NEUFORM_SA_REFERENCE` (such a JSON file) and
/// `NEUFORM_SA_PROGRAMS` (the programs' folders, colon-separated).
mod reference {
    use super::*;
    use glam::DMat3;
    use std::path::{Path, PathBuf};

    /// The programs that disagree with the reference (corners more than 1e-4 apart), and how many agree.
    fn compare(reference: &Path, program: &dyn Fn(&str) -> String) -> (usize, Vec<String>) {
        let expected: std::collections::BTreeMap<String, Vec<Vec<f64>>> =
            serde_json::from_slice(&std::fs::read(reference).unwrap()).unwrap();
        let (mut good, mut bad) = (0, Vec::new());
        for (file, cubes) in &expected {
            let leaves = Program::parse(&program(file)).unwrap().execute().unwrap();
            let mut worst = if leaves.len() == cubes.len() { 0.0f64 } else { f64::INFINITY };
            for (l, c) in leaves.iter().zip(cubes) {
                let rf = DVec3::new(c[6], c[7], c[8]);
                let tf = DVec3::new(c[9], c[10], c[11]);
                let reference = Cuboid {
                    center: DVec3::new(c[0], c[1], c[2]),
                    size: DVec3::new(c[3], c[4], c[5]).abs(),
                    rotation: DMat3::from_cols(rf, tf, rf.cross(tf)),
                };
                // As boxes (a mirrored frame is the same box): every corner near one of the other's.
                let err = reference
                    .corners()
                    .iter()
                    .map(|p| l.cuboid.corners().iter().map(|q| (*p - *q).length()).fold(f64::INFINITY, f64::min))
                    .fold(0.0, f64::max);
                worst = worst.max(err);
            }
            if worst < 1e-4 {
                good += 1;
            } else {
                bad.push(format!("{file}: {} vs {} cuboids, worst corner error {worst:.5}", leaves.len(), cubes.len()));
            }
        }
        (good, bad)
    }

    #[test]
    fn agrees_with_the_reference_executor_on_hand_written_programs() {
        let reference = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/shapeassembly/reference.json");
        let (good, bad) = compare(&reference, &|file| hand_written::program(file).unwrap().to_string());
        assert!(bad.is_empty(), "{bad:#?}");
        assert_eq!(good, 3);
    }

    #[test]
    fn agrees_with_the_reference_executor_on_given_programs() {
        let (Ok(reference), Ok(dirs)) = (std::env::var("NEUFORM_SA_REFERENCE"), std::env::var("NEUFORM_SA_PROGRAMS"))
        else {
            return;
        };
        let dirs: Vec<PathBuf> = dirs.split(':').map(PathBuf::from).collect();
        let read = |file: &str| {
            let path = dirs.iter().map(|d| d.join(file)).find(|p| p.exists()).unwrap();
            std::fs::read_to_string(path).unwrap()
        };
        let (good, bad) = compare(Path::new(&reference), &read);
        eprintln!("{good} agree, {} differ", bad.len());
        assert!(bad.is_empty(), "{bad:#?}");
    }
}
