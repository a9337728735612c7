//! The GPU side of the command line: `shadelab render` and `shadelab bench`
//! on the GPU renderer, and `shadelab adapters`. Which renderer `--renderer`
//! and `--adapter` open is [`crate::renderer`]'s; this module draws with the
//! GPU renderer once it is open.
//!
//! The GPU bench separates the two costs a frame has on the GPU path: CPU
//! time per frame (rewriting every object's uniform blocks, as a frame after
//! a change would, plus encoding and submitting the commands) and GPU time
//! per frame (timestamp queries around the render pass where the adapter
//! has them, otherwise the wall time from submission until the GPU is done,
//! which the report says). A slider change is timed on its own: one buffer
//! write, whatever the size of the scene.

use crate::outln;
use std::path::Path;
use std::time::{Duration, Instant};

use anyhow::{Context, Result};
use shadelab_gpu::{GpuError, PreparedScene, Renderer};
use shadelab_raster::RenderOptions;
use shadelab_scene::{Scene, UniformValue};

/// `shadelab render --renderer gpu`: renders `scene` on the GPU and writes
/// the PNG atomically, opaque unless `alpha`.
pub(crate) fn render(
    renderer: &mut Renderer,
    scene: &Scene,
    options: &RenderOptions,
    output: &Path,
    alpha: bool,
) -> Result<()> {
    let prepared = renderer.prepare(scene, options)?;
    renderer.frame(&prepared, false)?;
    let image = renderer.read(&prepared)?;
    let image = if alpha { image } else { image.opaque() };
    image.write_png(output)?;
    crate::print_notes(scene, prepared.warnings(), prepared.notes());
    if let Some(line) = geometry_line(&prepared) {
        eprintln!("{line}");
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

/// What the scene's geometry stages hold, when it has any: their chunks and
/// the bytes of their intermediate buffers.
fn geometry_line(prepared: &PreparedScene) -> Option<String> {
    let chunks = prepared.geometry_chunks();
    (chunks > 0).then(|| {
        format!(
            "geometry stage: {chunks} chunk(s) per frame, {:.2} MiB of vertex records, emitted vertices and draw indices",
            prepared.geometry_bytes() as f64 / (1024.0 * 1024.0)
        )
    })
}

/// `shadelab adapters`: every adapter wgpu finds, best first; none is a
/// failure (exit status 1), with what was searched.
pub(crate) fn list_adapters(json: bool) -> Result<()> {
    let adapters = shadelab_gpu::adapters();
    if json {
        let list: Vec<serde_json::Value> = adapters
            .iter()
            .map(|a| {
                serde_json::json!({
                    "index": a.index, "name": a.name, "backend": a.backend,
                    "device_type": a.device_type, "driver": a.driver, "timestamps": a.timestamps,
                })
            })
            .collect();
        outln!("{}", serde_json::to_string_pretty(&serde_json::json!({ "adapters": list }))?);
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
pub(crate) fn bench(
    renderer: &mut Renderer,
    path: &Path,
    scene: &Scene,
    options: &RenderOptions,
    frames: u32,
    json: bool,
) -> Result<()> {
    let started = Instant::now();
    let prepared = renderer.prepare(scene, options).context("preparing the scene on the GPU")?;
    let upload = started.elapsed();
    renderer.frame(&prepared, true)?;
    let FrameTimes { mut cpu, mut update, mut gpu, mut wall, mut tessellate } =
        time_frames(renderer, &prepared, scene, frames)?;
    let slider = some_uniform(scene).map(|(program, name, value)| {
        let start = Instant::now();
        let declared = renderer.set_uniform(&prepared, program, &name, &value);
        (name, start.elapsed(), declared)
    });
    let adapter = renderer.adapter();
    let size = prepared.image_size();
    if json {
        let gpu_ms = (!gpu.is_empty()).then(|| ms(median(&mut gpu)));
        let slider = match &slider {
            Some((name, time, Ok(declared))) => {
                serde_json::json!({ "name": name, "us": time.as_secs_f64() * 1e6, "one_buffer_write": declared })
            }
            Some((_, _, Err(e))) => return Err(anyhow::anyhow!("{e}")),
            None => serde_json::Value::Null,
        };
        let report = serde_json::json!({
            "scene": path.display().to_string(),
            "renderer": "gpu",
            "adapter": adapter.to_string(),
            "size": [size.x, size.y],
            "samples": options.samples,
            "frames": frames,
            "draw_calls": prepared.draw_calls(),
            "triangles": prepared.triangles(),
            "upload_ms": ms(upload),
            "mesh_bytes": prepared.mesh_bytes(),
            "geometry_bytes": prepared.geometry_bytes(),
            "geometry_chunks": prepared.geometry_chunks(),
            "tessellated_primitives": prepared.tessellated_primitives(),
            "tessellate_ms": ms(median(&mut tessellate)),
            "cpu_ms": ms(median(&mut cpu)),
            "uniform_update_ms": ms(median(&mut update)),
            "gpu_ms": gpu_ms,
            "wall_ms": ms(median(&mut wall)),
            "slider": slider,
        });
        outln!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    outln!("scene       {}", path.display());
    outln!("renderer    GPU on {adapter}");
    outln!(
        "size        {}×{}, {} sample(s)/pixel (target {}×{})",
        size.x,
        size.y,
        options.samples,
        prepared.target_size().x,
        prepared.target_size().y
    );
    outln!(
        "frames      {frames} after 1 warm-up; {} draw call(s), {} triangles",
        prepared.draw_calls(),
        prepared.triangles()
    );
    outln!(
        "upload      {:.2} ms once (meshes: {:.1} MiB, programs, pipelines)",
        ms(upload),
        prepared.mesh_bytes() as f64 / (1024.0 * 1024.0)
    );
    if let Some(line) = geometry_line(&prepared) {
        outln!("geometry    {}", line.trim_start_matches("geometry stage: "));
    }
    if prepared.tessellated_primitives() > 0 {
        outln!(
            "tessellate  {:.2} ms/frame median before the frame's passes (control stage, readback, CPU tessellator): \
             {} primitives generated",
            ms(median(&mut tessellate)),
            prepared.tessellated_primitives()
        );
    }
    let (cpu, update) = (ms(median(&mut cpu)), ms(median(&mut update)));
    outln!("CPU         {cpu:.3} ms/frame median: uniform updates {update:.3} + encode and submit {:.3}", cpu - update);
    if gpu.is_empty() {
        outln!(
            "GPU         {:.2} ms/frame median, wall time from submit until the GPU finished (the adapter has no timestamp queries)",
            ms(median(&mut wall))
        );
    } else {
        outln!(
            "GPU         {:.2} ms/frame median, timestamp queries around the frame's passes (wall time submit to done: {:.2} ms)",
            ms(median(&mut gpu)),
            ms(median(&mut wall))
        );
    }
    let tri_rate = prepared.triangles() as f64 / median(&mut wall).as_secs_f64() / 1e6;
    outln!("triangles   {tri_rate:.1} M/s (wall)");
    match slider {
        Some((name, time, Ok(true))) => {
            outln!("slider      `{name}`: {:.1} µs, one buffer write", time.as_secs_f64() * 1e6)
        }
        Some((name, _, Ok(false))) => {
            outln!("slider      `{name}` is lowered into the state blocks (built-in program): one write per object")
        }
        Some((_, _, Err(e))) => return Err(e.into()),
        None => outln!("slider      none in this scene"),
    }
    Ok(())
}

/// Each timed frame's costs.
struct FrameTimes {
    /// CPU time: the uniform updates plus encoding and submitting.
    cpu: Vec<Duration>,
    /// The uniform updates alone.
    update: Vec<Duration>,
    /// GPU time by timestamp queries (empty where the adapter has none).
    gpu: Vec<Duration>,
    /// Wall time: the tessellation stages, encoding and submitting, then
    /// waiting for the GPU to finish.
    wall: Vec<Duration>,
    /// The tessellation stages before the frame's passes.
    tessellate: Vec<Duration>,
}

/// Times `frames` frames of `prepared`, each rewriting every object's
/// uniform blocks first, as a frame after a change would.
fn time_frames(renderer: &mut Renderer, prepared: &PreparedScene, scene: &Scene, frames: u32) -> Result<FrameTimes> {
    let timestamps = renderer.gpu().has_timestamps();
    let mut times =
        FrameTimes { cpu: Vec::new(), update: Vec::new(), gpu: Vec::new(), wall: Vec::new(), tessellate: Vec::new() };
    let bar = crate::progress(frames as usize, "bench");
    for _ in 0..frames {
        bar.inc(1);
        let start = Instant::now();
        renderer.update(prepared, scene)?;
        let updated = start.elapsed();
        let timing = renderer.frame(prepared, timestamps)?;
        times.update.push(updated);
        times.cpu.push(updated + timing.encode);
        times.wall.push(timing.tessellate + timing.encode + timing.wait);
        times.tessellate.push(timing.tessellate);
        if let Some(t) = timing.gpu {
            times.gpu.push(t);
        }
    }
    bar.finish_and_clear();
    Ok(times)
}
