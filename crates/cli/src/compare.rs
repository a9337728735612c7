//! `shadelab compare`: two renders side by side with a heat map of their
//! difference, and the difference in numbers (max and mean channel
//! difference, PSNR, share of pixels beyond a threshold).
//!
//! Each side is a GLIB scene (rendered with its own `--set` values and,
//! optionally, another shading or specular formula for every built-in
//! program) or a PNG (e.g. a GPU render to hold against the CPU's).

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use clap::ValueEnum;
use glam::UVec2;
use shadelab_golden::{Comparison, compare, heat_map};
use shadelab_light::{Brush, Specular};
use shadelab_raster::{RenderOptions, Target, render};
use shadelab_scene::{Overrides, Scene, Shading};

use crate::look::Look;
use crate::{out, outln};

/// `shadelab compare A [B] -o OUT.png`.
#[derive(clap::Args)]
pub struct Args {
    /// The first side: a GLIB scene or a PNG.
    a: PathBuf,
    /// The second side (default: the first again, with the `--*-b` options).
    b: Option<PathBuf>,
    /// The PNG to write: A | B | heat map (black = equal, blue → red → yellow → white = up to 64/255).
    #[arg(short, long)]
    output: PathBuf,
    /// Image size as WxH for scenes (default: the first scene's WindowSize).
    #[arg(long, value_parser = crate::parse_size)]
    size: Option<UVec2>,
    /// Samples per pixel for scenes: 1, 4, 9 or 16.
    #[arg(long, default_value_t = 1, value_parser = crate::parse_samples)]
    samples: u32,
    /// A pixel counts as different when a channel differs by more than this (out of 255).
    #[arg(long, default_value_t = 1)]
    threshold: u8,
    /// Fail (exit status 1, after writing the image) when a larger share of the pixels than this
    /// differs by more than --threshold: 0.01 allows 1%. A gate for your own images in CI.
    #[arg(long, value_name = "FRACTION", value_parser = parse_fraction)]
    fail_above: Option<f64>,
    /// Print the numbers as JSON instead of text (schema: docs/json.md).
    #[arg(long)]
    json: bool,
    /// `--set` for side A.
    #[arg(long = "set-a", value_name = "NAME=VALUE")]
    set_a: Vec<String>,
    /// `--set` for side B.
    #[arg(long = "set-b", value_name = "NAME=VALUE")]
    set_b: Vec<String>,
    /// Shade every built-in program of side A this way.
    #[arg(long = "shading-a", value_enum)]
    shading_a: Option<ShadingArg>,
    /// Shade every built-in program of side B this way.
    #[arg(long = "shading-b", value_enum)]
    shading_b: Option<ShadingArg>,
    /// The specular formula of every built-in program of side A.
    #[arg(long = "specular-a", value_enum)]
    specular_a: Option<SpecularArg>,
    /// The specular formula of every built-in program of side B.
    #[arg(long = "specular-b", value_enum)]
    specular_b: Option<SpecularArg>,
}

/// A built-in shading, as `Builtin` names it.
#[derive(Clone, Copy, ValueEnum)]
pub enum ShadingArg {
    /// Figure 6.3.
    Flat,
    /// Gouraud, Figure 6.4.
    Smooth,
    /// Figure 6.5.
    Phong,
    /// Figure 6.7.
    Anisotropic,
    /// Exact normals.
    Exact,
    /// OpenGL's fixed function.
    Fixedfunction,
}

impl ShadingArg {
    fn shading(self) -> Shading {
        match self {
            ShadingArg::Flat => Shading::Flat,
            ShadingArg::Smooth => Shading::Smooth,
            ShadingArg::Phong => Shading::Phong,
            ShadingArg::Anisotropic => Shading::Anisotropic,
            ShadingArg::Exact => Shading::Exact,
            ShadingArg::Fixedfunction => Shading::FixedFunction,
        }
    }
}

/// A specular formula.
#[derive(Clone, Copy, ValueEnum)]
pub enum SpecularArg {
    /// (R·E)^SH, the chapter's ADSLightModel.
    Reflection,
    /// (N·H)^SH, fixed-function OpenGL (Figure 6.6).
    Halfangle,
    /// The chapter's anisotropic term along the tangent.
    Anisotropic,
}

impl SpecularArg {
    fn specular(self) -> Specular {
        match self {
            SpecularArg::Reflection => Specular::Reflection,
            SpecularArg::Halfangle => Specular::HalfAngle,
            SpecularArg::Anisotropic => Specular::Anisotropic(Brush::Tangent),
        }
    }
}

/// One side, as the options describe it.
struct Side<'a> {
    path: &'a Path,
    set: &'a [String],
    shading: Option<ShadingArg>,
    specular: Option<SpecularArg>,
}

/// Runs the subcommand.
pub fn run(args: Args) -> Result<()> {
    shadelab_files::check_png_name(&args.output)?;
    let a = Side { path: &args.a, set: &args.set_a, shading: args.shading_a, specular: args.specular_a };
    let b = Side {
        path: args.b.as_deref().unwrap_or(&args.a),
        set: &args.set_b,
        shading: args.shading_b,
        specular: args.specular_b,
    };
    let options = RenderOptions { size: args.size, samples: args.samples };
    let image_a = load(&a, &options)?;
    let options = RenderOptions { size: Some(args.size.unwrap_or(dimensions(&image_a))), ..options };
    let image_b = load(&b, &options)?;
    if dimensions(&image_a) != dimensions(&image_b) {
        bail!(
            "{} is {}×{} but {} is {}×{}; compare images of one size (--size applies to scenes)",
            a.path.display(),
            image_a.width(),
            image_a.height(),
            b.path.display(),
            image_b.width(),
            image_b.height()
        );
    }
    let comparison = compare(image_a.rgba8(), image_b.rgba8(), args.threshold);
    let sheet = side_by_side(&image_a, &image_b);
    sheet.write_png(&args.output)?;
    let over = args.fail_above.filter(|&limit| f64::from(comparison.bad_fraction()) > limit);
    if args.json {
        outln!("{}", serde_json::to_string_pretty(&to_json(&comparison, &args, over.is_some()))?);
    } else {
        out!("{}", report(&comparison, args.threshold));
    }
    eprintln!("wrote {} (A | B | heat map, {}×{})", args.output.display(), sheet.width(), sheet.height());
    if let Some(limit) = over {
        bail!(
            "{:.3}% of the pixels differ by more than {} / 255, more than --fail-above allows ({:.3}%)",
            100.0 * comparison.bad_fraction(),
            args.threshold,
            100.0 * limit
        );
    }
    Ok(())
}

/// `--fail-above`: a share from 0 to 1.
fn parse_fraction(text: &str) -> Result<f64, String> {
    match text.parse::<f64>() {
        Ok(f) if (0.0..=1.0).contains(&f) => Ok(f),
        _ => Err(format!("`{text}` is not a share of pixels from 0 to 1 (0.01 = 1%)")),
    }
}

/// The JSON form (schema in docs/json.md).
fn to_json(c: &Comparison, args: &Args, failed: bool) -> serde_json::Value {
    serde_json::json!({
        "a": args.a.display().to_string(),
        "b": args.b.as_ref().unwrap_or(&args.a).display().to_string(),
        "output": args.output.display().to_string(),
        "pixels": c.pixels,
        "max_difference": c.max_delta,
        "mean_difference": c.mean_delta,
        "psnr_db": c.psnr().is_finite().then(|| c.psnr()),
        "threshold": args.threshold,
        "above_threshold": c.bad_pixels,
        "share_above_threshold": c.bad_fraction(),
        "fail_above": args.fail_above,
        "failed": failed,
    })
}

/// The numbers, one per line.
fn report(c: &Comparison, threshold: u8) -> String {
    let psnr = if c.psnr().is_finite() { format!("{:.2} dB", c.psnr()) } else { "∞ (identical)".into() };
    format!(
        "max difference   {} / 255\nmean difference  {:.4} / 255 (colour channels)\nPSNR             {psnr}\n\
         above threshold  {} of {} pixels ({:.3}%) differ by more than {threshold} / 255\n",
        c.max_delta,
        c.mean_delta,
        c.bad_pixels,
        c.pixels,
        100.0 * c.bad_fraction()
    )
}

/// An image's width and height.
fn dimensions(image: &Target) -> UVec2 {
    UVec2::new(image.width(), image.height())
}

/// One side's image: the PNG as it is, or the scene rendered on the CPU.
fn load(side: &Side, options: &RenderOptions) -> Result<Target> {
    if side.path.extension().is_some_and(|e| e.eq_ignore_ascii_case("png")) {
        if !side.set.is_empty() || side.shading.is_some() || side.specular.is_some() {
            bail!("{} is an image: --set, --shading and --specular apply to scenes", side.path.display());
        }
        let image = image::open(side.path).with_context(|| format!("cannot read {}", side.path.display()))?.to_rgba8();
        return Ok(Target::from_rgba8(image.width(), image.height(), image.into_raw()));
    }
    let mut scene = Scene::load(side.path, &Overrides::parse(side.set)?)?;
    let look = Look {
        shading: side.shading.map(ShadingArg::shading),
        specular: side.specular.map(SpecularArg::specular),
        ..Look::NONE
    };
    look.apply(&mut scene);
    Ok(render(&scene, options)?)
}

/// A | B | heat map, with a 4-pixel dark grey gutter between them.
pub fn side_by_side(a: &Target, b: &Target) -> Target {
    let heat = Target::from_rgba8(a.width(), a.height(), heat_map(a.rgba8(), b.rgba8()));
    join(&[a, b, &heat], Join::Across)
}

/// Which way [`join`] lays images out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Join {
    /// Left to right, top-aligned.
    Across,
    /// Top to bottom, left-aligned.
    Down,
}

/// `images` laid out one after another with a 4-pixel dark grey gutter
/// between them (and filling what a smaller image leaves).
pub fn join(images: &[&Target], direction: Join) -> Target {
    const GUTTER: u32 = 4;
    const GREY: [u8; 4] = [40, 40, 40, 255];
    let gutters = GUTTER * (images.len() as u32).saturating_sub(1);
    let (along, across) = match direction {
        Join::Across => (images.iter().map(|i| i.width()).sum::<u32>(), images.iter().map(|i| i.height()).max()),
        Join::Down => (images.iter().map(|i| i.height()).sum::<u32>(), images.iter().map(|i| i.width()).max()),
    };
    let (along, across) = ((along + gutters).max(1), across.unwrap_or(1).max(1));
    let size = match direction {
        Join::Across => UVec2::new(along, across),
        Join::Down => UVec2::new(across, along),
    };
    let mut rgba = GREY.repeat((size.x * size.y) as usize);
    let mut offset = 0;
    for image in images {
        let (x0, y0) = match direction {
            Join::Across => (offset, 0),
            Join::Down => (0, offset),
        };
        let line = (image.width() * 4) as usize;
        for y in 0..image.height() as usize {
            let start = ((y0 as usize + y) * size.x as usize + x0 as usize) * 4;
            rgba[start..start + line].copy_from_slice(&image.rgba8()[y * line..(y + 1) * line]);
        }
        offset += GUTTER
            + match direction {
                Join::Across => image.width(),
                Join::Down => image.height(),
            };
    }
    Target::from_rgba8(size.x, size.y, rgba)
}
