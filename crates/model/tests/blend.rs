//! The blended evaluation (Eqs. 7-10) against a naive reference that builds
//! the interpolated network for each point, on tiny random networks.

mod common;

use common::{random_parts, tiny};

use neuform_model::blend::{BlendMode, Blended, BlendedParts, OWN_SHAPE_BOUND};
use neuform_model::network::{
    box_signed_distance, frame_coordinates, nearest_weights, scaled_frame_divisor, triweight, CuboidFrames,
    NearestWeights, NeuFormNet, ShapeContext,
};
use neuform_model::{ModelConfig, PartFrames};
use tch::{nn, Device, Kind, Tensor};

/// A network whose every parameter is perturbed (zero-initialised residual
/// outputs and unit LayerNorms would hide mistakes), and copies of it whose
/// f^x and f^o are perturbed again, as overfitting would.
fn networks(copies: usize, config: &ModelConfig) -> (nn::VarStore, NeuFormNet, Vec<(nn::VarStore, NeuFormNet)>) {
    tch::manual_seed(7);
    let vs = nn::VarStore::new(Device::Cpu);
    let generalizable = NeuFormNet::new(&vs.root(), config);
    tch::no_grad(|| {
        for (_, mut v) in vs.variables() {
            let _ = v.g_add_(&(v.randn_like() * 0.2));
        }
    });
    let mut overfits = Vec::new();
    for _ in 0..copies {
        let mut ovs = nn::VarStore::new(Device::Cpu);
        let o = NeuFormNet::new(&ovs.root(), config);
        ovs.copy(&vs).unwrap();
        tch::no_grad(|| {
            for (name, mut v) in ovs.variables() {
                if name.starts_with("query.") || name.starts_with("occupancy.") {
                    let _ = v.g_add_(&(v.randn_like() * 0.2));
                }
            }
        });
        overfits.push((ovs, o));
    }
    (vs, generalizable, overfits)
}

/// The paper's definition, literally: for one point, a network whose f^x
/// and f^o parameters are `(1 - l) theta_hat + l theta`, latents
/// `(1 - l) p_bar + l p`, weights `(1 - l) w_nearest + l w_kernel`.
/// `pair` is the generalizable and the overfitted network's variables and
/// the latter's nearest-part weights, `(lq, lo)` the factors of f^x and f^o.
fn naive(
    pair: (&nn::VarStore, &nn::VarStore, NearestWeights),
    parts: BlendedParts,
    x: &Tensor,
    (lq, lo): (f64, f64),
    config: &ModelConfig,
) -> f64 {
    let (generalizable_vs, overfitted_vs, mode) = pair;
    let BlendedParts { cuboids, generalizable_latents, frozen_latents: frozen, frozen_cuboids, .. } = parts;
    let vs = nn::VarStore::new(Device::Cpu);
    let net = NeuFormNet::new(&vs.root(), config);
    let (g, o) = (generalizable_vs.variables(), overfitted_vs.variables());
    tch::no_grad(|| {
        for (name, mut v) in vs.variables() {
            let l = if name.starts_with("query.") {
                lq
            } else if name.starts_with("occupancy.") {
                lo
            } else {
                1.0
            };
            v.copy_(&(&o[&name] * (1.0 - l) + &g[&name] * l));
        }
        let latents = frozen * (1.0 - lq) + generalizable_latents * lq;
        let ctx = net.context_from_latents(latents, cuboids);
        let frames = CuboidFrames::from_codes(cuboids);
        let own = CuboidFrames::from_codes(frozen_cuboids);
        let local = frames.local(x);
        let sd = frames.signed_distance(&local);
        // The overfitted side's coordinates are stretched back to its frozen
        // cuboids, and its weights are taken there, none where the point
        // lies past its own shape's cube.
        let stretch = &own.half_sizes / &frames.half_sizes;
        let local_hat = &local * stretch.unsqueeze(0);
        let own_sd = box_signed_distance(&local_hat, &own.half_sizes);
        let back = local_hat.squeeze_dim(0).unsqueeze(-1) * own.rotations.transpose(1, 2);
        let back = back.sum_dim_intlist([1i64].as_slice(), false, Kind::Float) + &own.centers;
        let in_own_shape = back.abs().amax([1i64].as_slice(), false).le(OWN_SHAPE_BOUND).to_kind(Kind::Float);
        let w = nearest_weights(&sd, &own_sd, 0.35, mode) * in_own_shape.unsqueeze(0) * (1.0 - lq)
            + triweight(&sd, 0.35) * lq;
        // The networks' inputs are mixed; `logits_with_weights` takes points
        // in the cuboids' frames and scales them itself, which is undone here.
        let mixed = frame_coordinates(&local_hat, &own.half_sizes, config.frame_map()) * (1.0 - lq)
            + frame_coordinates(&local, &frames.half_sizes, config.frame_map()) * lq;
        let local = match config.frames {
            PartFrames::Unscaled => mixed,
            PartFrames::Scaled => mixed * scaled_frame_divisor(&frames.half_sizes, config.frame_min_half_size),
        };
        net.logits_with_weights(&ctx, &local, &w).double_value(&[0])
    })
}

/// The cuboids (n, 12) as the overfitted network knew them before an edit
/// made them `cuboids`: moved by up to 0.5 along each axis, each side
/// 0.7-1.4x as long, turned. Some points then map back past the cube.
fn frozen_before_edit(cuboids: &Tensor) -> Tensor {
    let n = cuboids.size()[0];
    let rand = |k: i64| Tensor::rand([n, k], (Kind::Float, Device::Cpu));
    Tensor::cat(
        &[
            cuboids.narrow(1, 0, 3) + rand(3) - 0.5,
            cuboids.narrow(1, 3, 3) * (rand(3) * 0.7 + 0.7),
            cuboids.narrow(1, 6, 6) + (rand(6) - 0.5) * 0.6,
        ],
        1,
    )
}

fn points_and_factors(count: i64) -> (Tensor, Vec<f64>) {
    let x = Tensor::rand([count, 3], (Kind::Float, Device::Cpu)) * 1.6 - 0.8;
    // Exact 0 and 1 (fast paths) and values between.
    let lambda: Vec<f64> = (0..count)
        .map(|k| match k % 5 {
            0 => 0.0,
            1 => 1.0,
            2 => 0.5,
            3 => 0.13,
            _ => 0.91,
        })
        .collect();
    (x, lambda)
}

#[test]
fn blended_evaluation_matches_the_interpolated_network() {
    for frames in [PartFrames::Unscaled, PartFrames::Scaled] {
        blend_matches_interpolation(&ModelConfig { frames, ..tiny() });
    }
}

fn blend_matches_interpolation(config: &ModelConfig) {
    let (gvs, generalizable, overfits) = networks(1, config);
    let (ovs, over) = &overfits[0];
    let parts = random_parts(5, 40);
    let generalizable_latents = tch::no_grad(|| generalizable.context(&parts).latents);
    // Frozen latents of another configuration (the original one of an edit).
    let frozen = tch::no_grad(|| generalizable.context(&random_parts(5, 40)).latents);
    let frozen_cuboids = frozen_before_edit(&parts.cuboids);
    for nearest in [NearestWeights::Kernel, NearestWeights::OneHot] {
        let set = BlendedParts {
            cuboids: &parts.cuboids,
            generalizable_latents: &generalizable_latents,
            frozen_latents: &frozen,
            sources: &[0; 5],
            frozen_cuboids: &frozen_cuboids,
            kept_ends: None,
        };
        let blended = Blended::new(&generalizable, vec![(over, nearest)], set).unwrap();
        let (x, lambda) = points_and_factors(40);
        let lt = Tensor::from_slice(&lambda).to_kind(Kind::Float);
        for mode in [BlendMode::Parameters, BlendMode::QueryOnly, BlendMode::OccupancyOnly] {
            let fast = blended.logits(&x, &lt, mode);
            for (k, &l) in lambda.iter().enumerate() {
                let (lq, lo) = match mode {
                    BlendMode::Parameters => (l, l),
                    BlendMode::QueryOnly => (l, 1.0),
                    _ => (1.0, l),
                };
                let reference = naive((&gvs, ovs, nearest), set, &x.narrow(0, k as i64, 1), (lq, lo), config);
                let got = fast.double_value(&[k as i64]);
                assert!(
                    (got - reference).abs() <= 1e-5 * reference.abs().max(1.0),
                    "{:?} frames, {mode:?} point {k}, lambda {l}: {got} vs {reference}",
                    config.frames
                );
            }
        }
        // Direct occupancy blending mixes the two probabilities.
        let occ = blended.logits(&x, &lt, BlendMode::Occupancy);
        for (k, &l) in lambda.iter().enumerate() {
            let xk = x.narrow(0, k as i64, 1);
            let s = |lq: f64| 1.0 / (1.0 + (-naive((&gvs, ovs, nearest), set, &xk, (lq, lq), config)).exp());
            let p = (1.0 - l) * s(0.0) + l * s(1.0);
            let got = 1.0 / (1.0 + (-occ.double_value(&[k as i64])).exp());
            assert!((got - p).abs() < 1e-5, "occupancy blend at point {k}: {got} vs {p}");
        }
    }
}

#[test]
fn mixing_uses_the_overfitted_network_of_the_nearest_part() {
    let (gvs, generalizable, overfits) = networks(2, &tiny());
    let parts = random_parts(4, 40);
    let generalizable_latents = tch::no_grad(|| generalizable.context(&parts).latents);
    let frozen = tch::no_grad(|| generalizable.context(&random_parts(4, 40)).latents);
    let sources = [0, 1, 1, 0];
    let frozen_cuboids = frozen_before_edit(&parts.cuboids);
    let modes = [NearestWeights::Kernel, NearestWeights::OneHot];
    let set = BlendedParts {
        cuboids: &parts.cuboids,
        generalizable_latents: &generalizable_latents,
        frozen_latents: &frozen,
        sources: &sources,
        frozen_cuboids: &frozen_cuboids,
        kept_ends: None,
    };
    let blended =
        Blended::new(&generalizable, overfits.iter().map(|(_, n)| n).zip(modes.iter().copied()).collect(), set)
            .unwrap();
    let (x, lambda) = points_and_factors(30);
    let lt = Tensor::from_slice(&lambda).to_kind(Kind::Float);
    let fast = blended.logits(&x, &lt, BlendMode::Parameters);
    let frames = CuboidFrames::from_codes(&parts.cuboids);
    let nearest = frames.signed_distance(&frames.local(&x)).argmin(1, false);
    for (k, &l) in lambda.iter().enumerate() {
        let src = sources[nearest.int64_value(&[k as i64]) as usize];
        let reference = naive((&gvs, &overfits[src].0, modes[src]), set, &x.narrow(0, k as i64, 1), (l, l), &tiny());
        let got = fast.double_value(&[k as i64]);
        assert!(
            (got - reference).abs() <= 1e-5 * reference.abs().max(1.0),
            "point {k}, lambda {l}, source {src}: {got} vs {reference}"
        );
    }
    assert!(
        Blended::new(&generalizable, vec![(&overfits[0].1, NearestWeights::Kernel)], set).is_err(),
        "a source without a network must be refused"
    );
}

/// The blend of `generalizable` with one overfitted copy on five random
/// parts (other random parts' latents frozen), and the generalizable
/// network's context of those parts.
fn five_random_parts<'a>(generalizable: &'a NeuFormNet, over: &'a NeuFormNet) -> (Blended<'a>, ShapeContext) {
    let parts = random_parts(5, 40);
    let ctx = tch::no_grad(|| generalizable.context(&parts));
    let frozen = tch::no_grad(|| generalizable.context(&random_parts(5, 40)).latents);
    let blended = Blended::new(
        generalizable,
        vec![(over, NearestWeights::Kernel)],
        BlendedParts {
            cuboids: &parts.cuboids,
            generalizable_latents: &ctx.latents,
            frozen_latents: &frozen,
            sources: &[0; 5],
            frozen_cuboids: &parts.cuboids,
            kept_ends: None,
        },
    )
    .unwrap();
    (blended, ctx)
}

/// Mixed precision keeps the answer: bf16 products (float32 weights, norms,
/// softmax and sums) against float32, on every path of the blend (lambda 0,
/// between, 1) and on the generalizable network alone. bfloat16 keeps 8
/// bits of mantissa, so the bound is relative to the logits' scale.
#[test]
fn bf16_logits_stay_close_to_f32() {
    use neuform_model::precision::{scoped, Precision};
    let (_gvs, generalizable, overfits) = networks(1, &tiny());
    let (_ovs, over) = &overfits[0];
    let (blended, ctx) = five_random_parts(&generalizable, over);
    let (x, lambda) = points_and_factors(300);
    let lt = Tensor::from_slice(&lambda).to_kind(Kind::Float);
    let pairs = [
        (blended.logits(&x, &lt, BlendMode::Parameters), {
            let _p = scoped(Precision::Bf16);
            blended.logits(&x, &lt, BlendMode::Parameters)
        }),
        (tch::no_grad(|| generalizable.logits(&ctx, &x)), {
            let _p = scoped(Precision::Bf16);
            tch::no_grad(|| generalizable.logits(&ctx, &x))
        }),
    ];
    for (exact, half) in pairs {
        let scale = exact.abs().max().double_value(&[]).max(1.0);
        let diff = (&half - &exact).abs().max().double_value(&[]);
        assert!(diff > 0.0, "bf16 must actually run in bf16");
        assert!(diff < 0.05 * scale, "max logit difference {diff} at scale {scale}");
    }
}

/// Dealt out to worker threads (one libtorch thread each), the blend gives
/// the logits of one call, every row in its place: on every path (lambda 0,
/// between, 1), for 2 and 3 workers (rows not divisible by the count), and
/// in bf16, whose mode the workers inherit. Products of fewer rows may take
/// other kernels, so the logits agree to rounding: float32's, or bfloat16's
/// 8 bits of mantissa (relative to the logits' scale).
#[test]
fn logits_on_worker_threads_equal_one_call() {
    use neuform_model::precision::{scoped, Precision};
    let (_gvs, generalizable, overfits) = networks(1, &tiny());
    let (_ovs, over) = &overfits[0];
    let (blended, _) = five_random_parts(&generalizable, over);
    let (x, lambda) = points_and_factors(301);
    let lt = Tensor::from_slice(&lambda).to_kind(Kind::Float);
    for precision in [Precision::F32, Precision::Bf16] {
        let _p = scoped(precision);
        for mode in [BlendMode::Parameters, BlendMode::Occupancy] {
            let one = blended.logits(&x, &lt, mode);
            let scale = one.abs().max().double_value(&[]).max(1.0);
            let bound = if precision == Precision::F32 { 1e-5 } else { 2e-2 } * scale;
            for workers in [2, 3] {
                let split = blended.logits_parallel(&x, &lt, mode, workers);
                assert_eq!(split.size(), one.size());
                let diff = (&split - &one).abs().max().double_value(&[]);
                assert!(diff < bound, "{precision:?} {mode:?}, {workers} workers: max logit difference {diff}");
            }
        }
    }
}

/// A point that an edit maps back past its overfitted shape's cube gets no
/// weight from its part there: the overfitted side gives the empty
/// feature's occupancy, as beyond rho of every cuboid. A part moved 0.4
/// in from the cube's side: a point 0.17 inside its face maps back to
/// 1.02 (past [`OWN_SHAPE_BOUND`]), one at its centre plus 0.05 to 0.9.
#[test]
fn nothing_maps_back_past_the_overfitted_shapes_cube() {
    let config = tiny();
    let (_gvs, generalizable, overfits) = networks(1, &config);
    let (_ovs, over) = &overfits[0];
    let code = |x: f32| Tensor::from_slice(&[x, 0.0, 0.0, 0.4, 0.4, 0.4, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]).view([1, 12]);
    let (now, frozen_cuboids) = (code(0.45), code(0.85));
    let parts = neuform_model::network::PartSet::new(
        now.shallow_clone(),
        Tensor::randn([1, 40, 6], (Kind::Float, Device::Cpu)),
    );
    let latents = tch::no_grad(|| generalizable.context(&parts).latents);
    let blended = Blended::new(
        &generalizable,
        vec![(over, NearestWeights::Kernel)],
        BlendedParts {
            cuboids: &now,
            generalizable_latents: &latents,
            frozen_latents: &latents,
            sources: &[0],
            frozen_cuboids: &frozen_cuboids,
            kept_ends: None,
        },
    )
    .unwrap();
    let x = Tensor::from_slice(&[0.62f32, 0.0, 0.0, 0.5, 0.0, 0.0]).view([2, 3]);
    let logits = blended.logits(&x, &Tensor::zeros([2], (Kind::Float, Device::Cpu)), BlendMode::Parameters);
    let empty = tch::no_grad(|| over.occupancy.forward(&Tensor::zeros([1, config.width], (Kind::Float, Device::Cpu))));
    let empty = empty.double_value(&[0]);
    assert!((logits.double_value(&[0]) - empty).abs() < 1e-6, "past the cube: {logits:?} vs {empty}");
    assert!((logits.double_value(&[1]) - empty).abs() > 1e-3, "inside the cube the part counts: {logits:?}");
}
