//! Mesh files: OBJ, PLY, STL and GLB, read and written with part labels
//! where the format can carry them (OBJ groups `part_N`, a PLY face property
//! `part`, one GLB mesh per part named `part_N`; STL has none).
//!
//! Writes are atomic ([`crate::write_atomic`]).
//!
//! [`read_parts`] reads a part-segmented mesh the way a designer made it, as
//! named parts: OBJ objects or groups, glTF nodes (with their transforms),
//! PLY `part` labels; `neuform data import` builds on it.

mod common;
mod gltf;
mod obj;
mod ply;
mod stl;
#[cfg(test)]
mod tests;

pub use common::NamedPart;
pub use gltf::{glb_container, glb_from_bytes, glb_to_bytes, gltf_parts};
pub use obj::{obj_from_bytes, obj_parts, obj_to_bytes};
pub use ply::{ply_from_bytes, ply_to_bytes};
pub use stl::{stl_from_bytes, stl_to_bytes};

use crate::{mesh::TriMesh, write_atomic, Result};
use common::{format_err, io_err, split_by_label};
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
