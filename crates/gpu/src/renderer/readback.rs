//! Reading back: takes a mappable buffer the GPU wrote ([`Mapping`], used
//! for the frame's timestamps and the image) and the last frame of a
//! [`PreparedScene`]; gives the bytes, and the image as a
//! [`shadelab_render::Target`] with supersampling resolved.
//!
//! # Orientation and depth
//!
//! Shaders write OpenGL clip coordinates; the translator's epilogue maps
//! depth from OpenGL's [-1, 1] to wgpu's [0, 1] (`z' = (z + w)/2`, the same
//! clip volume, so the image is unchanged). wgpu's normalized device
//! coordinates have +y up like OpenGL's, and its framebuffer row 0 is the
//! top of the image: reading the texture back row by row gives the CPU
//! renderer's top-row-first layout with no flip, and window-space winding,
//! hence `gl_FrontFacing` and the front face (CCW), is OpenGL's. The depth
//! buffer stays on the GPU: the image's depth is 1 everywhere
//! ([`Target::from_rgba8`]).

use std::sync::mpsc::Receiver;

use shadelab_render::Target;

use super::Renderer;
use super::prepare::PreparedScene;
use crate::GpuError;

/// A buffer's mapping for reading, requested before the wait for the
/// submission that fills it (the wait runs the mapping's callback).
pub(super) struct Mapping<'a> {
    buffer: &'a wgpu::Buffer,
    mapped: Receiver<Result<(), wgpu::BufferAsyncError>>,
}

impl<'a> Mapping<'a> {
    /// Asks to map all of `buffer` for reading.
    pub(super) fn request(buffer: &'a wgpu::Buffer) -> Mapping<'a> {
        let (sender, mapped) = std::sync::mpsc::channel();
        buffer.slice(..).map_async(wgpu::MapMode::Read, move |r| {
            sender.send(r).ok();
        });
        Mapping { buffer, mapped }
    }

    /// Once the submission was waited for: `read` of the mapped bytes, the
    /// buffer unmapped after it.
    pub(super) fn read<T>(self, read: impl FnOnce(&[u8]) -> T) -> Result<T, GpuError> {
        let failed = |e: &dyn std::fmt::Display| GpuError::Readback(e.to_string());
        self.mapped.recv_timeout(crate::device::WAIT_TIMEOUT).map_err(|e| failed(&e))?.map_err(|e| failed(&e))?;
        let value = {
            let view = self.buffer.slice(..).get_mapped_range().map_err(|e| failed(&e))?;
            read(&view)
        };
        self.buffer.unmap();
        Ok(value)
    }
}

impl Renderer {
    /// Copies the last frame drawn for `prepared` back and resolves its
    /// supersampling.
    pub fn read(&mut self, prepared: &PreparedScene) -> Result<Target, GpuError> {
        let target = self.target_for(prepared)?;
        let size = target.size;
        let mut encoder =
            self.gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("readback") });
        encoder.copy_texture_to_buffer(
            wgpu::TexelCopyTextureInfo {
                texture: &target.color,
                mip_level: 0,
                origin: wgpu::Origin3d::ZERO,
                aspect: wgpu::TextureAspect::All,
            },
            wgpu::TexelCopyBufferInfo {
                buffer: &target.readback,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(target.padded_row),
                    rows_per_image: Some(size.y),
                },
            },
            wgpu::Extent3d { width: size.x, height: size.y, depth_or_array_layers: 1 },
        );
        let submission = self.gpu.queue.submit([encoder.finish()]);
        let mapping = Mapping::request(&target.readback);
        self.gpu.wait(submission, "reading the image back")?;
        // Rows are padded to 256 bytes on the GPU; the image's are not.
        let row = size.x as usize * 4;
        let padded_row = target.padded_row as usize;
        let rgba = mapping.read(|view| {
            let mut rgba = Vec::with_capacity(row * size.y as usize);
            for y in 0..size.y as usize {
                let start = y * padded_row;
                rgba.extend_from_slice(&view[start..start + row]);
            }
            rgba
        })?;
        Ok(Target::from_rgba8(size.x, size.y, rgba).downsample(prepared.factor))
    }
}

impl Renderer {
    /// What the geometry stage of draw `draw` emitted in the last frame
    /// drawn for `prepared` (of its last chunk, the whole mesh when it has
    /// one): each drawn primitive's vertex positions, in draw order, in clip
    /// coordinates with wgpu's depth; `None` for a draw without one. For
    /// tests and reports.
    pub fn geometry_output(
        &self,
        prepared: &PreparedScene,
        draw: usize,
    ) -> Result<Option<Vec<Vec<[f32; 4]>>>, GpuError> {
        let Some(g) = prepared.draws.get(draw).and_then(|d| d.geometry()) else { return Ok(None) };
        let (emitted, indices, count) = g.outputs();
        let device = &self.gpu.device;
        let copy = |source: &wgpu::Buffer| {
            device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("geometry readback"),
                size: source.size(),
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            })
        };
        let (emitted_copy, indices_copy) = (copy(emitted), copy(indices));
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("readback") });
        for (source, target) in [(emitted, &emitted_copy), (indices, &indices_copy)] {
            encoder.copy_buffer_to_buffer(source, 0, target, 0, source.size());
        }
        let submission = self.gpu.queue.submit([encoder.finish()]);
        let (emitted_map, indices_map) = (Mapping::request(&emitted_copy), Mapping::request(&indices_copy));
        self.gpu.wait(submission, "reading the geometry stage back")?;
        let records: Vec<[f32; 4]> = emitted_map.read(bytemuck::pod_collect_to_vec)?;
        let indices: Vec<u32> = indices_map.read(bytemuck::pod_collect_to_vec)?;
        let slots = g.emitted_slots() as usize;
        let position = |i: u32| records.get(i as usize * slots).copied().unwrap_or_default();
        let primitives = indices[..count as usize]
            .chunks_exact(g.vertices_per_primitive)
            .filter(|p| p.iter().any(|&i| i != 0))
            .map(|p| p.iter().map(|&i| position(i)).collect())
            .collect();
        Ok(Some(primitives))
    }
}
