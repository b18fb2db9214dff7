//! The engine's settings, which its overfitter thread shares.

use super::models::Models;
use neuform_method::{MethodDefaults, MethodError, OverfitOptions, Policy};
use std::path::Path;

/// Settings shared by the engine and the overfitter.
#[derive(Clone)]
pub struct EngineOptions {
    pub models: Models,
    /// Overfitting's options but the joint threshold, which comes from
    /// [`method_for`](Self::method_for).
    pub overfit: OverfitOptions,
    pub max_resolution: usize,
    pub save_resolution: usize,
    /// libtorch threads for extraction while nothing is being overfitted.
    pub threads: usize,
    /// The joint threshold and the blending field's policy the command line
    /// gave for every shape; where it gave none, each model folder's own.
    pub joint_threshold: Option<f64>,
    pub policy: Option<Policy>,
}

impl EngineOptions {
    /// How shapes edited with the model in `dir` are overfitted and blended:
    /// the command line's joint threshold and policy, else the folder's
    /// `method.toml` ([`MethodDefaults`]).
    pub fn method_for(&self, dir: &Path) -> Result<(OverfitOptions, Policy), MethodError> {
        let d = MethodDefaults::read(dir)?.overridden(self.joint_threshold, self.policy)?;
        Ok((OverfitOptions { joint_threshold: d.joint_threshold, ..self.overfit.clone() }, d.policy))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_line_goes_over_the_model_folders_method_toml() {
        let tmp = tempfile::tempdir().unwrap();
        std::fs::write(tmp.path().join("method.toml"), "joint_threshold = 1.0\npolicy = \"carried\"\n").unwrap();
        let mut options = EngineOptions {
            models: Models::One(tmp.path().to_path_buf()),
            overfit: OverfitOptions { steps: 7, ..Default::default() },
            max_resolution: 64,
            save_resolution: 32,
            threads: 1,
            joint_threshold: None,
            policy: None,
        };
        let (overfit, policy) = options.method_for(tmp.path()).unwrap();
        assert_eq!((overfit.joint_threshold, overfit.steps, policy), (1.0, 7, Policy::Carried));
        options.joint_threshold = Some(0.5);
        options.policy = Some(Policy::Changed);
        let (overfit, policy) = options.method_for(tmp.path()).unwrap();
        assert_eq!((overfit.joint_threshold, policy), (0.5, Policy::Changed));
        // A folder without the file: the paper's.
        let bare = tempfile::tempdir().unwrap();
        options.joint_threshold = None;
        options.policy = None;
        let (overfit, policy) = options.method_for(bare.path()).unwrap();
        assert_eq!((overfit.joint_threshold, policy), (0.5, Policy::All));
    }
}
