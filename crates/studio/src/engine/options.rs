//! The engine's settings, which its overfitter thread shares.

use neuform_method::OverfitOptions;
use std::path::PathBuf;

/// Settings shared by the engine and the overfitter.
#[derive(Clone)]
pub struct EngineOptions {
    pub model_dir: PathBuf,
    pub overfit: OverfitOptions,
    pub max_resolution: usize,
    pub save_resolution: usize,
    /// libtorch threads for extraction while nothing is being overfitted.
    pub threads: usize,
}
