//! The `shadelab` command: render GLIB scenes, and measure the renderer.
//!
//! Each subcommand first records what was typed (clap), then resolves and
//! validates it (sizes, sample counts, `--set` values against the scene),
//! then runs. Errors name the file, line and column where input is involved.

use std::process::ExitCode;

use anyhow::{Context, Result};
use clap::{Parser, Subcommand};
use glam::UVec2;
use shadelab_raster::RenderOptions;
use shadelab_scene::{Overrides, Scene};

use renderer::SceneArgs;

mod adapters;
mod bench;
mod compare;
mod experiment;
mod explain;
mod look;
mod render;
mod renderer;
mod shader;
#[cfg(feature = "viewer")]
mod view;

/// mimalloc keeps freed pages for reuse, where the system allocator returns
/// a frame's large buffers to the kernel and faults them in again on the
/// next frame (9% of a Gouraud frame's time, measured with perf).
#[cfg(not(feature = "count-allocations"))]
#[global_allocator]
static ALLOCATOR: mimalloc::MiMalloc = mimalloc::MiMalloc;

/// With `--features count-allocations`, the system allocator, counted, so
/// that `bench` can say what its frames allocate.
#[cfg(feature = "count-allocations")]
#[global_allocator]
static ALLOCATOR: stats_alloc::StatsAlloc<std::alloc::System> = stats_alloc::StatsAlloc::system();

/// Allocations made so far and their bytes, where they are counted.
fn allocations() -> Option<(u64, u64)> {
    #[cfg(feature = "count-allocations")]
    {
        let stats = ALLOCATOR.stats();
        Some(((stats.allocations + stats.reallocations) as u64, stats.bytes_allocated as u64))
    }
    #[cfg(not(feature = "count-allocations"))]
    None
}

/// The exit statuses, as `--help` and the README list them.
const EXIT_STATUS: &str = "Exit status: 0 success; 1 the job failed (a bad scene or shader, a render error, \
a comparison over --fail-above, no GPU adapter for `adapters`); 2 a usage error (checked before any work starts); \
141 stdout was closed early (`| head`).

Logging: wgpu's, naga's and the viewer's warnings are shown (-q: errors only, -v: info, -vv: debug); \
RUST_LOG=wgpu=debug,… overrides.";

#[derive(Parser)]
#[command(
    name = "shadelab",
    version,
    about = "A lighting and shading lab: glman's GLIB scenes, rendered and explained",
    after_help = EXIT_STATUS
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
    #[command(flatten)]
    verbosity: clap_verbosity_flag::Verbosity<clap_verbosity_flag::WarnLevel>,
}

#[derive(Subcommand)]
enum Command {
    /// Render a GLIB scene to a PNG.
    Render(render::Args),
    /// Explain one pixel: the object and triangle, the varyings, and the lighting term by term.
    Explain(explain::Args),
    /// Render two scenes (or one scene two ways) side by side with a heat map of their difference.
    Compare(compare::Args),
    /// The chapter's exercises as experiments: granularity (exercise 1), shininess (exercise 2).
    Experiment(experiment::Args),
    /// Check glman-style GLSL shader pairs, or export them as WGSL.
    Shader(shader::Args),
    /// List the GPU adapters wgpu finds (what --adapter picks from); none found is exit status 1.
    Adapters {
        /// Print the list as JSON instead of text (schema: docs/json.md).
        #[arg(long)]
        json: bool,
    },
    /// Open the interactive viewer: sliders, live reload, compare, explain on click.
    #[cfg(feature = "viewer")]
    View(view::Args),
    /// Render a scene repeatedly and report the time per frame.
    Bench(bench::Args),
    /// Print a shell completion script: `shadelab completions bash > /etc/bash_completion.d/shadelab`.
    Completions {
        /// The shell.
        #[arg(value_enum)]
        shell: clap_complete::Shell,
    },
    /// Print the manual page (roff): `shadelab man > shadelab.1; man ./shadelab.1`.
    Man,
}

/// The arguments `render` and `bench` share.
#[derive(clap::Args)]
struct Common {
    #[command(flatten)]
    scene: SceneArgs,
    /// Image size as WxH, or one number for a square (default: the scene's WindowSize).
    #[arg(long, value_parser = parse_size)]
    size: Option<UVec2>,
    /// Samples per pixel on an ordered grid: 1, 4, 9 or 16.
    #[arg(long, default_value_t = 1, value_parser = parse_samples)]
    samples: u32,
    /// Worker threads (default: one per core).
    #[arg(long, value_parser = clap::value_parser!(u16).range(1..=1024))]
    threads: Option<u16>,
}

/// `--samples`: the ordered grids the renderers take.
pub(crate) fn parse_samples(text: &str) -> Result<u32, String> {
    match text.parse::<u32>() {
        Ok(n @ (1 | 4 | 9 | 16)) => Ok(n),
        _ => Err(format!("`{text}` samples: use 1, 4, 9 or 16 (a 1×1 to 4×4 grid per pixel)")),
    }
}

/// `--size`: WxH, or one number for a square (`512` is 512x512).
pub(crate) fn parse_size(text: &str) -> Result<UVec2, String> {
    let number = |s: &str| s.trim().parse::<u32>().map_err(|_| format!("`{s}` in `{text}` is not a whole number"));
    let size = match text.split_once(['x', 'X']) {
        Some((w, h)) => UVec2::new(number(w)?, number(h)?),
        None => UVec2::splat(text.trim().parse::<u32>().map_err(|_| format!("`{text}` is not WxH, e.g. 800x600"))?),
    };
    if size.x == 0 || size.y == 0 || size.x > 8192 || size.y > 8192 {
        return Err(format!("{text}: each side must be 1 to 8192 pixels"));
    }
    Ok(size)
}

/// `println!` that returns the write's error instead of panicking on it: a
/// reader that stops early (`shadelab shader check … | head`) closes the
/// pipe, and `main` then exits quietly (see [`exit_code`]).
macro_rules! outln {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        writeln!(std::io::stdout().lock(), $($arg)*)?
    }};
}

/// `print!` as [`outln!`] does it.
macro_rules! out {
    ($($arg:tt)*) => {{
        use std::io::Write as _;
        write!(std::io::stdout().lock(), $($arg)*)?
    }};
}
pub(crate) use {out, outln};

/// The exit status of a failed run: a closed stdout pipe is the status a
/// program stopped by SIGPIPE has (128 + 13), printed nothing, as
/// command-line tools do; anything else is 1 (a failed job). Usage errors
/// exit with 2 before any work starts (clap).
fn exit_code(error: &anyhow::Error) -> Option<ExitCode> {
    let broken_pipe = error.chain().any(|cause| {
        cause.downcast_ref::<std::io::Error>().is_some_and(|e| e.kind() == std::io::ErrorKind::BrokenPipe)
    });
    broken_pipe.then(|| ExitCode::from(141))
}

/// The report of a failed run, as stderr shows it: a scene's or a GLSL
/// translation's error through miette's graphical handler when `graphical`
/// (stderr is a terminal and `NO_COLOR` is unset: colour, the source line, a
/// label), else as plain `error: file:line:col: message` lines with the line
/// and a caret.
fn report(error: &anyhow::Error, graphical: bool) -> String {
    let scene = error.downcast_ref::<shadelab_scene::Error>();
    let glsl = error.downcast_ref::<shadelab_glsl::Error>();
    if graphical {
        let handler = miette::GraphicalReportHandler::new();
        let mut out = String::new();
        let rendered = match (scene, glsl) {
            (Some(e), _) => Some(handler.render_report(&mut out, e)),
            (_, Some(e)) => Some(handler.render_report(&mut out, &GlslReport(e))),
            _ => None,
        };
        if rendered.is_some_and(|r| r.is_ok()) {
            return out;
        }
    }
    match scene {
        Some(e) => with_error_prefix(&e.render()),
        None => format!("error: {}\n", describe(error)),
    }
}

/// A GLSL error for miette: its headline as the message (the library's
/// `Display` carries the line and caret too), its source and label.
#[derive(Debug)]
struct GlslReport<'a>(&'a shadelab_glsl::Error);

impl std::fmt::Display for GlslReport<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0.headline())
    }
}

impl std::error::Error for GlslReport<'_> {}

impl miette::Diagnostic for GlslReport<'_> {
    fn code<'a>(&'a self) -> Option<Box<dyn std::fmt::Display + 'a>> {
        self.0.code()
    }

    fn source_code(&self) -> Option<&dyn miette::SourceCode> {
        self.0.source_code()
    }

    fn labels(&self) -> Option<Box<dyn Iterator<Item = miette::LabeledSpan> + '_>> {
        self.0.labels()
    }
}

/// A scene's errors with each headline (`file:line:col: message`) after
/// `error: `, as every other error line starts; the source lines and carets
/// under them are kept as they are.
fn with_error_prefix(rendered: &str) -> String {
    rendered
        .lines()
        .map(
            |line| {
                if line.starts_with(' ') || line.is_empty() { format!("{line}\n") } else { format!("error: {line}\n") }
            },
        )
        .collect()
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

/// Installs the logger the libraries log through (wgpu, naga, egui,
/// eframe, winit): warnings by default, `-q`/`-v` to change it, `RUST_LOG`
/// over both.
fn init_logger(level: log::LevelFilter) {
    let mut builder = env_logger::Builder::new();
    builder.filter_level(level).format_timestamp(None);
    // Probing for OpenGL adapters on a machine without an EGL driver logs
    // errors that only say so; `-v` shows them.
    if level <= log::LevelFilter::Warn {
        builder.filter_module("wgpu_hal::gles::egl", log::LevelFilter::Off);
    }
    if let Ok(filters) = std::env::var("RUST_LOG") {
        builder.parse_filters(&filters);
    }
    // A second logger (tests) is not an error.
    let _ = builder.try_init();
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    init_logger(cli.verbosity.log_level_filter());
    match run(cli) {
        Ok(()) => ExitCode::SUCCESS,
        Err(error) => {
            if let Some(code) = exit_code(&error) {
                return code;
            }
            use std::io::IsTerminal as _;
            let graphical = std::io::stderr().is_terminal() && std::env::var_os("NO_COLOR").is_none();
            eprint!("{}", report(&error, graphical));
            ExitCode::FAILURE
        }
    }
}

fn run(cli: Cli) -> Result<()> {
    match cli.command {
        Command::Render(args) => render::run(args),
        Command::Explain(args) => explain::run(args),
        Command::Adapters { json } => adapters::run(json),
        Command::Completions { shell } => {
            // Into memory first: clap_complete panics on a failed write.
            let mut script = Vec::new();
            clap_complete::generate(shell, &mut <Cli as clap::CommandFactory>::command(), "shadelab", &mut script);
            out!("{}", String::from_utf8_lossy(&script));
            Ok(())
        }
        Command::Man => {
            let mut page = Vec::new();
            clap_mangen::Man::new(<Cli as clap::CommandFactory>::command()).render(&mut page)?;
            out!("{}", String::from_utf8_lossy(&page));
            Ok(())
        }
        Command::Shader(args) => shader::run(args),
        Command::Compare(args) => compare::run(args),
        Command::Experiment(args) => experiment::run(args),
        #[cfg(feature = "viewer")]
        Command::View(args) => view::run(args),
        Command::Bench(args) => bench::run(args),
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
fn prepare(common: &Common) -> Result<(Scene, RenderOptions)> {
    let overrides = Overrides::parse(&common.scene.set)?;
    let scene = Scene::load(&common.scene.scene, &overrides)?;
    if scene.verbose {
        eprint!("{}", scene.summary());
    }
    Ok((scene, RenderOptions { size: common.size, samples: common.samples }))
}

fn with_threads<T: Send>(threads: Option<u16>, f: impl FnOnce() -> T + Send) -> Result<T> {
    match threads {
        None => Ok(f()),
        Some(n) => {
            let pool =
                rayon::ThreadPoolBuilder::new().num_threads(usize::from(n)).build().context("cannot start threads")?;
            Ok(pool.install(f))
        }
    }
}

/// A bar on stderr for `len` steps of `what` (`bench`'s frames, an
/// experiment's rungs); indicatif draws nothing when stderr is not a terminal.
pub(crate) fn progress(len: usize, what: &str) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(len as u64);
    if let Ok(style) = indicatif::ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} {elapsed}") {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    bar
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_size_is_wxh_or_one_number_for_a_square() {
        assert_eq!(parse_size("800x600"), Ok(UVec2::new(800, 600)));
        assert_eq!(parse_size("66"), Ok(UVec2::splat(66)));
        assert_eq!(parse_size("abc"), Err("`abc` is not WxH, e.g. 800x600".to_string()));
        assert_eq!(parse_size("0"), Err("0: each side must be 1 to 8192 pixels".to_string()));
        assert!(parse_size("8193x2").is_err());
    }

    #[test]
    fn a_glsl_error_reports_through_miette_with_its_line_number_and_label() {
        let error = shadelab_glsl::Error {
            file: "s.frag".into(),
            line: 12,
            column: 9,
            message: "`vNormal` is not linked".into(),
            source_line: "in vec3 vNormal;".into(),
        };
        let mut out = String::new();
        miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor())
            .render_report(&mut out, &GlslReport(&error))
            .unwrap();
        assert!(out.contains("s.frag:12:9: `vNormal` is not linked"), "{out}");
        assert!(out.contains("12 │ in vec3 vNormal;"), "{out}");
        assert!(out.contains("here"), "{out}");
        // Piped, the plain form: as the library prints it, after `error: `.
        let plain = report(&anyhow::Error::new(error), false);
        assert_eq!(plain, "error: s.frag:12:9: `vNormal` is not linked\n 12 | in vec3 vNormal;\n    |         ^\n");
    }
}
