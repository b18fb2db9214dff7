//! One part of a composition, with what the blending field needs to know
//! of it: its source, its cuboid now, which recipient part it is or stands
//! in for, and whether it changed.

use crate::edit::PartSource;
use neuform_geometry::Cuboid;

/// One part of a composition: where it comes from, where it is now, and
/// how it relates to the recipient's parts (which the blending field of
/// Eq. 6 compares it with).
#[derive(Clone, Debug, PartialEq)]
pub struct ComposedPart {
    source: PartSource,
    cuboid: Cuboid,
    name: String,
    origin: Option<usize>,
    changed: bool,
}

impl ComposedPart {
    /// `origin = Some(j)`: the part is (or, a donor's, stands in for) the
    /// recipient's part `j`; `changed`: it differs from it (edited, or a
    /// donor's). A part without origin always counts as changed.
    pub fn new(source: PartSource, cuboid: Cuboid, name: String, origin: Option<usize>, changed: bool) -> Self {
        Self { source, cuboid, name, origin, changed: changed || origin.is_none() }
    }

    /// Part `j` of the recipient as it is.
    pub(crate) fn kept(j: usize, cuboid: Cuboid, name: String) -> Self {
        Self::new(PartSource { shape: 0, part: j }, cuboid, name, Some(j), false)
    }

    /// The part at `cuboid`; `changed` as for [`ComposedPart::new`].
    pub(crate) fn moved(self, cuboid: Cuboid, changed: bool) -> Self {
        Self::new(self.source, cuboid, self.name, self.origin, changed)
    }

    pub fn source(&self) -> PartSource {
        self.source
    }
    pub fn cuboid(&self) -> &Cuboid {
        &self.cuboid
    }
    pub fn name(&self) -> &str {
        &self.name
    }
    pub fn origin(&self) -> Option<usize> {
        self.origin
    }
    pub fn changed(&self) -> bool {
        self.changed
    }
}
