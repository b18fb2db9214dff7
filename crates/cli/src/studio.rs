//! `neuform studio`: the local web editor.

use anyhow::Result;
use clap::Args;
use std::path::PathBuf;

#[derive(Args)]
pub struct StudioArgs {
    /// The data folder: shape folders in PartNet's layout (real or procedural), up to four levels deep.
    /// Procedural shapes made in the page, the cache (prepared shapes, overfitted networks,
    /// thumbnails, in `.neuform-studio/`) and saved edits go here; nothing outside it is read or written.
    #[arg(long, default_value = "studio-data")]
    data: PathBuf,
    /// The cache folder (default: DATA/.neuform-studio). Give one for a read-only data folder
    /// (saving edits then fails with a message; the rest works).
    #[arg(long)]
    cache: Option<PathBuf>,
    /// One generalizable model for every shape. Default: the shipped model of each shape's category
    /// (`models/chair`, `models/table`, `models/lamp`; the chair model for a category without one).
    #[arg(long)]
    model: Option<PathBuf>,
    /// Address to listen on. Loopback by default; anything else lets other machines edit your files.
    #[arg(long, default_value = "127.0.0.1")]
    host: std::net::IpAddr,
    /// Port (0: any free one; the address is printed).
    #[arg(long, default_value_t = 8080)]
    port: u16,
    /// Overfitting steps per shape (the background job).
    #[arg(long, default_value_t = neuform_method::OverfitOptions::default().steps)]
    steps: usize,
    /// Marching-cubes resolution of the preview while a gizmo is dragged.
    #[arg(long, default_value_t = 48)]
    preview_resolution: usize,
    /// Resolution of the mesh after the gizmo is released, and of saved meshes.
    #[arg(long, default_value_t = 128)]
    refined_resolution: usize,
    /// libtorch threads for extraction while nothing is being overfitted. Default: the machine's cores.
    #[arg(long)]
    threads: Option<usize>,
    /// The largest mesh file the page's Import takes, in MiB.
    #[arg(long, default_value_t = 64)]
    import_limit_mib: usize,
    #[command(flatten)]
    method: crate::method::MethodArgs,
    /// Steps of fitting each part's feature vector to the shape before overfitting (every weight
    /// frozen), from the encoder's: the paper's auto-decoder alternative, which gives the
    /// generalizable network, and so NeuForm's joints, the shape's own parts. 0: the encoder's alone.
    #[arg(long, default_value_t = neuform_method::OverfitOptions::default().latent_steps)]
    latent_steps: usize,
}

pub fn run(a: StudioArgs) -> Result<()> {
    let models = match a.model {
        Some(dir) => neuform_studio::engine::Models::One(dir),
        None => neuform_studio::engine::Models::PerCategory {
            folder: crate::model::shipped_models(),
            fallback: "chair".into(),
        },
    };
    neuform_studio::serve(neuform_studio::StudioOptions {
        data: a.data,
        cache: a.cache,
        models,
        host: a.host,
        port: a.port,
        overfit_steps: a.steps,
        preview_resolution: a.preview_resolution,
        refined_resolution: a.refined_resolution,
        threads: a.threads.unwrap_or_else(|| std::thread::available_parallelism().map_or(1, |n| n.get())),
        import_limit_mib: a.import_limit_mib,
        method: a.method.overrides(),
        latent_steps: a.latent_steps,
    })
}
