//! Whether a shape's samples are up to date: a content hash of its files
//! and the options, stored in the samples file.

use super::format::{PrepareOptions, FORMAT_VERSION};
use crate::DataError;
use neuform_geometry::fnv1a;
use std::path::{Path, PathBuf};

/// A hash of everything a shape's samples depend on: its files and the options.
pub fn source_hash(dir: &Path, options: &PrepareOptions) -> Result<u64, DataError> {
    let mut files: Vec<PathBuf> = ["meta.json", "result.json", "result_after_merging.json", "procedural.json"]
        .iter()
        .map(|f| dir.join(f))
        .filter(|p| p.exists())
        .collect();
    if let Ok(entries) = std::fs::read_dir(dir.join("objs")) {
        files.extend(entries.filter_map(|e| e.ok().map(|e| e.path())));
    }
    files.sort();
    let mut acc = Vec::new();
    for f in files {
        let bytes = std::fs::read(&f).map_err(|e| DataError::Other(format!("cannot read {}: {e}", f.display())))?;
        acc.extend_from_slice(f.file_name().unwrap().as_encoded_bytes());
        acc.extend_from_slice(&fnv1a(&bytes).to_le_bytes());
    }
    acc.extend_from_slice(serde_json::to_string(options).unwrap().as_bytes());
    acc.extend_from_slice(&FORMAT_VERSION.to_le_bytes());
    Ok(fnv1a(&acc))
}

/// The source hash a samples file was made from (`None`: none, another
/// format, or not a samples file).
pub(super) fn stored_hash(path: &Path) -> Option<u64> {
    let bytes = std::fs::read(path).ok()?;
    let (_, meta) = safetensors::SafeTensors::read_metadata(&bytes).ok()?;
    let m = meta.metadata().as_ref()?;
    if m.get("format_version")?.parse::<u32>().ok()? != FORMAT_VERSION {
        return None;
    }
    m.get("source_hash")?.parse().ok()
}
