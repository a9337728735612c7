//! The storage buffers a compute stage writes ([`Memory`]): held as the
//! bytes a device would hold, each load and store placed by the module's
//! layout ([`crate::layout`]), so what one invocation writes the next one
//! reads, and the caller gets the bytes back as a readback would.

use naga::{GlobalVariable, Module};

use crate::Error;
use crate::value::{Path, Value};

/// Writable storage buffers by binding (`buffer` blocks that are not
/// `readonly`). Read-only ones are given to [`crate::Interpreter::new`]
/// with the uniform blocks.
#[derive(Debug, Clone, Default)]
pub struct Memory {
    buffers: Vec<(naga::ResourceBinding, Vec<u8>)>,
}

impl Memory {
    /// Holds `bytes` as the buffer at `binding` (replacing one there).
    pub fn insert(&mut self, binding: naga::ResourceBinding, bytes: Vec<u8>) {
        self.buffers.retain(|(b, _)| *b != binding);
        self.buffers.push((binding, bytes));
    }

    /// The bytes of the buffer at `binding`.
    pub fn bytes(&self, binding: naga::ResourceBinding) -> Option<&[u8]> {
        self.buffers.iter().find(|(b, _)| *b == binding).map(|(_, bytes)| bytes.as_slice())
    }

    /// The buffer of `var`, or an error naming it.
    fn buffer(&self, var: &GlobalVariable) -> Result<usize, Error> {
        let binding = var.binding.ok_or_else(|| Error::internal("a storage buffer without a binding"))?;
        self.buffers.iter().position(|(b, _)| *b == binding).ok_or_else(|| {
            Error::binding(format!(
                "no bytes for storage buffer `{}` (group {}, binding {})",
                var.name.as_deref().unwrap_or("?"),
                binding.group,
                binding.binding
            ))
        })
    }

    /// The value at `path` in `var`'s buffer.
    pub(crate) fn load(&self, module: &Module, var: &GlobalVariable, path: &Path) -> Result<Value, Error> {
        let bytes = &self.buffers[self.buffer(var)?].1;
        let types = &module.types;
        let (offset, inner) = crate::layout::locate(types, &types[var.ty].inner, path.steps(), bytes.len(), 0)?;
        crate::layout::decode(types, &inner, bytes, offset)
    }

    /// Writes `value` at `path` in `var`'s buffer.
    pub(crate) fn store(
        &mut self,
        module: &Module,
        var: &GlobalVariable,
        path: &Path,
        value: &Value,
    ) -> Result<(), Error> {
        let index = self.buffer(var)?;
        let bytes = &mut self.buffers[index].1;
        let types = &module.types;
        let (offset, inner) = crate::layout::locate(types, &types[var.ty].inner, path.steps(), bytes.len(), 0)?;
        crate::layout::encode(types, &inner, value, bytes, offset)
    }
}

/// Whether `var` is a storage buffer the module may write.
pub(crate) fn writable(var: &GlobalVariable) -> bool {
    matches!(var.space, naga::AddressSpace::Storage { access } if access.contains(naga::StorageAccess::STORE))
}
