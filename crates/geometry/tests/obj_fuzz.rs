//! Whatever the input, the OBJ reader returns a valid mesh or an error, and
//! never panics.

use proptest::prelude::*;
use shadelab_geometry::{GeometryError, ObjOptions, parse_obj, parse_obj_bytes};

/// A plausible OBJ line: a keyword and a few number-ish or index-ish tokens.
fn obj_line() -> impl Strategy<Value = String> {
    let keyword =
        prop_oneof![Just("v"), Just("vt"), Just("vn"), Just("f"), Just("l"), Just("o"), Just("#"), Just("usemtl"),];
    let token = prop_oneof![
        "-?[0-9]{1,3}",
        "-?[0-9]{0,2}\\.[0-9]{0,3}(e-?[0-9]{1,2})?",
        "-?[0-9]{1,2}/-?[0-9]{0,2}/-?[0-9]{0,2}",
        "-?[0-9]{1,2}//-?[0-9]{1,2}",
        "(nan|inf|-inf|0|99999999999999999999|3e38|-3e38|1e-45|\\\\|/|//)",
    ];
    (keyword, prop::collection::vec(token, 0..7)).prop_map(|(k, t)| format!("{k} {}", t.join(" ")))
}

fn check(result: Result<shadelab_geometry::Mesh, GeometryError>) {
    match result {
        Ok(mesh) => {
            mesh.validate().unwrap();
            assert!(mesh.triangle_count() > 0);
        }
        Err(e) => {
            let message = e.to_string();
            assert!(message.starts_with("fuzz.obj"), "{message}");
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(512))]

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..512)) {
        check(parse_obj_bytes("fuzz.obj", &bytes, &ObjOptions::default()));
    }

    #[test]
    fn arbitrary_text_never_panics(text in "\\PC{0,300}") {
        check(parse_obj("fuzz.obj", &text, &ObjOptions::default()));
    }

    #[test]
    fn obj_like_text_never_panics(
        lines in prop::collection::vec(obj_line(), 0..40),
        crease in prop::option::of(-10.0f32..200.0),
    ) {
        let text = lines.join("\n");
        let options = ObjOptions { crease_angle_degrees: crease };
        check(parse_obj("fuzz.obj", &text, &options));
    }

    #[test]
    fn valid_triangles_always_parse(
        vertices in prop::collection::vec((-1e3f32..1e3, -1e3f32..1e3, -1e3f32..1e3), 3..20),
        faces in prop::collection::vec((0usize..100, 0usize..100, 0usize..100), 1..20),
    ) {
        let mut text = String::new();
        for (x, y, z) in &vertices {
            text.push_str(&format!("v {x} {y} {z}\n"));
        }
        let n = vertices.len();
        for (a, b, c) in faces {
            // Mix absolute and relative indices.
            text.push_str(&format!("f {} -{} {}\n", a % n + 1, b % n + 1, c % n + 1));
        }
        let mesh = parse_obj("fuzz.obj", &text, &ObjOptions::default()).unwrap();
        mesh.validate().unwrap();
    }
}
