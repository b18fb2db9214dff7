//! The paper's measurements (Section "Results", "Metrics"; supplement,
//! "Quantitative Evaluation of Shape Edits") on compositions:
//!
//! - reconstruction: a shape overfitted and evaluated as it is, against its
//!   prepared watertight surface and signed distances;
//! - procedural edits: the generator re-forms the shape with each part
//!   moved by its edit (detail moves with the part, joints re-form), so the
//!   true edited surface exists, which PartNet cannot give;
//! - the inverse protocol (works on PartNet): overfit to the edited
//!   configuration, with ground truth made by moving each part's samples,
//!   then undo the edit and compare with the original shape.
//!
//! Per variant (generalizable, overfitted, NeuForm and the ablations): IoU,
//! Chamfer distance (x10^2), EMD (sum over 1024 matched points) and SDF
//! absolute error (x10^2), each split into joint regions (`lambda >= 0.5`
//! of the composition's blending field, policy `all`) and the rest; "all" is
//! the unweighted mean of the two.
//!
//! The jobs, a module each: `measures` (part coverage, reach: what the
//! paper's metrics do not see), `edit_sets` (the edits each protocol
//! makes), `truth` (what an output is compared with) and `protocols`
//! (scoring a composition, and the three protocols) and `report` (the
//! scores of a case and the settings).

mod edit_sets;
mod measures;
mod protocols;
mod report;
mod truth;

pub use edit_sets::{generator_edits, hard_edits, pick_edit};
pub use measures::{
    edited_axes, joint_coverage, near_output, part_coverage, reach, EditedAxis, Reach, JOINT_COVERAGE_MIN_POINTS,
    LOST_PART_COVERAGE, PIECE_MIN_AREA_SHARE, REACH_TOLERANCE,
};
pub use protocols::{
    case_rng, edited_target, score, score_edit, score_reconstruction, score_undo, GeneratedShape, EXACT_ROW,
};
pub use report::{finite_mean, undefined_rows, CaseScores, EvalOptions, Regions, VariantScores};
pub use truth::{edited_truth, Truth};
