//! The user's GLSL on the CPU: each object drawn with a `Program` of the
//! user's shaders runs them through [`shadelab_interp`], on the same
//! pipeline as the built-in programs (clipping, OpenGL's provoking vertex,
//! the top-left rule, the depth test, glman's blending).
//!
//! # One draw
//!
//! The program is translated as the GPU renderer translates it
//! ([`shadelab_glsl::translate`]), and run with the same resources: the
//! state block (binding 0, [`StateBlock`], the viewport in target pixels and
//! the supersampling factor), the user block packed from the `PipelineProgram`
//! line (binding 1), both from `shadelab_render::blocks`, the textures its
//! samplers find by glman's rules (`shadelab_render::units`), the mesh's attributes at their locations
//! (a mesh without one gives OpenGL's current value: the object's colour
//! for `gl_Color`, zeros else, completed to (0, 0, 0, 1)).
//!
//! The vertex stage runs once per vertex. Its clip position is wgpu's (the
//! translator maps depth to [0, 1]); the pipeline takes OpenGL's, `z = 2z′
//! − w`. Its outputs become [`UserVaryings`], each float interpolated by
//! the fragment shader's qualifier, plus 1/w (window-linear) for
//! `gl_FragCoord.w`. The fragment stage sees wgpu's `gl_FragCoord` (origin
//! top left, y down, in target pixels) as the translated module expects.
//! Every draw blends, as the GPU's does (the user's alpha is unknown
//! beforehand), so every fragment that passes the depth test is shaded in
//! order.
//!
//! # Derivatives
//!
//! A fragment shader that takes derivatives (`dFdx`, `dFdy`, `fwidth`,
//! `texture` with its implicit level of detail) runs with its quad
//! neighbours ([`shadelab_interp::Quad`]), paired as a GPU pairs them: a
//! fragment at an even x with the one to its right, at an odd x with the
//! one to its left, and likewise along y. A neighbour's varyings are the
//! fragment's plus (or minus) the rasterizer's per-pixel differences. A
//! shader whose only derivatives are texture levels of detail, on textures
//! of one level and one filter (render targets), runs alone: the level
//! changes nothing there.
//!
//! # Geometry and tessellation shaders
//!
//! The translator makes compute shaders of the stages before the
//! rasterizer; the `stages` module runs them here on the GPU renderer's
//! buffers, and the draw reads the vertices they made (a `Feed`).
//!
//! # What only the GPU runs
//!
//! `gl_ClipDistance`, and points and lines (wire shapes
//! drawn with the user's GLSL, geometry shaders emitting them, isolines):
//! each is a [`RenderError`] naming the program and saying to use the GPU
//! renderer.

mod stages;
mod textures;
mod trace;
mod varyings;

use std::sync::Mutex;

use glam::{Vec2, Vec4};
use naga::{Binding, BuiltIn, ScalarKind, ShaderStage, TypeInner};
use shadelab_glsl::AttributeKind;
use shadelab_glsl::state::StateBlock;
use shadelab_interp::{Derivatives, Interpreter, Neighbour, Outcome, Quad, Scalar, Value, Vector};
use shadelab_light::Rules;
use shadelab_render::RenderError;
use shadelab_render::blocks::{state_block, user_block};
use shadelab_scene::{Object, ProgramId};

use crate::detail::{Detail, Explain, Site};
use crate::pass::{DrawContext, Pass};
use crate::pipeline::{DrawStats, Fragment, PipelineProgram};

pub use textures::{Bound, CpuTextures, Texels};
pub use varyings::{MAX_VARYING_FLOATS, UserVaryings};

/// What a draw's vertex stage reads: the object's mesh, or the vertices
/// the stages before it made ([`stages`]).
pub(crate) enum Feed<'a> {
    /// The mesh's attributes.
    Mesh(&'a Object),
    /// The inputs by location, and the read-only storage buffers the vertex
    /// stage reads (a tessellation evaluation shader's patch records).
    Given { attributes: Vec<(u32, VertexInput)>, buffers: Vec<(naga::ResourceBinding, Vec<u8>)> },
}

/// Where a vertex-stage input comes from.
#[derive(Debug, Clone)]
pub(crate) enum VertexInput {
    /// Per-vertex values (or one value for every vertex: a constant), of
    /// `components` floats each, or one `uint` when `integer`.
    Attribute { values: Vec<[f32; 4]>, components: usize, integer: bool },
    /// `gl_VertexID`.
    VertexIndex,
    /// `gl_InstanceID` (always 0: one instance).
    InstanceIndex,
}

/// Where a varying lies among the [`UserVaryings`] floats.
#[derive(Debug, Clone, Copy)]
struct Slot {
    location: u32,
    offset: usize,
    len: usize,
    /// The scalar kind (integers and booleans travel as bits).
    kind: ScalarKind,
}

/// What the vertex stage's outputs become.
enum VertexOutput {
    Position,
    Varying(Slot),
    Ignored,
}

/// What a fragment-stage input is.
enum FragmentInput {
    Varying(Slot),
    FragCoord,
    FrontFacing,
    PrimitiveIndex,
}

/// A draw of the user's GLSL, as a [`PipelineProgram`] of the pipeline. `L` is 3
/// when the fragment stage takes derivatives, else 1 ([`UserVaryings`]).
pub struct UserProgram<'a, const L: usize> {
    program: &'a shadelab_glsl::ShaderProgram,
    vertex: Interpreter<'a>,
    fragment: Interpreter<'a>,
    vertex_inputs: Vec<VertexInput>,
    vertex_outputs: Vec<VertexOutput>,
    fragment_inputs: Vec<FragmentInput>,
    /// The fragment output that is the colour (location 0).
    colour: usize,
    /// The fragment output that is `gl_FragDepth`, if the shader writes it.
    depth: Option<usize>,
    /// The layout of the varyings, all zero.
    template: UserVaryings<L>,
    /// The float that holds 1/w.
    inv_w: usize,
    /// The target's height, for wgpu's `gl_FragCoord.y`.
    height: f32,
    textures: &'a CpuTextures<'a>,
    /// The first error an invocation met: the draw's result.
    error: Mutex<Option<shadelab_glsl::Error>>,
    /// Whether one did: the draw's other invocations are skipped (a
    /// runaway loop in every fragment would take hours).
    failing: std::sync::atomic::AtomicBool,
    /// Whether the fragment stage may discard (the translated text has a
    /// `discard` wherever the user's has one).
    discards: bool,
}

/// The resources of one draw: the state and user blocks' bytes.
pub struct Blocks {
    state: StateBlock,
    user: Vec<u8>,
}

impl Blocks {
    /// The blocks `cx`'s object (drawn with scene program `p`) reads, in a
    /// pass of `viewport` pixels.
    pub(crate) fn new(
        cx: &DrawContext,
        p: ProgramId,
        program: &shadelab_glsl::ShaderProgram,
        viewport: Vec2,
    ) -> Result<Blocks, RenderError> {
        let state = state_block(cx.scene, cx.object(), cx.projection, viewport, Rules::OPENGL, cx.factor);
        let user = user_block(cx.scene, p, &program.reflection)?;
        Ok(Blocks { state, user })
    }

    /// The buffers by binding, as the interpreter takes them.
    pub(crate) fn buffers(&self) -> [(naga::ResourceBinding, &[u8]); 2] {
        let at = |binding| naga::ResourceBinding { group: 0, binding };
        [(at(shadelab_glsl::state::STATE_BINDING), self.state.as_bytes()), (at(1), &self.user)]
    }
}

impl<'a, const L: usize> UserProgram<'a, L> {
    /// The draw `draw` of `feed`, into a target `height` pixels high.
    pub(crate) fn new(
        draw: &'a UserDraw<'a>,
        feed: &'a Feed<'_>,
        height: u32,
    ) -> Result<UserProgram<'a, L>, RenderError> {
        let fail = |e: shadelab_interp::Error| draw.error(e);
        let (program, blocks) = (draw.program, &draw.blocks);
        let mut buffers = blocks.buffers().to_vec();
        if let Feed::Given { buffers: given, .. } = feed {
            buffers.extend(given.iter().map(|(binding, bytes)| (*binding, bytes.as_slice())));
        }
        let vertex = Interpreter::new(&program.vertex.module, ShaderStage::Vertex, &buffers).map_err(fail)?;
        let fragment = Interpreter::new(&program.fragment.module, ShaderStage::Fragment, &buffers).map_err(fail)?;
        let unsupported = |message: &str| draw.error(message);
        let vertex_inputs = vertex_inputs(&vertex, feed).map_err(|what| unsupported(&what))?;
        let (vertex_outputs, slots) = vertex_outputs(&vertex).map_err(|what| unsupported(&what))?;
        let (fragment_inputs, mut template) =
            fragment_inputs::<L>(&fragment, &slots).map_err(|what| unsupported(&what))?;
        let inv_w = usize::from(template.count);
        if inv_w >= MAX_VARYING_FLOATS {
            return Err(unsupported(&too_many_varyings()));
        }
        template.count += 1;
        template.linear |= 1 << inv_w;
        let (colour, depth) = fragment_outputs(&fragment);
        Ok(UserProgram {
            program,
            vertex,
            fragment,
            vertex_inputs,
            vertex_outputs,
            fragment_inputs,
            colour,
            depth,
            template,
            inv_w,
            height: height as f32,
            textures: &draw.textures,
            error: Mutex::new(None),
            failing: Default::default(),
            discards: program.fragment.glsl.contains("discard"),
        })
    }

    /// The draw's result: the first error an invocation met, in the user's
    /// file.
    pub fn finish(self) -> Result<(), shadelab_glsl::Error> {
        match self.error.into_inner().unwrap_or_else(|e| e.into_inner()) {
            Some(error) => Err(error),
            None => Ok(()),
        }
    }

    /// Whether an invocation of the draw met an error.
    fn failing(&self) -> bool {
        self.failing.load(std::sync::atomic::Ordering::Relaxed)
    }

    /// Keeps the first error, placed in the user's file of `stage`.
    fn failed(&self, stage: &shadelab_glsl::Stage, error: shadelab_interp::Error) {
        self.failing.store(true, std::sync::atomic::Ordering::Relaxed);
        let mut slot = self.error.lock().unwrap_or_else(|e| e.into_inner());
        if slot.is_none() {
            *slot = Some(stage.error_at(error.span.as_ref().map(|s| s.start), error.to_string()));
        }
    }

    /// The vertex stage's inputs for vertex `index`.
    fn vertex_values(&self, index: u32) -> Vec<Value> {
        let i = index as usize;
        self.vertex_inputs
            .iter()
            .map(|input| match input {
                VertexInput::Attribute { values, components, integer } => {
                    let v = values.get(i).or(values.first()).copied().unwrap_or([0.0; 4]);
                    match integer {
                        true => Value::Scalar(Scalar::U32(v[0] as u32)),
                        false => Value::from_f32s(&v[..*components]),
                    }
                }
                VertexInput::VertexIndex => Value::Scalar(Scalar::U32(index)),
                VertexInput::InstanceIndex => Value::Scalar(Scalar::U32(0)),
            })
            .collect()
    }

    /// The fragment stage's inputs at `position` (wgpu's window
    /// coordinates) from the floats `floats`.
    fn fragment_values(&self, fragment: &Fragment, position: Vec2, floats: &[f32]) -> Vec<Value> {
        self.fragment_inputs
            .iter()
            .map(|input| match input {
                FragmentInput::Varying(slot) => slot_value(slot, &floats[slot.offset..slot.offset + slot.len]),
                FragmentInput::FragCoord => {
                    Value::from_f32s(&[position.x, position.y, fragment.depth, floats[self.inv_w]])
                }
                FragmentInput::FrontFacing => Value::Scalar(Scalar::Bool(fragment.front_facing)),
                FragmentInput::PrimitiveIndex => Value::Scalar(Scalar::U32(fragment.primitive)),
            })
            .collect()
    }

    /// The quad neighbours of a fragment at wgpu's `position` (module docs).
    fn quad(&self, fragment: &Fragment, position: Vec2, varyings: &UserVaryings<L>) -> Quad {
        let even = |v: f32| (v.floor() as i64).rem_euclid(2) == 0;
        // Layer 1 is the change one pixel right; layer 2 one pixel up in
        // OpenGL's window, which is one row back in wgpu's.
        let (right, down) = (even(position.x), even(position.y));
        let horizontal = varyings.stepped(1, if right { 1.0 } else { -1.0 });
        let vertical = varyings.stepped(2, if down { -1.0 } else { 1.0 });
        let dx = Vec2::new(if right { 1.0 } else { -1.0 }, 0.0);
        let dy = Vec2::new(0.0, if down { 1.0 } else { -1.0 });
        Quad {
            horizontal: Neighbour { inputs: self.fragment_values(fragment, position + dx, &horizontal), after: right },
            vertical: Neighbour { inputs: self.fragment_values(fragment, position + dy, &vertical), after: down },
        }
    }
}

impl<const L: usize> PipelineProgram for UserProgram<'_, L> {
    type Varyings = UserVaryings<L>;

    fn may_discard(&self) -> bool {
        self.discards
    }

    fn vertex(&self, index: u32) -> (Vec4, UserVaryings<L>) {
        let mut varyings = self.template;
        if self.failing() {
            // A vertex at w = 0 clips its triangles away.
            return (Vec4::ZERO, varyings);
        }
        let outputs = match self.vertex.run(&self.vertex_values(index), self.textures, None, None) {
            Ok(Outcome::Output(outputs)) => outputs,
            Ok(Outcome::Discarded) => Vec::new(),
            Err(e) => {
                self.failed(&self.program.vertex, e);
                // A vertex at w = 0 clips its triangles away.
                return (Vec4::ZERO, varyings);
            }
        };
        let mut position = Vec4::ZERO;
        for (output, value) in self.vertex_outputs.iter().zip(&outputs) {
            match output {
                VertexOutput::Position => position = Vec4::from_slice(&pad4(&value.floats())),
                VertexOutput::Varying(slot) => {
                    write_slot(value, &mut varyings.values_mut()[slot.offset..slot.offset + slot.len])
                }
                VertexOutput::Ignored => {}
            }
        }
        // wgpu's depth back to OpenGL's clip z.
        position.z = 2.0 * position.z - position.w;
        varyings.values_mut()[self.inv_w] = 1.0 / position.w;
        (position, varyings)
    }

    fn fragment(&self, fragment: &Fragment, varyings: &UserVaryings<L>) -> Option<Vec4> {
        self.fragment_depth(fragment, varyings).map(|(colour, _)| colour)
    }

    fn writes_depth(&self) -> bool {
        self.depth.is_some()
    }

    fn fragment_depth(&self, fragment: &Fragment, varyings: &UserVaryings<L>) -> Option<(Vec4, f32)> {
        if self.failing() {
            return None;
        }
        match self.shade(fragment, varyings, None) {
            Ok(shaded) => shaded,
            Err(e) => {
                self.failed(&self.program.fragment, e);
                None
            }
        }
    }
}

impl<const L: usize> UserProgram<'_, L> {
    /// The fragment stage at `fragment` with `varyings` (its quad too when
    /// it takes derivatives), heard by `tracer`: the colour, or `None` when
    /// discarded.
    fn shade<'t>(
        &'t self,
        fragment: &Fragment,
        varyings: &UserVaryings<L>,
        tracer: Option<&'t mut dyn shadelab_interp::Tracer>,
    ) -> Result<Option<(Vec4, f32)>, shadelab_interp::Error> {
        let position = Vec2::new(fragment.position.x, self.height - fragment.position.y);
        let inputs = self.fragment_values(fragment, position, varyings.values());
        let quad = (L == 3).then(|| self.quad(fragment, position, varyings));
        Ok(match self.fragment.run(&inputs, self.textures, quad.as_ref(), tracer)? {
            Outcome::Output(outputs) => {
                let written = self.depth.and_then(|d| outputs.get(d)).and_then(|z| z.floats().first().copied());
                // OpenGL clamps gl_FragDepth to the depth range, [0, 1].
                let depth = written.map_or(fragment.depth, |z| if z.is_nan() { 0.0 } else { z.clamp(0.0, 1.0) });
                outputs.get(self.colour).map(|c| (Vec4::from_slice(&pad4(&c.floats())), depth))
            }
            Outcome::Discarded => None,
        })
    }

    /// The name of the varying at `location` (as the vertex shader declares it).
    fn varying_name(&self, location: u32) -> String {
        let varyings = &self.program.reflection.varyings;
        varyings.iter().find(|v| v.location == location).map_or(format!("location {location}"), |v| v.name.clone())
    }

    /// The vertex stage's outputs for draw vertex `index`, by name.
    fn vertex_trace(&self, index: u32) -> Vec<(String, Vec<f32>)> {
        let Ok(Outcome::Output(outputs)) = self.vertex.run(&self.vertex_values(index), self.textures, None, None)
        else {
            return Vec::new();
        };
        let named = self.vertex_outputs.iter().zip(&outputs).filter_map(|(output, value)| match output {
            VertexOutput::Position => Some(("gl_Position".to_string(), value.floats())),
            VertexOutput::Varying(slot) => Some((self.varying_name(slot.location), value.floats())),
            VertexOutput::Ignored => None,
        });
        named.collect()
    }
}

impl<const L: usize> Explain for UserProgram<'_, L> {
    /// The user's shaders at the fragment: the vertex outputs at its three
    /// vertices, its interpolated inputs, and the fragment stage run again
    /// with a tracer (the `trace` module), to the colour it wrote.
    fn explain(&self, site: &Site, varyings: &UserVaryings<L>) -> Detail {
        let floats = varyings.values();
        let inputs = self
            .fragment_inputs
            .iter()
            .filter_map(|input| match input {
                FragmentInput::Varying(slot) => {
                    Some((self.varying_name(slot.location), floats[slot.offset..slot.offset + slot.len].to_vec()))
                }
                _ => None,
            })
            .collect();
        let mut collector = trace::Collector::new(&self.program.fragment);
        let (colour, error) = match self.shade(&site.fragment, varyings, Some(&mut collector)) {
            Ok(shaded) => (shaded.map(|(colour, _)| colour), None),
            Err(e) => {
                let at = e.span.as_ref().map(|s| s.start);
                (None, Some(self.program.fragment.error_at(at, e.to_string()).to_string()))
            }
        };
        let shader = crate::detail::ShaderTrace {
            vertices: site.vertices.iter().map(|&i| self.vertex_trace(i)).collect(),
            inputs,
            lines: collector.lines(),
            colour,
            error,
        };
        Detail { shader: Some(shader), ..Detail::default() }
    }
}

/// The error of shaders passing more floats than [`UserVaryings`] holds.
fn too_many_varyings() -> String {
    format!("the shaders pass more than {} varying floats (GL_MAX_VARYING_COMPONENTS)", MAX_VARYING_FLOATS - 1)
}

/// The refusal of `what`, which the CPU renderer does not run.
fn gpu_only(what: &str) -> String {
    format!("{what} runs on the GPU renderer only: `shadelab render --renderer gpu`")
}

/// Four floats, zeros after the given ones.
fn pad4(v: &[f32]) -> [f32; 4] {
    [0, 1, 2, 3].map(|i| v.get(i).copied().unwrap_or(0.0))
}

/// The vertex stage's inputs, each from `feed`.
fn vertex_inputs(vertex: &Interpreter<'_>, feed: &Feed<'_>) -> Result<Vec<VertexInput>, String> {
    vertex
        .inputs()
        .iter()
        .map(|(binding, _)| {
            Ok(match binding {
                Binding::BuiltIn(BuiltIn::VertexIndex) => VertexInput::VertexIndex,
                Binding::BuiltIn(BuiltIn::InstanceIndex) => VertexInput::InstanceIndex,
                Binding::Location { location, .. } => match feed {
                    Feed::Mesh(object) => mesh_attribute(object, *location)?,
                    Feed::Given { attributes, .. } => attributes
                        .iter()
                        .find(|(l, _)| l == location)
                        .map(|(_, input)| input.clone())
                        .ok_or_else(|| format!("no vertex made the input at location {location}"))?,
                },
                other => return Err(gpu_only(&format!("the vertex input {other:?}"))),
            })
        })
        .collect()
}

/// The attribute at `location` of `object`'s mesh (OpenGL's current value
/// where the mesh has none).
pub(crate) fn mesh_attribute(object: &Object, location: u32) -> Result<VertexInput, String> {
    let mesh = &object.mesh;
    let n = mesh.positions.len();
    let per_vertex = |values: Vec<[f32; 4]>, components| VertexInput::Attribute { values, components, integer: false };
    let constant = |v: [f32; 4], components| VertexInput::Attribute { values: vec![v], components, integer: false };
    let vec3s = |v: &[glam::Vec3]| v.iter().map(|p| p.extend(0.0).to_array()).collect::<Vec<_>>();
    Ok(match AttributeKind::ALL.get(location as usize) {
        Some(AttributeKind::Vertex) => {
            let w = |i: usize| if mesh.position_w.len() == n { mesh.position_w[i] } else { 1.0 };
            per_vertex(mesh.positions.iter().enumerate().map(|(i, p)| p.extend(w(i)).to_array()).collect(), 4)
        }
        Some(AttributeKind::Normal) => per_vertex(vec3s(&mesh.normals_or_zero()), 3),
        Some(AttributeKind::Color) => match &mesh.colors {
            Some(c) if c.len() == n => per_vertex(c.iter().map(|c| c.to_array()).collect(), 4),
            _ => constant(object.color.to_array(), 4),
        },
        Some(AttributeKind::TexCoord0) if mesh.tex_coords.len() == n => per_vertex(vec3s(&mesh.tex_stp()), 3),
        Some(AttributeKind::Tangent) => match &mesh.tangents {
            Some(t) if t.len() == n => per_vertex(vec3s(t), 3),
            _ => constant([0.0; 4], 3),
        },
        Some(AttributeKind::PoleTangent) => per_vertex(vec3s(&mesh.pole_tangents()), 3),
        Some(AttributeKind::Patch) => VertexInput::Attribute {
            values: if mesh.patches.len() == n {
                mesh.patches.iter().map(|&p| [p as f32, 0.0, 0.0, 0.0]).collect()
            } else {
                vec![[0.0; 4]]
            },
            components: 1,
            integer: true,
        },
        Some(AttributeKind::Barycentric) => return Err(gpu_only("`aBarycentric` (wireframe corners)")),
        Some(AttributeKind::TexCoord0) | None => constant([0.0; 4], 3),
    })
}

/// What becomes of each vertex output, and the varyings' slots.
fn vertex_outputs(vertex: &Interpreter<'_>) -> Result<(Vec<VertexOutput>, Vec<Slot>), String> {
    let types = &vertex.module().types;
    let mut slots = Vec::new();
    let mut offset = 0;
    let mut outputs = Vec::new();
    for (binding, ty) in vertex.outputs() {
        outputs.push(match binding {
            Binding::BuiltIn(BuiltIn::Position { .. }) => VertexOutput::Position,
            Binding::BuiltIn(BuiltIn::ClipDistances | BuiltIn::CullDistance) => {
                return Err(gpu_only("`gl_ClipDistance`"));
            }
            Binding::BuiltIn(_) => VertexOutput::Ignored,
            Binding::Location { location, .. } => {
                let (len, kind) = match types[ty].inner {
                    TypeInner::Scalar(s) => (1, s.kind),
                    TypeInner::Vector { size, scalar } => (size as usize, scalar.kind),
                    ref other => return Err(gpu_only(&format!("a varying of type {other:?}"))),
                };
                let slot = Slot { location, offset, len, kind };
                offset += len;
                if offset >= MAX_VARYING_FLOATS {
                    return Err(too_many_varyings());
                }
                slots.push(slot);
                VertexOutput::Varying(slot)
            }
        });
    }
    Ok((outputs, slots))
}

/// The fragment stage's inputs, and the varyings' layout with each float's
/// interpolation (the fragment shader's qualifier; integers flat).
fn fragment_inputs<const L: usize>(
    fragment: &Interpreter<'_>,
    slots: &[Slot],
) -> Result<(Vec<FragmentInput>, UserVaryings<L>), String> {
    let count = slots.iter().map(|s| s.offset + s.len).max().unwrap_or(0);
    let mut template = UserVaryings::<L>::new(count as u8, 0, 0);
    let mut inputs = Vec::new();
    for (binding, _) in fragment.inputs() {
        inputs.push(match binding {
            Binding::BuiltIn(BuiltIn::Position { .. }) => FragmentInput::FragCoord,
            Binding::BuiltIn(BuiltIn::FrontFacing) => FragmentInput::FrontFacing,
            Binding::BuiltIn(BuiltIn::PrimitiveIndex) => FragmentInput::PrimitiveIndex,
            Binding::BuiltIn(other) => return Err(gpu_only(&format!("the fragment input {other:?}"))),
            Binding::Location { location, interpolation, .. } => {
                let slot = *slots
                    .iter()
                    .find(|s| s.location == location)
                    .ok_or_else(|| format!("a fragment input at location {location} that no vertex output writes"))?;
                let bits = ((1u64 << slot.len) - 1) << slot.offset;
                match interpolation {
                    _ if slot.kind != ScalarKind::Float => template.flat |= bits,
                    Some(naga::Interpolation::Flat) => template.flat |= bits,
                    Some(naga::Interpolation::Linear) => template.linear |= bits,
                    _ => {}
                }
                FragmentInput::Varying(slot)
            }
        });
    }
    Ok((inputs, template))
}

/// Which fragment outputs are the colour (location 0) and `gl_FragDepth`.
fn fragment_outputs(fragment: &Interpreter<'_>) -> (usize, Option<usize>) {
    let outputs = fragment.outputs();
    let colour = outputs.iter().position(|(b, _)| matches!(b, Binding::Location { location: 0, .. }));
    let depth = outputs.iter().position(|(b, _)| matches!(b, Binding::BuiltIn(BuiltIn::FragDepth)));
    (colour.unwrap_or(usize::MAX), depth)
}

/// Writes a varying's value into its floats (integers and booleans as bits).
fn write_slot(value: &Value, out: &mut [f32]) {
    let Ok(components) = value.components() else { return };
    for (slot, c) in out.iter_mut().zip(components) {
        *slot = match *c {
            Scalar::F32(v) => v,
            Scalar::F64(v) => v as f32,
            Scalar::I32(v) => f32::from_bits(v as u32),
            Scalar::U32(v) => f32::from_bits(v),
            Scalar::Bool(b) => f32::from_bits(u32::from(b)),
            other => other.as_f32(),
        };
    }
}

/// A varying's value from its floats.
fn slot_value(slot: &Slot, floats: &[f32]) -> Value {
    let scalars: Vec<Scalar> = floats
        .iter()
        .map(|&f| match slot.kind {
            ScalarKind::Sint => Scalar::I32(f.to_bits() as i32),
            ScalarKind::Uint => Scalar::U32(f.to_bits()),
            ScalarKind::Bool => Scalar::Bool(f.to_bits() != 0),
            _ => Scalar::F32(f),
        })
        .collect();
    match scalars.len() {
        1 => Value::Scalar(scalars[0]),
        _ => Value::Vector(Vector::from_slice(&scalars)),
    }
}

/// One draw of an object with the user's GLSL, as [`draw`] takes it.
pub(crate) struct UserDraw<'a> {
    /// The object's draw.
    pub cx: DrawContext<'a>,
    /// The scene program.
    pub p: ProgramId,
    /// Its GLSL, translated.
    pub program: &'a shadelab_glsl::ShaderProgram,
    /// The state and user blocks it reads.
    pub blocks: Blocks,
    /// The textures its samplers find.
    pub textures: CpuTextures<'a>,
}

impl UserDraw<'_> {
    /// An error of the draw's scene program.
    pub fn error(&self, message: impl std::fmt::Display) -> RenderError {
        RenderError::user(self.cx.scene.program(self.p), message.to_string())
    }
}

/// Makes `draw` and runs it through `pass`, `L` chosen by whether the
/// fragment stage takes derivatives.
pub(crate) fn draw(draw: &UserDraw<'_>, pass: &mut impl Pass) -> Result<DrawStats, RenderError> {
    let object = draw.cx.object();
    let height = pass.target().height();
    // A level of detail changes nothing on textures of one level sampled
    // with one filter (a render target's image): no quad is needed there.
    let single = draw.textures.bound.iter().all(|b| b.texels.sizes().len() == 1 && b.state.mag == b.state.min);
    let derivatives = match shadelab_interp::derivatives(&draw.program.fragment.module) {
        Derivatives::None => false,
        Derivatives::LevelOfDetail => !single,
        Derivatives::Expressions => true,
    };
    let (feed, vertices, indices) = match stages::expand(draw.program, draw)? {
        Some(e) => (e.feed, e.vertices, std::borrow::Cow::Owned(e.indices)),
        None => {
            (Feed::Mesh(object), object.mesh.positions.len() as u32, std::borrow::Cow::Borrowed(&object.mesh.indices))
        }
    };
    let located = RenderError::Shader;
    if derivatives {
        let user = UserProgram::<3>::new(draw, &feed, height)?;
        let stats = pass.draw(&draw.cx, &user, vertices, &indices);
        user.finish().map_err(located)?;
        Ok(stats)
    } else {
        let user = UserProgram::<1>::new(draw, &feed, height)?;
        let stats = pass.draw(&draw.cx, &user, vertices, &indices);
        user.finish().map_err(located)?;
        Ok(stats)
    }
}
