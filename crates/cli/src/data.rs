//! `neuform data ...`: synthesis, preparation and pictures of shapes.

use anyhow::{bail, Context, Result};
use clap::{Args, Subcommand};
use indicatif::{MultiProgress, ParallelProgressIterator, ProgressBar, ProgressStyle};
use neuform_data::import::{import_shape, Axis, ImportOptions};
use neuform_data::partnet::{list_shapes, read_shape};
use neuform_data::prepare::PrepareOptions;
use neuform_data::procedural::CATEGORIES;
use neuform_data::synth::synth_shape;
use neuform_geometry::obb::oriented_bounding_box;
use neuform_geometry::render::{part_color, render_sheet, write_png, Scene};
use rayon::prelude::*;
use std::path::PathBuf;

#[derive(Subcommand)]
pub enum DataCommand {
    /// Generate procedural furniture in PartNet's layout, with exact ground truth.
    ///
    /// Each shape is a smooth union of parts with shape-specific fine detail;
    /// its generator parameters are stored in procedural.json beside the
    /// PartNet files, so that its exact SDF (and that of any edit of it) can
    /// be evaluated. Shapes are named `<category>-<seed>`; existing ones are kept.
    Synth(SynthArgs),
    /// Prepare shape folders (PartNet layout, real or procedural) into training samples.
    Prepare(PrepareArgs),
    /// Render a shape's parts (coloured) and cuboids from four views into a PNG.
    Show(ShowArgs),
    /// Make a shape folder (PartNet's layout) from your own part-segmented mesh.
    ///
    /// The parts are the file's own: OBJ objects or groups (`o`/`g`), glTF
    /// or GLB nodes (their transforms applied), PLY face labels (a face
    /// property `part`), or, given a folder, one mesh file per part (named
    /// by the file). Parts of one name are one part. Names are matched to
    /// PartNet's by their words (`Leg.003` -> leg, `ArmRest_L` -> chair_arm,
    /// `BackRest` -> chair_back, `TableTop` -> table_top); other names are
    /// kept as they are, and edits can name them. The result is the folder
    /// every other command takes, `import.json` beside it saying what was
    /// matched to what:
    ///
    ///   neuform data import chair.glb --category chair --out shapes/my-chair --png my-chair.png
    ///
    ///   neuform data prepare shapes/my-chair --out work/prepared
    ///
    ///   neuform overfit --shape work/prepared/my-chair --out work/my-chair.safetensors
    Import(ImportArgs),
}

#[derive(Args)]
pub struct ImportArgs {
    /// A mesh file (obj, glb, gltf, ply, stl) or a folder of one mesh file per part.
    mesh: PathBuf,
    /// The shape's category (chair, table, lamp or another): it decides
    /// which PartNet names the parts' names are matched to.
    #[arg(long)]
    category: String,
    /// The new shape folder (must not exist); its name is the shape's id.
    #[arg(long)]
    out: PathBuf,
    /// The file's up axis (+x, -x, +y, -y, +z, -z). glTF is +y; Blender's
    /// own frame is +z (its OBJ and glTF exporters turn it to +y).
    #[arg(long, default_value = "+y")]
    up: Axis,
    /// The direction the shape's front faces in the file (PartNet's and the
    /// shipped models' is +z).
    #[arg(long, default_value = "+z")]
    front: Axis,
    /// The most parts the model takes (the shipped models: 16).
    #[arg(long, default_value_t = 16)]
    max_parts: usize,
    /// With more parts than --max-parts, merge the smallest into their
    /// nearest part instead of refusing.
    #[arg(long)]
    merge_smallest: bool,
    /// Also draw the imported parts and their cuboids into this PNG.
    #[arg(long)]
    png: Option<PathBuf>,
}

#[derive(Args)]
pub struct SynthArgs {
    /// chair, table or lamp.
    #[arg(long)]
    category: String,
    /// How many shapes.
    #[arg(long, default_value_t = 8)]
    count: u64,
    /// The first seed; shapes get seeds seed, seed+1, ...
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Output folder (one sub-folder per shape).
    #[arg(long)]
    out: PathBuf,
    /// Marching-cubes cells along the shape's longest side for the part meshes.
    #[arg(long, default_value_t = 160)]
    resolution: usize,
    /// Shapes from real part layouts instead: a ShapeAssembly data folder
    /// (`<dir>/<category>/<id>.txt` programs and `<dir>/splits/`, as in
    /// `../shared/shapeassembly/`). --count programs of --split are picked in
    /// an order drawn from --seed; their boxes are named and filled with the
    /// generator's part geometry (shapes `<category>-sa<id>`).
    #[arg(long)]
    structures: Option<PathBuf>,
    /// The split list to pick programs from (with --structures).
    #[arg(long, default_value = "train", requires = "structures")]
    split: String,
    /// Annotation ids to leave out (with --structures), e.g. shapes kept for
    /// evaluation; repeat or separate with commas.
    #[arg(long, value_delimiter = ',', requires = "structures")]
    exclude: Vec<String>,
    /// Bend some backs' top rails in plan, as real rails curve (with
    /// --structures): a rail's box is then filled by a band of its height
    /// curving across its width and depth, its ends forward, instead of a
    /// plate arched upwards. Off by default, so that earlier synthesis
    /// commands make the shapes they made.
    #[arg(long, requires = "structures")]
    curved_rails: bool,
}

#[derive(Args)]
pub struct PrepareArgs {
    /// A folder of shape folders, or one shape folder.
    input: PathBuf,
    /// Output folder: one sub-folder per shape and a summary.json.
    #[arg(long)]
    out: PathBuf,
    /// Redo shapes whose samples are already up to date.
    #[arg(long)]
    force: bool,
    /// Base seed of the random sampling (per shape, mixed with its id).
    #[arg(long, default_value_t = 0)]
    seed: u64,
    /// Also prepare this many randomly edited configurations of every
    /// procedural shape (edit-supervised training): the original's part
    /// points, the edited cuboids, queries labelled by the exact edited
    /// shape. Each goes to `<out>/<shape>.edit-<k>/` with the edit that made
    /// it (`edit.toml`); `neuform train` trains on them and validates on
    /// those of its held-out shapes.
    #[arg(long, default_value_t = 0)]
    edited_per_shape: usize,
    #[command(flatten)]
    sampling: SamplingArgs,
}

/// How the near-surface query points are drawn (`neuform data prepare`, and
/// the shapes `neuform eval` prepares itself).
#[derive(Args, Clone)]
pub struct SamplingArgs {
    /// Standard deviations of the near-surface points' offsets from the
    /// surface, comma-separated, in equal shares; `0.05` alone is the paper's.
    #[arg(long, value_delimiter = ',', default_values_t = PrepareOptions::default().near_sigmas)]
    pub near_sigmas: Vec<f64>,
    /// The share of near-surface points split equally over the parts' pieces
    /// of the surface, so that small and thin parts get points and their
    /// ends are learnt where they are; the rest by area (0 is the paper's).
    #[arg(long, default_value_t = PrepareOptions::default().near_part_share)]
    pub near_part_share: f64,
    /// The share of the near-surface set drawn instead uniformly inside the
    /// parts' cuboids (grown 10% each side), equally over the parts, so that
    /// training sees where a part leaves its box empty (a rail over a
    /// splat, spindles, a curved sheet in a deep box); 0 is the paper's.
    /// With --near-part-share, at most 1 in all.
    #[arg(long, default_value_t = PrepareOptions::default().near_cuboid_share)]
    pub near_cuboid_share: f64,
    /// How many near-surface query points each shape gets (the uniform
    /// ones stay as they are). Default: 50,000 for `data prepare` (a
    /// training set), 200,000 where a shape is prepared to be overfitted
    /// (`neuform eval`, as the Studio and the demo do). Overfitting draws
    /// every step from one shape's set, so for a shape you will give to
    /// `neuform overfit`, prepare it with `--near-points 200000`: the
    /// overfitted network then learns the shape rather than its samples.
    #[arg(long)]
    pub near_points: Option<usize>,
    /// How many query points each shape gets uniformly in the normalised
    /// cube, labelled like the rest. Away from the surface these are all
    /// that training and overfitting learn from: 50,000 leave about two
    /// within 0.04 of any point. Eight times as many neither cleared the
    /// specks under the lamps' shades nor helped NeuForm on the harder lamp
    /// edits (all SDF 0.596 -> 0.622; README, "The lamp model's options,
    /// and the specks under its shades"). Default: the options' own (50,000
    /// wherever a shape is prepared).
    #[arg(long)]
    pub uniform_points: Option<usize>,
}

impl SamplingArgs {
    /// `options` with these sampling choices, checked.
    pub fn apply(&self, options: PrepareOptions) -> Result<PrepareOptions> {
        let options = PrepareOptions {
            near_sigmas: self.near_sigmas.clone(),
            near_part_share: self.near_part_share,
            near_cuboid_share: self.near_cuboid_share,
            near_points: self.near_points.unwrap_or(options.near_points),
            uniform_points: self.uniform_points.unwrap_or(options.uniform_points),
            ..options
        };
        options.check().map_err(anyhow::Error::msg)?;
        Ok(options)
    }
}

#[derive(Args)]
pub struct ShowArgs {
    /// A shape folder in PartNet's layout, or a prepared shape folder (then
    /// its watertight surface and cuboids, normalised, are drawn).
    shape: PathBuf,
    /// Where to write the PNG.
    #[arg(long)]
    png: PathBuf,
    /// Pixels per view.
    #[arg(long, default_value_t = 320)]
    size: usize,
    /// Leave out the part cuboids.
    #[arg(long)]
    no_cuboids: bool,
}

pub fn run(c: DataCommand) -> Result<()> {
    match c {
        DataCommand::Synth(a) => synth(a),
        DataCommand::Prepare(a) => prepare(a),
        DataCommand::Show(a) => show(a),
        DataCommand::Import(a) => import(a),
    }
}

fn import(a: ImportArgs) -> Result<()> {
    let options = ImportOptions {
        up: a.up,
        front: a.front,
        max_parts: a.max_parts,
        merge_smallest: a.merge_smallest,
        ..ImportOptions::new(&a.category)
    };
    let report = import_shape(&a.mesh, &a.out, &options)?;
    for m in &report.merged {
        tracing::info!("merged {:?} into {:?}", m.part, m.into);
    }
    let named: Vec<String> = report
        .parts
        .iter()
        .map(|p| if p.source == p.name { p.name.clone() } else { format!("{} -> {}", p.source, p.name) })
        .collect();
    tracing::info!("{} -> {} ({} parts: {})", a.mesh.display(), a.out.display(), report.parts.len(), named.join(", "));
    if let Some(png) = a.png {
        show(ShowArgs { shape: a.out, png, size: 320, no_cuboids: false })?;
    }
    Ok(())
}

/// Every progress bar of the process draws through this one set, so that bars
/// of work running side by side (evaluation's shapes in parallel) stack
/// instead of overwriting each other; log lines go through its `suspend`.
pub fn bars() -> &'static MultiProgress {
    static BARS: std::sync::OnceLock<MultiProgress> = std::sync::OnceLock::new();
    BARS.get_or_init(MultiProgress::new)
}

pub fn progress(len: u64, what: &str) -> ProgressBar {
    let bar = bars().add(ProgressBar::new(len));
    bar.set_style(
        ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} {elapsed_precise} eta {eta}")
            .unwrap()
            .progress_chars("=> "),
    );
    bar.set_message(what.to_string());
    bar
}

fn synth(a: SynthArgs) -> Result<()> {
    if !CATEGORIES.contains(&a.category.as_str()) {
        bail!("unknown category {:?}: expected one of {}", a.category, CATEGORIES.join(", "));
    }
    if a.resolution < 16 {
        bail!("--resolution {} is too coarse to mesh thin parts (use 64 or more)", a.resolution);
    }
    let start = std::time::Instant::now();
    // Each job: what to call it in an error, and the shape folder it makes.
    fn run_all<T: Sync>(
        items: &[T],
        job: impl Fn(&T) -> (String, Result<PathBuf, neuform_data::DataError>) + Sync + Send,
    ) -> Vec<(String, Result<PathBuf, neuform_data::DataError>)> {
        let bar = progress(items.len() as u64, "synth");
        let r = items.par_iter().progress_with(bar.clone()).map(job).collect();
        bar.finish_and_clear();
        r
    }
    let results = match &a.structures {
        Some(dir) => {
            let programs =
                neuform_data::synth::pick_structures(dir, &a.category, &a.split, &a.exclude, a.count as usize, a.seed)?;
            if programs.is_empty() {
                bail!("no {} programs in {} (split {})", a.category, dir.display(), a.split);
            }
            let style = neuform_data::procedural::structure::StructureStyle { curved_rails: a.curved_rails };
            run_all(&programs, |p| {
                let r = neuform_data::synth::synth_structure(p, &a.category, a.seed, style, &a.out, a.resolution);
                (p.display().to_string(), r)
            })
        }
        None => {
            let seeds: Vec<u64> = (a.seed..a.seed + a.count).collect();
            run_all(&seeds, |&s| (format!("seed {s}"), synth_shape(&a.category, s, &a.out, a.resolution)))
        }
    };
    let mut failed = 0;
    for (s, r) in &results {
        if let Err(e) = r {
            failed += 1;
            tracing::error!("{s}: {e}");
        }
    }
    tracing::info!(
        "{} {} shapes in {} ({:.1} s){}",
        results.len() - failed,
        a.category,
        a.out.display(),
        start.elapsed().as_secs_f64(),
        if failed > 0 { format!(", {failed} failed") } else { String::new() }
    );
    if failed == results.len() && failed > 0 {
        bail!("no shape could be generated");
    }
    Ok(())
}

fn prepare(a: PrepareArgs) -> Result<()> {
    let dirs = list_shapes(&a.input)?;
    if dirs.is_empty() {
        bail!("{} holds no shape folders (folders with a meta.json)", a.input.display());
    }
    let options = a.sampling.apply(PrepareOptions { seed: a.seed, force: a.force, ..Default::default() })?;
    let bar = progress(dirs.len() as u64, "prepare");
    let sampler = neuform_method::edit::edited_configuration;
    let edited = neuform_data::prepare::EditedVariants { per_shape: a.edited_per_shape, sample: &sampler };
    let edited = (a.edited_per_shape > 0).then_some(&edited);
    let summary = neuform_data::prepare::prepare_all(&dirs, &a.out, &options, edited, &|| bar.inc(1))?;
    bar.finish_and_clear();
    for s in &summary.skipped {
        tracing::warn!("skipped {}: {}", s.shape, s.reason);
    }
    tracing::info!(
        "{} prepared, {} edited configurations ({} up to date, {} skipped) into {} in {:.1} s",
        summary.prepared.len(),
        summary.edited,
        summary.cached,
        summary.skipped.len(),
        a.out.display(),
        summary.seconds
    );
    if summary.prepared.is_empty() && summary.cached == 0 {
        bail!(
            "every one of the {} shapes was skipped (reasons above and in {}): nothing to train or evaluate on",
            summary.skipped.len(),
            a.out.join("summary.json").display()
        );
    }
    Ok(())
}

fn show(a: ShowArgs) -> Result<()> {
    if a.shape.join("samples.safetensors").exists() {
        return show_prepared(a);
    }
    let shape = read_shape(&a.shape).with_context(|| format!("reading {}", a.shape.display()))?;
    let mut scene = Scene::default();
    let mesh = shape.mesh();
    scene.add_mesh_by_part(&mesh);
    if !a.no_cuboids {
        for (i, p) in shape.parts.iter().enumerate() {
            if let Some(c) = oriented_bounding_box(&p.mesh.vertices) {
                let col = part_color(i as u32).map(|v| (v as f64 * 0.45) as u8);
                scene.add_cuboid(&c, col);
            }
        }
    }
    let img = render_sheet(&scene, a.size);
    write_png(&a.png, &img)?;
    let names: Vec<&str> = shape.parts.iter().map(|p| p.name.as_str()).collect();
    tracing::info!(
        "{} ({}, {} parts: {}) -> {}",
        shape.id,
        shape.category,
        shape.parts.len(),
        names.join(", "),
        a.png.display()
    );
    Ok(())
}

fn show_prepared(a: ShowArgs) -> Result<()> {
    let p = neuform_data::prepare::load(&a.shape)?;
    let mut scene = Scene::default();
    scene.add_mesh_by_part(&p.surface);
    if !a.no_cuboids {
        for (i, c) in p.cuboids.iter().enumerate() {
            scene.add_cuboid(c, part_color(i as u32).map(|v| (v as f64 * 0.45) as u8));
        }
    }
    write_png(&a.png, &render_sheet(&scene, a.size))?;
    let inside =
        p.uniform.occupancy.iter().filter(|&&o| o == 1).count() as f64 / p.uniform.occupancy.len().max(1) as f64;
    let near_inside =
        p.near.occupancy.iter().filter(|&&o| o == 1).count() as f64 / p.near.occupancy.len().max(1) as f64;
    tracing::info!(
        "{} (prepared {}, {} parts, {} points per part; inside: {:.1}% of uniform, {:.1}% of near-surface queries) -> {}",
        p.id, p.source, p.cuboids.len(), p.part_points.first().map(Vec::len).unwrap_or(0), inside * 100.0, near_inside * 100.0, a.png.display()
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use clap::{CommandFactory, Parser};
    use neuform_data::prepare::OVERFITTING_NEAR_POINTS;

    #[derive(Parser)]
    struct Probe {
        #[command(flatten)]
        sampling: SamplingArgs,
    }

    /// `n` as the help text writes it: 200000 -> "200,000".
    fn with_commas(n: usize) -> String {
        let digits = n.to_string();
        let mut out = String::new();
        for (i, c) in digits.chars().enumerate() {
            if i > 0 && (digits.len() - i).is_multiple_of(3) {
                out.push(',');
            }
            out.push(c);
        }
        out
    }

    /// The `--near-points` help writes both defaults out; it must name the
    /// counts the code uses, not ones it used to.
    #[test]
    fn near_points_help_names_the_defaults_in_use() {
        assert_eq!(with_commas(1_234_567), "1,234,567");
        let help = Probe::command().render_long_help().to_string();
        for n in [PrepareOptions::default().near_points, OVERFITTING_NEAR_POINTS] {
            assert!(help.contains(&with_commas(n)), "the --near-points help does not name {n}:\n{help}");
        }
        assert!(help.contains(&format!("--near-points {OVERFITTING_NEAR_POINTS}")), "{help}");
        let uniform = with_commas(PrepareOptions::default().uniform_points);
        assert!(
            help.contains(&format!("{uniform} leave")),
            "the --uniform-points help does not name {uniform}:\n{help}"
        );
    }

    /// `--uniform-points` reaches the options; left out, the options are
    /// the ones given, whatever their count (so that existing samples keep
    /// their hash); 0 is refused, not a set that overfitting cannot draw
    /// from.
    #[test]
    fn uniform_points_reach_the_options_and_none_is_refused() {
        let apply = |args: &[&str], options| Probe::try_parse_from(args).unwrap().sampling.apply(options);
        let overfitting = PrepareOptions::overfitting();
        assert_eq!(apply(&["probe"], overfitting.clone()).unwrap(), overfitting);
        assert_eq!(
            apply(&["probe", "--uniform-points", "400000"], overfitting.clone()).unwrap().uniform_points,
            400_000
        );
        let few = PrepareOptions { uniform_points: 2000, ..PrepareOptions::overfitting() };
        assert_eq!(apply(&["probe"], few.clone()).unwrap(), few);
        let refused = apply(&["probe", "--uniform-points", "0"], overfitting).unwrap_err().to_string();
        assert!(refused.contains("uniform points"), "{refused}");
    }
}
