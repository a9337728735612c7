//! `shadelab explain`: one pixel's lighting, term by term, as text or JSON
//! (the JSON schema is in docs/explain.md). The numbers come from
//! `shadelab_raster::explain`, which runs the renderer's own evaluation.

use crate::{out, outln};
use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::Result;
use glam::{UVec2, Vec3, Vec4};
use serde_json::{Value, json};
use shadelab_light::{AmbientRule, Brush, LightTerms, Rules, Specular, SpecularVector};
use shadelab_raster::detail::{Evaluation, ShaderTrace, Stage, TraceKind};
use shadelab_raster::explain::Explanation;
use shadelab_scene::{Overrides, Scene};

/// `shadelab explain SCENE --pixel X,Y`.
#[derive(clap::Args)]
pub struct Args {
    /// The GLIB scene file.
    scene: PathBuf,
    /// The pixel as X,Y: X from the left, Y from the top, both from 0.
    #[arg(long, value_parser = parse_pixel)]
    pixel: UVec2,
    /// Image size as WxH (default: the scene's WindowSize).
    #[arg(long, value_parser = crate::parse_size)]
    size: Option<UVec2>,
    /// Override a uniform, slider or lighting parameter: NAME=VALUE.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// Print JSON instead of text.
    #[arg(long)]
    json: bool,
}

fn parse_pixel(text: &str) -> Result<UVec2, String> {
    let (x, y) = text.split_once(',').ok_or_else(|| format!("`{text}` is not X,Y, e.g. 300,200"))?;
    let number = |s: &str| s.trim().parse::<u32>().map_err(|_| format!("`{s}` in `{text}` is not a whole number"));
    Ok(UVec2::new(number(x)?, number(y)?))
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<()> {
    let scene = Scene::load(&args.scene, &Overrides::parse(&args.set)?)?;
    let explanation = shadelab_raster::explain(&scene, args.size, args.pixel)?;
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&to_json(&scene, args.pixel, explanation.as_ref()))?);
    } else {
        out!("{}", to_text(&scene, args.pixel, explanation.as_ref()));
    }
    // What the shader did before it stopped is printed; the job failed.
    match explanation.and_then(|x| x.detail.shader).and_then(|s| s.error) {
        Some(error) => anyhow::bail!("the fragment shader stopped at this pixel: {error}"),
        None => Ok(()),
    }
}

fn rules_name(rules: Rules) -> String {
    let specular = match rules.specular {
        Specular::Reflection => "reflection specular (R·E)^SH",
        Specular::HalfAngle => "half-angle specular (N·H)^SH",
        Specular::Anisotropic(Brush::Tangent) => "anisotropic specular along the tangent",
        Specular::Anisotropic(Brush::Bitangent) => "anisotropic specular along the bitangent",
    };
    let ambient = match rules.ambient {
        AmbientRule::OpenGl => "OpenGL's ambient (attenuated, spot-scaled)",
        AmbientRule::Book => "the book's ambient (not attenuated)",
    };
    format!("{specular}, {ambient}")
}

fn v3(v: Vec3) -> String {
    format!("({:.4}, {:.4}, {:.4})", v.x, v.y, v.z)
}

fn v4(v: Vec4) -> String {
    format!("({:.4}, {:.4}, {:.4}, {:.4})", v.x, v.y, v.z, v.w)
}

fn list(values: &[f32]) -> String {
    let items: Vec<String> = values.iter().map(|v| format!("{v:.4}")).collect();
    format!("({})", items.join(", "))
}

/// The readable form.
pub fn to_text(scene: &Scene, pixel: UVec2, explanation: Option<&Explanation>) -> String {
    let mut out = String::new();
    let Some(x) = explanation else {
        let _ = writeln!(out, "pixel {},{} shows the background {}", pixel.x, pixel.y, v4(scene.background));
        return out;
    };
    let w = &mut out;
    let _ = writeln!(w, "pixel {},{} of {}×{}: {}", pixel.x, pixel.y, x.size.x, x.size.y, x.label);
    let side = if x.front_facing { "front" } else { "back" };
    let _ = writeln!(w, "  triangle {} ({side} face), vertices {:?}, depth {:.6}", x.triangle, x.vertices, x.depth);
    if let Some(trace) = &x.detail.shader {
        shader_text(w, scene, x, trace);
        if trace.error.is_none() {
            pixel_text(w, x);
        }
        return out;
    }
    let program = if x.wireframe { "wireframe (per-vertex colours, smooth)" } else { x.shading.name() };
    let _ = writeln!(w, "  program {program}: {}", rules_name(x.rules));
    let _ = writeln!(
        w,
        "  weights: perspective-correct {}, screen {}, provoking vertex {}",
        list(&x.weights.perspective),
        list(&x.weights.screen),
        x.vertices[x.provoking]
    );
    let _ = writeln!(w, "varyings (interpolated):");
    for (name, value) in &x.detail.varyings {
        let _ = writeln!(w, "  {name} = {}", list(value));
    }
    for evaluation in &x.detail.evaluations {
        evaluation_text(w, evaluation);
    }
    let lit = if let [only] = x.detail.evaluations.as_slice() {
        let _ = writeln!(w, "lit colour = the fragment evaluation's = {}", v4(only.breakdown.color));
        only.breakdown.color
    } else {
        let weighted: Vec4 = x.detail.evaluations.iter().map(|e| e.weight * e.breakdown.color).sum();
        let _ = writeln!(w, "lit colour = Σ weight × vertex colour = {}", v4(weighted));
        weighted
    };
    if let Some(t) = &x.detail.texture {
        let level = if t.lod <= 0.0 { "magnified, level 0".to_string() } else { format!("λ = {:.3}", t.lod) };
        let _ = writeln!(
            w,
            "texture unit {} at (s, t) = ({:.4}, {:.4}), {level}: texel {}",
            t.unit,
            t.st.x,
            t.st.y,
            v4(t.texel)
        );
        match t.parts {
            (primary, secondary) if secondary != Vec4::ZERO => {
                let _ = writeln!(
                    w,
                    "colour = primary {} × texel + secondary (separate specular) {} = {}",
                    v4(primary),
                    v4(secondary),
                    v4(shadelab_raster::programs::colour_sum(primary * t.texel, secondary))
                );
            }
            _ => {
                let _ = writeln!(w, "colour = lit colour × texel (GL_MODULATE) = {}", v4(lit * t.texel));
            }
        }
    }
    let _ = writeln!(w, "colour = {} (as the fragment stage returned it)", v4(x.color));
    pixel_text(w, x);
    out
}

/// The last line: the pixel as stored, and how blending made it.
fn pixel_text(w: &mut String, x: &Explanation) {
    if x.color.w < 1.0 {
        let _ = writeln!(
            w,
            "pixel  = {:?} (RGBA8: alpha {:.4} < 1 blends the colour over what was drawn there before, \
             a·colour + (1 − a)·before, glman's blending)",
            x.rgba8, x.color.w
        );
    } else {
        let _ = writeln!(w, "pixel  = {:?} (RGBA8, each channel round(255 × c))", x.rgba8);
    }
}

/// A user program's name and its shader files' names.
#[derive(Default)]
struct UserFiles {
    name: String,
    vertex: String,
    geometry: Option<String>,
    /// The control and evaluation shaders.
    tessellation: Option<(String, String)>,
    fragment: String,
}

impl UserFiles {
    /// The program's name and files, for the user's GLSL.
    fn of(scene: &Scene, x: &Explanation) -> UserFiles {
        let program = scene.program_of(scene.object(x.object));
        let file = |path: &std::path::Path| path.file_name().map_or(String::new(), |n| n.to_string_lossy().to_string());
        match program.map(|p| (&p.name, &p.source)) {
            Some((name, shadelab_scene::ProgramSource::Glsl { vertex, fragment, geometry, tessellation })) => {
                UserFiles {
                    name: name.clone(),
                    vertex: file(vertex),
                    geometry: geometry.as_ref().map(|g| file(&g.path)),
                    tessellation: tessellation.as_ref().map(|t| (file(&t.control), file(&t.evaluation))),
                    fragment: file(fragment),
                }
            }
            _ => UserFiles::default(),
        }
    }

    /// The files in the order the stages run, joined by ` + `.
    fn joined(&self) -> String {
        let mut files = vec![self.vertex.as_str()];
        if let Some((control, evaluation)) = &self.tessellation {
            files.extend([control.as_str(), evaluation.as_str()]);
        }
        files.extend(self.geometry.as_deref());
        files.push(&self.fragment);
        files.join(" + ")
    }

    /// What made the vertices the rasterizer drew.
    fn vertex_outputs(&self) -> &'static str {
        match (&self.geometry, &self.tessellation) {
            (Some(_), _) => "the geometry shader's emitted vertices (numbered as emitted) of the triangle:",
            (None, Some(_)) => "the evaluation shader's outputs at the tessellated triangle's vertices:",
            (None, None) => "vertex shader outputs at the triangle's vertices:",
        }
    }

    fn json(&self) -> Value {
        json!({
            "shading": "glsl",
            "name": self.name,
            "vertex": self.vertex,
            "control": self.tessellation.as_ref().map(|t| &t.0),
            "evaluation": self.tessellation.as_ref().map(|t| &t.1),
            "geometry": self.geometry,
            "fragment": self.fragment,
        })
    }
}

/// The user's shaders at the pixel: vertex outputs, interpolated inputs,
/// the fragment shader line by line, its colour.
fn shader_text(w: &mut String, scene: &Scene, x: &Explanation, trace: &ShaderTrace) {
    let files = UserFiles::of(scene, x);
    let _ = writeln!(w, "  program {}: your GLSL ({}), run by the CPU interpreter", files.name, files.joined());
    let _ = writeln!(w, "{}", files.vertex_outputs());
    for (vertex, outputs) in x.vertices.iter().zip(&trace.vertices) {
        let named: Vec<String> = outputs.iter().map(|(n, v)| format!("{n} = {}", list(v))).collect();
        let _ = writeln!(w, "  vertex {vertex}: {}", named.join(", "));
    }
    let _ = writeln!(w, "fragment shader inputs (interpolated):");
    for (name, value) in &trace.inputs {
        let _ = writeln!(w, "  {name} = {}", list(value));
    }
    let _ = writeln!(w, "fragment shader, by line:");
    for line in &trace.lines {
        let file = line.file.file_name().map_or(String::new(), |n| n.to_string_lossy().to_string());
        let what = match &line.what {
            TraceKind::Store(name) => format!("{name} ="),
            TraceKind::Branch => "if:".to_string(),
            TraceKind::Loop => "loop:".to_string(),
            TraceKind::Value(name) => format!("{name}(…) ="),
        };
        let more = if line.count > line.values.len() { ", …" } else { "" };
        let times = if line.count > 1 { format!("  ({} times)", line.count) } else { String::new() };
        let _ = writeln!(w, "  {file}:{:<4} {what} {}{more}{times}", line.line, line.values.join(", "));
    }
    match (trace.colour, &trace.error) {
        (_, Some(error)) => {
            let _ =
                writeln!(w, "the fragment shader stopped here, so the colour and the pixel are skipped:\n  {error}");
        }
        (Some(c), None) => {
            let _ = writeln!(w, "colour = {} (as the fragment shader wrote it)", v4(c));
        }
        (None, None) => {
            let _ = writeln!(w, "the fragment shader discarded this fragment on its second run");
        }
    }
}

/// [`shader_text`] as JSON (docs/explain.md).
fn shader_json(trace: &ShaderTrace) -> Value {
    let named = |list: &[(String, Vec<f32>)]| -> serde_json::Map<String, Value> {
        list.iter().map(|(n, v)| (n.clone(), json!(v))).collect()
    };
    let lines: Vec<Value> = trace
        .lines
        .iter()
        .map(|l| {
            let (kind, name) = match &l.what {
                TraceKind::Store(name) => ("store", Some(name.as_str())),
                TraceKind::Branch => ("branch", None),
                TraceKind::Loop => ("loop", None),
                TraceKind::Value(name) => ("value", Some(name.as_str())),
            };
            json!({ "file": l.file.display().to_string(), "line": l.line, "kind": kind, "name": name, "values": l.values, "count": l.count })
        })
        .collect();
    json!({
        "vertices": trace.vertices.iter().map(|v| Value::Object(named(v))).collect::<Vec<_>>(),
        "inputs": named(&trace.inputs),
        "lines": lines,
        "color": trace.colour.map(j4),
        "error": trace.error,
    })
}

fn evaluation_text(w: &mut String, e: &Evaluation) {
    let b = &e.breakdown;
    let side = if e.front { "front" } else { "back" };
    let _ = match e.stage {
        Stage::Fragment => writeln!(w, "lighting at the fragment ({side} material):"),
        Stage::Vertex(i) => writeln!(w, "lighting at vertex {i}, weight {:.4} ({side} material):", e.weight),
    };
    let _ = writeln!(w, "  V = {}  N = {}  E = {}", v3(e.point.position), v3(b.n), v3(b.e));
    if b.t != Vec3::ZERO {
        let _ = writeln!(w, "  T = {}", v3(b.t));
    }
    let _ = writeln!(w, "  emission              {}", v3(b.emission));
    let _ = writeln!(w, "  global ambient a_m·a  {}", v3(b.scene_ambient));
    for (i, light) in b.lights.iter().enumerate() {
        light_text(w, i, light);
    }
    let clamped = b.color.truncate();
    let note = if clamped == b.sum { "" } else { " (clamped to [0, 1])" };
    let _ = writeln!(w, "  sum {} → {}{note}, alpha {:.4}", v3(b.sum), v3(clamped), b.color.w);
}

fn light_text(w: &mut String, i: usize, t: &LightTerms) {
    let distance = t.distance.map_or("directional".to_string(), |d| format!("distance {d:.4}"));
    let _ = writeln!(w, "  light {i}: L = {} ({distance}), N·L = {:.4}", v3(t.l), t.n_dot_l);
    if t.lambert != t.n_dot_l.max(0.0) {
        let _ = writeln!(w, "    diffuse cosine {:.4}, interpolated from the vertices (vLightIntensity)", t.lambert);
    }
    let (name, vector, cosine) = match t.specular_vector {
        SpecularVector::Reflection(r) => ("R", r, "R·E"),
        SpecularVector::HalfAngle(h) => ("H", h, "N·H"),
        SpecularVector::Brush(b) => ("T", b, "anisotropic cosine"),
    };
    let _ = writeln!(
        w,
        "    {name} = {}, {cosine} = {:.4}, max(·, 0)^SH = {:.6}{}",
        v3(vector),
        t.specular_cosine,
        t.specular_power,
        if t.n_dot_l > 0.0 { "" } else { " (no specular: N·L ≤ 0)" }
    );
    let _ = writeln!(
        w,
        "    attenuation {:.4}, spot −L·D = {:.4} → spot factor {:.4}",
        t.attenuation, t.spot_cosine, t.spot
    );
    let _ = writeln!(
        w,
        "    ambient {} + diffuse {} + specular {} = {}",
        v3(t.ambient),
        v3(t.diffuse),
        v3(t.specular),
        v3(t.sum())
    );
}

fn j3(v: Vec3) -> Value {
    json!([v.x, v.y, v.z])
}

fn j4(v: Vec4) -> Value {
    json!([v.x, v.y, v.z, v.w])
}

/// The JSON form (schema in docs/explain.md).
pub fn to_json(scene: &Scene, pixel: UVec2, explanation: Option<&Explanation>) -> Value {
    let Some(x) = explanation else {
        return json!({ "pixel": [pixel.x, pixel.y], "hit": null, "color": j4(scene.background) });
    };
    let varyings: serde_json::Map<String, Value> =
        x.detail.varyings.iter().map(|(name, value)| (name.to_string(), json!(value))).collect();
    let evaluations: Vec<Value> = x.detail.evaluations.iter().map(evaluation_json).collect();
    json!({
        "pixel": [pixel.x, pixel.y],
        "size": [x.size.x, x.size.y],
        "hit": {
            "object": x.object.0,
            "label": x.label,
            "triangle": x.triangle,
            "vertices": x.vertices,
            "front_facing": x.front_facing,
            "depth": x.depth,
            "provoking": x.vertices[x.provoking],
            "weights": { "perspective": x.weights.perspective, "screen": x.weights.screen },
        },
        "program": match &x.detail.shader {
            Some(_) => UserFiles::of(scene, x).json(),
            None => json!({
            "shading": if x.wireframe { "wireframe" } else { x.shading.name() },
            "specular": match x.rules.specular {
                Specular::Reflection => "reflection",
                Specular::HalfAngle => "halfangle",
                Specular::Anisotropic(Brush::Tangent) => "anisotropic-tangent",
                Specular::Anisotropic(Brush::Bitangent) => "anisotropic-bitangent",
            },
            "ambient": match x.rules.ambient { AmbientRule::OpenGl => "opengl", AmbientRule::Book => "book" },
            }),
        },
        "shader": x.detail.shader.as_ref().map(shader_json),
        "varyings": varyings,
        "evaluations": evaluations,
        "texture": x.detail.texture.map(|t| json!({
            "unit": t.unit,
            "st": [t.st.x, t.st.y],
            "lod": t.lod,
            "texel": j4(t.texel),
            "secondary": j4(t.parts.1),
        })),
        "color": j4(x.color),
        "rgba8": x.rgba8,
    })
}

fn evaluation_json(e: &Evaluation) -> Value {
    let b = &e.breakdown;
    let lights: Vec<Value> = b
        .lights
        .iter()
        .map(|t| {
            let (kind, vector) = match t.specular_vector {
                SpecularVector::Reflection(r) => ("R", r),
                SpecularVector::HalfAngle(h) => ("H", h),
                SpecularVector::Brush(v) => ("T", v),
            };
            json!({
                "L": j3(t.l),
                "distance": t.distance,
                "n_dot_l": t.n_dot_l,
                "lambert": t.lambert,
                "specular_vector": { "kind": kind, "value": j3(vector) },
                "specular_cosine": t.specular_cosine,
                "specular_power": t.specular_power,
                "spot_cosine": t.spot_cosine,
                "attenuation": t.attenuation,
                "spot": t.spot,
                "ambient": j3(t.ambient),
                "diffuse": j3(t.diffuse),
                "specular": j3(t.specular),
            })
        })
        .collect();
    json!({
        "stage": match e.stage { Stage::Fragment => json!("fragment"), Stage::Vertex(i) => json!({ "vertex": i }) },
        "weight": e.weight,
        "front": e.front,
        "V": j3(e.point.position),
        "N": j3(b.n),
        "E": j3(b.e),
        "T": j3(b.t),
        "emission": j3(b.emission),
        "global_ambient": j3(b.scene_ambient),
        "lights": lights,
        "sum": j3(b.sum),
        "color": j4(b.color),
    })
}
