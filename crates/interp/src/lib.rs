//! A naga IR interpreter: runs the vertex, fragment or compute entry point
//! of a validated [`naga::Module`] on the CPU, one invocation at a time.
//!
//! # Brief overview
//!
//! [`Interpreter::new`] takes a module, the stage to run and the bytes of
//! its uniform buffers ([`Buffers`]), decoded once into values. Each
//! [`Interpreter::run`] is one invocation: the entry point's inputs in the
//! order of [`Interpreter::inputs`] (vertex attributes, varyings, built-ins
//! such as `@builtin(position)`), the [`Textures`] its samplers read, and,
//! for a fragment stage that takes derivatives, the inputs of its quad
//! neighbours ([`Quad`]). It returns the outputs in the order of
//! [`Interpreter::outputs`], or [`Outcome::Discarded`].
//!
//! A compute entry point (the stages shadelab's translator makes of
//! geometry and tessellation shaders) runs with [`Interpreter::dispatch`]:
//! its invocations in order, reading read-only storage buffers given with
//! the uniforms and reading and writing the others in a [`Memory`], held as
//! the bytes a device holds, each access placed by the module's layout.
//!
//! # What it runs
//!
//! Everything shadelab's GLSL translator emits and the course's shaders
//! use: scalars (`bool`, `int`, `uint`, `float`, `double`), vectors,
//! matrices, arrays, structs, uniform blocks, storage buffers, private and
//! local variables,
//! pointers (`inout`/`out` arguments), `if`, `switch` with fall-through,
//! loops with `break`, `continue` and `break if`, `return`, `discard`,
//! function calls, every operator ([`ops`]), the math built-ins ([`math`]),
//! derivatives, and texture sampling, fetching and size queries. What it
//! cannot run (atomics, storage images, ray queries, subgroup operations,
//! `modf`/`frexp`'s structs, pack/unpack) is an [`Error`] naming the
//! construct and where the module has it, never a panic.
//!
//! # Derivatives, as a GPU's 2×2 quads give them
//!
//! A GPU runs fragments in 2×2 quads and takes `dFdx`/`dFdy` (and an
//! implicit texture level of detail) as the difference between the two
//! fragments of a row or a column of the quad. [`Interpreter::run`] with a
//! [`Quad`] first runs the horizontal and vertical neighbours, recording
//! the value at each derivative site (a `Derivative` expression's argument,
//! an implicitly levelled `ImageSample`'s coordinate) in order; then the
//! fragment itself, whose k-th derivative site is the difference between
//! its own value and the neighbour's k-th. Where control flow differs
//! between them (GLSL leaves derivatives undefined there) the difference is
//! 0. In the neighbours, derivative sites give 0 and implicit sampling uses
//! level 0: a derivative of a derivative is 0.
//!
//! # Undefined behaviour, defined
//!
//! As naga's back ends and Mesa's lavapipe define it: integer division by
//! zero gives the dividend, remainder by zero 0 ([`ops`]); an index out of
//! range is clamped to the last element (wgpu's `Restrict` bounds checks);
//! `pow` is `exp2(y·log2 x)`, except that a constant exponent of 0, 1, 2
//! or 4 multiplies, per component, as Mesa's NIR rewrites it, so
//! `pow(d, 2.)` of a negative `d` is `d·d` ([`math::constant_pow`]);
//! 32-bit denormals are flushed to zero, as operands and results
//! ([`value::flush`]); `float(int(x))` is `trunc(x)` within the integers.
//! A loop that runs more than [`MAX_ITERATIONS`] times stops with
//! [`ErrorKind::RunawayLoop`] at the loop; calls nest at most
//! [`MAX_CALL_DEPTH`] deep.

mod constant;
mod eval;
mod exec;
mod layout;
pub mod math;
mod memory;
pub mod ops;
mod textures;
pub mod trace;
pub mod value;

pub use exec::{Buffers, Derivatives, Interpreter, Neighbour, Outcome, Quad, derivatives};
pub use memory::Memory;
pub use textures::{Level, NoTextures, Sample, Textures};
pub use trace::{Computed, Tracer};
pub use value::{Scalar, Value, Vector};

/// The most iterations one execution of a loop may take.
pub const MAX_ITERATIONS: u64 = 1 << 20;
/// How deep function calls may nest.
pub const MAX_CALL_DEPTH: usize = 64;

/// Why an invocation could not run.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[error("{kind}")]
pub struct Error {
    /// What went wrong.
    pub kind: ErrorKind,
    /// Where in the module's source (the text naga compiled) it happened,
    /// when the module has spans.
    pub span: Option<std::ops::Range<usize>>,
}

/// The kinds of [`Error`].
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum ErrorKind {
    /// A construct the interpreter does not run.
    #[error("the CPU interpreter cannot run {0}")]
    Unsupported(String),
    /// A loop ran more than [`MAX_ITERATIONS`] times.
    #[error("a loop ran more than {MAX_ITERATIONS} times: it stops here, as a GPU driver would stop a hung shader")]
    RunawayLoop,
    /// Calls nested more than [`MAX_CALL_DEPTH`] deep.
    #[error("function calls nest more than {MAX_CALL_DEPTH} deep (GLSL has no recursion)")]
    TooDeep,
    /// What the caller gave does not fit the module (a missing uniform
    /// buffer, the wrong number of inputs).
    #[error("{0}")]
    Binding(String),
    /// The module is not what validation promises (a bug of the
    /// interpreter or of its caller).
    #[error("internal error of the interpreter: {0}")]
    Internal(String),
}

/// The variant name of a naga enum value (`Atomic` of `Atomic { … }`), for
/// errors naming what the interpreter does not run.
pub(crate) fn variant_name(value: &impl std::fmt::Debug) -> String {
    format!("{value:?}").chars().take_while(|c| c.is_alphanumeric()).collect()
}

impl Error {
    /// A construct the interpreter does not run.
    pub fn unsupported(what: impl Into<String>) -> Error {
        Error { kind: ErrorKind::Unsupported(what.into()), span: None }
    }

    /// A broken expectation.
    pub fn internal(what: impl Into<String>) -> Error {
        Error { kind: ErrorKind::Internal(what.into()), span: None }
    }

    /// A mismatch between the caller's resources and the module.
    pub fn binding(what: impl Into<String>) -> Error {
        Error { kind: ErrorKind::Binding(what.into()), span: None }
    }

    /// The error at `span`, unless it already has a place.
    pub fn at(mut self, span: naga::Span) -> Error {
        if self.span.is_none() {
            self.span = span.to_range();
        }
        self
    }
}
