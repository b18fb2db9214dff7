//! Random edits for edit-supervised training of the generalizable network.

use super::file::{Edit, EditFile, Pivot, Rotation};
use super::parts::{mirror_partner, PartRef};
use neuform_geometry::Cuboid;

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
