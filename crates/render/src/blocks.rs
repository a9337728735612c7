//! The two uniform blocks every translated program reads: the state block
//! (binding 0, [`StateBlock`]: matrices,
//! materials, lights, the viewport) and the user block (binding 1, the
//! `Program` line's values packed by [`crate::uniforms`], glman's `Timer`
//! included). Both renderers feed the same bytes.

use glam::{Mat4, Vec2};
use shadelab_glsl::Reflection;
use shadelab_glsl::state::StateBlock;
use shadelab_light::Rules;
use shadelab_scene::{Object, ProgramId, Scene, TIMER_UNIFORM, UniformValue};

use crate::RenderError;

/// The state block (binding 0) of `object` drawn with `rules` in a pass of
/// `viewport` pixels with `projection`, supersampled `factor` times per
/// side.
pub fn state_block(
    scene: &Scene,
    object: &Object,
    projection: Mat4,
    viewport: Vec2,
    rules: Rules,
    factor: u32,
) -> StateBlock {
    let mut state = StateBlock::new(
        scene.camera.view * object.model,
        projection,
        object.model,
        object.color,
        viewport,
        &object.materials,
        &object.lights,
        &object.light_model,
        rules,
    );
    state.supersample = factor as i32;
    state
}

/// The user block (binding 1) of scene program `p` as the translated
/// program's `reflection` lays it out: each uniform the `Program` line sets,
/// glman's `Timer` (the scene's timer, unless the line sets it), the rest
/// their initializers or 0 ([`crate::uniforms::pack`]). A value that does
/// not fit its uniform is an error at that value on the line.
pub fn user_block(scene: &Scene, id: ProgramId, reflection: &Reflection) -> Result<Vec<u8>, RenderError> {
    let program = scene.program(id);
    let timer = UniformValue::Float(scene.timer.value);
    let lookup = |name: &str| program.uniform(name).or((name == TIMER_UNIFORM).then_some(&timer));
    crate::uniforms::pack(reflection, lookup)
        .map_err(|e| RenderError::at_uniform(scene, program, &e.name, e.to_string()))
}
