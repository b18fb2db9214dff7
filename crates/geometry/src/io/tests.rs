use super::*;
use crate::mesh::tests::box_mesh;
use glam::DVec3;

fn two_part_mesh() -> TriMesh {
    let mut m = box_mesh(DVec3::new(-1.0, -0.5, -0.25), DVec3::new(0.0, 0.5, 0.25), 0);
    m.append(&box_mesh(DVec3::new(0.5, 0.0, 0.0), DVec3::new(1.0, 0.75, 0.125), 3));
    m
}

fn same_geometry(a: &TriMesh, b: &TriMesh, tol: f64) {
    assert_eq!(a.faces.len(), b.faces.len());
    assert!((a.area() - b.area()).abs() < tol, "area {} vs {}", a.area(), b.area());
    assert!((a.signed_volume() - b.signed_volume()).abs() < tol);
    for p in a.parts() {
        assert!((a.part_submesh(p).area() - b.part_submesh(p).area()).abs() < tol, "part {p}");
    }
}

#[test]
fn round_trips_keep_geometry_and_parts() {
    let m = two_part_mesh();
    let dir = tempfile::tempdir().unwrap();
    for ext in ["obj", "ply", "glb"] {
        let path = dir.path().join(format!("m.{ext}"));
        write_mesh(&path, &m).unwrap();
        let r = read_mesh(&path).unwrap();
        same_geometry(&m, &r, 1e-6);
        assert_eq!(r.parts(), vec![0, 3], "{ext} keeps part labels");
    }
    let path = dir.path().join("m.stl");
    write_mesh(&path, &m).unwrap();
    let r = read_mesh(&path).unwrap();
    assert!((r.area() - m.area()).abs() < 1e-6);
    assert!((r.signed_volume() - m.signed_volume()).abs() < 1e-6);
}

#[test]
fn malformed_files_give_errors_naming_the_file() {
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("broken.obj");
    std::fs::write(&path, "v 0 0 0\nv 1 0 0\nf 1 2 9\n").unwrap();
    let e = read_mesh(&path).unwrap_err().to_string();
    assert!(e.contains("broken.obj"), "{e}");
    let path = dir.path().join("garbage.ply");
    std::fs::write(&path, "not a ply at all").unwrap();
    assert!(read_mesh(&path).unwrap_err().to_string().contains("garbage.ply"));
    let path = dir.path().join("x.glb");
    std::fs::write(&path, "glTF....").unwrap();
    assert!(read_mesh(&path).is_err());
    assert!(read_mesh(&dir.path().join("missing.obj")).unwrap_err().to_string().contains("missing.obj"));
    assert!(MeshFormat::from_path(Path::new("a.xyz")).is_err());
}
