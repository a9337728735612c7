//! The built-in programs in `shaders/`: each translates and validates
//! through the same path as a user's shaders, exports valid WGSL, and has the
//! interface crates/gpu feeds (attributes, varyings, blocks).

mod common;

use shadelab_glsl::{AttributeKind as A, BUILTINS, builtin, builtin_source};

#[test]
fn every_builtin_translates_validates_and_exports() {
    for name in BUILTINS {
        let program = builtin(name).unwrap_or_else(|e| panic!("{name}:\n{e}"));
        common::wgsl_round_trip(name, &program.vertex);
        common::wgsl_round_trip(name, &program.fragment);
        let r = &program.reflection;
        assert!(r.uses_state, "{name} reads the state block");
        assert_eq!(r.uniform_block_size, 0, "{name} has no user uniforms");
        assert!(r.varyings.iter().all(|v| v.used_by_fragment), "{name}: every varying is read");
    }
}

fn attributes(name: &str) -> Vec<A> {
    builtin(name).unwrap().reflection.attributes.iter().map(|a| a.kind).collect()
}

fn varyings(name: &str) -> Vec<(String, bool, bool)> {
    builtin(name).unwrap().reflection.varyings.iter().map(|v| (v.name.clone(), v.flat, v.noperspective)).collect()
}

#[test]
fn per_vertex_programs_pass_front_and_back_colours() {
    // The colours are flat or smooth; the texture coordinate is always smooth.
    let flat = |f: bool| {
        vec![
            ("vColor".to_string(), f, false),
            ("vBackColor".to_string(), f, false),
            ("vTexCoord".to_string(), false, false),
        ]
    };
    assert_eq!(varyings("flat"), flat(true));
    assert_eq!(varyings("smooth"), flat(false));
    assert_eq!(varyings("fixedfunction"), flat(false));
    for name in ["flat", "smooth", "fixedfunction", "phong", "spot"] {
        assert_eq!(attributes(name), [A::Vertex, A::Normal, A::TexCoord0], "{name}");
    }
}

#[test]
fn per_fragment_programs_pass_the_normal_and_eye_position() {
    for name in ["phong", "spot", "anisotropic", "exact"] {
        let v = varyings(name);
        assert_eq!(v[0].0, "vNormal", "{name}");
        assert_eq!(v[1].0, "vECpos", "{name}");
    }
    assert_eq!(attributes("anisotropic"), [A::Vertex, A::Normal, A::TexCoord0, A::Tangent]);
}

#[test]
fn every_builtin_but_the_wireframe_modulates_by_utexunit() {
    for name in BUILTINS {
        let samplers: Vec<String> = builtin(name).unwrap().reflection.samplers.iter().map(|s| s.name.clone()).collect();
        let expect: Vec<String> = if name == "wireframe" { vec![] } else { vec!["uTexUnit".to_string()] };
        assert_eq!(samplers, expect, "{name}");
    }
}

#[test]
fn exact_reads_the_surface_block_and_the_patch_attribute() {
    let p = builtin("exact").unwrap();
    assert!(p.reflection.uses_surface);
    assert_eq!(attributes("exact"), [A::Vertex, A::Normal, A::TexCoord0, A::Patch]);
    let patch = p.reflection.varyings.iter().find(|v| v.name == "vPatch").unwrap();
    assert!(patch.flat && patch.ty == "uint");
    for name in BUILTINS.iter().filter(|n| **n != "exact") {
        assert!(!builtin(name).unwrap().reflection.uses_surface, "{name}");
    }
}

#[test]
fn wireframe_interpolates_barycentrics_without_perspective() {
    assert_eq!(attributes("wireframe"), [A::Vertex, A::Normal, A::Barycentric]);
    assert_eq!(varyings("wireframe")[0], ("vBarycentric".to_string(), false, true));
}

#[test]
fn the_lighting_code_is_the_same_in_every_file() {
    // One transcription of shadelab_light, copied: every copy must be identical.
    let begin = "// ---- ADS lighting";
    let end = "// ---- end of ADS lighting ----";
    let mut copies = Vec::new();
    for name in BUILTINS {
        let (v, f) = builtin_source(name).unwrap();
        for s in [v, f] {
            if let Some(a) = s.text.find(begin) {
                let b = s.text.find(end).unwrap_or_else(|| panic!("{}: unterminated ADS block", s.path.display()));
                copies.push((s.path.clone(), s.text[a..b].to_string()));
            }
        }
    }
    assert_eq!(
        copies.len(),
        8,
        "lighting in flat/smooth/fixedfunction/wireframe .vert and phong/spot/anisotropic/exact .frag"
    );
    for (path, text) in &copies[1..] {
        assert_eq!(text, &copies[0].1, "{} differs from {}", path.display(), copies[0].0.display());
    }
}

#[test]
fn unknown_builtin_is_an_error() {
    let e = builtin("toon").unwrap_err();
    assert!(e.message.contains("no built-in program `toon`"), "{e}");
}
