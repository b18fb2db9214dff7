//! Overfitting, overfitted files, edits and mixes on a tiny model and tiny
//! procedural chairs made here.

use glam::DVec3;
use neuform_data::prepare::{prepare_shape, PrepareOptions, PreparedShape};
use neuform_method::compose::{Composition, CompositionSpec, Placement, SwapSpec, Variant};
use neuform_method::edit::{EditFile, PartRef};
use neuform_method::overfit::{overfit, OverfitOptions, OverfitTarget, Overfitted};
use neuform_method::{BlendMode, MethodError, Policy};
use neuform_model::checkpoint::{load_model, save_model, LoadedModel};
use neuform_model::{Config, ModelConfig, NeuFormNet, PartFrames, TrainConfig};
use std::path::Path;
use tch::{nn, Device};

fn tiny_model(dir: &Path, seed: i64) -> LoadedModel {
    tiny_model_in(dir, seed, PartFrames::Unscaled)
}

fn tiny_model_in(dir: &Path, seed: i64, frames: PartFrames) -> LoadedModel {
    let config = Config {
        model: ModelConfig {
            width: 32,
            encoder_layers: vec![16, 32],
            mixing_blocks: 1,
            query_blocks: 2,
            heads: 4,
            ffn_ratio: 2,
            occupancy_hidden: 32,
            positional_w0: 10.0,
            rho: 0.35,
            max_parts: 16,
            frames,
            ..ModelConfig::small()
        },
        train: TrainConfig::default(),
    };
    tch::manual_seed(seed);
    let vs = nn::VarStore::new(Device::Cpu);
    let _net = NeuFormNet::new(&vs.root(), &config.model);
    // Residual outputs start at zero; perturb so that every layer matters.
    tch::no_grad(|| {
        for (_, mut v) in vs.variables() {
            let _ = v.g_add_(&(v.randn_like() * 0.05));
        }
    });
    save_model(dir, &config, &vs).unwrap();
    load_model(dir, Device::Cpu).unwrap()
}

fn chair(dir: &Path, seed: u64) -> PreparedShape {
    let shape_dir = neuform_data::synth::synth_shape("chair", seed, dir, 40).unwrap();
    let shape = neuform_data::partnet::read_shape(&shape_dir).unwrap();
    let options = PrepareOptions {
        part_points: 300,
        uniform_points: 4000,
        near_points: 4000,
        surface_resolution: 48,
        ..Default::default()
    };
    prepare_shape(&shape, &options).unwrap()
}

/// Overfitting alone, from the encoder's features: fitting them has its own test.
fn quick(steps: usize) -> OverfitOptions {
    OverfitOptions { steps, query_points: 512, learning_rate: 2e-3, latent_steps: 0, ..Default::default() }
}

fn grid_points() -> Vec<DVec3> {
    let mut v = Vec::new();
    for i in 0..9 {
        for j in 0..9 {
            for k in 0..9 {
                v.push(DVec3::new(i as f64, j as f64, k as f64) / 4.0 - DVec3::ONE);
            }
        }
    }
    v
}

#[test]
fn overfitting_fits_the_shape_and_its_file_round_trips_and_refuses_mismatches() {
    let tmp = tempfile::tempdir().unwrap();
    let generalizable = tiny_model(&tmp.path().join("model"), 1);
    let shape = chair(tmp.path(), 3);
    let target = OverfitTarget::from_prepared(&shape, Device::Cpu);
    let mut losses = Vec::new();
    let o = overfit(&generalizable, &target, &quick(60), |_, l| losses.push(l)).unwrap();
    assert_eq!(losses.len(), 60);
    let first: f64 = losses[..10].iter().sum::<f64>() / 10.0;
    let last: f64 = losses[50..].iter().sum::<f64>() / 10.0;
    assert!(last < first, "loss {first} -> {last}");
    assert!(o.record.joint_points_left_out > 0 && o.record.training_points > 0);
    assert_eq!(o.record.model_hash, generalizable.hash);

    let path = tmp.path().join("chair.safetensors");
    o.save(&path).unwrap();
    let back = Overfitted::load(&path, &generalizable).unwrap();
    assert_eq!(back.record, o.record);
    let points = grid_points();
    let (a, b) = (
        Composition::unedited(&generalizable, &o, Policy::All).unwrap(),
        Composition::unedited(&generalizable, &back, Policy::All).unwrap(),
    );
    for v in [Variant::Overfitted, Variant::NeuForm(BlendMode::Parameters)] {
        assert_eq!(a.logits(&points, v), b.logits(&points, v), "{v:?} after a round trip");
    }
    // Another model, another shape, a corrupt file: refused with reasons.
    let other = tiny_model(&tmp.path().join("other"), 2);
    let err = Overfitted::load(&path, &other).err().unwrap();
    assert!(matches!(&err, MethodError::Mismatch(m) if m.contains("another generalizable model")), "{err}");
    let other_shape = chair(tmp.path(), 4);
    let err = o.check_shape(&other_shape.id, &other_shape.cuboids).unwrap_err();
    assert!(matches!(&err, MethodError::Mismatch(m) if m.contains("was made from shape")), "{err}");
    let junk = tmp.path().join("junk.safetensors");
    std::fs::write(&junk, b"not a file").unwrap();
    let err = Overfitted::load(&junk, &generalizable).err().unwrap();
    assert!(matches!(&err, MethodError::File { path, .. } if *path == junk), "{err}");
    // A tuned tensor with a NaN: refused, naming it (it used to give an empty mesh and exit 0).
    tch::no_grad(|| {
        let mut vars = back.vs.variables();
        let (_, v) = vars.iter_mut().find(|(n, _)| n.starts_with("occupancy.")).unwrap();
        let _ = v.get(0).fill_(f64::NAN);
    });
    let nan = tmp.path().join("nan.safetensors");
    back.save(&nan).unwrap();
    let err = Overfitted::load(&nan, &generalizable).err().unwrap();
    assert!(
        matches!(&err, MethodError::File { message, .. } if message.contains("occupancy.") && message.contains("non-finite")),
        "{err}"
    );
    // Without ground truth outside joints nothing can be fitted.
    let none = OverfitOptions { joint_threshold: 0.0, ..quick(5) };
    let err = overfit(&generalizable, &target, &none, |_, _| {}).err().unwrap();
    assert!(matches!(&err, MethodError::Overfit(m) if m.contains("joint region")), "{err}");
    // Nor without an inside point outside them (a real chair whose points
    // lay 84% in joints reported "IoU 0.000 -> 1.000" and gave an empty mesh).
    let mut hollow = OverfitTarget::from_prepared(&shape, Device::Cpu);
    hollow.shape.uniform_occupancy = hollow.shape.uniform_occupancy.zeros_like();
    hollow.shape.near_occupancy = hollow.shape.near_occupancy.zeros_like();
    let err = overfit(&generalizable, &hollow, &quick(5), |_, _| {}).err().unwrap();
    assert!(
        matches!(&err, MethodError::Overfit(m) if m.contains("0 inside training points outside the joint regions")),
        "{err}"
    );
}

#[test]
fn fitted_part_features_fit_the_shape_better_and_without_fitting_the_encoders_are_kept() {
    let tmp = tempfile::tempdir().unwrap();
    let generalizable = tiny_model(&tmp.path().join("model"), 1);
    let shape = chair(tmp.path(), 3);
    let target = OverfitTarget::from_prepared(&shape, Device::Cpu);
    // The generalizable variant's loss on the shape's own samples (every one, joints included).
    let points: Vec<DVec3> =
        shape.uniform.points.iter().chain(&shape.near.points).map(|p| DVec3::from(p.map(f64::from))).collect();
    let labels: Vec<f64> = shape.uniform.occupancy.iter().chain(&shape.near.occupancy).map(|&o| f64::from(o)).collect();
    let loss = |o: &Overfitted| {
        let comp = Composition::unedited(&generalizable, o, Policy::All).unwrap();
        let logits = comp.logits(&points, Variant::Generalizable);
        let bce = |z: f64, y: f64| z.max(0.0) - z * y + (-z.abs()).exp().ln_1p();
        logits.iter().zip(&labels).map(|(&z, &y)| bce(z, y)).sum::<f64>() / labels.len() as f64
    };
    let plain = overfit(&generalizable, &target, &quick(1), |_, _| {}).unwrap();
    assert_eq!(plain.record.iou_latents_fitted, None);
    let encoded =
        tch::no_grad(|| generalizable.net.encode_parts(&target.shape.part_points, &target.shape.point_half_sizes));
    assert!(plain.features.equal(&encoded), "no fitting asked for: the encoder's features, the paper's");
    let before = loss(&plain);

    let options = OverfitOptions { latent_steps: 200, latent_learning_rate: 0.1, ..quick(1) };
    let mut steps = 0;
    let fitted = overfit(&generalizable, &target, &options, |_, _| steps += 1).unwrap();
    assert_eq!(steps, 1, "the callback counts overfitting steps");
    let after = loss(&fitted);
    // A random tiny model, and a shape whose samples differ from run to run:
    // 200 steps gave 0.55-0.86 of the loss over six runs (60 steps at 0.02,
    // before, 0.82-0.98, which made the bar below fail now and then).
    assert!(after < 0.95 * before, "the generalizable loss on the shape {before} -> {after}");
    assert!(fitted.record.iou_latents_fitted.is_some_and(|f| f.is_finite()));
    assert!(!fitted.features.equal(&encoded));
    // The shared generalizable network was left as it was, and the file keeps the fitted features.
    assert_eq!(loss(&plain), before);
    let path = tmp.path().join("fitted.safetensors");
    fitted.save(&path).unwrap();
    let back = Overfitted::load(&path, &generalizable).unwrap();
    assert_eq!(back.record, fitted.record);
    assert_eq!(loss(&back), after);
}

#[test]
fn distilled_joint_regions_keep_the_generalizable_occupancy_there() {
    let tmp = tempfile::tempdir().unwrap();
    let generalizable = tiny_model(&tmp.path().join("model"), 1);
    let shape = chair(tmp.path(), 3);
    let target = OverfitTarget::from_prepared(&shape, Device::Cpu);
    // Points of the joint regions (the shape's own samples there, whose
    // ground truth overfitting leaves out).
    let start = neuform_method::overfit::untrained(&generalizable, &target, &quick(1)).unwrap();
    let probe = Composition::unedited(&generalizable, &start, Policy::All).unwrap();
    let joints: Vec<DVec3> = shape
        .uniform
        .points
        .iter()
        .chain(&shape.near.points)
        .map(|p| DVec3::from(p.map(f64::from)))
        .filter(|&x| probe.lambda(x) >= 0.5)
        .collect();
    assert!(joints.len() > 500, "{} joint points", joints.len());
    let reference = probe.logits(&joints, Variant::Generalizable);
    let apart = |options: &OverfitOptions| {
        let o = overfit(&generalizable, &target, options, |_, _| {}).unwrap();
        let comp = Composition::unedited(&generalizable, &o, Policy::All).unwrap();
        let ours = comp.logits(&joints, Variant::Overfitted);
        let sigmoid = |z: f64| 1.0 / (1.0 + (-z).exp());
        ours.iter().zip(&reference).map(|(&a, &b)| (sigmoid(a) - sigmoid(b)).abs()).sum::<f64>() / joints.len() as f64
    };
    let free = apart(&quick(60));
    let distilled = apart(&OverfitOptions { joint_distillation: 0.5, ..quick(60) });
    // Measured 0.64x (0.130 -> 0.084); without distillation the two runs
    // differ only by the draws.
    assert!(distilled < 0.8 * free, "mean occupancy apart from the generalizable network's: {free} -> {distilled}");
    // Distilled only above every blending factor there is: nothing is, and
    // the run is the free one exactly.
    let none = apart(&OverfitOptions { joint_distillation: 0.5, distilled_from: 1.5, ..quick(60) });
    assert_eq!(none, free);
    let bad = overfit(&generalizable, &target, &OverfitOptions { joint_distillation: 1.0, ..quick(1) }, |_, _| {});
    assert!(matches!(bad, Err(MethodError::Overfit(m)) if m.contains("share")));
}

#[test]
fn mining_finds_the_overfitted_networks_fill_away_from_the_shape_and_is_recorded() {
    let tmp = tempfile::tempdir().unwrap();
    let generalizable = tiny_model(&tmp.path().join("model"), 1);
    // A network that fills far more than the shape, so that there are mistakes to mine.
    tch::no_grad(|| {
        let mut vars = generalizable.vs.variables();
        let _ = vars.get_mut("occupancy.b.bias").expect("the occupancy network's last bias").g_add_scalar_(1.0);
    });
    let shape = chair(tmp.path(), 3);
    let target = OverfitTarget::from_prepared(&shape, Device::Cpu);
    let plain = overfit(&generalizable, &target, &quick(20), |_, _| {}).unwrap();
    assert_eq!(plain.record.mined, 0, "no mining asked for, none done");
    let options = OverfitOptions { mined_points: 128, ..quick(20) };
    let mined = overfit(&generalizable, &target, &options, |_, _| {}).unwrap();
    assert!(mined.record.mined > 0, "{:?}", mined.record);
    let path = tmp.path().join("mined.safetensors");
    mined.save(&path).unwrap();
    let back = Overfitted::load(&path, &generalizable).unwrap();
    assert_eq!((back.record.options.mined_points, back.record.mined), (128, mined.record.mined));
}

#[test]
fn the_overfitted_occupancy_moves_and_stretches_with_its_cuboids() {
    for frames in [PartFrames::Unscaled, PartFrames::Scaled] {
        moves_and_stretches(frames);
    }
}

fn moves_and_stretches(frames: PartFrames) {
    // Paper: sigma_hat_{P'}(x) = sigma_hat_P(T^{-1}(x)). Moving every part
    // by t, or scaling every part about the origin, keeps which cuboid is
    // nearest, so the whole overfitted field must move or scale with them.
    let tmp = tempfile::tempdir().unwrap();
    let generalizable = tiny_model_in(&tmp.path().join("model"), 1, frames);
    let shape = chair(tmp.path(), 3);
    let o = overfit(&generalizable, &OverfitTarget::from_prepared(&shape, Device::Cpu), &quick(10), |_, _| {}).unwrap();
    let all: Vec<PartRef> = (0..shape.cuboids.len()).map(PartRef::Index).collect();
    let base = Composition::unedited(&generalizable, &o, Policy::All).unwrap();
    let points = grid_points();
    let before = base.logits(&points, Variant::Overfitted);
    let t = DVec3::new(0.1, -0.05, 0.2);
    let moved = EditFile {
        edits: vec![neuform_method::edit::Edit {
            parts: all.clone(),
            translate: Some(t.to_array()),
            ..Default::default()
        }],
    };
    let (c, _) = Composition::edit(&generalizable, &o, &moved, Policy::All).unwrap();
    let shifted: Vec<DVec3> = points.iter().map(|p| *p + t).collect();
    let after = c.logits(&shifted, Variant::Overfitted);
    let worst = before.iter().zip(&after).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-4, "{frames:?} frames, translation: worst difference {worst}");
    // A move is edited along the axes it moved along, and stretches none.
    let axes = neuform_method::evaluate::edited_axes(&c);
    assert!(!axes.is_empty() && axes.iter().all(|a| !a.stretched), "{axes:?}");
    let scaled = EditFile {
        edits: vec![neuform_method::edit::Edit {
            parts: all,
            scale: Some([1.3, 1.3, 1.3]),
            pivot: neuform_method::edit::Pivot::Point([0.0; 3]),
            ..Default::default()
        }],
    };
    let (c, _) = Composition::edit(&generalizable, &o, &scaled, Policy::All).unwrap();
    let stretched: Vec<DVec3> = points.iter().map(|p| *p * 1.3).collect();
    let after = c.logits(&stretched, Variant::Overfitted);
    let worst = before.iter().zip(&after).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(worst < 1e-4, "{frames:?} frames, scaling: worst difference {worst}");
    let axes = neuform_method::evaluate::edited_axes(&c);
    assert_eq!(axes.len(), 3 * shape.cuboids.len(), "{axes:?}");
    assert!(axes.iter().all(|a| a.stretched), "a uniform scale stretches every axis of every part: {axes:?}");
    // The generalizable network sees the new part set: it does not simply move.
    let generalizable_before = base.logits(&points, Variant::Generalizable);
    let generalizable_after = c.logits(&stretched, Variant::Generalizable);
    assert!(generalizable_before.iter().zip(&generalizable_after).any(|(a, b)| (a - b).abs() > 1e-3));

    // Kept ends: the same file serves (they are used only when blending);
    // where no part changes size nothing changes, and a scaled part's
    // overfitted field is no longer the uniformly stretched one.
    let path = tmp.path().join("o.safetensors");
    o.save(&path).unwrap();
    let asked = OverfitOptions { kept_ends: 0.1, ..o.record.options.clone() };
    let kept = Overfitted::load_matching(&path, &generalizable, &shape, &asked).expect("trained alike");
    assert_eq!(kept.record.options.kept_ends, 0.1);
    let other = OverfitOptions { steps: 11, ..asked.clone() };
    assert!(Overfitted::load_matching(&path, &generalizable, &shape, &other).is_none());
    // The same shape and cuboids with other samples (another near-surface
    // sampling) is not the file's training data.
    let mut resampled = shape.clone();
    resampled.near.points[0][0] += 1e-3;
    assert!(Overfitted::load_matching(&path, &generalizable, &resampled, &asked).is_none());
    let (c_kept, _) = Composition::edit(&generalizable, &kept, &moved, Policy::All).unwrap();
    assert_eq!(
        c_kept.logits(&shifted, Variant::Overfitted),
        Composition::edit(&generalizable, &o, &moved, Policy::All).unwrap().0.logits(&shifted, Variant::Overfitted)
    );
    let (c_kept, _) = Composition::edit(&generalizable, &kept, &scaled, Policy::All).unwrap();
    let kept_after = c_kept.logits(&stretched, Variant::Overfitted);
    let moved_most = after.iter().zip(&kept_after).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
    assert!(moved_most > 1e-3, "kept ends changed nothing ({moved_most})");
}

#[test]
fn blends_stay_between_and_mixes_use_each_parts_own_shape() {
    let tmp = tempfile::tempdir().unwrap();
    let generalizable = tiny_model(&tmp.path().join("model"), 1);
    let a = chair(tmp.path(), 3);
    let b = chair(tmp.path(), 23);
    let oa = overfit(&generalizable, &OverfitTarget::from_prepared(&a, Device::Cpu), &quick(10), |_, _| {}).unwrap();
    let ob = overfit(&generalizable, &OverfitTarget::from_prepared(&b, Device::Cpu), &quick(10), |_, _| {}).unwrap();
    let points = grid_points();
    // With no edit, lambda = 0 points are the overfitted network's, lambda = 1 the generalizable one's.
    let c = Composition::unedited(&generalizable, &oa, Policy::All).unwrap();
    let (n, g, o) = (
        c.logits(&points, Variant::NeuForm(BlendMode::Parameters)),
        c.logits(&points, Variant::Generalizable),
        c.logits(&points, Variant::Overfitted),
    );
    let (mut zeros, mut ones) = (0, 0);
    for (k, p) in points.iter().enumerate() {
        let l = c.lambda(*p);
        // (Equal up to float rounding: batches of other sizes.)
        if l == 0.0 {
            assert!((n[k] - o[k]).abs() < 1e-5, "{} vs {}", n[k], o[k]);
            zeros += 1;
        } else if l == 1.0 {
            assert!((n[k] - g[k]).abs() < 1e-5, "{} vs {}", n[k], g[k]);
            ones += 1;
        }
    }
    let between = points.iter().filter(|p| (0.0..1.0).contains(&c.lambda(**p)) && c.lambda(**p) > 0.0).count();
    assert!(zeros > 0 && between + ones > 0, "{zeros} points at 0, {between} between, {ones} at 1");
    // The changed policy with no edit is the overfitted network everywhere.
    let c = Composition::unedited(&generalizable, &oa, Policy::Changed).unwrap();
    let same = c.logits(&points, Variant::NeuForm(BlendMode::Parameters));
    assert!(same.iter().zip(&o).all(|(x, y)| (x - y).abs() < 1e-5));

    // Mix b's back into a.
    let back = vec![PartRef::Name("chair_back".into())];
    let swaps = [SwapSpec { donor: &ob, parts: back.clone(), replace: back.clone(), placement: Placement::Fit }];
    let m = Composition::mix(&generalizable, &oa, &swaps, Policy::All).unwrap();
    let donor_parts: Vec<usize> = (0..m.parts().len()).filter(|&i| m.parts()[i].source().shape == 1).collect();
    assert_eq!(donor_parts.len(), 1);
    let i = donor_parts[0];
    assert_eq!(m.parts()[i].name(), "chair_back");
    assert_eq!(m.changed(), vec![i]);
    // The recipient's kept parts come first, in order, then the donor's.
    assert_eq!(i, m.parts().len() - 1);
    let ab = a.part_names.iter().position(|n| n == "chair_back").unwrap();
    let kept: Vec<usize> = m.parts()[..i].iter().map(|p| p.source().part).collect();
    assert_eq!(kept, (0..a.part_names.len()).filter(|&j| j != ab).collect::<Vec<_>>());
    // Fit placement: the donor's back fills the recipient's back box.
    assert!((m.parts()[i].cuboid().center - a.cuboids[ab].center).length() < 1e-9);
    // The same mix as a spec, with an edit of the mixed shape on top: the
    // edit applies to the mixed shape's parts (the donor's back moves).
    let lift: EditFile = toml::from_str(&format!("[[edit]]\nparts = [{i}]\ntranslate = [0.0, 0.05, 0.0]\n")).unwrap();
    let spec = CompositionSpec { swaps: swaps.to_vec(), edits: lift.edits.clone(), ..CompositionSpec::of(&oa) };
    let e = Composition::from_spec(&generalizable, &spec, Policy::All).unwrap();
    let moved = e.parts()[i].cuboid().center - m.parts()[i].cuboid().center;
    assert!((moved - DVec3::new(0.0, 0.05, 0.0)).length() < 1e-9, "{moved}");
    assert_eq!(e.changed(), vec![i]);
    let same = m.edited(&lift, Policy::All).unwrap().0;
    assert_eq!(same.parts(), e.parts());
    // Inside the donor's back, away from joints, the donor's overfitted
    // network decides: the same as b's own, where b's back was (a fitted
    // copy of it, mapped by the placement).
    assert!(m.logits(&points, Variant::NeuForm(BlendMode::Parameters)).iter().all(|v| v.is_finite()));
    // Bad swaps are refused.
    let bad = [SwapSpec {
        donor: &ob,
        parts: vec![PartRef::Name("wing".into())],
        replace: back,
        placement: Placement::Donor,
    }];
    let err = Composition::mix(&generalizable, &oa, &bad, Policy::All).err().unwrap();
    assert!(matches!(&err, MethodError::Composition(m) if m.contains("wing")), "{err}");
}

#[test]
fn a_prepared_shape_is_scored_on_fresh_points_signed_like_its_exact_shape() {
    use rand::SeedableRng;
    let dir = tempfile::tempdir().unwrap();
    let prepared = chair(dir.path(), 5);
    // The generator's shape `chair` wrote, read back for its exact SDF.
    let exact = neuform_data::partnet::read_shape(&dir.path().join(&prepared.id))
        .unwrap()
        .procedural
        .unwrap()
        .mapped(neuform_data::prepare::normaliser(prepared.center.into(), prepared.scale));
    let eval = exact.evaluator();
    let truth =
        neuform_method::evaluate::Truth::prepared(&prepared, 3000, &mut rand_chacha::ChaCha8Rng::seed_from_u64(1));
    assert_eq!(truth.volume.len(), 3000);
    // None of them is a point overfitting trains on.
    let trained: std::collections::HashSet<[u32; 3]> =
        prepared.uniform.points.iter().chain(&prepared.near.points).map(|p| p.map(f32::to_bits)).collect();
    assert!(truth
        .volume
        .iter()
        .all(|(p, _)| !trained.contains(&[p.x as f32, p.y as f32, p.z as f32].map(f32::to_bits))));
    // Both sides of the surface are drawn, and away from the surface (more
    // than the watertight surface's cell, 0.042 here) the sign is the exact shape's.
    let inside = truth.volume.iter().filter(|(_, d)| *d < 0.0).count();
    assert!(inside > 300 && inside < 2700, "{inside} of 3000 inside");
    let clear: Vec<_> = truth.volume.iter().filter(|(p, _)| eval.sdf(*p).abs() > 0.05).collect();
    let agree = clear.iter().filter(|(p, d)| (*d < 0.0) == (eval.sdf(*p) < 0.0)).count();
    assert!(clear.len() > 400 && agree as f64 >= 0.99 * clear.len() as f64, "{agree} of {} agree", clear.len());
}
