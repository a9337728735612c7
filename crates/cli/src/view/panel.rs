//! The side panel: the scene's name and notes, the buttons (save, reset,
//! screenshot, help), the chapter's comparisons one click each, each half's
//! look, and a widget for every parameter of the scene, grouped by program,
//! light and material.

use eframe::egui;
use egui::Color32;
use glam::Vec4;
use shadelab_light::{Brush, Specular};
use shadelab_scene::{Parameter, Scene, Shading, UniformValue, Widget};

use super::app::Viewer;
use super::controls::ViewControls;
use super::keys::{Action, shortcut};
use super::session::override_value;
use crate::look::Look;

impl Viewer {
    /// Draws the panel; a widget's change goes into the session.
    pub(super) fn panel(&mut self, ui: &mut egui::Ui) {
        self.heading(ui);
        self.buttons(ui);
        self.looks(ui);
        ui.separator();
        self.parameters(ui);
    }

    /// The file's name (and whether it is modified) and the notes on it.
    fn heading(&self, ui: &mut egui::Ui) {
        let name = self.session.path().file_name().map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let modified = if self.session.is_modified() { " (modified: Save writes the values back)" } else { "" };
        ui.heading(format!("{name}{modified}"));
        for note in self.notes() {
            // Warnings come labelled (`App::notes`); the rest are notes.
            let shown = if note.starts_with("warning: ") { note } else { format!("note: {note}") };
            ui.colored_label(Color32::YELLOW, shown);
        }
    }

    fn buttons(&mut self, ui: &mut egui::Ui) {
        ui.horizontal(|ui| {
            let save = format!("write the values into the GLIB file ({})", shortcut(Action::Save));
            if ui.button("Save").on_hover_text(save).clicked() {
                self.save();
            }
            if ui.button("Reset values").clicked() {
                self.session.reset_values();
            }
            if ui.button("Screenshot").on_hover_text(shortcut(Action::Screenshot)).clicked() {
                self.screenshot();
            }
            if ui.button("Help").on_hover_text(shortcut(Action::ToggleHelp)).clicked() {
                self.help = !self.help;
            }
            if ui.button("Reset view").on_hover_text(shortcut(Action::ResetView)).clicked() {
                self.view = ViewControls::default();
            }
        });
    }

    /// The presets, each half's look, the Timer and compare switches.
    fn looks(&mut self, ui: &mut egui::Ui) {
        ui.horizontal_wrapped(|ui| {
            ui.label("compare:");
            for (name, left, right) in PRESETS {
                if ui.button(*name).on_hover_text("the chapter's comparison, left | right").clicked() {
                    self.look = *left;
                    self.compare = Some(*right);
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
    }

    /// A widget per parameter, in collapsible groups; sets what changed.
    fn parameters(&mut self, ui: &mut egui::Ui) {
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

/// One half's look: its shading and specular formula, hard spot edges and wireframe.
fn look_controls(ui: &mut egui::Ui, id: &str, look: &mut Look) {
    // Each label before its widget; the row wraps rather than runs past the panel.
    ui.horizontal_wrapped(|ui| {
        ui.strong(id);
        let label = ui.label("shading");
        egui::ComboBox::from_id_salt(format!("{id}-shading"))
            .selected_text(look.shading.map_or("scene's shading", Shading::name))
            .show_ui(ui, |ui| {
                ui.selectable_value(&mut look.shading, None, "scene's shading");
                for shading in [Shading::Flat, Shading::Smooth, Shading::Phong, Shading::Anisotropic, Shading::Exact] {
                    ui.selectable_value(&mut look.shading, Some(shading), shading.name());
                }
            })
            .response
            .labelled_by(label.id);
        let label = ui.label("specular");
        egui::ComboBox::from_id_salt(format!("{id}-specular"))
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
            })
            .response
            .labelled_by(label.id);
    });
    ui.horizontal_wrapped(|ui| {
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
