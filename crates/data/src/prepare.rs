//! Preparation of part-annotated shapes into training samples, one format
//! for PartNet and procedural shapes (supplement, "Data Preparation").
//!
//! Per shape: normalise (bounding-box centre to the origin, longest side to
//! [-1, 1]); an inside/outside oracle (the exact SDF of procedural shapes; a
//! generalized winding number of the part soups for meshes); a watertight,
//! part-labelled surface; one cuboid per part (minimum-volume OBB of the
//! part's mesh); per part, surface and volume points with SDF gradients in
//! the cuboid's local frame; and query points, uniform in [-1, 1]^3 and near
//! the surface (Gaussian offsets), with occupancy and signed distance.
//!
//! Output per shape: `<out>/<id>/samples.safetensors` (tensors plus
//! metadata, see [`PreparedShape`]) and `<out>/<id>/surface.ply` (the
//! normalised watertight surface with a `part` label per face). Writes are
//! atomic; a shape whose inputs and options are unchanged is not redone.

use crate::partnet::{read_shape, PartShape};
use crate::procedural::shape::Evaluator;
use crate::procedural::ProceduralShape;
use crate::DataError;
use glam::{DAffine3, DVec3};
use neuform_geometry::cuboid::Cuboid;
use neuform_geometry::distance::SurfaceDistance;
use neuform_geometry::fnv1a;
use neuform_geometry::marching::{extract_hierarchical, Grid, Hierarchy};
use neuform_geometry::mesh::TriMesh;
use neuform_geometry::obb::oriented_bounding_box;
use neuform_geometry::sampling::{sample_surface, standard_normal, uniform_in_box};
use neuform_geometry::winding::WindingNumber;
use neuform_geometry::write_atomic;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Version of the sample format; bump it when the contents change meaning.
pub const FORMAT_VERSION: u32 = 1;

/// Smallest cuboid side (normalised units): a flat part (a seat modelled as
/// one sheet) gets this thickness rather than a zero that no local frame
/// could divide by.
pub const MIN_CUBOID_SIDE: f64 = 0.01;

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct PrepareOptions {
    pub seed: u64,
    /// Redo shapes that are up to date.
    #[serde(skip)]
    pub force: bool,
    /// Surface plus volume points per part (half each).
    pub part_points: usize,
    pub uniform_points: usize,
    pub near_points: usize,
    /// Standard deviation of the near-surface offsets.
    pub near_sigma: f64,
    /// Marching-cubes resolution of the watertight surface of mesh shapes.
    pub surface_resolution: usize,
}

impl Default for PrepareOptions {
    fn default() -> Self {
        Self {
            seed: 0,
            force: false,
            part_points: 5000,
            uniform_points: 50_000,
            near_points: 50_000,
            near_sigma: 0.05,
            surface_resolution: 128,
        }
    }
}

/// Query points with their ground truth.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Queries {
    pub points: Vec<[f32; 3]>,
    pub sdf: Vec<f32>,
    pub occupancy: Vec<u8>,
}

/// Everything training needs of one shape, in the normalised frame.
#[derive(Clone, Debug, PartialEq)]
pub struct PreparedShape {
    pub id: String,
    pub category: String,
    /// `procedural` or `partnet`.
    pub source: String,
    pub part_names: Vec<String>,
    /// `x_normalised = scale * (x - center)`.
    pub center: [f64; 3],
    pub scale: f64,
    pub cuboids: Vec<Cuboid>,
    /// Per part: points as (local position, local SDF gradient).
    pub part_points: Vec<Vec<[f32; 6]>>,
    pub uniform: Queries,
    pub near: Queries,
    /// The watertight surface, a part label per face (`surface.ply`).
    pub surface: TriMesh,
    /// For an edited training configuration ([`crate::edited`]): the id of
    /// the shape whose part points it keeps.
    pub edited_from: Option<String>,
}

/// What a preparation run did.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Summary {
    pub prepared: Vec<String>,
    pub cached: usize,
    /// Edited configurations prepared (not counting those up to date).
    pub edited: usize,
    pub skipped: Vec<Skipped>,
    pub seconds: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct Skipped {
    pub shape: String,
    pub reason: String,
}

/// Inside/outside, distance and part ownership of a normalised shape.
trait Oracle: Sync {
    fn sdf(&self, p: DVec3) -> f64;
    fn gradient(&self, p: DVec3) -> DVec3;
    /// The part whose own geometry is nearest to `p`.
    fn nearest_part(&self, p: DVec3) -> usize;
}

struct ProceduralOracle<'a> {
    eval: Evaluator<'a>,
}

impl Oracle for ProceduralOracle<'_> {
    fn sdf(&self, p: DVec3) -> f64 {
        self.eval.sdf(p)
    }
    fn gradient(&self, p: DVec3) -> DVec3 {
        self.eval.gradient(p)
    }
    fn nearest_part(&self, p: DVec3) -> usize {
        self.eval.sdf_and_nearest(p).1
    }
}

/// Meshes: the sign from the winding number of the part soups, the
/// distance from the watertight surface, ownership from the soup's labels.
struct MeshOracle {
    winding: WindingNumber,
    soup: SurfaceDistance,
    soup_labels: Vec<u32>,
    surface: SurfaceDistance,
}

impl Oracle for MeshOracle {
    fn sdf(&self, p: DVec3) -> f64 {
        let d = self.surface.unsigned_distance(p);
        if self.winding.winding_number(p) >= 0.5 {
            -d
        } else {
            d
        }
    }
    fn gradient(&self, p: DVec3) -> DVec3 {
        let c = self.surface.closest(p);
        if self.winding.winding_number(p) >= 0.5 {
            -c.gradient
        } else {
            c.gradient
        }
    }
    fn nearest_part(&self, p: DVec3) -> usize {
        self.soup_labels[self.soup.closest(p).face as usize] as usize
    }
}

/// The normalisation of a shape from its part meshes' bounding box.
pub fn normalisation(mesh: &TriMesh) -> (DVec3, f64) {
    let b = mesh.aabb();
    (b.center(), 2.0 / b.extent().max_element())
}

/// The normalisation as a map: `x_n = scale * (x - center)`.
pub fn normaliser(center: DVec3, scale: f64) -> DAffine3 {
    DAffine3::from_scale(DVec3::splat(scale)) * DAffine3::from_translation(-center)
}

/// Prepares one shape (already read). Deterministic for a given seed.
pub fn prepare_shape(shape: &PartShape, options: &PrepareOptions) -> Result<PreparedShape, DataError> {
    let err = |m: String| DataError::shape(&shape.id, m);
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
                Hierarchy { coarse_resolution: (res / 8).max(8), dilation: 1, lipschitz: Some(1.0) },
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
    let near_pts = near_surface_points(&surface, options.near_points, options.near_sigma, &mut rng);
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

/// `count` points near `surface`: area-weighted surface samples moved by
/// Gaussian offsets of standard deviation `sigma`.
pub(crate) fn near_surface_points(surface: &TriMesh, count: usize, sigma: f64, rng: &mut ChaCha8Rng) -> Vec<DVec3> {
    sample_surface(surface, count, rng)
        .into_iter()
        .map(|s| s.point + DVec3::new(standard_normal(rng), standard_normal(rng), standard_normal(rng)) * sigma)
        .collect()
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

/// A hash of everything a shape's samples depend on: its files and the options.
pub fn source_hash(dir: &Path, options: &PrepareOptions) -> Result<u64, DataError> {
    let mut files: Vec<PathBuf> = ["meta.json", "result.json", "result_after_merging.json", "procedural.json"]
        .iter()
        .map(|f| dir.join(f))
        .filter(|p| p.exists())
        .collect();
    if let Ok(entries) = std::fs::read_dir(dir.join("objs")) {
        files.extend(entries.filter_map(|e| e.ok().map(|e| e.path())));
    }
    files.sort();
    let mut acc = Vec::new();
    for f in files {
        let bytes = std::fs::read(&f).map_err(|e| DataError::Other(format!("cannot read {}: {e}", f.display())))?;
        acc.extend_from_slice(f.file_name().unwrap().as_encoded_bytes());
        acc.extend_from_slice(&fnv1a(&bytes).to_le_bytes());
    }
    acc.extend_from_slice(serde_json::to_string(options).unwrap().as_bytes());
    acc.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    Ok(fnv1a(&acc))
}

/// Prepares every shape folder in `dirs` into `out`, in parallel. A shape
/// that fails is skipped with its reason (in the summary, and in
/// `summary.json`); the others go on. With `edited`, every procedural shape
/// also gets that many edited configurations ([`crate::edited`]), each in a
/// folder of its own beside it. `tick` is called once per shape.
pub fn prepare_all(
    dirs: &[PathBuf],
    out: &Path,
    options: &PrepareOptions,
    edited: Option<&EditedVariants>,
    tick: &(dyn Fn() + Sync),
) -> Result<Summary, DataError> {
    let start = std::time::Instant::now();
    std::fs::create_dir_all(out).map_err(|e| DataError::Other(format!("cannot create {}: {e}", out.display())))?;
    struct Outcome {
        prepared: Option<String>,
        cached: usize,
        edited: usize,
    }
    let results: Vec<Result<Outcome, Skipped>> = dirs
        .par_iter()
        .map(|dir| {
            let name = dir.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            let r = (|| -> Result<Outcome, DataError> {
                let hash = source_hash(dir, options)?;
                let target = out.join(&name);
                let mut outcome = Outcome { prepared: None, cached: 0, edited: 0 };
                let is_procedural = dir.join("procedural.json").exists();
                let variants: Vec<(PathBuf, u64)> = match edited {
                    Some(e) if is_procedural => (0..e.per_shape)
                        .map(|k| (out.join(crate::edited::variant_id(&name, k)), crate::edited::variant_hash(hash, k)))
                        .collect(),
                    _ => Vec::new(),
                };
                let up_to_date = |dir: &Path, hash: u64| {
                    !options.force && stored_hash(&dir.join("samples.safetensors")) == Some(hash)
                };
                let original_cached = up_to_date(&target, hash);
                if original_cached && variants.iter().all(|(d, h)| up_to_date(d, *h)) {
                    outcome.cached = 1;
                    return Ok(outcome);
                }
                let shape = read_shape(dir)?;
                let original = if original_cached {
                    outcome.cached = 1;
                    load(&target)?
                } else {
                    let p = prepare_shape(&shape, options)?;
                    save(&p, &target, hash)?;
                    outcome.prepared = Some(shape.id.clone());
                    p
                };
                if let Some(e) = edited {
                    for (k, (vdir, vhash)) in variants.iter().enumerate() {
                        if up_to_date(vdir, *vhash) {
                            continue;
                        }
                        let seed = crate::edited::variant_seed(options.seed, &original.id, k);
                        let Some(config) = (e.sample)(&original, seed) else { continue };
                        let v = crate::edited::prepare_edited(&shape, &original, &config.cuboids, k, options)?;
                        save(&v, vdir, *vhash)?;
                        write_atomic(&vdir.join("edit.toml"), config.description.as_bytes())?;
                        outcome.edited += 1;
                    }
                }
                Ok(outcome)
            })();
            tick();
            r.map_err(|e| Skipped { shape: name, reason: e.to_string() })
        })
        .collect();
    let mut summary = Summary::default();
    for r in results {
        match r {
            Ok(o) => {
                summary.prepared.extend(o.prepared);
                summary.cached += o.cached;
                summary.edited += o.edited;
            }
            Err(s) => summary.skipped.push(s),
        }
    }
    summary.seconds = start.elapsed().as_secs_f64();
    write_atomic(&out.join("summary.json"), &serde_json::to_vec_pretty(&summary).unwrap())?;
    Ok(summary)
}

/// Edited configurations to prepare beside each procedural shape:
/// `per_shape` of them, each drawn by `sample` from the prepared original
/// and a seed.
pub struct EditedVariants<'a> {
    pub per_shape: usize,
    pub sample: &'a crate::edited::EditSampler,
}

fn stored_hash(path: &Path) -> Option<u64> {
    let bytes = std::fs::read(path).ok()?;
    let (_, meta) = safetensors::SafeTensors::read_metadata(&bytes).ok()?;
    let m = meta.metadata().as_ref()?;
    if m.get("format_version")?.parse::<u32>().ok()? != FORMAT_VERSION {
        return None;
    }
    m.get("source_hash")?.parse().ok()
}

fn f32_bytes(v: impl IntoIterator<Item = f32>) -> Vec<u8> {
    v.into_iter().flat_map(|x| x.to_le_bytes()).collect()
}

/// Writes `surface.ply` and then `samples.safetensors` (each atomically)
/// into `dir`; the samples file, written last, marks the shape complete.
pub fn save(p: &PreparedShape, dir: &Path, source_hash: u64) -> Result<(), DataError> {
    use safetensors::{serialize, tensor::TensorView, Dtype};
    let n = p.cuboids.len();
    let m = p.part_points.first().map(Vec::len).unwrap_or(0);
    let cub = f32_bytes(p.cuboids.iter().flat_map(|c| c.code().map(|x| x as f32)));
    let pts = f32_bytes(p.part_points.iter().flatten().flatten().copied());
    let q = |qs: &Queries| {
        (f32_bytes(qs.points.iter().flatten().copied()), f32_bytes(qs.sdf.iter().copied()), qs.occupancy.clone())
    };
    let (up, us, uo) = q(&p.uniform);
    let (np, ns, no) = q(&p.near);
    let (u, k) = (p.uniform.points.len(), p.near.points.len());
    fn view(dtype: Dtype, shape: Vec<usize>, data: &[u8]) -> TensorView<'_> {
        TensorView::new(dtype, shape, data).expect("shapes match data")
    }
    let tensors = vec![
        ("cuboids", view(Dtype::F32, vec![n, 12], &cub)),
        ("part_points", view(Dtype::F32, vec![n, m, 6], &pts)),
        ("uniform_points", view(Dtype::F32, vec![u, 3], &up)),
        ("uniform_sdf", view(Dtype::F32, vec![u], &us)),
        ("uniform_occupancy", view(Dtype::U8, vec![u], &uo)),
        ("near_points", view(Dtype::F32, vec![k, 3], &np)),
        ("near_sdf", view(Dtype::F32, vec![k], &ns)),
        ("near_occupancy", view(Dtype::U8, vec![k], &no)),
    ];
    let meta: HashMap<String, String> = [
        ("format_version", FORMAT_VERSION.to_string()),
        ("id", p.id.clone()),
        ("category", p.category.clone()),
        ("source", p.source.clone()),
        ("part_names", serde_json::to_string(&p.part_names).unwrap()),
        ("center", serde_json::to_string(&p.center).unwrap()),
        ("scale", serde_json::to_string(&p.scale).unwrap()),
        ("source_hash", source_hash.to_string()),
        ("edited_from", p.edited_from.clone().unwrap_or_default()),
        ("cuboid_layout", "center xyz, size xyz, rotation 6d (first two columns)".into()),
        ("part_points_layout", "local position xyz, local SDF gradient xyz".into()),
    ]
    .into_iter()
    .map(|(k, v)| (k.to_string(), v))
    .collect();
    let bytes = serialize(tensors, Some(meta))
        .map_err(|e| DataError::shape(&p.id, format!("cannot serialise samples: {e}")))?;
    neuform_geometry::io::write_mesh(&dir.join("surface.ply"), &p.surface)?;
    write_atomic(&dir.join("samples.safetensors"), &bytes)?;
    Ok(())
}

/// Reads a prepared shape folder (`samples.safetensors` and `surface.ply`),
/// checking the format version and every tensor's shape.
pub fn load(dir: &Path) -> Result<PreparedShape, DataError> {
    let mut p = load_samples(dir)?;
    p.surface = neuform_geometry::io::read_mesh(&dir.join("surface.ply"))?;
    Ok(p)
}

/// [`load`] without the surface (left empty): what training needs, at a
/// fraction of the reading time.
pub fn load_samples(dir: &Path) -> Result<PreparedShape, DataError> {
    let path = dir.join("samples.safetensors");
    let bad = |m: String| DataError::Other(format!("{}: {m}", path.display()));
    let bytes = std::fs::read(&path).map_err(|e| bad(e.to_string()))?;
    let st =
        safetensors::SafeTensors::deserialize(&bytes).map_err(|e| bad(format!("not a valid samples file: {e}")))?;
    let (_, header) = safetensors::SafeTensors::read_metadata(&bytes).map_err(|e| bad(e.to_string()))?;
    let meta = header.metadata().clone().ok_or_else(|| bad("no metadata".into()))?;
    let get = |k: &str| meta.get(k).cloned().ok_or_else(|| bad(format!("metadata lacks {k}")));
    let version: u32 = get("format_version")?.parse().map_err(|_| bad("bad format_version".into()))?;
    if version != FORMAT_VERSION {
        return Err(bad(format!(
            "format version {version}, this build reads {FORMAT_VERSION}: prepare the data again"
        )));
    }
    let f32s = |name: &str, dims: usize| -> Result<(Vec<f32>, Vec<usize>), DataError> {
        let t = st.tensor(name).map_err(|e| bad(format!("{name}: {e}")))?;
        if t.dtype() != safetensors::Dtype::F32 || t.shape().len() != dims {
            return Err(bad(format!("{name} has dtype {:?} and shape {:?}", t.dtype(), t.shape())));
        }
        Ok((
            t.data().chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect(),
            t.shape().to_vec(),
        ))
    };
    let u8s = |name: &str| -> Result<Vec<u8>, DataError> {
        let t = st.tensor(name).map_err(|e| bad(format!("{name}: {e}")))?;
        Ok(t.data().to_vec())
    };
    let (cub, cs) = f32s("cuboids", 2)?;
    let (pts, ps) = f32s("part_points", 3)?;
    if cs[1] != 12 || ps[0] != cs[0] || ps[2] != 6 {
        return Err(bad(format!("cuboids {cs:?} and part_points {ps:?} disagree")));
    }
    let cuboids = cub
        .chunks(12)
        .map(|c| {
            let c: Vec<f64> = c.iter().map(|&x| x as f64).collect();
            Cuboid {
                center: DVec3::new(c[0], c[1], c[2]),
                size: DVec3::new(c[3], c[4], c[5]),
                rotation: Cuboid::rotation_from_6d([c[6], c[7], c[8], c[9], c[10], c[11]]),
            }
        })
        .collect();
    let part_points =
        pts.chunks(ps[1] * 6).map(|p| p.chunks(6).map(|q| [q[0], q[1], q[2], q[3], q[4], q[5]]).collect()).collect();
    let queries = |prefix: &str| -> Result<Queries, DataError> {
        let (p, s) = f32s(&format!("{prefix}_points"), 2)?;
        let (sdf, _) = f32s(&format!("{prefix}_sdf"), 1)?;
        let occupancy = u8s(&format!("{prefix}_occupancy"))?;
        if s[1] != 3 || sdf.len() != s[0] || occupancy.len() != s[0] {
            return Err(bad(format!("{prefix} tensors disagree in length")));
        }
        Ok(Queries { points: p.chunks(3).map(|c| [c[0], c[1], c[2]]).collect(), sdf, occupancy })
    };
    let parse = |k: &str| -> Result<serde_json::Value, DataError> {
        serde_json::from_str(&get(k)?).map_err(|e| bad(format!("{k}: {e}")))
    };
    Ok(PreparedShape {
        id: get("id")?,
        category: get("category")?,
        source: get("source")?,
        part_names: serde_json::from_value(parse("part_names")?).map_err(|e| bad(e.to_string()))?,
        center: serde_json::from_value(parse("center")?).map_err(|e| bad(e.to_string()))?,
        scale: serde_json::from_value(parse("scale")?).map_err(|e| bad(e.to_string()))?,
        cuboids,
        part_points,
        uniform: queries("uniform")?,
        near: queries("near")?,
        surface: TriMesh::default(),
        edited_from: meta.get("edited_from").filter(|s| !s.is_empty()).cloned(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::partnet::tests::write_fixture_chair;
    use crate::synth::synth_shape;

    fn small() -> PrepareOptions {
        PrepareOptions {
            part_points: 400,
            uniform_points: 3000,
            near_points: 3000,
            surface_resolution: 48,
            ..Default::default()
        }
    }

    #[test]
    fn procedural_samples_agree_with_the_exact_sdf() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = synth_shape("chair", 1, tmp.path(), 64).unwrap();
        let shape = read_shape(&dir).unwrap();
        let p = prepare_shape(&shape, &small()).unwrap();
        assert_eq!(p.source, "procedural");
        assert_eq!(p.cuboids.len(), shape.parts.len());
        assert!(p.part_points.iter().all(|pts| pts.len() == 400));
        // Normalised: the longest side spans [-1, 1].
        let b = p.surface.aabb();
        assert!((b.extent().max_element() - 2.0).abs() < 1e-9 && b.center().length() < 1e-9);
        // Labels come from the exact SDF of the normalised shape.
        let exact = shape.procedural.as_ref().unwrap().mapped(normaliser(DVec3::from_array(p.center), p.scale));
        let e = exact.evaluator();
        for q in [&p.uniform, &p.near] {
            for (x, o) in q.points.iter().zip(&q.occupancy) {
                let x = DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64);
                assert_eq!(*o == 1, e.sdf(x) < 0.0);
            }
        }
        let inside = p.near.occupancy.iter().filter(|&&o| o == 1).count();
        assert!(inside > 300 && inside < 2700, "near-surface queries straddle the surface: {inside}");
        // Part points lie in (or just around) their cuboids, with unit gradients.
        for (c, pts) in p.cuboids.iter().zip(&p.part_points) {
            let h = c.size * 0.5 + DVec3::splat(0.02);
            for q in pts {
                assert!(
                    q[0].abs() as f64 <= h.x * 1.2 && q[1].abs() as f64 <= h.y * 1.2 && q[2].abs() as f64 <= h.z * 1.2
                );
                let g = DVec3::new(q[3] as f64, q[4] as f64, q[5] as f64);
                assert!((g.length() - 1.0).abs() < 1e-3);
            }
        }
        // Deterministic.
        assert!(prepare_shape(&shape, &small()).unwrap() == p);
    }

    #[test]
    fn mesh_shapes_use_winding_numbers_even_when_double_sided() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("fixture");
        write_fixture_chair(&dir);
        // Make the seat double-sided, as many PartNet meshes are.
        let seat = dir.join("objs/new-0.obj");
        let text = std::fs::read_to_string(&seat).unwrap();
        let reversed: String = text
            .lines()
            .filter(|l| l.starts_with("f "))
            .map(|l| {
                let v: Vec<&str> = l.split_whitespace().collect();
                format!("f {} {} {}\n", v[1], v[3], v[2])
            })
            .collect();
        std::fs::write(&seat, text + &reversed).unwrap();
        let shape = read_shape(&dir).unwrap();
        let p = prepare_shape(&shape, &small()).unwrap();
        assert_eq!(p.source, "partnet");
        // The seat centre (world (0, 0.425, 0)) is inside, a point above it is not.
        let n = normaliser(DVec3::from_array(p.center), p.scale);
        let inside = n.transform_point3(DVec3::new(0.0, 0.425, 0.0));
        let above = n.transform_point3(DVec3::new(0.0, 0.6, 0.1));
        let mut check = 0;
        for q in [&p.uniform, &p.near] {
            for (x, o) in q.points.iter().zip(&q.occupancy) {
                let x = DVec3::new(x[0] as f64, x[1] as f64, x[2] as f64);
                if (x - inside).abs().cmple(DVec3::new(0.4, 0.03, 0.4)).all() {
                    assert_eq!(*o, 1, "inside the seat at {x}");
                    check += 1;
                }
                if (x - above).length() < 0.1 {
                    assert_eq!(*o, 0);
                }
            }
        }
        assert!(check > 10);
        // The watertight surface encloses about the fixture's volume (normalised).
        let s3 = p.scale.powi(3);
        let volume = 0.5 * 0.05 * 0.5 + 0.5 * 0.45 * 0.05 + 4.0 * 0.04 * 0.04 * 0.4 + 0.4 * 0.02 * 0.02;
        assert!(
            (p.surface.signed_volume() / s3 - volume).abs() < 0.35 * volume,
            "{} vs {volume}",
            p.surface.signed_volume() / s3
        );
    }

    #[test]
    fn save_load_round_trip_cache_and_skips() {
        let tmp = tempfile::tempdir().unwrap();
        let data = tmp.path().join("data");
        let good = synth_shape("lamp", 0, &data, 48).unwrap();
        let bad = data.join("broken");
        write_fixture_chair(&bad);
        std::fs::write(bad.join("objs/new-1.obj"), "v 0 0 0\nf 1 2 3\n").unwrap();
        let out = tmp.path().join("prepared");
        let dirs = list_shapes_sorted(&data);
        let s = prepare_all(&dirs, &out, &small(), None, &|| ()).unwrap();
        assert_eq!(s.prepared.len(), 1);
        assert_eq!(s.skipped.len(), 1);
        assert!(s.skipped[0].reason.contains("new-1.obj"), "{}", s.skipped[0].reason);
        assert!(!out.join("broken").exists(), "nothing half-written for the skipped shape");
        let summary: serde_json::Value =
            serde_json::from_slice(&std::fs::read(out.join("summary.json")).unwrap()).unwrap();
        assert_eq!(summary["skipped"][0]["shape"], "broken");
        // Round trip.
        let name = good.file_name().unwrap();
        let loaded = load(&out.join(name)).unwrap();
        let again = prepare_shape(&read_shape(&good).unwrap(), &small()).unwrap();
        assert_eq!(loaded.cuboids.len(), again.cuboids.len());
        assert_eq!(loaded.uniform, again.uniform);
        assert_eq!(loaded.near, again.near);
        assert_eq!(loaded.part_points, again.part_points);
        for (a, b) in loaded.cuboids.iter().zip(&again.cuboids) {
            assert!((a.center - b.center).length() < 1e-6 && (a.size - b.size).length() < 1e-6);
            assert!((a.rotation - b.rotation).abs().to_cols_array().iter().all(|v| *v < 1e-6));
        }
        // Up to date: nothing redone; a changed input is redone.
        let s = prepare_all(&dirs, &out, &small(), None, &|| ()).unwrap();
        assert_eq!((s.prepared.len(), s.cached), (0, 1));
        let meta = good.join("meta.json");
        let text = std::fs::read_to_string(&meta).unwrap();
        std::fs::write(&meta, text.replace("\"model_id\"", "\"user_id\": \"x\", \"model_id\"")).unwrap();
        let s = prepare_all(&dirs, &out, &small(), None, &|| ()).unwrap();
        assert_eq!(s.prepared.len(), 1);
        // A corrupt samples file is an error naming it, not a crash.
        let samples = out.join(name).join("samples.safetensors");
        std::fs::write(&samples, b"garbage").unwrap();
        assert!(load(&out.join(name)).unwrap_err().to_string().contains("samples.safetensors"));
        let leftovers = walk(&out).into_iter().filter(|p| p.to_string_lossy().ends_with(".tmp")).count();
        assert_eq!(leftovers, 0);
    }

    fn list_shapes_sorted(root: &Path) -> Vec<PathBuf> {
        crate::partnet::list_shapes(root).unwrap()
    }

    fn walk(dir: &Path) -> Vec<PathBuf> {
        let mut out = Vec::new();
        for e in std::fs::read_dir(dir).unwrap().flatten() {
            let p = e.path();
            if p.is_dir() {
                out.extend(walk(&p));
            } else {
                out.push(p);
            }
        }
        out
    }
}
