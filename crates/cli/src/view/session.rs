//! The viewer's document: a GLIB file, the values the user changed, the last
//! scene that loaded, and writing the values back into the file.
//!
//! Nothing here knows about windows. A change of value re-lowers the scene
//! from the text already read (no disk access); a reload reads the file again
//! and, when it no longer parses, keeps the last good scene and reports the
//! error. Saving rewrites only the bytes of the changed values — each
//! parameter records the span of its value in the file — and keeps every
//! other byte, comments and layout included; the file is replaced atomically.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use shadelab_scene::{OverrideValue, Overrides, Parameter, ProgramSource, Scene, Source, UniformValue};

/// An open GLIB file.
pub struct Session {
    path: PathBuf,
    /// The bytes of the last good load (spans index these).
    bytes: Vec<u8>,
    source: Source,
    /// The scene as last lowered successfully, with `values` applied.
    pub scene: Scene,
    /// The values the user set, by parameter name.
    values: BTreeMap<String, OverrideValue>,
    /// The error of the last reload, rendered with file, line and caret;
    /// `None` when the file loaded.
    pub error: Option<String>,
    /// Increases whenever `scene` changes.
    pub revision: u64,
    /// Increases whenever the files were read again (the user's shaders may
    /// have changed even when the scene did not).
    pub loads: u64,
}

impl Session {
    /// Opens `path`; an error here (the file cannot be read or parsed at all
    /// the first time) is reported to the user before any window opens.
    pub fn open(path: &Path, set: &[String]) -> Result<Session> {
        let bytes = std::fs::read(path).with_context(|| format!("cannot read {}", path.display()))?;
        let (source, _) = Source::from_bytes(path, &bytes);
        let overrides = Overrides::parse(set)?;
        let scene = Scene::from_source(&source, &overrides)?;
        let values = overrides.iter().map(|o| (o.name.clone(), o.value.clone())).collect();
        Ok(Session { path: path.to_path_buf(), bytes, source, scene, values, error: None, revision: 0, loads: 0 })
    }

    /// The file.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// The scene's parameters, in file order.
    pub fn parameters(&self) -> &[Parameter] {
        &self.scene.parameters
    }

    /// Sets a parameter and re-lowers the scene; a value the scene refuses
    /// leaves everything as it was and returns the message.
    pub fn set(&mut self, name: &str, value: OverrideValue) -> Result<(), String> {
        let previous = self.values.insert(name.to_string(), value);
        match self.lower(&self.source) {
            Ok(scene) => {
                self.scene = scene;
                self.revision += 1;
                Ok(())
            }
            Err(message) => {
                match previous {
                    Some(v) => self.values.insert(name.to_string(), v),
                    None => self.values.remove(name),
                };
                Err(message)
            }
        }
    }

    /// Forgets every value set, back to the file's.
    pub fn reset_values(&mut self) {
        self.values.clear();
        if let Ok(scene) = self.lower(&self.source) {
            self.scene = scene;
            self.revision += 1;
        }
    }

    /// Whether any value differs from the file's.
    pub fn is_modified(&self) -> bool {
        self.scene.parameters.iter().any(|p| p.value != p.written)
    }

    /// Lowers `source` with the values set. Meshes equal to the current
    /// scene's are shared with it, so a renderer that keeps meshes on the GPU
    /// sees the same mesh and uploads nothing when only values changed.
    fn lower(&self, source: &Source) -> Result<Scene, String> {
        let mut overrides = Overrides::new();
        for (name, value) in &self.values {
            overrides.set(name.clone(), value.clone());
        }
        let mut scene = Scene::from_source(source, &overrides).map_err(|e| e.render())?;
        for (new, old) in scene.objects.iter_mut().zip(&self.scene.objects) {
            if !std::sync::Arc::ptr_eq(&new.mesh, &old.mesh) && *new.mesh == *old.mesh {
                new.mesh = old.mesh.clone();
            }
        }
        Ok(scene)
    }

    /// Reads the file again. Values the user set are kept where their
    /// parameter still exists; a file that fails to load keeps the last good
    /// scene and sets [`Session::error`].
    pub fn reload(&mut self) {
        self.loads += 1;
        self.revision += 1;
        let bytes = match std::fs::read(&self.path) {
            Ok(bytes) => bytes,
            Err(e) => {
                self.error = Some(format!("cannot read {}: {e}", self.path.display()));
                return;
            }
        };
        let (source, _) = Source::from_bytes(&self.path, &bytes);
        let fresh = match Scene::from_source(&source, &Overrides::new()) {
            Ok(scene) => scene,
            Err(e) => {
                self.error = Some(e.render());
                return;
            }
        };
        self.values.retain(|name, _| fresh.parameter(name).is_some());
        match self.lower(&source) {
            Ok(scene) => {
                self.scene = scene;
                self.bytes = bytes;
                self.source = source;
                self.error = None;
            }
            Err(message) => self.error = Some(message),
        }
    }

    /// Whether one of the user's shaders reads glman's `Timer` (the viewer
    /// then animates it).
    pub fn uses_timer(&self) -> bool {
        self.shader_files().iter().any(|file| {
            std::fs::read_to_string(file).is_ok_and(|text| {
                text.split(|c: char| !(c.is_alphanumeric() || c == '_'))
                    .any(|word| word == shadelab_scene::TIMER_UNIFORM)
            })
        })
    }

    /// The user's shader files the scene's programs link.
    fn shader_files(&self) -> Vec<PathBuf> {
        let mut files = Vec::new();
        for program in &self.scene.programs {
            if let ProgramSource::Glsl { vertex, fragment, geometry, tessellation } = &program.source {
                files.extend([vertex.clone(), fragment.clone()]);
                files.extend(geometry.iter().map(|g| g.path.clone()));
                files.extend(tessellation.iter().flat_map(|t| [t.control.clone(), t.evaluation.clone()]));
            }
        }
        files
    }

    /// The files whose change should reload the scene: the GLIB file, the
    /// user's shaders and the texture images it loads.
    pub fn watched_files(&self) -> Vec<PathBuf> {
        let mut files = vec![self.path.clone()];
        files.extend(self.shader_files());
        files.extend(self.scene.textures.iter().filter_map(|t| t.path.clone()));
        files.sort();
        files.dedup();
        files
    }

    /// Writes the changed values into the file, every other byte kept, and
    /// returns how many values were written. Atomic (a temporary file in
    /// the same folder, then a rename), and the file keeps its mode.
    pub fn save(&mut self) -> Result<usize> {
        let (bytes, count) = self.saved_bytes();
        if count == 0 {
            return Ok(0);
        }
        shadelab_files::write_atomic(&self.path, &bytes)?;
        let (source, _) = Source::from_bytes(&self.path, &bytes);
        self.values.clear();
        self.scene = Scene::from_source(&source, &Overrides::new()).map_err(|e| anyhow::anyhow!(e.render()))?;
        self.bytes = bytes;
        self.source = source;
        self.revision += 1;
        Ok(count)
    }

    /// The file's bytes with the changed values written in, and how many.
    pub fn saved_bytes(&self) -> (Vec<u8>, usize) {
        let mut edits: Vec<(usize, usize, String)> = self
            .scene
            .parameters
            .iter()
            .filter(|p| p.value != p.written)
            .map(|p| (p.span.start, p.span.end, format_value(&p.value, self.source.slice(p.span))))
            .collect();
        edits.sort_by_key(|e| std::cmp::Reverse(e.0));
        edits.dedup_by_key(|e| e.0);
        let mut bytes = self.bytes.clone();
        for (start, end, text) in &edits {
            bytes.splice(start..end, text.bytes());
        }
        (bytes, edits.len())
    }
}

/// A number as GLIB writes a float: always with a `.` (an integer-looking
/// number would turn a float slider into an int one), at most 4 decimals.
fn float(v: f32) -> String {
    let mut text = format!("{v:.4}");
    while text.ends_with('0') {
        text.pop();
    }
    if text == "-0." {
        text = "0.".into();
    }
    text
}

/// `value` in GLIB syntax, in the shape `old` (the text it replaces) has:
/// a colour keeps its number of components, an array its brackets.
pub fn format_value(value: &UniformValue, old: &str) -> String {
    let numbers = |v: &[f32]| v.iter().map(|&x| float(x)).collect::<Vec<_>>().join(" ");
    match value {
        UniformValue::Float(v) => float(*v),
        UniformValue::Int(v) => v.to_string(),
        UniformValue::Bool(v) => v.to_string(),
        UniformValue::Color(c) => {
            let written = old.split(|ch: char| ch.is_whitespace() || ch == '{' || ch == '}').filter(|s| !s.is_empty());
            let n = written.count().clamp(3, 4);
            format!("{{{}}}", numbers(&c.to_array()[..n]))
        }
        UniformValue::Array(a) => format!("[{}]", numbers(a)),
    }
}

/// The override that sets `value`.
pub fn override_value(value: &UniformValue) -> OverrideValue {
    match value {
        UniformValue::Float(v) => OverrideValue::Number(*v),
        UniformValue::Int(v) => OverrideValue::Number(*v as f32),
        UniformValue::Bool(v) => OverrideValue::Bool(*v),
        UniformValue::Color(c) => OverrideValue::Numbers(c.to_array().to_vec()),
        UniformValue::Array(a) => OverrideValue::Numbers(a.clone()),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn floats_keep_their_point() {
        assert_eq!(float(40.0), "40.");
        assert_eq!(float(0.35000002), "0.35");
        assert_eq!(float(-0.0), "0.");
        assert_eq!(float(-1.25), "-1.25");
        assert_eq!(
            format_value(&UniformValue::Color(glam::Vec4::new(1.0, 0.5, 0.0, 1.0)), "{1. 1. 1.}"),
            "{1. 0.5 0.}"
        );
        assert_eq!(format_value(&UniformValue::Array(vec![1.0, 2.5]), "[0 0]"), "[1. 2.5]");
        assert_eq!(format_value(&UniformValue::Int(7), "3"), "7");
    }

    fn scene_file(name: &str, text: &str) -> PathBuf {
        let dir = std::env::temp_dir().join(format!("shadelab-view-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let path = dir.join("scene.glib");
        std::fs::write(&path, text).unwrap();
        path
    }

    const SCENE: &str = "##OpenGL GLIB\r\n# a comment   with  spaces\r\nBuiltin phong\r\n\
        Program P  uKa <0. .2 1.>   uKd <0. .7 1.>  uSpecularColor {1. 1. 1.}\r\nSphere 1 24 12  // trailing\r\n";

    #[test]
    fn the_scene_its_shaders_and_its_textures_are_watched() {
        let path =
            scene_file("watch", "##OpenGL GLIB\nTexture2D 5 wood.png\nVertex s\nFragment s\nProgram S\nSphere\n");
        let dir = path.parent().unwrap().to_path_buf();
        let png = image::RgbaImage::from_pixel(1, 1, image::Rgba([1, 2, 3, 255]));
        png.save(dir.join("wood.png")).unwrap();
        for stage in ["s.vert", "s.frag"] {
            std::fs::write(dir.join(stage), "#version 330 compatibility\nuniform float Timer;\nvoid main() {}\n")
                .unwrap();
        }
        let session = Session::open(&path, &[]).unwrap();
        let watched: Vec<String> =
            session.watched_files().iter().map(|p| p.file_name().unwrap().to_string_lossy().into_owned()).collect();
        assert_eq!(watched, ["s.frag", "s.vert", "scene.glib", "wood.png"]);
        assert!(session.uses_timer());
    }

    #[test]
    fn save_writes_back_only_the_changed_values() {
        let path = scene_file("save", SCENE);
        let mut session = Session::open(&path, &[]).unwrap();
        assert!(!session.is_modified());
        session.set("uKd", OverrideValue::Number(0.45)).unwrap();
        session.set("uSpecularColor", OverrideValue::Numbers(vec![1.0, 0.5, 0.25])).unwrap();
        assert!(session.is_modified());
        assert_eq!(session.save().unwrap(), 2);
        let saved = std::fs::read_to_string(&path).unwrap();
        let expected = SCENE.replace("<0. .7 1.>", "<0. 0.45 1.>").replace("{1. 1. 1.}", "{1. 0.5 0.25}");
        assert_eq!(saved, expected);
        assert!(!session.is_modified());
        // Nothing changed: nothing written, the file untouched.
        assert_eq!(session.save().unwrap(), 0);
        assert_eq!(std::fs::read_to_string(&path).unwrap(), expected);
    }

    #[test]
    fn a_broken_edit_keeps_the_last_good_scene_and_values() {
        let path = scene_file("reload", SCENE);
        let mut session = Session::open(&path, &[]).unwrap();
        session.set("uKa", OverrideValue::Number(0.5)).unwrap();
        std::fs::write(&path, SCENE.replace("Sphere 1 24 12", "Sphear 1 24 12")).unwrap();
        session.reload();
        let error = session.error.clone().expect("the broken file is reported");
        assert!(error.contains("Sphear") && error.contains(":5:"), "{error}");
        assert_eq!(session.scene.objects.len(), 1, "the last good scene stays");
        assert_eq!(session.scene.parameter("uKa").unwrap().value, UniformValue::Float(0.5));
        // Fixed again, with a new slider: the value set survives.
        std::fs::write(&path, SCENE.replace("Sphere 1 24 12", "Sphere 1 24 12\r\nTranslate <0 1 2> 0 0")).unwrap();
        session.reload();
        assert!(session.error.is_none());
        assert_eq!(session.scene.parameter("uKa").unwrap().value, UniformValue::Float(0.5));
        assert!(session.scene.parameter("translate1.tx").is_some());
    }

    #[test]
    fn a_refused_value_changes_nothing() {
        let path = scene_file("refuse", SCENE);
        let mut session = Session::open(&path, &[]).unwrap();
        let error = session.set("uKa", OverrideValue::Bool(true)).unwrap_err();
        assert!(!error.is_empty());
        assert_eq!(session.scene.parameter("uKa").unwrap().value, UniformValue::Float(0.2));
        assert_eq!(session.revision, 0);
    }
}
