use super::shape::equal_share;
use super::*;
use crate::partnet::read_shape;
use crate::partnet::tests::write_fixture_chair;
use crate::synth::synth_shape;
use glam::DVec3;
use std::path::{Path, PathBuf};

fn small() -> PrepareOptions {
    PrepareOptions {
        part_points: 400,
        uniform_points: 3000,
        near_points: 3000,
        surface_resolution: 48,
        ..Default::default()
    }
}

#[test]
fn procedural_samples_agree_with_the_exact_sdf() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = synth_shape("chair", 1, tmp.path(), 64).unwrap();
    let shape = read_shape(&dir).unwrap();
    let p = prepare_shape(&shape, &small()).unwrap();
    assert_eq!(p.source, "procedural");
    assert_eq!(p.cuboids.len(), shape.parts.len());
    assert!(p.part_points.iter().all(|pts| pts.len() == 400));
    // Normalised: the longest side spans [-1, 1].
    let b = p.surface.aabb();
    assert!((b.extent().max_element() - 2.0).abs() < 1e-9 && b.center().length() < 1e-9);
    // Labels come from the exact SDF of the normalised shape.
    let exact = shape.procedural.as_ref().unwrap().mapped(normaliser(DVec3::from_array(p.center), p.scale));
    let e = exact.evaluator();
    for q in [&p.uniform, &p.near] {
        for (x, o) in q.points.iter().zip(&q.occupancy) {
            let x = DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64);
            assert_eq!(*o == 1, e.sdf(x) < 0.0);
        }
    }
    let inside = p.near.occupancy.iter().filter(|&&o| o == 1).count();
    assert!(inside > 300 && inside < 2700, "near-surface queries straddle the surface: {inside}");
    // Part points lie in (or just around) their cuboids, with unit gradients.
    for (c, pts) in p.cuboids.iter().zip(&p.part_points) {
        let h = c.size * 0.5 + DVec3::splat(0.02);
        for q in pts {
            assert!(q[0].abs() as f64 <= h.x * 1.2 && q[1].abs() as f64 <= h.y * 1.2 && q[2].abs() as f64 <= h.z * 1.2);
            let g = DVec3::new(q[3] as f64, q[4] as f64, q[5] as f64);
            assert!((g.length() - 1.0).abs() < 1e-3);
        }
    }
    // Deterministic.
    assert!(prepare_shape(&shape, &small()).unwrap() == p);
}

#[test]
fn mesh_shapes_use_winding_numbers_even_when_double_sided() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = tmp.path().join("fixture");
    write_fixture_chair(&dir);
    // Make the seat double-sided, as many PartNet meshes are.
    let seat = dir.join("objs/new-0.obj");
    let text = std::fs::read_to_string(&seat).unwrap();
    let reversed: String = text
        .lines()
        .filter(|l| l.starts_with("f "))
        .map(|l| {
            let v: Vec<&str> = l.split_whitespace().collect();
            format!("f {} {} {}\n", v[1], v[3], v[2])
        })
        .collect();
    std::fs::write(&seat, text + &reversed).unwrap();
    let shape = read_shape(&dir).unwrap();
    let p = prepare_shape(&shape, &small()).unwrap();
    assert_eq!(p.source, "partnet");
    // The seat centre (world (0, 0.425, 0)) is inside, a point above it is not.
    let n = normaliser(DVec3::from_array(p.center), p.scale);
    let inside = n.transform_point3(DVec3::new(0.0, 0.425, 0.0));
    let above = n.transform_point3(DVec3::new(0.0, 0.6, 0.1));
    let mut check = 0;
    for q in [&p.uniform, &p.near] {
        for (x, o) in q.points.iter().zip(&q.occupancy) {
            let x = DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64);
            if (x - inside).abs().cmple(DVec3::new(0.4, 0.03, 0.4)).all() {
                assert_eq!(*o, 1, "inside the seat at {x}");
                check += 1;
            }
            if (x - above).length() < 0.1 {
                assert_eq!(*o, 0);
            }
        }
    }
    assert!(check > 10);
    // The watertight surface encloses about the fixture's volume (normalised).
    let s3 = p.scale.powi(3);
    let volume = 0.5 * 0.05 * 0.5 + 0.5 * 0.45 * 0.05 + 4.0 * 0.04 * 0.04 * 0.4 + 0.4 * 0.02 * 0.02;
    assert!(
        (p.surface.signed_volume() / s3 - volume).abs() < 0.35 * volume,
        "{} vs {volume}",
        p.surface.signed_volume() / s3
    );
}

#[test]
fn save_load_round_trip_cache_and_skips() {
    let tmp = tempfile::tempdir().unwrap();
    let data = tmp.path().join("data");
    let good = synth_shape("lamp", 0, &data, 48).unwrap();
    let bad = data.join("broken");
    write_fixture_chair(&bad);
    std::fs::write(bad.join("objs/new-1.obj"), "v 0 0 0\nf 1 2 3\n").unwrap();
    let out = tmp.path().join("prepared");
    let dirs = list_shapes_sorted(&data);
    let s = prepare_all(&dirs, &out, &small(), None, &|| ()).unwrap();
    assert_eq!(s.prepared.len(), 1);
    assert_eq!(s.skipped.len(), 1);
    assert!(s.skipped[0].reason.contains("new-1.obj"), "{}", s.skipped[0].reason);
    assert!(!out.join("broken").exists(), "nothing half-written for the skipped shape");
    let summary: serde_json::Value = serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
    assert_eq!(summary["skipped"][0]["shape"], "broken");
    // Round trip.
    let name = good.file_name().unwrap();
    let loaded = load(&out.join(name)).unwrap();
    let again = prepare_shape(&read_shape(&good).unwrap(), &small()).unwrap();
    assert_eq!(loaded.cuboids.len(), again.cuboids.len());
    assert_eq!(loaded.uniform, again.uniform);
    assert_eq!(loaded.near, again.near);
    assert_eq!(loaded.part_points, again.part_points);
    for (a, b) in loaded.cuboids.iter().zip(&again.cuboids) {
        assert!((a.center - b.center).length() < 1e-6 && (a.size - b.size).length() < 1e-6);
        assert!((a.rotation - b.rotation).abs().to_cols_array().iter().all(|v| *v < 1e-6));
    }
    // Up to date: nothing redone; a changed input is redone.
    let s = prepare_all(&dirs, &out, &small(), None, &|| ()).unwrap();
    assert_eq!((s.prepared.len(), s.cached), (0, 1));
    let meta = good.join("meta.json");
    let text = std::fs::read_to_string(&meta).unwrap();
    std::fs::write(&meta, text.replace("\"model_id\"", "\"user_id\": \"x\", \"model_id\"")).unwrap();
    let s = prepare_all(&dirs, &out, &small(), None, &|| ()).unwrap();
    assert_eq!(s.prepared.len(), 1);
    // A corrupt samples file is an error naming it, not a crash.
    let samples = out.join(name).join("samples.safetensors");
    std::fs::write(&samples, b"garbage").unwrap();
    assert!(load(&out.join(name)).unwrap_err().to_string().contains("samples.safetensors"));
    let leftovers = walk(&out).into_iter().filter(|p| p.to_string_lossy().ends_with(".tmp")).count();
    assert_eq!(leftovers, 0);
}

fn list_shapes_sorted(root: &Path) -> Vec<PathBuf> {
    crate::partnet::list_shapes(root).unwrap()
}

fn walk(dir: &Path) -> Vec<PathBuf> {
    let mut out = Vec::new();
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.is_dir() {
            out.extend(walk(&p));
        } else {
            out.push(p);
        }
    }
    out
}

#[test]
fn near_surface_sigmas_and_part_share_reach_thin_and_small_parts() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = synth_shape("chair", 1, tmp.path(), 64).unwrap();
    let shape = read_shape(&dir).unwrap();
    let paper = prepare_shape(&shape, &PrepareOptions { near_sigmas: vec![0.05], ..small() }).unwrap();
    let tight = prepare_shape(&shape, &PrepareOptions { near_sigmas: vec![0.05, 0.003], ..small() }).unwrap();
    let evaluator = shape.procedural.as_ref().unwrap().mapped(normaliser(DVec3::from_array(paper.center), paper.scale));
    let e = evaluator.evaluator();
    let close = |p: &PreparedShape| {
        p.near.points.iter().filter(|x| e.sdf(DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64)).abs() < 0.006).count()
    };
    // Half the points at 0.003: about half of them lie within two sigmas,
    // where one wide Gaussian puts a few percent.
    let (c_paper, c_tight) = (close(&paper), close(&tight));
    assert!(c_tight > c_paper + 3000 / 4, "points within 0.006 of the surface: {c_paper} -> {c_tight}");
    assert!(tight.near.points.len() == 3000 && tight.near.occupancy.len() == 3000);

    // Part share: the part with the least surface gets its equal share of
    // points near it (by nearest face label), where area weighting gives it
    // its fraction of the area.
    let parts = paper.cuboids.len();
    let areas: Vec<f64> = (0..parts as u32).map(|i| paper.surface.part_submesh(i).area()).collect();
    let smallest = (0..parts).filter(|&i| areas[i] > 0.0).min_by(|&a, &b| areas[a].total_cmp(&areas[b])).unwrap();
    let options = PrepareOptions { near_sigmas: vec![0.003], near_part_share: 1.0, ..small() };
    let shared = prepare_shape(&shape, &options).unwrap();
    let piece = paper.surface.part_submesh(smallest as u32);
    let d = neuform_geometry::distance::SurfaceDistance::new(&piece).unwrap();
    let near_piece = |p: &PreparedShape| {
        p.near
            .points
            .iter()
            .filter(|x| d.unsigned_distance(DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64)) < 0.01)
            .count()
    };
    let with_area = prepare_shape(&shape, &PrepareOptions { near_part_share: 0.0, ..options.clone() }).unwrap();
    let (by_area, by_part) = (near_piece(&with_area), near_piece(&shared));
    let pieces = areas.iter().filter(|&&a| a > 0.0).count();
    assert!(by_part >= 3000 / pieces * 9 / 10, "{by_part} points near the smallest of {pieces} parts");
    assert!(by_part > by_area, "part share {by_part} vs area {by_area}");

    // Bad options are refused with a reason, before any work.
    for bad in [
        PrepareOptions { near_sigmas: vec![], ..small() },
        PrepareOptions { near_sigmas: vec![0.05, -0.01], ..small() },
        PrepareOptions { near_sigmas: vec![f64::NAN], ..small() },
        PrepareOptions { near_part_share: 1.5, ..small() },
    ] {
        let e = prepare_shape(&shape, &bad).unwrap_err().to_string();
        assert!(e.contains("near-surface"), "{e}");
    }
}

/// How far outside `c` grown by `CUBOID_SHARE_GROWTH` of its size on every
/// side a point is (at most 0 inside).
fn outside_grown(c: &neuform_geometry::cuboid::Cuboid, p: DVec3) -> f64 {
    neuform_geometry::cuboid::Cuboid { size: c.size * (1.0 + 2.0 * CUBOID_SHARE_GROWTH), ..*c }.signed_distance(p)
}

#[test]
fn a_cuboid_share_puts_near_points_inside_every_cuboid_labelled_exactly() {
    let tmp = tempfile::tempdir().unwrap();
    let dir = synth_shape("chair", 1, tmp.path(), 48).unwrap();
    let shape = read_shape(&dir).unwrap();
    let options = PrepareOptions { near_cuboid_share: 0.5, ..small() };
    let p = prepare_shape(&shape, &options).unwrap();
    assert_eq!(p.near.points.len(), 3000);
    let pts: Vec<DVec3> = p.near.points.iter().map(|x| DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64)).collect();
    // The last half: each cuboid its equal share, every point inside its grown box.
    let mut from = 1500;
    for (i, c) in p.cuboids.iter().enumerate() {
        let k = equal_share(1500, p.cuboids.len(), i);
        for x in &pts[from..from + k] {
            assert!(outside_grown(c, *x) <= 1e-5, "point {x} of cuboid {i} lies outside it");
        }
        from += k;
    }
    // Labelled by the exact SDF, like every query.
    let evaluator = shape.procedural.as_ref().unwrap().mapped(normaliser(DVec3::from_array(p.center), p.scale));
    let e = evaluator.evaluator();
    for (x, d) in pts.iter().zip(&p.near.sdf) {
        assert!((e.sdf(*x) - *d as f64).abs() < 1e-5);
    }
    // Parts that do not fill their boxes: the in-box points find empty space.
    let empty = p.near.occupancy[1500..].iter().filter(|&&o| o == 0).count();
    assert!(empty > 100, "{empty} of the in-cuboid points are outside the shape");
    let paper = prepare_shape(&shape, &small()).unwrap();
    assert_ne!(paper.near, p.near);
    // Nor the source hash of samples prepared before the option existed.
    assert!(!serde_json::to_string(&small()).unwrap().contains("cuboid"));
    assert!(serde_json::to_string(&options).unwrap().contains("near_cuboid_share"));

    // An edited configuration draws them in its edited cuboids.
    let mut edited = p.cuboids.clone();
    edited[0] = edited[0].translated(DVec3::new(0.0, 0.3, 0.0));
    let v = crate::edited::prepare_edited(&shape, &p, &edited, 0, &options).unwrap();
    let k0 = equal_share(1500, p.cuboids.len(), 0);
    for x in &v.near.points[1500..1500 + k0] {
        let x = DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64);
        assert!(outside_grown(&edited[0], x) <= 1e-5, "point {x} outside the moved cuboid");
    }

    // With the part share, more than all the points is refused.
    let e = prepare_shape(&shape, &PrepareOptions { near_part_share: 0.6, near_cuboid_share: 0.6, ..small() })
        .unwrap_err()
        .to_string();
    assert!(e.contains("cuboid share"), "{e}");
}
