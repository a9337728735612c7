//! `shadelab render SCENE -o OUT.png`: one image, on the CPU reference
//! renderer or the GPU renderer ([`crate::renderer::Backend::open`] says
//! which), written atomically.

use std::path::{Path, PathBuf};

use anyhow::Result;
use shadelab_gpu::{PreparedScene, Renderer};
use shadelab_raster::{RenderOptions, render_counted};
use shadelab_scene::Scene;

use crate::Common;
use crate::renderer::Backend;

/// `shadelab render`.
#[derive(clap::Args)]
pub struct Args {
    /// The PNG to write (atomically).
    #[arg(short, long)]
    output: PathBuf,
    /// Keep the fragments' alpha in the PNG (default: opaque, as glman's window shows the image).
    #[arg(long)]
    alpha: bool,
    #[command(flatten)]
    common: Common,
}

/// Renders the scene and writes the PNG, opaque unless `--alpha`.
pub fn run(args: Args) -> Result<()> {
    shadelab_files::check_png_name(&args.output)?;
    let common = &args.common;
    let (scene, options) = crate::prepare(common)?;
    if let Backend::Gpu(mut renderer) = Backend::open(common.scene.renderer, common.scene.adapter.as_deref(), &scene)? {
        return on_gpu(&mut renderer, &scene, &options, &args.output, args.alpha);
    }
    let (target, _) = crate::with_threads(common.threads, || render_counted(&scene, &options))??;
    let target = if args.alpha { target } else { target.opaque() };
    target.write_png(&args.output)?;
    let (warnings, notes) = shadelab_raster::program_notes(&scene);
    crate::print_notes(&scene, &warnings, &notes);
    eprintln!("wrote {} ({}×{}, CPU renderer)", args.output.display(), target.width(), target.height());
    Ok(())
}

/// The render on the GPU renderer.
fn on_gpu(renderer: &mut Renderer, scene: &Scene, options: &RenderOptions, output: &Path, alpha: bool) -> Result<()> {
    let prepared = renderer.prepare(scene, options)?;
    renderer.frame(&prepared, false)?;
    let image = renderer.read(&prepared)?;
    let image = if alpha { image } else { image.opaque() };
    image.write_png(output)?;
    crate::print_notes(scene, prepared.warnings(), prepared.notes());
    if let Some(line) = geometry_line(&prepared) {
        eprintln!("{line}");
    }
    let adapter = renderer.adapter();
    eprintln!(
        "wrote {} ({}×{}, GPU renderer on {}, {})",
        output.display(),
        image.width(),
        image.height(),
        adapter.name,
        adapter.backend
    );
    Ok(())
}

/// What the scene's geometry stages hold, when it has any: their chunks and
/// the bytes of their intermediate buffers.
pub(crate) fn geometry_line(prepared: &PreparedScene) -> Option<String> {
    let chunks = prepared.geometry_chunks();
    (chunks > 0).then(|| {
        format!(
            "geometry stage: {chunks} chunk(s) per frame, {:.2} MiB of vertex records, emitted vertices and draw indices",
            prepared.geometry_bytes() as f64 / (1024.0 * 1024.0)
        )
    })
}
