//! A composition: a part set made by editing one overfitted shape or by
//! mixing parts of several (paper, "Shape editing" and "Shape Mixing"), with
//! everything needed to evaluate NeuForm on it, or either network alone.
//!
//! Each part remembers where it came from: an overfitted shape and a part
//! of it. The generalizable network sees the parts' encoder features `g_i`
//! with the new cuboids (`p^P = f^m(P)`); the overfitted side sees each
//! part's frozen latent `p_bar_i` from its own shape, and at each point the
//! overfitted network of the shape the nearest part came from.
//!
//! Modules: `spec` (a composition as written: recipient, swaps, edits),
//! `variant` (what to evaluate), `composition` (the parts, the field and
//! the blended networks).

mod composition;
mod spec;
#[cfg(test)]
mod tests;
mod variant;

pub use crate::edit::PartSource;
pub use crate::part::ComposedPart;
pub use composition::{parts_of, Composition, CompositionField, BATCH};
pub use spec::{CompositionSpec, Placement, SwapSpec};
pub use variant::Variant;
