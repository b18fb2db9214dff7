//! What the formats share: errors naming the file, faces grouped by part,
//! `part_N` names, and parts as their author named them.

use crate::{mesh::TriMesh, GeometryError};
use std::path::Path;

pub(super) fn format_err(path: &Path, message: impl Into<String>) -> GeometryError {
    GeometryError::Format { path: path.display().to_string(), message: message.into() }
}

pub(super) fn io_err(path: &Path, source: std::io::Error) -> GeometryError {
    GeometryError::Io { path: path.display().to_string(), source }
}

/// Faces grouped by part, in increasing part order.
pub(super) fn faces_by_part(mesh: &TriMesh) -> Vec<(u32, Vec<usize>)> {
    let mut groups: std::collections::BTreeMap<u32, Vec<usize>> = Default::default();
    for (f, &p) in mesh.face_parts.iter().enumerate() {
        groups.entry(p).or_default().push(f);
    }
    groups.into_iter().collect()
}

/// Parses `part_N` (the group/mesh names this module writes).
pub(super) fn part_from_name(name: &str) -> Option<u32> {
    name.strip_prefix("part_")?.parse().ok()
}

/// A part of a mesh file as its author named it: an OBJ object or group, a
/// glTF node (or its mesh), a PLY `part` label (`part_N`), a whole STL file.
#[derive(Clone, Debug)]
pub struct NamedPart {
    pub name: String,
    /// Every face labelled 0.
    pub mesh: TriMesh,
}

/// Adds `mesh` to the part named `name`, or as a new part.
pub(super) fn push_named(parts: &mut Vec<NamedPart>, name: &str, mesh: TriMesh) {
    match parts.iter_mut().find(|p| p.name == name) {
        Some(p) => p.mesh.append(&mesh),
        None => parts.push(NamedPart { name: name.to_string(), mesh }),
    }
}

/// Named parts as one mesh: a part named `part_N` is labelled `N`, others by
/// their order (the labels this module writes round-trip).
pub(super) fn labelled(parts: Vec<NamedPart>) -> TriMesh {
    let mut mesh = TriMesh::default();
    for (k, p) in parts.into_iter().enumerate() {
        let label = part_from_name(&p.name).unwrap_or(k as u32);
        mesh.append(&TriMesh::new(p.mesh.vertices, p.mesh.faces, label));
    }
    mesh
}

/// A labelled mesh as named parts `part_N`, in increasing label order.
pub(super) fn split_by_label(mesh: &TriMesh) -> Vec<NamedPart> {
    mesh.parts()
        .into_iter()
        .map(|p| {
            let sub = mesh.part_submesh(p);
            NamedPart { name: format!("part_{p}"), mesh: TriMesh::new(sub.vertices, sub.faces, 0) }
        })
        .collect()
}
