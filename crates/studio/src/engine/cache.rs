//! The server's disk cache: prepared shapes and overfitted networks, each
//! under a content hash of what made it, so that a changed shape file, model
//! or option is never answered from an old entry.

use super::EngineError;
use crate::paths::{file_stem, DataRoot};
use neuform_data::prepare::{PrepareOptions, PreparedShape};
use neuform_method::OverfitOptions;
use std::path::PathBuf;

/// The prepared form of the shape folder `shape` and the hash of its files,
/// from the cache or prepared now (and cached).
pub(super) fn prepared(root: &DataRoot, shape: &str) -> Result<(PreparedShape, u64), EngineError> {
    let dir = root.shape_dir(shape)?;
    let options = PrepareOptions::overfitting();
    let bad = |e: neuform_data::DataError| EngineError::Invalid(format!("{shape}: {e}"));
    let source_hash = neuform_data::prepare::source_hash(&dir, &options).map_err(bad)?;
    let cached = root.cache_dir().join("prepared").join(format!("{}-{source_hash:016x}", file_stem(shape)));
    if let Ok(p) = neuform_data::prepare::load(&cached) {
        return Ok((p, source_hash));
    }
    let part_shape = neuform_data::partnet::read_shape(&dir).map_err(bad)?;
    let p = neuform_data::prepare::prepare_shape(&part_shape, &options).map_err(bad)?;
    if let Err(e) = neuform_data::prepare::save(&p, &cached, source_hash) {
        tracing::warn!("{shape}: cannot cache the prepared shape: {e}");
    }
    Ok((p, source_hash))
}

/// Where the overfitted network of `shape` (made by the model `model_hash`
/// from files hashed `source_hash`, with `options`) is kept.
pub(super) fn overfit_path(
    root: &DataRoot,
    shape: &str,
    model_hash: &str,
    source_hash: u64,
    options: &OverfitOptions,
) -> PathBuf {
    // Keyed by what decides the weights: a file serves every kept ends.
    let key = neuform_geometry::fnv1a(format!("{model_hash}/{source_hash:016x}/{:?}", options.trained()).as_bytes());
    root.cache_dir().join("overfits").join(format!("{}-{key:016x}.safetensors", file_stem(shape)))
}
