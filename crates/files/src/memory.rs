//! [`MemoryFiles`]: files held in memory, by path.

use std::collections::BTreeMap;
use std::io;
use std::path::{Component, Path, PathBuf};
use std::sync::Arc;

use crate::FileSource;

/// Files held in memory by path: what the browser build reads a dropped
/// folder into, and what tests load scenes from. Paths are compared after
/// `.` and `..` are resolved by their names (`a/./b/../c` is `a/c`), so a
/// scene's folder joined to a name finds the file as a disk would.
#[derive(Debug, Clone, Default)]
pub struct MemoryFiles {
    files: BTreeMap<PathBuf, Arc<[u8]>>,
}

impl MemoryFiles {
    /// No files.
    pub fn new() -> MemoryFiles {
        MemoryFiles::default()
    }

    /// Adds (or replaces) the file at `path`.
    pub fn insert(&mut self, path: impl AsRef<Path>, bytes: impl Into<Vec<u8>>) {
        self.files.insert(normal(path.as_ref()), bytes.into().into());
    }

    /// `self` with the file at `path` added.
    pub fn with(mut self, path: impl AsRef<Path>, bytes: impl Into<Vec<u8>>) -> MemoryFiles {
        self.insert(path, bytes);
        self
    }

    /// Every file's path, sorted.
    pub fn paths(&self) -> impl Iterator<Item = &Path> {
        self.files.keys().map(PathBuf::as_path)
    }

    fn get(&self, path: &Path) -> io::Result<&Arc<[u8]>> {
        self.files.get(&normal(path)).ok_or_else(|| {
            let kind = if self.is_folder(path) { io::ErrorKind::IsADirectory } else { io::ErrorKind::NotFound };
            io::Error::new(kind, if kind == io::ErrorKind::NotFound { "no such file" } else { "it is a folder" })
        })
    }

    fn is_folder(&self, dir: &Path) -> bool {
        let dir = normal(dir);
        dir.as_os_str().is_empty() || self.files.keys().any(|p| p.starts_with(&dir) && *p != dir)
    }
}

/// `path` with `.` dropped and each `..` taking away the name before it.
fn normal(path: &Path) -> PathBuf {
    let mut out = PathBuf::new();
    for component in path.components() {
        match component {
            Component::CurDir => {}
            Component::ParentDir if matches!(out.components().next_back(), Some(Component::Normal(_))) => {
                out.pop();
            }
            other => out.push(other),
        }
    }
    out
}

impl FileSource for MemoryFiles {
    fn read(&self, path: &Path) -> io::Result<Vec<u8>> {
        self.get(path).map(|bytes| bytes.to_vec())
    }

    fn len(&self, path: &Path) -> io::Result<u64> {
        self.get(path).map(|bytes| bytes.len() as u64)
    }

    fn is_file(&self, path: &Path) -> bool {
        self.files.contains_key(&normal(path))
    }

    fn list(&self, dir: &Path) -> io::Result<Vec<String>> {
        let dir = normal(dir);
        if !self.is_folder(&dir) {
            return Err(io::Error::new(io::ErrorKind::NotFound, "no such folder"));
        }
        let mut names: Vec<String> = (self.files.keys())
            .filter_map(|p| p.strip_prefix(&dir).ok())
            .filter_map(|rest| rest.components().next())
            .map(|first| first.as_os_str().to_string_lossy().into_owned())
            .collect();
        names.dedup();
        Ok(names)
    }
}
