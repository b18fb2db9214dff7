//! `neuform`: the command-line tool. Each subcommand is a thin layer over
//! the library crates; see `neuform --help`.

mod bench;
mod data;
mod demo;
mod eval;
mod method;
mod model;
mod studio;

use clap::{Parser, Subcommand};

#[derive(Parser)]
#[command(
    name = "neuform",
    version,
    about = "NeuForm: part-based shape editing by adaptive overfitting",
    long_about = "NeuForm (Lin et al., \"Adaptive Overfitting for Neural Shape Editing\") edits part-based shapes \
by blending a generalizable and an overfitted occupancy network per query point.\n\n\
Start with data:\n  neuform data synth --category chair --count 8 --out work/chairs\n  \
neuform data show work/chairs/chair-000000 --png work/chair.png\n  \
neuform data prepare work/chairs --out work/chairs-prepared\n\n\
Set RUST_LOG=debug for more detail in the logs."
)]
struct Cli {
    /// Precision of the networks' matrix products: f32, or bf16 on the CPU's
    /// matrix units (float32 weights, norms and sums; mixed precision). On a
    /// CPU with AMX, bf16 doubles the paper preset's inference and makes the
    /// small preset's blended evaluation up to 1.25x faster, with logits
    /// within about 0.7 of f32's (BENCHMARKS.md); on one without bfloat16
    /// products (AVX-512 BF16) it is several times slower. f32 is exact and
    /// the default.
    #[arg(long, global = true, default_value = "f32", value_parser = parse_precision)]
    precision: neuform_model::precision::Precision,
    #[command(subcommand)]
    command: Command,
}

fn parse_precision(s: &str) -> Result<neuform_model::precision::Precision, String> {
    neuform_model::precision::Precision::parse(s).ok_or_else(|| format!("{s:?}: expected f32 or bf16"))
}

#[derive(Subcommand)]
enum Command {
    /// Make, look at and prepare part-annotated shapes.
    #[command(subcommand)]
    Data(data::DataCommand),
    /// Train the generalizable network on prepared shapes.
    Train(model::TrainArgs),
    /// Reconstruct a prepared shape with a trained network (mesh + PNG).
    Reconstruct(model::ReconstructArgs),
    /// Overfit the generalizable network to one prepared shape (f^x and f^o fine-tuned, part latents frozen).
    Overfit(method::OverfitArgs),
    /// Edit an overfitted shape (translate, scale, rotate parts) and write NeuForm's, the generalizable and the overfitted meshes with pictures.
    Edit(method::EditArgs),
    /// Put parts of other overfitted shapes in place of a shape's parts, blended as NeuForm does.
    Mix(method::MixArgs),
    /// The whole story on two procedural chairs with the shipped model: overfit, edit, swap a part; meshes, pictures and a report.
    Demo(demo::DemoArgs),
    /// Measure quality: edits scored against exact ground truth.
    #[command(subcommand)]
    Eval(eval::EvalCommand),
    /// NeuForm Studio, the editor in your browser: pick a shape, drag its parts, mix parts of
    /// two shapes, save edits and meshes. Prints the address to open.
    Studio(studio::StudioArgs),
    /// Measure speed: winding numbers, marching cubes, synthesis and preparation, the network,
    /// the blend, where the time goes (profile) and the extraction drivers.
    Bench(bench::BenchArgs),
}

fn main() {
    tracing_subscriber::fmt()
        .with_env_filter(tracing_subscriber::EnvFilter::try_from_default_env().unwrap_or_else(|_| "info".into()))
        .with_writer(std::io::stderr)
        .with_target(false)
        .init();
    let cli = Cli::parse();
    neuform_model::precision::set(cli.precision);
    if cli.precision == neuform_model::precision::Precision::Bf16 && !neuform_model::precision::native_bf16() {
        tracing::warn!(
            "--precision bf16: this CPU has no native bfloat16 products (AVX-512 BF16 or AMX), so they are \
             emulated and run several times slower than f32; f32 is faster here"
        );
    }
    let result = match cli.command {
        Command::Data(c) => data::run(c),
        Command::Bench(b) => bench::run(b),
        Command::Train(a) => model::run_train(a),
        Command::Reconstruct(a) => model::run_reconstruct(a),
        Command::Overfit(a) => method::run_overfit(a),
        Command::Edit(a) => method::run_edit(a),
        Command::Mix(a) => method::run_mix(a),
        Command::Demo(a) => demo::run_demo(a),
        Command::Eval(c) => eval::run(c),
        Command::Studio(a) => studio::run(a),
    };
    if let Err(e) = result {
        eprintln!("error: {e:#}");
        std::process::exit(1);
    }
}
