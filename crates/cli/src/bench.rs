//! `neuform bench`: the speed figures of the geometry and data pipeline,
//! measured here rather than asserted in tests (machines are shared and
//! noisy). Prints a Markdown table; `--json FILE` keeps the numbers.

use anyhow::{bail, Result};
use clap::Args;
use glam::DVec3;
use neuform_data::prepare::{prepare_all, PrepareOptions};
use neuform_data::procedural::generate;
use neuform_data::synth::{labelled_surface, synth_shape};
use neuform_geometry::marching::{extract_dense, extract_hierarchical, BatchField, ExtractionStats, Grid, Hierarchy};
use neuform_geometry::sampling::uniform_in_box;
use neuform_geometry::winding::WindingNumber;
use neuform_model::precision::Precision;
use rand::SeedableRng;
use serde_json::json;
use std::collections::HashMap;
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args)]
pub struct BenchArgs {
    /// Which benchmark: winding, marching, pipeline, model, blend (overfitting time and
    /// blended evaluation with the shipped chair model), profile (where the network's,
    /// the blend's and the extraction's time goes, stage by stage), extraction (the
    /// hierarchical marching-cubes drivers on NeuForm's field against dense, at 48^3
    /// and 128^3), or all.
    #[arg(long, default_value = "all")]
    which: String,
    /// Marching-cubes resolution of the hierarchical-vs-dense comparison.
    #[arg(long, default_value_t = 256)]
    resolution: usize,
    /// Shapes per category for the synth + prepare figure.
    #[arg(long, default_value_t = 6)]
    shapes: u64,
    /// Overfitting steps of the blend benchmark.
    #[arg(long, default_value_t = neuform_method::OverfitOptions::default().steps)]
    steps: usize,
    /// Precisions of the network, blend and profile benchmarks' matrix products, each figure
    /// at each: f32, bf16, or both (the blend also reports how far bf16's logits are from f32's).
    #[arg(long, default_value = "both")]
    precisions: String,
    /// Also write the figures as JSON.
    #[arg(long)]
    json: Option<PathBuf>,
}

pub fn run(a: BenchArgs) -> Result<()> {
    let all = a.which == "all";
    if !all
        && !["winding", "marching", "pipeline", "model", "blend", "profile", "extraction"].contains(&a.which.as_str())
    {
        bail!(
            "unknown benchmark {:?}: expected winding, marching, pipeline, model, blend, profile, extraction or all",
            a.which
        );
    }
    let native_bf16 = neuform_model::precision::native_bf16();
    println!(
        "threads: {} (libtorch: {}); native bf16 products: {}\n",
        rayon::current_num_threads(),
        tch::get_num_threads(),
        if native_bf16 { "yes" } else { "no (bf16 is emulated here, and slow)" }
    );
    let mut out = serde_json::Map::new();
    out.insert("native_bf16".into(), native_bf16.into());
    if all || a.which == "winding" {
        out.insert("winding".into(), winding()?);
    }
    if all || a.which == "marching" {
        out.insert("marching".into(), marching(a.resolution));
    }
    if all || a.which == "pipeline" {
        out.insert("pipeline".into(), pipeline(a.shapes)?);
    }
    let precisions: Vec<Precision> = match a.precisions.as_str() {
        "both" => Precision::ALL.to_vec(),
        p => vec![Precision::parse(p).ok_or_else(|| anyhow::anyhow!("unknown --precisions {p:?}: f32, bf16 or both"))?],
    };
    if all || a.which == "model" {
        out.insert("model".into(), model(&precisions)?);
    }
    if all || a.which == "blend" {
        out.insert("blend".into(), blend(a.steps, &precisions)?);
    }
    if all || a.which == "profile" {
        out.insert("profile".into(), profile(a.steps, &precisions)?);
    }
    if all || a.which == "extraction" {
        out.insert("extraction".into(), extraction(a.steps)?);
    }
    if let Some(p) = a.json {
        neuform_geometry::write_atomic(&p, &serde_json::to_vec_pretty(&out)?)?;
    }
    Ok(())
}

/// Winding-number queries per second on a procedural chair's surface.
fn winding() -> Result<serde_json::Value> {
    let shape = generate("chair", 2)?;
    let mesh = labelled_surface(&shape, 160);
    let t = Instant::now();
    let w = WindingNumber::new(&mesh);
    let build = t.elapsed().as_secs_f64();
    let b = mesh.aabb();
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(0);
    let pts: Vec<DVec3> = (0..200_000).map(|_| uniform_in_box(b.min, b.max, &mut rng)).collect();
    let t = Instant::now();
    let values = w.winding_numbers(&pts);
    let secs = t.elapsed().as_secs_f64();
    let qps = pts.len() as f64 / secs;
    // Accuracy and the exact sum's speed on a few points.
    let t = Instant::now();
    let exact: Vec<f64> = pts[..200].iter().map(|&p| w.winding_number_exact(p)).collect();
    let exact_qps = 200.0 / t.elapsed().as_secs_f64();
    let max_err = exact.iter().zip(&values).map(|(e, v)| (e - v).abs()).fold(0.0, f64::max);
    let wrong = exact.iter().zip(&values).filter(|(e, v)| (**e >= 0.5) != (**v >= 0.5)).count();
    println!("## Winding numbers\n");
    println!("| triangles | build (s) | queries/s (fast) | queries/s (exact sum, 1 thread) | max error vs exact (200 pts) | labels that differ |");
    println!("|---|---|---|---|---|---|");
    println!("| {} | {build:.3} | {qps:.0} | {exact_qps:.0} | {max_err:.2e} | {wrong} |\n", mesh.faces.len());
    Ok(
        json!({"triangles": mesh.faces.len(), "build_s": build, "queries_per_s": qps, "exact_queries_per_s_one_thread": exact_qps, "max_error": max_err, "labels_that_differ": wrong}),
    )
}

/// Field evaluations of hierarchical vs dense marching cubes on an exact
/// SDF (a procedural chair, normalised to [-1, 1]).
fn marching(resolution: usize) -> serde_json::Value {
    let shape = generate("chair", 2).unwrap();
    let b = shape.bounds();
    let s = 2.0 / b.extent().max_element();
    let n = glam::DAffine3::from_scale(DVec3::splat(s)) * glam::DAffine3::from_translation(-b.center());
    let normalised = shape.mapped(n);
    let e = normalised.evaluator();
    let field = |p: DVec3| e.sdf(p);
    let grid = Grid::cube(neuform_method::output::NORMALISED_EXTENT, resolution);
    println!("## Marching cubes at {resolution}^3 (exact SDF of a procedural chair)\n");
    println!("| driver | evaluations | share of dense | seconds | triangles |");
    println!("|---|---|---|---|---|");
    let t = Instant::now();
    let (dense, ds) = extract_dense(&field, grid, 0.0);
    let dense_s = t.elapsed().as_secs_f64();
    println!("| dense | {} | 100% | {dense_s:.2} | {} |", ds.evaluations, dense.faces.len());
    let mut rows = vec![
        json!({"driver": "dense", "evaluations": ds.evaluations, "seconds": dense_s, "triangles": dense.faces.len()}),
    ];
    for (name, h) in [
        (
            "hierarchical, sign change + dilation 1, coarse 32",
            Hierarchy { coarse_resolution: 32, dilation: 1, lipschitz: None, trace: false, refine: 0 },
        ),
        (
            "hierarchical, Lipschitz bound + dilation 1, coarse 32",
            Hierarchy { coarse_resolution: 32, dilation: 1, lipschitz: Some(1.0), trace: false, refine: 0 },
        ),
        (
            "hierarchical, sign change, traced, coarse 32",
            Hierarchy { coarse_resolution: 32, lipschitz: None, ..Default::default() },
        ),
        (
            "hierarchical, Lipschitz bound, traced, coarse 32",
            Hierarchy { coarse_resolution: 32, lipschitz: Some(1.0), ..Default::default() },
        ),
    ] {
        let t = Instant::now();
        let (m, hs) = extract_hierarchical(&field, grid, 0.0, h);
        let secs = t.elapsed().as_secs_f64();
        let share = hs.evaluations as f64 / ds.evaluations as f64;
        println!("| {name} | {} | {:.2}% | {secs:.2} | {} |", hs.evaluations, share * 100.0, m.faces.len());
        rows.push(json!({"driver": name, "evaluations": hs.evaluations, "share_of_dense": share, "seconds": secs, "triangles": m.faces.len(), "same_triangles_as_dense": m.faces.len() == dense.faces.len()}));
    }
    println!();
    json!(rows)
}

/// Shapes per second for synth and for prepare, per category.
fn pipeline(count: u64) -> Result<serde_json::Value> {
    let tmp = tempfile_dir()?;
    println!("## Synthesis and preparation ({count} shapes per category, resolution 160, paper's sample counts)\n");
    println!("| category | synth shapes/s | prepare shapes/s | both shapes/s |");
    println!("|---|---|---|---|");
    let mut rows = Vec::new();
    for cat in neuform_data::procedural::CATEGORIES {
        let dir = tmp.join(cat);
        let t = Instant::now();
        let dirs: Vec<PathBuf> = {
            use rayon::prelude::*;
            (0..count).into_par_iter().map(|s| synth_shape(cat, s, &dir, 160)).collect::<Result<_, _>>()?
        };
        let synth_s = t.elapsed().as_secs_f64();
        let t = Instant::now();
        let summary =
            prepare_all(&dirs, &tmp.join(format!("{cat}-prepared")), &PrepareOptions::default(), None, &|| ())?;
        let prep_s = t.elapsed().as_secs_f64();
        if !summary.skipped.is_empty() {
            bail!("{cat}: {} shapes skipped: {:?}", summary.skipped.len(), summary.skipped);
        }
        let n = count as f64;
        println!("| {cat} | {:.2} | {:.2} | {:.2} |", n / synth_s, n / prep_s, n / (synth_s + prep_s));
        rows.push(json!({"category": cat, "shapes": count, "synth_s": synth_s, "prepare_s": prep_s}));
    }
    println!();
    let _ = std::fs::remove_dir_all(&tmp);
    Ok(json!(rows))
}

fn tempfile_dir() -> Result<PathBuf> {
    let dir = std::env::temp_dir().join(format!("neuform-bench-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    Ok(dir)
}

/// The network benchmarks' case: a `preset` network with seeded weights,
/// eight boxes in a chair-like layout with random part points, and 65,536
/// random query points in [-1, 1]^3.
fn bench_network(
    preset: &str,
) -> Result<(tch::nn::VarStore, neuform_model::NeuFormNet, neuform_model::network::PartSet, tch::Tensor)> {
    use neuform_model::network::PartSet;
    use neuform_model::ModelConfig;
    use tch::{Device, Kind, Tensor};
    let opts = (Kind::Float, Device::Cpu);
    let Some(c) = ModelConfig::preset(preset) else { bail!("no preset {preset:?}") };
    tch::manual_seed(0);
    let vs = tch::nn::VarStore::new(Device::Cpu);
    let net = neuform_model::NeuFormNet::new(&vs.root(), &c);
    let codes: Vec<f32> = (0..8)
        .flat_map(|i| {
            let x = if i % 2 == 0 { -0.5 } else { 0.5 };
            let z = if (i / 2) % 2 == 0 { -0.5 } else { 0.5 };
            let y = if i < 4 { -0.5 } else { 0.3 };
            [x, y, z, 0.3, 0.8, 0.3, 1.0, 0.0, 0.0, 0.0, 1.0, 0.0]
        })
        .collect();
    let parts = PartSet::new(Tensor::from_slice(&codes).view([8, 12]), Tensor::randn([8, 4096, 6], opts));
    let x = Tensor::rand([65536, 3], opts) * 2.0 - 1.0;
    Ok((vs, net, parts, x))
}

/// Training and inference points per second of the network for the small
/// and paper presets, and the share of the machine's matrix-multiply
/// FLOP/s that inference reaches.
fn model(precisions: &[Precision]) -> Result<serde_json::Value> {
    use tch::{Device, Kind, Tensor};
    let opts = (Kind::Float, Device::Cpu);
    // The machine's matmul rate: 1024^2 x 1024^2, best of 5.
    let a = Tensor::randn([1024, 1024], opts);
    let b = Tensor::randn([1024, 1024], opts);
    let _ = a.matmul(&b);
    let best = (0..5)
        .map(|_| {
            let t = Instant::now();
            let _ = a.matmul(&b).sum(Kind::Float).double_value(&[]);
            t.elapsed().as_secs_f64()
        })
        .fold(f64::INFINITY, f64::min);
    let matmul_flops = 2.0 * 1024f64.powi(3) / best;
    println!("## Network (8 parts, 4096 encoder points per part, {} threads)\n", tch::get_num_threads());
    println!("matrix multiply (1024^3, f32): {:.1} GFLOP/s\n", matmul_flops / 1e9);
    println!("| preset | precision | parameters | (point, part) pairs per point | inference points/s | inference GFLOP/s (share of f32 matmul) | training points/s |");
    println!("|---|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    for (name, precision) in ["small", "paper"].into_iter().flat_map(|n| precisions.iter().map(move |&p| (n, p))) {
        let _precision = neuform_model::precision::scoped(precision);
        let (vs, net, parts, x) = bench_network(name)?;
        let c = net.config.clone();
        let params: i64 = vs.trainable_variables().iter().map(|t| t.numel() as i64).sum();
        let (secs, pairs) = tch::no_grad(|| {
            let t = Instant::now();
            let ctx = net.context(&parts);
            for chunk in x.split(16384, 0) {
                let _ = net.logits(&ctx, &chunk).sum(Kind::Float).double_value(&[]);
            }
            let secs = t.elapsed().as_secs_f64();
            let local = ctx.frames.local(&x);
            let w = neuform_model::network::triweight(&ctx.frames.signed_distance(&local), c.rho);
            (secs, w.gt(0.0).sum(Kind::Float).double_value(&[]) / 65536.0)
        });
        let infer_pps = 65536.0 / secs;
        // Multiply-adds per (point, part) pair in f^x, and per point in f^o.
        let (d, h) = (c.width as f64, c.occupancy_hidden as f64);
        // The folded attention (d → heads·n → d, n = 8 parts) and the FFN.
        let per_block = 2.0 * (2.0 * d * c.heads as f64 * 8.0 + 2.0 * c.ffn_ratio as f64 * d * d);
        let per_pair = 2.0 * (3.0 * d + d * d) + c.query_blocks as f64 * per_block;
        let per_point = pairs * per_pair + 2.0 * (d * h + h);
        let flops = per_point * infer_pps;
        // Training: forward and backward on 4096 labelled points, 3 steps.
        let y = Tensor::rand([4096], opts).gt(0.5).to_kind(Kind::Float);
        let xt = x.narrow(0, 0, 4096);
        let t = Instant::now();
        for _ in 0..3 {
            let ctx = net.context(&parts);
            let loss =
                net.logits(&ctx, &xt).binary_cross_entropy_with_logits::<Tensor>(&y, None, None, tch::Reduction::Mean);
            loss.backward();
        }
        let train_pps = 3.0 * 4096.0 / t.elapsed().as_secs_f64();
        println!(
            "| {name} (width {}) | {} | {params} | {pairs:.2} | {infer_pps:.0} | {:.1} ({:.0}%) | {train_pps:.0} |",
            c.width,
            precision.name(),
            flops / 1e9,
            100.0 * flops / matmul_flops
        );
        rows.push(json!({"preset": name, "precision": precision.name(), "parameters": params, "pairs_per_point": pairs, "inference_points_per_s": infer_pps, "inference_flops": flops, "matmul_flops": matmul_flops, "training_points_per_s": train_pps}));
    }
    println!();
    Ok(json!(rows))
}

/// The blend and profile benchmarks' case: procedural chair seed 3,
/// prepared, overfitted for `steps` with the shipped chair model, and the
/// demo's edit of it (longer legs, a taller back).
struct BlendCase {
    dir: PathBuf,
    prepared: neuform_data::prepare::PreparedShape,
    generalizable: neuform_model::checkpoint::LoadedModel,
    overfitted: neuform_method::overfit::Overfitted,
    overfit_seconds: f64,
    query_points: usize,
}

impl BlendCase {
    fn new(steps: usize) -> Result<Self> {
        use neuform_method::overfit::{overfit, OverfitOptions, OverfitTarget};
        let dir = tempfile_dir()?;
        let shape_dir = synth_shape("chair", 3, &dir, 128)?;
        let prepared = neuform_data::prepare::prepare_shape(
            &neuform_data::partnet::read_shape(&shape_dir)?,
            &PrepareOptions::default(),
        )?;
        let generalizable =
            neuform_model::checkpoint::load_model(&crate::model::shipped_model("chair"), tch::Device::Cpu)?;
        let options = OverfitOptions { steps, ..Default::default() };
        let t = Instant::now();
        let overfitted =
            overfit(&generalizable, &OverfitTarget::from_prepared(&prepared, tch::Device::Cpu), &options, |_, _| {})?;
        let overfit_seconds = t.elapsed().as_secs_f64();
        Ok(Self { dir, prepared, generalizable, overfitted, overfit_seconds, query_points: options.query_points })
    }

    fn edited(&self) -> Result<neuform_method::compose::Composition<'_>> {
        let edits: neuform_method::EditFile = toml::from_str(crate::demo::DEMO_EDIT)?;
        let (c, _) = neuform_method::compose::Composition::edit(
            &self.generalizable,
            &self.overfitted,
            &edits,
            neuform_method::Policy::All,
        )?;
        Ok(c)
    }

    /// The shape's own query points: 50k uniform, 50k near the surface.
    fn points(&self) -> Vec<DVec3> {
        let p = &self.prepared;
        p.uniform
            .points
            .iter()
            .chain(&p.near.points)
            .map(|p| DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64))
            .collect()
    }
}

impl Drop for BlendCase {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.dir);
    }
}

/// Overfitting time for one procedural chair with the shipped model, and
/// points per second of the generalizable network alone, the overfitted
/// network alone and NeuForm's blend on the demo's edit (longer legs, a
/// taller back), at the shape's own query points (50k uniform, 50k near
/// the surface).
fn blend(steps: usize, precisions: &[Precision]) -> Result<serde_json::Value> {
    use neuform_method::compose::Variant;
    use neuform_method::BlendMode;
    let case = BlendCase::new(steps)?;
    let c = case.edited()?;
    let points = case.points();
    let lambdas: Vec<f64> = points.iter().map(|&p| c.lambda(p)).collect();
    let share = |f: &dyn Fn(f64) -> bool| lambdas.iter().filter(|&&l| f(l)).count() as f64 / lambdas.len() as f64;
    println!(
        "## Overfitting and blended evaluation (shipped chair model, chair seed 3, {} threads)\n",
        tch::get_num_threads()
    );
    println!(
        "overfitting: {steps} steps of {} points in {:.1} s ({:.0} ms per step)\n",
        case.query_points,
        case.overfit_seconds,
        1000.0 * case.overfit_seconds / steps as f64
    );
    println!(
        "points: {} (lambda = 0: {:.1}%, between: {:.1}%, = 1: {:.1}%)\n",
        points.len(),
        100.0 * share(&|l| l == 0.0),
        100.0 * share(&|l| l > 0.0 && l < 1.0),
        100.0 * share(&|l| l == 1.0)
    );
    println!("| variant | precision | points/s | relative to the generalizable network at f32 | max abs logit difference to f32 | inside/outside that differ from f32 |\n|---|---|---|---|---|---|");
    let mut rows = Vec::new();
    let mut base = f64::NAN;
    let variants = [
        Variant::Generalizable,
        Variant::Overfitted,
        Variant::NeuForm(BlendMode::Parameters),
        Variant::NeuForm(BlendMode::Occupancy),
    ];
    let exact: Vec<Vec<f64>> = {
        let _p = neuform_model::precision::scoped(Precision::F32);
        variants
            .iter()
            .map(|&v| points.chunks(neuform_method::compose::BATCH).flat_map(|chunk| c.logits(chunk, v)).collect())
            .collect()
    };
    for &precision in precisions {
        let _p = neuform_model::precision::scoped(precision);
        for (v, exact) in variants.iter().zip(&exact) {
            let t = Instant::now();
            let logits: Vec<f64> =
                points.chunks(neuform_method::compose::BATCH).flat_map(|chunk| c.logits(chunk, *v)).collect();
            let pps = points.len() as f64 / t.elapsed().as_secs_f64();
            if base.is_nan() {
                base = pps;
            }
            let max_diff = logits.iter().zip(exact).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
            let flips = logits.iter().zip(exact).filter(|(a, b)| (**a > 0.0) != (**b > 0.0)).count();
            println!(
                "| {} | {} | {pps:.0} | {:.2} | {max_diff:.2e} | {flips} of {} |",
                v.name(),
                precision.name(),
                pps / base,
                points.len()
            );
            rows.push(json!({"variant": v.name(), "precision": precision.name(), "points_per_s": pps, "max_abs_logit_difference": max_diff, "sign_flips": flips}));
        }
    }
    println!("\n(NeuForm's figure includes computing lambda for every point.)\n");
    // The worker split (`neuform_model::parallel`) against one call on
    // this thread's libtorch threads, alternated so that both see the
    // same minutes of a shared machine.
    let workers = neuform_model::parallel::workers(tch::Device::Cpu);
    let neuform = Variant::NeuForm(BlendMode::Parameters);
    let mut rates: [Vec<f64>; 2] = Default::default();
    for _ in 0..3 {
        for (slot, w) in [(0, 1), (1, workers)] {
            let t = Instant::now();
            for chunk in points.chunks(neuform_method::compose::BATCH) {
                let _ = c.logits_on(chunk, neuform, w);
            }
            rates[slot].push(points.len() as f64 / t.elapsed().as_secs_f64());
        }
    }
    let fmt = |r: &[f64]| r.iter().map(|v| format!("{v:.0}")).collect::<Vec<_>>().join(", ");
    println!(
        "NeuForm (f32), three alternations: one call on {} libtorch threads {} points/s; {workers} workers of one \
         thread {} points/s\n",
        tch::get_num_threads(),
        fmt(&rates[0]),
        fmt(&rates[1])
    );
    Ok(
        json!({"overfit_steps": steps, "overfit_seconds": case.overfit_seconds, "lambda_zero": share(&|l| l == 0.0), "lambda_between": share(&|l| l > 0.0 && l < 1.0), "variants": rows, "neuform_one_call": rates[0], "neuform_workers": rates[1], "workers": workers}),
    )
}

/// Where the time goes (`neuform_model::profile` stage timers on the real
/// forward passes): the small preset's inference and training step, and on
/// the blend benchmark's case NeuForm's blended evaluation of its 100k query
/// points and the refined extraction at 128^3 (as the demo and the Studio's
/// refined mesh do it).
fn profile(steps: usize, precisions: &[Precision]) -> Result<serde_json::Value> {
    use neuform_method::compose::Variant;
    use neuform_method::BlendMode;
    use neuform_model::profile::{record, span, Stage};
    let mut out = serde_json::Map::new();
    let mut table = |title: &str, total: f64, stages: &[Stage], unit: &str| {
        println!("### {title}: {total:.3} s{unit}\n\n| stage | seconds | share | spans |\n|---|---|---|---|");
        let mut covered = 0.0;
        for st in stages {
            covered += st.seconds;
            println!("| {} | {:.3} | {:.1}% | {} |", st.name, st.seconds, 100.0 * st.seconds / total, st.calls);
        }
        println!("| (outside the stages) | {:.3} | {:.1}% | |\n", total - covered, 100.0 * (total - covered) / total);
        out.insert(
            title.to_string(),
            json!({"seconds": total, "stages": stages.iter().map(|s| json!({"stage": s.name, "seconds": s.seconds, "spans": s.calls})).collect::<Vec<_>>()}),
        );
    };
    println!("## Profile ({} threads)\n", tch::get_num_threads());
    {
        let (_vs, net, parts, x) = bench_network("small")?;
        let ((), total, stages) = record(|| {
            tch::no_grad(|| {
                let ctx = {
                    let _s = span("per-shape context");
                    net.context(&parts)
                };
                for chunk in x.split(16384, 0) {
                    let _ = net.logits(&ctx, &chunk);
                }
            })
        });
        table("small preset, inference of 65,536 points", total, &stages, "");
        let y = tch::Tensor::rand([4096], (tch::Kind::Float, tch::Device::Cpu)).gt(0.5).to_kind(tch::Kind::Float);
        let xt = x.narrow(0, 0, 4096);
        let ((), total, stages) = record(|| {
            for _ in 0..3 {
                let ctx = {
                    let _s = span("per-shape context");
                    net.context(&parts)
                };
                let loss = net.logits(&ctx, &xt).binary_cross_entropy_with_logits::<tch::Tensor>(
                    &y,
                    None,
                    None,
                    tch::Reduction::Mean,
                );
                let _s = span("backward");
                loss.backward();
            }
        });
        table("small preset, 3 training steps of 4,096 points (forward + backward)", total, &stages, "");
    }
    let case = BlendCase::new(steps)?;
    // What every request of the Studio pays before it evaluates a point.
    let t = Instant::now();
    let c = case.edited()?;
    let composition_seconds = t.elapsed().as_secs_f64();
    println!("### Making the composition of the demo's edit (per Studio request): {composition_seconds:.3} s\n");
    let points = case.points();
    for &precision in precisions {
        let _p = neuform_model::precision::scoped(precision);
        let ((), total, stages) = record(|| {
            for chunk in points.chunks(neuform_method::compose::BATCH) {
                let _ = c.logits(chunk, Variant::NeuForm(BlendMode::Parameters));
            }
        });
        table(
            &format!(
                "NeuForm's blended evaluation ({}), 100k query points of chair 3 under the demo's edit",
                precision.name()
            ),
            total,
            &stages,
            &format!(" ({:.0} points/s)", points.len() as f64 / total),
        );
    }
    let field = c.field(Variant::NeuForm(BlendMode::Parameters));
    type Extraction = fn(&dyn BatchField, f64, usize) -> (neuform_geometry::TriMesh, ExtractionStats);
    let extractions: [(&str, Extraction, usize); 2] = [
        (
            "NeuForm's preview extraction at 48^3 (same case, as the Studio's drag previews)",
            neuform_method::output::extract_preview,
            48,
        ),
        ("NeuForm's refined extraction at 128^3 (same case)", neuform_method::output::extract, 128),
    ];
    for (title, extract, resolution) in extractions {
        let ((mesh, st), total, stages) = record(|| extract(&field, c.extent(), resolution));
        table(title, total, &stages, &format!(" ({} evaluations, {} triangles)", st.evaluations, mesh.faces.len()));
    }
    out.insert("composition".into(), json!({"seconds": composition_seconds}));
    Ok(serde_json::Value::Object(out))
}

/// The hierarchical drivers on NeuForm's field (the demo's edit of chair 3,
/// as the Studio extracts it) against dense marching cubes of the same
/// field: evaluations, seconds, and the dense triangles each one misses
/// (every cell a driver polygonises has the dense grid's values, so a
/// driver's mesh is the dense mesh less the cells it never reached). Rows
/// that start from 1/8 of the cells need a grid of a multiple of 8 cells;
/// where that is another grid, they are compared with the most careful
/// driver on it (logit slope, dilation 1, traced) instead of dense.
fn extraction(steps: usize) -> Result<serde_json::Value> {
    use neuform_method::compose::Variant;
    use neuform_method::output::{self, EDGE_REFINEMENT_ROUNDS, LOGIT_SLOPE};
    use neuform_method::BlendMode;
    let case = BlendCase::new(steps)?;
    let c = case.edited()?;
    let field = c.field(Variant::NeuForm(BlendMode::Parameters));
    let mut rows = Vec::new();
    for resolution in [48usize, 128] {
        let grid = output::grid_for(c.extent(), resolution);
        let t = Instant::now();
        let (dense, ds) = extract_dense(&field, grid, 0.0);
        let dense_s = t.elapsed().as_secs_f64();
        println!("## Extraction of NeuForm's field at {resolution}^3 (the demo's edit of chair 3, {steps} overfitting steps)\n");
        println!("| driver | evaluations | seconds | triangles | dense triangles missed |");
        println!("|---|---|---|---|---|");
        println!("| dense | {} | {dense_s:.2} | {} | 0 |", ds.evaluations, dense.faces.len());
        let slope = Some(LOGIT_SLOPE);
        let before = Hierarchy { dilation: 1, trace: false, ..Default::default() };
        let variants: Vec<(String, usize, Hierarchy)> = vec![
            ("before: sign change + dilation 1 (the preview)".into(), 4, Hierarchy { lipschitz: None, ..before }),
            ("before: logit slope + dilation 1 (refined)".into(), 4, Hierarchy { lipschitz: slope, ..before }),
            (
                "sign change + dilation 1, traced".into(),
                4,
                Hierarchy { lipschitz: None, dilation: 1, ..Default::default() },
            ),
            ("after: sign change, traced (the preview)".into(), 4, Hierarchy { lipschitz: None, ..Default::default() }),
            ("after: logit slope, traced (refined)".into(), 4, Hierarchy { lipschitz: slope, ..Default::default() }),
            (
                format!("logit slope, traced, {EDGE_REFINEMENT_ROUNDS} rounds along the edges (`extract`)"),
                4,
                Hierarchy { lipschitz: slope, refine: EDGE_REFINEMENT_ROUNDS, ..Default::default() },
            ),
            (
                "sign change, traced, from 1/8 of the cells".into(),
                8,
                Hierarchy { lipschitz: None, ..Default::default() },
            ),
            (
                "logit slope, traced, from 1/8 of the cells".into(),
                8,
                Hierarchy { lipschitz: slope, ..Default::default() },
            ),
        ];
        let mut references: HashMap<usize, usize> = HashMap::new();
        references.insert(grid.resolution, dense.faces.len());
        for (name, m, h) in variants {
            let cells = grid.resolution.div_ceil(m) * m;
            let g = Grid::cube(c.extent(), cells);
            let reference = *references.entry(cells).or_insert_with(|| {
                let careful =
                    Hierarchy { lipschitz: slope, dilation: 1, trace: true, coarse_resolution: cells / 4, refine: 0 };
                extract_hierarchical(&field, g, 0.0, careful).0.faces.len()
            });
            let h = Hierarchy { coarse_resolution: cells / m, ..h };
            let t = Instant::now();
            let (mesh, hs) = extract_hierarchical(&field, g, 0.0, h);
            let secs = t.elapsed().as_secs_f64();
            let missed = reference as i64 - mesh.faces.len() as i64;
            println!("| {name} ({cells} cells) | {} | {secs:.2} | {} | {missed} |", hs.evaluations, mesh.faces.len());
            rows.push(json!({"resolution": resolution, "driver": name, "cells": cells, "evaluations": hs.evaluations, "seconds": secs, "triangles": mesh.faces.len(), "dense_triangles": dense.faces.len(), "dense_seconds": dense_s}));
        }
        println!();
    }
    Ok(json!(rows))
}
