//! Mesh files: OBJ, PLY, STL and GLB, read and written with part labels
//! where the format can carry them (OBJ groups `part_N`, a PLY face property
//! `part`, one GLB mesh per part named `part_N`; STL has none).
//!
//! Writes are atomic ([`crate::write_atomic`]).
//!
//! [`read_parts`] reads a part-segmented mesh the way a designer made it, as
//! named parts: OBJ objects or groups, glTF nodes (with their transforms),
//! PLY `part` labels; `neuform data import` builds on it.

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

// ---------------------------------------------------------------- named parts

/// A part of a mesh file as its author named it: an OBJ object or group, a
/// glTF node (or its mesh), a PLY `part` label (`part_N`), a whole STL file.
#[derive(Clone, Debug)]
pub struct NamedPart {
    pub name: String,
    /// Every face labelled 0.
    pub mesh: TriMesh,
}

/// Adds `mesh` to the part named `name`, or as a new part.
fn push_named(parts: &mut Vec<NamedPart>, name: &str, mesh: TriMesh) {
    match parts.iter_mut().find(|p| p.name == name) {
        Some(p) => p.mesh.append(&mesh),
        None => parts.push(NamedPart { name: name.to_string(), mesh }),
    }
}

/// Named parts as one mesh: a part named `part_N` is labelled `N`, others by
/// their order (the labels this module writes round-trip).
fn labelled(parts: Vec<NamedPart>) -> TriMesh {
    let mut mesh = TriMesh::default();
    for (k, p) in parts.into_iter().enumerate() {
        let label = part_from_name(&p.name).unwrap_or(k as u32);
        mesh.append(&TriMesh::new(p.mesh.vertices, p.mesh.faces, label));
    }
    mesh
}

/// A labelled mesh as named parts `part_N`, in increasing label order.
fn split_by_label(mesh: &TriMesh) -> Vec<NamedPart> {
    mesh.parts()
        .into_iter()
        .map(|p| {
            let sub = mesh.part_submesh(p);
            NamedPart { name: format!("part_{p}"), mesh: TriMesh::new(sub.vertices, sub.faces, 0) }
        })
        .collect()
}

/// The extensions [`read_parts`] reads.
pub const PART_EXTENSIONS: [&str; 5] = ["obj", "ply", "stl", "glb", "gltf"];

/// Reads a mesh file as the parts its author made (see [`NamedPart`]):
/// OBJ, GLB, glTF (`.gltf`, its buffers embedded or in files beside it),
/// PLY or STL. Every part is validated (indices, finite coordinates),
/// errors naming the file and the part.
pub fn read_parts(path: &Path) -> Result<Vec<NamedPart>> {
    let bytes = std::fs::read(path).map_err(|e| io_err(path, e))?;
    let is_gltf = path.extension().is_some_and(|e| e.eq_ignore_ascii_case("gltf"));
    let parts = if is_gltf {
        gltf_parts(&bytes, path, path.parent())?
    } else {
        match MeshFormat::from_path(path)? {
            MeshFormat::Obj => obj_parts(&bytes, path)?,
            MeshFormat::Glb => gltf_parts(&bytes, path, None)?,
            MeshFormat::Ply => {
                // Checked before it is split: the split follows the face indices.
                let mesh = ply_from_bytes(&bytes, path)?;
                mesh.validate(&path.display().to_string())?;
                split_by_label(&mesh)
            }
            MeshFormat::Stl => {
                let name = path.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
                vec![NamedPart { name, mesh: stl_from_bytes(&bytes, path)? }]
            }
        }
    };
    for p in &parts {
        p.mesh.validate(&format!("{} (part {:?})", path.display(), p.name))?;
    }
    Ok(parts)
}

// ---------------------------------------------------------------- OBJ

/// Reads an OBJ (polygons are triangulated). Each `o`/`g` group becomes a
/// part: labelled `N` when named `part_N`, otherwise by order of appearance.
pub fn obj_from_bytes(bytes: &[u8], path: &Path) -> Result<TriMesh> {
    Ok(labelled(obj_parts(bytes, path)?))
}

/// An OBJ's `o`/`g` groups as named parts, in order of first appearance;
/// groups of one name are one part (tobj also splits a group where its
/// material changes). Polygons are triangulated.
pub fn obj_parts(bytes: &[u8], path: &Path) -> Result<Vec<NamedPart>> {
    let options = tobj::LoadOptions { triangulate: true, single_index: true, ..Default::default() };
    let mut reader = std::io::BufReader::new(bytes);
    let (models, _) = tobj::load_obj_buf(&mut reader, &options, |_| Err(tobj::LoadError::OpenFileFailed))
        .map_err(|e| format_err(path, format!("malformed OBJ: {e}")))?;
    let mut parts = Vec::new();
    for model in &models {
        let m = &model.mesh;
        if m.positions.len() % 3 != 0 || m.indices.len() % 3 != 0 {
            return Err(format_err(path, "malformed OBJ: incomplete vertex or face"));
        }
        let vertices = m.positions.chunks(3).map(|c| DVec3::new(c[0] as f64, c[1] as f64, c[2] as f64)).collect();
        let faces = m.indices.chunks(3).map(|c| [c[0], c[1], c[2]]).collect();
        push_named(&mut parts, &model.name, TriMesh::new(vertices, faces, 0));
    }
    Ok(parts)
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

/// Reads the triangles of a binary glTF: its nodes' meshes, placed by the
/// nodes' transforms. A part named `part_N` gives label `N`; others are
/// labelled by order.
pub fn glb_from_bytes(bytes: &[u8], path: &Path) -> Result<TriMesh> {
    Ok(labelled(gltf_parts(bytes, path, None)?))
}

/// A glTF's (binary or JSON) parts: one per node with a mesh, in the
/// default scene (or the first; a file without scenes gives its meshes as
/// they are), placed by the product of the node's and its ancestors'
/// transforms, named by the node (else its mesh, else `part_K`); nodes of
/// one name are one part. Buffers come from the GLB's binary chunk, `data:`
/// URIs, or, where `base` is given, files beside it. Non-triangle
/// primitives (lines, points) are skipped.
pub fn gltf_parts(bytes: &[u8], path: &Path, base: Option<&Path>) -> Result<Vec<NamedPart>> {
    // The gltf crate checks a document's structure but panics on some
    // inconsistent ones (found by `method/tests/fuzz.rs`): the types are
    // checked below, and any panic left is an error, not a dead process.
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| read_gltf_parts(bytes, path, base)))
        .unwrap_or_else(|_| Err(format_err(path, "malformed glTF: its accessors do not match their data")))
}

fn read_gltf_parts(bytes: &[u8], path: &Path, base: Option<&Path>) -> Result<Vec<NamedPart>> {
    use gltf::accessor::{DataType, Dimensions};
    let gltf = gltf::Gltf::from_slice(bytes).map_err(|e| format_err(path, format!("malformed glTF: {e}")))?;
    let mut buffers = Vec::new();
    for b in gltf.buffers() {
        let data = match b.source() {
            gltf::buffer::Source::Bin => gltf.blob.clone().unwrap_or_default(),
            gltf::buffer::Source::Uri(uri) => buffer_from_uri(uri, path, base)?,
        };
        if data.len() < b.length() {
            return Err(format_err(
                path,
                format!("buffer {} holds {} of its {} bytes", b.index(), data.len(), b.length()),
            ));
        }
        buffers.push(data);
    }
    let mut parts = Vec::new();
    let mut add = |mesh: gltf::Mesh, name: String, transform: glam::DMat4| -> Result<()> {
        let flip = transform.determinant() < 0.0;
        let mut part = TriMesh::default();
        for prim in mesh.primitives() {
            if prim.mode() != gltf::mesh::Mode::Triangles {
                continue;
            }
            let bad = |what: &str| format_err(path, format!("malformed glTF: part {name:?}: {what}"));
            match prim.get(&gltf::Semantic::Positions) {
                Some(a) if a.data_type() == DataType::F32 && a.dimensions() == Dimensions::Vec3 => {}
                Some(_) => return Err(bad("positions that are not float VEC3")),
                None => return Err(bad("a primitive without positions")),
            }
            if let Some(a) = prim.indices() {
                if !matches!(a.data_type(), DataType::U8 | DataType::U16 | DataType::U32)
                    || a.dimensions() != Dimensions::Scalar
                {
                    return Err(bad("indices that are not unsigned integer scalars"));
                }
            }
            let reader = prim.reader(|b| buffers.get(b.index()).map(Vec::as_slice));
            let positions: Vec<DVec3> = reader
                .read_positions()
                .ok_or_else(|| format_err(path, format!("malformed glTF: part {name:?} has no readable positions")))?
                .map(|p| transform.transform_point3(DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64)))
                .collect();
            let indices: Vec<u32> = match reader.read_indices() {
                Some(i) => i.into_u32().collect(),
                None => (0..positions.len() as u32).collect(),
            };
            if !indices.len().is_multiple_of(3) {
                return Err(format_err(
                    path,
                    format!("malformed glTF: part {name:?}: index count is not a multiple of 3"),
                ));
            }
            // A mirroring transform turns the triangles inside out; keep them outward.
            let faces = indices.chunks(3).map(|c| if flip { [c[0], c[2], c[1]] } else { [c[0], c[1], c[2]] }).collect();
            part.append(&TriMesh::new(positions, faces, 0));
        }
        if !part.faces.is_empty() {
            push_named(&mut parts, &name, part);
        }
        Ok(())
    };
    match gltf.default_scene().or_else(|| gltf.scenes().next()) {
        Some(scene) => {
            let mut stack: Vec<(gltf::Node, glam::DMat4, usize)> =
                scene.nodes().map(|n| (n, glam::DMat4::IDENTITY, 0)).collect();
            let mut unnamed = 0;
            while let Some((node, parent, depth)) = stack.pop() {
                // glTF forbids cycles; a hostile file could still have one.
                if depth > 64 {
                    return Err(format_err(path, "malformed glTF: nodes nested more than 64 deep"));
                }
                let local = glam::Mat4::from_cols_array_2d(&node.transform().matrix()).as_dmat4();
                let world = parent * local;
                if let Some(mesh) = node.mesh() {
                    let name = match node.name().or(mesh.name()) {
                        Some(n) => n.to_string(),
                        None => {
                            unnamed += 1;
                            format!("part_{}", unnamed - 1)
                        }
                    };
                    add(mesh, name, world)?;
                }
                // Reversed so that the stack visits children in order.
                let children: Vec<_> = node.children().collect();
                stack.extend(children.into_iter().rev().map(|c| (c, world, depth + 1)));
            }
        }
        None => {
            for (k, mesh) in gltf.meshes().enumerate() {
                let name = mesh.name().map(str::to_string).unwrap_or_else(|| format!("part_{k}"));
                add(mesh, name, glam::DMat4::IDENTITY)?;
            }
        }
    }
    Ok(parts)
}

/// The bytes of a glTF buffer named by URI: a base64 `data:` URI, or a file
/// beside the glTF (`base`), URL-escaped spaces undone.
fn buffer_from_uri(uri: &str, path: &Path, base: Option<&Path>) -> Result<Vec<u8>> {
    use base64::Engine;
    if let Some(rest) = uri.strip_prefix("data:") {
        let (_, data) =
            rest.split_once(";base64,").ok_or_else(|| format_err(path, "a data: URI buffer that is not base64"))?;
        return base64::engine::general_purpose::STANDARD
            .decode(data)
            .map_err(|e| format_err(path, format!("a data: URI buffer that is not valid base64: {e}")));
    }
    let base = base.ok_or_else(|| format_err(path, format!("a GLB with an external buffer {uri:?}: embed it")))?;
    let file = base.join(uri.replace("%20", " "));
    std::fs::read(&file).map_err(|e| io_err(&file, e))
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
    glb_container(&doc, Some(bin))
}

/// The GLB container: a glTF document and its binary chunk (if any), each
/// padded to four bytes.
pub fn glb_container(doc: &serde_json::Value, bin: Option<Vec<u8>>) -> Vec<u8> {
    let mut json_bytes = serde_json::to_vec(doc).expect("JSON of plain values");
    while !json_bytes.len().is_multiple_of(4) {
        json_bytes.push(b' ');
    }
    let bin = bin.map(|mut b| {
        while !b.len().is_multiple_of(4) {
            b.push(0);
        }
        b
    });
    let total = 12 + 8 + json_bytes.len() + bin.as_ref().map_or(0, |b| 8 + b.len());
    let mut out = Vec::with_capacity(total);
    out.extend_from_slice(b"glTF");
    out.extend_from_slice(&2u32.to_le_bytes());
    out.extend_from_slice(&(total as u32).to_le_bytes());
    out.extend_from_slice(&(json_bytes.len() as u32).to_le_bytes());
    out.extend_from_slice(b"JSON");
    out.extend_from_slice(&json_bytes);
    if let Some(bin) = bin {
        out.extend_from_slice(&(bin.len() as u32).to_le_bytes());
        out.extend_from_slice(b"BIN\0");
        out.extend_from_slice(&bin);
    }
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
