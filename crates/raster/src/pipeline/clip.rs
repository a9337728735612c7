//! Clipping in homogeneous clip space, before the perspective divide.
//!
//! A triangle entirely inside the view volume `−w ≤ x, y, z ≤ w` passes
//! untouched; one entirely outside a plane is dropped; the rest are clipped
//! (Sutherland–Hodgman) against each plane they cross and fanned back into
//! triangles. Clipping the sides as well as near and far keeps window
//! coordinates small, so the rasterizer's fixed-point edge functions never
//! overflow, and geometry behind the eye never reaches the divide.

use glam::Vec4;

use super::Varyings;

/// A vertex in clip space with its varyings.
#[derive(Debug, Clone, Copy)]
pub struct ClipVertex<V> {
    /// Clip-space position (`gl_Position`).
    pub position: Vec4,
    /// The vertex's varyings.
    pub varyings: V,
}

/// Signed distance of `p` to each clip plane, positive inside.
#[inline(always)]
fn distances(p: Vec4) -> [f32; 6] {
    [p.w + p.x, p.w - p.x, p.w + p.y, p.w - p.y, p.w + p.z, p.w - p.z]
}

/// Bit i set when `p` is outside plane i.
#[inline(always)]
pub fn outcode(p: Vec4) -> u8 {
    let d = distances(p);
    let mut code = 0;
    for (i, d) in d.iter().enumerate() {
        // NaN is outside too.
        if d.is_nan() || *d < 0.0 {
            code |= 1 << i;
        }
    }
    code
}

/// Clips a triangle against the planes in `planes` (an OR of outcodes) and
/// calls `emit` for each triangle of the result, in fan order from the first
/// surviving vertex (which keeps the original winding).
pub fn clip_triangle<V: Varyings>(
    triangle: [ClipVertex<V>; 3],
    planes: u8,
    scratch: &mut (Vec<ClipVertex<V>>, Vec<ClipVertex<V>>),
    mut emit: impl FnMut([ClipVertex<V>; 3]),
) {
    let (polygon, next) = scratch;
    polygon.clear();
    polygon.extend_from_slice(&triangle);
    for plane in 0..6 {
        if planes & (1 << plane) == 0 {
            continue;
        }
        next.clear();
        for i in 0..polygon.len() {
            let a = polygon[i];
            let b = polygon[(i + 1) % polygon.len()];
            let da = distances(a.position)[plane];
            let db = distances(b.position)[plane];
            let a_in = da >= 0.0;
            if a_in {
                next.push(a);
            }
            if a_in != (db >= 0.0) {
                let t = da / (da - db);
                if t.is_finite() {
                    next.push(ClipVertex {
                        position: a.position.lerp(b.position, t),
                        varyings: V::lerp(&a.varyings, &b.varyings, t),
                    });
                }
            }
        }
        std::mem::swap(polygon, next);
        if polygon.len() < 3 {
            return;
        }
    }
    for i in 1..polygon.len() - 1 {
        emit([polygon[0], polygon[i], polygon[i + 1]]);
    }
}
