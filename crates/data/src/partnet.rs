//! PartNet's on-disk layout, read and written.
//!
//! A shape folder holds `meta.json` (`anno_id`, `model_cat`, ...),
//! `result.json` (the annotation tree: nodes with `name`, `text`, `id`,
//! `children`, leaves with `objs`), `result_after_merging.json` (the merged
//! tree of PartNet's benchmarks, each node listing all its descendants'
//! `objs`) and `objs/*.obj` (triangle soups in one frame, y up). Procedural
//! shapes are written in the same layout plus `procedural.json`, so that one
//! pipeline reads both.
//!
//! Part selection follows the paper (supplement, "Data Preparation"): the
//! first level of the hierarchy, except the base of chairs and tables, where
//! a deeper level gives single legs and bars.

use crate::procedural::ProceduralShape;
use crate::DataError;
use neuform_geometry::io::read_mesh;
use neuform_geometry::mesh::TriMesh;
use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// A node of PartNet's annotation tree.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Node {
    pub id: i64,
    pub name: String,
    #[serde(default)]
    pub text: String,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub objs: Vec<String>,
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub children: Vec<Node>,
}

impl Node {
    /// Every obj of this node and its descendants, without repeats, in order.
    pub fn all_objs(&self) -> Vec<String> {
        let mut out = Vec::new();
        self.collect_objs(&mut out);
        out
    }

    fn collect_objs(&self, out: &mut Vec<String>) {
        for o in &self.objs {
            if !out.contains(o) {
                out.push(o.clone());
            }
        }
        for c in &self.children {
            c.collect_objs(out);
        }
    }
}

/// `meta.json`.
#[derive(Clone, Debug, Serialize, Deserialize)]
pub struct Meta {
    pub anno_id: String,
    #[serde(default)]
    pub model_id: String,
    pub model_cat: String,
}

/// One selected part: a node of the tree and its geometry.
#[derive(Clone, Debug)]
pub struct Part {
    /// The node's name (`chair_back`, `leg`, ...).
    pub name: String,
    pub node_id: i64,
    pub objs: Vec<String>,
    /// The union of the node's obj soups, every face labelled with this
    /// part's index.
    pub mesh: TriMesh,
}

/// A part-annotated shape as read from disk.
#[derive(Clone, Debug)]
pub struct PartShape {
    /// The folder's annotation id.
    pub id: String,
    /// Lower-case category (`chair`, `table`, `lamp`, ...).
    pub category: String,
    pub dir: PathBuf,
    pub parts: Vec<Part>,
    /// Generator parameters, for procedural shapes: their exact SDF.
    pub procedural: Option<ProceduralShape>,
}

impl PartShape {
    /// All parts as one mesh, labelled by part index.
    pub fn mesh(&self) -> TriMesh {
        let mut m = TriMesh::default();
        for p in &self.parts {
            m.append(&p.mesh);
        }
        m
    }
}

/// Does this category use the deeper base level (single legs and bars)?
fn splits_base(category: &str) -> bool {
    matches!(category, "chair" | "table")
}

/// The nodes that are parts, by the paper's rule. For chairs and tables a
/// first-level `*_base` node is replaced by the children of its base-type
/// nodes (`regular_leg_base` → `leg`, `bar_stretcher`, ...); a base-type node
/// without children is a part itself.
pub fn select_parts<'a>(root: &'a Node, category: &str) -> Vec<&'a Node> {
    let mut parts = Vec::new();
    for child in &root.children {
        if splits_base(category) && child.name.ends_with("_base") && !child.children.is_empty() {
            for kind in &child.children {
                if kind.children.is_empty() {
                    parts.push(kind);
                } else {
                    parts.extend(kind.children.iter());
                }
            }
        } else {
            parts.push(child);
        }
    }
    parts
}

fn read_json<T: serde::de::DeserializeOwned>(path: &Path, shape: &str) -> Result<T, DataError> {
    let bytes =
        std::fs::read(path).map_err(|e| DataError::shape(shape, format!("cannot read {}: {e}", path.display())))?;
    serde_json::from_slice(&bytes).map_err(|e| DataError::shape(shape, format!("malformed {}: {e}", path.display())))
}

/// The fewest parts a shape may have: NeuForm's joints lie between parts.
pub const MIN_PARTS: usize = 2;

/// Why a shape of `parts` parts (fewer than [`MIN_PARTS`]) is refused.
pub fn too_few_parts(parts: usize) -> String {
    format!("{parts} part(s): NeuForm needs at least {MIN_PARTS} parts to have joints")
}

/// Reads a shape folder in PartNet's layout and selects its parts. Fails,
/// naming the shape and the file, on a missing or malformed file, a part
/// whose meshes are empty, or a shape with fewer than two parts.
pub fn read_shape(dir: &Path) -> Result<PartShape, DataError> {
    let fallback = dir.file_name().map(|s| s.to_string_lossy().into_owned()).unwrap_or_default();
    let meta: Meta = read_json(&dir.join("meta.json"), &fallback)?;
    let id = if meta.anno_id.is_empty() { fallback } else { meta.anno_id.clone() };
    let category = meta.model_cat.to_ascii_lowercase();
    let merged = dir.join("result_after_merging.json");
    let tree_path = if merged.exists() { merged } else { dir.join("result.json") };
    let roots: Vec<Node> = read_json(&tree_path, &id)?;
    let root =
        roots.first().ok_or_else(|| DataError::shape(&id, format!("{} has no root node", tree_path.display())))?;
    let mut parts = Vec::new();
    let objs_dir = dir.join("objs");
    // Canonical, so that a file linked out of the folder is seen for what it is.
    let objs_root = objs_dir.canonicalize().unwrap_or(objs_dir.clone());
    for node in select_parts(root, &category) {
        let objs = node.all_objs();
        let label = parts.len() as u32;
        let mut mesh = TriMesh::default();
        for o in &objs {
            let plain = !o.is_empty() && o != ".." && !o.contains(['/', '\\', '\0']);
            let path = objs_dir.join(format!("{o}.obj"));
            let inside = plain && path.canonicalize().map_or(true, |p| p.starts_with(&objs_root));
            if !inside {
                return Err(DataError::shape(
                    &id,
                    format!("part {:?}: obj {o:?} is not a file of the shape's objs/ folder", node.name),
                ));
            }
            let m = read_mesh(&path).map_err(|e| DataError::shape(&id, format!("part {:?}: {e}", node.name)))?;
            mesh.append(&TriMesh::new(m.vertices, m.faces, label));
        }
        let mesh = mesh.without_degenerate_faces();
        if mesh.faces.is_empty() {
            return Err(DataError::shape(
                &id,
                format!("part {:?} (node {}) has no surface in {:?}", node.name, node.id, objs),
            ));
        }
        parts.push(Part { name: node.name.clone(), node_id: node.id, objs, mesh });
    }
    if parts.len() < MIN_PARTS {
        return Err(DataError::shape(&id, too_few_parts(parts.len())));
    }
    let proc_path = dir.join("procedural.json");
    let procedural = if proc_path.exists() { Some(read_json(&proc_path, &id)?) } else { None };
    Ok(PartShape { id, category, dir: dir.to_path_buf(), parts, procedural })
}

/// Shape folders under `root` (folders holding a `meta.json`), sorted.
pub fn list_shapes(root: &Path) -> Result<Vec<PathBuf>, DataError> {
    if root.join("meta.json").exists() {
        return Ok(vec![root.to_path_buf()]);
    }
    let entries =
        std::fs::read_dir(root).map_err(|e| DataError::Other(format!("cannot list {}: {e}", root.display())))?;
    let mut dirs: Vec<PathBuf> =
        entries.filter_map(|e| e.ok().map(|e| e.path())).filter(|p| p.join("meta.json").exists()).collect();
    dirs.sort();
    Ok(dirs)
}

/// A part to write: its path of node names from the first level to the
/// leaf that holds its obj, and its mesh.
pub struct PartToWrite<'a> {
    pub hierarchy: &'a [String],
    pub mesh: &'a TriMesh,
}

/// Writes a shape in PartNet's layout into `dir` (which must not exist):
/// everything goes into a temporary sibling folder first, renamed into
/// place at the end, so that a failure leaves nothing half-written.
/// First-level nodes named `*_base` are shared by all parts under them (one
/// base, many legs); any other first-level node is one per part (two arms
/// are two `chair_arm` nodes), as in PartNet.
pub fn write_shape(dir: &Path, meta: &Meta, parts: &[PartToWrite], extra: &[(&str, Vec<u8>)]) -> Result<(), DataError> {
    let io = |e: std::io::Error, what: &Path| {
        DataError::shape(&meta.anno_id, format!("cannot write {}: {e}", what.display()))
    };
    let parent = dir.parent().unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent).map_err(|e| io(e, parent))?;
    let tmp = tempfile::Builder::new().prefix(".partial-").tempdir_in(parent).map_err(|e| io(e, parent))?;
    let objs_dir = tmp.path().join("objs");
    std::fs::create_dir_all(&objs_dir).map_err(|e| io(e, &objs_dir))?;

    let mut next_id = 1i64;
    let mut root =
        Node { id: 0, name: meta.model_cat.clone(), text: meta.model_cat.clone(), objs: vec![], children: vec![] };
    for (k, part) in parts.iter().enumerate() {
        let obj = format!("new-{k}");
        let path = objs_dir.join(format!("{obj}.obj"));
        std::fs::write(&path, neuform_geometry::io::obj_to_bytes(&leaf_mesh(part.mesh))).map_err(|e| io(e, &path))?;
        let first = &part.hierarchy[0];
        let shared = first.ends_with("_base");
        let mut node = if shared {
            match root.children.iter_mut().position(|c| &c.name == first) {
                Some(i) => &mut root.children[i],
                None => push_child(&mut root, first, &mut next_id),
            }
        } else {
            push_child(&mut root, first, &mut next_id)
        };
        for (depth, name) in part.hierarchy.iter().enumerate().skip(1) {
            let leaf = depth + 1 == part.hierarchy.len();
            node = match node.children.iter().position(|c| &c.name == name && !leaf && shared) {
                Some(i) => &mut node.children[i],
                None => push_child(node, name, &mut next_id),
            };
        }
        node.objs.push(obj);
    }
    let raw = serde_json::to_vec_pretty(&vec![root.clone()]).expect("plain JSON");
    let merged = serde_json::to_vec_pretty(&vec![merged_tree(&root)]).expect("plain JSON");
    let meta_bytes = serde_json::to_vec_pretty(meta).expect("plain JSON");
    let mut files: Vec<(&str, Vec<u8>)> =
        vec![("meta.json", meta_bytes), ("result.json", raw), ("result_after_merging.json", merged)];
    files.extend(extra.iter().map(|(n, b)| (*n, b.clone())));
    for (name, bytes) in files {
        let path = tmp.path().join(name);
        std::fs::write(&path, bytes).map_err(|e| io(e, &path))?;
    }
    let kept = tmp.keep();
    std::fs::rename(&kept, dir).map_err(|e| {
        let _ = std::fs::remove_dir_all(&kept);
        io(e, dir)
    })?;
    Ok(())
}

/// A part's mesh as a PartNet obj: one group, no labels.
fn leaf_mesh(m: &TriMesh) -> TriMesh {
    TriMesh::new(m.vertices.clone(), m.faces.clone(), 0)
}

fn push_child<'a>(node: &'a mut Node, name: &str, next_id: &mut i64) -> &'a mut Node {
    node.children.push(Node {
        id: *next_id,
        name: name.to_string(),
        text: name.replace('_', " "),
        objs: vec![],
        children: vec![],
    });
    *next_id += 1;
    node.children.last_mut().unwrap()
}

/// The merged tree: every node lists all its descendants' objs.
fn merged_tree(n: &Node) -> serde_json::Value {
    let children: Vec<serde_json::Value> = n.children.iter().map(merged_tree).collect();
    let mut v = serde_json::json!({"id": n.id, "ori_id": n.id, "name": n.name, "text": n.text, "objs": n.all_objs()});
    if !children.is_empty() {
        v["children"] = serde_json::Value::Array(children);
    }
    v
}

#[cfg(test)]
pub(crate) mod tests {
    use super::*;
    use glam::DVec3;

    fn cube(min: DVec3, max: DVec3) -> TriMesh {
        TriMesh::axis_aligned_box(min, max, 0)
    }

    /// A tiny chair in PartNet's layout: seat, back, and a
    /// regular leg base with four legs and a stretcher.
    pub fn write_fixture_chair(dir: &Path) {
        let h = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let mut parts: Vec<(Vec<String>, TriMesh)> = vec![(
            h(&["chair_seat", "seat_surface", "seat_hard_surface"]),
            cube(DVec3::new(-0.25, 0.40, -0.25), DVec3::new(0.25, 0.45, 0.25)),
        )];
        parts.push((
            h(&["chair_back", "back_surface", "back_hard_surface"]),
            cube(DVec3::new(-0.25, 0.45, -0.25), DVec3::new(0.25, 0.9, -0.2)),
        ));
        for (x, z) in [(-0.2, -0.2), (0.2, -0.2), (-0.2, 0.2), (0.2, 0.2)] {
            parts.push((
                h(&["chair_base", "regular_leg_base", "leg"]),
                cube(DVec3::new(x - 0.02, 0.0, z - 0.02), DVec3::new(x + 0.02, 0.4, z + 0.02)),
            ));
        }
        parts.push((
            h(&["chair_base", "regular_leg_base", "bar_stretcher"]),
            cube(DVec3::new(-0.2, 0.1, -0.01), DVec3::new(0.2, 0.12, 0.01)),
        ));
        let to_write: Vec<PartToWrite> = parts.iter().map(|(h, m)| PartToWrite { hierarchy: h, mesh: m }).collect();
        let meta = Meta { anno_id: "fixture".into(), model_id: "none".into(), model_cat: "Chair".into() };
        write_shape(dir, &meta, &to_write, &[]).unwrap();
    }

    #[test]
    fn level_selection_splits_the_base_only() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("fixture");
        write_fixture_chair(&dir);
        let shape = read_shape(&dir).unwrap();
        let names: Vec<&str> = shape.parts.iter().map(|p| p.name.as_str()).collect();
        assert_eq!(names, ["chair_seat", "chair_back", "leg", "leg", "leg", "leg", "bar_stretcher"]);
        assert_eq!(shape.category, "chair");
        // Labels are the part indices.
        for (i, p) in shape.parts.iter().enumerate() {
            assert!(p.mesh.face_parts.iter().all(|&l| l == i as u32));
        }
        // A lamp with the same tree keeps the base whole.
        let roots: Vec<Node> = serde_json::from_slice(&std::fs::read(dir.join("result.json")).unwrap()).unwrap();
        let lamp = select_parts(&roots[0], "lamp");
        assert_eq!(
            lamp.iter().map(|n| n.name.as_str()).collect::<Vec<_>>(),
            ["chair_seat", "chair_back", "chair_base"]
        );
        assert_eq!(lamp[2].all_objs().len(), 5);
    }

    #[test]
    fn bad_shapes_are_refused_with_the_shape_named() {
        let tmp = tempfile::tempdir().unwrap();
        let dir = tmp.path().join("fixture");
        write_fixture_chair(&dir);
        // A missing part file.
        std::fs::remove_file(dir.join("objs/new-3.obj")).unwrap();
        let e = read_shape(&dir).unwrap_err().to_string();
        assert!(e.contains("fixture") && e.contains("new-3.obj"), "{e}");
        // An empty part file.
        std::fs::write(dir.join("objs/new-3.obj"), "").unwrap();
        let e = read_shape(&dir).unwrap_err().to_string();
        assert!(e.contains("no surface"), "{e}");
        // A malformed one.
        std::fs::write(dir.join("objs/new-3.obj"), "v 0 0 0\nf 1 2 3\n").unwrap();
        assert!(read_shape(&dir).unwrap_err().to_string().contains("new-3.obj"));
        // Files outside the shape: named by the tree, or linked into objs/.
        let outside = tmp.path().join("outside.obj");
        std::fs::write(&outside, neuform_geometry::io::obj_to_bytes(&cube(DVec3::ZERO, DVec3::ONE))).unwrap();
        std::fs::remove_file(dir.join("objs/new-3.obj")).unwrap();
        let tree = std::fs::read_to_string(dir.join("result_after_merging.json")).unwrap();
        std::fs::write(dir.join("result_after_merging.json"), tree.replace("\"new-3\"", "\"../../outside\"")).unwrap();
        let e = read_shape(&dir).unwrap_err().to_string();
        assert!(e.contains("\"../../outside\" is not a file of the shape's objs/ folder"), "{e}");
        std::fs::write(dir.join("result_after_merging.json"), tree).unwrap();
        std::os::unix::fs::symlink(&outside, dir.join("objs/new-3.obj")).unwrap();
        let e = read_shape(&dir).unwrap_err().to_string();
        assert!(e.contains("\"new-3\" is not a file of the shape's objs/ folder"), "{e}");
        // A shape with one part.
        let one = tmp.path().join("one");
        let m = cube(DVec3::ZERO, DVec3::ONE);
        let h = vec!["chair_seat".to_string()];
        write_shape(
            &one,
            &Meta { anno_id: "one".into(), model_id: String::new(), model_cat: "chair".into() },
            &[PartToWrite { hierarchy: &h, mesh: &m }],
            &[],
        )
        .unwrap();
        assert!(read_shape(&one).unwrap_err().to_string().contains("at least 2 parts"));
        // Writing over an existing shape is refused and leaves it intact.
        assert!(write_shape(
            &one,
            &Meta { anno_id: "one".into(), model_id: String::new(), model_cat: "chair".into() },
            &[PartToWrite { hierarchy: &h, mesh: &m }],
            &[]
        )
        .is_err());
        assert!(one.join("meta.json").exists());
        let leftovers: Vec<_> = std::fs::read_dir(tmp.path())
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.file_name().to_string_lossy().starts_with(".partial"))
            .collect();
        assert!(leftovers.is_empty(), "no half-written folders remain");
    }
}
