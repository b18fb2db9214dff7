//! Mesh files: OBJ, PLY, STL and GLB, read and written with part labels
//! where the format can carry them (OBJ groups `part_N`, a PLY face property
//! `part`, one GLB mesh per part named `part_N`; STL has none).
//!
//! Writes are atomic ([`crate::write_atomic`]).

use crate::{mesh::TriMesh, write_atomic, GeometryError, Result};
use glam::DVec3;
use std::path::Path;

/// A mesh file format, chosen by file extension.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum MeshFormat {
    Obj,
    Ply,
    Stl,
    Glb,
}

impl MeshFormat {
    pub fn from_path(path: &Path) -> Result<Self> {
        let ext = path.extension().and_then(|e| e.to_str()).unwrap_or("").to_ascii_lowercase();
        match ext.as_str() {
            "obj" => Ok(Self::Obj),
            "ply" => Ok(Self::Ply),
            "stl" => Ok(Self::Stl),
            "glb" => Ok(Self::Glb),
            _ => Err(format_err(path, format!("unknown mesh extension {ext:?} (expected obj, ply, stl or glb)"))),
        }
    }
}

fn format_err(path: &Path, message: impl Into<String>) -> GeometryError {
    GeometryError::Format { path: path.display().to_string(), message: message.into() }
}

fn io_err(path: &Path, source: std::io::Error) -> GeometryError {
    GeometryError::Io { path: path.display().to_string(), source }
}

/// Reads a mesh; the format follows the extension. The result is validated
/// (indices in range, finite coordinates).
pub fn read_mesh(path: &Path) -> Result<TriMesh> {
    let bytes = std::fs::read(path).map_err(|e| io_err(path, e))?;
    let mesh = match MeshFormat::from_path(path)? {
        MeshFormat::Obj => obj_from_bytes(&bytes, path)?,
        MeshFormat::Ply => ply_from_bytes(&bytes, path)?,
        MeshFormat::Stl => stl_from_bytes(&bytes, path)?,
        MeshFormat::Glb => glb_from_bytes(&bytes, path)?,
    };
    mesh.validate(&path.display().to_string())?;
    Ok(mesh)
}

/// Writes a mesh atomically; the format follows the extension.
pub fn write_mesh(path: &Path, mesh: &TriMesh) -> Result<()> {
    let bytes = mesh_to_bytes(mesh, MeshFormat::from_path(path)?);
    write_atomic(path, &bytes)
}

pub fn mesh_to_bytes(mesh: &TriMesh, format: MeshFormat) -> Vec<u8> {
    match format {
        MeshFormat::Obj => obj_to_bytes(mesh),
        MeshFormat::Ply => ply_to_bytes(mesh),
        MeshFormat::Stl => stl_to_bytes(mesh),
        MeshFormat::Glb => glb_to_bytes(mesh),
    }
}

/// Faces grouped by part, in increasing part order.
fn faces_by_part(mesh: &TriMesh) -> Vec<(u32, Vec<usize>)> {
    let mut groups: std::collections::BTreeMap<u32, Vec<usize>> = Default::default();
    for (f, &p) in mesh.face_parts.iter().enumerate() {
        groups.entry(p).or_default().push(f);
    }
    groups.into_iter().collect()
}

/// Parses `part_N` (the group/mesh names this module writes).
fn part_from_name(name: &str) -> Option<u32> {
    name.strip_prefix("part_")?.parse().ok()
}

// ---------------------------------------------------------------- OBJ

/// Reads an OBJ (polygons are triangulated). Each `o`/`g` group becomes a
/// part: labelled `N` when named `part_N`, otherwise by order of appearance.
pub fn obj_from_bytes(bytes: &[u8], path: &Path) -> Result<TriMesh> {
    let options = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    let mut reader = std::io::BufReader::new(bytes);
    let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| Err(tobj::LoadError::OpenFileFailed))
        .map_err(|e| format_err(path, format!("malformed OBJ: {e}")))?;
    let mut mesh = TriMesh::default();
    for (k, model) in models.iter().enumerate() {
        let m = &model.mesh;
        if m.positions.len() % 3 != 0 || m.indices.len() % 3 != 0 {
            return Err(format_err(path, "malformed OBJ: incomplete vertex or face"));
        }
        let part = part_from_name(&model.name).unwrap_or(k as u32);
        let vertices = m.positions.chunks(3).map(|c| DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64)).collect();
        let faces = m.indices.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
        mesh.append(&TriMesh::new(vertices, faces, part));
    }
    Ok(mesh)
}

pub fn obj_to_bytes(mesh: &TriMesh) -> Vec<u8> {
    use std::fmt::Write;
    let mut s = String::with_capacity(mesh.vertices.len() * 40 + mesh.faces.len() * 30);
    s.push_str("# written by neuform\n");
    for v in &mesh.vertices {
        let _ = writeln!(s, "v {} {} {}", v.x as f32, v.y as f32, v.z as f32);
    }
    for (part, faces) in faces_by_part(mesh) {
        let _ = writeln!(s, "g part_{part}");
        for f in faces {
            let [a, b, c] = mesh.faces[f];
            let _ = writeln!(s, "f {} {} {}", a + 1, b + 1, c + 1);
        }
    }
    s.into_bytes()
}

// ---------------------------------------------------------------- PLY

pub fn ply_from_bytes(bytes: &[u8], path: &Path) -> Result<TriMesh> {
    use ply_rs_bw::{parser::Parser, ply::DefaultElement, ply::Property};
    let mut reader = std::io::BufReader::new(bytes);
    let ply = Parser::<DefaultElement>::new()
        .read_ply(&mut reader)
        .map_err(|e| format_err(path, format!("malformed PLY: {e}")))?;
    let scalar = |p: Option<&Property>| p.map(prop_f64).filter(|v| !v.is_nan());
    let mut mesh = TriMesh::default();
    for v in ply.payload.get("vertex").map(Vec::as_slice).unwrap_or(&[]) {
        let c = ["x", "y", "z"].map(|k| scalar(v.get(k)));
        match c {
            [Some(x), Some(y), Some(z)] => mesh.vertices.push(DVec3::new(x, y, z)),
            _ => return Err(format_err(path, "malformed PLY: a vertex lacks x, y or z")),
        }
    }
    for f in ply.payload.get("face").map(Vec::as_slice).unwrap_or(&[]) {
        let idx = f
            .get("vertex_indices")
            .or_else(|| f.get("vertex_index"))
            .and_then(|p| p.to_u32_list())
            .ok_or_else(|| format_err(path, "malformed PLY: a face lacks vertex_indices"))?;
        let part = f.get("part").map(prop_f64).unwrap_or(0.0) as u32;
        // Fan-triangulate polygons.
        for k in 1..idx.len().saturating_sub(1) {
            mesh.faces.push([idx[0], idx[k], idx[k + 1]]);
            mesh.face_parts.push(part);
        }
    }
    Ok(mesh)
}

fn prop_f64(p: &ply_rs_bw::ply::Property) -> f64 {
    use ply_rs_bw::ply::Property::*;
    match p {
        Char(v) => *v as f64,
        UChar(v) => *v as f64,
        Short(v) => *v as f64,
        UShort(v) => *v as f64,
        Int(v) => *v as f64,
        UInt(v) => *v as f64,
        Float(v) => *v as f64,
        Double(v) => *v,
        _ => f64::NAN,
    }
}

/// Binary little-endian PLY with double coordinates and a `part` face property.
pub fn ply_to_bytes(mesh: &TriMesh) -> Vec<u8> {
    use ply_rs_bw::ply::{
        Addable, DefaultElement, ElementDef, Encoding, Ply, Property, PropertyDef, PropertyType, ScalarType,
    };
    let mut ply = Ply::<DefaultElement>::new();
    ply.header.encoding = Encoding::BinaryLittleEndian;
    ply.header.comments.push("written by neuform; face property `part` is the part label".into());
    let mut ve = ElementDef::new("vertex".into());
    for k in ["x", "y", "z"] {
        ve.properties.add(PropertyDef::new(k.into(), PropertyType::Scalar(ScalarType::Double)));
    }
    ply.header.elements.add(ve);
    let mut fe = ElementDef::new("face".into());
    fe.properties
        .add(PropertyDef::new("vertex_indices".into(), PropertyType::List(ScalarType::UChar, ScalarType::UInt)));
    fe.properties.add(PropertyDef::new("part".into(), PropertyType::Scalar(ScalarType::UInt)));
    ply.header.elements.add(fe);
    let vertices = mesh
        .vertices
        .iter()
        .map(|v| {
            let mut e = DefaultElement::new();
            e.insert("x".into(), Property::Double(v.x));
            e.insert("y".into(), Property::Double(v.y));
            e.insert("z".into(), Property::Double(v.z));
            e
        })
        .collect();
    ply.payload.insert("vertex".into(), vertices);
    let faces = mesh
        .faces
        .iter()
        .zip(&mesh.face_parts)
        .map(|(f, &p)| {
            let mut e = DefaultElement::new();
            e.insert("vertex_indices".into(), Property::ListUInt(f.to_vec()));
            e.insert("part".into(), Property::UInt(p));
            e
        })
        .collect();
    ply.payload.insert("face".into(), faces);
    let mut buf = Vec::new();
    ply_rs_bw::writer::Writer::new().write_ply(&mut buf, &mut ply).expect("writing PLY to memory cannot fail");
    buf
}

// ---------------------------------------------------------------- STL

pub fn stl_from_bytes(bytes: &[u8], path: &Path) -> Result<TriMesh> {
    let mut cursor = std::io::Cursor::new(bytes);
    let stl = stl_io::read_stl(&mut cursor).map_err(|e| format_err(path, format!("malformed STL: {e}")))?;
    let vertices = stl.vertices.iter().map(|v| DVec3::new(v[0] as f64, v[1] as f64, v[2] as f64)).collect();
    let faces = stl.faces.iter().map(|t| t.vertices.map(|i| i as u32)).collect();
    Ok(TriMesh::new(vertices, faces, 0))
}

pub fn stl_to_bytes(mesh: &TriMesh) -> Vec<u8> {
    let tris: Vec<stl_io::Triangle> = (0..mesh.faces.len())
        .map(|f| {
            let t = mesh.triangle(f);
            let n = mesh.face_area_normal(f).normalize_or_zero();
            let v = |p: DVec3| stl_io::Vertex::new([p.x as f32, p.y as f32, p.z as f32]);
            stl_io::Triangle {
                normal: stl_io::Normal::new([n.x as f32, n.y as f32, n.z as f32]),
                vertices: [v(t[0]), v(t[1]), v(t[2])],
            }
        })
        .collect();
    let mut buf = Vec::new();
    stl_io::write_stl(&mut buf, tris.iter()).expect("writing STL to memory cannot fail");
    buf
}

// ---------------------------------------------------------------- GLB

/// Reads every triangle primitive of every mesh of a binary glTF. A mesh
/// named `part_N` gives label `N`; others are labelled by order.
pub fn glb_from_bytes(bytes: &[u8], path: &Path) -> Result<TriMesh> {
    let gltf = gltf::Gltf::from_slice(bytes).map_err(|e| format_err(path, format!("malformed GLB: {e}")))?;
    let blob = gltf.blob.as_deref();
    let mut mesh = TriMesh::default();
    for (k, m) in gltf.meshes().enumerate() {
        let part = m.name().and_then(part_from_name).unwrap_or(k as u32);
        for prim in m.primitives() {
            if prim.mode() != gltf::mesh::Mode::Triangles {
                continue;
            }
            let reader = prim.reader(|b| match b.source() {
                gltf::buffer::Source::Bin => blob,
                gltf::buffer::Source::Uri(_) => None,
            });
            let positions: Vec<DVec3> = reader
                .read_positions()
                .ok_or_else(|| format_err(path, "malformed GLB: a primitive has no readable positions"))?
                .map(|p| DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64))
                .collect();
            let indices: Vec<u32> = match reader.read_indices() {
                Some(i) => i.into_u32().collect(),
                None => (0..positions.len() as u32).collect(),
            };
            if !indices.len().is_multiple_of(3) {
                return Err(format_err(path, "malformed GLB: index count is not a multiple of 3"));
            }
            let faces = indices.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
            mesh.append(&TriMesh::new(positions, faces, part));
        }
    }
    Ok(mesh)
}

/// Writes a binary glTF 2.0 with one mesh (and node) per part, named
/// `part_N`, so that viewers can hide parts and the labels round-trip.
/// Written by hand: the container is two chunks, and the `gltf` crate reads
/// but does not write.
pub fn glb_to_bytes(mesh: &TriMesh) -> Vec<u8> {
    use serde_json::json;
    let mut bin: Vec<u8> = Vec::new();
    let mut accessors = Vec::new();
    let mut views = Vec::new();
    let mut meshes = Vec::new();
    let mut nodes = Vec::new();
    for part in mesh.parts() {
        let sub = mesh.part_submesh(part);
        let aabb = sub.aabb();
        let pos_offset = bin.len();
        for v in &sub.vertices {
            for c in [v.x, v.y, v.z] {
                bin.extend_from_slice(&(c as f32).to_le_bytes());
            }
        }
        let idx_offset = bin.len();
        for f in &sub.faces {
            for i in f {
                bin.extend_from_slice(&i.to_le_bytes());
            }
        }
        let n_views = views.len();
        views.push(
            json!({"buffer": 0, "byteOffset": pos_offset, "byteLength": idx_offset - pos_offset, "target": 34962}),
        );
        views.push(
            json!({"buffer": 0, "byteOffset": idx_offset, "byteLength": bin.len() - idx_offset, "target": 34963}),
        );
        let n_acc = accessors.len();
        let f32s = |v: DVec3| [v.x as f32, v.y as f32, v.z as f32];
        accessors
            .push(json!({"bufferView": n_views, "componentType": 5126, "count": sub.vertices.len(), "type": "VEC3",
            "min": f32s(aabb.min), "max": f32s(aabb.max)}));
        accessors.push(
            json!({"bufferView": n_views + 1, "componentType": 5125, "count": sub.faces.len() * 3, "type": "SCALAR"}),
        );
        nodes.push(json!({"mesh": meshes.len(), "name": format!("part_{part}")}));
        meshes.push(json!({"name": format!("part_{part}"), "primitives": [{"attributes": {"POSITION": n_acc}, "indices": n_acc + 1, "mode": 4}]}));
    }
    let node_ids: Vec<usize> = (0..nodes.len()).collect();
    let doc = json!({
        "asset": {"version": "2.0", "generator": "neuform"},
        "scene": 0,
        "scenes": [{"nodes": node_ids}],
        "nodes": nodes,
        "meshes": meshes,
        "accessors": accessors,
        "bufferViews": views,
        "buffers": [{"byteLength": bin.len()}],
    });
    let mut json_bytes = serde_json::to_vec(&doc).expect("JSON of plain values");
    while !json_bytes.len().is_multiple_of(4) {
        json_bytes.push(b' ');
    }
    while !bin.len().is_multiple_of(4) {
        bin.push(0);
    }
    let total = 12 + 8 + json_bytes.len() + 8 + bin.len();
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json_bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json_bytes);
    out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
    out.extend_from_slice(b"BIN\0");
    out.extend_from_slice(&bin);
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mesh::tests::box_mesh;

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
}
