//! The parser: every command and argument form, the lexical rules, and
//! course-style files.

mod common;

use shadelab_scene::ast::{Command, Op, Scalar, Value};
use shadelab_scene::lex::Delim;
use shadelab_scene::{Glib, Source, parse};

fn parse_text(text: &str) -> Glib {
    let source = Source::new("t.glib", text);
    parse(&source).unwrap_or_else(|e| panic!("{}", e.render()))
}

/// Parses one command after the header.
fn one(line: &str) -> Command {
    let glib = parse_text(&common::glib(line));
    assert_eq!(glib.commands.len(), 1, "{line}");
    glib.commands.into_iter().next().unwrap()
}

fn numbers(cmd: &Command) -> Vec<f32> {
    cmd.args
        .iter()
        .map(|a| match a {
            Value::Scalar(s) => s.value(),
            other => panic!("not a number: {other:?}"),
        })
        .collect()
}

fn words(cmd: &Command) -> Vec<String> {
    cmd.args
        .iter()
        .map(|a| match a {
            Value::Word(w) => w.text.clone(),
            other => panic!("not a word: {other:?}"),
        })
        .collect()
}

#[test]
fn window_camera_and_colour_commands() {
    let cases: &[(&str, Op, &[f32])] = &[
        ("WindowSize 800 600", Op::WindowSize, &[800.0, 600.0]),
        ("WindowSize", Op::WindowSize, &[]),
        ("Perspective 70", Op::Perspective, &[70.0]),
        ("Persp 50 .5 100", Op::Perspective, &[50.0, 0.5, 100.0]),
        ("Perspective", Op::Perspective, &[]),
        ("Ortho", Op::Ortho, &[]),
        ("Ortho -2 2 -1.5 1.5", Op::Ortho, &[-2.0, 2.0, -1.5, 1.5]),
        ("Ortho -2 2 -2 2 -10 10", Op::Ortho, &[-2.0, 2.0, -2.0, 2.0, -10.0, 10.0]),
        ("LookAt 0 0 3  0 0 0  0 1 0", Op::LookAt, &[0.0, 0.0, 3.0, 0.0, 0.0, 0.0, 0.0, 1.0, 0.0]),
        ("Background .1 .2 .3", Op::Background, &[0.1, 0.2, 0.3]),
        ("Background .1 .2 .3 .5", Op::Background, &[0.1, 0.2, 0.3, 0.5]),
        ("Color 1. .5 0.", Op::Color, &[1.0, 0.5, 0.0]),
        ("Colour 1 1 1 .5", Op::Color, &[1.0, 1.0, 1.0, 0.5]),
        ("Translate -.78 +2 1e1", Op::Translate, &[-0.78, 2.0, 10.0]),
        ("Rotate 90. 0 1 0", Op::Rotate, &[90.0, 0.0, 1.0, 0.0]),
        ("Scale 2", Op::Scale, &[2.0]),
        ("Scale 1 2 3", Op::Scale, &[1.0, 2.0, 3.0]),
        ("PushMatrix", Op::PushMatrix, &[]),
        ("PopMatrix", Op::PopMatrix, &[]),
        ("TransformBegin", Op::PushMatrix, &[]),
        ("TransformEnd", Op::PopMatrix, &[]),
        ("LineWidth 2.", Op::LineWidth, &[2.0]),
        ("Verbose", Op::Verbose, &[]),
        ("Gstap", Op::Gstap, &[]),
    ];
    for &(line, op, expected) in cases {
        let cmd = one(line);
        assert_eq!(cmd.op, op, "{line}");
        assert_eq!(numbers(&cmd), expected, "{line}");
    }
}

#[test]
fn shapes_with_their_argument_forms() {
    let cases: &[(&str, Op, &[f32])] = &[
        ("Teapot", Op::Teapot, &[]),
        ("Teapot 20", Op::Teapot, &[20.0]),
        ("WireTeapot", Op::WireTeapot, &[]),
        ("Sphere", Op::Sphere, &[]),
        ("Sphere 2", Op::Sphere, &[2.0]),
        ("Sphere 1. 30 20", Op::Sphere, &[1.0, 30.0, 20.0]),
        ("Torus", Op::Torus, &[]),
        ("Torus 1 .3", Op::Torus, &[1.0, 0.3]),
        ("Torus 1 .3 20 40", Op::Torus, &[1.0, 0.3, 20.0, 40.0]),
        ("Cube", Op::Cube, &[]),
        ("Box", Op::Cube, &[]),
        ("Cube 2", Op::Cube, &[2.0]),
        ("Cube 1 2 3", Op::Cube, &[1.0, 2.0, 3.0]),
        ("Cylinder 1 2", Op::Cylinder, &[1.0, 2.0]),
        ("Cylinder 1 2 40", Op::Cylinder, &[1.0, 2.0, 40.0]),
        ("Cone .5 1", Op::Cone, &[0.5, 1.0]),
        ("DiskXY", Op::DiskXY, &[]),
        ("DiskXY 2 40", Op::DiskXY, &[2.0, 40.0]),
        ("QuadXY 0 1", Op::QuadXY, &[0.0, 1.0]),
        ("QuadXZ -1 5 10 10", Op::QuadXZ, &[-1.0, 5.0, 10.0, 10.0]),
        ("QuadYZ .5 2", Op::QuadYZ, &[0.5, 2.0]),
        ("Hair", Op::Hair, &[]),
        ("Hair 100 .5 2 7", Op::Hair, &[100.0, 0.5, 2.0, 7.0]),
    ];
    for &(line, op, expected) in cases {
        let cmd = one(line);
        assert_eq!(cmd.op, op, "{line}");
        assert_eq!(numbers(&cmd), expected, "{line}");
    }
    let wire = one("WireTeapot 8 bottom false");
    assert_eq!(numbers(&wire), [8.0]);
    assert!(matches!(&wire.prop("bottom").unwrap().value, Value::Check(c) if !c.value && !c.boxed));
    let sphere = one("Sphere 1 30 20 Tangent Poles");
    assert!(matches!(&sphere.prop("tangent").unwrap().value, Value::Word(w) if w.text == "poles"));
    let sphere = one("Sphere tangent around");
    assert!(sphere.args.is_empty());
    let hair = one("Hair 100 .5 2 7  width .02  segments 8  capangle 60  radius 1");
    assert_eq!(
        hair.props.iter().map(|p| p.key.text.as_str()).collect::<Vec<_>>(),
        ["width", "segments", "capangle", "radius"]
    );
    let obj = one("Obj cow.obj");
    assert_eq!(words(&obj), ["cow.obj"]);
    let obj = one("Obj \"my cow.obj\" crease <0 30 90>");
    assert_eq!(words(&obj), ["my cow.obj"]);
    assert!(matches!(&obj.prop("crease").unwrap().value, Value::Scalar(Scalar::Slider(s)) if s.current.value == 30.0));
    assert_eq!(one("ObjAdj x.obj").op, Op::ObjAdj);
}

#[test]
fn shader_and_program_commands() {
    for (line, op) in [
        ("Vertex light", Op::Vertex),
        ("Fragment light.frag", Op::Fragment),
        ("Geometry silh.geom", Op::Geometry),
        ("TessControl bez.tcs", Op::TessControl),
        ("TessEvaluation bez.tes", Op::TessEvaluation),
    ] {
        let cmd = one(line);
        assert_eq!(cmd.op, op);
        assert_eq!(words(&cmd), [line.split_whitespace().nth(1).unwrap()]);
    }
    let p = one("Program P uA 5 uB 5. uC [1 2 3] uD <0 .5 1> uE <true> uF <FALSE> uG {1 0 0} uH {1 0 0 .5} uI -.78");
    assert_eq!(words(&p), ["P"]);
    let names: Vec<&str> = p.uniforms.iter().map(|u| u.name.text.as_str()).collect();
    assert_eq!(names, ["uA", "uB", "uC", "uD", "uE", "uF", "uG", "uH", "uI"]);
    let v = |i: usize| &p.uniforms[i].value;
    assert!(matches!(v(0), Value::Scalar(Scalar::Num(n)) if n.value == 5.0 && n.integer));
    assert!(matches!(v(1), Value::Scalar(Scalar::Num(n)) if n.value == 5.0 && !n.integer));
    assert!(matches!(v(2), Value::Vector(a) if a.delim == Some(Delim::Bracket) && a.items.len() == 3));
    assert!(
        matches!(v(3), Value::Scalar(Scalar::Slider(s)) if s.min.value == 0.0 && s.current.value == 0.5 && s.max.value == 1.0)
    );
    assert!(matches!(v(4), Value::Check(c) if c.value && c.boxed));
    assert!(matches!(v(5), Value::Check(c) if !c.value));
    assert!(matches!(v(6), Value::Vector(c) if c.delim == Some(Delim::Brace) && c.items.len() == 3));
    assert!(matches!(v(7), Value::Vector(c) if c.items.len() == 4));
    assert!(matches!(v(8), Value::Scalar(Scalar::Num(n)) if n.value == -0.78));
    assert!(one("Program Empty").uniforms.is_empty());

    let b = one("Builtin phong specular halfangle ambient opengl");
    assert_eq!(words(&b), ["phong"]);
    assert_eq!(b.props.len(), 2);
    let b = one("BUILTIN Anisotropic Brush Bitangent");
    assert_eq!(words(&b), ["anisotropic"]);
    assert!(matches!(&b.prop("brush").unwrap().value, Value::Word(w) if w.text == "bitangent"));
    for name in
        ["flat", "smooth", "gouraud", "phong", "anisotropic", "spot", "spotads", "exact", "fixedfunction", "fixed"]
    {
        assert_eq!(one(&format!("Builtin {name}")).op, Op::Builtin);
    }
}

#[test]
fn lighting_commands() {
    let light = one("Light 0 position [3 3 4 1] diffuse {1 1 1} spot_cutoff <0 30 90> spotWidth 5 space eye");
    assert_eq!(numbers(&light), [0.0]);
    let keys: Vec<&str> = light.props.iter().map(|p| p.key.text.as_str()).collect();
    assert_eq!(keys, ["position", "diffuse", "spotcutoff", "spotwidth", "space"]);
    assert!(
        matches!(&light.prop("spotcutoff").unwrap().value, Value::Scalar(Scalar::Slider(s)) if s.current.value == 30.0)
    );
    let light =
        one("Light 1 position 0 0 10 ambient .2 direction [0 0 -1] exponent 2 cutoff 45 attenuation [1 .1 .01] \
                     constant 1 linear 0 quadratic .01 enabled <false>");
    assert!(
        matches!(&light.prop("position").unwrap().value, Value::Vector(v) if v.delim.is_none() && v.items.len() == 3)
    );
    assert!(matches!(&light.prop("ambient").unwrap().value, Value::Vector(v) if v.items.len() == 1));
    assert!(matches!(&light.prop("enabled").unwrap().value, Value::Check(c) if !c.value && c.boxed));
    let light = one("Light 2 position [<-10 0 10> 5 5 1]");
    assert!(
        matches!(&light.prop("position").unwrap().value, Value::Vector(v) if matches!(v.items[0], Scalar::Slider(_)))
    );

    let m = one("Material front diffuse {1 0 0} shininess <1 50 128> emission 0 0 0 specular [1 1 1 1]");
    assert_eq!(words(&m), ["front"]);
    assert_eq!(m.props.len(), 4);
    let m = one("Material ambientdiffuse {.5 .5 .5}");
    assert!(m.args.is_empty());
    assert_eq!(words(&one("Material back ambient .2")), ["back"]);
    let lm = one("LightModel ambient {.1 .1 .1} localviewer true twosided <true>");
    assert_eq!(lm.props.len(), 3);
    assert_eq!(words(&one("ProvokingVertex first")), ["first"]);
    assert_eq!(words(&one("ProvokingVertex LAST")), ["last"]);
}

#[test]
fn commands_parsed_for_later_are_recognised() {
    for (line, op) in [
        ("Texture2D 5 wood.bmp", Op::Texture2D),
        ("Texture2D 6 512 512", Op::Texture2D),
        ("Texture1D 5 ramp.tex", Op::Texture1D),
        ("Texture3D 3 cloud.tex", Op::Texture3D),
        ("CubeMap 7 px.bmp nx.bmp py.bmp ny.bmp pz.bmp nz.bmp", Op::CubeMap),
        ("RenderToTexture 6", Op::RenderToTexture),
        ("RenderToTexture", Op::RenderToTexture),
        ("RendertoTexture 6", Op::RenderToTexture),
        ("Clear", Op::Clear),
        ("Noise3D 128", Op::Noise3D),
        ("Noise2D 64", Op::Noise2D),
        ("Timer 10.", Op::Timer),
        ("Triangles [0 0 0] [1 0 0] [0 1 0]", Op::Triangles),
        ("LinesAdjacency [0 0 0] [1 0 0] [2 0 0] [3 0 0]", Op::LinesAdjacency),
        ("glBegin GL_PATCHES", Op::GlBegin),
        ("glVertex 0 0 0", Op::GlVertex),
        ("glEnd", Op::GlEnd),
        ("NumPatchVertices 16", Op::NumPatchVertices),
        ("GSTAP", Op::Gstap),
    ] {
        assert_eq!(one(line).op, op, "{line}");
    }
    assert_eq!(words(&one("MessageBox Drag   the \"sliders\" now")), ["Drag the sliders now"]);
}

#[test]
fn comments_continuations_crlf_and_case() {
    let text = "##OpenGL GLIB\r\n\
                # a comment line\r\n\
                // another\r\n\
                   / and glman's single slash\r\n\
                LOOKAT 0 0 3 \\\r\n\
                       0 0 0 \\   \r\n\
                       0 1 0   # trailing comment\r\n\
                \r\n\
                program P uA <0. .5 1.> \\ # comment after the backslash\r\n\
                   uB {1 1 1}\r\n\
                vertex shaders/light.vert\r\n\
                teapot";
    let glib = parse_text(text);
    let ops: Vec<Op> = glib.commands.iter().map(|c| c.op).collect();
    assert_eq!(ops, [Op::LookAt, Op::Program, Op::Vertex, Op::Teapot]);
    assert_eq!(numbers(&glib.commands[0]).len(), 9);
    assert_eq!(glib.commands[1].uniforms.len(), 2);
    assert_eq!(words(&glib.commands[2]), ["shaders/light.vert"]);
    let source = Source::new("t.glib", text);
    // Spans point into the original text, across the joined lines.
    let Value::Scalar(Scalar::Slider(s)) = &glib.commands[1].uniforms[0].value else { panic!() };
    assert_eq!(source.slice(s.current.span), ".5");
    assert_eq!(source.position(s.current.span.start).line, 9);
    let Value::Vector(c) = &glib.commands[1].uniforms[1].value else { panic!() };
    assert_eq!(source.position(c.span.start).line, 10);
}

#[test]
fn header_forms() {
    let headers = [
        "##OpenGL GLIB",
        "## OpenGL GLIB",
        "##opengl glib",
        "\u{feff}##OpenGL GLIB  ",
        "##OpenGL   GLIB\r",
        // glman takes a version after it, and blank lines before it.
        "##OpenGL GLIB 8",
        "\n  \n##OpenGL GLIB",
    ];
    for header in headers {
        assert!(parse(&Source::new("t.glib", format!("{header}\nTeapot\n"))).is_ok(), "{header:?}");
    }
    assert!(parse(&Source::new("t.glib", "##OpenGL GLIB")).unwrap().commands.is_empty());
}

#[test]
fn course_style_files_parse_and_keep_spans() {
    for name in ["ovals", "pleats", "scene", "lighting"] {
        let path = format!("{}/tests/data/{name}.glib", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap();
        let glib = parse_text(&text);
        assert!(glib.commands.len() >= 5, "{name}");
        // Every slider's current value slices back to its text.
        let source = Source::new(&path, text.clone());
        for cmd in &glib.commands {
            for u in &cmd.uniforms {
                if let Value::Scalar(Scalar::Slider(s)) = &u.value {
                    let text = source.slice(s.current.span);
                    assert_eq!(shadelab_scene::lex::parse_number(text).unwrap().0, s.current.value);
                }
            }
        }
    }
    let text = std::fs::read_to_string(format!("{}/tests/data/ovals.glib", env!("CARGO_MANIFEST_DIR"))).unwrap();
    let program = parse_text(&text).commands.into_iter().find(|c| c.op == Op::Program).unwrap();
    let names: Vec<&str> = program.uniforms.iter().map(|u| u.name.text.as_str()).collect();
    assert_eq!(names, ["uAd", "uBd", "uTol", "uKa", "uKd", "uKs", "uColor", "uSpecularColor", "uShininess"]);
    // The same file with Windows line endings parses to the same commands.
    let crlf = text.replace('\n', "\r\n");
    let a = parse_text(&text);
    let b = parse_text(&crlf);
    assert_eq!(a.commands.len(), b.commands.len());
    for (x, y) in a.commands.iter().zip(&b.commands) {
        assert_eq!(x.op, y.op);
        assert_eq!(x.uniforms.len(), y.uniforms.len());
    }
}

#[test]
fn every_example_in_the_language_reference_parses() {
    let doc = std::fs::read_to_string(shadelab_testkit::workspace().join("docs/glib.md")).unwrap();
    let mut examples = 0;
    for block in doc.split("```glib\n").skip(1) {
        let code = block.split("```").next().unwrap();
        let text = if code.starts_with("##OpenGL GLIB") { code.to_string() } else { common::glib(code) };
        let glib = parse(&Source::new("doc.glib", text)).unwrap_or_else(|e| panic!("{}\n{code}", e.render()));
        assert!(!glib.commands.is_empty());
        examples += 1;
    }
    assert!(examples >= 20, "{examples}");
}
