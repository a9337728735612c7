//! Where a scene's draws go ([`Pass`]: the plain render, or `explain`'s
//! probe) and what one object's draw is given ([`DrawContext`]).

use glam::Mat4;
use shadelab_scene::{Object, ObjectId, Scene};

use crate::Target;
use crate::detail::Explain;
use crate::pipeline::{DrawState, DrawStats, draw};

/// One object's draw, as every draw function takes it.
#[derive(Clone, Copy)]
pub(crate) struct DrawContext<'a> {
    /// The scene.
    pub scene: &'a Scene,
    /// The object drawn.
    pub object: ObjectId,
    /// The pass's projection.
    pub projection: Mat4,
    /// The window's supersampling factor per side (1 in a render target's pass).
    pub factor: u32,
    /// The pipeline's state.
    pub state: DrawState,
}

impl<'a> DrawContext<'a> {
    /// The object drawn.
    pub fn object(&self) -> &'a Object {
        self.scene.object(self.object)
    }
}

/// Where `crate::render::draw_scene` sends each object's draw: the plain render, or a
/// probe (`crate::explain`) that watches one pixel.
pub(crate) trait Pass {
    /// The target drawn into (its size is the viewport).
    fn target(&mut self) -> &mut Target;
    /// Draws `indices` of `cx`'s object with `program` under `cx.state`;
    /// by default into [`Pass::target`] and nothing more, as the plain
    /// render draws.
    fn draw<P: Explain>(&mut self, cx: &DrawContext, program: &P, vertices: u32, indices: &[u32]) -> DrawStats {
        draw(self.target(), &cx.state, program, vertices, indices)
    }
}

/// The plain render: each draw goes into the target as it is.
pub(crate) struct Render<'a> {
    pub target: &'a mut Target,
}

impl Pass for Render<'_> {
    fn target(&mut self) -> &mut Target {
        self.target
    }
}
