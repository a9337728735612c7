//! Shapes: reading a shape command's arguments, checking them against
//! shadelab's limits, and building (or reusing) its mesh.
//!
//! A shape's arguments become a [`ShapeKey`]; identical keys within one load
//! share one `Arc<Mesh>`, so a file that draws forty teapots tessellates one.
//! Before a mesh is built its triangle count is estimated from the key, so a
//! file asking for more than [`MAX_TRIANGLES`] gets an error instead of
//! running out of memory.

use std::collections::HashMap;
use std::path::PathBuf;
use std::sync::Arc;

use shadelab_geometry::{self as geometry, HairParams, Mesh, ObjOptions, QuadPlane, SphereTangent, Vec3, limits};

use crate::ast::{Command, Op, Value};
use crate::diag::ErrorKind;
use crate::lower::Lowerer;
use crate::source::Span;
use shadelab_files::FileSource;

/// Most triangles in one scene, all objects together.
pub const MAX_TRIANGLES: u64 = 20_000_000;
/// Most triangles one `Triangles` line may list: written out, each costs
/// kilobytes while the file is read; a bigger mesh belongs in an OBJ file.
pub const MAX_LISTED_TRIANGLES: u64 = 100_000;
/// The teapot's granularity when none is given (GLUT's `glutSolidTeapot`).
pub const DEFAULT_TEAPOT_GRANULARITY: u32 = 14;
/// The wire teapot's granularity when none is given (GLUT's `glutWireTeapot`).
pub const DEFAULT_WIRE_TEAPOT_GRANULARITY: u32 = 10;

/// Everything that determines a mesh; floats by their bits.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
pub(crate) enum ShapeKey {
    Teapot { granularity: u32, bottom: bool },
    Sphere { radius: u32, slices: u32, stacks: u32, poles: bool },
    Torus { major: u32, minor: u32, slices: u32, rings: u32 },
    Cube { size: [u32; 3] },
    Cylinder { radius: u32, length: u32, slices: u32 },
    Cone { radius: u32, height: u32, slices: u32 },
    Disk { z: u32, radius: u32, slices: u32, rings: u32 },
    Quad { plane: u8, offset: u32, size: u32, nx: u32, ny: u32 },
    Obj { path: PathBuf, crease: Option<u32>, adjacency: bool, patch_vertices: u32 },
    Hair { count: u32, length: u32, curl: u32, width: u32, segments: u32, seed: u64, cap: u32, radius: u32 },
    Triangles { corners: Vec<[u32; 3]> },
    LinesAdjacency { corners: Vec<[u32; 3]> },
    QuadBox { n: u32 },
    Xarrow { slices: u32 },
    Shp { path: PathBuf },
    PointCloud { n: [u32; 3] },
}

fn f(bits: u32) -> f32 {
    f32::from_bits(bits)
}

impl ShapeKey {
    /// Triangles the mesh will have (an upper bound for OBJ files: 0, their
    /// count is checked after loading).
    fn estimate(&self) -> u64 {
        let n = |v: u32| u64::from(v);
        match *self {
            ShapeKey::Teapot { granularity, .. } => 32 * 2 * n(granularity) * n(granularity),
            ShapeKey::Sphere { slices, stacks, .. } => 2 * n(slices) * n(stacks),
            ShapeKey::Torus { slices, rings, .. } => 2 * n(slices) * n(rings),
            ShapeKey::Cube { .. } => 12,
            ShapeKey::Cylinder { slices, .. } | ShapeKey::Cone { slices, .. } => 4 * n(slices),
            ShapeKey::Disk { slices, rings, .. } => n(slices) * (2 * n(rings)).saturating_sub(1),
            ShapeKey::Quad { nx, ny, .. } => 2 * n(nx) * n(ny),
            ShapeKey::Obj { .. } => 0,
            ShapeKey::Hair { count, segments, .. } => 2 * n(count) * n(segments),
            ShapeKey::Triangles { ref corners } => corners.len() as u64 / 3,
            ShapeKey::LinesAdjacency { ref corners } => corners.len() as u64 / 4,
            ShapeKey::QuadBox { n: slices } => 2 * n(slices),
            ShapeKey::Xarrow { slices } => 6 * n(slices),
            ShapeKey::Shp { .. } => 0,
            // A point costs about what a triangle does.
            ShapeKey::PointCloud { n: [x, y, z] } => n(x) * n(y) * n(z),
        }
    }

    fn build(&self, files: &dyn FileSource) -> Result<Mesh, geometry::GeometryError> {
        Ok(match self {
            ShapeKey::Teapot { granularity, bottom } => geometry::teapot(*granularity, *bottom),
            ShapeKey::Sphere { radius, slices, stacks, poles } => {
                let tangent = if *poles { SphereTangent::TowardPoles } else { SphereTangent::AroundAxis };
                geometry::sphere(f(*radius), *slices, *stacks, tangent)
            }
            ShapeKey::Torus { major, minor, slices, rings } => geometry::torus(f(*major), f(*minor), *slices, *rings),
            ShapeKey::Cube { size } => geometry::cube(f(size[0]), f(size[1]), f(size[2])),
            ShapeKey::Cylinder { radius, length, slices } => geometry::cylinder(f(*radius), f(*length), *slices),
            ShapeKey::Cone { radius, height, slices } => geometry::cone(f(*radius), f(*height), *slices),
            ShapeKey::Disk { z, radius, slices, rings } => geometry::disk_rings(f(*z), f(*radius), *slices, *rings),
            ShapeKey::Quad { plane, offset, size, nx, ny } => {
                let plane = [QuadPlane::XY, QuadPlane::XZ, QuadPlane::YZ][usize::from(*plane).min(2)];
                geometry::quad(plane, f(*offset), f(*size), *nx, *ny)
            }
            ShapeKey::Obj { path, crease, patch_vertices, .. } => {
                let mut mesh = geometry::load_obj(files, path, &ObjOptions { crease_angle_degrees: crease.map(f) })?;
                if *patch_vertices > 0 {
                    // ObjPatch: the triangles' corners, in order, as patches.
                    let whole = mesh.indices.len() / *patch_vertices as usize * *patch_vertices as usize;
                    mesh.patch_indices = mesh.indices[..whole].to_vec();
                    mesh.patch_vertices = *patch_vertices;
                }
                mesh
            }
            ShapeKey::Hair { count, length, curl, width, segments, seed, cap, radius } => geometry::hair(&HairParams {
                count: *count,
                length: f(*length),
                curl: f(*curl),
                width: f(*width),
                segments: *segments,
                seed: *seed,
                cap_angle_degrees: f(*cap),
                radius: f(*radius),
            }),
            ShapeKey::Triangles { corners } => {
                let corners: Vec<Vec3> = corners.iter().map(|c| Vec3::from_array(c.map(f))).collect();
                geometry::triangles(&corners)
            }
            ShapeKey::LinesAdjacency { corners } => {
                let corners: Vec<Vec3> = corners.iter().map(|c| Vec3::from_array(c.map(f))).collect();
                geometry::lines_adjacency(&corners)
            }
            ShapeKey::QuadBox { n } => geometry::quad_box(*n),
            ShapeKey::Xarrow { slices } => geometry::x_arrow(*slices),
            ShapeKey::Shp { path } => geometry::load_shp(files, path)?,
            ShapeKey::PointCloud { n: [x, y, z] } => geometry::point_cloud(*x, *y, *z),
        })
    }
}

/// Meshes built so far in this load, and their running triangle total.
#[derive(Debug, Default)]
pub(crate) struct ShapeCache {
    meshes: HashMap<ShapeKey, Arc<Mesh>>,
    pub triangles: u64,
    /// Whether the limit was already reported (once is enough).
    over_limit: bool,
}

impl Lowerer<'_> {
    /// Positional argument `i` of a shape as a size (default when absent).
    fn size_arg(&mut self, cmd: &Command, base: &str, i: usize, default: f32) -> u32 {
        self.num_arg(cmd, base, i).unwrap_or(default).to_bits()
    }

    /// `DiskXY`: shadelab's `DiskXY [radius [slices]]`, or glman's three or
    /// four numbers, read as `QuadXY` orders its own (inferred: warned).
    fn disk_key(&mut self, cmd: &Command, base: &str, segments: (u32, u32)) -> Option<ShapeKey> {
        if cmd.args.len() <= 2 {
            return Some(ShapeKey::Disk {
                z: 0f32.to_bits(),
                radius: self.size_arg(cmd, base, 0, 1.0),
                slices: self.count_arg(cmd, base, 1, 64, segments)?,
                rings: 1,
            });
        }
        let message = "DiskXY z radius slices rings: the four numbers read as z, radius, slices and rings \
                       (inferred from glman's course files)";
        self.params.warn(cmd.name.span, message);
        Some(ShapeKey::Disk {
            z: self.size_arg(cmd, base, 0, 0.0),
            radius: self.size_arg(cmd, base, 1, 1.0),
            slices: self.count_arg(cmd, base, 2, 64, segments)?,
            rings: self.count_arg(cmd, base, 3, 1, (1, limits::MAX_SEGMENTS))?,
        })
    }

    /// glman's shapes for volume data: `QuadBox [n]` (default 10 slices) and
    /// `PointCloud [nx ny nz]` (default 10 10 10), each count 1 to 1024.
    fn volume_key(&mut self, cmd: &Command, base: &str) -> Option<ShapeKey> {
        let counts = (1, limits::MAX_SEGMENTS);
        Some(match cmd.op {
            Op::QuadBox => ShapeKey::QuadBox { n: self.count_arg(cmd, base, 0, 10, counts)? },
            _ => ShapeKey::PointCloud {
                n: [
                    self.count_arg(cmd, base, 0, 10, counts)?,
                    self.count_arg(cmd, base, 1, 10, counts)?,
                    self.count_arg(cmd, base, 2, 10, counts)?,
                ],
            },
        })
    }

    /// The shapes read from a file: `Obj file [crease degrees]` and `Shp file`.
    fn file_shape_key(&mut self, cmd: &Command, base: &str) -> Option<ShapeKey> {
        Some(match cmd.op {
            Op::Obj | Op::ObjAdj | Op::ObjPatch => {
                let file = cmd.word(0)?;
                let crease = match cmd.prop("crease").map(|p| &p.value) {
                    Some(Value::Scalar(s)) => Some(self.params.scalar(&format!("{base}.crease"), &[], s, false, false)),
                    _ => None,
                };
                let path = self.file_path(file.span, &file.text);
                if !self.scene.files.is_file(&path) {
                    let message = format!("{}: no such file", path.display());
                    self.params.fail(file.span, ErrorKind::Obj { path, message });
                    return None;
                }
                let patch_vertices = if cmd.op == Op::ObjPatch { self.patch_vertices } else { 0 };
                ShapeKey::Obj {
                    path,
                    crease: crease.map(f32::to_bits),
                    adjacency: cmd.op == Op::ObjAdj,
                    patch_vertices,
                }
            }
            Op::Shp => {
                let file = cmd.word(0)?;
                let message = "Shp: the shapefile's outlines drawn as lines at its own coordinates, z = 0 (inferred \
                               from glman's course files)";
                self.params.warn(cmd.name.span, message);
                ShapeKey::Shp { path: self.file_path(file.span, &file.text) }
            }
            _ => return None,
        })
    }

    /// `QuadXY`, `QuadXZ`, `QuadYZ`: every argument optional, as glman has
    /// them (a bare `QuadXY` fills `Ortho -1 1 -1 1`); with one count, the
    /// other is the same (glman's cube-map template writes `QuadYZ -5. 5. 10`).
    fn quad_key(&mut self, cmd: &Command, base: &str) -> Option<ShapeKey> {
        let nx = self.count_arg(cmd, base, 2, 16, (1, limits::MAX_SEGMENTS))?;
        if cmd.args.len() == 3 {
            let message =
                format!("{} with one count: ny reads as nx, {nx} (inferred from glman's course files)", cmd.name.text);
            self.params.warn(cmd.name.span, message);
        }
        let plane = match cmd.op {
            Op::QuadXY => 0,
            Op::QuadXZ => 1,
            _ => 2,
        };
        Some(ShapeKey::Quad {
            plane,
            offset: self.size_arg(cmd, base, 0, 0.0),
            size: self.size_arg(cmd, base, 1, 1.0),
            nx,
            ny: self.count_arg(cmd, base, 3, nx, (1, limits::MAX_SEGMENTS))?,
        })
    }

    /// Positional argument `i` as a count in `min..=max`; `None` (after an
    /// error) when it is not.
    fn count_arg(&mut self, cmd: &Command, base: &str, i: usize, default: u32, (min, max): (u32, u32)) -> Option<u32> {
        let what = format!("{} {}", crate::commands::spec_of(cmd.op).name, crate::lower::arg_name(cmd, i));
        match (self.num_arg(cmd, base, i), cmd.scalar(i).map(|s| s.value_span())) {
            (Some(v), Some(span)) => self.check_count(&what, v, span, min, max),
            _ => Some(default),
        }
    }

    /// Checks that `v` is a whole number in `min..=max`.
    pub(crate) fn check_count(&mut self, what: &str, v: f32, span: Span, min: u32, max: u32) -> Option<u32> {
        if v.fract() != 0.0 {
            self.params.fail(span, ErrorKind::Invalid(format!("{what} must be a whole number, found {v}")));
            None
        } else if v < min as f32 {
            self.params.fail(span, ErrorKind::Invalid(format!("{what} must be at least {min}, found {v}")));
            None
        } else if v > max as f32 {
            self.params.fail(span, ErrorKind::Limit { what: what.to_string(), value: v as u64, limit: u64::from(max) });
            None
        } else {
            Some(v as u32)
        }
    }

    /// The key of a shape command, or `None` after reporting why not.
    fn shape_key(&mut self, cmd: &Command, base: &str) -> Option<ShapeKey> {
        let segments = (limits::MIN_SLICES, limits::MAX_SEGMENTS);
        let bool_prop = |key: &str, default: bool| {
            match cmd.prop(key).map(|p| &p.value) {
                Some(Value::Check(c)) => Some((c.value, c.word, c.boxed)),
                _ => None,
            }
            .map_or((default, None), |(v, word, boxed)| (v, Some((word, boxed))))
        };
        Some(match cmd.op {
            Op::Teapot | Op::WireTeapot => {
                let default =
                    if cmd.op == Op::Teapot { DEFAULT_TEAPOT_GRANULARITY } else { DEFAULT_WIRE_TEAPOT_GRANULARITY };
                let granularity = self.count_arg(cmd, base, 0, default, (1, limits::MAX_TEAPOT_GRANULARITY))?;
                let (mut bottom, written) = bool_prop("bottom", true);
                if let Some((word, boxed)) = written {
                    bottom = self.params.check(&format!("{base}.bottom"), &[], bottom, word, boxed, false);
                }
                ShapeKey::Teapot { granularity, bottom }
            }
            Op::Sphere => ShapeKey::Sphere {
                radius: self.size_arg(cmd, base, 0, 1.0),
                // glman's defaults: radius 1, 60 slices, 60 stacks.
                slices: self.count_arg(cmd, base, 1, 60, segments)?,
                stacks: self.count_arg(cmd, base, 2, 60, (limits::MIN_STACKS, limits::MAX_SEGMENTS))?,
                poles: matches!(cmd.prop("tangent").map(|p| &p.value), Some(Value::Word(w)) if w.text == "poles"),
            },
            Op::Torus => ShapeKey::Torus {
                // glman's defaults (its manual): 1.0 0.5 20 40.
                major: self.size_arg(cmd, base, 0, 1.0),
                minor: self.size_arg(cmd, base, 1, 0.5),
                slices: self.count_arg(cmd, base, 2, 20, segments)?,
                rings: self.count_arg(cmd, base, 3, 40, segments)?,
            },
            Op::Cube => {
                let s = self.num_arg(cmd, base, 0).unwrap_or(2.0);
                let size = match cmd.args.len() {
                    3 => [s, self.num_arg(cmd, base, 1).unwrap_or(s), self.num_arg(cmd, base, 2).unwrap_or(s)],
                    _ => [s; 3],
                };
                ShapeKey::Cube { size: size.map(f32::to_bits) }
            }
            Op::Cylinder => ShapeKey::Cylinder {
                radius: self.size_arg(cmd, base, 0, 1.0),
                length: self.size_arg(cmd, base, 1, 1.0),
                slices: self.count_arg(cmd, base, 2, 64, segments)?,
            },
            Op::Cone => ShapeKey::Cone {
                radius: self.size_arg(cmd, base, 0, 1.0),
                height: self.size_arg(cmd, base, 1, 1.0),
                slices: self.count_arg(cmd, base, 2, 64, segments)?,
            },
            Op::DiskXY => self.disk_key(cmd, base, segments)?,
            Op::QuadBox | Op::PointCloud => self.volume_key(cmd, base)?,
            Op::Xarrow => {
                self.params.warn(
                    cmd.name.span,
                    "Xarrow: an arrow along +X from 0 to 1, as glman's manual has it; its shaft and head are inferred",
                );
                ShapeKey::Xarrow { slices: self.count_arg(cmd, base, 0, 100, segments)? }
            }
            Op::QuadXY | Op::QuadXZ | Op::QuadYZ => self.quad_key(cmd, base)?,
            Op::Obj | Op::ObjAdj | Op::ObjPatch | Op::Shp => self.file_shape_key(cmd, base)?,
            Op::Hair => {
                let d = HairParams::default();
                let seed = self.count_arg(cmd, base, 3, 1, (0, u32::MAX))?;
                let prop = |key: &str| match cmd.prop(key).map(|p| &p.value) {
                    Some(Value::Scalar(s)) => Some(*s),
                    _ => None,
                };
                let named = |me: &mut Self, key: &str, default: f32| match prop(key) {
                    Some(s) => me.params.scalar(&format!("{base}.{key}"), &[], &s, false, false),
                    None => default,
                };
                let width = named(self, "width", d.width);
                let cap = named(self, "capangle", d.cap_angle_degrees);
                let radius = named(self, "radius", d.radius);
                let segments = match prop("segments") {
                    Some(s) => {
                        let v = named(self, "segments", d.segments as f32);
                        self.check_count("Hair segments", v, s.value_span(), 1, limits::MAX_HAIR_SEGMENTS)?
                    }
                    None => d.segments,
                };
                ShapeKey::Hair {
                    count: self.count_arg(cmd, base, 0, d.count, (0, limits::MAX_HAIR_STRANDS))?,
                    length: self.size_arg(cmd, base, 1, d.length),
                    curl: self.size_arg(cmd, base, 2, d.curl),
                    width: width.to_bits(),
                    segments,
                    seed: u64::from(seed),
                    cap: cap.to_bits(),
                    radius: radius.to_bits(),
                }
            }
            Op::Triangles => ShapeKey::Triangles { corners: self.listed_corners(cmd, 3)? },
            Op::LinesAdjacency => ShapeKey::LinesAdjacency { corners: self.listed_corners(cmd, 4)? },
            _ => return None,
        })
    }

    /// The corners of `Triangles [x y z] [x y z] [x y z] …` (or of
    /// `LinesAdjacency`, in fours: `group`), floats by their bits, or `None`
    /// after reporting the first thing wrong: a vertex is three numbers in
    /// brackets, and corners come in groups.
    fn listed_corners(&mut self, cmd: &Command, group: usize) -> Option<Vec<[u32; 3]>> {
        let name = cmd.name.text.as_str();
        let usage = format!("{name}{}", " [x y z]".repeat(group) + " …");
        let (what, groups) = if group == 3 { ("triangle", "threes") } else { ("line", "fours") };
        let mut corners = Vec::new();
        let mut spans = Vec::new();
        let mut words = cmd.word_args();
        while let Some(open) = words.next() {
            if open.text != "[" {
                let expected = format!("`[` starting a vertex (usage: `{usage}`)");
                self.params.fail(open.span, ErrorKind::Expected { expected, found: open.text.clone() });
                return None;
            }
            let mut numbers = Vec::new();
            let close = loop {
                let Some(word) = words.next() else {
                    self.params.fail(open.span, ErrorKind::Unclosed('['));
                    return None;
                };
                if word.text == "]" {
                    break word;
                }
                match crate::lex::parse_number(&word.text) {
                    Some((v, _)) => numbers.push(v),
                    None => {
                        let expected = if word.text == "<" {
                            format!("a plain number (a {name} vertex takes no sliders)")
                        } else {
                            "a number (a vertex is `[x y z]`)".to_string()
                        };
                        self.params.fail(word.span, ErrorKind::Expected { expected, found: word.text.clone() });
                        return None;
                    }
                }
            };
            let span = open.span.to(close.span);
            let Ok(corner) = <[f32; 3]>::try_from(numbers.as_slice()) else {
                let message = format!("a {name} vertex is `[x y z]`, three numbers; this one has {}", numbers.len());
                self.params.fail(span, ErrorKind::Invalid(message));
                return None;
            };
            corners.push(corner.map(f32::to_bits));
            spans.push(span);
        }
        let left = corners.len() % group;
        let listed = (corners.len() / group) as u64;
        if listed > MAX_LISTED_TRIANGLES {
            let what = format!("a {name} line's {what} count (use an Obj file for big meshes)");
            self.params.fail(cmd.name.span, ErrorKind::Limit { what, value: listed, limit: MAX_LISTED_TRIANGLES });
            return None;
        }
        if corners.is_empty() {
            self.params.fail(
                cmd.name.span,
                ErrorKind::MissingArgument { command: cmd.name.text.clone(), argument: "the vertices".into(), usage },
            );
            return None;
        }
        if left != 0 {
            let span = spans[spans.len() - left].to(spans[spans.len() - 1]);
            let message = format!(
                "{name} takes its vertices in {groups}, one {what} each; {} vertices leave {left} over",
                corners.len()
            );
            self.params.fail(span, ErrorKind::Invalid(message));
            return None;
        }
        Some(corners)
    }

    /// The mesh of a shape command (shared with identical earlier shapes),
    /// or `None` after reporting why not.
    pub(crate) fn shape_mesh(&mut self, cmd: &Command, base: &str) -> Option<Arc<Mesh>> {
        let key = self.shape_key(cmd, base)?;
        if self.shapes.over_limit {
            return None;
        }
        let mesh = match self.shapes.meshes.get(&key) {
            Some(mesh) => mesh.clone(),
            None => {
                let estimate = self.shapes.triangles + key.estimate();
                if estimate > MAX_TRIANGLES {
                    self.params.fail(cmd.name.span, too_many(estimate));
                    self.shapes.over_limit = true;
                    return None;
                }
                let mesh = match key.build(&*self.scene.files) {
                    Ok(mesh) => Arc::new(self.with_adjacency(&key, mesh, cmd)),
                    Err(error) => {
                        let span = cmd.word(0).map_or(cmd.name.span, |w| w.span);
                        let message = error.to_string();
                        let kind = match &key {
                            ShapeKey::Shp { path } => ErrorKind::Shapefile { path: path.clone(), message },
                            ShapeKey::Obj { path, .. } => ErrorKind::Obj { path: path.clone(), message },
                            _ => ErrorKind::Obj { path: PathBuf::new(), message },
                        };
                        self.params.fail(span, kind);
                        return None;
                    }
                };
                self.shapes.meshes.insert(key, mesh.clone());
                mesh
            }
        };
        let total = self.shapes.triangles + mesh.triangle_count() as u64;
        if total > MAX_TRIANGLES {
            self.params.fail(cmd.name.span, too_many(total));
            self.shapes.over_limit = true;
            return None;
        }
        self.shapes.triangles = total;
        Some(mesh)
    }
}

impl Lowerer<'_> {
    /// `mesh` with its triangles' neighbours when `key` is an `ObjAdj`
    /// file's, warning of edges shared by more than two triangles.
    fn with_adjacency(&mut self, key: &ShapeKey, mesh: Mesh, cmd: &Command) -> Mesh {
        if !matches!(key, ShapeKey::Obj { adjacency: true, .. }) {
            return mesh;
        }
        let (mesh, found) = geometry::with_adjacency(mesh);
        if found.non_manifold_edges > 0 {
            let message = format!(
                "ObjAdj: {} edges have more than two triangles (the mesh is not manifold); each triangle takes the \
                 first other triangle along such an edge as its neighbour",
                found.non_manifold_edges
            );
            self.params.warn(cmd.name.span, &message);
        }
        mesh
    }
}

fn too_many(total: u64) -> ErrorKind {
    ErrorKind::Limit { what: "the scene's triangle count".into(), value: total, limit: MAX_TRIANGLES }
}
