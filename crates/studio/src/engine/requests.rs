//! The engine's requests and answers (the API's JSON bodies are these).

use serde::{Deserialize, Serialize};

/// A composition as the page sends it: the recipient and donors are shape
/// folders relative to the data folder; the same `recipient`, `swap` and
/// `edit` entries as a mix recipe.
pub type CompositionSpec = neuform_method::CompositionSpec<String>;

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct ExtractSpec {
    pub composition: CompositionSpec,
    /// A [`neuform_method::Variant`]'s name: neuform, generalizable or overfitted (or an
    /// ablation's blending mode). Parsed by the engine, so that an unknown
    /// one is a refused request (422) like a bad edit, not a malformed body.
    pub variant: String,
    pub resolution: usize,
    /// A preview (true) is extracted without the refinement that finds parts
    /// thinner than the coarse cells (`output::extract_preview`): faster, for dragging.
    #[serde(default)]
    pub preview: bool,
    /// Requests of one channel replace each other: a newer one cancels an older one.
    #[serde(default)]
    pub channel: Option<String>,
}

#[derive(Clone, Debug, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SaveSpec {
    pub composition: CompositionSpec,
    /// As [`ExtractSpec::variant`].
    pub variant: String,
    /// The folder name under `<shape>/studio/`.
    pub name: String,
}

#[derive(Clone, Debug, Serialize)]
pub struct PartInfo {
    pub name: String,
    pub center: [f64; 3],
    pub size: [f64; 3],
    /// Column-major 3x3: the cuboid's local axes.
    pub rotation: [f64; 9],
    /// (shape folder, part index) it comes from.
    pub source: (String, usize),
    /// The same as an edit names it (`{shape, part}`, the shape by its
    /// place in the composition): it stays valid when a swap is added.
    pub from: neuform_method::PartSource,
    pub changed: bool,
    /// Its mirror-image partner across x = 0, if any.
    pub partner: Option<usize>,
}

#[derive(Clone, Debug, Serialize)]
pub struct ShapeInfo {
    pub shape: String,
    pub id: String,
    pub category: String,
    /// The generalizable model's folder (the category's own where there is one).
    pub model: String,
    /// How it is overfitted and blended: the model folder's `method.toml`
    /// with what the command line gave in its place
    /// ([`EngineOptions::method_for`](super::EngineOptions::method_for)).
    pub method: neuform_method::MethodDefaults,
    /// `method` in words ([`neuform_method::MethodDefaults::summary`]), which the page shows.
    pub method_summary: String,
    pub parts: Vec<PartInfo>,
}
