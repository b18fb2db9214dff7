//! Overfitting: copies of f^x and f^o fine-tuned on one shape's
//! non-joint points, weights annealed from kernel to nearest-part.

use super::network::{copy_of, OverfitOptions, OverfitRecord, Overfitted, EMPTY_SAMPLING_GROWTH, FORMAT_VERSION};
use crate::blending_field::{BlendingField, Policy};
use crate::error::MethodError;
use neuform_data::prepare::PreparedShape;
use neuform_geometry::distance::SurfaceDistance;
use neuform_geometry::mesh::Aabb;
use neuform_geometry::sampling::uniform_in_box;
use neuform_geometry::winding::WindingNumber;
use neuform_geometry::{Cuboid, DVec3, TriMesh};
use neuform_model::adam::Adam;
use neuform_model::checkpoint::LoadedModel;
use neuform_model::dataset::{iou, TrainShape};
use neuform_model::network::{nearest_weights, triweight, NearestWeights, NeuFormNet};
use rand::{RngExt, SeedableRng};
use rand_chacha::ChaCha8Rng;
use tch::{Kind, Tensor};

/// A part set with ground truth to overfit to: the frozen cuboids, the
/// parts' encoder points, and occupancy-labelled query points (uniform and
/// near-surface).
pub struct OverfitTarget<'a> {
    pub id: &'a str,
    pub category: &'a str,
    pub names: &'a [String],
    pub cuboids: &'a [Cuboid],
    pub shape: TrainShape,
    /// A box that holds the whole shape: outside it the shape is empty,
    /// which overfitting is told where no prepared sample says so
    /// ([`OverfitOptions::empty_points`]).
    pub occupied: Aabb,
    /// The shape's watertight surface: where mining looks for mistakes
    /// away from it, and what labels them ([`OverfitOptions::mined_points`]).
    pub surface: &'a TriMesh,
    /// [`PreparedShape::samples_hash`] of the prepared shape it was made from.
    pub samples: u64,
}

/// How far the box around a prepared shape's surface and inside samples is
/// grown before what lies outside it counts as empty: two cells of the
/// watertight surface's default grid (128 across the normalised cube), so
/// that a surface the marching cubes placed a little inside the true one
/// does not mark the true one empty.
pub const OCCUPIED_MARGIN: f64 = 2.0 * 2.0 / 128.0;

impl<'a> OverfitTarget<'a> {
    pub fn from_prepared(p: &'a PreparedShape, device: tch::Device) -> Self {
        Self {
            id: &p.id,
            category: &p.category,
            names: &p.part_names,
            cuboids: &p.cuboids,
            shape: TrainShape::new(p, device),
            occupied: occupied_box(p),
            surface: &p.surface,
            samples: p.samples_hash(),
        }
    }
}

/// The box around `p`'s surface and inside-labelled samples, grown by [`OCCUPIED_MARGIN`].
fn occupied_box(p: &PreparedShape) -> Aabb {
    let inside = [&p.uniform, &p.near]
        .into_iter()
        .flat_map(|q| q.points.iter().zip(&q.occupancy).filter(|(_, &o)| o != 0).map(|(x, _)| x.map(f64::from).into()));
    let b = inside.fold(p.surface.aabb(), Aabb::grow);
    if b.is_empty() {
        return b;
    }
    Aabb { min: b.min - OCCUPIED_MARGIN, max: b.max + OCCUPIED_MARGIN }
}

/// `count` points outside `occupied`, drawn by rejection: half uniformly in
/// the cube of half side `extent`, half uniformly in one of `cuboids`
/// (each grown by [`EMPTY_SAMPLING_GROWTH`] about its centre), picked at
/// random. The cuboids are where the network makes surfaces: a part's
/// cuboid that reaches out of the shape's box holds most of what the cube
/// alone would supervise with a few points per step. Fewer points (none at
/// worst) when there is nearly nowhere outside the box to draw from.
fn empty_points(count: usize, extent: f64, cuboids: &[Cuboid], occupied: &Aabb, rng: &mut ChaCha8Rng) -> Vec<f32> {
    let mut out = Vec::with_capacity(3 * count);
    let unit = |rng: &mut ChaCha8Rng| {
        DVec3::new(rng.random_range(-0.5..0.5), rng.random_range(-0.5..0.5), rng.random_range(-0.5..0.5))
    };
    for attempt in 0..64 * count {
        if out.len() == 3 * count {
            break;
        }
        let p = if attempt % 2 == 0 || cuboids.is_empty() {
            unit(rng) * (2.0 * extent)
        } else {
            let c = &cuboids[rng.random_range(0..cuboids.len())];
            c.local_to_world(unit(rng) * c.size * EMPTY_SAMPLING_GROWTH)
        };
        if !occupied.contains(p) && p.abs().max_element() <= extent {
            out.extend([p.x as f32, p.y as f32, p.z as f32]);
        }
    }
    out
}

/// Overfitting steps between two rounds of mining ([`OverfitOptions::mined_points`]); the first is before step 0.
pub const MINING_INTERVAL: usize = 50;
/// Points drawn in the box around the shape at each round of mining. About
/// one per cube of 0.04 on a side in a lamp's box (1 x 1.6 x 1): over 400
/// steps a speck 0.03 across is met a few times.
pub const MINING_CANDIDATES: usize = 32768;
/// How far from the shape's surface a mistake must lie to be mined: two
/// cells of the watertight surface's grid ([`OCCUPIED_MARGIN`]), beyond
/// which the winding number of that surface and the exact shape agree, and
/// where near-surface samples (the paper's sigma 0.05, and the smaller
/// ones) thin out.
pub const MINING_MIN_DISTANCE: f64 = OCCUPIED_MARGIN;
/// The most mined points kept (the oldest go first).
pub const MINING_POOL: usize = 8192;
/// At most this share of [`MINING_POOL`] comes from one round: the pool holds the mistakes of the last four rounds at least.
const MINING_ROUNDS_KEPT: usize = 4;

/// The network's mistakes away from the surface, gathered while it is
/// overfitted ([`OverfitOptions::mined_points`]).
struct Miner {
    distance: SurfaceDistance,
    winding: WindingNumber,
    /// Mined points (x, y, z), all outside the shape.
    pool: Vec<f32>,
    found: usize,
}

impl Miner {
    fn new(surface: &TriMesh) -> Result<Self, MethodError> {
        let distance = SurfaceDistance::new(surface)
            .map_err(|e| MethodError::Overfit(format!("mining needs the shape's surface: {e}")))?;
        Ok(Self { distance, winding: WindingNumber::new(surface), pool: Vec::new(), found: 0 })
    }

    /// One round: [`MINING_CANDIDATES`] points uniform in `region` outside
    /// the joints left out (`field`, `threshold`); those `inside` calls
    /// inside that lie at least [`MINING_MIN_DISTANCE`] from the surface and
    /// outside it join the pool. Returns how many did.
    fn mine(
        &mut self,
        region: &Aabb,
        field: &BlendingField,
        threshold: f64,
        inside: impl Fn(&[f32]) -> Vec<bool>,
        rng: &mut ChaCha8Rng,
    ) -> usize {
        let candidates: Vec<DVec3> = (0..MINING_CANDIDATES)
            .map(|_| uniform_in_box(region.min, region.max, rng))
            .filter(|&p| field.lambda(p) < threshold)
            .collect();
        let flat: Vec<f32> = candidates.iter().flat_map(|p| [p.x as f32, p.y as f32, p.z as f32]).collect();
        let said_inside = inside(&flat);
        let far: Vec<DVec3> = candidates
            .iter()
            .zip(said_inside)
            .filter(|&(&p, said)| said && self.distance.unsigned_distance(p) >= MINING_MIN_DISTANCE)
            .map(|(&p, _)| p)
            .collect();
        let wrong: Vec<DVec3> =
            far.iter().zip(self.winding.inside(&far)).filter(|(_, truly)| !truly).map(|(&p, _)| p).collect();
        // The candidates are in random order, so the first are a random
        // subset: a round that finds much (a network that fills its whole
        // box at first) keeps room for the mistakes of the rounds after it.
        let kept = wrong.len().min(MINING_POOL / MINING_ROUNDS_KEPT);
        self.pool.extend(wrong[..kept].iter().flat_map(|p| [p.x as f32, p.y as f32, p.z as f32]));
        if self.pool.len() > 3 * MINING_POOL {
            self.pool.drain(..self.pool.len() - 3 * MINING_POOL);
        }
        self.found += wrong.len();
        wrong.len()
    }

    /// `count` points drawn from the pool (none while it is empty).
    fn draw(&self, count: usize, rng: &mut ChaCha8Rng) -> Vec<f32> {
        let n = self.pool.len() / 3;
        if n == 0 {
            return Vec::new();
        }
        let mut out = Vec::with_capacity(3 * count);
        for _ in 0..count {
            let i = rng.random_range(0..n);
            out.extend_from_slice(&self.pool[3 * i..3 * i + 3]);
        }
        out
    }
}

/// Splits the points (and labels): those outside the joint regions
/// (blending factor below `threshold`) with their labels, the joint points
/// from `distilled_from` on (no labels: [`OverfitOptions::joint_distillation`]
/// gives them targets), and how many lie in joint regions.
fn non_joint(
    points: &Tensor,
    occupancy: &Tensor,
    field: &BlendingField,
    threshold: f64,
    distilled_from: f64,
) -> (Tensor, Tensor, Tensor, usize) {
    let flat: Vec<f32> = Vec::try_from(points.to(tch::Device::Cpu).flatten(0, -1)).expect("float points");
    let lambda: Vec<f64> =
        flat.chunks_exact(3).map(|p| field.lambda(DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64))).collect();
    let indices = |keep: &dyn Fn(f64) -> bool| {
        let idx: Vec<i64> = (0..lambda.len() as i64).filter(|&i| keep(lambda[i as usize])).collect();
        Tensor::from_slice(&idx).to(points.device())
    };
    let kept = indices(&|l| l < threshold);
    let distilled = indices(&|l| l >= threshold && l >= distilled_from);
    let dropped = lambda.len() - kept.size()[0] as usize;
    (points.index_select(0, &kept), occupancy.index_select(0, &kept), points.index_select(0, &distilled), dropped)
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
        options: OverfitOptions { steps: 0, latent_steps: 0, ..options.clone() },
        seconds: 0.0,
        final_loss: f64::NAN,
        iou_before: f64::NAN,
        iou_after: f64::NAN,
        iou_latents_fitted: None,
        training_points: 0,
        joint_points_left_out: 0,
        mined: 0,
        samples: target.samples,
    };
    Ok(Overfitted { vs, net, features, latents, record })
}

/// The encoder's per-part features and the mixed part latents of `target`, frozen for overfitting.
fn frozen_latents(generalizable: &LoadedModel, target: &OverfitTarget) -> (Tensor, Tensor) {
    let s = &target.shape;
    tch::no_grad(|| {
        let g = generalizable.net.encode_parts(&s.part_points, &s.point_half_sizes);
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
    if options.latent_steps > 0 && !(options.latent_learning_rate.is_finite() && options.latent_learning_rate > 0.0) {
        return Err(MethodError::Overfit(format!(
            "fitting part features needs a positive step size, not {}",
            options.latent_learning_rate
        )));
    }
    let start = std::time::Instant::now();
    let s = &target.shape;
    let Overfitted { mut vs, net, features, latents, mut record } = untrained(generalizable, target, options)?;
    let field = BlendingField::unedited(target.cuboids, Policy::All, generalizable.config.model.rho);
    if !(0.0..1.0).contains(&options.joint_distillation) {
        return Err(MethodError::Overfit(format!(
            "the joint regions' share of the query points must be in [0, 1), not {}",
            options.joint_distillation
        )));
    }
    let (threshold, distilled_from) = (options.joint_threshold, options.distilled_lambda());
    let (uniform, uniform_occ, uniform_joint, du) =
        non_joint(&s.uniform, &s.uniform_occupancy, &field, threshold, distilled_from);
    let (near, near_occ, near_joint, dn) = non_joint(&s.near, &s.near_occupancy, &field, threshold, distilled_from);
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
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed);
    let rho = generalizable.config.model.rho;
    let empty_extent = EMPTY_SAMPLING_GROWTH * crate::output::extraction_extent(target.cuboids);
    let all_points = Tensor::cat(&[&uniform, &near], 0);
    let all_occ = Tensor::cat(&[&uniform_occ, &near_occ], 0);
    // The network's logits at `points` with the aggregation weights of training progress `t`.
    let annealed_logits = |net: &NeuFormNet, latents: &Tensor, points: &Tensor, t: f64| {
        tch::no_grad(|| {
            let ctx = net.context_from_latents(latents.shallow_clone(), &s.cuboids);
            let logits: Vec<Tensor> = points
                .split(16384, 0)
                .iter()
                .map(|chunk| {
                    let local = ctx.frames.local(chunk);
                    let w = annealed_weights(&ctx.frames.signed_distance(&local), rho, t, options.nearest_weights);
                    net.logits_with_weights(&ctx, &local, &w)
                })
                .collect();
            Tensor::cat(&logits, 0)
        })
    };
    let evaluate_iou =
        |net: &NeuFormNet, latents: &Tensor, t: f64| iou(&annealed_logits(net, latents, &all_points, t), &all_occ);
    // Before: the generalizable network as it is (kernel weights).
    let iou_before = evaluate_iou(&net, &latents, 0.0);
    let (features, latents, iou_latents_fitted) = if options.latent_steps > 0 {
        let batches = Batches::new(&s.uniform, &s.uniform_occupancy, &s.near, &s.near_occupancy, options, empty_extent);
        let (g, p) = fit_latents(&mut vs, &net, &features, &batches, target, options, &mut rng)?;
        let fitted = evaluate_iou(&net, &p, 0.0);
        (g, p, Some(fitted))
    } else {
        (features, latents, None)
    };
    // The joint regions' targets: the generalizable network's occupancy
    // there (`net` is still its unchanged copy), with the features the
    // overfitted network is given.
    let joint_points = Tensor::cat(&[&uniform_joint, &near_joint], 0);
    let joint = (options.joint_distillation > 0.0 && joint_points.size()[0] > 0).then(|| {
        let targets = tch::no_grad(|| {
            let ctx = net.context_from_latents(latents.shallow_clone(), &s.cuboids);
            let logits: Vec<Tensor> = joint_points.split(16384, 0).iter().map(|c| net.logits(&ctx, c)).collect();
            Tensor::cat(&logits, 0).sigmoid()
        });
        (joint_points.shallow_clone(), targets)
    });
    let mut adam = Adam::new(&vs, &["query.", "occupancy."]);
    let mut batches = Batches::new(&uniform, &uniform_occ, &near, &near_occ, options, empty_extent);
    if let Some((points, targets)) = &joint {
        batches = batches.with_joints(points, targets, options.joint_distillation);
    }
    let mut miner = (options.mined_points > 0).then(|| Miner::new(target.surface)).transpose()?;
    // Mining looks inside the box around the shape, where the known-empty
    // points do not reach, within the cube they are drawn in.
    let mining_region = Aabb {
        min: target.occupied.min.max(DVec3::splat(-empty_extent)),
        max: target.occupied.max.min(DVec3::splat(empty_extent)),
    };
    let mut tail = Vec::new();
    for step in 0..options.steps {
        let (t, lr) = schedule(step, options.steps, options.learning_rate, options.final_learning_rate_fraction);
        let mut mined = Vec::new();
        if let Some(miner) = miner.as_mut() {
            if step % MINING_INTERVAL == 0 && !mining_region.is_empty() {
                let said_inside = |flat: &[f32]| -> Vec<bool> {
                    let points = Tensor::from_slice(flat).view([-1, 3]).to(uniform.device());
                    let logits = annealed_logits(&net, &latents, &points, t).to(tch::Device::Cpu).to_kind(Kind::Float);
                    Vec::<f32>::try_from(logits).expect("float logits").iter().map(|&l| l > 0.0).collect()
                };
                let found = miner.mine(&mining_region, &field, threshold, said_inside, &mut rng);
                tracing::debug!(
                    "{}: step {step}: {found} points mined, {} in the pool",
                    target.id,
                    miner.pool.len() / 3
                );
            }
            mined = miner.draw(options.mined_points, &mut rng);
        }
        let (x, y) = batches.draw(target, &mined, &mut rng);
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
    let iou_after = evaluate_iou(&net, &latents, 1.0);
    record.options = options.clone();
    record.seconds = start.elapsed().as_secs_f64();
    record.final_loss = tail.iter().sum::<f64>() / tail.len().max(1) as f64;
    record.iou_before = iou_before;
    record.iou_after = iou_after;
    record.iou_latents_fitted = iou_latents_fitted;
    record.training_points = all_points.size()[0] as usize;
    record.joint_points_left_out = du + dn;
    record.mined = miner.map_or(0, |m| m.found);
    Ok(Overfitted { vs, net, features, latents, record })
}

/// Progress `t` in [0, 1] at `step` of `steps`, and the step size there:
/// `rate` falling exponentially to `final_fraction` of itself by the last step.
fn schedule(step: usize, steps: usize, rate: f64, final_fraction: f64) -> (f64, f64) {
    let t = if steps > 1 { step as f64 / (steps - 1) as f64 } else { 1.0 };
    (t, rate * final_fraction.powf(t))
}

/// Each step's query points: uniform and near-surface samples drawn with
/// replacement in the options' shares, and the known-empty points
/// ([`empty_points`]), with their occupancy; and, where the joint regions
/// are distilled ([`OverfitOptions::joint_distillation`]), joint points
/// with their soft targets.
struct Batches<'t> {
    uniform: &'t Tensor,
    uniform_occupancy: &'t Tensor,
    near: &'t Tensor,
    near_occupancy: &'t Tensor,
    joint: Option<(&'t Tensor, &'t Tensor)>,
    uniform_count: usize,
    near_count: usize,
    joint_count: usize,
    empty_count: usize,
    empty_extent: f64,
}

impl<'t> Batches<'t> {
    fn new(
        uniform: &'t Tensor,
        uniform_occupancy: &'t Tensor,
        near: &'t Tensor,
        near_occupancy: &'t Tensor,
        options: &OverfitOptions,
        empty_extent: f64,
    ) -> Self {
        let uniform_count = ((options.query_points as f64) * options.uniform_fraction).round() as usize;
        Self {
            uniform,
            uniform_occupancy,
            near,
            near_occupancy,
            uniform_count,
            near_count: options.query_points - uniform_count,
            joint: None,
            joint_count: 0,
            empty_count: options.empty_points,
            empty_extent,
        }
    }

    /// `share` of the query points drawn from `points` (targets `targets`)
    /// instead of near-surface samples (at most all of them). The uniform
    /// samples keep their count: they are most of what holds the empty
    /// space inside the shape's box empty, and with fewer of them (or with
    /// the joints' among them, `joint_threshold` 2) the overfitted network
    /// grew specks behind a real armchair's tilted back.
    fn with_joints(self, points: &'t Tensor, targets: &'t Tensor, share: f64) -> Self {
        let joint_count = (((self.uniform_count + self.near_count) as f64) * share).round() as usize;
        let joint_count = joint_count.min(self.near_count);
        Self { joint: Some((points, targets)), joint_count, near_count: self.near_count - joint_count, ..self }
    }

    /// One step's points and labels. `mined` (x, y, z, from [`Miner::draw`])
    /// are known empty like the points outside the shape's box, and join them.
    fn draw(&self, target: &OverfitTarget, mined: &[f32], rng: &mut ChaCha8Rng) -> (Tensor, Tensor) {
        let device = self.uniform.device();
        let pick = |n: i64, k: usize, rng: &mut ChaCha8Rng| {
            Tensor::from_slice(&(0..k).map(|_| rng.random_range(0..n)).collect::<Vec<i64>>()).to(device)
        };
        let iu = pick(self.uniform.size()[0], self.uniform_count, rng);
        let inn = pick(self.near.size()[0], self.near_count, rng);
        let mut empty = empty_points(self.empty_count, self.empty_extent, target.cuboids, &target.occupied, rng);
        empty.extend_from_slice(mined);
        let empty = Tensor::from_slice(&empty).view([-1, 3]).to(device);
        let mut x = vec![self.uniform.index_select(0, &iu), self.near.index_select(0, &inn), empty.shallow_clone()];
        let mut y = vec![
            self.uniform_occupancy.index_select(0, &iu),
            self.near_occupancy.index_select(0, &inn),
            Tensor::zeros([empty.size()[0]], (self.uniform_occupancy.kind(), device)),
        ];
        if let Some((points, targets)) = self.joint {
            let ij = pick(points.size()[0], self.joint_count, rng);
            x.push(points.index_select(0, &ij));
            y.push(targets.index_select(0, &ij).to_kind(self.uniform_occupancy.kind()));
        }
        (Tensor::cat(&x, 0), Tensor::cat(&y, 0))
    }
}

/// Fits the part features `g_i` (n, d) of `target` by Adam on the
/// generalizable network's own loss (kernel weights, every sample, joints
/// included: the generalizable network is the one that makes joints),
/// every weight of `net` frozen meanwhile; returns the fitted features and
/// the part latents mixed from them. `net` is the unchanged copy of the
/// generalizable network overfitting starts from.
fn fit_latents(
    vs: &mut tch::nn::VarStore,
    net: &NeuFormNet,
    encoded: &Tensor,
    batches: &Batches,
    target: &OverfitTarget,
    options: &OverfitOptions,
    rng: &mut ChaCha8Rng,
) -> Result<(Tensor, Tensor), MethodError> {
    let s = &target.shape;
    vs.freeze();
    let features = tch::nn::VarStore::new(encoded.device());
    let g = features.root().var_copy("g", encoded);
    let mut adam = Adam::new(&features, &[]);
    let mut result = Ok(());
    for step in 0..options.latent_steps {
        let (_, lr) =
            schedule(step, options.latent_steps, options.latent_learning_rate, options.final_learning_rate_fraction);
        let (x, y) = batches.draw(target, &[], rng);
        adam.zero_grad();
        let ctx = net.context_from_latents(net.mix_parts(&g, &s.cuboids), &s.cuboids);
        let loss =
            net.logits(&ctx, &x).binary_cross_entropy_with_logits::<Tensor>(&y, None, None, tch::Reduction::Mean);
        let value = loss.double_value(&[]);
        if !value.is_finite() {
            result = Err(MethodError::Overfit(format!(
                "shape {}: the part-feature fitting loss became {value} at step {step}",
                target.id
            )));
            break;
        }
        loss.backward();
        adam.step(lr);
    }
    vs.unfreeze();
    result?;
    let g = g.detach().copy();
    let p = tch::no_grad(|| net.mix_parts(&g, &s.cuboids));
    Ok((g, p))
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
        let (kept, kept_occupancy, joint, dropped) = non_joint(&points, &occupancy, &field, 0.5, 0.5);
        assert_eq!(kept.size()[0] as usize + dropped, 41);
        assert_eq!(joint.size(), [dropped as i64, 3], "the joint points are the others");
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

    #[test]
    fn empty_points_lie_in_the_cube_and_outside_the_occupied_box() {
        let occupied = Aabb { min: DVec3::new(-1.0, -0.5, -1.0), max: DVec3::new(1.0, 0.5, 0.2) };
        let mut rng = ChaCha8Rng::seed_from_u64(3);
        let cuboids = [Cuboid::axis_aligned(DVec3::new(0.0, 0.0, 0.4), DVec3::new(0.5, 0.5, 0.6))];
        let points = empty_points(500, 1.3, &cuboids, &occupied, &mut rng);
        assert_eq!(points.len(), 3 * 500);
        let mut beyond = [false; 3];
        for p in points.chunks_exact(3) {
            let p = DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64);
            assert!(p.abs().max_element() <= 1.3, "{p} outside the cube");
            assert!(!occupied.contains(p), "{p} inside the occupied box");
            beyond[0] |= p.z > 0.2;
            beyond[1] |= p.y < -0.5;
            beyond[2] |= p.x > 1.0;
        }
        assert_eq!(beyond, [true; 3], "every side of the box gets points");
        // The cuboid's part outside the box (z in (0.2, 0.775] with growth 1.25) holds far more than its volume's share.
        let in_cuboid = points
            .chunks_exact(3)
            .filter(|p| p[2] > 0.2 && p[2] < 0.78 && p[0].abs() < 0.32 && p[1].abs() < 0.32)
            .count();
        assert!(in_cuboid > 100, "{in_cuboid} of 500 in the cuboid's part outside the box");
        // A box that fills the cube leaves nowhere to draw from: none, and no endless loop.
        let all = Aabb { min: DVec3::splat(-2.0), max: DVec3::splat(2.0) };
        assert!(empty_points(10, 1.3, &cuboids, &all, &mut rng).is_empty());
    }

    #[test]
    fn mining_keeps_what_the_network_wrongly_fills_far_from_the_surface_outside_the_joints() {
        // One closed box, and a second cuboid beside it whose joint band
        // (lambda >= 0.5 near the contact at x = 0.3) is left free.
        let surface = TriMesh::axis_aligned_box(DVec3::new(-0.3, -0.2, -0.2), DVec3::new(0.3, 0.2, 0.2), 0);
        let cuboids = [
            Cuboid::axis_aligned(DVec3::ZERO, DVec3::new(0.6, 0.4, 0.4)),
            Cuboid::axis_aligned(DVec3::new(0.6, 0.0, 0.0), DVec3::new(0.6, 0.4, 0.4)),
        ];
        let field = BlendingField::unedited(&cuboids, Policy::All, 0.35);
        let region = Aabb { min: DVec3::splat(-1.0), max: DVec3::splat(1.0) };
        let mut miner = Miner::new(&surface).unwrap();
        let mut rng = ChaCha8Rng::seed_from_u64(5);
        // A network that fills everything but the half x < -0.8.
        let says_inside = |flat: &[f32]| flat.chunks_exact(3).map(|p| p[0] >= -0.8).collect::<Vec<bool>>();
        let found = miner.mine(&region, &field, 0.5, says_inside, &mut rng);
        assert_eq!(
            miner.pool.len() / 3,
            found.min(MINING_POOL / MINING_ROUNDS_KEPT),
            "at most a quarter of the pool a round"
        );
        // The cube less the half it leaves empty, the box grown by the margin and the joint band:
        // well over half of the candidates.
        assert!(found > MINING_CANDIDATES / 2, "{found} of {MINING_CANDIDATES} mined");
        let distance = SurfaceDistance::new(&surface).unwrap();
        for p in miner.pool.chunks_exact(3) {
            let p = DVec3::new(p[0] as f64, p[1] as f64, p[2] as f64);
            assert!(p.x >= -0.8, "{p}: the network called it empty");
            assert!(distance.unsigned_distance(p) >= MINING_MIN_DISTANCE - 1e-6, "{p}: beside the surface");
            assert!(p.abs().cmpgt(DVec3::new(0.3, 0.2, 0.2)).any(), "{p}: inside the shape");
            assert!(field.lambda(p) < 0.5, "{p}: in a joint left out");
        }
        // A network without mistakes adds none.
        let mut again = 0;
        for _ in 0..MINING_ROUNDS_KEPT {
            again += miner.mine(&region, &field, 0.5, says_inside, &mut rng);
        }
        assert_eq!(miner.pool.len(), 3 * MINING_POOL, "the newest kept, at most the pool's size");
        assert_eq!(miner.found, found + again, "every round counted");
        let none = miner.mine(&region, &field, 0.5, |flat: &[f32]| vec![false; flat.len() / 3], &mut rng);
        assert_eq!(none, 0);
        let drawn = miner.draw(100, &mut rng);
        assert_eq!(drawn.len(), 300);
        assert!(Miner::new(&surface).unwrap().draw(100, &mut rng).is_empty(), "an empty pool gives none");
    }

    #[test]
    fn the_occupied_box_holds_the_surface_and_every_inside_sample() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = neuform_data::synth::synth_shape("chair", 2, tmp.path(), 40).unwrap();
        let options = neuform_data::prepare::PrepareOptions {
            part_points: 100,
            uniform_points: 2000,
            near_points: 2000,
            surface_resolution: 40,
            ..Default::default()
        };
        let mut shape =
            neuform_data::prepare::prepare_shape(&neuform_data::partnet::read_shape(&dir).unwrap(), &options).unwrap();
        // An inside sample beyond the surface (a label the marching cubes missed) still counts.
        shape.near.points.push([0.0, 0.0, 1.01]);
        shape.near.occupancy.push(1);
        let b = occupied_box(&shape);
        let s = shape.surface.aabb();
        assert!(
            b.min.cmple(s.min - OCCUPIED_MARGIN + 1e-12).all() && b.max.cmpge(s.max + OCCUPIED_MARGIN - 1e-12).all()
        );
        assert!(b.max.z >= 1.01 + OCCUPIED_MARGIN - 1e-6);
        for q in [&shape.uniform, &shape.near] {
            for (x, &o) in q.points.iter().zip(&q.occupancy) {
                let p = DVec3::from(x.map(f64::from));
                assert!(o == 0 || b.contains(p), "inside sample {p} outside the box");
            }
        }
    }
}
