//! Every hyper-parameter of the network and its training, in one TOML file.

use crate::error::ModelError;
use serde::{Deserialize, Serialize};

/// The network's shape (supplement, "Architecture Details").
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ModelConfig {
    /// Width `d` of part latents and query features (paper: 512).
    pub width: i64,
    /// Shared per-point layers of the PointNet part encoder before max-pooling
    /// (paper: 64, 128, 256, 512, 512, 512); two layers of `width` follow it.
    pub encoder_layers: Vec<i64>,
    /// Self-attention blocks of the part-mixing network (paper: 4).
    pub mixing_blocks: usize,
    /// Cross-attention blocks of the part-query network (paper: 4).
    pub query_blocks: usize,
    /// Attention heads (paper: 8).
    pub heads: i64,
    /// Feed-forward width as a multiple of `width`.
    pub ffn_ratio: i64,
    /// Hidden width of the occupancy head f^o (paper: 512).
    pub occupancy_hidden: i64,
    /// Frequency factor of the SIREN-style positional encoding sin(w0 * Linear(x)),
    /// first layer initialised in U(-1/3, 1/3). SIREN's 30: fitting one chair,
    /// the loss after 150 steps was 0.18 with 30 and 0.41 with 10.
    pub positional_w0: f64,
    /// Radius of the triweight kernel (paper: 0.35).
    pub rho: f64,
    /// Most parts a shape may have.
    pub max_parts: usize,
    /// The frame part points and query points enter the networks in
    /// (issue 11, item 2). Left out of the file when unscaled, so that the
    /// models made before it keep their config and content hash.
    #[serde(default, skip_serializing_if = "PartFrames::is_unscaled")]
    pub frames: PartFrames,
    /// The least divisor of a scaled frame's axis ([`FrameMap`]). Left out
    /// of the file at [`SCALED_FRAME_MIN_HALF_SIZE`], the value the first
    /// scaled models were trained with, so that they keep their config and
    /// content hash.
    #[serde(default = "default_frame_min_half_size", skip_serializing_if = "is_default_frame_min_half_size")]
    pub frame_min_half_size: f64,
}

fn default_frame_min_half_size() -> f64 {
    SCALED_FRAME_MIN_HALF_SIZE
}

fn is_default_frame_min_half_size(v: &f64) -> bool {
    *v == SCALED_FRAME_MIN_HALF_SIZE
}

/// How a point enters the networks relative to its part's cuboid. The paper
/// writes the overfitted occupancy of an edited part as
/// `sigma_hat(T^-1 x)` and says part points are taken "in the local
/// coordinate frame of the cuboid", which leaves open whether that frame is
/// scaled by the cuboid's size.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PartFrames {
    /// Rotated and centred on the cuboid, in the shape's units: a part's
    /// features `g_i` and its queries know its size from the points.
    #[default]
    Unscaled,
    /// Rotated, centred and divided per axis by the cuboid's half sizes
    /// (at least [`SCALED_FRAME_MIN_HALF_SIZE`]): the cuboid is the unit
    /// cube, so a part's features say nothing of its size, which only the
    /// cuboid codes carry, and a scaled cuboid stretches what the query
    /// network sees with it.
    Scaled,
}

/// The least divisor of a scaled frame's axis, unless a config names
/// another (`frame_min_half_size`). Thin panels and bars have half sizes of
/// 0.005-0.02 in the normalised frame; dividing by those would put points a
/// kernel radius (0.35) away at 17-70 cuboid units, far beyond the range of
/// the positional encoding's training. At 0.05 they stay within about 8.
pub const SCALED_FRAME_MIN_HALF_SIZE: f64 = 0.05;

/// How a point in a cuboid's local frame enters the networks: the frames
/// and, in scaled frames, the least divisor of an axis. Along an axis
/// divided by `d` the positional encoding's frequencies are `1 / d` times
/// what they are in the shape's units, so the floor also bounds how fine a
/// thin part's field can vary.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FrameMap {
    pub frames: PartFrames,
    pub min_half_size: f64,
}

impl FrameMap {
    pub const UNSCALED: FrameMap = FrameMap { frames: PartFrames::Unscaled, min_half_size: SCALED_FRAME_MIN_HALF_SIZE };

    pub fn scaled(min_half_size: f64) -> Self {
        FrameMap { frames: PartFrames::Scaled, min_half_size }
    }
}

/// For logs: "unscaled frames" or "scaled frames (least divisor 0.15)".
impl std::fmt::Display for FrameMap {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self.frames {
            PartFrames::Unscaled => f.write_str("unscaled frames"),
            PartFrames::Scaled => write!(f, "scaled frames (least divisor {})", self.min_half_size),
        }
    }
}

impl PartFrames {
    pub fn is_unscaled(&self) -> bool {
        *self == PartFrames::Unscaled
    }
}

impl ModelConfig {
    /// Whether weights made for `other` fit this config: every setting but
    /// the frames the same. Frames change what the weights see, not their
    /// shapes, so a model can be fine-tuned from weights trained in the
    /// other frames (`neuform train --init`).
    pub fn same_weights_as(&self, other: &ModelConfig) -> bool {
        ModelConfig { frames: self.frames, frame_min_half_size: self.frame_min_half_size, ..other.clone() } == *self
    }

    /// How this model's networks take points in a cuboid's frame. Unscaled
    /// frames divide by nothing, so their floor is always the one of
    /// [`FrameMap::UNSCALED`]: two maps are equal when they map alike.
    pub fn frame_map(&self) -> FrameMap {
        match self.frames {
            PartFrames::Unscaled => FrameMap::UNSCALED,
            PartFrames::Scaled => FrameMap::scaled(self.frame_min_half_size),
        }
    }

    /// The CPU default: width 128.
    pub fn small() -> Self {
        Self {
            width: 128,
            encoder_layers: vec![64, 128, 128, 128, 128, 128],
            mixing_blocks: 4,
            query_blocks: 4,
            heads: 8,
            ffn_ratio: 2,
            occupancy_hidden: 256,
            positional_w0: 30.0,
            rho: 0.35,
            max_parts: 16,
            frames: PartFrames::Unscaled,
            frame_min_half_size: SCALED_FRAME_MIN_HALF_SIZE,
        }
    }

    /// The paper's sizes (512, 4 blocks, 8 heads).
    pub fn paper() -> Self {
        Self {
            width: 512,
            encoder_layers: vec![64, 128, 256, 512, 512, 512],
            ffn_ratio: 4,
            occupancy_hidden: 512,
            ..Self::small()
        }
    }

    pub fn preset(name: &str) -> Option<Self> {
        match name {
            "small" => Some(Self::small()),
            "paper" => Some(Self::paper()),
            _ => None,
        }
    }

    pub fn validate(&self) -> Result<(), ModelError> {
        if self.width <= 0 || self.heads <= 0 || self.width % self.heads != 0 {
            return Err(ModelError::Config(format!(
                "width {} must be a positive multiple of heads {}",
                self.width, self.heads
            )));
        }
        if self.encoder_layers.is_empty() || self.encoder_layers.iter().any(|&w| w <= 0) {
            return Err(ModelError::Config("encoder_layers must be a non-empty list of positive widths".into()));
        }
        if self.rho.is_nan()
            || self.rho <= 0.0
            || self.max_parts < 2
            || self.ffn_ratio <= 0
            || self.occupancy_hidden <= 0
        {
            return Err(ModelError::Config(
                "rho, ffn_ratio and occupancy_hidden must be positive and max_parts at least 2".into(),
            ));
        }
        if !(self.frame_min_half_size.is_finite() && self.frame_min_half_size > 0.0) {
            return Err(ModelError::Config(format!(
                "frame_min_half_size {} must be a length above 0",
                self.frame_min_half_size
            )));
        }
        Ok(())
    }
}

/// Training (paper, "Training details"; supplement).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct TrainConfig {
    pub learning_rate: f64,
    /// Exponential decay of the learning rate per epoch (paper: 0.994).
    pub decay_per_epoch: f64,
    /// Linear warm-up over the run's first this many steps (0: none). A
    /// fresh optimizer on trained weights (`neuform train --init`) otherwise
    /// takes steps of the full learning rate from its first one, whatever
    /// the gradients' scale.
    pub warmup_steps: u64,
    /// Cosine annealing (0: none): over this many steps in all the learning
    /// rate falls along a half cosine from its scheduled value to zero, and
    /// the run ends there. The low-rate end is where a network settles into
    /// what the higher rate only circled; see [`crate::train::learning_rate`].
    pub cosine_steps: u64,
    pub epochs: usize,
    /// Shapes per optimizer step (paper: 1).
    pub batch_shapes: usize,
    /// Query points per shape per step (paper: 4096).
    pub query_points: usize,
    /// Fraction of them drawn from the uniform set (paper: 12.5%).
    pub uniform_fraction: f64,
    /// Encoder points per part per step (paper: 4096 of the 5000).
    pub encoder_points: usize,
    /// Held-out shapes for validation IoU (taken from the end of the sorted list).
    pub validation_shapes: usize,
    /// Uniform points per validation shape for the IoU.
    pub validation_points: usize,
    pub seed: u64,
    /// Stop after this many minutes (0: no limit), keeping the last checkpoint.
    pub time_limit_minutes: f64,
    /// Stop after this many optimizer steps in all (0: no limit), keeping a
    /// checkpoint there.
    pub max_steps: u64,
    /// Write a checkpoint every this many steps (and at every epoch's end).
    pub checkpoint_every: usize,
    /// libtorch threads (0: all cores).
    pub threads: usize,
}

impl Default for TrainConfig {
    fn default() -> Self {
        Self {
            learning_rate: 1e-4,
            decay_per_epoch: 0.994,
            warmup_steps: 0,
            cosine_steps: 0,
            epochs: 100,
            batch_shapes: 1,
            query_points: 4096,
            uniform_fraction: 0.125,
            encoder_points: 4096,
            validation_shapes: 8,
            validation_points: 20_000,
            seed: 0,
            time_limit_minutes: 0.0,
            max_steps: 0,
            checkpoint_every: 200,
            threads: 0,
        }
    }
}

/// The whole file: `[model]` and `[train]`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Config {
    pub model: ModelConfig,
    #[serde(default)]
    pub train: TrainConfig,
}

impl Config {
    pub fn from_toml(text: &str) -> Result<Self, ModelError> {
        let c: Config = toml::from_str(text).map_err(|e| ModelError::Config(e.to_string()))?;
        c.model.validate()?;
        Ok(c)
    }

    pub fn to_toml(&self) -> String {
        toml::to_string_pretty(self).expect("plain values")
    }
}
