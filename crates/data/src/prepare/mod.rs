//! Preparation of part-annotated shapes into training samples, one format
//! for PartNet and procedural shapes (supplement, "Data Preparation").
//!
//! Per shape: normalise (bounding-box centre to the origin, longest side to
//! [-1, 1]); an inside/outside oracle (the exact SDF of procedural shapes; a
//! generalized winding number of the part soups for meshes); a watertight,
//! part-labelled surface; one cuboid per part (minimum-volume OBB of the
//! part's mesh); per part, surface and volume points with SDF gradients in
//! the cuboid's local frame; and query points, uniform in [-1, 1]^3 and near
//! the surface (Gaussian offsets), with occupancy and signed distance.
//!
//! Output per shape: `<out>/<id>/samples.safetensors` (tensors plus
//! metadata, see [`PreparedShape`]) and `<out>/<id>/surface.ply` (the
//! normalised watertight surface with a `part` label per face). Writes are
//! atomic; a shape whose inputs and options are unchanged is not redone.
//!
//! The jobs, a module each: `format` (what a prepared shape holds, the
//! options, the normalised frame), `oracle` (inside/outside, distance and part
//! ownership of a normalised shape), `shape` (one shape's samples),
//! `cache` (the content hash that says a shape is up to date), `store`
//! (the safetensors file and the surface) and `driver` (every shape of a
//! folder, in parallel, skipping with reasons).

mod cache;
mod driver;
mod format;
mod oracle;
mod shape;
mod store;
#[cfg(test)]
mod tests;

pub use cache::source_hash;
pub use driver::{prepare_all, EditedVariants, Skipped, Summary};
pub use format::{
    normalisation, normaliser, PrepareOptions, PreparedShape, Queries, CUBOID_SHARE_GROWTH, DEFAULT_NEAR_PART_SHARE,
    FORMAT_VERSION, MIN_CUBOID_SIDE, OVERFITTING_NEAR_POINTS,
};
pub use shape::prepare_shape;
pub(crate) use shape::{label_queries, near_surface_points};
pub use store::{load, load_samples, save};
