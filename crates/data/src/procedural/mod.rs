//! Procedural part-annotated furniture with exact ground truth.
pub mod furniture;
pub mod sdf;
pub mod shape;
pub mod structure;

pub use furniture::{generate, CATEGORIES};
pub use shape::{ProceduralPart, ProceduralShape};
