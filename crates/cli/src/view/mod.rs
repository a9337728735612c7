//! `shadelab view`: glman's window — the scene, a slider for every
//! parameter, live reload, compare mode, save and explain-on-click.
//!
//! | module | owns |
//! | --- | --- |
//! | [`session`] | the GLIB file, the values changed, reload keeping the last good scene, saving back |
//! | [`app`] | the viewer's state and its frame: the image, the mouse, compare, screenshots |
//! | [`controls`] | the mouse's view: trackball rotation, zoom, pan, the projection switched |
//! | [`backend`] | the render cache: what draws each half, the scenes kept prepared on the GPU, what the shown images were made from |
//! | [`panel`] | the side panel's widgets: buttons, presets, looks, a widget per parameter |
//! | [`keys`] | the key bindings, one table for the key handling and the help overlay |
//!
//! The window is eframe's, drawn by egui on wgpu. The image is rendered by
//! the GPU renderer on the window's own device (eframe opens it with what
//! the renderer asks, `shadelab_gpu::device_descriptor`): a slider is a
//! uniform-buffer write and a frame, copied on the device into the texture
//! egui draws, with no readback ([`backend::NativeDisplay`]). With
//! `--adapter` (or `--readback`) the renderer opens its own device and each
//! frame is read back into egui's texture; where no adapter opens, the CPU
//! renderer draws, with a notice.

pub mod app;
pub mod backend;
pub mod controls;
pub mod keys;
pub mod panel;
pub mod session;

#[cfg(test)]
mod tests;

use anyhow::{Result, anyhow};
use eframe::egui;

use app::Viewer;
use session::Session;

use crate::renderer::{Backend, RendererChoice, SceneArgs, adapter_choice};

/// `shadelab view SCENE.glib`.
#[derive(clap::Args)]
pub struct Args {
    #[command(flatten)]
    scene: SceneArgs,
    /// Close the window after this many frames (for tests and scripts; the
    /// window then redraws continuously), printing the frame times.
    #[arg(long, value_name = "N")]
    exit_after_frames: Option<u64>,
    /// Read each GPU frame back and upload it to the window, as with
    /// `--adapter` (to compare with showing the GPU's texture directly).
    #[arg(long)]
    readback: bool,
}

/// Opens the window and runs until it is closed.
pub fn run(args: Args) -> Result<()> {
    let SceneArgs { scene: path, set, renderer, adapter } = &args.scene;
    let session = Session::open(path, set)?;
    // The GPU renderer on the window's device, unless another adapter or
    // the readback is asked for.
    let shared = *renderer != RendererChoice::Cpu && adapter.is_none() && !args.readback;
    let adapter = adapter_choice(adapter.as_deref());
    // `auto` falls back to the CPU when the GPU does not open (see
    // `crate::renderer` for why the viewer differs from `render`).
    let (backend, notice) = match renderer {
        _ if shared => (Backend::Cpu, None),
        RendererChoice::Cpu => (Backend::Cpu, None),
        RendererChoice::Gpu => (Backend::gpu(&adapter).map_err(|e| anyhow!("{e}"))?, None),
        RendererChoice::Auto => match Backend::gpu(&adapter) {
            Ok(backend) => (backend, None),
            Err(why) => (Backend::Cpu, Some(format!("no GPU renderer ({why}): the CPU renderer draws"))),
        },
    };
    let size = session.scene.window_size.as_vec2();
    let scale = (900.0 / size.max_element()).min(1.0);
    let mut options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default()
            .with_title(format!("shadelab — {}", path.display()))
            .with_inner_size([size.x * scale + 340.0, size.y * scale + 40.0]),
        renderer: eframe::Renderer::Wgpu,
        ..Default::default()
    };
    if shared {
        options.wgpu_options.wgpu_setup = shared_device_setup();
    }
    let exit_after = args.exit_after_frames;
    eframe::run_native(
        "shadelab",
        options,
        Box::new(move |cc| {
            let mut viewer = match cc.wgpu_render_state.as_ref().filter(|_| shared) {
                Some(state) => {
                    let gpu = shadelab_gpu::Gpu::from_device(
                        state.adapter.clone(),
                        state.device.clone(),
                        state.queue.clone(),
                    );
                    let backend = Backend::Gpu(Box::new(shadelab_gpu::Renderer::with_gpu(gpu)));
                    Viewer::new(session, backend, notice)
                        .with_display(backend::NativeDisplay::new(state.renderer.clone()))
                }
                None if shared => {
                    let notice = "the window has no wgpu device to share: the CPU renderer draws".to_string();
                    Viewer::new(session, Backend::Cpu, Some(notice))
                }
                None => Viewer::new(session, backend, notice),
            };
            viewer.exit_after = exit_after;
            viewer.watch(&cc.egui_ctx);
            Ok(Box::new(Window(viewer)))
        }),
    )
    .map_err(|e| anyhow!("the window could not open: {e}"))
}

/// eframe's wgpu setup opening the device as the GPU renderer asks for it
/// (`shadelab_gpu::device_descriptor`), so the renderer can share it.
fn shared_device_setup() -> eframe::egui_wgpu::WgpuSetup {
    let create = eframe::egui_wgpu::WgpuSetupCreateNew {
        device_descriptor: std::sync::Arc::new(shadelab_gpu::device_descriptor),
        ..eframe::egui_wgpu::WgpuSetupCreateNew::without_display_handle()
    };
    eframe::egui_wgpu::WgpuSetup::CreateNew(create)
}

struct Window(Viewer);

impl eframe::App for Window {
    fn ui(&mut self, ui: &mut egui::Ui, _: &mut eframe::Frame) {
        self.0.show(ui);
    }
}
