//! The ranges every generator clamps its counts to, and the OBJ reader's caps.
//!
//! Callers validate user input themselves (a GLIB file's `Sphere 1 100000 2`
//! deserves a diagnostic); these limits only guarantee that no argument, not
//! even `u32::MAX`, makes a generator panic or allocate without bound. A value
//! below a minimum is raised to it, one above a maximum lowered to it.

/// Largest teapot granularity (patch subdivisions per side): 32 × 129² ≈ 533k
/// vertices, 1M triangles. The minimum is 1.
pub const MAX_TEAPOT_GRANULARITY: u32 = 128;

/// Fewest slices (segments around an axis) of a sphere, torus, cylinder, cone
/// or disk, and fewest rings of a torus.
pub const MIN_SLICES: u32 = 3;

/// Fewest stacks (segments from pole to pole) of a sphere.
pub const MIN_STACKS: u32 = 2;

/// Most slices, stacks or rings of any round shape, and most subdivisions of
/// a quad along either side. A sphere at the maximum has about 1M vertices.
pub const MAX_SEGMENTS: u32 = 1024;

/// Most hair strands.
pub const MAX_HAIR_STRANDS: u32 = 10_000;

/// Most segments in one hair strand (the minimum is 1).
pub const MAX_HAIR_SEGMENTS: u32 = 64;

/// Largest OBJ file read, in bytes (128 MiB).
pub const MAX_OBJ_BYTES: u64 = 128 << 20;

/// Most `v`, `vt` or `vn` lines (each counted separately) in an OBJ file.
pub const MAX_OBJ_ELEMENTS: usize = 4 << 20;

/// Most triangles in an OBJ file, after polygons are split into fans.
pub const MAX_OBJ_TRIANGLES: usize = 8 << 20;
