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
    let times = time_frames(renderer, &prepared, scene, frames)?.medians();
    let slider = match some_uniform(scene) {
        Some((program, name, value)) => {
            let start = Instant::now();
            let declared = renderer.set_uniform(&prepared, program, &name, &value)?;
            Some(Slider { name, time: start.elapsed(), declared })
        }
        None => None,
    };
    let adapter = renderer.adapter().to_string();
    let run = GpuBench { path, adapter, prepared: &prepared, samples: options.samples, frames, upload };
    if json { print_json(&run, &times, slider.as_ref()) } else { print_text(&run, &times, slider.as_ref()) }
}

/// What a GPU bench ran: the scene, where, and its one-time upload.
struct GpuBench<'a> {
    path: &'a Path,
    adapter: String,
    prepared: &'a PreparedScene,
    samples: u32,
    frames: u32,
    upload: Duration,
}

/// A slider change, timed ([`some_uniform`]).
struct Slider {
    name: String,
    time: Duration,
    /// Whether the program's shaders declare the uniform (one buffer write).
    declared: bool,
}

/// The GPU bench as JSON.
fn print_json(run: &GpuBench, times: &Medians, slider: Option<&Slider>) -> Result<()> {
    let prepared = run.prepared;
    let size = prepared.image_size();
    let slider = slider.map_or(
        serde_json::Value::Null,
        |s| serde_json::json!({ "name": s.name, "us": s.time.as_secs_f64() * 1e6, "one_buffer_write": s.declared }),
    );
    let report = serde_json::json!({
        "scene": run.path.display().to_string(),
        "renderer": "gpu",
        "adapter": run.adapter,
        "size": [size.x, size.y],
        "samples": run.samples,
        "frames": run.frames,
        "draw_calls": prepared.draw_calls(),
        "triangles": prepared.triangles(),
        "upload_ms": ms(run.upload),
        "mesh_bytes": prepared.mesh_bytes(),
        "geometry_bytes": prepared.geometry_bytes(),
        "geometry_chunks": prepared.geometry_chunks(),
        "tessellated_primitives": prepared.tessellated_primitives(),
        "tessellate_ms": ms(times.tessellate),
        "cpu_ms": ms(times.cpu),
        "uniform_update_ms": ms(times.update),
        "gpu_ms": times.gpu.map(ms),
        "wall_ms": ms(times.wall),
        "slider": slider,
    });
    outln!("{}", serde_json::to_string_pretty(&report)?);
    Ok(())
}

/// The GPU bench for people.
fn print_text(run: &GpuBench, times: &Medians, slider: Option<&Slider>) -> Result<()> {
    let prepared = run.prepared;
    let (size, target) = (prepared.image_size(), prepared.target_size());
    outln!("scene       {}", run.path.display());
    outln!("renderer    GPU on {}", run.adapter);
    outln!("size        {}×{}, {} sample(s)/pixel (target {}×{})", size.x, size.y, run.samples, target.x, target.y);
    let (draws, triangles) = (prepared.draw_calls(), prepared.triangles());
    outln!("frames      {} after 1 warm-up; {draws} draw call(s), {triangles} triangles", run.frames);
    let mesh_mib = prepared.mesh_bytes() as f64 / (1024.0 * 1024.0);
    outln!("upload      {:.2} ms once (meshes: {mesh_mib:.1} MiB, programs, pipelines)", ms(run.upload));
    if let Some(line) = geometry_line(prepared) {
        outln!("geometry    {}", line.trim_start_matches("geometry stage: "));
    }
    if prepared.tessellated_primitives() > 0 {
        outln!(
            "tessellate  {:.2} ms/frame median before the frame's passes (control stage, readback, CPU tessellator): \
             {} primitives generated",
            ms(times.tessellate),
            prepared.tessellated_primitives()
        );
    }
    let (cpu, update) = (ms(times.cpu), ms(times.update));
    outln!("CPU         {cpu:.3} ms/frame median: uniform updates {update:.3} + encode and submit {:.3}", cpu - update);
    let wall = ms(times.wall);
    match times.gpu {
        None => outln!(
            "GPU         {wall:.2} ms/frame median, wall time from submit until the GPU finished (the adapter has no timestamp queries)"
        ),
        Some(gpu) => outln!(
            "GPU         {:.2} ms/frame median, timestamp queries around the frame's passes (wall time submit to done: {wall:.2} ms)",
            ms(gpu)
        ),
    }
    outln!("triangles   {:.1} M/s (wall)", triangles as f64 / times.wall.as_secs_f64() / 1e6);
    match slider {
        Some(Slider { name, time, declared: true }) => {
            outln!("slider      `{name}`: {:.1} µs, one buffer write", time.as_secs_f64() * 1e6)
        }
        Some(Slider { name, declared: false, .. }) => {
            outln!("slider      `{name}` is lowered into the state blocks (built-in program): one write per object")
        }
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

/// The medians of [`FrameTimes`] (`gpu` where the adapter has timestamps).
struct Medians {
    cpu: Duration,
    update: Duration,
    gpu: Option<Duration>,
    wall: Duration,
    tessellate: Duration,
}

impl FrameTimes {
    fn medians(mut self) -> Medians {
        Medians {
            cpu: median(&mut self.cpu),
            update: median(&mut self.update),
            gpu: (!self.gpu.is_empty()).then(|| median(&mut self.gpu)),
            wall: median(&mut self.wall),
            tessellate: median(&mut self.tessellate),
        }
    }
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
