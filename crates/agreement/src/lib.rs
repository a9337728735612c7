//! The GPU renderer's tests, in `tests/`: every image the GPU draws is held
//! against the CPU reference renderer's (`shadelab_raster`), the chapter's
//! exercises against their built-in programs, and the GPU's own errors and
//! notes. They live in a crate of their own because they build on both
//! renderers, which do not build on each other (both stand on
//! `shadelab_render`). The library is empty.
