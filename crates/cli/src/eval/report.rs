//! The report of an evaluation: `scores.json`'s structure and
//! `report.md`'s tables, beside the paper's own figures.

use super::args::Protocol;
use neuform_data::prepare::PrepareOptions;
use neuform_method::evaluate::{CaseScores, EvalOptions, Regions, VariantScores, REACH_TOLERANCE};
use neuform_method::overfit::OverfitOptions;
use serde::Serialize;

#[derive(Serialize)]
pub(super) struct Report {
    pub(super) protocol: String,
    pub(super) model: String,
    pub(super) model_hash: String,
    pub(super) category: String,
    pub(super) overfit: OverfitOptions,
    /// How the overfitting's samples were drawn (scores use the paper's).
    pub(super) sampling: PrepareOptions,
    pub(super) options: EvalOptions,
    pub(super) cases: Vec<CaseScores>,
    pub(super) overfit_seconds: Vec<(String, f64)>,
    /// Per variant: mean IoU, CD, EMD, SDF.
    pub(super) mean: Vec<(String, [Regions; 4])>,
    /// Per variant: loose pieces and reach over the cases.
    pub(super) structure: Vec<(String, Structure)>,
}

/// Whether the parts hold together: over a variant's cases, how many have
/// more pieces than their truth, and how far edited parts reach.
#[derive(Serialize)]
pub(super) struct Structure {
    pub(super) cases: usize,
    /// Cases whose mesh has more pieces than the truth's surface.
    pub(super) loose_cases: usize,
    /// Cases with at least one edited part (reach is defined).
    pub(super) reach_cases: usize,
    /// Mean and largest |worst reach| over those cases.
    pub(super) mean_abs_reach: f64,
    pub(super) max_abs_reach: f64,
    /// Those cases whose every edited axis ends within
    /// [`REACH_TOLERANCE`].
    pub(super) within_cases: usize,
    /// Cases that stretched a part, and those whose every stretched axis
    /// ends within the tolerance (issue 11's bar; moved or turned axes of
    /// the same case are not counted here).
    pub(super) stretched_cases: usize,
    pub(super) stretched_within: usize,
    /// The stretched cases whose truth ends within the tolerance of its
    /// edited cuboids' faces ([`CaseScores::truth_fills_stretched`]), and
    /// those of them this variant's stretched axes end within it: the
    /// other cases' truth does not fill its cuboids, so that no network
    /// that follows them can reach it.
    pub(super) filled_stretched_cases: usize,
    pub(super) filled_stretched_within: usize,
    /// Cases with a part covered less than half, those parts in all, and the
    /// truth parts they are counted among.
    pub(super) lost_part_cases: usize,
    pub(super) lost_parts: usize,
    pub(super) parts: usize,
    /// The mean of every part's coverage.
    pub(super) mean_coverage: f64,
    /// The mean of every part's joint coverage (where defined), the parts
    /// whose joint surface is covered less than half, and the parts whose
    /// joint coverage is defined.
    pub(super) mean_joint_coverage: f64,
    pub(super) cut_joints: usize,
    pub(super) joint_parts: usize,
}

impl Structure {
    pub(super) fn of(scores: &[(&CaseScores, &VariantScores)]) -> Self {
        let reach: Vec<f64> =
            scores.iter().filter(|(_, v)| !v.reach.is_empty()).map(|(_, v)| v.worst_reach().abs()).collect();
        let stretched: Vec<f64> = scores.iter().filter_map(|(_, v)| v.worst_stretched_reach()).map(f64::abs).collect();
        let within = |r: &[f64]| r.iter().filter(|&&x| x <= REACH_TOLERANCE).count();
        let filled: Vec<f64> = scores
            .iter()
            .filter(|(c, _)| c.truth_fills_stretched() == Some(true))
            .filter_map(|(_, v)| v.worst_stretched_reach())
            .map(f64::abs)
            .collect();
        Structure {
            cases: scores.len(),
            loose_cases: scores.iter().filter(|(c, v)| v.pieces > c.truth_pieces).count(),
            reach_cases: reach.len(),
            mean_abs_reach: if reach.is_empty() { f64::NAN } else { reach.iter().sum::<f64>() / reach.len() as f64 },
            max_abs_reach: reach.iter().copied().fold(f64::NAN, f64::max),
            within_cases: within(&reach),
            stretched_cases: stretched.len(),
            stretched_within: within(&stretched),
            filled_stretched_cases: filled.len(),
            filled_stretched_within: within(&filled),
            lost_part_cases: scores.iter().filter(|(_, v)| v.lost_parts > 0).count(),
            lost_parts: scores.iter().map(|(_, v)| v.lost_parts).sum(),
            parts: scores.iter().map(|(_, v)| v.coverage.iter().filter(|c| c.is_finite()).count()).sum(),
            mean_coverage: neuform_method::evaluate::finite_mean(
                scores.iter().flat_map(|(_, v)| v.coverage.iter().copied()),
            ),
            mean_joint_coverage: neuform_method::evaluate::finite_mean(
                scores.iter().flat_map(|(_, v)| v.joint_coverage.iter().copied()),
            ),
            cut_joints: scores.iter().map(|(_, v)| v.cut_joints().count()).sum(),
            joint_parts: scores.iter().map(|(_, v)| v.joint_coverage.iter().filter(|c| c.is_finite()).count()).sum(),
        }
    }
}

/// `index name (figure)` of each part (the parts a variant lost, or those
/// cut at a joint, with their coverage), or `-`.
fn part_list(c: &CaseScores, parts: impl Iterator<Item = (usize, f64)>) -> String {
    let named: Vec<String> =
        parts.map(|(i, x)| format!("{i} {} ({x:.2})", c.part_names.get(i).map_or("?", String::as_str))).collect();
    if named.is_empty() {
        "-".into()
    } else {
        named.join(", ")
    }
}

/// The paper's own figures (PartNet chairs), printed as a labelled reference.
#[allow(clippy::approx_constant)] // 0.318 is the paper's number, not 1/pi
pub(super) fn paper_rows(p: Protocol) -> &'static [(&'static str, [f64; 9])] {
    // Joint CD, EMD, SDF; non-joint CD, EMD, SDF; all CD, EMD, SDF.
    match p {
        Protocol::Reconstruct => &[
            ("paper: generalizable", [0.390, 84.27, 2.109, 0.523, 117.81, 5.208, 0.457, 101.04, 3.659]),
            ("paper: overfitted", [0.318, 78.54, 2.198, 0.157, 80.45, 2.644, 0.238, 79.50, 2.471]),
            ("paper: NeuForm", [0.253, 78.05, 1.814, 0.334, 88.53, 2.538, 0.293, 83.29, 2.176]),
        ],
        _ => &[
            ("paper: generalizable", [0.052, 48.07, 0.745, 0.042, 72.31, 1.751, 0.047, 60.19, 1.248]),
            ("paper: overfitted", [0.110, 64.89, 1.159, 0.020, 69.12, 0.687, 0.065, 67.00, 0.923]),
            ("paper: NeuForm", [0.052, 49.72, 0.642, 0.019, 62.66, 0.684, 0.036, 56.19, 0.663]),
        ],
    }
}

pub(super) fn markdown(r: &Report, protocol: Protocol) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let o = &r.options;
    let _ = writeln!(s, "# {}: {}s\n", r.protocol, r.category);
    let _ = writeln!(
        s,
        "Model `{}` (hash {}); {} cases; {}overfitting {} steps on {} near-surface points of sigma {} ({:.0}% split equally over the parts, {:.0}% uniform in the parts' cuboids) and {} uniform in the cube, points with unedited lambda >= {} left out{}; NeuForm blends with policy `{}`, scaled parts' ends kept within {} of their faces (0: uniform stretch); meshes at {}^3. Joint regions: lambda >= 0.5 (policy `all`); \"all\" = the unweighted mean of the two regions. CD: mean squared nearest-neighbour distance both ways, summed, x10^2, on up to {} / {} surface samples (non-joint / joint). EMD: sum of matched distances over {} points per region. SDF: mean absolute error x10^2 at up to {} / {} fresh points drawn like the training queries (an eighth uniform in the cube, the rest near the truth's surface; never the points overfitting trained on), both sides measured as the distance to their surface signed by inside/outside. IoU at the same points. Ablation rows are split into regions by the same (policy `all`) field.\n",
        r.model, r.model_hash, r.cases.len(), if r.overfit.latent_steps > 0 { format!("part features g_i fitted to each shape for {} steps (step size {}, weights frozen) from the encoder's, then ", r.overfit.latent_steps, r.overfit.latent_learning_rate) } else { String::new() }, r.overfit.steps, r.sampling.near_points, r.sampling.near_sigmas.iter().map(|s| s.to_string()).collect::<Vec<_>>().join(", "), r.sampling.near_part_share * 100.0, r.sampling.near_cuboid_share * 100.0, r.sampling.uniform_points, r.overfit.joint_threshold, if r.overfit.joint_distillation > 0.0 { format!(" (their ground truth; {:.0}% of each step's points drawn where lambda >= {} with the generalizable network's occupancy as the target)", r.overfit.joint_distillation * 100.0, r.overfit.distilled_lambda()) } else { String::new() }, o.policy.name(), r.overfit.kept_ends, o.resolution, o.chamfer_non_joint, o.chamfer_joint, o.emd_points, o.sdf_non_joint, o.sdf_joint
    );
    if o.exact_row {
        let _ = writeln!(
            s,
            "Row `{}`: the exact edited shape itself, meshed on the variants' grid at {}^3 and scored like them (inside where its SDF is negative, so its IoU is 1): what a network that is exactly right scores here, the floor under every other row.\n",
            neuform_method::evaluate::EXACT_ROW,
            o.resolution
        );
    }
    let _ = writeln!(s, "## Mean over cases\n\n| variant | joint CD | joint EMD | joint SDF | non-joint CD | non-joint EMD | non-joint SDF | all CD | all EMD | all SDF | IoU joint | IoU non-joint |\n|---|---|---|---|---|---|---|---|---|---|---|---|");
    for (v, [iou, cd, emd, sdf]) in &r.mean {
        let _ = writeln!(
            s,
            "| {v} | {:.3} | {:.2} | {:.3} | {:.3} | {:.2} | {:.3} | {:.3} | {:.2} | {:.3} | {:.3} | {:.3} |",
            cd.joint,
            emd.joint,
            sdf.joint,
            cd.non_joint,
            emd.non_joint,
            sdf.non_joint,
            cd.all,
            emd.all,
            sdf.all,
            iou.joint,
            iou.non_joint
        );
    }
    let undefined = neuform_method::evaluate::undefined_rows(&r.cases);
    if !undefined.is_empty() {
        let _ = writeln!(
            s,
            "\nLeft out of these means: {} case rows with an undefined figure (a region without points): {}.",
            undefined.len(),
            undefined.join("; ")
        );
    }
    let _ = writeln!(
        s,
        "\n## Do the parts hold?\n\nLoose: cases whose mesh has more connected pieces (each at least {:.1}% of the mesh's area) than the truth's surface. Reach: per edited part and axis of its edited cuboid, how far the output's extent falls short of the truth's (positive) or overshoots it (negative), at the worse end; per case the worst part and axis; within: every edited axis ends within {:.4} (1/64) of the truth's, and the same over the stretched axes alone (those whose size the edit changed; a moved or turned part has none); where the truth fills its cuboids: the same over the stretched cases whose truth's own stretched ends lie within 1/64 of its edited cuboids' faces (elsewhere a fillet stretched with the cuboid, or an end hidden in a neighbour, puts the truth's end off its cuboid's face, where no network that follows its cuboids can reach). Coverage: per part, the fraction of the truth part's surface samples within 0.01 (or one marching-cubes cell, if coarser) of the output's surface; a part covered less than half is lost. Joint coverage: the same over the truth part's samples in the joint regions alone (parts with at least {} there); a part whose joint surface is covered less than half is cut at a joint (a thin upright that stops short of the seat), though it may be kept.\n\n| variant | cases | loose cases | cases with edited parts | within 1/64 | mean abs reach | max abs reach | cases with stretched parts | stretched within 1/64 | stretched within 1/64 where the truth fills its cuboids | mean part coverage | cases with a lost part | lost parts (of all) | mean joint coverage | parts cut at a joint (of all) |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|",
        100.0 * neuform_method::evaluate::PIECE_MIN_AREA_SHARE,
        REACH_TOLERANCE,
        neuform_method::evaluate::JOINT_COVERAGE_MIN_POINTS
    );
    for (v, st) in &r.structure {
        let _ = writeln!(
            s,
            "| {v} | {} | {} | {} | {} | {:.4} | {:.4} | {} | {} | {} of {} | {:.3} | {} | {} ({}) | {:.3} | {} ({}) |",
            st.cases,
            st.loose_cases,
            st.reach_cases,
            st.within_cases,
            st.mean_abs_reach,
            st.max_abs_reach,
            st.stretched_cases,
            st.stretched_within,
            st.filled_stretched_within,
            st.filled_stretched_cases,
            st.mean_coverage,
            st.lost_part_cases,
            st.lost_parts,
            st.parts,
            st.mean_joint_coverage,
            st.cut_joints,
            st.joint_parts
        );
    }
    let _ = writeln!(s, "\nReference, not ours: the paper's figures on PartNet chairs ({}), trained at width 512 for 33 hours:\n\n| paper's row | joint CD | joint EMD | joint SDF | non-joint CD | non-joint EMD | non-joint SDF | all CD | all EMD | all SDF |\n|---|---|---|---|---|---|---|---|---|---|", if protocol == Protocol::Reconstruct { "Table 1" } else { "Table S1, edits by the inverse protocol" });
    for (name, v) in paper_rows(protocol) {
        let _ = writeln!(s, "| {name} | {} |", v.iter().map(|x| format!("{x}")).collect::<Vec<_>>().join(" | "));
    }
    let _ = writeln!(s, "\n## Cases\n\n| shape | case | joint fraction | variant | CD joint | CD non-joint | EMD joint | EMD non-joint | SDF joint | SDF non-joint | IoU joint | IoU non-joint | pieces (truth) | worst reach (truth's to its cuboids) | lost parts | cut at a joint |\n|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|");
    for c in &r.cases {
        for v in &c.variants {
            let _ = writeln!(
                s,
                "| {} | {} | {:.2} | {} | {:.3} | {:.3} | {:.1} | {:.1} | {:.3} | {:.3} | {:.3} | {:.3} | {} ({}) | {:.4} ({:.4}) | {} | {} |",
                c.shape,
                c.edit,
                c.joint_fraction,
                v.variant,
                v.chamfer_x100.joint,
                v.chamfer_x100.non_joint,
                v.emd.joint,
                v.emd.non_joint,
                v.sdf_x100.joint,
                v.sdf_x100.non_joint,
                v.iou.joint,
                v.iou.non_joint,
                v.pieces,
                c.truth_pieces,
                v.worst_reach(),
                c.truth_worst_reach(),
                part_list(c, v.lost()),
                part_list(c, v.cut_joints())
            );
        }
    }
    let _ = writeln!(
        s,
        "\nPictures: `<shape>.png`, columns truth, generalizable, NeuForm, overfitted (meshes at {}^3); rows three-quarter and side view.\n\nOverfitting seconds per shape:",
        r.options.resolution.min(super::shape::PICTURE_RESOLUTION)
    );
    for (id, secs) in &r.overfit_seconds {
        let _ = writeln!(s, "- {id}: {secs:.1} s");
    }
    s
}
