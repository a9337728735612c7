//! [`GpuError`], the one error type of the GPU renderer.
//!
//! Every way the GPU path can fail ends here with a message a user can act
//! on: no adapter (and which backends were searched), an `--adapter` that
//! names none, a device that was lost or ran out of memory, a wgpu
//! validation error (a bug in this crate or in a translated shader: the
//! message says which object), a GLSL translation error (located in the
//! user's file), a prepared scene drawn or read after the render target
//! changed size, or a wait for the GPU that timed out. Nothing waits forever:
//! every wait on the device has a timeout (see [`crate::device`]).

/// What can go wrong on the GPU path.
#[derive(Debug, thiserror::Error)]
pub enum GpuError {
    /// wgpu found no adapter at all.
    #[error(
        "no GPU adapter found (backends searched: {backends}); install a Vulkan driver — on Debian/Ubuntu \
         without a GPU, `apt-get install mesa-vulkan-drivers` gives Mesa's lavapipe — or use `--renderer cpu`"
    )]
    NoAdapter {
        /// The backends wgpu was allowed to search.
        backends: String,
    },
    /// `--adapter` names no adapter.
    #[error("no adapter matches `{wanted}`; the adapters are:\n{available}")]
    AdapterNotFound {
        /// What was asked for.
        wanted: String,
        /// The list of adapters, one a line.
        available: String,
    },
    /// The adapter refused to create a device.
    #[error("cannot open a device on adapter `{adapter}`: {message}")]
    RequestDevice {
        /// The adapter's name.
        adapter: String,
        /// wgpu's reason.
        message: String,
    },
    /// The device was lost (driver reset, GPU removed, or destroyed).
    #[error("the GPU device was lost ({reason}): {message}")]
    DeviceLost {
        /// wgpu's reason code, in words.
        reason: String,
        /// The driver's message.
        message: String,
    },
    /// The GPU ran out of memory while creating or using a resource.
    #[error("the GPU ran out of memory {during}; try a smaller --size or fewer --samples")]
    OutOfMemory {
        /// What was being done.
        during: String,
    },
    /// wgpu rejected an operation (a bug in shadelab or a shader naga accepted but wgpu did not).
    #[error("wgpu rejected {during}: {message}")]
    Validation {
        /// What was being done.
        during: String,
        /// wgpu's message.
        message: String,
    },
    /// The GPU did not finish in time.
    #[error("the GPU did not finish {during} within {seconds} s (device hung or lost?)")]
    Timeout {
        /// What was being waited for.
        during: String,
        /// The timeout.
        seconds: u64,
    },
    /// A prepared scene was drawn or read back after another size was
    /// prepared: the render target it was made for is gone.
    #[error("the scene was prepared for another target size; prepare it again")]
    StaleSize,
    /// Reading the rendered image back failed.
    #[error("cannot read the image back from the GPU: {0}")]
    Readback(String),
    /// A shader failed to translate or compile.
    #[error(transparent)]
    Shader(#[from] shadelab_glsl::Error),
    /// The image is larger than the device's textures can be.
    #[error(
        "a {width}×{height} render target (the image size times the samples' grid) exceeds this adapter's \
         largest texture, {max}×{max}; use a smaller --size or fewer --samples"
    )]
    TooLarge {
        /// Width asked for, supersampled.
        width: u32,
        /// Height asked for, supersampled.
        height: u32,
        /// The device limit per side.
        max: u32,
    },
    /// The scene cannot be drawn as the options and its files ask, by the
    /// rules both renderers share: a size or sample count out of range, a
    /// `Program` line value that does not fit, a shader file unreadable.
    #[error(transparent)]
    Options(#[from] shadelab_render::RenderError),
    /// An object has more lights than the state block holds.
    #[error(
        "{object} has {count} lights; the GPU state block holds {max} (OpenGL's GL_MAX_LIGHTS); \
         the CPU renderer draws all of them"
    )]
    TooManyLights {
        /// The object's label.
        object: String,
        /// Its lights.
        count: usize,
        /// The most the block holds.
        max: usize,
    },
    /// A program uses something the GPU renderer does not feed yet.
    #[error("program `{program}`: {message}")]
    Unsupported {
        /// The program's name.
        program: String,
        /// What is missing.
        message: String,
    },
}

impl GpuError {
    /// Turns a wgpu error caught in an error scope into a [`GpuError`].
    pub(crate) fn from_wgpu(error: wgpu::Error, during: impl Into<String>) -> GpuError {
        let during = during.into();
        match error {
            wgpu::Error::OutOfMemory { .. } => GpuError::OutOfMemory { during },
            wgpu::Error::Validation { description, .. } => GpuError::Validation { during, message: description },
            wgpu::Error::Internal { description, .. } => GpuError::Validation { during, message: description },
        }
    }
}
