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
mod error;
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
pub use error::{GeometryError, Result};
pub use glam::{DMat3, DVec3};
pub use kernel::triweight;
pub use mesh::TriMesh;

/// FNV-1a 64, to name inputs by content (prepared samples' sources,
/// checkpoints' files, weights) and to seed by name, without a dependency.
pub fn fnv1a(bytes: &[u8]) -> u64 {
    let mut h: u64 = 0xcbf2_9ce4_8422_2325;
    for b in bytes {
        h ^= *b as u64;
        h = h.wrapping_mul(0x0100_0000_01b3);
    }
    h
}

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

/// A folder written whole (a result of `neuform edit` or `mix`, a Studio
/// save): its files go into a temporary sibling ([`FolderWriter::path`]),
/// which [`FolderWriter::commit`] renames into place, replacing an older
/// folder of that name as a whole. The folder is never half old and half
/// new: a crash before the commit leaves the old one (and a hidden
/// `.partial-*` sibling); dropped without a commit, the partial folder goes.
pub struct FolderWriter {
    tmp: tempfile::TempDir,
    target: std::path::PathBuf,
}

impl FolderWriter {
    pub fn new(target: &std::path::Path) -> Result<Self> {
        let io_err = |source| GeometryError::Io { path: target.display().to_string(), source };
        let parent = match target.parent() {
            Some(p) if !p.as_os_str().is_empty() => p,
            _ => std::path::Path::new("."),
        };
        std::fs::create_dir_all(parent).map_err(io_err)?;
        let tmp = tempfile::Builder::new().prefix(".partial-").tempdir_in(parent).map_err(io_err)?;
        Ok(Self { tmp, target: target.to_path_buf() })
    }

    /// Where to write the folder's files.
    pub fn path(&self) -> &std::path::Path {
        self.tmp.path()
    }

    /// Puts the written folder in place of the target. An existing target is
    /// first renamed aside, then removed: between the two renames the name is
    /// briefly absent, never mixed.
    pub fn commit(self) -> Result<()> {
        let io_err = |source| GeometryError::Io { path: self.target.display().to_string(), source };
        #[cfg(unix)]
        {
            use std::os::unix::fs::PermissionsExt;
            std::fs::set_permissions(self.tmp.path(), std::fs::Permissions::from_mode(0o755)).map_err(io_err)?;
        }
        let parent = self.tmp.path().parent().expect("a temporary folder has a parent").to_path_buf();
        let old = if std::fs::symlink_metadata(&self.target).is_ok() {
            let aside = tempfile::Builder::new().prefix(".old-").tempdir_in(&parent).map_err(io_err)?.keep();
            std::fs::remove_dir(&aside).map_err(io_err)?;
            std::fs::rename(&self.target, &aside).map_err(io_err)?;
            Some(aside)
        } else {
            None
        };
        let written = self.tmp.keep();
        if let Err(e) = std::fs::rename(&written, &self.target) {
            if let Some(old) = &old {
                let _ = std::fs::rename(old, &self.target);
            }
            let _ = std::fs::remove_dir_all(&written);
            return Err(io_err(e));
        }
        if let Some(old) = old {
            // A symbolic link set aside is removed as a link, not followed.
            if std::fs::symlink_metadata(&old).is_ok_and(|m| m.is_dir()) {
                let _ = std::fs::remove_dir_all(&old);
            } else {
                let _ = std::fs::remove_file(&old);
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn names(dir: &std::path::Path) -> Vec<String> {
        let mut n: Vec<String> =
            std::fs::read_dir(dir).unwrap().flatten().map(|e| e.file_name().to_string_lossy().into_owned()).collect();
        n.sort();
        n
    }

    #[test]
    fn a_folder_is_replaced_whole_or_not_at_all() {
        let tmp = tempfile::tempdir().unwrap();
        let target = tmp.path().join("result");
        let w = FolderWriter::new(&target).unwrap();
        write_atomic(&w.path().join("a.txt"), b"first").unwrap();
        write_atomic(&w.path().join("b.txt"), b"first").unwrap();
        assert!(!target.exists(), "nothing in place before the commit");
        w.commit().unwrap();
        assert_eq!(names(&target), ["a.txt", "b.txt"]);
        // A second result with other files replaces the first as a whole.
        let w = FolderWriter::new(&target).unwrap();
        write_atomic(&w.path().join("a.txt"), b"second").unwrap();
        w.commit().unwrap();
        assert_eq!(names(&target), ["a.txt"]);
        assert_eq!(std::fs::read(target.join("a.txt")).unwrap(), b"second");
        // Dropped before its commit (an error half way): the old one stays, the partial one goes.
        let w = FolderWriter::new(&target).unwrap();
        write_atomic(&w.path().join("c.txt"), b"third").unwrap();
        drop(w);
        assert_eq!(names(&target), ["a.txt"]);
        assert_eq!(names(tmp.path()), ["result"], "no temporary folders left");
        // A symbolic link in the target's place is replaced, not written through.
        let outside = tmp.path().join("outside");
        std::fs::create_dir(&outside).unwrap();
        std::os::unix::fs::symlink(&outside, tmp.path().join("linked")).unwrap();
        let w = FolderWriter::new(&tmp.path().join("linked")).unwrap();
        write_atomic(&w.path().join("a.txt"), b"mine").unwrap();
        w.commit().unwrap();
        assert!(names(&outside).is_empty());
        assert!(tmp.path().join("linked").is_dir() && !tmp.path().join("linked").is_symlink());
    }
}
