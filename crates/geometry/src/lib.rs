//! Geometry core of neuform.
//!
//! Everything here is plain geometry in `f64` (`glam::DVec3`): no neural
//! networks, no data-set layout. Higher crates (`neuform-data`, the model, the
//! method) build on it.
//!
//! Conventions (see `ARCHITECTURE.md`): y is up; occupancy 1 means inside;
//! signed distances are negative inside.

pub mod cuboid;
pub mod distance;
pub mod io;
pub mod kernel;
pub mod marching;
pub mod mesh;
pub mod metrics;
pub mod obb;
pub mod orient;
pub mod render;
pub mod sampling;
pub mod winding;

pub use cuboid::Cuboid;
pub use glam::{DMat3, DVec3};
pub use kernel::triweight;
pub use mesh::TriMesh;

/// Errors of the geometry crate. Each names what failed and, where there is
/// one, the file.
#[derive(Debug, thiserror::Error)]
pub enum GeometryError {
    #[error("{path}: {message}")]
    Format { path: String, message: String },
    #[error("{path}: {source}")]
    Io {
        path: String,
        #[source]
        source: std::io::Error,
    },
    #[error("{0}")]
    Degenerate(String),
}

pub type Result<T> = std::result::Result<T, GeometryError>;

/// Writes a file atomically: the bytes go to a temporary file in the same
/// folder, which is then renamed over the target, so that a reader never sees
/// half a file and a crash leaves the old file intact.
pub fn write_atomic(path: &std::path::Path, bytes: &[u8]) -> Result<()> {
    use std::io::Write;
    let io_err = |source| GeometryError::Io { path: path.display().to_string(), source };
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p,
        _ => std::path::Path::new("."),
    };
    std::fs::create_dir_all(dir).map_err(io_err)?;
    let mut tmp = tempfile::Builder::new().prefix(".neuform-").suffix(".tmp").tempfile_in(dir).map_err(io_err)?;
    tmp.write_all(bytes).map_err(io_err)?;
    tmp.as_file().sync_all().map_err(io_err)?;
    // Temporary files are private (0600); a written model or mesh is not.
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        tmp.as_file().set_permissions(std::fs::Permissions::from_mode(0o644)).map_err(io_err)?;
    }
    tmp.persist(path).map_err(|e| io_err(e.error))?;
    Ok(())
}
