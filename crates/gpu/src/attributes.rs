//! Where each attribute a draw reads comes from ([`AttributeSource`]), and
//! where a constant one lies in the draw's constants buffer: what the
//! pipelines, the geometry and tessellation stages and the frame agree on.

use shadelab_glsl::AttributeKind;

/// Where a draw's attribute comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum AttributeSource {
    /// A per-vertex buffer of the mesh.
    Mesh,
    /// A constant for the whole draw (OpenGL's current value of an attribute
    /// with no array enabled): the object's `Color` for `aColor`, zero for
    /// the others. Fed as a one-instance buffer.
    Constant,
}

/// Offset of each constant attribute in a draw's constants buffer: the
/// colour at 0, zeros at 16.
pub(crate) fn constant_offset(kind: AttributeKind) -> u64 {
    if kind == AttributeKind::Color { 0 } else { 16 }
}
