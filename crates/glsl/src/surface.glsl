// shadelab's surface block (exact shading only): the analytic surface the
// mesh samples, so that the fragment stage can compute the exact normal
// (shadelab_geometry::Surface::normal_at). Inserted by crates/glsl when a
// stage reads uSurfaceKind, uSurfaceParams or uPatchPoints; mirrored by
// shadelab_glsl::state::GpuSurface.
layout(set = 0, binding = 2, std140) uniform ShadelabSurface {
    ivec4 uSurfaceKind;      //    0  x: 0 none (interpolated normal), 1 sphere, 2 torus, 3 plane,
                             //       4 cuboid, 5 cylinder, 6 cone, 7 teapot (Bezier patches)
    vec4  uSurfaceParams;    //   16  sphere: x radius; torus: x major, y minor; plane: xyz normal;
                             //       cuboid: xyz half extents; cylinder: x radius, y length;
                             //       cone: x radius, y height
    vec4  uPatchPoints[512]; //   32  teapot: 32 patches x 16 control points, row by row
                             //       (point 4*row + column), object space; w of a patch's
                             //       point 0 is -1 when the patch's Pu x Pv points inward
} shadelab_surface;          // 8224
