//! OBJ (tobj): `o`/`g` groups are parts.

use super::common::{faces_by_part, format_err, labelled, push_named, NamedPart};
use crate::{mesh::TriMesh, Result};
use glam::DVec3;
use std::path::Path;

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
