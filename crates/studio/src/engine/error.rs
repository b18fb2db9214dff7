//! What can go wrong with an engine request, in the engine's own terms;
//! the API maps each kind to an HTTP status.

use crate::paths::PathError;

#[derive(Debug, thiserror::Error)]
pub enum EngineError {
    /// The request cannot be done as asked (a bad edit, an unknown part, a
    /// shape that does not prepare).
    #[error("{0}")]
    Invalid(String),
    /// A shape the request needs is still being overfitted (or failed to be).
    #[error("{0}")]
    NotReady(String),
    /// A newer request of the same channel replaced this one.
    #[error("a newer request of this channel replaced this one")]
    Superseded,
    #[error("{0}")]
    NotFound(String),
    /// A path that leads out of the data folder.
    #[error("{0}")]
    Forbidden(String),
    /// The engine's own failure (a write that failed, a stopped thread).
    #[error("{0}")]
    Internal(String),
}

impl From<PathError> for EngineError {
    fn from(e: PathError) -> Self {
        match e {
            PathError::Forbidden(m) => EngineError::Forbidden(m),
            PathError::NotFound(m) => EngineError::NotFound(m),
            PathError::Invalid(m) => EngineError::Invalid(m),
        }
    }
}

/// The method's refusals are the request's mistakes (an edit, a swap or a
/// shape that does not fit); its file and model failures are the engine's.
impl From<neuform_method::MethodError> for EngineError {
    fn from(e: neuform_method::MethodError) -> Self {
        use neuform_method::MethodError as M;
        match e {
            M::Composition(_) | M::Edit(_) | M::Mismatch(_) | M::Overfit(_) | M::Evaluation(_) => {
                EngineError::Invalid(e.to_string())
            }
            M::File { .. } | M::Model(_) | M::Geometry(_) => EngineError::Internal(e.to_string()),
        }
    }
}
