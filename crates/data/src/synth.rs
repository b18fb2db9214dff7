//! Procedural shapes written out in PartNet's layout.

use crate::partnet::{write_shape, Meta, PartToWrite};
use crate::procedural::{generate, ProceduralShape};
use crate::DataError;
use glam::DVec3;
use neuform_geometry::marching::{extract_hierarchical, Grid, Hierarchy};
use neuform_geometry::mesh::{Aabb, TriMesh};
use rayon::prelude::*;
use std::path::{Path, PathBuf};

/// The watertight surface of a procedural shape (marching cubes of its
/// exact SDF, `resolution` cells along its longest side), each face
/// labelled with the part nearest to it: PartNet parts are the pieces of
/// the surface, and so are ours.
pub fn labelled_surface(shape: &ProceduralShape, resolution: usize) -> TriMesh {
    let b = shape.bounds();
    let center = b.center();
    let half = b.extent().max_element() * 0.5 + 4.0 * shape.blend + 0.02;
    let grid = Grid { bounds: Aabb { min: center - DVec3::splat(half), max: center + DVec3::splat(half) }, resolution };
    let eval = shape.evaluator();
    let field = |p: DVec3| eval.sdf(p);
    let coarse = (resolution / 8).max(8);
    let (mut mesh, _) = extract_hierarchical(
        &field,
        grid,
        0.0,
        Hierarchy { coarse_resolution: coarse, dilation: 1, lipschitz: Some(1.0) },
    );
    mesh.face_parts = (0..mesh.faces.len())
        .into_par_iter()
        .map(|f| {
            let [a, b, c] = mesh.triangle(f);
            eval.sdf_and_nearest((a + b + c) / 3.0).1 as u32
        })
        .collect();
    mesh
}

/// The folder name of a procedural shape.
pub fn shape_name(category: &str, seed: u64) -> String {
    format!("{category}-{seed:06}")
}

/// Generates `category` shape `seed` and writes it under `out`, returning
/// its folder. An existing folder is kept (the shape is named by its seed).
pub fn synth_shape(category: &str, seed: u64, out: &Path, resolution: usize) -> Result<PathBuf, DataError> {
    let shape = generate(category, seed).map_err(DataError::Other)?;
    let name = shape_name(category, seed);
    let dir = out.join(&name);
    if dir.join("meta.json").exists() {
        return Ok(dir);
    }
    write_procedural(&shape, &name, &dir, resolution)?;
    Ok(dir)
}

/// Writes a procedural shape (possibly edited) in PartNet's layout.
pub fn write_procedural(shape: &ProceduralShape, name: &str, dir: &Path, resolution: usize) -> Result<(), DataError> {
    let surface = labelled_surface(shape, resolution);
    let meshes: Vec<TriMesh> = (0..shape.parts.len() as u32).map(|p| surface.part_submesh(p)).collect();
    if let Some(i) = meshes.iter().position(|m| m.faces.is_empty()) {
        return Err(DataError::shape(
            name,
            format!("part {i} ({}) has no surface of its own at resolution {resolution}", shape.parts[i].name()),
        ));
    }
    let parts: Vec<PartToWrite> =
        shape.parts.iter().zip(&meshes).map(|(p, m)| PartToWrite { hierarchy: &p.hierarchy, mesh: m }).collect();
    let meta =
        Meta { anno_id: name.to_string(), model_id: format!("procedural-{name}"), model_cat: shape.category.clone() };
    let params = serde_json::to_vec_pretty(shape).expect("plain JSON");
    write_shape(dir, &meta, &parts, &[("procedural.json", params)])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::partnet::read_shape;

    #[test]
    fn synthesized_shapes_read_back_with_their_parts() {
        let tmp = tempfile::tempdir().unwrap();
        for cat in crate::procedural::CATEGORIES {
            let dir = synth_shape(cat, 2, tmp.path(), 64).unwrap();
            let read = read_shape(&dir).unwrap();
            let gen = generate(cat, 2).unwrap();
            assert_eq!(read.parts.len(), gen.parts.len(), "{cat}: one PartNet part per generator part");
            assert!(read.procedural.as_ref() == Some(&gen), "{cat}: generator parameters round-trip exactly");
            for (p, g) in read.parts.iter().zip(&gen.parts) {
                assert_eq!(p.name, g.hierarchy[if g.hierarchy[0].ends_with("_base") && cat != "lamp" { 2 } else { 0 }]);
            }
            // The union of the part pieces is the closed surface.
            let vol = read.mesh().signed_volume();
            assert!(vol > 0.0, "{cat}: volume {vol}");
        }
    }
}
