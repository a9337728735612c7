//! Wavefront OBJ files in, through the `tobj` crate, with errors that name
//! the file, line and column, and never a panic.
//!
//! # Why a scan before `tobj`
//!
//! `tobj` parses and triangulates well, but its errors carry no line number,
//! it accepts some malformed input silently (an `l` polyline of three points
//! becomes a triangle, a half-parsed colour shifts every later colour), and a
//! few hostile indices overflow its arithmetic. So the text is scanned twice
//! first. The first pass checks every `v`, `vt`, `vn` and `f` line (numbers
//! finite, the right count of them, face vertices well formed, the limits in
//! [`crate::limits`]) and counts the elements; the second resolves every face
//! index against those counts (positive indices may refer forward, as `tobj`
//! allows; negative ones count back from the line) and writes a clean copy
//! holding only those four kinds of line, which is what `tobj` then reads.
//! The first error found is reported, at its line and column (a malformed
//! line anywhere is found before an index out of range, as the first pass
//! comes first). Tried and rejected: mapping `tobj`'s error back by bisecting
//! the file (slow, and it cannot point at a column); parsing without `tobj`
//! (the project uses it). Lines are tokenised lazily, so no line, however
//! long, costs memory beyond the clean copy.
//!
//! # What is read
//!
//! - `v x y z [w | r g b]`: positions (divided by w) and, when every `v` line
//!   has them, colours (alpha 1).
//! - `vt u [v [w]]`: texture coordinates (v defaults to 0; w is ignored),
//!   used only when every face vertex has one.
//! - `vn x y z`: normals, normalised, used only when every face vertex has one
//!   and none is zero; otherwise all normals are computed (see
//!   [`Mesh::compute_normals`]) with [`ObjOptions::crease_angle_degrees`].
//! - `f`: polygons of three or more vertices, split into fans. All objects and
//!   groups are merged into one mesh.
//! - Everything after a `#` is a comment; other statements (`o`, `g`, `s`,
//!   `l`, `p`, `usemtl`, `mtllib`, …) are ignored, and no material file is
//!   read. A line ending in `\` is an error (continuations are not supported).
//!
//! Tangents are computed from the texture coordinates when there are any
//! ([`Mesh::compute_tangents_from_uv`]).

use std::num::IntErrorKind;
use std::path::Path;

use glam::{Vec2, Vec3, Vec4};

use crate::error::{ElementKind, GeometryError, ObjErrorKind};
use crate::limits::{MAX_OBJ_BYTES, MAX_OBJ_ELEMENTS, MAX_OBJ_TRIANGLES};
use crate::mesh::Mesh;
use shadelab_files::FileSource;

/// How to read an OBJ file.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct ObjOptions {
    /// When normals have to be computed: `None` smooths across every edge;
    /// `Some(angle)` keeps edges whose faces meet at more than `angle` degrees
    /// sharp, splitting vertices there.
    pub crease_angle_degrees: Option<f32>,
}

/// Reads the OBJ file at `path` of `files`. The file name in error
/// messages is `path` as given. Files larger than [`MAX_OBJ_BYTES`] are
/// refused before they are read.
pub fn load_obj(files: &dyn FileSource, path: &Path, options: &ObjOptions) -> Result<Mesh, GeometryError> {
    let file = path.display().to_string();
    let io = |source| GeometryError::Io { file: file.clone(), source };
    let size = files.len(path).map_err(io)?;
    if size > MAX_OBJ_BYTES {
        return Err(too_large(&file, size));
    }
    let bytes = files.read(path).map_err(io)?;
    parse_obj_bytes(&file, &bytes, options)
}

/// Parses OBJ text given as bytes (which must be UTF-8); `name` is the file
/// name used in error messages.
pub fn parse_obj_bytes(name: &str, bytes: &[u8], options: &ObjOptions) -> Result<Mesh, GeometryError> {
    if bytes.len() as u64 > MAX_OBJ_BYTES {
        return Err(too_large(name, bytes.len() as u64));
    }
    match std::str::from_utf8(bytes) {
        Ok(text) => parse_obj(name, text, options),
        Err(e) => {
            let valid = &bytes[..e.valid_up_to()];
            let line_start = valid.iter().rposition(|&b| b == b'\n').map_or(0, |i| i + 1);
            let before = std::str::from_utf8(&valid[line_start..]).unwrap_or_default();
            Err(GeometryError::Obj {
                file: name.to_string(),
                line: valid.iter().filter(|&&b| b == b'\n').count() + 1,
                column: before.chars().count() + 1,
                kind: ObjErrorKind::InvalidUtf8,
            })
        }
    }
}

/// Parses OBJ text; `name` is the file name used in error messages.
pub fn parse_obj(name: &str, text: &str, options: &ObjOptions) -> Result<Mesh, GeometryError> {
    if text.len() as u64 > MAX_OBJ_BYTES {
        return Err(too_large(name, text.len() as u64));
    }
    let scan = Scan::run(name, text)?;
    // `..Default::default()` covers the fields of tobj's optional features.
    #[allow(clippy::needless_update)]
    let load = tobj::LoadOptions {
        single_index: true,
        triangulate: true,
        ignore_points: true,
        ignore_lines: true,
        ..Default::default()
    };
    let (models, _) = tobj::load_obj_buf(&mut scan.text.as_bytes(), &load, |_| Err(tobj::LoadError::OpenFileFailed))
        .map_err(|e| GeometryError::ObjFile { file: name.to_string(), kind: ObjErrorKind::Tobj(e.to_string()) })?;

    let mut mesh = Mesh::default();
    let mut colors = Vec::new();
    for model in &models {
        let m = &model.mesh;
        let base = mesh.positions.len() as u32;
        let n = m.positions.len() / 3;
        mesh.positions.extend(m.positions.chunks_exact(3).map(Vec3::from_slice));
        if scan.has_tex_coords && m.texcoords.len() == 2 * n {
            mesh.tex_coords.extend(m.texcoords.chunks_exact(2).map(Vec2::from_slice));
        } else {
            mesh.tex_coords.resize(mesh.positions.len(), Vec2::ZERO);
        }
        if scan.has_normals && m.normals.len() == 3 * n {
            mesh.normals.extend(m.normals.chunks_exact(3).map(Vec3::from_slice));
        }
        if scan.has_colors && m.vertex_color.len() == 3 * n {
            colors.extend(m.vertex_color.chunks_exact(3).map(|c| Vec4::new(c[0], c[1], c[2], 1.0)));
        }
        mesh.indices.extend(m.indices.iter().map(|&i| base + i));
    }
    if colors.len() == mesh.positions.len() && scan.has_colors {
        mesh.colors = Some(colors);
    }
    if mesh.indices.is_empty() {
        return Err(GeometryError::ObjFile { file: name.to_string(), kind: ObjErrorKind::NoFaces });
    }

    let mut normals_ok = mesh.normals.len() == mesh.positions.len();
    if normals_ok {
        for n in &mut mesh.normals {
            if ((n.length_squared() - 1.0).abs()) > 1e-6 {
                *n = n.normalize_or_zero();
            }
            normals_ok &= *n != Vec3::ZERO;
        }
    }
    if !normals_ok {
        mesh.compute_normals(options.crease_angle_degrees);
    }
    if scan.has_tex_coords {
        mesh.compute_tangents_from_uv();
    }
    Ok(mesh)
}

fn too_large(name: &str, size: u64) -> GeometryError {
    GeometryError::ObjFile { file: name.to_string(), kind: ObjErrorKind::TooLarge { size, limit: MAX_OBJ_BYTES } }
}

/// The result of scanning: the clean text for `tobj` and what it holds.
struct Scan {
    text: String,
    has_tex_coords: bool,
    has_normals: bool,
    has_colors: bool,
}

/// One line: its number and its text with any comment removed.
struct Line<'a> {
    number: usize,
    text: &'a str,
}

impl<'a> Line<'a> {
    /// The whitespace-separated tokens with their byte offsets; lazily, so a
    /// hostile line of a million tokens costs no memory.
    fn tokens(&self) -> Tokens<'a> {
        Tokens { text: self.text, chars: self.text.char_indices() }
    }

    fn keyword(&self) -> (usize, &'a str) {
        self.tokens().next().unwrap_or((0, ""))
    }

    fn args(&self) -> std::iter::Skip<Tokens<'a>> {
        self.tokens().skip(1)
    }
}

/// Iterator over a line's tokens and their byte offsets.
struct Tokens<'a> {
    text: &'a str,
    chars: std::str::CharIndices<'a>,
}

impl<'a> Iterator for Tokens<'a> {
    type Item = (usize, &'a str);

    fn next(&mut self) -> Option<Self::Item> {
        let start = self.chars.find(|(_, c)| !c.is_whitespace())?.0;
        let end = self.chars.find(|(_, c)| c.is_whitespace()).map_or(self.text.len(), |(i, _)| i);
        Some((start, &self.text[start..end]))
    }
}

/// A face vertex's three indices as written, each with its byte offset.
#[derive(Clone, Copy)]
struct Corner<'a> {
    v: (usize, &'a str),
    vt: Option<(usize, &'a str)>,
    vn: Option<(usize, &'a str)>,
}

/// The element counts a line may index.
#[derive(Default, Clone, Copy)]
struct Counts {
    v: usize,
    vt: usize,
    vn: usize,
}

impl Counts {
    fn of(&self, what: ElementKind) -> usize {
        match what {
            ElementKind::Vertex => self.v,
            ElementKind::TexCoord => self.vt,
            ElementKind::Normal => self.vn,
        }
    }
}

struct Scanner<'a> {
    name: &'a str,
    text: &'a str,
}

impl<'a> Scanner<'a> {
    fn lines(&self) -> impl Iterator<Item = Line<'a>> + 'a {
        let text = self.text.strip_prefix('\u{feff}').unwrap_or(self.text);
        text.split('\n').enumerate().map(|(i, raw)| {
            let raw = raw.strip_suffix('\r').unwrap_or(raw);
            let text = raw.find('#').map_or(raw, |hash| &raw[..hash]);
            Line { number: i + 1, text }
        })
    }

    fn error(&self, line: &Line<'_>, offset: usize, kind: ObjErrorKind) -> GeometryError {
        let offset = offset.min(line.text.len());
        GeometryError::Obj {
            file: self.name.to_string(),
            line: line.number,
            column: line.text[..offset].chars().count() + 1,
            kind,
        }
    }

    /// Parses a finite `f32`.
    fn number(&self, line: &Line<'_>, (offset, token): (usize, &str)) -> Result<f32, GeometryError> {
        match token.parse::<f32>() {
            Ok(x) if x.is_finite() => Ok(x),
            Ok(_) => Err(self.error(line, offset, ObjErrorKind::NotFinite { token: token.to_string() })),
            Err(_) => Err(self.error(line, offset, ObjErrorKind::NotANumber { token: token.to_string() })),
        }
    }

    /// Splits a face vertex `v`, `v/vt`, `v//vn` or `v/vt/vn` (an empty
    /// trailing part, as in `v/` or `v/vt/`, counts as absent).
    fn corner(&self, line: &Line<'_>, (offset, token): (usize, &'a str)) -> Result<Corner<'a>, GeometryError> {
        let malformed = || self.error(line, offset, ObjErrorKind::MalformedCorner { token: token.to_string() });
        let mut parts = Vec::with_capacity(3);
        let mut start = 0;
        for piece in token.split('/').take(4) {
            parts.push((offset + start, piece));
            start += piece.len() + 1;
        }
        if parts.len() > 3 || parts[0].1.is_empty() {
            return Err(malformed());
        }
        let present = |i: usize| parts.get(i).copied().filter(|p| !p.1.is_empty());
        let corner = Corner { v: parts[0], vt: present(1), vn: present(2) };
        // Syntax of each index (range is checked in the second pass).
        for (part, what) in [
            (Some(corner.v), ElementKind::Vertex),
            (corner.vt, ElementKind::TexCoord),
            (corner.vn, ElementKind::Normal),
        ] {
            if let Some((at, text)) = part {
                match text.parse::<i64>() {
                    Ok(0) => return Err(self.error(line, at, ObjErrorKind::ZeroIndex { what })),
                    Ok(_) => {}
                    Err(e) if matches!(e.kind(), IntErrorKind::PosOverflow | IntErrorKind::NegOverflow) => {}
                    Err(_) => return Err(malformed()),
                }
            }
        }
        Ok(corner)
    }

    /// Checks one index against the counts; `so_far` are the elements before
    /// this line, `total` those in the whole file.
    fn check_index(
        &self,
        line: &Line<'_>,
        (offset, text): (usize, &str),
        what: ElementKind,
        so_far: &Counts,
        total: &Counts,
    ) -> Result<(), GeometryError> {
        let index = text.parse::<i64>().ok();
        let in_range = match index {
            Some(i) if i > 0 => i as u64 <= total.of(what) as u64,
            Some(i) => i.unsigned_abs() <= so_far.of(what) as u64,
            None => false,
        };
        if in_range {
            return Ok(());
        }
        let relative = index.map_or(text.starts_with('-'), |i| i < 0);
        let index = text.to_string();
        let kind = if relative {
            ObjErrorKind::RelativeIndexOutOfRange { what, index, count: so_far.of(what) }
        } else {
            ObjErrorKind::IndexOutOfRange { what, index, count: total.of(what) }
        };
        Err(self.error(line, offset, kind))
    }
}

/// The keyword as a `'static` name for messages.
fn keyword_name(keyword: &str) -> &'static str {
    match keyword {
        "v" => "v",
        "vt" => "vt",
        "vn" => "vn",
        _ => "f",
    }
}

/// What the first pass learns of a file: how many of each element, and
/// which attributes every vertex and face corner has.
#[derive(Default)]
struct Census {
    total: Counts,
    /// Vertices written `v x y z r g b`.
    colored: usize,
    triangles: usize,
    /// Whether every face corner has a texture coordinate index, a normal index.
    all_vt: bool,
    all_vn: bool,
}

impl Scan {
    /// Checks the file in a first pass (every element line, every face's
    /// syntax, the counts), then resolves indices and writes the clean text.
    fn run(name: &str, text: &str) -> Result<Scan, GeometryError> {
        let sc = Scanner { name, text };
        let mut census = Census { all_vt: true, all_vn: true, ..Census::default() };
        for line in sc.lines() {
            sc.count(&line, &mut census)?;
        }
        if census.triangles == 0 {
            return Err(GeometryError::ObjFile { file: name.to_string(), kind: ObjErrorKind::NoFaces });
        }
        let has_colors = census.total.v > 0 && census.colored == census.total.v;
        let mut out = String::with_capacity(text.len().min(1 << 20));
        let mut so_far = Counts::default();
        for line in sc.lines() {
            sc.rewrite(&line, &census, has_colors, &mut so_far, &mut out)?;
        }
        Ok(Scan { text: out, has_tex_coords: census.all_vt, has_normals: census.all_vn, has_colors })
    }
}

impl<'a> Scanner<'a> {
    /// Pass 1 on one line: its syntax checked, its element counted.
    fn count(&self, line: &Line<'a>, census: &mut Census) -> Result<(), GeometryError> {
        let too_many = |what, limit| self.error(line, 0, ObjErrorKind::TooMany { what, limit });
        let trimmed = line.text.trim_end();
        if trimmed.ends_with('\\') {
            return Err(self.error(line, trimmed.len() - 1, ObjErrorKind::LineContinuation));
        }
        let (keyword_at, keyword) = line.keyword();
        match keyword {
            "v" => {
                if self.vertex(line)? == 6 {
                    census.colored += 1;
                }
                census.total.v += 1;
                if census.total.v > MAX_OBJ_ELEMENTS {
                    return Err(too_many("vertices", MAX_OBJ_ELEMENTS));
                }
            }
            "vt" => {
                self.numbers(line, &[1, 2, 3], "1 to 3 numbers (u [v [w]])")?;
                census.total.vt += 1;
                if census.total.vt > MAX_OBJ_ELEMENTS {
                    return Err(too_many("texture coordinates", MAX_OBJ_ELEMENTS));
                }
            }
            "vn" => {
                self.numbers(line, &[3], "3 numbers")?;
                census.total.vn += 1;
                if census.total.vn > MAX_OBJ_ELEMENTS {
                    return Err(too_many("normals", MAX_OBJ_ELEMENTS));
                }
            }
            "f" => {
                let corners = line.args().count();
                if corners < 3 {
                    return Err(self.error(line, keyword_at, ObjErrorKind::TooFewCorners { found: corners }));
                }
                census.triangles += corners - 2;
                if census.triangles > MAX_OBJ_TRIANGLES {
                    return Err(too_many("triangles", MAX_OBJ_TRIANGLES));
                }
                for token in line.args() {
                    let c = self.corner(line, token)?;
                    census.all_vt &= c.vt.is_some();
                    census.all_vn &= c.vn.is_some();
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// The line's numbers, if there are `allowed` many of them, and how many.
    fn numbers(
        &self,
        line: &Line<'a>,
        allowed: &[usize],
        expected: &'static str,
    ) -> Result<([f32; 6], usize), GeometryError> {
        let count = line.args().take(7).count();
        if !allowed.contains(&count) {
            let (keyword_at, keyword) = line.keyword();
            let kind =
                ObjErrorKind::WrongArity { keyword: keyword_name(keyword), expected, found: line.args().count() };
            return Err(self.error(line, keyword_at, kind));
        }
        let mut values = [0.0f32; 6];
        for (k, token) in line.args().enumerate() {
            values[k] = self.number(line, token)?;
        }
        Ok((values, count))
    }

    /// A `v` line: 3 coordinates, 4 with a w that divides them to finite
    /// numbers, or 6 with a colour; returns how many numbers it has.
    fn vertex(&self, line: &Line<'a>) -> Result<usize, GeometryError> {
        let expected = "3 coordinates, optionally followed by w or by r g b";
        let (n, count) = self.numbers(line, &[3, 4, 6], expected)?;
        if count == 4 {
            let arg = |k: usize| line.args().nth(k).unwrap_or_default();
            let w = n[3];
            if w == 0.0 {
                return Err(self.error(line, arg(3).0, ObjErrorKind::ZeroW));
            }
            if let Some(k) = (0..3).find(|&k| !(n[k] / w).is_finite()) {
                let token = format!("{} / {}", arg(k).1, arg(3).1);
                return Err(self.error(line, arg(k).0, ObjErrorKind::NotFinite { token }));
            }
        }
        Ok(count)
    }

    /// Pass 2 on one line: the element written as tobj reads it, a face's
    /// indices resolved and checked.
    fn rewrite(
        &self,
        line: &Line<'a>,
        census: &Census,
        has_colors: bool,
        so_far: &mut Counts,
        out: &mut String,
    ) -> Result<(), GeometryError> {
        let mut write = |keyword: &str, tokens: &mut dyn Iterator<Item = &str>| {
            out.push_str(keyword);
            for t in tokens {
                out.push(' ');
                out.push_str(t);
            }
            out.push('\n');
        };
        let args = || line.args().map(|t| t.1);
        match line.keyword().1 {
            "v" => {
                let count = args().count();
                let keep = if count == 6 && !has_colors { 3 } else { count };
                write("v", &mut args().take(keep));
                so_far.v += 1;
            }
            "vt" => {
                write("vt", &mut args().chain(std::iter::once("0")).take(2));
                so_far.vt += 1;
            }
            "vn" => {
                write("vn", &mut args());
                so_far.vn += 1;
            }
            "f" => self.face(line, census, so_far, out)?,
            _ => {}
        }
        Ok(())
    }

    /// A face with its indices checked; a texture coordinate or normal
    /// index is kept only where every corner of the file has one (and
    /// checked even where it is dropped).
    fn face(&self, line: &Line<'a>, census: &Census, so_far: &Counts, out: &mut String) -> Result<(), GeometryError> {
        let (all_vt, all_vn) = (census.all_vt, census.all_vn);
        out.push('f');
        for token in line.args() {
            let c = self.corner(line, token)?;
            self.check_index(line, c.v, ElementKind::Vertex, so_far, &census.total)?;
            out.push(' ');
            out.push_str(c.v.1);
            if all_vt || all_vn {
                out.push('/');
            }
            if let Some(vt) = c.vt {
                self.check_index(line, vt, ElementKind::TexCoord, so_far, &census.total)?;
                if all_vt {
                    out.push_str(vt.1);
                }
            }
            if let Some(vn) = c.vn {
                self.check_index(line, vn, ElementKind::Normal, so_far, &census.total)?;
                if all_vn {
                    out.push('/');
                    out.push_str(vn.1);
                }
            }
        }
        out.push('\n');
        Ok(())
    }
}
