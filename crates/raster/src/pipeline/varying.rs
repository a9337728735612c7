//! Varyings: what the vertex stage hands the fragment stage, with each
//! value's interpolation in its type.
//!
//! GLSL qualifies each varying `smooth`, `flat` or `noperspective`; here the
//! qualifier is the wrapper type ([`Smooth`], [`Flat`], [`NoPerspective`]),
//! so a program cannot forget it. A program's varyings are a tuple of these
//! (or `()`); [`Varyings`] is implemented for tuples of up to six.

use glam::{Vec2, Vec3, Vec4};

/// A value that can be blended: the payload of a varying.
pub trait Interpolate: Copy + Send + Sync + 'static {
    /// `Σ w_i · v_i`.
    fn weighted(v: [Self; 3], w: [f32; 3]) -> Self;
    /// `a + t·(b − a)`.
    fn lerp(a: Self, b: Self, t: f32) -> Self;
}

macro_rules! interpolate_vector {
    ($($t:ty),*) => {$(
        impl Interpolate for $t {
            #[inline(always)]
            fn weighted(v: [Self; 3], w: [f32; 3]) -> Self {
                v[0] * w[0] + v[1] * w[1] + v[2] * w[2]
            }
            #[inline(always)]
            fn lerp(a: Self, b: Self, t: f32) -> Self {
                a + (b - a) * t
            }
        }
    )*};
}
interpolate_vector!(f32, Vec2, Vec3, Vec4);

/// The weights of a fragment inside its triangle.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Weights {
    /// Barycentric coordinates in window space (linear on the screen).
    pub screen: [f32; 3],
    /// Perspective-correct barycentrics: `(b_i / w_i) / Σ_j (b_j / w_j)`.
    pub perspective: [f32; 3],
    /// How `perspective` changes to the pixel on the right and to the pixel
    /// above (window y up): the forward differences GLSL's `dFdx`/`dFdy`
    /// take. Computed only for varyings that ask ([`Varyings::DERIVATIVES`]),
    /// else zero.
    pub differences: [[f32; 3]; 2],
}

/// The varyings of a program: built per fragment from its triangle's three
/// vertices.
pub trait Varyings: Copy + Send + Sync + 'static {
    /// Whether some value needs its screen-space derivatives
    /// ([`Weights::differences`]; [`Derivatives`]).
    const DERIVATIVES: bool = false;
    /// The fragment's value from the three vertex values.
    fn interpolate(v: [&Self; 3], w: &Weights) -> Self;
    /// A vertex made by clipping, `t` of the way from `a` to `b` in clip space.
    fn lerp(a: &Self, b: &Self, t: f32) -> Self;
    /// Copies the flat values of the provoking vertex into `self`, so that
    /// every vertex of a triangle (and of its clipped pieces) carries them.
    fn provoke(&mut self, provoking: &Self);
}

/// A perspective-correct varying (GLSL `smooth`, the default).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Smooth<T>(pub T);

/// A varying with the provoking vertex's value everywhere (GLSL `flat`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Flat<T>(pub T);

/// A varying interpolated linearly in window space (GLSL `noperspective`).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct NoPerspective<T>(pub T);

impl<T: Interpolate> Varyings for Smooth<T> {
    #[inline(always)]
    fn interpolate(v: [&Self; 3], w: &Weights) -> Self {
        Smooth(T::weighted([v[0].0, v[1].0, v[2].0], w.perspective))
    }
    fn lerp(a: &Self, b: &Self, t: f32) -> Self {
        Smooth(T::lerp(a.0, b.0, t))
    }
    #[inline(always)]
    fn provoke(&mut self, _: &Self) {}
}

/// A perspective-correct varying with its screen-space derivatives, GLSL's
/// `dFdx`/`dFdy` of a `smooth` value: the differences to the pixel on the
/// right and the pixel above. GPUs difference within 2×2 quads, so a
/// GPU's value is this one's or its neighbour's; either chooses the same
/// mipmap level to within the quad's change. The vertex stage gives the
/// value ([`Derivatives::new`]); the rasterizer fills in the rest.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Derivatives<T> {
    /// The value.
    pub value: T,
    /// Its change one pixel to the right.
    pub dx: T,
    /// Its change one pixel up.
    pub dy: T,
}

impl<T: Interpolate + Default> Derivatives<T> {
    /// A vertex's value.
    pub fn new(value: T) -> Self {
        Derivatives { value, dx: T::default(), dy: T::default() }
    }
}

impl<T: Interpolate + Default> Varyings for Derivatives<T> {
    const DERIVATIVES: bool = true;
    #[inline(always)]
    fn interpolate(v: [&Self; 3], w: &Weights) -> Self {
        let values = [v[0].value, v[1].value, v[2].value];
        Derivatives {
            value: T::weighted(values, w.perspective),
            dx: T::weighted(values, w.differences[0]),
            dy: T::weighted(values, w.differences[1]),
        }
    }
    fn lerp(a: &Self, b: &Self, t: f32) -> Self {
        Derivatives::new(T::lerp(a.value, b.value, t))
    }
    #[inline(always)]
    fn provoke(&mut self, _: &Self) {}
}

impl<T: Interpolate> Varyings for NoPerspective<T> {
    #[inline(always)]
    fn interpolate(v: [&Self; 3], w: &Weights) -> Self {
        NoPerspective(T::weighted([v[0].0, v[1].0, v[2].0], w.screen))
    }
    /// Linear in clip space, as GPUs clip; exact for the window-space line
    /// only when the edge's two w agree.
    fn lerp(a: &Self, b: &Self, t: f32) -> Self {
        NoPerspective(T::lerp(a.0, b.0, t))
    }
    #[inline(always)]
    fn provoke(&mut self, _: &Self) {}
}

impl<T: Copy + Send + Sync + 'static> Varyings for Flat<T> {
    /// Every vertex holds the provoking value (see [`Varyings::provoke`]).
    #[inline(always)]
    fn interpolate(v: [&Self; 3], _: &Weights) -> Self {
        *v[0]
    }
    fn lerp(a: &Self, _: &Self, _: f32) -> Self {
        *a
    }
    #[inline(always)]
    fn provoke(&mut self, provoking: &Self) {
        self.0 = provoking.0;
    }
}

impl Varyings for () {
    #[inline(always)]
    fn interpolate(_: [&Self; 3], _: &Weights) -> Self {}
    fn lerp(_: &Self, _: &Self, _: f32) -> Self {}
    fn provoke(&mut self, _: &Self) {}
}

macro_rules! varyings_tuple {
    ($($name:ident $index:tt),+) => {
        impl<$($name: Varyings),+> Varyings for ($($name,)+) {
            const DERIVATIVES: bool = $($name::DERIVATIVES)||+;
            #[inline(always)]
            fn interpolate(v: [&Self; 3], w: &Weights) -> Self {
                ($($name::interpolate([&v[0].$index, &v[1].$index, &v[2].$index], w),)+)
            }
            fn lerp(a: &Self, b: &Self, t: f32) -> Self {
                ($($name::lerp(&a.$index, &b.$index, t),)+)
            }
            #[inline(always)]
            fn provoke(&mut self, provoking: &Self) {
                $(self.$index.provoke(&provoking.$index);)+
            }
        }
    };
}
varyings_tuple!(A 0);
varyings_tuple!(A 0, B 1);
varyings_tuple!(A 0, B 1, C 2);
varyings_tuple!(A 0, B 1, C 2, D 3);
varyings_tuple!(A 0, B 1, C 2, D 3, E 4);
varyings_tuple!(A 0, B 1, C 2, D 3, E 4, F 5);
