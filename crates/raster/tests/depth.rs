//! `gl_FragDepth` on the CPU renderer: the depth the user's fragment shader
//! writes is the one tested and stored (after the shader runs), clamped to
//! [0, 1] as OpenGL clamps it, and `explain` finds the fragment that won.

use glam::UVec2;
use shadelab_raster::{RenderOptions, explain, render};
use shadelab_scene::Scene;

const VERT: &str = "#version 330 compatibility\nvoid main() { gl_Position = ftransform(); }\n";

/// A red quad in front (z = .5) and a green one behind (z = −.5), the red
/// one drawn first; its shader's last line is `red_depth`.
fn scene(name: &str, red_depth: &str) -> Scene {
    let dir = shadelab_testkit::scratch!("depth", name);
    std::fs::write(dir.join("v.vert"), VERT).unwrap();
    let frag = |colour: &str, depth: &str| {
        format!("#version 330 compatibility\nvoid main() {{ gl_FragColor = vec4({colour}, 1.); {depth} }}\n")
    };
    std::fs::write(dir.join("red.frag"), frag("1., 0., 0.", red_depth)).unwrap();
    std::fs::write(dir.join("green.frag"), frag("0., 1., 0.", "")).unwrap();
    let glib = "##OpenGL GLIB\nOrtho -1 1 -1 1\nLookAt 0 0 3  0 0 0  0 1 0\n\
                Vertex v.vert\nFragment red.frag\nProgram Red\nQuadXY .5 2\n\
                Vertex v.vert\nFragment green.frag\nProgram Green\nQuadXY -.5 2\n";
    std::fs::write(dir.join("s.glib"), glib).unwrap();
    Scene::load(dir.join("s.glib"), &Default::default()).unwrap_or_else(|e| panic!("{}", e.render()))
}

fn centre(scene: &Scene) -> [u8; 4] {
    let image = render(scene, &RenderOptions { size: Some(UVec2::splat(8)), samples: 1 }).unwrap();
    image.pixel(4, 4)
}

#[test]
fn the_depth_a_fragment_shader_writes_is_the_one_tested() {
    // The red quad is nearer: it wins as drawn.
    assert_eq!(centre(&scene("plain", "")), [255, 0, 0, 255]);
    // Pushed back to .99 by its shader, it loses to the green one behind.
    let pushed = scene("pushed", "gl_FragDepth = .99;");
    assert_eq!(centre(&pushed), [0, 255, 0, 255]);
    // Written as the fragment's own depth, nothing changes.
    assert_eq!(centre(&scene("own", "gl_FragDepth = gl_FragCoord.z;")), [255, 0, 0, 255]);
    // Clamped to [0, 1]: −5 is 0, nearer than anything.
    assert_eq!(centre(&scene("clamped", "gl_FragDepth = -5.;")), [255, 0, 0, 255]);
    // explain finds the winner, at the depth the pixel holds.
    let e = explain(&pushed, Some(UVec2::splat(8)), UVec2::new(4, 4)).unwrap().expect("a quad");
    assert_eq!(e.rgba8, [0, 255, 0, 255]);
    assert_eq!(e.label.split(' ').next(), Some("QuadXY"));
    // (Ortho's default near and far planes put both quads at depths of
    // about .003: the red one's own is less than the green one's.)
    let red = explain(&scene("pulled", "gl_FragDepth = .001;"), Some(UVec2::splat(8)), UVec2::new(4, 4));
    let red = red.unwrap().expect("a quad");
    assert_eq!((red.rgba8, red.depth), ([255, 0, 0, 255], 0.001));
    assert!(e.depth > 0.001 && e.depth < 0.99, "the green quad's own depth: {}", e.depth);
}
