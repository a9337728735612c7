//! How GPU tests find an adapter: without one they skip loudly, unless
//! `SHADELAB_REQUIRE_GPU=1` (set by `.ci/run`), when a missing adapter fails
//! the test. Shared by this crate's tests and the CLI's.

use crate::{AdapterChoice, GpuError, Renderer};

/// The environment variable that makes a missing adapter a failure.
pub const REQUIRE_GPU: &str = "SHADELAB_REQUIRE_GPU";

/// Whether `SHADELAB_REQUIRE_GPU` is set to something other than `0` or empty.
pub fn gpu_required() -> bool {
    std::env::var(REQUIRE_GPU).is_ok_and(|v| !v.is_empty() && v != "0")
}

/// A renderer on the best adapter, or `None` after printing a loud SKIP
/// message when there is no adapter and the GPU is not required.
///
/// # Panics
/// When there is no adapter and [`gpu_required`], or when an adapter exists
/// but cannot be opened.
pub fn renderer_or_skip(test: &str) -> Option<Renderer> {
    match Renderer::new(&AdapterChoice::Best) {
        Ok(renderer) => Some(renderer),
        Err(error @ GpuError::NoAdapter { .. }) => {
            if gpu_required() {
                panic!("{test}: {REQUIRE_GPU} is set but {error}");
            }
            let bar = "!".repeat(78);
            eprintln!("\n{bar}\n!! SKIP {test}: {error}\n!! (set {REQUIRE_GPU}=1 to make this a failure)\n{bar}\n");
            None
        }
        Err(error) => panic!("{test}: {error}"),
    }
}

/// Whether an adapter exists; without one prints the loud SKIP message and
/// returns `false` (for tests that run the `shadelab` binary and need no
/// device of their own).
///
/// # Panics
/// When there is no adapter and [`gpu_required`].
pub fn adapter_or_skip(test: &str) -> bool {
    if crate::adapter_available() {
        return true;
    }
    let error = GpuError::NoAdapter { backends: crate::device::searched_backends() };
    if gpu_required() {
        panic!("{test}: {REQUIRE_GPU} is set but {error}");
    }
    let bar = "!".repeat(78);
    eprintln!("\n{bar}\n!! SKIP {test}: {error}\n!! (set {REQUIRE_GPU}=1 to make this a failure)\n{bar}\n");
    false
}
