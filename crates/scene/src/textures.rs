//! Lowering glman's texture and built-in commands: `Texture2D`,
//! `Texture3D`, `CubeMap`, `Timer`, `Noise2D`, `Noise3D`, and the
//! `--set Timer=…` value.
//!
//! Texture files are read while lowering (relative paths against the GLIB
//! file's folder, as every file name), so a missing, unreadable, truncated
//! or oversized file is an error at its line like any other, before a
//! renderer starts.
//!
//! - `Texture2D unit file` and each `CubeMap` face: glman reads uncompressed
//!   BMP (24- and 32-bit); shadelab reads BMP, PNG and JPEG through the
//!   `image` crate, choosing by content (then by extension). The texels are
//!   kept RGBA8, rows from the image's top; a renderer uploads them bottom
//!   row first, as glman hands a BMP's rows (stored bottom-up) to
//!   `glTexImage2D`, so texture coordinate t = 0 is the image's bottom edge.
//! - `Texture2D unit w h`: an empty texture (glman's render target).
//! - `Texture3D unit file`: glman's raw format ([`read_raw3d`]).
//!
//! Units: OpenGL 3.x guarantees 16 texture image units
//! (`GL_MAX_TEXTURE_IMAGE_UNITS` ≥ 16), so units 0–15; units 2 and 3 are
//! glman's noise textures (Graphics Shaders, p. 106); a user's texture
//! there takes the noise's place for samplers of its own kind (with a
//! message).
//!
//! Bindings are OpenGL's: a unit holds one texture per target (1D, 2D, 3D,
//! cube map), and a texture command binds its texture where it stands, for
//! the shapes after it. A second `Texture2D` on a unit replaces the unit's
//! 2D texture for the shapes that follow and leaves its cube map alone, so
//! the course's skybox idiom (`Texture2D 6 posx.bmp` before one wall,
//! `Texture2D 6 negx.bmp` before the next) gives each wall its image. Each
//! [`crate::Object`] keeps the bindings it was drawn with.

use std::path::Path;
use std::sync::Arc;

use crate::ast::{Command, Op, Value};
use crate::diag::ErrorKind;
use crate::lex::parse_number;
use crate::lower::Lowerer;
use crate::noise::{MAX_NOISE2_SIZE, MAX_NOISE3_SIZE, NOISE2_UNIT, NOISE3_UNIT};
use crate::overrides::OverrideValue;
use crate::scene::{ProgramSource, TIMER_UNIFORM, Texture, TextureKind, UniformValue};
use crate::source::Span;
use shadelab_files::FileSource;

/// Texture units a file may bind: 0 to this (OpenGL's guaranteed 16).
pub const MAX_TEXTURE_UNIT: u32 = 15;
/// The uniform that gives a built-in program its 2D texture's unit (the
/// course's name for a sampler uniform).
pub const TEXTURE_UNIFORM: &str = "uTexUnit";
/// The largest texture side (wgpu's default `max_texture_dimension_2d`).
pub const MAX_TEXTURE_SIZE: u32 = 8192;

/// A raw argument: its text (quotes removed) and span.
fn raw_arg(cmd: &Command, i: usize) -> Option<(String, Span)> {
    match cmd.arg(i)? {
        Value::Word(w) => {
            let text = w.text.as_str();
            let unquoted = text.strip_prefix('"').and_then(|t| t.strip_suffix('"')).unwrap_or(text);
            Some((unquoted.to_string(), w.span))
        }
        other => Some((String::new(), other.span())),
    }
}

/// What a kind of texture is called in messages: "1D", "2D", "3D", "cube map".
fn kind_name(kind: TextureKind) -> &'static str {
    match kind {
        TextureKind::D1 => "1D",
        TextureKind::D2 => "2D",
        TextureKind::D3 => "3D",
        TextureKind::Cube => "cube map",
    }
}

/// glman's 2D `.tex` format: int32 width, int32 height, then the RGBA
/// texels (bytes or float32, by the file's size), s fastest, row 0 at
/// t = 0 — returned top row first, as [`read_image`] returns an image.
fn read_tex(files: &dyn FileSource, path: &Path) -> Result<(u32, u32, RawTexels), String> {
    let bytes = files.read(path).map_err(|e| e.to_string())?;
    let ([width, height], texels) = read_raw::<2>(&bytes)?;
    let row = width as usize * 4;
    let top_first = |t: &[u8]| t.chunks_exact(row).rev().flatten().copied().collect();
    let floats = texels.floats.map(|f| f.chunks_exact(row).rev().flatten().copied().collect());
    Ok((width, height, RawTexels { rgba: top_first(&texels.rgba), floats }))
}

/// A raw texture's texels: RGBA bytes, and when the file holds floats, the
/// floats as they are (unclamped: course data sets hold temperatures and
/// signed vectors) beside the bytes they clamp to.
#[derive(Debug, Clone, PartialEq)]
pub struct RawTexels {
    /// RGBA8, x fastest.
    pub rgba: Vec<u8>,
    /// The file's RGBA float32 values, laid out as `rgba`.
    pub floats: Option<Vec<f32>>,
}

/// Reads an image file as RGBA8, or says why not.
fn read_image(files: &dyn FileSource, path: &Path) -> Result<(u32, u32, Vec<u8>), String> {
    let extension = path.extension().and_then(|e| e.to_str());
    decode_image(&files.read(path).map_err(|e| e.to_string())?, extension)
}

/// Decodes a BMP, PNG or JPEG file's bytes as RGBA8, or says why not: the
/// format is told from the bytes, else from the file's `extension` (whose
/// decoder then says what is wrong). The size is checked against
/// [`MAX_TEXTURE_SIZE`] before any texel is decoded.
pub fn decode_image(bytes: &[u8], extension: Option<&str>) -> Result<(u32, u32, Vec<u8>), String> {
    let named = extension.and_then(image::ImageFormat::from_extension);
    let open = || {
        let mut reader =
            image::ImageReader::new(std::io::Cursor::new(bytes)).with_guessed_format().map_err(|e| e.to_string())?;
        if let (None, Some(format)) = (reader.format(), named) {
            reader.set_format(format);
        }
        Ok::<_, String>(reader)
    };
    let reader = open()?;
    if reader.format().is_none() {
        return Err("not a BMP, PNG or JPEG image".to_string());
    }
    let (width, height) = reader.into_dimensions().map_err(|e| e.to_string())?;
    if width == 0 || height == 0 {
        return Err(format!("the image is {width}×{height} texels"));
    }
    if width > MAX_TEXTURE_SIZE || height > MAX_TEXTURE_SIZE {
        return Err(format!("the image is {width}×{height} texels; textures are at most {MAX_TEXTURE_SIZE} on a side"));
    }
    let image = open()?.decode().map_err(|e| match e {
        // The decoders' words for a file cut short.
        image::ImageError::IoError(io) if io.kind() == std::io::ErrorKind::UnexpectedEof => {
            format!("the {width}×{height} image's texels end early: the file is cut short (truncated?)")
        }
        e => e.to_string(),
    })?;
    let rgba = image.to_rgba8();
    Ok((rgba.width(), rgba.height(), rgba.into_raw()))
}

/// The largest raw 3D texture, in texels (256³: 64 MiB of RGBA8).
pub const MAX_TEXTURE3D_TEXELS: u64 = 256 * 256 * 256;

/// glman's raw texture file (Graphics Shaders, p. 106): `N` 32-bit
/// little-endian integers, the sizes (s; or s, t and p for 3D), then the
/// texels, s fastest, then t, then p, four components each: bytes (0–255),
/// or 32-bit floats — told apart by the file's length, which must
/// be exactly one of the two. Returns the sizes and the texels: floats are
/// kept as they are, and clamped to [0, 1] for the bytes.
pub fn read_raw<const N: usize>(bytes: &[u8]) -> Result<([u32; N], RawTexels), String> {
    let header: Vec<i32> =
        bytes.chunks_exact(4).take(N).map(|c| i32::from_le_bytes([c[0], c[1], c[2], c[3]])).collect();
    let what = match N {
        1 => "a raw 1D texture starts with its 32-bit size",
        2 => "a raw 2D texture (.tex) starts with two 32-bit sizes",
        _ => "a raw 3D texture starts with three 32-bit sizes",
    };
    if header.len() < N {
        return Err(format!("{what}; the file has {} bytes", bytes.len()));
    }
    let shown = header.iter().map(i32::to_string).collect::<Vec<_>>().join("×");
    if header.iter().any(|&n| n < 1) {
        let (which, are) = if N == 1 { ("size", "is not") } else { ("sizes", "are not all") };
        return Err(format!("the {which} {shown} in the header {are} at least 1"));
    }
    let sizes: [u32; N] = std::array::from_fn(|i| header[i] as u32);
    let (limit, side) = match N {
        1 => (u64::from(MAX_TEXTURE_SIZE), MAX_TEXTURE_SIZE),
        2 => (u64::from(MAX_TEXTURE_SIZE) * u64::from(MAX_TEXTURE_SIZE), MAX_TEXTURE_SIZE),
        _ => (MAX_TEXTURE3D_TEXELS, 2048),
    };
    // Sides first: three sides of up to 2³¹ would overflow the product.
    let texels: u64 =
        if sizes.iter().all(|&n| n <= side) { sizes.iter().map(|&n| u64::from(n)).product() } else { u64::MAX };
    if texels > limit {
        return Err(format!("{shown} texels is over the limit of {limit} texels ({side} a side)"));
    }
    let data = &bytes[4 * N..];
    let as_bytes = texels * 4;
    if data.len() as u64 == as_bytes {
        Ok((sizes, RawTexels { rgba: data.to_vec(), floats: None }))
    } else if data.len() as u64 == as_bytes * 4 {
        let floats: Vec<f32> = data
            .chunks_exact(4)
            .map(|c| f32::from_le_bytes([c[0], c[1], c[2], c[3]]))
            .map(|v| if v.is_finite() { v } else { 0.0 })
            .collect();
        let rgba = floats.iter().map(|v| (v.clamp(0.0, 1.0) * 255.0).round() as u8).collect();
        Ok((sizes, RawTexels { rgba, floats: Some(floats) }))
    } else {
        Err(format!(
            "a {shown} texture needs {as_bytes} bytes of texels (RGBA bytes) or {} (RGBA floats) after the \
             {}-byte header; the file has {} (truncated?)",
            as_bytes * 4,
            4 * N,
            data.len()
        ))
    }
}

/// [`read_raw`] for glman's raw 3D texture.
pub fn read_raw3d(bytes: &[u8]) -> Result<([u32; 3], RawTexels), String> {
    read_raw::<3>(bytes)
}

impl Lowerer<'_> {
    /// A whole number in `min..=max` from a raw argument, or an error at it.
    fn raw_count(&mut self, what: &str, text: &str, span: Span, min: u32, max: u32) -> Option<u32> {
        match parse_number(text) {
            Some((v, _)) => self.check_count(what, v, span, min, max),
            None => {
                self.params
                    .fail(span, ErrorKind::Expected { expected: format!("a number ({what})"), found: text.into() });
                None
            }
        }
    }

    fn missing(&mut self, cmd: &Command, argument: &str, usage: &str) {
        self.params.fail(
            cmd.name.span,
            ErrorKind::MissingArgument {
                command: cmd.name.text.clone(),
                argument: argument.to_string(),
                usage: usage.to_string(),
            },
        );
    }

    /// The unit of a texture command (argument 0), or `None` after an error.
    fn texture_unit(&mut self, text: &str, span: Span) -> Option<u32> {
        let unit = self.raw_count("texture unit", text, span, 0, MAX_TEXTURE_UNIT)?;
        if unit == NOISE2_UNIT || unit == NOISE3_UNIT {
            // OpenGL binds a texture per unit and target: the user's replaces
            // glman's noise only for samplers of its own kind.
            let (noise, kind) = if unit == NOISE2_UNIT { ("Noise2", "sampler2D") } else { ("Noise3", "sampler3D") };
            let line = self.line(span);
            self.scene.messages.push(format!(
                "line {line}: texture unit {unit} holds glman's {noise}; this texture takes its place for \
                 samplers of its own kind (a {kind} of another kind still reads {noise})"
            ));
        }
        Some(unit)
    }

    /// The texture of `kind` the next shape finds on `unit`, and its index
    /// in `scene.textures`.
    pub(crate) fn bound_now(&self, unit: u32, kind: TextureKind) -> Option<(usize, &Texture)> {
        self.scene.bound_in(&self.bindings, unit, kind)
    }

    /// Binds `texture` to its unit for the shapes after it, in place of the
    /// unit's texture of its kind (OpenGL's `glBindTexture`: one binding per
    /// unit and target; the shapes before keep theirs), with a message when
    /// no shape used the one it replaces.
    fn bind_texture(&mut self, texture: Texture) {
        let texture = Texture { clamp: self.clamp_textures, ..texture };
        let (line, unit, kind) = (texture.line, texture.unit, texture.kind);
        if let Some((old, replaced)) = self.bound_now(unit, kind)
            && !self.scene.objects.iter().any(|o| o.textures.contains(&old))
        {
            let message = format!(
                "line {line}: texture unit {unit} is loaded again before any shape was drawn with line {}'s {} \
                 texture; this one takes its place",
                replaced.line,
                kind_name(kind)
            );
            self.scene.messages.push(message);
        }
        let textures = &self.scene.textures;
        let kept = self.bindings.iter().copied().filter(|&i| (textures[i].unit, textures[i].kind) != (unit, kind));
        self.bindings = kept.chain([textures.len()]).collect();
        self.scene.textures.push(texture);
    }

    /// `Texture1D unit file` and `Texture3D unit file`: glman's raw textures
    /// (see [`read_raw`]).
    pub(crate) fn texture_raw(&mut self, cmd: &Command, kind: TextureKind) {
        let usage = if kind == TextureKind::D1 { "Texture1D unit file" } else { "Texture3D unit file" };
        let Some((unit_text, unit_span)) = raw_arg(cmd, 0) else {
            return self.missing(cmd, "`unit`", usage);
        };
        let Some((file, file_span)) = raw_arg(cmd, 1) else {
            return self.missing(cmd, "`file`", usage);
        };
        if let Some((extra, span)) = raw_arg(cmd, 2) {
            let kind =
                ErrorKind::UnexpectedArgument { command: cmd.name.text.clone(), found: extra, usage: usage.into() };
            return self.params.fail(span, kind);
        }
        let unit = self.texture_unit(&unit_text, unit_span);
        let path = self.file_path(file_span, &file);
        let read = self.scene.files.read(&path).map_err(|e| e.to_string()).and_then(|b| {
            if kind == TextureKind::D1 { read_raw::<1>(&b).map(|([s], t)| ([s, 1, 1], t)) } else { read_raw::<3>(&b) }
        });
        let ([width, height, depth], texels) = match read {
            Ok(texture) => texture,
            Err(message) => return self.params.fail(file_span, ErrorKind::Texture { path, message }),
        };
        let Some(unit) = unit else { return };
        let line = self.line(cmd.span);
        let (rgba, floats) = (Some(Arc::from(texels.rgba)), texels.floats.map(Arc::from));
        self.bind_texture(Texture {
            unit,
            kind,
            width,
            height,
            depth,
            rgba,
            floats,
            clamp: false,
            path: Some(path),
            line,
        });
    }

    /// `CubeMap unit +x -x +y -y +z -z`: six square images of one size, the
    /// faces in OpenGL's order (`GL_TEXTURE_CUBE_MAP_POSITIVE_X` …).
    pub(crate) fn cube_map(&mut self, cmd: &Command) {
        const USAGE: &str = "CubeMap unit +x -x +y -y +z -z";
        const FACES: [&str; 6] = ["+x", "-x", "+y", "-y", "+z", "-z"];
        let Some((unit_text, unit_span)) = raw_arg(cmd, 0) else {
            return self.missing(cmd, "`unit`", USAGE);
        };
        if cmd.args.len() < 7 {
            let face = FACES[cmd.args.len().saturating_sub(1).min(5)];
            return self.missing(cmd, &format!("the `{face}` face's file"), USAGE);
        }
        if let Some((extra, span)) = raw_arg(cmd, 7) {
            let kind =
                ErrorKind::UnexpectedArgument { command: cmd.name.text.clone(), found: extra, usage: USAGE.into() };
            return self.params.fail(span, kind);
        }
        let unit = self.texture_unit(&unit_text, unit_span);
        let mut size: Option<(u32, Span, &str)> = None;
        let mut rgba = Vec::new();
        let mut ok = true;
        for (i, face) in FACES.iter().enumerate() {
            let (file, span) = raw_arg(cmd, i + 1).unwrap_or_default();
            let path = self.file_path(span, &file);
            let (w, h, texels) = match read_image(&*self.scene.files, &path) {
                Ok(image) => image,
                Err(message) => {
                    self.params.fail(span, ErrorKind::Texture { path, message });
                    ok = false;
                    continue;
                }
            };
            let message = if w != h {
                Some(format!("the {face} face is {w}×{h} texels; cube map faces are square"))
            } else if let Some((n, _, first)) = size.filter(|(n, _, _)| *n != w) {
                Some(format!("the {face} face is {w}×{h} texels but the {first} face is {n}×{n}; all six must match"))
            } else {
                None
            };
            if let Some(message) = message {
                self.params.fail(span, ErrorKind::Texture { path, message });
                ok = false;
                continue;
            }
            size.get_or_insert((w, span, face));
            rgba.extend(texels);
        }
        let (Some(unit), Some((n, _, _)), true) = (unit, size, ok) else { return };
        let line = self.line(cmd.span);
        let rgba = Some(Arc::from(rgba));
        self.bind_texture(Texture {
            unit,
            kind: TextureKind::Cube,
            width: n,
            height: n,
            depth: 6,
            rgba,
            floats: None,
            clamp: false,
            path: None,
            line,
        });
    }

    /// `Texture2D unit file` or `Texture2D unit w h`.
    pub(crate) fn texture2d(&mut self, cmd: &Command) {
        const USAGE: &str = "Texture2D unit file  or  Texture2D unit w h";
        let Some((unit_text, unit_span)) = raw_arg(cmd, 0) else {
            return self.missing(cmd, "`unit`", USAGE);
        };
        if cmd.args.len() < 2 {
            return self.missing(cmd, "`file` (or `w h`)", USAGE);
        }
        if let Some((extra, span)) = raw_arg(cmd, 3) {
            let kind =
                ErrorKind::UnexpectedArgument { command: cmd.name.text.clone(), found: extra, usage: USAGE.into() };
            return self.params.fail(span, kind);
        }
        let Some(unit) = self.texture_unit(&unit_text, unit_span) else { return };
        let line = self.line(cmd.span);
        // The size, and the texels and their file (none: an empty texture).
        let (width, height, file) = if cmd.args.len() == 3 {
            let (w, w_span) = raw_arg(cmd, 1).unwrap_or_default();
            let (h, h_span) = raw_arg(cmd, 2).unwrap_or_default();
            let width = self.raw_count("texture width", &w, w_span, 1, MAX_TEXTURE_SIZE);
            let height = self.raw_count("texture height", &h, h_span, 1, MAX_TEXTURE_SIZE);
            let (Some(width), Some(height)) = (width, height) else { return };
            (width, height, None)
        } else {
            let (file, file_span) = raw_arg(cmd, 1).unwrap_or_default();
            let path = self.file_path(file_span, &file);
            let read = match file.to_ascii_lowercase().ends_with(".tex") {
                true => read_tex(&*self.scene.files, &path),
                false => {
                    read_image(&*self.scene.files, &path).map(|(w, h, rgba)| (w, h, RawTexels { rgba, floats: None }))
                }
            };
            match read {
                Ok((width, height, texels)) => (width, height, Some((texels, path))),
                Err(message) => return self.params.fail(file_span, ErrorKind::Texture { path, message }),
            }
        };
        let (rgba, floats, path) = match file {
            Some((texels, path)) => (Some(Arc::from(texels.rgba)), texels.floats.map(Arc::from), Some(path)),
            None => (None, None, None),
        };
        let texture =
            Texture { unit, kind: TextureKind::D2, width, height, depth: 1, rgba, floats, clamp: false, path, line };
        self.bind_texture(texture);
    }

    /// `Timer seconds`: the period of glman's `Timer` uniform.
    pub(crate) fn timer(&mut self, cmd: &Command) {
        let base = self.base(cmd.op);
        let Some(seconds) = self.num_arg(cmd, &base, 0) else { return };
        if seconds <= 0.0 || !seconds.is_finite() {
            let span = cmd.scalar(0).map_or(cmd.name.span, |s| s.value_span());
            let message = format!("the Timer period must be a positive number of seconds, found {seconds}");
            return self.params.fail(span, ErrorKind::Invalid(message));
        }
        self.scene.timer.period = seconds;
    }

    /// `Noise2D n` / `Noise3D n`: the size of a built-in noise texture.
    pub(crate) fn noise_size(&mut self, cmd: &Command) {
        let base = self.base(cmd.op);
        let Some(n) = self.num_arg(cmd, &base, 0) else { return };
        let span = cmd.scalar(0).map_or(cmd.name.span, |s| s.value_span());
        let (what, max) = match cmd.op {
            Op::Noise2D => ("Noise2D size", MAX_NOISE2_SIZE),
            _ => ("Noise3D size", MAX_NOISE3_SIZE),
        };
        let Some(n) = self.check_count(what, n, span, 1, max) else { return };
        match cmd.op {
            Op::Noise2D => self.scene.noise.noise2 = n,
            _ => self.scene.noise.noise3 = n,
        }
    }

    /// `--set Timer=…`: the still image's Timer value (any finite number;
    /// glman's own stays in [0, 1)).
    pub(crate) fn timer_override(&mut self) {
        let Some(o) = self.params.take_named(TIMER_UNIFORM) else { return };
        match o.value {
            OverrideValue::Number(v) if v.is_finite() => self.scene.timer.value = v,
            _ => self.params.fail_override(&o.text, "`Timer` takes a number (glman's Timer runs from 0 to 1)"),
        }
    }

    /// The unit a built-in program's `uTexUnit` names, checked: a whole
    /// number from 0 to 15 (each shape drawn with the program checks that
    /// the unit holds a 2D texture then, [`Lowerer::builtin_texture`]).
    /// Returns the value as an integer, or as given after an error.
    pub(crate) fn builtin_texture_unit(&mut self, value: &UniformValue, span: Span) -> UniformValue {
        let unit = match value.as_f32() {
            Some(v) if v.fract() == 0.0 && (0.0..=MAX_TEXTURE_UNIT as f32).contains(&v) => v as u32,
            _ => {
                let message = format!(
                    "`{TEXTURE_UNIFORM}` names a texture unit, a whole number from 0 to {MAX_TEXTURE_UNIT}, not {value}"
                );
                self.params.fail(span, ErrorKind::Invalid(message));
                return value.clone();
            }
        };
        UniformValue::Int(unit as i32)
    }

    /// The texture unit the current built-in program textures a shape
    /// with, or `None`; an error when the unit holds no 2D texture (nor
    /// glman's `Noise2`) or the shape is drawn into it.
    pub(crate) fn builtin_texture(&mut self, cmd: &Command) -> Option<u32> {
        let program = self.scene.programs.get(self.current?)?;
        if !matches!(program.source, ProgramSource::Builtin(_)) {
            return None;
        }
        let unit = match program.uniform(TEXTURE_UNIFORM)? {
            UniformValue::Int(u) => *u as u32,
            _ => return None,
        };
        let reads = self.bound_now(unit, TextureKind::D2).map(|(i, _)| i);
        if let Some(problem) = self.builtin_texture_problem(unit, reads.is_some()) {
            let message = format!(
                "this shape's program `{}` is a built-in, which textures with a 2D texture at the shape's texture \
                 coordinates, and texture unit {unit} (`{TEXTURE_UNIFORM} {unit}` on line {}) holds {problem}",
                program.name, program.line
            );
            self.params.fail(cmd.name.span, ErrorKind::Invalid(message));
            return None;
        }
        if self.target.is_some() && self.target == reads {
            let message = format!(
                "this shape is drawn into texture unit {unit} (RenderToTexture {unit}) and its program `{}` \
                 textures with that unit: a texture cannot be read while it is drawn into",
                program.name
            );
            self.params.fail(cmd.name.span, ErrorKind::Invalid(message));
            return None;
        }
        Some(unit)
    }

    /// Why a built-in program cannot texture the next shape from `unit`
    /// (`has_2d`: whether a 2D texture is bound there), or `None`.
    fn builtin_texture_problem(&self, unit: u32, has_2d: bool) -> Option<String> {
        match self.scene.bound_on_unit_in(&self.bindings, unit).next() {
            _ if has_2d || self.failed_textures.contains(&unit) => None,
            None if unit == NOISE2_UNIT => None,
            None if unit == NOISE3_UNIT => Some("glman's 3D noise texture".to_string()),
            None => Some(format!("no 2D texture: load one first with `Texture2D {unit} file`")),
            Some(t) => Some(format!("a {} texture (line {}) and no 2D one", kind_name(t.kind), t.line)),
        }
    }

    /// `RenderToTexture unit`: the shapes that follow are drawn into the
    /// empty texture on `unit` (`Texture2D unit w h`); `RenderToTexture`
    /// alone: into the window again.
    pub(crate) fn render_to_texture(&mut self, cmd: &Command) {
        const USAGE: &str = "RenderToTexture [unit]";
        let Some((text, span)) = raw_arg(cmd, 0) else {
            self.target = None;
            return;
        };
        if let Some((extra, span)) = raw_arg(cmd, 1) {
            let kind =
                ErrorKind::UnexpectedArgument { command: cmd.name.text.clone(), found: extra, usage: USAGE.into() };
            return self.params.fail(span, kind);
        }
        let Some(unit) = self.texture_unit(&text, span) else { return };
        let problem = match self.bound_now(unit, TextureKind::D2) {
            None => Err(format!(
                "texture unit {unit} has no 2D texture: create the target first with `Texture2D {unit} w h`"
            )),
            Some((_, t)) if t.rgba.is_some() => Err(format!(
                "texture unit {unit} holds {} (line {}); render into an empty texture made by `Texture2D {unit} w h`",
                t.path.as_ref().map_or("a texture".to_string(), |p| format!("the image {}", p.display())),
                t.line
            )),
            Some((index, _)) => Ok(index),
        };
        match problem {
            Err(message) => self.params.fail(span, ErrorKind::Invalid(message)),
            Ok(index) => self.target = Some(index),
        }
    }
}
