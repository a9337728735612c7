//! The varyings of the user's GLSL: as many floats as its shaders pass,
//! each with its own interpolation, in one fixed-size value the pipeline
//! can copy.

use crate::pipeline::{Varyings, Weights};

/// The most floats a program's varyings may hold: 64, the most OpenGL
/// drivers give (`GL_MAX_VARYING_COMPONENTS`), one of them taken by 1/w.
pub const MAX_VARYING_FLOATS: usize = 64;

/// The varyings of a user program, `L` layers of [`MAX_VARYING_FLOATS`]
/// floats: the values (`L` = 1), or the values and their changes one pixel
/// right and one pixel up (`L` = 3, for a fragment shader that takes
/// derivatives). Each float is interpolated by its bit in `flat` and
/// `linear`: the provoking vertex's value, linearly in window space
/// (`noperspective`), or with perspective correction (`smooth`, the
/// default). Integers travel as their bits in flat floats.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct UserVaryings<const L: usize> {
    /// The layers.
    pub layers: [[f32; MAX_VARYING_FLOATS]; L],
    /// How many floats are used.
    pub count: u8,
    /// Bit i: float i is `flat`.
    pub flat: u64,
    /// Bit i: float i is `noperspective`.
    pub linear: u64,
}

impl<const L: usize> UserVaryings<L> {
    /// Varyings of `count` floats, all zero, interpolated as the masks say.
    pub fn new(count: u8, flat: u64, linear: u64) -> Self {
        UserVaryings { layers: [[0.0; MAX_VARYING_FLOATS]; L], count, flat, linear }
    }

    /// The values.
    pub fn values(&self) -> &[f32] {
        &self.layers[0][..usize::from(self.count)]
    }

    /// The values, to write.
    pub fn values_mut(&mut self) -> &mut [f32] {
        &mut self.layers[0][..usize::from(self.count)]
    }

    /// The values changed by `sign` times layer `layer`'s differences (a
    /// neighbour's varyings; flat floats, and integers among them, stay).
    pub fn stepped(&self, layer: usize, sign: f32) -> [f32; MAX_VARYING_FLOATS] {
        let mut out = self.layers[0];
        if L > layer {
            for i in 0..usize::from(self.count) {
                if self.flat & (1 << i) == 0 {
                    out[i] += sign * self.layers[layer][i];
                }
            }
        }
        out
    }
}

impl<const L: usize> Varyings for UserVaryings<L> {
    const DERIVATIVES: bool = L == 3;

    fn interpolate(v: [&Self; 3], w: &Weights) -> Self {
        let mut out = *v[0];
        for i in 0..usize::from(out.count) {
            let bit = 1u64 << i;
            if out.flat & bit != 0 {
                // The provoking vertex's value is every vertex's (provoke).
                for layer in 1..L {
                    out.layers[layer][i] = 0.0;
                }
                continue;
            }
            let weights = if out.linear & bit != 0 { &w.screen } else { &w.perspective };
            let at = |k: usize| v[k].layers[0][i];
            out.layers[0][i] = at(0) * weights[0] + at(1) * weights[1] + at(2) * weights[2];
            // The differences of the perspective weights (for noperspective
            // floats too: a window-linear value differs by its screen step,
            // which these approximate to first order).
            for layer in 1..L {
                let d = &w.differences[layer - 1];
                out.layers[layer][i] = at(0) * d[0] + at(1) * d[1] + at(2) * d[2];
            }
        }
        out
    }

    fn lerp(a: &Self, b: &Self, t: f32) -> Self {
        let mut out = *a;
        for i in 0..usize::from(a.count) {
            if a.flat & (1 << i) == 0 {
                out.layers[0][i] = a.layers[0][i] + (b.layers[0][i] - a.layers[0][i]) * t;
            }
        }
        out
    }

    fn provoke(&mut self, provoking: &Self) {
        for i in 0..usize::from(self.count) {
            if self.flat & (1 << i) != 0 {
                self.layers[0][i] = provoking.layers[0][i];
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn three(values: [[f32; 3]; 3], flat: u64, linear: u64) -> [UserVaryings<3>; 3] {
        values.map(|v| {
            let mut out = UserVaryings::<3>::new(3, flat, linear);
            out.values_mut().copy_from_slice(&v);
            out
        })
    }

    #[test]
    fn each_float_is_interpolated_by_its_own_qualifier() {
        // Float 0 smooth, 1 flat, 2 noperspective.
        let [mut a, mut b, c] = three([[0.0, 1.0, 0.0], [1.0, 2.0, 1.0], [2.0, 3.0, 2.0]], 0b010, 0b100);
        // The last vertex provokes: its flat float 3 goes to the others.
        a.provoke(&c);
        b.provoke(&c);
        let w = Weights {
            screen: [0.5, 0.5, 0.0],
            perspective: [0.25, 0.75, 0.0],
            differences: [[-0.25, 0.25, 0.0], [0.0, -0.5, 0.5]],
        };
        let f = UserVaryings::interpolate([&a, &b, &c], &w);
        assert_eq!(f.values(), &[0.75, 3.0, 0.5]);
        // d/dx of float 0: 0·(−0.25) + 1·0.25; d/dy: 1·(−0.5) + 2·0.5; flat: 0.
        assert_eq!(&f.layers[1][..3], &[0.25, 0.0, 0.25]);
        assert_eq!(&f.layers[2][..3], &[0.5, 0.0, 0.5]);
        assert_eq!(&f.stepped(1, 1.0)[..3], &[1.0, 3.0, 0.75]);
    }
}
