//! Scoring edits of procedural shapes against their exact edited ground
//! truth: the generator re-forms the shape with each part moved by its
//! edit (detail moves with the part, joints re-form), so the true edited
//! surface exists, which PartNet cannot give.
//!
//! Per variant (generalizable, overfitted, NeuForm and the ablations):
//! IoU of occupancy at uniform and near-surface points, and the Chamfer
//! distance between surface samples, each split into joint regions
//! (`lambda >= 0.5` of the edit's blending field, policy `all`) and the
//! rest; "all" is the unweighted mean of the two (paper, "Metrics").

use crate::compose::{Composition, Variant};
use crate::edit::{EditFile, Edit, PartRef, Pivot};
use crate::output;
use crate::overfit::Overfitted;
use crate::Policy;
use glam::{DAffine3, DVec3};
use neuform_data::prepare::PreparedShape;
use neuform_data::procedural::ProceduralShape;
use neuform_geometry::metrics::{chamfer, iou};
use neuform_geometry::sampling::{sample_surface, standard_normal, uniform_in_box};
use neuform_geometry::TriMesh;
use neuform_model::checkpoint::LoadedModel;
use rand::SeedableRng;
use rand_chacha::ChaCha8Rng;
use serde::{Deserialize, Serialize};

/// A figure split by region.
#[derive(Clone, Copy, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct Regions {
    pub joint: f64,
    pub non_joint: f64,
    /// The unweighted mean of the two.
    pub all: f64,
}

impl Regions {
    fn new(joint: f64, non_joint: f64) -> Self {
        Self { joint, non_joint, all: 0.5 * (joint + non_joint) }
    }

    /// The mean over cases, each region over the cases where it is defined.
    pub fn mean(items: &[Regions]) -> Regions {
        let m = |f: fn(&Regions) -> f64| {
            let v: Vec<f64> = items.iter().map(f).filter(|x| x.is_finite()).collect();
            if v.is_empty() { f64::NAN } else { v.iter().sum::<f64>() / v.len() as f64 }
        };
        Regions { joint: m(|r| r.joint), non_joint: m(|r| r.non_joint), all: m(|r| r.all) }
    }
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct VariantScores {
    pub variant: String,
    pub iou: Regions,
    /// Chamfer distance (mean squared, both ways, summed), x10^2 as the paper reports it.
    pub chamfer_x100: Regions,
    pub triangles: usize,
    pub seconds: f64,
}

#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct CaseScores {
    pub shape: String,
    pub edit: String,
    pub changed_parts: Vec<String>,
    /// Fraction of the IoU points in joint regions.
    pub joint_fraction: f64,
    pub variants: Vec<VariantScores>,
}

/// How many samples and how fine the meshes are.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct EvalOptions {
    pub resolution: usize,
    pub iou_uniform_points: usize,
    pub iou_near_points: usize,
    /// Surface samples per mesh, before the split into regions.
    pub surface_points: usize,
    /// At most this many per region and surface (the paper: 30k away from joints, 10k near).
    pub chamfer_non_joint: usize,
    pub chamfer_joint: usize,
    pub seed: u64,
}

impl Default for EvalOptions {
    fn default() -> Self {
        Self { resolution: 128, iou_uniform_points: 50_000, iou_near_points: 50_000, surface_points: 120_000, chamfer_non_joint: 30_000, chamfer_joint: 10_000, seed: 0 }
    }
}

/// The edits the generator's shapes are scored on, by category: named,
/// each applicable when the shape has the parts it names.
pub fn generator_edits(category: &str) -> Vec<(&'static str, EditFile)> {
    let e = |parts: &[&str], f: &dyn Fn(&mut Edit)| {
        let mut edit = Edit { parts: parts.iter().map(|p| PartRef::Name(p.to_string())).collect(), ..Default::default() };
        f(&mut edit);
        edit
    };
    let file = |edits: Vec<Edit>| EditFile { edits };
    match category {
        "chair" => vec![
            ("longer legs", file(vec![e(&["leg"], &|x| { x.scale = Some([1.0, 1.3, 1.0]); x.pivot = Pivot::Named("top".into()); })])),
            ("taller back", file(vec![e(&["chair_back"], &|x| { x.scale = Some([1.0, 1.25, 1.0]); x.pivot = Pivot::Named("bottom".into()); })])),
            ("wider seat and back", file(vec![e(&["chair_seat", "chair_back"], &|x| x.scale = Some([1.2, 1.0, 1.0]))])),
            ("back raised", file(vec![e(&["chair_back"], &|x| x.translate = Some([0.0, 0.08, 0.0]))])),
        ],
        "table" => vec![
            ("longer legs", file(vec![e(&["leg"], &|x| { x.scale = Some([1.0, 1.3, 1.0]); x.pivot = Pivot::Named("top".into()); })])),
            ("wider top", file(vec![e(&["table_top"], &|x| x.scale = Some([1.25, 1.0, 1.15]))])),
            ("taller sides", file(vec![e(&["vertical_side_panel"], &|x| { x.scale = Some([1.0, 1.25, 1.0]); x.pivot = Pivot::Named("top".into()); })])),
            ("thicker top", file(vec![e(&["table_top"], &|x| { x.scale = Some([1.0, 1.6, 1.0]); x.pivot = Pivot::Named("bottom".into()); })])),
        ],
        "lamp" => vec![
            ("taller pole", file(vec![e(&["lamp_body"], &|x| { x.scale = Some([1.0, 1.3, 1.0]); x.pivot = Pivot::Named("bottom".into()); })])),
            ("bigger shade", file(vec![e(&["lamp_unit"], &|x| x.scale = Some([1.25, 1.25, 1.25]))])),
        ],
        _ => Vec::new(),
    }
}

/// The `k`-th applicable generator edit for a shape with parts `names`
/// (cycling through the category's list).
pub fn pick_edit(category: &str, names: &[String], k: usize) -> Option<(&'static str, EditFile)> {
    let applicable: Vec<_> = generator_edits(category)
        .into_iter()
        .filter(|(_, f)| f.edits.iter().all(|e| e.parts.iter().all(|p| matches!(p, PartRef::Name(n) if names.contains(n)))))
        .collect();
    if applicable.is_empty() {
        return None;
    }
    let i = k % applicable.len();
    applicable.into_iter().nth(i)
}

/// The normalisation of a prepared shape as a map: `x_n = s (x - c)`.
pub fn normalisation(p: &PreparedShape) -> DAffine3 {
    let c = DVec3::from_array(p.center);
    DAffine3::from_scale(DVec3::splat(p.scale)) * DAffine3::from_translation(-c)
}

/// The exact edited shape, in the normalised frame: part `i` moved by
/// `maps[i]` (normalised-frame maps, as [`EditFile::apply`] gives them).
pub fn edited_truth(procedural: &ProceduralShape, prepared: &PreparedShape, maps: &[DAffine3]) -> ProceduralShape {
    let n = normalisation(prepared);
    let inv = n.inverse();
    let world: Vec<(usize, DAffine3)> = maps.iter().enumerate().map(|(i, m)| (i, inv * *m * n)).collect();
    procedural.with_part_maps(&world).mapped(n)
}

fn split<T: Copy>(items: &[T], joint: &[bool], want_joint: bool, cap: usize) -> Vec<T> {
    items.iter().zip(joint).filter(|(_, &j)| j == want_joint).map(|(p, _)| *p).take(cap).collect()
}

/// Scores one edit of one procedural shape. `variants` are evaluated in order.
pub fn score_edit(general: &LoadedModel, overfit: &Overfitted, prepared: &PreparedShape, procedural: &ProceduralShape, label: &str, edit: &EditFile, variants: &[Variant], options: &EvalOptions) -> Result<CaseScores, String> {
    overfit.check_shape(&prepared.id, &prepared.cuboids)?;
    if procedural.parts.len() != prepared.cuboids.len() {
        return Err(format!("{}: {} generator parts but {} prepared parts", prepared.id, procedural.parts.len(), prepared.cuboids.len()));
    }
    let (comp, edited) = Composition::edit(general, overfit, edit, Policy::All)?;
    let truth = edited_truth(procedural, prepared, &edited.maps);
    let eval = truth.evaluator();
    let truth_mesh = neuform_data::synth::labelled_surface(&truth, options.resolution.max(128));
    let mut rng = ChaCha8Rng::seed_from_u64(options.seed ^ neuform_data::prepare::fnv1a(prepared.id.as_bytes()));
    // IoU points: uniform in the cube and near the true surface.
    let mut points: Vec<DVec3> = (0..options.iou_uniform_points).map(|_| uniform_in_box(DVec3::splat(-1.0), DVec3::splat(1.0), &mut rng)).collect();
    for s in sample_surface(&truth_mesh, options.iou_near_points, &mut rng) {
        let offset = DVec3::new(standard_normal(&mut rng), standard_normal(&mut rng), standard_normal(&mut rng)) * 0.05;
        points.push(s.point + offset);
    }
    let truth_inside: Vec<bool> = points.iter().map(|&p| eval.sdf(p) < 0.0).collect();
    let joint: Vec<bool> = points.iter().map(|&p| comp.field.is_joint(p)).collect();
    let truth_surface: Vec<DVec3> = sample_surface(&truth_mesh, options.surface_points, &mut rng).into_iter().map(|s| s.point).collect();
    let truth_joint: Vec<bool> = truth_surface.iter().map(|&p| comp.field.is_joint(p)).collect();
    let mut out = Vec::new();
    for &v in variants {
        let start = std::time::Instant::now();
        let logits: Vec<f64> = points.chunks(16384).flat_map(|c| comp.logits(c, v)).collect();
        let inside: Vec<bool> = logits.iter().map(|&l| l > 0.0).collect();
        let region_iou = |want: bool| iou(&split(&inside, &joint, want, usize::MAX), &split(&truth_inside, &joint, want, usize::MAX));
        let (mesh, _) = output::extract(&comp.field(v), options.resolution);
        let surface: Vec<DVec3> = sample_surface(&mesh, options.surface_points, &mut rng).into_iter().map(|s| s.point).collect();
        let surface_joint: Vec<bool> = surface.iter().map(|&p| comp.field.is_joint(p)).collect();
        let region_cd = |want: bool, cap: usize| 100.0 * chamfer(&split(&surface, &surface_joint, want, cap), &split(&truth_surface, &truth_joint, want, cap));
        out.push(VariantScores {
            variant: v.name().into(),
            iou: Regions::new(region_iou(true), region_iou(false)),
            chamfer_x100: Regions::new(region_cd(true, options.chamfer_joint), region_cd(false, options.chamfer_non_joint)),
            triangles: mesh.faces.len(),
            seconds: start.elapsed().as_secs_f64(),
        });
    }
    Ok(CaseScores {
        shape: prepared.id.clone(),
        edit: label.into(),
        changed_parts: comp.changed().iter().map(|&i| format!("{i} {}", comp.names[i])).collect(),
        joint_fraction: joint.iter().filter(|&&j| j).count() as f64 / joint.len().max(1) as f64,
        variants: out,
    })
}

/// A mesh's surface for pictures of a case: the true edited shape.
pub fn truth_mesh(procedural: &ProceduralShape, prepared: &PreparedShape, maps: &[DAffine3], resolution: usize) -> TriMesh {
    neuform_data::synth::labelled_surface(&edited_truth(procedural, prepared, maps), resolution)
}
