//! [`ViewControls`]: how the mouse has turned, zoomed and panned the view,
//! and the camera that makes of a scene's.

use glam::{Mat4, Quat, Vec3};
use shadelab_scene::{Projection, Scene};

/// The mouse's view: a trackball rotation about the look-at point, a zoom
/// and a pan, applied in eye space before the scene's own view (the lights,
/// given in eye space, stay where they are, as in glman).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ViewControls {
    /// Rotation about the look-at point.
    pub rotation: Quat,
    /// Scale about the look-at point (1 = as the file says).
    pub zoom: f32,
    /// Shift in eye space, in units of the distance to the look-at point.
    pub pan: glam::Vec2,
    /// Projection switched between perspective and orthographic.
    pub switched_projection: bool,
}

impl Default for ViewControls {
    fn default() -> Self {
        ViewControls { rotation: Quat::IDENTITY, zoom: 1.0, pan: glam::Vec2::ZERO, switched_projection: false }
    }
}

impl ViewControls {
    /// `scene`'s camera with these controls applied.
    pub fn apply(&self, scene: &mut Scene) {
        let camera = &mut scene.camera;
        let d = (camera.eye - camera.center).length().max(1e-3);
        let to_center = Mat4::from_translation(Vec3::new(0.0, 0.0, -d));
        let controls = Mat4::from_translation(Vec3::new(self.pan.x * d, self.pan.y * d, 0.0))
            * to_center
            * Mat4::from_quat(self.rotation)
            * Mat4::from_scale(Vec3::splat(self.zoom))
            * to_center.inverse();
        camera.view = controls * camera.view;
        if self.switched_projection {
            camera.projection = match camera.projection {
                Projection::Perspective { fovy_degrees: fovy, near, far } => {
                    let h = d * (0.5 * fovy.to_radians()).tan();
                    let aspect = scene.window_size.x as f32 / scene.window_size.y.max(1) as f32;
                    Projection::Ortho { left: -h * aspect, right: h * aspect, bottom: -h, top: h, near, far }
                }
                Projection::Ortho { bottom, top, near, far, .. } => {
                    let fovy = 2.0 * ((0.5 * (top - bottom)) / d).atan().to_degrees();
                    Projection::Perspective { fovy_degrees: fovy.clamp(1.0, 170.0), near: near.max(1e-3), far }
                }
            };
        }
    }
}
