//! `x^n` for the lighting equation's powers (the specular `S^SH`, the spot
//! falloff `cos^exponent`), with `x ≥ 0`.
//!
//! An exponent that is a whole number from 1 to [`MAX_WHOLE`] (the
//! shininess of nearly every material: 8, 32, 100, 128) is raised by
//! repeated squaring, a few multiplications that [`batch`](crate::batch)
//! runs in SIMD lanes, where `f32::powf` is a libm call per point. Any
//! other exponent uses `powf`. One point and a batch of points run the
//! very same multiplications, so their results agree to the bit.
//!
//! The squaring's error grows with the exponent: relatively at most
//! `n·2⁻²⁴` (two multiplications per bit of `n`, each squaring doubling
//! the error before it), 6·10⁻⁵ for `n = 1024`; a test measures it against
//! `f64::powf`. An 8-bit channel steps by 1/255 = 4·10⁻³. A factor below
//! 2⁻⁶³ is taken as 0 before it is multiplied, so that no product is a
//! subnormal number (which costs some CPUs a hundred cycles); such a power
//! is below 2⁻⁶³ and shows as 0 in any colour.

/// The largest exponent raised by squaring; larger ones use `powf`.
pub const MAX_WHOLE: f32 = 1024.0;

/// Factors below this are 0: products of the rest stay normal numbers.
const TINY: f32 = 1.0 / 9_223_372_036_854_775_808.0; // 2^-63

/// The exponent as a whole number to raise by squaring, or `None` for
/// `powf`.
#[inline(always)]
pub fn whole(n: f32) -> Option<u32> {
    ((1.0..=MAX_WHOLE).contains(&n) && (n as u32) as f32 == n).then_some(n as u32)
}

/// `x^n` for `x ≥ 0` (and `x^0 = 1`, as `powf` gives): [`pow_lanes`] of
/// one lane.
#[inline(always)]
pub fn pow(x: f32, n: f32) -> f32 {
    pow_lanes([x], n)[0]
}

/// Each lane's `x^n` for `x ≥ 0`: by squaring where [`whole`] says so,
/// else `powf` lane by lane.
#[inline(always)]
pub fn pow_lanes<const N: usize>(x: [f32; N], n: f32) -> [f32; N] {
    match whole(n) {
        Some(n) => squaring(x, n),
        None => x.map(|x| x.powf(n)),
    }
}

/// Each lane's `x^n` by squaring, `n ≥ 1`: the product of `x^(2^k)` over
/// the bits `k` of `n`, lowest first.
#[inline(always)]
fn squaring<const N: usize>(x: [f32; N], n: u32) -> [f32; N] {
    let (mut power, mut square, mut bits) = ([1.0; N], x, n);
    loop {
        if bits & 1 != 0 {
            power = std::array::from_fn(|i| product(power[i], square[i]));
        }
        bits >>= 1;
        if bits == 0 {
            return power;
        }
        square = std::array::from_fn(|i| product(square[i], square[i]));
    }
}

/// `a·b`, each factor below 2⁻⁶³ taken as 0 (module docs); branch-free, so
/// lanes of it vectorize.
#[inline(always)]
fn product(a: f32, b: f32) -> f32 {
    let flush = |v: f32| if v < TINY { 0.0 } else { v };
    flush(a) * flush(b)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// One lane of [`super::squaring`].
    fn squaring(x: f32, n: u32) -> f32 {
        super::squaring([x], n)[0]
    }

    #[test]
    fn squaring_is_within_its_bound_of_the_exact_power() {
        let mut worst = (0.0, 0.0, 0);
        for n in (1..=64).chain([100, 127, 128, 200, 255, 256, 500, 512, 1000, 1023, 1024]) {
            for i in 1..=20_000 {
                let x = i as f32 / 20_000.0;
                let exact = f64::from(x).powi(n as i32);
                if exact < 2f64.powi(-60) {
                    continue; // flushed to 0 below 2^-63: checked below
                }
                let error = (f64::from(squaring(x, n)) - exact).abs() / exact;
                let bound = f64::from(n) * 2f64.powi(-24) + 2f64.powi(-24);
                assert!(error <= bound, "{x}^{n}: relative error {error} over {bound}");
                if error > worst.0 {
                    worst = (error, x, n);
                }
            }
        }
        eprintln!("worst relative error {} at {}^{}", worst.0, worst.1, worst.2);
    }

    #[test]
    fn tiny_powers_are_zero_and_exact_cases_exact() {
        assert_eq!(squaring(0.01, 32), 0.0, "1e-64");
        assert_eq!(squaring(0.01, 16), 0.0, "1e-32 is below 2^-63");
        assert!((squaring(0.01, 9) / 1e-18 - 1.0).abs() < 1e-5, "above 2^-63: {}", squaring(0.01, 9));
        assert_eq!(squaring(0.0, 5), 0.0);
        assert_eq!(squaring(1.0, 1000), 1.0);
        assert_eq!(squaring(0.5, 3), 0.125);
        assert_eq!(squaring(0.7, 1), 0.7);
    }

    #[test]
    fn only_whole_exponents_up_to_the_limit_are_squared() {
        assert_eq!(whole(32.0), Some(32));
        assert_eq!(whole(1024.0), Some(1024));
        for n in [0.0, 0.5, 10.5, 1025.0, -2.0, f32::NAN, f32::INFINITY] {
            assert_eq!(whole(n), None, "{n}");
        }
        assert_eq!(pow(0.5, 0.5), 0.5f32.powf(0.5));
        assert_eq!(pow(0.5, 2.0), 0.25);
        assert_eq!((pow(0.0, 0.0), pow(0.3, 0.0)), (1.0, 1.0), "x^0 = 1, as powf");
    }
}
