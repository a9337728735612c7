//! The [`FileSource`] trait, its `std::fs` implementation, and the lookup
//! of a name as glman on Windows finds it.

use std::io;
use std::path::{Component, Path, PathBuf};

/// Where the files a scene names are read from. Paths are as the scene
/// gives them (relative names joined to the GLIB file's folder); an
/// implementation reads, lists and measures them.
pub trait FileSource: Send + Sync + std::fmt::Debug {
    /// The bytes of the file at `path`.
    fn read(&self, path: &Path) -> io::Result<Vec<u8>>;

    /// The size in bytes of the file at `path` (to refuse a huge file
    /// before reading it).
    fn len(&self, path: &Path) -> io::Result<u64>;

    /// Whether a file (not a folder) is at `path`.
    fn is_file(&self, path: &Path) -> bool;

    /// The names of the entries of the folder `dir` (`""` is the current
    /// folder), in any order.
    fn list(&self, dir: &Path) -> io::Result<Vec<String>>;

    /// The file the scene means by `written`, a name relative to `base`
    /// (or absolute), looked up as glman on Windows looks it up: `\`
    /// separates folders as `/` does, and a folder or file whose name
    /// differs only in case is found. The note says what was assumed; a
    /// name that finds nothing is returned joined as it is, for the error
    /// that reading it gives.
    fn find(&self, base: &Path, written: &str) -> Found {
        let given = base.join(written);
        if self.is_file(&given) {
            return Found { path: given, note: None };
        }
        let slashed = written.replace('\\', "/");
        let mut path = if Path::new(&slashed).is_absolute() { PathBuf::new() } else { base.to_path_buf() };
        // The name as found, written as the scene wrote it but with `/`
        // and each file's own letter case.
        let mut found_as = PathBuf::new();
        let mut case_differs = false;
        for component in Path::new(&slashed).components() {
            let Component::Normal(name) = component else {
                path.push(component);
                found_as.push(component);
                continue;
            };
            let name = name.to_string_lossy();
            let exact = path.join(&*name);
            let found = if self.is_file(&exact) || self.list(&exact).is_ok() {
                name.into_owned()
            } else {
                let listed = self.list(&path).ok().into_iter().flatten();
                match listed.into_iter().find(|n| n.eq_ignore_ascii_case(&name)) {
                    Some(found) => {
                        case_differs = true;
                        found
                    }
                    None => return Found { path: given, note: None },
                }
            };
            path.push(&found);
            found_as.push(&found);
        }
        if !self.is_file(&path) {
            return Found { path: given, note: None };
        }
        let mut why = Vec::new();
        if slashed != written {
            why.push("`\\` separates folders");
        }
        if case_differs {
            why.push("letter case differs");
        }
        let note = (!why.is_empty()).then(|| {
            format!("`{written}` found as `{}`, as Windows finds it ({})", found_as.display(), why.join(", "))
        });
        Found { path, note }
    }
}

/// The text of the file at `path`, which must be UTF-8.
pub fn read_text(files: &dyn FileSource, path: &Path) -> io::Result<String> {
    String::from_utf8(files.read(path)?).map_err(|_| io::Error::new(io::ErrorKind::InvalidData, "not UTF-8 text"))
}

/// What [`FileSource::find`] found.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Found {
    /// The file's path.
    pub path: PathBuf,
    /// What was assumed to find it (a `\` read as `/`, a name's case), for
    /// a warning; `None` when the name was found as written.
    pub note: Option<String>,
}

/// The files on disk, through `std::fs`.
#[derive(Debug, Clone, Copy, Default)]
pub struct DiskFiles;

impl DiskFiles {
    /// The folder as `std::fs` takes it (`""` is `.`).
    fn folder(dir: &Path) -> &Path {
        if dir.as_os_str().is_empty() { Path::new(".") } else { dir }
    }
}

impl FileSource for DiskFiles {
    fn read(&self, path: &Path) -> io::Result<Vec<u8>> {
        std::fs::read(path)
    }

    fn len(&self, path: &Path) -> io::Result<u64> {
        std::fs::metadata(path).map(|m| m.len())
    }

    fn is_file(&self, path: &Path) -> bool {
        path.is_file()
    }

    fn list(&self, dir: &Path) -> io::Result<Vec<String>> {
        let mut names = Vec::new();
        for entry in std::fs::read_dir(DiskFiles::folder(dir))? {
            if let Ok(name) = entry?.file_name().into_string() {
                names.push(name);
            }
        }
        Ok(names)
    }
}
