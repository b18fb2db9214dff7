//! GLB and glTF (gltf to read, nodes placed by their transforms; written
//! by hand, one mesh per part).

use super::common::{format_err, io_err, labelled, push_named, NamedPart};
use crate::{mesh::TriMesh, Result};
use glam::DVec3;
use std::path::Path;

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
