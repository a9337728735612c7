//! A look: how a scene is drawn on top of what its file says — another
//! shading or specular formula for every built-in program, hard spot edges,
//! wireframe. `compare`, the experiments and the viewer's halves all change
//! a scene through it.

use shadelab_light::{Specular, SpotEdge};
use shadelab_scene::{ProgramSource, Scene, Shading};

/// How one image is drawn, on top of what the scene says.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Look {
    /// Every built-in program shaded this way instead.
    pub shading: Option<Shading>,
    /// Every built-in program's specular formula instead.
    pub specular: Option<Specular>,
    /// Every spot light's edge made hard (OpenGL's cutoff).
    pub hard_spots: bool,
    /// Every shape drawn as a wireframe.
    pub wireframe: bool,
}

impl Look {
    /// The scene as it is.
    pub const NONE: Look = Look { shading: None, specular: None, hard_spots: false, wireframe: false };

    /// Every built-in program shaded `shading`.
    pub const fn shaded(shading: Shading) -> Look {
        Look { shading: Some(shading), ..Look::NONE }
    }

    /// In words, for the viewer's panel.
    #[cfg(feature = "viewer")]
    pub fn describe(&self) -> String {
        let shading = self.shading.map_or("as the scene says", Shading::name);
        let specular = match self.specular {
            None => "scene's",
            Some(Specular::Reflection) => "reflection",
            Some(Specular::HalfAngle) => "half-angle",
            Some(Specular::Anisotropic(_)) => "anisotropic",
        };
        let spots = if self.hard_spots { ", hard spots" } else { "" };
        let wire = if self.wireframe { ", wireframe" } else { "" };
        format!("shading {shading}, specular {specular}{spots}{wire}")
    }

    /// `scene` with this look applied.
    pub fn apply(&self, scene: &mut Scene) {
        for program in &mut scene.programs {
            if let ProgramSource::Builtin(builtin) = &mut program.source {
                if let Some(shading) = self.shading {
                    builtin.shading = shading;
                }
                if let Some(specular) = self.specular {
                    builtin.rules.specular = specular;
                }
            }
        }
        for object in &mut scene.objects {
            object.wireframe |= self.wireframe;
            if self.hard_spots {
                let lights: Vec<_> = object
                    .lights
                    .iter()
                    .map(|l| {
                        let mut l = *l;
                        l.spot.edge = SpotEdge::Hard;
                        l
                    })
                    .collect();
                object.lights = lights.into();
            }
        }
    }
}
