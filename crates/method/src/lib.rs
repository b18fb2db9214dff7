//! The NeuForm method on top of the networks: overfitting one shape
//! ([`mod@overfit`]), the blending field ([`blending_field`]), edits ([`edit`]),
//! compositions of edited or mixed parts evaluated blended or by either
//! network alone ([`compose`]), and the meshes and pictures of the results
//! ([`output`]).

pub mod blending_field;
pub mod compose;
pub mod defaults;
pub mod edit;
pub mod error;
pub mod evaluate;
pub mod output;
pub mod overfit;
pub mod part;

pub use blending_field::{BlendingField, Policy};
pub use compose::{ComposedPart, Composition, CompositionSpec, PartSource, Placement, SwapSpec, Variant};
pub use defaults::{MethodDefaults, MethodOverrides};
pub use edit::{EditFile, EditedParts};
pub use error::MethodError;
pub use neuform_model::blend::BlendMode;
pub use overfit::{overfit, OverfitOptions, Overfitted};
