//! Rendering a whole GLIB [`Scene`] with the built-in programs.

use std::collections::HashMap;
use std::sync::Arc;

use glam::{UVec2, Vec4};
use shadelab_render::units::{sampler_unit, texture_kind_of};
use shadelab_render::{ObjectProgram, ProgramSources, RenderError, RenderOptions};
use shadelab_scene::{Object, ProgramId, ProgramSource, ProvokingVertex, Scene, Shading, TextureKind, noise};

use crate::Target;
use crate::detail::Explain;
use crate::pass::{DrawContext, Pass, Render};
use crate::pipeline::{Cull, DepthTest, DrawState, DrawStats, Provoking};
use crate::programs::{Anisotropic, Exact, PerVertex, Phong, Spot, Textured, Uniforms, Wireframe};
use crate::texture::{Sampled, SamplerState};

/// Checks that every object of `scene` can be drawn on the CPU.
pub fn check(scene: &Scene) -> Result<(), RenderError> {
    for object in &scene.objects {
        let program = scene.program_of(object);
        let mut middle_stages = false;
        if let Some(ProgramSource::Glsl { geometry, tessellation, .. }) = program.map(|p| &p.source) {
            // A geometry shader takes points and lines too; what it emits
            // is checked when it runs.
            middle_stages = geometry.is_some() || tessellation.is_some();
            if object.wireframe {
                return Err(RenderError::NeedsGpuFor {
                    shape: object.label.clone(),
                    what: "lines (a wire shape with the user's GLSL)",
                });
            }
        }
        let what = if !object.mesh.lines.is_empty() { "lines" } else { "points" };
        if !middle_stages && (!object.mesh.points.is_empty() || !object.mesh.lines.is_empty()) {
            return Err(RenderError::NeedsGpuFor { shape: object.label.clone(), what });
        }
    }
    Ok(())
}

/// Whether `scene` draws with the user's GLSL (which `auto` gives the GPU
/// renderer when there is one: the CPU interprets it, much slower).
pub fn uses_user_glsl(scene: &Scene) -> bool {
    scene.objects.iter().any(|o| scene.program_of(o).is_some_and(|p| matches!(p.source, ProgramSource::Glsl { .. })))
}

/// What the user's programs `scene` draws report, as the GPU renderer
/// reports them ([`shadelab_render::program_report`]): the translator's
/// warnings and the undeclared-uniform notes. A program that does not
/// translate is left out: rendering it reports the error.
pub fn program_notes(scene: &Scene) -> (Vec<String>, Vec<String>) {
    let translated: Vec<(ProgramId, shadelab_glsl::ShaderProgram)> = (scene.objects.iter())
        .filter_map(|object| match ObjectProgram::of(scene, object) {
            ObjectProgram::Glsl(p) => Some(p),
            _ => None,
        })
        .collect::<std::collections::BTreeSet<_>>()
        .into_iter()
        .filter_map(|p| Some((p, ProgramSources::of(scene, p)?.ok()?.translate().ok()?)))
        .collect();
    let drawn = (translated.iter())
        .map(|(p, program)| (*p, (program.warnings.iter().map(|w| w.to_string()).collect(), &program.reflection)))
        .collect();
    shadelab_render::program_report(scene, &drawn)
}

/// Renders `scene` into a new target (resolved when supersampled).
pub fn render(scene: &Scene, options: &RenderOptions) -> Result<Target, RenderError> {
    render_counted(scene, options).map(|(target, _)| target)
}

/// [`render`], also returning what the draws did.
pub fn render_counted(scene: &Scene, options: &RenderOptions) -> Result<(Target, DrawStats), RenderError> {
    // A pixel to start from: `render_into` gives it the scene's size.
    let mut target = Target::new(1, 1, scene.background);
    let stats = render_into(scene, options, &mut target)?;
    Ok((target, stats))
}

/// [`render_counted`] into `target`, whose buffers are reused when it has
/// the size the scene asks for: a renderer that draws frame after frame
/// (`shadelab bench`) allocates no new image for each.
pub fn render_into(scene: &Scene, options: &RenderOptions, target: &mut Target) -> Result<DrawStats, RenderError> {
    check(scene)?;
    let (size, factor) = shadelab_render::resolve(scene, options)?;
    if factor == 1 {
        target.reset(size.x, size.y, scene.background);
        return draw_scene(scene, size, factor, &mut Render { target });
    }
    let mut full = Target::new(size.x * factor, size.y * factor, scene.background);
    let stats = draw_scene(scene, size, factor, &mut Render { target: &mut full })?;
    *target = full.downsample(factor);
    Ok(stats)
}

/// Draws every pass of `scene` ([`Scene::passes`]): the window's through
/// `pass`, each render target's into its own target, whose image the
/// passes after it sample (as a one-level texture, bottom row first). The
/// one place a scene object becomes a built-in program. `size` is the
/// window's image size before supersampling (it sets the aspect ratio); a
/// render target's pass has its texture's size and aspect; `factor` is the
/// window's supersampling factor per side.
pub(crate) fn draw_scene(
    scene: &Scene,
    size: UVec2,
    factor: u32,
    pass: &mut impl Pass,
) -> Result<DrawStats, RenderError> {
    let state = DrawState {
        cull: Cull::None,
        provoking: match scene.provoking {
            ProvokingVertex::Last => Provoking::Last,
            ProvokingVertex::First => Provoking::First,
        },
        depth: DepthTest::Less,
        blend: false,
    };
    let mut textures = Resources::default();
    let mut stats = DrawStats::default();
    for scene_pass in scene.passes() {
        match scene_pass.target {
            None => {
                if scene_pass.clear {
                    pass.target().clear(scene.background);
                }
                let projection = scene.camera.projection_matrix(size.x as f32 / size.y as f32);
                for object in scene_pass.object_ids() {
                    let cx = DrawContext { scene, object, projection, factor, state };
                    stats += draw_object(cx, &mut textures, pass)?;
                }
            }
            Some(index) => {
                let mut target = textures.targets.remove(&index).unwrap_or_else(|| {
                    let texture = &scene.textures[index];
                    Target::new(texture.width, texture.height, Vec4::ZERO)
                });
                if scene_pass.clear {
                    target.clear(scene.background);
                }
                let projection = scene.camera.projection_matrix(target.width() as f32 / target.height() as f32);
                let mut into = Render { target: &mut target };
                for object in scene_pass.object_ids() {
                    let cx = DrawContext { scene, object, projection, factor: 1, state };
                    stats += draw_object(cx, &mut textures, &mut into)?;
                }
                textures.sampled.insert(Key::Texture(index), Sampled::from_target(&target));
                textures.targets.insert(index, target);
            }
        }
    }
    Ok(stats)
}

/// What a frame's draws share, made when first needed: the textures of the
/// scene as the CPU samples them ([`Key`]), the render targets' images so
/// far, and the user's programs translated.
#[derive(Default)]
struct Resources {
    sampled: HashMap<Key, Sampled>,
    /// Raw float textures' floats, for the user's GLSL (by scene texture).
    floats: HashMap<usize, Sampled<f32>>,
    targets: HashMap<usize, Target>,
    programs: HashMap<ProgramId, Arc<shadelab_glsl::ShaderProgram>>,
}

/// A texture the CPU samples.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
enum Key {
    /// `Scene::textures[i]` (a render target's image after its pass).
    Texture(usize),
    /// glman's `Noise2`.
    Noise2,
    /// glman's `Noise3`.
    Noise3,
    /// Black, for a sampler whose unit holds nothing of its kind.
    Black(TextureKind),
}

impl Resources {
    /// The key of the texture of `kind` that `object` finds on `unit`: the
    /// file's, glman's noise on units 2 and 3, or black.
    fn key(scene: &Scene, object: &Object, unit: u32, kind: TextureKind) -> Key {
        Resources::key_of(scene.bound(object, unit, kind).map(|(i, _)| i), unit, kind)
    }

    /// [`Resources::key`] of `bound`, the scene texture found there.
    fn key_of(bound: Option<usize>, unit: u32, kind: TextureKind) -> Key {
        match bound {
            Some(i) => Key::Texture(i),
            None if unit == noise::NOISE2_UNIT && kind == TextureKind::D2 => Key::Noise2,
            None if unit == noise::NOISE3_UNIT && kind == TextureKind::D3 => Key::Noise3,
            None => Key::Black(kind),
        }
    }

    /// Makes the texture of `key` when it is not made yet: a render
    /// target's image is transparent black before its first pass.
    fn make(&mut self, scene: &Scene, key: Key) {
        self.sampled.entry(key).or_insert_with(|| match key {
            Key::Texture(i) if scene.render_targets().contains(&i) => {
                let texture = &scene.textures[i];
                Sampled::from_target(&Target::new(texture.width, texture.height, Vec4::ZERO))
            }
            Key::Texture(i) => Sampled::from_scene(&scene.textures[i]),
            Key::Noise2 => {
                let n = scene.noise.noise2;
                Sampled::new(TextureKind::D2, n, n, 1, &noise::noise2(n).rgba)
            }
            Key::Noise3 => {
                let n = scene.noise.noise3;
                Sampled::new(TextureKind::D3, n, n, n, &noise::noise3(n).rgba)
            }
            Key::Black(kind) => {
                let faces = if kind == TextureKind::Cube { 6 } else { 1 };
                Sampled::new(kind, 1, 1, 1, &[0, 0, 0, 255].repeat(faces))
            }
        });
    }

    /// The 2D texture `object` finds on `unit` (lowering checks a built-in's
    /// unit holds one).
    fn get(&mut self, scene: &Scene, object: &Object, unit: u32) -> &Sampled {
        let key = Resources::key(scene, object, unit, TextureKind::D2);
        self.make(scene, key);
        &self.sampled[&key]
    }

    /// Scene program `p` translated (once per frame).
    fn program(&mut self, scene: &Scene, p: ProgramId) -> Result<Arc<shadelab_glsl::ShaderProgram>, RenderError> {
        if let Some(program) = self.programs.get(&p) {
            return Ok(program.clone());
        }
        let Some(sources) = ProgramSources::of(scene, p) else {
            return Err(RenderError::user(scene.program(p), "is not the user's GLSL"));
        };
        let program = sources?.translate()?;
        let program = Arc::new(program);
        self.programs.insert(p, program.clone());
        Ok(program)
    }
}

/// Draws `cx`'s object, whose program is the user's GLSL (scene program
/// `p`), through `pass` ([`crate::user`]).
fn draw_user(
    cx: DrawContext,
    p: ProgramId,
    resources: &mut Resources,
    pass: &mut impl Pass,
) -> Result<DrawStats, RenderError> {
    let (scene, object) = (cx.scene, cx.object());
    let program = resources.program(scene, p)?;
    let (width, height) = (pass.target().width(), pass.target().height());
    let viewport = glam::Vec2::new(width as f32, height as f32);
    let blocks = crate::user::Blocks::new(&cx, p, &program, viewport)?;
    let mut keys = Vec::new();
    for sampler in &program.reflection.samplers {
        let (unit, reads) = sampler_unit(scene, object, scene.program(p), sampler)?;
        let kind = texture_kind_of(sampler.kind);
        let key = Resources::key_of(reads, unit, kind);
        resources.make(scene, key);
        if let Key::Texture(i) = key
            && !resources.floats.contains_key(&i)
            && let Some(floats) = Sampled::floats_of(&scene.textures[i])
        {
            resources.floats.insert(i, floats);
        }
        let sampling = reads.map_or(SamplerState::GLMAN, |i| SamplerState::of(&scene.textures[i]));
        keys.push((sampler.texture_binding, key, sampling));
    }
    let bound = keys
        .iter()
        .map(|&(binding, key, state)| {
            let texels = match key {
                Key::Texture(i) if resources.floats.contains_key(&i) => {
                    crate::user::Texels::Floats(&resources.floats[&i])
                }
                _ => crate::user::Texels::Bytes(&resources.sampled[&key]),
            };
            crate::user::Bound { binding, texels, state }
        })
        .collect();
    let textures = crate::user::CpuTextures { bound };
    // glman blends every draw; the user's alpha is unknown beforehand.
    let cx = DrawContext { state: DrawState { blend: true, ..cx.state }, ..cx };
    crate::user::draw(&crate::user::UserDraw { cx, p, program: &program, blocks, textures }, pass)
}

/// Draws `cx`'s object through `pass` with its program, textured when its
/// program is ([`Textured`]).
fn draw_object(cx: DrawContext, textures: &mut Resources, pass: &mut impl Pass) -> Result<DrawStats, RenderError> {
    let (scene, object) = (cx.scene, cx.object());
    let (shading, rules) = match ObjectProgram::of(scene, object) {
        ObjectProgram::Glsl(p) => return draw_user(cx, p, textures, pass),
        ObjectProgram::Wireframe { rules, .. } => (None, rules),
        ObjectProgram::Builtin { shading, rules } => (Some(shading), rules),
    };
    let uniforms = Uniforms::new(
        &object.mesh,
        scene.camera.view * object.model,
        cx.projection,
        &object.materials,
        &object.lights,
        &object.light_model,
        rules,
    );
    let texture =
        object.texture.map(|unit| (unit, sampler_state(scene, object, unit), textures.get(scene, object, unit)));
    let blend = may_be_translucent(object, texture.map(|(_, _, t)| t));
    let cx = DrawContext { state: DrawState { blend, ..cx.state }, ..cx };
    let Some(shading) = shading else {
        let (width, height) = (pass.target().width(), pass.target().height());
        let wire = Wireframe::new(uniforms, width, height);
        // Lines are not textured (the GPU's wireframe program has no sampler).
        return Ok(pass.draw(&cx, &wire, wire.corners().len() as u32, wire.corners()));
    };
    let draw = BuiltinDraw { cx: &cx, texture, pass };
    Ok(match shading {
        // Separate specular carries a secondary colour; only fixed-function
        // lighting has it (the scene clears it for the book's programs).
        Shading::Flat if object.light_model.separate_specular => draw.run(PerVertex::flat(uniforms).separate()),
        Shading::Flat => draw.run(PerVertex::flat(uniforms)),
        Shading::Smooth | Shading::FixedFunction if object.light_model.separate_specular => {
            draw.run(PerVertex::smooth(uniforms).separate())
        }
        Shading::Smooth | Shading::FixedFunction => draw.run(PerVertex::smooth(uniforms)),
        Shading::Phong | Shading::SpotAds => draw.run(Phong { uniforms }),
        Shading::Spot => draw.run(Spot { uniforms }),
        Shading::Anisotropic => draw.run(Anisotropic { uniforms }),
        Shading::Exact => draw.run(Exact { uniforms }),
    })
}

/// Whether a built-in program may give `object` a fragment alpha below 1:
/// its lit colour's alpha is the material's diffuse alpha, times the
/// texel's under `GL_MODULATE`. Only such draws need blending's in-order
/// shading (an opaque fragment blends to itself).
fn may_be_translucent(object: &Object, texture: Option<&Sampled>) -> bool {
    let materials = &object.materials;
    let texels = texture.map(|t| t.layers.iter().flat_map(|chain| chain[0].3.chunks_exact(4)));
    materials.front.diffuse.w < 1.0
        || materials.back.diffuse.w < 1.0
        || texels.is_some_and(|mut t| t.any(|texel| texel[3] < 255))
}

/// How a built-in program samples the 2D texture `object` finds on `unit`
/// ([`SamplerState::of`]; glman's `Noise2` repeats).
fn sampler_state(scene: &Scene, object: &Object, unit: u32) -> SamplerState {
    scene.bound(object, unit, TextureKind::D2).map_or(SamplerState::GLMAN, |(_, t)| SamplerState::of(t))
}

/// One built-in draw of `cx`'s mesh through `pass`, textured with
/// `texture` (its unit, sampler state and texels) when there is one.
struct BuiltinDraw<'c, 't, P: Pass> {
    cx: &'c DrawContext<'c>,
    texture: Option<(u32, SamplerState, &'t Sampled)>,
    pass: &'c mut P,
}

impl<P: Pass> BuiltinDraw<'_, '_, P> {
    /// Draws the mesh with `program` (wrapped in [`Textured`] when textured).
    fn run<B: Explain>(self, program: B) -> DrawStats {
        let mesh = &self.cx.object().mesh;
        let vertices = mesh.positions.len() as u32;
        match self.texture {
            None => self.pass.draw(self.cx, &program, vertices, &mesh.indices),
            Some((unit, state, texture)) => {
                let textured = Textured { program, texture, state, unit, tex_coords: &mesh.tex_coords };
                self.pass.draw(self.cx, &textured, vertices, &mesh.indices)
            }
        }
    }
}
