//! The state block's GLSL (`state.glsl`) and its Rust mirror
//! (`shadelab_glsl::state`) must agree byte for byte: every member offset and
//! every struct size, as naga lays the compiled block out.

use std::mem::{offset_of, size_of};

use naga::{Module, TypeInner};
use shadelab_glsl::state::{self, GpuMaterial, LightBlock, LightProductBlock, StateBlock};

fn compiled_state() -> Module {
    let text =
        format!("#version 450\n{}\nvoid main() {{ gl_Position = shadelab_state.uModelViewMatrix[0]; }}\n", state::GLSL);
    let module = naga::front::glsl::Frontend::default()
        .parse(&naga::front::glsl::Options::from(naga::ShaderStage::Vertex), &text)
        .unwrap_or_else(|e| panic!("state.glsl does not compile: {e:?}"));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("state.glsl does not validate: {e:?}"));
    module
}

/// (member name, offset) of the struct type called `name`, and its span.
fn layout(module: &Module, name: &str) -> (Vec<(String, u32)>, u32) {
    for (_, ty) in module.types.iter() {
        if ty.name.as_deref() == Some(name)
            && let TypeInner::Struct { members, span } = &ty.inner
        {
            return (members.iter().map(|m| (m.name.clone().unwrap_or_default(), m.offset)).collect(), *span);
        }
    }
    panic!("no struct {name} in the compiled state block");
}

fn check(module: &Module, name: &str, rust_size: usize, rust: &[(&str, usize)]) {
    let (members, span) = layout(module, name);
    let names: Vec<&str> = members.iter().map(|(n, _)| n.as_str()).collect();
    let expected: Vec<&str> = rust.iter().map(|(n, _)| *n).collect();
    assert_eq!(names, expected, "{name}: member list differs from the Rust mirror");
    for ((member, gpu), (_, cpu)) in members.iter().zip(rust) {
        assert_eq!(*gpu as usize, *cpu, "{name}.{member}: naga offset {gpu}, Rust offset {cpu}");
    }
    assert_eq!(span as usize, rust_size, "{name}: naga size {span}, Rust size {rust_size}");
}

#[test]
fn light_struct_matches_gpu_light() {
    let module = compiled_state();
    check(
        &module,
        "ShadelabLight",
        size_of::<LightBlock>(),
        &[
            ("ambient", offset_of!(LightBlock, ambient)),
            ("diffuse", offset_of!(LightBlock, diffuse)),
            ("specular", offset_of!(LightBlock, specular)),
            ("position", offset_of!(LightBlock, position)),
            ("halfVector", offset_of!(LightBlock, half_vector)),
            ("spotDirection", offset_of!(LightBlock, spot_direction)),
            ("spotExponent", offset_of!(LightBlock, spot_exponent)),
            ("spotCutoff", offset_of!(LightBlock, spot_cutoff)),
            ("spotCosCutoff", offset_of!(LightBlock, spot_cos_cutoff)),
            ("constantAttenuation", offset_of!(LightBlock, constant_attenuation)),
            ("linearAttenuation", offset_of!(LightBlock, linear_attenuation)),
            ("quadraticAttenuation", offset_of!(LightBlock, quadratic_attenuation)),
            ("spotEdgeWidth", offset_of!(LightBlock, spot_edge_width)),
            ("_pad0", offset_of!(LightBlock, _pad0)),
            ("_pad1", offset_of!(LightBlock, _pad1)),
        ],
    );
}

#[test]
fn material_struct_matches_gpu_material() {
    let module = compiled_state();
    let pad = offset_of!(GpuMaterial, _pad);
    check(
        &module,
        "ShadelabMaterial",
        size_of::<GpuMaterial>(),
        &[
            ("emission", offset_of!(GpuMaterial, emission)),
            ("ambient", offset_of!(GpuMaterial, ambient)),
            ("diffuse", offset_of!(GpuMaterial, diffuse)),
            ("specular", offset_of!(GpuMaterial, specular)),
            ("shininess", offset_of!(GpuMaterial, shininess)),
            ("_pad0", pad),
            ("_pad1", pad + 4),
            ("_pad2", pad + 8),
        ],
    );
}

#[test]
fn state_block_matches_gpu_state() {
    let module = compiled_state();
    check(
        &module,
        "ShadelabState",
        size_of::<StateBlock>(),
        &[
            ("uModelViewMatrix", offset_of!(StateBlock, model_view)),
            ("uProjectionMatrix", offset_of!(StateBlock, projection)),
            ("uModelViewProjectionMatrix", offset_of!(StateBlock, model_view_projection)),
            ("uModelMatrix", offset_of!(StateBlock, model)),
            ("uNormalMatrix", offset_of!(StateBlock, normal_matrix)),
            ("uLightModelAmbient", offset_of!(StateBlock, light_model_ambient)),
            ("uColor", offset_of!(StateBlock, color)),
            ("uLightCount", offset_of!(StateBlock, light_count)),
            ("uLocalViewer", offset_of!(StateBlock, local_viewer)),
            ("uTwoSided", offset_of!(StateBlock, two_sided)),
            ("uSpecularRule", offset_of!(StateBlock, specular_rule)),
            ("uAmbientRule", offset_of!(StateBlock, ambient_rule)),
            ("uSupersample", offset_of!(StateBlock, supersample)),
            ("uViewport", offset_of!(StateBlock, viewport)),
            ("uSeparateSpecular", offset_of!(StateBlock, separate_specular)),
            ("uFrontMaterial", offset_of!(StateBlock, front_material)),
            ("uBackMaterial", offset_of!(StateBlock, back_material)),
            ("uLightSource", offset_of!(StateBlock, lights)),
            ("uFrontLightModelProduct", offset_of!(StateBlock, front_scene_color)),
            ("uBackLightModelProduct", offset_of!(StateBlock, back_scene_color)),
            ("uFrontLightProduct", offset_of!(StateBlock, front_light_products)),
            ("uBackLightProduct", offset_of!(StateBlock, back_light_products)),
        ],
    );
    check(
        &module,
        "ShadelabLightProduct",
        size_of::<LightProductBlock>(),
        &[
            ("ambient", offset_of!(LightProductBlock, ambient)),
            ("diffuse", offset_of!(LightProductBlock, diffuse)),
            ("specular", offset_of!(LightProductBlock, specular)),
        ],
    );
    check(&module, "ShadelabLightModelProduct", 16, &[("sceneColor", 0)]);
    // The arrays' strides are the Rust structs' sizes.
    let strides: Vec<u32> = (module.types.iter())
        .filter_map(|(_, ty)| match ty.inner {
            TypeInner::Array { stride, .. } => Some(stride),
            _ => None,
        })
        .collect();
    assert_eq!(strides, [size_of::<LightBlock>() as u32, size_of::<LightProductBlock>() as u32]);
    assert_eq!(size_of::<StateBlock>(), 2368);
}

#[test]
fn the_block_is_at_binding_zero() {
    let module = compiled_state();
    let binding = module.global_variables.iter().find_map(|(_, var)| var.binding);
    assert_eq!(binding, Some(naga::ResourceBinding { group: 0, binding: state::STATE_BINDING }));
}

#[test]
fn surface_block_matches_gpu_surface() {
    use shadelab_glsl::state::GpuSurface;
    let text = format!(
        "#version 450\n{}\nvoid main() {{ gl_Position = shadelab_surface.uPatchPoints[shadelab_surface.uSurfaceKind.x]; }}\n",
        state::SURFACE_GLSL
    );
    let module = naga::front::glsl::Frontend::default()
        .parse(&naga::front::glsl::Options::from(naga::ShaderStage::Vertex), &text)
        .unwrap_or_else(|e| panic!("surface.glsl does not compile: {e:?}"));
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default())
        .validate(&module)
        .unwrap_or_else(|e| panic!("surface.glsl does not validate: {e:?}"));
    check(
        &module,
        "ShadelabSurface",
        size_of::<GpuSurface>(),
        &[
            ("uSurfaceKind", offset_of!(GpuSurface, kind)),
            ("uSurfaceParams", offset_of!(GpuSurface, params)),
            ("uPatchPoints", offset_of!(GpuSurface, patch_points)),
        ],
    );
    let binding = module.global_variables.iter().find_map(|(_, var)| var.binding);
    assert_eq!(binding, Some(naga::ResourceBinding { group: 0, binding: state::SURFACE_BINDING }));
}
