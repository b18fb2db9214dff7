//! Edited training configurations: edit-supervised training of the
//! generalizable network.
//!
//! NeuForm asks the generalizable network to re-form the joints of a part
//! set it has never seen: the part features `g_i` frozen from the original
//! shape, the cuboids those of the edit (paper, "Editing"). Trained only on
//! unedited shapes, it never sees frozen features disagree with their
//! cuboids. The generator gives the exact ground truth of any edit, so an
//! edited configuration is a training sample like any other: the
//! *original* shape's part points (in their original cuboids' frames, as
//! NeuForm keeps them), the *edited* cuboids, and query points labelled by
//! the exact SDF of the edited shape (each part moved by the affine map of
//! its cuboid, the smooth union re-formed; see
//! [`ProceduralShape::with_part_maps`]).
//!
//! Which edits to draw is the caller's ([`EditSampler`]): the method crate
//! owns what an edit is.
//!
//! [`ProceduralShape::with_part_maps`]: crate::procedural::ProceduralShape::with_part_maps

use crate::partnet::PartShape;
use crate::prepare::{label_queries, near_surface_points, normaliser, PrepareOptions, PreparedShape};
use crate::procedural::ProceduralShape;
use crate::DataError;
use glam::{DAffine3, DVec3};
use neuform_geometry::cuboid::Cuboid;
use neuform_geometry::fnv1a;
use neuform_geometry::mesh::{Aabb, TriMesh};
use neuform_geometry::sampling::uniform_in_box;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;

/// An edited configuration of a shape: its new cuboids, and a description
/// of the edit (an edit file's text, saved beside the samples as
/// `edit.toml`).
#[derive(Clone, Debug)]
pub struct EditedConfiguration {
    pub cuboids: Vec<Cuboid>,
    pub description: String,
}

/// Draws an edited configuration of a prepared shape from a seed, or none
/// when no edit applies to it.
pub type EditSampler = dyn Fn(&PreparedShape, u64) -> Option<EditedConfiguration> + Sync;

/// The folder name of a shape's `k`-th edited configuration.
pub fn variant_id(id: &str, k: usize) -> String {
    format!("{id}.edit-{k}")
}

/// The content hash of the `k`-th edited configuration of a shape whose
/// own hash is `hash`: it changes whenever the shape or the options do.
pub fn variant_hash(hash: u64, k: usize) -> u64 {
    let mut bytes = hash.to_le_bytes().to_vec();
    bytes.extend_from_slice(b"edit");
    bytes.extend_from_slice(&(k as u64).to_le_bytes());
    fnv1a(&bytes)
}

/// The seed of the `k`-th edited configuration of shape `id`.
pub fn variant_seed(seed: u64, id: &str, k: usize) -> u64 {
    variant_hash(seed ^ fnv1a(id.as_bytes()), k)
}

/// The exact edited shape in the normalised frame of `prepared`: part `i`
/// of the generator's `procedural` shape (in its own frame) moved by
/// `maps[i]`, a normalised-frame map such as [`Cuboid::affine_to`] from the
/// part's cuboid to its edited one gives. Detail moves with its part; the
/// smooth union re-forms the joints.
pub fn edited_shape(procedural: &ProceduralShape, prepared: &PreparedShape, maps: &[DAffine3]) -> ProceduralShape {
    let n = normaliser(DVec3::from_array(prepared.center), prepared.scale);
    let inv = n.inverse();
    let world: Vec<(usize, DAffine3)> = maps.iter().enumerate().map(|(i, m)| (i, inv * *m * n)).collect();
    procedural.with_part_maps(&world).mapped(n)
}

/// The training sample of `shape` (a procedural shape, prepared as
/// `original`) in the configuration `edited`: the original's part points,
/// the edited cuboids, and query points labelled by the exact edited SDF.
///
/// Uniform queries fill the box that holds both the normalised cube and the
/// edited shape (a stretched leg may leave the cube); near-surface queries
/// are drawn about the original's surface with each face carried by its
/// part's map, which lies within the joints' blend radius of the edited
/// surface (only the sampling density depends on it, not the labels). That
/// carried surface is also what `surface.ply` holds.
pub fn prepare_edited(
    shape: &PartShape,
    original: &PreparedShape,
    edited: &[Cuboid],
    k: usize,
    options: &PrepareOptions,
) -> Result<PreparedShape, DataError> {
    let err = |m: String| DataError::shape(&original.id, m);
    let procedural = shape
        .procedural
        .as_ref()
        .ok_or_else(|| err("only procedural shapes have the exact ground truth of an edit".into()))?;
    if edited.len() != original.cuboids.len() {
        return Err(err(format!("{} edited cuboids for {} parts", edited.len(), original.cuboids.len())));
    }
    if let Some(i) = edited.iter().position(|c| !(c.center.is_finite() && c.size.min_element() > 0.0)) {
        return Err(err(format!("edited cuboid {i} is degenerate: {:?}", edited[i])));
    }
    let maps: Vec<DAffine3> = original.cuboids.iter().zip(edited).map(|(a, b)| a.affine_to(b)).collect();
    let truth = edited_shape(procedural, original, &maps);
    let eval = truth.evaluator();
    let sdf = |p: DVec3| eval.sdf(p);
    let mut rng = ChaCha8Rng::seed_from_u64(variant_seed(options.seed, &original.id, k) ^ 0x5eed);

    let surface = carried_surface(&original.surface, &maps);
    let cube = Aabb { min: DVec3::splat(-1.0), max: DVec3::splat(1.0) };
    let b = truth.bounds().union(cube);
    let (lo, hi) = (b.min - DVec3::splat(0.05), b.max + DVec3::splat(0.05));
    let uniform: Vec<DVec3> = (0..options.uniform_points).map(|_| uniform_in_box(lo, hi, &mut rng)).collect();
    let near = near_surface_points(&surface, edited, options, &mut rng);
    Ok(PreparedShape {
        id: variant_id(&original.id, k),
        cuboids: edited.to_vec(),
        uniform: label_queries(&uniform, &sdf),
        near: label_queries(&near, &sdf),
        surface,
        edited_from: Some(original.id.clone()),
        ..original.clone()
    })
}

/// `surface` with every face moved by the map of its part (faces of a part
/// without a map stay).
fn carried_surface(surface: &TriMesh, maps: &[DAffine3]) -> TriMesh {
    let mut out = TriMesh::default();
    for (f, &part) in surface.face_parts.iter().enumerate() {
        let m = maps.get(part as usize).copied().unwrap_or(DAffine3::IDENTITY);
        let base = out.vertices.len() as u32;
        out.vertices.extend(surface.triangle(f).map(|v| m.transform_point3(v)));
        out.faces.push([base, base + 1, base + 2]);
        out.face_parts.push(part);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::partnet::read_shape;
    use crate::prepare::{load, prepare_all, prepare_shape, EditedVariants};
    use crate::synth::synth_shape;

    fn small() -> PrepareOptions {
        PrepareOptions { part_points: 300, uniform_points: 2000, near_points: 2000, ..Default::default() }
    }

    /// The legs (every part named "leg") stretched 1.6x downwards about
    /// their tops, as a sampler would give it.
    fn longer_legs(p: &PreparedShape) -> Vec<Cuboid> {
        p.cuboids
            .iter()
            .zip(&p.part_names)
            .map(|(c, name)| {
                if name != "leg" {
                    return *c;
                }
                let top = c.corners().iter().map(|v| v.y).fold(f64::NEG_INFINITY, f64::max);
                let mut out = c.scaled_local(DVec3::new(1.0, 1.6, 1.0));
                out.center.y = top - (top - c.center.y) * 1.6;
                out
            })
            .collect()
    }

    #[test]
    fn an_edited_sample_is_labelled_by_the_generators_edited_sdf() {
        let tmp = tempfile::tempdir().unwrap();
        // A chair with plain legs (their cuboids' axes are the world's).
        let (dir, shape, original) = (0..20)
            .find_map(|seed| {
                let dir = synth_shape("chair", seed, tmp.path(), 48).unwrap();
                let shape = read_shape(&dir).unwrap();
                let p = prepare_shape(&shape, &small()).unwrap();
                let plain = p.part_names.iter().zip(&p.cuboids).any(|(n, c)| n == "leg" && c.rotation.y_axis.y > 0.999);
                plain.then_some((dir, shape, p))
            })
            .unwrap();
        let edited = longer_legs(&original);
        let v = prepare_edited(&shape, &original, &edited, 0, &small()).unwrap();
        assert_eq!(v.edited_from.as_deref(), Some(original.id.as_str()));
        assert_eq!(v.id, format!("{}.edit-0", original.id));
        assert_eq!(v.cuboids, edited);
        assert_eq!(v.part_points, original.part_points, "the frozen part features' inputs are the original's");

        // The generator's edited shape, made independently: each leg moved in
        // the generator's own (unnormalised) frame, then normalised.
        let proc = shape.procedural.as_ref().unwrap();
        let n = normaliser(DVec3::from_array(original.center), original.scale);
        let world: Vec<(usize, DAffine3)> = original
            .cuboids
            .iter()
            .zip(&edited)
            .enumerate()
            .map(|(i, (a, b))| (i, n.inverse() * a.affine_to(b) * n))
            .collect();
        let expected = proc.with_part_maps(&world).mapped(n);
        let e = expected.evaluator();
        let (mut inside, mut differs) = (0, 0);
        let before = proc.mapped(n);
        let b = before.evaluator();
        for q in [&v.uniform, &v.near] {
            for ((x, d), o) in q.points.iter().zip(&q.sdf).zip(&q.occupancy) {
                let x = DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64);
                let exact = e.sdf(x);
                assert!((exact - *d as f64).abs() < 1e-5, "sdf {d} vs the generator's {exact} at {x}");
                assert_eq!(*o == 1, *d < 0.0);
                inside += *o as usize;
                differs += ((b.sdf(x) < 0.0) != (*o == 1)) as usize;
            }
        }
        assert!(inside > 200, "near-surface queries reach inside the edited shape ({inside})");
        assert!(differs > 20, "the edit changed the occupancy of some queries ({differs})");
        // The stretched legs reach below the original's floor, and queries go there.
        let floor = original.surface.aabb().min.y;
        let new_floor = edited.iter().map(|c| c.center.y - c.size.y / 2.0).fold(f64::INFINITY, f64::min);
        assert!(new_floor < floor - 0.1);
        assert!(v
            .uniform
            .points
            .iter()
            .zip(&v.uniform.occupancy)
            .any(|(p, &o)| o == 1 && (p[1] as f64) < floor - 0.05));

        // Through prepare_all: the variant beside its original, cached by hash,
        // loaded back with where it came from.
        let out = tmp.path().join("prepared");
        let sampler = |p: &PreparedShape, _seed: u64| {
            Some(EditedConfiguration { cuboids: longer_legs(p), description: "legs 1.6x".into() })
        };
        let variants = EditedVariants { per_shape: 2, sample: &sampler };
        let s = prepare_all(std::slice::from_ref(&dir), &out, &small(), Some(&variants), &|| ()).unwrap();
        assert_eq!((s.prepared.len(), s.edited), (1, 2));
        let loaded = load(&out.join(variant_id(&original.id, 1))).unwrap();
        assert_eq!(loaded.edited_from.as_deref(), Some(original.id.as_str()));
        assert_eq!(load(&out.join(&original.id)).unwrap().edited_from, None);
        let text = std::fs::read_to_string(out.join(variant_id(&original.id, 0)).join("edit.toml")).unwrap();
        assert_eq!(text, "legs 1.6x");
        let s = prepare_all(std::slice::from_ref(&dir), &out, &small(), Some(&variants), &|| ()).unwrap();
        assert_eq!((s.prepared.len(), s.cached, s.edited), (0, 1, 0));
    }
}
