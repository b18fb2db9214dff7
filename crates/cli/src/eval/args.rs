//! The command line of `neuform eval`, and the protocols it names.

use crate::method::MethodArgs;
use clap::{Args, Subcommand};
use neuform_method::overfit::OverfitOptions;
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum EvalCommand {
    /// The paper's Table 1 protocol: shapes overfitted and reconstructed as they are;
    /// generalizable, overfitted and NeuForm against the prepared ground truth.
    Reconstruct(EvalArgs),
    /// Edits: `--protocol generator` scores procedural edits against their exact edited
    /// ground truth; `--protocol inverse` (works on PartNet) overfits the edited
    /// configuration and undoes the edit (supplement, Table S1).
    Edit(EditEvalArgs),
    /// Ablations on edits: direct occupancy blending, f^x-only and f^o-only blending,
    /// the `changed` policy, and the kernel radius.
    Ablate(EvalArgs),
}

#[derive(Args, Clone)]
pub struct EvalArgs {
    /// A folder of shape folders in PartNet's layout (real, or procedural from `neuform data synth`).
    #[arg(long)]
    pub(super) data: PathBuf,
    /// How many shapes (the first by name).
    #[arg(long, default_value_t = 5)]
    pub(super) count: usize,
    /// The generalizable model. Default: the shipped one for the category.
    #[arg(long)]
    pub(super) model: Option<PathBuf>,
    /// Output folder: report.md, scores.json, a PNG per case, the overfitted files (reused when they match).
    #[arg(long)]
    pub(super) out: PathBuf,
    /// Overfitting steps per shape.
    #[arg(long, default_value_t = OverfitOptions::default().steps)]
    pub(super) steps: usize,
    /// The share of each overfitting step's query points drawn from the
    /// joint regions, with the generalizable network's occupancy as their
    /// target instead of the ground truth left out; 0 leaves them free
    /// (the paper's).
    #[arg(long, default_value_t = OverfitOptions::default().joint_distillation)]
    pub(super) joint_distillation: f64,
    /// Only joint points whose blending factor is at least this are distilled
    /// (`--joint-distillation`); the blended band below stays free.
    #[arg(long, default_value_t = OverfitOptions::default().distilled_from)]
    pub(super) distilled_from: f64,
    /// The share of each overfitting step's query points drawn from the
    /// uniform samples (the rest lie near the surface).
    #[arg(long, default_value_t = OverfitOptions::default().uniform_fraction)]
    pub(super) uniform_fraction: f64,
    /// Query points per overfitting step, beyond the prepared samples,
    /// where the shape is known to be empty (outside the box around it, in
    /// its parts' cuboids and the extraction cube); 0 is the paper's sampling.
    #[arg(long, default_value_t = OverfitOptions::default().empty_points)]
    pub(super) empty_points: usize,
    /// Steps of fitting each part's feature vector g_i to the shape before
    /// overfitting (every weight frozen, every sample, joints included),
    /// from the encoder's: the paper's auto-decoder alternative to the
    /// encoder alone. What the generalizable network, NeuForm's joints and
    /// every edit then see of the shape; 0 is the encoder alone (the paper's).
    #[arg(long, default_value_t = OverfitOptions::default().latent_steps)]
    pub(super) latent_steps: usize,
    /// Adam's step size for `--latent-steps`.
    #[arg(long, default_value_t = OverfitOptions::default().latent_learning_rate)]
    pub(super) latent_learning_rate: f64,
    /// Adam's step size of overfitting, falling exponentially to a tenth of
    /// itself by the last step.
    #[arg(long, default_value_t = OverfitOptions::default().learning_rate)]
    pub(super) learning_rate: f64,
    // The joint threshold, blending policy and kept ends (the regions
    // scores are split by are policy `all`'s whatever `--policy` is).
    #[command(flatten)]
    pub(super) method: MethodArgs,
    /// Marching-cubes resolution of the scored meshes.
    #[arg(long, default_value_t = 128)]
    pub(super) resolution: usize,
    /// Every sample count (the paper's by default) times this: below 1 for quick runs.
    #[arg(long, default_value_t = 1.0)]
    pub(super) sample_fraction: f64,
    /// Marching-cubes resolution of a procedural truth's surface.
    #[arg(long, default_value_t = 128)]
    pub(super) truth_resolution: usize,
    /// Generator edits (`--protocol generator`): also score the exact edited
    /// shape, meshed on the variants' grid at `--resolution`, as a row
    /// `exact`: what a network that is exactly right scores here, the floor
    /// under every other row (cells and a finite surface sampling cost
    /// something however exact the field). Read a bar such as "20% below"
    /// against it: near the floor there is little left to gain.
    #[arg(long)]
    pub(super) exact_row: bool,
    /// Also write each case's meshes as OBJ files (parts as groups) under
    /// `OUT/meshes/`, named after its picture: `<case>-truth.obj` (the
    /// surface the Chamfer and EMD figures compare with) and
    /// `<case>-generalizable.obj`, `-neuform.obj`, `-overfitted.obj`,
    /// extracted at `--resolution` as the scored meshes are (the pictures
    /// then use them too). For a closer look than a picture gives, in any
    /// mesh viewer.
    #[arg(long)]
    pub(super) meshes: bool,
    /// Seed of every sample drawn.
    #[arg(long, default_value_t = 0)]
    pub(super) seed: u64,
    /// Shapes evaluated at once, each on one libtorch thread (1: one shape at
    /// a time on all of libtorch's threads). At equal libtorch thread counts
    /// (OMP_NUM_THREADS=1) the numbers do not depend on it.
    #[arg(long, default_value_t = 1)]
    pub(super) jobs: usize,
    /// Edits and ablations: which built-in edits each shape gets. `mild`: one
    /// per shape, cycling through the category's list (legs 1.3x, back 1.25x,
    /// ...); `hard`: every applicable one of the harder list (legs 1.5x and
    /// 1.7x, back 1.3x taller, back up 0.12 and tilted 12 degrees, seat 1.3x
    /// wider, arms apart; table legs 1.5x, top 1.3x; lamp pole 1.5x, shade 1.3x).
    #[arg(long, value_enum, default_value_t = EditSet::Mild)]
    pub(super) edit_set: EditSet,
    /// Edits and ablations: a file of labelled edit cases instead of the
    /// built-in ones; every case whose parts a shape has is scored on it.
    /// `[[case]]` with `label = "..."` and `[[case.edit]]` entries in the
    /// format of `neuform edit`'s files.
    #[arg(long)]
    pub(super) edits: Option<PathBuf>,
    /// How the overfitting's near-surface points are drawn; the scores are
    /// measured on the paper's samples whatever these are.
    #[command(flatten)]
    pub(super) sampling: crate::data::SamplingArgs,
    #[arg(long)]
    pub(super) cuda: bool,
}

#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum EditSet {
    Mild,
    Hard,
}

#[derive(Args)]
pub struct EditEvalArgs {
    #[command(flatten)]
    pub(super) common: EvalArgs,
    /// generator (procedural shapes only) or inverse (any shapes).
    #[arg(long, default_value = "generator")]
    pub(super) protocol: String,
}

#[derive(Clone, Copy, PartialEq, Eq)]
pub(super) enum Protocol {
    Reconstruct,
    Generator,
    Inverse,
    Ablate,
}

impl Protocol {
    pub(super) fn title(self) -> &'static str {
        match self {
            Protocol::Reconstruct => "Reconstruction (the paper's Table 1 protocol)",
            Protocol::Generator => "Edits of procedural shapes against their exact edited ground truth",
            Protocol::Inverse => {
                "Edits by the inverse protocol (overfit the edited configuration, undo the edit; supplement Table S1)"
            }
            Protocol::Ablate => "Ablations on procedural edits (exact edited ground truth)",
        }
    }
}
