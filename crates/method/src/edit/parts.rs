//! Which parts an edit names: by index, by PartNet name, or by source in a
//! composition; and the mirror partners of symmetric edits.

use super::error::EditError;
use glam::DVec3;
use neuform_geometry::Cuboid;
use serde::{Deserialize, Serialize};

/// A part named by its index in the part set, by its PartNet name (all
/// parts of that name), or by where it comes from (`{ shape = 1, part = 3
/// }`: in a mix, the first swap's donor's part 3), which stays the same
/// part when later swaps change the mixed shape's order.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum PartRef {
    Index(usize),
    Name(String),
    Source(PartSource),
}

/// Where a composed part comes from: `shape` is the overfitted shape's
/// place in the composition (0 the recipient or edited shape, `k` the
/// donor of the `k`-th swap), `part` its part index there.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PartSource {
    pub shape: usize,
    pub part: usize,
}

/// The sources of a plain shape's parts: its own, in order.
pub(super) fn own_sources(n: usize) -> Vec<PartSource> {
    (0..n).map(|part| PartSource { shape: 0, part }).collect()
}

/// The parts `refs` name; an error for an index out of range or a name no part has.
pub fn resolve(refs: &[PartRef], names: &[String]) -> Result<Vec<usize>, EditError> {
    resolve_in(refs, names, &own_sources(names.len()))
}

/// [`resolve`] in a composed part set whose parts come from `sources`.
pub fn resolve_in(refs: &[PartRef], names: &[String], sources: &[PartSource]) -> Result<Vec<usize>, EditError> {
    if refs.is_empty() {
        return Err(EditError::Invalid("no parts named".into()));
    }
    let mut out = Vec::new();
    for r in refs {
        match r {
            PartRef::Index(i) if *i < names.len() => out.push(*i),
            PartRef::Index(i) => {
                return Err(EditError::Invalid(format!(
                    "part {i} does not exist (the shape has {} parts: 0 to {})",
                    names.len(),
                    names.len().saturating_sub(1)
                )))
            }
            PartRef::Source(source) => match sources.iter().position(|s| s == source) {
                Some(i) => out.push(i),
                None => {
                    return Err(EditError::Invalid(format!(
                        "no part comes from part {} of shape {} (the composition's shapes: 0 the recipient, \
                         k the k-th swap's donor; a replaced part is gone)",
                        source.part, source.shape
                    )))
                }
            },
            PartRef::Name(n) => {
                let found: Vec<usize> = names.iter().enumerate().filter(|(_, m)| *m == n).map(|(i, _)| i).collect();
                if found.is_empty() {
                    let mut known: Vec<&String> = names.iter().collect();
                    known.sort();
                    known.dedup();
                    return Err(EditError::Invalid(format!(
                        "no part is named {n:?} (the shape's parts: {})",
                        known.iter().map(|s| s.as_str()).collect::<Vec<_>>().join(", ")
                    )));
                }
                out.extend(found);
            }
        }
    }
    out.sort_unstable();
    out.dedup();
    Ok(out)
}

/// The part whose cuboid is the mirror image (x -> -x) of part `i`'s: the
/// nearest mirrored centre with a similar size, or `i` itself when it
/// straddles the plane.
pub fn mirror_partner(cuboids: &[Cuboid], i: usize) -> Option<usize> {
    let c = &cuboids[i];
    let m = DVec3::new(-c.center.x, c.center.y, c.center.z);
    let scale = c.size.max_element().max(1e-6);
    let sorted = |s: DVec3| {
        let mut v = s.to_array();
        v.sort_by(f64::total_cmp);
        DVec3::from_array(v)
    };
    cuboids
        .iter()
        .enumerate()
        .map(|(j, d)| {
            (j, (d.center - m).length() / scale + (sorted(d.size) - sorted(c.size)).abs().max_element() / scale)
        })
        .filter(|&(_, cost)| cost < 0.25)
        .min_by(|a, b| a.1.total_cmp(&b.1))
        .map(|(j, _)| j)
}
