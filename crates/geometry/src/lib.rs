//! Meshes for the lighting lab: the Utah teapot from its Bézier patches, the
//! sphere, torus, cube, quads, cylinder, cone, disk, hair, OBJ files and ESRI
//! shapefiles, with normals and tangents that are exact wherever the shape
//! has them.
//!
//! # Brief overview
//!
//! Every generator returns a [`Mesh`]: per-vertex positions, unit normals,
//! optional unit tangents, texture coordinates and colours, and a triangle
//! list wound counter-clockwise seen from outside (OpenGL's front face). A
//! mesh that samples an analytic shape also carries that shape as a
//! [`Surface`], whose [`Surface::normal_at`] gives the exact normal at any
//! surface point, for the chapter's "exact shading". The generators are
//! [`teapot`] (Newell's 32 patches, normals from the patch derivatives),
//! [`sphere`] (with a [`SphereTangent`] field for anisotropic shading),
//! [`torus`], [`cube`], [`quad`] (on a [`QuadPlane`]), [`cylinder`], [`cone`],
//! [`disk`] and [`hair`] (strands as thin ribbons, set by [`HairParams`]).
//! [`load_obj`] and [`parse_obj`] read Wavefront OBJ files through `tobj`
//! (options in [`ObjOptions`]), computing what the file lacks, and
//! [`Mesh::write_obj`] writes any mesh back. Everything that can fail returns
//! a [`GeometryError`]; OBJ errors name the file, line and column
//! ([`ObjErrorKind`] says what was wrong).
//!
//! # Conventions
//!
//! - Right-handed object space, +Y up for the teapot, the sphere's poles and
//!   the hair; the torus, cylinder, cone and disk follow GLUT/GLU and use +Z as
//!   their axis (each function's documentation says which).
//! - Normals are unit length and point outward; tangents, where present, are
//!   unit length and perpendicular to the normal.
//! - Sizes and counts are clamped to documented ranges (see [`limits`]), so no
//!   argument, `u32::MAX` included, makes a generator panic or allocate
//!   without bound. Sizes are used by absolute value; non-finite sizes give
//!   non-finite positions, which [`Mesh::validate`] reports.

pub mod limits;

mod adjacency;
mod error;
mod hair;
mod mesh;
mod normals;
mod obj;
mod shapes;
mod shp;
mod sphere;
mod surface;
mod teapot;
mod teapot_data;
pub mod tessellation;
mod torus;

pub use adjacency::{Adjacency, lines_adjacency, with_adjacency};
pub use error::{ElementKind, GeometryError, ObjErrorKind};
pub use glam::{Vec2, Vec3, Vec4};
pub use hair::{HairParams, hair};
pub use mesh::{Aabb, Mesh};
pub use obj::{ObjOptions, load_obj, parse_obj, parse_obj_bytes};
pub use shapes::{QuadPlane, cone, cube, cylinder, disk, disk_rings, point_cloud, quad, quad_box, triangles, x_arrow};
pub use shp::{MAX_SHP_POINTS, load_shp, parse_shp};
pub use sphere::{SphereTangent, sphere};
pub use surface::Surface;
pub use teapot::{TEAPOT_PATCH_COUNT, TeapotPatch, teapot, teapot_patches};
pub use torus::torus;
