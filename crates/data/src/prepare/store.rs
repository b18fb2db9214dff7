//! A prepared shape on disk: `samples.safetensors` (tensors and metadata)
//! and `surface.ply`.

use super::format::{PreparedShape, Queries, FORMAT_VERSION};
use crate::DataError;
use glam::DVec3;
use neuform_geometry::cuboid::Cuboid;
use neuform_geometry::mesh::TriMesh;
use neuform_geometry::write_atomic;
use std::collections::HashMap;
use std::path::Path;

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
