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
        Hierarchy { coarse_resolution: coarse, lipschitz: Some(1.0), ..Default::default() },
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
    let shape = generate(category, seed)?;
    let name = shape_name(category, seed);
    let dir = out.join(&name);
    if dir.join("meta.json").exists() {
        return Ok(dir);
    }
    write_procedural(&shape, &name, &dir, resolution)?;
    Ok(dir)
}

/// The programs of `category` in a ShapeAssembly data folder (`<dir>/<category>/<id>.txt`,
/// split lists in `<dir>/splits/<category>/<split>.txt`): the ids of `split`,
/// less those in `exclude`, in a seeded order, the first `count` of them.
pub fn pick_structures(
    dir: &Path,
    category: &str,
    split: &str,
    exclude: &[String],
    count: usize,
    seed: u64,
) -> Result<Vec<PathBuf>, DataError> {
    use rand::seq::SliceRandom;
    use rand::SeedableRng;
    let list = dir.join("splits").join(category).join(format!("{split}.txt"));
    let text = std::fs::read_to_string(&list)
        .map_err(|e| DataError::Other(format!("cannot read the split list {}: {e}", list.display())))?;
    let mut ids: Vec<&str> =
        text.lines().map(str::trim).filter(|l| !l.is_empty() && !exclude.iter().any(|x| x == l)).collect();
    ids.sort_unstable();
    ids.dedup();
    ids.shuffle(&mut rand_chacha::ChaCha8Rng::seed_from_u64(seed));
    Ok(ids.into_iter().take(count).map(|id| dir.join(category).join(format!("{id}.txt"))).collect())
}

/// The most parts a shape from a structure may have: the models' default
/// `max_parts` (`neuform_model::ModelConfig`, which this crate cannot see);
/// a training folder with one larger shape is refused whole by `neuform train`.
pub const MAX_STRUCTURE_PARTS: usize = 16;

/// A shape from the ShapeAssembly program at `program`: executed, its boxes
/// named and filled ([`crate::procedural::structure`]), written under `out`
/// as `<category>-sa<id>` (kept when it exists). `seed` draws its geometry.
pub fn synth_structure(
    program: &Path,
    category: &str,
    seed: u64,
    style: crate::procedural::structure::StructureStyle,
    out: &Path,
    resolution: usize,
) -> Result<PathBuf, DataError> {
    use crate::procedural::structure::{from_structure, name_leaves};
    use rand::{RngExt, SeedableRng};
    let id = program.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let name = format!("{category}-sa{id}");
    let fail = |m: String| DataError::shape(&name, m);
    let dir = out.join(&name);
    if dir.join("meta.json").exists() {
        return Ok(dir);
    }
    let text = std::fs::read_to_string(program).map_err(|e| fail(format!("cannot read {}: {e}", program.display())))?;
    let leaves = crate::shapeassembly::Program::parse(&text)
        .and_then(|p| p.execute())
        .map_err(|e| fail(format!("{}: {e}", program.display())))?;
    let roles = name_leaves(category, &leaves).map_err(fail)?;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed ^ neuform_geometry::fnv1a(id.as_bytes()));
    let height = if category == "table" { rng.random_range(0.65..0.8) } else { rng.random_range(0.8..1.0) };
    let mut shape = from_structure(category, &leaves, &roles, height, rng.random(), style).map_err(fail)?;
    shape.seed = id.parse().unwrap_or(seed);
    if shape.parts.len() < crate::partnet::MIN_PARTS {
        return Err(fail(crate::partnet::too_few_parts(shape.parts.len())));
    }
    if shape.parts.len() > MAX_STRUCTURE_PARTS {
        return Err(fail(format!("{} parts, more than the models' {MAX_STRUCTURE_PARTS}", shape.parts.len())));
    }
    // Some programs are odd fits (a part floating beside the rest): a
    // training shape that falls apart would teach floating parts.
    let surface = labelled_surface(&shape, resolution);
    let pieces = surface.pieces(neuform_geometry::mesh::PIECE_MIN_AREA_SHARE);
    if pieces != 1 {
        return Err(fail(format!("the filled structure falls apart into {pieces} pieces")));
    }
    write_with_surface(&shape, &name, &dir, &surface, resolution)?;
    Ok(dir)
}

/// Writes a procedural shape (possibly edited) in PartNet's layout.
pub fn write_procedural(shape: &ProceduralShape, name: &str, dir: &Path, resolution: usize) -> Result<(), DataError> {
    write_with_surface(shape, name, dir, &labelled_surface(shape, resolution), resolution)
}

fn write_with_surface(
    shape: &ProceduralShape,
    name: &str,
    dir: &Path,
    surface: &TriMesh,
    resolution: usize,
) -> Result<(), DataError> {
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
