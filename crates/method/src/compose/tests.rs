use super::*;
use crate::edit::PartRef;
use crate::output::cuboid_reach as reach;
use glam::DVec3;
use neuform_geometry::Cuboid;

#[test]
fn variants_are_read_by_their_names() {
    for v in Variant::ALL {
        assert_eq!(v.name().parse::<Variant>(), Ok(v));
    }
    let names: std::collections::HashSet<&str> = Variant::ALL.iter().map(|v| v.name()).collect();
    assert_eq!(names.len(), Variant::ALL.len(), "one name per variant");
    let e = "sideways".parse::<Variant>().unwrap_err();
    assert!(e.contains("sideways") && e.contains("generalizable"), "{e}");
}

const RECIPE: &str = r#"recipient = "a.safetensors"

[[swap]]
donor = "b.safetensors"
parts = ["chair_back"]
replace = ["chair_back"]

[[swap]]
donor = "c.safetensors"
parts = [0, 1]
replace = ["leg"]
placement = "donor"

[[edit]]
parts = [{ shape = 2, part = 1 }]
scale = [1.0, 1.2, 1.0]
"#;

#[test]
fn a_mix_recipe_is_a_composition_spec_and_writes_back_the_same() {
    let spec: CompositionSpec<String> = toml::from_str(RECIPE).unwrap();
    assert_eq!(spec.shapes().collect::<Vec<_>>(), ["a.safetensors", "b.safetensors", "c.safetensors"]);
    assert_eq!(spec.swaps[0].placement, Placement::Fit);
    assert_eq!(spec.swaps[1].placement, Placement::Donor);
    assert_eq!(spec.edits[0].parts, [PartRef::Source(PartSource { shape: 2, part: 1 })]);
    let again: CompositionSpec<String> = toml::from_str(&toml::to_string_pretty(&spec).unwrap()).unwrap();
    assert_eq!(again, spec);
    // Shapes renamed keep everything else; a failing rename stops at the first error.
    let lengths = spec.map(|s| s.len());
    assert_eq!(lengths.recipient, 13);
    assert_eq!(lengths.swaps[1].parts, spec.swaps[1].parts);
    assert_eq!(lengths.edits, spec.edits);
    let failed = spec.try_map(|s| if s.starts_with('b') { Err(s.clone()) } else { Ok(()) });
    assert_eq!(failed.unwrap_err(), "b.safetensors");
    // An edit-only spec writes no empty swap list; unknown keys are refused.
    let alone = toml::to_string_pretty(&CompositionSpec::of("a.safetensors".to_string())).unwrap();
    assert_eq!(alone.trim(), r#"recipient = "a.safetensors""#);
    let e = toml::from_str::<CompositionSpec<String>>("recipient = \"a\"\nswaps = []\n").unwrap_err();
    assert!(e.to_string().contains("swaps"), "{e}");
}

#[test]
fn a_part_without_origin_counts_as_changed() {
    let c = Cuboid::axis_aligned(DVec3::ZERO, DVec3::ONE);
    let kept = ComposedPart::kept(3, c, "leg".into());
    assert_eq!((kept.source(), kept.origin(), kept.changed()), (PartSource { shape: 0, part: 3 }, Some(3), false));
    let foreign = ComposedPart::new(PartSource { shape: 1, part: 0 }, c, "leg".into(), None, false);
    assert!(foreign.changed());
}

#[test]
fn reach_is_the_farthest_corner_with_a_margin_and_infinite_for_nan() {
    let c = Cuboid::axis_aligned(DVec3::new(0.5, 0.0, 0.0), DVec3::new(0.2, 0.4, 0.2));
    assert!((reach(&c) - (0.6 + 0.05)).abs() < 1e-12);
    let nan = Cuboid { center: DVec3::new(f64::NAN, 0.0, 0.0), ..c };
    assert_eq!(reach(&nan), f64::INFINITY);
}
