//! A composition as a user writes it (a mix recipe, the Studio's
//! document): its recipient, swaps and edits, with shapes named any way.

use crate::edit::{Edit, EditFile, PartRef};
use serde::{Deserialize, Serialize};

/// How a donor's parts are put in place of the recipient's.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, Default, clap::ValueEnum)]
#[serde(rename_all = "lowercase")]
pub enum Placement {
    /// Moved and scaled so that their bounding box is that of the parts they replace.
    #[default]
    Fit,
    /// Where they were in the donor shape.
    Donor,
}

/// A composition as a user writes it: a recipient, parts swapped in from
/// donors (paper, "Shape Mixing"), then edits of the result (Eq. 5's
/// cuboid transformations; part indices are the mixed shape's: the
/// recipient's kept parts in order, then each swap's parts). `S` names a
/// shape: an overfitted file for `neuform mix`, a shape folder for the
/// Studio, the loaded [`Overfitted`](crate::Overfitted) for [`Composition::from_spec`](super::Composition::from_spec). The
/// TOML form is a mix recipe: `recipient = ...`, `[[swap]]` and `[[edit]]`
/// tables.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct CompositionSpec<S> {
    pub recipient: S,
    #[serde(default, rename = "swap", skip_serializing_if = "Vec::is_empty")]
    pub swaps: Vec<SwapSpec<S>>,
    #[serde(default, rename = "edit", skip_serializing_if = "Vec::is_empty")]
    pub edits: Vec<Edit>,
}

/// One part swap of a mix: the donor's `parts` take the place of the
/// recipient's `replace`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SwapSpec<S> {
    pub donor: S,
    /// The donor's parts (indices or names).
    pub parts: Vec<PartRef>,
    /// The recipient's parts they replace.
    pub replace: Vec<PartRef>,
    #[serde(default)]
    pub placement: Placement,
}

impl<S> CompositionSpec<S> {
    /// The recipient alone, unedited.
    pub fn of(recipient: S) -> Self {
        Self { recipient, swaps: Vec::new(), edits: Vec::new() }
    }

    /// The recipient, then each swap's donor ([`PartSource::shape`](crate::edit::PartSource::shape) indexes this).
    pub fn shapes(&self) -> impl Iterator<Item = &S> {
        std::iter::once(&self.recipient).chain(self.swaps.iter().map(|s| &s.donor))
    }

    /// The same composition with its shapes named another way (e.g. loaded).
    pub fn try_map<'s, T, E>(&'s self, mut f: impl FnMut(&'s S) -> Result<T, E>) -> Result<CompositionSpec<T>, E> {
        Ok(CompositionSpec {
            recipient: f(&self.recipient)?,
            swaps: self
                .swaps
                .iter()
                .map(|s| {
                    Ok(SwapSpec {
                        donor: f(&s.donor)?,
                        parts: s.parts.clone(),
                        replace: s.replace.clone(),
                        placement: s.placement,
                    })
                })
                .collect::<Result<_, E>>()?,
            edits: self.edits.clone(),
        })
    }

    /// The same composition with its shapes named another way.
    pub fn map<'s, T>(&'s self, mut f: impl FnMut(&'s S) -> T) -> CompositionSpec<T> {
        match self.try_map(|s| Ok::<_, std::convert::Infallible>(f(s))) {
            Ok(spec) => spec,
            Err(never) => match never {},
        }
    }

    pub fn as_ref(&self) -> CompositionSpec<&S> {
        self.map(|s| s)
    }

    pub fn edit_file(&self) -> EditFile {
        EditFile { edits: self.edits.clone() }
    }
}
