//! Blended evaluation of a generalizable network and overfitted copies of
//! it (paper, "Adaptive Overfitting", Eqs. 7-10): at each query point `x`
//! every parameter of `f^x` and `f^o` (weights, biases, LayerNorm scales and
//! shifts, positional encoding, `b_0`, `b_1`), the aggregation weights and
//! the part latents are interpolated with the point's blending factor:
//! `theta~ = (1 - lambda) theta_hat + lambda theta`, likewise `w` and `p`.
//!
//! Exact without a weight matrix per point:
//! - a linear layer with interpolated weights applied to `h` is
//!   `(1 - lambda) (W_hat h + b_hat) + lambda (W h + b)`; a LayerNorm with
//!   interpolated affine is the same mix of the two affines of one
//!   normalisation;
//! - the keys and values of the cross-attention memory are
//!   `W~ LN_{gamma~, beta~}(m~) + b~` with `m~ = (1 - lambda) m_hat + lambda m`.
//!   Centring is linear, so `m~ - mean = (1 - lambda) c_hat + lambda c`; its
//!   variance is the quadratic `nu^2 A + 2 nu mu B + mu^2 C` (nu = 1 - lambda,
//!   mu = lambda) of three per-row constants; and `W~ (gamma~ * c~)` is a
//!   cubic in lambda whose four vector coefficients are per-shape constants
//!   (`BlockTerms`). The shift `W~ beta~ + b~` is the same for every memory
//!   row, so it leaves the softmax unchanged and adds its own quadratic to
//!   the values. Per point this costs a few (n, d) contractions per block,
//!   not the d x d products of building keys. (Folding these contractions
//!   into the query and output projections, as [`AttentionMemory`] does for
//!   one network, would cost more here: the memory has 4n rows per side, so
//!   the folded products are d → 2·heads·4n = 512 wide at width 128, where
//!   the projections are 2 x (d → d).)
//!
//! Points whose factor is exactly 0 or 1 take one network (the fast path);
//! only the parts whose interpolated weight is non-zero are evaluated.
//!
//! Part mixing (paper, "Shape Mixing"): with several overfitted networks,
//! each point uses the overfitted network of the shape its nearest part
//! came from.

use crate::error::ModelError;
use crate::network::{
    box_signed_distance, frame_coordinates, nearest_weights, softmax_last, triweight, AttentionMemory, CrossBlock,
    CuboidFrames, NearestWeights, NeuFormNet,
};
use crate::parallel::{self, Shared};
use crate::precision::{self, Precision};
use crate::profile;
use tch::nn;
use tch::{Kind, Tensor};

/// What follows the blending factor; the rest stays the generalizable
/// network's (the paper's ablations, supplement "Additional Ablations").
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize, clap::ValueEnum)]
#[serde(rename_all = "kebab-case")]
pub enum BlendMode {
    /// NeuForm: f^x and f^o parameters, aggregation weights and latents.
    Parameters,
    /// Only f^x (with its weights and latents); f^o is the generalizable one.
    QueryOnly,
    /// Only f^o; f^x, weights and latents are the generalizable ones.
    OccupancyOnly,
    /// No parameter blending: `(1 - lambda) sigma_hat + lambda sigma` of the
    /// two networks' occupancy probabilities.
    Occupancy,
}

impl BlendMode {
    pub const ALL: [BlendMode; 4] =
        [BlendMode::Parameters, BlendMode::QueryOnly, BlendMode::OccupancyOnly, BlendMode::Occupancy];

    pub fn name(self) -> &'static str {
        match self {
            BlendMode::Parameters => "parameters",
            BlendMode::QueryOnly => "query-only",
            BlendMode::OccupancyOnly => "occupancy-only",
            BlendMode::Occupancy => "occupancy",
        }
    }
}

/// Per-shape constants of one cross-attention block for the blend of one
/// overfitted network with the generalizable one (see the module doc).
struct BlockTerms {
    /// Cubic coefficients of the keys, before division by the per-row
    /// standard deviation, arranged for one batched product per head:
    /// `keys[i, h, t * dh + e, j]` is coefficient `t`, component `e` of head
    /// `h` of memory row `j` of part `i`: (n, heads, 4 dh, n).
    keys: Tensor,
    /// The values' coefficients likewise, `values[i, h, t * n + j, e]`:
    /// (n, heads, 4 n, dh).
    values: Tensor,
    /// Quadratic coefficients of the value shift `W~ beta~ + b~`: (3, d).
    value_shift: Tensor,
    /// Variance coefficients `A, B, C` of the centred memory rows: (3, n, n).
    variance: Tensor,
    eps: f64,
}

fn no_bias(l: &nn::Linear, x: &Tensor) -> Tensor {
    x.matmul(&l.ws.tr())
}

fn layer_norm_affine(n: &nn::LayerNorm) -> (&Tensor, &Tensor) {
    (n.ws.as_ref().expect("LayerNorms are affine"), n.bs.as_ref().expect("LayerNorms are affine"))
}

impl BlockTerms {
    fn new(overfitted: &CrossBlock, generalizable: &CrossBlock, overfitted_memory: &Tensor, memory: &Tensor) -> Self {
        let center = |m: &Tensor| m - m.mean_dim([-1i64].as_slice(), true, Kind::Float);
        let (ch, c) = (center(overfitted_memory), center(memory));
        let mean = |t: Tensor| t.mean_dim([-1i64].as_slice(), false, Kind::Float);
        let variance = Tensor::stack(&[mean(&ch * &ch), mean(&ch * &c), mean(&c * &c)], 0);
        let (gh, bh) = layer_norm_affine(&overfitted.norm_memory);
        let (g, b) = layer_norm_affine(&generalizable.norm_memory);
        let a0 = &ch * gh;
        let a1 = &c * gh + &ch * g;
        let a2 = &c * g;
        let cubic = |lh: &nn::Linear, l: &nn::Linear| {
            Tensor::stack(
                &[
                    no_bias(lh, &a0),
                    no_bias(lh, &a1) + no_bias(l, &a0),
                    no_bias(lh, &a2) + no_bias(l, &a1),
                    no_bias(l, &a2),
                ],
                0,
            )
        };
        let (vh, v) = (&overfitted.attention.v, &generalizable.attention.v);
        let (vbh, vb) = (vh.bs.as_ref().unwrap(), v.bs.as_ref().unwrap());
        let value_shift =
            Tensor::stack(&[no_bias(vh, bh) + vbh, no_bias(vh, b) + no_bias(v, bh) + vbh + vb, no_bias(v, b) + vb], 0);
        // (4, n, n, d) -> the per-head layouts of the fields' docs.
        let heads = generalizable.attention.heads;
        let per_head = |t: Tensor| {
            let (_, n, _, d) = t.size4().unwrap();
            t.view([4, n, n, heads, d / heads])
        };
        let keys = per_head(cubic(&overfitted.attention.k, &generalizable.attention.k));
        let (n, dh) = (keys.size()[1], keys.size()[4]);
        let values = per_head(cubic(vh, v));
        Self {
            keys: keys.permute([1, 3, 0, 4, 2]).reshape([n, heads, 4 * dh, n]),
            values: values.permute([1, 3, 0, 2, 4]).reshape([n, heads, 4 * n, dh]),
            value_shift,
            variance,
            eps: 1e-5,
        }
    }
}

/// A linear layer of the overfitted network and the same layer of the
/// generalizable one, applied together: `(1 - lambda) lo(x) + lambda lg(x)`
/// as `lg(x) + nu (lo - lg)(x)`, with one matrix product of the difference
/// of the two weight matrices and the generalizable one side by side (one
/// pass over `x`, one cast under bf16) and one fused multiply-add: the
/// difference comes out of the product, where forming `lo(x) - lg(x)` took
/// a pass of its own over every row (the blend is bound by such passes, see
/// BENCHMARKS.md).
struct PairLinear {
    /// (in, 2 out): `[(W_o - W_g)^T | W_g^T]`, and its bfloat16 copy.
    weights: Tensor,
    weights_bf16: Tensor,
    /// (2 out): `[b_o - b_g | b_g]`.
    bias: Tensor,
    out: i64,
}

impl PairLinear {
    fn new(lo: &nn::Linear, lg: &nn::Linear) -> Self {
        let weights = Tensor::cat(&[&lo.ws - &lg.ws, lg.ws.shallow_clone()], 0).tr().contiguous();
        let (bo, bg) = (lo.bs.as_ref().expect("biases"), lg.bs.as_ref().expect("biases"));
        let bias = Tensor::cat(&[bo - bg, bg.shallow_clone()], 0);
        Self { weights_bf16: weights.to_kind(Kind::BFloat16), out: lo.ws.size()[0], weights, bias }
    }

    /// For per-point `nu = 1 - lambda` (P, 1).
    fn forward(&self, x: &Tensor, nu: &Tensor) -> Tensor {
        let y = match precision::current() {
            Precision::F32 => self.bias.addmm(x, &self.weights),
            Precision::Bf16 => x.to_kind(Kind::BFloat16).matmul(&self.weights_bf16).to_kind(Kind::Float) + &self.bias,
        };
        let (difference, yg) = (y.narrow(1, 0, self.out), y.narrow(1, self.out, self.out));
        yg.addcmul(nu, &difference)
    }
}

/// The layers of `f^x` and `f^o` of one overfitted network paired with the
/// generalizable network's (per shape, built once).
struct PairedLayers {
    encode: PairLinear,
    mix: PairLinear,
    /// Per block: query, output, FFN first and second layer.
    blocks: Vec<[PairLinear; 4]>,
    occupancy: [PairLinear; 2],
}

impl PairedLayers {
    fn new(overfitted: &NeuFormNet, generalizable: &NeuFormNet) -> Self {
        let (qo, qg) = (&overfitted.query, &generalizable.query);
        Self {
            encode: PairLinear::new(&qo.encode, &qg.encode),
            mix: PairLinear::new(&qo.mix, &qg.mix),
            blocks: qo
                .blocks
                .iter()
                .zip(&qg.blocks)
                .map(|(bo, bg)| {
                    [
                        PairLinear::new(&bo.attention.q, &bg.attention.q),
                        PairLinear::new(&bo.attention.o, &bg.attention.o),
                        PairLinear::new(&bo.ffn.a, &bg.ffn.a),
                        PairLinear::new(&bo.ffn.b, &bg.ffn.b),
                    ]
                })
                .collect(),
            occupancy: [
                PairLinear::new(&overfitted.occupancy.a, &generalizable.occupancy.a),
                PairLinear::new(&overfitted.occupancy.b, &generalizable.occupancy.b),
            ],
        }
    }
}

/// A LayerNorm whose affine is interpolated per point, `nu (n go + bo) +
/// mu (n gg + bg)` for the plain normalisation `n`, written as `n go + bo +
/// mu (n (gg - go) + (bg - bo))` (`nu + mu = 1`): three fused passes over
/// the rows instead of seven.
fn mix_layer_norm(no: &nn::LayerNorm, ng: &nn::LayerNorm, x: &Tensor, mu: &Tensor) -> Tensor {
    let d = *x.size().last().unwrap();
    let n = x.layer_norm([d].as_slice(), None::<Tensor>, None::<Tensor>, 1e-5, false);
    let (go, bo) = layer_norm_affine(no);
    let (gg, bg) = layer_norm_affine(ng);
    let change = (bg - bo).addcmul(&n, &(gg - go));
    let mut out = bo.addcmul(&n, go);
    let _ = out.addcmul_(mu, &change);
    out
}

/// Indices (as a 1-d i64 tensor) where the boolean mask `m` (N) holds.
fn where_(m: &Tensor) -> Tensor {
    m.nonzero().squeeze_dim(-1)
}

/// A generalizable network and overfitted copies of it, ready to evaluate
/// blends on one (possibly edited or mixed) part set.
pub struct Blended<'a> {
    generalizable: &'a NeuFormNet,
    overfits: Vec<&'a NeuFormNet>,
    frames: CuboidFrames,
    /// Part `i` belongs to overfitted network `sources[i]`.
    sources: Tensor,
    source_list: Vec<usize>,
    /// Per part (n, 3): the overfitted side's local coordinates are the
    /// generalizable side's times this, the frozen cuboid's size over the
    /// current one's (see [`BlendedParts::frozen_cuboids`]).
    stretch: Tensor,
    /// The frozen cuboids, each in its own shape's normalised frame.
    frozen: CuboidFrames,
    /// Per part (n, 3), or none: the ends kept at the original scale
    /// ([`BlendedParts::kept_ends`]).
    kept_ends: Option<Tensor>,
    /// The nearest-part weights each overfitted network was trained with.
    nearest_modes: Vec<NearestWeights>,
    generalizable_kv: Vec<AttentionMemory>,
    /// Per overfitted network, its attention to its memory of the frozen
    /// latents.
    overfit_kv: Vec<Vec<AttentionMemory>>,
    /// Per overfitted network, per block.
    terms: Vec<Vec<BlockTerms>>,
    /// Per overfitted network, its layers paired with the generalizable network's.
    paired: Vec<PairedLayers>,
}

/// The part set a blend is evaluated on (edited or mixed), one row per
/// part.
#[derive(Clone, Copy)]
pub struct BlendedParts<'t> {
    /// (n, 12) the cuboids as they are now.
    pub cuboids: &'t Tensor,
    /// (n, d) their latents by the generalizable network (`p^P`).
    pub generalizable_latents: &'t Tensor,
    /// (n, d) the frozen latents of the parts (`p_bar^{P_bar}`, each from
    /// its own shape).
    pub frozen_latents: &'t Tensor,
    /// Part `i` belongs to overfitted network `sources[i]`.
    pub sources: &'t [usize],
    /// (n, 12) each part's cuboid as its overfitted network knows it (the
    /// frozen cuboid, in its own shape's normalised frame). A part's local
    /// coordinates are mapped to those of its frozen cuboid by the ratio of
    /// their sizes per local axis, so that an edit's transformation of a
    /// cuboid applies to the overfitted occupancy (paper: `sigma_hat_{P'}(x)
    /// = sigma_hat_P(T_i^{-1}(x))`), while the generalizable network sees
    /// the cuboid as it is; blended points take `(1 - lambda) x_hat +
    /// lambda x`, like every other input of the blend. Where `T_i^{-1}(x)`
    /// lies outside its shape's cube ([`OWN_SHAPE_BOUND`]), the overfitted
    /// side has no part there.
    pub frozen_cuboids: &'t Tensor,
    /// (n, 3), or none for the uniform stretch: per part and local axis,
    /// how far in from each face the overfitted side keeps the original
    /// scale, less than the part's current and frozen half sizes; the interior
    /// between takes up the whole change of size ([`kept_ends_local`]).
    pub kept_ends: Option<&'t Tensor>,
}

/// How far from the centre, along any axis, an overfitted network's own
/// shape reaches: preparation fits every shape's part soup in the cube
/// [-1, 1]^3 ([`neuform_data::prepare::normalisation`]), plus half a cell of
/// the 128^3 grid for a watertight surface that bulges a little past it.
/// Beyond, the truth is empty, yet the overfitted network is supervised
/// there only by its few known-empty points a step, and it grew specks
/// 0.01-0.2 past the cube beside a lamp's wide shade (README, "Nothing past
/// the overfitted shape's cube"). So a point that an edit maps back (`T_i^{-1}`)
/// past this bound gets no weight from its overfitted part, as a point
/// beyond rho of every cuboid gets none from the generalizable network,
/// and takes the empty feature's occupancy.
pub const OWN_SHAPE_BOUND: f64 = 1.0 + 1.0 / 128.0;

/// The overfitted side's local coordinates (N, n, 3) of local points
/// `local` (N, n, 3) when a part of half sizes `half` (n, 3), frozen at
/// half sizes `frozen` (n, 3), keeps its ends `ends` (n, 3) at the original scale:
/// along each axis, `|u| >= half - ends` moves by the change of half size
/// (a part's end and what lies beyond its face keep their shape), the
/// interior is scaled to fit. Continuous, and the identity where the size
/// did not change.
pub fn kept_ends_local(local: &Tensor, half: &Tensor, frozen: &Tensor, ends: &Tensor) -> Tensor {
    let inner_new = (half - ends).clamp_min(1e-9).unsqueeze(0);
    let inner_frozen = (frozen - ends).unsqueeze(0);
    let a = local.abs();
    let inner = &a * (&inner_frozen / &inner_new);
    let outer = &a - (half - frozen).unsqueeze(0);
    local.sign() * inner.where_self(&a.lt_tensor(&inner_new), &outer)
}

impl<'a> Blended<'a> {
    /// Prepares the blend of `generalizable` with `overfits` (each with the
    /// nearest-part weights it was trained with) on `parts`. All overfitted
    /// networks must be copies of `generalizable` (same config).
    pub fn new(
        generalizable: &'a NeuFormNet,
        overfits: Vec<(&'a NeuFormNet, NearestWeights)>,
        parts: BlendedParts<'_>,
    ) -> Result<Self, ModelError> {
        let BlendedParts { cuboids, generalizable_latents, frozen_latents, sources, frozen_cuboids, kept_ends } = parts;
        let (overfits, nearest_modes): (Vec<&NeuFormNet>, Vec<NearestWeights>) = overfits.into_iter().unzip();
        let n = cuboids.size()[0];
        if generalizable_latents.size()[0] != n
            || frozen_latents.size()[0] != n
            || sources.len() as i64 != n
            || frozen_cuboids.size() != [n, 12]
            || kept_ends.is_some_and(|e| e.size() != [n, 3])
        {
            return Err(ModelError::Invalid(format!(
                "a part set of {n} cuboids needs {n} latents of each kind, {n} sources, {n} frozen cuboids \
                 and ({n}, 3) kept ends, if any"
            )));
        }
        if let Some(&s) = sources.iter().find(|&&s| s >= overfits.len()) {
            return Err(ModelError::Invalid(format!(
                "part source {s} names no overfitted network (there are {})",
                overfits.len()
            )));
        }
        for o in &overfits {
            if o.config != generalizable.config {
                return Err(ModelError::Invalid(
                    "an overfitted network's config differs from the generalizable one's".into(),
                ));
            }
        }
        tch::no_grad(|| {
            let memory = generalizable.query.memories(generalizable_latents);
            let generalizable_kv = generalizable.query.attention_memories(generalizable_latents);
            let mut overfit_kv = Vec::new();
            let mut terms = Vec::new();
            for o in &overfits {
                let overfitted_memory = o.query.memories(frozen_latents);
                overfit_kv.push(o.query.attention_memories(frozen_latents));
                terms.push(
                    o.query
                        .blocks
                        .iter()
                        .zip(&generalizable.query.blocks)
                        .map(|(bo, bg)| BlockTerms::new(bo, bg, &overfitted_memory, &memory))
                        .collect(),
                );
            }
            let idx: Vec<i64> = sources.iter().map(|&s| s as i64).collect();
            let paired = overfits.iter().map(|o| PairedLayers::new(o, generalizable)).collect();
            let frames = CuboidFrames::from_codes(cuboids);
            let frozen = CuboidFrames::from_codes(frozen_cuboids);
            let stretch = &frozen.half_sizes / frames.half_sizes.clamp_min(1e-9);
            Ok(Self {
                generalizable,
                overfits,
                frames,
                sources: Tensor::from_slice(&idx).to(cuboids.device()),
                source_list: sources.to_vec(),
                stretch,
                frozen,
                kept_ends: kept_ends.map(Tensor::shallow_clone),
                nearest_modes,
                generalizable_kv,
                overfit_kv,
                terms,
                paired,
            })
        })
    }

    pub fn parts(&self) -> usize {
        self.source_list.len()
    }

    /// Occupancy logits (N) at world points `x` (N, 3) with blending
    /// factors `lambda` (N) in [0, 1]: 0 the overfitted network, 1 the
    /// generalizable one.
    pub fn logits(&self, x: &Tensor, lambda: &Tensor, mode: BlendMode) -> Tensor {
        tch::no_grad(|| match mode {
            BlendMode::Parameters => self.logits_split(x, lambda, lambda),
            BlendMode::QueryOnly => self.logits_split(x, lambda, &lambda.ones_like()),
            BlendMode::OccupancyOnly => self.logits_split(x, &lambda.ones_like(), lambda),
            BlendMode::Occupancy => {
                let overfitted_p = self.logits_split(x, &lambda.zeros_like(), &lambda.zeros_like()).sigmoid();
                let generalizable_p = self.logits_split(x, &lambda.ones_like(), &lambda.ones_like()).sigmoid();
                let p: Tensor = (1.0 - lambda) * overfitted_p + lambda * generalizable_p;
                let p = p.clamp(1e-7, 1.0 - 1e-7);
                let q: Tensor = 1.0 - &p;
                (&p / q).log()
            }
        })
    }

    /// [`Blended::logits`] on `workers` threads of one libtorch thread each
    /// ([`crate::parallel`]): row `i` goes to worker `i % workers`, so that
    /// each gets its share of the costly blended rows, which gather at the
    /// joints of a batch sorted by position (marching cubes' batches are).
    /// The same logits as one call but for the rounding of products whose
    /// row counts differ.
    #[allow(unsafe_code)]
    pub fn logits_parallel(&self, x: &Tensor, lambda: &Tensor, mode: BlendMode, workers: usize) -> Tensor {
        let n = x.size()[0];
        let workers = workers.clamp(1, n.max(1) as usize);
        if workers == 1 {
            return self.logits(x, lambda, mode);
        }
        // SAFETY: `logits` writes into none of the blend's tensors, nor into
        // `x` or `lambda` (it is out of place throughout); the slices below
        // are new views, read only.
        let (me, x_all, lambda_all) = unsafe { (Shared::new(self), Shared::new(x), Shared::new(lambda)) };
        let step = workers as i64;
        let shares = parallel::run(workers, |k| {
            let rows = |t: &Tensor| t.slice(0, k as i64, n, step).contiguous();
            tch::no_grad(|| me.get().logits(&rows(x_all.get()), &rows(lambda_all.get()), mode))
        });
        let out = Tensor::zeros([n], (Kind::Float, x.device()));
        for (k, share) in shares.iter().enumerate() {
            let mut rows = out.slice(0, k as i64, n, step);
            rows.copy_(share);
        }
        out
    }

    /// Logits with separate factors for f^x (with weights and latents) and for f^o.
    fn logits_split(&self, x: &Tensor, lambda_query: &Tensor, lambda_occupancy: &Tensor) -> Tensor {
        let frames_span = profile::span("frames and weights");
        let local = self.frames.local(x);
        let local_overfitted = match &self.kept_ends {
            None => &local * self.stretch.unsqueeze(0),
            Some(ends) => kept_ends_local(&local, &self.frames.half_sizes, &self.frozen.half_sizes, ends),
        };
        let sd = self.frames.signed_distance(&local);
        let own_half_sizes = &self.frozen.half_sizes;
        // The overfitted side's weights, in its own (frozen) cuboids' frames,
        // and none where the point maps back past its shape's cube.
        let own_sd = box_signed_distance(&local_overfitted, own_half_sizes);
        let in_own_shape =
            self.frozen.world(&local_overfitted).abs().amax([2i64].as_slice(), false).le(OWN_SHAPE_BOUND);
        let frames = self.generalizable.config.frame_map();
        let local = frame_coordinates(&local, &self.frames.half_sizes, frames);
        let local_overfitted = frame_coordinates(&local_overfitted, own_half_sizes, frames);
        let kernel = triweight(&sd, self.generalizable.config.rho);
        let nearest = sd.argmin(1, false);
        let n = self.parts() as i64;
        let source = self.sources.index_select(0, &nearest);
        let mut overfitted_weights = Tensor::zeros_like(&kernel);
        for (k, &mode) in self.nearest_modes.iter().enumerate() {
            let mine = source.eq(k as i64).to_kind(Kind::Float).unsqueeze(-1);
            overfitted_weights += nearest_weights(&sd, &own_sd, self.generalizable.config.rho, mode) * mine;
        }
        overfitted_weights *= in_own_shape.to_kind(Kind::Float);
        let lq = lambda_query.unsqueeze(-1);
        let weights: Tensor = (1.0 - &lq) * &overfitted_weights + &lq * &kernel;
        let width = self.generalizable.config.width;
        let mut aggregated = Tensor::zeros([x.size()[0], width], (Kind::Float, x.device()));
        let pure_general = lambda_query.ge(1.0);
        let pure_overfit = lambda_query.le(0.0);
        drop(frames_span);
        for i in 0..n {
            let gather = profile::span("gather (point, part) pairs");
            let wi = weights.select(1, i);
            let active = wi.gt(0.0);
            let li = local.select(1, i);
            let li_overfitted = local_overfitted.select(1, i);
            drop(gather);
            let mut add = |idx: Tensor, q: Tensor| {
                let _s = profile::span("scatter (weighted sum)");
                aggregated = aggregated.index_add(0, &idx, &(q * wi.index_select(0, &idx).unsqueeze(-1)));
            };
            let idx = where_(&active.logical_and(&pure_general));
            if idx.size()[0] > 0 {
                add(
                    idx.shallow_clone(),
                    self.generalizable.query.forward(&li.index_select(0, &idx), i, &self.generalizable_kv),
                );
            }
            for k in 0..self.overfits.len() {
                let mine = active.logical_and(&source.eq(k as i64)).logical_and(&pure_general.logical_not());
                let idx = where_(&mine.logical_and(&pure_overfit));
                if idx.size()[0] > 0 {
                    add(
                        idx.shallow_clone(),
                        self.overfits[k].query.forward(&li_overfitted.index_select(0, &idx), i, &self.overfit_kv[k]),
                    );
                }
                let idx = where_(&mine.logical_and(&pure_overfit.logical_not()));
                if idx.size()[0] > 0 {
                    let gather = profile::span("gather (point, part) pairs");
                    let l = lambda_query.index_select(0, &idx).unsqueeze(-1);
                    let mixed: Tensor =
                        (1.0 - &l) * li_overfitted.index_select(0, &idx) + &l * li.index_select(0, &idx);
                    drop(gather);
                    let q = self.query_blended(k, i, &mixed, &l.squeeze_dim(-1));
                    add(idx.shallow_clone(), q);
                }
            }
        }
        let _s = profile::span("f^o (blended and gathers)");
        let mut logits = Tensor::zeros([x.size()[0]], (Kind::Float, x.device()));
        let generalizable_idx = where_(&lambda_occupancy.ge(1.0));
        if generalizable_idx.size()[0] > 0 {
            logits = logits.index_copy(
                0,
                &generalizable_idx,
                &self.generalizable.occupancy.forward(&aggregated.index_select(0, &generalizable_idx)),
            );
        }
        for k in 0..self.overfits.len() {
            let mine = source.eq(k as i64).logical_and(&lambda_occupancy.lt(1.0));
            let idx = where_(&mine.logical_and(&lambda_occupancy.le(0.0)));
            let o = &self.overfits[k].occupancy;
            if idx.size()[0] > 0 {
                logits = logits.index_copy(0, &idx, &o.forward(&aggregated.index_select(0, &idx)));
            }
            let idx = where_(&mine.logical_and(&lambda_occupancy.gt(0.0)));
            if idx.size()[0] > 0 {
                let mu = lambda_occupancy.index_select(0, &idx).unsqueeze(-1);
                let nu: Tensor = 1.0 - &mu;
                let [a, b] = &self.paired[k].occupancy;
                let h = a.forward(&aggregated.index_select(0, &idx), &nu).relu();
                logits = logits.index_copy(0, &idx, &b.forward(&h, &nu).squeeze_dim(-1));
            }
        }
        logits
    }

    /// `q~_i(x)` of part `i` at local points (P, 3) whose factors `lambda`
    /// (P) lie strictly between 0 and 1, blending overfitted network `k`.
    fn query_blended(&self, k: usize, i: i64, local: &Tensor, lambda: &Tensor) -> Tensor {
        let (go, gg) = (&self.overfits[k].query, &self.generalizable.query);
        let p = local.size()[0];
        let mu = lambda.unsqueeze(-1);
        let nu: Tensor = 1.0 - &mu;
        let positional = profile::span("f^x blended: positional encoding");
        let paired = &self.paired[k];
        let e = paired.encode.forward(local, &nu) * gg.w0;
        let mut h = paired.mix.forward(&e.sin(), &nu);
        let (nu1, mu1) = (nu.squeeze_dim(-1), lambda.shallow_clone());
        // Polynomial bases: the cubic of the keys/values, the quadratic of the shift.
        let cubic = Tensor::stack(&[&nu1 * &nu1 * &nu1, &nu1 * &nu1 * &mu1, &nu1 * &mu1 * &mu1, &mu1 * &mu1 * &mu1], 1); // (P, 4)
        let quadratic = Tensor::stack(&[&nu1 * &nu1, &nu1 * &mu1, &mu1 * &mu1], 1); // (P, 3)
        let variance_basis = Tensor::stack(&[&nu1 * &nu1, &nu1 * &mu1 * 2.0, &mu1 * &mu1], 1); // (P, 3)
        drop(positional);
        for (b, (bo, bg)) in go.blocks.iter().zip(&gg.blocks).enumerate() {
            let attention = profile::span("f^x blended: attention");
            let t = &self.terms[k][b];
            let heads = bg.attention.heads;
            let d = h.size()[1];
            let dh = d / heads;
            let n = t.keys.size()[3];
            let var = variance_basis.matmul(&t.variance.select(1, i)); // (P, n)
            let inv_std = (var + t.eps).rsqrt();
            // Coefficient of term t for memory row j: cubic_t / std_j, (P, 4, n).
            let coef = cubic.unsqueeze(-1) * inv_std.unsqueeze(1);
            let hn = mix_layer_norm(&bo.norm_query, &bg.norm_query, &h, &mu);
            let [pq, po, pa, pb] = &paired.blocks[b];
            // Head-major (heads, P, .) throughout, so that both products with
            // the memory are one batched product each. The score of row j is
            // `sum_t coef_tj q . k_tj`, and `coef` factors into the cubic
            // (per point) and 1 / std_j: the cubic scales the query's four
            // copies before the product, 1 / std_j the (heads, P, n) scores
            // after it, instead of a (P, heads, 4, n) product and sum.
            let q = pq.forward(&hn, &nu).view([p, heads, dh]).transpose(0, 1).contiguous();
            let q = (q.unsqueeze(2) * cubic.view([1, p, 4, 1])).reshape([heads, p, 4 * dh]);
            let scores = q.bmm(&t.keys.get(i)) * (inv_std / (dh as f64).sqrt()).unsqueeze(0); // (heads, P, n)
            let att = softmax_last(&scores);
            let weighted = (att.unsqueeze(2) * coef.unsqueeze(0)).reshape([heads, p, 4 * n]);
            let out = weighted.bmm(&t.values.get(i)).transpose(0, 1).reshape([p, d]) + quadratic.matmul(&t.value_shift);
            h += po.forward(&out, &nu);
            drop(attention);
            let _s = profile::span("f^x blended: feed-forward");
            let hn = mix_layer_norm(&bo.ffn.norm, &bg.ffn.norm, &h, &mu);
            let a = pa.forward(&hn, &nu).gelu("none");
            h += pb.forward(&a, &nu);
        }
        let _s = profile::span("f^x blended: output norm");
        mix_layer_norm(&go.norm_out, &gg.norm_out, &h, &mu)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(local: &Tensor, i: i64) -> Vec<f32> {
        Vec::<f32>::try_from(&local.get(i).get(0)).unwrap()
    }

    /// A part stretched from half size 0.2 to 0.3 along y (stretch 2/3)
    /// with ends of 0.1 kept: its faces map to the frozen faces, points
    /// within 0.1 of a face and beyond it move by the 0.1 change of half
    /// size, the interior scales by 0.1 / 0.2, and an unchanged axis is
    /// left alone.
    #[test]
    fn kept_ends_move_the_ends_and_scale_the_interior() {
        let half = Tensor::from_slice(&[0.1f32, 0.3, 0.1]).view([1, 3]);
        let stretch = Tensor::from_slice(&[1.0f32, 0.2 / 0.3, 1.0]).view([1, 3]);
        let frozen = &half * &stretch;
        let ends = Tensor::from_slice(&[0.05f32, 0.1, 0.05]).view([1, 3]);
        let points = [[0.07f32, 0.3, 0.0], [0.0, -0.25, 0.0], [0.0, 0.4, -0.2], [0.0, 0.1, 0.0], [0.0, 0.2, 0.0]];
        let flat: Vec<f32> = points.iter().flatten().copied().collect();
        let local = Tensor::from_slice(&flat).view([5, 1, 3]);
        let mapped = kept_ends_local(&local, &half, &frozen, &ends);
        let want = [[0.07f32, 0.2, 0.0], [0.0, -0.15, 0.0], [0.0, 0.3, -0.2], [0.0, 0.05, 0.0], [0.0, 0.1, 0.0]];
        for (i, w) in want.iter().enumerate() {
            let got = at(&mapped, i as i64);
            for k in 0..3 {
                assert!((got[k] - w[k]).abs() < 1e-6, "point {i}: {got:?} against {w:?}");
            }
        }
        // Without kept ends it is the uniform stretch inside the cuboid.
        let none = kept_ends_local(&local, &half, &frozen, &ends.zeros_like());
        let uniform = &local * stretch.unsqueeze(0);
        for i in [1, 3, 4] {
            let (a, b) = (at(&none, i), at(&uniform, i));
            assert!(a.iter().zip(&b).all(|(x, y)| (x - y).abs() < 1e-6), "{a:?} against {b:?}");
        }
    }
}
