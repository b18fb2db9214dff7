//! The engine's settings, which its overfitter thread shares.

use super::models::Models;
use neuform_method::{MethodDefaults, MethodError, MethodOverrides, OverfitOptions};
use std::path::Path;

/// Settings shared by the engine and the overfitter.
#[derive(Clone)]
pub struct EngineOptions {
    pub models: Models,
    /// Overfitting's options but the joint threshold and the kept ends,
    /// which come from [`method_for`](Self::method_for).
    pub overfit: OverfitOptions,
    pub max_resolution: usize,
    pub save_resolution: usize,
    /// libtorch threads for extraction while nothing is being overfitted.
    pub threads: usize,
    /// The joint threshold, the blending field's policy and the kept ends
    /// the command line gave for every shape; where it gave none, each
    /// model folder's own.
    pub method: MethodOverrides,
}

impl EngineOptions {
    /// How shapes edited with the model in `dir` are overfitted and blended:
    /// what the command line gave, else the folder's `method.toml`
    /// ([`MethodDefaults`]): the overfitting options with them applied, and
    /// the options themselves (the blending field's policy among them).
    pub fn method_for(&self, dir: &Path) -> Result<(OverfitOptions, MethodDefaults), MethodError> {
        let d = MethodDefaults::read(dir)?.overridden(self.method)?;
        Ok((d.applied(self.overfit.clone()), d))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use neuform_method::Policy;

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
            method: MethodOverrides::default(),
        };
        let (overfit, MethodDefaults { policy, .. }) = options.method_for(tmp.path()).unwrap();
        assert_eq!(
            (overfit.joint_threshold, overfit.steps, overfit.kept_ends, policy),
            (1.0, 7, 0.16, Policy::Carried)
        );
        options.method = MethodOverrides {
            joint_threshold: Some(0.5),
            policy: Some(Policy::Changed),
            kept_ends: Some(0.0),
            mined_points: None,
        };
        let (overfit, MethodDefaults { policy, .. }) = options.method_for(tmp.path()).unwrap();
        assert_eq!((overfit.joint_threshold, overfit.kept_ends, policy), (0.5, 0.0, Policy::Changed));
        // A bad value given is refused by name.
        options.method.kept_ends = Some(-0.1);
        let e = options.method_for(tmp.path()).unwrap_err().to_string();
        assert!(e.contains("--kept-ends -0.1"), "{e}");
        // A folder without the file: the paper's.
        let bare = tempfile::tempdir().unwrap();
        options.method = MethodOverrides::default();
        let (overfit, MethodDefaults { policy, .. }) = options.method_for(bare.path()).unwrap();
        assert_eq!((overfit.joint_threshold, overfit.kept_ends, policy), (0.5, 0.0, Policy::All));
    }
}
