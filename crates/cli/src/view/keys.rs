//! The viewer's key bindings: one table, [`BINDINGS`], from which both the
//! key handling ([`pressed`]) and the help overlay ([`help_window`]) are
//! made, so a key and its help cannot drift apart. The panel's buttons take
//! their shortcut hints from it too ([`shortcut`]). The mouse's gestures are
//! handled with the image; [`MOUSE`] lists them for the overlay.
//!
//! Only the command modifier (Ctrl; ⌘ on a Mac) is told apart: a binding
//! with it fires only while it is held, and a plain binding fires whatever
//! is held, except when its key has a command binding and command is held
//! (`S` cycles the specular formula, `Ctrl+S` saves and only saves).
//!
//! The actions run in the table's order, which is also the overlay's.

use eframe::egui;
use egui::{Key, Modifiers};
use shadelab_scene::Shading;

/// What a key does; the viewer carries it out.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Action {
    /// Reset the mouse's view (keeping the projection switch).
    ResetView,
    /// Shade every built-in program this way (`None`: as the scene says).
    Shading(Option<Shading>),
    /// Cycle the specular formula: half-angle, reflection, the scene's.
    CycleSpecular,
    /// Spot edges hard (OpenGL's cutoff) or as the scene says.
    ToggleHardSpots,
    /// Wireframe on or off.
    ToggleWireframe,
    /// Perspective or orthographic.
    ToggleProjection,
    /// Compare mode on or off.
    ToggleCompare,
    /// The difference heat map on or off (in compare mode).
    ToggleDifference,
    /// Save the values into the GLIB file.
    Save,
    /// Write the shown image(s) as PNG.
    Screenshot,
    /// The help overlay on or off.
    ToggleHelp,
}

/// The keys of a binding and what each does.
pub enum Keys {
    /// Any of these keys does the action (listed `H / F1`).
    Any(&'static [Key], Action),
    /// Each key does its own action (listed `0 1 2`).
    Each(&'static [(Key, Action)]),
}

/// One row of the table: keys, the modifiers they need, and their help.
pub struct Binding {
    /// The keys and their actions.
    pub keys: Keys,
    /// [`Modifiers::NONE`] or [`Modifiers::COMMAND`].
    pub modifiers: Modifiers,
    /// What the keys do, for the overlay.
    pub help: &'static str,
}

/// Every key binding, in the order the overlay lists them and they run.
pub const BINDINGS: &[Binding] = &[
    plain(Keys::Any(&[Key::R], Action::ResetView), "reset the view"),
    plain(
        Keys::Each(&[
            (Key::Num0, Action::Shading(None)),
            (Key::Num1, Action::Shading(Some(Shading::Flat))),
            (Key::Num2, Action::Shading(Some(Shading::Smooth))),
            (Key::Num3, Action::Shading(Some(Shading::Phong))),
            (Key::Num4, Action::Shading(Some(Shading::Anisotropic))),
            (Key::Num5, Action::Shading(Some(Shading::Exact))),
        ]),
        "shading: scene's, flat, smooth, Phong, anisotropic, exact",
    ),
    plain(Keys::Any(&[Key::S], Action::CycleSpecular), "specular: half-angle, reflection, scene's"),
    plain(Keys::Any(&[Key::E], Action::ToggleHardSpots), "spot edges hard (OpenGL's cutoff) or as the scene says"),
    plain(Keys::Any(&[Key::W], Action::ToggleWireframe), "wireframe"),
    plain(Keys::Any(&[Key::P], Action::ToggleProjection), "perspective / orthographic"),
    plain(Keys::Any(&[Key::C], Action::ToggleCompare), "compare mode: two halves, each with its own look"),
    plain(Keys::Any(&[Key::D], Action::ToggleDifference), "difference heat map in compare mode"),
    Binding {
        keys: Keys::Any(&[Key::S], Action::Save),
        modifiers: Modifiers::COMMAND,
        help: "save the values into the GLIB file",
    },
    plain(Keys::Any(&[Key::F12], Action::Screenshot), "screenshot"),
    plain(Keys::Any(&[Key::H, Key::F1], Action::ToggleHelp), "this help"),
];

/// The mouse's gestures, for the overlay: (gesture, what it does).
pub const MOUSE: &[(&str, &str)] = &[
    ("drag", "rotate about the look-at point"),
    ("shift-drag / right-drag", "pan"),
    ("scroll", "zoom"),
    ("click", "explain the pixel: the lighting term by term"),
];

const fn plain(keys: Keys, help: &'static str) -> Binding {
    Binding { keys, modifiers: Modifiers::NONE, help }
}

impl Keys {
    /// Whether `key` is one of these.
    fn contains(&self, key: Key) -> bool {
        match self {
            Keys::Any(keys, _) => keys.contains(&key),
            Keys::Each(pairs) => pairs.iter().any(|(k, _)| *k == key),
        }
    }
}

impl Binding {
    /// Whether `key` fires this binding, with `command` held or not.
    fn fires(&self, key: Key, command: bool) -> bool {
        if self.modifiers.command {
            return command;
        }
        let taken = || BINDINGS.iter().any(|b| b.modifiers.command && b.keys.contains(key));
        !command || !taken()
    }

    /// The actions of the keys `is_pressed` says are down, with `command`
    /// held or not.
    fn actions(&self, command: bool, is_pressed: impl Fn(Key) -> bool) -> Vec<Action> {
        let fired = |key: Key| is_pressed(key) && self.fires(key, command);
        match &self.keys {
            Keys::Any(keys, action) => keys.iter().any(|k| fired(*k)).then_some(*action).into_iter().collect(),
            Keys::Each(pairs) => pairs.iter().filter(|(k, _)| fired(*k)).map(|(_, a)| *a).collect(),
        }
    }

    /// The keys as the overlay lists them: `Ctrl+S`, `H / F1`, `0 1 2`.
    pub fn label(&self) -> String {
        let (keys, separator): (Vec<Key>, _) = match &self.keys {
            Keys::Any(keys, _) => (keys.to_vec(), " / "),
            Keys::Each(pairs) => (pairs.iter().map(|(k, _)| *k).collect(), " "),
        };
        keys.into_iter().map(|k| self.key_label(k)).collect::<Vec<_>>().join(separator)
    }

    /// One key with this binding's modifier: `Ctrl+S`, `F12`.
    fn key_label(&self, key: Key) -> String {
        let prefix = if self.modifiers.command { "Ctrl+" } else { "" };
        format!("{prefix}{}", key.name())
    }
}

/// The actions of the keys pressed this frame, in the table's order.
pub fn pressed(ctx: &egui::Context) -> Vec<Action> {
    ctx.input(|input| {
        let command = input.modifiers.command;
        BINDINGS.iter().flat_map(|b| b.actions(command, |key| input.key_pressed(key))).collect()
    })
}

/// The key (or keys) that do `action`, for a button's hover text.
pub fn shortcut(action: Action) -> String {
    for binding in BINDINGS {
        match &binding.keys {
            Keys::Any(_, a) if *a == action => return binding.label(),
            Keys::Each(pairs) => {
                if let Some((key, _)) = pairs.iter().find(|(_, a)| *a == action) {
                    return binding.key_label(*key);
                }
            }
            Keys::Any(..) => {}
        }
    }
    String::new()
}

/// The help overlay: the mouse's gestures, then every key binding. Returns
/// whether it is still open (its close button not clicked).
pub fn help_window(ctx: &egui::Context) -> bool {
    let mut open = true;
    egui::Window::new("keys and mouse").open(&mut open).show(ctx, |ui| {
        egui::Grid::new("help").striped(true).show(ui, |ui| {
            let keys = BINDINGS.iter().map(|b| (b.label(), b.help));
            for (keys, what) in MOUSE.iter().map(|(k, w)| (k.to_string(), *w)).chain(keys) {
                ui.monospace(keys);
                ui.label(what);
                ui.end_row();
            }
        });
    });
    open
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every (key, modifiers) pair does one thing.
    #[test]
    fn no_key_is_bound_twice() {
        let mut seen = Vec::new();
        for binding in BINDINGS {
            let keys: Vec<Key> = match &binding.keys {
                Keys::Any(keys, _) => keys.to_vec(),
                Keys::Each(pairs) => pairs.iter().map(|(k, _)| *k).collect(),
            };
            for key in keys {
                let entry = (key, binding.modifiers.command);
                assert!(!seen.contains(&entry), "{key:?} is bound twice");
                seen.push(entry);
            }
        }
    }

    #[test]
    fn the_overlay_lists_the_keys_as_typed() {
        let labels: Vec<String> = BINDINGS.iter().map(Binding::label).collect();
        assert_eq!(
            labels,
            ["R", "0 1 2 3 4 5", "S", "E", "W", "P", "C", "D", "Ctrl+S", "F12", "H / F1"].map(String::from)
        );
        assert_eq!(shortcut(Action::Save), "Ctrl+S");
        assert_eq!(shortcut(Action::Shading(Some(Shading::Phong))), "3");
    }

    #[test]
    fn ctrl_s_saves_and_s_alone_cycles_the_specular() {
        let s = |command| BINDINGS.iter().flat_map(|b| b.actions(command, |k| k == Key::S)).collect::<Vec<_>>();
        assert_eq!(s(false), [Action::CycleSpecular]);
        assert_eq!(s(true), [Action::Save]);
        let e = BINDINGS.iter().flat_map(|b| b.actions(true, |k| k == Key::E)).collect::<Vec<_>>();
        assert_eq!(e, [Action::ToggleHardSpots], "Ctrl+E is E");
        let help = BINDINGS.iter().flat_map(|b| b.actions(false, |k| k == Key::H || k == Key::F1));
        assert_eq!(help.count(), 1, "H and F1 together toggle the help once");
    }
}
