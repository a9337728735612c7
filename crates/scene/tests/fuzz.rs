//! Arbitrary text and mutated course files never make the parser or the
//! lowering panic: every input ends in a scene or in errors.

mod common;

use std::path::PathBuf;
use std::sync::OnceLock;

use proptest::prelude::*;
use shadelab_scene::{Overrides, Scene, Source, parse};

fn dir() -> &'static PathBuf {
    static DIR: OnceLock<PathBuf> = OnceLock::new();
    DIR.get_or_init(|| common::project("fuzz"))
}

fn corpus() -> &'static [String] {
    static CORPUS: OnceLock<Vec<String>> = OnceLock::new();
    CORPUS.get_or_init(|| {
        ["ovals", "pleats", "scene", "lighting"]
            .iter()
            .map(|n| std::fs::read_to_string(format!("{}/tests/data/{n}.glib", env!("CARGO_MANIFEST_DIR"))).unwrap())
            .collect()
    })
}

/// Parses and lowers; any result but a panic is fine. Errors must render.
fn run(text: &str) {
    let source = Source::new(dir().join("f.glib"), text);
    let _ = parse(&source).map_err(|e| e.render());
    if let Err(e) = Scene::from_source(&source, &Overrides::new()) {
        let _ = e.render();
        let _ = e.to_string();
    }
}

/// Characters that matter to GLIB, so mutations hit interesting paths.
const ALPHABET: &[char] = &[
    '<', '>', '[', ']', '{', '}', '\\', '#', '/', '"', ' ', '\t', '\n', '\r', '.', '-', '+', 'e', '0', '1', '5', '9',
    ',', 'x', 'é', '\u{feff}',
];

#[derive(Debug, Clone)]
enum Mutation {
    Delete(usize, usize),
    Insert(usize, Vec<usize>),
    DuplicateLine(usize),
    SwapLines(usize, usize),
}

fn mutation() -> impl Strategy<Value = Mutation> {
    prop_oneof![
        (any::<usize>(), 1usize..12).prop_map(|(a, n)| Mutation::Delete(a, n)),
        (any::<usize>(), prop::collection::vec(any::<usize>(), 1..6)).prop_map(|(a, c)| Mutation::Insert(a, c)),
        any::<usize>().prop_map(Mutation::DuplicateLine),
        (any::<usize>(), any::<usize>()).prop_map(|(a, b)| Mutation::SwapLines(a, b)),
    ]
}

fn apply(text: &str, mutations: &[Mutation]) -> String {
    let mut chars: Vec<char> = text.chars().collect();
    for m in mutations {
        match m {
            Mutation::Delete(at, n) if !chars.is_empty() => {
                let at = at % chars.len();
                let end = (at + n).min(chars.len());
                chars.drain(at..end);
            }
            Mutation::Insert(at, cs) => {
                let at = at % (chars.len() + 1);
                for (k, c) in cs.iter().enumerate() {
                    chars.insert(at + k, ALPHABET[c % ALPHABET.len()]);
                }
            }
            Mutation::DuplicateLine(i) | Mutation::SwapLines(i, _) => {
                let text: String = chars.iter().collect();
                let mut lines: Vec<String> = text.split('\n').map(String::from).collect();
                let a = i % lines.len();
                if let Mutation::SwapLines(_, j) = m {
                    let b = j % lines.len();
                    lines.swap(a, b);
                } else {
                    let line = lines[a].clone();
                    lines.insert(a, line);
                }
                chars = lines.join("\n").chars().collect();
            }
            _ => {}
        }
    }
    chars.into_iter().collect()
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 256, ..ProptestConfig::default() })]

    #[test]
    fn arbitrary_text_never_panics(body in "\\PC{0,200}", header in any::<bool>()) {
        let text = if header { format!("##OpenGL GLIB\n{body}") } else { body };
        run(&text);
    }

    #[test]
    fn arbitrary_bytes_never_panic(bytes in prop::collection::vec(any::<u8>(), 0..200)) {
        let mut text = b"##OpenGL GLIB\n".to_vec();
        text.extend(bytes);
        let (source, _) = Source::from_bytes(dir().join("b.glib"), &text);
        let _ = Scene::from_source(&source, &Overrides::new());
    }

    #[test]
    fn glib_shaped_lines_never_panic(
        lines in prop::collection::vec(
            (prop::sample::select(&[
                "Teapot", "Sphere", "Torus", "Cube", "QuadXY", "Translate", "Rotate", "Scale", "PushMatrix",
                "PopMatrix", "Light", "Material", "LightModel", "Builtin", "Program", "Vertex", "Fragment",
                "LookAt", "Perspective", "Ortho", "WindowSize", "Color", "Hair", "Obj", "Texture2D", "Cylinder",
            ][..]), prop::collection::vec(prop::sample::select(&[
                "1", "0", "-1", ".5", "1e3", "<0 1 2>", "<2 1 0>", "<true>", "[1 2 3]", "{1 0 0}", "phong", "uKa",
                "position", "diffuse", "spotcutoff", "front", "poles", "light", "tri.obj", "\\\n", "#", "200", "1025",
            ][..]), 0..8)),
            0..12,
        )
    ) {
        let body: Vec<String> = lines.iter().map(|(c, args)| format!("{c} {}", args.join(" "))).collect();
        run(&format!("##OpenGL GLIB\n{}\n", body.join("\n")));
    }

    #[test]
    fn mutated_course_files_never_panic(which in 0usize..4, mutations in prop::collection::vec(mutation(), 1..6)) {
        run(&apply(&corpus()[which], &mutations));
    }
}
