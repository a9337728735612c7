//! Drawing a frame: takes a [`PreparedScene`], encodes its passes and
//! draws, submits them and waits; gives a [`FrameTiming`], with the GPU
//! time from timestamp queries where the adapter has them.
//!
//! Each pass draws its run of objects into the window, cleared to the
//! background colour and depth 1 (`glClear`) at the frame's start, or into
//! a `RenderToTexture` target (cleared to transparent black), and again at
//! a `Clear`. After a pass into a target, its rows are copied turned into
//! the texture samplers read, so that t = 0 is the rendered image's bottom
//! as in OpenGL.

use std::time::{Duration, Instant};

use super::Renderer;
use super::prepare::{Draw, PreparedPass, PreparedScene};
use super::readback::Mapping;
use crate::GpuError;
use crate::attributes::{AttributeSource, constant_offset};

/// How long a frame took.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FrameTiming {
    /// CPU time to encode the frame's commands and submit them.
    pub encode: Duration,
    /// GPU time of the render pass, from timestamp queries (`None` when the
    /// adapter has none).
    pub gpu: Option<Duration>,
    /// Wall time from submission until the GPU finished.
    pub wait: Duration,
    /// Wall time of the tessellation stages before the frame (the control
    /// stage's submission and wait, the readback and the CPU tessellator);
    /// zero without tessellation shaders.
    pub tessellate: Duration,
}

/// Timestamp queries around the frame's passes: index 0 at the first
/// pass's start, 1 at the last pass's end.
#[derive(Debug)]
pub(super) struct Timer {
    queries: wgpu::QuerySet,
    resolve: wgpu::Buffer,
    read: wgpu::Buffer,
}

impl Timer {
    fn new(device: &wgpu::Device) -> Timer {
        Timer {
            queries: device.create_query_set(&wgpu::QuerySetDescriptor {
                label: Some("frame timestamps"),
                ty: wgpu::QueryType::Timestamp,
                count: 2,
            }),
            resolve: device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("timestamps"),
                size: 16,
                usage: wgpu::BufferUsages::QUERY_RESOLVE | wgpu::BufferUsages::COPY_SRC,
                mapped_at_creation: false,
            }),
            read: device.create_buffer(&wgpu::BufferDescriptor {
                label: Some("timestamps read"),
                size: 16,
                usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
                mapped_at_creation: false,
            }),
        }
    }
}

/// Where a pass draws and how it loads its attachments.
struct Attachments<'a> {
    color: &'a wgpu::TextureView,
    depth: &'a wgpu::TextureView,
    color_load: wgpu::LoadOp<wgpu::Color>,
    depth_load: wgpu::LoadOp<f32>,
}

/// Where a scene pass is in the frame, for the timestamp queries: the
/// frame's first pass writes the first, its last pass the second.
#[derive(Debug, Clone, Copy)]
struct Place {
    first: bool,
    last: bool,
}

/// Begins a render pass into `attachments`, loading what is there when
/// `load` (a pass resumed after a geometry stage's compute pass).
/// The pass holds no borrow of the encoder (`forget_lifetime`): the frame
/// ends it before encoding anything else.
fn begin_pass(
    encoder: &mut wgpu::CommandEncoder,
    attachments: &Attachments<'_>,
    load: bool,
    timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'_>>,
) -> wgpu::RenderPass<'static> {
    let (color_load, depth_load) = match load {
        true => (wgpu::LoadOp::Load, wgpu::LoadOp::Load),
        false => (attachments.color_load, attachments.depth_load),
    };
    encoder
        .begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("scene"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: attachments.color,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: color_load, store: wgpu::StoreOp::Store },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: attachments.depth,
                depth_ops: Some(wgpu::Operations { load: depth_load, store: wgpu::StoreOp::Store }),
                stencil_ops: None,
            }),
            timestamp_writes,
            occlusion_query_set: None,
            multiview_mask: None,
        })
        .forget_lifetime()
}

/// Sets `draw`'s pipeline, bind group and vertex buffers (a mesh's
/// attribute or the object's constant) on `pass` and draws it.
fn encode_draw(pass: &mut wgpu::RenderPass<'_>, draw: &Draw) {
    pass.set_pipeline(&draw.pipeline);
    pass.set_bind_group(0, &draw.bind_group, &[]);
    for (slot, &(kind, source)) in draw.attributes.iter().enumerate() {
        match source {
            AttributeSource::Mesh => {
                let buffer = draw.mesh.attribute(kind).expect("checked when prepared");
                pass.set_vertex_buffer(slot as u32, buffer.slice(..));
            }
            AttributeSource::Constant => {
                let offset = constant_offset(kind);
                pass.set_vertex_buffer(slot as u32, draw.constants.slice(offset..offset + 16));
            }
        }
    }
    match &draw.mesh.indices {
        Some((indices, count)) => {
            pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
            pass.draw_indexed(0..*count, 0, 0..1);
        }
        None => pass.draw(0..draw.mesh.vertex_count, 0..1),
    }
}

impl Renderer {
    /// Encodes and submits one frame of `prepared` and waits for it;
    /// `time_gpu` adds timestamp queries around the pass where the adapter
    /// has them.
    pub fn frame(&mut self, prepared: &PreparedScene, time_gpu: bool) -> Result<FrameTiming, GpuError> {
        let time_gpu = time_gpu && self.gpu.has_timestamps();
        if time_gpu && self.timer.is_none() {
            self.timer = Some(Timer::new(&self.gpu.device));
        }
        self.target_for(prepared)?;
        let tessellating = Instant::now();
        self.tessellate(prepared)?;
        let tessellate = tessellating.elapsed();
        let timer = self.timer.as_ref().filter(|_| time_gpu);
        let start = Instant::now();
        let mut encoder =
            self.gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
        self.clear_sampled_targets(prepared, &mut encoder);
        let mut started: Vec<Option<usize>> = Vec::new();
        let last = prepared.passes.len().saturating_sub(1);
        for (i, scene_pass) in prepared.passes.iter().enumerate() {
            let first_use = !started.contains(&scene_pass.target);
            started.push(scene_pass.target);
            let place = Place { first: i == 0, last: i == last };
            self.encode_pass(prepared, scene_pass, first_use, place, timer, &mut encoder)?;
        }
        if let Some(t) = timer {
            encoder.resolve_query_set(&t.queries, 0..2, &t.resolve, 0);
            encoder.copy_buffer_to_buffer(&t.resolve, 0, &t.read, 0, 16);
        }
        let commands = encoder.finish();
        let submission = self.gpu.scoped(|| "submitting a frame".to_string(), || self.gpu.queue.submit([commands]))?;
        let encode = start.elapsed();
        let mapping = timer.map(|t| Mapping::request(&t.read));
        let waited = Instant::now();
        self.gpu.wait(submission, "drawing a frame")?;
        let wait = waited.elapsed();
        let gpu = match mapping {
            None => None,
            Some(mapping) => Some(self.pass_time(mapping)?),
        };
        Ok(FrameTiming { encode, gpu, wait, tessellate })
    }

    /// Encodes one scene pass into `encoder`: its geometry stages' vertices
    /// and first chunks in a compute pass, then its draws, in as many render
    /// passes as the later geometry chunks split it into (each chunk's
    /// compute pass ends the render pass; the next one loads what the
    /// earlier drew); then the copy that later passes sample.
    fn encode_pass(
        &self,
        prepared: &PreparedScene,
        scene_pass: &PreparedPass,
        first_use: bool,
        place: Place,
        timer: Option<&Timer>,
        encoder: &mut wgpu::CommandEncoder,
    ) -> Result<(), GpuError> {
        let attachments = self.attachments(prepared, scene_pass, first_use)?;
        let draws = &prepared.draws[scene_pass.draws.clone()];
        let geometries: Vec<_> = draws.iter().map(|d| d.geometry()).collect();
        // Every geometry stage's vertices and first chunk, before the pass
        // (and the frame's first timestamp before them).
        let computes = geometries.iter().any(Option::is_some);
        if computes {
            let timestamp_writes = timer.filter(|_| place.first).map(|t| wgpu::ComputePassTimestampWrites {
                query_set: &t.queries,
                beginning_of_pass_write_index: Some(0),
                end_of_pass_write_index: None,
            });
            let mut compute =
                encoder.begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("geometry"), timestamp_writes });
            for (draw, g) in draws.iter().zip(&geometries) {
                if let Some(g) = g {
                    g.encode_compute(&mut compute, &draw.bind_group, 0, true);
                }
            }
        }
        let segments = 1 + geometries.iter().flatten().map(|g| g.chunk_count().max(1) - 1).sum::<usize>();
        let timestamps = |segment: usize| {
            let begin = (place.first && segment == 0 && !computes).then_some(0);
            let end = (place.last && segment + 1 == segments).then_some(1);
            timer.filter(|_| begin.is_some() || end.is_some()).map(|t| wgpu::RenderPassTimestampWrites {
                query_set: &t.queries,
                beginning_of_pass_write_index: begin,
                end_of_pass_write_index: end,
            })
        };
        let mut segment = 0;
        let mut pass = Some(begin_pass(encoder, &attachments, false, timestamps(0)));
        for (draw, g) in draws.iter().zip(&geometries) {
            if let (Some(t), None) = (&draw.tessellation, g) {
                let pass = pass.as_mut().expect("a pass is open");
                pass.set_pipeline(&draw.pipeline);
                pass.set_bind_group(0, &draw.bind_group, &[]);
                t.draw(pass);
                continue;
            }
            let Some(g) = g else {
                encode_draw(pass.as_mut().expect("a pass is open"), draw);
                continue;
            };
            for k in 0..g.chunk_count() {
                if k > 0 {
                    drop(pass.take());
                    let mut compute = encoder.begin_compute_pass(&wgpu::ComputePassDescriptor::default());
                    g.encode_compute(&mut compute, &draw.bind_group, k, false);
                    drop(compute);
                    segment += 1;
                    pass = Some(begin_pass(encoder, &attachments, true, timestamps(segment)));
                }
                let pass = pass.as_mut().expect("a pass is open");
                pass.set_pipeline(&draw.pipeline);
                pass.set_bind_group(0, &draw.bind_group, &[]);
                g.draw(pass, k);
            }
        }
        drop(pass);
        if let Some(index) = scene_pass.target {
            // What later passes sample: the image with OpenGL's row order.
            self.textures.target(index).expect("found above").copy_turned(encoder);
        }
        Ok(())
    }

    /// Runs the vertex and control stages of every tessellated draw, reads
    /// the patch records back and tessellates them on the CPU (see
    /// [`crate::tessellation`]): a submission and a wait before the frame's.
    fn tessellate(&self, prepared: &PreparedScene) -> Result<(), GpuError> {
        let draws: Vec<_> = prepared.draws.iter().filter(|d| d.tessellation.is_some()).collect();
        if draws.is_empty() {
            return Ok(());
        }
        let mut encoder =
            self.gpu.device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("tessellation") });
        for draw in &draws {
            if let Some(t) = &draw.tessellation {
                t.encode_compute(&mut encoder, &draw.bind_group);
            }
        }
        let submission = self.gpu.scoped(
            || "running the tessellation control stage".to_string(),
            || self.gpu.queue.submit([encoder.finish()]),
        )?;
        let mappings: Vec<_> = draws
            .iter()
            .filter_map(|d| d.tessellation.as_ref())
            .map(|t| (t, Mapping::request(t.read_buffer())))
            .collect();
        self.gpu.wait(submission, "running the tessellation control stage")?;
        for (t, mapping) in mappings {
            let records = mapping.read(|bytes| bytes.to_vec())?;
            t.generate(&self.gpu, &records)?;
        }
        Ok(())
    }

    /// Clears each render target's sampled texture at the frame's start
    /// (transparent black until a pass draws into it).
    fn clear_sampled_targets(&self, prepared: &PreparedScene, encoder: &mut wgpu::CommandEncoder) {
        let mut targets: Vec<usize> = prepared.passes.iter().filter_map(|p| p.target).collect();
        targets.sort_unstable();
        targets.dedup();
        for index in targets {
            if let Some(t) = self.textures.target(index) {
                t.clear_sampled(encoder);
            }
        }
    }

    /// The attachments of `scene_pass`: cleared at a `Clear` (to the
    /// background) and at a target's first pass of the frame (the window to
    /// the background, a render target to transparent black), else loaded.
    fn attachments<'a>(
        &'a self,
        prepared: &PreparedScene,
        scene_pass: &PreparedPass,
        first_use: bool,
    ) -> Result<Attachments<'a>, GpuError> {
        let (color, depth, initial) = match scene_pass.target {
            None => {
                let target = self.target_for(prepared)?;
                (&target.color_view, &target.depth_view, prepared.clear)
            }
            Some(index) => {
                let t = self.textures.target(index).ok_or_else(|| GpuError::Validation {
                    during: "drawing a frame".to_string(),
                    message: format!("a render target is gone (texture {index}); prepare the scene again"),
                })?;
                (&t.color_view, &t.depth_view, wgpu::Color::TRANSPARENT)
            }
        };
        let (color_load, depth_load) = if scene_pass.clear {
            (wgpu::LoadOp::Clear(prepared.clear), wgpu::LoadOp::Clear(1.0))
        } else if first_use {
            (wgpu::LoadOp::Clear(initial), wgpu::LoadOp::Clear(1.0))
        } else {
            (wgpu::LoadOp::Load, wgpu::LoadOp::Load)
        };
        Ok(Attachments { color, depth, color_load, depth_load })
    }

    /// The GPU time between the two timestamps `mapping` reads: ticks
    /// times the queue's timestamp period (nanoseconds per tick).
    fn pass_time(&self, mapping: Mapping<'_>) -> Result<Duration, GpuError> {
        let ticks: [u64; 2] = mapping.read(|bytes| bytemuck::pod_read_unaligned(&bytes[..16]))?;
        let period = f64::from(self.gpu.queue.get_timestamp_period());
        Ok(Duration::from_nanos((ticks[1].saturating_sub(ticks[0]) as f64 * period) as u64))
    }
}
