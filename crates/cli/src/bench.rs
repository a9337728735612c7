//! `shadelab bench SCENE`: renders a scene frame after frame and reports
//! the time per frame, on the CPU reference renderer or the GPU renderer
//! ([`crate::renderer::Backend::open`] says which), as text or as JSON
//! (docs/json.md). Each report is one struct: the JSON serializes it, the
//! text prints it.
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

use anyhow::{Context, Result};
use serde::Serialize;
use shadelab_gpu::{PreparedScene, Renderer};
use shadelab_raster::{RenderOptions, render_counted, render_into};
use shadelab_scene::{ProgramId, Scene, UniformValue};

use crate::renderer::Backend;
use crate::{Common, outln};

/// `shadelab bench`.
#[derive(clap::Args)]
pub struct Args {
    /// Frames to time, after one warm-up frame (1 to 100000).
    #[arg(long, default_value_t = 20, value_parser = clap::value_parser!(u32).range(1..=100_000))]
    frames: u32,
    /// Print the timings as JSON instead of text (schema: docs/json.md).
    #[arg(long)]
    json: bool,
    #[command(flatten)]
    common: Common,
}

/// Times the scene's frames and prints the report.
pub fn run(args: Args) -> Result<()> {
    let common = &args.common;
    let (scene, options) = crate::prepare(common)?;
    let path = &common.scene.scene;
    if let Backend::Gpu(mut renderer) = Backend::open(common.scene.renderer, common.scene.adapter.as_deref(), &scene)? {
        let report = on_gpu(&mut renderer, path, &scene, &options, args.frames)?;
        return if args.json { print_json(&report) } else { report.print() };
    }
    let report = crate::with_threads(common.threads, || on_cpu(path, &scene, &options, args.frames))??;
    if args.json { print_json(&report) } else { report.print() }
}

fn print_json(report: &impl Serialize) -> Result<()> {
    outln!("{}", serde_json::to_string_pretty(report)?);
    Ok(())
}

/// The CPU bench's report.
#[derive(Serialize)]
struct CpuReport {
    scene: String,
    renderer: &'static str,
    /// The CPU renderer runs on no adapter: always `null`.
    adapter: Option<String>,
    size: [u32; 2],
    samples: u32,
    threads: usize,
    frames: u32,
    median_ms: f64,
    min_ms: f64,
    max_ms: f64,
    triangles: u64,
    rasterized: u64,
    fragments: u64,
    fragments_per_s: f64,
    peak_memory_mib: Option<f64>,
    /// Counted only with `--features count-allocations`.
    allocations_per_frame: Option<u64>,
    allocated_bytes_per_frame: Option<u64>,
}

/// Times `frames` frames of `scene` on the CPU, each drawn into the
/// warm-up frame's target, as a viewer would.
fn on_cpu(path: &Path, scene: &Scene, options: &RenderOptions, frames: u32) -> Result<CpuReport> {
    let (mut warm, stats) = render_counted(scene, options)?;
    let mut times = Vec::with_capacity(frames as usize);
    let bar = crate::progress(frames as usize, "bench");
    let mut allocated = (0, 0);
    for _ in 0..frames {
        let before = crate::allocations();
        let start = Instant::now();
        std::hint::black_box(render_into(scene, options, &mut warm)?);
        times.push(start.elapsed().as_secs_f64());
        if let (Some(before), Some(after)) = (before, crate::allocations()) {
            allocated = (allocated.0 + after.0 - before.0, allocated.1 + after.1 - before.1);
        }
        bar.inc(1);
    }
    bar.finish_and_clear();
    let frames_run = u64::from(frames.max(1));
    let per_frame = cfg!(feature = "count-allocations").then(|| (allocated.0 / frames_run, allocated.1 / frames_run));
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];
    Ok(CpuReport {
        scene: path.display().to_string(),
        renderer: "cpu",
        adapter: None,
        size: [warm.width(), warm.height()],
        samples: options.samples,
        threads: rayon::current_num_threads(),
        frames,
        median_ms: median * 1e3,
        min_ms: times[0] * 1e3,
        max_ms: times[times.len() - 1] * 1e3,
        triangles: stats.triangles,
        rasterized: stats.rasterized,
        fragments: stats.fragments,
        fragments_per_s: stats.fragments as f64 / median,
        peak_memory_mib: peak_memory_kib().map(|kib| kib as f64 / 1024.0),
        allocations_per_frame: per_frame.map(|(count, _)| count),
        allocated_bytes_per_frame: per_frame.map(|(_, bytes)| bytes),
    })
}

impl CpuReport {
    /// The report for people.
    fn print(&self) -> Result<()> {
        let [width, height] = self.size;
        outln!("scene       {}", self.scene);
        outln!("size        {width}×{height}, {} sample(s)/pixel, {} thread(s)", self.samples, self.threads);
        outln!("frames      {} after 1 warm-up", self.frames);
        outln!("median      {:.2} ms/frame (min {:.2}, max {:.2})", self.median_ms, self.min_ms, self.max_ms);
        let triangles_per_s = self.triangles as f64 / self.median_ms / 1e3;
        outln!("triangles   {} submitted, {} rasterized: {triangles_per_s:.1} M/s", self.triangles, self.rasterized);
        outln!("fragments   {}: {:.1} M/s", self.fragments, self.fragments_per_s / 1e6);
        match self.peak_memory_mib {
            Some(mib) => outln!("peak memory {mib:.1} MiB"),
            None => outln!("peak memory unknown on this system"),
        }
        if let (Some(count), Some(bytes)) = (self.allocations_per_frame, self.allocated_bytes_per_frame) {
            outln!("allocated   {count} times a frame, {bytes} bytes (system allocator, counted)");
        }
        Ok(())
    }
}

/// The process's peak resident memory (Linux's VmHWM).
fn peak_memory_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}

/// The GPU bench's report (times are medians per frame, in ms).
#[derive(Serialize)]
struct GpuReport {
    scene: String,
    renderer: &'static str,
    adapter: String,
    size: [u32; 2],
    /// The render target's size (supersampled), for the text.
    #[serde(skip)]
    target: [u32; 2],
    samples: u32,
    frames: u32,
    draw_calls: usize,
    triangles: u64,
    /// Once: meshes, programs, pipelines.
    upload_ms: f64,
    mesh_bytes: u64,
    geometry_bytes: u64,
    geometry_chunks: usize,
    tessellated_primitives: u64,
    tessellate_ms: f64,
    /// Uniform updates, encoding and submitting.
    cpu_ms: f64,
    uniform_update_ms: f64,
    /// By timestamp queries; `None` where the adapter has none.
    gpu_ms: Option<f64>,
    /// Submit to done.
    wall_ms: f64,
    slider: Option<Slider>,
    /// [`crate::render::geometry_line`], for the text.
    #[serde(skip)]
    geometry: Option<String>,
}

/// A slider change, timed ([`some_uniform`]).
#[derive(Serialize)]
struct Slider {
    name: String,
    us: f64,
    /// Whether the program's shaders declare the uniform (one buffer write).
    one_buffer_write: bool,
}

/// Times `frames` frames of `scene` on the GPU, and one slider change.
fn on_gpu(
    renderer: &mut Renderer,
    path: &Path,
    scene: &Scene,
    options: &RenderOptions,
    frames: u32,
) -> Result<GpuReport> {
    let started = Instant::now();
    let prepared = renderer.prepare(scene, options).context("preparing the scene on the GPU")?;
    let upload = started.elapsed();
    renderer.frame(&prepared, true)?;
    let times = time_frames(renderer, &prepared, scene, frames)?.medians();
    let slider = match some_uniform(scene) {
        Some((program, name, value)) => {
            let start = Instant::now();
            let one_buffer_write = renderer.set_uniform(&prepared, program, &name, &value)?;
            Some(Slider { name, us: start.elapsed().as_secs_f64() * 1e6, one_buffer_write })
        }
        None => None,
    };
    let (size, target) = (prepared.image_size(), prepared.target_size());
    Ok(GpuReport {
        scene: path.display().to_string(),
        renderer: "gpu",
        adapter: renderer.adapter().to_string(),
        size: size.to_array(),
        target: target.to_array(),
        samples: options.samples,
        frames,
        draw_calls: prepared.draw_calls(),
        triangles: prepared.triangles(),
        upload_ms: ms(upload),
        mesh_bytes: prepared.mesh_bytes(),
        geometry_bytes: prepared.geometry_bytes(),
        geometry_chunks: prepared.geometry_chunks(),
        tessellated_primitives: prepared.tessellated_primitives(),
        tessellate_ms: ms(times.tessellate),
        cpu_ms: ms(times.cpu),
        uniform_update_ms: ms(times.update),
        gpu_ms: times.gpu.map(ms),
        wall_ms: ms(times.wall),
        slider,
        geometry: crate::render::geometry_line(&prepared),
    })
}

impl GpuReport {
    /// The report for people.
    fn print(&self) -> Result<()> {
        let ([width, height], [target_width, target_height]) = (self.size, self.target);
        outln!("scene       {}", self.scene);
        outln!("renderer    GPU on {}", self.adapter);
        outln!(
            "size        {width}×{height}, {} sample(s)/pixel (target {target_width}×{target_height})",
            self.samples
        );
        let (draws, triangles) = (self.draw_calls, self.triangles);
        outln!("frames      {} after 1 warm-up; {draws} draw call(s), {triangles} triangles", self.frames);
        let mesh_mib = self.mesh_bytes as f64 / (1024.0 * 1024.0);
        outln!("upload      {:.2} ms once (meshes: {mesh_mib:.1} MiB, programs, pipelines)", self.upload_ms);
        if let Some(line) = &self.geometry {
            outln!("geometry    {}", line.trim_start_matches("geometry stage: "));
        }
        if self.tessellated_primitives > 0 {
            outln!(
                "tessellate  {:.2} ms/frame median before the frame's passes (control stage, readback, CPU tessellator): \
                 {} primitives generated",
                self.tessellate_ms,
                self.tessellated_primitives
            );
        }
        let (cpu, update, wall) = (self.cpu_ms, self.uniform_update_ms, self.wall_ms);
        outln!(
            "CPU         {cpu:.3} ms/frame median: uniform updates {update:.3} + encode and submit {:.3}",
            cpu - update
        );
        match self.gpu_ms {
            None => outln!(
                "GPU         {wall:.2} ms/frame median, wall time from submit until the GPU finished (the adapter has no timestamp queries)"
            ),
            Some(gpu) => outln!(
                "GPU         {gpu:.2} ms/frame median, timestamp queries around the frame's passes (wall time submit to done: {wall:.2} ms)"
            ),
        }
        outln!("triangles   {:.1} M/s (wall)", triangles as f64 / wall / 1e3);
        match &self.slider {
            Some(Slider { name, us, one_buffer_write: true }) => {
                outln!("slider      `{name}`: {us:.1} µs, one buffer write")
            }
            Some(Slider { name, one_buffer_write: false, .. }) => {
                outln!("slider      `{name}` is lowered into the state blocks (built-in program): one write per object")
            }
            None => outln!("slider      none in this scene"),
        }
        Ok(())
    }
}

fn median(times: &mut [Duration]) -> Duration {
    times.sort();
    times[times.len() / 2]
}

fn ms(d: Duration) -> f64 {
    d.as_secs_f64() * 1e3
}

/// A user uniform of the scene to time a slider change with.
fn some_uniform(scene: &Scene) -> Option<(ProgramId, String, UniformValue)> {
    scene
        .programs
        .iter()
        .enumerate()
        .find_map(|(i, p)| p.uniforms.first().map(|u| (ProgramId(i), u.name.clone(), u.value.clone())))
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
