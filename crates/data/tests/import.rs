//! `neuform data import` end to end: part-segmented OBJ, glTF/GLB and PLY
//! files and a folder of one mesh per part, made here, become PartNet-layout
//! shape folders that read back with their parts, names and geometry; bad
//! files get errors naming the file and the part.

use glam::DVec3;
use neuform_data::import::{import_shape, read_import, ImportOptions};
use neuform_data::partnet::read_shape;
use neuform_data::prepare::{prepare_shape, PrepareOptions};
use neuform_geometry::io::{glb_container, obj_to_bytes, ply_to_bytes, write_mesh};
use neuform_geometry::mesh::TriMesh;
use std::path::Path;

/// A chair of boxes, y up, front +z: (name, min, max).
fn chair_boxes() -> Vec<(&'static str, DVec3, DVec3)> {
    let mut b = vec![
        ("Seat", DVec3::new(-0.25, 0.40, -0.25), DVec3::new(0.25, 0.45, 0.25)),
        ("BackRest", DVec3::new(-0.25, 0.45, -0.25), DVec3::new(0.25, 0.95, -0.20)),
    ];
    for (k, (x, z)) in [(-0.2, -0.2), (0.2, -0.2), (-0.2, 0.2), (0.2, 0.2)].into_iter().enumerate() {
        let name = ["Leg.001", "Leg.002", "Leg.003", "Leg.004"][k];
        b.push((name, DVec3::new(x - 0.03, 0.0, z - 0.03), DVec3::new(x + 0.03, 0.40, z + 0.03)));
    }
    b
}

fn boxes_obj(boxes: &[(&str, DVec3, DVec3)], map: impl Fn(DVec3) -> DVec3) -> String {
    let mut s = String::from("# a chair of boxes\n");
    let mut base = 1;
    for (name, lo, hi) in boxes {
        let m = TriMesh::axis_aligned_box(*lo, *hi, 0);
        s += &format!("o {name}\n");
        for v in &m.vertices {
            let v = map(*v);
            s += &format!("v {} {} {}\n", v.x, v.y, v.z);
        }
        for f in &m.faces {
            s += &format!("f {} {} {}\n", f[0] + base, f[1] + base, f[2] + base);
        }
        base += m.vertices.len() as u32;
    }
    s
}

fn expected_names(shape: &neuform_data::partnet::PartShape) -> Vec<&str> {
    shape.parts.iter().map(|p| p.name.as_str()).collect()
}

#[test]
fn an_obj_with_objects_imports_with_partnet_names_and_its_geometry() {
    let dir = tempfile::tempdir().unwrap();
    let src = dir.path().join("my chair.obj");
    // Authored z up, facing -y (Blender's frame): the import turns it into PartNet's.
    std::fs::write(&src, boxes_obj(&chair_boxes(), |v| DVec3::new(v.x, -v.z, v.y))).unwrap();
    let mut options = ImportOptions::new("chair");
    options.up = "+z".parse().unwrap();
    options.front = "-y".parse().unwrap();
    let out = dir.path().join("mine");
    let report = import_shape(&src, &out, &options).unwrap();
    assert_eq!((report.parts[1].source.as_str(), report.parts[1].name.as_str()), ("BackRest", "chair_back"));
    let shape = read_shape(&out).unwrap();
    assert_eq!(shape.category, "chair");
    assert_eq!(shape.id, "mine");
    let mut names = expected_names(&shape);
    names.sort();
    assert_eq!(names, ["chair_back", "chair_seat", "leg", "leg", "leg", "leg"]);
    // Back in PartNet's frame: the seat's box, the back behind it (-z) and above.
    let seat = shape.parts.iter().find(|p| p.name == "chair_seat").unwrap().mesh.aabb();
    assert!((seat.min - DVec3::new(-0.25, 0.40, -0.25)).length() < 1e-6, "{:?}", seat.min);
    let back = shape.parts.iter().find(|p| p.name == "chair_back").unwrap().mesh.aabb();
    assert!(back.max.z < -0.19 && back.max.y > 0.9, "{back:?}");
    let total: f64 = shape.parts.iter().map(|p| p.mesh.area()).sum();
    let want: f64 = chair_boxes().iter().map(|(_, lo, hi)| TriMesh::axis_aligned_box(*lo, *hi, 0).area()).sum();
    assert!((total - want).abs() < 1e-6);
    assert!(out.join("import.json").is_file());
    // The folder exists now: a second import refuses rather than overwrite.
    assert!(import_shape(&src, &out, &options).unwrap_err().to_string().contains("exists"));
}

/// One unit cube mesh placed by named nodes, as a modeller exports
/// instances: a parent node that moves everything up by 1, legs as
/// children with translations and scales, one leg mirrored (negative scale).
fn chair_gltf(buffer_uri: Option<String>) -> (serde_json::Value, Vec<u8>) {
    let cube = TriMesh::axis_aligned_box(DVec3::splat(-0.5), DVec3::splat(0.5), 0);
    let mut bin = Vec::new();
    for v in &cube.vertices {
        for c in [v.x, v.y, v.z] {
            bin.extend((c as f32).to_le_bytes());
        }
    }
    let index_offset = bin.len();
    for f in &cube.faces {
        for i in f {
            bin.extend((*i as u16).to_le_bytes());
        }
    }
    let node = |name: &str, t: [f64; 3], s: [f64; 3]| serde_json::json!({"name": name, "mesh": 0, "translation": t, "scale": s});
    let mut buffer = serde_json::json!({"byteLength": bin.len()});
    if let Some(uri) = buffer_uri {
        buffer["uri"] = uri.into();
    }
    let doc = serde_json::json!({
        "asset": {"version": "2.0"},
        "scene": 0,
        "scenes": [{"nodes": [0]}],
        "nodes": [
            {"name": "chair", "translation": [0.0, 1.0, 0.0], "children": [1, 2, 3, 4, 5, 6]},
            node("seat", [0.0, 0.425, 0.0], [0.5, 0.05, 0.5]),
            node("back", [0.0, 0.7, -0.225], [0.5, 0.5, 0.05]),
            node("leg_front_left", [-0.2, 0.2, 0.2], [0.06, 0.4, 0.06]),
            node("leg_front_right", [0.2, 0.2, 0.2], [-0.06, 0.4, 0.06]),
            node("leg_back_left", [-0.2, 0.2, -0.2], [0.06, 0.4, 0.06]),
            node("leg_back_right", [0.2, 0.2, -0.2], [0.06, 0.4, 0.06]),
        ],
        "meshes": [{"name": "Cube", "primitives": [{"attributes": {"POSITION": 0}, "indices": 1}]}],
        "accessors": [
            {"bufferView": 0, "componentType": 5126, "count": 8, "type": "VEC3", "min": [-0.5, -0.5, -0.5], "max": [0.5, 0.5, 0.5]},
            {"bufferView": 1, "componentType": 5123, "count": 36, "type": "SCALAR"},
        ],
        "bufferViews": [
            {"buffer": 0, "byteOffset": 0, "byteLength": index_offset},
            {"buffer": 0, "byteOffset": index_offset, "byteLength": bin.len() - index_offset},
        ],
        "buffers": [buffer],
    });
    (doc, bin)
}

fn check_gltf_chair(out: &Path) {
    let shape = read_shape(out).unwrap();
    let mut names = expected_names(&shape);
    names.sort();
    assert_eq!(names, ["chair_back", "chair_seat", "leg", "leg", "leg", "leg"]);
    // Placed by the node transforms (the parent lifts all by 1).
    let seat = shape.parts.iter().find(|p| p.name == "chair_seat").unwrap().mesh.aabb();
    assert!((seat.min - DVec3::new(-0.25, 1.40, -0.25)).length() < 1e-6, "{:?}", seat.min);
    // The mirrored leg keeps its triangles facing out.
    for p in &shape.parts {
        assert!(p.mesh.signed_volume() > 0.0, "part {} is inside out", p.name);
    }
}

#[test]
fn a_glb_and_a_gltf_with_named_nodes_import_with_their_transforms() {
    use base64::Engine;
    let dir = tempfile::tempdir().unwrap();
    let (doc, bin) = chair_gltf(None);
    std::fs::write(dir.path().join("chair.glb"), glb_container(&doc, Some(bin.clone()))).unwrap();
    import_shape(&dir.path().join("chair.glb"), &dir.path().join("from-glb"), &ImportOptions::new("chair")).unwrap();
    check_gltf_chair(&dir.path().join("from-glb"));

    let data_uri =
        format!("data:application/octet-stream;base64,{}", base64::engine::general_purpose::STANDARD.encode(&bin));
    let (doc, _) = chair_gltf(Some(data_uri));
    std::fs::write(dir.path().join("embedded.gltf"), serde_json::to_vec(&doc).unwrap()).unwrap();
    import_shape(&dir.path().join("embedded.gltf"), &dir.path().join("from-gltf"), &ImportOptions::new("chair"))
        .unwrap();
    check_gltf_chair(&dir.path().join("from-gltf"));

    let (doc, _) = chair_gltf(Some("chair.bin".into()));
    std::fs::write(dir.path().join("chair.bin"), &bin).unwrap();
    std::fs::write(dir.path().join("separate.gltf"), serde_json::to_vec(&doc).unwrap()).unwrap();
    import_shape(&dir.path().join("separate.gltf"), &dir.path().join("from-bin"), &ImportOptions::new("chair"))
        .unwrap();
    check_gltf_chair(&dir.path().join("from-bin"));
    // A GLB naming an outside file is refused, not followed.
    let (doc, _) = chair_gltf(Some("../chair.bin".into()));
    std::fs::write(dir.path().join("outside.glb"), glb_container(&doc, None)).unwrap();
    let e = import_shape(&dir.path().join("outside.glb"), &dir.path().join("x"), &ImportOptions::new("chair"))
        .unwrap_err()
        .to_string();
    assert!(e.contains("outside.glb") && e.contains("external buffer"), "{e}");
}

#[test]
fn a_ply_with_part_labels_and_a_folder_of_parts_import() {
    let dir = tempfile::tempdir().unwrap();
    let mut labelled = TriMesh::default();
    let mut folder_parts = Vec::new();
    for (k, (name, lo, hi)) in chair_boxes().into_iter().enumerate() {
        labelled.append(&TriMesh::axis_aligned_box(lo, hi, k as u32));
        folder_parts.push((name, TriMesh::axis_aligned_box(lo, hi, 0)));
    }
    std::fs::write(dir.path().join("labels.ply"), ply_to_bytes(&labelled)).unwrap();
    let report =
        import_shape(&dir.path().join("labels.ply"), &dir.path().join("ply"), &ImportOptions::new("chair")).unwrap();
    // A PLY has labels, not names: they are kept as they are.
    assert_eq!(
        report.parts.iter().map(|p| p.name.as_str()).collect::<Vec<_>>(),
        ["part_0", "part_1", "part_2", "part_3", "part_4", "part_5"]
    );
    assert_eq!(read_shape(&dir.path().join("ply")).unwrap().parts.len(), 6);

    let parts_dir = dir.path().join("parts");
    std::fs::create_dir(&parts_dir).unwrap();
    for (k, (name, mesh)) in folder_parts.iter().enumerate() {
        let ext = ["obj", "ply", "stl", "glb", "obj", "ply"][k];
        write_mesh(&parts_dir.join(format!("{name}.{ext}")), mesh).unwrap();
    }
    std::fs::write(parts_dir.join("notes.txt"), "not a mesh").unwrap();
    import_shape(&parts_dir, &dir.path().join("folder"), &ImportOptions::new("chair")).unwrap();
    let shape = read_shape(&dir.path().join("folder")).unwrap();
    let mut names = expected_names(&shape);
    names.sort();
    assert_eq!(names, ["chair_back", "chair_seat", "leg", "leg", "leg", "leg"]);
}

#[test]
fn bad_imports_get_errors_naming_the_file_and_the_part() {
    let dir = tempfile::tempdir().unwrap();
    let options = ImportOptions::new("chair");
    let err = |name: &str, text: &str| {
        let path = dir.path().join(name);
        std::fs::write(&path, text).unwrap();
        let e = read_import(&path, &options).unwrap_err().to_string();
        assert!(e.contains(name), "{e}");
        e
    };
    assert!(err("empty.obj", "# nothing\n").contains("no parts"));
    let one = boxes_obj(&chair_boxes()[..1], |v| v);
    assert!(err("one.obj", &one).contains("one part (\"Seat\")"));
    // Three points on a line, numbered after the two boxes' 16 vertices.
    let flat = format!("{}o Flat\nv 0 0 0\nv 1 0 0\nv 2 0 0\nf 17 18 19\n", boxes_obj(&chair_boxes()[..2], |v| v));
    assert!(err("flat.obj", &flat).contains("part \"Flat\" has no area"));
    let nan = boxes_obj(&chair_boxes()[..2], |v| v).replacen("v -0.25 0.4 -0.25", "v nan 0.4 -0.25", 1);
    assert!(nan.contains("nan"));
    let e = err("nan.obj", &nan);
    assert!(e.contains("Seat") && e.contains("not finite"), "{e}");
    assert!(err("garbage.glb", "not a glb").contains("malformed"));

    // Too many parts: refused with the count, or the smallest merged into their neighbours.
    let mut many: Vec<(String, DVec3, DVec3)> = Vec::new();
    for k in 0..18 {
        let x = k as f64 * 0.2;
        let size = match k {
            0 => DVec3::new(0.01, 0.05, 0.05),
            1 => DVec3::new(0.02, 0.05, 0.05),
            _ => DVec3::splat(0.1),
        };
        many.push((format!("block {k}"), DVec3::new(x, 0.0, 0.0), DVec3::new(x, 0.0, 0.0) + size));
    }
    let many_ref: Vec<(&str, DVec3, DVec3)> = many.iter().map(|(n, a, b)| (n.as_str(), *a, *b)).collect();
    let e = err("many.obj", &boxes_obj(&many_ref, |v| v));
    assert!(e.contains("18 parts, more than the model's 16"), "{e}");
    let merging = ImportOptions { merge_smallest: true, ..options.clone() };
    let (parts, report) = read_import(&dir.path().join("many.obj"), &merging).unwrap();
    assert_eq!(parts.len(), 16);
    // Block 0 goes into its neighbour block 1, which is then still the smallest and goes into block 2.
    let merged: Vec<(&str, &str)> = report.merged.iter().map(|m| (m.part.as_str(), m.into.as_str())).collect();
    assert_eq!(merged, [("block 0", "block 1"), ("block 1", "block 2")]);
}

#[test]
fn a_double_sided_soup_imports_and_prepares_with_inside_and_outside() {
    let dir = tempfile::tempdir().unwrap();
    let mut s = String::new();
    // Every box face twice, once each way round, as some exporters write thin shells.
    let mut doubled = TriMesh::default();
    for (k, (_, lo, hi)) in chair_boxes().into_iter().enumerate() {
        let b = TriMesh::axis_aligned_box(lo, hi, k as u32);
        let mut r = b.clone();
        r.faces.iter_mut().for_each(|f| f.swap(1, 2));
        doubled.append(&b);
        doubled.append(&r);
    }
    s.push_str(&String::from_utf8(obj_to_bytes(&doubled)).unwrap());
    let names = ["seat", "back", "leg_1", "leg_2", "leg_3", "leg_4"];
    for (k, n) in names.iter().enumerate() {
        s = s.replace(&format!("g part_{k}\n"), &format!("g {n}\n"));
    }
    std::fs::write(dir.path().join("soup.obj"), s).unwrap();
    import_shape(&dir.path().join("soup.obj"), &dir.path().join("soup"), &ImportOptions::new("chair")).unwrap();
    let shape = read_shape(&dir.path().join("soup")).unwrap();
    let options = PrepareOptions {
        part_points: 200,
        uniform_points: 2000,
        near_points: 2000,
        surface_resolution: 48,
        ..Default::default()
    };
    let p = prepare_shape(&shape, &options).unwrap();
    assert_eq!(p.cuboids.len(), 6);
    let inside = p.near.occupancy.iter().filter(|&&o| o == 1).count() as f64 / p.near.occupancy.len() as f64;
    assert!((0.2..0.8).contains(&inside), "near-surface queries inside: {inside}");
}
