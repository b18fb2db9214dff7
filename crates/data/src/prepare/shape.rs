//! One shape's samples: its normalisation, oracle, watertight surface,
//! cuboids, part points and labelled query points.

use super::format::{
    normalisation, normaliser, PrepareOptions, PreparedShape, Queries, CUBOID_SHARE_GROWTH, MIN_CUBOID_SIDE,
};
use super::oracle::{MeshOracle, Oracle, ProceduralOracle};
use crate::partnet::PartShape;
use crate::procedural::ProceduralShape;
use crate::DataError;
use glam::DVec3;
use neuform_geometry::cuboid::Cuboid;
use neuform_geometry::distance::SurfaceDistance;
use neuform_geometry::fnv1a;
use neuform_geometry::marching::{extract_hierarchical, Grid, Hierarchy};
use neuform_geometry::mesh::TriMesh;
use neuform_geometry::obb::oriented_bounding_box;
use neuform_geometry::sampling::{sample_surface, standard_normal, uniform_in_box};
use neuform_geometry::winding::WindingNumber;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;

/// Prepares one shape (already read). Deterministic for a given seed.
pub fn prepare_shape(shape: &PartShape, options: &PrepareOptions) -> Result<PreparedShape, DataError> {
    let err = |m: String| DataError::shape(&shape.id, m);
    options.check().map_err(DataError::Other)?;
    let mut soup = shape.mesh();
    if soup.aabb().extent().max_element() <= 0.0 || !soup.aabb().extent().is_finite() {
        return Err(err("the shape has no extent".into()));
    }
    let (center, scale) = normalisation(&soup);
    let n = normaliser(center, scale);
    soup.map_vertices(|v| n.transform_point3(v));
    let n_parts = shape.parts.len();
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed ^ fnv1a(shape.id.as_bytes()));

    // The oracle and the watertight labelled surface.
    let normalised_proc: Option<ProceduralShape> = shape.procedural.as_ref().map(|p| p.mapped(n));
    let (oracle, surface): (Box<dyn Oracle>, TriMesh) = match &normalised_proc {
        Some(p) => {
            if p.parts.len() != n_parts {
                return Err(err(format!("procedural.json has {} parts but the tree has {n_parts}", p.parts.len())));
            }
            // The part meshes are the labelled pieces of the union's surface.
            let oracle: Box<dyn Oracle> = Box::new(ProceduralOracle { eval: p.evaluator() });
            (oracle, soup.clone())
        }
        None => {
            // PartNet soups are often double-sided or inconsistently wound:
            // orient them first, or the winding number means nothing.
            soup = neuform_geometry::orient::orient_outward(&soup, options.surface_resolution);
            let winding = WindingNumber::new(&soup);
            let soup_distance = SurfaceDistance::new(&soup).map_err(|e| err(e.to_string()))?;
            let field = |p: DVec3| {
                let d = soup_distance.unsigned_distance(p);
                if winding.winding_number(p) >= 0.5 {
                    -d
                } else {
                    d
                }
            };
            let res = options.surface_resolution;
            let grid = Grid::cube(1.0 + 2.0 / res as f64, res);
            let (mut surface, _) = extract_hierarchical(
                &field,
                grid,
                0.0,
                Hierarchy { coarse_resolution: (res / 8).max(8), lipschitz: Some(1.0), ..Default::default() },
            );
            if surface.faces.is_empty() {
                return Err(err("the winding number found no inside: the part soups enclose no volume".into()));
            }
            surface.face_parts = (0..surface.faces.len())
                .into_par_iter()
                .map(|f| {
                    let [a, b, c] = surface.triangle(f);
                    soup.face_parts[soup_distance.closest((a + b + c) / 3.0).face as usize]
                })
                .collect();
            let surface_distance = SurfaceDistance::new(&surface).map_err(|e| err(e.to_string()))?;
            let oracle: Box<dyn Oracle> = Box::new(MeshOracle {
                winding,
                soup: soup_distance,
                soup_labels: soup.face_parts.clone(),
                surface: surface_distance,
            });
            (oracle, surface)
        }
    };

    // Cuboids: minimum-volume boxes of each part's own mesh.
    let mut cuboids = Vec::with_capacity(n_parts);
    for (i, part) in shape.parts.iter().enumerate() {
        let pts: Vec<DVec3> = part.mesh.vertices.iter().map(|v| n.transform_point3(*v)).collect();
        let c = oriented_bounding_box(&pts)
            .ok_or_else(|| err(format!("part {i} ({}) has no points", part.name)))?
            .canonical();
        let flat_axes = (0..3).filter(|&k| c.size[k] < MIN_CUBOID_SIDE * 0.1).count();
        if flat_axes >= 2 || !c.size.is_finite() {
            return Err(err(format!(
                "part {i} ({}) has no volume: its box is {:.2e} x {:.2e} x {:.2e}",
                part.name, c.size.x, c.size.y, c.size.z
            )));
        }
        cuboids.push(Cuboid { size: c.size.max(DVec3::splat(MIN_CUBOID_SIDE)), ..c });
    }

    // Per-part points: half on the part's piece of the surface, half inside
    // the shape where the part is nearest, all in the cuboid's frame.
    let half = options.part_points / 2;
    let mut part_points = Vec::with_capacity(n_parts);
    for (i, cuboid) in cuboids.iter().enumerate() {
        let piece = surface.part_submesh(i as u32);
        // A part hidden inside others has no piece of the outer surface:
        // its own mesh stands in.
        let piece = if piece.area() > 0.0 {
            piece
        } else {
            let mut m = shape.parts[i].mesh.clone();
            m.map_vertices(|v| n.transform_point3(v));
            m
        };
        let surf = sample_surface(&piece, half, &mut rng);
        if surf.is_empty() {
            return Err(err(format!("part {i} ({}) has no surface area", shape.parts[i].name)));
        }
        let mut world: Vec<(DVec3, DVec3)> = surf.iter().map(|s| (s.point, s.normal)).collect();
        let volume = sample_part_volume(oracle.as_ref(), cuboid, i, options.part_points - half, &mut rng);
        world.extend(volume);
        // Thin parts may hold fewer volume points than asked: top up with
        // surface points so that every part has the same count.
        let mut k = 0;
        while world.len() < options.part_points {
            world.push(world[k]);
            k += 1;
        }
        part_points.push(
            world
                .iter()
                .map(|(p, g)| {
                    let l = cuboid.world_to_local(*p);
                    let gl = cuboid.world_dir_to_local(*g);
                    [l.x as f32, l.y as f32, l.z as f32, gl.x as f32, gl.y as f32, gl.z as f32]
                })
                .collect(),
        );
    }

    // Query points.
    let uniform_pts: Vec<DVec3> =
        (0..options.uniform_points).map(|_| uniform_in_box(DVec3::splat(-1.0), DVec3::splat(1.0), &mut rng)).collect();
    let near_pts = near_surface_points(&surface, &cuboids, options, &mut rng);
    let sdf = |p: DVec3| oracle.sdf(p);
    Ok(PreparedShape {
        id: shape.id.clone(),
        category: shape.category.clone(),
        source: if shape.procedural.is_some() { "procedural" } else { "partnet" }.into(),
        part_names: shape.parts.iter().map(|p| p.name.clone()).collect(),
        center: center.to_array(),
        scale,
        cuboids,
        part_points,
        uniform: label_queries(&uniform_pts, &sdf),
        near: label_queries(&near_pts, &sdf),
        surface,
        edited_from: None,
    })
}

/// `options.near_points` points near `surface`: a share `near_cuboid_share`
/// uniform inside the `cuboids` (each grown by [`CUBOID_SHARE_GROWTH`] of
/// its size on every side), equally over them; the others surface samples
/// moved by Gaussian offsets, the k-th of standard deviation
/// `near_sigmas[k % len]`, of which a share `near_part_share` (of all) is
/// split equally over the parts' pieces of the surface (`face_parts`) and
/// the rest spread by area. With no cuboid share the draws are those of
/// the options before it, so earlier samples stay up to date.
pub(crate) fn near_surface_points(
    surface: &TriMesh,
    cuboids: &[Cuboid],
    options: &PrepareOptions,
    rng: &mut ChaCha8Rng,
) -> Vec<DVec3> {
    let count = options.near_points;
    let per_cuboids =
        if cuboids.is_empty() { 0 } else { ((count as f64 * options.near_cuboid_share).round() as usize).min(count) };
    let per_parts = ((count as f64 * options.near_part_share).round() as usize).min(count - per_cuboids);
    let parts = surface.face_parts.iter().max().map_or(0, |&m| m as usize + 1);
    let pieces: Vec<TriMesh> = if per_parts > 0 {
        (0..parts as u32).map(|i| surface.part_submesh(i)).filter(|m| m.area() > 0.0).collect()
    } else {
        Vec::new()
    };
    let on_surface = count - per_cuboids;
    let mut points = Vec::with_capacity(count);
    for (j, piece) in pieces.iter().enumerate() {
        let k = equal_share(per_parts, pieces.len(), j);
        points.extend(sample_surface(piece, k, rng).into_iter().map(|s| s.point));
    }
    points.extend(sample_surface(surface, on_surface - points.len(), rng).into_iter().map(|s| s.point));
    let sigmas = &options.near_sigmas;
    let mut near: Vec<DVec3> = points
        .into_iter()
        .enumerate()
        .map(|(k, p)| {
            p + DVec3::new(standard_normal(rng), standard_normal(rng), standard_normal(rng)) * sigmas[k % sigmas.len()]
        })
        .collect();
    for (j, cuboid) in cuboids.iter().enumerate() {
        let k = equal_share(per_cuboids, cuboids.len(), j);
        let grown = cuboid.size * (0.5 + CUBOID_SHARE_GROWTH);
        near.extend((0..k).map(|_| cuboid.local_to_world(uniform_in_box(-grown, grown, rng))));
    }
    near
}

/// The `j`-th of `n` near-equal shares of `total` (the first `total % n`
/// one more), which sum to `total`.
pub(super) fn equal_share(total: usize, n: usize, j: usize) -> usize {
    total / n + usize::from(j < total % n)
}

/// Query points with their signed distance and occupancy from `sdf`.
pub(crate) fn label_queries(pts: &[DVec3], sdf: &(dyn Fn(DVec3) -> f64 + Sync)) -> Queries {
    let d: Vec<f64> = pts.par_iter().with_min_len(256).map(|p| sdf(*p)).collect();
    Queries {
        points: pts.iter().map(|p| [p.x as f32, p.y as f32, p.z as f32]).collect(),
        occupancy: d.iter().map(|&d| (d < 0.0) as u8).collect(),
        sdf: d.iter().map(|&d| d as f32).collect(),
    }
}

/// Up to `count` points inside the shape, in the part's (slightly grown)
/// cuboid, where that part is the nearest; with their SDF gradients.
fn sample_part_volume(
    oracle: &dyn Oracle,
    cuboid: &Cuboid,
    part: usize,
    count: usize,
    rng: &mut ChaCha8Rng,
) -> Vec<(DVec3, DVec3)> {
    let grown = cuboid.size * 0.55;
    let mut out = Vec::with_capacity(count);
    let batch = (count * 2).max(256);
    for _round in 0..20 {
        let candidates: Vec<DVec3> =
            (0..batch).map(|_| cuboid.local_to_world(uniform_in_box(-grown, grown, rng))).collect();
        let kept: Vec<(DVec3, DVec3)> = candidates
            .par_iter()
            .with_min_len(64)
            .filter_map(|&p| (oracle.sdf(p) < 0.0 && oracle.nearest_part(p) == part).then(|| (p, oracle.gradient(p))))
            .collect();
        out.extend(kept);
        if out.len() >= count {
            out.truncate(count);
            break;
        }
    }
    out
}
