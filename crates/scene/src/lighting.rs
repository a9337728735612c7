//! `Light`, `Material` and `LightModel`: OpenGL's lighting state as GLIB
//! commands, and what each object ends up lit with.
//!
//! The state behaves as OpenGL's does when a program issues the matching
//! `glLight*`, `glMaterial*` and `glLightModel*` calls at that point of the
//! file: a light's position is transformed by the modelview in effect
//! (`view × model`, w included) and its spot direction by that matrix's
//! upper 3 × 3, and both are stored in eye space; later transformations do
//! not move it. Each object gets the state in effect when it appears.
//!
//! Two defaults are shadelab's own, both documented in `docs/glib.md`:
//!
//! - a file with no `Light` command at all is lit by OpenGL's default light
//!   0 (directional from (0, 0, 1, 0) in eye space, white diffuse and
//!   specular); a file with `Light` commands is lit only by the lights it
//!   defines (and has not switched off with `enabled false`);
//! - until a `Material` command sets them, the ambient and diffuse
//!   reflectances follow the current `Color`, as under
//!   `glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE)`, so
//!   `Color 1 .5 0` makes an orange teapot, as glman users expect.

use std::collections::BTreeMap;
use std::sync::Arc;

use glam::{Mat3, Mat4, Vec3, Vec4};
use shadelab_light::{Light, LightModel, Material, Materials, SpotEdge, Viewer};

use crate::ast::{Command, Scalar, Value, Vector};
use crate::diag::ErrorKind;
use crate::params::{Params, VectorKind, color_of};
use crate::scene::{Shading, Uniform};

/// The lighting state while lowering walks the file.
#[derive(Debug, Clone)]
pub(crate) struct Lighting {
    /// Defined lights by index, with whether each is enabled.
    lights: BTreeMap<usize, (Light, bool)>,
    /// Whether the file has any `Light` command.
    file_has_lights: bool,
    materials: Materials,
    /// Which reflectances still follow the colour: front ambient, front
    /// diffuse, back ambient, back diffuse.
    tracks_color: [bool; 4],
    pub light_model: LightModel,
    /// [`Lighting::lights`] and [`Lighting::indexed_lights`] since the last
    /// `Light` command.
    cached: Option<Arc<[Light]>>,
    cached_indexed: Option<Arc<[Light]>>,
}

/// What an object is lit with.
pub(crate) struct Resolved {
    pub materials: Materials,
    pub lights: Arc<[Light]>,
    pub light_model: LightModel,
}

/// The most lights OpenGL guarantees.
pub(crate) const MAX_LIGHTS: usize = 8;

fn vec4_of(values: &[f32]) -> Vec4 {
    match *values {
        [x, y, z] => Vec4::new(x, y, z, 1.0),
        [x, y, z, w, ..] => Vec4::new(x, y, z, w),
        _ => Vec4::W,
    }
}

impl Lighting {
    pub fn new(file_has_lights: bool) -> Lighting {
        Lighting {
            lights: BTreeMap::new(),
            file_has_lights,
            materials: Materials::default(),
            tracks_color: [true; 4],
            light_model: LightModel::default(),
            cached: None,
            cached_indexed: None,
        }
    }

    /// `Light i …`; `base` names its parameters (`light0`).
    pub fn light(&mut self, cmd: &Command, index: usize, base: &str, modelview: Mat4, params: &mut Params) {
        let (mut light, mut enabled) = self.lights.get(&index).copied().unwrap_or((Light::gl_default(index), true));
        let eye_space = matches!(cmd.prop("space").map(|p| &p.value), Some(Value::Word(w)) if w.text == "eye");
        let transform = if eye_space { Mat4::IDENTITY } else { modelview };
        for prop in &cmd.props {
            let key = prop.key.text.as_str();
            let name = format!("{base}.{key}");
            match &prop.value {
                Value::Vector(v) => light_vector(&mut light, key, &name, v, transform, params),
                Value::Scalar(s) => light_scalar(&mut light, key, &name, s, params),
                Value::Check(c) => enabled = params.check(&name, &[], c.value, c.word, c.boxed, false),
                Value::Word(_) => {} // `space`, read above
            }
        }
        let a = light.attenuation;
        let attenuation = ["attenuation", "constant", "linear", "quadratic"].iter().find_map(|k| cmd.prop(k));
        if let (true, Some(prop)) = (a.constant == 0.0 && a.linear == 0.0 && a.quadratic == 0.0, attenuation) {
            let message = format!(
                "{base}: the attenuation factors are all 0, so 1 / (constant + linear·d + quadratic·d²) divides by \
                 zero; OpenGL's default is constant 1"
            );
            params.fail(prop.value.span(), ErrorKind::Invalid(message));
        }
        self.lights.insert(index, (light, enabled));
        self.cached = None;
        self.cached_indexed = None;
    }

    /// `Material [front|back|both] …`; `base` names its parameters.
    pub fn material(&mut self, cmd: &Command, base: &str, params: &mut Params) {
        let face = cmd.word(0).map_or("both", |w| w.text.as_str());
        let (front, back) = (face != "back", face != "front");
        for prop in &cmd.props {
            let key = prop.key.text.as_str();
            let name = format!("{base}.{key}");
            let apply = |m: &mut Materials, tracks: &mut [bool; 4], f: &dyn Fn(&mut Material, &mut [bool], usize)| {
                if front {
                    f(&mut m.front, tracks, 0);
                }
                if back {
                    f(&mut m.back, tracks, 2);
                }
            };
            match &prop.value {
                Value::Vector(v) => {
                    let c = color_of(&params.vector(&name, &[], v, VectorKind::Color, true, false, &[]));
                    apply(&mut self.materials, &mut self.tracks_color, &|m, tracks, at| match key {
                        "emission" => m.emission = c,
                        "ambient" => {
                            m.ambient = c;
                            tracks[at] = false;
                        }
                        "diffuse" => {
                            m.diffuse = c;
                            tracks[at + 1] = false;
                        }
                        "ambientdiffuse" => {
                            m.ambient = c;
                            m.diffuse = c;
                            tracks[at] = false;
                            tracks[at + 1] = false;
                        }
                        _ => m.specular = c,
                    });
                }
                Value::Scalar(s) => {
                    let v = params.scalar(&name, &[], s, true, false);
                    if v < 0.0 {
                        params.fail(
                            prop.value.span(),
                            ErrorKind::Invalid(format!("{name} must be at least 0, found {v}")),
                        );
                    }
                    apply(&mut self.materials, &mut self.tracks_color, &|m, _, _| m.shininess = v);
                }
                _ => {}
            }
        }
    }

    /// `LightModel …`; `base` names its parameters.
    pub fn light_model(&mut self, cmd: &Command, base: &str, params: &mut Params) {
        for prop in &cmd.props {
            let name = format!("{base}.{}", prop.key.text);
            match (&prop.value, prop.key.text.as_str()) {
                (Value::Vector(v), _) => {
                    self.light_model.ambient =
                        color_of(&params.vector(&name, &[], v, VectorKind::Color, true, false, &[]));
                }
                (Value::Check(c), "localviewer") => {
                    let local = params.check(&name, &[], c.value, c.word, c.boxed, false);
                    self.light_model.viewer = if local { Viewer::Local } else { Viewer::Infinite };
                }
                (Value::Check(c), "separatespecular") => {
                    let separate = params.check(&name, &[], c.value, c.word, c.boxed, false);
                    self.light_model.separate_specular = separate;
                }
                (Value::Check(c), _) => {
                    self.light_model.two_sided = params.check(&name, &[], c.value, c.word, c.boxed, false);
                }
                _ => {}
            }
        }
    }

    /// The materials in effect for an object of colour `color`.
    pub fn materials_for(&self, color: Vec4) -> Materials {
        let mut m = self.materials;
        let t = self.tracks_color;
        if t[0] {
            m.front.ambient = color;
        }
        if t[1] {
            m.front.diffuse = color;
        }
        if t[2] {
            m.back.ambient = color;
        }
        if t[3] {
            m.back.diffuse = color;
        }
        m
    }

    /// The lights in effect, in index order.
    pub fn lights(&mut self) -> Arc<[Light]> {
        if let Some(cached) = &self.cached {
            return cached.clone();
        }
        let lights: Arc<[Light]> = if self.file_has_lights {
            self.lights.values().filter(|(_, on)| *on).map(|(l, _)| *l).collect()
        } else {
            Arc::from([Light::gl_default(0)])
        };
        self.cached = Some(lights.clone());
        lights
    }

    /// The lights by their GLIB index, as the user's GLSL reads them:
    /// `gl_LightSource[i]` and `uLightSource[i]` are `Light i`, as OpenGL's
    /// `GL_LIGHT0 + i`, for every i up to the highest defined (so
    /// `uLightCount` is one past it). A light not defined below that, or
    /// switched off with `enabled false`, is black: it adds nothing to a
    /// shader that sums every light, and reads as off. A file without
    /// `Light` commands has OpenGL's default light 0, as in [`Lighting::lights`].
    pub fn indexed_lights(&mut self) -> Arc<[Light]> {
        if let Some(cached) = &self.cached_indexed {
            return cached.clone();
        }
        let lights: Arc<[Light]> = match self.lights.keys().next_back() {
            Some(&last) if self.file_has_lights => (0..=last)
                .map(|i| match self.lights.get(&i) {
                    Some((light, true)) => *light,
                    Some((light, false)) => {
                        let black = Vec4::new(0.0, 0.0, 0.0, 1.0);
                        Light { ambient: black, diffuse: black, specular: black, ..*light }
                    }
                    // Undefined: OpenGL's default for a light other than
                    // 0 (black), light 0 included, as a file with `Light`
                    // commands is lit only by the lights it defines.
                    None => Light::gl_default(1),
                })
                .collect(),
            _ => Arc::from([Light::gl_default(0)]),
        };
        self.cached_indexed = Some(lights.clone());
        lights
    }

    /// What an object drawn now is lit with: under a built-in program whose
    /// `Program` line set `uniforms` (see [`Book`]), the fixed-function
    /// program, or (`None`) the user's GLSL.
    pub fn resolve(&mut self, color: Vec4, builtin: Option<(Shading, &[Uniform])>, modelview: Mat4) -> Resolved {
        match builtin {
            Some((shading, uniforms)) if shading != Shading::FixedFunction => {
                Book::from_uniforms(uniforms).resolve(self, shading, color, modelview)
            }
            Some(_) => {
                Resolved { materials: self.materials_for(color), lights: self.lights(), light_model: self.light_model }
            }
            None => Resolved {
                materials: self.materials_for(color),
                lights: self.indexed_lights(),
                light_model: self.light_model,
            },
        }
    }
}

/// The uniform names the built-in programs understand (the book's).
pub(crate) const BOOK_UNIFORMS: &[&str] = &[
    "uKa",
    "uKd",
    "uKs",
    "uShininess",
    "uSpecularColor",
    "uColor",
    "uLightX",
    "uLightY",
    "uLightZ",
    "uAngle",
    "uLeftRight",
    "uWidth",
];

/// The book's uniforms, as a `Program` line for a built-in program set them.
///
/// The mapping onto OpenGL's state, which `docs/glib.md` documents:
///
/// - `uColor` replaces the current `Color` as the object colour C.
/// - With any of `uKa`, `uKd`, `uKs` (or under the `spot` programs) the
///   program is the chapter's `ADSLightModel`: both materials become
///   emission 0, ambient `uKa·C`, diffuse `uKd·C`, specular
///   `uKs·uSpecularColor` (white when not set; C under `anisotropic`, whose
///   chapter shader lights all three terms with vColor), shininess `uShininess` (the
///   current material's when not set); a missing coefficient is 0, as an
///   unset GLSL uniform is, except under `spot` and `spotads`, whose defaults are the
///   chapter's constants `uKa` 0.5, `uKd` 0.6, `uKs` 0. There is one white
///   light (ambient, diffuse, specular 1) at eye position
///   `(uLightX, uLightY, uLightZ, 1)` when any of those is set, else at the
///   first light in effect (its spot and attenuation kept); the light model
///   has no global ambient and a local viewer, as `ADSLightModel` computes.
/// - `spot` and `spotads` aim that light as the chapter's fuzzy spot does: from eye
///   (0, 0, 40) (unless `uLightX/Y/Z` move it) toward the modelview image of
///   the model point (`uLeftRight`, 0, 1.5), cutoff `uAngle` degrees
///   (default 20), fuzzy edge `uWidth` degrees (0 or unset: hard).
/// - Without `uKa/uKd/uKs`, each other uniform replaces its one field:
///   `uShininess` the shininess, `uSpecularColor` the specular reflectance,
///   `uLightX/Y/Z` the eye-space position of the first light.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Book {
    ka: Option<f32>,
    kd: Option<f32>,
    ks: Option<f32>,
    shininess: Option<f32>,
    specular_color: Option<Vec4>,
    color: Option<Vec4>,
    light: [Option<f32>; 3],
    angle: Option<f32>,
    left_right: Option<f32>,
    width: Option<f32>,
}

/// The chapter's spot: light position in eye space and the aim point's model coordinates.
const SPOT_LIGHT: Vec4 = Vec4::new(0.0, 0.0, 40.0, 1.0);
const SPOT_DEFAULT_ANGLE: f32 = 20.0;

impl Book {
    pub fn from_uniforms(uniforms: &[Uniform]) -> Book {
        let mut book = Book::default();
        for u in uniforms {
            let number = u.value.as_f32();
            match u.name.as_str() {
                "uKa" => book.ka = number,
                "uKd" => book.kd = number,
                "uKs" => book.ks = number,
                "uShininess" => book.shininess = number,
                "uSpecularColor" => book.specular_color = u.value.as_color(),
                "uColor" => book.color = u.value.as_color(),
                "uLightX" => book.light[0] = number,
                "uLightY" => book.light[1] = number,
                "uLightZ" => book.light[2] = number,
                "uAngle" => book.angle = number,
                "uLeftRight" => book.left_right = number,
                "uWidth" => book.width = number,
                _ => {}
            }
        }
        book
    }

    fn light_position(&self) -> Option<Vec4> {
        self.light.iter().any(Option::is_some).then(|| {
            let [x, y, z] = self.light.map(|c| c.unwrap_or(0.0));
            Vec4::new(x, y, z, 1.0)
        })
    }

    fn resolve(&self, lighting: &mut Lighting, shading: Shading, color: Vec4, modelview: Mat4) -> Resolved {
        let c = self.color.unwrap_or(color);
        let mut materials = lighting.materials_for(c);
        let in_effect = lighting.lights();
        let spot = matches!(shading, Shading::Spot | Shading::SpotAds);
        if !(spot || self.ka.is_some() || self.kd.is_some() || self.ks.is_some()) {
            for m in [&mut materials.front, &mut materials.back] {
                m.shininess = self.shininess.unwrap_or(m.shininess);
                m.specular = self.specular_color.unwrap_or(m.specular);
            }
            let lights = match self.light_position() {
                Some(position) => {
                    let mut lights: Vec<Light> = in_effect.to_vec();
                    match lights.first_mut() {
                        Some(first) => first.position = position,
                        None => lights.push(Light::white_at(position)),
                    }
                    lights.into()
                }
                None => in_effect,
            };
            // Separate specular is fixed-function state: the book's shaders
            // modulate their whole colour by the texture.
            let light_model = LightModel { separate_specular: false, ..lighting.light_model };
            return Resolved { materials, lights, light_model };
        }
        let (ka, kd, ks) = if spot {
            (self.ka.unwrap_or(0.5), self.kd.unwrap_or(0.6), self.ks.unwrap_or(0.0))
        } else {
            (self.ka.unwrap_or(0.0), self.kd.unwrap_or(0.0), self.ks.unwrap_or(0.0))
        };
        // The chapter's anisotropic shader uses vColor "for all three
        // components of the ADS lighting model" (Figure 6.7).
        let s = self.specular_color.unwrap_or(if shading == Shading::Anisotropic { c } else { Vec4::ONE });
        let scaled = |k: f32, v: Vec4| (v.truncate() * k).extend(v.w);
        let material = Material {
            emission: Vec4::W,
            ambient: scaled(ka, c),
            diffuse: scaled(kd, c),
            specular: scaled(ks, s),
            shininess: self.shininess.unwrap_or(materials.front.shininess),
        };
        let first = in_effect.first().copied().unwrap_or(Light::gl_default(0));
        let mut light = Light { ambient: Vec4::ONE, diffuse: Vec4::ONE, specular: Vec4::ONE, ..first };
        if let Some(position) = self.light_position() {
            light.position = position;
        }
        if spot {
            light.position = self.light_position().unwrap_or(SPOT_LIGHT);
            light.attenuation = Default::default();
            let target = modelview * Vec4::new(self.left_right.unwrap_or(0.0), 0.0, 1.5, 1.0);
            let target = target.truncate() / if target.w != 0.0 { target.w } else { 1.0 };
            let direction = target - light.position.truncate();
            light.spot.direction = if direction.length_squared() > 0.0 { direction.normalize() } else { Vec3::NEG_Z };
            light.spot.exponent = 0.0;
            light.spot.cutoff = self.angle.unwrap_or(SPOT_DEFAULT_ANGLE).clamp(0.0, 180.0);
            light.spot.edge = match self.width {
                Some(w) if w > 0.0 => SpotEdge::Fuzzy { width: w },
                _ => SpotEdge::Hard,
            };
        }
        // The chapter's ADSLightModel: no global ambient, a local viewer.
        let light_model = LightModel { two_sided: lighting.light_model.two_sided, ..LightModel::BOOK };
        Resolved { materials: Materials::both(material), lights: Arc::from([light]), light_model }
    }
}

/// A vector property of `Light`: a colour, the position (in eye space
/// through `transform`, as glLightfv stores it), the spot direction or the
/// three attenuation factors.
fn light_vector(light: &mut Light, key: &str, name: &str, v: &Vector, transform: Mat4, params: &mut Params) {
    let kind = if matches!(key, "ambient" | "diffuse" | "specular") { VectorKind::Color } else { VectorKind::Xyzw };
    let lengths: &[usize] = match key {
        "position" => &[3, 4],
        "spotdirection" | "attenuation" => &[3],
        _ => &[],
    };
    let values = params.vector(name, &[], v, kind, true, false, lengths);
    let span = v.span;
    match key {
        "position" => {
            let written = vec4_of(&values);
            if written == Vec4::ZERO {
                let message = format!(
                    "{name}: a directional light (w = 0) shines from the direction x y z, and [0 0 0 0] has none"
                );
                params.fail(span, ErrorKind::Invalid(message));
            }
            light.position = transform * written;
        }
        "ambient" => light.ambient = color_of(&values),
        "diffuse" => light.diffuse = color_of(&values),
        "specular" => light.specular = color_of(&values),
        "spotdirection" => light.spot.direction = Mat3::from_mat4(transform) * vec4_of(&values).truncate(),
        _ => {
            let [c, l, q] = [0, 1, 2].map(|i| values.get(i).copied().unwrap_or(0.0));
            if c < 0.0 || l < 0.0 || q < 0.0 {
                params.fail(span, ErrorKind::Invalid(format!("{name}: attenuation factors must not be negative")));
            }
            light.attenuation.constant = c;
            light.attenuation.linear = l;
            light.attenuation.quadratic = q;
        }
    }
}

/// A number property of `Light`: the spot's exponent, cutoff or edge
/// width, or one attenuation factor.
fn light_scalar(light: &mut Light, key: &str, name: &str, s: &Scalar, params: &mut Params) {
    let v = params.scalar(name, &[], s, true, false);
    let (ok, rule) = match key {
        "spotcutoff" => ((0.0..=180.0).contains(&v), "between 0 and 180 (180: not a spot)"),
        _ => (v >= 0.0, "at least 0"),
    };
    if !ok {
        params.fail(s.span(), ErrorKind::Invalid(format!("{name} must be {rule}, found {v}")));
    }
    match key {
        "spotexponent" => light.spot.exponent = v,
        "spotcutoff" => light.spot.cutoff = v,
        "spotwidth" => light.spot.edge = if v > 0.0 { SpotEdge::Fuzzy { width: v } } else { SpotEdge::Hard },
        "constant" => light.attenuation.constant = v,
        "linear" => light.attenuation.linear = v,
        _ => light.attenuation.quadratic = v,
    }
}
