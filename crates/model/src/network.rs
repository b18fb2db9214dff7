//! NeuForm's generalizable part-aware occupancy network (paper, Section
//! "Generalizable Shape Representation"; supplement, "Architecture Details"):
//!
//! - part encoder `h`: a PointNet over each part's points (local position +
//!   SDF gradient) giving `g_i`;
//! - part mixing `f^m`: `p'_i = g_i + c_i` (a 3-layer MLP of the cuboid),
//!   then self-attention blocks across parts, giving `p_i`;
//! - part query `f^x`: run once per part `i`, a learned positional encoding of
//!   the query point in the cuboid's frame, then cross-attention blocks to the
//!   memory `p_j + b_0 (j != i), p_i + b_1`, giving `q_i(x)`;
//! - triweight aggregation `sum_i w_i(x) q_i(x)` (Eq. 4, not normalised) over
//!   the parts whose weight is non-zero, and `f^o`, a 2-layer MLP to a logit.
//!
//! Blocks are pre-norm (LayerNorm → attention → residual, LayerNorm → FFN →
//! residual). Per-shape work (latents, and the keys and values of every
//! part's memory in every block) is done once in [`ShapeContext`], not per
//! point. Variables live under the paths `encoder`, `mixing`, `query` and
//! `occupancy`, so that a copy of `query` and `occupancy` can be overfitted.

use crate::config::{FrameMap, ModelConfig, PartFrames};
use crate::precision::{addmm, linear};
use crate::profile;
use tch::nn::{self, Module};
use tch::{Device, Kind, Tensor};

/// Softmax over the last dimension, written out (`exp(s - max) / sum`):
/// libtorch 2.11's CPU softmax is slow when that dimension is as short as
/// a part set (8 parts): on (2270, 8, 8) scores it took 1.5-1.9 ms where
/// these three operations take 0.31 ms (2 threads), which made it the
/// largest single cost of the query network's attention.
pub fn softmax_last(scores: &Tensor) -> Tensor {
    let e = (scores - scores.amax([-1i64].as_slice(), true)).exp();
    let sum = e.sum_dim_intlist([-1i64].as_slice(), true, Kind::Float);
    e / sum
}

/// The last layer of every residual branch starts at zero, so that each
/// block starts as the identity: measured here, with default initialisation
/// the four cross-attention blocks drowned the positional signal and one
/// shape's loss stayed at the prior's (0.64 after 300 steps at 1e-3; 0.48
/// without the blocks).
fn zero_init() -> nn::LinearConfig {
    nn::LinearConfig { ws_init: nn::Init::Const(0.0), bs_init: Some(nn::Init::Const(0.0)), bias: true }
}

/// Multi-head attention projections.
#[derive(Debug)]
pub(crate) struct Attention {
    pub(crate) q: nn::Linear,
    pub(crate) k: nn::Linear,
    pub(crate) v: nn::Linear,
    pub(crate) o: nn::Linear,
    pub(crate) heads: i64,
}

impl Attention {
    fn new(p: nn::Path, d: i64, heads: i64) -> Self {
        let c = Default::default;
        Self {
            q: nn::linear(&p / "q", d, d, c()),
            k: nn::linear(&p / "k", d, d, c()),
            v: nn::linear(&p / "v", d, d, c()),
            o: nn::linear(&p / "o", d, d, zero_init()),
            heads,
        }
    }

    /// Attention of `queries` (P, d) to one memory's keys and values (n, d),
    /// already projected.
    fn attend(&self, queries: &Tensor, keys: &Tensor, values: &Tensor) -> Tensor {
        let (p, d) = queries.size2().unwrap();
        let n = keys.size()[0];
        let dh = d / self.heads;
        let q = self.q.forward(queries).view([p, self.heads, dh]);
        let k = keys.view([n, self.heads, dh]);
        let v = values.view([n, self.heads, dh]);
        let scores = Tensor::einsum("phd,nhd->phn", &[q, k], None::<i64>) / (dh as f64).sqrt();
        let att = softmax_last(&scores);
        let out = Tensor::einsum("phn,nhd->phd", &[att, v], None::<i64>).reshape([p, d]);
        self.o.forward(&out)
    }
}

#[derive(Debug)]
pub(crate) struct FeedForward {
    pub(crate) norm: nn::LayerNorm,
    pub(crate) a: nn::Linear,
    pub(crate) b: nn::Linear,
}

impl FeedForward {
    fn new(p: nn::Path, d: i64, ratio: i64) -> Self {
        Self {
            norm: nn::layer_norm(&p / "norm", vec![d], Default::default()),
            a: nn::linear(&p / "a", d, d * ratio, Default::default()),
            b: nn::linear(&p / "b", d * ratio, d, zero_init()),
        }
    }

    fn residual(&self, x: &Tensor) -> Tensor {
        x + linear(&self.b, &linear(&self.a, &self.norm.forward(x)).gelu("none"))
    }
}

/// A self-attention block over the parts of one shape (f^m).
#[derive(Debug)]
pub(crate) struct SelfBlock {
    pub(crate) norm: nn::LayerNorm,
    pub(crate) attention: Attention,
    pub(crate) ffn: FeedForward,
}

impl SelfBlock {
    fn new(p: nn::Path, c: &ModelConfig) -> Self {
        Self {
            norm: nn::layer_norm(&p / "norm", vec![c.width], Default::default()),
            attention: Attention::new(&p / "attention", c.width, c.heads),
            ffn: FeedForward::new(&p / "ffn", c.width, c.ffn_ratio),
        }
    }

    fn forward(&self, x: &Tensor) -> Tensor {
        let h = self.norm.forward(x);
        let k = self.attention.k.forward(&h);
        let v = self.attention.v.forward(&h);
        let x = x + self.attention.attend(&h, &k, &v);
        self.ffn.residual(&x)
    }
}

/// A cross-attention block from query points to a part memory (f^x).
#[derive(Debug)]
pub(crate) struct CrossBlock {
    pub(crate) norm_query: nn::LayerNorm,
    pub(crate) norm_memory: nn::LayerNorm,
    pub(crate) attention: Attention,
    pub(crate) ffn: FeedForward,
}

impl CrossBlock {
    fn new(p: nn::Path, c: &ModelConfig) -> Self {
        Self {
            norm_query: nn::layer_norm(&p / "norm_query", vec![c.width], Default::default()),
            norm_memory: nn::layer_norm(&p / "norm_memory", vec![c.width], Default::default()),
            attention: Attention::new(&p / "attention", c.width, c.heads),
            ffn: FeedForward::new(&p / "ffn", c.width, c.ffn_ratio),
        }
    }

    /// The block's attention to memories (m, n, d), folded into its query
    /// and output projections: per-shape constants (see [`AttentionMemory`]).
    fn memory(&self, memories: &Tensor) -> AttentionMemory {
        let h = self.norm_memory.forward(memories);
        let a = &self.attention;
        let (keys, values) = (a.k.forward(&h), a.v.forward(&h));
        let (m, n, d) = keys.size3().unwrap();
        let heads = a.heads;
        let dh = d / heads;
        let scale = 1.0 / (dh as f64).sqrt();
        let keys = keys.view([m, n, heads, dh]);
        let values = values.view([m, n, heads, dh]);
        let wq = a.q.ws.view([heads, dh, d]);
        let bq = a.q.bs.as_ref().expect("attention projections have biases").view([heads, dh]);
        let wo = a.o.ws.view([d, heads, dh]);
        let scores = Tensor::einsum("mnhe,hec->mchn", &[&keys, &wq], None::<i64>).reshape([m, d, heads * n]) * scale;
        let score_bias = Tensor::einsum("mnhe,he->mhn", &[&keys, &bq], None::<i64>).reshape([m, heads * n]) * scale;
        let readout = Tensor::einsum("mnhe,che->mhnc", &[&values, &wo], None::<i64>).reshape([m, heads * n, d]);
        AttentionMemory { scores, score_bias, readout, heads }
    }

    /// Points (P, d) through the block, attending to memory `part` of `memory`.
    fn forward(&self, x: &Tensor, memory: &AttentionMemory, part: i64) -> Tensor {
        let x = {
            let _s = profile::span("f^x attention");
            x + memory.attend(&self.norm_query.forward(x), part, &self.attention.o)
        };
        let _s = profile::span("f^x feed-forward");
        self.ffn.residual(&x)
    }

    /// The plain form of [`CrossBlock::forward`] (keys and values projected
    /// per memory, then multi-head attention): the reference the folded
    /// form must equal.
    #[cfg(test)]
    fn forward_unfolded(&self, x: &Tensor, memory: &Tensor) -> Tensor {
        let h = self.norm_memory.forward(memory);
        let (k, v) = (self.attention.k.forward(&h), self.attention.v.forward(&h));
        let x = x + self.attention.attend(&self.norm_query.forward(x), &k, &v);
        self.ffn.residual(&x)
    }
}

/// One cross-attention block's view of a part set's memories, folded into
/// the block's projections. Attention of points `h` (P, d) to memory `i`
/// is `softmax_heads(h W_q^T K_i^T / sqrt(d_h) + b_q K_i^T / sqrt(d_h)) V_i W_o^T + b_o`
/// with the keys `K_i` and values `V_i` of one head in each head's block;
/// both products with the memory are per-shape constants, so per point a
/// block costs one (d → heads·n) and one (heads·n → d) matrix product
/// instead of the query and output projections (d → d each) and two small
/// batched products per head. Exact up to rounding (tested against the
/// plain form).
pub struct AttentionMemory {
    /// (m, d, heads·n): `W_q^T` times each memory's keys, over `sqrt(d_h)`.
    pub scores: Tensor,
    /// (m, heads·n): `b_q` times the keys, over `sqrt(d_h)`.
    pub score_bias: Tensor,
    /// (m, heads·n, d): each memory's values times `W_o^T`.
    pub readout: Tensor,
    pub heads: i64,
}

impl AttentionMemory {
    /// The attention output (P, d) of normalised points `h` (P, d) to memory `part`.
    fn attend(&self, h: &Tensor, part: i64, output: &nn::Linear) -> Tensor {
        let p = h.size()[0];
        let hn = self.score_bias.size()[1];
        let scores = addmm(&self.score_bias.get(part), h, &self.scores.get(part));
        let att = softmax_last(&scores.view([p, self.heads, hn / self.heads])).view([p, hn]);
        let bias = output.bs.as_ref().expect("attention projections have biases");
        addmm(bias, &att, &self.readout.get(part))
    }
}

/// The part-query network f^x.
#[derive(Debug)]
pub struct QueryNetwork {
    pub(crate) encode: nn::Linear,
    pub(crate) mix: nn::Linear,
    pub(crate) w0: f64,
    /// Indicator features: `b_0` for the other parts, `b_1` for the queried one.
    pub(crate) b0: Tensor,
    pub(crate) b1: Tensor,
    pub(crate) blocks: Vec<CrossBlock>,
    pub(crate) norm_out: nn::LayerNorm,
}

impl QueryNetwork {
    fn new(p: nn::Path, c: &ModelConfig) -> Self {
        let d = c.width;
        // SIREN's first-layer initialisation keeps w0 * (W x) in a few periods.
        let encode = nn::linear(
            &p / "encode",
            3,
            d,
            nn::LinearConfig { ws_init: nn::Init::Uniform { lo: -1.0 / 3.0, up: 1.0 / 3.0 }, ..Default::default() },
        );
        Self {
            encode,
            mix: nn::linear(&p / "mix", d, d, Default::default()),
            w0: c.positional_w0,
            b0: p.var("b0", &[d], nn::Init::Randn { mean: 0.0, stdev: 0.02 }),
            b1: p.var("b1", &[d], nn::Init::Randn { mean: 0.0, stdev: 0.02 }),
            blocks: (0..c.query_blocks).map(|k| CrossBlock::new(&p / format!("block{k}"), c)).collect(),
            norm_out: nn::layer_norm(&p / "norm_out", vec![d], Default::default()),
        }
    }

    /// `pi(x)`: the learned positional encoding of local points (P, 3).
    fn positional(&self, local: &Tensor) -> Tensor {
        linear(&self.mix, &(self.encode.forward(local) * self.w0).sin())
    }

    /// The memories of every part: memory `i` is the latents plus `b_0`,
    /// with `b_1` instead on row `i`. Shape (n, n, d).
    pub fn memories(&self, latents: &Tensor) -> Tensor {
        let n = latents.size()[0];
        let eye = Tensor::eye(n, (Kind::Float, latents.device())).unsqueeze(-1);
        let base = (latents + &self.b0).unsqueeze(0).expand([n, n, -1], false);
        base + eye * (&self.b1 - &self.b0)
    }

    /// Per block, the attention to every part's memory, folded (per shape).
    pub fn attention_memories(&self, latents: &Tensor) -> Vec<AttentionMemory> {
        let memories = self.memories(latents);
        self.blocks.iter().map(|b| b.memory(&memories)).collect()
    }

    /// `q_i(x)` for local points (P, 3) of part `part`.
    pub fn forward(&self, local: &Tensor, part: i64, memories: &[AttentionMemory]) -> Tensor {
        let mut h = {
            let _s = profile::span("f^x positional encoding");
            self.positional(local)
        };
        for (block, memory) in self.blocks.iter().zip(memories) {
            h = block.forward(&h, memory, part);
        }
        let _s = profile::span("f^x output norm");
        self.norm_out.forward(&h)
    }
}

/// The global occupancy network f^o.
#[derive(Debug)]
pub struct OccupancyNetwork {
    pub(crate) a: nn::Linear,
    pub(crate) b: nn::Linear,
}

impl OccupancyNetwork {
    fn new(p: nn::Path, c: &ModelConfig) -> Self {
        Self {
            a: nn::linear(&p / "a", c.width, c.occupancy_hidden, Default::default()),
            b: nn::linear(&p / "b", c.occupancy_hidden, 1, Default::default()),
        }
    }

    /// Logits (N) of aggregated features (N, d).
    pub fn forward(&self, aggregated: &Tensor) -> Tensor {
        let _s = profile::span("f^o");
        self.b.forward(&linear(&self.a, aggregated).relu()).squeeze_dim(-1)
    }
}

/// A part set as tensors: cuboids (n, 12: centre, size, 6-d rotation) and
/// encoder points (n, m, 6: local position, local SDF gradient).
pub struct PartSet {
    pub cuboids: Tensor,
    pub points: Tensor,
    /// (n, 3) the half sizes of the cuboids the points are expressed in:
    /// those of `cuboids`, except for an edited configuration, whose points
    /// are its original's (edit-supervised training).
    pub point_half_sizes: Tensor,
}

impl PartSet {
    /// A part set whose points are in the frames of its own cuboids.
    pub fn new(cuboids: Tensor, points: Tensor) -> Self {
        Self { point_half_sizes: half_sizes(&cuboids), cuboids, points }
    }
}

/// Half sizes (n, 3) of cuboid codes (n, 12).
pub fn half_sizes(codes: &Tensor) -> Tensor {
    codes.narrow(1, 3, 3) * 0.5
}

/// What a scaled frame divides each axis by: the half size, at least
/// `min_half_size` ([`FrameMap`]).
pub fn scaled_frame_divisor(half_sizes: &Tensor, min_half_size: f64) -> Tensor {
    half_sizes.clamp_min(min_half_size)
}

/// Local points (..., n, 3) of cuboids with half sizes (n, 3) as the query
/// network takes them under `map` ([`FrameMap`]).
pub fn frame_coordinates(local: &Tensor, half_sizes: &Tensor, map: FrameMap) -> Tensor {
    match map.frames {
        PartFrames::Unscaled => local.shallow_clone(),
        PartFrames::Scaled => local / scaled_frame_divisor(half_sizes, map.min_half_size),
    }
}

/// Encoder points (n, m, 6) in the local frames of cuboids with half sizes
/// (n, 3) as the encoder takes them under `frames`. In a scaled frame the
/// SDF gradient is the gradient with respect to the scaled coordinates
/// (times the divisor per axis), rescaled to its original length so that
/// only its direction changes.
pub fn encoder_input(points: &Tensor, half_sizes: &Tensor, map: FrameMap) -> Tensor {
    match map.frames {
        PartFrames::Unscaled => points.shallow_clone(),
        PartFrames::Scaled => {
            let d = scaled_frame_divisor(half_sizes, map.min_half_size).unsqueeze(1);
            let position = points.narrow(2, 0, 3) / &d;
            let gradient = points.narrow(2, 3, 3);
            let length = gradient.norm_scalaropt_dim(2.0, [2], true);
            let scaled = &gradient * &d;
            let scaled_length = scaled.norm_scalaropt_dim(2.0, [2], true).clamp_min(1e-12);
            Tensor::cat(&[position, scaled * (length / scaled_length)], 2)
        }
    }
}

/// The cuboid geometry the weights and local frames need, as tensors.
pub struct CuboidFrames {
    pub centers: Tensor,
    /// Rotations (n, 3, 3), columns the local axes.
    pub rotations: Tensor,
    pub half_sizes: Tensor,
}

impl CuboidFrames {
    /// From the 12-d cuboid codes (n, 12).
    pub fn from_codes(codes: &Tensor) -> Self {
        let centers = codes.narrow(1, 0, 3);
        let half_sizes = half_sizes(codes);
        let a = codes.narrow(1, 6, 3);
        let b = codes.narrow(1, 9, 3);
        // Gram-Schmidt, as Cuboid::rotation_from_6d.
        let a = &a / a.norm_scalaropt_dim(2.0, [1], true);
        let b = &b - &a * (&a * &b).sum_dim_intlist([1i64].as_slice(), true, Kind::Float);
        let b = &b / b.norm_scalaropt_dim(2.0, [1], true);
        let c = a.cross(&b, 1);
        let rotations = Tensor::stack(&[a, b, c], 2);
        Self { centers, rotations, half_sizes }
    }

    /// Query points (N, 3) in every cuboid's frame: (N, n, 3).
    pub fn local(&self, x: &Tensor) -> Tensor {
        let d = x.unsqueeze(1) - self.centers.unsqueeze(0);
        Tensor::einsum("pnj,nji->pni", &[d, self.rotations.shallow_clone()], None::<i64>)
    }

    /// World points (N, n, 3) of local points (N, n, 3), each in its own
    /// cuboid's frame: the inverse of [`CuboidFrames::local`].
    pub fn world(&self, local: &Tensor) -> Tensor {
        Tensor::einsum("pni,nji->pnj", &[local.shallow_clone(), self.rotations.shallow_clone()], None::<i64>)
            + self.centers.unsqueeze(0)
    }

    /// Exact signed distances of local points (N, n, 3) to the boxes: (N, n).
    pub fn signed_distance(&self, local: &Tensor) -> Tensor {
        box_signed_distance(local, &self.half_sizes)
    }
}

/// Exact signed distances of local points (N, n, 3) to boxes of half sizes (n, 3): (N, n).
pub fn box_signed_distance(local: &Tensor, half_sizes: &Tensor) -> Tensor {
    let q = local.abs() - half_sizes.unsqueeze(0);
    let outside = q.clamp_min(0.0).norm_scalaropt_dim(2.0, [2], false);
    let inside = q.amax([2i64].as_slice(), false).clamp_max(0.0);
    outside + inside
}

/// The overfitted network's aggregation weights (Section "Overfitted Shape
/// Representation"): only the nearest part counts, either with weight 1
/// everywhere (the paper's indicator, `OneHot`) or with its triweight
/// kernel weight (`Kernel`, 1 inside its cuboid, 0 beyond rho, as the
/// generalizable network has it). Both make the occupancy depend on the
/// nearest part alone. Measured on procedural chair edits, the indicator's
/// weight of 1 far from every cuboid, where the generalizable network's
/// features were never trained (their weight was 0), left floating blobs
/// that overfitting did not remove; see ARCHITECTURE.md.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Default, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum NearestWeights {
    OneHot,
    #[default]
    Kernel,
}

/// Nearest-part weights (N, n) from signed distances (N, n) to the cuboids
/// the nearest part is chosen among, and to the overfitted network's own
/// (frozen) cuboids, which the kernel is taken of.
pub fn nearest_weights(
    signed_distance: &Tensor,
    own_signed_distance: &Tensor,
    rho: f64,
    mode: NearestWeights,
) -> Tensor {
    let one_hot = signed_distance.argmin(1, false).one_hot(signed_distance.size()[1]).to_kind(Kind::Float);
    match mode {
        NearestWeights::OneHot => one_hot,
        NearestWeights::Kernel => one_hot * triweight(own_signed_distance, rho),
    }
}

/// Triweight weights (Eq. 4) of signed distances.
pub fn triweight(signed_distance: &Tensor, rho: f64) -> Tensor {
    let t = signed_distance.clamp(0.0, rho) / rho;
    let u: Tensor = 1.0 - &t * &t;
    &u * &u * &u
}

/// Per-shape constants: part latents `p_i`, every block's attention to
/// every part's memory, and the cuboid frames.
pub struct ShapeContext {
    pub latents: Tensor,
    pub attention: Vec<AttentionMemory>,
    pub frames: CuboidFrames,
}

/// The whole generalizable network.
#[derive(Debug)]
pub struct NeuFormNet {
    pub config: ModelConfig,
    pub(crate) encoder_points: Vec<nn::Linear>,
    pub(crate) encoder_head: [nn::Linear; 2],
    pub(crate) cuboid_mlp: [nn::Linear; 3],
    pub(crate) mixing: Vec<SelfBlock>,
    pub query: QueryNetwork,
    pub occupancy: OccupancyNetwork,
}

impl NeuFormNet {
    pub fn new(root: &nn::Path, config: &ModelConfig) -> Self {
        let c = config;
        let d = c.width;
        let enc = root / "encoder";
        let mut encoder_points = Vec::new();
        let mut input = 6;
        for (k, &w) in c.encoder_layers.iter().enumerate() {
            encoder_points.push(nn::linear(&enc / format!("point{k}"), input, w, Default::default()));
            input = w;
        }
        let encoder_head = [
            nn::linear(&enc / "head0", input, d, Default::default()),
            nn::linear(&enc / "head1", d, d, Default::default()),
        ];
        let mix = root / "mixing";
        let cuboid_mlp = [
            nn::linear(&mix / "cuboid0", 12, d, Default::default()),
            nn::linear(&mix / "cuboid1", d, d, Default::default()),
            nn::linear(&mix / "cuboid2", d, d, Default::default()),
        ];
        let mixing = (0..c.mixing_blocks).map(|k| SelfBlock::new(&mix / format!("block{k}"), c)).collect();
        Self {
            config: c.clone(),
            encoder_points,
            encoder_head,
            cuboid_mlp,
            mixing,
            query: QueryNetwork::new(root / "query", c),
            occupancy: OccupancyNetwork::new(root / "occupancy", c),
        }
    }

    /// The device the weights live on.
    pub fn query_device(&self) -> Device {
        self.query.b0.device()
    }

    /// `g_i = h(points_i)`: (n, m, 6) → (n, d), of points in the local
    /// frames of cuboids with half sizes `half_sizes` (n, 3).
    ///
    /// Where gradients are recorded (training), the max pooling decides
    /// the work: it passes each channel's gradient to the one point that
    /// attains the channel's maximum, so the per-point layers are run over
    /// every point without recording, to find those points, and again with
    /// recording over them alone (at most one per channel of the last
    /// layer: 128 of the 4,096 points of a part in the small preset). The
    /// pooled features and every gradient are those of the plain pass
    /// (tested against it, [`NeuFormNet::encode_parts_plain`]).
    pub fn encode_parts(&self, points: &Tensor, half_sizes: &Tensor) -> Tensor {
        let input = encoder_input(points, half_sizes, self.config.frame_map());
        // A view of a weight requires gradients only where they are recorded.
        let records = self.encoder_points[0].ws.narrow(0, 0, 1).requires_grad();
        let pooled = if records {
            let winners = tch::no_grad(|| self.per_point_unrecorded(&input).argmax(1, false));
            let (n, channels) = winners.size2().unwrap();
            let width = input.size()[2];
            let picked = input.gather(1, &winners.unsqueeze(-1).expand([n, channels, width], false), false);
            // A point that wins several channels appears once per channel;
            // amax shares each channel's gradient among its equal copies,
            // which add up to the one point's.
            self.per_point(&picked).amax([1i64].as_slice(), false)
        } else {
            self.per_point_unrecorded(&input).amax([1i64].as_slice(), false)
        };
        self.encoder_head_forward(&pooled)
    }

    /// [`NeuFormNet::encode_parts`] recording every point's layers: the
    /// reference its gradients must equal.
    pub fn encode_parts_plain(&self, points: &Tensor, half_sizes: &Tensor) -> Tensor {
        let input = encoder_input(points, half_sizes, self.config.frame_map());
        self.encoder_head_forward(&self.per_point(&input).amax([1i64].as_slice(), false))
    }

    /// The encoder's shared per-point layers: (n, m, 6) → (n, m, C).
    fn per_point(&self, input: &Tensor) -> Tensor {
        self.encoder_points.iter().fold(input.shallow_clone(), |h, l| linear(l, &h).relu())
    }

    /// [`NeuFormNet::per_point`] where nothing is recorded: rows flattened
    /// into one product with the bias per layer and the ReLU in place
    /// (about 1.15x the training steps per second of the small preset).
    fn per_point_unrecorded(&self, input: &Tensor) -> Tensor {
        let (n, m, width) = input.size3().unwrap();
        let mut h = input.reshape([n * m, width]);
        for l in &self.encoder_points {
            h = match &l.bs {
                Some(b) => addmm(b, &h, &l.ws.tr()),
                None => linear(l, &h),
            };
            let _ = h.relu_();
        }
        h.view([n, m, -1])
    }

    fn encoder_head_forward(&self, pooled: &Tensor) -> Tensor {
        linear(&self.encoder_head[1], &linear(&self.encoder_head[0], pooled).relu())
    }

    /// `p_i = f^m(P_i | P)`: latents (n, d) from `g` (n, d) and cuboid codes (n, 12).
    pub fn mix_parts(&self, g: &Tensor, cuboids: &Tensor) -> Tensor {
        let c =
            self.cuboid_mlp[2].forward(&self.cuboid_mlp[1].forward(&self.cuboid_mlp[0].forward(cuboids).relu()).relu());
        let mut p = g + c;
        for b in &self.mixing {
            p = b.forward(&p);
        }
        p
    }

    /// Everything per shape: done once, whatever the number of query points.
    pub fn context(&self, parts: &PartSet) -> ShapeContext {
        let latents = self.mix_parts(&self.encode_parts(&parts.points, &parts.point_half_sizes), &parts.cuboids);
        self.context_from_latents(latents, &parts.cuboids)
    }

    /// A context from given latents (frozen ones, for overfitting).
    pub fn context_from_latents(&self, latents: Tensor, cuboids: &Tensor) -> ShapeContext {
        let attention = self.query.attention_memories(&latents);
        ShapeContext { latents, attention, frames: CuboidFrames::from_codes(cuboids) }
    }

    /// Occupancy logits (N) at world points (N, 3), evaluating f^x only for
    /// the (point, part) pairs whose triweight weight is non-zero. Exact:
    /// the other pairs add zero to the sum.
    pub fn logits(&self, ctx: &ShapeContext, x: &Tensor) -> Tensor {
        let (local, w) = {
            let _s = profile::span("frames and weights");
            let local = ctx.frames.local(x);
            let w = triweight(&ctx.frames.signed_distance(&local), self.config.rho);
            (local, w)
        };
        self.logits_with_weights(ctx, &local, &w)
    }

    /// As [`NeuFormNet::logits`] with given aggregation weights (N, n), at
    /// points `local` (N, n, 3) in every cuboid's frame ([`CuboidFrames::local`]).
    pub fn logits_with_weights(&self, ctx: &ShapeContext, local: &Tensor, weights: &Tensor) -> Tensor {
        let local = frame_coordinates(local, &ctx.frames.half_sizes, self.config.frame_map());
        let (npts, nparts) = weights.size2().unwrap();
        let mut aggregated = Tensor::zeros([npts, self.config.width], (Kind::Float, local.device()));
        for i in 0..nparts {
            let gather = profile::span("gather (point, part) pairs");
            let wi = weights.select(1, i);
            let idx = wi.gt(0.0).nonzero().squeeze_dim(-1);
            if idx.size()[0] == 0 {
                continue;
            }
            let li = local.select(1, i).index_select(0, &idx);
            drop(gather);
            let qi = self.query.forward(&li, i, &ctx.attention);
            let _s = profile::span("scatter (weighted sum)");
            aggregated = aggregated.index_add(0, &idx, &(qi * wi.index_select(0, &idx).unsqueeze(-1)));
        }
        self.occupancy.forward(&aggregated)
    }

    /// The same sum over every (point, part) pair, weights of zero
    /// included: the reference the sparse evaluation must equal.
    pub fn logits_dense(&self, ctx: &ShapeContext, x: &Tensor) -> Tensor {
        let local = ctx.frames.local(x);
        let w = triweight(&ctx.frames.signed_distance(&local), self.config.rho);
        let local = frame_coordinates(&local, &ctx.frames.half_sizes, self.config.frame_map());
        let nparts = w.size()[1];
        let mut aggregated = Tensor::zeros([x.size()[0], self.config.width], (Kind::Float, x.device()));
        for i in 0..nparts {
            let qi = self.query.forward(&local.select(1, i), i, &ctx.attention);
            aggregated += qi * w.select(1, i).unsqueeze(-1);
        }
        self.occupancy.forward(&aggregated)
    }
}

/// The device to run on: CUDA when asked for and available.
pub fn device(cuda: bool) -> Device {
    if cuda && tch::Cuda::is_available() {
        Device::Cuda(0)
    } else {
        Device::Cpu
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::config::SCALED_FRAME_MIN_HALF_SIZE;

    #[test]
    fn folded_attention_equals_the_plain_form() {
        let c = ModelConfig { width: 32, heads: 4, query_blocks: 1, ..ModelConfig::small() };
        tch::manual_seed(3);
        let vs = nn::VarStore::new(Device::Cpu);
        let net = NeuFormNet::new(&vs.root(), &c);
        // Zero-initialised output projections would hide a wrong fold.
        tch::no_grad(|| {
            for (_, mut t) in vs.variables() {
                t.copy_(&(Tensor::randn_like(&t) * 0.3));
            }
        });
        let latents = Tensor::randn([5, 32], (Kind::Float, Device::Cpu));
        let memories = net.query.memories(&latents);
        let block = &net.query.blocks[0];
        let folded = block.memory(&memories);
        let x = Tensor::randn([200, 32], (Kind::Float, Device::Cpu));
        for part in [0, 3] {
            let a = block.forward(&x, &folded, part);
            let b = block.forward_unfolded(&x, &memories.get(part));
            let diff = (&a - &b).abs().max().double_value(&[]);
            assert!(diff < 1e-4 * (1.0 + b.abs().max().double_value(&[])), "part {part}: {diff}");
        }
    }

    /// In scaled frames a part stretched with its cuboid is, to the encoder
    /// and the query network, the part it was; unscaled frames pass points
    /// through; axes thinner than the least divisor are divided by it.
    #[test]
    fn scaled_frames_see_a_stretched_part_as_it_was() {
        tch::manual_seed(5);
        let opts = (Kind::Float, Device::Cpu);
        let scaled = FrameMap::scaled(SCALED_FRAME_MIN_HALF_SIZE);
        let half = Tensor::from_slice(&[0.3f32, 0.1, 0.2, 0.08, 0.4, 0.06]).view([2, 3]);
        let stretch = Tensor::from_slice(&[1.5f32, 0.7, 1.2, 0.9, 1.7, 1.3]).view([2, 3]);
        let position = (Tensor::rand([2, 50, 3], opts) * 2.0 - 1.0) * half.unsqueeze(1);
        let gradient = Tensor::randn([2, 50, 3], opts);
        let gradient = &gradient / gradient.norm_scalaropt_dim(2.0, [2], true);
        let points = Tensor::cat(&[&position, &gradient], 2);
        // The stretched part's field f(y / s): positions times s, gradients
        // divided by s (kept at their length: only directions enter).
        let g = &gradient / stretch.unsqueeze(1);
        let g = &g / g.norm_scalaropt_dim(2.0, [2], true);
        let stretched = Tensor::cat(&[&position * stretch.unsqueeze(1), g], 2);
        let stretched_half = &half * &stretch;
        let a = encoder_input(&points, &half, scaled);
        let b = encoder_input(&stretched, &stretched_half, scaled);
        let diff = (&a - &b).abs().max().double_value(&[]);
        assert!(diff < 1e-5, "encoder inputs differ by {diff}");
        assert!(a.narrow(2, 0, 3).abs().max().double_value(&[]) <= 1.0 + 1e-6, "the cuboid is the unit cube");
        let lengths = a.narrow(2, 3, 3).norm_scalaropt_dim(2.0, [2], false);
        assert!((lengths - 1.0).abs().max().double_value(&[]) < 1e-5, "gradients keep their length");
        let unscaled = encoder_input(&points, &half, FrameMap::UNSCALED);
        assert_eq!((&unscaled - &points).abs().max().double_value(&[]), 0.0);

        // Query points (N, n, 3), the same way.
        let local = (Tensor::rand([40, 2, 3], opts) * 3.0 - 1.5) * half.unsqueeze(0);
        let a = frame_coordinates(&local, &half, scaled);
        let b = frame_coordinates(&(&local * stretch.unsqueeze(0)), &stretched_half, scaled);
        assert!((&a - &b).abs().max().double_value(&[]) < 1e-5);
        assert_eq!((frame_coordinates(&local, &half, FrameMap::UNSCALED) - &local).abs().max().double_value(&[]), 0.0);

        // A panel 0.02 thick: its thin axis is divided by the least divisor.
        let thin = Tensor::from_slice(&[0.3f32, 0.01, 0.2]).view([1, 3]);
        let x = Tensor::from_slice(&[0.15f32, 0.02, -0.1]).view([1, 1, 3]);
        let y = frame_coordinates(&x, &thin, scaled);
        let expected = [0.5, 0.02 / SCALED_FRAME_MIN_HALF_SIZE, -0.5];
        for (k, e) in expected.iter().enumerate() {
            assert!((y.double_value(&[0, 0, k as i64]) - e).abs() < 1e-6, "axis {k}: {y:?}");
        }
        // A config's own floor: 0.25 divides the panel's thin axis and its
        // 0.2 axis by 0.25, its 0.3 axis by its half size.
        let y = frame_coordinates(&x, &thin, FrameMap::scaled(0.25));
        let expected = [0.5, 0.02 / 0.25, -0.1 / 0.25];
        for (k, e) in expected.iter().enumerate() {
            assert!((y.double_value(&[0, 0, k as i64]) - e).abs() < 1e-6, "axis {k}: {y:?}");
        }
    }
}
