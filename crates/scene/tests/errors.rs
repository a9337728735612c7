//! Every kind of bad file gives its message at the right line and column;
//! several errors are reported at once.

mod common;

use common::{errors, glib, lower, lower_set, messages, project};
use shadelab_scene::{Error, ErrorKind, Overrides, Scene, Source};

/// The single error of `body` (after the header line).
fn error(body: &str) -> String {
    let all = errors(&glib(body));
    assert_eq!(all.len(), 1, "{all:#?}");
    all.into_iter().next().unwrap()
}

#[test]
fn unknown_commands_name_the_nearest_one() {
    assert_eq!(error("Teapott"), "2:1: unknown command `Teapott`; did you mean `Teapot`?");
    assert_eq!(error("  pushmatrx"), "2:3: unknown command `pushmatrx`; did you mean `PushMatrix`?");
    assert_eq!(error("Frobnicate 1 2"), "2:1: unknown command `Frobnicate`");
    assert_eq!(error("[1 2 3]"), "2:1: expected a command, found `[`");
}

#[test]
fn missing_arguments() {
    // Missing numbers and extra words are warnings (tests/leniency.rs); a
    // missing file, name or value is an error.
    assert_eq!(error("Vertex"), "2:1: Vertex: missing `file` (usage: `Vertex file[.vert]`)");
    assert_eq!(error("Program"), "2:1: Program: missing a program name (usage: `Program Name [uName value ...]`)");
    assert_eq!(
        error("Program P uA"),
        "2:11: Program: missing the value of `uA` (usage: `Program Name [uName value ...]`)"
    );
    assert!(error("Light 0 diffuse").starts_with("2:9: Light: missing the value of `diffuse`"));
}

#[test]
fn bad_numbers_and_values() {
    assert_eq!(error("Translate 1 2x 3"), "2:13: expected a number (`ty`), found `2x`");
    assert_eq!(error("Color 1 nan 0"), "2:9: expected a number (`g`), found `nan`");
    assert_eq!(error("Program P uA <0 x 1>"), "2:17: expected a number, found `x`");
    assert_eq!(
        error("Program P uA <0 1>"),
        "2:14: expected a slider `<min current max>` or a check box `<true>`/`<false>`, found `<0 1>`"
    );
    assert_eq!(
        error("Program P uA maybe"),
        "2:14: expected a value for `uA` (a number, <min current max>, <true|false>, [a b c] or {r g b [a]}), found `maybe`"
    );
    assert_eq!(error("Program P 5 1"), "2:11: expected a uniform name, found `5`");
    assert_eq!(error("Program P uA 1 uA 2"), "2:16: uniform `uA` is given twice");
    assert_eq!(error("Program P uC {1 0}"), "2:14: a colour {r g b [a]} takes 3 or 4 numbers, found 2");
    assert_eq!(error("Light 0 position [1 2]"), "2:18: `position` takes 3 or 4 numbers, found 2");
    assert_eq!(error("Program P uA [1 2"), "2:14: `[` is never closed");
    assert_eq!(error("Program P uA <0 .5 1"), "2:14: `<` is never closed");
    assert_eq!(error("Obj \"cow.obj"), "2:5: unterminated string: the closing `\"` is missing");
}

#[test]
fn sliders_with_min_above_max() {
    assert_eq!(error("Program P uA <5 1 0>"), "2:14: slider minimum 5 is greater than its maximum 0");
    assert_eq!(error("Translate <2 0 1> 0 0"), "2:11: slider minimum 2 is greater than its maximum 1");
}

#[test]
fn unknown_words_suggest_the_nearest() {
    assert_eq!(
        error("Builtin phongg"),
        "2:9: unknown shading name `phongg`; did you mean `phong`?; expected one of: flat, smooth, gouraud, phong, anisotropic, spot, spotads, exact, fixedfunction, fixed"
    );
    let e = error("Light 0 spotcutof 20");
    assert!(
        e.starts_with(
            "2:9: unknown Light property `spotcutof`; did you mean `spotcutoff`?; expected one of: position,"
        ),
        "{e}"
    );
    assert_eq!(
        error("ProvokingVertex middle"),
        "2:17: unknown provoking vertex `middle`; expected one of: last, first"
    );
    assert_eq!(error("Light 0 diffuse 1 1 1 diffuse 0 0 0"), "2:23: `diffuse` is given twice");
}

#[test]
fn header_is_required() {
    let all = errors("Teapot\n");
    assert_eq!(all, ["1:1: a GLIB file starts with the line `##OpenGL GLIB`, found `Teapot`"]);
    assert_eq!(errors(""), ["1:1: a GLIB file starts with the line `##OpenGL GLIB`, found ``"]);
}

#[test]
fn unbalanced_matrix_stack() {
    assert_eq!(error("Teapot\nPopMatrix"), "3:1: PopMatrix without a matching PushMatrix");
    assert_eq!(error("TransformEnd"), "2:1: TransformEnd without a matching PushMatrix");
}

#[test]
fn missing_shader_and_obj_files() {
    let dir = project("missing");
    let load = |body: &str| {
        let e = Scene::from_source(&Source::new(dir.join("t.glib"), glib(body)), &Overrides::new()).unwrap_err();
        messages(&e)
    };
    let d = dir.display();
    assert_eq!(
        load("Vertex nothere\nFragment light\nProgram P"),
        [format!("2:8: vertex shader not found: {d}/nothere or {d}/nothere.vert")]
    );
    assert_eq!(
        load("Vertex light\nFragment x.frag\nProgram P"),
        [format!("3:10: fragment shader not found: {d}/x.frag")]
    );
    assert_eq!(load("Obj cow.obj"), [format!("2:5: cannot load OBJ file: {d}/cow.obj: no such file")]);
    std::fs::write(dir.join("bad.obj"), "v 0 0 0\nf 1 2 3\n").unwrap();
    let bad = load("Obj bad.obj");
    assert_eq!(bad.len(), 1);
    assert_eq!(
        bad[0],
        format!("2:5: cannot load OBJ file: {d}/bad.obj:2:5: face index 2 out of range (the file has 1 vertex)")
    );
    assert_eq!(
        load("Fragment light\nProgram P"),
        ["3:1: Program `P` has no vertex shader: put a `Vertex file` line (or a `Builtin` line) before it"]
    );
}

#[test]
fn stage_files_are_looked_for_and_immediate_patches_checked() {
    assert!(error("TessControl b.tcs").starts_with("2:13: tessellation control shader not found: "));
    assert!(error("Geometry silh.geom").starts_with("2:10: geometry shader not found: "));
    assert_eq!(error("NumPatchVertices 40"), "2:1: NumPatchVertices takes one whole number from 1 to 32");
    assert_eq!(
        error("glBegin gl_triangles\nglVertex 0 0 0\nglEnd"),
        "2:9: glBegin takes gl_patches (immediate-mode patches for tessellation shaders)"
    );
    assert_eq!(error("glVertex 0 0 0"), "2:1: glVertex outside glBegin … glEnd");
    assert_eq!(
        error("glBegin gl_patches\nglVertex 0 0\nglEnd"),
        "3:1: glVertex takes three numbers (x y z) or four (x y z w)"
    );
    assert_eq!(
        error("glBegin gl_patches\nglVertex 0 0 0\nglEnd"),
        "2:1: glBegin gl_patches … glEnd: 1 vertices make no patch of 3"
    );
    assert_eq!(
        error("glBegin gl_patches\nglVertex 0 0 0\nglVertex 1 0 0\nglVertex 0 1 0\nglEnd"),
        "2:1: glBegin draws patches, which only tessellation shaders draw: put TessControl and TessEvaluation lines \
         before the Program"
    );
    assert!(error("ObjAdj x.obj").starts_with("2:8: cannot load OBJ file: "));
    assert_eq!(
        error("GeometryInput gl_quads"),
        "2:15: GeometryInput takes one of gl_points, gl_lines, gl_lines_adjacency, gl_triangles, gl_triangles_adjacency"
    );
}

#[test]
fn listed_triangles_are_checked_vertex_by_vertex() {
    let usage = "usage: `Triangles [x y z] [x y z] [x y z] …`";
    assert_eq!(error("Triangles"), format!("2:1: Triangles: missing the vertices ({usage})"));
    assert_eq!(error("Triangles 0 0 0"), format!("2:11: expected `[` starting a vertex ({usage}), found `0`"));
    assert_eq!(error("Triangles [0 x 0]"), "2:14: expected a number (a vertex is `[x y z]`), found `x`");
    assert_eq!(
        error("Triangles [<0 1 2> 0 0]"),
        "2:12: expected a plain number (a Triangles vertex takes no sliders), found `<`"
    );
    assert_eq!(
        error("Triangles [0 0 0] [1 0] [0 1 0]"),
        "2:19: a Triangles vertex is `[x y z]`, three numbers; this one has 2"
    );
    assert_eq!(
        error("Triangles [0 0 0] [1 0 0] [0 1 0] \\\n  [0 0 1] [1 1 1]"),
        "3:3: Triangles takes its vertices in threes, one triangle each; 5 vertices leave 2 over"
    );
    assert!(error("Triangles [0 0 0] [1 0 0] [0 1 0").contains("never closed"));
    assert_eq!(error("Texture2D 6 <1 64 128> 64"), "2:13: Texture2D takes plain numbers and file names, not sliders");
    let many = format!("Triangles {}", "[0 0 0] [1 0 0] [0 1 0] ".repeat(100_001));
    assert_eq!(
        error(&many),
        "2:1: a Triangles line's triangle count (use an Obj file for big meshes) 100001 is over the limit of 100000"
    );
}

#[test]
fn invalid_values_and_limits() {
    assert_eq!(error("WindowSize 9000 600"), "2:12: window width 9000 is over the limit of 8192");
    assert_eq!(error("WindowSize 600.5 600"), "2:12: window width must be a whole number, found 600.5");
    assert_eq!(error("Teapot 500"), "2:8: Teapot granularity 500 is over the limit of 128");
    assert_eq!(error("Sphere 1 2 2"), "2:10: Sphere slices must be at least 3, found 2");
    assert_eq!(error("Perspective 180"), "2:13: the field of view must be between 0 and 180 degrees, found 180");
    assert_eq!(error("Perspective 50 0 10"), "2:16: the near plane must be in front of the eye (> 0), found 0");
    assert_eq!(error("LookAt 1 1 1  1 1 1  0 1 0"), "2:1: LookAt: the eye and the center are the same point");
    assert_eq!(error("LookAt 0 0 3  0 0 0  0 0 1"), "2:22: LookAt: the up vector is zero or along the line of sight");
    assert_eq!(error("Rotate 30 0 0 0"), "2:1: Rotate: the axis is zero");
    assert_eq!(error("Light 8"), "2:7: Light index 8 is over the limit of 7");
    assert_eq!(
        error("Light 0 spotcutoff 200"),
        "2:20: light0.spotcutoff must be between 0 and 180 (180: not a spot), found 200"
    );
    assert_eq!(error("Material shininess -1"), "2:20: material1.shininess must be at least 0, found -1");
    assert_eq!(
        error("Builtin phong brush bitangent"),
        "2:21: `brush` applies to anisotropic specular: add `specular anisotropic`"
    );
    let many = "Sphere 1 1024 1024\n".repeat(11);
    assert_eq!(error(&many), "11:1: the scene's triangle count 20951040 is over the limit of 20000000");
}

#[test]
fn a_light_with_no_direction_or_an_infinite_attenuation_is_an_error() {
    assert_eq!(
        error("Light 0 position [0 0 0 0]"),
        "2:18: light0.position: a directional light (w = 0) shines from the direction x y z, and [0 0 0 0] has none"
    );
    let zero = "light0: the attenuation factors are all 0, so 1 / (constant + linear·d + quadratic·d²) divides by \
                zero; OpenGL's default is constant 1";
    assert_eq!(error("Light 0 position [0 0 1 1] attenuation [0 0 0]"), format!("2:40: {zero}"));
    assert_eq!(error("Light 0 constant 0"), format!("2:18: {zero}"));
    // A light at the eye's origin is positional and fine; so is constant 0 with a linear term.
    assert!(lower(&glib("Light 0 position [0 0 0 1] constant 0 linear 1\nTeapot 2")).is_ok());
}

#[test]
fn several_errors_at_once_in_file_order() {
    let all = errors(&glib("Teapott\nVertex\nPopMatrix\nSphere\nProgram P uA <3 2 1>\nTexture2D 5 x.bmp\n"));
    assert_eq!(
        all,
        [
            "2:1: unknown command `Teapott`; did you mean `Teapot`?",
            "3:1: Vertex: missing `file` (usage: `Vertex file[.vert]`)",
            "6:14: slider minimum 3 is greater than its maximum 1",
        ]
    );
    // Parse errors come first; once a file parses, every lowering error is reported.
    let all = errors(&glib("PopMatrix\nTexture2D 5 x.bmp\nVertex none\nWindowSize 0 10\n"));
    assert_eq!(all.len(), 4, "{all:#?}");
    assert!(all[0].starts_with("2:1: PopMatrix"));
    assert!(all[3].starts_with("5:12: window width must be at least 1"));
}

#[test]
fn display_and_render_name_the_file() {
    let e = lower(&glib("Translate 1 2x 3\nTeapott\n")).unwrap_err();
    let text = e.to_string();
    assert!(text.ends_with("t.glib:2:13: expected a number (`ty`), found `2x`"), "{text}");
    assert_eq!(e.count(), 2);
    let rendered = e.render();
    let lines: Vec<&str> = rendered.lines().collect();
    assert!(lines[0].ends_with("t.glib:2:13: expected a number (`ty`), found `2x`"));
    assert_eq!(lines[1], " 2 | Translate 1 2x 3");
    assert_eq!(lines[2], "   |             ^^");
    assert!(lines[3].ends_with("t.glib:3:1: unknown command `Teapott`; did you mean `Teapot`?"));
    assert_eq!(lines[4], " 3 | Teapott");
    assert_eq!(lines[5], "   | ^^^^^^^");
    // miette sees the source, the label and the related error.
    let d: &dyn miette::Diagnostic = &e;
    assert!(d.source_code().is_some());
    assert_eq!(d.labels().unwrap().count(), 1);
    assert_eq!(d.related().unwrap().count(), 1);
    let mut fancy = String::new();
    miette::GraphicalReportHandler::new_themed(miette::GraphicalTheme::unicode_nocolor())
        .render_report(&mut fancy, &e)
        .unwrap();
    assert!(fancy.contains("Translate 1 2x 3"), "{fancy}");
}

#[test]
fn a_binary_file_is_one_error_and_control_characters_stay_off_the_terminal() {
    let png = "\u{89}PNG\r\n\u{1a}\n\0\0\0\rIHDR\nTeapot\nnot a command\n";
    let e = lower(png).unwrap_err();
    assert_eq!(e.count(), 1, "{}", e.render());
    assert!(matches!(e.kind(), ErrorKind::NotText));
    assert!(!e.render().contains('\u{1a}'), "{:?}", e.render());
    // A text file with a stray control character: reported as text, the
    // character shown as one replacement character under which the caret
    // still lines up.
    let e = lower(&glib("Teapot\u{1}x")).unwrap_err();
    let rendered = e.render();
    assert!(!rendered.contains('\u{1}'), "{rendered:?}");
    assert!(rendered.contains(" 2 | Teapot\u{fffd}x\n"), "{rendered:?}");
}

#[test]
fn an_unquoted_absolute_path_is_a_comment_and_the_error_says_so() {
    let e = lower(&glib("Obj /data/cow.obj")).unwrap_err();
    assert!(matches!(e.kind(), ErrorKind::MissingArgument { .. }));
    assert_eq!(
        e.note(),
        Some(
            "`/` starts a comment in GLIB, so `/data/cow.obj` is not read: write the path in quotes, \"/data/cow.obj\""
        )
    );
    let e = lower(&glib("Texture2D 6 /tmp/x.png")).unwrap_err();
    assert!(e.to_string().contains("write the path in quotes, \"/tmp/x.png\""), "{e}");
    // A comment that is a comment gets no such note.
    let e = lower(&glib("Obj // the cow")).unwrap_err();
    assert_eq!(e.note(), None, "{e}");
}

#[test]
fn unreadable_file() {
    let dir = common::scratch("unreadable");
    let e = Scene::load(dir.join("none.glib"), &Overrides::new()).unwrap_err();
    assert!(matches!(e.kind(), ErrorKind::Io(_)));
    assert_eq!(e.line(), 0);
    assert!(e.to_string().starts_with(&format!("{}: cannot read the file: ", dir.join("none.glib").display())));
}

#[test]
fn override_errors() {
    let text = glib("Program_is_not_here 1\n");
    assert!(lower(&text).is_err());
    let text = glib("Builtin phong\nProgram P uKa <0 .2 1> uKd .6 uOn <true>\nLight 0 spotcutoff 30\nTeapot\n");
    let e: Error = lower_set(&text, &["uKx=1"]).unwrap_err();
    assert_eq!(
        e.to_string(),
        "--set uKx: the scene has no parameter `uKx`; did you mean `uKa`?; its parameters are: Timer, light0.spotcutoff, uKa, uKd, uOn"
    );
    let e = lower_set(&text, &["uKa=1,2,3"]).unwrap_err();
    assert_eq!(e.to_string(), "--set uKa=1,2,3: `uKa` takes a number");
    let e = lower_set(&text, &["uOn=2"]).unwrap_err();
    assert_eq!(e.to_string(), "--set uOn=2: `uOn` takes true or false");
    let all = lower_set(&text, &["a=1", "b=2"]).unwrap_err();
    assert_eq!(all.count(), 2);
    assert!(Overrides::parse(["uKa=NaN"]).is_err());
}

#[test]
fn an_error_at_a_value_set_from_the_command_line_says_so() {
    let text = glib("Builtin phong\nProgram P\nTeapot <1 8 64>\nSphere 1 <3 12 40> 12\n");
    let e = lower_set(&text, &["teapot1.granularity=6.5"]).unwrap_err();
    // The caret is under the file's 8, which --set replaced.
    assert_eq!((e.line(), e.column()), (4, 11));
    assert_eq!(e.note(), Some("`teapot1.granularity=6.5` was set in place of the file's value"));
    assert!(
        e.to_string().ends_with(
            "Teapot granularity must be a whole number, found 6.5 \
             (`teapot1.granularity=6.5` was set in place of the file's value)"
        ),
        "{e}"
    );
    // The file's own bad values, and values no override touched, say nothing of --set.
    let e = lower_set(&glib("Builtin phong\nProgram P\nTeapot <1 8.5 64>\n"), &[]).unwrap_err();
    assert_eq!(e.note(), None, "{e}");
    // An error at the slider that holds the replaced value says so too.
    let e = lower_set(&glib("Light 0 spotcutoff <1 20 90>\nTeapot 2\n"), &["light0.spotcutoff=200"]).unwrap_err();
    assert_eq!(e.note(), Some("`light0.spotcutoff=200` was set in place of the file's value"), "{e}");
    let e = lower_set(&text, &["sphere1.slices=2.5"]).unwrap_err();
    assert!(e.to_string().contains("(`sphere1.slices=2.5` was set"), "{e}");
    assert_eq!(e.line(), 5);
}
