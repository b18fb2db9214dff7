//! Checkpoints: a folder with `model.safetensors` (the weights), `config.toml`
//! (every hyper-parameter), and for training `optimizer.safetensors` (Adam's
//! moments) and `state.json` (step, epoch, curve).
//!
//! A training checkpoint is one unit: `state.json` names the content hash
//! of each other file (`files`). A save writes every file in full under a
//! temporary name, sets the current files aside as `<name>.prev`, renames
//! the new ones into place, and `state.json` last. A reader takes each file
//! whose hash the state names: the file itself, or, where a save was killed
//! between its renames, the previous save's `.prev` copy; so a kill at any
//! moment leaves the last whole checkpoint readable (at most one save's
//! steps lost), and a file that matches neither is refused, never mixed in.

use crate::adam::Adam;
use crate::config::Config;
use crate::error::ModelError;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use tch::{nn, Tensor};

/// One epoch's record in the training curve.
#[derive(Clone, Debug, Serialize, Deserialize, PartialEq)]
pub struct EpochRecord {
    pub epoch: usize,
    pub step: u64,
    pub seconds: f64,
    pub train_loss: f64,
    pub validation_iou: f64,
    /// Mean IoU on the edited configurations of the validation shapes (none
    /// when the data has none).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub edited_validation_iou: Option<f64>,
    pub learning_rate: f64,
}

/// Where training stands; saved in every checkpoint.
#[derive(Clone, Debug, Default, Serialize, Deserialize, PartialEq)]
pub struct TrainState {
    /// Epochs completed.
    pub epoch: usize,
    /// Optimizer steps taken in all.
    pub step: u64,
    /// Steps taken within the current epoch.
    pub step_in_epoch: usize,
    /// Sum of the current epoch's losses so far (for its mean).
    pub epoch_loss_sum: f64,
    pub seconds: f64,
    pub curve: Vec<EpochRecord>,
    /// The checkpoint whose weights this run started from (`Start::Init`),
    /// with their content hash.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub initialised_from: Option<String>,
}

pub struct Checkpoint {
    pub dir: PathBuf,
    pub config: Config,
    /// File name → content hash, from `state.json` (empty for a model
    /// without training state, or one saved before hashes were written).
    files: std::collections::HashMap<String, String>,
}

/// The file a checkpoint file is set aside as during a save.
fn prev_path(path: &Path) -> PathBuf {
    let mut name = path.file_name().unwrap_or_default().to_os_string();
    name.push(".prev");
    path.with_file_name(name)
}

fn file_hash(bytes: &[u8]) -> String {
    format!("{:016x}", neuform_geometry::fnv1a(bytes))
}

/// The content hashes `state.json` names (none without one).
fn state_files(dir: &Path) -> Result<std::collections::HashMap<String, String>, ModelError> {
    let spath = dir.join("state.json");
    let mut files = std::collections::HashMap::new();
    if spath.exists() {
        let bytes = std::fs::read(&spath).map_err(|e| ModelError::file(&spath, e))?;
        let value: serde_json::Value = serde_json::from_slice(&bytes).map_err(|e| ModelError::file(&spath, e))?;
        if let Some(map) = value.get("files").and_then(|f| f.as_object()) {
            for (name, hash) in map {
                let hash = hash
                    .as_str()
                    .ok_or_else(|| ModelError::file(&spath, format!("the hash of {name} is not a string")))?;
                files.insert(name.clone(), hash.to_string());
            }
        }
    }
    Ok(files)
}

/// See [`Checkpoint::file`].
fn checked_file(
    dir: &Path,
    files: &std::collections::HashMap<String, String>,
    name: &str,
) -> Result<PathBuf, ModelError> {
    let path = dir.join(name);
    let Some(want) = files.get(name) else {
        return Ok(path);
    };
    for candidate in [path.clone(), prev_path(&path)] {
        if std::fs::read(&candidate).is_ok_and(|bytes| file_hash(&bytes) == *want) {
            if candidate != path {
                tracing::warn!("{}: an interrupted save; reading the last whole one", path.display());
            }
            return Ok(candidate);
        }
    }
    Err(ModelError::file(
        &path,
        "is not the file state.json names, nor is the previous save's copy: the checkpoint is mixed from two saves \
         and cannot be resumed or loaded",
    ))
}

/// Writes `tensors` as safetensors at `path`, atomically.
fn write_tensors(path: &Path, tensors: &[(String, Tensor)]) -> Result<(), ModelError> {
    let tmp = path.with_extension("tmp.safetensors");
    Tensor::write_safetensors(tensors, &tmp).map_err(|e| ModelError::file(path, e))?;
    std::fs::rename(&tmp, path).map_err(|e| ModelError::file(path, e))
}

pub fn save(dir: &Path, config: &Config, vs: &nn::VarStore, adam: &Adam, state: &TrainState) -> Result<(), ModelError> {
    std::fs::create_dir_all(dir).map_err(|e| ModelError::file(dir, e))?;
    let mut moments: Vec<(String, Tensor)> = Vec::new();
    for (i, n) in adam.names.iter().enumerate() {
        moments.push((format!("m.{n}"), adam.m[i].shallow_clone()));
        moments.push((format!("v.{n}"), adam.v[i].shallow_clone()));
    }
    let staged = [
        stage_bytes(&dir.join("config.toml"), config.to_toml().as_bytes())?,
        stage_tensors(&dir.join("optimizer.safetensors"), &moments)?,
        stage_tensors(&dir.join("model.safetensors"), &sorted_variables(vs))?,
    ];
    let mut files = serde_json::Map::new();
    for (tmp, target) in &staged {
        let bytes = std::fs::read(tmp).map_err(|e| ModelError::file(tmp, e))?;
        let name = target.file_name().unwrap_or_default().to_string_lossy().into_owned();
        files.insert(name, file_hash(&bytes).into());
    }
    let mut s = serde_json::to_value(state).unwrap();
    s["adam_step"] = adam.step.into();
    s["files"] = files.into();
    let state_file = stage_bytes(&dir.join("state.json"), &serde_json::to_vec_pretty(&s).unwrap())?;
    // The files the current state names stay readable as `.prev` until the
    // new state names the new ones. After an interrupted save the `.prev`
    // copy may be the named one: it stays, and the unnamed file is replaced.
    let named = state_files(dir)?;
    for (_, target) in &staged {
        let name = target.file_name().unwrap_or_default().to_string_lossy().into_owned();
        let current_is_named = match named.get(&name) {
            Some(want) => std::fs::read(target).is_ok_and(|b| file_hash(&b) == *want),
            None => target.exists(),
        };
        if current_is_named {
            std::fs::rename(target, prev_path(target)).map_err(|e| ModelError::file(target, e))?;
        }
    }
    for (tmp, target) in staged.iter().chain([&state_file]) {
        std::fs::rename(tmp, target).map_err(|e| ModelError::file(target, e))?;
    }
    Ok(())
}

fn sorted_variables(vs: &nn::VarStore) -> Vec<(String, Tensor)> {
    let mut named: Vec<(String, Tensor)> = vs.variables().into_iter().collect();
    named.sort_by(|a, b| a.0.cmp(&b.0));
    named
}

fn stage_tensors(path: &Path, tensors: &[(String, Tensor)]) -> Result<(PathBuf, PathBuf), ModelError> {
    let tmp = path.with_extension("tmp.safetensors");
    Tensor::write_safetensors(tensors, &tmp).map_err(|e| ModelError::file(path, e))?;
    Ok((tmp, path.to_path_buf()))
}

fn stage_bytes(path: &Path, bytes: &[u8]) -> Result<(PathBuf, PathBuf), ModelError> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, bytes).map_err(|e| ModelError::file(path, e))?;
    Ok((tmp, path.to_path_buf()))
}

/// Writes `model.safetensors` and `config.toml` (a model without training
/// state, such as the shipped one), atomically each.
pub fn save_model(dir: &Path, config: &Config, vs: &nn::VarStore) -> Result<(), ModelError> {
    std::fs::create_dir_all(dir).map_err(|e| ModelError::file(dir, e))?;
    neuform_geometry::write_atomic(&dir.join("config.toml"), config.to_toml().as_bytes())?;
    write_tensors(&dir.join("model.safetensors"), &sorted_variables(vs))
}

impl Checkpoint {
    /// Opens a checkpoint folder, reading and checking its config.
    pub fn open(dir: &Path) -> Result<Self, ModelError> {
        let files = state_files(dir)?;
        let path = checked_file(dir, &files, "config.toml")?;
        let text = std::fs::read_to_string(&path).map_err(|e| ModelError::file(&path, e))?;
        let config = Config::from_toml(&text).map_err(|e| ModelError::file(&path, e))?;
        Ok(Self { dir: dir.to_path_buf(), config, files })
    }

    /// The path to read the checkpoint's file `name` from: the file itself,
    /// or, where a save was interrupted between its renames, the previous
    /// save's copy that `state.json` still names (see the module's text).
    pub fn file(&self, name: &str) -> Result<PathBuf, ModelError> {
        checked_file(&self.dir, &self.files, name)
    }

    /// Loads the weights into `vs`, refusing a file from another config (a
    /// missing, extra or differently shaped tensor), a corrupt one, or one
    /// holding a NaN or an infinity (a diverged run's weights give an empty
    /// or garbage mesh without a word).
    pub fn load_weights(&self, vs: &mut nn::VarStore) -> Result<(), ModelError> {
        let path = self.file("model.safetensors")?;
        let tensors = Tensor::read_safetensors(&path)
            .map_err(|e| ModelError::file(&path, format!("not a readable weights file: {e}")))?;
        let mut vars = vs.variables();
        if tensors.len() != vars.len() {
            return Err(ModelError::file(
                &path,
                format!(
                    "{} tensors, but the config's network has {}: a checkpoint from another config?",
                    tensors.len(),
                    vars.len()
                ),
            ));
        }
        tch::no_grad(|| {
            for (name, t) in &tensors {
                let v = vars.get_mut(name).ok_or_else(|| {
                    ModelError::file(&path, format!("unknown tensor {name}: a checkpoint from another config?"))
                })?;
                if v.size() != t.size() {
                    return Err(ModelError::file(
                        &path,
                        format!("{name} has shape {:?}, the config wants {:?}", t.size(), v.size()),
                    ));
                }
                if !bool::try_from(t.isfinite().all()).unwrap_or(false) {
                    return Err(ModelError::file(
                        &path,
                        format!("{name} holds a NaN or an infinity: the weights are damaged"),
                    ));
                }
                v.copy_(t);
            }
            Ok(())
        })
    }

    /// Loads Adam's moments and the training state.
    pub fn load_training(&self, adam: &mut Adam) -> Result<TrainState, ModelError> {
        let path = self.file("optimizer.safetensors")?;
        let tensors: std::collections::HashMap<String, Tensor> =
            Tensor::read_safetensors(&path).map_err(|e| ModelError::file(&path, e))?.into_iter().collect();
        for (i, n) in adam.names.iter().enumerate() {
            let m =
                tensors.get(&format!("m.{n}")).ok_or_else(|| ModelError::file(&path, format!("no moment for {n}")))?;
            let v =
                tensors.get(&format!("v.{n}")).ok_or_else(|| ModelError::file(&path, format!("no moment for {n}")))?;
            adam.m[i] = m.to(adam.m[i].device());
            adam.v[i] = v.to(adam.v[i].device());
        }
        let spath = self.dir.join("state.json");
        let bytes = std::fs::read(&spath).map_err(|e| ModelError::file(&spath, e))?;
        let value: serde_json::Value = serde_json::from_slice(&bytes).map_err(|e| ModelError::file(&spath, e))?;
        adam.step = value["adam_step"].as_i64().ok_or_else(|| ModelError::file(&spath, "no adam_step"))?;
        serde_json::from_value(value).map_err(|e| ModelError::file(&spath, e))
    }
}

/// A trained network with its weights, ready for inference.
pub struct LoadedModel {
    pub vs: nn::VarStore,
    pub net: crate::NeuFormNet,
    pub config: Config,
    pub dir: PathBuf,
    /// [`content_hash`] of the weights: overfitted files name their model by it.
    pub hash: String,
}

/// Whether `dir` holds a model's weights (what [`load_model`] reads first).
pub fn is_model(dir: &Path) -> bool {
    dir.join("model.safetensors").is_file()
}

/// Loads a model folder (`model.safetensors` + `config.toml`) onto `device`.
pub fn load_model(dir: &Path, device: tch::Device) -> Result<LoadedModel, ModelError> {
    let ck = Checkpoint::open(dir)?;
    let mut vs = nn::VarStore::new(device);
    let net = crate::NeuFormNet::new(&vs.root(), &ck.config.model);
    ck.load_weights(&mut vs)?;
    let hash = content_hash(&vs, &ck.config.model);
    Ok(LoadedModel { vs, net, config: ck.config, dir: dir.to_path_buf(), hash })
}

/// A hash of the network: its weights themselves (names, shapes and
/// values, in name order, independent of how the file was written) and its
/// config (the same weights under another `heads` or `rho` are another
/// network, whose overfitted files must not be taken for this one's):
/// FNV-1a 64, as hex.
pub fn content_hash(vs: &nn::VarStore, config: &crate::config::ModelConfig) -> String {
    let mut acc =
        neuform_geometry::fnv1a(toml::to_string(config).expect("plain values").as_bytes()).to_le_bytes().to_vec();
    for (name, t) in sorted_variables(vs) {
        let t = t.to(tch::Device::Cpu).to_kind(tch::Kind::Float).contiguous();
        let values: Vec<f32> = Vec::try_from(t.flatten(0, -1)).expect("a float tensor");
        let mut bytes = name.into_bytes();
        bytes.extend(t.size().iter().flat_map(|d| d.to_le_bytes()));
        bytes.extend(values.iter().flat_map(|v| v.to_le_bytes()));
        acc.extend_from_slice(&neuform_geometry::fnv1a(&bytes).to_le_bytes());
    }
    format!("{:016x}", neuform_geometry::fnv1a(&acc))
}
