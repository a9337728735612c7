//! The `shadelab` binary run as a user runs it: from the repository root,
//! with relative paths, and what it printed read back.

use std::ffi::OsStr;
use std::process::{Command, Output};

/// Runs `binary` (a test passes `env!("CARGO_BIN_EXE_shadelab")`) with `args`
/// in [`workspace`](crate::workspace) and returns what it did.
///
/// `XDG_RUNTIME_DIR` is passed on, or set to `/tmp` where it is unset: the
/// Vulkan loader and Mesa's lavapipe look for it and complain without it.
pub fn run(binary: impl AsRef<OsStr>, args: &[&str]) -> Output {
    let binary = binary.as_ref();
    Command::new(binary)
        .args(args)
        .current_dir(crate::workspace())
        .env("XDG_RUNTIME_DIR", std::env::var("XDG_RUNTIME_DIR").unwrap_or_else(|_| "/tmp".into()))
        .output()
        .unwrap_or_else(|e| panic!("{} does not run: {e}", binary.display()))
}

/// Asserts that the command succeeded (the message shows its stderr) and
/// returns its stdout.
pub fn ok(output: Output) -> String {
    assert!(output.status.success(), "failed: {}", String::from_utf8_lossy(&output.stderr));
    String::from_utf8(output.stdout).unwrap()
}

/// All the command printed: its stdout, then its stderr.
pub fn text(output: &Output) -> String {
    format!("{}{}", String::from_utf8_lossy(&output.stdout), String::from_utf8_lossy(&output.stderr))
}
