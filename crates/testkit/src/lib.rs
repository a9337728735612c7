//! What the integration tests of several shadelab crates share, so that each
//! test says only what it checks: [`workspace`] and the example scenes in it
//! ([`examples`], [`course_examples`]), the image size a test renders a scene
//! at ([`fit_long_side`]), folders for a test's files ([`scratch!`],
//! [`tmp_dir!`]), and the `shadelab` binary run as a user runs it
//! ([`cli::run`], [`cli::ok`]).
//!
//! It is a dev-dependency only and depends on no other shadelab crate, so any
//! crate's tests may use it without building a second copy of the crate
//! under test.

pub mod cli;
pub mod dirs;

use std::path::{Path, PathBuf};

use glam::UVec2;

/// The repository root, where `examples/`, `shaders/` and `docs/` are.
pub fn workspace() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Every `examples/*.glib`, sorted.
pub fn examples() -> Vec<PathBuf> {
    glib_files(&workspace().join("examples"))
}

/// Every `examples/course/*.glib`, sorted: the scenes written as students
/// of the course write them.
pub fn course_examples() -> Vec<PathBuf> {
    glib_files(&workspace().join("examples/course"))
}

/// The `.glib` files (any case of the extension) directly in `dir`, sorted;
/// panics when `dir` cannot be read.
fn glib_files(dir: &Path) -> Vec<PathBuf> {
    let entries = std::fs::read_dir(dir).unwrap_or_else(|e| panic!("{}: {e}", dir.display()));
    let mut paths: Vec<PathBuf> = entries
        .map(|entry| entry.unwrap_or_else(|e| panic!("{}: {e}", dir.display())).path())
        .filter(|path| path.extension().is_some_and(|e| e.eq_ignore_ascii_case("glib")))
        .collect();
    paths.sort();
    paths
}

/// `window` scaled so that its long side is `long_side` pixels, rounded, at
/// least one pixel each way: the size a test renders a scene at.
pub fn fit_long_side(window: UVec2, long_side: u32) -> UVec2 {
    let w = window.as_vec2();
    (w * (long_side as f32 / w.max_element())).round().as_uvec2().max(UVec2::ONE)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_long_side_is_fitted_and_nothing_vanishes() {
        assert_eq!(fit_long_side(UVec2::new(800, 600), 160), UVec2::new(160, 120));
        assert_eq!(fit_long_side(UVec2::new(1, 1000), 160), UVec2::new(1, 160));
    }

    #[test]
    fn examples_are_glib_files_in_order() {
        for list in [examples(), course_examples()] {
            assert!(!list.is_empty());
            assert!(list.iter().all(|p| p.extension().is_some_and(|e| e.eq_ignore_ascii_case("glib"))), "{list:?}");
            assert!(list.is_sorted(), "{list:?}");
        }
    }

    #[test]
    fn each_scratch_folder_is_new_and_empty() {
        let base = std::env::temp_dir().join("shadelab-testkit").join("fresh");
        let (a, b) = (dirs::fresh(base.clone()), dirs::fresh(base));
        assert_ne!(a, b);
        assert!(a.is_dir() && std::fs::read_dir(&b).unwrap().next().is_none());
        std::fs::remove_dir_all(a).unwrap();
        std::fs::remove_dir_all(b).unwrap();
    }
}
