//! Tiny models and random part sets shared by the network tests.

// Each test binary uses a part of this module.
#![allow(dead_code)]

use neuform_model::network::PartSet;
use neuform_model::{ModelConfig, PartFrames};
use tch::{Device, Kind, Tensor};

pub fn tiny() -> ModelConfig {
    ModelConfig {
        width: 32,
        encoder_layers: vec![16, 32],
        mixing_blocks: 2,
        query_blocks: 2,
        heads: 4,
        ffn_ratio: 2,
        occupancy_hidden: 32,
        positional_w0: 10.0,
        rho: 0.35,
        max_parts: 16,
        frames: PartFrames::Unscaled,
        ..ModelConfig::small()
    }
}

pub fn random_parts(n: i64, m: i64) -> PartSet {
    let centers = Tensor::rand([n, 3], (Kind::Float, Device::Cpu)) * 1.2 - 0.6;
    let sizes = Tensor::rand([n, 3], (Kind::Float, Device::Cpu)) * 0.4 + 0.1;
    let rot = Tensor::randn([n, 6], (Kind::Float, Device::Cpu));
    PartSet::new(Tensor::cat(&[centers, sizes, rot], 1), Tensor::randn([n, m, 6], (Kind::Float, Device::Cpu)))
}

/// Serialises the tests of one binary that seed libtorch's global generator
/// (`tch::manual_seed`): run in parallel threads, one test's draws would
/// land between another's seed and its draws, and bit-for-bit comparisons
/// (resume equals uninterrupted training) would fail at random.
pub fn serial() -> std::sync::MutexGuard<'static, ()> {
    static LOCK: std::sync::Mutex<()> = std::sync::Mutex::new(());
    LOCK.lock().unwrap_or_else(|e| e.into_inner())
}
