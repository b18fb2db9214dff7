//! Prepared shapes as tensors, and the random draws of a training step.

use crate::error::ModelError;
use crate::network::PartSet;
use neuform_data::prepare::{load_samples, PreparedShape, Queries};
use rand::RngExt;
use std::path::{Path, PathBuf};
use tch::{Device, Kind, Tensor};

/// One prepared shape on the training device.
pub struct TrainShape {
    pub id: String,
    /// An edited configuration's original shape (`neuform_data::edited`).
    pub edited_from: Option<String>,
    /// (n, 12): centre, size, 6-d rotation.
    pub cuboids: Tensor,
    /// (n, m, 6): local positions and local SDF gradients.
    pub part_points: Tensor,
    /// (n, 3): the half sizes of the cuboids `part_points` are expressed in
    /// (an edited configuration's are its original's; [`load_dir`] sets them).
    pub point_half_sizes: Tensor,
    pub uniform: Tensor,
    pub uniform_occupancy: Tensor,
    pub near: Tensor,
    pub near_occupancy: Tensor,
}

fn queries(q: &Queries, device: Device) -> (Tensor, Tensor) {
    let pts: Vec<f32> = q.points.iter().flatten().copied().collect();
    let occ: Vec<f32> = q.occupancy.iter().map(|&o| o as f32).collect();
    (Tensor::from_slice(&pts).view([-1, 3]).to(device), Tensor::from_slice(&occ).to(device))
}

/// Cuboid codes (n, 12) of a prepared shape, as the network takes them.
pub fn cuboid_codes(p: &PreparedShape) -> Vec<f32> {
    p.cuboids.iter().flat_map(|c| c.code().map(|x| x as f32)).collect()
}

impl TrainShape {
    pub fn new(p: &PreparedShape, device: Device) -> Self {
        let n = p.cuboids.len() as i64;
        let m = p.part_points.first().map(Vec::len).unwrap_or(0) as i64;
        let pts: Vec<f32> = p.part_points.iter().flatten().flatten().copied().collect();
        let (uniform, uniform_occupancy) = queries(&p.uniform, device);
        let (near, near_occupancy) = queries(&p.near, device);
        let cuboids = Tensor::from_slice(&cuboid_codes(p)).view([n, 12]).to(device);
        Self {
            id: p.id.clone(),
            edited_from: p.edited_from.clone(),
            point_half_sizes: crate::network::half_sizes(&cuboids),
            cuboids,
            part_points: Tensor::from_slice(&pts).view([n, m, 6]).to(device),
            uniform,
            uniform_occupancy,
            near,
            near_occupancy,
        }
    }

    pub fn parts(&self) -> i64 {
        self.cuboids.size()[0]
    }

    /// The part set with `encoder_points` random points per part (the same
    /// subset for every part, which keeps it one gather).
    pub fn part_set(&self, encoder_points: usize, rng: &mut impl rand::Rng) -> PartSet {
        let m = self.part_points.size()[1] as usize;
        let points = if encoder_points >= m {
            self.part_points.shallow_clone()
        } else {
            let idx = random_indices(m, encoder_points, rng, self.part_points.device());
            self.part_points.index_select(1, &idx)
        };
        PartSet {
            cuboids: self.cuboids.shallow_clone(),
            points,
            point_half_sizes: self.point_half_sizes.shallow_clone(),
        }
    }

    /// All points of every part (for inference: no randomness).
    pub fn full_part_set(&self) -> PartSet {
        PartSet {
            cuboids: self.cuboids.shallow_clone(),
            points: self.part_points.shallow_clone(),
            point_half_sizes: self.point_half_sizes.shallow_clone(),
        }
    }

    /// `count` query points, `uniform_fraction` of them from the uniform set
    /// and the rest from the near-surface set, with their occupancies.
    pub fn queries(&self, count: usize, uniform_fraction: f64, rng: &mut impl rand::Rng) -> (Tensor, Tensor) {
        let nu = ((count as f64) * uniform_fraction).round() as usize;
        let nn = count - nu;
        let dev = self.uniform.device();
        let iu = random_indices(self.uniform.size()[0] as usize, nu, rng, dev);
        let inn = random_indices(self.near.size()[0] as usize, nn, rng, dev);
        let x = Tensor::cat(&[self.uniform.index_select(0, &iu), self.near.index_select(0, &inn)], 0);
        let y =
            Tensor::cat(&[self.uniform_occupancy.index_select(0, &iu), self.near_occupancy.index_select(0, &inn)], 0);
        (x, y)
    }
}

/// `count` indices in `0..n`, drawn with replacement (cheap and unbiased).
fn random_indices(n: usize, count: usize, rng: &mut impl rand::Rng, device: Device) -> Tensor {
    let idx: Vec<i64> = (0..count).map(|_| rng.random_range(0..n as i64)).collect();
    Tensor::from_slice(&idx).to(device)
}

/// The prepared shape folders under `dir` (those holding samples), sorted.
pub fn prepared_dirs(dir: &Path) -> Result<Vec<PathBuf>, ModelError> {
    let mut dirs: Vec<PathBuf> = std::fs::read_dir(dir)
        .map_err(|e| ModelError::file(dir, format!("cannot list: {e}")))?
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.join("samples.safetensors").exists())
        .collect();
    dirs.sort();
    Ok(dirs)
}

/// Loads every prepared shape under `dir` onto `device`, reading the files
/// in parallel (a chunk at a time, to bound the memory of both copies).
pub fn load_dir(dir: &Path, device: Device, max_parts: usize) -> Result<Vec<TrainShape>, ModelError> {
    use rayon::prelude::*;
    let dirs = prepared_dirs(dir)?;
    if dirs.is_empty() {
        return Err(ModelError::file(dir, "holds no prepared shapes (run `neuform data prepare` first)"));
    }
    let mut out = Vec::with_capacity(dirs.len());
    for chunk in dirs.chunks(64) {
        let read: Vec<Result<PreparedShape, _>> = chunk.par_iter().map(|d| load_samples(d)).collect();
        for p in read {
            let p = p?;
            if p.cuboids.len() > max_parts {
                return Err(ModelError::Config(format!(
                    "shape {} has {} parts, more than the model's {max_parts}",
                    p.id,
                    p.cuboids.len()
                )));
            }
            out.push(TrainShape::new(&p, device));
        }
    }
    // An edited configuration keeps its original's part points, so their
    // frames are the original's cuboids.
    let originals: std::collections::HashMap<String, Tensor> = out
        .iter()
        .filter(|s| s.edited_from.is_none())
        .map(|s| (s.id.clone(), s.point_half_sizes.shallow_clone()))
        .collect();
    for s in out.iter_mut() {
        if let Some(from) = &s.edited_from {
            let half = originals.get(from).ok_or_else(|| {
                ModelError::file(
                    dir,
                    format!(
                        "holds the edited configuration {} but not its original {from}, whose part points it uses",
                        s.id
                    ),
                )
            })?;
            s.point_half_sizes = half.shallow_clone();
        }
    }
    Ok(out)
}

/// IoU of predicted (logit > 0) and true occupancy.
pub fn iou(logits: &Tensor, occupancy: &Tensor) -> f64 {
    let pred = logits.gt(0.0);
    let gt = occupancy.gt(0.5);
    let inter = pred.logical_and(&gt).sum(Kind::Float).double_value(&[]);
    let union = pred.logical_or(&gt).sum(Kind::Float).double_value(&[]);
    if union > 0.0 {
        inter / union
    } else {
        1.0
    }
}
