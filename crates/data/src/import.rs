//! One's own part-segmented meshes as shape folders in PartNet's layout,
//! which every other command then takes (`neuform data import`, the
//! Studio's Import).
//!
//! The parts are the file's own ([`neuform_geometry::io::read_parts`]): OBJ
//! objects or groups, glTF nodes, PLY `part` labels, or one file per part in
//! a folder. A part's name is matched to PartNet's by its words, as a
//! person would read `Leg.003`, `ArmRest_L` or `table top`: the first
//! keyword of the category's list found decides (so `back_leg` is a leg,
//! `backrest` the back). A name that matches none is kept as it is, so
//! that edits can name it. The frame is turned so that the file's up and
//! front are PartNet's (+y, +z); the scale is left alone (preparation
//! normalises every shape).

use crate::partnet::{read_shape, write_shape, Meta, PartToWrite};
use crate::procedural::structure::Role;
use crate::DataError;
use glam::{DMat3, DVec3};
use neuform_geometry::io::{read_parts, NamedPart, PART_EXTENSIONS};
use neuform_geometry::mesh::TriMesh;
use serde::Serialize;
use std::path::{Path, PathBuf};
use std::str::FromStr;

/// A signed world axis, written `+y`, `-z`, `x` (= `+x`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Axis(pub DVec3);

impl FromStr for Axis {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        let t = s.trim().to_ascii_lowercase();
        let (sign, axis) = match t.strip_prefix('-') {
            Some(a) => (-1.0, a),
            None => (1.0, t.strip_prefix('+').unwrap_or(&t)),
        };
        let v = match axis {
            "x" => DVec3::X,
            "y" => DVec3::Y,
            "z" => DVec3::Z,
            _ => return Err(format!("{s:?} is not an axis: expected +x, -x, +y, -y, +z or -z")),
        };
        Ok(Axis(v * sign))
    }
}

impl std::fmt::Display for Axis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        let v = self.0;
        let (sign, axis) = if v.x != 0.0 {
            (v.x, 'x')
        } else if v.y != 0.0 {
            (v.y, 'y')
        } else {
            (v.z, 'z')
        };
        write!(f, "{}{axis}", if sign < 0.0 { '-' } else { '+' })
    }
}

#[derive(Clone, Debug)]
pub struct ImportOptions {
    /// Lower-case category (`chair`, `table`, `lamp`, or another).
    pub category: String,
    /// The file's up direction (PartNet's is +y).
    pub up: Axis,
    /// The direction the shape's front faces in the file (PartNet's is +z).
    pub front: Axis,
    /// The most parts a model takes (the shipped ones take 16).
    pub max_parts: usize,
    /// With more parts than `max_parts`: merge the smallest (by area) into
    /// their nearest part instead of refusing.
    pub merge_smallest: bool,
}

impl ImportOptions {
    pub fn new(category: &str) -> Self {
        Self {
            category: category.to_ascii_lowercase(),
            up: Axis(DVec3::Y),
            front: Axis(DVec3::Z),
            max_parts: 16,
            merge_smallest: false,
        }
    }
}

/// A part as imported: its name in the file, the name it is given and the
/// PartNet hierarchy it is written under.
#[derive(Clone, Debug)]
pub struct ImportedPart {
    pub source: String,
    pub hierarchy: Vec<String>,
    /// In PartNet's frame, every face labelled 0.
    pub mesh: TriMesh,
}

impl ImportedPart {
    /// The name edits and the evaluation see (the level PartNet's part
    /// selection picks).
    pub fn name(&self) -> &str {
        if self.hierarchy[0].ends_with("_base") && self.hierarchy.len() == 3 {
            &self.hierarchy[2]
        } else {
            &self.hierarchy[0]
        }
    }
}

/// What an import did, written beside the shape as `import.json`.
#[derive(Clone, Debug, Serialize)]
pub struct ImportReport {
    pub source: String,
    pub category: String,
    pub up: String,
    pub front: String,
    /// In the shape's part order.
    pub parts: Vec<ImportedName>,
    /// Where parts were merged (`--merge-smallest`).
    pub merged: Vec<Merged>,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ImportedName {
    /// The part's name in the file.
    pub source: String,
    /// The name it was given (PartNet's, or the source's kept).
    pub name: String,
}

#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Merged {
    pub part: String,
    /// The part it went into.
    pub into: String,
}

/// PartNet's hierarchy for a part name, matched by its words (see the
/// module's text), or `None` for a name that matches no part of the category.
pub fn partnet_hierarchy(category: &str, name: &str) -> Option<Vec<String>> {
    let words = words(name);
    let has = |keys: &[&str]| keys.iter().any(|k| words.iter().any(|w| w == k));
    let role = |r: Role| Some(r.hierarchy(category).iter().map(|s| s.to_string()).collect());
    let own = |h: &[&str]| Some(h.iter().map(|s| s.to_string()).collect());
    match category {
        "chair" => {
            if has(&["arm", "arms", "armrest", "armrests"]) {
                role(Role::Arm)
            } else if has(&["stretcher", "stretchers", "rung", "rungs", "crossbar", "brace", "bar"]) {
                role(Role::Stretcher)
            } else if has(&["runner", "runners", "sled", "skid"]) {
                role(Role::Runner)
            } else if has(&["leg", "legs"]) {
                role(Role::Leg)
            } else if has(&["foot", "feet"]) {
                own(&["chair_base", "regular_leg_base", "foot"])
            } else if has(&["column", "pole", "stem", "support", "gaslift", "cylinder"]) {
                role(Role::CentralSupport)
            } else if has(&["pedestal", "star", "caster", "casters", "wheel", "wheels", "base"]) {
                role(Role::Pedestal)
            } else if has(&["head", "headrest"]) {
                own(&["chair_head"])
            } else if has(&["seat", "cushion"]) {
                role(Role::Seat)
            } else if has(&["back", "backrest"]) {
                role(Role::Back)
            } else {
                None
            }
        }
        "table" => {
            if has(&["top", "tabletop", "board", "desktop", "worktop"]) {
                role(Role::TableTop)
            } else if has(&["apron", "aprons", "skirt", "rail"]) {
                role(Role::Apron)
            } else if has(&["stretcher", "stretchers", "rung", "crossbar", "brace", "bar"]) {
                role(Role::Stretcher)
            } else if has(&["leg", "legs"]) {
                role(Role::Leg)
            } else if has(&["column", "pole", "stem", "support"]) {
                role(Role::CentralSupport)
            } else if has(&["pedestal", "foot", "feet", "base"]) {
                role(Role::Pedestal)
            } else {
                None
            }
        }
        // The procedural lamps' names (`procedural::furniture`).
        "lamp" => {
            if has(&["shade", "head", "unit", "bulb", "light"]) {
                own(&["lamp_unit", "lamp_shade"])
            } else if has(&["arm", "arms"]) {
                own(&["lamp_arm", "lamp_arm_bar"])
            } else if has(&["body", "pole", "stem", "column", "rod"]) {
                own(&["lamp_body", "lamp_pole"])
            } else if has(&["base", "foot", "stand"]) {
                own(&["lamp_base", "lamp_base_part"])
            } else {
                None
            }
        }
        _ => None,
    }
}

/// A name's words, lower-case: split at anything not a letter or digit and
/// between a lower-case letter and an upper-case one (`ArmRest.001` →
/// `arm`, `rest`, `001`).
fn words(name: &str) -> Vec<String> {
    let mut out = Vec::new();
    let mut word = String::new();
    let mut prev_lower = false;
    for c in name.chars() {
        let split = !c.is_alphanumeric() || (prev_lower && c.is_uppercase());
        if split && !word.is_empty() {
            out.push(std::mem::take(&mut word));
        }
        if c.is_alphanumeric() {
            word.extend(c.to_lowercase());
        }
        prev_lower = c.is_lowercase();
    }
    if !word.is_empty() {
        out.push(word);
    }
    out
}

/// The rotation taking the file's (up, front) to PartNet's (+y, +z).
fn frame(up: Axis, front: Axis) -> Result<DMat3, String> {
    if up.0.dot(front.0) != 0.0 {
        return Err(format!("up {up} and front {front} must be different axes"));
    }
    let (y, z) = (up.0, front.0);
    let x = y.cross(z);
    // Rows x, y, z: a point's coordinates along the new axes.
    Ok(DMat3::from_cols(x, y, z).transpose())
}

/// The file's parts: a mesh file's own, or one per mesh file of a folder
/// (named by the file, sorted).
fn source_parts(path: &Path) -> Result<Vec<NamedPart>, DataError> {
    if !path.is_dir() {
        return Ok(read_parts(path)?);
    }
    let entries =
        std::fs::read_dir(path).map_err(|e| DataError::Other(format!("cannot list {}: {e}", path.display())))?;
    let mut files: Vec<PathBuf> = entries
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| {
            p.is_file()
                && p.extension()
                    .and_then(|e| e.to_str())
                    .is_some_and(|e| PART_EXTENSIONS.contains(&e.to_ascii_lowercase().as_str()))
        })
        .collect();
    files.sort();
    if files.is_empty() {
        return Err(DataError::Other(format!(
            "{}: a folder with no mesh files ({})",
            path.display(),
            PART_EXTENSIONS.join(", ")
        )));
    }
    let mut parts = Vec::new();
    for f in files {
        let mut mesh = TriMesh::default();
        for p in read_parts(&f)? {
            mesh.append(&p.mesh);
        }
        let name = f.file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
        parts.push(NamedPart { name, mesh });
    }
    Ok(parts)
}

/// Reads a part-segmented mesh (or a folder of one mesh per part) as
/// PartNet parts. Fails, naming the file and the part, on no parts, one
/// part, a part without area, or more parts than `max_parts` (unless
/// `merge_smallest`); non-finite coordinates fail when the file is read.
pub fn read_import(path: &Path, options: &ImportOptions) -> Result<(Vec<ImportedPart>, ImportReport), DataError> {
    let file = path.display().to_string();
    let bad = |message: String| DataError::Other(format!("{file}: {message}"));
    let rotation = frame(options.up, options.front).map_err(bad)?;
    let mut parts = source_parts(path)?;
    for p in &mut parts {
        p.mesh = p.mesh.without_degenerate_faces();
    }
    if parts.iter().all(|p| p.mesh.faces.is_empty()) {
        return Err(bad("no parts: the file has no triangles".into()));
    }
    if let Some(p) = parts.iter().find(|p| p.mesh.faces.is_empty()) {
        return Err(bad(format!("part {:?} has no area (no triangle that is not degenerate)", p.name)));
    }
    if parts.len() == 1 {
        return Err(bad(format!(
            "one part ({:?}): NeuForm needs at least two, to have joints; make the parts separate OBJ objects or \
             groups, glTF nodes, PLY face labels (a face property `part`) or one file each in a folder",
            parts[0].name
        )));
    }
    let mut merged = Vec::new();
    if parts.len() > options.max_parts {
        if !options.merge_smallest {
            return Err(bad(format!(
                "{} parts, more than the model's {}: merge some in the file, or import with --merge-smallest",
                parts.len(),
                options.max_parts
            )));
        }
        while parts.len() > options.max_parts {
            let small =
                (0..parts.len()).min_by(|&a, &b| parts[a].mesh.area().total_cmp(&parts[b].mesh.area())).unwrap();
            let part = parts.remove(small);
            let aabb = part.mesh.aabb();
            let gap = |m: &TriMesh| {
                let o = m.aabb();
                (o.min - aabb.max).max(aabb.min - o.max).max(DVec3::ZERO).length()
            };
            let into = (0..parts.len()).min_by(|&a, &b| gap(&parts[a].mesh).total_cmp(&gap(&parts[b].mesh))).unwrap();
            parts[into].mesh.append(&part.mesh);
            merged.push(Merged { part: part.name, into: parts[into].name.clone() });
        }
    }
    let imported: Vec<ImportedPart> = parts
        .into_iter()
        .map(|p| {
            let mut mesh = p.mesh;
            mesh.map_vertices(|v| rotation * v);
            let name = p.name.trim();
            let hierarchy = partnet_hierarchy(&options.category, name)
                .unwrap_or_else(|| vec![if name.is_empty() { "part".to_string() } else { name.to_string() }]);
            ImportedPart { source: p.name, hierarchy, mesh }
        })
        .collect();
    let report = ImportReport {
        source: path.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or(file.clone()),
        category: options.category.clone(),
        up: options.up.to_string(),
        front: options.front.to_string(),
        parts: imported.iter().map(|p| ImportedName { source: p.source.clone(), name: p.name().to_string() }).collect(),
        merged,
    };
    Ok((imported, report))
}

/// Imports `path` as the shape folder `out` (which must not exist; written
/// whole under a temporary name, then renamed), with `import.json` beside
/// PartNet's files, and checks that the folder reads back with every part.
pub fn import_shape(path: &Path, out: &Path, options: &ImportOptions) -> Result<ImportReport, DataError> {
    let id = out.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "imported".into());
    if out.exists() {
        return Err(DataError::shape(&id, format!("{} exists: import into a new folder", out.display())));
    }
    let (parts, report) = read_import(path, options)?;
    let meta = Meta { anno_id: id.clone(), model_id: report.source.clone(), model_cat: options.category.clone() };
    let to_write: Vec<PartToWrite> =
        parts.iter().map(|p| PartToWrite { hierarchy: &p.hierarchy, mesh: &p.mesh }).collect();
    let json = serde_json::to_vec_pretty(&report).expect("plain JSON");
    write_shape(out, &meta, &to_write, &[("import.json", json)])?;
    // PartNet's part selection could combine parts the file kept apart (two
    // parts of one `*_base` name share its node): refuse rather than lose one.
    let back = read_shape(out);
    let count = back.as_ref().map(|s| s.parts.len()).unwrap_or(0);
    if count != parts.len() {
        let _ = std::fs::remove_dir_all(out);
        let why = match back {
            Err(e) => e.to_string(),
            Ok(_) => format!("{} parts read back of {}; rename parts whose names end in _base", count, parts.len()),
        };
        return Err(DataError::shape(&id, format!("the imported folder does not read back: {why}")));
    }
    Ok(report)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(category: &str, name: &str) -> Option<String> {
        partnet_hierarchy(category, name)
            .map(|h| ImportedPart { source: String::new(), hierarchy: h, mesh: TriMesh::default() }.name().to_string())
    }

    #[test]
    fn part_names_are_read_as_a_person_would() {
        for (name, want) in [
            ("Leg.003", Some("leg")),
            ("back_leg_left", Some("leg")),
            ("ArmRest_L", Some("chair_arm")),
            ("BackRest", Some("chair_back")),
            ("backrest", Some("chair_back")),
            ("chair_seat", Some("chair_seat")),
            ("Seat Cushion", Some("chair_seat")),
            ("bar_stretcher", Some("bar_stretcher")),
            ("central_support", Some("central_support")),
            ("star base", Some("pedestal")),
            ("Headrest", Some("chair_head")),
            ("foot.002", Some("foot")),
            ("Lumbar pillow", None),
        ] {
            assert_eq!(names("chair", name).as_deref(), want, "{name}");
        }
        assert_eq!(names("table", "TableTop").as_deref(), Some("table_top"));
        assert_eq!(names("table", "apron_front").as_deref(), Some("apron"));
        assert_eq!(names("lamp", "Shade").as_deref(), Some("lamp_unit"));
        assert_eq!(names("bed", "leg"), None);
    }

    #[test]
    fn axes_parse_and_frames_turn_up_and_front_into_partnet_s() {
        assert_eq!("-z".parse::<Axis>().unwrap(), Axis(-DVec3::Z));
        assert_eq!("y".parse::<Axis>().unwrap().to_string(), "+y");
        assert!("w".parse::<Axis>().is_err());
        let r = frame("+z".parse().unwrap(), "-y".parse().unwrap()).unwrap();
        assert!((r * DVec3::Z - DVec3::Y).length() < 1e-12);
        assert!((r * -DVec3::Y - DVec3::Z).length() < 1e-12);
        assert!((r.determinant() - 1.0).abs() < 1e-12, "a rotation, not a mirror");
        assert!(frame("+y".parse().unwrap(), "-y".parse().unwrap()).is_err());
    }
}
