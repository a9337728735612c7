//! The viewer's state and its frame: the image on the left (the panel on
//! the right is [`super::panel`]'s), the mouse on the image, the keys'
//! actions, compare mode, live reload, save and screenshots.
//! [`Viewer::show`] draws one frame into any `egui::Ui`, so the same code
//! runs in the eframe window and in egui_kittest's harness.
//!
//! Frame pacing: the image is rendered again only when something it depends
//! on changed (a value, the view, a setting, the window size, a reload: a
//! [`ShownKey`]); otherwise a frame only repaints the last image.

use std::path::PathBuf;
use std::sync::mpsc::{Receiver, channel};

use eframe::egui;
use egui::{Color32, Pos2, Rect, Sense, TextureOptions, Vec2};
use glam::{Quat, UVec2};
use shadelab_light::Specular;
use shadelab_scene::Scene;

/// What the viewer renders with: the CPU, or the GPU renderer opened.
pub use crate::renderer::Backend;

use super::backend::{RenderCache, Shown, ShownKey, ShownTexture};
use super::controls::ViewControls;
use super::keys::{self, Action};
use super::session::Session;
use crate::look::Look;

/// The viewer: the document, how it is looked at, and what is shown.
pub struct Viewer {
    /// The document.
    pub session: Session,
    /// The mouse's view.
    pub view: ViewControls,
    /// The look of the image (the left half in compare mode).
    pub look: Look,
    /// Compare mode: the right half's look.
    pub compare: Option<Look>,
    /// In compare mode, show the difference heat map instead of the right half.
    pub difference: bool,
    /// The help overlay.
    pub help: bool,
    backend: RenderCache,
    /// Shown once beside the status (e.g. why the CPU renderer draws).
    notice: Option<String>,
    shown: Vec<Shown>,
    /// What the shown images were rendered from.
    shown_key: Option<ShownKey>,
    /// Images rendered so far (for tests and the status line).
    pub renders: u64,
    /// The last render error (e.g. the user's GLSL on the CPU renderer).
    pub render_error: Option<String>,
    /// `explain` of the last clicked pixel.
    pub explanation: Option<String>,
    /// The last status message.
    pub status: String,
    watcher: Option<(notify::RecommendedWatcher, Receiver<()>)>,
    screenshots: u32,
    /// Frames drawn.
    pub frames: u64,
    /// Close the window after this many frames (for tests).
    pub exit_after: Option<u64>,
    /// Whether the window has been fitted to its monitor (once, on the
    /// first frame that knows the monitor's size).
    fitted: bool,
    /// Animate glman's `Timer` (when a shader reads it).
    pub animate: bool,
    /// Whether a shader reads `Timer`, as of the last load.
    timer_used: Option<(u64, bool)>,
    /// The clock `Timer` runs on; tests set it.
    pub clock: Clock,
    /// Seconds each render took, from the scene to the image ready to show
    /// (for the frame-time readout).
    render_times: Vec<f64>,
    /// When each frame began, for the frame-time readout.
    frame_starts: Vec<std::time::Instant>,
}

/// Where the seconds for `Timer` come from.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Clock {
    /// Real time since the viewer started.
    Since(std::time::Instant),
    /// A fixed time (tests).
    #[cfg_attr(not(test), expect(dead_code, reason = "only tests stop the clock"))]
    At(f64),
}

impl Clock {
    fn seconds(&self) -> f64 {
        match self {
            Clock::Since(start) => start.elapsed().as_secs_f64(),
            Clock::At(seconds) => *seconds,
        }
    }
}

impl Viewer {
    /// A viewer of `session` drawing with `backend`; `notice` is shown once
    /// (e.g. why the CPU renderer is used).
    pub fn new(session: Session, backend: Backend, notice: Option<String>) -> Viewer {
        Viewer {
            session,
            view: ViewControls::default(),
            look: Look::default(),
            compare: None,
            difference: false,
            help: false,
            backend: RenderCache::new(backend),
            notice,
            shown: Vec::new(),
            shown_key: None,
            renders: 0,
            render_error: None,
            explanation: None,
            status: String::new(),
            watcher: None,
            screenshots: 0,
            frames: 0,
            exit_after: None,
            fitted: false,
            animate: true,
            timer_used: None,
            clock: Clock::Since(std::time::Instant::now()),
            render_times: Vec::new(),
            frame_starts: Vec::new(),
        }
    }

    /// Shows the GPU's frames from the window's device through `display`
    /// (the backend's renderer must run on that device).
    pub fn with_display(mut self, display: super::backend::NativeDisplay) -> Viewer {
        self.backend = self.backend.with_display(display);
        self
    }

    /// The frame-time readout: the median time from a change (a slider, the
    /// view, `Timer`) to its image ready to show, and the median time
    /// between frames that rendered, in ms; `None` before two renders.
    pub fn frame_times(&self) -> Option<(f64, f64)> {
        let median = |mut v: Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v.get(v.len() / 2).copied()
        };
        let intervals: Vec<f64> = self.frame_starts.windows(2).map(|w| (w[1] - w[0]).as_secs_f64()).collect();
        Some((median(self.render_times.clone())? * 1e3, median(intervals)? * 1e3))
    }

    /// Whether a shader reads `Timer`: the files are read once per load.
    pub(super) fn timer_used(&mut self) -> bool {
        let loads = self.session.loads;
        match self.timer_used {
            Some((at, used)) if at == loads => used,
            _ => {
                let used = self.session.uses_timer();
                self.timer_used = Some((loads, used));
                used
            }
        }
    }

    /// Whether `Timer` is animated now: asked for, and a shader reads it.
    fn animating(&mut self) -> bool {
        self.animate && self.timer_used()
    }

    /// Watches the scene's files and wakes `ctx` when one changes.
    pub fn watch(&mut self, ctx: &egui::Context) {
        use notify::Watcher as _;
        let (tx, rx) = channel();
        let ctx = ctx.clone();
        let handler = move |event: notify::Result<notify::Event>| {
            if let Ok(event) = event
                && (event.kind.is_modify() || event.kind.is_create() || event.kind.is_remove())
            {
                let _ = tx.send(());
                ctx.request_repaint();
            }
        };
        let Ok(mut watcher) = notify::recommended_watcher(handler) else {
            self.status = "cannot watch the files: live reload is off".into();
            return;
        };
        // Watch the folders (editors replace files by renaming, which a
        // watch on the file itself would lose).
        let mut folders: Vec<PathBuf> = self
            .session
            .watched_files()
            .iter()
            .map(|f| {
                f.parent().filter(|p| !p.as_os_str().is_empty()).unwrap_or(std::path::Path::new(".")).to_path_buf()
            })
            .collect();
        folders.sort();
        folders.dedup();
        for folder in folders {
            let _ = watcher.watch(&folder, notify::RecursiveMode::NonRecursive);
        }
        self.watcher = Some((watcher, rx));
    }

    /// Reloads when a watched file changed.
    fn poll_files(&mut self) {
        let Some((_, rx)) = &self.watcher else { return };
        let mut changed = false;
        while rx.try_recv().is_ok() {
            changed = true;
        }
        if changed {
            self.session.reload();
            self.status = match &self.session.error {
                None => "reloaded".into(),
                Some(_) => "the file has errors: showing the last good version".into(),
            };
        }
    }

    /// The scene each half shows; `timer` is `Timer`'s value when animated.
    fn scenes(&self, timer: Option<f32>) -> Vec<Scene> {
        let mut looks = vec![self.look];
        looks.extend(self.compare);
        looks
            .iter()
            .map(|look| {
                let mut scene = self.session.scene.clone();
                look.apply(&mut scene);
                self.view.apply(&mut scene);
                if let Some(value) = timer {
                    scene.timer.value = value;
                }
                scene
            })
            .collect()
    }

    /// `Timer`'s value now, when it is animated.
    fn timer_value(&mut self) -> Option<f32> {
        if self.animating() { Some(self.session.scene.timer.at(self.clock.seconds())) } else { None }
    }

    /// Renders again if anything changed; `size` is each half's size.
    fn refresh(&mut self, ctx: &egui::Context, size: UVec2) {
        let timer = self.timer_value();
        let key = ShownKey {
            revision: self.session.revision,
            view: self.view,
            look: self.look,
            compare: self.compare,
            difference: self.difference,
            size,
            timer_bits: timer.map(f32::to_bits),
        };
        if self.shown_key == Some(key) {
            return;
        }
        let started = std::time::Instant::now();
        self.frame_starts.push(started);
        match self.render_shown(ctx, timer, size) {
            Ok(shown) => {
                self.shown = shown;
                self.render_error = None;
                self.renders += 1;
                self.render_times.push(started.elapsed().as_secs_f64());
            }
            Err(message) => self.render_error = Some(message),
        }
        self.shown_key = Some(key);
    }

    /// Renders each half at `size`: from the device where the GPU renders
    /// on the window's (no readback), else through its pixels (the CPU, the
    /// difference view).
    fn render_shown(&mut self, ctx: &egui::Context, timer: Option<f32>, size: UVec2) -> Result<Vec<Shown>, String> {
        let scenes = self.scenes(timer);
        let loads = self.session.loads;
        if !self.difference && self.backend.shows_natively() {
            let mut shown = Vec::new();
            for (half, scene) in scenes.iter().enumerate() {
                if let Some(id) = self.backend.render_native(half, scene, size, loads) {
                    shown.push(Shown { rgba: Vec::new(), size, texture: ShownTexture::Native(id?) });
                }
            }
            return Ok(shown);
        }
        let mut images = Vec::new();
        for (half, scene) in scenes.iter().enumerate() {
            images.push(opaque(self.backend.render(half, scene, size, loads)?));
        }
        if self.difference && images.len() == 2 {
            images[1] = shadelab_golden::heat_map(&images[0], &images[1]);
        }
        let upload = |(i, rgba): (usize, Vec<u8>)| {
            let image = egui::ColorImage::from_rgba_unmultiplied([size.x as usize, size.y as usize], &rgba);
            let texture = ctx.load_texture(format!("shadelab-image-{i}"), image, TextureOptions::NEAREST);
            Shown { rgba, size, texture: ShownTexture::Uploaded(texture) }
        };
        Ok(images.into_iter().enumerate().map(upload).collect())
    }

    /// Sizes the window, once, so the image fills most of its monitor
    /// (90% of it at most, the panel beside the image), as large as the
    /// scene's shape allows.
    fn fit_to_monitor(&mut self, ctx: &egui::Context) {
        if self.fitted {
            return;
        }
        let Some(monitor) = ctx.input(|i| i.viewport().monitor_size) else { return };
        self.fitted = true;
        let window = self.session.scene.window_size.as_vec2().max(glam::Vec2::ONE);
        let room = Vec2::new(monitor.x * 0.9 - PANEL_WIDTH, monitor.y * 0.9 - 40.0);
        let scale = (room.x / window.x).min(room.y / window.y);
        if scale > 0.0 {
            let image = Vec2::new(window.x * scale, window.y * scale);
            ctx.send_viewport_cmd(egui::ViewportCommand::InnerSize(image + Vec2::new(PANEL_WIDTH, 40.0)));
        }
    }

    /// What renders the images, and what it keeps prepared.
    pub fn backend(&self) -> &RenderCache {
        &self.backend
    }

    /// The images shown now (one, or two in compare mode).
    pub fn shown(&self) -> &[Shown] {
        &self.shown
    }

    /// Draws one frame.
    pub fn show(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        self.frames += 1;
        self.fit_to_monitor(&ctx);
        self.poll_files();
        self.keys(&ctx);
        egui::Panel::right("parameters").resizable(true).default_size(PANEL_WIDTH - 20.0).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| self.panel(ui));
        });
        egui::CentralPanel::default().show(ui, |ui| self.image(ui));
        if self.help {
            self.help &= keys::help_window(&ctx);
        }
        if let Some(text) = self.explanation.clone() {
            let mut open = true;
            egui::Window::new("explain").open(&mut open).default_width(620.0).show(&ctx, |ui| {
                egui::ScrollArea::vertical().max_height(500.0).show(ui, |ui| {
                    ui.add(egui::Label::new(egui::RichText::new(text).monospace()).selectable(true));
                });
            });
            if !open {
                self.explanation = None;
            }
        }
        if self.animating() {
            ctx.request_repaint();
        }
        if let Some(limit) = self.exit_after {
            if self.frames >= limit {
                if self.frames == limit
                    && let Some((render, interval)) = self.frame_times()
                {
                    eprintln!(
                        "frames: {} drawn, {} rendered; a change to its image {render:.2} ms, between rendering frames \
                         {interval:.2} ms (medians; {})",
                        self.frames,
                        self.renders,
                        self.backend.display_name()
                    );
                }
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            } else {
                ctx.request_repaint();
            }
        }
    }

    /// Carries out the keys pressed this frame (none while a widget has
    /// the keyboard).
    fn keys(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        for action in keys::pressed(ctx) {
            self.act(action);
        }
    }

    /// Carries out what a key does.
    fn act(&mut self, action: Action) {
        match action {
            Action::ResetView => {
                self.view = ViewControls { switched_projection: self.view.switched_projection, ..Default::default() }
            }
            Action::Shading(shading) => self.look.shading = shading,
            Action::CycleSpecular => {
                self.look.specular = match self.look.specular {
                    None | Some(Specular::Anisotropic(_)) => Some(Specular::HalfAngle),
                    Some(Specular::HalfAngle) => Some(Specular::Reflection),
                    Some(Specular::Reflection) => None,
                }
            }
            Action::ToggleHardSpots => self.look.hard_spots = !self.look.hard_spots,
            Action::ToggleWireframe => self.look.wireframe = !self.look.wireframe,
            Action::ToggleProjection => self.view.switched_projection = !self.view.switched_projection,
            Action::ToggleCompare => self.toggle_compare(),
            Action::ToggleDifference => {
                if self.compare.is_some() {
                    self.difference = !self.difference;
                }
            }
            Action::Save => self.save(),
            Action::Screenshot => self.screenshot(),
            Action::ToggleHelp => self.help = !self.help,
        }
    }

    /// Compare mode on (the right half starts as the left one with the
    /// other specular formula) or off.
    pub fn toggle_compare(&mut self) {
        self.compare = match self.compare {
            Some(_) => None,
            None => Some(Look {
                specular: Some(match self.look.specular {
                    Some(Specular::HalfAngle) => Specular::Reflection,
                    _ => Specular::HalfAngle,
                }),
                ..self.look
            }),
        };
        self.difference = false;
    }

    /// Writes the values into the GLIB file.
    pub fn save(&mut self) {
        self.status = match self.session.save() {
            Ok(0) => "nothing to save: every value is as the file says".into(),
            Ok(n) => format!("saved {n} value(s) into {}", self.session.path().display()),
            Err(e) => format!("not saved: {e:#}"),
        };
    }

    /// Writes the shown image(s) as PNG beside the scene.
    pub fn screenshot(&mut self) {
        let Some(size) = self.shown().first().map(|s| s.size) else { return };
        if self.shown.iter().any(|s| s.rgba.is_empty()) {
            // Shown from the device: its pixels, read back now.
            let timer = self.timer_value();
            for (half, scene) in self.scenes(timer).iter().enumerate() {
                match self.backend.render(half, scene, size, self.session.loads) {
                    Ok(rgba) => {
                        if let Some(shown) = self.shown.get_mut(half) {
                            shown.rgba = opaque(rgba);
                        }
                    }
                    Err(e) => {
                        self.status = format!("screenshot failed: {e}");
                        return;
                    }
                }
            }
        }
        self.screenshots += 1;
        let stem = self.session.path().file_stem().map_or_else(|| "scene".into(), |s| s.to_string_lossy().into_owned());
        // Beside the scene, not wherever the viewer was started.
        let path = self.session.path().with_file_name(format!("{stem}-screenshot-{}.png", self.screenshots));
        let (w, h) = (size.x, size.y);
        let mut rgba = Vec::with_capacity((w * h * 4) as usize * self.shown.len());
        for y in 0..h as usize {
            for shown in &self.shown {
                let row = w as usize * 4;
                rgba.extend_from_slice(&shown.rgba[y * row..(y + 1) * row]);
            }
        }
        let width = w * self.shown.len() as u32;
        self.status = match shadelab_render::write_png_atomic(&path, &rgba, width, h) {
            Ok(()) => format!("wrote {}", path.display()),
            Err(e) => format!("screenshot failed: {e}"),
        };
    }

    /// The central panel: the status line, the image(s) (rendered again
    /// when something changed), a render or load error over them, and the
    /// mouse on them.
    fn image(&mut self, ui: &mut egui::Ui) {
        let available = ui.available_size();
        let ppp = ui.ctx().pixels_per_point();
        let window = self.session.scene.window_size.as_vec2().max(glam::Vec2::ONE);
        let area = Vec2::new(available.x, available.y - 24.0).max(Vec2::splat(16.0));
        let layout = Layout::new(area, self.compare.is_some(), window.x / window.y);
        let shape = layout.shape;
        let size = UVec2::new(((shape.x * ppp) as u32).clamp(16, 4096), ((shape.y * ppp) as u32).clamp(16, 4096));
        self.refresh(ui.ctx(), size);
        ui.horizontal(|ui| {
            let backend = self.backend();
            ui.label(backend.name()).on_hover_text(format!(
                "{} image(s) rendered; the GPU prepared the scene {} time(s) (a slider prepares nothing)",
                self.renders,
                backend.prepares()
            ));
            if let Some(notice) = &self.notice {
                ui.colored_label(Color32::YELLOW, notice);
            }
            ui.label(&self.status);
        });
        let (rect, response) = ui.allocate_exact_size(area, Sense::click_and_drag());
        for (i, shown) in self.shown.iter().enumerate() {
            let place = Rect::from_min_size(rect.min + layout.origin(i), shape);
            let uv = Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0));
            if let ShownTexture::Native(_) = shown.texture {
                // egui takes texels as premultiplied: over black, the
                // colour shows as it is, opaque whatever its alpha.
                ui.painter().rect_filled(place, 0.0, Color32::BLACK);
            }
            ui.painter().image(shown.texture.id(), place, uv, Color32::WHITE);
        }
        if let Some(error) = self.render_error.as_ref().or(self.session.error.as_ref()) {
            error_box(ui, rect, error);
        }
        self.mouse(ui, &response, rect, layout, size);
    }

    /// The mouse on the images laid out by `layout`, each of `size` pixels.
    fn mouse(&mut self, ui: &egui::Ui, response: &egui::Response, rect: Rect, layout: Layout, size: UVec2) {
        let shape = layout.shape;
        let delta = response.drag_delta();
        if response.dragged_by(egui::PointerButton::Primary) && !ui.input(|i| i.modifiers.shift) {
            let turn = Quat::from_rotation_y(delta.x * 0.01) * Quat::from_rotation_x(delta.y * 0.01);
            self.view.rotation = (turn * self.view.rotation).normalize();
        } else if response.dragged() {
            let scale = 2.0 / shape.y.max(1.0);
            self.view.pan += glam::Vec2::new(delta.x * scale, -delta.y * scale) * 0.5;
        }
        if response.hovered() {
            let scroll = ui.input(|i| i.smooth_scroll_delta.y);
            if scroll != 0.0 {
                self.view.zoom = (self.view.zoom * (scroll * 0.002).exp()).clamp(0.05, 50.0);
            }
        }
        if response.clicked()
            && let Some(pos) = response.interact_pointer_pos()
        {
            let offset = pos - rect.min;
            let i = layout.half_at(offset);
            let at = offset - layout.origin(i);
            if (0.0..shape.x).contains(&at.x) && (0.0..shape.y).contains(&at.y) {
                let pixel =
                    UVec2::new((at.x / shape.x * size.x as f32) as u32, (at.y / shape.y * size.y as f32) as u32);
                self.explain(i, pixel.min(size - 1), size);
            }
        }
    }

    /// What the user should know of the scene as loaded: its warnings (what
    /// glman reads leniently), its messages (a uniform a built-in program
    /// does not use, …) and the GPU's warnings and notes on the user's GLSL.
    pub fn notes(&self) -> Vec<String> {
        let scene = &self.session.scene;
        let warnings = scene.warnings.iter().chain(self.backend.warnings()).map(|w| format!("warning: {w}"));
        warnings.chain(scene.messages.iter().chain(self.backend.notes()).cloned()).collect()
    }

    /// Explains pixel `pixel` of half `i`.
    pub fn explain(&mut self, i: usize, pixel: UVec2, size: UVec2) {
        let timer = self.timer_value();
        let Some(scene) = self.scenes(timer).into_iter().nth(i) else { return };
        self.explanation = Some(match shadelab_raster::explain(&scene, Some(size), pixel) {
            Ok(found) => crate::explain::to_text(&scene, pixel, found.as_ref()),
            Err(e) => format!("cannot explain: {e}"),
        });
    }
}

/// `error` over the image in `rect`: left-aligned and unwrapped on a dark
/// box, tabs as spaces on every line alike, so each caret stays under its
/// column.
fn error_box(ui: &mut egui::Ui, rect: Rect, error: &str) {
    let text = egui::RichText::new(error.replace('\t', "    ")).monospace().color(Color32::from_rgb(255, 120, 100));
    ui.scope_builder(egui::UiBuilder::new().max_rect(rect.shrink(12.0)), |ui| {
        egui::Frame::new().fill(Color32::from_black_alpha(220)).inner_margin(8.0).show(ui, |ui| {
            egui::ScrollArea::both().show(ui, |ui| {
                ui.add(egui::Label::new(text).extend());
            });
        });
    });
}

/// The parameter panel's width with its margins, in points.
const PANEL_WIDTH: f32 = 340.0;

/// Where the image (or compare mode's two halves) goes in the image area:
/// each keeps the scene's `WindowSize` shape (a half must not crop what the
/// window frames), centred in its cell, and two halves stand side by side or
/// one above the other, whichever shows them larger.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Layout {
    /// One half's cell (the whole area for one image).
    cell: Vec2,
    /// The image's size, within the cell.
    shape: Vec2,
    /// From one cell to the next.
    step: Vec2,
}

impl Layout {
    /// The gap between the halves, in points.
    const GAP: f32 = 4.0;

    fn new(area: Vec2, two: bool, aspect: f32) -> Layout {
        let fit = |cell: Vec2| {
            if cell.x / cell.y > aspect {
                Vec2::new(cell.y * aspect, cell.y)
            } else {
                Vec2::new(cell.x, cell.x / aspect)
            }
        };
        let one = |cell: Vec2, step: Vec2| Layout { cell, shape: fit(cell), step };
        if !two {
            return one(area, Vec2::ZERO);
        }
        let across = Vec2::new((area.x - Self::GAP) * 0.5, area.y).max(Vec2::splat(8.0));
        let down = Vec2::new(area.x, (area.y - Self::GAP) * 0.5).max(Vec2::splat(8.0));
        let across = one(across, Vec2::new(across.x + Self::GAP, 0.0));
        let down = one(down, Vec2::new(0.0, down.y + Self::GAP));
        if down.shape.x > across.shape.x { down } else { across }
    }

    /// The top-left corner of half `i`'s image, from the area's.
    fn origin(&self, i: usize) -> Vec2 {
        self.step * i as f32 + (self.cell - self.shape) * 0.5
    }

    /// Which half a point of the area (from its top-left) is in.
    fn half_at(&self, offset: Vec2) -> usize {
        let beyond =
            if self.step.x > 0.0 { offset.x > self.cell.x } else { self.step.y > 0.0 && offset.y > self.cell.y };
        usize::from(beyond)
    }
}

/// The pixels as glman's window shows them: every alpha 255.
fn opaque(mut rgba: Vec<u8>) -> Vec<u8> {
    for pixel in rgba.chunks_exact_mut(4) {
        pixel[3] = 255;
    }
    rgba
}

#[cfg(test)]
mod layout_tests {
    use super::*;

    #[test]
    fn two_halves_stand_the_way_that_shows_them_larger() {
        // A square scene in a wide area: side by side.
        let wide = Layout::new(Vec2::new(1000.0, 600.0), true, 1.0);
        assert_eq!(wide.shape, Vec2::splat(498.0));
        assert_eq!(wide.step, Vec2::new(502.0, 0.0));
        // A wide scene in the same area: one above the other.
        let tall = Layout::new(Vec2::new(1000.0, 600.0), true, 2.0);
        assert_eq!(tall.shape, Vec2::new(596.0, 298.0));
        assert_eq!(tall.step, Vec2::new(0.0, 302.0));
        assert_eq!(tall.half_at(Vec2::new(10.0, 400.0)), 1);
        assert_eq!(tall.half_at(Vec2::new(900.0, 10.0)), 0);
        // One image fills the area's height or width, centred.
        let single = Layout::new(Vec2::new(1000.0, 600.0), false, 1.0);
        assert_eq!((single.shape, single.origin(0)), (Vec2::splat(600.0), Vec2::new(200.0, 0.0)));
    }
}
