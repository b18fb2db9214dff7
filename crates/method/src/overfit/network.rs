//! The overfitted network and its record: what an overfitted file holds.

use crate::error::MethodError;
use neuform_geometry::Cuboid;
use neuform_model::checkpoint::LoadedModel;
use neuform_model::network::{NearestWeights, NeuFormNet};
use serde::{Deserialize, Serialize};
use tch::{nn, Tensor};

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
    /// Query points per step, on top of `query_points`, drawn where the
    /// shape is known to be empty: in the cube meshes are extracted in
    /// (grown by [`EMPTY_SAMPLING_GROWTH`]) but outside the box that holds the
    /// shape's surface. The prepared uniform samples cover only the
    /// normalised cube, and a part's cuboid may reach out of it (a tilted
    /// back's does by 0.4); unsupervised there, the overfitted network grew
    /// a second sheet behind a real armchair's back (`BENCHMARKS.md`).
    /// Records written before it had none.
    #[serde(default)]
    pub empty_points: usize,
    /// Query points per step, on top of the others, drawn from the
    /// network's own mistakes away from the surface: every
    /// [`MINING_INTERVAL`](super::MINING_INTERVAL) steps points are drawn in
    /// the box around the shape, and those the network puts inside though
    /// they lie farther than [`MINING_MIN_DISTANCE`](super::MINING_MIN_DISTANCE)
    /// from the shape's surface and outside it (its winding number) join a
    /// pool, trained on as empty. A speck of stray surface a few hundredths
    /// across, inside the box but far from the surface, holds about one
    /// uniform sample and no near-surface one, so 400 steps of the prepared
    /// samples never see it, however many there are (README, "The lamp
    /// model's options"). The joint regions left out stay free. 0 is the
    /// paper's sampling; records written before it had none.
    #[serde(default)]
    pub mined_points: usize,
    /// Training points whose unedited blending factor (policy `all`) is at
    /// least this are joint regions, whose ground truth is left out.
    pub joint_threshold: f64,
    /// The share of each step's query points drawn from the joint regions
    /// with the generalizable network's own occupancy there (kernel weights,
    /// the part features overfitting starts from) as their target, in place
    /// of the ground truth the paper leaves out ("trained without ground
    /// truth for any of the joint areas"): 0 is the paper's, nothing is
    /// asked of the overfitted network there. Left free, overfitting
    /// elsewhere reshapes the joint regions too, and a small part that lies
    /// wholly in one (a real armchair's feet, under its seat) vanishes
    /// from the overfitted network although the generalizable network
    /// makes it. Records written before it had none.
    #[serde(default)]
    pub joint_distillation: f64,
    /// Only joint points whose blending factor is at least this are
    /// distilled (and drawn for it); the others stay free. Where lambda is
    /// near 1 NeuForm takes nearly all from the generalizable network, so
    /// what the overfitted side does there barely reaches NeuForm, while in
    /// the blended band below its own extrapolation may serve it better.
    /// At or below `joint_threshold`: every joint point. Records written
    /// before it read as today's default (the container's `serde(default)`),
    /// which with no distillation changes nothing, so that they are reused.
    pub distilled_from: f64,
    /// The nearest-part weights trained towards (and used when blending).
    pub nearest_weights: NearestWeights,
    /// When blending a scaled part, how far in from each face of its cuboid
    /// the overfitted side keeps the original scale (the rest of the part,
    /// its interior, is stretched to fit), each end at most a quarter of the
    /// part: 0 is the paper's uniform `T_i^{-1}`. A uniform stretch carries
    /// the part's own joint band, which overfitting never saw
    /// (`joint_threshold`), out beyond the new joint band; kept ends leave
    /// it where the blending field hands it to the generalizable network
    /// (issue 11, item 4). Used only when blending; records written before
    /// it had none.
    #[serde(default)]
    pub kept_ends: f64,
    /// Steps of fitting the part features `g_i` to the shape before
    /// overfitting, every weight frozen, from the encoder's: the paper's
    /// other way to obtain `g_i` ("an auto-decoder setup with inference
    /// time optimization", Section 3, Shape parameters). The fitted
    /// features are what the generalizable network (and so NeuForm's
    /// joints, and every edit) sees of the shape; 0 keeps the encoder's
    /// alone, the paper's way. 200 by default: on every set measured
    /// (real and structure chairs, harder chair, table and lamp edits)
    /// NeuForm's CD and SDF fell with it (README, "Part features fitted to
    /// the shape"), for 1.6-2x the overfitting time. Records written before
    /// it had none.
    #[serde(default)]
    pub latent_steps: usize,
    /// Adam's step size for the part features, falling like
    /// `learning_rate` to `final_learning_rate_fraction` of itself.
    pub latent_learning_rate: f64,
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
            empty_points: 256,
            mined_points: 0,
            joint_threshold: 0.5,
            joint_distillation: 0.0,
            distilled_from: 0.5,
            nearest_weights: NearestWeights::Kernel,
            kept_ends: 0.0,
            latent_steps: 200,
            latent_learning_rate: 0.1,
            seed: 0,
        }
    }
}

impl OverfitOptions {
    /// These options less what is used only when blending (`kept_ends`):
    /// two option sets that agree here train the same weights, so one
    /// overfitted file serves both.
    pub fn trained(&self) -> Self {
        Self { kept_ends: 0.0, ..self.clone() }
    }

    /// The blending factor joint points are distilled from: `distilled_from`,
    /// and never below `joint_threshold`, under which no point is a joint point.
    pub fn distilled_lambda(&self) -> f64 {
        self.distilled_from.max(self.joint_threshold)
    }
}

/// How much larger than the extraction cube of the frozen cuboids the
/// known-empty points are drawn from, so that moderate edits, which grow
/// the cube, still meet a supervised field.
pub const EMPTY_SAMPLING_GROWTH: f64 = 1.25;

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
    /// IoU on the same points of the generalizable network with the fitted
    /// part features (`OverfitOptions::latent_steps`); none where none were fitted.
    #[serde(default)]
    pub iou_latents_fitted: Option<f64>,
    pub training_points: usize,
    pub joint_points_left_out: usize,
    /// How many points mining found ([`OverfitOptions::mined_points`]), over
    /// all its rounds (0 where it was off).
    #[serde(default)]
    pub mined: usize,
    /// [`neuform_data::prepare::PreparedShape::samples_hash`] of the points it was trained on (0:
    /// unknown, a file from before it was recorded).
    #[serde(default)]
    pub samples: u64,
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

impl Overfitted {
    /// The frozen part set's cuboids.
    pub fn cuboids(&self) -> Vec<Cuboid> {
        self.record.frozen_cuboids.iter().map(|c| Cuboid::from_code(*c)).collect()
    }
}

/// A fresh copy of `generalizable` (weights copied) on its device.
pub(super) fn copy_of(generalizable: &LoadedModel) -> Result<(nn::VarStore, NeuFormNet), MethodError> {
    let mut vs = nn::VarStore::new(generalizable.vs.device());
    let net = NeuFormNet::new(&vs.root(), &generalizable.config.model);
    vs.copy(&generalizable.vs).map_err(|e| MethodError::Overfit(format!("cannot copy the model: {e}")))?;
    Ok((vs, net))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_record_from_before_empty_points_reads_as_none_and_so_is_not_reused() {
        let mut old = serde_json::to_value(OverfitOptions::default()).unwrap();
        old.as_object_mut().unwrap().remove("empty_points");
        let read: OverfitOptions = serde_json::from_value(old).unwrap();
        assert_eq!(read.empty_points, 0);
        assert_ne!(read, OverfitOptions::default(), "a cache check must not take it for today's options");
    }

    #[test]
    fn a_record_from_before_distillation_reads_as_todays_default() {
        let mut old = serde_json::to_value(OverfitOptions::default()).unwrap();
        for field in ["joint_distillation", "distilled_from"] {
            old.as_object_mut().unwrap().remove(field);
        }
        let read: OverfitOptions = serde_json::from_value(old).unwrap();
        assert_eq!(read, OverfitOptions::default(), "overfitted alike, so a cache check must reuse it");
    }
}
