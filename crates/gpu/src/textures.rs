//! Textures on the device: a GLIB scene's `Texture2D` images and glman's
//! built-in `Noise2`/`Noise3`, uploaded with their mipmaps, and which
//! texture each of a program's sampler uniforms reads.
//!
//! # How a sampler finds its texture (glman's rules)
//!
//! A sampler uniform holds a texture unit, which the `Program` line gives as
//! an integer (`uTexUnit 6`, glman's `glUniform1i`). A sampler the line does
//! not set reads unit 0 (every uniform starts at 0, OpenGL 2.1 §2.15.3),
//! except glman's own `Noise2` and `Noise3`, which glman sets to units 2 and
//! 3. Unit 2 holds the 2D noise texture and unit 3 the 3D one
//! ([`shadelab_scene::noise`]); any other unit holds what the file's
//! `Texture2D unit …`, `Texture3D unit file` or `CubeMap unit …` line
//! loaded. A sampler whose unit holds nothing, or a
//! texture of another dimension than the sampler's, is an error naming the
//! GLIB line of the program.
//!
//! # Sampling state (glman's)
//!
//! glman builds mipmaps for its textures and samples them with
//! `GL_LINEAR_MIPMAP_LINEAR` minification, `GL_LINEAR` magnification and
//! `GL_REPEAT` wrap; one shared wgpu sampler does exactly that. Mipmaps are
//! made here, on the CPU, by averaging 2×2 (2×2×2 in 3D) blocks, as
//! `gluBuild2DMipmaps` does; wgpu has no mipmap generator. Images are
//! uploaded bottom row first (what glman gives `glTexImage2D` from a BMP),
//! so texture coordinate t = 0 is the image's bottom edge; a raw 3D file's
//! rows go up as the file stores them, as glman passes them to
//! `glTexImage3D`.
//!
//! Uploads are cached: an image by the identity of its texels (the scene
//! shares them), a noise texture by its size, so preparing a scene again
//! uploads nothing new.

use std::collections::HashMap;
use std::sync::Arc;

use shadelab_glsl::{Sampler, SamplerKind};
use shadelab_scene::noise::{self, NOISE2_UNIFORM, NOISE2_UNIT, NOISE3_UNIFORM, NOISE3_UNIT};
use shadelab_scene::{Program, Scene, TextureKind, UniformValue};

use crate::GpuError;
use crate::device::Gpu;

/// The format of every texture: 8-bit RGBA, no sRGB decoding (glman's
/// `GL_RGBA8`; OpenGL samples it as stored).
pub const TEXTURE_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

/// What a cached upload is.
#[derive(Debug, Clone, PartialEq, Eq, Hash)]
enum Key {
    /// An image's texels, by address (the Arc is kept alive in the cache).
    Image(usize),
    /// An empty texture of this size.
    Empty(u32, u32),
    /// `Noise2` of this size.
    Noise2(u32),
    /// `Noise3` of this size.
    Noise3(u32),
}

/// An upload: the image texels it holds alive (so their address stays its
/// key), and its view.
type Upload = (Option<Arc<[u8]>>, wgpu::TextureView);

/// The texels to upload: width, height, depth, RGBA8 (bottom row first),
/// and the scene's image they came from.
type Texels = (u32, u32, u32, Vec<u8>, Option<Arc<[u8]>>);

/// One mip level: width, height, depth and its RGBA8 texels.
pub type MipLevel = (u32, u32, u32, Vec<u8>);

/// Uploaded textures and the shared sampler.
#[derive(Debug, Default)]
pub(crate) struct Textures {
    cache: HashMap<Key, Upload>,
    sampler: Option<wgpu::Sampler>,
    uploads: u64,
}

/// The mip chain of an RGBA8 image `w × h × d`: level 0 as given, then
/// each level the average of 2×2×2 blocks of the one before (a side of 1
/// stays 1), rounding to nearest.
pub fn mip_chain(width: u32, height: u32, depth: u32, rgba: &[u8]) -> Vec<MipLevel> {
    let mut levels = vec![(width, height, depth, rgba.to_vec())];
    loop {
        let (w, h, d, ref src) = *levels.last().expect("level 0");
        if w == 1 && h == 1 && d == 1 {
            break;
        }
        let (nw, nh, nd) = ((w / 2).max(1), (h / 2).max(1), (d / 2).max(1));
        let mut dst = vec![0u8; (nw * nh * nd * 4) as usize];
        let at = |x: u32, y: u32, z: u32, c: usize| u32::from(src[(((z * h + y) * w + x) * 4) as usize + c]);
        for z in 0..nd {
            for y in 0..nh {
                for x in 0..nw {
                    let xs: &[u32] = if w > 1 { &[2 * x, 2 * x + 1] } else { &[0] };
                    let ys: &[u32] = if h > 1 { &[2 * y, 2 * y + 1] } else { &[0] };
                    let zs: &[u32] = if d > 1 { &[2 * z, 2 * z + 1] } else { &[0] };
                    let count = (xs.len() * ys.len() * zs.len()) as u32;
                    for c in 0..4 {
                        let mut sum = 0;
                        for &sz in zs {
                            for &sy in ys {
                                for &sx in xs {
                                    sum += at(sx, sy, sz, c);
                                }
                            }
                        }
                        dst[(((z * nh + y) * nw + x) * 4) as usize + c] = ((sum + count / 2) / count) as u8;
                    }
                }
            }
        }
        levels.push((nw, nh, nd, dst));
    }
    levels
}

/// The texture unit a sampler reads, by glman's rules (see the module docs).
pub fn unit_of(program: &Program, sampler: &Sampler) -> Result<u32, String> {
    let default = match sampler.name.as_str() {
        NOISE2_UNIFORM => NOISE2_UNIT,
        NOISE3_UNIFORM => NOISE3_UNIT,
        _ => 0,
    };
    match program.uniform(&sampler.name) {
        None => Ok(default),
        Some(UniformValue::Int(u)) if *u >= 0 => Ok(*u as u32),
        Some(UniformValue::Float(f)) if *f >= 0.0 && f.fract() == 0.0 && *f < 1e6 => Ok(*f as u32),
        Some(other) => Err(format!(
            "sampler uniform `{}` takes a texture unit, a whole number ≥ 0 (`{} 6`), not {other:?}",
            sampler.name, sampler.name
        )),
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
        self.cache.retain(|_, (held, _)| held.as_ref().is_none_or(|a| Arc::strong_count(a) > 1));
    }

    /// The shared sampler: linear, mipmapped, repeating.
    pub fn sampler(&mut self, gpu: &Gpu) -> wgpu::Sampler {
        self.sampler
            .get_or_insert_with(|| {
                gpu.device.create_sampler(&wgpu::SamplerDescriptor {
                    label: Some("glman: GL_LINEAR_MIPMAP_LINEAR, GL_REPEAT"),
                    address_mode_u: wgpu::AddressMode::Repeat,
                    address_mode_v: wgpu::AddressMode::Repeat,
                    address_mode_w: wgpu::AddressMode::Repeat,
                    mag_filter: wgpu::FilterMode::Linear,
                    min_filter: wgpu::FilterMode::Linear,
                    mipmap_filter: wgpu::MipmapFilterMode::Linear,
                    ..Default::default()
                })
            })
            .clone()
    }

    /// The view `sampler` of scene program `program` reads.
    pub fn view_for(
        &mut self,
        gpu: &Gpu,
        scene: &Scene,
        program: &Program,
        sampler: &Sampler,
    ) -> Result<wgpu::TextureView, GpuError> {
        let fail = |message: String| GpuError::Texture {
            file: scene.path.clone(),
            line: program.line,
            program: program.name.clone(),
            message,
        };
        let unit = unit_of(program, sampler).map_err(fail)?;
        let want = kind_name(sampler.kind);
        let (key, dims) = match unit {
            NOISE2_UNIT => (Key::Noise2(scene.noise.noise2), SamplerKind::D2),
            NOISE3_UNIT => (Key::Noise3(scene.noise.noise3), SamplerKind::D3),
            _ => match scene.texture(unit) {
                Some(t) => {
                    let dims = match t.kind {
                        TextureKind::D1 => SamplerKind::D1,
                        TextureKind::D2 => SamplerKind::D2,
                        TextureKind::D3 => SamplerKind::D3,
                        TextureKind::Cube => SamplerKind::Cube,
                    };
                    match &t.rgba {
                        Some(rgba) => (Key::Image(rgba.as_ptr() as usize), dims),
                        None => (Key::Empty(t.width, t.height), dims),
                    }
                }
                None => {
                    let how =
                        if program.uniform(&sampler.name).is_some() { "" } else { " (not set on the Program line)" };
                    return Err(fail(format!(
                        "sampler `{}` reads texture unit {unit}{how}, which has no texture: add a \
                         `Texture2D {unit} file` line, or give the uniform the unit of one (`{} 6`)",
                        sampler.name, sampler.name
                    )));
                }
            },
        };
        if dims != sampler.kind {
            let has = match dims {
                SamplerKind::D1 => "a 1D texture",
                SamplerKind::D2 => "a 2D texture",
                SamplerKind::D3 => "a 3D texture",
                SamplerKind::Cube => "a cube map",
            };
            return Err(fail(format!("`{want} {}` reads texture unit {unit}, which holds {has}", sampler.name)));
        }
        if let Some((_, view)) = self.cache.get(&key) {
            return Ok(view.clone());
        }
        let (width, height, depth, rgba, held): Texels = match &key {
            Key::Noise2(n) => (*n, *n, 1, noise::noise2(*n).rgba.clone(), None),
            Key::Noise3(n) => (*n, *n, *n, noise::noise3(*n).rgba.clone(), None),
            Key::Empty(w, h) => (*w, *h, 1, vec![0; (*w as usize) * (*h as usize) * 4], None),
            Key::Image(_) => {
                let t = scene.texture(unit).expect("found above");
                let rgba = t.rgba.clone().expect("an image");
                let row = t.width as usize * 4;
                let face = row * t.height as usize;
                let texels = match t.kind {
                    // Bottom row first: texture coordinate t = 0 is the image's bottom.
                    TextureKind::D2 => rgba.chunks_exact(row).rev().flatten().copied().collect(),
                    // Each face likewise, in OpenGL's face order (Vulkan's layers 0–5).
                    TextureKind::Cube => {
                        rgba.chunks_exact(face).flat_map(|f| f.chunks_exact(row).rev().flatten().copied()).collect()
                    }
                    // A raw file's texels are already as glTexImage1D/3D take them.
                    TextureKind::D1 | TextureKind::D3 => rgba.to_vec(),
                };
                (t.width, t.height, t.depth, texels, Some(rgba))
            }
        };
        let dimension = match dims {
            SamplerKind::D1 => wgpu::TextureDimension::D1,
            SamplerKind::D3 => wgpu::TextureDimension::D3,
            SamplerKind::D2 | SamplerKind::Cube => wgpu::TextureDimension::D2,
        };
        let cube = dims == SamplerKind::Cube;
        // A cube map's faces are layers of a 2D texture, each with its own mip
        // chain; WebGPU's 1D textures have one level (linear filtering only).
        let levels: Vec<Vec<MipLevel>> = if cube {
            rgba.chunks_exact((width * height * 4) as usize).map(|f| mip_chain(width, height, 1, f)).collect()
        } else if dims == SamplerKind::D1 {
            vec![vec![(width, 1, 1, rgba.clone())]]
        } else {
            vec![mip_chain(width, height, depth, &rgba)]
        };
        let level_count = levels[0].len() as u32;
        let label = format!("texture unit {unit}");
        let view = gpu.scoped(
            || format!("uploading {label}"),
            || {
                let texture = gpu.device.create_texture(&wgpu::TextureDescriptor {
                    label: Some(&label),
                    size: wgpu::Extent3d { width, height, depth_or_array_layers: depth },
                    mip_level_count: level_count,
                    sample_count: 1,
                    dimension,
                    format: TEXTURE_FORMAT,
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
                                bytes_per_row: Some(4 * w),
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn mipmaps_average_blocks_down_to_one_texel() {
        // 2×2: red, green / blue, white → one texel, their average.
        let rgba = [255, 0, 0, 255, 0, 255, 0, 255, 0, 0, 255, 255, 255, 255, 255, 255];
        let levels = mip_chain(2, 2, 1, &rgba);
        assert_eq!(levels.len(), 2);
        assert_eq!(levels[1].3, [128, 128, 128, 255]);
        // 4×1×2 goes 2×1×1, then 1×1×1.
        let levels = mip_chain(4, 1, 2, &[10; 32]);
        let sizes: Vec<_> = levels.iter().map(|l| (l.0, l.1, l.2)).collect();
        assert_eq!(sizes, [(4, 1, 2), (2, 1, 1), (1, 1, 1)]);
        assert_eq!(levels[2].3, [10; 4]);
    }
}
