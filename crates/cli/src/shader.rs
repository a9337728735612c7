//! `shadelab shader`: glman-style GLSL pairs checked and exported.
//!
//! `check` runs a vertex + fragment pair (or each pair a GLIB scene links) through `shadelab_glsl::translate`
//! (the same path the GPU renderer takes) and prints what the program reads
//! — attributes, user uniforms with their std140 offsets, linked varyings,
//! the built-in state — or the first error at the user's file:line:col.
//! `export --format wgsl` writes each translated stage as a WGSL file, with a
//! header naming the bindings and locations the runtime must provide;
//! `export --format glsl` writes a pair (a built-in program, most often) as
//! self-contained GLSL, its `#include`s spliced in, for a user to start from.

use crate::{out, outln};
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use shadelab_files::DiskFiles;
use shadelab_glsl::{Reflection, ShaderProgram, Source};
use shadelab_render::ProgramSources;
use shadelab_scene::{GeometryShader, TessellationShaders};

/// `shadelab shader …`.
#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    command: Command,
}

#[derive(clap::Subcommand)]
enum Command {
    /// Translate and validate a vertex + fragment pair, and report the uniforms, attributes and varyings.
    Check {
        /// The vertex shader (.vert), or a GLIB scene (.glib): then every program its `Program` lines link is checked.
        vertex: PathBuf,
        /// The fragment shader (.frag); not with a GLIB scene.
        fragment: Option<PathBuf>,
        /// Also print the generated Vulkan-style GLSL of both stages.
        #[arg(long)]
        glsl: bool,
        /// Print the report as JSON instead of text (schema: docs/json.md).
        #[arg(long)]
        json: bool,
    },
    /// Write a pair as WGSL (the translation, NAME.vert.wgsl and NAME.frag.wgsl) or as GLSL (the
    /// pair as written, each `#include` spliced in: a built-in program to start your own from).
    Export {
        /// What to write.
        #[arg(long, value_enum)]
        format: Option<Format>,
        /// The same as `--format wgsl`.
        #[arg(long, conflicts_with = "format")]
        wgsl: bool,
        /// A built-in program (flat, smooth, phong, anisotropic, spot, spotads, exact,
        /// fixedfunction, wireframe), or a vertex shader (.vert) and a fragment shader (.frag).
        #[arg(required = true, num_args = 1..=2, value_name = "NAME | VERT FRAG")]
        shaders: Vec<PathBuf>,
        /// The folder to write into (default: the current one).
        #[arg(short = 'o', long = "output", value_name = "DIR", default_value = ".")]
        output: PathBuf,
        /// Replace GLSL files that exist already (WGSL files are always replaced).
        #[arg(long)]
        force: bool,
    },
}

/// The formats `shader export` writes.
#[derive(Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
enum Format {
    /// The translation, for one's own wgpu program.
    Wgsl,
    /// The glman-style GLSL itself, self-contained.
    Glsl,
}

/// What `check` prints: the generated GLSL too, and as text or JSON.
#[derive(Debug, Clone, Copy)]
struct Output {
    glsl: bool,
    json: bool,
}

/// `shader check a.vert a.frag`: the report (as text, unless `output.json`),
/// and with `glsl` the generated GLSL of both stages.
/// The stages a scene's program adds between the vertex and fragment shaders.
#[derive(Clone, Copy, Default)]
struct Middle<'a> {
    geometry: Option<&'a GeometryShader>,
    tessellation: Option<&'a TessellationShaders>,
}

fn check_pair(vertex: &Path, fragment: &Path, middle: Middle, output: Output) -> Result<ShaderProgram> {
    let program = load(vertex, fragment, middle)?;
    if output.json {
        return Ok(program);
    }
    out!("{}", report(vertex, fragment, &program));
    for warning in &program.warnings {
        outln!("warning: {warning}");
    }
    if output.glsl {
        if let (Some(g), Some(stages)) = (middle.geometry, &program.geometry) {
            outln!("\n// ==== {} (generated: a compute shader) ====\n{}", vertex.display(), stages.vertex.glsl);
            outln!("// ==== {} (generated: a compute shader) ====\n{}", g.path.display(), stages.geometry.glsl);
            outln!("// ==== the vertex stage (generated) ====\n{}", program.vertex.glsl);
        } else if let (Some(t), Some(stages)) = (middle.tessellation, &program.tessellation) {
            outln!("\n// ==== {} (generated: a compute shader) ====\n{}", vertex.display(), stages.vertex.glsl);
            outln!("// ==== {} (generated: a compute shader) ====\n{}", t.control.display(), stages.control.glsl);
            outln!("// ==== {} (generated: the vertex stage) ====\n{}", t.evaluation.display(), program.vertex.glsl);
        } else {
            outln!("\n// ==== {} (generated) ====\n{}", vertex.display(), program.vertex.glsl);
        }
        outln!("// ==== {} (generated) ====\n{}", fragment.display(), program.fragment.glsl);
    }
    Ok(program)
}

/// The JSON form of a checked pair (schema in docs/json.md).
fn pair_json(vertex: &Path, fragment: &Path, program: &ShaderProgram, output: Output) -> serde_json::Value {
    let r = &program.reflection;
    let attributes: Vec<_> =
        r.attributes.iter().map(|a| serde_json::json!({ "location": a.location, "name": a.kind.name() })).collect();
    let uniforms: Vec<_> = r
        .uniforms
        .iter()
        .map(|u| {
            serde_json::json!({
                "name": u.name, "type": u.ty.glsl(), "count": u.count, "offset": u.offset, "default": u.default,
            })
        })
        .collect();
    let varyings: Vec<_> = r
        .varyings
        .iter()
        .map(|v| {
            let mode = interpolation(v);
            serde_json::json!({
                "location": v.location, "name": v.name, "type": v.ty, "interpolation": mode,
                "used_by_fragment": v.used_by_fragment,
            })
        })
        .collect();
    let samplers: Vec<_> = r
        .samplers
        .iter()
        .map(|s| {
            serde_json::json!({
                "name": s.name, "kind": format!("{:?}", s.kind),
                "texture_binding": s.texture_binding, "sampler_binding": s.sampler_binding,
            })
        })
        .collect();
    let mut value = serde_json::json!({
        "vertex": vertex.display().to_string(),
        "fragment": fragment.display().to_string(),
        "attributes": attributes,
        "uniform_block_size": r.uniform_block_size,
        "uniforms": uniforms,
        "varyings": varyings,
        "samplers": samplers,
        "uses_state": r.uses_state,
        "uses_surface": r.uses_surface,
        "warnings": program.warnings.iter().map(ToString::to_string).collect::<Vec<_>>(),
    });
    if let Some(g) = &program.geometry {
        value["geometry"] = serde_json::json!({
            "input": g.input.name(), "output": g.output.name(), "max_vertices": g.max_vertices,
        });
    }
    if let Some(t) = &program.tessellation {
        value["tessellation"] = serde_json::json!({
            "output_vertices": t.output_vertices,
            "domain": t.layout.domain.name(),
            "spacing": t.layout.spacing.name(),
            "clockwise": t.layout.clockwise, "point_mode": t.layout.point_mode,
        });
    }
    if output.glsl {
        value["glsl"] = serde_json::json!({ "vertex": program.vertex.glsl, "fragment": program.fragment.glsl });
    }
    value
}

/// `shader check scene.glib`: checks the shaders of each of the scene's
/// programs that are the user's GLSL, as `shader check a.vert a.frag` would.
fn check_scene(path: &Path, output: Output) -> Result<()> {
    if path.extension().is_none_or(|e| !e.eq_ignore_ascii_case("glib")) {
        bail!(
            "{}: give a vertex and a fragment shader (`shader check a.vert a.frag`), or one GLIB scene (.glib)",
            path.display()
        );
    }
    let scene = shadelab_scene::Scene::load(path, &shadelab_scene::Overrides::new())
        .map_err(|e| anyhow::anyhow!("{}", e.render()))?;
    let mut checked = Vec::new();
    for program in &scene.programs {
        let shadelab_scene::ProgramSource::Glsl { vertex, fragment, geometry, tessellation } = &program.source else {
            continue;
        };
        if !output.json {
            outln!(
                "== program {} (line {}): {} + {}",
                program.name,
                program.line,
                vertex.display(),
                fragment.display()
            );
        }
        let middle = Middle { geometry: geometry.as_ref(), tessellation: tessellation.as_ref() };
        let translated = check_pair(vertex, fragment, middle, output)?;
        let note = shadelab_render::uniforms::undeclared(program, &translated.reflection);
        if let (Some(note), false) = (&note, output.json) {
            outln!("note: {note}");
        }
        // The Program line's values must fit what the shaders declare, as
        // the GPU renderer packs them.
        if let Err(e) = shadelab_render::uniforms::pack(&translated.reflection, |name| program.uniform(name)) {
            return Err(shadelab_render::RenderError::at_uniform(&scene, program, &e.name, e.to_string()).into());
        }
        let mut json = pair_json(vertex, fragment, &translated, output);
        json["program"] = serde_json::json!(program.name);
        json["line"] = serde_json::json!(program.line);
        json["notes"] = serde_json::json!(note.into_iter().collect::<Vec<_>>());
        checked.push(json);
    }
    if output.json {
        let report = serde_json::json!({ "scene": path.display().to_string(), "programs": checked });
        outln!("{}", serde_json::to_string_pretty(&report)?);
    } else if checked.is_empty() {
        outln!("{}: no program uses the user's GLSL (only built-in programs)", path.display());
    }
    Ok(())
}

/// Runs a `shader` subcommand.
pub fn run(args: Args) -> Result<()> {
    match args.command {
        Command::Check { vertex, fragment: None, glsl, json } => check_scene(&vertex, Output { glsl, json }),
        Command::Check { vertex, fragment: Some(_), .. } if vertex.extension().is_some_and(|e| e == "glib") => bail!(
            "{}: a GLIB scene is checked alone (`shader check scene.glib`), without a shader after it",
            vertex.display()
        ),
        Command::Check { vertex, fragment: Some(fragment), glsl, json } => {
            let output = Output { glsl, json };
            let program = check_pair(&vertex, &fragment, Middle::default(), output)?;
            if json {
                outln!("{}", serde_json::to_string_pretty(&pair_json(&vertex, &fragment, &program, output))?);
            }
            Ok(())
        }
        Command::Export { format, wgsl, shaders, output, force } => {
            let format = match (format, wgsl) {
                (Some(format), _) => format,
                (None, true) => Format::Wgsl,
                (None, false) => bail!("say which format to export: --format wgsl (or --wgsl) or --format glsl"),
            };
            let (vertex, fragment) = export_sources(&shaders)?;
            std::fs::create_dir_all(&output).with_context(|| format!("cannot create {}", output.display()))?;
            match format {
                Format::Wgsl => export_wgsl(&vertex, &fragment, &output),
                Format::Glsl => export_glsl(&vertex, &fragment, &output, force),
            }
        }
    }
}

/// The pair `shader export` writes: a built-in program's (one name), or
/// the two files given, each with its includes spliced in.
fn export_sources(shaders: &[PathBuf]) -> Result<(Source, Source)> {
    match shaders {
        [name] => {
            let name = name.to_string_lossy();
            Ok(shadelab_glsl::builtin_source(&name).map_err(|e| {
                anyhow::anyhow!("{}\nhint: give a built-in program's name, or a .vert and a .frag file", e.message)
            })?)
        }
        [vertex, fragment] => Ok((Source::read(&DiskFiles, vertex)?, Source::read(&DiskFiles, fragment)?)),
        _ => bail!("give a built-in program's name, or a vertex and a fragment shader"),
    }
}

/// The file name a source is written under: its own.
fn file_name(source: &Source) -> String {
    source.path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| "shader".into())
}

/// `--format wgsl`: each translated stage as NAME.wgsl, with a header
/// naming the bindings and locations the runtime must provide.
fn export_wgsl(vertex: &Source, fragment: &Source, output: &Path) -> Result<()> {
    let program = translate(vertex, fragment)?;
    let header = bindings_comment(&program.reflection);
    for (source, stage) in [(vertex, &program.vertex), (fragment, &program.fragment)] {
        let target = output.join(format!("{}.wgsl", file_name(source)));
        let text = format!("// {} translated by shadelab\n{header}\n{}", source.path.display(), stage.wgsl()?);
        shadelab_files::write_atomic(&target, text.as_bytes())?;
        eprintln!("wrote {}", target.display());
    }
    Ok(())
}

/// `--format glsl`: the pair as written, includes spliced, once it
/// translates; an existing file is replaced only with `force`.
fn export_glsl(vertex: &Source, fragment: &Source, output: &Path, force: bool) -> Result<()> {
    translate(vertex, fragment)?;
    let targets = [vertex, fragment].map(|source| (output.join(file_name(source)), source));
    if !force && let Some((existing, _)) = targets.iter().find(|(target, _)| target.exists()) {
        bail!("{} exists already; pass --force to replace it", existing.display());
    }
    for (target, source) in &targets {
        shadelab_files::write_atomic(target, source.text.as_bytes())?;
        eprintln!("wrote {}", target.display());
    }
    Ok(())
}

/// Reads and translates a pair.
fn load(vertex: &Path, fragment: &Path, middle: Middle) -> Result<ShaderProgram> {
    if middle.geometry.is_none() && middle.tessellation.is_none() {
        return translate(&Source::read(&DiskFiles, vertex)?, &Source::read(&DiskFiles, fragment)?);
    }
    Ok(ProgramSources::read(&DiskFiles, vertex, middle.geometry, middle.tessellation, fragment)?.translate()?)
}

/// Translates a pair; the error, if any, is the translator's
/// (file:line:col, the line, a caret), and says so when the files'
/// extensions tell they were given the wrong way round.
fn translate(vertex: &Source, fragment: &Source) -> Result<ShaderProgram> {
    shadelab_glsl::translate(vertex, fragment).map_err(|error| {
        let stage = |path: &Path| path.extension().and_then(|e| e.to_str()).map(str::to_ascii_lowercase);
        let swapped = matches!(stage(&vertex.path).as_deref(), Some("frag" | "fs"))
            && matches!(stage(&fragment.path).as_deref(), Some("vert" | "vs"));
        if swapped {
            let (v, f) = (vertex.path.display(), fragment.path.display());
            anyhow::anyhow!("{error}\nhint: the vertex shader comes first: {f} {v}")
        } else {
            error.into()
        }
    })
}

/// The report `check` prints.
fn report(vertex: &Path, fragment: &Path, program: &ShaderProgram) -> String {
    let r = &program.reflection;
    let mut out = String::new();
    let middle = match (&program.geometry, &program.tessellation) {
        (None, None) => "",
        (Some(_), None) => " + a geometry shader",
        (None, Some(_)) => " + tessellation shaders",
        (Some(_), Some(_)) => " + tessellation shaders + a geometry shader",
    };
    let _ = writeln!(out, "ok: {}{middle} + {} translate and validate", vertex.display(), fragment.display());
    if let Some(t) = &program.tessellation {
        let _ = writeln!(
            out,
            "tessellation: patches of {} vertices out, {}, {}; the control stage runs as a compute pass, the \
             tessellator on the CPU",
            t.output_vertices,
            t.layout.domain.name(),
            t.layout.spacing.name()
        );
    }
    if let Some(g) = &program.geometry {
        let _ = writeln!(
            out,
            "geometry: takes {}, emits {} (at most {} vertices each), run as compute passes",
            g.input.name(),
            g.output.name(),
            g.max_vertices
        );
    }
    let _ = writeln!(out, "attributes:");
    for a in &r.attributes {
        let _ = writeln!(out, "  location {}  {}", a.location, a.kind.name());
    }
    if r.uniforms.is_empty() {
        let _ = writeln!(out, "uniforms: none");
    } else {
        let _ = writeln!(
            out,
            "uniforms (block ShadelabUniforms, group 0 binding 1, std140, {} bytes):",
            r.uniform_block_size
        );
        for u in &r.uniforms {
            let initial = match &u.default {
                Some(numbers) => {
                    let numbers: Vec<String> = numbers.iter().map(f32::to_string).collect();
                    format!("  (until the Program line sets it: {})", numbers.join(" "))
                }
                None => String::new(),
            };
            let _ = writeln!(out, "  offset {:>4}  {:<6} {}{initial}", u.offset, u.ty.glsl(), declared_name(u));
        }
    }
    if r.varyings.is_empty() {
        let _ = writeln!(out, "varyings: none");
    } else {
        let _ = writeln!(out, "varyings:");
        for v in &r.varyings {
            let mode = interpolation(v);
            let unused = if v.used_by_fragment { "" } else { "  (not read by the fragment shader)" };
            let _ = writeln!(out, "  location {}  {:<13} {:<6} {}{unused}", v.location, mode, v.ty, v.name);
        }
    }
    for s in &r.samplers {
        let _ = writeln!(
            out,
            "sampler {} ({:?}): texture binding {}, sampler binding {}",
            s.name, s.kind, s.texture_binding, s.sampler_binding
        );
    }
    let _ = writeln!(out, "state block (ShadelabState, binding 0): {}", if r.uses_state { "read" } else { "not read" });
    if r.uses_surface {
        let _ = writeln!(out, "surface block (ShadelabSurface, binding 2): read");
    }
    out
}

/// How a varying crosses the triangle: `flat`, `noperspective` or `smooth`.
fn interpolation(v: &shadelab_glsl::Varying) -> &'static str {
    if v.flat {
        "flat"
    } else if v.noperspective {
        "noperspective"
    } else {
        "smooth"
    }
}

/// A uniform's name as declared: `uKa`, or `uWeights[5]` for an array.
fn declared_name(u: &shadelab_glsl::UniformField) -> String {
    match u.count {
        Some(n) => format!("{}[{n}]", u.name),
        None => u.name.clone(),
    }
}

/// A WGSL comment listing what the exported shader expects.
fn bindings_comment(r: &Reflection) -> String {
    let mut out = String::from("// group 0, binding 0: ShadelabState (shadelab_glsl::state::StateBlock, std140)\n");
    if r.uniform_block_size > 0 {
        let fields: Vec<String> =
            r.uniforms.iter().map(|u| format!("{} {} @{}", u.ty.glsl(), declared_name(u), u.offset)).collect();
        let _ = writeln!(
            out,
            "// group 0, binding 1: ShadelabUniforms, {} bytes: {}",
            r.uniform_block_size,
            fields.join(", ")
        );
    }
    if r.uses_surface {
        out.push_str("// group 0, binding 2: ShadelabSurface (shadelab_glsl::state::GpuSurface)\n");
    }
    for s in &r.samplers {
        let _ = writeln!(
            out,
            "// group 0, bindings {} and {}: texture and sampler of {}",
            s.texture_binding, s.sampler_binding, s.name
        );
    }
    let attributes: Vec<String> = r.attributes.iter().map(|a| format!("{} {}", a.location, a.kind.name())).collect();
    let _ = writeln!(out, "// vertex inputs (location name): {}", attributes.join(", "));
    out.push_str("// the vertex stage writes wgpu clip space (depth already mapped to [0, w])\n");
    out
}
