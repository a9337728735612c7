//! The built-in programs: the repository's `shaders/` folder, embedded at
//! build time and translated like any user program.

use std::path::Path;

use crate::source::{Included, splice};
use crate::{Error, ShaderProgram, Source, translate};

/// The names of the built-in programs, each `shaders/NAME.vert` + `.frag`.
pub const BUILTINS: [&str; 9] =
    ["flat", "smooth", "phong", "anisotropic", "spot", "spotads", "exact", "fixedfunction", "wireframe"];

/// A built-in program (one of [`BUILTINS`]), from the repository's `shaders/`
/// folder (embedded at build time), translated like any user program.
pub fn builtin(name: &str) -> Result<ShaderProgram, Error> {
    let (vert, frag) = builtin_source(name)?;
    translate(&vert, &frag)
}

/// The shared GLSL of the built-in programs, `shaders/lib/`, which they
/// `#include`.
const SHADER_LIBRARY: [(&str, &str); 2] = [
    ("shaders/lib/ads.glsl", include_str!("../../../shaders/lib/ads.glsl")),
    ("shaders/lib/normalize.glsl", include_str!("../../../shaders/lib/normalize.glsl")),
];

/// The sources of a built-in program, as in `shaders/` (embedded at build
/// time) with the files of `shaders/lib/` they include spliced in: each
/// source is self-contained, and an error in spliced text names its
/// `shaders/lib/` file.
pub fn builtin_source(name: &str) -> Result<(Source, Source), Error> {
    macro_rules! pair {
        ($name:literal) => {
            (
                (concat!("shaders/", $name, ".vert"), include_str!(concat!("../../../shaders/", $name, ".vert"))),
                (concat!("shaders/", $name, ".frag"), include_str!(concat!("../../../shaders/", $name, ".frag"))),
            )
        };
    }
    let (vertex, fragment) = match name {
        "flat" => pair!("flat"),
        "smooth" => pair!("smooth"),
        "phong" => pair!("phong"),
        "anisotropic" => pair!("anisotropic"),
        "spot" => pair!("spot"),
        "spotads" => pair!("spotads"),
        "exact" => pair!("exact"),
        "fixedfunction" => pair!("fixedfunction"),
        "wireframe" => pair!("wireframe"),
        _ => {
            return Err(Error::without_location(
                format!("shaders/{name}"),
                format!("no built-in program `{name}` (there are: {})", BUILTINS.join(", ")),
            ));
        }
    };
    let library = |folder: &Path, name: &str| {
        let path = folder.join(name);
        let wanted = path.to_string_lossy().replace('\\', "/");
        let found = SHADER_LIBRARY.iter().find(|(name, _)| *name == wanted);
        found.map(|(_, text)| Included { path, text: text.to_string(), note: None }).ok_or_else(|| {
            let names: Vec<&str> = SHADER_LIBRARY.iter().map(|(name, _)| *name).collect();
            format!("not in the built-in library ({})", names.join(", "))
        })
    };
    let spliced = |(path, text): (&str, &str)| splice(path.into(), text.to_string(), &library, 0);
    Ok((spliced(vertex)?, spliced(fragment)?))
}
