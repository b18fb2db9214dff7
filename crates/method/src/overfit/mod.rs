//! The overfitted representation (paper, "Overfitted Shape Representation"):
//! a copy of the generalizable network whose part query network `f^x` and
//! occupancy network `f^o` are fine-tuned on one shape, with the part
//! latents frozen to the generalizable network's values for that shape's
//! part set (Eq. 5), and the aggregation weights annealed from the kernel
//! weights to one-hot nearest-cuboid weights over training. Joint regions
//! get no ground truth (the paper's reconstruction protocol): points whose
//! unedited blending factor is at least 0.5 are left out.
//!
//! The result is one small safetensors file: the fine-tuned `query.*` and
//! `occupancy.*` tensors, the frozen part set (cuboids, names, encoder
//! features `g_i` and latents `p_bar_i`), and a record that names the
//! generalizable model by the content hash of its weights. It is
//! self-contained: editing needs it and the generalizable model, not the
//! shape's data.
//!
//! Modules: `network` (the overfitted network, its options and record),
//! `train` (overfitting), `file` (the file).

mod file;
mod network;
mod train;

pub use file::read_record;
pub use network::{OverfitOptions, OverfitRecord, Overfitted, EMPTY_SAMPLING_GROWTH, FORMAT_VERSION};
pub use train::{
    annealed_weights, overfit, untrained, OverfitTarget, MINING_CANDIDATES, MINING_INTERVAL, MINING_MIN_DISTANCE,
    MINING_POOL, MIN_INSIDE_POINTS, OCCUPIED_MARGIN,
};
