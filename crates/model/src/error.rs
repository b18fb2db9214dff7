//! The model crate's one error type.

use std::path::{Path, PathBuf};

/// What can go wrong in the model crate. Each variant says whose mistake it
/// is: a file's (read, written or refused), a config's, the training run's,
/// or the caller's arguments.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    /// A checkpoint, model or dataset file or folder that cannot be read or
    /// written, or whose content is refused (another config's tensors, a
    /// NaN, a mixed save).
    #[error("{}: {message}", path.display())]
    File { path: PathBuf, message: String },
    /// A config that describes no usable network or run.
    #[error("{0}")]
    Config(String),
    /// Training that cannot start (too few shapes) or go on (a non-finite
    /// loss).
    #[error("{0}")]
    Training(String),
    /// Arguments that do not fit together.
    #[error("{0}")]
    Invalid(String),
    #[error(transparent)]
    Geometry(#[from] neuform_geometry::GeometryError),
    #[error(transparent)]
    Data(#[from] neuform_data::DataError),
}

impl ModelError {
    /// A [`ModelError::File`] about `path`.
    pub fn file(path: &Path, message: impl std::fmt::Display) -> Self {
        ModelError::File { path: path.to_path_buf(), message: message.to_string() }
    }
}
