//! Meshes and pictures of results: extraction with the hierarchical
//! marching cubes, part labels by nearest cuboid, the three formats, side
//! by side comparison sheets, and pictures of the blending field.

use crate::compose::{Composition, Variant};
use glam::DVec3;
use image::{Rgb, RgbImage};
use neuform_geometry::marching::{extract_hierarchical, BatchField, ExtractionStats, Grid, Hierarchy};
use neuform_geometry::mesh::Aabb;
use neuform_geometry::render::{heat_color, render_view_in, sheet, Scene, View};
use neuform_geometry::{Cuboid, TriMesh};
use std::path::Path;

/// The normalised cube's half side, with a margin: where a shape's meshes are extracted.
pub const NORMALISED_EXTENT: f64 = 1.05;

/// Half the side of the origin-centred cube that holds `c` with a margin
/// (infinite for a cuboid with a non-finite corner).
pub fn cuboid_reach(c: &Cuboid) -> f64 {
    let corners = c.corners();
    // `f64::max` would pass over a NaN.
    if corners.iter().any(|p| !p.is_finite()) {
        return f64::INFINITY;
    }
    corners.iter().map(|p| p.abs().max_element() + 0.05).fold(0.0, f64::max)
}

/// Half the side of the cube a part set's meshes are extracted in: the
/// normalised cube, grown to hold every cuboid ([`Composition::extent`]).
pub fn extraction_extent<'c>(cuboids: impl IntoIterator<Item = &'c Cuboid>) -> f64 {
    cuboids.into_iter().map(cuboid_reach).fold(NORMALISED_EXTENT, f64::max)
}

/// How far from the centre an edit may take a part (2.5 times the
/// normalised cube's half side): the extraction grid grows with the reach
/// ([`extract`]), and without a bound one request (a move of 1e12, a scale
/// of 1000) asked for more memory than exists, which aborts a process no
/// `catch_unwind` can save. At the Studio's largest resolution (256) the
/// grid is then at most 640 cells a side, 160 at its coarse level.
pub const MAX_EXTENT: f64 = 2.5 * NORMALISED_EXTENT;

/// How steep the networks' logits are taken to be near a surface, per unit
/// of length: a cell is refined when a corner's logit lies within this
/// times the cell's diagonal of 0, as if the logit were a distance with
/// that Lipschitz bound (it has none, so the value is measured, not
/// proven: with it the coarse-to-fine mesh of an overfitted chair whose
/// thin leg tips the coarse level missed equals the dense extraction's;
/// the figures are in `BENCHMARKS.md`, "Measurements behind the decisions").
pub const LOGIT_SLOPE: f64 = 60.0;

/// The surface of a field (negative inside) in the origin-centred cube of
/// half side `extent` ([`NORMALISED_EXTENT`], or [`Composition::extent`]),
/// evaluated coarse-to-fine from a grid of a quarter of the cells (see
/// [`LOGIT_SLOPE`]). `resolution` is cells across the normalised cube: a
/// larger extent gets more cells (rounded up to a multiple of 4), so that
/// stretching a part out of the cube keeps the cell size and the detail of
/// the rest of the shape.
pub fn extract(field: &dyn BatchField, extent: f64, resolution: usize) -> (TriMesh, ExtractionStats) {
    extract_with(field, extent, resolution, Some(LOGIT_SLOPE))
}

/// [`extract`] without the logit test: only cells whose corners change
/// sign are refined, and the surface is followed from them on the finest
/// grid, so only pieces that touch no coarse cell's sign change (a thin
/// part on its own) can be missed. For interactive previews, where it is
/// about 1.5x faster at 48^3 (the slope test refines nearly every cell
/// near the shape when the coarse cells are large; `neuform bench --which
/// extraction`).
pub fn extract_preview(field: &dyn BatchField, extent: f64, resolution: usize) -> (TriMesh, ExtractionStats) {
    extract_with(field, extent, resolution, None)
}

/// Rounds of false position that move each vertex of an extracted mesh
/// along its grid edge onto the network's surface
/// ([`Hierarchy::refine`]): a logit is steep at the surface and flat a cell
/// away, so marching cubes' linear interpolation alone leaves vertices off
/// the surface by up to half a cell. Each round evaluates every vertex
/// once, about an eighth more evaluations; one round gives most of what a
/// second would (README, "Vertices on the network's surface").
pub const EDGE_REFINEMENT_ROUNDS: u32 = 1;

/// How much further than asked (in half side, rounded up to whole coarse
/// cells) [`extract`] grows its cube, once, when the surface reaches the
/// cube's side. A part's field is its own around its cuboid too, and a
/// stretch carries what lay beyond the cuboid along with it: a lamp pole's end, hidden in the shade's hub on
/// the unedited shape, stands 0.09-0.14 above the pole's cuboid once the
/// pole is 1.5x longer, and the cuboids' cube with its margin of 0.05
/// ([`cuboid_reach`]) cut it flat, leaving the cut end a piece of its own.
/// Bounded, so that a field inside far out costs one more extraction, not
/// a grid up to [`MAX_EXTENT`].
pub const EXTRACTION_GROWTH: f64 = 0.25;

/// Fine cells across one coarse cell of [`extract`]'s hierarchy: every
/// grid it meshes on is a whole number of coarse cells across, and a grown
/// cube adds whole coarse cells, so the cells inside keep their places.
const FINE_PER_COARSE: usize = 4;

fn extract_with(
    field: &dyn BatchField,
    extent: f64,
    resolution: usize,
    slope: Option<f64>,
) -> (TriMesh, ExtractionStats) {
    let extract_on = |grid: Grid| {
        let coarse_resolution = grid.resolution / FINE_PER_COARSE;
        extract_hierarchical(
            field,
            grid,
            0.0,
            Hierarchy { coarse_resolution, lipschitz: slope, refine: EDGE_REFINEMENT_ROUNDS, ..Default::default() },
        )
    };
    let grid = grid_for(extent, resolution);
    let (mesh, stats) = extract_on(grid);
    if !reaches_side(grid, &mesh) {
        return (mesh, stats);
    }
    let Some(grown) = grown_grid(grid) else {
        warn_cut(grid);
        return (mesh, stats);
    };
    tracing::debug!(
        "the surface reaches the side of the extraction cube (half side {:.3}): extracted again in {:.3}",
        grid.bounds.max.x,
        grown.bounds.max.x
    );
    let (mesh, more) = extract_on(grown);
    if reaches_side(grown, &mesh) {
        warn_cut(grown);
    }
    (mesh, ExtractionStats { evaluations: stats.evaluations + more.evaluations, ..more })
}

/// Said when a mesh stays cut at `grid`'s side: the largest cube
/// [`extract`] meshes in does not hold the surface.
fn warn_cut(grid: Grid) {
    tracing::warn!(
        "the surface reaches past the extraction cube of half side {:.3} (the most it grows): the mesh is cut there",
        grid.bounds.max.x
    );
}

/// Whether `mesh`, extracted on `grid`, has a vertex on the grid's side:
/// marching cubes puts one there only on a side edge the level crosses,
/// so the inside reaches the side and the surface is cut open there.
fn reaches_side(grid: Grid, mesh: &TriMesh) -> bool {
    let (lo, hi) = (grid.bounds.min, grid.bounds.max);
    let tolerance = 1e-9 * (hi - lo).max_element();
    mesh.vertices.iter().any(|v| (*v - lo).min_element() <= tolerance || (hi - *v).min_element() <= tolerance)
}

/// `grid` (an origin-centred cube) grown on every side by
/// [`EXTRACTION_GROWTH`] rounded up to whole coarse cells, within
/// [`MAX_EXTENT`]; the cells keep their size and places, so what the
/// smaller cube held is meshed as before. None when it is at the bound.
fn grown_grid(grid: Grid) -> Option<Grid> {
    let half = grid.bounds.max.x;
    let step = FINE_PER_COARSE as f64 * grid.cell_size().x;
    let fit = ((MAX_EXTENT - half) / step + 1e-9).floor();
    let steps = (EXTRACTION_GROWTH / step - 1e-9).ceil().min(fit).max(0.0) as usize;
    (steps > 0).then(|| Grid::cube(half + steps as f64 * step, grid.resolution + 2 * FINE_PER_COARSE * steps))
}

/// The grid [`extract`] uses: `resolution` cells across the normalised
/// cube, a multiple of 4 across the cube of half side `extent`.
pub fn grid_for(extent: f64, resolution: usize) -> Grid {
    let coarse = FINE_PER_COARSE as f64;
    let cells =
        ((resolution as f64) * extent / NORMALISED_EXTENT / coarse - 1e-9).ceil().max(2.0) as usize * FINE_PER_COARSE;
    Grid::cube(extent, cells)
}

/// The index of the cuboid nearest to `x` (by signed distance): the part a point belongs to.
pub fn nearest_cuboid(cuboids: &[Cuboid], x: DVec3) -> u32 {
    cuboids
        .iter()
        .enumerate()
        .map(|(i, b)| (i, b.signed_distance(x)))
        .fold((0, f64::INFINITY), |a, b| if b.1 < a.1 { b } else { a })
        .0 as u32
}

/// Labels each face with its nearest cuboid (how parts are defined).
pub fn label_by_nearest(mesh: &mut TriMesh, cuboids: &[Cuboid]) {
    mesh.face_parts = (0..mesh.faces.len())
        .map(|f| {
            let [p, q, r] = mesh.triangle(f);
            let c = (p + q + r) / 3.0;
            nearest_cuboid(cuboids, c)
        })
        .collect();
}

/// Writes `stem.obj`, `stem.ply` and `stem.glb` into `dir`.
pub fn write_formats(dir: &Path, stem: &str, mesh: &TriMesh) -> neuform_geometry::Result<()> {
    for ext in ["obj", "ply", "glb"] {
        neuform_geometry::io::write_mesh(&dir.join(format!("{stem}.{ext}")), mesh)?;
    }
    Ok(())
}

/// Meshes side by side (one column each, in order), in two views (front-left
/// three-quarter and side), framed alike, with the cuboids drawn thin.
pub fn comparison_sheet(meshes: &[&TriMesh], cuboids: &[Cuboid], size: usize) -> RgbImage {
    let scenes: Vec<Scene> = meshes
        .iter()
        .map(|m| {
            let mut s = Scene::default();
            s.add_mesh_by_part(m);
            for c in cuboids {
                s.add_cuboid(c, [90, 90, 90]);
            }
            s
        })
        .collect();
    let bounds = scenes.iter().fold(Aabb::EMPTY, |b, s| b.union(s.bounds()));
    let mut images = Vec::new();
    for view in [View::SHEET[0], View::SHEET[2]] {
        for s in &scenes {
            images.push(render_view_in(s, view, size, bounds));
        }
    }
    sheet(&images, meshes.len())
}

/// The blended surface coloured by lambda (blue 0: overfitted, red 1:
/// generalizable), four views.
pub fn lambda_surface(mesh: &TriMesh, composition: &Composition, size: usize) -> RgbImage {
    let values: Vec<f64> = (0..mesh.faces.len())
        .map(|f| {
            let [p, q, r] = mesh.triangle(f);
            composition.lambda((p + q + r) / 3.0)
        })
        .collect();
    let mut scene = Scene::default();
    scene.add_mesh_heat(mesh, &values);
    let bounds = scene.bounds();
    let views: Vec<RgbImage> = View::SHEET.iter().map(|v| render_view_in(&scene, *v, size, bounds)).collect();
    sheet(&views, 4)
}

/// Three axis slices of lambda through `center` (x = const seen from the
/// side, z = const from the front, y = const from above), heat-coloured,
/// with the inside of `variant`'s shape darkened and its outline black.
pub fn lambda_slices(composition: &Composition, variant: Variant, center: DVec3, size: usize) -> RgbImage {
    let half = NORMALISED_EXTENT;
    let coord = |k: usize| -half + 2.0 * half * (k as f64 + 0.5) / size as f64;
    let planes: [Box<dyn Fn(f64, f64) -> DVec3>; 3] = [
        Box::new(move |u, v| DVec3::new(center.x, v, u)),
        Box::new(move |u, v| DVec3::new(u, v, center.z)),
        Box::new(move |u, v| DVec3::new(u, center.y, -v)),
    ];
    let images: Vec<RgbImage> = planes
        .iter()
        .map(|plane| {
            let points: Vec<DVec3> = (0..size * size).map(|k| plane(coord(k % size), -coord(k / size))).collect();
            let logits = composition.logits(&points, variant);
            let inside: Vec<bool> = logits.iter().map(|&l| l > 0.0).collect();
            let mut img = RgbImage::new(size as u32, size as u32);
            for (k, p) in points.iter().enumerate() {
                let (x, y) = (k % size, k / size);
                let mut c = heat_color(composition.lambda(*p));
                let edge =
                    (x + 1 < size && inside[k] != inside[k + 1]) || (y + 1 < size && inside[k] != inside[k + size]);
                if edge {
                    c = [0, 0, 0];
                } else if inside[k] {
                    c = c.map(|v| (v as f64 * 0.55) as u8);
                }
                img.put_pixel(x as u32, y as u32, Rgb(c));
            }
            img
        })
        .collect();
    sheet(&images, 3)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere(radius: f64) -> impl Fn(DVec3) -> f64 + Sync {
        move |p: DVec3| p.length() - radius
    }

    /// Cells across the finest grid an extraction used (a dense grid has
    /// (cells + 1)^3 corners).
    fn cells(s: &ExtractionStats) -> usize {
        (s.dense_evaluations as f64).cbrt().round() as usize - 1
    }

    #[test]
    fn extraction_finds_the_surface_and_keeps_the_cell_size_in_a_larger_cube() {
        let (mesh, stats) = extract(&sphere(0.5), NORMALISED_EXTENT, 32);
        assert!(!mesh.faces.is_empty());
        let worst = mesh.vertices.iter().map(|v| (v.length() - 0.5).abs()).fold(0.0, f64::max);
        assert!(worst < 0.01, "vertices lie on the sphere: worst {worst}");
        // Twice the extent: twice the cells across, so the same cell size
        // and the same surface.
        let (wide, wide_stats) = extract(&sphere(0.5), 2.0 * NORMALISED_EXTENT, 32);
        assert_eq!((cells(&stats), cells(&wide_stats)), (32, 64));
        let (a, b) = (mesh.faces.len() as f64, wide.faces.len() as f64);
        assert!((a - b).abs() / a < 0.1, "{a} vs {b} triangles");
    }

    /// A rod standing 0.15 out of the cube's top: meshed whole in a grown
    /// cube, its end capped where the field puts it, not cut at the side;
    /// and a field inside everywhere beyond a plane, which no cube holds:
    /// grown once, by [`EXTRACTION_GROWTH`] rounded up to a coarse cell, then cut.
    #[test]
    fn a_surface_that_reaches_the_cubes_side_is_meshed_in_a_grown_cube() {
        let rod = |p: DVec3| ((p.x * p.x + p.z * p.z).sqrt() - 0.1).max((p.y - 0.35).abs() - 0.85);
        let (mesh, stats) = extract(&rod, NORMALISED_EXTENT, 32);
        let top = mesh.vertices.iter().map(|v| v.y).fold(f64::MIN, f64::max);
        assert!((top - 1.2).abs() < 0.01, "the rod's end is at 1.2, meshed at {top}");
        assert_eq!(mesh.pieces(0.0), 1, "one closed piece, not the rod and a cut-off end");
        assert_eq!(cells(&stats), 32 + 8, "grown by one coarse cell (0.2625) a side, the cells kept");
        let (sphere_mesh, sphere_stats) = extract(&sphere(0.5), NORMALISED_EXTENT, 32);
        assert!(!reaches_side(grid_for(NORMALISED_EXTENT, 32), &sphere_mesh));
        assert_eq!(cells(&sphere_stats), 32, "a surface inside the cube: no growth");

        let beyond = |p: DVec3| 0.9 - p.y;
        let (cut, _) = extract(&beyond, NORMALISED_EXTENT, 32);
        let reach = cut.vertices.iter().map(|v| v.abs().max_element()).fold(0.0, f64::max);
        assert!(
            reach > NORMALISED_EXTENT && reach <= NORMALISED_EXTENT + 0.2625 + 1e-9,
            "grown once, within the bound: {reach}"
        );
        // A cube already at the bound does not grow: that mesh stays cut, and `warn_cut` says so.
        let at_bound = grid_for(MAX_EXTENT, 32);
        assert!(grown_grid(at_bound).is_none());
        let (_, bound_stats) = extract(&beyond, MAX_EXTENT, 32);
        assert_eq!(cells(&bound_stats), at_bound.resolution, "extracted once, in the cube asked for");
    }

    /// A plate thinner than the coarse cells: no coarse corner is inside,
    /// so only the logit test (`LOGIT_SLOPE`) refines towards it; the
    /// preview, without it, misses it. This is the difference the two
    /// functions document.
    #[test]
    fn the_slope_test_finds_parts_thinner_than_the_coarse_cells() {
        // At 32 cells the fine corners are 0.065625 apart and the coarse
        // ones 0.2625, from -1.05: the plate (half thickness 0.05 about
        // y = 0.13125) holds a fine corner's layer and no coarse one.
        let plate = |p: DVec3| (p.y - 0.13125).abs().max(p.x.abs() - 0.6).max(p.z.abs() - 0.6) - 0.05;
        let (full, _) = extract(&plate, NORMALISED_EXTENT, 32);
        let (preview, _) = extract_preview(&plate, NORMALISED_EXTENT, 32);
        assert!(!full.faces.is_empty(), "the thin plate is found");
        assert!(preview.faces.is_empty(), "the preview's coarse grid never sees it ({} faces)", preview.faces.len());
    }

    #[test]
    fn faces_are_labelled_by_their_nearest_cuboid_and_written_in_three_formats() {
        let left = Cuboid::axis_aligned(DVec3::new(-0.5, 0.0, 0.0), DVec3::splat(0.4));
        let right = Cuboid::axis_aligned(DVec3::new(0.5, 0.0, 0.0), DVec3::splat(0.4));
        let cuboids = [left, right];
        assert_eq!(nearest_cuboid(&cuboids, DVec3::new(-0.3, 0.1, 0.0)), 0);
        assert_eq!(nearest_cuboid(&cuboids, DVec3::new(0.9, 0.0, 0.0)), 1);
        let mut mesh = TriMesh::axis_aligned_box(DVec3::new(-0.7, -0.2, -0.2), DVec3::new(-0.3, 0.2, 0.2), 7);
        mesh.append(&TriMesh::axis_aligned_box(DVec3::new(0.3, -0.2, -0.2), DVec3::new(0.7, 0.2, 0.2), 7));
        label_by_nearest(&mut mesh, &cuboids);
        for f in 0..mesh.faces.len() {
            let [p, q, r] = mesh.triangle(f);
            let want = if (p + q + r).x < 0.0 { 0 } else { 1 };
            assert_eq!(mesh.face_parts[f], want, "face {f}");
        }
        let tmp = tempfile::tempdir().unwrap();
        write_formats(tmp.path(), "result", &mesh).unwrap();
        for ext in ["obj", "ply", "glb"] {
            let back = neuform_geometry::io::read_mesh(&tmp.path().join(format!("result.{ext}"))).unwrap();
            assert_eq!(back.faces.len(), mesh.faces.len(), "{ext}");
            // Each face keeps its part (GLB, one mesh per part, may list them in another order).
            for f in 0..back.faces.len() {
                let [p, q, r] = back.triangle(f);
                assert_eq!(back.face_parts[f], nearest_cuboid(&cuboids, (p + q + r) / 3.0), "{ext}, face {f}");
            }
        }
    }
}
