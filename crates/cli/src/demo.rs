//! `neuform demo`: a procedural chair overfitted, edited and mixed with
//! another's back, every result written and pictured, from a fresh clone.

use crate::method::{model_for, overfit_with_progress, write_result, ResultReport};
use anyhow::{bail, Result};
use clap::Args;
use neuform_data::prepare::PreparedShape;
use neuform_geometry::render::write_png;
use neuform_method::compose::{Composition, Placement, SwapSpec};
use neuform_method::edit::{EditFile, PartRef};
use neuform_method::overfit::{OverfitOptions, Overfitted};
use neuform_method::{BlendMode, MethodDefaults};
use std::path::PathBuf;
use std::time::Instant;

#[derive(Args)]
pub struct DemoArgs {
    /// Output folder for everything the demo makes.
    #[arg(long, default_value = "neuform-demo")]
    out: PathBuf,
    /// The chair to edit (a procedural seed; not one the shipped model was trained on).
    #[arg(long, default_value_t = 3)]
    seed: u64,
    /// The chair that gives its back.
    #[arg(long, default_value_t = 23)]
    donor_seed: u64,
    /// Overfitting steps per shape.
    #[arg(long, default_value_t = OverfitOptions::default().steps)]
    steps: usize,
    /// Steps of fitting each part's feature vector to the chair first (every weight frozen);
    /// 0: the encoder's alone, the paper's way.
    #[arg(long, default_value_t = OverfitOptions::default().latent_steps)]
    latent_steps: usize,
    /// Marching-cubes resolution.
    #[arg(long, default_value_t = 128)]
    resolution: usize,
    /// The generalizable model (a folder `neuform train` wrote); the shipped
    /// chair model by default: to see the demo with a model of your own.
    #[arg(long)]
    model: Option<PathBuf>,
    #[arg(long)]
    cuda: bool,
}

/// The demo's edit: longer legs (stretched down from their tops) and a taller back.
pub const DEMO_EDIT: &str = r#"# Longer legs, stretched down from their tops.
[[edit]]
parts = ["leg"]
scale = [1.0, 1.35, 1.0]
pivot = "top"

# A taller back, stretched up from its bottom.
[[edit]]
parts = ["chair_back"]
scale = [1.0, 1.3, 1.0]
pivot = "bottom"
"#;

pub fn run_demo(a: DemoArgs) -> Result<()> {
    let total = Instant::now();
    let out = &a.out;
    std::fs::create_dir_all(out)?;
    let mut timings: Vec<(String, f64)> = Vec::new();
    let mut time = |what: &str, start: Instant| {
        let s = start.elapsed().as_secs_f64();
        tracing::info!("{what}: {s:.1} s");
        timings.push((what.to_string(), s));
    };

    // 1. Two procedural chairs, prepared.
    let start = Instant::now();
    let mut shapes = Vec::new();
    for seed in [a.seed, a.donor_seed] {
        let dir = neuform_data::synth::synth_shape("chair", seed, &out.join("shapes"), 128)?;
        let part_shape = neuform_data::partnet::read_shape(&dir)?;
        let prepared =
            neuform_data::prepare::prepare_shape(&part_shape, &neuform_data::prepare::PrepareOptions::overfitting())?;
        shapes.push(prepared);
    }
    time("synthesise and prepare two chairs", start);
    let (shape, donor_shape) = (&shapes[0], &shapes[1]);
    for (s, role) in [(shape, "recipient"), (donor_shape, "donor")] {
        if !s.part_names.iter().any(|n| n == "chair_back") {
            bail!(
                "the {role} chair (seed {}) has no chair_back; pick another seed",
                if role == "donor" { a.donor_seed } else { a.seed }
            );
        }
    }
    if !shape.part_names.iter().any(|n| n == "leg") {
        bail!(
            "chair seed {} has no legs to stretch (its parts: {}); pick another --seed",
            a.seed,
            shape.part_names.join(", ")
        );
    }

    // 2. The model (the shipped one unless --model), and each chair overfitted.
    let generalizable = model_for(&a.model, "chair", a.cuda)?;
    let defaults = MethodDefaults::read(&generalizable.dir)?;
    let options =
        defaults.applied(OverfitOptions { steps: a.steps, latent_steps: a.latent_steps, ..Default::default() });
    let start = Instant::now();
    let overfitted = overfit_with_progress(&generalizable, shape, &options)?;
    time(
        &format!("overfit {} ({} steps, part features fitted {} steps first)", shape.id, a.steps, a.latent_steps),
        start,
    );
    overfitted.save(&out.join(format!("{}.overfit.safetensors", shape.id)))?;
    let start = Instant::now();
    let d = overfit_with_progress(&generalizable, donor_shape, &options)?;
    time(
        &format!("overfit {} ({} steps, part features fitted {} steps first)", donor_shape.id, a.steps, a.latent_steps),
        start,
    );
    d.save(&out.join(format!("{}.overfit.safetensors", donor_shape.id)))?;

    // 3. Reconstruction, the edit and the part swap.
    let start = Instant::now();
    let c = Composition::unedited(&generalizable, &overfitted, defaults.policy)?;
    let (recon, _) = write_result(&c, BlendMode::Parameters, a.resolution, &out.join("reconstruction"), &[])?;
    time("reconstruction: three meshes and pictures", start);
    let start = Instant::now();
    let edits: EditFile = toml::from_str(DEMO_EDIT).expect("the demo's edit parses");
    neuform_geometry::write_atomic(&out.join("edit.toml"), DEMO_EDIT.as_bytes())?;
    let (c, _) = Composition::edit(&generalizable, &overfitted, &edits, defaults.policy)?;
    let (edit, _) = write_result(&c, BlendMode::Parameters, a.resolution, &out.join("edit"), &[])?;
    time("edit: three meshes and pictures", start);
    let start = Instant::now();
    let back = vec![PartRef::Name("chair_back".into())];
    let swaps = [SwapSpec { donor: &d, parts: back.clone(), replace: back, placement: Placement::Fit }];
    let c = Composition::mix(&generalizable, &overfitted, &swaps, defaults.policy)?;
    let (mix, _) = write_result(&c, BlendMode::Parameters, a.resolution, &out.join("mix"), &[])?;
    time("mix: three meshes and pictures", start);

    // 4. Pictures of the inputs, and the report.
    for s in &shapes {
        let mut scene = neuform_geometry::render::Scene::default();
        scene.add_mesh_by_part(&s.surface);
        for cuboid in &s.cuboids {
            scene.add_cuboid(cuboid, [90, 90, 90]);
        }
        write_png(&out.join(format!("{}.png", s.id)), &neuform_geometry::render::render_sheet(&scene, 320))?;
    }
    let report = demo_report(
        &a,
        shape,
        donor_shape,
        [&overfitted, &d],
        [("reconstruction", &recon), ("edit", &edit), ("mix", &mix)],
        &timings,
        total.elapsed().as_secs_f64(),
    );
    neuform_geometry::write_atomic(&out.join("report.md"), report.as_bytes())?;
    tracing::info!("demo finished in {:.0} s: {}", total.elapsed().as_secs_f64(), out.join("report.md").display());
    Ok(())
}

fn demo_report(
    a: &DemoArgs,
    shape: &PreparedShape,
    donor: &PreparedShape,
    overfits: [&Overfitted; 2],
    results: [(&str, &ResultReport); 3],
    timings: &[(String, f64)],
    total: f64,
) -> String {
    use std::fmt::Write;
    let mut s = String::new();
    let _ = writeln!(s, "# NeuForm demo\n");
    let _ = writeln!(s, "Chair `{}` (parts: {}) is overfitted, edited (longer legs, a taller back: `edit.toml`), and given the back of chair `{}` (parts: {}).\n", shape.id, shape.part_names.join(", "), donor.id, donor.part_names.join(", "));
    let _ =
        writeln!(s, "Pictures of the inputs: `{}.png`, `{}.png` (surfaces with their cuboids).\n", shape.id, donor.id);
    let _ = writeln!(s, "In each of `reconstruction/`, `edit/` and `mix/`: `generalizable.*`, `neuform.*` and `overfitted.*` (OBJ, PLY, GLB), `comparison.png` (columns: generalizable, NeuForm, overfitted; rows: three-quarter and side view), `lambda_surface.png` (NeuForm's surface coloured by the blending factor: blue = overfitted, red = generalizable) and `lambda_slices.png` (the field in three axis slices through the changed parts, the shape's inside darkened, its outline black).\n");
    let _ = writeln!(s, "## Overfitting\n");
    let _ = writeln!(s, "| shape | steps | seconds | IoU before | IoU after | training points | joint points left out |\n|---|---|---|---|---|---|---|");
    for overfitted in overfits {
        let r = &overfitted.record;
        let _ = writeln!(
            s,
            "| {} | {} | {:.1} | {:.3} | {:.3} | {} | {} |",
            r.shape_id,
            r.options.steps,
            r.seconds,
            r.iou_before,
            r.iou_after,
            r.training_points,
            r.joint_points_left_out
        );
    }
    let threshold = overfits[0].record.options.joint_threshold;
    let points = if threshold > 1.0 {
        "every training point, the joints' included".to_string()
    } else {
        format!("the training points whose blending factor lambda is below {threshold}")
    };
    let _ = writeln!(
        s,
        "\nIoU on {points}: before = the generalizable network, after = the overfitted one. NeuForm blends with \
         policy `{}`. Both as the model folder's `method.toml` asks (the paper's where it has none).\n",
        results[0].1.policy
    );
    let _ = writeln!(s, "## Meshes (marching cubes at {}^3)\n", a.resolution);
    let _ = writeln!(
        s,
        "| result | changed parts | variant | triangles | field evaluations | seconds |\n|---|---|---|---|---|---|"
    );
    for (name, r) in results {
        for (v, tri, ev, secs) in &r.meshes {
            let _ = writeln!(
                s,
                "| {name} | {} | {v} | {tri} | {ev} | {secs:.1} |",
                if r.changed_parts.is_empty() { "none".to_string() } else { r.changed_parts.join(", ") }
            );
        }
    }
    let _ = writeln!(s, "\n## Timings\n\n| step | seconds |\n|---|---|");
    for (what, secs) in timings {
        let _ = writeln!(s, "| {what} | {secs:.1} |");
    }
    let _ = writeln!(s, "| total | {total:.1} |");
    s
}
