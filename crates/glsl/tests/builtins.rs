//! The built-in programs in `shaders/`: each translates and validates
//! through the same path as a user's shaders, exports valid WGSL, and has the
//! interface crates/gpu feeds (attributes, varyings, blocks).

mod common;

use std::path::{Path, PathBuf};

use shadelab_files::{FileSource as _, MemoryFiles};
use shadelab_glsl::{AttributeKind as A, BUILTINS, Source, builtin, builtin_source};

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
    let colours = |f: bool, secondary: bool| {
        let mut names = vec!["vColor", "vBackColor"];
        if secondary {
            names.extend(["vSecondaryColor", "vBackSecondaryColor"]);
        }
        let mut v: Vec<_> = names.into_iter().map(|n| (n.to_string(), f, false)).collect();
        v.push(("vTexCoord".to_string(), false, false));
        v
    };
    // The programs that light as fixed-function OpenGL (`fixedfunction`,
    // and `flat` after GLIB's `Flat`) pass a secondary colour too.
    assert_eq!(varyings("flat"), colours(true, true));
    assert_eq!(varyings("smooth"), colours(false, false));
    assert_eq!(varyings("fixedfunction"), colours(false, true));
    for name in ["flat", "smooth", "fixedfunction", "phong", "spot", "spotads"] {
        assert_eq!(attributes(name), [A::Vertex, A::Normal, A::TexCoord0], "{name}");
    }
}

#[test]
fn per_fragment_programs_pass_the_normal_and_eye_position() {
    for name in ["phong", "spotads", "anisotropic", "exact"] {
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
fn the_lighting_code_stands_once_and_every_lit_program_includes_it() {
    // The library after its own `#include` of normalize.glsl.
    let library = include_str!("../../../shaders/lib/ads.glsl");
    let library = &library[library.find("// A = L_A * M_A").unwrap()..];
    let mut lit = Vec::new();
    for name in BUILTINS {
        let (v, f) = builtin_source(name).unwrap();
        for s in [v, f] {
            assert!(!s.text.contains("#include"), "{}: every include is spliced", s.path.display());
            let copies = s.text.matches(library).count();
            assert!(copies <= 1, "{}", s.path.display());
            if copies == 1 {
                lit.push(s.path.display().to_string());
            }
        }
    }
    let expected = [
        "shaders/flat.vert",
        "shaders/smooth.vert",
        "shaders/phong.frag",
        "shaders/anisotropic.frag",
        "shaders/spot.vert",
        "shaders/spot.frag",
        "shaders/spotads.frag",
        "shaders/exact.frag",
        "shaders/fixedfunction.vert",
        "shaders/wireframe.vert",
    ];
    assert_eq!(lit, expected);
}

#[test]
fn the_lighting_library_mirrors_shadelab_light_function_by_function() {
    // Each term of crates/light has its GLSL twin of the same name in the
    // library, and the library calls no term the Rust side lacks.
    let rust = [include_str!("../../light/src/terms.rs"), include_str!("../../light/src/eval.rs")].concat();
    let glsl = include_str!("../../../shaders/lib/ads.glsl");
    let twins = [
        ("ambient", "vec3 ambientTerm("),
        ("lambert", "float lambert("),
        ("diffuse", "vec3 diffuseTerm("),
        ("reflection", "vec3 reflection("),
        ("half_angle", "vec3 halfAngle("),
        ("anisotropic_cosine", "float anisotropicCosine("),
        ("specular_power", "float specularPower("),
        ("specular", "vec3 specularTerm("),
        ("attenuation", "float attenuation("),
        ("spot_factor", "float spotFactor("),
        ("light_vector", "vec4 lightVector("),
        ("light_terms", "vec3 lightTerms("),
        ("shade", "vec4 ADSLightModel("),
        ("shade_separate", "vec4 ADSLightModelSeparate("),
    ];
    for (rust_fn, glsl_fn) in twins {
        assert!(rust.contains(&format!("pub fn {rust_fn}(")), "crates/light has no `{rust_fn}`");
        assert_eq!(glsl.matches(glsl_fn).count(), 1, "shaders/lib/ads.glsl defines `{glsl_fn}` once");
    }
    let defined = glsl.lines().filter(|l| l.contains('(') && !l.starts_with([' ', '/', '{', '}', '#'])).count();
    assert_eq!(defined, twins.len(), "every function of the library has its twin in the table");
}

#[test]
fn a_builtin_read_from_disk_is_the_embedded_one() {
    // `shader check shaders/phong.vert shaders/phong.frag` splices from disk
    // what builtin_source splices from the embedded copies.
    let root = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../..");
    for name in BUILTINS {
        let (v, f) = builtin_source(name).unwrap();
        for embedded in [v, f] {
            let read = shadelab_glsl::Source::read(&shadelab_files::DiskFiles, root.join(&embedded.path)).unwrap();
            assert_eq!(read.text, embedded.text, "{}", embedded.path.display());
        }
    }
}

/// A course pair whose fragment shader includes `lib/tint.glsl`, in memory.
fn tinted_pair(tint: &str) -> MemoryFiles {
    let fragment = "#version 330\nin vec4 vC;\nout vec4 c;\nuniform vec4 uTint;\n#include \"lib/tint.glsl\"\n\
                    void main() { c = tint(vC); }\n";
    let vertex = "#version 330\nout vec4 vC;\nvoid main() { vC = vec4(1.); gl_Position = aVertex; }\n";
    MemoryFiles::new().with("p/t.frag", fragment).with("p/t.vert", vertex).with("p/lib/tint.glsl", tint)
}

#[test]
fn an_error_in_included_code_names_the_included_file() {
    let files = tinted_pair("// a tint\nvec4 tint( vec4 c )\n{\n    return c * uTint\n}\n");
    let read = |name: &str| Source::read(&files, Path::new("p").join(name)).unwrap();
    let e = shadelab_glsl::translate(&read("t.vert"), &read("t.frag")).unwrap_err();
    assert_eq!(e.file, Path::new("p/lib/tint.glsl"), "{e}");
    assert_eq!((e.line, e.source_line.as_str()), (5, "}"), "{e}");
    // A missing include is an error at the include line of the including file.
    let files = MemoryFiles::new().with("p/t.frag", files.read(Path::new("p/t.frag")).unwrap());
    let e = Source::read(&files, "p/t.frag").unwrap_err();
    assert_eq!((e.file.clone(), e.line, e.column), (PathBuf::from("p/t.frag"), 5, 10), "{e}");
    assert!(e.message.contains("cannot read the included `p/lib/tint.glsl`"), "{e}");
}

#[test]
fn an_include_is_found_as_windows_finds_it_with_a_warning() {
    let files = tinted_pair("vec4 tint( vec4 c ) { return c * uTint; }\n");
    let fragment = String::from_utf8(files.read(Path::new("p/t.frag")).unwrap()).unwrap();
    let files = files.with("p/t.frag", fragment.replace("lib/tint.glsl", "LIB\\Tint.glsl"));
    let read = |name: &str| Source::read(&files, Path::new("p").join(name)).unwrap();
    let program = shadelab_glsl::translate(&read("t.vert"), &read("t.frag")).unwrap();
    let warnings: Vec<String> = program.warnings.iter().map(|w| w.headline()).collect();
    assert_eq!(
        warnings,
        ["p/t.frag:5:10: `LIB\\Tint.glsl` found as `lib/tint.glsl`, as Windows finds it \
          (`\\` separates folders, letter case differs)"]
    );
}

#[test]
fn unknown_builtin_is_an_error() {
    let e = builtin("toon").unwrap_err();
    assert!(e.message.contains("no built-in program `toon`"), "{e}");
}
