//! A composition: a part set made by editing one overfitted shape or by
//! mixing parts of several (paper, "Shape editing" and "Shape Mixing"), with
//! everything needed to evaluate NeuForm on it, or either network alone.
//!
//! Each part remembers where it came from: an overfitted shape and a part
//! of it. The generalizable network sees the parts' encoder features `g_i`
//! with the new cuboids (`p^P = f^m(P)`); the overfitted side sees each
//! part's frozen latent `p_bar_i` from its own shape, and at each point the
//! overfitted network of the shape the nearest part came from.

use crate::blending_field::{BlendingField, Policy};
use crate::edit::{resolve, scale_about, EditFile, EditedParts, PartRef};
use crate::overfit::Overfitted;
use glam::DVec3;
use neuform_geometry::marching::BatchField;
use neuform_geometry::mesh::Aabb;
use neuform_geometry::Cuboid;
use neuform_model::blend::{BlendMode, Blended};
use neuform_model::checkpoint::LoadedModel;
use neuform_model::profile;
use serde::{Deserialize, Serialize};
use tch::{Kind, Tensor};

/// Which representation to evaluate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Variant {
    /// NeuForm: blended by the blending field, in the given mode.
    NeuForm(BlendMode),
    /// The generalizable network alone (lambda = 1 everywhere).
    Generalizable,
    /// The overfitted network(s) alone (lambda = 0 everywhere).
    Overfitted,
}

impl Variant {
    pub fn name(self) -> &'static str {
        match self {
            Variant::NeuForm(BlendMode::Parameters) => "neuform",
            Variant::NeuForm(BlendMode::QueryOnly) => "neuform-query-only",
            Variant::NeuForm(BlendMode::OccupancyOnly) => "neuform-occupancy-only",
            Variant::NeuForm(BlendMode::Occupancy) => "neuform-occupancy-blend",
            Variant::Generalizable => "generalizable",
            Variant::Overfitted => "overfitted",
        }
    }
}

/// How a donor's parts are put in place of the recipient's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default)]
#[serde(rename_all = "lowercase")]
pub enum Placement {
    /// Moved and scaled so that their bounding box is that of the parts they replace.
    #[default]
    Fit,
    /// Where they were in the donor shape.
    Donor,
}

impl Placement {
    pub fn parse(s: &str) -> Option<Self> {
        match s {
            "fit" => Some(Placement::Fit),
            "donor" => Some(Placement::Donor),
            _ => None,
        }
    }
}

/// One part swap of a mix: the donor's `parts` take the place of the
/// recipient's `replace`.
pub struct Swap<'a> {
    pub donor: &'a Overfitted,
    pub parts: Vec<PartRef>,
    pub replace: Vec<PartRef>,
    pub placement: Placement,
}

pub struct Composition<'a> {
    pub general: &'a LoadedModel,
    pub overfits: Vec<&'a Overfitted>,
    /// Per part: (overfitted shape, its part index).
    pub sources: Vec<(usize, usize)>,
    pub cuboids: Vec<Cuboid>,
    pub names: Vec<String>,
    /// The recipient's (or edited shape's) original cuboids.
    pub original: Vec<Cuboid>,
    /// `origin[i] = Some(j)`: part `i` is (or stands in for) original part `j`.
    pub origin: Vec<Option<usize>>,
    /// Whether part `i` differs from its origin (edited, or a donor's).
    pub changed: Vec<bool>,
    pub field: BlendingField,
    blended: Blended<'a>,
}

fn codes(cuboids: &[Cuboid], device: tch::Device) -> Tensor {
    let flat: Vec<f32> = cuboids.iter().flat_map(|c| c.code().map(|x| x as f32)).collect();
    Tensor::from_slice(&flat).view([cuboids.len() as i64, 12]).to(device)
}

/// Half the side of the origin-centred cube that holds `c` with a margin.
fn reach(c: &Cuboid) -> f64 {
    let corners = c.corners();
    // `f64::max` would pass over a NaN.
    if corners.iter().any(|p| !p.is_finite()) {
        return f64::INFINITY;
    }
    corners.iter().map(|p| p.abs().max_element() + 0.05).fold(0.0, f64::max)
}

impl<'a> Composition<'a> {
    /// `origin[i] = Some(j)`: part `i` is (or, a donor's, stands in for)
    /// part `j` of the first overfitted shape; `changed[i]`: it differs from it.
    pub fn new(
        general: &'a LoadedModel,
        overfits: Vec<&'a Overfitted>,
        sources: Vec<(usize, usize)>,
        cuboids: Vec<Cuboid>,
        origin: Vec<Option<usize>>,
        changed: Vec<bool>,
        policy: Policy,
    ) -> Result<Self, String> {
        if overfits.is_empty() {
            return Err("a composition needs an overfitted shape".into());
        }
        if cuboids.len() > general.config.model.max_parts {
            return Err(format!("{} parts; the model supports {}", cuboids.len(), general.config.model.max_parts));
        }
        for o in &overfits {
            if o.record.model_hash != general.hash {
                return Err(format!("the overfitted shape {} was made from another model", o.record.shape_id));
            }
        }
        for (i, c) in cuboids.iter().enumerate() {
            let reach = reach(c);
            // A non-finite corner reaches infinitely far (see `reach`).
            if reach > crate::output::MAX_EXTENT {
                let (k, j) = sources[i];
                return Err(format!(
                    "part {i} ({}) would reach {reach:.3} from the centre; edits may take parts at most {:.3} from it \
                     (the unedited shape fits in {:.2})",
                    overfits[k].record.part_names[j],
                    crate::output::MAX_EXTENT,
                    crate::output::NORMALISED_EXTENT
                ));
            }
        }
        let device = general.vs.device();
        let rows = |pick: &dyn Fn(&Overfitted) -> &Tensor| -> Tensor {
            Tensor::stack(&sources.iter().map(|&(k, j)| pick(overfits[k]).get(j as i64)).collect::<Vec<_>>(), 0)
        };
        let features = rows(&|o| &o.features);
        let frozen = rows(&|o| &o.latents);
        let code = codes(&cuboids, device);
        let latents = tch::no_grad(|| general.net.mix_parts(&features, &code));
        let source_nets: Vec<usize> = sources.iter().map(|s| s.0).collect();
        // The overfitted side sees each part as it was in its own shape: the
        // query point's local coordinates are divided by the part's stretch,
        // so that an edit's transformation is applied to the overfitted
        // occupancy (paper, Section "Overfitted Shape Representation").
        let frozen_sizes: Vec<Cuboid> = sources.iter().map(|&(k, j)| overfits[k].cuboids()[j]).collect();
        let stretch: Vec<f32> = frozen_sizes
            .iter()
            .zip(&cuboids)
            .flat_map(|(f, c)| (f.size / c.size.max(DVec3::splat(1e-9))).to_array().map(|v| v as f32))
            .collect();
        let stretch = Tensor::from_slice(&stretch).view([cuboids.len() as i64, 3]).to(device);
        let modes = overfits.iter().map(|o| o.record.options.nearest_weights).collect();
        let blended = Blended::new(
            &general.net,
            overfits.iter().map(|o| &o.net).collect(),
            modes,
            &code,
            &latents,
            &frozen,
            &source_nets,
            &stretch,
        )?;
        let original = overfits[0].cuboids();
        let field = BlendingField::new(&original, &cuboids, &origin, &changed, policy, general.config.model.rho);
        let names = sources.iter().map(|&(k, j)| overfits[k].record.part_names[j].clone()).collect();
        Ok(Self { general, overfits, sources, cuboids, names, original, origin, changed, field, blended })
    }

    /// The shape of `overfit` as it is (a reconstruction).
    pub fn unedited(general: &'a LoadedModel, overfit: &'a Overfitted, policy: Policy) -> Result<Self, String> {
        let n = overfit.record.part_names.len();
        Self::new(
            general,
            vec![overfit],
            (0..n).map(|j| (0, j)).collect(),
            overfit.cuboids(),
            (0..n).map(Some).collect(),
            vec![false; n],
            policy,
        )
    }

    /// The shape of `overfit` with `edits` applied.
    pub fn edit(
        general: &'a LoadedModel,
        overfit: &'a Overfitted,
        edits: &EditFile,
        policy: Policy,
    ) -> Result<(Self, EditedParts), String> {
        let n = overfit.record.part_names.len();
        Self::with_edits(
            general,
            vec![overfit],
            (0..n).map(|j| (0, j)).collect(),
            &overfit.cuboids(),
            (0..n).map(Some).collect(),
            &vec![false; n],
            edits,
            policy,
        )
    }

    /// This composition (an edit or a mix) with `edits` applied on top: part
    /// indices and names are this composition's.
    pub fn edited(&self, edits: &EditFile, policy: Policy) -> Result<(Self, EditedParts), String> {
        Self::with_edits(
            self.general,
            self.overfits.clone(),
            self.sources.clone(),
            &self.cuboids,
            self.origin.clone(),
            &self.changed,
            edits,
            policy,
        )
    }

    #[allow(clippy::too_many_arguments)]
    fn with_edits(
        general: &'a LoadedModel,
        overfits: Vec<&'a Overfitted>,
        sources: Vec<(usize, usize)>,
        cuboids: &[Cuboid],
        origin: Vec<Option<usize>>,
        changed: &[bool],
        edits: &EditFile,
        policy: Policy,
    ) -> Result<(Self, EditedParts), String> {
        let names: Vec<String> = sources.iter().map(|&(k, j)| overfits[k].record.part_names[j].clone()).collect();
        let edited = edits.apply(cuboids, &names).map_err(|e| e.to_string())?;
        let changed = edited.changed.iter().zip(changed).map(|(a, b)| *a || *b).collect();
        let c = Self::new(general, overfits, sources, edited.cuboids.clone(), origin, changed, policy)?;
        Ok((c, edited))
    }

    /// The recipient's parts with donors' parts in place of some of them.
    pub fn mix(
        general: &'a LoadedModel,
        recipient: &'a Overfitted,
        swaps: &[Swap<'a>],
        policy: Policy,
    ) -> Result<Self, String> {
        let original = recipient.cuboids();
        let names = &recipient.record.part_names;
        let mut removed = Vec::new();
        let mut added: Vec<((usize, usize), Cuboid, Option<usize>)> = Vec::new();
        let mut overfits = vec![recipient];
        for (k, s) in swaps.iter().enumerate() {
            let label = |m: String| format!("swap {} (donor {}): {m}", k + 1, s.donor.record.shape_id);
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
            let index = overfits.len();
            overfits.push(s.donor);
            // Each donor part stands in for the replaced part nearest to it.
            for (&p, c) in parts.iter().zip(placed) {
                let stand_in = replace.iter().copied().min_by(|&a, &b| {
                    (original[a].center - c.center).length().total_cmp(&(original[b].center - c.center).length())
                });
                added.push(((index, p), c, stand_in));
            }
            removed.extend(replace);
        }
        let mut sources = Vec::new();
        let mut cuboids = Vec::new();
        let mut origin = Vec::new();
        let mut changed = Vec::new();
        for (j, c) in original.iter().enumerate().filter(|(j, _)| !removed.contains(j)) {
            sources.push((0, j));
            cuboids.push(*c);
            origin.push(Some(j));
            changed.push(false);
        }
        for (src, c, stand_in) in added {
            sources.push(src);
            cuboids.push(c);
            origin.push(stand_in);
            changed.push(true);
        }
        Self::new(general, overfits, sources, cuboids, origin, changed, policy)
    }

    /// The parts that changed (edited, or a donor's).
    pub fn changed(&self) -> Vec<usize> {
        (0..self.changed.len()).filter(|&i| self.changed[i]).collect()
    }

    /// Where pictures of the blending field look: the centre of the changed
    /// cuboids, or of all of them when none changed.
    pub fn focus(&self) -> DVec3 {
        let changed = self.changed();
        let pick: Vec<&Cuboid> = if changed.is_empty() {
            self.cuboids.iter().collect()
        } else {
            changed.iter().map(|&i| &self.cuboids[i]).collect()
        };
        pick.iter().map(|c| c.center).sum::<DVec3>() / pick.len().max(1) as f64
    }

    /// Half the side of the origin-centred cube meshes are extracted in: the
    /// normalised cube's 1.05, grown to hold every cuboid with a margin when
    /// an edit takes parts out of it (longer legs would be cut off at its floor).
    pub fn extent(&self) -> f64 {
        self.cuboids.iter().map(reach).fold(crate::output::NORMALISED_EXTENT, f64::max)
    }

    pub fn lambda(&self, x: DVec3) -> f64 {
        self.field.lambda(x)
    }

    /// Logits at `points` (world, normalised frame).
    pub fn logits(&self, points: &[DVec3], variant: Variant) -> Vec<f64> {
        let device = self.general.vs.device();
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
        let logits = self.blended.logits(&x, &lambda, mode);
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
/// thousand rows at most; larger batches amortise libtorch's fixed cost per
/// operation: NeuForm's blended evaluation of 100k points ran at 22.3k
/// points/s in batches of 16,384 and at FILLED in batches of 65,536 (`neuform
/// bench --which blend`, 2 threads). Memory stays small (tens of MB).
pub const BATCH: usize = 65_536;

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
