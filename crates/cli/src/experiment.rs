//! `shadelab experiment`: the chapter's exercises answered with numbers.
//!
//! - `granularity` (exercise 1): smooth (Gouraud) against Phong shading at a
//!   ladder of granularities; the difference per granularity, and the first
//!   granularity at which Gouraud is indistinguishable from Phong.
//! - `shininess` (exercise 2): the highlight's size under reflection and
//!   half-angle specular over a range of exponents, and the exponent relation
//!   that gives the same highlight.
//!
//! Each writes a CSV, an SVG plot (plotters) and, for granularity, a contact
//! sheet, into `--out`. Everything is computed in memory first and each file
//! is written to a temporary name and renamed, so an interrupted experiment
//! leaves no partial files.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use glam::{UVec2, Vec3};
use plotters::prelude::*;
use shadelab_files::write_atomic;
use shadelab_golden::compare;
use shadelab_light::terms;
use shadelab_raster::{RenderOptions, Target, render};
use shadelab_scene::{Overrides, Scene, Shading};

use crate::compare::{Join, join, side_by_side};
use crate::look::Look;
use crate::outln;

/// `shadelab experiment …`.
#[derive(clap::Args)]
pub struct Args {
    #[command(subcommand)]
    experiment: Experiment,
    /// Print the results as JSON instead of text (schema: docs/json.md).
    #[arg(long, global = true)]
    json: bool,
}

#[derive(clap::Subcommand)]
enum Experiment {
    /// Exercise 1: Gouraud against Phong at a ladder of granularities.
    Granularity(Granularity),
    /// Exercise 2: the half-angle exponent that matches a reflection exponent's highlight.
    Shininess {
        /// Angle between the light and the viewer, in degrees (0: light at the eye).
        #[arg(long, default_value_t = 0.0)]
        light_angle: f32,
        /// Reflection exponents to match, separated by commas or spaces.
        #[arg(long, value_parser = list::<f32>, default_value = "2,4,8,16,32,64,128,256")]
        exponents: List<f32>,
        /// Output folder.
        #[arg(short, long, default_value = "experiments")]
        out: PathBuf,
    },
}

/// `shadelab experiment granularity`.
#[derive(clap::Args)]
struct Granularity {
    /// The scene: its built-in programs are shaded smooth, then Phong (default: examples/granularity-teapot.glib).
    scene: Option<PathBuf>,
    /// The granularity parameter (default: the scene's first `*.granularity` or `*.slices`).
    #[arg(long)]
    parameter: Option<String>,
    /// Override other parameters for every render: NAME=VALUE.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    set: Vec<String>,
    /// The granularities to try, separated by commas or spaces.
    #[arg(long, value_parser = list::<u32>, default_value = "1,2,4,8,16,32,64,96,128")]
    ladder: List<u32>,
    /// Image size as WxH.
    #[arg(long, value_parser = crate::parse_size, default_value = "256x256")]
    size: UVec2,
    /// A pixel is distinguishable when a channel differs by more than this many levels of 255.
    #[arg(long, default_value_t = 2)]
    criterion: u8,
    /// The images are indistinguishable when at most this share of pixels is (0.001 = 0.1%).
    #[arg(long, default_value_t = 0.001)]
    share: f32,
    /// Output folder.
    #[arg(short, long, default_value = "experiments")]
    out: PathBuf,
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<()> {
    match args.experiment {
        Experiment::Granularity(g) => {
            let scene = match &g.scene {
                Some(scene) => scene.clone(),
                None => {
                    let default = PathBuf::from(DEFAULT_GRANULARITY_SCENE);
                    if !default.is_file() {
                        bail!(
                            "give the scene: the default, {DEFAULT_GRANULARITY_SCENE}, is not here \
                             (it is in shadelab's folder)"
                        );
                    }
                    default
                }
            };
            granularity(&scene, &g, args.json)
        }
        Experiment::Shininess { light_angle, exponents, out } => shininess(light_angle, &exponents.0, &out, args.json),
    }
}

/// The scene `experiment granularity` runs when given none.
const DEFAULT_GRANULARITY_SCENE: &str = "examples/granularity-teapot.glib";

/// Numbers given as one argument, separated by commas or spaces.
#[derive(Debug, Clone)]
struct List<T>(Vec<T>);

fn list<T: std::str::FromStr>(text: &str) -> Result<List<T>, String> {
    let items = text.split(|c: char| c == ',' || c.is_whitespace()).filter(|t| !t.is_empty());
    items.map(|t| t.parse().map_err(|_| format!("`{t}` is not a number"))).collect::<Result<_, _>>().map(List)
}

/// One rung of the granularity ladder.
#[derive(Debug, Clone, PartialEq)]
pub struct Rung {
    /// The granularity.
    pub granularity: u32,
    /// Triangles drawn.
    pub triangles: usize,
    /// Largest channel difference, of 255.
    pub max: u8,
    /// Mean colour-channel difference, of 255.
    pub mean: f64,
    /// PSNR in dB.
    pub psnr: f64,
    /// Share of pixels differing by more than the criterion's level.
    pub above: f32,
}

/// When two renders count as indistinguishable.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Criterion {
    /// A pixel differs visibly when a channel differs by more than this (of 255).
    pub level: u8,
    /// The renders are indistinguishable when at most this share of pixels differs visibly.
    pub share: f32,
}

fn with_shading(mut scene: Scene, shading: Shading) -> Scene {
    Look::shaded(shading).apply(&mut scene);
    scene
}

/// Runs exercise 1 on the scene at `path` as `g` asks.
fn granularity(path: &Path, g: &Granularity, json: bool) -> Result<()> {
    let (set, ladder, size, out) = (&g.set, g.ladder.0.as_slice(), g.size, g.out.as_path());
    let criterion = Criterion { level: g.criterion, share: g.share };
    let parameter = g.parameter.clone();
    if ladder.is_empty() || ladder.contains(&0) {
        bail!("--ladder needs granularities of 1 or more");
    }
    let parameter = granularity_parameter(path, parameter, set)?;
    let (rungs, sheet) = climb(path, &parameter, set, ladder, size, criterion)?;
    let level = criterion.level;
    let mut csv = format!("granularity,triangles,max_difference,mean_difference,psnr_db,share_above_{level}\n");
    for r in &rungs {
        csv += &format!("{},{},{},{:.5},{:.3},{:.6}\n", r.granularity, r.triangles, r.max, r.mean, r.psnr, r.above);
    }
    let svg = granularity_plot(&rungs, criterion)?;
    let contact = join(&sheet.iter().collect::<Vec<_>>(), Join::Down);
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    write_atomic(&out.join("granularity.csv"), csv.as_bytes())?;
    write_atomic(&out.join("granularity.svg"), svg.as_bytes())?;
    contact.write_png(&out.join("granularity.png"))?;
    let files = ["csv", "svg", "png"].map(|e| out.join(format!("granularity.{e}")).display().to_string());
    if json {
        let rows: Vec<serde_json::Value> = rungs
            .iter()
            .map(|r| {
                serde_json::json!({
                    "granularity": r.granularity, "triangles": r.triangles, "max_difference": r.max,
                    "mean_difference": r.mean, "psnr_db": r.psnr, "share_above": r.above,
                })
            })
            .collect();
        let report = serde_json::json!({
            "experiment": "granularity",
            "scene": path.display().to_string(),
            "size": [size.x, size.y],
            "parameter": parameter,
            "criterion": { "level": criterion.level, "share": criterion.share },
            "rungs": rows,
            "indistinguishable_from": indistinguishable_from(&rungs, criterion),
            "identical_from": identical_from(&rungs, criterion),
            "files": files,
        });
        outln!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    outln!("scene {} at {}×{}, varying {parameter}", path.display(), size.x, size.y);
    report_granularity(&rungs, criterion)?;
    outln!("wrote {}/granularity.{{csv,svg,png}} (contact sheet rows: Gouraud | Phong | heat map)", out.display());
    Ok(())
}

/// The first granularity at which Gouraud is indistinguishable from Phong.
fn indistinguishable_from(rungs: &[Rung], criterion: Criterion) -> Option<u32> {
    rungs.iter().find(|r| r.above <= criterion.share).map(|r| r.granularity)
}

/// The first granularity at which no pixel differs beyond the criterion's level.
fn identical_from(rungs: &[Rung], criterion: Criterion) -> Option<u32> {
    rungs.iter().find(|r| r.max <= criterion.level).map(|r| r.granularity)
}

/// The whole-number parameter the ladder varies: the one named, or the
/// scene's first granularity or slices slider.
fn granularity_parameter(path: &Path, parameter: Option<String>, set: &[String]) -> Result<String> {
    let probe = Scene::load(path, &Overrides::parse(set)?)?;
    let Some(name) = parameter else {
        return probe
            .parameters
            .iter()
            .map(|p| p.name.clone())
            .find(|n| n.ends_with(".granularity") || n.ends_with(".slices"))
            .with_context(|| {
                format!(
                    "{} has no granularity slider (e.g. `Teapot <1 8 64>`); name one with --parameter",
                    path.display()
                )
            });
    };
    match probe.parameters.iter().find(|p| p.name == name || p.aliases.contains(&name)) {
        Some(p) if matches!(p.value, shadelab_scene::UniformValue::Int(_)) => Ok(name),
        Some(_) => bail!(
            "--parameter {name} is not a granularity: it must be a whole-number parameter, \
             such as a shape's granularity or slices slider"
        ),
        None => bail!("{} has no parameter `{name}`", path.display()),
    }
}

/// Renders Gouraud and Phong at each granularity of the ladder: the rungs,
/// and each rung's Gouraud | Phong | heat map row of the contact sheet.
fn climb(
    path: &Path,
    parameter: &str,
    set: &[String],
    ladder: &[u32],
    size: UVec2,
    criterion: Criterion,
) -> Result<(Vec<Rung>, Vec<Target>)> {
    let options = RenderOptions { size: Some(size), samples: 1 };
    let bar = crate::progress(ladder.len(), "granularity");
    let mut rungs = Vec::new();
    let mut sheet: Vec<Target> = Vec::new();
    for &g in ladder {
        let overrides = Overrides::parse([set, &[format!("{parameter}={g}")]].concat())?;
        let scene = Scene::load(path, &overrides)?;
        let triangles = scene.objects.iter().map(|o| o.mesh.indices.len() / 3).sum();
        let gouraud = render(&with_shading(scene.clone(), Shading::Smooth), &options)?;
        let phong = render(&with_shading(scene, Shading::Phong), &options)?;
        let c = compare(gouraud.rgba8(), phong.rgba8(), criterion.level);
        rungs.push(Rung {
            granularity: g,
            triangles,
            max: c.max_delta,
            mean: c.mean_delta,
            psnr: c.psnr(),
            above: c.bad_fraction(),
        });
        sheet.push(side_by_side(&gouraud, &phong));
        bar.inc(1);
    }
    bar.finish_and_clear();
    Ok((rungs, sheet))
}

/// The table of rungs and the answer: from which granularity Gouraud is
/// indistinguishable from Phong, and from which no pixel differs at all.
fn report_granularity(rungs: &[Rung], criterion: Criterion) -> Result<()> {
    let level = criterion.level;
    outln!("granularity  triangles   max  mean     PSNR    >{level}/255");
    for r in rungs {
        outln!(
            "{:>11}  {:>9}  {:>4}  {:.3}  {:>7.2}  {:>6.2}%",
            r.granularity,
            r.triangles,
            r.max,
            r.mean,
            r.psnr,
            100.0 * r.above
        );
    }
    let share = 100.0 * criterion.share;
    match indistinguishable_from(rungs, criterion) {
        Some(g) => outln!(
            "Gouraud is indistinguishable from Phong from granularity {g}: at most {share}% of pixels differ by more than {level}/255"
        ),
        None => outln!(
            "Gouraud never became indistinguishable from Phong on this ladder (more than {share}% of pixels differ by more than {level}/255); try finer granularities"
        ),
    }
    match identical_from(rungs, criterion) {
        Some(g) => outln!("no pixel at all differs by more than {level}/255 from granularity {g}"),
        None => outln!(
            "some pixels still differ by more than {level}/255 at every granularity tried: the heat maps in the contact sheet show where (the most curved parts)"
        ),
    }
    Ok(())
}

fn granularity_plot(rungs: &[Rung], criterion: Criterion) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (720, 420)).into_drawing_area();
        root.fill(&WHITE)?;
        let g_max = rungs.iter().map(|r| r.granularity).max().unwrap_or(1) as f64 * 1.3;
        let mut chart = ChartBuilder::on(&root)
            .caption("Gouraud against Phong, by granularity", ("sans-serif", 20))
            .margin(16)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d((0.8..g_max).log_scale(), (0.001..300.0).log_scale())?;
        chart
            .configure_mesh()
            .light_line_style(WHITE)
            .x_desc("granularity (patch subdivisions per side)")
            .y_desc("levels of 255 / % of pixels")
            .draw()?;
        type Series<'a> = (&'a str, RGBColor, Vec<(f64, f64)>);
        let series: [Series; 3] = [
            (
                "max difference",
                RED,
                rungs.iter().map(|r| (r.granularity as f64, f64::from(r.max).max(0.001))).collect(),
            ),
            ("mean difference", BLUE, rungs.iter().map(|r| (r.granularity as f64, r.mean.max(0.001))).collect()),
            (
                "% of pixels beyond the criterion",
                GREEN,
                rungs.iter().map(|r| (r.granularity as f64, (100.0 * f64::from(r.above)).max(0.001))).collect(),
            ),
        ];
        for (label, colour, points) in series {
            chart
                .draw_series(LineSeries::new(points.clone(), colour.stroke_width(2)))?
                .label(label)
                .legend(move |(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], colour.stroke_width(2)));
            chart.draw_series(points.iter().map(|&p| Circle::new(p, 3, colour.filled())))?;
        }
        let level = vec![(0.8, f64::from(criterion.level)), (g_max, f64::from(criterion.level))];
        chart
            .draw_series(LineSeries::new(level, BLACK.stroke_width(1)))?
            .label(format!("criterion: {}/255 on at most {}% of pixels", criterion.level, 100.0 * criterion.share))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::LowerLeft)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}

/// The highlight's area for one specular formula and exponent: the share of
/// a unit sphere's disc (seen orthographically from +Z, viewer at infinity)
/// where the specular factor is at least half its peak. Evaluated on an
/// `n × n` grid over the disc with `shadelab_light::terms`, the functions
/// the renderers use: `(R·E)^s` with `R = 2(N·L)N − L`, or `(N·H)^s` with
/// `H = normalize(L + E)` (the chapter's and OpenGL's formulas).
pub fn highlight_area(half_angle: bool, exponent: f32, light: Vec3, n: u32) -> f64 {
    let e = Vec3::Z;
    let l = light.normalize();
    let mut values = Vec::with_capacity((n * n) as usize);
    for j in 0..n {
        for i in 0..n {
            let x = (i as f32 + 0.5) / n as f32 * 2.0 - 1.0;
            let y = (j as f32 + 0.5) / n as f32 * 2.0 - 1.0;
            let r2 = x * x + y * y;
            if r2 >= 1.0 {
                continue;
            }
            let normal = Vec3::new(x, y, (1.0 - r2).sqrt());
            let cosine =
                if half_angle { normal.dot(terms::half_angle(l, e)) } else { terms::reflection(normal, l).dot(e) };
            let lit = normal.dot(l) > 0.0;
            values.push(if lit { terms::specular_power(cosine, exponent) } else { 0.0 });
        }
    }
    let peak = values.iter().copied().fold(0.0f32, f32::max);
    let above = values.iter().filter(|&&v| v >= 0.5 * peak && peak > 0.0).count();
    above as f64 / values.len().max(1) as f64
}

/// A least-squares fit `s_h = k · s_r^p` in log space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PowerFit {
    /// The factor k.
    pub k: f64,
    /// The power p.
    pub p: f64,
    /// RMS relative error of the fit over the points.
    pub rms_relative_error: f64,
}

/// Fits `y = k x^p` to positive points by least squares on `ln y = ln k + p ln x`.
pub fn fit_power(points: &[(f64, f64)]) -> PowerFit {
    let n = points.len() as f64;
    let (lx, ly): (Vec<f64>, Vec<f64>) = points.iter().map(|&(x, y)| (x.ln(), y.ln())).unzip();
    let mx = lx.iter().sum::<f64>() / n;
    let my = ly.iter().sum::<f64>() / n;
    let sxy: f64 = lx.iter().zip(&ly).map(|(x, y)| (x - mx) * (y - my)).sum();
    let sxx: f64 = lx.iter().map(|x| (x - mx) * (x - mx)).sum();
    let p = if sxx > 0.0 { sxy / sxx } else { 1.0 };
    let k = (my - p * mx).exp();
    let rms = (points.iter().map(|&(x, y)| ((k * x.powf(p) - y) / y).powi(2)).sum::<f64>() / n).sqrt();
    PowerFit { k, p, rms_relative_error: rms }
}

/// The half-angle exponent whose highlight area equals `target`, by
/// bisection on the exponent's logarithm (the area falls as the exponent grows).
fn matching_exponent(target: f64, light: Vec3, n: u32) -> f32 {
    let (mut lo, mut hi) = (0.0f32, 14.0f32); // log2 of 1 … 16384
    for _ in 0..30 {
        let mid = 0.5 * (lo + hi);
        if highlight_area(true, mid.exp2(), light, n) > target {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (0.5 * (lo + hi)).exp2()
}

fn shininess(light_angle: f32, exponents: &[f32], out: &Path, json: bool) -> Result<()> {
    if exponents.is_empty() || exponents.iter().any(|s| !(1.0..=4096.0).contains(s)) {
        bail!("--exponents must be between 1 and 4096");
    }
    if !(0.0..80.0).contains(&light_angle) {
        bail!("--light-angle must be from 0 to 80 degrees");
    }
    const GRID: u32 = 768;
    let a = light_angle.to_radians();
    let light = Vec3::new(a.sin(), 0.0, a.cos());
    let bar = crate::progress(exponents.len(), "shininess");
    let mut rows = Vec::new();
    for &s in exponents {
        let area = highlight_area(false, s, light, GRID);
        let matched = matching_exponent(area, light, GRID);
        rows.push((s, area, matched));
        bar.inc(1);
    }
    bar.finish_and_clear();
    let points: Vec<(f64, f64)> = rows.iter().map(|&(s, _, m)| (s as f64, m as f64)).collect();
    let fit = fit_power(&points);

    let mut csv = String::from("reflection_exponent,highlight_area,matching_half_angle_exponent,ratio\n");
    for &(s, area, m) in &rows {
        csv += &format!("{s},{area:.6},{m:.3},{:.4}\n", m / s);
    }
    let svg = shininess_plot(&points, &fit, light_angle)?;
    std::fs::create_dir_all(out).with_context(|| format!("cannot create {}", out.display()))?;
    write_atomic(&out.join("shininess.csv"), csv.as_bytes())?;
    write_atomic(&out.join("shininess.svg"), svg.as_bytes())?;
    // Small angles: tilting N by δ (in the plane of L and E) and δ⊥ (across
    // it) turns R by 2δ and 2cos(α/2)δ⊥ but H not at all, so
    // R·E ≈ 1 − 2δ² − 2cos²(α/2)δ⊥² and N·H ≈ 1 − (δ² + δ⊥²)/2; equal
    // half-maximum ellipse areas need s' = 4 cos(α/2) s.
    let predicted = 4.0 * (0.5 * a).cos();
    if json {
        let rows: Vec<serde_json::Value> = rows
            .iter()
            .map(|&(s, area, m)| {
                serde_json::json!({
                    "reflection_exponent": s, "highlight_area": area,
                    "matching_half_angle_exponent": m, "ratio": m / s,
                })
            })
            .collect();
        let files = ["csv", "svg"].map(|e| out.join(format!("shininess.{e}")).display().to_string());
        let report = serde_json::json!({
            "experiment": "shininess",
            "light_angle": light_angle,
            "rows": rows,
            "fit": { "k": fit.k, "p": fit.p, "rms_relative_error": fit.rms_relative_error },
            "predicted_ratio": predicted,
            "files": files,
        });
        outln!("{}", serde_json::to_string_pretty(&report)?);
        return Ok(());
    }
    outln!("light {light_angle}° from the viewer; highlight = area of the sphere's disc above half the peak");
    outln!("reflection s  highlight area  half-angle s'   s'/s");
    for &(s, area, m) in &rows {
        outln!("{s:>12}  {:>13.4}%  {m:>13.2}  {:>5.2}", area * 100.0, m / s);
    }
    outln!("fit: s' = {:.3} · s^{:.3} (RMS relative error {:.2}%)", fit.k, fit.p, fit.rms_relative_error * 100.0);
    outln!(
        "small-angle analysis: s' = 4 cos(α/2) s = {predicted:.3} s (4 s with the light at the eye); measured s'/s at the largest exponent: {:.3}",
        rows.last().map_or(0.0, |&(s, _, m)| m / s)
    );
    outln!("wrote {}/shininess.{{csv,svg}}", out.display());
    Ok(())
}

fn shininess_plot(points: &[(f64, f64)], fit: &PowerFit, light_angle: f32) -> Result<String> {
    let mut svg = String::new();
    {
        let root = SVGBackend::with_string(&mut svg, (720, 420)).into_drawing_area();
        root.fill(&WHITE)?;
        let x_max = points.iter().map(|p| p.0).fold(1.0, f64::max) * 1.3;
        let y_max = points.iter().map(|p| p.1).fold(4.0 * x_max, f64::max) * 1.3;
        let mut chart = ChartBuilder::on(&root)
            .caption(
                format!("Half-angle exponent matching a reflection exponent (light {light_angle}° off)"),
                ("sans-serif", 18),
            )
            .margin(12)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d((1.0..x_max).log_scale(), (1.0..y_max).log_scale())?;
        chart
            .configure_mesh()
            .light_line_style(WHITE)
            .x_desc("reflection exponent s")
            .y_desc("half-angle exponent s'")
            .draw()?;
        chart
            .draw_series(points.iter().map(|&p| Circle::new(p, 4, RED.filled())))?
            .label("measured (equal highlight area)")
            .legend(|(x, y)| Circle::new((x + 10, y), 4, RED.filled()));
        let curve: Vec<(f64, f64)> =
            (0..=50).map(|i| 1.0 * (x_max).powf(i as f64 / 50.0)).map(|x| (x, fit.k * x.powf(fit.p))).collect();
        chart
            .draw_series(LineSeries::new(curve, &BLUE))?
            .label(format!("fit s' = {:.2} s^{:.3}", fit.k, fit.p))
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLUE));
        let four = vec![(1.0, 4.0), (x_max, 4.0 * x_max)];
        chart
            .draw_series(LineSeries::new(four, BLACK.stroke_width(1)))?
            .label("s' = 4 s")
            .legend(|(x, y)| PathElement::new(vec![(x, y), (x + 20, y)], BLACK));
        chart
            .configure_series_labels()
            .position(SeriesLabelPosition::UpperLeft)
            .background_style(WHITE.mix(0.9))
            .border_style(BLACK)
            .draw()?;
        root.present()?;
    }
    Ok(svg)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_fit_recovers_the_relation_it_was_generated_with() {
        // s' = 3.7 s^1.08 with ±0.5% deterministic jitter.
        let points: Vec<(f64, f64)> = [2.0, 4.0, 8.0, 16.0, 32.0, 64.0, 128.0]
            .iter()
            .enumerate()
            .map(|(i, &s)| (s, 3.7 * f64::powf(s, 1.08) * (1.0 + 0.005 * if i % 2 == 0 { 1.0 } else { -1.0 })))
            .collect();
        let fit = fit_power(&points);
        assert!((fit.k - 3.7).abs() < 0.05, "{fit:?}");
        assert!((fit.p - 1.08).abs() < 0.005, "{fit:?}");
        assert!(fit.rms_relative_error < 0.01, "{fit:?}");
        let exact = fit_power(&[(1.0, 2.0), (10.0, 20.0)]);
        assert!((exact.k - 2.0).abs() < 1e-12 && (exact.p - 1.0).abs() < 1e-12);
    }

    #[test]
    fn the_highlight_shrinks_with_the_exponent_and_half_angle_is_wider() {
        let light = Vec3::Z;
        let a8 = highlight_area(false, 8.0, light, 256);
        let a32 = highlight_area(false, 32.0, light, 256);
        assert!(a32 < a8, "{a32} ≥ {a8}");
        // At the same exponent the half-angle highlight is larger (N·H ≥ R·E).
        assert!(highlight_area(true, 32.0, light, 256) > a32);
    }

    #[test]
    fn with_the_light_off_the_eye_the_ratio_is_four_cos_half_the_angle() {
        let a = 40f32.to_radians();
        let light = Vec3::new(a.sin(), 0.0, a.cos());
        let area = highlight_area(false, 128.0, light, 512);
        let ratio = matching_exponent(area, light, 512) / 128.0;
        assert!((ratio - 4.0 * (0.5 * a).cos()).abs() < 0.1, "s'/s = {ratio}");
    }

    #[test]
    fn with_the_light_at_the_eye_the_matching_exponent_is_about_four_times() {
        // L = E: R·E = cos 2θ and N·H = cos θ, so (cos 2θ)^s ≈ (cos θ)^(4s) for small θ.
        let light = Vec3::Z;
        let area = highlight_area(false, 64.0, light, 512);
        let matched = matching_exponent(area, light, 512);
        assert!((matched / 64.0 - 4.0).abs() < 0.15, "s' = {matched}");
    }
}
