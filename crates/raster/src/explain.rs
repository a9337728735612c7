//! Explaining one pixel (`shadelab explain`): which object and triangle it
//! shows, the varyings the rasterizer interpolated there, and the lighting
//! equation term by term, from `shadelab_light::breakdown` — the same
//! evaluation the programs run, so the explained colour is the rendered one.
//!
//! The scene is drawn exactly as [`render`](crate::render()) draws it, with
//! each program wrapped in a probe that watches one pixel: every fragment the
//! program shades there is recorded with its varyings. The fragment that
//! holds the pixel at the end is the first one drawn at the final depth
//! (depth test `less`: a later fragment at the same depth loses).
//!
//! Per-fragment programs explain with one evaluation at the fragment;
//! per-vertex programs with the evaluations at the triangle's three vertices
//! and the weights the colour was interpolated with (flat: the provoking
//! vertex with weight 1).

use std::sync::Mutex;

use glam::{UVec2, Vec2, Vec3, Vec4};
use shadelab_light::Rules;
use shadelab_render::{ObjectProgram, RenderError, RenderOptions};
use shadelab_scene::{ObjectId, Scene, Shading};

use crate::Target;
use crate::detail::{Detail, Explain, Site};
use crate::pass::{DrawContext, Pass};
use crate::pipeline::{DrawStats, Fragment, PipelineProgram, Provoking, Weights, draw};
use crate::render::{check, draw_scene};

/// The explanation of one pixel.
#[derive(Debug, Clone, PartialEq)]
pub struct Explanation {
    /// The pixel, x from the left and y from the top of the image.
    pub pixel: UVec2,
    /// The image size.
    pub size: UVec2,
    /// The object.
    pub object: ObjectId,
    /// The object's label (`"Teapot (line 12)"`).
    pub label: String,
    /// The program that shaded it.
    pub shading: Shading,
    /// Whether it was drawn as a wireframe (`WireTeapot`: per-vertex
    /// colours, smooth, fragments away from the edges discarded).
    pub wireframe: bool,
    /// The rules it followed.
    pub rules: Rules,
    /// Index of the triangle in the mesh.
    pub triangle: u32,
    /// The triangle's mesh vertices.
    pub vertices: [u32; 3],
    /// The fragment's weights in the triangle.
    pub weights: Weights,
    /// Which of the three vertices is the provoking one.
    pub provoking: usize,
    /// Window depth in [0, 1].
    pub depth: f32,
    /// Whether the triangle faces the viewer.
    pub front_facing: bool,
    /// The program's varyings and evaluations.
    pub detail: Detail,
    /// The colour the fragment stage returned.
    pub color: Vec4,
    /// The pixel as the image stores it: that colour in 8 bits, blended
    /// over what was drawn there before when its alpha is below 1
    /// (glman's blending, [`crate::blend`]).
    pub rgba8: [u8; 4],
}

/// Explains pixel `pixel` (x from the left, y from the top) of `scene`
/// rendered at `size` (default: its `WindowSize`) with one sample per pixel.
/// `None` when the pixel shows the background.
pub fn explain(scene: &Scene, size: Option<UVec2>, pixel: UVec2) -> Result<Option<Explanation>, RenderError> {
    check(scene)?;
    let (size, _) = shadelab_render::resolve(scene, &RenderOptions { size, samples: 1 })?;
    if pixel.x >= size.x || pixel.y >= size.y {
        return Err(RenderError::Pixel { x: pixel.x, y: pixel.y, width: size.x, height: size.y });
    }
    // Window coordinates: y up, pixel centres at .5.
    let window = Vec2::new(pixel.x as f32 + 0.5, (size.y - pixel.y) as f32 - 0.5);
    let mut probe = ProbePass { target: Target::new(size.x, size.y, scene.background), window, found: Vec::new() };
    let found = match draw_scene(scene, size, 1, &mut probe) {
        Ok(_) => {
            let depth = probe.target.depth(pixel.x, pixel.y);
            probe.found.into_iter().find(|f| f.color.is_some() && f.depth == depth)
        }
        // The user's shader stopped at this pixel: what it did before.
        Err(e) => {
            let nearest = probe.found.into_iter().filter(Found::stopped);
            Some(nearest.min_by(|a, b| a.depth.total_cmp(&b.depth)).ok_or(e)?)
        }
    };
    let Some(found) = found else { return Ok(None) };
    let depth = found.depth;
    let object = scene.object(found.object);
    let (shading, rules) = match ObjectProgram::of(scene, object) {
        ObjectProgram::Builtin { shading, rules } | ObjectProgram::Wireframe { shading, rules } => (shading, rules),
        ObjectProgram::Glsl(_) => (Shading::FixedFunction, Rules::OPENGL),
    };
    Ok(Some(Explanation {
        pixel,
        size,
        object: found.object,
        label: object.label.clone(),
        shading,
        wireframe: object.wireframe,
        rules,
        triangle: found.site.fragment.primitive,
        vertices: found.mesh_vertices,
        weights: found.site.weights,
        provoking: found.site.provoking,
        depth,
        front_facing: found.site.fragment.front_facing,
        detail: found.detail,
        color: found.color.unwrap_or(Vec4::ZERO),
        rgba8: probe.target.pixel(pixel.x, pixel.y),
    }))
}

/// A fragment shaded at the watched pixel.
struct Found {
    object: ObjectId,
    site: Site,
    mesh_vertices: [u32; 3],
    detail: Detail,
    /// Its colour; `None`: discarded, or its shader stopped.
    color: Option<Vec4>,
    /// The depth it was tested with.
    depth: f32,
}

impl Found {
    /// Whether the user's fragment shader stopped on it with an error.
    fn stopped(&self) -> bool {
        self.detail.shader.as_ref().is_some_and(|s| s.error.is_some())
    }
}

/// The pass that draws the scene with every program wrapped in a [`Probe`].
struct ProbePass {
    target: Target,
    window: Vec2,
    found: Vec<Found>,
}

impl Pass for ProbePass {
    fn target(&mut self) -> &mut Target {
        &mut self.target
    }

    fn draw<P: Explain>(&mut self, cx: &DrawContext, program: &P, vertices: u32, indices: &[u32]) -> DrawStats {
        let probe = Probe { program, window: self.window, seen: Mutex::new(Vec::new()) };
        let stats = draw(&mut self.target, &cx.state, &probe, vertices, indices);
        let viewport = Vec2::new(self.target.width() as f32, self.target.height() as f32);
        let seen = probe.seen.into_inner().unwrap_or_else(|poisoned| poisoned.into_inner());
        for (fragment, varyings, color, depth) in seen {
            let first = fragment.primitive as usize * 3;
            let corners = [indices[first], indices[first + 1], indices[first + 2]];
            let clip = corners.map(|i| program.vertex(i).0);
            let provoking = match cx.state.provoking {
                Provoking::First => 0,
                Provoking::Last => 2,
            };
            let site =
                Site { fragment, vertices: corners, weights: weights_at(clip, fragment.position, viewport), provoking };
            let detail = program.explain(&site, &varyings);
            let mesh_vertices = corners.map(|i| program.mesh_vertex(i));
            self.found.push(Found { object: cx.object, site, mesh_vertices, detail, color, depth });
        }
        stats
    }
}

/// A program that records the fragments it shades at one window position.
struct Probe<'p, P: PipelineProgram> {
    program: &'p P,
    window: Vec2,
    /// The fragments at the position, shaded or not (discarded, failed).
    seen: Mutex<Vec<Seen<P::Varyings>>>,
}

/// A fragment at the watched position: its varyings, its colour (`None`:
/// discarded, or its shader stopped) and the depth it was tested with (its
/// own, or the one its shader wrote).
type Seen<V> = (Fragment, V, Option<Vec4>, f32);

impl<P: PipelineProgram> PipelineProgram for Probe<'_, P> {
    type Varyings = P::Varyings;
    const MAY_DISCARD: bool = P::MAY_DISCARD;

    fn vertex(&self, index: u32) -> (Vec4, Self::Varyings) {
        self.program.vertex(index)
    }

    fn fragment(&self, fragment: &Fragment, varyings: &Self::Varyings) -> Option<Vec4> {
        self.fragment_depth(fragment, varyings).map(|(colour, _)| colour)
    }

    fn writes_depth(&self) -> bool {
        self.program.writes_depth()
    }

    fn fragment_depth(&self, fragment: &Fragment, varyings: &Self::Varyings) -> Option<(Vec4, f32)> {
        // Another pixel's colour is never read; where the program can
        // neither discard nor write its depth, its fragments still write
        // depth without being shaded (the user's GLSL, interpreted, is slow
        // to shade).
        let here = fragment.position == self.window;
        if !here && !self.program.may_discard() && !self.program.writes_depth() {
            return Some((Vec4::ZERO, fragment.depth));
        }
        let shaded = self.program.fragment_depth(fragment, varyings);
        if here {
            let depth = shaded.map_or(fragment.depth, |(_, z)| z);
            let mut seen = self.seen.lock().unwrap_or_else(|poisoned| poisoned.into_inner());
            seen.push((*fragment, *varyings, shaded.map(|(colour, _)| colour), depth));
        }
        shaded
    }
}

/// The weights of window position `window` in the triangle with clip-space
/// corners `clip`, from homogeneous coordinates (valid for clipped triangles
/// too): the perspective-correct weights `b` solve `Σ b_i (x_i − p_x w_i) = 0`,
/// `Σ b_i (y_i − p_y w_i) = 0`, `Σ b_i = 1` with `p` in normalized device
/// coordinates; the screen-space weights are `∝ b_i w_i`.
fn weights_at(clip: [Vec4; 3], window: Vec2, viewport: Vec2) -> Weights {
    let ndc = window / viewport * 2.0 - 1.0;
    let rx = Vec3::new(clip[0].x - ndc.x * clip[0].w, clip[1].x - ndc.x * clip[1].w, clip[2].x - ndc.x * clip[2].w);
    let ry = Vec3::new(clip[0].y - ndc.y * clip[0].w, clip[1].y - ndc.y * clip[1].w, clip[2].y - ndc.y * clip[2].w);
    let b = rx.cross(ry);
    let b = b / (b.x + b.y + b.z);
    let s = b * Vec3::new(clip[0].w, clip[1].w, clip[2].w);
    let s = s / (s.x + s.y + s.z);
    Weights { screen: s.to_array(), perspective: b.to_array(), differences: [[0.0; 3]; 2] }
}
