//! The geometry crate's one error type.

/// Errors of the geometry crate. Each names what failed and, where there is
/// one, the file.
#[derive(Debug, thiserror::Error)]
pub enum GeometryError {
    #[error("{path}: {message}")]
    Format { path: String, message: String },
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{0}")]
    Degenerate(String),
}

pub type Result<T> = std::result::Result<T, GeometryError>;
