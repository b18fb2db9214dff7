//! NeuForm Studio: a local web editor for part-based shapes.
//!
//! `neuform studio` starts [`serve`]: an axum server on loopback that serves
//! the page (`web/`, embedded) and a JSON API ([`api`]). Everything that
//! touches networks runs on the [`engine`]'s thread; overfitting runs in the
//! background on a second one; paths go through [`paths::DataRoot`], which
//! keeps every read and write inside the data folder.

pub mod api;
pub mod assets;
pub mod engine;
pub mod paths;

use anyhow::Result;
use std::net::SocketAddr;
use std::path::PathBuf;
use std::sync::Arc;

#[derive(Clone, Debug)]
pub struct StudioOptions {
    pub data: PathBuf,
    /// Where prepared shapes, overfitted networks and thumbnails are kept (default: `data/.neuform-studio`).
    pub cache: Option<PathBuf>,
    /// The generalizable model of each shape.
    pub models: engine::Models,
    pub host: std::net::IpAddr,
    pub port: u16,
    pub overfit_steps: usize,
    pub preview_resolution: usize,
    pub refined_resolution: usize,
    /// libtorch threads for extraction while nothing is being overfitted
    /// (overfitting and extraction side by side get one each).
    pub threads: usize,
    /// The largest upload `/api/import` takes, in MiB.
    pub import_limit_mib: usize,
    /// The joint threshold overfitting leaves out points from, the
    /// blending field's policy and the kept ends of scaled parts, where the
    /// command line gave them; else each model folder's `method.toml`.
    pub method: neuform_method::MethodOverrides,
    /// Steps of fitting the part features before overfitting
    /// (`OverfitOptions::latent_steps`; 0: the encoder's).
    pub latent_steps: usize,
}

/// The application (model loaded, overfitter started) for `options`.
pub fn app(options: &StudioOptions) -> Result<axum::Router> {
    let root = paths::DataRoot::with_cache(&options.data, options.cache.as_deref())?;
    let fallback = options.models.fallback();
    if !neuform_model::checkpoint::is_model(&fallback) {
        anyhow::bail!("no model at {} (train one with `neuform train`, or pass --model)", fallback.display());
    }
    for (name, r) in [("preview", options.preview_resolution), ("refined", options.refined_resolution)] {
        if !(8..=256).contains(&r) {
            anyhow::bail!("the {name} resolution {r} must lie in 8..=256");
        }
    }
    // Extraction and overfitting run side by side on their own threads:
    // libtorch's default pool (a thread per core) in each would outnumber
    // the cores and spin-wait each other to a crawl.
    tch::set_num_threads(1);
    let overfit = neuform_method::OverfitOptions {
        steps: options.overfit_steps,
        latent_steps: options.latent_steps,
        ..Default::default()
    };
    let engine_options = engine::EngineOptions {
        models: options.models.clone(),
        overfit,
        max_resolution: 256,
        save_resolution: options.refined_resolution,
        threads: options.threads.max(1),
        method: options.method,
    };
    // A bad option or `method.toml` fails the start, not the first shape.
    engine_options.method_for(&fallback)?;
    let engine = engine::Engine::start(root.clone(), engine_options)?;
    let config = api::PageConfig {
        preview_resolution: options.preview_resolution,
        refined_resolution: options.refined_resolution,
        max_resolution: 256,
        overfit_steps: options.overfit_steps,
        model: options.models.describe(),
        categories: neuform_data::procedural::CATEGORIES.iter().map(|s| s.to_string()).collect(),
        import_limit_mib: options.import_limit_mib,
    };
    Ok(api::router(Arc::new(api::AppState::new(root, engine, config, options.host.is_loopback()))))
}

/// Serves until Ctrl-C. Prints the page's address on stdout (first line),
/// so that scripts can start the server on port 0 and read where it is.
pub fn serve(options: StudioOptions) -> Result<()> {
    if !options.host.is_loopback() {
        tracing::warn!(
            "serving on {}: anyone who can reach this machine can read and write the data folder {} through the editor",
            options.host,
            options.data.display()
        );
    }
    let app = app(&options)?;
    let runtime = tokio::runtime::Builder::new_multi_thread().worker_threads(2).enable_all().build()?;
    runtime.block_on(async move {
        let listener = tokio::net::TcpListener::bind(SocketAddr::new(options.host, options.port)).await?;
        let address = listener.local_addr()?;
        println!("NeuForm Studio: http://{address}/");
        use std::io::Write;
        std::io::stdout().flush()?;
        tracing::info!("data folder {}, model {}; Ctrl-C stops", options.data.display(), options.models.describe());
        axum::serve(listener, app)
            .with_graceful_shutdown(async {
                let _ = tokio::signal::ctrl_c().await;
            })
            .await?;
        Ok(())
    })
}
