//! Textures on the device: a GLIB scene's `Texture2D` images and glman's
//! built-in `Noise2`/`Noise3`, uploaded with their mipmaps, and which
//! texture each of a program's sampler uniforms reads.
//!
//! # How a sampler finds its texture
//!
//! By glman's rules, which both renderers follow
//! ([`shadelab_render::units`]: a sampler reads the unit its
//! `Program` line gives, unit 0 unset, glman's `Noise2`/`Noise3` units 2
//! and 3). A sampler whose unit holds nothing of its dimension reads black,
//! with a note naming the GLIB line of the program.
//!
//! # Sampling state (glman's)
//!
//! glman builds mipmaps for its textures and samples them with
//! `GL_LINEAR_MIPMAP_LINEAR` minification, `GL_LINEAR` magnification and
//! `GL_REPEAT` wrap; one shared wgpu sampler does exactly that. The texels
//! and their mipmaps are laid out by `shadelab_render::texture` (wgpu has
//! no mipmap generator), the same the CPU renderer samples: images bottom
//! row first, so texture coordinate t = 0 is the image's bottom edge.
//!
//! Uploads are cached: an image by the identity of its texels (the scene
//! shares them), a noise texture by its size, so preparing a scene again
//! uploads nothing new.

use std::collections::HashMap;
use std::sync::Arc;

use glam::UVec2;

use shadelab_glsl::{Sampler, SamplerKind};
use shadelab_render::texture::{Filter, MipLevel, Sampled, SamplerState, Wrap};
use shadelab_render::units::{sampler_unit, texture_kind_of};
use shadelab_render::{RenderError, uniform_note};
use shadelab_scene::noise::{self, NOISE2_UNIT, NOISE3_UNIT};
use shadelab_scene::{Object, Program, Scene, TextureKind};

use crate::GpuError;
use crate::device::Gpu;
use crate::program::{COLOR_FORMAT, DEPTH_FORMAT};

/// The format of every texture but a raw one of floats: 8-bit RGBA, no sRGB
/// decoding (glman's `GL_RGBA8`; OpenGL samples it as stored).
pub const TEXTURE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// What a cached upload is.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum Key {
    /// An image's texels, by address (the Arc is kept alive in the cache).
    Image(usize),
    /// A raw texture's float texels, by address, for the user's GLSL.
    Floats(usize),
    /// An empty texture of this size.
    Empty(u32, u32),
    /// `Noise2` of this size.
    Noise2(u32),
    /// `Noise3` of this size.
    Noise3(u32),
    /// The 1×1 white texture.
    White,
    /// A 1×1 black texture of this kind: what a sampler reads from a unit
    /// with no texture, as OpenGL's incomplete texture samples (0, 0, 0, 1).
    Black(SamplerKind),
}

/// The scene's texels an upload holds alive, so their address stays its key.
#[derive(Debug, Clone)]
enum Held {
    Bytes(Arc<[u8]>),
    Floats(Arc<[f32]>),
}

impl Held {
    /// Whether a scene still holds them (the cache is not the only owner).
    fn in_use(&self) -> bool {
        match self {
            Held::Bytes(a) => Arc::strong_count(a) > 1,
            Held::Floats(a) => Arc::strong_count(a) > 1,
        }
    }
}

/// An upload: the texels it holds alive, and its view.
type Upload = (Option<Held>, wgpu::TextureView);

/// The texels of an upload, laid out for sampling: bytes (`Rgba8Unorm`),
/// or a raw texture's floats, unclamped, as half floats (`Rgba16Float`,
/// which every WebGPU device filters; 11 bits of precision, to 65504).
enum Texels {
    Bytes(Sampled),
    Floats(Sampled<f32>),
}

impl Texels {
    /// The texture format, the bytes per texel, and every layer's levels as bytes.
    fn encoded(self) -> (wgpu::TextureFormat, u32, Vec<Vec<MipLevel>>) {
        match self {
            Texels::Bytes(sampled) => (TEXTURE_FORMAT, 4, sampled.layers),
            Texels::Floats(sampled) => {
                let half = |(w, h, d, texels): (u32, u32, u32, Vec<f32>)| {
                    (w, h, d, texels.iter().flat_map(|v| half::f16::from_f32(*v).to_le_bytes()).collect())
                };
                let layers = sampled.layers.into_iter().map(|chain| chain.into_iter().map(half).collect()).collect();
                (FLOAT_TEXTURE_FORMAT, 8, layers)
            }
        }
    }
}

/// The format of a raw texture of floats that the user's GLSL samples.
pub const FLOAT_TEXTURE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba16Float;

/// Uploaded textures and the shared sampler.
#[derive(Debug, Default)]
pub(crate) struct Textures {
    cache: HashMap<Key, Upload>,
    targets: HashMap<usize, RenderTexture>,
    /// The samplers made so far, one per state.
    samplers: Vec<(SamplerState, wgpu::Sampler)>,
    uploads: u64,
    /// Notes for the user since the last [`Textures::take_notes`]: samplers
    /// that read a unit with no texture.
    notes: Vec<String>,
}

/// The textures of a `RenderToTexture unit`: the target drawn into (with
/// its depth buffer) and the copy samplers read, its rows turned so that
/// t = 0 is the image's bottom, as OpenGL's framebuffer (wgpu's row 0 is
/// the top).
#[derive(Debug)]
pub struct RenderTexture {
    /// Its size.
    pub size: UVec2,
    /// Drawn into.
    pub color: wgpu::Texture,
    /// Its view.
    pub color_view: wgpu::TextureView,
    /// Its depth buffer's view.
    pub depth_view: wgpu::TextureView,
    /// What samplers read: `color` with its rows turned.
    pub sampled: wgpu::Texture,
    sampled_view: wgpu::TextureView,
}

/// A 2D texture of one level and one sample: a render target, a depth
/// buffer, or a copy of one.
pub(crate) fn attachment(
    device: &wgpu::Device,
    label: &str,
    size: UVec2,
    format: wgpu::TextureFormat,
    usage: wgpu::TextureUsages,
) -> wgpu::Texture {
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width: size.x, height: size.y, depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: &[],
    })
}

impl RenderTexture {
    fn new(gpu: &Gpu, unit: u32, size: UVec2) -> RenderTexture {
        let texture = |label: String, format, usage| attachment(&gpu.device, &label, size, format, usage);
        let color = texture(
            format!("RenderToTexture {unit}"),
            COLOR_FORMAT,
            wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC,
        );
        let depth =
            texture(format!("RenderToTexture {unit} depth"), DEPTH_FORMAT, wgpu::TextureUsages::RENDER_ATTACHMENT);
        let sampled = texture(
            format!("texture unit {unit} (rendered)"),
            TEXTURE_FORMAT,
            wgpu::TextureUsages::TEXTURE_BINDING
                | wgpu::TextureUsages::COPY_DST
                | wgpu::TextureUsages::RENDER_ATTACHMENT,
        );
        RenderTexture {
            size,
            color_view: color.create_view(&Default::default()),
            depth_view: depth.create_view(&Default::default()),
            sampled_view: sampled.create_view(&Default::default()),
            color,
            sampled,
        }
    }

    /// Clears the sampled texture to transparent black, as each frame
    /// starts (so a shape drawn before the target's first pass reads it
    /// empty, as on the CPU, not the last frame's image).
    pub fn clear_sampled(&self, encoder: &mut wgpu::CommandEncoder) {
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("clearing a render target's sampled copy"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &self.sampled_view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT),
                    store: wgpu::StoreOp::Store,
                },
            })],
            ..Default::default()
        });
    }

    /// Copies the target into the sampled texture, row y to row h − 1 − y.
    pub fn copy_turned(&self, encoder: &mut wgpu::CommandEncoder) {
        for y in 0..self.size.y {
            let at = |texture, y| wgpu::TexelCopyTextureInfo {
                texture,
                mip_level: 0,
                origin: wgpu::Origin3d { x: 0, y, z: 0 },
                aspect: wgpu::TextureAspect::All,
            };
            encoder.copy_texture_to_texture(
                at(&self.color, y),
                at(&self.sampled, self.size.y - 1 - y),
                wgpu::Extent3d { width: self.size.x, height: 1, depth_or_array_layers: 1 },
            );
        }
    }
}

/// wgpu's sampler for an OpenGL sampler state.
fn descriptor(state: &SamplerState) -> wgpu::SamplerDescriptor<'static> {
    let filter = |f: Filter| match f {
        Filter::Nearest => wgpu::FilterMode::Nearest,
        Filter::Linear => wgpu::FilterMode::Linear,
    };
    let wrap = match state.wrap {
        Wrap::Repeat => wgpu::AddressMode::Repeat,
        Wrap::ClampToEdge => wgpu::AddressMode::ClampToEdge,
        Wrap::MirroredRepeat => wgpu::AddressMode::MirrorRepeat,
    };
    let (mipmap_filter, lod_max_clamp) = match state.mipmap {
        None => (wgpu::MipmapFilterMode::Nearest, 0.0),
        Some(Filter::Nearest) => (wgpu::MipmapFilterMode::Nearest, 32.0),
        Some(Filter::Linear) => (wgpu::MipmapFilterMode::Linear, 32.0),
    };
    wgpu::SamplerDescriptor {
        label: Some("an OpenGL sampler state"),
        address_mode_u: wrap,
        address_mode_v: wrap,
        address_mode_w: wrap,
        mag_filter: filter(state.mag),
        min_filter: filter(state.min),
        mipmap_filter,
        lod_max_clamp,
        ..Default::default()
    }
}

fn kind_name(kind: SamplerKind) -> &'static str {
    match kind {
        SamplerKind::D1 => "sampler1D",
        SamplerKind::D2 => "sampler2D",
        SamplerKind::D3 => "sampler3D",
        SamplerKind::Cube => "samplerCube",
    }
}

impl Textures {
    /// Textures created on the device so far (cache misses).
    pub fn uploads(&self) -> u64 {
        self.uploads
    }

    /// Drops uploads of images no scene holds any more.
    pub fn trim(&mut self) {
        self.cache.retain(|_, (held, _)| held.as_ref().is_none_or(Held::in_use));
    }

    /// The shared sampler of `state` (glman's, [`SamplerState::GLMAN`], or
    /// clamped for a texture loaded after `Clamp`), the state the CPU
    /// renderer samples with.
    pub fn sampler(&mut self, gpu: &Gpu, state: SamplerState) -> wgpu::Sampler {
        if let Some((_, sampler)) = self.samplers.iter().find(|(s, _)| *s == state) {
            return sampler.clone();
        }
        let sampler = gpu.device.create_sampler(&descriptor(&state));
        self.samplers.push((state, sampler.clone()));
        sampler
    }

    /// The view `sampler` of scene program `program` reads when it draws
    /// `object` (a sampler may not read the texture its draw writes), and
    /// the sampler it reads it with.
    pub fn view_for(
        &mut self,
        gpu: &Gpu,
        scene: &Scene,
        object: &Object,
        program: &Program,
        sampler: &Sampler,
    ) -> Result<(wgpu::TextureView, wgpu::Sampler), GpuError> {
        let (unit, _) = sampler_unit(scene, object, program, sampler)?;
        let fail = |message: String| RenderError::at_uniform(scene, program, &sampler.name, message);
        let set = program.uniform(&sampler.name).is_some();
        let (view, with, note) = self.view_of_unit(gpu, scene, object, unit, sampler, set, true).map_err(fail)?;
        if let Some(note) = note {
            self.notes.push(uniform_note(scene, program, &sampler.name, &note));
        }
        Ok((view, with))
    }

    /// The view of a 1×1 white texture: what a built-in program's
    /// `uTexUnit` samples when its `Program` line names no texture, so
    /// `GL_MODULATE` leaves the colour as it is.
    pub fn white(&mut self, gpu: &Gpu) -> Result<wgpu::TextureView, GpuError> {
        let white = |_: &Key| (Texels::Bytes(Sampled::new(TextureKind::D2, 1, 1, 1, &[255; 4])), None);
        self.upload(gpu, Key::White, SamplerKind::D2, "a white texel".to_string(), white)
    }

    /// The notes since the last call (a sampler reading an empty unit).
    pub fn take_notes(&mut self) -> Vec<String> {
        std::mem::take(&mut self.notes)
    }

    /// Makes one render target per `RenderToTexture` texture of `scene`
    /// (at its `Texture2D unit w h` size), keeping those of the same size,
    /// and returns nothing; [`Textures::target`] finds them.
    pub fn prepare_targets(&mut self, gpu: &Gpu, scene: &Scene) -> Result<(), GpuError> {
        let indices = scene.render_targets();
        let size_of = |i: usize| UVec2::new(scene.textures[i].width, scene.textures[i].height);
        self.targets.retain(|i, t| indices.contains(i) && size_of(*i) == t.size);
        for index in indices {
            if self.targets.contains_key(&index) {
                continue;
            }
            let unit = scene.textures[index].unit;
            let target = gpu.scoped(
                || format!("creating the render target of texture unit {unit}"),
                || RenderTexture::new(gpu, unit, size_of(index)),
            )?;
            self.targets.insert(index, target);
        }
        Ok(())
    }

    /// The render target of a `RenderToTexture` texture, by its index in
    /// `Scene::textures` (after [`Textures::prepare_targets`]).
    pub fn target(&self, index: usize) -> Option<&RenderTexture> {
        self.targets.get(&index)
    }

    /// The view of the texture `sampler` finds on `unit` when it draws
    /// `object`, the sampler that reads it ([`SamplerState::of`] the
    /// texture), and a note when the unit holds no texture of the
    /// sampler's kind (the view is then black, as OpenGL samples a target
    /// with no texture); `set` says whether the `Program` line names the
    /// unit. With `floats` (the user's GLSL) a raw texture of floats is
    /// sampled unclamped; a built-in program samples its bytes, as the CPU
    /// renderer does.
    #[allow(clippy::too_many_arguments)]
    pub fn view_of_unit(
        &mut self,
        gpu: &Gpu,
        scene: &Scene,
        object: &Object,
        unit: u32,
        sampler: &Sampler,
        set: bool,
        floats: bool,
    ) -> Result<(wgpu::TextureView, wgpu::Sampler, Option<String>), String> {
        let kind = sampler.kind;
        let bound = scene.bound(object, unit, texture_kind_of(kind));
        let with = self.sampler(gpu, bound.map_or(SamplerState::GLMAN, |(_, t)| SamplerState::of(t)));
        if let Some(target) = bound.and_then(|(i, _)| self.targets.get(&i)) {
            return Ok((target.sampled_view.clone(), with, None));
        }
        let mut note = None;
        let key = match bound {
            Some((_, t)) => match (&t.floats, &t.rgba) {
                (Some(f), _) if floats => Key::Floats(f.as_ptr() as usize),
                (_, Some(rgba)) => Key::Image(rgba.as_ptr() as usize),
                (_, None) => Key::Empty(t.width, t.height),
            },
            // glman's noise, where no texture of the file takes its place.
            None if unit == NOISE2_UNIT && kind == SamplerKind::D2 => Key::Noise2(scene.noise.noise2),
            None if unit == NOISE3_UNIT && kind == SamplerKind::D3 => Key::Noise3(scene.noise.noise3),
            None => {
                note = Some(empty_unit_note(scene, object, unit, sampler, set));
                Key::Black(kind)
            }
        };
        // Laid out and mipmapped as the CPU renderer samples it (shadelab_render::texture).
        let make = |key: &Key| match key {
            Key::Noise2(n) => (Texels::Bytes(Sampled::new(TextureKind::D2, *n, *n, 1, &noise::noise2(*n).rgba)), None),
            Key::Noise3(n) => (Texels::Bytes(Sampled::new(TextureKind::D3, *n, *n, *n, &noise::noise3(*n).rgba)), None),
            Key::Black(kind) => {
                let faces = if *kind == SamplerKind::Cube { 6 } else { 1 };
                let black = Sampled::new(texture_kind_of(*kind), 1, 1, 1, &[0, 0, 0, 255].repeat(faces));
                (Texels::Bytes(black), None)
            }
            Key::Floats(_) => {
                let (_, t) = bound.expect("found above");
                let floats = Sampled::floats_of(t).expect("a texture of floats");
                (Texels::Floats(floats), t.floats.clone().map(Held::Floats))
            }
            // The file's image, or its empty texture.
            _ => {
                let (_, t) = bound.expect("found above");
                (Texels::Bytes(Sampled::from_scene(t)), t.rgba.clone().map(Held::Bytes))
            }
        };
        let view = self.upload(gpu, key, kind, format!("texture unit {unit}"), make).map_err(|e| e.to_string())?;
        Ok((view, with, note))
    }

    /// The view cached under `key`, or the texels `make` lays out (and the
    /// scene's image they come from, held so its address stays the key)
    /// uploaded, every layer and level, as a texture a sampler of `dims`
    /// reads.
    fn upload(
        &mut self,
        gpu: &Gpu,
        key: Key,
        dims: SamplerKind,
        label: String,
        make: impl FnOnce(&Key) -> (Texels, Option<Held>),
    ) -> Result<wgpu::TextureView, GpuError> {
        if let Some((_, view)) = self.cache.get(&key) {
            return Ok(view.clone());
        }
        let (texels, held) = make(&key);
        let (format, texel_bytes, levels) = texels.encoded();
        let (width, height, depth, _) = levels[0][0];
        let depth = if dims == SamplerKind::Cube { 6 } else { depth };
        let dimension = match dims {
            SamplerKind::D1 => wgpu::TextureDimension::D1,
            SamplerKind::D3 => wgpu::TextureDimension::D3,
            SamplerKind::D2 | SamplerKind::Cube => wgpu::TextureDimension::D2,
        };
        let cube = dims == SamplerKind::Cube;
        let level_count = levels[0].len() as u32;
        let view = gpu.scoped(
            || format!("uploading {label}"),
            || {
                let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some(&label),
                    size: wgpu::Extent3d { width, height, depth_or_array_layers: depth },
                    mip_level_count: level_count,
                    sample_count: 1,
                    dimension,
                    format,
                    usage: wgpu::TextureUsages::TEXTURE_BINDING | wgpu::TextureUsages::COPY_DST,
                    view_formats: &[],
                });
                for (layer, chain) in levels.iter().enumerate() {
                    for (level, (w, h, d, texels)) in chain.iter().enumerate() {
                        gpu.queue.write_texture(
                            wgpu::TexelCopyTextureInfo {
                                texture: &texture,
                                mip_level: level as u32,
                                origin: wgpu::Origin3d { x: 0, y: 0, z: layer as u32 },
                                aspect: wgpu::TextureAspect::All,
                            },
                            texels,
                            wgpu::TexelCopyBufferLayout {
                                offset: 0,
                                bytes_per_row: Some(texel_bytes * w),
                                rows_per_image: Some(*h),
                            },
                            wgpu::Extent3d { width: *w, height: *h, depth_or_array_layers: *d },
                        );
                    }
                }
                texture.create_view(&wgpu::TextureViewDescriptor {
                    dimension: cube.then_some(wgpu::TextureViewDimension::Cube),
                    ..Default::default()
                })
            },
        )?;
        self.uploads += 1;
        self.cache.insert(key, (held, view.clone()));
        Ok(view)
    }
}

/// What a texture of `kind` is called in a note: "a 2D texture", ….
fn texture_name(kind: TextureKind) -> &'static str {
    match kind {
        TextureKind::D1 => "a 1D texture",
        TextureKind::D2 => "a 2D texture",
        TextureKind::D3 => "a 3D texture",
        TextureKind::Cube => "a cube map",
    }
}

/// The note for `sampler`, which finds no texture of its kind on `unit`
/// when it draws `object`: it samples black, as OpenGL samples a target
/// with no texture bound (the unit may hold a texture of another kind,
/// which the sampler cannot read); `set` says whether the `Program` line
/// names the unit.
fn empty_unit_note(scene: &Scene, object: &Object, unit: u32, sampler: &Sampler, set: bool) -> String {
    let name = &sampler.name;
    let how = if set { "" } else { " (not set on the Program line)" };
    let other = scene.bound_on_unit(object, unit).next().map(|t| t.kind).or(match unit {
        NOISE2_UNIT => Some(TextureKind::D2),
        NOISE3_UNIT => Some(TextureKind::D3),
        _ => None,
    });
    let want = texture_name(texture_kind_of(sampler.kind));
    let holds = match other {
        Some(kind) => format!("which holds {} but not {want}", texture_name(kind)),
        None => "which has no texture".to_string(),
    };
    let line = match sampler.kind {
        SamplerKind::D1 => format!("Texture1D {unit} file"),
        SamplerKind::D2 => format!("Texture2D {unit} file"),
        SamplerKind::D3 => format!("Texture3D {unit} file"),
        SamplerKind::Cube => format!("CubeMap {unit} +x -x +y -y +z -z"),
    };
    format!(
        "`{} {name}` reads texture unit {unit}{how}, {holds}: it samples black (0, 0, 0, 1), as OpenGL's \
         incomplete texture does; add a `{line}` line before the shape, or give the uniform the unit of one \
         (`{name} 6`)",
        kind_name(sampler.kind)
    )
}
