//! `shadelab adapters`: every GPU adapter wgpu finds, best first (what
//! `--adapter` picks from); none is a failure (exit status 1), with what was
//! searched.

use anyhow::Result;
use serde::Serialize;
use shadelab_gpu::{AdapterSummary, GpuError};

use crate::outln;

/// `shadelab adapters --json` (docs/json.md).
#[derive(Serialize)]
struct Report<'a> {
    adapters: &'a [AdapterSummary],
}

/// Lists the adapters, as text or JSON.
pub fn run(json: bool) -> Result<()> {
    let adapters = shadelab_gpu::adapters();
    if json {
        outln!("{}", serde_json::to_string_pretty(&Report { adapters: &adapters })?);
    }
    if adapters.is_empty() {
        return Err(GpuError::NoAdapter { backends: shadelab_gpu::device::searched_backends() }.into());
    }
    if json {
        return Ok(());
    }
    for adapter in &adapters {
        let timestamps = if adapter.timestamps { "timestamps" } else { "no timestamps" };
        outln!("{adapter}, {timestamps}");
    }
    outln!("(--adapter takes the index or part of the name; the first is the default)");
    Ok(())
}
