//! OBJ reading and writing: round trips, computed normals and tangents, and
//! a corpus of malformed files, each with its exact message.

mod common;

use shadelab_files::DiskFiles;
use std::path::Path;

use common::{assert_well_formed, assert_winding_agrees};
use shadelab_geometry::{
    ElementKind, GeometryError, HairParams, Mesh, ObjErrorKind, ObjOptions, SphereTangent, Vec3, Vec4, cube, hair,
    limits, load_obj, parse_obj, parse_obj_bytes, sphere, teapot, torus,
};

fn parse(text: &str) -> Result<Mesh, GeometryError> {
    parse_obj("model.obj", text, &ObjOptions::default())
}

fn error(text: &str) -> String {
    match parse(text) {
        Ok(m) => panic!("parsed {} triangles from {text:?}", m.triangle_count()),
        Err(e) => e.to_string(),
    }
}

/// Each triangle corner's (position, normal, texture coordinate, colour).
fn corners(m: &Mesh) -> Vec<[f32; 12]> {
    m.indices
        .iter()
        .map(|&i| {
            let i = i as usize;
            let (p, n, t) = (m.positions[i], m.normals[i], m.tex_coords[i]);
            let c = m.colors.as_ref().map_or(Vec4::ONE, |c| c[i]);
            [p.x, p.y, p.z, n.x, n.y, n.z, t.x, t.y, c.x, c.y, c.z, c.w]
        })
        .collect()
}

fn round_trip(m: &Mesh) -> Mesh {
    let mut text = Vec::new();
    m.write_obj(&mut text).unwrap();
    parse_obj_bytes("round-trip.obj", &text, &ObjOptions::default()).unwrap()
}

#[test]
fn round_trips_preserve_every_corner_exactly() {
    let mut colored = torus(1.0, 0.3, 12, 24);
    let n = colored.vertex_count();
    colored.colors = Some((0..n).map(|i| Vec4::new(i as f32 / n as f32, 0.5, 0.1, 1.0)).collect());
    let meshes = [
        ("teapot", teapot(4, true)),
        ("sphere", sphere(1.5, 16, 8, SphereTangent::AroundAxis)),
        ("cube", cube(1.0, 2.0, 3.0)),
        ("hair", hair(&HairParams { count: 20, ..Default::default() })),
        ("colored torus", colored),
    ];
    for (name, m) in meshes {
        let back = round_trip(&m);
        assert_eq!(back.triangle_count(), m.triangle_count(), "{name}");
        assert_eq!(corners(&back), corners(&m), "{name}");
        assert_eq!(back.colors.is_some(), m.colors.is_some(), "{name}");
        assert_well_formed(name, &back);
        // A second trip changes nothing at all, vertex order included.
        assert_eq!(round_trip(&back), back, "{name}");
    }
}

#[test]
fn polygons_are_split_into_fans_and_objects_merged() {
    let text = "\
o first
v 0 0 0
v 1 0 0
v 1 1 0
v 0 1 0
v -1 0.5 0
f 1 2 3 4 5
g second
v 0 0 1\r
f 1 2 6\r
";
    let m = parse(text).unwrap();
    assert_eq!(m.triangle_count(), 4);
    assert_well_formed("fan", &m);
    assert_winding_agrees("fan", &m);
    assert!(m.tangents.is_none(), "no texture coordinates, no tangents");
}

#[test]
fn relative_and_forward_indices() {
    let relative = "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -3 -2 -1\n";
    let forward = "f 1 2 3\nv 0 0 0\nv 1 0 0\nv 0 1 0\n";
    let a = parse(relative).unwrap();
    let b = parse(forward).unwrap();
    assert_eq!(corners(&a), corners(&b));
    assert_eq!(a.normals, vec![Vec3::Z; 3], "computed from the winding");
}

#[test]
fn w_divides_and_colours_are_read() {
    let m = parse("v 2 4 6 2 \nv 1 0 0\nv 0 1 0\nf 1 2 3\n").unwrap();
    assert!(m.positions.contains(&Vec3::new(1.0, 2.0, 3.0)));
    assert!(m.colors.is_none());
    let m = parse("v 0 0 0 1 0 0\nv 1 0 0 0 1 0\nv 0 1 0 0 0 1\nf 1 2 3\n").unwrap();
    let colors = m.colors.unwrap();
    assert!(colors.contains(&Vec4::new(0.0, 1.0, 0.0, 1.0)));
    // Colours on only some vertices are dropped rather than misassigned.
    let m = parse("v 0 0 0 1 0 0\nv 1 0 0\nv 0 1 0 0 0 1\nf 1 2 3\n").unwrap();
    assert!(m.colors.is_none());
}

#[test]
fn file_normals_are_kept_and_normalised() {
    let text = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 2\nvn 0 0.6 0.8\nf 1//1 2//1 3//2\n";
    let m = parse(text).unwrap();
    assert!(m.normals.contains(&Vec3::Z));
    assert!(m.normals.contains(&Vec3::new(0.0, 0.6, 0.8)));
    // A zero normal in the file: all normals are computed instead.
    let m = parse("v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 0\nf 1//1 2//1 3//1\n").unwrap();
    assert_eq!(m.normals, vec![Vec3::Z; 3]);
}

/// A cube without normals, one vertex per corner.
const CUBE: &str = "\
v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1
f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 3 4 8 7\nf 2 3 7 6\nf 1 5 8 4
";

#[test]
fn computed_normals_smooth_or_crease() {
    let smooth = parse(CUBE).unwrap();
    assert_eq!(smooth.vertex_count(), 8);
    for (p, n) in smooth.positions.iter().zip(&smooth.normals) {
        // Area-weighted over the incident triangles: a corner where both
        // halves of one face meet leans towards that face.
        assert!(n.dot(p.normalize()) > 0.9, "smooth corner {p}: {n}");
    }
    assert_well_formed("smooth cube", &smooth);
    let options = ObjOptions { crease_angle_degrees: Some(30.0) };
    let hard = parse_obj("cube.obj", CUBE, &options).unwrap();
    assert_eq!(hard.vertex_count(), 24, "each corner split into three");
    assert_well_formed("creased cube", &hard);
    assert_winding_agrees("creased cube", &hard);
    for n in &hard.normals {
        assert_eq!(n.abs().max_element(), 1.0, "axis-aligned: {n}");
    }
    // A crease angle wider than the cube's edges smooths them again.
    let wide = ObjOptions { crease_angle_degrees: Some(100.0) };
    assert_eq!(parse_obj("cube.obj", CUBE, &wide).unwrap().vertex_count(), 8);
}

#[test]
fn tangents_come_from_texture_coordinates() {
    let text = "\
v 0 0 0\nv 0 0 -1\nv 0 1 -1\nv 0 1 0
vt 0 0\nvt 1 0\nvt 1 1\nvt 0 1
f 1/1 2/2 3/3 4/4
";
    let m = parse(text).unwrap();
    assert_well_formed("textured quad", &m);
    for (n, t) in m.normals.iter().zip(m.tangents.as_ref().unwrap()) {
        assert!((*n - Vec3::X).length() < 1e-6);
        assert!((*t - Vec3::NEG_Z).length() < 1e-6, "s runs along -Z: {t}");
    }
    // Texture coordinates on only some face vertices are dropped.
    let partial = "v 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0.5 0.5\nf 1/1 2 3\n";
    let m = parse(partial).unwrap();
    assert!(m.tangents.is_none());
    assert!(m.tex_coords.iter().all(|t| *t == shadelab_geometry::Vec2::ZERO));
}

/// Eight vertices, then faces from line 9 on.
const EIGHT: &str = "v 0 0 0\nv 1 0 0\nv 1 1 0\nv 0 1 0\nv 0 0 1\nv 1 0 1\nv 1 1 1\nv 0 1 1\n";

#[test]
fn malformed_files_give_their_line_and_column() {
    let cases: Vec<(String, &str)> = vec![
        (
            format!("{EIGHT}# faces\nf 1 2 3\n\nf 9 1 2\n"),
            "model.obj:12:3: face index 9 out of range (the file has 8 vertices)",
        ),
        (
            format!("{EIGHT}vt 0 0\nf 1/2 2/1 3/1\n"),
            "model.obj:10:5: face texture-coordinate index 2 out of range (the file has 1 texture coordinate)",
        ),
        (
            format!("{EIGHT}vn 0 0 1\nf 1//1 2//1   3//7\n"),
            "model.obj:10:18: face normal index 7 out of range (the file has 1 normal)",
        ),
        (
            format!("{EIGHT}f 1 2 -9\n"),
            "model.obj:9:7: relative face index -9 out of range (8 vertices defined before this line)",
        ),
        (format!("{EIGHT}f 1 2 0\n"), "model.obj:9:7: face index 0 is invalid (OBJ indices start at 1)"),
        (
            format!("{EIGHT}f 1 2 3/1/1/1\n"),
            "model.obj:9:7: malformed face vertex `3/1/1/1` (expected v, v/vt, v//vn or v/vt/vn)",
        ),
        (format!("{EIGHT}f 1 2 x\n"), "model.obj:9:7: malformed face vertex `x` (expected v, v/vt, v//vn or v/vt/vn)"),
        (
            format!("{EIGHT}f 1 2 /3\n"),
            "model.obj:9:7: malformed face vertex `/3` (expected v, v/vt, v//vn or v/vt/vn)",
        ),
        (
            format!("{EIGHT}f 1 2 99999999999999999999\n"),
            "model.obj:9:7: face index 99999999999999999999 out of range (the file has 8 vertices)",
        ),
        (format!("{EIGHT}f 1 2\n"), "model.obj:9:1: a face needs at least 3 vertices, found 2"),
        ("v 0 0 0\nv 1 nan 0\n".to_string(), "model.obj:2:5: `nan` is not a finite number"),
        ("v 0 0 0\n  v 1 0 1e39\n".to_string(), "model.obj:2:9: `1e39` is not a finite number"),
        ("v 0 0 0\nv 1 0 zero\n".to_string(), "model.obj:2:7: expected a number, found `zero`"),
        (
            "v 0 0 0\nv 1 0".to_string(),
            "model.obj:2:1: `v` needs 3 coordinates, optionally followed by w or by r g b, found 2",
        ),
        (
            "v 0 0 0 1 1\n".to_string(),
            "model.obj:1:1: `v` needs 3 coordinates, optionally followed by w or by r g b, found 5",
        ),
        ("v 1 2 3 0\n".to_string(), "model.obj:1:9: vertex w is 0"),
        ("v 1e30 2 3 1e-30\n".to_string(), "model.obj:1:3: `1e30 / 1e-30` is not a finite number"),
        ("vn 0 1\n".to_string(), "model.obj:1:1: `vn` needs 3 numbers, found 2"),
        ("vt\n".to_string(), "model.obj:1:1: `vt` needs 1 to 3 numbers (u [v [w]]), found 0"),
        (
            "v 0 0 0 \\\n  1\n".to_string(),
            "model.obj:1:9: line continuation (`\\` at the end of a line) is not supported",
        ),
        ("".to_string(), "model.obj: the file has no faces"),
        ("# just a comment\nv 0 0 0\nl 1 1 1\np 1\n".to_string(), "model.obj: the file has no faces"),
    ];
    for (text, expected) in cases {
        assert_eq!(error(&text), expected, "for {text:?}");
    }
}

#[test]
fn error_values_carry_kind_and_location() {
    let e = parse(&format!("{EIGHT}f 1 2 -9\n")).unwrap_err();
    assert_eq!(e.location(), Some((9, 7)));
    assert_eq!(
        e.obj_kind(),
        Some(&ObjErrorKind::RelativeIndexOutOfRange { what: ElementKind::Vertex, index: "-9".into(), count: 8 })
    );
}

#[test]
fn invalid_utf8_points_at_the_byte() {
    let mut bytes = b"v 0 0 0\nv 1 \xC3\xA9 0\nv \xFF".to_vec();
    bytes.extend_from_slice(b" 1 0\n");
    let e = parse_obj_bytes("bad.obj", &bytes, &ObjOptions::default()).unwrap_err();
    // "é" is fine UTF-8 (and then a non-number); the 0xFF on line 3 is not.
    assert_eq!(e.to_string(), "bad.obj:3:3: invalid UTF-8");
}

#[test]
fn limits_are_enforced_with_a_line() {
    // One polygon with more corners than the triangle limit allows.
    let corners = limits::MAX_OBJ_TRIANGLES + 3;
    let mut text = String::from("v 0 0 0\nv 1 0 0\nv 0 1 0\nf");
    text.reserve(2 * corners);
    for _ in 0..corners {
        text.push_str(" 1");
    }
    assert_eq!(error(&text), format!("model.obj:4:1: more than {} triangles", limits::MAX_OBJ_TRIANGLES));
}

#[test]
fn load_obj_reads_files_and_names_them_in_errors() {
    let dir = std::env::temp_dir().join(format!("shadelab-geometry-obj-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let good = dir.join("cube.obj");
    std::fs::write(&good, CUBE).unwrap();
    assert_eq!(load_obj(&DiskFiles, &good, &ObjOptions::default()).unwrap().triangle_count(), 12);

    let bad = dir.join("bad.obj");
    std::fs::write(&bad, format!("{EIGHT}f 1 2 9\n")).unwrap();
    let message = load_obj(&DiskFiles, &bad, &ObjOptions::default()).unwrap_err().to_string();
    assert_eq!(message, format!("{}:9:7: face index 9 out of range (the file has 8 vertices)", bad.display()));

    // Too large: refused from its size, before reading (the file is sparse).
    let huge = dir.join("huge.obj");
    let f = std::fs::File::create(&huge).unwrap();
    f.set_len(limits::MAX_OBJ_BYTES + 1).unwrap();
    drop(f);
    let message = load_obj(&DiskFiles, &huge, &ObjOptions::default()).unwrap_err().to_string();
    assert_eq!(
        message,
        format!(
            "{}: the file is {} bytes, more than the limit of {} bytes",
            huge.display(),
            limits::MAX_OBJ_BYTES + 1,
            limits::MAX_OBJ_BYTES
        )
    );

    let missing = Path::new("/nonexistent/shadelab/missing.obj");
    let e = load_obj(&DiskFiles, missing, &ObjOptions::default()).unwrap_err();
    assert!(matches!(e, GeometryError::Io { .. }));
    assert!(e.to_string().starts_with("/nonexistent/shadelab/missing.obj: "), "{e}");
    std::fs::remove_dir_all(&dir).unwrap();
}
