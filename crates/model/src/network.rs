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

use crate::config::ModelConfig;
use tch::nn::{self, Module};
use tch::{Device, Kind, Tensor};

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
        let att = scores.softmax(-1, Kind::Float);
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
        x + self.b.forward(&self.a.forward(&self.norm.forward(x)).gelu("none"))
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

    /// Keys and values of memories (m, n, d): per-shape constants.
    fn keys_values(&self, memory: &Tensor) -> (Tensor, Tensor) {
        let h = self.norm_memory.forward(memory);
        (self.attention.k.forward(&h), self.attention.v.forward(&h))
    }

    fn forward(&self, x: &Tensor, keys: &Tensor, values: &Tensor) -> Tensor {
        let x = x + self.attention.attend(&self.norm_query.forward(x), keys, values);
        self.ffn.residual(&x)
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
        self.mix.forward(&(self.encode.forward(local) * self.w0).sin())
    }

    /// The memories of every part: memory `i` is the latents plus `b_0`,
    /// with `b_1` instead on row `i`. Shape (n, n, d).
    pub fn memories(&self, latents: &Tensor) -> Tensor {
        let n = latents.size()[0];
        let eye = Tensor::eye(n, (Kind::Float, latents.device())).unsqueeze(-1);
        let base = (latents + &self.b0).unsqueeze(0).expand([n, n, -1], false);
        base + eye * (&self.b1 - &self.b0)
    }

    /// Per block, the keys and values of every part's memory: (n, n, d) each.
    pub fn keys_values(&self, latents: &Tensor) -> Vec<(Tensor, Tensor)> {
        let memories = self.memories(latents);
        self.blocks.iter().map(|b| b.keys_values(&memories)).collect()
    }

    /// `q_i(x)` for local points (P, 3) of part `part`.
    pub fn forward(&self, local: &Tensor, part: i64, kv: &[(Tensor, Tensor)]) -> Tensor {
        let mut h = self.positional(local);
        for (block, (k, v)) in self.blocks.iter().zip(kv) {
            h = block.forward(&h, &k.get(part), &v.get(part));
        }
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
        self.b.forward(&self.a.forward(aggregated).relu()).squeeze_dim(-1)
    }
}

/// A part set as tensors: cuboids (n, 12: centre, size, 6-d rotation) and
/// encoder points (n, m, 6: local position, local SDF gradient).
pub struct PartSet {
    pub cuboids: Tensor,
    pub points: Tensor,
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
        let half_sizes = codes.narrow(1, 3, 3) * 0.5;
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

/// Per-shape constants: part latents `p_i`, the keys and values of every
/// part's memory, and the cuboid frames.
pub struct ShapeContext {
    pub latents: Tensor,
    pub keys_values: Vec<(Tensor, Tensor)>,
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
    pub fn query_device(&self) -> tch::Device {
        self.query.b0.device()
    }

    /// `g_i = h(points_i)`: (n, m, 6) → (n, d).
    pub fn encode_parts(&self, points: &Tensor) -> Tensor {
        let mut h = points.shallow_clone();
        for l in &self.encoder_points {
            h = l.forward(&h).relu();
        }
        let pooled = h.amax([1i64].as_slice(), false);
        self.encoder_head[1].forward(&self.encoder_head[0].forward(&pooled).relu())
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
        let latents = self.mix_parts(&self.encode_parts(&parts.points), &parts.cuboids);
        self.context_from_latents(latents, &parts.cuboids)
    }

    /// A context from given latents (frozen ones, for overfitting).
    pub fn context_from_latents(&self, latents: Tensor, cuboids: &Tensor) -> ShapeContext {
        let keys_values = self.query.keys_values(&latents);
        ShapeContext { latents, keys_values, frames: CuboidFrames::from_codes(cuboids) }
    }

    /// Occupancy logits (N) at world points (N, 3), evaluating f^x only for
    /// the (point, part) pairs whose triweight weight is non-zero. Exact:
    /// the other pairs add zero to the sum.
    pub fn logits(&self, ctx: &ShapeContext, x: &Tensor) -> Tensor {
        let local = ctx.frames.local(x);
        let w = triweight(&ctx.frames.signed_distance(&local), self.config.rho);
        self.logits_with_weights(ctx, &local, &w)
    }

    /// As [`NeuFormNet::logits`] with given aggregation weights (N, n).
    pub fn logits_with_weights(&self, ctx: &ShapeContext, local: &Tensor, weights: &Tensor) -> Tensor {
        let (npts, nparts) = weights.size2().unwrap();
        let mut aggregated = Tensor::zeros([npts, self.config.width], (Kind::Float, local.device()));
        for i in 0..nparts {
            let wi = weights.select(1, i);
            let idx = wi.gt(0.0).nonzero().squeeze_dim(-1);
            if idx.size()[0] == 0 {
                continue;
            }
            let li = local.select(1, i).index_select(0, &idx);
            let qi = self.query.forward(&li, i, &ctx.keys_values);
            aggregated = aggregated.index_add(0, &idx, &(qi * wi.index_select(0, &idx).unsqueeze(-1)));
        }
        self.occupancy.forward(&aggregated)
    }

    /// The same sum over every (point, part) pair, weights of zero
    /// included: the reference the sparse evaluation must equal.
    pub fn logits_dense(&self, ctx: &ShapeContext, x: &Tensor) -> Tensor {
        let local = ctx.frames.local(x);
        let w = triweight(&ctx.frames.signed_distance(&local), self.config.rho);
        let nparts = w.size()[1];
        let mut aggregated = Tensor::zeros([x.size()[0], self.config.width], (Kind::Float, x.device()));
        for i in 0..nparts {
            let qi = self.query.forward(&local.select(1, i), i, &ctx.keys_values);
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
