//! Every shape of a folder, in parallel: up-to-date ones kept, failures
//! skipped with their reasons, edited configurations beside procedural
//! shapes.

use super::cache::{source_hash, stored_hash};
use super::format::PrepareOptions;
use super::shape::prepare_shape;
use super::store::{load, save};
use crate::partnet::read_shape;
use crate::DataError;
use neuform_geometry::write_atomic;
use rayon::prelude::*;
use serde::Serialize;
use std::path::{Path, PathBuf};

/// What a preparation run did.
#[derive(Clone, Debug, Default, Serialize)]
pub struct Summary {
    pub prepared: Vec<String>,
    pub cached: usize,
    /// Edited configurations prepared (not counting those up to date).
    pub edited: usize,
    pub skipped: Vec<Skipped>,
    pub seconds: f64,
}

#[derive(Clone, Debug, Serialize)]
pub struct Skipped {
    pub shape: String,
    pub reason: String,
}

/// Prepares every shape folder in `dirs` into `out`, in parallel. A shape
/// that fails is skipped with its reason (in the summary, and in
/// `summary.json`); the others go on. With `edited`, every procedural shape
/// also gets that many edited configurations ([`crate::edited`]), each in a
/// folder of its own beside it. `tick` is called once per shape.
pub fn prepare_all(
    dirs: &[PathBuf],
    out: &Path,
    options: &PrepareOptions,
    edited: Option<&EditedVariants>,
    tick: &(dyn Fn() + Sync),
) -> Result<Summary, DataError> {
    let start = std::time::Instant::now();
    options.check().map_err(DataError::Other)?;
    std::fs::create_dir_all(out).map_err(|e| DataError::Other(format!("cannot create {}: {e}", out.display())))?;
    struct Outcome {
        prepared: Option<String>,
        cached: usize,
        edited: usize,
    }
    let results: Vec<Result<Outcome, Skipped>> = dirs
        .par_iter()
        .map(|dir| {
            let name = dir.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
            let r = (|| -> Result<Outcome, DataError> {
                let hash = source_hash(dir, options)?;
                let target = out.join(&name);
                let mut outcome = Outcome { prepared: None, cached: 0, edited: 0 };
                let is_procedural = dir.join("procedural.json").exists();
                let variants: Vec<(PathBuf, u64)> = match edited {
                    Some(e) if is_procedural => (0..e.per_shape)
                        .map(|k| (out.join(crate::edited::variant_id(&name, k)), crate::edited::variant_hash(hash, k)))
                        .collect(),
                    _ => Vec::new(),
                };
                let up_to_date = |dir: &Path, hash: u64| {
                    !options.force && stored_hash(&dir.join("samples.safetensors")) == Some(hash)
                };
                let original_cached = up_to_date(&target, hash);
                if original_cached && variants.iter().all(|(d, h)| up_to_date(d, *h)) {
                    outcome.cached = 1;
                    return Ok(outcome);
                }
                let shape = read_shape(dir)?;
                let original = if original_cached {
                    outcome.cached = 1;
                    load(&target)?
                } else {
                    let p = prepare_shape(&shape, options)?;
                    save(&p, &target, hash)?;
                    outcome.prepared = Some(shape.id.clone());
                    p
                };
                if let Some(e) = edited {
                    for (k, (vdir, vhash)) in variants.iter().enumerate() {
                        if up_to_date(vdir, *vhash) {
                            continue;
                        }
                        let seed = crate::edited::variant_seed(options.seed, &original.id, k);
                        let Some(config) = (e.sample)(&original, seed) else { continue };
                        let v = crate::edited::prepare_edited(&shape, &original, &config.cuboids, k, options)?;
                        save(&v, vdir, *vhash)?;
                        write_atomic(&vdir.join("edit.toml"), config.description.as_bytes())?;
                        outcome.edited += 1;
                    }
                }
                Ok(outcome)
            })();
            tick();
            r.map_err(|e| Skipped { shape: name, reason: e.to_string() })
        })
        .collect();
    let mut summary = Summary::default();
    for r in results {
        match r {
            Ok(o) => {
                summary.prepared.extend(o.prepared);
                summary.cached += o.cached;
                summary.edited += o.edited;
            }
            Err(s) => summary.skipped.push(s),
        }
    }
    summary.seconds = start.elapsed().as_secs_f64();
    write_atomic(&out.join("summary.json"), &serde_json::to_vec_pretty(&summary).unwrap())?;
    Ok(summary)
}

/// Edited configurations to prepare beside each procedural shape:
/// `per_shape` of them, each drawn by `sample` from the prepared original
/// and a seed.
pub struct EditedVariants<'a> {
    pub per_shape: usize,
    pub sample: &'a crate::edited::EditSampler,
}
