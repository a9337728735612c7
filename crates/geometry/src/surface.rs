//! [`Surface`]: the analytic shape a mesh samples, which gives the exact
//! normal anywhere on it.
//!
//! This is what the chapter calls *exact shading*: instead of interpolating
//! vertex normals across a triangle, the fragment stage interpolates the
//! object-space position (or, for the teapot, the patch parameters) and asks
//! the surface for its normal there. Implicit shapes (sphere, torus, planes,
//! box, cylinder, cone) use the position; the teapot uses the patch number and
//! the (u, v) parameters, which its mesh stores in `patches` and `tex_coords`.
//!
//! Interpolated positions lie slightly inside a curved surface (on the chord),
//! so implicit normals are computed from the direction to the position, not
//! from a closest-point projection that would need the point to be exact; for
//! shapes with several faces the nearest face is chosen.

use glam::{Vec2, Vec3};

/// The exact surface of a generated shape, in the shape's object space.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Surface {
    /// A sphere centred at the origin ([`crate::sphere`]).
    Sphere {
        /// Its radius.
        radius: f32,
    },
    /// A torus around the Z axis, centred at the origin ([`crate::torus`]).
    Torus {
        /// Distance from the centre to the middle of the tube.
        major: f32,
        /// Radius of the tube.
        minor: f32,
    },
    /// A plane (quads, disks); the normal is the same everywhere.
    Plane {
        /// The unit normal.
        normal: Vec3,
    },
    /// An axis-aligned box centred at the origin ([`crate::cube`]).
    Cuboid {
        /// Half its size along each axis.
        half_extents: Vec3,
    },
    /// A capped cylinder along +Z from z = 0 to z = `length` ([`crate::cylinder`]).
    Cylinder {
        /// Its radius.
        radius: f32,
        /// Its length.
        length: f32,
    },
    /// A cone along +Z, base at z = 0, apex at z = `height` ([`crate::cone`]).
    Cone {
        /// Radius of the base.
        radius: f32,
        /// Height of the apex.
        height: f32,
    },
    /// The Utah teapot ([`crate::teapot`]): normals from the Bézier patches.
    Teapot {
        /// Whether the mesh includes the four bottom patches.
        with_bottom: bool,
    },
}

impl Surface {
    /// The exact unit outward normal at a surface point.
    ///
    /// `position` is the object-space point (used by every shape but the
    /// teapot); `uv` and `patch` are the teapot's patch parameters and patch
    /// number (as stored in the teapot mesh's `tex_coords` and `patches`;
    /// `uv` is clamped to the unit square). Where the normal is undefined
    /// (the centre of a sphere, a cone's apex, a patch number out of range) a
    /// documented fallback is returned: +Y for the sphere and teapot, the
    /// shape's axis for the others. The result is always unit length and
    /// finite for finite input.
    pub fn normal_at(&self, position: Vec3, uv: Vec2, patch: u32) -> Vec3 {
        let n = match *self {
            Surface::Sphere { .. } => position.normalize_or(Vec3::Y),
            Surface::Torus { major, .. } => torus_normal(position, major),
            Surface::Plane { normal } => normal.normalize_or(Vec3::Z),
            Surface::Cuboid { half_extents } => cuboid_normal(position, half_extents),
            Surface::Cylinder { radius, length } => cylinder_normal(position, radius, length),
            Surface::Cone { radius, height } => cone_normal(position, radius, height),
            Surface::Teapot { .. } => crate::teapot::patch_normal(patch, uv),
        };
        if n.is_finite() { n } else { Vec3::Y }
    }
}

fn torus_normal(p: Vec3, major: f32) -> Vec3 {
    let radial = Vec3::new(p.x, p.y, 0.0).normalize_or(Vec3::X);
    (p - radial * major.abs()).normalize_or(radial)
}

fn cuboid_normal(p: Vec3, half: Vec3) -> Vec3 {
    let h = half.abs().max(Vec3::splat(f32::MIN_POSITIVE));
    let q = p / h;
    let a = q.abs();
    if a.x >= a.y && a.x >= a.z {
        Vec3::new(q.x.signum(), 0.0, 0.0)
    } else if a.y >= a.z {
        Vec3::new(0.0, q.y.signum(), 0.0)
    } else {
        Vec3::new(0.0, 0.0, q.z.signum())
    }
}

fn cylinder_normal(p: Vec3, radius: f32, length: f32) -> Vec3 {
    let (radius, length) = (radius.abs(), length.abs());
    let rho = p.x.hypot(p.y);
    let side = (rho - radius).abs();
    let bottom = p.z.abs();
    let top = (p.z - length).abs();
    if side <= bottom && side <= top {
        Vec3::new(p.x, p.y, 0.0).normalize_or(Vec3::X)
    } else if bottom <= top {
        Vec3::NEG_Z
    } else {
        Vec3::Z
    }
}

fn cone_normal(p: Vec3, radius: f32, height: f32) -> Vec3 {
    let (r, h) = (radius.abs(), height.abs());
    let rho = p.x.hypot(p.y);
    let slant = r.hypot(h);
    // Distance to the side line from (r, 0) to (0, h) in the (ρ, z) plane.
    let side = if slant > 0.0 { ((h * rho + r * p.z - r * h) / slant).abs() } else { f32::INFINITY };
    if p.z.abs() < side {
        return Vec3::NEG_Z;
    }
    let radial = Vec3::new(p.x, p.y, 0.0).normalize_or(Vec3::X);
    (radial * h + Vec3::Z * r).normalize_or(Vec3::Z)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn implicit_normals() {
        let s = Surface::Sphere { radius: 2.0 };
        assert_eq!(s.normal_at(Vec3::new(0.0, 0.0, -2.0), Vec2::ZERO, 0), Vec3::NEG_Z);
        assert_eq!(s.normal_at(Vec3::ZERO, Vec2::ZERO, 0), Vec3::Y);

        let t = Surface::Torus { major: 2.0, minor: 0.5 };
        let n = t.normal_at(Vec3::new(0.0, 2.0, 0.5), Vec2::ZERO, 0);
        assert!((n - Vec3::Z).length() < 1e-6);
        let n = t.normal_at(Vec3::new(-1.5, 0.0, 0.0), Vec2::ZERO, 0);
        assert!((n - Vec3::X).length() < 1e-6, "inner equator faces the axis");

        let b = Surface::Cuboid { half_extents: Vec3::new(1.0, 2.0, 3.0) };
        assert_eq!(b.normal_at(Vec3::new(0.9, 1.0, 1.0), Vec2::ZERO, 0), Vec3::X);
        assert_eq!(b.normal_at(Vec3::new(0.1, -1.9, 1.0), Vec2::ZERO, 0), Vec3::NEG_Y);

        let c = Surface::Cylinder { radius: 1.0, length: 4.0 };
        assert_eq!(c.normal_at(Vec3::new(0.0, -1.0, 2.0), Vec2::ZERO, 0), Vec3::NEG_Y);
        assert_eq!(c.normal_at(Vec3::new(0.2, 0.0, 4.0), Vec2::ZERO, 0), Vec3::Z);
        assert_eq!(c.normal_at(Vec3::new(0.2, 0.0, 0.0), Vec2::ZERO, 0), Vec3::NEG_Z);

        let k = Surface::Cone { radius: 1.0, height: 1.0 };
        let n = k.normal_at(Vec3::new(0.5, 0.0, 0.5), Vec2::ZERO, 0);
        assert!((n - Vec3::new(1.0, 0.0, 1.0).normalize()).length() < 1e-6);
        assert_eq!(k.normal_at(Vec3::new(0.1, 0.1, 0.0), Vec2::ZERO, 0), Vec3::NEG_Z);
    }

    #[test]
    fn normals_are_unit_even_for_nonsense() {
        let shapes = [
            Surface::Sphere { radius: 1.0 },
            Surface::Torus { major: 0.0, minor: 0.0 },
            Surface::Plane { normal: Vec3::ZERO },
            Surface::Cuboid { half_extents: Vec3::ZERO },
            Surface::Cylinder { radius: 0.0, length: 0.0 },
            Surface::Cone { radius: 0.0, height: 0.0 },
            Surface::Teapot { with_bottom: true },
        ];
        let points = [Vec3::ZERO, Vec3::splat(1e30), Vec3::new(0.0, 0.0, 1.0)];
        for s in shapes {
            for p in points {
                for (uv, patch) in [(Vec2::ZERO, 0), (Vec2::splat(f32::NAN), 99), (Vec2::splat(7.0), 3)] {
                    let n = s.normal_at(p, uv, patch);
                    assert!((n.length() - 1.0).abs() < 1e-5, "{s:?} at {p}: {n}");
                }
            }
        }
    }
}
