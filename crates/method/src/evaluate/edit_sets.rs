//! The edits the protocols make: the generator edits of each category
//! (one per shape, or every applicable hard one).

use crate::edit::{Edit, EditFile, PartRef, Pivot};
use neuform_geometry::Cuboid;

/// The edits the generator's shapes are scored on, by category: named,
/// each applicable when the shape has the parts it names.
pub fn generator_edits(category: &str) -> Vec<(&'static str, EditFile)> {
    let e = |parts: &[&str], f: &dyn Fn(&mut Edit)| {
        let mut edit =
            Edit { parts: parts.iter().map(|p| PartRef::Name(p.to_string())).collect(), ..Default::default() };
        f(&mut edit);
        edit
    };
    let file = |edits: Vec<Edit>| EditFile { edits };
    match category {
        "chair" => vec![
            (
                "longer legs",
                file(vec![e(&["leg"], &|x| {
                    x.scale = Some([1.0, 1.3, 1.0]);
                    x.pivot = Pivot::Named("top".into());
                })]),
            ),
            (
                "taller back",
                file(vec![e(&["chair_back"], &|x| {
                    x.scale = Some([1.0, 1.25, 1.0]);
                    x.pivot = Pivot::Named("bottom".into());
                })]),
            ),
            ("wider seat and back", file(vec![e(&["chair_seat", "chair_back"], &|x| x.scale = Some([1.2, 1.0, 1.0]))])),
            ("back raised", file(vec![e(&["chair_back"], &|x| x.translate = Some([0.0, 0.08, 0.0]))])),
        ],
        "table" => vec![
            (
                "longer legs",
                file(vec![e(&["leg"], &|x| {
                    x.scale = Some([1.0, 1.3, 1.0]);
                    x.pivot = Pivot::Named("top".into());
                })]),
            ),
            ("wider top", file(vec![e(&["table_top"], &|x| x.scale = Some([1.25, 1.0, 1.15]))])),
            (
                "taller sides",
                file(vec![e(&["vertical_side_panel"], &|x| {
                    x.scale = Some([1.0, 1.25, 1.0]);
                    x.pivot = Pivot::Named("top".into());
                })]),
            ),
            (
                "thicker top",
                file(vec![e(&["table_top"], &|x| {
                    x.scale = Some([1.0, 1.6, 1.0]);
                    x.pivot = Pivot::Named("bottom".into());
                })]),
            ),
        ],
        "lamp" => vec![
            (
                "taller pole",
                file(vec![e(&["lamp_body"], &|x| {
                    x.scale = Some([1.0, 1.3, 1.0]);
                    x.pivot = Pivot::Named("bottom".into());
                })]),
            ),
            ("bigger shade", file(vec![e(&["lamp_unit"], &|x| x.scale = Some([1.25, 1.25, 1.25]))])),
        ],
        _ => Vec::new(),
    }
}

/// The harder edits (stronger stretches, moves and turns, several per
/// shape) that a user makes in the Studio: each applicable one is scored
/// on every shape. `cuboids` and `names` are the shape's, so that a
/// mirrored pair (arms) can be moved apart.
pub fn hard_edits(category: &str, names: &[String], cuboids: &[Cuboid]) -> Vec<(String, EditFile)> {
    let by_name = |parts: &[&str]| parts.iter().map(|p| PartRef::Name(p.to_string())).collect::<Vec<_>>();
    let stretch = |parts: &[&str], scale: [f64; 3], pivot: &str| Edit {
        parts: by_name(parts),
        scale: Some(scale),
        pivot: Pivot::Named(pivot.into()),
        ..Default::default()
    };
    let one = |label: &str, e: Edit| (label.to_string(), EditFile { edits: vec![e] });
    let mut out = match category {
        "chair" => vec![
            one("legs 1.5x", stretch(&["leg"], [1.0, 1.5, 1.0], "top")),
            one("legs 1.7x", stretch(&["leg"], [1.0, 1.7, 1.0], "top")),
            one("back 1.3x taller", stretch(&["chair_back"], [1.0, 1.3, 1.0], "bottom")),
            one(
                "back up 0.12, tilted 12 degrees",
                Edit {
                    parts: by_name(&["chair_back"]),
                    translate: Some([0.0, 0.12, 0.0]),
                    rotate: Some(crate::edit::Rotation { axis: [1.0, 0.0, 0.0], degrees: -12.0 }),
                    pivot: Pivot::Named("bottom".into()),
                    ..Default::default()
                },
            ),
            one("seat 1.3x wider", stretch(&["chair_seat"], [1.3, 1.0, 1.0], "center")),
        ],
        "table" => vec![
            one("legs 1.5x", stretch(&["leg"], [1.0, 1.5, 1.0], "top")),
            one("top 1.3x", stretch(&["table_top"], [1.3, 1.0, 1.3], "center")),
        ],
        "lamp" => vec![
            one("pole 1.5x", stretch(&["lamp_body"], [1.0, 1.5, 1.0], "bottom")),
            one("shade 1.3x", stretch(&["lamp_unit"], [1.3, 1.3, 1.3], "center")),
        ],
        _ => Vec::new(),
    };
    // Arms moved apart: the arm on the +x side outwards, its mirror partner the mirrored way.
    if category == "chair" {
        let arm = (0..names.len())
            .filter(|&i| names[i] == "chair_arm" && i < cuboids.len() && cuboids[i].center.x > 0.0)
            .max_by(|&a, &b| cuboids[a].center.x.total_cmp(&cuboids[b].center.x));
        if let Some(i) = arm.filter(|&i| crate::edit::mirror_partner(cuboids, i).is_some_and(|j| j != i)) {
            out.push(one(
                "arms 0.08 further apart",
                Edit {
                    parts: vec![PartRef::Index(i)],
                    translate: Some([0.08, 0.0, 0.0]),
                    symmetric: true,
                    ..Default::default()
                },
            ));
        }
    }
    out.retain(|(_, f)| f.edits.iter().all(|e| crate::edit::resolve(&e.parts, names).is_ok()));
    out
}

/// The `k`-th applicable generator edit for a shape with parts `names`
/// (cycling through the category's list).
pub fn pick_edit(category: &str, names: &[String], k: usize) -> Option<(&'static str, EditFile)> {
    let applicable: Vec<_> = generator_edits(category)
        .into_iter()
        .filter(|(_, f)| {
            f.edits.iter().all(|e| e.parts.iter().all(|p| matches!(p, PartRef::Name(n) if names.contains(n))))
        })
        .collect();
    if applicable.is_empty() {
        return None;
    }
    let i = k % applicable.len();
    applicable.into_iter().nth(i)
}
