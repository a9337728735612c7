//! The ambient–diffuse–specular (ADS) lighting model of OpenGL and of the
//! *Graphics Shaders* lighting chapter, as plain data and small functions.
//!
//! # Brief overview
//!
//! A [`Light`] (GLSL `uLightSource[i]`, OpenGL's `gl_LightSource[i]`) lights a
//! surface point ([`SurfacePoint`]: eye-space position, normal and tangent)
//! made of a [`Material`] (`uFrontMaterial` / `uBackMaterial`), under a
//! [`LightModel`] (`uLightModel`: global ambient, viewer, two-sided). Which
//! specular formula and which ambient rule apply is a [`Rules`] value, so the
//! chapter's `ADSLightModel` ([`Rules::BOOK`]) and fixed-function OpenGL
//! ([`Rules::OPENGL`]) are two values of one type, not two code paths.
//! [`shade`] returns the colour; [`breakdown`] returns the same colour with
//! every term, factor and vector that made it ([`Breakdown`], [`LightTerms`]),
//! which is what `shadelab explain` prints. `shade` is the sum of the very
//! parts `breakdown` reports ([`light_terms`]), so the two cannot disagree.
//!
//! # The equation
//!
//! Everything happens in eye coordinates: the eye at the origin looking down
//! −z. Symbols, as the chapter's Figure 6.1 names them (all unit vectors):
//!
//! | symbol | meaning |
//! | --- | --- |
//! | N | surface normal |
//! | L | from the point to the light |
//! | E | from the point to the eye ((0,0,1) for an infinite viewer) |
//! | R | the reflection of L about N: `R = 2(N·L)N − L` |
//! | H | the half-angle vector `normalize(L + E)` |
//! | T | tangent: the direction of brushing or hair |
//! | SH | shininess |
//!
//! The colour at a point (OpenGL 2.1 §2.14.1, eq. 2.1; the chapter's A + D + S):
//!
//! ```text
//! c = e_m + a_m·a_scene + Σ_i  att_i · spot_i · ( a_m·a_i                 (ambient: scaled under the OpenGL rule only)
//!                                              + d_m·d_i · max(N·L, 0)   (diffuse)
//!                                              + s_m·s_i · f_i · S^SH )  (specular)
//! S   = max(R·E, 0) (reflection) | max(N·H, 0) (half-angle) | the anisotropic term
//! f_i = 1 if N·L > 0 else 0      (no highlight on a face turned from the light)
//! ```
//!
//! then each channel is clamped to [0, 1]; alpha is the material's diffuse
//! alpha. The terms live in [`terms`], one function each, under the same
//! names the built-in shaders use.
//!
//! # Degenerate input
//!
//! Every input gives a finite colour in [0, 1], never NaN:
//!
//! - a zero-length normal: N = 0, so no diffuse and no specular (ambient and
//!   emission remain);
//! - a zero-length tangent with anisotropic specular: no specular;
//! - a light exactly at the point: L = 0, so no diffuse and no specular; the
//!   attenuation is `1/k_c`, and a spot sees its axis at 90°;
//! - shininess 0: `S^0 = 1` wherever N·L > 0 (the spec; Mesa's fixed-function
//!   path differs here for spots and attenuated lights, see [`terms::specular_power`]);
//! - an attenuation denominator that is not positive and finite (all
//!   coefficients 0 at distance 0, negative coefficients, NaN): the light is
//!   off at that point (factor 0) rather than infinitely bright;
//! - NaN or infinite parameters elsewhere: a channel that comes out NaN is 0,
//!   an infinite one clamps to 1.

#![forbid(unsafe_code)]

pub mod batch;
mod eval;
mod light;
mod material;
mod model;
pub mod power;
mod rules;
pub mod terms;

pub use eval::{
    Breakdown, LightTerms, SpecularVector, SurfacePoint, UnitPoint, breakdown, eye_vector, light_terms, light_vector,
    shade, shade_separate,
};
pub use light::{Attenuation, Light, Spot, SpotEdge};
pub use material::{Material, Materials};
pub use model::{LightModel, Viewer};
pub use rules::{AmbientRule, Brush, Rules, Specular};

pub use glam::{Vec3, Vec4};
