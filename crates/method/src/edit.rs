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

use glam::{DAffine3, DMat3, DVec3};
use neuform_geometry::Cuboid;
use serde::{Deserialize, Serialize};
use std::path::Path;

#[derive(Debug, thiserror::Error)]
pub enum EditError {
    #[error("{0}")]
    Invalid(String),
    #[error("{path}: {message}")]
    File { path: String, message: String },
}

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
fn own_sources(n: usize) -> Vec<PartSource> {
    (0..n).map(|part| PartSource { shape: 0, part }).collect()
}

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
fn read_toml_or_json<T: serde::de::DeserializeOwned>(path: &Path, what: &str) -> Result<T, EditError> {
    let file = |message: String| EditError::File { path: path.display().to_string(), message };
    let text = std::fs::read_to_string(path).map_err(|e| file(e.to_string()))?;
    if path.extension().is_some_and(|e| e == "json") {
        serde_json::from_str(&text).map_err(|e| file(format!("not a valid {what}: {e}")))
    } else {
        toml::from_str(&text).map_err(|e| file(format!("not a valid {what}: {e}")))
    }
}

/// A labelled list of edit cases (`neuform eval edit --edits FILE`): each
/// case is an edit file of its own, scored separately on every shape that
/// has the parts it names.
///
/// ```toml
/// [[case]]
/// label = "legs 1.5x"
/// [[case.edit]]
/// parts = ["leg"]
/// scale = [1.0, 1.5, 1.0]
/// pivot = "top"
/// ```
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EditCases {
    #[serde(default, rename = "case")]
    pub cases: Vec<EditCase>,
}

#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct EditCase {
    pub label: String,
    #[serde(default, rename = "edit")]
    pub edits: Vec<Edit>,
}

impl EditCases {
    /// Reads a `.toml` or `.json` file of cases, checking every edit's
    /// values (not yet its parts, which depend on the shape): an error
    /// names the file, the case and the edit.
    pub fn read(path: &Path) -> Result<Self, EditError> {
        let file = |message: String| EditError::File { path: path.display().to_string(), message };
        let parsed: Self = read_toml_or_json(path, "file of edit cases")?;
        if parsed.cases.is_empty() {
            return Err(file("no [[case]] in the file".into()));
        }
        for (k, c) in parsed.cases.iter().enumerate() {
            let case = format!("case {} ({:?})", k + 1, c.label);
            if c.label.trim().is_empty() {
                return Err(file(format!("{case}: a case needs a label")));
            }
            if c.edits.is_empty() {
                return Err(file(format!("{case}: no [[case.edit]]")));
            }
            for (j, e) in c.edits.iter().enumerate() {
                e.validate().map_err(|m| file(format!("{case}, edit {}: {m}", j + 1)))?;
            }
        }
        Ok(parsed)
    }

    /// The cases whose every part reference exists among `names`, as edit files.
    pub fn applicable(&self, names: &[String]) -> Vec<(String, EditFile)> {
        self.cases
            .iter()
            .filter(|c| c.edits.iter().all(|e| resolve(&e.parts, names).is_ok()))
            .map(|c| (c.label.clone(), EditFile { edits: c.edits.clone() }))
            .collect()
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

const MIRROR: DVec3 = DVec3::new(-1.0, 1.0, 1.0);

impl Edit {
    fn validate(&self) -> Result<(), EditError> {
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

/// A random edit of a part set, for edit-supervised training of the
/// generalizable network ([`neuform_data::edited`]): one to three part
/// names (every part of a name edited alike, mirror partners the mirrored
/// way), each scaled 0.7-1.7x along one world axis (or all three) about its
/// top, bottom or centre, moved by 0.03-0.15 along one axis, tilted by 3-15
/// degrees, or scaled and moved; the kinds of edit a user makes, with the
/// ranges of the harder evaluation set and beyond.
pub fn random_edit(cuboids: &[Cuboid], names: &[String], rng: &mut impl rand::Rng) -> EditFile {
    use rand::RngExt;
    let mut groups: Vec<&String> = names.iter().collect();
    groups.sort();
    groups.dedup();
    let count = match rng.random_range(0.0..1.0) {
        r if r < 0.5 => 1,
        r if r < 0.85 => 2,
        _ => 3,
    }
    .min(groups.len());
    let mut edits = Vec::new();
    for _ in 0..count {
        let g = groups.swap_remove(rng.random_range(0..groups.len()));
        let axis = |rng: &mut _| match RngExt::random_range(rng, 0.0..1.0) {
            r if r < 0.5 => 1,
            r if r < 0.75 => 0,
            _ => 2,
        };
        let mut edit = Edit::default();
        // Scale 55%, move 20%, tilt 15%, scale and move 10%.
        let (scale, translate, tilt) = match rng.random_range(0.0..1.0) {
            k if k < 0.55 => (true, false, false),
            k if k < 0.75 => (false, true, false),
            k if k < 0.9 => (false, false, true),
            _ => (true, true, false),
        };
        if scale {
            let mut factor = 1.0;
            while (factor - 1.0f64).abs() < 0.1 {
                factor = rng.random_range(0.7..1.7);
            }
            let mut s = [1.0; 3];
            if rng.random_range(0.0..1.0) < 0.1 {
                s = [factor; 3];
            } else {
                let a = axis(rng);
                s[a] = factor;
                if a == 1 {
                    edit.pivot = Pivot::Named(["top", "bottom", "center"][rng.random_range(0..3)].into());
                }
            }
            edit.scale = Some(s);
        }
        if translate {
            let mut t = [0.0; 3];
            t[axis(rng)] = rng.random_range(0.03..0.15) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            edit.translate = Some(t);
        }
        if tilt {
            let mut a = [0.0; 3];
            a[[0, 0, 2, 1][rng.random_range(0..4)]] = 1.0;
            let degrees = rng.random_range(3.0..15.0) * if rng.random_bool(0.5) { 1.0 } else { -1.0 };
            edit.rotate = Some(Rotation { axis: a, degrees });
            edit.pivot = Pivot::Named(["bottom", "center"][rng.random_range(0..2)].into());
        }
        // One edit per part of the name on the +x side (or on the plane, or
        // without a partner); its partner follows mirrored.
        for i in (0..names.len()).filter(|&i| names[i] == *g) {
            let partner = mirror_partner(cuboids, i).filter(|&j| j != i && names[j] == *g);
            if partner.is_some() && cuboids[i].center.x < 0.0 {
                continue;
            }
            edits.push(Edit { parts: vec![PartRef::Index(i)], symmetric: partner.is_some(), ..edit.clone() });
        }
    }
    EditFile { edits }
}

/// A random edited configuration of a prepared shape ([`random_edit`]
/// drawn from `seed`), as `neuform data prepare --edited-per-shape` takes it.
pub fn edited_configuration(
    p: &neuform_data::prepare::PreparedShape,
    seed: u64,
) -> Option<neuform_data::edited::EditedConfiguration> {
    use rand::SeedableRng;
    let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(seed);
    let file = random_edit(&p.cuboids, &p.part_names, &mut rng);
    let edited = file.apply(&p.cuboids, &p.part_names).ok()?;
    Some(neuform_data::edited::EditedConfiguration { cuboids: edited.cuboids, description: file.to_toml() })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn chair() -> (Vec<Cuboid>, Vec<String>) {
        let b = |c: [f64; 3], s: [f64; 3]| Cuboid::axis_aligned(DVec3::from_array(c), DVec3::from_array(s));
        let cuboids = vec![
            b([0.0, 0.0, 0.0], [1.0, 0.1, 1.0]),
            b([-0.4, -0.5, -0.4], [0.1, 0.9, 0.1]),
            b([0.4, -0.5, -0.4], [0.1, 0.9, 0.1]),
            b([-0.45, 0.3, 0.0], [0.08, 0.4, 0.8]),
            b([0.45, 0.3, 0.0], [0.08, 0.4, 0.8]),
        ];
        let names = ["chair_seat", "leg", "leg", "chair_arm", "chair_arm"].map(String::from).to_vec();
        (cuboids, names)
    }

    #[test]
    fn names_select_every_part_of_that_name_and_bad_references_are_refused() {
        let (_, names) = chair();
        assert_eq!(resolve(&[PartRef::Name("leg".into())], &names).unwrap(), vec![1, 2]);
        assert_eq!(resolve(&[PartRef::Index(0), PartRef::Name("leg".into())], &names).unwrap(), vec![0, 1, 2]);
        let refused = |e: EditError| match e {
            EditError::Invalid(m) => m,
            other => panic!("not an invalid part reference: {other}"),
        };
        let e = refused(resolve(&[PartRef::Name("armrest".into())], &names).unwrap_err());
        assert!(e.contains("armrest") && e.contains("chair_arm"), "{e}");
        assert!(refused(resolve(&[PartRef::Index(5)], &names).unwrap_err()).contains("does not exist"));
        // By source: in a mix whose recipient lost part 1 to a donor's part 0.
        let sources =
            [PartSource { shape: 0, part: 0 }, PartSource { shape: 0, part: 2 }, PartSource { shape: 1, part: 0 }];
        let from = |shape, part| PartRef::Source(PartSource { shape, part });
        assert_eq!(resolve_in(&[from(1, 0), from(0, 2)], &names[..3], &sources).unwrap(), vec![1, 2]);
        assert!(refused(resolve_in(&[from(0, 1)], &names[..3], &sources).unwrap_err())
            .contains("no part comes from part 1 of shape 0"));
        let parsed: Edit =
            toml::from_str("parts = [2, \"leg\", { shape = 1, part = 0 }]\nscale = [1.0, 1.2, 1.0]").unwrap();
        assert_eq!(parsed.parts, [PartRef::Index(2), PartRef::Name("leg".into()), from(1, 0)]);
    }

    #[test]
    fn scaling_legs_from_the_top_keeps_their_tops_and_stretches_their_maps() {
        let (c, names) = chair();
        let file: EditFile =
            toml::from_str("[[edit]]\nparts = [\"leg\"]\nscale = [1.0, 1.5, 1.0]\npivot = \"top\"\n").unwrap();
        let e = file.apply(&c, &names).unwrap();
        assert_eq!(e.changed, [false, true, true, false, false]);
        for i in [1, 2] {
            let top = |q: &Cuboid| q.corners().iter().map(|p| p.y).fold(f64::NEG_INFINITY, f64::max);
            let bottom = |q: &Cuboid| q.corners().iter().map(|p| p.y).fold(f64::INFINITY, f64::min);
            assert!((top(&e.cuboids[i]) - top(&c[i])).abs() < 1e-12);
            assert!((bottom(&e.cuboids[i]) - (top(&c[i]) - 1.5 * 0.9)).abs() < 1e-12);
            // The part's geometry map carries the old bottom to the new one.
            let old_bottom = DVec3::new(c[i].center.x, bottom(&c[i]), c[i].center.z);
            let new_bottom = e.maps[i].transform_point3(old_bottom);
            assert!((new_bottom.y - bottom(&e.cuboids[i])).abs() < 1e-12);
        }
    }

    #[test]
    fn symmetric_edits_move_the_mirror_partner_the_mirrored_way() {
        let (c, names) = chair();
        let file: EditFile = toml::from_str("[[edit]]\nparts = [3]\ntranslate = [-0.1, 0.05, 0.0]\nrotate = { axis = [0.0, 0.0, 1.0], degrees = 10.0 }\nsymmetric = true\n").unwrap();
        let e = file.apply(&c, &names).unwrap();
        assert_eq!(e.changed, [false, false, false, true, true]);
        let (a, b) = (&e.cuboids[3], &e.cuboids[4]);
        assert!((a.center * MIRROR - b.center).length() < 1e-12, "{:?} vs {:?}", a.center, b.center);
        // Every corner of one is the mirror image of a corner of the other.
        for p in a.corners() {
            assert!(b.corners().iter().any(|q| (p * MIRROR - *q).length() < 1e-9));
        }
    }

    #[test]
    fn toml_and_json_edit_files_read_alike() {
        let tmp = tempfile::tempdir().unwrap();
        let toml_path = tmp.path().join("e.toml");
        let json_path = tmp.path().join("e.json");
        std::fs::write(
            &toml_path,
            "[[edit]]\nparts = [\"leg\", 0]\nscale = [1.0, 1.2, 1.0]\npivot = \"top\"\nsymmetric = true\n",
        )
        .unwrap();
        std::fs::write(
            &json_path,
            r#"{"edit": [{"parts": ["leg", 0], "scale": [1.0, 1.2, 1.0], "pivot": "top", "symmetric": true}]}"#,
        )
        .unwrap();
        let (a, b) = (EditFile::read(&toml_path).unwrap(), EditFile::read(&json_path).unwrap());
        assert_eq!(a, b);
        assert_eq!(a.edits[0].parts, vec![PartRef::Name("leg".into()), PartRef::Index(0)]);
        // What is written reads back the same.
        std::fs::write(&toml_path, a.to_toml()).unwrap();
        assert_eq!(EditFile::read(&toml_path).unwrap(), a);
        std::fs::write(&json_path, "{ not json").unwrap();
        assert!(EditFile::read(&json_path).unwrap_err().to_string().contains("e.json"));
    }

    #[test]
    fn edit_case_files_parse_and_bad_ones_name_the_file_and_the_edit() {
        let tmp = tempfile::tempdir().unwrap();
        let path = tmp.path().join("cases.toml");
        std::fs::write(
            &path,
            "[[case]]\nlabel = \"legs 1.5x\"\n[[case.edit]]\nparts = [\"leg\"]\nscale = [1.0, 1.5, 1.0]\npivot = \"top\"\n\n\
             [[case]]\nlabel = \"back up\"\n[[case.edit]]\nparts = [\"chair_back\"]\ntranslate = [0.0, 0.1, 0.0]\n",
        )
        .unwrap();
        let cases = EditCases::read(&path).unwrap();
        assert_eq!(cases.cases.len(), 2);
        assert_eq!(cases.cases[0].label, "legs 1.5x");
        // Only the cases whose parts the shape has.
        let (_, names) = chair();
        let applicable = cases.applicable(&names);
        assert_eq!(applicable.len(), 1);
        assert_eq!(applicable[0].0, "legs 1.5x");
        for (text, wanted) in [
            ("[[case]]\nlabel = \"x\"\n[[case.edit]]\nparts = [\"leg\"]\nscale = [1.0, -1.0, 1.0]\n", "case 1 (\"x\"), edit 1: scale"),
            (
                "[[case]]\nlabel = \"a\"\n[[case.edit]]\nparts = [0]\ntranslate = [0.1, 0, 0]\n[[case]]\nlabel = \"b\"\n[[case.edit]]\nparts = [0]\n",
                "case 2 (\"b\"), edit 1: nothing to do",
            ),
            ("[[case]]\nlabel = \"y\"\n", "case 1 (\"y\"): no [[case.edit]]"),
            ("", "no [[case]]"),
            ("[[case]]\nlabel = \"z\"\nbogus = 1\n", "not a valid file of edit cases"),
        ] {
            std::fs::write(&path, text).unwrap();
            let e = EditCases::read(&path).unwrap_err().to_string();
            assert!(e.contains("cases.toml") && e.contains(wanted), "{e:?} lacks {wanted:?}");
        }
    }

    #[test]
    fn bad_edits_are_errors_before_any_work() {
        let (c, names) = chair();
        for (text, needle) in [
            ("[[edit]]\nparts = [\"armrest\"]\ntranslate = [0.0, 0.1, 0.0]\n", "armrest"),
            ("[[edit]]\nparts = [0]\nscale = [1.0, 0.0, 1.0]\n", "greater than 0"),
            ("[[edit]]\nparts = [0]\nscale = [1.0, -2.0, 1.0]\n", "greater than 0"),
            ("[[edit]]\nparts = [0]\nscale = [1.0, 1e9, 1.0]\n", "absurd"),
            ("[[edit]]\nparts = [0]\ntranslate = [nan, 0.0, 0.0]\n", "finite"),
            ("[[edit]]\nparts = [0]\n", "nothing to do"),
            ("[[edit]]\nparts = [0]\nrotate = { axis = [0.0, 0.0, 0.0], degrees = 5.0 }\n", "axis"),
            ("[[edit]]\nparts = [1]\ntranslate = [0.0, 0.1, 0.0]\npivot = \"middle\"\n", "pivot"),
        ] {
            let file: EditFile = toml::from_str(text).unwrap();
            let err = file.apply(&c, &names).unwrap_err().to_string();
            assert!(err.contains(needle), "{text}: {err}");
        }
        assert!(
            toml::from_str::<EditFile>("[[edit]]\nparts = [0]\nmove = [1, 2, 3]\n").is_err(),
            "unknown keys are refused"
        );
    }
    #[test]
    fn random_edits_apply_change_something_and_keep_mirror_partners_mirrored() {
        use rand::SeedableRng;
        let (cuboids, names) = chair();
        let mut rng = rand_chacha::ChaCha8Rng::seed_from_u64(11);
        let (mut scaled, mut moved, mut turned) = (0, 0, 0);
        for _ in 0..300 {
            let file = random_edit(&cuboids, &names, &mut rng);
            let edited = file.apply(&cuboids, &names).unwrap();
            assert!(edited.changed.iter().any(|&c| c), "{file:?}");
            // Legs 1 and 2 and arms 3 and 4 are mirror images of each other, before and after.
            for (a, b) in [(1, 2), (3, 4)] {
                let (p, q) = (edited.cuboids[a], edited.cuboids[b]);
                assert!((p.center * MIRROR - q.center).length() < 1e-9, "{file:?}");
                assert!((p.size - q.size).length() < 1e-9);
            }
            for e in &file.edits {
                scaled += e.scale.is_some() as usize;
                moved += e.translate.is_some() as usize;
                turned += e.rotate.is_some() as usize;
                if let Some(s) = e.scale {
                    assert!(s.iter().all(|f| (0.7..1.7).contains(f)));
                }
            }
            // It reads back from its own text, as `edit.toml` beside a sample.
            assert_eq!(toml::from_str::<EditFile>(&file.to_toml()).unwrap(), file);
        }
        assert!(scaled > 100 && moved > 40 && turned > 20, "{scaled} {moved} {turned}");
    }
}
