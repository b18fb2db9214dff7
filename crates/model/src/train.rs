//! Training of the generalizable network (paper, "Training details"): BCE on
//! occupancy, Adam with exponential decay per epoch, a fixed number of query
//! points per shape per step, validation IoU each epoch, atomic checkpoints
//! that resume bit for bit.
//! Adam is [`crate::adam::Adam`]; where a run stands is
//! [`crate::checkpoint::TrainState`].

use crate::adam::Adam;
use crate::checkpoint::{self, Checkpoint, EpochRecord, TrainState};
use crate::config::Config;
use crate::dataset::{iou, TrainShape};
use crate::error::ModelError;
use crate::network::NeuFormNet;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use std::path::Path;
use tch::{nn, Tensor};

/// How a training run begins.
#[derive(Clone, Debug, PartialEq)]
pub enum Start {
    /// Freshly initialised weights.
    Fresh,
    /// The checkpoint in the output folder, bit for bit (optimizer included).
    Resume,
    /// Another checkpoint's weights (same model config), with a fresh
    /// optimizer and schedule: to continue a shipped model on new data.
    Init(std::path::PathBuf),
}

/// What the caller sees as training goes.
pub struct StepReport {
    pub epoch: usize,
    pub step: u64,
    pub steps_per_epoch: usize,
    pub loss: f64,
    pub points_per_second: f64,
}

pub enum Event<'a> {
    Step(&'a StepReport),
    Epoch(&'a EpochRecord),
}

/// The order of the training shapes in `epoch`: a seeded shuffle.
fn epoch_order(n: usize, seed: u64, epoch: usize) -> Vec<usize> {
    use rand::seq::SliceRandom;
    let mut order: Vec<usize> = (0..n).collect();
    order.shuffle(&mut ChaCha8Rng::seed_from_u64(seed ^ (epoch as u64).wrapping_mul(0x9e37_79b9_7f4a_7c15)));
    order
}

/// The learning rate of optimizer step `step` (counted from 0 over the
/// whole run, resumptions included) in epoch `epoch`: the configured rate,
/// decayed per epoch, times a linear warm-up over the first
/// `warmup_steps` and a half cosine from 1 to 0 over `cosine_steps` (SGDR's
/// annealing, Loshchilov and Hutter 2017, without restarts).
pub fn learning_rate(t: &crate::config::TrainConfig, epoch: usize, step: u64) -> f64 {
    let mut lr = t.learning_rate * t.decay_per_epoch.powi(epoch as i32);
    if step < t.warmup_steps {
        lr *= (step + 1) as f64 / t.warmup_steps as f64;
    }
    if t.cosine_steps > 0 {
        let u = step.min(t.cosine_steps) as f64 / t.cosine_steps as f64;
        lr *= 0.5 * (1.0 + (std::f64::consts::PI * u).cos());
    }
    lr
}

/// Mean BCE-with-logits over a batch of shapes, for one step. The draws of
/// step `step` come from a generator seeded by the step alone, so that a
/// resumed run draws exactly what the uninterrupted one would have.
pub fn batch_loss(net: &NeuFormNet, shapes: &[&TrainShape], config: &Config, step: u64) -> Tensor {
    let t = &config.train;
    let mut rng = ChaCha8Rng::seed_from_u64(config.train.seed.wrapping_add(step.wrapping_mul(0x2545_f491_4f6c_dd1d)));
    let mut total: Option<Tensor> = None;
    for s in shapes {
        let ctx = net.context(&s.part_set(t.encoder_points, &mut rng));
        let (x, y) = s.queries(t.query_points, t.uniform_fraction, &mut rng);
        let logits = net.logits(&ctx, &x);
        let loss = logits.binary_cross_entropy_with_logits::<Tensor>(&y, None, None, tch::Reduction::Mean);
        total = Some(match total {
            Some(acc) => acc + loss,
            None => loss,
        });
    }
    total.expect("a batch has shapes") / shapes.len() as f64
}

/// Mean IoU over shapes on their first `points` uniform query points.
pub fn validation_iou(net: &NeuFormNet, shapes: &[TrainShape], points: usize) -> f64 {
    if shapes.is_empty() {
        return f64::NAN;
    }
    tch::no_grad(|| {
        let total: f64 = shapes
            .iter()
            .map(|s| {
                let ctx = net.context(&s.full_part_set());
                let n = (points as i64).min(s.uniform.size()[0]);
                let logits = net.logits(&ctx, &s.uniform.narrow(0, 0, n));
                iou(&logits, &s.uniform_occupancy.narrow(0, 0, n))
            })
            .sum();
        total / shapes.len() as f64
    })
}

/// Shapes divided for a run: what it trains on, the validation shapes (the
/// last `validation` unedited shapes, in the given order), and the edited
/// configurations of those validation shapes; every other edited
/// configuration trains.
struct Split {
    train: Vec<TrainShape>,
    validation: Vec<TrainShape>,
    edited_validation: Vec<TrainShape>,
}

fn split(shapes: Vec<TrainShape>, validation: usize) -> Result<Split, ModelError> {
    let (originals, edited): (Vec<TrainShape>, Vec<TrainShape>) =
        shapes.into_iter().partition(|s| s.edited_from.is_none());
    if originals.len() <= validation {
        return Err(ModelError::Training(format!(
            "{} unedited shapes: need more than the {validation} held out for validation",
            originals.len()
        )));
    }
    let mut train = originals;
    let validation = train.split_off(train.len() - validation);
    let held_out: std::collections::HashSet<&str> = validation.iter().map(|s| s.id.as_str()).collect();
    let (edited_validation, edited_train): (Vec<TrainShape>, Vec<TrainShape>) =
        edited.into_iter().partition(|s| s.edited_from.as_deref().is_some_and(|o| held_out.contains(o)));
    train.extend(edited_train);
    Ok(Split { train, validation, edited_validation })
}

/// Trains into `out` (from `start`). The last `validation_shapes` unedited
/// shapes are held out for validation, with their edited configurations.
pub fn train(
    shapes: Vec<TrainShape>,
    config: &Config,
    out: &Path,
    start: Start,
    mut on_event: impl FnMut(Event),
) -> Result<TrainState, ModelError> {
    let t = &config.train;
    if t.threads > 0 {
        tch::set_num_threads(t.threads as i32);
    }
    let device = shapes.first().ok_or_else(|| ModelError::Training("no shapes to train on".into()))?.cuboids.device();
    let Split { train: train_set, validation: val_set, edited_validation: edited_val } =
        split(shapes, t.validation_shapes)?;
    tracing::info!(
        "{} training shapes ({} edited configurations), {} validation shapes and {} of their edited configurations",
        train_set.len(),
        train_set.iter().filter(|s| s.edited_from.is_some()).count(),
        val_set.len(),
        edited_val.len()
    );
    let mut vs = nn::VarStore::new(device);
    tch::manual_seed(t.seed as i64);
    let net = NeuFormNet::new(&vs.root(), &config.model);
    let mut adam = Adam::new(&vs, &[]);
    let mut state = TrainState::default();
    match &start {
        Start::Fresh => {}
        Start::Resume | Start::Init(_) => {
            let from = if let Start::Init(dir) = &start { dir.as_path() } else { out };
            let ck = Checkpoint::open(from)?;
            let fits = match start {
                Start::Resume => ck.config.model == config.model,
                _ => ck.config.model.same_weights_as(&config.model),
            };
            if !fits {
                return Err(ModelError::file(from, "the checkpoint's model config differs from the one given"));
            }
            if ck.config.model.frame_map() != config.model.frame_map() {
                tracing::info!(
                    "initialising a model in {} from weights trained in {}",
                    config.model.frame_map(),
                    ck.config.model.frame_map()
                );
            }
            ck.load_weights(&mut vs)?;
            if start == Start::Resume {
                state = ck.load_training(&mut adam)?;
            } else {
                state.initialised_from =
                    Some(format!("{} (weights {})", from.display(), checkpoint::content_hash(&vs, &config.model)));
            }
        }
    }
    let batch = t.batch_shapes.max(1);
    let steps_per_epoch = train_set.len().div_ceil(batch);
    let start = std::time::Instant::now();
    let base_seconds = state.seconds;
    let deadline = (t.time_limit_minutes > 0.0).then_some(t.time_limit_minutes * 60.0);
    let mut lr = learning_rate(t, state.epoch, state.step);
    while state.epoch < t.epochs {
        let order = epoch_order(train_set.len(), t.seed, state.epoch);
        while state.step_in_epoch < steps_per_epoch {
            let step_start = std::time::Instant::now();
            let k = state.step_in_epoch * batch;
            let shapes: Vec<&TrainShape> =
                order[k..(k + batch).min(order.len())].iter().map(|&i| &train_set[i]).collect();
            lr = learning_rate(t, state.epoch, state.step);
            adam.zero_grad();
            let loss = batch_loss(&net, &shapes, config, state.step);
            let value = loss.double_value(&[]);
            if !value.is_finite() {
                return Err(ModelError::Training(format!(
                    "loss became {value} at step {}; the last good checkpoint in {} is kept",
                    state.step,
                    out.display()
                )));
            }
            loss.backward();
            adam.step(lr);
            state.step += 1;
            state.step_in_epoch += 1;
            state.epoch_loss_sum += value;
            state.seconds = base_seconds + start.elapsed().as_secs_f64();
            let pps = (shapes.len() * t.query_points) as f64 / step_start.elapsed().as_secs_f64();
            if state.step % 25 == 0 {
                tracing::debug!("step {} loss {value:.4} ({pps:.0} points/s)", state.step);
            }
            on_event(Event::Step(&StepReport {
                epoch: state.epoch,
                step: state.step,
                steps_per_epoch,
                loss: value,
                points_per_second: pps,
            }));
            let out_of_time = deadline.is_some_and(|d| state.seconds >= d)
                || (t.max_steps > 0 && state.step >= t.max_steps)
                || (t.cosine_steps > 0 && state.step >= t.cosine_steps);
            if out_of_time || (t.checkpoint_every > 0 && state.step % t.checkpoint_every as u64 == 0) {
                checkpoint::save(out, config, &vs, &adam, &state)?;
            }
            if out_of_time {
                tracing::info!("stopping at step {} (time or step limit)", state.step);
                return Ok(state);
            }
        }
        let record = EpochRecord {
            epoch: state.epoch,
            step: state.step,
            seconds: state.seconds,
            train_loss: state.epoch_loss_sum / steps_per_epoch as f64,
            validation_iou: validation_iou(&net, &val_set, t.validation_points),
            edited_validation_iou: (!edited_val.is_empty())
                .then(|| validation_iou(&net, &edited_val, t.validation_points)),
            learning_rate: lr,
        };
        on_event(Event::Epoch(&record));
        state.curve.push(record);
        state.epoch += 1;
        state.step_in_epoch = 0;
        state.epoch_loss_sum = 0.0;
        checkpoint::save(out, config, &vs, &adam, &state)?;
    }
    Ok(state)
}

#[cfg(test)]
mod tests {
    use super::learning_rate;
    use crate::config::TrainConfig;

    #[test]
    fn the_schedule_warms_up_then_anneals_to_zero() {
        let plain = TrainConfig { learning_rate: 1e-3, decay_per_epoch: 0.5, ..Default::default() };
        assert_eq!(learning_rate(&plain, 0, 0), 1e-3);
        assert_eq!(learning_rate(&plain, 2, 123), 2.5e-4, "without either, only the per-epoch decay");
        let t = TrainConfig { decay_per_epoch: 1.0, warmup_steps: 10, cosine_steps: 1000, ..plain };
        assert!((learning_rate(&t, 0, 0) - 1e-4).abs() < 1e-12, "the first step takes a tenth");
        assert!(learning_rate(&t, 0, 4) < learning_rate(&t, 0, 9));
        assert!((learning_rate(&t, 0, 500) - 5e-4).abs() < 1e-12, "half way down at half the steps");
        assert!(learning_rate(&t, 0, 999) < 1e-8 && learning_rate(&t, 0, 999) > 0.0);
        assert_eq!(learning_rate(&t, 0, 1000), 0.0);
        assert_eq!(learning_rate(&t, 0, 5000), 0.0, "it stays at the end");
        let mut last = f64::INFINITY;
        for step in 10..=1000 {
            let lr = learning_rate(&t, 0, step);
            assert!(lr <= last, "the cosine only falls");
            last = lr;
        }
    }
}
