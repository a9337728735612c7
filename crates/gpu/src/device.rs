//! Adapters and the device: finding a GPU (any backend wgpu knows, Mesa's
//! lavapipe included), opening it, and turning wgpu's asynchronous failures
//! (validation errors, out of memory, a lost device) into [`GpuError`]s.
//!
//! # Design
//!
//! wgpu reports most errors asynchronously: by default an uncaught error
//! panics. [`Gpu`] installs an uncaptured-error handler and a device-lost
//! callback that record what happened, wraps each fallible step in an error
//! scope ([`Gpu::scoped`]), and waits for the GPU only with a timeout
//! ([`Gpu::wait`]), so a lost or hung device is an error, never a hang.
//!
//! Adapter choice: [`adapters`] lists every adapter of every enabled backend
//! (`WGPU_BACKEND` narrows them, as wgpu documents), best first — discrete,
//! integrated, virtual, then CPU (lavapipe, llvmpipe) — and Vulkan/Metal/DX12
//! before OpenGL; [`AdapterChoice`] picks the first, one by index in that
//! list, or the first whose name contains a given text.

use std::sync::{Arc, Mutex};
use std::time::Duration;

use crate::GpuError;

/// How long any wait for the GPU may take before it is an error.
pub const WAIT_TIMEOUT: Duration = Duration::from_secs(60);

/// Which adapter to open.
#[derive(Debug, Clone, PartialEq, Eq, Default)]
pub enum AdapterChoice {
    /// The first of [`adapters`] (the best kind of device).
    #[default]
    Best,
    /// The adapter at this index of [`adapters`].
    Index(usize),
    /// The first adapter whose name contains this text (case-insensitive).
    Name(String),
}

impl AdapterChoice {
    /// Reads `--adapter`: a number is an index, anything else a name.
    pub fn parse(text: &str) -> AdapterChoice {
        match text.trim().parse::<usize>() {
            Ok(i) => AdapterChoice::Index(i),
            Err(_) => AdapterChoice::Name(text.trim().to_string()),
        }
    }
}

/// What a listing says about one adapter.
/// Serialized as `shadelab adapters --json` lists it (docs/json.md).
#[derive(Debug, Clone, PartialEq, Eq, serde::Serialize)]
pub struct AdapterSummary {
    /// Its index in [`adapters`].
    pub index: usize,
    /// Its name (`llvmpipe (LLVM 15.0.6, 256 bits)`, …).
    pub name: String,
    /// The backend (`Vulkan`, `Gl`, …).
    pub backend: String,
    /// Discrete, integrated, virtual, CPU or other.
    pub device_type: String,
    /// The driver and its version, where the backend says.
    pub driver: String,
    /// Whether GPU timestamps can time a render pass.
    pub timestamps: bool,
}

impl std::fmt::Display for AdapterSummary {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {} ({}, {}", self.index, self.name, self.backend, self.device_type)?;
        if !self.driver.is_empty() {
            write!(f, ", {}", self.driver)?;
        }
        f.write_str(")")
    }
}

fn instance() -> wgpu::Instance {
    wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle_from_env())
}

fn type_rank(t: wgpu::DeviceType) -> u8 {
    match t {
        wgpu::DeviceType::DiscreteGpu => 0,
        wgpu::DeviceType::IntegratedGpu => 1,
        wgpu::DeviceType::VirtualGpu => 2,
        wgpu::DeviceType::Cpu => 3,
        wgpu::DeviceType::Other => 4,
    }
}

fn backend_rank(b: wgpu::Backend) -> u8 {
    match b {
        wgpu::Backend::Vulkan | wgpu::Backend::Metal | wgpu::Backend::Dx12 => 0,
        wgpu::Backend::Gl => 1,
        _ => 2,
    }
}

/// Every adapter of `instance`, best first (see the module docs).
fn sorted_adapters(instance: &wgpu::Instance) -> Vec<wgpu::Adapter> {
    let mut adapters: Vec<wgpu::Adapter> = pollster::block_on(instance.enumerate_adapters(wgpu::Backends::all()))
        .into_iter()
        .filter(|a| a.get_info().backend != wgpu::Backend::Noop)
        .collect();
    adapters.sort_by_key(|a| {
        let info = a.get_info();
        (type_rank(info.device_type), backend_rank(info.backend))
    });
    adapters
}

fn summary(index: usize, adapter: &wgpu::Adapter) -> AdapterSummary {
    let info = adapter.get_info();
    let driver = [info.driver.as_str(), info.driver_info.as_str()]
        .iter()
        .filter(|s| !s.is_empty())
        .copied()
        .collect::<Vec<_>>()
        .join(" ");
    AdapterSummary {
        index,
        name: info.name,
        backend: format!("{:?}", info.backend),
        device_type: match info.device_type {
            wgpu::DeviceType::DiscreteGpu => "discrete GPU",
            wgpu::DeviceType::IntegratedGpu => "integrated GPU",
            wgpu::DeviceType::VirtualGpu => "virtual GPU",
            wgpu::DeviceType::Cpu => "CPU",
            wgpu::DeviceType::Other => "other",
        }
        .to_string(),
        driver,
        timestamps: adapter.features().contains(wgpu::Features::TIMESTAMP_QUERY),
    }
}

/// Every adapter wgpu finds, best first; the index is what
/// [`AdapterChoice::Index`] takes.
pub fn adapters() -> Vec<AdapterSummary> {
    sorted_adapters(&instance()).iter().enumerate().map(|(i, a)| summary(i, a)).collect()
}

/// Whether any adapter exists (what `--renderer auto` asks).
pub fn adapter_available() -> bool {
    !sorted_adapters(&instance()).is_empty()
}

fn names(backends: wgpu::Backends) -> String {
    let names: Vec<&str> = backends.iter_names().map(|(name, _)| name).collect();
    if names.is_empty() { "none".to_string() } else { names.join(", ") }
}

/// The backends an adapter search covers, in words (`WGPU_BACKEND` narrows
/// the ones this build has).
pub fn searched_backends() -> String {
    let built = wgpu::Instance::enabled_backend_features();
    let searched = wgpu::Backends::all().with_env() & built;
    match std::env::var("WGPU_BACKEND") {
        Ok(value) => format!("{} (WGPU_BACKEND={value}; this build has {})", names(searched), names(built)),
        Err(_) => names(searched),
    }
}

/// What the callbacks recorded since the last check.
#[derive(Default)]
struct Failures {
    lost: Option<(String, String)>,
    uncaptured: Vec<wgpu::Error>,
}

/// An open device: the adapter, the device and its queue, and what went wrong.
pub struct Gpu {
    /// The adapter the device was opened on.
    pub adapter: wgpu::Adapter,
    /// The device.
    pub device: wgpu::Device,
    /// Its queue.
    pub queue: wgpu::Queue,
    /// The adapter's description.
    pub info: AdapterSummary,
    failures: Arc<Mutex<Failures>>,
}

impl std::fmt::Debug for Gpu {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Gpu").field("info", &self.info).finish_non_exhaustive()
    }
}

impl Gpu {
    /// Opens the adapter `choice` picks, with timestamp queries when it has them.
    pub fn open(choice: &AdapterChoice) -> Result<Gpu, GpuError> {
        let instance = instance();
        let adapters = sorted_adapters(&instance);
        if adapters.is_empty() {
            return Err(GpuError::NoAdapter { backends: searched_backends() });
        }
        let list = || adapters.iter().enumerate().map(|(i, a)| format!("  {}", summary(i, a))).collect::<Vec<_>>();
        let index = match choice {
            AdapterChoice::Best => Some(0),
            AdapterChoice::Index(i) => (*i < adapters.len()).then_some(*i),
            AdapterChoice::Name(name) => {
                let name = name.to_lowercase();
                adapters.iter().position(|a| a.get_info().name.to_lowercase().contains(&name))
            }
        };
        let Some(index) = index else {
            let wanted = match choice {
                AdapterChoice::Index(i) => i.to_string(),
                AdapterChoice::Name(n) => n.clone(),
                AdapterChoice::Best => String::new(),
            };
            return Err(GpuError::AdapterNotFound { wanted, available: list().join("\n") });
        };
        let adapter = adapters.into_iter().nth(index).expect("index checked");
        let info = summary(index, &adapter);
        let descriptor = device_descriptor(&adapter);
        let (device, queue) = pollster::block_on(adapter.request_device(&descriptor))
            .map_err(|e| GpuError::RequestDevice { adapter: info.name.clone(), message: e.to_string() })?;
        let failures = Arc::new(Mutex::new(Failures::default()));
        let on_lost = failures.clone();
        device.set_device_lost_callback(move |reason, message| {
            let reason = match reason {
                wgpu::DeviceLostReason::Destroyed => "destroyed",
                _ => "driver or hardware failure",
            };
            on_lost.lock().unwrap_or_else(|e| e.into_inner()).lost = Some((reason.to_string(), message));
        });
        let on_error = failures.clone();
        device.on_uncaptured_error(Arc::new(move |error: wgpu::Error| {
            on_error.lock().unwrap_or_else(|e| e.into_inner()).uncaptured.push(error);
        }));
        Ok(Gpu { adapter, device, queue, info, failures })
    }

    /// Wraps a device someone else opened (with [`device_descriptor`]) (a window's: eframe's `egui_wgpu`
    /// runs on the same wgpu), so the renderer draws with it and its textures
    /// can be shown without a readback. Only a device-lost callback is
    /// installed: the owner keeps its uncaptured-error handler, and every
    /// fallible step here runs in error scopes anyway.
    pub fn from_device(adapter: wgpu::Adapter, device: wgpu::Device, queue: wgpu::Queue) -> Gpu {
        let info = summary(0, &adapter);
        let failures = Arc::new(Mutex::new(Failures::default()));
        let on_lost = failures.clone();
        device.set_device_lost_callback(move |reason, message| {
            let reason =
                if reason == wgpu::DeviceLostReason::Destroyed { "destroyed" } else { "driver or hardware failure" };
            on_lost.lock().unwrap_or_else(|e| e.into_inner()).lost = Some((reason.to_string(), message));
        });
        Gpu { adapter, device, queue, info, failures }
    }

    /// The device-lost error, if the device was lost. wgpu runs the lost
    /// callback when the device is polled, so this polls (without waiting)
    /// first.
    fn lost(&self) -> Option<GpuError> {
        let _ = self.device.poll(wgpu::PollType::Poll);
        let failures = self.failures.lock().unwrap_or_else(|e| e.into_inner());
        failures.lost.clone().map(|(reason, message)| GpuError::DeviceLost { reason, message })
    }

    /// An error caught while doing `during`: the device's loss when it was
    /// lost (then every call fails, and the loss is the cause worth saying),
    /// else the error itself.
    fn failure(&self, error: wgpu::Error, during: String) -> GpuError {
        self.lost().unwrap_or_else(|| GpuError::from_wgpu(error, during))
    }

    /// Fails if the device was lost or an uncaught error was recorded.
    pub fn check(&self, during: &str) -> Result<(), GpuError> {
        if let Some(lost) = self.lost() {
            return Err(lost);
        }
        let uncaptured = {
            let mut failures = self.failures.lock().unwrap_or_else(|e| e.into_inner());
            if let Some((reason, message)) = failures.lost.clone() {
                return Err(GpuError::DeviceLost { reason, message });
            }
            let first = (!failures.uncaptured.is_empty()).then(|| failures.uncaptured.remove(0));
            failures.uncaptured.clear();
            first
        };
        match uncaptured {
            Some(error) => Err(self.failure(error, during.to_string())),
            None => Ok(()),
        }
    }

    /// Runs `f` inside out-of-memory and validation error scopes and turns
    /// what they caught into an error naming `during`.
    pub fn scoped<T>(&self, during: impl FnOnce() -> String, f: impl FnOnce() -> T) -> Result<T, GpuError> {
        let memory = self.device.push_error_scope(wgpu::ErrorFilter::OutOfMemory);
        let validation = self.device.push_error_scope(wgpu::ErrorFilter::Validation);
        let value = f();
        let invalid = pollster::block_on(validation.pop());
        let oom = pollster::block_on(memory.pop());
        if let Some(error) = oom.or(invalid) {
            return Err(self.failure(error, during()));
        }
        Ok(value)
    }

    /// Waits (at most [`WAIT_TIMEOUT`]) for `submission` to finish and for
    /// the callbacks it triggers to run.
    pub fn wait(&self, submission: wgpu::SubmissionIndex, during: &str) -> Result<(), GpuError> {
        let result =
            self.device.poll(wgpu::PollType::Wait { submission_index: Some(submission), timeout: Some(WAIT_TIMEOUT) });
        self.check(during)?;
        match result {
            Ok(_) => Ok(()),
            Err(wgpu::PollError::Timeout) => {
                Err(GpuError::Timeout { during: during.to_string(), seconds: WAIT_TIMEOUT.as_secs() })
            }
            Err(e) => Err(GpuError::Validation { during: during.to_string(), message: e.to_string() }),
        }
    }

    /// The vertex this device's backend takes flat varyings from: the first
    /// on Vulkan, Metal and DX12 (WebGPU's rule), OpenGL's default, the last,
    /// on wgpu's OpenGL backend, which does not change it.
    pub fn provoking_vertex(&self) -> shadelab_scene::ProvokingVertex {
        match self.adapter.get_info().backend {
            wgpu::Backend::Gl => shadelab_scene::ProvokingVertex::Last,
            _ => shadelab_scene::ProvokingVertex::First,
        }
    }

    /// Whether render passes can be timed with timestamp queries.
    pub fn has_timestamps(&self) -> bool {
        self.device.features().contains(wgpu::Features::TIMESTAMP_QUERY)
    }

    /// The largest texture side the device allows.
    pub fn max_texture_side(&self) -> u32 {
        self.device.limits().max_texture_dimension_2d
    }
}

/// What the renderer asks of a device on `adapter`: timestamp queries where
/// the adapter has them (`bench`'s GPU times), 64-bit floats where it has
/// them (the user's `double`s, GLSL 4.00), and the adapter's own limits
/// (always grantable, and the largest textures it has: supersampled targets
/// are large). A window that opens the device for both (the viewer's) asks
/// the same.
pub fn device_descriptor(adapter: &wgpu::Adapter) -> wgpu::DeviceDescriptor<'static> {
    let features = adapter.features();
    let mut required_features = features & wgpu::Features::SHADER_F64;
    if features.contains(wgpu::Features::TIMESTAMP_QUERY) {
        required_features |= wgpu::Features::TIMESTAMP_QUERY;
    }
    wgpu::DeviceDescriptor {
        label: Some("shadelab"),
        required_features,
        required_limits: adapter.limits(),
        ..Default::default()
    }
}
