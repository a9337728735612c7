//! The GPU side of the command line: `--renderer gpu|auto`, `--adapter`,
//! `shadelab adapters`, and `shadelab bench --renderer gpu`.
//!
//! `--renderer auto` asks wgpu whether any adapter exists and uses the GPU
//! if so, the CPU otherwise; either way it says on stderr which renderer drew.
//! `--adapter` takes an index of `shadelab adapters` or part of an adapter's
//! name.
//!
//! The GPU bench separates the two costs a frame has on the GPU path: CPU
//! time per frame (rewriting every object's uniform blocks, as a frame after
//! a change would, plus encoding and submitting the commands) and GPU time
//! per frame (timestamp queries around the render pass where the adapter
//! has them, otherwise the wall time from submission until the GPU is done,
//! which the report says). A slider change is timed on its own: one buffer
//! write, whatever the size of the scene.

use std::path::Path;
use std::time::{Duration, Instant};

use anyhow::{Context, Result, bail};
use shadelab_gpu::{AdapterChoice, GpuError, Renderer as GpuRenderer};
use shadelab_raster::RenderOptions;
use shadelab_scene::{Scene, UniformValue};

use crate::{Common, Renderer};

/// The renderer that will draw, after `auto` is resolved.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Resolved {
    /// The CPU reference renderer.
    Cpu,
    /// The GPU renderer.
    Gpu,
}

/// Resolves `--renderer` (and checks `--adapter` goes with a GPU renderer).
pub(crate) fn resolve(common: &Common) -> Result<Resolved> {
    match common.renderer {
        Renderer::Cpu => {
            if common.adapter.is_some() {
                bail!("--adapter chooses a GPU adapter; use it with --renderer gpu or auto");
            }
            Ok(Resolved::Cpu)
        }
        Renderer::Gpu => Ok(Resolved::Gpu),
        Renderer::Auto => {
            if shadelab_gpu::adapter_available() {
                Ok(Resolved::Gpu)
            } else {
                eprintln!("note: --renderer auto: no GPU adapter found, using the CPU renderer");
                Ok(Resolved::Cpu)
            }
        }
    }
}

fn choice(common: &Common) -> AdapterChoice {
    common.adapter.as_deref().map(AdapterChoice::parse).unwrap_or_default()
}

/// Opens the renderer `--adapter` chooses.
fn open(common: &Common) -> Result<GpuRenderer> {
    Ok(GpuRenderer::new(&choice(common))?)
}

/// `shadelab render --renderer gpu`: renders `scene` on the GPU and writes
/// the PNG atomically.
pub(crate) fn render(scene: &Scene, options: &RenderOptions, output: &Path, common: &Common) -> Result<()> {
    let mut renderer = open(common)?;
    let prepared = renderer.prepare(scene, options)?;
    renderer.frame(&prepared, false)?;
    let image = renderer.read(&prepared)?;
    image.write_png(output)?;
    for message in scene.messages.iter().chain(prepared.notes()) {
        eprintln!("note: {message}");
    }
    eprintln!(
        "wrote {} ({}×{}, GPU renderer on {}, {})",
        output.display(),
        image.width(),
        image.height(),
        renderer.adapter().name,
        renderer.adapter().backend
    );
    Ok(())
}

/// `shadelab adapters`: every adapter wgpu finds, best first.
pub(crate) fn list_adapters() -> Result<()> {
    let adapters = shadelab_gpu::adapters();
    if adapters.is_empty() {
        println!("{}", GpuError::NoAdapter { backends: shadelab_gpu::device::searched_backends() });
        return Ok(());
    }
    for adapter in &adapters {
        let timestamps = if adapter.timestamps { "timestamps" } else { "no timestamps" };
        println!("{adapter}, {timestamps}");
    }
    println!("(--adapter takes the index or part of the name; the first is the default)");
    Ok(())
}

fn median(times: &mut [Duration]) -> Duration {
    times.sort();
    times[times.len() / 2]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// A user uniform of the scene to time a slider change with.
fn some_uniform(scene: &Scene) -> Option<(usize, String, UniformValue)> {
    scene
        .programs
        .iter()
        .enumerate()
        .find_map(|(i, p)| p.uniforms.first().map(|u| (i, u.name.clone(), u.value.clone())))
}

/// `shadelab bench --renderer gpu`.
pub(crate) fn bench(path: &Path, scene: &Scene, options: &RenderOptions, frames: u32, common: &Common) -> Result<()> {
    let mut renderer = open(common)?;
    let started = Instant::now();
    let prepared = renderer.prepare(scene, options).context("preparing the scene on the GPU")?;
    let upload = started.elapsed();
    renderer.frame(&prepared, true)?;
    let timestamps = renderer.gpu().has_timestamps();
    let (mut cpu, mut update, mut gpu, mut wall) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    for _ in 0..frames {
        let start = Instant::now();
        renderer.update(&prepared, scene)?;
        let updated = start.elapsed();
        let timing = renderer.frame(&prepared, timestamps)?;
        update.push(updated);
        cpu.push(updated + timing.encode);
        wall.push(timing.encode + timing.wait);
        if let Some(t) = timing.gpu {
            gpu.push(t);
        }
    }
    let slider = some_uniform(scene).map(|(program, name, value)| {
        let start = Instant::now();
        let declared = renderer.set_uniform(&prepared, program, &name, &value);
        (name, start.elapsed(), declared)
    });
    let adapter = renderer.adapter();
    let size = prepared.image_size();
    println!("scene       {}", path.display());
    println!("renderer    GPU on {adapter}");
    println!(
        "size        {}×{}, {} sample(s)/pixel (target {}×{})",
        size.x,
        size.y,
        options.samples,
        prepared.target_size().x,
        prepared.target_size().y
    );
    println!(
        "frames      {frames} after 1 warm-up; {} draw call(s), {} triangles",
        prepared.draw_calls(),
        prepared.triangles()
    );
    println!(
        "upload      {:.2} ms once (meshes: {:.1} MiB, programs, pipelines)",
        ms(upload),
        prepared.mesh_bytes() as f64 / (1024.0 * 1024.0)
    );
    let (cpu, update) = (ms(median(&mut cpu)), ms(median(&mut update)));
    println!(
        "CPU         {cpu:.3} ms/frame median: uniform updates {update:.3} + encode and submit {:.3}",
        cpu - update
    );
    if gpu.is_empty() {
        println!(
            "GPU         {:.2} ms/frame median, wall time from submit until the GPU finished (the adapter has no timestamp queries)",
            ms(median(&mut wall))
        );
    } else {
        println!(
            "GPU         {:.2} ms/frame median, timestamp queries around the render pass (wall time submit to done: {:.2} ms)",
            ms(median(&mut gpu)),
            ms(median(&mut wall))
        );
    }
    let tri_rate = prepared.triangles() as f64 / median(&mut wall).as_secs_f64() / 1e6;
    println!("triangles   {tri_rate:.1} M/s (wall)");
    match slider {
        Some((name, time, Ok(true))) => {
            println!("slider      `{name}`: {:.1} µs, one buffer write", time.as_secs_f64() * 1e6)
        }
        Some((name, _, Ok(false))) => {
            println!("slider      `{name}` is lowered into the state blocks (built-in program): one write per object")
        }
        Some((_, _, Err(e))) => return Err(e.into()),
        None => println!("slider      none in this scene"),
    }
    Ok(())
}
