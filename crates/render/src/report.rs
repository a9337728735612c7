//! What both renderers report of the user's programs a scene draws: the
//! translator's warnings and the notes on uniforms set but not declared.

use std::collections::BTreeMap;

use shadelab_glsl::Reflection;
use shadelab_scene::{ProgramId, Scene};

/// The warnings and notes of the user's programs `drawn` (each scene
/// program with its translator's warnings and its reflection), in the
/// scene's program order: each warning once (two `Program` lines of the
/// same shaders warn once), and a note for each program whose `Program`
/// line sets uniforms its shaders do not declare
/// ([`crate::uniforms::undeclared`]).
pub fn program_report(
    scene: &Scene,
    drawn: &BTreeMap<ProgramId, (Vec<String>, &Reflection)>,
) -> (Vec<String>, Vec<String>) {
    let mut warnings: Vec<String> = Vec::new();
    for warning in drawn.values().flat_map(|(warnings, _)| warnings) {
        if !warnings.contains(warning) {
            warnings.push(warning.clone());
        }
    }
    let notes = (drawn.iter())
        .filter_map(|(&p, (_, reflection))| crate::uniforms::undeclared(scene.program(p), reflection))
        .collect();
    (warnings, notes)
}
