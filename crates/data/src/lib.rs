//! Part-annotated shapes for neuform: read PartNet, generate procedural
//! furniture, and prepare both into one training-sample format.

pub mod edited;
pub mod import;
pub mod partnet;
pub mod procedural;

/// Errors of the data crate; each names the shape it concerns.
#[derive(Debug, thiserror::Error)]
pub enum DataError {
    #[error("shape {shape}: {message}")]
    Shape { shape: String, message: String },
    #[error("unknown category {0:?} (expected one of {known})", known = procedural::CATEGORIES.join(", "))]
    UnknownCategory(String),
    #[error(transparent)]
    Geometry(#[from] neuform_geometry::GeometryError),
    #[error("{0}")]
    Other(String),
}

impl DataError {
    pub fn shape(shape: &str, message: impl Into<String>) -> Self {
        DataError::Shape { shape: shape.to_string(), message: message.into() }
    }
}
pub mod prepare;
pub mod shapeassembly;
pub mod synth;
