//! The engine's settings, which its overfitter thread shares.

use super::models::Models;
use neuform_method::{OverfitOptions, Policy};

/// Settings shared by the engine and the overfitter.
#[derive(Clone)]
pub struct EngineOptions {
    pub models: Models,
    pub overfit: OverfitOptions,
    pub max_resolution: usize,
    pub save_resolution: usize,
    /// libtorch threads for extraction while nothing is being overfitted.
    pub threads: usize,
    /// The blending field's policy for every composition.
    pub policy: Policy,
}
