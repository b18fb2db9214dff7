//! Marching cubes, dense and hierarchical.
//!
//! The triangulation tables are Bourke's, from the `marching-cubes` crate;
//! the drivers are ours. The hierarchical driver asks a batched field only
//! for cells near the surface (in the manner of Occupancy Networks' MISE):
//! it starts on a coarse grid, refines the cells whose corners straddle the
//! level (plus, for fields with a known Lipschitz bound such as exact SDFs,
//! every cell the surface could pass through; optionally a dilation), then
//! on the finest grid follows the surface out of the refined cells until it
//! closes, and runs marching cubes on the active cells of the finest grid
//! only. Values are shared between levels, so no point is evaluated twice.

use crate::mesh::{Aabb, TriMesh};
use glam::DVec3;
use marching_cubes::tables::{EDGE_TABLE, TRI_TABLE};
use rayon::prelude::*;
use std::collections::{HashMap, HashSet};

/// A scalar field evaluated in batches. Convention: negative inside (like a
/// signed distance); callers negate occupancies or logits. The drivers call
/// it from one thread, one batch at a time, so it need not be `Sync` (a
/// network on libtorch tensors is not); closures parallelise inside.
pub trait BatchField {
    fn evaluate(&self, points: &[DVec3], out: &mut [f64]);
}

impl<F: Fn(DVec3) -> f64 + Sync> BatchField for F {
    fn evaluate(&self, points: &[DVec3], out: &mut [f64]) {
        points.par_iter().zip(out.par_iter_mut()).with_min_len(512).for_each(|(p, o)| *o = self(*p));
    }
}

/// A regular grid of `resolution` cells per axis over `bounds`.
#[derive(Clone, Copy, Debug)]
pub struct Grid {
    pub bounds: Aabb,
    pub resolution: usize,
}

impl Grid {
    pub fn cube(half: f64, resolution: usize) -> Self {
        Self { bounds: Aabb { min: DVec3::splat(-half), max: DVec3::splat(half) }, resolution }
    }

    fn point(&self, i: u32, j: u32, k: u32, res: usize) -> DVec3 {
        let t = DVec3::new(i as f64, j as f64, k as f64) / res as f64;
        self.bounds.min + self.bounds.extent() * t
    }

    pub fn cell_size(&self) -> DVec3 {
        self.bounds.extent() / self.resolution as f64
    }
}

/// Counts of the work an extraction did.
#[derive(Clone, Copy, Debug, Default)]
pub struct ExtractionStats {
    /// Field evaluations requested.
    pub evaluations: usize,
    /// Evaluations a dense grid of the same resolution needs.
    pub dense_evaluations: usize,
}

const CORNERS: [[u32; 3]; 8] = [[0, 0, 0], [1, 0, 0], [1, 1, 0], [0, 1, 0], [0, 0, 1], [1, 0, 1], [1, 1, 1], [0, 1, 1]];
const EDGE_CORNERS: [(usize, usize); 12] =
    [(0, 1), (1, 2), (2, 3), (3, 0), (4, 5), (5, 6), (6, 7), (7, 4), (0, 4), (1, 5), (2, 6), (3, 7)];

/// Dense marching cubes: evaluates all `(resolution + 1)^3` grid points.
pub fn extract_dense(field: &dyn BatchField, grid: Grid, level: f64) -> (TriMesh, ExtractionStats) {
    let n = grid.resolution as u32 + 1;
    let points: Vec<DVec3> =
        (0..n * n * n).map(|idx| grid.point(idx % n, (idx / n) % n, idx / (n * n), grid.resolution)).collect();
    let mut values = vec![0.0; points.len()];
    evaluate_chunked(field, &points, &mut values);
    let value = |i: u32, j: u32, k: u32| values[(i + n * (j + n * k)) as usize];
    let cells = (0..grid.resolution as u32).flat_map(|k| {
        (0..grid.resolution as u32).flat_map(move |j| (0..grid.resolution as u32).map(move |i| [i, j, k]))
    });
    let (mesh, _) = polygonise_cells(grid, level, cells, value);
    let stats = ExtractionStats { evaluations: points.len(), dense_evaluations: points.len() };
    (mesh, stats)
}

/// Options of the hierarchical driver.
#[derive(Clone, Copy, Debug)]
pub struct Hierarchy {
    /// Cells per axis of the first grid (the final resolution divided by a
    /// power of two).
    pub coarse_resolution: usize,
    /// Cells added around every straddling cell at each level.
    pub dilation: u32,
    /// For fields that change by at most `L` per unit length, a cell is also
    /// refined when a corner value is within `L` times the cell diagonal of
    /// the level: then no surface can be missed, however thin.
    pub lipschitz: Option<f64>,
    /// On the finest grid, follow the surface out of the active cells: a
    /// cell with a face the level crosses gets the neighbour across that
    /// face, until no face of an active cell leads out. Every piece of
    /// surface the coarse levels touched is then the dense grid's whole
    /// piece, with no hole where the active region ended, which is what the
    /// dilation only made likely (and at several times the evaluations).
    pub trace: bool,
    /// Rounds of false position along each vertex's grid edge after
    /// polygonising: each evaluates every vertex and moves it, still on
    /// its edge, towards where the field crosses the level. 0 keeps
    /// marching cubes' linear interpolation, exact for a field linear
    /// along the edge (a signed distance), not for a network's logits.
    pub refine: u32,
}

impl Default for Hierarchy {
    fn default() -> Self {
        Self { coarse_resolution: 32, dilation: 0, lipschitz: None, trace: true, refine: 0 }
    }
}

/// Hierarchical marching cubes (see the module documentation). The result
/// equals dense marching cubes wherever the refinement found the surface.
pub fn extract_hierarchical(
    field: &dyn BatchField,
    grid: Grid,
    level: f64,
    h: Hierarchy,
) -> (TriMesh, ExtractionStats) {
    let fine = grid.resolution;
    let mut coarse = h.coarse_resolution.clamp(1, fine);
    while !fine.is_multiple_of(coarse) || !(fine / coarse).is_power_of_two() {
        coarse += 1;
    }
    let n = fine as u64 + 1;
    let key = |i: u32, j: u32, k: u32| i as u64 + n * (j as u64 + n * k as u64);
    let mut values: HashMap<u64, f64> = HashMap::new();
    let mut evaluations = 0;

    // Cells of the current level, in that level's integer coordinates.
    let mut res = coarse;
    let mut cells: Vec<[u32; 3]> = (0..res as u32)
        .flat_map(|k| (0..res as u32).flat_map(move |j| (0..res as u32).map(move |i| [i, j, k])))
        .collect();
    loop {
        let step = (fine / res) as u32;
        // Evaluate the corners not yet known (in fine coordinates).
        let mut wanted: Vec<[u32; 3]> = Vec::new();
        let mut seen: HashSet<u64> = HashSet::new();
        for c in &cells {
            for o in CORNERS {
                let p = [(c[0] + o[0]) * step, (c[1] + o[1]) * step, (c[2] + o[2]) * step];
                let kk = key(p[0], p[1], p[2]);
                if !values.contains_key(&kk) && seen.insert(kk) {
                    wanted.push(p);
                }
            }
        }
        let points: Vec<DVec3> = wanted.iter().map(|p| grid.point(p[0], p[1], p[2], fine)).collect();
        let mut out = vec![0.0; points.len()];
        evaluate_chunked(field, &points, &mut out);
        evaluations += points.len();
        for (p, v) in wanted.iter().zip(out) {
            values.insert(key(p[0], p[1], p[2]), v);
        }
        let corner =
            |c: &[u32; 3], o: [u32; 3]| values[&key((c[0] + o[0]) * step, (c[1] + o[1]) * step, (c[2] + o[2]) * step)];
        if res == fine {
            if h.trace {
                evaluations += trace_surface(field, grid, level, &mut cells, &mut values, &key);
            }
            let value = |i: u32, j: u32, k: u32| values[&key(i, j, k)];
            let (mut mesh, mut brackets) = polygonise_cells(grid, level, cells.into_iter(), value);
            evaluations += refine_on_edges(field, level, &mut mesh, &mut brackets, h.refine);
            let dense = (fine + 1).pow(3);
            return (mesh, ExtractionStats { evaluations, dense_evaluations: dense });
        }
        // Which cells may hold surface at this level?
        let diagonal = (grid.cell_size() * step as f64).length();
        let near = |c: &[u32; 3]| {
            let vals: [f64; 8] = CORNERS.map(|o| corner(c, o));
            let below = vals.iter().filter(|v| **v < level).count();
            let straddles = below > 0 && below < 8;
            let close = h.lipschitz.is_some_and(|l| vals.iter().any(|v| (v - level).abs() <= l * diagonal));
            straddles || close
        };
        let mut active: HashSet<[u32; 3]> = cells.iter().filter(|c| near(c)).copied().collect();
        // Safety dilation: neighbours of active cells, within the grid.
        for _ in 0..h.dilation {
            let grown: Vec<[u32; 3]> = active
                .iter()
                .flat_map(|c| {
                    let c = *c;
                    (0..27).filter_map(move |d| {
                        let o = [d % 3, (d / 3) % 3, d / 9].map(|x| x as i64 - 1);
                        let q = [c[0] as i64 + o[0], c[1] as i64 + o[1], c[2] as i64 + o[2]];
                        q.iter().all(|&x| x >= 0 && x < res as i64).then(|| q.map(|x| x as u32))
                    })
                })
                .collect();
            active.extend(grown);
        }
        // Subdivide into the next level.
        res *= 2;
        let mut next: Vec<[u32; 3]> = active
            .into_iter()
            .flat_map(|c| {
                (0..8u32).map(move |s| [2 * c[0] + (s & 1), 2 * c[1] + ((s >> 1) & 1), 2 * c[2] + ((s >> 2) & 1)])
            })
            .collect();
        next.sort_unstable_by_key(|c| (c[2], c[1], c[0]));
        cells = next;
    }
}

/// Grows `cells` (of the finest grid, corners in `values`) across every
/// face the level crosses, evaluating the new corners one round of
/// neighbours at a time (each round one batch: a network answers a batch
/// far faster than its points one by one); returns how many points it
/// evaluated. Afterwards `cells` is sorted as the driver polygonises them.
fn trace_surface(
    field: &dyn BatchField,
    grid: Grid,
    level: f64,
    cells: &mut Vec<[u32; 3]>,
    values: &mut HashMap<u64, f64>,
    key: &dyn Fn(u32, u32, u32) -> u64,
) -> usize {
    let res = grid.resolution as i64;
    let mut active: HashSet<[u32; 3]> = cells.iter().copied().collect();
    let mut frontier: Vec<[u32; 3]> = cells.clone();
    let mut evaluations = 0;
    while !frontier.is_empty() {
        let mut grown: Vec<[u32; 3]> = Vec::new();
        for c in &frontier {
            let inside: [bool; 8] = CORNERS.map(|o| values[&key(c[0] + o[0], c[1] + o[1], c[2] + o[2])] < level);
            for axis in 0..3 {
                for side in 0..2u32 {
                    let on_face = (0..8).filter(|&b| CORNERS[b][axis] == side);
                    let below = on_face.clone().filter(|&b| inside[b]).count();
                    if below == 0 || below == 4 {
                        continue;
                    }
                    let mut q = c.map(|x| x as i64);
                    q[axis] += if side == 0 { -1 } else { 1 };
                    if q[axis] < 0 || q[axis] >= res {
                        continue;
                    }
                    let q = q.map(|x| x as u32);
                    if active.insert(q) {
                        grown.push(q);
                    }
                }
            }
        }
        let mut seen: HashSet<u64> = HashSet::new();
        let wanted: Vec<[u32; 3]> = grown
            .iter()
            .flat_map(|c| CORNERS.map(|o| [c[0] + o[0], c[1] + o[1], c[2] + o[2]]))
            .filter(|p| {
                let kk = key(p[0], p[1], p[2]);
                !values.contains_key(&kk) && seen.insert(kk)
            })
            .collect();
        let points: Vec<DVec3> = wanted.iter().map(|p| grid.point(p[0], p[1], p[2], grid.resolution)).collect();
        let mut out = vec![0.0; points.len()];
        evaluate_chunked(field, &points, &mut out);
        evaluations += points.len();
        for (p, v) in wanted.iter().zip(out) {
            values.insert(key(p[0], p[1], p[2]), v);
        }
        frontier = grown;
    }
    cells.clear();
    cells.extend(active);
    cells.sort_unstable_by_key(|c| (c[2], c[1], c[0]));
    evaluations
}

fn evaluate_chunked(field: &dyn BatchField, points: &[DVec3], out: &mut [f64]) {
    const CHUNK: usize = 1 << 16;
    for (p, o) in points.chunks(CHUNK).zip(out.chunks_mut(CHUNK)) {
        field.evaluate(p, o);
    }
}

/// The part of a grid edge that holds a vertex: its ends and the field's
/// values there, one below the level and one not.
#[derive(Clone, Copy, Debug)]
struct Bracket {
    a: DVec3,
    b: DVec3,
    value_a: f64,
    value_b: f64,
    /// Which end the last round moved (`Some(true)`: `a`).
    moved_a: Option<bool>,
}

impl Bracket {
    /// Where the line through the two ends' values crosses the level.
    fn crossing(&self, level: f64) -> DVec3 {
        let (va, vb) = (self.value_a, self.value_b);
        let t = if (vb - va).abs() > 1e-300 { ((level - va) / (vb - va)).clamp(0.0, 1.0) } else { 0.5 };
        self.a + (self.b - self.a) * t
    }
}

/// Moves each vertex along its grid edge towards where the field really
/// crosses the level: `rounds` of false position (evaluate at the vertex,
/// keep the half of the bracket whose ends still straddle the level,
/// interpolate again; the Illinois rule halves the value of an end kept
/// twice, so that a saturated end does not hold the estimate back), one
/// batch of every vertex a round; returns how many points it evaluated.
/// Marching cubes' linear interpolation is exact for a field linear along
/// the edge, but a network's logit is steep at the surface and flattens
/// away from it, which pulls an interpolated vertex towards the middle of
/// its edge, by up to half a cell: an offset the Chamfer distance barely
/// sees (it squares distances) and the mean signed-distance error sees in
/// full. The vertices stay on their edges,
/// so the mesh's connectivity, and its watertightness, are unchanged.
fn refine_on_edges(
    field: &dyn BatchField,
    level: f64,
    mesh: &mut TriMesh,
    brackets: &mut [Bracket],
    rounds: u32,
) -> usize {
    let mut evaluations = 0;
    for _ in 0..rounds {
        let mut values = vec![0.0; mesh.vertices.len()];
        evaluate_chunked(field, &mesh.vertices, &mut values);
        evaluations += values.len();
        for ((x, v), bracket) in mesh.vertices.iter_mut().zip(values).zip(brackets.iter_mut()) {
            // A NaN keeps the vertex where it is.
            if v.is_nan() {
                continue;
            }
            let move_a = (v < level) == (bracket.value_a < level);
            if move_a {
                (bracket.a, bracket.value_a) = (*x, v);
                if bracket.moved_a == Some(true) {
                    bracket.value_b = level + 0.5 * (bracket.value_b - level);
                }
            } else {
                (bracket.b, bracket.value_b) = (*x, v);
                if bracket.moved_a == Some(false) {
                    bracket.value_a = level + 0.5 * (bracket.value_a - level);
                }
            }
            bracket.moved_a = Some(move_a);
            *x = bracket.crossing(level);
        }
    }
    evaluations
}

/// Marching cubes over the given cells of the finest grid, with vertices
/// welded along shared edges so that the mesh is indexed and, for a closed
/// level set inside the grid, watertight. Inside is `value < level`.
/// Returns the mesh and, per vertex, its edge's [`Bracket`].
fn polygonise_cells(
    grid: Grid,
    level: f64,
    cells: impl Iterator<Item = [u32; 3]>,
    value: impl Fn(u32, u32, u32) -> f64,
) -> (TriMesh, Vec<Bracket>) {
    let res = grid.resolution;
    let n = res as u64 + 1;
    let mut vertex_of_edge: HashMap<(u64, u8), u32> = HashMap::new();
    let mut mesh = TriMesh::default();
    let mut brackets: Vec<Bracket> = Vec::new();
    for c in cells {
        let pos: [[u32; 3]; 8] = CORNERS.map(|o| [c[0] + o[0], c[1] + o[1], c[2] + o[2]]);
        let val: [f64; 8] = pos.map(|p| value(p[0], p[1], p[2]));
        let mut index = 0usize;
        for (b, v) in val.iter().enumerate() {
            if *v < level {
                index |= 1 << b;
            }
        }
        if EDGE_TABLE[index] == 0 {
            continue;
        }
        let mut edge_vertex = [u32::MAX; 12];
        for (e, &(a, b)) in EDGE_CORNERS.iter().enumerate() {
            if EDGE_TABLE[index] & (1 << e) == 0 {
                continue;
            }
            // Name the edge by its lower grid point and its axis.
            let (pa, pb) = (pos[a], pos[b]);
            let lo = if (pa[0], pa[1], pa[2]) <= (pb[0], pb[1], pb[2]) { pa } else { pb };
            let axis = (0..3).find(|&d| pa[d] != pb[d]).unwrap() as u8;
            let id = (lo[0] as u64 + n * (lo[1] as u64 + n * lo[2] as u64), axis);
            edge_vertex[e] = *vertex_of_edge.entry(id).or_insert_with(|| {
                let bracket = Bracket {
                    a: grid.point(pa[0], pa[1], pa[2], res),
                    b: grid.point(pb[0], pb[1], pb[2], res),
                    value_a: val[a],
                    value_b: val[b],
                    moved_a: None,
                };
                mesh.vertices.push(bracket.crossing(level));
                brackets.push(bracket);
                mesh.vertices.len() as u32 - 1
            });
        }
        for tri in TRI_TABLE[index].chunks(3) {
            if tri[0] < 0 {
                break;
            }
            let f = [edge_vertex[tri[0] as usize], edge_vertex[tri[1] as usize], edge_vertex[tri[2] as usize]];
            if f[0] != f[1] && f[1] != f[2] && f[0] != f[2] {
                // Bourke's tables wind clockwise seen from outside for
                // inside-below fields: flip to outward counter-clockwise.
                mesh.faces.push([f[0], f[2], f[1]]);
                mesh.face_parts.push(0);
            }
        }
    }
    (mesh, brackets)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::distance::SurfaceDistance;

    fn sphere_torus(p: DVec3) -> f64 {
        let s = (p - DVec3::new(-0.4, 0.0, 0.0)).length() - 0.35;
        let q = p - DVec3::new(0.4, 0.1, 0.0);
        let t = (DVec3::new(q.x, 0.0, q.z).length() - 0.3).hypot(q.y) - 0.08;
        s.min(t)
    }

    #[test]
    fn dense_sphere_is_closed_outward_and_accurate() {
        let f = |p: DVec3| p.length() - 0.7;
        let (m, _) = extract_dense(&f, Grid::cube(1.0, 40), 0.0);
        assert!(m.signed_volume() > 0.0, "outward orientation");
        let exact = 4.0 / 3.0 * std::f64::consts::PI * 0.7f64.powi(3);
        assert!((m.signed_volume() - exact).abs() / exact < 0.01);
        assert!(watertight(&m));
    }

    /// Every edge is shared by exactly two faces.
    fn watertight(m: &TriMesh) -> bool {
        let mut edges: HashMap<(u32, u32), i32> = HashMap::new();
        for f in &m.faces {
            for e in 0..3 {
                let (a, b) = (f[e], f[(e + 1) % 3]);
                *edges.entry((a.min(b), a.max(b))).or_default() += 1;
            }
        }
        edges.values().all(|&c| c == 2)
    }

    #[test]
    fn tracing_completes_a_surface_the_coarse_grid_only_touched() {
        // A ball on a rod 0.04 thick running out along x, its axis on the
        // fine grid's points and as far as can be from every coarser
        // level's: the coarse levels see the ball's sign change, never the
        // rod's.
        let axis = 2.5 / 32.0;
        let lollipop = |p: DVec3| {
            let ball = (p - DVec3::new(-0.5, axis, axis)).length() - 0.3;
            let rod = DVec3::new(0.0, p.y - axis, p.z - axis).length() - 0.02;
            ball.min(rod.max(p.x - 0.8).max(-0.5 - p.x))
        };
        let grid = Grid::cube(1.0, 128);
        let (dense, _) = extract_dense(&lollipop, grid, 0.0);
        let untraced = Hierarchy { coarse_resolution: 8, dilation: 0, lipschitz: None, trace: false, refine: 0 };
        let (cut, _) = extract_hierarchical(&lollipop, grid, 0.0, untraced);
        assert!(
            cut.faces.len() + 500 < dense.faces.len(),
            "without tracing the rod is cut: {} of {}",
            cut.faces.len(),
            dense.faces.len()
        );
        assert!(!watertight(&cut));
        let (traced, st) = extract_hierarchical(&lollipop, grid, 0.0, Hierarchy { trace: true, ..untraced });
        assert_eq!(traced.faces.len(), dense.faces.len());
        assert!(watertight(&dense) && watertight(&traced));
        assert!((traced.signed_volume() - dense.signed_volume()).abs() < 1e-9);
        assert!(st.evaluations < st.dense_evaluations / 20, "{} of {}", st.evaluations, st.dense_evaluations);
    }

    #[test]
    fn hierarchical_matches_dense_within_a_cell() {
        let grid = Grid::cube(1.0, 64);
        let (dense, ds) = extract_dense(&sphere_torus, grid, 0.0);
        for h in [
            Hierarchy { coarse_resolution: 16, dilation: 1, lipschitz: None, trace: false, refine: 0 },
            Hierarchy { coarse_resolution: 8, dilation: 0, lipschitz: Some(1.0), trace: false, refine: 0 },
            Hierarchy { coarse_resolution: 16, lipschitz: None, ..Default::default() },
            Hierarchy { coarse_resolution: 8, lipschitz: Some(1.0), ..Default::default() },
        ] {
            let (hier, hs) = extract_hierarchical(&sphere_torus, grid, 0.0, h);
            assert!(hs.evaluations < ds.evaluations / 3, "{h:?}: {} of {}", hs.evaluations, ds.evaluations);
            assert_eq!(hier.faces.len(), dense.faces.len(), "{h:?}: the same cells produce the same triangles");
            let cell = grid.cell_size().length();
            let to_dense = SurfaceDistance::new(&dense).unwrap();
            let to_hier = SurfaceDistance::new(&hier).unwrap();
            assert!(hier.vertices.iter().all(|v| to_dense.unsigned_distance(*v) < cell));
            assert!(dense.vertices.iter().all(|v| to_hier.unsigned_distance(*v) < cell));
            assert!((hier.signed_volume() - dense.signed_volume()).abs() < 1e-9);
        }
    }

    #[test]
    fn lipschitz_refinement_finds_features_thinner_than_a_coarse_cell() {
        // A rod 0.04 thick: a coarse 8^3 grid (cell 0.25) never sees its sign.
        let rod = |p: DVec3| DVec3::new(p.x - 0.13, 0.0, p.z - 0.11).length() - 0.02;
        let grid = Grid::cube(1.0, 128);
        let (dense, _) = extract_dense(&rod, grid, 0.0);
        let (hier, _) = extract_hierarchical(
            &rod,
            grid,
            0.0,
            Hierarchy { coarse_resolution: 8, dilation: 1, lipschitz: Some(1.0), ..Default::default() },
        );
        assert!(!dense.faces.is_empty());
        assert_eq!(hier.faces.len(), dense.faces.len());
    }

    /// A sphere of radius 0.5 seen through a saturating "logit"
    /// (tanh(50 d), steep at the surface and flat a cell away, as a
    /// network's is): linear interpolation puts vertices off the sphere by
    /// a good part of a cell (1/16); false position along the edges brings
    /// them onto it, with the same triangles.
    #[test]
    fn refinement_along_edges_puts_vertices_on_a_saturating_fields_surface() {
        let logit = |p: DVec3| (50.0 * (p.length() - 0.5)).tanh();
        let grid = Grid::cube(1.0, 32);
        let off =
            |m: &TriMesh| m.vertices.iter().map(|v| (v.length() - 0.5).abs()).sum::<f64>() / m.vertices.len() as f64;
        let plain = Hierarchy { coarse_resolution: 8, ..Default::default() };
        let (linear, ls) = extract_hierarchical(&logit, grid, 0.0, plain);
        let (refined, rs) = extract_hierarchical(&logit, grid, 0.0, Hierarchy { refine: 3, ..plain });
        assert!(off(&linear) > 0.003, "linear interpolation is off: {}", off(&linear));
        assert!(off(&refined) < 0.1 * off(&linear), "refined {} against linear {}", off(&refined), off(&linear));
        assert_eq!(refined.faces, linear.faces, "the same connectivity");
        assert!(watertight(&refined));
        assert_eq!(rs.evaluations, ls.evaluations + 3 * refined.vertices.len());
        // On an exact distance the interpolation is already right: refining moves nothing far.
        let distance = |p: DVec3| p.length() - 0.5;
        let (d, _) = extract_hierarchical(&distance, grid, 0.0, Hierarchy { refine: 2, ..plain });
        assert!(off(&d) < 1e-3, "{}", off(&d));
    }
}
