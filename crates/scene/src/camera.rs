//! The camera, built exactly as OpenGL's `gluLookAt`, `gluPerspective` and
//! `glOrtho` build their matrices, into OpenGL clip space (depth −1..1).
//!
//! The formulas are those of the OpenGL 2.1 reference pages, written out
//! entry by entry rather than taken from glam's helpers, so that a reader can
//! check them against the man pages. `gluLookAt` normalizes the side vector
//! `s = f × up` before computing `u = s × f`, as Mesa's GLU does (the man page
//! leaves `s` unnormalized, which only matters when `up` is not perpendicular
//! to the view direction).
//!
//! Renderers whose clip depth is 0..1 (wgpu) convert in one place of their
//! own; nothing here knows about them.

use glam::{Mat4, Vec3, Vec4};

/// glman's field of view when a file gives none (degrees).
pub const DEFAULT_FOVY: f32 = 50.0;
/// Near plane when `Perspective`/`Ortho` give none (shadelab's choice; glman's is not documented).
pub const DEFAULT_NEAR: f32 = 0.1;
/// Far plane when `Perspective`/`Ortho` give none (shadelab's choice).
pub const DEFAULT_FAR: f32 = 1000.0;
/// Eye of the view when a file has no `LookAt`: glman's, the origin,
/// looking down −Z with +Y up (OpenGL's initial modelview, the identity).
pub const DEFAULT_EYE: Vec3 = Vec3::ZERO;

/// How the camera projects: OpenGL's two classic projections.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Projection {
    /// `gluPerspective(fovy, aspect, near, far)`; the aspect comes from the
    /// image being rendered.
    Perspective {
        /// Vertical field of view in degrees.
        fovy_degrees: f32,
        /// Distance to the near clipping plane (> 0).
        near: f32,
        /// Distance to the far clipping plane (> near).
        far: f32,
    },
    /// `glOrtho(left, right, bottom, top, near, far)`, used as given whatever
    /// the image's aspect.
    Ortho {
        /// Left clipping plane.
        left: f32,
        /// Right clipping plane.
        right: f32,
        /// Bottom clipping plane.
        bottom: f32,
        /// Top clipping plane.
        top: f32,
        /// Near clipping plane (signed distance).
        near: f32,
        /// Far clipping plane (signed distance).
        far: f32,
    },
}

impl Default for Projection {
    /// `Perspective 50` with the default near and far planes.
    fn default() -> Self {
        Projection::Perspective { fovy_degrees: DEFAULT_FOVY, near: DEFAULT_NEAR, far: DEFAULT_FAR }
    }
}

/// The view (world → eye) and the projection (eye → clip).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Camera {
    /// How eye space is projected.
    pub projection: Projection,
    /// The viewing matrix `gluLookAt(eye, center, up)` makes.
    pub view: Mat4,
    /// The eye point of the `LookAt`, in world coordinates.
    pub eye: Vec3,
    /// The point looked at.
    pub center: Vec3,
    /// The up vector as given.
    pub up: Vec3,
}

impl Default for Camera {
    /// glman's: the eye at the origin looking down −Z (`LookAt 0 0 0  0 0 -1
    ///  0 1 0`, the identity view) and `Perspective 50`.
    fn default() -> Self {
        let (eye, center, up) = (DEFAULT_EYE, Vec3::NEG_Z, Vec3::Y);
        Camera { projection: Projection::default(), view: look_at(eye, center, up), eye, center, up }
    }
}

impl Camera {
    /// The projection matrix for an image of this aspect (width / height),
    /// in OpenGL clip space (depth −1..1). A non-positive or non-finite
    /// aspect counts as 1.
    pub fn projection_matrix(&self, aspect: f32) -> Mat4 {
        let aspect = if aspect.is_finite() && aspect > 0.0 { aspect } else { 1.0 };
        match self.projection {
            Projection::Perspective { fovy_degrees, near, far } => perspective(fovy_degrees, aspect, near, far),
            Projection::Ortho { left, right, bottom, top, near, far } => ortho(left, right, bottom, top, near, far),
        }
    }
}

/// `gluLookAt`: `M · T(−eye)` with `M`'s rows `s`, `u`, `−f`, where
/// `f = normalize(center − eye)`, `s = normalize(f × normalize(up))`,
/// `u = s × f`. Degenerate input (eye = center, up ∥ f) gives NaN entries;
/// lowering rejects it before calling this.
pub fn look_at(eye: Vec3, center: Vec3, up: Vec3) -> Mat4 {
    let f = (center - eye).normalize();
    let s = f.cross(up.normalize()).normalize();
    let u = s.cross(f);
    // Columns of M (its rows are s, u, -f).
    let m = Mat4::from_cols(
        Vec4::new(s.x, u.x, -f.x, 0.0),
        Vec4::new(s.y, u.y, -f.y, 0.0),
        Vec4::new(s.z, u.z, -f.z, 0.0),
        Vec4::W,
    );
    m * Mat4::from_translation(-eye)
}

/// `gluPerspective`: with `f = cot(fovy / 2)`,
///
/// ```text
/// | f/aspect  0   0                          0                        |
/// | 0         f   0                          0                        |
/// | 0         0   (far+near)/(near−far)      2·far·near/(near−far)    |
/// | 0         0   −1                         0                        |
/// ```
pub fn perspective(fovy_degrees: f32, aspect: f32, near: f32, far: f32) -> Mat4 {
    let f = 1.0 / (fovy_degrees.to_radians() / 2.0).tan();
    Mat4::from_cols(
        Vec4::new(f / aspect, 0.0, 0.0, 0.0),
        Vec4::new(0.0, f, 0.0, 0.0),
        Vec4::new(0.0, 0.0, (far + near) / (near - far), -1.0),
        Vec4::new(0.0, 0.0, 2.0 * far * near / (near - far), 0.0),
    )
}

/// `glOrtho`:
///
/// ```text
/// | 2/(r−l)  0        0         −(r+l)/(r−l) |
/// | 0        2/(t−b)  0         −(t+b)/(t−b) |
/// | 0        0        −2/(f−n)  −(f+n)/(f−n) |
/// | 0        0        0         1            |
/// ```
pub fn ortho(left: f32, right: f32, bottom: f32, top: f32, near: f32, far: f32) -> Mat4 {
    Mat4::from_cols(
        Vec4::new(2.0 / (right - left), 0.0, 0.0, 0.0),
        Vec4::new(0.0, 2.0 / (top - bottom), 0.0, 0.0),
        Vec4::new(0.0, 0.0, -2.0 / (far - near), 0.0),
        Vec4::new(
            -(right + left) / (right - left),
            -(top + bottom) / (top - bottom),
            -(far + near) / (far - near),
            1.0,
        ),
    )
}

/// `glRotate(angle, x, y, z)` as its reference page writes it, for a unit
/// axis (x, y, z), c = cos(angle), s = sin(angle):
///
/// ```text
/// | x²(1−c)+c    xy(1−c)−zs   xz(1−c)+ys   0 |
/// | yx(1−c)+zs   y²(1−c)+c    yz(1−c)−xs   0 |
/// | xz(1−c)−ys   yz(1−c)+xs   z²(1−c)+c    0 |
/// | 0            0            0            1 |
/// ```
///
/// The axis is normalized here; a zero axis gives NaN entries (lowering
/// rejects it before calling this).
pub fn rotate(angle_degrees: f32, axis: Vec3) -> Mat4 {
    let Vec3 { x, y, z } = axis.normalize();
    let (s, c) = angle_degrees.to_radians().sin_cos();
    let t = 1.0 - c;
    Mat4::from_cols(
        Vec4::new(x * x * t + c, y * x * t + z * s, x * z * t - y * s, 0.0),
        Vec4::new(x * y * t - z * s, y * y * t + c, y * z * t + x * s, 0.0),
        Vec4::new(x * z * t + y * s, y * z * t - x * s, z * z * t + c, 0.0),
        Vec4::W,
    )
}
