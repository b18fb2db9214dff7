//! The data folder: every path the API takes is relative to it and must
//! stay inside it (no `..`, no absolute paths, no symbolic links out).

use std::path::{Component, Path, PathBuf};

/// A path the API was given that it cannot take.
#[derive(Debug, thiserror::Error)]
pub enum PathError {
    /// Outside the data folder (`..`, absolute, linked out).
    #[error("{0}")]
    Forbidden(String),
    #[error("{0}")]
    NotFound(String),
    /// Not a usable name.
    #[error("{0}")]
    Invalid(String),
}

/// The canonical data folder, and the server's cache (prepared shapes,
/// overfitted networks, thumbnails): `.neuform-studio` inside it unless
/// given (a read-only data folder needs the cache elsewhere). The API names
/// paths of the data folder only; the cache is the server's own.
#[derive(Clone, Debug)]
pub struct DataRoot(PathBuf, PathBuf);

pub const CACHE: &str = ".neuform-studio";

impl DataRoot {
    pub fn new(dir: &Path) -> anyhow::Result<Self> {
        Self::with_cache(dir, None)
    }

    pub fn with_cache(dir: &Path, cache: Option<&Path>) -> anyhow::Result<Self> {
        std::fs::create_dir_all(dir)?;
        let root = dir.canonicalize()?;
        let cache = cache.map(Path::to_path_buf).unwrap_or_else(|| root.join(CACHE));
        std::fs::create_dir_all(&cache).map_err(|e| {
            anyhow::anyhow!(
                "cannot make the cache folder {}: {e} (a read-only data folder needs --cache DIR)",
                cache.display()
            )
        })?;
        Ok(Self(root, cache))
    }

    pub fn path(&self) -> &Path {
        &self.0
    }

    pub fn cache_dir(&self) -> PathBuf {
        self.1.clone()
    }

    /// `rel` inside the folder: an existing path whose canonical form lies
    /// under the folder. Anything else is a 4xx naming `rel`.
    pub fn resolve(&self, rel: &str) -> Result<PathBuf, PathError> {
        let forbidden = || PathError::Forbidden(format!("{rel:?} is not a path inside the data folder"));
        if rel.is_empty() || rel.len() > 1024 || rel.contains('\0') || rel.contains('\\') {
            return Err(forbidden());
        }
        let path = Path::new(rel);
        if !path.components().all(|c| matches!(c, Component::Normal(_))) {
            return Err(forbidden());
        }
        let full = self.0.join(path);
        let canonical = full
            .canonicalize()
            .map_err(|_| PathError::NotFound(format!("{rel:?} does not exist in the data folder")))?;
        if !canonical.starts_with(&self.0) {
            return Err(forbidden());
        }
        Ok(canonical)
    }

    /// A shape folder (PartNet layout: with `meta.json`) inside the folder.
    pub fn shape_dir(&self, rel: &str) -> Result<PathBuf, PathError> {
        let dir = self.resolve(rel)?;
        if !dir.join("meta.json").is_file() {
            return Err(PathError::NotFound(format!("{rel:?} is not a shape folder (no meta.json)")));
        }
        Ok(dir)
    }

    /// Shape folders up to four levels deep, by relative path; the cache and
    /// other hidden folders are skipped.
    pub fn shapes(&self) -> Vec<String> {
        let mut out = Vec::new();
        let mut stack = vec![(self.0.clone(), 0)];
        while let Some((dir, depth)) = stack.pop() {
            if dir.join("meta.json").is_file() && dir != self.0 {
                if let Ok(rel) = dir.strip_prefix(&self.0) {
                    out.push(rel.to_string_lossy().replace('\\', "/"));
                }
                continue;
            }
            if depth >= 4 {
                continue;
            }
            if let Ok(entries) = std::fs::read_dir(&dir) {
                for e in entries.flatten() {
                    let name = e.file_name();
                    if e.file_type().is_ok_and(|t| t.is_dir()) && !name.to_string_lossy().starts_with('.') {
                        stack.push((e.path(), depth + 1));
                    }
                }
            }
        }
        out.sort();
        out
    }
}

/// A file-name-safe form of a relative shape path (cache file names).
pub fn file_stem(rel: &str) -> String {
    rel.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '_' { c } else { '_' }).collect()
}

/// A name for saved results: letters, digits, `-` and `_`, up to 64.
pub fn check_name(name: &str) -> Result<(), PathError> {
    if name.is_empty() || name.len() > 64 || !name.chars().all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_') {
        return Err(PathError::Invalid(format!("name {name:?}: use 1 to 64 letters, digits, - or _")));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_paths_inside_the_folder_resolve() {
        let tmp = tempfile::tempdir().unwrap();
        let root = DataRoot::new(&tmp.path().join("data")).unwrap();
        std::fs::create_dir_all(root.path().join("a/b")).unwrap();
        std::fs::write(tmp.path().join("secret.txt"), "x").unwrap();
        assert!(root.resolve("a/b").is_ok());
        for bad in ["../secret.txt", "a/../../secret.txt", "/etc/passwd", "", "./a", "a\\..\\..\\secret.txt"] {
            let e = root.resolve(bad).unwrap_err();
            assert!(matches!(e, PathError::Forbidden(_)), "{bad}: {e:?}");
        }
        std::os::unix::fs::symlink(tmp.path().join("secret.txt"), root.path().join("link")).unwrap();
        assert!(matches!(root.resolve("link").unwrap_err(), PathError::Forbidden(_)));
        assert!(matches!(root.resolve("missing").unwrap_err(), PathError::NotFound(_)));
    }
}
