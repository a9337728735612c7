//! Folders for a test's files, under the temporary folder Cargo gives
//! integration tests (`CARGO_TARGET_TMPDIR`, normally `target/tmp`).
//!
//! Cargo sets that variable only while it compiles an integration test, so
//! [`scratch!`](crate::scratch) and [`tmp_dir!`](crate::tmp_dir) are macros:
//! they read it where the test is compiled. A scratch folder is unique to one
//! call in one process, because tests run at once (in one binary, and in
//! runs side by side) and one test's writes must not meet another's reads; a
//! temporary folder has a fixed name and keeps what is written there, for
//! images a person looks at after the run.

use std::path::PathBuf;
use std::sync::atomic::{AtomicUsize, Ordering};

/// A fresh, empty folder of its own:
/// `$CARGO_TARGET_TMPDIR/<part>/…/<last part>-<process id>-<call number>`,
/// e.g. `scratch!("raster-write", "regular")`.
#[macro_export]
macro_rules! scratch {
    ($($part:expr),+ $(,)?) => {
        $crate::dirs::fresh($crate::target_tmpdir!($($part),+))
    };
}

/// `$CARGO_TARGET_TMPDIR/<part>/…`, created if missing, what it holds kept,
/// e.g. `tmp_dir!("agreement")`.
#[macro_export]
macro_rules! tmp_dir {
    ($($part:expr),+ $(,)?) => {
        $crate::dirs::created($crate::target_tmpdir!($($part),+))
    };
}

/// `$CARGO_TARGET_TMPDIR/<part>/…` of the test being compiled, as a path.
#[doc(hidden)]
#[macro_export]
macro_rules! target_tmpdir {
    ($($part:expr),+) => {{
        let mut dir = ::std::path::PathBuf::from(::std::env!("CARGO_TARGET_TMPDIR"));
        $(dir.push($part);)+
        dir
    }};
}

/// Numbers the scratch folders of this process.
static NEXT: AtomicUsize = AtomicUsize::new(0);

/// Makes `dir`'s last component unique to this call (`-<process id>-<n>`),
/// empties it should it exist (a process id used again) and creates it.
pub fn fresh(dir: PathBuf) -> PathBuf {
    let n = NEXT.fetch_add(1, Ordering::Relaxed);
    let name = dir.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
    let dir = dir.with_file_name(format!("{name}-{}-{n}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    created(dir)
}

/// Creates `dir` and its parents where missing; returns it.
pub fn created(dir: PathBuf) -> PathBuf {
    std::fs::create_dir_all(&dir).unwrap_or_else(|e| panic!("cannot create {}: {e}", dir.display()));
    dir
}
