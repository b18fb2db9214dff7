//! NeuForm's networks on tch (libtorch 2.11): the generalizable part-aware
//! occupancy network, its training and checkpoints.

pub mod adam;
pub mod blend;
pub mod checkpoint;
pub mod config;
pub mod dataset;
pub mod error;
pub mod network;
#[allow(unsafe_code)]
pub mod parallel;
pub mod precision;
pub mod profile;
pub mod train;

pub use config::{Config, FrameMap, ModelConfig, PartFrames, TrainConfig};
pub use error::ModelError;
pub use network::NeuFormNet;
