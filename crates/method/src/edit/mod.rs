//! Edits of a part set (paper, "Shape editing": modify cuboid parameters):
//! translate, scale and rotate (rotation goes beyond the paper) parts named
//! by index or PartNet name, optionally with their mirror partners, read
//! from a TOML or JSON file.
//!
//! ```toml
//! [[edit]]
//! parts = ["leg"]            # every part named "leg"; or indices: [1, 2]
//! scale = [1.0, 1.4, 1.0]    # world axes, applied along each cuboid's nearest axis
//! pivot = "top"              # "center" (default), "top", "bottom", or [x, y, z]
//!
//! [[edit]]
//! parts = [9]
//! translate = [0.0, 0.05, 0.0]
//! rotate = { axis = [1.0, 0.0, 0.0], degrees = 10.0 }
//! symmetric = true           # also edit the mirror partner (x -> -x) the mirrored way
//! ```
//!
//! Within one edit the order is scale, then rotate, then translate, about
//! each part's own pivot. Edits apply in file order.
//!
//! Modules: `parts` (which parts an edit names), `file` (edits and edit
//! files, applied to a part set), `cases` (labelled cases for evaluation),
//! `random` (the random edits of edit-supervised training).

mod cases;
mod error;
mod file;
mod parts;
mod random;
#[cfg(test)]
mod tests;

pub use cases::{EditCase, EditCases};
pub use error::EditError;
pub use file::{scale_about, Edit, EditFile, EditedParts, Pivot, Rotation};
pub use parts::{mirror_partner, resolve, resolve_in, PartRef, PartSource};
pub use random::{edited_configuration, random_edit};
