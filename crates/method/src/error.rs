//! The method crate's one error type.

use std::path::{Path, PathBuf};

/// What can go wrong in the method crate, by whose mistake: an overfitted
/// file's, a composition's (swaps and edits that do not fit the shapes), an
/// overfitting run's, an evaluation case's, or a lower crate's.
#[derive(Debug, thiserror::Error)]
pub enum MethodError {
    /// An overfitted file that cannot be read or written, or whose content
    /// is refused (another format, a NaN, inconsistent tensors).
    #[error("{}: {message}", path.display())]
    File { path: PathBuf, message: String },
    /// An overfitted network used with a model or shape it was not made
    /// from.
    #[error("{0}")]
    Mismatch(String),
    /// A composition that cannot be built (no shape, too many parts, a
    /// part source that does not exist, a part replaced twice).
    #[error("{0}")]
    Composition(String),
    /// Overfitting that cannot start (bad options, too few points outside
    /// the joints) or go on (a non-finite loss).
    #[error("{0}")]
    Overfit(String),
    /// An evaluation case whose inputs disagree.
    #[error("{0}")]
    Evaluation(String),
    #[error(transparent)]
    Edit(#[from] crate::edit::EditError),
    #[error(transparent)]
    Model(#[from] neuform_model::ModelError),
    #[error(transparent)]
    Geometry(#[from] neuform_geometry::GeometryError),
}

impl MethodError {
    /// A [`MethodError::File`] about `path`.
    pub fn file(path: &Path, message: impl std::fmt::Display) -> Self {
        MethodError::File { path: path.to_path_buf(), message: message.to_string() }
    }
}
