//! Lowering: the camera and the matrix stack give OpenGL's matrices, lights
//! are transformed as `glLight` transforms them, the book's uniforms map onto
//! materials and lights, and overrides replace values.

mod common;

use std::path::Path;
use std::sync::Arc;

use common::{glib, lower_set, scene};
use glam::{Mat4, UVec2, Vec3, Vec4};
use shadelab_light::{AmbientRule, Brush, Light, LightModel, Material, Rules, Specular, SpotEdge, Viewer};
use shadelab_scene::{
    Builtin, Overrides, ProgramId, ProgramSource, Projection, ProvokingVertex, Scene, Shading, Source, UniformValue,
    Widget,
};

fn close(a: Mat4, b: Mat4) -> bool {
    a.to_cols_array().iter().zip(b.to_cols_array()).all(|(x, y)| (x - y).abs() <= 1e-5 * (1.0 + y.abs()))
}

fn close4(a: Vec4, b: Vec4) -> bool {
    (a - b).abs().max_element() <= 1e-5
}

/// A matrix from its rows, as the OpenGL reference pages print them.
fn rows(r: [[f32; 4]; 4]) -> Mat4 {
    Mat4::from_cols_array_2d(&r).transpose()
}

#[test]
fn perspective_is_glu_perspective() {
    let s = scene(&glib("WindowSize 800 600\nPerspective 70 .5 50\nSphere\n"));
    assert_eq!(s.window_size, UVec2::new(800, 600));
    let aspect = 800.0 / 600.0;
    assert_eq!(s.aspect(), aspect);
    let f = 1.0 / (35.0f32.to_radians()).tan();
    let (n, far) = (0.5f32, 50.0f32);
    let expected = rows([
        [f / aspect, 0.0, 0.0, 0.0],
        [0.0, f, 0.0, 0.0],
        [0.0, 0.0, (far + n) / (n - far), 2.0 * far * n / (n - far)],
        [0.0, 0.0, -1.0, 0.0],
    ]);
    let m = s.camera.projection_matrix(s.aspect());
    assert!(close(m, expected), "{m} vs {expected}");
    assert!(close(m, glam::camera::rh::proj::opengl::perspective(70f32.to_radians(), aspect, n, far)));
    // OpenGL clip space: the near plane maps to depth −1, the far plane to +1.
    let near = m * Vec4::new(0.0, 0.0, -n, 1.0);
    let farp = m * Vec4::new(0.0, 0.0, -far, 1.0);
    assert!((near.z / near.w + 1.0).abs() < 1e-5 && (farp.z / farp.w - 1.0).abs() < 1e-4);
}

#[test]
fn defaults_are_glmans() {
    let s = scene(&glib("Teapot\n"));
    assert_eq!(s.window_size, UVec2::new(600, 600));
    // Recent glman's dark blue-grey, RGB8 (18, 27, 33).
    assert_eq!(s.background, Vec4::new(18.0, 27.0, 33.0, 255.0) / 255.0);
    assert_eq!(s.camera.projection, Projection::Perspective { fovy_degrees: 50.0, near: 0.1, far: 1000.0 });
    // The eye at the origin looking down −Z: the identity view. The teapot
    // is around it, and a note says so.
    assert_eq!(s.camera.view, glam::Mat4::IDENTITY);
    assert_eq!(
        s.messages,
        ["no LookAt: the eye is at the origin looking down -Z, as glman's, and Teapot (line 2) is around it \
          (`Translate 0 0 -3` before it, or `LookAt 0 0 3  0 0 0  0 1 0`, steps back from it)"]
    );
    let moved = scene(&glib("Translate 0 0 -3\nTeapot\n"));
    assert!(moved.messages.is_empty(), "{:?}", moved.messages);
    assert_eq!(s.provoking, ProvokingVertex::Last);
    let o = &s.objects[0];
    assert_eq!(o.label, "Teapot (line 2)");
    assert_eq!(o.mesh.triangle_count(), 32 * 2 * 14 * 14);
    assert_eq!(o.color, Vec4::ONE);
    assert_eq!(o.program, None);
    // No Light command: OpenGL's light 0 and light model.
    assert_eq!(&o.lights[..], &[Light::gl_default(0)]);
    assert_eq!(o.light_model, LightModel::default());
    assert_eq!(o.materials.front.specular, Material::GL_DEFAULT.specular);
}

#[test]
fn ortho_is_gl_ortho() {
    let s = scene(&glib("Ortho -2 4 -1 3 -5 15\nTeapot\n"));
    let (l, r, b, t, n, f) = (-2.0f32, 4.0f32, -1.0f32, 3.0f32, -5.0f32, 15.0f32);
    let expected = rows([
        [2.0 / (r - l), 0.0, 0.0, -(r + l) / (r - l)],
        [0.0, 2.0 / (t - b), 0.0, -(t + b) / (t - b)],
        [0.0, 0.0, -2.0 / (f - n), -(f + n) / (f - n)],
        [0.0, 0.0, 0.0, 1.0],
    ]);
    assert!(close(s.camera.projection_matrix(2.0), expected));
    assert!(close(expected, glam::camera::rh::proj::opengl::orthographic(l, r, b, t, n, f)));
    let s = scene(&glib("Ortho\nTeapot\n"));
    assert_eq!(
        s.camera.projection,
        Projection::Ortho { left: -1.0, right: 1.0, bottom: -1.0, top: 1.0, near: 0.1, far: 1000.0 }
    );
}

#[test]
fn look_at_is_glu_look_at() {
    let s = scene(&glib("Teapot\nLookAt 1 2 3   0 .5 0   0 1 0\n"));
    let (eye, center, up) = (Vec3::new(1.0, 2.0, 3.0), Vec3::new(0.0, 0.5, 0.0), Vec3::Y);
    // gluLookAt's reference page: f, s = f × up, u = s × f; M = rows(s, u, −f); view = M · T(−eye).
    let f = (center - eye).normalize();
    let s_ = f.cross(up).normalize();
    let u = s_.cross(f);
    let m = rows([[s_.x, s_.y, s_.z, 0.0], [u.x, u.y, u.z, 0.0], [-f.x, -f.y, -f.z, 0.0], [0.0, 0.0, 0.0, 1.0]]);
    let expected =
        m * rows([[1.0, 0.0, 0.0, -1.0], [0.0, 1.0, 0.0, -2.0], [0.0, 0.0, 1.0, -3.0], [0.0, 0.0, 0.0, 1.0]]);
    assert!(close(s.camera.view, expected));
    assert!(close(s.camera.view, glam::camera::rh::view::look_at_mat4(eye, center, up)));
    assert!(close4(s.camera.view * eye.extend(1.0), Vec4::W));
    let c = s.camera.view * center.extend(1.0);
    assert!(c.x.abs() < 1e-5 && c.y.abs() < 1e-5 && c.z < 0.0);
    assert_eq!(s.camera.eye, eye);
    // A second LookAt replaces the first, with a message.
    let s = scene(&glib("LookAt 0 0 9 0 0 0 0 1 0\nLookAt 0 0 4 0 0 0 0 1 0\nTeapot\n"));
    assert_eq!(s.camera.eye, Vec3::new(0.0, 0.0, 4.0));
    assert!(s.messages.iter().any(|m| m.contains("line 3: LookAt replaces")), "{:?}", s.messages);
    let s = scene(&glib("Background 1 0 0\nTeapot 2\nBackground 0 0 1\n"));
    assert_eq!(s.background, Vec4::new(0.0, 0.0, 1.0, 1.0));
    let message = "line 4: Background replaces the background colour given on line 2";
    assert!(s.messages.iter().any(|m| m.ends_with(message)), "{:?}", s.messages);
}

#[test]
fn matrix_stack_post_multiplies_like_opengl() {
    let s = scene(&glib(
        "Translate 1 0 0\nRotate 90 0 0 1\nScale 2\nSphere\nPushMatrix\n  Translate 0 1 0\n  Scale 1 2 3\n  Cube\nPopMatrix\nTorus\n",
    ));
    let t = Mat4::from_translation(Vec3::X);
    // glRotate(90, 0, 0, 1) from its reference page (c = 0, s = 1).
    let r = rows([[0.0, -1.0, 0.0, 0.0], [1.0, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [0.0, 0.0, 0.0, 1.0]]);
    let sc = Mat4::from_scale(Vec3::splat(2.0));
    let base = t * r * sc;
    assert!(close(s.objects[0].model, base));
    assert!(close(
        s.objects[1].model,
        base * Mat4::from_translation(Vec3::Y) * Mat4::from_scale(Vec3::new(1.0, 2.0, 3.0))
    ));
    assert!(close(s.objects[2].model, base));
    // The last-listed transform acts first: (1,0,0) → scale (2,0,0) → rotate (0,2,0) → translate (1,2,0).
    assert!(close4(s.objects[0].model * Vec4::new(1.0, 0.0, 0.0, 1.0), Vec4::new(1.0, 2.0, 0.0, 1.0)));
    // glRotate normalizes its axis and follows the right-hand rule.
    let s = scene(&glib("Rotate 120 1 1 1\nTeapot\n"));
    assert!(close4(s.objects[0].model * Vec4::new(1.0, 0.0, 0.0, 0.0), Vec4::new(0.0, 1.0, 0.0, 0.0)));
}

#[test]
fn lights_are_transformed_as_gl_light_does() {
    let s = scene(&glib(
        "Translate 1 0 0\n\
         Light 0 position [0 1 0 1] spotdirection [0 -1 0] spotcutoff 30 spotexponent 4 spotwidth 5\n\
         Rotate 90 0 1 0\n\
         Light 1 position [0 0 1 0] diffuse {1 0 0} attenuation [1 .5 .25]\n\
         Light 2 position [0 0 -10 1] space eye enabled false\n\
         Sphere\n\
         LookAt 0 0 5  0 0 0  0 1 0\n",
    ));
    let lights = &s.objects[0].lights;
    assert_eq!(lights.len(), 2, "light 2 is disabled");
    // Position by view × model (the LookAt applies wherever it is written): (1,1,0) → eye (1,1,−5).
    assert!(close4(lights[0].position, Vec4::new(1.0, 1.0, -5.0, 1.0)));
    assert_eq!(lights[0].spot.direction, Vec3::new(0.0, -1.0, 0.0));
    assert_eq!((lights[0].spot.cutoff, lights[0].spot.exponent), (30.0, 4.0));
    assert_eq!(lights[0].spot.edge, SpotEdge::Fuzzy { width: 5.0 });
    // Light 0 keeps OpenGL's white; light 1 is black but for what it sets.
    assert_eq!(lights[0].diffuse, Vec4::ONE);
    assert_eq!(lights[1].specular, Vec4::new(0.0, 0.0, 0.0, 1.0));
    assert_eq!(lights[1].diffuse, Vec4::new(1.0, 0.0, 0.0, 1.0));
    // A directional light: w stays 0, xyz turned by the rotation (+z → +x).
    assert!(close4(lights[1].position, Vec4::new(1.0, 0.0, 0.0, 0.0)));
    assert_eq!((lights[1].attenuation.linear, lights[1].attenuation.quadratic), (0.5, 0.25));
    // With the light enabled again, its eye-space position is taken as is.
    let s = scene(&glib("Translate 5 5 5\nLight 2 position [0 0 -10 1] space eye\nSphere\n"));
    assert_eq!(s.objects[0].lights[0].position, Vec4::new(0.0, 0.0, -10.0, 1.0));
    // Spot direction: the upper 3 × 3 only, no translation.
    let s = scene(&glib("Translate 9 9 9\nRotate 90 1 0 0\nLight 0 spotdirection [0 0 -1]\nSphere\n"));
    assert!(close4(s.objects[0].lights[0].spot.direction.extend(0.0), Vec4::new(0.0, 1.0, 0.0, 0.0)));
}

#[test]
fn lighting_state_applies_from_where_it_is_written() {
    let s = scene(&glib("Sphere\nLight 0 diffuse {1 0 0}\nSphere\nLight 0 diffuse {0 1 0}\nSphere\n"));
    assert!(s.objects[0].lights.is_empty(), "a file with Light commands has only its own lights");
    assert_eq!(s.objects[1].lights[0].diffuse, Vec4::new(1.0, 0.0, 0.0, 1.0));
    assert_eq!(s.objects[2].lights[0].diffuse, Vec4::new(0.0, 1.0, 0.0, 1.0));
    // Objects drawn under the same lights share one list.
    let s = scene(&glib("Light 0\nSphere\nCube\n"));
    assert!(Arc::ptr_eq(&s.objects[0].lights, &s.objects[1].lights));
}

#[test]
fn materials_follow_the_colour_until_set() {
    let s = scene(&glib(
        "Color 1 .5 0\nTeapot\nMaterial front diffuse {0 0 1} specular {1 1 1} shininess 50\nTeapot\n\
         Material back ambientdiffuse .3\nColor 0 1 0\nTeapot\nLightModel ambient {.1 .1 .1} localviewer true twosided <true>\nTeapot\n",
    ));
    let orange = Vec4::new(1.0, 0.5, 0.0, 1.0);
    let m0 = s.objects[0].materials;
    assert_eq!((m0.front.ambient, m0.front.diffuse, m0.back.diffuse), (orange, orange, orange));
    let m1 = s.objects[1].materials;
    assert_eq!(m1.front.diffuse, Vec4::new(0.0, 0.0, 1.0, 1.0));
    assert_eq!(m1.front.ambient, orange, "ambient still follows the colour");
    assert_eq!((m1.front.specular, m1.front.shininess), (Vec4::ONE, 50.0));
    assert_eq!(m1.back.specular, Material::GL_DEFAULT.specular);
    let m2 = s.objects[2].materials;
    assert_eq!(m2.back.diffuse, Vec4::new(0.3, 0.3, 0.3, 1.0));
    assert_eq!(m2.front.ambient, Vec4::new(0.0, 1.0, 0.0, 1.0));
    let lm = s.objects[3].light_model;
    let expected = LightModel { ambient: Vec4::new(0.1, 0.1, 0.1, 1.0), viewer: Viewer::Local, two_sided: true, ..lm };
    assert_eq!(lm, expected);
}

#[test]
fn builtin_programs_and_rules() {
    let s = scene(&glib(
        "Builtin phong\nProgram Phong uShininess 30\nTeapot\nBuiltin anisotropic brush bitangent\nSphere 1 32 16 tangent poles\n\
         Builtin fixed\nTorus\nBuiltin smooth specular halfangle ambient opengl\nProgram Gouraud\nProgram Gouraud2\nCube\n",
    ));
    let names: Vec<&str> = s.programs.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(names, ["Phong", "anisotropic", "fixedfunction", "Gouraud", "Gouraud2"]);
    let builtin = |i: usize| match s.programs[i].source {
        ProgramSource::Builtin(b) => b,
        _ => panic!(),
    };
    assert_eq!(builtin(0), Builtin { shading: Shading::Phong, rules: Rules::BOOK });
    assert_eq!(builtin(1).rules.specular, Specular::Anisotropic(Brush::Bitangent));
    assert_eq!(builtin(2), Builtin { shading: Shading::FixedFunction, rules: Rules::OPENGL });
    assert_eq!(
        builtin(3),
        Builtin {
            shading: Shading::Smooth,
            rules: Rules { specular: Specular::HalfAngle, ambient: AmbientRule::OpenGl }
        }
    );
    let programs: Vec<Option<usize>> = s.objects.iter().map(|o| o.program.map(|p| p.0)).collect();
    assert_eq!(programs, [Some(0), Some(1), Some(2), Some(4)]);
    assert_eq!(s.objects[0].materials.front.shininess, 30.0);
    assert!(s.objects[1].mesh.tangents.is_some());
}

#[test]
fn shader_lines_after_a_builtin_make_the_next_program_the_users_glsl() {
    let dir = Path::new("project");
    let s = common::scene(&glib(
        "LookAt 0 0 3  0 0 0  0 1 0\nBuiltin phong\nSphere\nVertex light\nFragment light\nProgram L uScale 2.\nTeapot\n",
    ));
    assert!(matches!(s.programs[0].source, ProgramSource::Builtin(_)));
    assert_eq!(s.objects[0].program, Some(ProgramId(0)));
    let glsl = s.objects[1].program.unwrap();
    assert_eq!(
        s.program(glsl).source,
        ProgramSource::Glsl {
            vertex: dir.join("light.vert"),
            fragment: dir.join("light.frag"),
            geometry: None,
            tessellation: None
        }
    );
    assert!(s.messages.is_empty(), "{:?}", s.messages);
}

#[test]
fn a_geometry_line_joins_the_next_programs_and_stays_for_the_later_ones() {
    let dir = Path::new("project");
    let files = common::project_files().with("project/shrink.geom", "#version 150\nvoid main() {}\n");
    let text = glib(
        "GeometryInput gl_triangles\nGeometryOutput GL_TRIANGLE_STRIP\nVertex light\nGeometry shrink\n\
         Fragment light\nProgram A\nSphere\nFragment ovals\nProgram B\nTeapot\n",
    );
    let s = common::scene_in(files, &text);
    let geometry = Some(shadelab_scene::GeometryShader {
        path: dir.join("shrink.geom"),
        input: Some("gl_triangles".into()),
        output: Some("gl_triangle_strip".into()),
    });
    let expected = |fragment: &str| ProgramSource::Glsl {
        vertex: dir.join("light.vert"),
        fragment: dir.join(fragment),
        geometry: geometry.clone(),
        tessellation: None,
    };
    assert_eq!(s.programs[0].source, expected("light.frag"));
    assert_eq!(s.programs[1].source, expected("ovals.frag"), "a shader stage persists, as glman's do");
}

#[test]
fn tessellation_lines_join_the_program_and_glbegin_makes_patches() {
    let dir = Path::new("project");
    let stage = "#version 400\nvoid main() {}\n";
    let files = common::project_files().with("project/bez.tcs", stage).with("project/bez.tes", stage);
    let text = glib(
        "NumPatchVertices 4\nVertex light\nTessControl bez\nTessEvaluation bez.tes\nFragment light\nProgram B\n\
         glBegin gl_patches\nglVertex 0 0 0\nglVertex 1 0 0\nglVertex 1 1 0 .5\nglVertex 0 1 0\nglEnd\n",
    );
    let s = common::scene_in(files, &text);
    let ProgramSource::Glsl { tessellation: Some(t), .. } = &s.programs[0].source else { panic!("{:?}", s.programs) };
    assert_eq!((t.control.clone(), t.evaluation.clone()), (dir.join("bez.tcs"), dir.join("bez.tes")));
    let mesh = &s.objects[0].mesh;
    assert_eq!((mesh.patch_vertices, mesh.patch_indices.as_slice()), (4, [0, 1, 2, 3].as_slice()));
    assert_eq!(mesh.position_w, [1.0, 1.0, 0.5, 1.0], "glVertex's fourth number is w");
}

#[test]
fn glsl_programs_resolve_their_files() {
    let dir = common::project("glsl");
    let text = glib("Vertex light\nFragment light.frag\nProgram Light uTexUnit 5 uScale 2. uOn <false>\nTeapot\n");
    let s = Scene::from_source(&Source::new(dir.join("t.glib"), text), &Overrides::new()).unwrap();
    assert_eq!(
        s.programs[0].source,
        ProgramSource::Glsl {
            vertex: dir.join("light.vert"),
            fragment: dir.join("light.frag"),
            geometry: None,
            tessellation: None
        }
    );
    assert_eq!(s.programs[0].uniform("uTexUnit"), Some(&UniformValue::Int(5)));
    assert_eq!(s.programs[0].uniform("uScale"), Some(&UniformValue::Float(2.0)));
    assert_eq!(s.programs[0].uniform("uOn"), Some(&UniformValue::Bool(false)));
    // Relative to the GLIB file's folder, not the working directory.
    let path = dir.join("t.glib");
    std::fs::write(&path, glib("Vertex light\nFragment light\nProgram L\nObj tri.obj crease 30\n")).unwrap();
    let s = Scene::load(&path, &Overrides::new()).unwrap();
    assert_eq!(s.objects[0].mesh.triangle_count(), 1);
    assert_eq!(s.path, path);
}

#[test]
fn the_users_glsl_reads_each_light_by_its_number() {
    let dir = common::project("indexed-lights");
    let text = glib(
        "Light 0 diffuse {0 1 0} enabled false\nLight 2 diffuse {1 0 0} position [1 2 3 1]\n\
         Vertex light\nFragment light\nProgram L\nQuadXY 0 1\n\
         Builtin phong\nQuadXY 0 1\nProgram Fixed\n",
    );
    let s = Scene::from_source(&Source::new(dir.join("t.glib"), text), &Overrides::new()).unwrap();
    let black = Vec4::new(0.0, 0.0, 0.0, 1.0);
    // GLSL: gl_LightSource[2] is Light 2; Light 0 is off and Light 1 not
    // defined, so both read black.
    let glsl = &s.objects[0].lights;
    assert_eq!(glsl.len(), 3);
    assert_eq!(glsl[2].diffuse, Vec4::new(1.0, 0.0, 0.0, 1.0));
    assert_eq!(glsl[2].position, s.camera.view * Vec4::new(1.0, 2.0, 3.0, 1.0));
    assert_eq!([glsl[0].diffuse, glsl[0].specular, glsl[1].diffuse, glsl[1].specular], [black; 4]);
    // A built-in program sums the lights in effect: only Light 2.
    assert_eq!(s.objects[1].lights.len(), 1);
    assert_eq!(s.objects[1].lights[0], glsl[2]);
    // Without Light commands, light 0 is OpenGL's default either way.
    let text = glib("Vertex light\nFragment light\nProgram L\nQuadXY 0 1\n");
    let s = Scene::from_source(&Source::new(dir.join("t.glib"), text), &Overrides::new()).unwrap();
    assert_eq!(&s.objects[0].lights[..], &[Light::gl_default(0)]);
}

#[test]
fn book_uniforms_drive_the_builtin_programs() {
    let s = scene(&glib(
        "Color 1 .5 0\nBuiltin phong\nProgram Phong uKa .2 uKd .6 uKs .3 uShininess 40 uSpecularColor {1 1 0}\nTeapot\n\
         Program P2 uKd 1 uLightX 5 uLightY 6 uLightZ 7 uColor {0 0 1}\nTeapot\n",
    ));
    let o = &s.objects[0];
    let m = o.materials.front;
    assert!(close4(m.ambient, Vec4::new(0.2, 0.1, 0.0, 1.0)));
    assert!(close4(m.diffuse, Vec4::new(0.6, 0.3, 0.0, 1.0)));
    assert!(close4(m.specular, Vec4::new(0.3, 0.3, 0.0, 1.0)));
    assert_eq!(m.shininess, 40.0);
    assert_eq!(m.emission, Vec4::new(0.0, 0.0, 0.0, 1.0));
    assert_eq!(o.materials.back, m);
    assert_eq!(o.lights.len(), 1);
    let light = o.lights[0];
    assert_eq!((light.ambient, light.diffuse, light.specular), (Vec4::ONE, Vec4::ONE, Vec4::ONE));
    assert_eq!(light.position, Light::gl_default(0).position);
    assert_eq!(o.light_model.ambient, Vec4::new(0.0, 0.0, 0.0, 1.0));
    assert_eq!(o.light_model.viewer, Viewer::Local);
    let o = &s.objects[1];
    assert_eq!(o.lights[0].position, Vec4::new(5.0, 6.0, 7.0, 1.0));
    assert_eq!(o.materials.front.diffuse, Vec4::new(0.0, 0.0, 1.0, 1.0), "uColor replaces the colour");
    assert_eq!(o.materials.front.ambient, Vec4::new(0.0, 0.0, 0.0, 1.0), "a missing uKa is 0");
    assert_eq!(o.materials.front.specular, Vec4::new(0.0, 0.0, 0.0, 1.0));
}

#[test]
fn the_anisotropic_highlight_takes_the_colour_unless_a_specular_colour_is_given() {
    // Figure 6.7: "the color vColor is used for all three components".
    let s = scene(&glib(
        "Color .8 .6 .4\nBuiltin anisotropic\nProgram A uKa .1 uKd .5 uKs .5\nSphere\n\
         Program White uKs .5 uSpecularColor {1 1 1}\nSphere\nBuiltin phong\nProgram P uKs .5\nSphere\n",
    ));
    assert!(close4(s.objects[0].materials.front.specular, Vec4::new(0.4, 0.3, 0.2, 1.0)));
    assert!(close4(s.objects[1].materials.front.specular, Vec4::new(0.5, 0.5, 0.5, 1.0)));
    assert!(close4(s.objects[2].materials.front.specular, Vec4::new(0.5, 0.5, 0.5, 1.0)), "phong's stays white");
}

#[test]
fn the_chapters_fuzzy_spot() {
    let s = scene(&glib(
        "Color 1 1 1\nBuiltin spot\nProgram Spot uAngle <1. 15. 60.> uLeftRight <-1. .5 1.> uWidth <0. 3. 10.>\nTeapot\n\
         Program Hard uAngle 15\nTeapot\nBuiltin spotads\nProgram Ads uAngle 15 uKs .5\nTeapot\n",
    ));
    let o = &s.objects[0];
    let light = o.lights[0];
    assert_eq!(light.position, Vec4::new(0.0, 0.0, 40.0, 1.0));
    let target = (s.camera.view * Vec4::new(0.5, 0.0, 1.5, 1.0)).truncate();
    let direction = (target - Vec3::new(0.0, 0.0, 40.0)).normalize();
    assert!((light.spot.direction - direction).length() < 1e-6);
    assert_eq!(light.spot.cutoff, 15.0);
    assert_eq!(light.spot.edge, SpotEdge::Fuzzy { width: 3.0 });
    assert!(close4(o.materials.front.ambient, Vec4::new(0.5, 0.5, 0.5, 1.0)));
    assert!(close4(o.materials.front.diffuse, Vec4::new(0.6, 0.6, 0.6, 1.0)));
    assert_eq!(o.materials.front.specular, Vec4::new(0.0, 0.0, 0.0, 1.0));
    assert_eq!(s.objects[1].lights[0].spot.edge, SpotEdge::Hard);
    // Exercise 4's program aims the same light and takes a specular coefficient.
    let ads = &s.objects[2];
    assert_eq!(ads.lights[0].spot.cutoff, 15.0);
    assert!(close4(ads.materials.front.specular, Vec4::new(0.5, 0.5, 0.5, 1.0)));
}

#[test]
fn parameters_have_names_ranges_and_spans() {
    let text = glib(
        "Vertex ovals\nFragment ovals\nProgram Ovals uKa <0. .1 1.> uN <1 5 20> uC {1 .5 0} uOn <true> uV [1 <0 2 4> 3]\n\
         Translate <-2 0 2> 0 0\nLight 0 position [<-10 3 10> 3 4 1] spotcutoff <0 30 90>\nMaterial diffuse {1 0 0}\nTeapot <1 8 32>\n",
    );
    let s = scene(&text);
    let names: Vec<&str> = s.parameters.iter().map(|p| p.name.as_str()).collect();
    assert_eq!(
        names,
        [
            "uKa",
            "uN",
            "uC",
            "uOn",
            "uV",
            "uV[1]",
            "translate1.tx",
            "light0.position",
            "light0.position.x",
            "light0.spotcutoff",
            "material1.diffuse",
            "teapot1.granularity"
        ]
    );
    let p = s.parameter("uKa").unwrap();
    assert_eq!(p.widget, Widget::Slider { min: 0.0, max: 1.0 });
    assert_eq!(p.value, UniformValue::Float(0.1));
    assert_eq!(&text[p.span.start..p.span.end], ".1");
    assert_eq!((p.position.line, p.position.column), (4, 23));
    assert_eq!(s.parameter("Ovals.uKa"), Some(p), "the qualified name is an alias");
    assert_eq!(s.parameter("uN").unwrap().value, UniformValue::Int(5));
    assert_eq!(s.parameter("uC").unwrap().widget, Widget::ColorPicker);
    assert_eq!(&text[s.parameter("uC").unwrap().span.start..s.parameter("uC").unwrap().span.end], "{1 .5 0}");
    assert_eq!(s.parameter("uOn").unwrap().widget, Widget::CheckBox);
    assert_eq!(s.parameter("uV").unwrap().value, UniformValue::Array(vec![1.0, 2.0, 3.0]));
    assert_eq!(s.objects[0].mesh.triangle_count(), 32 * 2 * 8 * 8);
    assert_eq!(s.objects[0].model, Mat4::IDENTITY);
    // A viewer writes a new value over the span; the rest of the file is unchanged byte for byte.
    let p = s.parameter("light0.spotcutoff").unwrap();
    let edited = format!("{}45{}", &text[..p.span.start], &text[p.span.end..]);
    let s2 = scene(&edited);
    assert_eq!(s2.objects[0].lights[0].spot.cutoff, 45.0);
    assert_eq!(edited.len(), text.len() - 2 + 2);
}

#[test]
fn overrides_replace_values() {
    let text = glib(
        "Builtin phong\nProgram A uKa <0. .2 1.> uKd .6 uOn <true> uC {1 1 1}\nProgram B uKa .3\n\
         Light 0 position [0 0 10 1] spot_cutoff <0 30 90>\nTranslate <-2 0 2> 0 0\nColor 1 1 1\nTeapot <1 8 32>\n",
    );
    let s = lower_set(
        &text,
        &[
            "A.uKa=.5",
            "uKd=2",
            "uOn=false",
            "uC=1,0,0",
            "light0.spotcutoff=20",
            "translate1.tx=1.5",
            "teapot1.granularity=4",
        ],
    )
    .unwrap();
    let a = &s.programs[0];
    assert_eq!(a.uniform("uKa"), Some(&UniformValue::Float(0.5)));
    assert_eq!(a.uniform("uKd"), Some(&UniformValue::Float(2.0)), "out of range is allowed");
    assert_eq!(a.uniform("uOn"), Some(&UniformValue::Bool(false)));
    assert_eq!(a.uniform("uC"), Some(&UniformValue::Color(Vec4::new(1.0, 0.0, 0.0, 1.0))));
    assert_eq!(s.programs[1].uniform("uKa"), Some(&UniformValue::Float(0.3)), "only A's uKa was named");
    assert_eq!(s.parameter("A.uKa").unwrap().written, UniformValue::Float(0.2));
    let o = &s.objects[0];
    assert_eq!(o.program, Some(ProgramId(1)));
    assert_eq!(o.lights[0].spot.cutoff, 20.0);
    assert_eq!(o.model, Mat4::from_translation(Vec3::new(1.5, 0.0, 0.0)));
    assert_eq!(o.mesh.triangle_count(), 32 * 2 * 4 * 4);
    // A shared bare name sets every program's uniform.
    let s = lower_set(&text, &["uKa=.9"]).unwrap();
    assert_eq!(s.programs[0].uniform("uKa"), Some(&UniformValue::Float(0.9)));
    assert_eq!(s.programs[1].uniform("uKa"), Some(&UniformValue::Float(0.9)));
    assert!(close4(s.objects[0].materials.front.ambient, Vec4::new(0.9, 0.9, 0.9, 1.0)));
    // Whole vectors, and the OpenGL-style spelling of names.
    let s = lower_set(&text, &["light0.position=1,2,3,0", "Light0.SpotCutoff=10"]).unwrap();
    assert_eq!(s.objects[0].lights[0].position, s.camera.view * Vec4::new(1.0, 2.0, 3.0, 0.0));
    assert_eq!(s.objects[0].lights[0].spot.cutoff, 10.0);
}

#[test]
fn an_override_of_a_whole_vector_sets_its_sliders_too() {
    let text = glib(
        "Light 0 position [0 0 1 0] diffuse {1 <0 .5 1> 0}\nBuiltin phong\nProgram P uC {1 <0 .5 1> 0}\nTeapot 2\n",
    );
    let s = lower_set(&text, &["light0.diffuse=0,0,1", "uC=0,0,1"]).unwrap();
    assert_eq!(s.objects[0].lights[0].diffuse, Vec4::new(0.0, 0.0, 1.0, 1.0));
    assert_eq!(s.programs[0].uniform("uC"), Some(&UniformValue::Color(Vec4::new(0.0, 0.0, 1.0, 1.0))));
    let slider = s.parameters.iter().find(|p| p.name == "uC.g").unwrap();
    assert_eq!(slider.value, UniformValue::Float(0.0));
    // An override of the slider itself still wins over the file.
    let s = lower_set(&text, &["uC.g=0.25"]).unwrap();
    assert_eq!(s.programs[0].uniform("uC"), Some(&UniformValue::Color(Vec4::new(1.0, 0.25, 0.0, 1.0))));
}

#[test]
fn identical_shapes_share_one_mesh() {
    let s = scene(&glib("Teapot\nTranslate 1 0 0\nTeapot\nTeapot 10\nSphere 1 20 20\nSphere 1. 20 20\n"));
    assert!(Arc::ptr_eq(&s.objects[0].mesh, &s.objects[1].mesh));
    assert!(!Arc::ptr_eq(&s.objects[1].mesh, &s.objects[2].mesh));
    assert!(Arc::ptr_eq(&s.objects[3].mesh, &s.objects[4].mesh));
    assert_eq!(s.triangle_count(), 2 * 32 * 2 * 14 * 14 + 32 * 2 * 10 * 10 + 2 * 2 * 20 * 19);
}

#[test]
fn listed_triangles_are_a_shape() {
    let s = scene(&glib(
        "Color 1 0 0\nTranslate 0 0 -1\nTriangles [0 0 0] [1 0 0] [0 1 0] \\\n  [0 0 0] [0 1 0] [-1 0 0]\nTeapot 2",
    ));
    let t = &s.objects[0];
    assert_eq!(t.label, "Triangles (line 4)");
    assert_eq!(t.mesh.triangle_count(), 2);
    assert_eq!(t.mesh.positions[4], Vec3::Y);
    assert!(t.mesh.normals.iter().all(|n| *n == Vec3::Z));
    assert_eq!(t.color, Vec4::new(1.0, 0.0, 0.0, 1.0));
    assert_eq!(t.model, Mat4::from_translation(Vec3::new(0.0, 0.0, -1.0)));
    assert_eq!(s.triangle_count(), 2 + 32 * 2 * 2 * 2);
}

#[test]
fn verbose_summarizes_what_the_file_made() {
    let s = scene(&glib(
        "Verbose\nTexture2D 5 8 8\nRenderToTexture 5\nTeapot 2\nRenderToTexture\n\
         Builtin phong\nProgram P uTexUnit 5\nQuadXY 0 1 1 1\n",
    ));
    assert!(s.verbose);
    let summary = s.summary();
    let lines: Vec<&str> = summary.lines().collect();
    assert!(lines[0].ends_with(": 600×600 window, 1 program, 2 objects, 258 triangles, 2 passes"), "{summary}");
    assert_eq!(lines[1], "  Teapot (line 5): fixed-function OpenGL, 1 light, 256 triangles, drawn into texture unit 5");
    assert_eq!(lines[2], "  QuadXY (line 9): program P (built-in phong), 1 light, 2 triangles, textured from unit 5");
}

#[test]
fn course_files_lower() {
    let data = format!("{}/tests/data", env!("CARGO_MANIFEST_DIR"));
    let dir = common::project("course");
    for name in ["ovals", "pleats", "scene", "lighting"] {
        let text = std::fs::read_to_string(format!("{data}/{name}.glib")).unwrap();
        let s = Scene::from_source(&Source::new(dir.join(format!("{name}.glib")), text), &Overrides::new())
            .unwrap_or_else(|e| panic!("{name}: {}", e.render()));
        assert!(!s.objects.is_empty(), "{name}");
    }
    let text = std::fs::read_to_string(format!("{data}/scene.glib")).unwrap();
    let s = Scene::from_source(&Source::new(dir.join("scene.glib"), text), &Overrides::new()).unwrap();
    assert_eq!(s.objects.len(), 8);
    assert!(s.verbose);
    assert_eq!(s.messages, ["Drag the sliders to light the teapot"]);
    assert_eq!(s.objects[0].color, Vec4::new(1.0, 1.0, 0.0, 1.0));
    assert!(close(
        s.objects[0].model,
        Mat4::from_translation(Vec3::new(-2.0, 0.0, 0.0)) * Mat4::from_scale(Vec3::splat(0.5))
    ));
    assert_eq!(s.parameter("uKa").unwrap().name, "Light.uKa", "two programs set uKa: the bare name is an alias");
    assert_eq!(s.parameter("Light.uKa").unwrap().value, UniformValue::Float(0.2));
    assert_eq!(s.parameter("Light2.uKa").unwrap().aliases, ["uKa"]);
    assert_eq!(s.programs[0].uniform("uOffsets"), Some(&UniformValue::Array(vec![0.1, 0.2, 0.3])));
    let text = std::fs::read_to_string(format!("{data}/lighting.glib")).unwrap();
    let s = Scene::from_source(&Source::new(dir.join("lighting.glib"), text), &Overrides::new()).unwrap();
    let teapot = &s.objects[0];
    assert_eq!(teapot.lights.len(), 2);
    assert_eq!(teapot.lights[0].spot.edge, SpotEdge::Fuzzy { width: 5.0 });
    assert_eq!(teapot.lights[0].position, Vec4::new(0.0, 0.0, 5.0, 1.0));
    assert_eq!(teapot.materials.front.shininess, 40.0);
    assert_eq!(teapot.materials.back.diffuse, Vec4::new(0.0, 0.5, 1.0, 1.0));
    assert_eq!(s.program(teapot.program.unwrap()).name, "Phong");
    assert_eq!(s.objects[2].mesh.triangle_count(), 500 * 2 * 8);
}

#[test]
fn provoking_vertex_and_messages() {
    let s = scene(&glib("ProvokingVertex first\nLineWidth 3\nBuiltin phong\nProgram P uTime <0. 0. 1.>\nTeapot\n"));
    assert_eq!(s.provoking, ProvokingVertex::First);
    assert!(s.messages.iter().any(|m| m.contains("LineWidth is ignored")));
    assert!(s.messages.iter().any(|m| m.contains("does not use `uTime`")), "{:?}", s.messages);
}
