//! The files a scene names, read through one door, and output written so
//! that nothing a user owns is ever half-written.
//!
//! # Brief overview
//!
//! [`FileSource`] is the one way shadelab reads an input file: the GLIB
//! scene, its shaders and their `#include`s, OBJ and shapefile meshes,
//! images, `.tex` textures and cube-map faces. [`DiskFiles`] reads them
//! with `std::fs`; [`MemoryFiles`] holds them in memory (the browser build,
//! where a dropped folder is read into the page, and tests). Both look a
//! name up as glman on Windows does, in [`FileSource::find`]: `\` separates
//! folders as `/` does, and a name that differs from the file's only in
//! case finds it, with a [`Found::note`] saying so.
//!
//! [`write_atomic`] writes an output file (a PNG, a saved GLIB, an exported
//! shader) through a temporary file and a rename, keeping the replaced
//! file's mode.

#![forbid(unsafe_code)]

mod memory;
mod source;
#[cfg(not(target_arch = "wasm32"))]
mod write;

pub use memory::MemoryFiles;
pub use source::{DiskFiles, FileSource, Found, read_text};
#[cfg(not(target_arch = "wasm32"))]
pub use write::write_atomic;
pub use write_error::{WriteError, check_png_name};

mod write_error {
    use std::path::{Path, PathBuf};

    /// An output file that could not be written.
    #[derive(Debug, thiserror::Error)]
    #[error("cannot write {}: {source}", path.display())]
    pub struct WriteError {
        /// The file's path.
        pub path: PathBuf,
        /// Why.
        #[source]
        pub source: std::io::Error,
    }

    /// Checks, before any work, that `path` may receive a PNG: its extension
    /// is `.png` (any case) or it has none (`/dev/stdout`).
    pub fn check_png_name(path: &Path) -> Result<(), WriteError> {
        match path.extension().filter(|e| !e.eq_ignore_ascii_case("png")) {
            Some(extension) => {
                let message =
                    format!("shadelab writes PNG images: name the file .png, not .{}", extension.to_string_lossy());
                Err(WriteError { path: path.to_path_buf(), source: std::io::Error::other(message) })
            }
            None => Ok(()),
        }
    }
}
