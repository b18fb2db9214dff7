use super::file::MIRROR;
use super::*;
use glam::DVec3;
use neuform_geometry::Cuboid;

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
