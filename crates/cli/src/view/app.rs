//! The viewer's window: the image on the left, the scene's parameters on the
//! right, the mouse and key controls, compare mode, live reload, save and
//! screenshots. [`Viewer::show`] draws one frame into any `egui::Ui`, so
//! the same code runs in the eframe window and in egui_kittest's harness.
//!
//! Frame pacing: the image is rendered again only when something it depends
//! on changed (a value, the view, a setting, the window size, a reload);
//! otherwise a frame only repaints the last image.

use std::path::PathBuf;
use std::sync::mpsc::{Receiver, channel};

use eframe::egui;
use egui::{Color32, Key, Pos2, Rect, Sense, TextureHandle, TextureOptions, Vec2};
use glam::{Mat4, Quat, UVec2, Vec3, Vec4};
use shadelab_light::{Brush, Specular};
use shadelab_raster::RenderOptions;

use shadelab_scene::{Parameter, ProgramSource, Projection, Scene, Shading, UniformValue, Widget};

pub use crate::look::Look;

use super::session::{Session, override_value};

/// The mouse's view: a trackball rotation about the look-at point, a zoom
/// and a pan, applied in eye space before the scene's own view (the lights,
/// given in eye space, stay where they are, as in glman).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewControls {
    /// Rotation about the look-at point.
    pub rotation: Quat,
    /// Scale about the look-at point (1 = as the file says).
    pub zoom: f32,
    /// Shift in eye space, in units of the distance to the look-at point.
    pub pan: glam::Vec2,
    /// Projection switched between perspective and orthographic.
    pub switched_projection: bool,
}

impl Default for ViewControls {
    fn default() -> Self {
        ViewControls { rotation: Quat::IDENTITY, zoom: 1.0, pan: glam::Vec2::ZERO, switched_projection: false }
    }
}

impl ViewControls {
    /// `scene`'s camera with these controls applied.
    fn apply(&self, scene: &mut Scene) {
        let camera = &mut scene.camera;
        let d = (camera.eye - camera.center).length().max(1e-3);
        let to_center = Mat4::from_translation(Vec3::new(0.0, 0.0, -d));
        let controls = Mat4::from_translation(Vec3::new(self.pan.x * d, self.pan.y * d, 0.0))
            * to_center
            * Mat4::from_quat(self.rotation)
            * Mat4::from_scale(Vec3::splat(self.zoom))
            * to_center.inverse();
        camera.view = controls * camera.view;
        if self.switched_projection {
            camera.projection = match camera.projection {
                Projection::Perspective { fovy_degrees: fovy, near, far } => {
                    let h = d * (0.5 * fovy.to_radians()).tan();
                    let aspect = scene.window_size.x as f32 / scene.window_size.y.max(1) as f32;
                    Projection::Ortho { left: -h * aspect, right: h * aspect, bottom: -h, top: h, near, far }
                }
                Projection::Ortho { bottom, top, near, far, .. } => {
                    let fovy = 2.0 * ((0.5 * (top - bottom)) / d).atan().to_degrees();
                    Projection::Perspective { fovy_degrees: fovy.clamp(1.0, 170.0), near: near.max(1e-3), far }
                }
            };
        }
    }
}

/// What the viewer renders with.
pub enum Backend {
    /// The CPU reference renderer.
    Cpu,
    /// The GPU renderer, with each half's scene kept prepared: when only
    /// values changed (a slider, the view) a frame rewrites the uniform
    /// buffers and draws; only a change of meshes or programs prepares the
    /// scene again (pipelines and meshes stay cached in the renderer).
    Gpu {
        /// The renderer.
        renderer: Box<shadelab_gpu::Renderer>,
        /// Per half: what it was prepared from, and the prepared scene.
        prepared: Box<[Option<(Structure, shadelab_gpu::PreparedScene)>; 2]>,
        /// Scenes prepared so far (a slider should prepare none).
        prepares: u64,
    },
}

/// What decides whether a prepared scene can be reused: the image size, the
/// programs (and the texture units the user's GLSL samples), and each
/// object's mesh (by identity), program, wireframe flag, texture and target
/// — everything a prepared scene's bind groups and passes are made from.
#[derive(Debug, Clone, PartialEq)]
pub struct Structure {
    loads: u64,
    size: UVec2,
    /// Each program's source, and for the user's GLSL its integer uniforms
    /// (a sampler's texture unit is one: another unit needs another bind group).
    programs: Vec<(ProgramSource, Vec<i32>)>,
    objects: Vec<ObjectStructure>,
}

/// An object's mesh (by address), program, wireframe flag, texture unit and
/// target.
type ObjectStructure = (usize, Option<usize>, bool, Option<u32>, Option<u32>);

impl Structure {
    fn of(scene: &Scene, size: UVec2, loads: u64) -> Structure {
        let ints = |p: &shadelab_scene::Program| match p.source {
            ProgramSource::Glsl { .. } => p
                .uniforms
                .iter()
                .filter_map(|u| match u.value {
                    UniformValue::Int(i) => Some(i),
                    _ => None,
                })
                .collect(),
            ProgramSource::Builtin(_) => Vec::new(),
        };
        Structure {
            loads,
            size,
            programs: scene.programs.iter().map(|p| (p.source.clone(), ints(p))).collect(),
            objects: scene
                .objects
                .iter()
                .map(|o| (std::sync::Arc::as_ptr(&o.mesh) as usize, o.program, o.wireframe, o.texture, o.target))
                .collect(),
        }
    }
}

impl Backend {
    /// The GPU when an adapter opens (`None` and why otherwise).
    pub fn gpu(choice: &shadelab_gpu::AdapterChoice) -> Result<Backend, String> {
        let renderer = shadelab_gpu::Renderer::new(choice).map_err(|e| e.to_string())?;
        Ok(Backend::Gpu { renderer: Box::new(renderer), prepared: Box::new([None, None]), prepares: 0 })
    }

    /// Renders `scene` as half `half` of the view.
    /// Renders `scene` as half `half` of the view; `loads` counts the times
    /// the files were read (a shader edit needs its program built again).
    fn render(&mut self, half: usize, scene: &Scene, size: UVec2, loads: u64) -> Result<Vec<u8>, String> {
        let options = RenderOptions { size: Some(size), samples: 1 };
        match self {
            Backend::Cpu => {
                shadelab_raster::render(scene, &options).map(|t| t.rgba8().to_vec()).map_err(|e| e.to_string())
            }
            Backend::Gpu { renderer, prepared, prepares } => {
                let structure = Structure::of(scene, size, loads);
                let slot = &mut prepared[half.min(1)];
                let reuse = slot.as_ref().is_some_and(|(s, _)| *s == structure);
                if reuse {
                    let (_, p) = slot.as_ref().expect("checked");
                    renderer.update(p, scene).map_err(|e| e.to_string())?;
                } else {
                    *slot = None;
                    *prepares += 1;
                    let p = renderer.prepare(scene, &options).map_err(|e| e.to_string())?;
                    *slot = Some((structure, p));
                }
                let (_, p) = slot.as_ref().expect("prepared");
                renderer.frame(p, false).map_err(|e| e.to_string())?;
                Ok(renderer.read(p).map_err(|e| e.to_string())?.rgba8().to_vec())
            }
        }
    }

    /// What the GPU noted of the scene's GLSL programs (uniforms their
    /// `Program` lines set that the shaders do not declare).
    fn notes(&self) -> &[String] {
        match self {
            Backend::Gpu { prepared, .. } => prepared[0].as_ref().map_or(&[][..], |(_, p)| p.notes()),
            Backend::Cpu => &[],
        }
    }

    /// How many times the GPU prepared a scene (0 on the CPU).
    pub fn prepares(&self) -> u64 {
        match self {
            Backend::Cpu => 0,
            Backend::Gpu { prepares, .. } => *prepares,
        }
    }

    fn name(&self) -> String {
        match self {
            Backend::Cpu => "CPU renderer".into(),
            Backend::Gpu { renderer, .. } => format!("GPU: {}", renderer.adapter().name),
        }
    }
}

/// What the shown images were rendered from: the scene's revision, the view,
/// the looks, the difference flag, the size and `Timer`'s bits.
type ShownKey = (u64, ViewControls, Look, Option<Look>, bool, UVec2, Option<u32>);

/// One rendered half (or the whole) of the view.
pub struct Shown {
    /// Its pixels, RGBA8, top row first.
    pub rgba: Vec<u8>,
    /// Its size.
    pub size: UVec2,
    texture: TextureHandle,
}

/// The viewer.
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
    backend: Backend,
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
    /// Animate glman's `Timer` (when a shader reads it).
    pub animate: bool,
    /// Whether a shader reads `Timer`, as of the last load.
    timer_used: Option<(u64, bool)>,
    /// The clock `Timer` runs on; tests set it.
    pub clock: Clock,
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
            backend,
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
            animate: true,
            timer_used: None,
            clock: Clock::Since(std::time::Instant::now()),
        }
    }

    /// Whether a shader reads `Timer`: the files are read once per load.
    fn timer_used(&mut self) -> bool {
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
        let key =
            (self.session.revision, self.view, self.look, self.compare, self.difference, size, timer.map(f32::to_bits));
        if self.shown_key == Some(key) {
            return;
        }
        let mut images = Vec::new();
        for (half, scene) in self.scenes(timer).iter().enumerate() {
            match self.backend.render(half, scene, size, self.session.loads) {
                Ok(rgba) => images.push(rgba),
                Err(message) => {
                    self.render_error = Some(message);
                    self.shown_key = Some(key);
                    return;
                }
            }
        }
        self.render_error = None;
        self.renders += 1;
        if self.difference && images.len() == 2 {
            images[1] = shadelab_golden::heat_map(&images[0], &images[1]);
        }
        self.shown = images
            .into_iter()
            .enumerate()
            .map(|(i, rgba)| {
                let image = egui::ColorImage::from_rgba_unmultiplied([size.x as usize, size.y as usize], &rgba);
                let texture = ctx.load_texture(format!("shadelab-image-{i}"), image, TextureOptions::NEAREST);
                Shown { rgba, size, texture }
            })
            .collect();
        self.shown_key = Some(key);
    }

    /// What renders the images.
    pub fn backend(&self) -> &Backend {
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
        self.poll_files();
        self.keys(&ctx);
        egui::Panel::right("parameters").resizable(true).default_size(320.0).show(ui, |ui| {
            egui::ScrollArea::vertical().show(ui, |ui| self.panel(ui));
        });
        egui::CentralPanel::default().show(ui, |ui| self.image(ui));
        if self.help {
            self.help_window(&ctx);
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
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
            } else {
                ctx.request_repaint();
            }
        }
    }

    fn keys(&mut self, ctx: &egui::Context) {
        if ctx.egui_wants_keyboard_input() {
            return;
        }
        let pressed = |key| ctx.input(|i| i.key_pressed(key));
        let command = ctx.input(|i| i.modifiers.command);
        let shadings = [
            (Key::Num0, None),
            (Key::Num1, Some(Shading::Flat)),
            (Key::Num2, Some(Shading::Smooth)),
            (Key::Num3, Some(Shading::Phong)),
            (Key::Num4, Some(Shading::Anisotropic)),
            (Key::Num5, Some(Shading::Exact)),
        ];
        for (key, shading) in shadings {
            if pressed(key) {
                self.look.shading = shading;
            }
        }
        if command && pressed(Key::S) {
            self.save();
        } else if pressed(Key::S) {
            self.look.specular = match self.look.specular {
                None | Some(Specular::Anisotropic(_)) => Some(Specular::HalfAngle),
                Some(Specular::HalfAngle) => Some(Specular::Reflection),
                Some(Specular::Reflection) => None,
            };
        }
        if pressed(Key::E) {
            self.look.hard_spots = !self.look.hard_spots;
        }
        if pressed(Key::W) {
            self.look.wireframe = !self.look.wireframe;
        }
        if pressed(Key::P) {
            self.view.switched_projection = !self.view.switched_projection;
        }
        if pressed(Key::C) {
            self.toggle_compare();
        }
        if pressed(Key::D) && self.compare.is_some() {
            self.difference = !self.difference;
        }
        if pressed(Key::R) {
            self.view = ViewControls { switched_projection: self.view.switched_projection, ..Default::default() };
        }
        if pressed(Key::H) || pressed(Key::F1) {
            self.help = !self.help;
        }
        if pressed(Key::F12) {
            self.screenshot();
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
        self.status = match shadelab_raster::write_png_atomic(&path, &rgba, width, h) {
            Ok(()) => format!("wrote {}", path.display()),
            Err(e) => format!("screenshot failed: {e}"),
        };
    }

    fn image(&mut self, ui: &mut egui::Ui) {
        let available = ui.available_size();
        let halves = if self.compare.is_some() { 2.0 } else { 1.0 };
        let ppp = ui.ctx().pixels_per_point();
        let half = Vec2::new((available.x - 4.0 * (halves - 1.0)) / halves, available.y - 24.0).max(Vec2::splat(16.0));
        // Each image keeps the scene's WindowSize shape, centred in its
        // half: a half-width half must not crop what the window frames.
        let window = self.session.scene.window_size.as_vec2().max(glam::Vec2::ONE);
        let aspect = window.x / window.y;
        let shape = if half.x / half.y > aspect {
            Vec2::new(half.y * aspect, half.y)
        } else {
            Vec2::new(half.x, half.x / aspect)
        };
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
        let (rect, response) = ui.allocate_exact_size(Vec2::new(available.x, half.y), Sense::click_and_drag());
        let margin = (half - shape) * 0.5;
        for (i, shown) in self.shown.iter().enumerate() {
            let min = rect.min + Vec2::new(i as f32 * (half.x + 4.0), 0.0) + margin;
            let uv = Rect::from_min_max(Pos2::ZERO, Pos2::new(1.0, 1.0));
            ui.painter().image(shown.texture.id(), Rect::from_min_size(min, shape), uv, Color32::WHITE);
        }
        if let Some(error) = self.render_error.clone().or(self.session.error.clone()) {
            // Left-aligned and unwrapped on a dark box, tabs as spaces on
            // every line alike, so each caret stays under its column.
            let text =
                egui::RichText::new(error.replace('\t', "    ")).monospace().color(Color32::from_rgb(255, 120, 100));
            ui.scope_builder(egui::UiBuilder::new().max_rect(rect.shrink(12.0)), |ui| {
                egui::Frame::new().fill(Color32::from_black_alpha(220)).inner_margin(8.0).show(ui, |ui| {
                    egui::ScrollArea::both().show(ui, |ui| {
                        ui.add(egui::Label::new(text).extend());
                    });
                });
            });
        }
        self.mouse(ui, &response, rect, (half, shape), size);
    }

    /// The mouse on the images: `half` is each half's cell, `shape` the
    /// image centred in it, `size` its pixels.
    fn mouse(&mut self, ui: &egui::Ui, response: &egui::Response, rect: Rect, cell: (Vec2, Vec2), size: UVec2) {
        let (half, shape) = cell;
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
            let i = if offset.x > half.x { 1 } else { 0 };
            let at = offset - Vec2::new(i as f32 * (half.x + 4.0), 0.0) - (half - shape) * 0.5;
            if (0.0..shape.x).contains(&at.x) && (0.0..shape.y).contains(&at.y) {
                let pixel =
                    UVec2::new((at.x / shape.x * size.x as f32) as u32, (at.y / shape.y * size.y as f32) as u32);
                self.explain(i, pixel.min(size - 1), size);
            }
        }
    }

    /// What the user should know of the scene as loaded: its messages (a
    /// uniform a built-in program does not use, …) and the GPU's notes on
    /// the user's GLSL.
    pub fn notes(&self) -> Vec<String> {
        let scene = self.session.scene.messages.iter();
        scene.chain(self.backend.notes()).cloned().collect()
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

    fn help_window(&mut self, ctx: &egui::Context) {
        let mut open = true;
        egui::Window::new("keys and mouse").open(&mut open).show(ctx, |ui| {
            egui::Grid::new("help").striped(true).show(ui, |ui| {
                for (key, what) in HELP {
                    ui.monospace(*key);
                    ui.label(*what);
                    ui.end_row();
                }
            });
        });
        self.help &= open;
    }

    fn panel(&mut self, ui: &mut egui::Ui) {
        let name = self.session.path().file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let modified = if self.session.is_modified() { " (modified: Save writes the values back)" } else { "" };
        ui.heading(format!("{name}{modified}"));
        for note in self.notes() {
            ui.colored_label(Color32::YELLOW, format!("note: {note}"));
        }
        ui.horizontal(|ui| {
            if ui.button("Save").on_hover_text("write the values into the GLIB file (Ctrl+S)").clicked() {
                self.save();
            }
            if ui.button("Reset values").clicked() {
                self.session.reset_values();
            }
            if ui.button("Screenshot").on_hover_text("F12").clicked() {
                self.screenshot();
            }
            if ui.button("Help").on_hover_text("H").clicked() {
                self.help = !self.help;
            }
            if ui.button("Reset view").on_hover_text("R").clicked() {
                self.view = ViewControls::default();
            }
        });
        ui.horizontal_wrapped(|ui| {
            ui.label("compare:");
            for (name, left, right) in PRESETS {
                if ui.button(*name).on_hover_text("the chapter's comparison, left | right").clicked() {
                    self.look = Look { ..*left };
                    self.compare = Some(Look { ..*right });
                    self.difference = false;
                }
            }
        });
        ui.label(format!("left: {}", self.look.describe()));
        if let Some(right) = self.compare {
            ui.label(format!("right: {}", right.describe()));
        }
        if self.timer_used() {
            ui.checkbox(&mut self.animate, format!("animate Timer (period {} s)", self.session.scene.timer.period));
        }
        ui.horizontal(|ui| {
            let mut on = self.compare.is_some();
            if ui.checkbox(&mut on, "compare").changed() {
                self.toggle_compare();
            }
            if self.compare.is_some() {
                ui.checkbox(&mut self.difference, "difference");
            }
        });
        look_controls(ui, "left", &mut self.look);
        if let Some(right) = &mut self.compare {
            look_controls(ui, "right", right);
        }
        ui.separator();
        let parameters = self.session.parameters().to_vec();
        let mut groups: Vec<(String, Vec<&Parameter>)> = Vec::new();
        for parameter in &parameters {
            let group = group_of(&self.session.scene, parameter);
            match groups.iter_mut().find(|(g, _)| *g == group) {
                Some((_, members)) => members.push(parameter),
                None => groups.push((group, vec![parameter])),
            }
        }
        let mut changes = Vec::new();
        for (group, members) in groups {
            egui::CollapsingHeader::new(&group).default_open(true).show(ui, |ui| {
                for parameter in members {
                    if let Some(value) = parameter_widget(ui, parameter) {
                        changes.push((parameter.name.clone(), value));
                    }
                }
            });
        }
        for (name, value) in changes {
            if let Err(message) = self.session.set(&name, override_value(&value)) {
                self.status = message;
            }
        }
    }
}

/// The chapter's comparisons, one click each: (button, left, right).
const PRESETS: &[(&str, Look, Look)] = &[
    ("flat | smooth", Look::shaded(Shading::Flat), Look::shaded(Shading::Smooth)),
    ("smooth | Phong", Look::shaded(Shading::Smooth), Look::shaded(Shading::Phong)),
    (
        "reflection | half-angle",
        Look { specular: Some(Specular::Reflection), ..Look::NONE },
        Look { specular: Some(Specular::HalfAngle), ..Look::NONE },
    ),
    ("hard | fuzzy spot", Look { hard_spots: true, ..Look::NONE }, Look::NONE),
];

const HELP: &[(&str, &str)] = &[
    ("drag", "rotate about the look-at point"),
    ("shift-drag / right-drag", "pan"),
    ("scroll", "zoom"),
    ("click", "explain the pixel: the lighting term by term"),
    ("R", "reset the view"),
    ("0 1 2 3 4 5", "shading: scene's, flat, smooth, Phong, anisotropic, exact"),
    ("S", "specular: half-angle, reflection, scene's"),
    ("E", "spot edges hard (OpenGL's cutoff) or as the scene says"),
    ("W", "wireframe"),
    ("P", "perspective / orthographic"),
    ("C", "compare mode: two halves, each with its own look"),
    ("D", "difference heat map in compare mode"),
    ("Ctrl+S", "save the values into the GLIB file"),
    ("F12", "screenshot"),
    ("H / F1", "this help"),
];

fn look_controls(ui: &mut egui::Ui, id: &str, look: &mut Look) {
    ui.horizontal(|ui| {
        ui.label(id);
        egui::ComboBox::new(format!("{id}-shading"), "shading")
            .selected_text(look.shading.map_or("scene's shading", Shading::name))
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut look.shading, None, "scene's shading");
                for shading in [Shading::Flat, Shading::Smooth, Shading::Phong, Shading::Anisotropic, Shading::Exact] {
                    ui.selectable_value(&mut look.shading, Some(shading), shading.name());
                }
            });
        egui::ComboBox::new(format!("{id}-specular"), "specular")
            .selected_text(match look.specular {
                None => "scene's specular",
                Some(Specular::Reflection) => "reflection",
                Some(Specular::HalfAngle) => "half-angle",
                Some(Specular::Anisotropic(_)) => "anisotropic",
            })
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut look.specular, None, "scene's specular");
                ui.selectable_value(&mut look.specular, Some(Specular::Reflection), "reflection");
                ui.selectable_value(&mut look.specular, Some(Specular::HalfAngle), "half-angle");
                ui.selectable_value(&mut look.specular, Some(Specular::Anisotropic(Brush::Tangent)), "anisotropic");
            });
    });
    ui.horizontal(|ui| {
        ui.checkbox(&mut look.hard_spots, format!("{id}: hard spot edges"));
        ui.checkbox(&mut look.wireframe, format!("{id}: wireframe"));
    });
}

/// Which panel group a parameter belongs to: its program, its light, its
/// material, or the scene.
fn group_of(scene: &Scene, parameter: &Parameter) -> String {
    let name = parameter.name.as_str();
    if let Some((head, _)) = name.split_once('.') {
        if let Some(program) = scene.programs.iter().find(|p| p.name == head) {
            return format!("program {}", program.name);
        }
        let head = head.split('#').next().unwrap_or(head);
        for (prefix, group) in [("light", "light"), ("material", "material"), ("lightmodel", "light model")] {
            if let Some(number) = head.strip_prefix(prefix)
                && number.chars().all(|c| c.is_ascii_digit())
            {
                return format!("{group} {number}");
            }
        }
        return "scene".into();
    }
    let base = name.split(['[', '.']).next().unwrap_or(name);
    match scene.programs.iter().find(|p| p.uniforms.iter().any(|u| u.name == base)) {
        Some(program) => format!("program {}", program.name),
        None => "scene".into(),
    }
}

/// The widget of one parameter; returns the new value when it changed.
fn parameter_widget(ui: &mut egui::Ui, parameter: &Parameter) -> Option<UniformValue> {
    let name = parameter.name.as_str();
    let modified = parameter.value != parameter.written;
    let label = if modified { format!("{name} *") } else { name.to_string() };
    match (&parameter.widget, &parameter.value) {
        (Widget::Slider { min, max }, UniformValue::Int(v)) => {
            let mut v = *v;
            let slider = egui::Slider::new(&mut v, (*min as i32)..=(*max as i32)).text(label);
            ui.add(slider).changed().then_some(UniformValue::Int(v))
        }
        (Widget::Slider { min, max }, value) => {
            let mut v = value.as_f32()?;
            let slider = egui::Slider::new(&mut v, *min..=*max)
                .text(label)
                .max_decimals(4)
                .clamping(egui::SliderClamping::Never);
            ui.add(slider).changed().then_some(UniformValue::Float(v))
        }
        (_, UniformValue::Bool(b)) => {
            let mut b = *b;
            ui.checkbox(&mut b, label).changed().then_some(UniformValue::Bool(b))
        }
        (_, UniformValue::Color(c)) => {
            let mut rgba = c.to_array();
            let changed = ui
                .horizontal(|ui| {
                    let changed = ui.color_edit_button_rgba_unmultiplied(&mut rgba).changed();
                    ui.label(format!("{label}  ({:.3} {:.3} {:.3} {:.3})", rgba[0], rgba[1], rgba[2], rgba[3]));
                    changed
                })
                .inner;
            changed.then_some(UniformValue::Color(Vec4::from_array(rgba)))
        }
        (_, UniformValue::Array(values)) => {
            let mut values = values.clone();
            let changed = ui
                .horizontal(|ui| {
                    let name = ui.label(label).id;
                    let mut changed = false;
                    for v in &mut values {
                        changed |=
                            ui.add(egui::DragValue::new(v).speed(0.01).max_decimals(4)).labelled_by(name).changed();
                    }
                    changed
                })
                .inner;
            changed.then_some(UniformValue::Array(values))
        }
        (_, UniformValue::Float(v)) => {
            let mut v = *v;
            let changed = ui
                .horizontal(|ui| {
                    let name = ui.label(label).id;
                    ui.add(egui::DragValue::new(&mut v).speed(0.01).max_decimals(4)).labelled_by(name).changed()
                })
                .inner;
            changed.then_some(UniformValue::Float(v))
        }
        (_, UniformValue::Int(v)) => {
            let mut v = *v;
            let changed = ui
                .horizontal(|ui| {
                    let name = ui.label(label).id;
                    ui.add(egui::DragValue::new(&mut v)).labelled_by(name).changed()
                })
                .inner;
            changed.then_some(UniformValue::Int(v))
        }
    }
}
