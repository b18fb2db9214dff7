//! The overfitting and blending options a model folder asks for
//! (`method.toml` beside its weights).

use crate::error::MethodError;
use crate::overfit::OverfitOptions;
use crate::Policy;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The file in a model folder that holds its [`MethodDefaults`].
pub const METHOD_DEFAULTS_FILE: &str = "method.toml";

/// What NeuForm uses with a model where a command line says nothing: which
/// training points overfitting leaves out as joints, which joints the
/// blending field hands to the generalizable network, and how a scaled part's
/// overfitted side is stretched. They belong to the
/// model, not to the tool, because the categories it is trained for want
/// different ones: on chairs, overfitting the joints too and blending with
/// `carried` or `narrowed` lowers NeuForm's SDF, on tables `carried` grows flaps at a
/// widened top's corners (README, "Overfitting on every point, measured
/// again"), and kept ends bring tables' stretched legs to the truth's feet
/// but lose lamps' poles (README, "Kept ends for the table model"). A folder
/// without the file gets the paper's: joints (lambda >= 0.5) left out, every
/// joint to the generalizable network, the uniform stretch.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MethodDefaults {
    /// [`OverfitOptions::joint_threshold`]: training points whose unedited
    /// blending factor is at least this are left out: 1 leaves out only
    /// those where it is 1, inside another part's cuboid (0.6-3.5% of the
    /// training points of chairs 6000-6007); above 1, none.
    pub joint_threshold: f64,
    /// The blending field's [`Policy`].
    pub policy: Policy,
    /// [`OverfitOptions::kept_ends`]: how far in from each face of a scaled
    /// part's cuboid the overfitted side keeps the original scale (0: the
    /// paper's uniform stretch).
    pub kept_ends: f64,
    /// [`OverfitOptions::mined_points`]: query points per overfitting step
    /// drawn from the network's own mistakes away from the surface (0: the
    /// paper's sampling).
    pub mined_points: usize,
}

impl Default for MethodDefaults {
    fn default() -> Self {
        let o = OverfitOptions::default();
        Self {
            joint_threshold: o.joint_threshold,
            policy: Policy::All,
            kept_ends: o.kept_ends,
            mined_points: o.mined_points,
        }
    }
}

impl MethodDefaults {
    /// The defaults of the model folder `dir`: its `method.toml`, or the
    /// paper's where it has none. A file that cannot be read, or holds an
    /// unknown key, a joint threshold that is not above 0 or kept ends below
    /// 0, is an error naming it.
    pub fn read(dir: &Path) -> Result<Self, MethodError> {
        let path = dir.join(METHOD_DEFAULTS_FILE);
        let text = match std::fs::read_to_string(&path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Self::default()),
            Err(e) => return Err(MethodError::file(&path, e)),
        };
        let defaults: Self = toml::from_str(&text)
            .map_err(|e| MethodError::file(&path, format!("not a valid {METHOD_DEFAULTS_FILE}: {e}")))?;
        check_joint_threshold("joint_threshold =", defaults.joint_threshold)
            .map_err(|m| MethodError::file(&path, m))?;
        check_kept_ends("kept_ends =", defaults.kept_ends).map_err(|m| MethodError::file(&path, m))?;
        tracing::info!("{}: {}", path.display(), defaults.summary());
        Ok(defaults)
    }

    /// These defaults in words, as the log and the Studio's page give them.
    pub fn summary(&self) -> String {
        let left_out = if self.joint_threshold > 1.0 {
            "no point".to_string()
        } else if self.joint_threshold == 1.0 {
            "the points inside other parts (lambda 1)".to_string()
        } else {
            format!("the joint points (lambda >= {})", self.joint_threshold)
        };
        let ends = if self.kept_ends > 0.0 {
            format!("scaled parts keep their ends within {} of their faces", self.kept_ends)
        } else {
            "scaled parts stretch uniformly".to_string()
        };
        let mined = if self.mined_points > 0 {
            format!("; overfitting mines {} points a step", self.mined_points)
        } else {
            String::new()
        };
        format!("blending policy {}; overfitting leaves out {left_out}; {ends}{mined}", self.policy.name())
    }

    /// These defaults with what a command line gave in their place.
    pub fn overridden(self, given: MethodOverrides) -> Result<Self, MethodError> {
        if let Some(t) = given.joint_threshold {
            check_joint_threshold("--joint-threshold", t).map_err(MethodError::Overfit)?;
        }
        if let Some(e) = given.kept_ends {
            check_kept_ends("--kept-ends", e).map_err(MethodError::Overfit)?;
        }
        Ok(Self {
            joint_threshold: given.joint_threshold.unwrap_or(self.joint_threshold),
            policy: given.policy.unwrap_or(self.policy),
            kept_ends: given.kept_ends.unwrap_or(self.kept_ends),
            mined_points: given.mined_points.unwrap_or(self.mined_points),
        })
    }

    /// `options` overfitted and blended as these defaults say.
    pub fn applied(&self, options: OverfitOptions) -> OverfitOptions {
        OverfitOptions {
            joint_threshold: self.joint_threshold,
            kept_ends: self.kept_ends,
            mined_points: self.mined_points,
            ..options
        }
    }
}

/// What a command line gave of [`MethodDefaults`] (`None`: the model's).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct MethodOverrides {
    pub joint_threshold: Option<f64>,
    pub policy: Option<Policy>,
    pub kept_ends: Option<f64>,
    pub mined_points: Option<usize>,
}

/// Kept ends are a length of 0 or more (0: the uniform stretch).
pub(crate) fn check_kept_ends(name: &str, e: f64) -> Result<(), String> {
    if e.is_finite() && e >= 0.0 {
        Ok(())
    } else {
        Err(format!("{name} {e}: give a length of 0 or more (0: the uniform stretch)"))
    }
}

/// A joint threshold is a blending factor above 0: at 0 every point would
/// be a joint point and none left to overfit on.
fn check_joint_threshold(name: &str, t: f64) -> Result<(), String> {
    if t.is_finite() && t > 0.0 {
        Ok(())
    } else {
        Err(format!("{name} {t}: give a blending factor above 0 (1: all but the points inside another part's cuboid; above 1: every point)"))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_folder_without_the_file_gets_the_papers() {
        let tmp = tempfile::tempdir().unwrap();
        let d = MethodDefaults::read(tmp.path()).unwrap();
        assert_eq!(d, MethodDefaults { joint_threshold: 0.5, policy: Policy::All, kept_ends: 0.0, mined_points: 0 });
    }

    #[test]
    fn the_file_is_read_and_the_command_line_wins() {
        let tmp = tempfile::tempdir().unwrap();
        std::fs::write(
            tmp.path().join(METHOD_DEFAULTS_FILE),
            "joint_threshold = 1.0\npolicy = \"carried\"\nkept_ends = 0.16\nmined_points = 64\n",
        )
        .unwrap();
        let d = MethodDefaults::read(tmp.path()).unwrap();
        let file = MethodDefaults { joint_threshold: 1.0, policy: Policy::Carried, kept_ends: 0.16, mined_points: 64 };
        assert_eq!(d, file);
        let o = d.overridden(MethodOverrides { joint_threshold: Some(0.5), ..MethodOverrides::default() }).unwrap();
        assert_eq!(o, MethodDefaults { joint_threshold: 0.5, ..file });
        let o = d
            .overridden(MethodOverrides {
                policy: Some(Policy::All),
                kept_ends: Some(0.0),
                mined_points: Some(0),
                ..MethodOverrides::default()
            })
            .unwrap();
        assert_eq!(o, MethodDefaults { joint_threshold: 1.0, policy: Policy::All, kept_ends: 0.0, mined_points: 0 });
        assert!(d.overridden(MethodOverrides { joint_threshold: Some(0.0), ..MethodOverrides::default() }).is_err());
        assert!(d.overridden(MethodOverrides { kept_ends: Some(-0.1), ..MethodOverrides::default() }).is_err());
        let applied = d.applied(OverfitOptions { steps: 7, ..Default::default() });
        assert_eq!(
            (applied.steps, applied.joint_threshold, applied.kept_ends, applied.mined_points),
            (7, 1.0, 0.16, 64)
        );
        // One key alone keeps the paper's other.
        std::fs::write(tmp.path().join(METHOD_DEFAULTS_FILE), "policy = \"changed\"\n").unwrap();
        assert_eq!(MethodDefaults::read(tmp.path()).unwrap().joint_threshold, 0.5);
    }

    #[test]
    fn a_bad_file_is_an_error_naming_it() {
        let tmp = tempfile::tempdir().unwrap();
        let path = tmp.path().join(METHOD_DEFAULTS_FILE);
        for text in [
            "joint_threshold = 0.0\n",
            "policy = \"some\"\n",
            "joint_treshold = 1.0\n",
            "joint_threshold = [\n",
            "kept_ends = -0.1\n",
        ] {
            std::fs::write(&path, text).unwrap();
            let e = MethodDefaults::read(tmp.path()).unwrap_err().to_string();
            assert!(e.contains(&path.display().to_string()), "{text:?}: {e}");
        }
        let nan = "joint_threshold = nan\n";
        std::fs::write(&path, nan).unwrap();
        assert!(MethodDefaults::read(tmp.path()).is_err());
    }

    #[test]
    fn the_summary_names_what_is_left_out_and_how_parts_stretch() {
        let paper = MethodDefaults::default().summary();
        assert_eq!(
            paper,
            "blending policy all; overfitting leaves out the joint points (lambda >= 0.5); scaled parts stretch uniformly"
        );
        let chair = MethodDefaults { joint_threshold: 1.0, policy: Policy::Narrowed, kept_ends: 0.0, mined_points: 0 };
        let chair = chair.summary();
        assert!(chair.contains("narrowed") && chair.contains("points inside other parts"), "{chair}");
        assert!(!chair.contains("mines"), "{chair}");
        let none = MethodDefaults { joint_threshold: 1.5, policy: Policy::All, kept_ends: 0.16, mined_points: 256 };
        let none = none.summary();
        assert!(none.contains("leaves out no point") && none.contains("ends within 0.16"), "{none}");
        assert!(none.ends_with("mines 256 points a step"), "{none}");
    }
}
