//! A course folder held in memory ([`MemoryFiles`], as the browser build
//! holds a dropped folder): a GLIB file, its vertex and fragment shaders
//! (one `#include`s a third file), a PNG texture and an OBJ model, named
//! with Windows' `\` and other letter cases, load and render on the CPU —
//! pixel for pixel as the same folder does from disk.

use std::path::Path;
use std::sync::Arc;

use shadelab_files::{DiskFiles, FileSource, MemoryFiles};
use shadelab_raster::{RenderOptions, Target, render};
use shadelab_scene::{Overrides, Scene};

/// Image quadrants, top row first: red, green / blue, white.
const QUADRANTS: [[u8; 3]; 4] = [[255, 0, 0], [0, 255, 0], [0, 0, 255], [255, 255, 255]];

/// A 4×4 PNG of [`QUADRANTS`], 2×2 texels each.
fn checker_png() -> Vec<u8> {
    let rgb: Vec<u8> = (0..16).flat_map(|i| QUADRANTS[(i / 8) * 2 + (i % 4) / 2]).collect();
    let mut png = Vec::new();
    let mut cursor = std::io::Cursor::new(&mut png);
    image::write_buffer_with_format(&mut cursor, &rgb, 4, 4, image::ExtendedColorType::Rgb8, image::ImageFormat::Png)
        .unwrap();
    png
}

const GLIB: &str = "##OpenGL GLIB
Ortho -1 1 -1 1
LookAt 0 0 3  0 0 0  0 1 0
Texture2D 6 Images\\Checker.PNG
Vertex shaders\\quad.vert
Fragment Shaders\\Quad.frag
Program Quad  uTexUnit 6  uTint {1 .5 1 1}
QuadXY 0 1 1 1
Obj models\\Tri.obj
";

const VERTEX: &str = "#version 330 compatibility
out vec2 vST;
void main()
{
\tvST = gl_MultiTexCoord0.st;
\tgl_Position = gl_ModelViewProjectionMatrix * gl_Vertex;
}
";

const FRAGMENT: &str = "#version 330 compatibility
#include \"lib\\Tint.glsl\"
uniform sampler2D uTexUnit;
in vec2 vST;
void main()
{
\tgl_FragColor = tinted(texture2D(uTexUnit, vST));
}
";

const TINT: &str = "uniform vec4 uTint;
vec4 tinted(vec4 c) { return c * uTint; }
";

/// A triangle in the bottom-left quarter, in front of the quad, every
/// corner at the texture's top-right (green) quadrant.
const OBJ: &str = "v -0.9 -0.9 0.5\nv -0.1 -0.9 0.5\nv -0.5 -0.1 0.5\nvt 0.75 0.75\nvn 0 0 1\nf 1/1/1 2/1/1 3/1/1\n";

/// The course folder, `course/` its root.
fn course() -> MemoryFiles {
    MemoryFiles::new()
        .with("course/lit.glib", GLIB)
        .with("course/shaders/quad.vert", VERTEX)
        .with("course/shaders/quad.frag", FRAGMENT)
        .with("course/shaders/lib/tint.glsl", TINT)
        .with("course/images/checker.png", checker_png())
        .with("course/models/tri.obj", OBJ)
}

fn render_from(files: Arc<dyn FileSource>, glib: &Path) -> (Scene, Target) {
    let scene = Scene::load_in(files, glib, &Overrides::new()).unwrap_or_else(|e| panic!("{}", e.render()));
    let options = RenderOptions { size: Some(glam::UVec2::splat(64)), samples: 1 };
    let image = render(&scene, &options).unwrap_or_else(|e| panic!("{e}"));
    (scene, image)
}

fn near(got: [u8; 4], want: [u8; 3]) -> bool {
    got[..3].iter().zip(want).all(|(g, w)| g.abs_diff(w) <= 1) && got[3] == 255
}

#[test]
fn a_course_folder_in_memory_loads_and_renders() {
    let (scene, image) = render_from(Arc::new(course()), Path::new("course/lit.glib"));
    // The texture, tinted by the included function: (1, .5, 1) × each quadrant.
    for ((x, y), want) in [((16, 16), [255, 0, 0]), ((48, 16), [0, 128, 0]), ((48, 48), [255, 128, 255])] {
        assert!(near(image.pixel(x, y), want), "({x}, {y}): {:?}, want {want:?}", image.pixel(x, y));
    }
    for (x, y) in [(8, 40), (22, 40)] {
        assert!(near(image.pixel(x, y), [0, 0, 255]), "({x}, {y}) beside the triangle, the blue quadrant");
    }
    // The OBJ triangle, in front, takes the green texel at its (s, t).
    assert!(near(image.pixel(16, 48), [0, 128, 0]), "the triangle: {:?}", image.pixel(16, 48));
    // Each name written with `\` or another case was found, and said so.
    for name in ["Images\\Checker.PNG", "shaders\\quad.vert", "Shaders\\Quad.frag", "models\\Tri.obj"] {
        assert!(scene.warnings.iter().any(|w| w.contains(name)), "{name}: {:?}", scene.warnings);
    }
}

#[test]
fn the_folder_renders_the_same_from_disk() {
    let files = course();
    let dir = shadelab_testkit::scratch!("raster-memory", "disk");
    for path in files.paths() {
        let on_disk = dir.join(path);
        std::fs::create_dir_all(on_disk.parent().unwrap()).unwrap();
        std::fs::write(on_disk, files.read(path).unwrap()).unwrap();
    }
    let (_, from_memory) = render_from(Arc::new(files), Path::new("course/lit.glib"));
    let (_, from_disk) = render_from(Arc::new(DiskFiles), &dir.join("course/lit.glib"));
    assert!(from_memory == from_disk, "the same folder renders the same from memory and from disk");
}
