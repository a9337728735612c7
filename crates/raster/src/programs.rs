//! The chapter's shading models as programs on the [`pipeline`](crate::pipeline).
//!
//! Each program is a faithful transcription of the chapter's shaders, with the
//! lighting itself left to `shadelab_light` (so no program re-derives a
//! formula). Where the work happens is the whole point (the chapter's table):
//!
//! | program | vertex stage | interpolated | fragment stage |
//! | --- | --- | --- | --- |
//! | [`PerVertex`] flat (Figure 6.3) | lighting | colour, `flat` (provoking vertex) | applies colour |
//! | [`PerVertex`] smooth (Figure 6.4) | lighting | colour, `smooth` | applies colour |
//! | [`PerVertex`] fixed-function | OpenGL's lighting | colour, `smooth` | applies colour |
//! | [`Phong`] (Figures 6.5, 6.6; exercise 4's `spotads`) | setup | normal and eye position | lighting |
//! | [`Spot`] (Figure 6.2) | diffuse intensity | intensity, normal and eye position | spot factor, lighting |
//! | [`Anisotropic`] (Figure 6.7) | setup | normal, tangent, eye position | lighting |
//! | [`Exact`] | setup | object position and patch parameters | exact normal, lighting |
//! | [`Textured`] around any of them | theirs, and `gl_MultiTexCoord0` | theirs, and the texture coordinate with its derivatives | theirs, times the texel |
//!
//! Per-vertex colours are clamped before interpolation (OpenGL 2.1 §2.14.8),
//! which [`shadelab_light::shade`] already does. Two-sided lighting:
//! per-vertex programs light both sides at each vertex and the fragment picks
//! by facing, as OpenGL's front and back colours; per-fragment programs flip
//! the interpolated normal of back faces.

use glam::{Mat3, Mat4, Vec3, Vec4, Vec4Swizzles};
use shadelab_geometry::Mesh;
use shadelab_light::batch::{Lanes3, shade_batch};
use shadelab_light::{
    Light, LightModel, Materials, Rules, SurfacePoint, breakdown, light_vector, shade, shade_separate,
};

use crate::detail::{Detail, Evaluation, Explain, Site, Stage, TextureLookup};
use crate::pipeline::clip::ClipVertex;
use crate::pipeline::{Derivatives, Flat, Fragment, LANES, PipelineProgram, Smooth};
use crate::texture::{Sample as _, Sampled, SamplerState};

/// The built-in uniforms every program reads: GLSL's `uModelViewMatrix`,
/// `uProjectionMatrix`, `uModelViewProjectionMatrix`, `uNormalMatrix`,
/// `uFrontMaterial`/`uBackMaterial`, `uLightSource[i]` and `uLightModel`,
/// with the mesh's attributes (`aVertex`, `aNormal`, `aTangent`, …).
#[derive(Debug, Clone, Copy)]
pub struct Uniforms<'a> {
    /// The mesh drawn.
    pub mesh: &'a Mesh,
    /// Object → eye (`uModelViewMatrix`).
    pub model_view: Mat4,
    /// Eye → clip, OpenGL's clip space (`uProjectionMatrix`).
    pub projection: Mat4,
    /// `projection · model_view` (`uModelViewProjectionMatrix`).
    pub model_view_projection: Mat4,
    /// Inverse transpose of the model-view's upper 3×3 (`uNormalMatrix`).
    pub normal_matrix: Mat3,
    /// Front and back materials.
    pub materials: &'a Materials,
    /// The lights, in eye space.
    pub lights: &'a [Light],
    /// The light model.
    pub light_model: &'a LightModel,
    /// Specular choice and ambient rule.
    pub rules: Rules,
}

impl<'a> Uniforms<'a> {
    /// The uniforms of one object, with the derived matrices computed as
    /// OpenGL derives them.
    pub fn new(
        mesh: &'a Mesh,
        model_view: Mat4,
        projection: Mat4,
        materials: &'a Materials,
        lights: &'a [Light],
        light_model: &'a LightModel,
        rules: Rules,
    ) -> Uniforms<'a> {
        Uniforms {
            mesh,
            model_view,
            projection,
            model_view_projection: projection * model_view,
            normal_matrix: normal_matrix(model_view),
            materials,
            lights,
            light_model,
            rules,
        }
    }

    /// `gl_Position = uModelViewProjectionMatrix * aVertex`.
    #[inline]
    fn clip_position(&self, i: usize) -> Vec4 {
        self.model_view_projection * self.mesh.positions[i].extend(1.0)
    }

    /// `(uModelViewMatrix * aVertex).xyz`.
    #[inline]
    fn eye_position(&self, i: usize) -> Vec3 {
        (self.model_view * self.mesh.positions[i].extend(1.0)).xyz()
    }

    /// `normalize(uNormalMatrix * aNormal)`.
    #[inline]
    fn eye_normal(&self, i: usize) -> Vec3 {
        (self.normal_matrix * self.mesh.normals[i]).normalize_or_zero()
    }

    /// Lights a point on the given side.
    #[inline]
    fn light(&self, point: SurfacePoint, front_facing: bool) -> Vec4 {
        let (normal, material) = self.light_model.orient(point.normal, front_facing, self.materials);
        shade(&SurfacePoint { normal, ..point }, material, self.lights, self.light_model, self.rules)
    }

    /// [`light`](Self::light) of `count` points (at most [`LANES`]) at
    /// once, point `i` being `point(i)`: eye position, normal, front-facing
    /// (`shadelab_light::batch`: the same colours to the bit), or `None`
    /// where the batch does not apply (its lights or rules, faces lit from
    /// both sides in one batch, the specular kept apart).
    #[inline(always)]
    fn light_batch(&self, count: usize, point: impl Fn(usize) -> (Vec3, Vec3, bool)) -> Option<[Vec4; LANES]> {
        let model = self.light_model;
        if count == 0 || model.separate_specular {
            return None;
        }
        let back = model.lights_back(point(0).2);
        let (mut position, mut normal) = (Lanes3::default(), Lanes3::default());
        for i in 0..LANES {
            // Lanes past the points repeat the first (their colours unread).
            let (at, n, front) = point(if i < count { i } else { 0 });
            if model.lights_back(front) != back {
                return None;
            }
            let (n, _) = model.orient(n, front, self.materials);
            position.set(i, at);
            normal.set(i, n);
        }
        let material = if back { &self.materials.back } else { &self.materials.front };
        shade_batch(&position, &normal, material, self.lights, model, self.rules)
    }

    /// [`light`](Self::light) as primary and secondary colour
    /// ([`shade_separate`]: the specular apart under separate specular).
    #[inline]
    fn light_separate(&self, point: SurfacePoint, front_facing: bool) -> (Vec4, Vec4) {
        let (normal, material) = self.light_model.orient(point.normal, front_facing, self.materials);
        shade_separate(&SurfacePoint { normal, ..point }, material, self.lights, self.light_model, self.rules)
    }

    /// [`light`](Self::light) with every term kept, for `explain`: the same
    /// orientation and the same evaluation, so the colours agree to the bit.
    fn evaluate(&self, stage: Stage, weight: f32, point: SurfacePoint, front: bool) -> Evaluation {
        let (oriented, material) = self.light_model.orient(point.normal, front, self.materials);
        let lit = SurfacePoint { normal: oriented, ..point };
        let breakdown = breakdown(&lit, material, self.lights, self.light_model, self.rules);
        Evaluation { stage, weight, point, front: !self.light_model.lights_back(front), breakdown }
    }

    /// The per-vertex evaluations behind an interpolated colour: each corner
    /// lit on `front`, weighted as `flat` or `smooth` interpolation weights it.
    fn vertex_evaluations(&self, site: &Site, corners: [u32; 3], flat: bool, front: bool) -> Vec<Evaluation> {
        (0..3)
            .map(|k| {
                let weight = if flat { f32::from(u8::from(k == site.provoking)) } else { site.weights.perspective[k] };
                let i = corners[k] as usize;
                let point = SurfacePoint::new(self.eye_position(i), self.eye_normal(i), Vec3::ZERO);
                self.evaluate(Stage::Vertex(corners[k]), weight, point, front)
            })
            .collect()
    }
}

/// The normal matrix: the inverse transpose of the upper 3×3 of the
/// model-view (OpenGL 2.1 §2.11.3). A singular matrix gives its transpose-free
/// upper 3×3 (normals still renormalized), never NaN.
pub fn normal_matrix(model_view: Mat4) -> Mat3 {
    let m = Mat3::from_mat4(model_view);
    if m.determinant().abs() > f32::MIN_POSITIVE { m.inverse().transpose() } else { m }
}

/// How a per-vertex colour crosses the triangle.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VertexColors {
    /// `flat`: the provoking vertex's colour (Figure 6.3).
    Flat,
    /// `smooth`: Gouraud shading (Figure 6.4).
    Smooth,
}

/// Per-vertex lighting (the chapter's flat and smooth shading, and
/// fixed-function OpenGL): the vertex stage lights the vertex, the rasterizer
/// interpolates the colour. Generic over the colour varying, [`Flat`] or
/// [`Smooth`], and over the secondary colour: none (`()`), or the same kind
/// of varying for separate specular ([`LightModel::separate_specular`]: the
/// specular sum apart, added after texturing). Use [`PerVertex::flat`] or
/// [`PerVertex::smooth`], and [`PerVertex::separate`] for the secondary colour.
#[derive(Debug, Clone, Copy)]
pub struct PerVertex<'a, C, S = ()> {
    uniforms: Uniforms<'a>,
    _colour: std::marker::PhantomData<(C, S)>,
}

impl<'a> PerVertex<'a, Flat<Vec4>> {
    /// Flat shading: the colour lit at the provoking vertex, with its normal.
    pub fn flat(uniforms: Uniforms<'a>) -> Self {
        PerVertex { uniforms, _colour: std::marker::PhantomData }
    }
}

impl<'a> PerVertex<'a, Smooth<Vec4>> {
    /// Smooth (Gouraud) shading: the colour lit at each vertex, interpolated.
    pub fn smooth(uniforms: Uniforms<'a>) -> Self {
        PerVertex { uniforms, _colour: std::marker::PhantomData }
    }
}

impl<'a, C: ColourVarying> PerVertex<'a, C> {
    /// The same program carrying a secondary colour, the specular sum under
    /// separate specular (black when the light model does not separate it).
    pub fn separate(self) -> PerVertex<'a, C, C> {
        PerVertex { uniforms: self.uniforms, _colour: std::marker::PhantomData }
    }
}

/// A per-vertex program's secondary colour varying: none (`()`), or a
/// [`ColourVarying`].
pub trait SecondaryColour: crate::Varyings {
    /// Whether there is one (then the vertex stage lights with
    /// [`shade_separate`]).
    const SEPARATE: bool;
    /// Wraps a colour (dropped by `()`).
    fn wrap_secondary(c: Vec4) -> Self;
    /// Unwraps it (black for `()`).
    fn secondary(&self) -> Vec4;
}

impl SecondaryColour for () {
    const SEPARATE: bool = false;
    fn wrap_secondary(_: Vec4) -> Self {}
    fn secondary(&self) -> Vec4 {
        Vec4::ZERO
    }
}

impl<C: ColourVarying> SecondaryColour for C {
    const SEPARATE: bool = true;
    fn wrap_secondary(c: Vec4) -> Self {
        C::wrap(c)
    }
    fn secondary(&self) -> Vec4 {
        self.colour()
    }
}

/// A colour varying: [`Flat`] or [`Smooth`] around a `Vec4`.
pub trait ColourVarying: crate::Varyings {
    /// Whether the colour is the provoking vertex's (`flat`).
    const FLAT: bool;
    /// Wraps a colour.
    fn wrap(c: Vec4) -> Self;
    /// Unwraps it.
    fn colour(&self) -> Vec4;
}

impl ColourVarying for Flat<Vec4> {
    const FLAT: bool = true;
    fn wrap(c: Vec4) -> Self {
        Flat(c)
    }
    fn colour(&self) -> Vec4 {
        self.0
    }
}

impl ColourVarying for Smooth<Vec4> {
    const FLAT: bool = false;
    fn wrap(c: Vec4) -> Self {
        Smooth(c)
    }
    fn colour(&self) -> Vec4 {
        self.0
    }
}

/// A per-vertex program's colours: front and back, each primary and
/// secondary (`vColor`, `vBackColor`, `vSecondaryColor`,
/// `vBackSecondaryColor`).
pub type VertexColours<C, S> = ((C, S), (C, S));

impl<C: ColourVarying, S: SecondaryColour> PerVertex<'_, C, S> {
    /// The colours lit at a vertex on one side.
    fn colours(&self, point: SurfacePoint, front: bool) -> (C, S) {
        let u = &self.uniforms;
        if S::SEPARATE {
            let (primary, secondary) = u.light_separate(point, front);
            (C::wrap(primary), S::wrap_secondary(secondary))
        } else {
            (C::wrap(u.light(point, front)), S::wrap_secondary(Vec4::ZERO))
        }
    }
}

impl<C: ColourVarying, S: SecondaryColour> PipelineProgram for PerVertex<'_, C, S> {
    type Varyings = VertexColours<C, S>;
    const MAY_DISCARD: bool = false;

    fn vertex(&self, index: u32) -> (Vec4, VertexColours<C, S>) {
        let i = index as usize;
        let u = &self.uniforms;
        let point = SurfacePoint::new(u.eye_position(i), u.eye_normal(i), Vec3::ZERO);
        let front = self.colours(point, true);
        let back = if u.light_model.two_sided { self.colours(point, false) } else { front };
        (u.clip_position(i), (front, back))
    }

    /// Lit [`LANES`] vertices at a time (`shadelab_light::batch`, the same
    /// colours to the bit) where the batch applies: no secondary colour,
    /// and lights and rules it handles.
    fn vertex_batch(&self, first: u32, out: &mut [ClipVertex<VertexColours<C, S>>]) {
        let u = &self.uniforms;
        let count = out.len().min(LANES);
        let eye: [(Vec3, Vec3); LANES] = std::array::from_fn(|k| {
            let i = first as usize + k.min(count - 1);
            (u.eye_position(i), u.eye_normal(i))
        });
        let lit = |front: bool| {
            if S::SEPARATE { None } else { u.light_batch(count, |i| (eye[i].0, eye[i].1, front)) }
        };
        let lit_front = lit(true);
        let lit_back = if u.light_model.two_sided { lit(false) } else { lit_front };
        let (Some(lit_front), Some(lit_back)) = (lit_front, lit_back) else {
            return crate::pipeline::vertex_each(self, first, out);
        };
        let colours = |c: Vec4| (C::wrap(c), S::wrap_secondary(Vec4::ZERO));
        for (k, vertex) in out.iter_mut().enumerate() {
            let position = u.clip_position(first as usize + k);
            *vertex = ClipVertex { position, varyings: (colours(lit_front[k]), colours(lit_back[k])) };
        }
    }

    fn fragment(&self, fragment: &Fragment, varyings: &VertexColours<C, S>) -> Option<Vec4> {
        let (primary, secondary) = self.fragment_parts(fragment, varyings)?;
        Some(colour_sum(primary, secondary))
    }

    fn fragment_parts(&self, fragment: &Fragment, (front, back): &VertexColours<C, S>) -> Option<(Vec4, Vec4)> {
        let (primary, secondary) = if fragment.front_facing { front } else { back };
        Some((primary.colour(), secondary.secondary()))
    }
}

/// OpenGL's colour sum (OpenGL 2.1 §3.11): the secondary colour added to
/// the (textured) primary one, clamped to [0, 1]. Without a secondary
/// colour it is the primary colour unchanged.
#[inline]
pub fn colour_sum(primary: Vec4, secondary: Vec4) -> Vec4 {
    if secondary == Vec4::ZERO { primary } else { (primary + secondary).clamp(Vec4::ZERO, Vec4::ONE) }
}

/// Phong shading (Figure 6.5): the vertex stage passes the eye-space normal
/// and position (`vNormal`, `vECpos`), the fragment stage renormalizes the
/// normal and evaluates the lighting. With a spot light in the state this is
/// also exercise 4's spot-light program (`spotads`): the whole ADS function
/// and the spot factor, hard or fuzzy, evaluated per fragment.
#[derive(Debug, Clone, Copy)]
pub struct Phong<'a> {
    /// The uniforms.
    pub uniforms: Uniforms<'a>,
}

impl PipelineProgram for Phong<'_> {
    /// `vNormal`, `vECpos`.
    type Varyings = (Smooth<Vec3>, Smooth<Vec3>);
    const MAY_DISCARD: bool = false;
    const BATCHES: bool = true;

    fn vertex(&self, index: u32) -> (Vec4, Self::Varyings) {
        let i = index as usize;
        let u = &self.uniforms;
        (u.clip_position(i), (Smooth(u.eye_normal(i)), Smooth(u.eye_position(i))))
    }

    fn fragment(&self, fragment: &Fragment, (normal, position): &Self::Varyings) -> Option<Vec4> {
        Some(self.uniforms.light(SurfacePoint::new(position.0, normal.0, Vec3::ZERO), fragment.front_facing))
    }

    fn fragment_batch(&self, fragments: &[Fragment], varyings: &[Self::Varyings], colours: &mut [Option<Vec4>]) {
        let count = fragments.len().min(varyings.len()).min(LANES);
        let point = |i: usize| (varyings[i].1.0, varyings[i].0.0, fragments[i].front_facing);
        match self.uniforms.light_batch(count, point) {
            Some(lit) => colours.iter_mut().zip(lit).for_each(|(c, lit)| *c = Some(lit)),
            None => crate::pipeline::fragment_each(self, fragments, varyings, colours),
        }
    }
}

/// The chapter's spot-light program (Figure 6.2): the vertex stage lights
/// diffusely (`vLightIntensity = max(N·L, 0)` toward the spot light, front
/// and back) and passes the eye-space position and normal; the fragment stage
/// computes the spot factor, hard or the fuzzy smoothstep edge, at each
/// fragment and sums the ADS terms with the interpolated diffuse intensity.
/// The chapter's program has no specular ("we omit the specular contribution
/// in this case"): its `uKs` is 0 unless the `PipelineProgram` line sets it, and a
/// highlight then is the per-fragment one of `spotads`'s. The spot light is
/// the first light (the `spot` program has exactly one).
#[derive(Debug, Clone, Copy)]
pub struct Spot<'a> {
    /// The uniforms.
    pub uniforms: Uniforms<'a>,
}

impl Spot<'_> {
    /// `max(N·L, 0)` toward the first light at a vertex, on the given side.
    fn light_intensity(&self, position: Vec3, normal: Vec3, front: bool) -> f32 {
        let u = &self.uniforms;
        let (normal, _) = u.light_model.orient(normal, front, u.materials);
        u.lights.first().map_or(0.0, |light| shadelab_light::terms::lambert(normal, light_vector(light, position).0))
    }

    fn point(
        &self,
        (front, back, normal, position): &<Self as PipelineProgram>::Varyings,
        front_facing: bool,
    ) -> SurfacePoint {
        let intensity = if front_facing { front.0 } else { back.0 };
        SurfacePoint { diffuse_cosine: Some(intensity), ..SurfacePoint::new(position.0, normal.0, Vec3::ZERO) }
    }
}

impl PipelineProgram for Spot<'_> {
    /// `vLightIntensity`, `vBackLightIntensity`, `vNormal`, `vECpos`.
    type Varyings = (Smooth<f32>, Smooth<f32>, Smooth<Vec3>, Smooth<Vec3>);
    const MAY_DISCARD: bool = false;

    fn vertex(&self, index: u32) -> (Vec4, Self::Varyings) {
        let i = index as usize;
        let u = &self.uniforms;
        let (position, normal) = (u.eye_position(i), u.eye_normal(i));
        let front = self.light_intensity(position, normal, true);
        let back = if u.light_model.two_sided { self.light_intensity(position, normal, false) } else { front };
        (u.clip_position(i), (Smooth(front), Smooth(back), Smooth(normal), Smooth(position)))
    }

    fn fragment(&self, fragment: &Fragment, varyings: &Self::Varyings) -> Option<Vec4> {
        Some(self.uniforms.light(self.point(varyings, fragment.front_facing), fragment.front_facing))
    }
}

/// Anisotropic shading (Figure 6.7): Phong's varyings plus the eye-space
/// tangent (`uModelViewMatrix * aTangent`: tangents transform with the
/// model-view, normals with its inverse transpose). The specular term is the
/// rules' anisotropic one; a mesh without tangents gets no highlight.
#[derive(Debug, Clone, Copy)]
pub struct Anisotropic<'a> {
    /// The uniforms.
    pub uniforms: Uniforms<'a>,
}

impl PipelineProgram for Anisotropic<'_> {
    /// `vNormal`, `vTangent`, `vECpos`.
    type Varyings = (Smooth<Vec3>, Smooth<Vec3>, Smooth<Vec3>);
    const MAY_DISCARD: bool = false;

    fn vertex(&self, index: u32) -> (Vec4, Self::Varyings) {
        let i = index as usize;
        let u = &self.uniforms;
        let tangent = u.mesh.tangents.as_ref().and_then(|t| t.get(i)).copied().unwrap_or(Vec3::ZERO);
        let tangent = (Mat3::from_mat4(u.model_view) * tangent).normalize_or_zero();
        (u.clip_position(i), (Smooth(u.eye_normal(i)), Smooth(tangent), Smooth(u.eye_position(i))))
    }

    fn fragment(&self, fragment: &Fragment, (normal, tangent, position): &Self::Varyings) -> Option<Vec4> {
        Some(self.uniforms.light(SurfacePoint::new(position.0, normal.0, tangent.0), fragment.front_facing))
    }
}

/// Exact shading (the chapter's "exact normals at each pixel"): the fragment
/// stage asks the mesh's analytic surface for the normal at the interpolated
/// object-space point (and, for Bézier patches, parameters), instead of
/// interpolating vertex normals. A mesh without an analytic surface falls
/// back to the interpolated normal, which is then Phong shading.
#[derive(Debug, Clone, Copy)]
pub struct Exact<'a> {
    /// The uniforms.
    pub uniforms: Uniforms<'a>,
}

impl PipelineProgram for Exact<'_> {
    /// Object position, patch (u, v), patch index, interpolated eye normal,
    /// eye position.
    type Varyings = (Smooth<Vec3>, Smooth<glam::Vec2>, Flat<u32>, Smooth<Vec3>, Smooth<Vec3>);
    const MAY_DISCARD: bool = false;

    fn vertex(&self, index: u32) -> (Vec4, Self::Varyings) {
        let i = index as usize;
        let u = &self.uniforms;
        let mesh = u.mesh;
        let uv = mesh.tex_coords.get(i).copied().unwrap_or_default();
        let patch = mesh.patches.get(i).copied().unwrap_or(0);
        let varyings =
            (Smooth(mesh.positions[i]), Smooth(uv), Flat(patch), Smooth(u.eye_normal(i)), Smooth(u.eye_position(i)));
        (u.clip_position(i), varyings)
    }

    fn fragment(&self, fragment: &Fragment, v: &Self::Varyings) -> Option<Vec4> {
        Some(self.uniforms.light(SurfacePoint::new(v.4.0, self.normal(v), Vec3::ZERO), fragment.front_facing))
    }
}

impl Exact<'_> {
    /// The eye-space normal: the analytic surface's at the object-space point
    /// (through the normal matrix), else the interpolated one.
    fn normal(&self, (object, uv, patch, interpolated, _): &<Self as PipelineProgram>::Varyings) -> Vec3 {
        let u = &self.uniforms;
        match &u.mesh.surface {
            Some(surface) => u.normal_matrix * surface.normal_at(object.0, uv.0, patch.0),
            None => interpolated.0,
        }
    }
}

/// Wireframe drawing (`WireTeapot`): each triangle is drawn whole, and the
/// fragment stage keeps only fragments within half a line width of an edge.
/// The vertex stage gives each corner its window-space distance to the
/// opposite edge (a `noperspective` varying, so the interpolated values are
/// exact pixel distances to the three edges); the colour is lit per vertex.
#[derive(Debug, Clone)]
pub struct Wireframe<'a> {
    uniforms: Uniforms<'a>,
    viewport: glam::Vec2,
    /// `0, 1, 2, …`: the mesh is drawn de-indexed, one vertex per corner.
    corners: Vec<u32>,
    /// Line width in pixels.
    pub width: f32,
}

impl<'a> Wireframe<'a> {
    /// Wireframe of the uniforms' mesh for a viewport of `width × height`
    /// pixels, with lines one pixel wide.
    pub fn new(uniforms: Uniforms<'a>, width: u32, height: u32) -> Self {
        let corners = (0..(uniforms.mesh.indices.len() / 3 * 3) as u32).collect();
        Wireframe { uniforms, viewport: glam::Vec2::new(width as f32, height as f32), corners, width: 1.0 }
    }

    /// The de-indexed corner list to draw with.
    pub fn corners(&self) -> &[u32] {
        &self.corners
    }

    fn window(&self, clip: Vec4) -> glam::Vec2 {
        (glam::Vec2::new(clip.x, clip.y) / clip.w + 1.0) * 0.5 * self.viewport
    }
}

impl PipelineProgram for Wireframe<'_> {
    /// Distances to the three edges, and the lit colour.
    type Varyings = (crate::NoPerspective<Vec3>, Smooth<Vec4>);

    fn vertex(&self, corner: u32) -> (Vec4, Self::Varyings) {
        let u = &self.uniforms;
        let triangle = corner as usize / 3 * 3;
        let k = corner as usize % 3;
        let index = |c: usize| u.mesh.indices[triangle + c] as usize;
        let i = index(k);
        let clip = u.clip_position(i);
        // Height of this corner over the opposite edge, in pixels; corners
        // behind the eye (w ≤ 0) draw no lines rather than wrong ones.
        let w = [0, 1, 2].map(|c| u.clip_position(index(c)));
        let mut distance = Vec3::ZERO;
        if w.iter().all(|p| p.w > 0.0) {
            let p = w.map(|c| self.window(c));
            let (a, b) = (p[(k + 1) % 3], p[(k + 2) % 3]);
            let twice_area = (b - a).perp_dot(p[k] - a).abs();
            distance[k] = twice_area / (b - a).length().max(f32::MIN_POSITIVE);
        } else {
            distance[k] = f32::MAX;
        }
        let colour = u.light(SurfacePoint::new(u.eye_position(i), u.eye_normal(i), Vec3::ZERO), true);
        (clip, (crate::NoPerspective(distance), Smooth(colour)))
    }

    fn fragment(&self, _: &Fragment, (distance, colour): &Self::Varyings) -> Option<Vec4> {
        (distance.0.min_element() <= 0.5 * self.width).then_some(colour.0)
    }
}

/// A program textured as OpenGL's fixed function textures with
/// `GL_MODULATE` (OpenGL 2.1 §3.13, Table 3.22: C = C_f·C_t, A = A_f·A_t):
/// the program's colour times the texel of a 2D texture at the mesh's
/// texture coordinate (`gl_MultiTexCoord0`; (0, 0) on a mesh without
/// them), sampled as glman samples ([`SamplerState::GLMAN`], or clamped to
/// the edge for a texture loaded after `Clamp`) with the
/// level of detail from the coordinate's screen-space derivatives.
#[derive(Debug, Clone, Copy)]
pub struct Textured<'a, P> {
    /// The program textured.
    pub program: P,
    /// The texture.
    pub texture: &'a Sampled,
    /// How it is sampled: glman's state, clamped to the edge after `Clamp`.
    pub state: SamplerState,
    /// Its texture unit (for `explain`).
    pub unit: u32,
    /// The mesh's texture coordinates, by mesh vertex.
    pub tex_coords: &'a [glam::Vec2],
}

impl<P: Explain> Textured<'_, P> {
    fn lookup(&self, st: &Derivatives<glam::Vec2>) -> TextureLookup {
        let lod = self.texture.lod(st.dx.extend(0.0), st.dy.extend(0.0));
        let texel = self.texture.sample(&self.state, st.value.extend(0.0), lod);
        TextureLookup { unit: self.unit, st: st.value, lod, texel, parts: (Vec4::ONE, Vec4::ZERO) }
    }
}

impl<P: Explain> PipelineProgram for Textured<'_, P> {
    /// The program's, and `vST` with its derivatives.
    type Varyings = (P::Varyings, Derivatives<glam::Vec2>);
    const MAY_DISCARD: bool = P::MAY_DISCARD;

    fn vertex(&self, index: u32) -> (Vec4, Self::Varyings) {
        let (clip, varyings) = self.program.vertex(index);
        let st = self.tex_coords.get(self.program.mesh_vertex(index) as usize).copied().unwrap_or_default();
        (clip, (varyings, Derivatives::new(st)))
    }

    fn fragment(&self, fragment: &Fragment, (varyings, st): &Self::Varyings) -> Option<Vec4> {
        let (primary, secondary) = self.program.fragment_parts(fragment, varyings)?;
        Some(colour_sum(primary * self.lookup(st).texel, secondary))
    }
}

impl<P: Explain> Explain for Textured<'_, P> {
    fn explain(&self, site: &Site, (varyings, st): &Self::Varyings) -> Detail {
        let mut detail = self.program.explain(site, varyings);
        detail.varyings.push(("vST", st.value.to_array().to_vec()));
        let parts = self.program.fragment_parts(&site.fragment, varyings).unwrap_or_default();
        detail.texture = Some(TextureLookup { parts, ..self.lookup(st) });
        detail
    }

    fn mesh_vertex(&self, index: u32) -> u32 {
        self.program.mesh_vertex(index)
    }
}

impl<C: ColourVarying, S: SecondaryColour> Explain for PerVertex<'_, C, S> {
    fn explain(&self, site: &Site, (front, back): &VertexColours<C, S>) -> Detail {
        let u = &self.uniforms;
        let mut varyings = vec![("vColor", front.0.colour().to_array().to_vec())];
        if u.light_model.two_sided {
            varyings.push(("vBackColor", back.0.colour().to_array().to_vec()));
        }
        if S::SEPARATE {
            varyings.push(("vSecondaryColor", front.1.secondary().to_array().to_vec()));
            if u.light_model.two_sided {
                varyings.push(("vBackSecondaryColor", back.1.secondary().to_array().to_vec()));
            }
        }
        let side = !u.light_model.lights_back(site.fragment.front_facing);
        Detail { varyings, evaluations: u.vertex_evaluations(site, site.vertices, C::FLAT, side), ..Detail::default() }
    }
}

impl Explain for Phong<'_> {
    fn explain(&self, site: &Site, (normal, position): &Self::Varyings) -> Detail {
        let evaluation = self.uniforms.evaluate(
            Stage::Fragment,
            1.0,
            SurfacePoint::new(position.0, normal.0, Vec3::ZERO),
            site.fragment.front_facing,
        );
        Detail {
            varyings: vec![("vNormal", normal.0.to_array().to_vec()), ("vECpos", position.0.to_array().to_vec())],
            evaluations: vec![evaluation],
            ..Detail::default()
        }
    }
}

impl Explain for Spot<'_> {
    fn explain(&self, site: &Site, varyings: &Self::Varyings) -> Detail {
        let front = site.fragment.front_facing;
        let evaluation = self.uniforms.evaluate(Stage::Fragment, 1.0, self.point(varyings, front), front);
        let (intensity, back, normal, position) = varyings;
        let mut named = vec![("vLightIntensity", vec![intensity.0])];
        if self.uniforms.light_model.two_sided {
            named.push(("vBackLightIntensity", vec![back.0]));
        }
        named.push(("vNormal", normal.0.to_array().to_vec()));
        named.push(("vECpos", position.0.to_array().to_vec()));
        Detail { varyings: named, evaluations: vec![evaluation], ..Detail::default() }
    }
}

impl Explain for Anisotropic<'_> {
    fn explain(&self, site: &Site, (normal, tangent, position): &Self::Varyings) -> Detail {
        let evaluation = self.uniforms.evaluate(
            Stage::Fragment,
            1.0,
            SurfacePoint::new(position.0, normal.0, tangent.0),
            site.fragment.front_facing,
        );
        Detail {
            varyings: vec![
                ("vNormal", normal.0.to_array().to_vec()),
                ("vTangent", tangent.0.to_array().to_vec()),
                ("vECpos", position.0.to_array().to_vec()),
            ],
            evaluations: vec![evaluation],
            ..Detail::default()
        }
    }
}

impl Explain for Exact<'_> {
    fn explain(&self, site: &Site, v: &Self::Varyings) -> Detail {
        let (object, uv, patch, interpolated, position) = v;
        let point = SurfacePoint::new(position.0, self.normal(v), Vec3::ZERO);
        let evaluation = self.uniforms.evaluate(Stage::Fragment, 1.0, point, site.fragment.front_facing);
        Detail {
            varyings: vec![
                ("vMCposition", object.0.to_array().to_vec()),
                ("vST", uv.0.to_array().to_vec()),
                ("vPatch", vec![patch.0 as f32]),
                ("vNormal", interpolated.0.to_array().to_vec()),
                ("vECpos", position.0.to_array().to_vec()),
            ],
            evaluations: vec![evaluation],
            ..Detail::default()
        }
    }
}

impl Explain for Wireframe<'_> {
    fn explain(&self, site: &Site, (distance, colour): &Self::Varyings) -> Detail {
        let corners = site.vertices.map(|c| self.mesh_vertex(c));
        Detail {
            varyings: vec![("vEdgeDistance", distance.0.to_array().to_vec()), ("vColor", colour.0.to_array().to_vec())],
            evaluations: self.uniforms.vertex_evaluations(site, corners, false, true),
            ..Detail::default()
        }
    }

    fn mesh_vertex(&self, corner: u32) -> u32 {
        self.uniforms.mesh.indices[corner as usize]
    }
}
