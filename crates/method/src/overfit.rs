//! The overfitted representation (paper, "Overfitted Shape Representation"):
//! a copy of the generalizable network whose part query network `f^x` and
//! occupancy network `f^o` are fine-tuned on one shape, with the part
//! latents frozen to the generalizable network's values for that shape's
//! part set (Eq. 5), and the aggregation weights annealed from the kernel
//! weights to one-hot nearest-cuboid weights over training. Joint regions
//! get no ground truth (the paper's reconstruction protocol): points whose
//! unedited blending factor is at least 0.5 are left out.
//!
//! The result is one small safetensors file: the fine-tuned `query.*` and
//! `occupancy.*` tensors, the frozen part set (cuboids, names, encoder
//! features `g_i` and latents `p_bar_i`), and a record that names the
//! generalizable model by the content hash of its weights. It is
//! self-contained: editing needs it and the generalizable model, not the
//! shape's data.

use crate::blending_field::{BlendingField, Policy};
use crate::error::MethodError;
use neuform_data::prepare::PreparedShape;
use neuform_geometry::{Cuboid, DVec3};
use neuform_model::adam::Adam;
use neuform_model::checkpoint::LoadedModel;
use neuform_model::dataset::{iou, TrainShape};
use neuform_model::network::{nearest_weights, triweight, NearestWeights, NeuFormNet};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::path::Path;
use tch::{nn, Kind, Tensor};

pub const FORMAT_VERSION: u32 = 2;

/// How to overfit; every value is recorded in the result.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
#[serde(default, deny_unknown_fields)]
pub struct OverfitOptions {
    pub steps: usize,
    pub learning_rate: f64,
    /// The learning rate falls exponentially to this fraction of itself by the last step.
    pub final_learning_rate_fraction: f64,
    pub query_points: usize,
    pub uniform_fraction: f64,
    /// Training points whose unedited blending factor (policy `all`) is at
    /// least this are joint regions, and are left out.
    pub joint_threshold: f64,
    /// The nearest-part weights trained towards (and used when blending).
    pub nearest_weights: NearestWeights,
    pub seed: u64,
}

impl Default for OverfitOptions {
    fn default() -> Self {
        Self {
            steps: 400,
            learning_rate: 5e-4,
            final_learning_rate_fraction: 0.1,
            query_points: 4096,
            uniform_fraction: 0.125,
            joint_threshold: 0.5,
            nearest_weights: NearestWeights::Kernel,
            seed: 0,
        }
    }
}

/// What an overfitted file says about itself.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct OverfitRecord {
    pub format_version: u32,
    /// [`neuform_model::checkpoint::content_hash`] of the generalizable model.
    pub model_hash: String,
    pub shape_id: String,
    pub category: String,
    pub part_names: Vec<String>,
    /// The frozen part set's cuboid codes (centre, size, 6-d rotation).
    pub frozen_cuboids: Vec<[f64; 12]>,
    pub options: OverfitOptions,
    pub seconds: f64,
    /// Mean loss over the last tenth of the steps.
    pub final_loss: f64,
    /// IoU on the training points (non-joint), before and after.
    pub iou_before: f64,
    pub iou_after: f64,
    pub training_points: usize,
    pub joint_points_left_out: usize,
}

/// An overfitted network with its frozen part set.
pub struct Overfitted {
    pub vs: nn::VarStore,
    pub net: NeuFormNet,
    /// Encoder features `g_i` of the frozen parts (n, d).
    pub features: Tensor,
    /// Frozen latents `p_bar_i` (n, d).
    pub latents: Tensor,
    pub record: OverfitRecord,
}

/// A part set with ground truth to overfit to: the frozen cuboids, the
/// parts' encoder points, and occupancy-labelled query points (uniform and
/// near-surface).
pub struct OverfitTarget<'a> {
    pub id: &'a str,
    pub category: &'a str,
    pub names: &'a [String],
    pub cuboids: &'a [Cuboid],
    pub shape: TrainShape,
}

impl<'a> OverfitTarget<'a> {
    pub fn from_prepared(p: &'a PreparedShape, device: tch::Device) -> Self {
        Self {
            id: &p.id,
            category: &p.category,
            names: &p.part_names,
            cuboids: &p.cuboids,
            shape: TrainShape::new(p, device),
        }
    }
}

/// A fresh copy of `generalizable` (weights copied) on its device.
fn copy_of(generalizable: &LoadedModel) -> Result<(nn::VarStore, NeuFormNet), MethodError> {
    let mut vs = nn::VarStore::new(generalizable.vs.device());
    let net = NeuFormNet::new(&vs.root(), &generalizable.config.model);
    vs.copy(&generalizable.vs).map_err(|e| MethodError::Overfit(format!("cannot copy the model: {e}")))?;
    Ok((vs, net))
}

/// Keeps the points (and labels) outside joint regions.
fn non_joint(points: &Tensor, occupancy: &Tensor, field: &BlendingField, threshold: f64) -> (Tensor, Tensor, usize) {
    let flat: Vec<f32> = Vec::try_from(points.to(tch::Device::Cpu).flatten(0, -1)).expect("float points");
    let keep: Vec<i64> = flat
        .chunks_exact(3)
        .enumerate()
        .filter(|(_, p)| field.lambda(DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64)) < threshold)
        .map(|(i, _)| i as i64)
        .collect();
    let dropped = flat.len() / 3 - keep.len();
    let idx = Tensor::from_slice(&keep).to(points.device());
    (points.index_select(0, &idx), occupancy.index_select(0, &idx), dropped)
}

/// Aggregation weights at training progress `t` in [0, 1]: kernel weights
/// at the start, nearest-part weights at the end (the frozen cuboids are
/// the network's own, so one signed distance serves both).
pub fn annealed_weights(signed_distance: &Tensor, rho: f64, t: f64, mode: NearestWeights) -> Tensor {
    triweight(signed_distance, rho) * (1.0 - t) + nearest_weights(signed_distance, signed_distance, rho, mode) * t
}

/// The state overfitting starts from: `target`'s part latents frozen and
/// an unchanged copy of `generalizable` as its networks, so that every variant
/// shows the generalizable network. What an interactive editor shows while
/// the shape is being overfitted. Its record says 0 steps.
pub fn untrained(
    generalizable: &LoadedModel,
    target: &OverfitTarget,
    options: &OverfitOptions,
) -> Result<Overfitted, MethodError> {
    if target.cuboids.len() > generalizable.config.model.max_parts {
        return Err(MethodError::Overfit(format!(
            "shape {} has {} parts; the model supports {}",
            target.id,
            target.cuboids.len(),
            generalizable.config.model.max_parts
        )));
    }
    let (features, latents) = frozen_latents(generalizable, target);
    let (vs, net) = copy_of(generalizable)?;
    let record = OverfitRecord {
        format_version: FORMAT_VERSION,
        model_hash: generalizable.hash.clone(),
        shape_id: target.id.to_string(),
        category: target.category.to_string(),
        part_names: target.names.to_vec(),
        frozen_cuboids: target.cuboids.iter().map(Cuboid::code).collect(),
        options: OverfitOptions { steps: 0, ..options.clone() },
        seconds: 0.0,
        final_loss: f64::NAN,
        iou_before: f64::NAN,
        iou_after: f64::NAN,
        training_points: 0,
        joint_points_left_out: 0,
    };
    Ok(Overfitted { vs, net, features, latents, record })
}

/// The encoder's per-part features and the mixed part latents of `target`, frozen for overfitting.
fn frozen_latents(generalizable: &LoadedModel, target: &OverfitTarget) -> (Tensor, Tensor) {
    let s = &target.shape;
    tch::no_grad(|| {
        let g = generalizable.net.encode_parts(&s.part_points);
        let p = generalizable.net.mix_parts(&g, &s.cuboids);
        (g, p)
    })
}

/// Fewer inside points than this outside the joints and overfitting is refused.
pub const MIN_INSIDE_POINTS: i64 = 100;

/// Overfits copies of `generalizable`'s f^x and f^o to `target`. `on_step` sees
/// (step, loss) after each step.
pub fn overfit(
    generalizable: &LoadedModel,
    target: &OverfitTarget,
    options: &OverfitOptions,
    mut on_step: impl FnMut(usize, f64),
) -> Result<Overfitted, MethodError> {
    if options.steps == 0 || options.query_points == 0 || options.learning_rate.is_nan() || options.learning_rate <= 0.0
    {
        return Err(MethodError::Overfit(
            "overfitting needs steps > 0, query points > 0 and a positive learning rate".into(),
        ));
    }
    let start = std::time::Instant::now();
    let s = &target.shape;
    let Overfitted { vs, net, features, latents, mut record } = untrained(generalizable, target, options)?;
    let field = BlendingField::unedited(target.cuboids, Policy::All, generalizable.config.model.rho);
    let (uniform, uniform_occ, du) = non_joint(&s.uniform, &s.uniform_occupancy, &field, options.joint_threshold);
    let (near, near_occ, dn) = non_joint(&s.near, &s.near_occupancy, &field, options.joint_threshold);
    if uniform.size()[0] == 0 || near.size()[0] == 0 {
        return Err(MethodError::Overfit(format!("shape {}: every training point lies in a joint region", target.id)));
    }
    // Without inside points the fit learns "outside everywhere" and reports
    // an IoU of 1 on its points: an empty mesh that looks like success.
    let inside = i64::try_from(uniform_occ.sum(Kind::Int64)).unwrap_or(0)
        + i64::try_from(near_occ.sum(Kind::Int64)).unwrap_or(0);
    if inside < MIN_INSIDE_POINTS {
        return Err(MethodError::Overfit(format!(
            "shape {}: {inside} inside training points outside the joint regions (at least {MIN_INSIDE_POINTS} \
             needed; {du} uniform and {dn} near-surface points lie in joints): its parts are too small or too \
             close together for the blending field's radius",
            target.id
        )));
    }
    let mut adam = Adam::new(&vs, &["query.", "occupancy."]);
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    let nu = ((options.query_points as f64) * options.uniform_fraction).round() as usize;
    let nn_ = options.query_points - nu;
    let rho = generalizable.config.model.rho;
    let all_points = Tensor::cat(&[&uniform, &near], 0);
    let all_occ = Tensor::cat(&[&uniform_occ, &near_occ], 0);
    let evaluate_iou = |net: &NeuFormNet, t: f64| {
        tch::no_grad(|| {
            let ctx = net.context_from_latents(latents.shallow_clone(), &s.cuboids);
            let mut logits = Vec::new();
            for chunk in all_points.split(16384, 0) {
                let local = ctx.frames.local(&chunk);
                let w = annealed_weights(&ctx.frames.signed_distance(&local), rho, t, options.nearest_weights);
                logits.push(net.logits_with_weights(&ctx, &local, &w));
            }
            iou(&Tensor::cat(&logits, 0), &all_occ)
        })
    };
    // Before: the generalizable network as it is (kernel weights).
    let iou_before = evaluate_iou(&net, 0.0);
    let mut tail = Vec::new();
    for step in 0..options.steps {
        let t = if options.steps > 1 { step as f64 / (options.steps - 1) as f64 } else { 1.0 };
        let lr = options.learning_rate * options.final_learning_rate_fraction.powf(t);
        let pick = |n: i64, k: usize, rng: &mut ChaCha8Rng| {
            Tensor::from_slice(&(0..k).map(|_| rng.random_range(0..n)).collect::<Vec<i64>>()).to(uniform.device())
        };
        let iu = pick(uniform.size()[0], nu, &mut rng);
        let inn = pick(near.size()[0], nn_, &mut rng);
        let x = Tensor::cat(&[uniform.index_select(0, &iu), near.index_select(0, &inn)], 0);
        let y = Tensor::cat(&[uniform_occ.index_select(0, &iu), near_occ.index_select(0, &inn)], 0);
        adam.zero_grad();
        let ctx = net.context_from_latents(latents.shallow_clone(), &s.cuboids);
        let local = ctx.frames.local(&x);
        let w = annealed_weights(&ctx.frames.signed_distance(&local), rho, t, options.nearest_weights);
        let loss = net.logits_with_weights(&ctx, &local, &w).binary_cross_entropy_with_logits::<Tensor>(
            &y,
            None,
            None,
            tch::Reduction::Mean,
        );
        let value = loss.double_value(&[]);
        if !value.is_finite() {
            return Err(MethodError::Overfit(format!(
                "shape {}: the overfitting loss became {value} at step {step}",
                target.id
            )));
        }
        loss.backward();
        adam.step(lr);
        if step >= options.steps - options.steps.div_ceil(10) {
            tail.push(value);
        }
        on_step(step, value);
    }
    let iou_after = evaluate_iou(&net, 1.0);
    record.options = options.clone();
    record.seconds = start.elapsed().as_secs_f64();
    record.final_loss = tail.iter().sum::<f64>() / tail.len().max(1) as f64;
    record.iou_before = iou_before;
    record.iou_after = iou_after;
    record.training_points = all_points.size()[0] as usize;
    record.joint_points_left_out = du + dn;
    Ok(Overfitted { vs, net, features, latents, record })
}

fn tensor_bytes(t: &Tensor) -> (Vec<usize>, Vec<u8>) {
    let t = t.to(tch::Device::Cpu).to_kind(Kind::Float).contiguous();
    let values: Vec<f32> = Vec::try_from(t.flatten(0, -1)).expect("a float tensor");
    (t.size().iter().map(|&d| d as usize).collect(), values.iter().flat_map(|v| v.to_le_bytes()).collect())
}

impl Overfitted {
    /// The frozen part set's cuboids.
    pub fn cuboids(&self) -> Vec<Cuboid> {
        self.record.frozen_cuboids.iter().map(|c| Cuboid::from_code(*c)).collect()
    }

    /// Writes the file atomically.
    pub fn save(&self, path: &Path) -> Result<(), MethodError> {
        // Per tensor: its name, shape and little-endian f32 bytes.
        type Named = Vec<(String, (Vec<usize>, Vec<u8>))>;
        let mut named: Named = self
            .vs
            .variables()
            .into_iter()
            .filter(|(n, _)| n.starts_with("query.") || n.starts_with("occupancy."))
            .map(|(n, t)| (n, tensor_bytes(&t)))
            .collect();
        named.push(("frozen.features".into(), tensor_bytes(&self.features)));
        named.push(("frozen.latents".into(), tensor_bytes(&self.latents)));
        named.sort_by(|a, b| a.0.cmp(&b.0));
        let views: Vec<(String, safetensors::tensor::TensorView)> = named
            .iter()
            .map(|(n, (shape, data))| {
                (
                    n.clone(),
                    safetensors::tensor::TensorView::new(safetensors::Dtype::F32, shape.clone(), data)
                        .expect("shape matches data"),
                )
            })
            .collect();
        let meta: HashMap<String, String> =
            [("neuform_overfit".to_string(), serde_json::to_string(&self.record).unwrap())].into();
        let bytes = safetensors::serialize(views, Some(meta)).map_err(|e| MethodError::file(path, e))?;
        Ok(neuform_geometry::write_atomic(path, &bytes)?)
    }

    /// Reads a file made from `generalizable`; refuses one made from another
    /// model, a corrupt one, or one of another format.
    pub fn load(path: &Path, generalizable: &LoadedModel) -> Result<Self, MethodError> {
        let bad = |m: String| MethodError::file(path, m);
        let bytes = std::fs::read(path).map_err(|e| bad(e.to_string()))?;
        let st =
            safetensors::SafeTensors::deserialize(&bytes).map_err(|e| bad(format!("not an overfitted file: {e}")))?;
        let (_, header) = safetensors::SafeTensors::read_metadata(&bytes).map_err(|e| bad(e.to_string()))?;
        let text = header
            .metadata()
            .as_ref()
            .and_then(|m| m.get("neuform_overfit"))
            .ok_or_else(|| bad("not an overfitted file (no neuform_overfit record)".into()))?;
        let record: OverfitRecord = serde_json::from_str(text).map_err(|e| bad(format!("unreadable record: {e}")))?;
        if record.format_version != FORMAT_VERSION {
            return Err(bad(format!(
                "format version {}, this build reads {FORMAT_VERSION}: overfit again",
                record.format_version
            )));
        }
        if record.model_hash != generalizable.hash {
            return Err(MethodError::Mismatch(format!(
                "{}: made from another generalizable model (its hash {}, the model at {} has {}): overfit the shape \
                 again with this model",
                path.display(),
                record.model_hash,
                generalizable.dir.display(),
                generalizable.hash
            )));
        }
        let (vs, net) = copy_of(generalizable)?;
        let read = |name: &str| -> Result<Tensor, MethodError> {
            let t = st.tensor(name).map_err(|e| bad(format!("{name}: {e}")))?;
            if t.dtype() != safetensors::Dtype::F32 {
                return Err(bad(format!("{name} is {:?}, not F32", t.dtype())));
            }
            let values: Vec<f32> =
                t.data().chunks_exact(4).map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
            if let Some(k) = values.iter().position(|v| !v.is_finite()) {
                // A diverged or damaged file would give an empty or garbage mesh, silently.
                return Err(bad(format!("{name} holds a non-finite value ({} at index {k})", values[k])));
            }
            let shape: Vec<i64> = t.shape().iter().map(|&d| d as i64).collect();
            Ok(Tensor::from_slice(&values).view(shape.as_slice()).to(generalizable.vs.device()))
        };
        let mut vars = vs.variables();
        let mut expected = 0;
        tch::no_grad(|| -> Result<(), MethodError> {
            for (name, v) in vars.iter_mut().filter(|(n, _)| n.starts_with("query.") || n.starts_with("occupancy.")) {
                let t = read(name)?;
                if t.size() != v.size() {
                    return Err(bad(format!("{name} has shape {:?}, the model wants {:?}", t.size(), v.size())));
                }
                v.copy_(&t);
                expected += 1;
            }
            Ok(())
        })?;
        if st.len() != expected + 2 {
            return Err(bad(format!(
                "{} tensors where {} were expected: a file from another model?",
                st.len(),
                expected + 2
            )));
        }
        let n = record.frozen_cuboids.len() as i64;
        let d = generalizable.config.model.width;
        let features = read("frozen.features")?;
        let latents = read("frozen.latents")?;
        if features.size() != [n, d] || latents.size() != [n, d] || record.part_names.len() as i64 != n {
            return Err(bad(format!(
                "the frozen part set is inconsistent ({n} cuboids, features {:?}, latents {:?})",
                features.size(),
                latents.size()
            )));
        }
        Ok(Self { vs, net, features, latents, record })
    }

    /// A cached overfitted file, when it was made with this model and these
    /// options from this part set (`None` otherwise: overfit again).
    pub fn load_matching(
        path: &Path,
        generalizable: &LoadedModel,
        prepared: &PreparedShape,
        options: &OverfitOptions,
    ) -> Option<Self> {
        let o = Self::load(path, generalizable).ok()?;
        (o.record.options == *options && o.check_shape(&prepared.id, &prepared.cuboids).is_ok()).then_some(o)
    }

    /// Refuses to blend with a shape other than the one overfitted: the
    /// part count and every cuboid must match.
    pub fn check_shape(&self, id: &str, cuboids: &[Cuboid]) -> Result<(), MethodError> {
        let mine = self.cuboids();
        let same = mine.len() == cuboids.len()
            && mine.iter().zip(cuboids).all(|(a, b)| a.code().iter().zip(b.code()).all(|(x, y)| (x - y).abs() < 1e-5));
        if same {
            Ok(())
        } else {
            Err(MethodError::Mismatch(format!(
                "the overfitted file was made from shape {} ({} parts), not from {id} ({} parts, or other cuboids)",
                self.record.shape_id,
                mine.len(),
                cuboids.len()
            )))
        }
    }
}

/// Reads only the record of an overfitted file (to find its model before loading it).
pub fn read_record(path: &Path) -> Result<OverfitRecord, MethodError> {
    let bad = |m: String| MethodError::file(path, m);
    let bytes = std::fs::read(path).map_err(|e| bad(e.to_string()))?;
    let (_, header) =
        safetensors::SafeTensors::read_metadata(&bytes).map_err(|e| bad(format!("not an overfitted file: {e}")))?;
    let text = header
        .metadata()
        .as_ref()
        .and_then(|m| m.get("neuform_overfit"))
        .ok_or_else(|| bad("not an overfitted file (no neuform_overfit record)".into()))?;
    serde_json::from_str(text).map_err(|e| bad(format!("unreadable record: {e}")))
}

#[cfg(test)]
mod tests {
    use super::*;
    use neuform_model::network::CuboidFrames;

    /// Two boxes side by side, touching at x = 0.
    fn two_boxes() -> Vec<Cuboid> {
        vec![
            Cuboid::axis_aligned(DVec3::new(-0.3, 0.0, 0.0), DVec3::new(0.6, 0.4, 0.4)),
            Cuboid::axis_aligned(DVec3::new(0.3, 0.0, 0.0), DVec3::new(0.6, 0.4, 0.4)),
        ]
    }

    fn codes(cuboids: &[Cuboid]) -> Tensor {
        let flat: Vec<f32> = cuboids.iter().flat_map(|c| c.code().map(|v| v as f32)).collect();
        Tensor::from_slice(&flat).view([cuboids.len() as i64, 12])
    }

    #[test]
    fn weights_anneal_from_the_kernel_to_the_nearest_part() {
        let frames = CuboidFrames::from_codes(&codes(&two_boxes()));
        let x = Tensor::from_slice(&[-0.5f32, 0.0, 0.0, -0.02, 0.0, 0.0, 0.01, 0.1, 0.0, 0.45, 0.05, 0.0]).view([4, 3]);
        let sd = frames.signed_distance(&frames.local(&x));
        let rho = 0.35;
        let kernel = triweight(&sd, rho);
        let close = |a: &Tensor, b: &Tensor| (a - b).abs().max().double_value(&[]) < 1e-6;
        assert!(close(&annealed_weights(&sd, rho, 0.0, NearestWeights::OneHot), &kernel), "t = 0: kernel weights");
        let one_hot = annealed_weights(&sd, rho, 1.0, NearestWeights::OneHot);
        let want = Tensor::from_slice(&[1.0f32, 0.0, 1.0, 0.0, 0.0, 1.0, 0.0, 1.0]).view([4, 2]);
        assert!(close(&one_hot, &want), "t = 1: the nearest box only, {one_hot}");
        let half = annealed_weights(&sd, rho, 0.5, NearestWeights::OneHot);
        assert!(close(&half, &((&kernel + &want) * 0.5)), "halfway: the mean of the two");
    }

    #[test]
    fn joint_points_are_left_out_of_overfitting() {
        let boxes = two_boxes();
        let field = BlendingField::unedited(&boxes, Policy::All, 0.35);
        // Along the two boxes' axis: near the contact (x = 0) lambda is 1.
        let xs: Vec<f32> = (0..41).flat_map(|k| [-1.0 + 0.05 * k as f32, 0.0, 0.0]).collect();
        let points = Tensor::from_slice(&xs).view([41, 3]);
        let occupancy = Tensor::ones([41], (Kind::Float, tch::Device::Cpu));
        let (kept, kept_occupancy, dropped) = non_joint(&points, &occupancy, &field, 0.5);
        assert_eq!(kept.size()[0] as usize + dropped, 41);
        assert_eq!(kept_occupancy.size(), [kept.size()[0]]);
        let kept_x: Vec<f32> = Vec::try_from(kept.select(1, 0)).unwrap();
        for k in 0..41 {
            let p = DVec3::new(xs[3 * k] as f64, 0.0, 0.0);
            let is_kept = kept_x.iter().any(|&x| (x as f64 - p.x).abs() < 1e-6);
            assert_eq!(is_kept, field.lambda(p) < 0.5, "x = {}: lambda {}", p.x, field.lambda(p));
        }
        assert!(dropped > 0 && !kept_x.iter().any(|x| x.abs() < 0.01), "the contact itself is a joint");
        assert!(kept_x.contains(&-1.0), "far from the contact points are kept");
    }
}
