//! The engine's settings, which its overfitter thread shares.

use super::models::Models;
use neuform_method::{MethodDefaults, MethodError, MethodOverrides, OverfitOptions, Policy};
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
    /// `method.toml` ([`MethodDefaults`]), which alone gives the kept ends.
    pub fn method_for(&self, dir: &Path) -> Result<(OverfitOptions, Policy), MethodError> {
        let overrides = MethodOverrides {
            joint_threshold: self.joint_threshold,
            policy: self.policy,
            ..MethodOverrides::default()
        };
        let d = MethodDefaults::read(dir)?.overridden(overrides)?;
        Ok((d.applied(self.overfit.clone()), d.policy))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_command_line_goes_over_the_model_folders_method_toml() {
        let tmp = tempfile::tempdir().unwrap();
        std::fs::write(
            tmp.path().join("method.toml"),
            "joint_threshold = 1.0\npolicy = \"carried\"\nkept_ends = 0.16\n",
        )
        .unwrap();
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
        assert_eq!(
            (overfit.joint_threshold, overfit.steps, overfit.kept_ends, policy),
            (1.0, 7, 0.16, Policy::Carried)
        );
        options.joint_threshold = Some(0.5);
        options.policy = Some(Policy::Changed);
        let (overfit, policy) = options.method_for(tmp.path()).unwrap();
        assert_eq!((overfit.joint_threshold, policy), (0.5, Policy::Changed));
        // A folder without the file: the paper's.
        let bare = tempfile::tempdir().unwrap();
        options.joint_threshold = None;
        options.policy = None;
        let (overfit, policy) = options.method_for(bare.path()).unwrap();
        assert_eq!((overfit.joint_threshold, overfit.kept_ends, policy), (0.5, 0.0, Policy::All));
    }
}
