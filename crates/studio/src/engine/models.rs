//! Which generalizable model each shape is edited with, and the models a
//! thread has loaded (the engine and the overfitter each hold their own:
//! libtorch tensors cannot cross threads).

use neuform_model::checkpoint::{is_model, load_model, LoadedModel};
use neuform_model::ModelError;
use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// Which generalizable model a shape is edited with.
#[derive(Clone, Debug)]
pub enum Models {
    /// One model for every shape (`neuform studio --model`).
    One(PathBuf),
    /// `folder/<category>` for a shape of that category where it holds a
    /// model, else `folder/<fallback>` (the shipped models: a lamp gets
    /// the lamp model, a category without one the chair model). A chair
    /// model scores IoU 0.34 on held-out lamps where the lamp model scored
    /// 0.77 after its first stage, 0.83 now (`models/lamp/TRAINING.md`):
    /// one model for all would not do.
    PerCategory { folder: PathBuf, fallback: String },
}

impl Models {
    /// The model folder for a shape of `category`.
    pub fn dir_for(&self, category: &str) -> PathBuf {
        match self {
            Models::One(dir) => dir.clone(),
            Models::PerCategory { folder, fallback } => {
                // The category comes from the shape's own meta.json: only a
                // plain name may pick a folder (no `..`, no separators).
                let plain =
                    !category.is_empty() && category.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-');
                let own = folder.join(category);
                if plain && is_model(&own) {
                    own
                } else {
                    folder.join(fallback)
                }
            }
        }
    }

    /// The model used where no category has its own; it must exist.
    pub fn fallback(&self) -> PathBuf {
        match self {
            Models::One(dir) => dir.clone(),
            Models::PerCategory { folder, fallback } => folder.join(fallback),
        }
    }

    /// For the page and the log.
    pub fn describe(&self) -> String {
        match self {
            Models::One(dir) => dir.display().to_string(),
            Models::PerCategory { folder, fallback } => {
                format!("{}/<category> per shape ({fallback} where a category has none)", folder.display())
            }
        }
    }
}

/// The models one thread has loaded, by folder, each loaded on first use.
#[derive(Default)]
pub struct LoadedModels(HashMap<PathBuf, LoadedModel>);

impl LoadedModels {
    /// The model in `dir`, loaded now if it is not yet.
    pub fn get(&mut self, dir: &Path) -> Result<&LoadedModel, ModelError> {
        if !self.0.contains_key(dir) {
            let model = load_model(dir, tch::Device::Cpu)?;
            tracing::info!("loaded the generalizable model {}", dir.display());
            self.0.insert(dir.to_path_buf(), model);
        }
        Ok(&self.0[dir])
    }

    /// A model [`get`](Self::get) has loaded.
    pub fn loaded(&self, dir: &Path) -> &LoadedModel {
        &self.0[dir]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_category_gets_its_own_model_else_the_fallback() {
        let tmp = tempfile::tempdir().unwrap();
        for category in ["chair", "lamp"] {
            std::fs::create_dir_all(tmp.path().join(category)).unwrap();
            std::fs::write(tmp.path().join(category).join("model.safetensors"), b"").unwrap();
        }
        // A folder without weights is not a model.
        std::fs::create_dir_all(tmp.path().join("table")).unwrap();
        let models = Models::PerCategory { folder: tmp.path().to_path_buf(), fallback: "chair".into() };
        assert_eq!(models.dir_for("lamp"), tmp.path().join("lamp"));
        assert_eq!(models.dir_for("table"), tmp.path().join("chair"));
        assert_eq!(models.dir_for("storage"), tmp.path().join("chair"));
        assert_eq!(models.dir_for("../lamp"), tmp.path().join("chair"));
        assert_eq!(models.dir_for(""), tmp.path().join("chair"));
        assert_eq!(models.fallback(), tmp.path().join("chair"));
        let one = Models::One(tmp.path().join("lamp"));
        assert_eq!(one.dir_for("chair"), tmp.path().join("lamp"));
    }
}
