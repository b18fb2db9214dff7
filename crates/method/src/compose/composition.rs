//! A composition made and evaluated: its parts, the blending field over
//! them, and the blended networks.

use super::spec::{CompositionSpec, Placement, SwapSpec};
use super::variant::Variant;
use crate::blending_field::{BlendingField, Policy};
use crate::edit::{resolve, scale_about, EditFile, EditedParts, PartSource};
use crate::error::MethodError;
use crate::overfit::Overfitted;
use crate::part::ComposedPart;
use glam::DVec3;
use neuform_geometry::marching::BatchField;
use neuform_geometry::mesh::Aabb;
use neuform_geometry::Cuboid;
use neuform_model::blend::{BlendMode, Blended, BlendedParts};
use neuform_model::checkpoint::LoadedModel;
use neuform_model::{parallel, profile};
use tch::{Kind, Tensor};

pub struct Composition<'a> {
    pub generalizable: &'a LoadedModel,
    /// The recipient (or edited shape), then each swap's donor.
    pub overfits: Vec<&'a Overfitted>,
    parts: Vec<ComposedPart>,
    /// The recipient's (or edited shape's) original cuboids.
    pub original: Vec<Cuboid>,
    pub field: BlendingField,
    blended: Blended<'a>,
}

fn codes(cuboids: &[Cuboid], device: tch::Device) -> Tensor {
    let flat: Vec<f32> = cuboids.iter().flat_map(|c| c.code().map(|x| x as f32)).collect();
    Tensor::from_slice(&flat).view([cuboids.len() as i64, 12]).to(device)
}

/// Every part of `overfit` as it is, as the first shape of a composition.
pub fn parts_of(overfit: &Overfitted) -> Vec<ComposedPart> {
    overfit
        .cuboids()
        .into_iter()
        .zip(&overfit.record.part_names)
        .enumerate()
        .map(|(j, (c, name))| ComposedPart::kept(j, c, name.clone()))
        .collect()
}

impl<'a> Composition<'a> {
    pub fn new(
        generalizable: &'a LoadedModel,
        overfits: Vec<&'a Overfitted>,
        parts: Vec<ComposedPart>,
        policy: Policy,
    ) -> Result<Self, MethodError> {
        if overfits.is_empty() {
            return Err(MethodError::Composition("a composition needs an overfitted shape".into()));
        }
        if parts.len() > generalizable.config.model.max_parts {
            return Err(MethodError::Composition(format!(
                "{} parts; the model supports {}",
                parts.len(),
                generalizable.config.model.max_parts
            )));
        }
        for o in &overfits {
            if o.record.model_hash != generalizable.hash {
                return Err(MethodError::Mismatch(format!(
                    "the overfitted shape {} was made from another model",
                    o.record.shape_id
                )));
            }
        }
        for (i, p) in parts.iter().enumerate() {
            let PartSource { shape, part } = p.source();
            if shape >= overfits.len() || part >= overfits[shape].record.part_names.len() {
                return Err(MethodError::Composition(format!(
                    "part {i} comes from part {part} of shape {shape}, which does not exist"
                )));
            }
            let reach = crate::output::cuboid_reach(p.cuboid());
            // A non-finite corner reaches infinitely far (see `cuboid_reach`).
            if reach > crate::output::MAX_EXTENT {
                return Err(MethodError::Composition(format!(
                    "part {i} ({}) would reach {reach:.3} from the centre; edits may take parts at most {:.3} from it \
                     (the unedited shape fits in {:.2})",
                    p.name(),
                    crate::output::MAX_EXTENT,
                    crate::output::NORMALISED_EXTENT
                )));
            }
        }
        let device = generalizable.vs.device();
        let rows = |pick: &dyn Fn(&Overfitted) -> &Tensor| -> Tensor {
            Tensor::stack(
                &parts.iter().map(|p| pick(overfits[p.source().shape]).get(p.source().part as i64)).collect::<Vec<_>>(),
                0,
            )
        };
        let features = rows(&|o| &o.features);
        let frozen = rows(&|o| &o.latents);
        let cuboids: Vec<Cuboid> = parts.iter().map(|p| *p.cuboid()).collect();
        let code = codes(&cuboids, device);
        let latents = tch::no_grad(|| generalizable.net.mix_parts(&features, &code));
        let source_nets: Vec<usize> = parts.iter().map(|p| p.source().shape).collect();
        // The overfitted side sees each part as it was in its own shape, its
        // frozen cuboid, so that an edit's transformation is applied to the
        // overfitted occupancy (paper, Section "Overfitted Shape Representation").
        let frozen_cuboids: Vec<Vec<Cuboid>> = overfits.iter().map(|o| o.cuboids()).collect();
        let frozen_code =
            codes(&parts.iter().map(|p| frozen_cuboids[p.source().shape][p.source().part]).collect::<Vec<_>>(), device);
        // Per part, how far in from each face its overfitted side keeps the
        // original scale (`OverfitOptions::kept_ends`, less than a quarter
        // of the part's frozen and current sizes); none when no part keeps any.
        let kept_ends: Option<Vec<DVec3>> =
            parts.iter().any(|p| overfits[p.source().shape].record.options.kept_ends > 0.0).then(|| {
                parts
                    .iter()
                    .map(|p| {
                        let PartSource { shape, part } = p.source();
                        let margin = overfits[shape].record.options.kept_ends.max(0.0);
                        (frozen_cuboids[shape][part].size.min(p.cuboid().size) * 0.25).min(DVec3::splat(margin))
                    })
                    .collect()
            });
        let kept_ends_rows = kept_ends.as_ref().map(|ends| {
            let flat: Vec<f32> = ends.iter().flat_map(|e| e.to_array().map(|v| v as f32)).collect();
            Tensor::from_slice(&flat).view([parts.len() as i64, 3]).to(device)
        });
        let blended = Blended::new(
            &generalizable.net,
            overfits.iter().map(|o| (&o.net, o.record.options.nearest_weights)).collect(),
            BlendedParts {
                cuboids: &code,
                generalizable_latents: &latents,
                frozen_latents: &frozen,
                sources: &source_nets,
                frozen_cuboids: &frozen_code,
                kept_ends: kept_ends_rows.as_ref(),
            },
        )?;
        let original = frozen_cuboids.into_iter().next().expect("checked: at least one overfitted shape");
        let mut field = BlendingField::new(&original, &parts, policy, generalizable.config.model.rho);
        if let Some(ends) = &kept_ends {
            field = field.with_kept_ends(ends);
        }
        Ok(Self { generalizable, overfits, parts, original, field, blended })
    }

    /// The shape of `overfit` as it is (a reconstruction).
    pub fn unedited(
        generalizable: &'a LoadedModel,
        overfit: &'a Overfitted,
        policy: Policy,
    ) -> Result<Self, MethodError> {
        Self::new(generalizable, vec![overfit], parts_of(overfit), policy)
    }

    /// The parts of `overfit` placed at `cuboids` (one per part, in order),
    /// `changed` saying which differ from the overfitted shape's own: the
    /// inverse protocol's undoing of an edit.
    pub fn placed(
        generalizable: &'a LoadedModel,
        overfit: &'a Overfitted,
        cuboids: &[Cuboid],
        changed: &[bool],
        policy: Policy,
    ) -> Result<Self, MethodError> {
        let own = parts_of(overfit);
        if cuboids.len() != own.len() || changed.len() != own.len() {
            return Err(MethodError::Composition(format!(
                "{} cuboids for the {} parts of {}",
                cuboids.len(),
                own.len(),
                overfit.record.shape_id
            )));
        }
        let parts = own
            .into_iter()
            .zip(cuboids.iter().zip(changed))
            .map(|(p, (&cuboid, &changed))| p.moved(cuboid, changed))
            .collect();
        Self::new(generalizable, vec![overfit], parts, policy)
    }

    /// The shape of `overfit` with `edits` applied.
    pub fn edit(
        generalizable: &'a LoadedModel,
        overfit: &'a Overfitted,
        edits: &EditFile,
        policy: Policy,
    ) -> Result<(Self, EditedParts), MethodError> {
        Self::with_edits(generalizable, vec![overfit], parts_of(overfit), edits, policy)
    }

    /// The composition a spec describes: its swaps (if any), then its edits.
    pub fn from_spec(
        generalizable: &'a LoadedModel,
        spec: &CompositionSpec<&'a Overfitted>,
        policy: Policy,
    ) -> Result<Self, MethodError> {
        let edits = spec.edit_file();
        if spec.swaps.is_empty() {
            return Ok(Self::edit(generalizable, spec.recipient, &edits, policy)?.0);
        }
        let mixed = Self::mix(generalizable, spec.recipient, &spec.swaps, policy)?;
        if edits.edits.is_empty() {
            Ok(mixed)
        } else {
            Ok(mixed.edited(&edits, policy)?.0)
        }
    }

    /// This composition (an edit or a mix) with `edits` applied on top: part
    /// indices and names are this composition's.
    pub fn edited(&self, edits: &EditFile, policy: Policy) -> Result<(Self, EditedParts), MethodError> {
        Self::with_edits(self.generalizable, self.overfits.clone(), self.parts.clone(), edits, policy)
    }

    fn with_edits(
        generalizable: &'a LoadedModel,
        overfits: Vec<&'a Overfitted>,
        parts: Vec<ComposedPart>,
        edits: &EditFile,
        policy: Policy,
    ) -> Result<(Self, EditedParts), MethodError> {
        let cuboids: Vec<Cuboid> = parts.iter().map(|p| *p.cuboid()).collect();
        let names: Vec<String> = parts.iter().map(|p| p.name().to_string()).collect();
        let sources: Vec<PartSource> = parts.iter().map(|p| p.source()).collect();
        let edited = edits.apply_in(&cuboids, &names, &sources)?;
        let parts = parts
            .into_iter()
            .zip(edited.cuboids.iter().zip(&edited.changed))
            .map(|(p, (&cuboid, &changed))| {
                let was = p.changed();
                p.moved(cuboid, was || changed)
            })
            .collect();
        let c = Self::new(generalizable, overfits, parts, policy)?;
        Ok((c, edited))
    }

    /// The recipient's parts with donors' parts in place of some of them.
    pub fn mix(
        generalizable: &'a LoadedModel,
        recipient: &'a Overfitted,
        swaps: &[SwapSpec<&'a Overfitted>],
        policy: Policy,
    ) -> Result<Self, MethodError> {
        let original = recipient.cuboids();
        let names = &recipient.record.part_names;
        let mut removed = Vec::new();
        let mut added: Vec<ComposedPart> = Vec::new();
        let mut overfits = vec![recipient];
        for (k, s) in swaps.iter().enumerate() {
            let label = |m: String| {
                MethodError::Composition(format!("swap {} (donor {}): {m}", k + 1, s.donor.record.shape_id))
            };
            let replace = resolve(&s.replace, names).map_err(|e| label(format!("recipient {e}")))?;
            let parts = resolve(&s.parts, &s.donor.record.part_names).map_err(|e| label(format!("donor {e}")))?;
            if let Some(r) = replace.iter().find(|r| removed.contains(*r)) {
                return Err(label(format!("recipient part {r} is replaced twice")));
            }
            let donor_cuboids = s.donor.cuboids();
            let chosen: Vec<Cuboid> = parts.iter().map(|&p| donor_cuboids[p]).collect();
            let placed = match s.placement {
                Placement::Donor => chosen,
                Placement::Fit => {
                    let bounds = |cs: &mut dyn Iterator<Item = &Cuboid>| {
                        cs.fold(Aabb::EMPTY, |b, c| c.corners().iter().fold(b, |b, p| b.grow(*p)))
                    };
                    let from = bounds(&mut chosen.iter());
                    let to = bounds(&mut replace.iter().map(|&r| &original[r]));
                    let scale = to.extent() / from.extent().max(DVec3::splat(1e-9));
                    chosen
                        .iter()
                        .map(|c| scale_about(&c.translated(to.center() - from.center()), to.center(), scale))
                        .collect()
                }
            };
            let shape = overfits.len();
            overfits.push(s.donor);
            // Each donor part stands in for the replaced part nearest to it.
            for (&part, cuboid) in parts.iter().zip(placed) {
                let stand_in = replace.iter().copied().min_by(|&a, &b| {
                    (original[a].center - cuboid.center)
                        .length()
                        .total_cmp(&(original[b].center - cuboid.center).length())
                });
                let name = s.donor.record.part_names[part].clone();
                added.push(ComposedPart::new(PartSource { shape, part }, cuboid, name, stand_in, true));
            }
            removed.extend(replace);
        }
        let parts =
            parts_of(recipient).into_iter().filter(|p| !removed.contains(&p.source().part)).chain(added).collect();
        Self::new(generalizable, overfits, parts, policy)
    }

    pub fn parts(&self) -> &[ComposedPart] {
        &self.parts
    }

    /// The composed parts' cuboids, in order.
    pub fn cuboids(&self) -> Vec<Cuboid> {
        self.parts.iter().map(|p| *p.cuboid()).collect()
    }

    /// The composed parts' names, in order.
    pub fn names(&self) -> Vec<String> {
        self.parts.iter().map(|p| p.name().to_string()).collect()
    }

    /// The parts that changed (edited, or a donor's).
    pub fn changed(&self) -> Vec<usize> {
        (0..self.parts.len()).filter(|&i| self.parts[i].changed()).collect()
    }

    /// "index name" of each changed part, as the reports list them.
    pub fn changed_labels(&self) -> Vec<String> {
        self.changed().into_iter().map(|i| format!("{i} {}", self.parts[i].name())).collect()
    }

    /// Where pictures of the blending field look: the centre of the changed
    /// cuboids, or of all of them when none changed.
    pub fn focus(&self) -> DVec3 {
        let changed = self.changed();
        let pick: Vec<&Cuboid> = if changed.is_empty() {
            self.parts.iter().map(|p| p.cuboid()).collect()
        } else {
            changed.iter().map(|&i| self.parts[i].cuboid()).collect()
        };
        pick.iter().map(|c| c.center).sum::<DVec3>() / pick.len().max(1) as f64
    }

    /// Half the side of the origin-centred cube meshes are extracted in: the
    /// normalised cube's 1.05, grown to hold every cuboid with a margin when
    /// an edit takes parts out of it (longer legs would be cut off at its floor).
    pub fn extent(&self) -> f64 {
        crate::output::extraction_extent(self.parts.iter().map(ComposedPart::cuboid))
    }

    pub fn lambda(&self, x: DVec3) -> f64 {
        self.field.lambda(x)
    }

    /// Logits at `points` (world, normalised frame), on this thread's
    /// libtorch thread count of workers on the CPU ([`Blended::logits_parallel`]).
    pub fn logits(&self, points: &[DVec3], variant: Variant) -> Vec<f64> {
        let workers = parallel::workers(self.generalizable.vs.device());
        self.logits_on(points, variant, workers)
    }

    /// [`Composition::logits`] on `workers` workers (1: one call on this
    /// thread's libtorch threads), for benchmarks that compare the two.
    pub fn logits_on(&self, points: &[DVec3], variant: Variant, workers: usize) -> Vec<f64> {
        let device = self.generalizable.vs.device();
        let (lambda, mode): (Vec<f32>, BlendMode) = {
            let _s = profile::span("lambda (Rust, per point)");
            match variant {
                Variant::Generalizable => (vec![1.0; points.len()], BlendMode::Parameters),
                Variant::Overfitted => (vec![0.0; points.len()], BlendMode::Parameters),
                Variant::NeuForm(mode) => (points.iter().map(|&p| self.lambda(p) as f32).collect(), mode),
            }
        };
        let copies = profile::span("copies between Rust and tensors");
        let flat: Vec<f32> = points.iter().flat_map(|v| [v.x as f32, v.y as f32, v.z as f32]).collect();
        let x = Tensor::from_slice(&flat).view([-1, 3]).to(device);
        let lambda = Tensor::from_slice(&lambda).to(device);
        drop(copies);
        let t = std::time::Instant::now();
        let workers = if points.len() >= MIN_SPLIT { workers } else { 1 };
        let logits = self.blended.logits_parallel(&x, &lambda, mode, workers);
        let _s = profile::span("copies between Rust and tensors");
        let logits = logits.to_kind(Kind::Double).to(tch::Device::Cpu);
        tracing::trace!("{} points {}: {:.3} s", points.len(), variant.name(), t.elapsed().as_secs_f64());
        Vec::<f64>::try_from(&logits).expect("a 1-d tensor")
    }

    /// The composition as a field for marching cubes.
    pub fn field(&self, variant: Variant) -> CompositionField<'_> {
        CompositionField { composition: self, variant }
    }
}

/// Points per evaluation of a composition. The blended path splits a batch
/// by part and by lambda (0, between, 1), so its products see a few
/// thousand rows at most; larger batches were meant to amortise libtorch's
/// fixed cost per operation, but did not measurably (BENCHMARKS.md: 22.3k
/// points/s in batches of 16,384, 22.4k in batches of 65,536, `neuform bench
/// --which blend`, 2 threads). Memory stays small (tens of MB).
pub const BATCH: usize = 65_536;

/// Fewer points than this are evaluated on one worker: splitting them would
/// cost more in thread starts than it saves.
const MIN_SPLIT: usize = 2048;

/// A [`Composition`] as a marching-cubes field (negative inside).
pub struct CompositionField<'a> {
    pub composition: &'a Composition<'a>,
    pub variant: Variant,
}

impl BatchField for CompositionField<'_> {
    fn evaluate(&self, points: &[DVec3], out: &mut [f64]) {
        for (p, o) in points.chunks(BATCH).zip(out.chunks_mut(BATCH)) {
            for (oi, v) in o.iter_mut().zip(self.composition.logits(p, self.variant)) {
                *oi = -v;
            }
        }
    }
}
