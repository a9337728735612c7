//! The `shadelab` command: render GLIB scenes, and measure the renderer.
//!
//! Each subcommand first records what was typed (clap), then resolves and
//! validates it (sizes, sample counts, `--set` values against the scene),
//! then runs. Errors name the file, line and column where input is involved.

use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

use anyhow::{Context, Result, bail};
use clap::{Parser, Subcommand};
use glam::UVec2;
use shadelab_raster::{RenderOptions, render_counted};
use shadelab_scene::Overrides;
use shadelab_scene::Scene;

use renderer::{Backend, RendererChoice};

mod compare;
mod experiment;
mod explain;
mod gpu;
mod look;
mod renderer;
mod shader;
#[cfg(feature = "viewer")]
mod view;

/// mimalloc keeps freed pages for reuse, where the system allocator returns
/// a frame's large buffers to the kernel and faults them in again on the
/// next frame (9% of a Gouraud frame's time, measured with perf).
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

#[derive(Parser)]
#[command(
    name = "shadelab",
    version,
    about = "A lighting and shading lab: glman's GLIB scenes, rendered and explained"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Render a GLIB scene to a PNG.
    Render {
        /// The GLIB scene file.
        scene: PathBuf,
        /// The PNG to write (atomically).
        #[arg(short, long)]
        output: PathBuf,
        /// Keep the fragments' alpha in the PNG (default: opaque, as glman's window shows the image).
        #[arg(long)]
        alpha: bool,
        #[command(flatten)]
        common: Common,
    },
    /// Explain one pixel: the object and triangle, the varyings, and the lighting term by term.
    Explain(explain::Args),
    /// Render two scenes (or one scene two ways) side by side with a heat map of their difference.
    Compare(compare::Args),
    /// The chapter's exercises as experiments: granularity (exercise 1), shininess (exercise 2).
    Experiment(experiment::Args),
    /// Check glman-style GLSL shader pairs, or export them as WGSL.
    Shader(shader::Args),
    /// List the GPU adapters wgpu finds (what --adapter picks from).
    Adapters,
    /// Open the interactive viewer: sliders, live reload, compare, explain on click.
    #[cfg(feature = "viewer")]
    View(view::Args),
    /// Render a scene repeatedly and report the time per frame.
    Bench {
        /// The GLIB scene file.
        scene: PathBuf,
        /// Frames to time, after one warm-up frame.
        #[arg(long, default_value_t = 20)]
        frames: u32,
        #[command(flatten)]
        common: Common,
    },
}

#[derive(clap::Args)]
struct Common {
    /// Image size as WxH (default: the scene's WindowSize).
    #[arg(long, value_parser = parse_size)]
    size: Option<UVec2>,
    /// Override a uniform, slider or lighting parameter: NAME=VALUE (a number, r,g,b or r,g,b,a, or true/false).
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Which renderer draws (auto: the CPU reference renderer for built-in programs, the GPU for the user's GLSL).
    #[arg(long, value_enum, default_value_t = RendererChoice::Auto)]
    renderer: RendererChoice,
    /// The GPU adapter: an index or part of a name from `shadelab adapters` (default: the best).
    #[arg(long, value_name = "NAME|INDEX")]
    adapter: Option<String>,
    /// Samples per pixel on an ordered grid: 1, 4, 9 or 16.
    #[arg(long, default_value_t = 1)]
    samples: u32,
    /// Worker threads (default: one per core).
    #[arg(long)]
    threads: Option<usize>,
}

pub(crate) fn parse_size(text: &str) -> Result<UVec2, String> {
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(|| format!("`{text}` is not WxH, e.g. 800x600"))?;
    let number = |s: &str| s.trim().parse::<u32>().map_err(|_| format!("`{s}` in `{text}` is not a whole number"));
    let size = UVec2::new(number(w)?, number(h)?);
    if size.x == 0 || size.y == 0 || size.x > 8192 || size.y > 8192 {
        return Err(format!("{text}: each side must be 1 to 8192 pixels"));
    }
    Ok(size)
}

/// A reader that stops early (`shadelab shader check … | head`) closes the
/// pipe, and `println!` then panics; exit quietly instead, with the status a
/// program stopped by SIGPIPE has (128 + 13), as command-line tools do.
fn quiet_on_broken_pipe() {
    let default = std::panic::take_hook();
    std::panic::set_hook(Box::new(move |info| {
        let message = info.payload().downcast_ref::<String>().map_or("", String::as_str);
        if message.starts_with("failed printing to stdout") && message.contains("Broken pipe") {
            std::process::exit(141);
        }
        default(info);
    }));
}

/// The error and its causes, `outer: inner: …`, leaving out a cause whose
/// text the message before already holds (an error that says its source
/// and also returns it).
fn describe(error: &anyhow::Error) -> String {
    let mut text = error.to_string();
    for cause in error.chain().skip(1) {
        let cause = cause.to_string();
        if !text.contains(&cause) {
            text.push_str(": ");
            text.push_str(&cause);
        }
    }
    text
}

fn main() -> ExitCode {
    quiet_on_broken_pipe();
    let cli = Cli::parse();
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            match error.downcast_ref::<shadelab_scene::Error>() {
                Some(scene_error) => eprintln!("{}", scene_error.render()),
                None => eprintln!("error: {}", describe(&error)),
            }
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Render { scene, output, alpha, common } => {
            shadelab_raster::check_png_name(&output)?;
            let (scene, options) = prepare(&scene, &common)?;
            if let Backend::Gpu(mut renderer) = Backend::open(common.renderer, common.adapter.as_deref(), &scene)? {
                return gpu::render(&mut renderer, &scene, &options, &output, alpha);
            }
            let (target, _) = with_threads(common.threads, || render_counted(&scene, &options))??;
            let target = if alpha { target } else { target.opaque() };
            target.write_png(&output)?;
            print_notes(&scene, &[], &[]);
            eprintln!("wrote {} ({}×{}, CPU renderer)", output.display(), target.width(), target.height());
            Ok(())
        }
        Command::Explain(args) => explain::run(args),
        Command::Adapters => gpu::list_adapters(),
        Command::Shader(args) => shader::run(args),
        Command::Compare(args) => compare::run(args),
        Command::Experiment(args) => experiment::run(args),
        #[cfg(feature = "viewer")]
        Command::View(args) => view::run(args),
        Command::Bench { scene: path, frames, common } => {
            let (scene, options) = prepare(&path, &common)?;
            if frames == 0 {
                bail!("--frames must be at least 1");
            }
            if let Backend::Gpu(mut renderer) = Backend::open(common.renderer, common.adapter.as_deref(), &scene)? {
                return gpu::bench(&mut renderer, &path, &scene, &options, frames);
            }
            with_threads(common.threads, || bench(&path, &scene, &options, frames))?
        }
    }
}

/// What the scene's reading and the GLSL translator assumed (warnings), the
/// scene's messages, and the renderer's `notes`, on stderr.
pub(crate) fn print_notes(scene: &Scene, glsl_warnings: &[String], notes: &[String]) {
    for warning in scene.warnings.iter().chain(glsl_warnings) {
        eprintln!("warning: {warning}");
    }
    for message in scene.messages.iter().chain(notes) {
        eprintln!("note: {message}");
    }
}

/// Loads the scene with the `--set` overrides and checks the options.
fn prepare(path: &std::path::Path, common: &Common) -> Result<(Scene, RenderOptions)> {
    let overrides = Overrides::parse(&common.set)?;
    let scene = Scene::load(path, &overrides)?;
    if scene.verbose {
        eprint!("{}", scene.summary());
    }
    Ok((scene, RenderOptions { size: common.size, samples: common.samples }))
}

fn with_threads<T: Send>(threads: Option<usize>, f: impl FnOnce() -> T + Send) -> Result<T> {
    match threads {
        None => Ok(f()),
        Some(0) => bail!("--threads must be at least 1"),
        Some(n) => {
            let pool = rayon::ThreadPoolBuilder::new().num_threads(n).build().context("cannot start threads")?;
            Ok(pool.install(f))
        }
    }
}

fn bench(path: &std::path::Path, scene: &Scene, options: &RenderOptions, frames: u32) -> Result<()> {
    let (warm, stats) = render_counted(scene, options)?;
    let mut times = Vec::with_capacity(frames as usize);
    for _ in 0..frames {
        let start = Instant::now();
        let frame = render_counted(scene, options)?;
        times.push(start.elapsed().as_secs_f64());
        std::hint::black_box(frame);
    }
    times.sort_by(f64::total_cmp);
    let median = times[times.len() / 2];
    println!("scene       {}", path.display());
    println!(
        "size        {}×{}, {} sample(s)/pixel, {} thread(s)",
        warm.width(),
        warm.height(),
        options.samples,
        rayon::current_num_threads()
    );
    println!("frames      {frames} after 1 warm-up");
    println!(
        "median      {:.2} ms/frame (min {:.2}, max {:.2})",
        median * 1e3,
        times[0] * 1e3,
        times[times.len() - 1] * 1e3
    );
    println!(
        "triangles   {} submitted, {} rasterized: {:.1} M/s",
        stats.triangles,
        stats.rasterized,
        stats.triangles as f64 / median / 1e6
    );
    println!("fragments   {}: {:.1} M/s", stats.fragments, stats.fragments as f64 / median / 1e6);
    match peak_memory_kib() {
        Some(kib) => println!("peak memory {:.1} MiB", kib as f64 / 1024.0),
        None => println!("peak memory unknown on this system"),
    }
    Ok(())
}

/// The process's peak resident memory (Linux's VmHWM).
fn peak_memory_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    let line = status.lines().find(|l| l.starts_with("VmHWM:"))?;
    line.split_whitespace().nth(1)?.parse().ok()
}
