//! An edit file: its edits (translate, scale, rotate about a pivot),
//! reading and writing it, and applying it to a part set.

use super::error::EditError;
use super::parts::{mirror_partner, own_sources, resolve_in, PartRef, PartSource};
use glam::{DAffine3, DMat3, DVec3};
use neuform_geometry::Cuboid;
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(untagged)]
pub enum Pivot {
    Named(String),
    Point([f64; 3]),
}

impl Default for Pivot {
    fn default() -> Self {
        Pivot::Named("center".into())
    }
}

#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Rotation {
    pub axis: [f64; 3],
    pub degrees: f64,
}

/// One edit of one or more parts.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Edit {
    pub parts: Vec<PartRef>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub translate: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scale: Option<[f64; 3]>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rotate: Option<Rotation>,
    #[serde(default)]
    pub pivot: Pivot,
    #[serde(default)]
    pub symmetric: bool,
}

/// An edit file: a list of edits.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EditFile {
    #[serde(default, rename = "edit")]
    pub edits: Vec<Edit>,
}

impl EditFile {
    /// Reads a `.toml` or `.json` edit file.
    pub fn read(path: &Path) -> Result<Self, EditError> {
        read_toml_or_json(path, "edit file")
    }

    pub fn to_toml(&self) -> String {
        toml::to_string_pretty(self).expect("edits serialise")
    }

    /// Applies the edits to `cuboids` (named `names`), checking everything
    /// first: a missing part, a scale of zero or less, a NaN or a zero
    /// rotation axis is an error before any work.
    pub fn apply(&self, cuboids: &[Cuboid], names: &[String]) -> Result<EditedParts, EditError> {
        self.apply_in(cuboids, names, &own_sources(cuboids.len()))
    }

    /// [`EditFile::apply`] to a composed part set whose parts come from `sources`.
    pub fn apply_in(
        &self,
        cuboids: &[Cuboid],
        names: &[String],
        sources: &[PartSource],
    ) -> Result<EditedParts, EditError> {
        let mut current = cuboids.to_vec();
        for (k, e) in self.edits.iter().enumerate() {
            let invalid = |m: EditError| EditError::Invalid(format!("edit {}: {m}", k + 1));
            e.validate().map_err(invalid)?;
            let mut selected = resolve_in(&e.parts, names, sources).map_err(invalid)?;
            let mut mirrored = Vec::new();
            if e.symmetric {
                for &i in &selected {
                    let j = mirror_partner(&current, i).ok_or_else(|| {
                        invalid(EditError::Invalid(format!(
                            "part {i} ({}) has no mirror partner across x = 0",
                            names[i]
                        )))
                    })?;
                    if j != i && !selected.contains(&j) && !mirrored.contains(&j) {
                        mirrored.push(j);
                    }
                }
            }
            selected.sort_unstable();
            for &i in &selected {
                current[i] = e.transform(&current[i], false);
            }
            for &j in &mirrored {
                current[j] = e.transform(&current[j], true);
            }
        }
        let changed = current.iter().zip(cuboids).map(|(a, b)| !same_cuboid(a, b)).collect();
        let maps = cuboids.iter().zip(&current).map(|(a, b)| a.affine_to(b)).collect();
        Ok(EditedParts { cuboids: current, changed, maps })
    }
}

/// `path` read as JSON (a `.json` extension) or TOML (anything else) into
/// `T`; an error names the file and says it is not a valid `what`.
pub(super) fn read_toml_or_json<T: serde::de::DeserializeOwned>(path: &Path, what: &str) -> Result<T, EditError> {
    let file = |message: String| EditError::File { path: path.display().to_string(), message };
    let text = std::fs::read_to_string(path).map_err(|e| file(e.to_string()))?;
    if path.extension().is_some_and(|e| e == "json") {
        serde_json::from_str(&text).map_err(|e| file(format!("not a valid {what}: {e}")))
    } else {
        toml::from_str(&text).map_err(|e| file(format!("not a valid {what}: {e}")))
    }
}

/// The result of edits: the new cuboids, which parts changed, and the map of each part's geometry (local
/// frame to local frame), with which the exact edited ground truth of a
/// procedural shape is made.
#[derive(Clone, Debug)]
pub struct EditedParts {
    pub cuboids: Vec<Cuboid>,
    pub changed: Vec<bool>,
    pub maps: Vec<DAffine3>,
}

fn same_cuboid(a: &Cuboid, b: &Cuboid) -> bool {
    (a.center - b.center).abs().max_element() < 1e-9
        && (a.size - b.size).abs().max_element() < 1e-9
        && (a.rotation - b.rotation).abs().to_cols_array().iter().all(|v| *v < 1e-9)
}

/// `c` scaled by the world-axis factors `s` about `pivot`. A world-axis
/// scale keeps a rotated box a box only along its own axes: each local axis
/// takes the factor of the world axis it is nearest to.
pub fn scale_about(c: &Cuboid, pivot: DVec3, s: DVec3) -> Cuboid {
    let mut local = [1.0; 3];
    for (k, f) in local.iter_mut().enumerate() {
        let axis = c.rotation.col(k).abs();
        *f = if axis.x >= axis.y && axis.x >= axis.z {
            s.x
        } else if axis.y >= axis.z {
            s.y
        } else {
            s.z
        };
    }
    Cuboid { center: pivot + (c.center - pivot) * s, size: c.size * DVec3::from_array(local), rotation: c.rotation }
}

pub(super) const MIRROR: DVec3 = DVec3::new(-1.0, 1.0, 1.0);

impl Edit {
    pub(super) fn validate(&self) -> Result<(), EditError> {
        let finite = |v: &[f64]| v.iter().all(|x| x.is_finite());
        if self.translate.is_none() && self.scale.is_none() && self.rotate.is_none() {
            return Err(EditError::Invalid("nothing to do: give translate, scale or rotate".into()));
        }
        if let Some(t) = self.translate {
            if !finite(&t) {
                return Err(EditError::Invalid(format!("translate {t:?} is not finite")));
            }
        }
        if let Some(s) = self.scale {
            if !finite(&s) || s.iter().any(|&x| x <= 0.0) {
                return Err(EditError::Invalid(format!("scale {s:?} must be finite and greater than 0")));
            }
            if s.iter().any(|&x| !(1e-3..=1e3).contains(&x)) {
                return Err(EditError::Invalid(format!("scale {s:?} is absurd (allowed: 0.001 to 1000)")));
            }
        }
        if let Some(r) = &self.rotate {
            if !finite(&r.axis) || !r.degrees.is_finite() || DVec3::from_array(r.axis).length() < 1e-9 {
                return Err(EditError::Invalid(format!(
                    "rotate needs a finite, non-zero axis and finite degrees (got axis {:?}, {} degrees)",
                    r.axis, r.degrees
                )));
            }
        }
        match &self.pivot {
            Pivot::Named(n) if !["center", "top", "bottom"].contains(&n.as_str()) => {
                Err(EditError::Invalid(format!("pivot {n:?}: expected \"center\", \"top\", \"bottom\" or [x, y, z]")))
            }
            Pivot::Point(p) if !finite(p) => Err(EditError::Invalid(format!("pivot {p:?} is not finite"))),
            _ => Ok(()),
        }
    }

    fn pivot_of(&self, c: &Cuboid, mirrored: bool) -> DVec3 {
        let k = c.corners();
        let (lo, hi) = k.iter().fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), p| (lo.min(p.y), hi.max(p.y)));
        match &self.pivot {
            Pivot::Named(n) if n == "top" => DVec3::new(c.center.x, hi, c.center.z),
            Pivot::Named(n) if n == "bottom" => DVec3::new(c.center.x, lo, c.center.z),
            Pivot::Point(p) if mirrored => DVec3::from_array(*p) * MIRROR,
            Pivot::Point(p) => DVec3::from_array(*p),
            _ => c.center,
        }
    }

    /// The edited cuboid; `mirrored` applies the mirror image of the edit.
    fn transform(&self, c: &Cuboid, mirrored: bool) -> Cuboid {
        let pivot = self.pivot_of(c, mirrored);
        let mut out = *c;
        if let Some(s) = self.scale {
            out = scale_about(&out, pivot, DVec3::from_array(s));
        }
        if let Some(r) = &self.rotate {
            let mut axis = DVec3::from_array(r.axis).normalize();
            let mut angle = r.degrees.to_radians();
            if mirrored {
                // Reflection conjugates a rotation into the mirrored axis, reversed.
                axis *= MIRROR;
                angle = -angle;
            }
            let rot = DMat3::from_axis_angle(axis, angle);
            out = Cuboid { center: pivot + rot * (out.center - pivot), size: out.size, rotation: rot * out.rotation };
        }
        if let Some(t) = self.translate {
            let t = DVec3::from_array(t);
            out = out.translated(if mirrored { t * MIRROR } else { t });
        }
        out
    }
}
