//! The sine and cosine of a joint angle, together, inline.
//!
//! Why: every joint pose at `q` starts with `sin q` and `cos q`. The C library's
//! `sincos` is an out-of-line call of about a hundred instructions (it handles every
//! argument up to 1e308 to the last bit); for a 7-joint chain that is a tenth of the
//! mass matrix's instructions. Joint angles are small, so a short reduction by π/2 and
//! two minimax polynomials on [−π/4, π/4] give the same values to an ulp or two, with
//! no call and no branch on the quadrant. Arguments beyond [`FAST_RANGE`] (and NaN or
//! infinite ones) go to the library's `sin_cos`.

// The constants are written with the digits they are published with; each rounds to
// the intended double.
#![allow(clippy::excessive_precision)]

use core::any::Any;

use super::Real;

/// Up to this magnitude (160 turns) the inline result is within 1.5 ulp of the
/// library's (measured: 1.41 ulp worst over three million arguments); beyond it, the
/// library.
pub const FAST_RANGE: f64 = 1.0e3;

/// `π/2` in three parts: the first two with their low bits zero, so that `k·part` is
/// exact for the `k` [`FAST_RANGE`] allows (Cody and Waite's reduction).
const PIO2_HI: f64 = 1.570_796_326_734_125_614_17;
const PIO2_MID: f64 = 6.077_100_506_506_192_249_32e-11;
const PIO2_LO: f64 = 2.022_266_248_795_950_631_54e-21;

/// Minimax coefficients of `sin r = r + r³·(S1 + r²·S2 + … + r¹⁰·S6)` on [−π/4, π/4]
/// (the classic double-precision set, error below 2⁻⁵⁸ relative).
const SIN: [f64; 6] = [
    -1.666_666_666_666_663_243_48e-1,
    8.333_333_333_322_489_461_24e-3,
    -1.984_126_982_985_794_931_34e-4,
    2.755_731_370_707_006_767_89e-6,
    -2.505_076_025_340_686_341_95e-8,
    1.589_690_995_211_550_102_21e-10,
];

/// Minimax coefficients of `cos r = 1 − r²/2 + r⁴·(C1 + r²·C2 + … + r¹⁰·C6)` on
/// [−π/4, π/4].
const COS: [f64; 6] = [
    4.166_666_666_666_660_190_37e-2,
    -1.388_888_888_887_410_957_49e-3,
    2.480_158_728_947_672_941_78e-5,
    -2.755_731_435_139_066_330_35e-7,
    2.087_572_321_298_174_827_90e-9,
    -1.135_964_755_778_819_482_65e-11,
];

/// Rounds to the nearest integer (ties to even) without a library call: adding
/// 1.5·2⁵² pushes the fraction out of the mantissa.
const ROUND: f64 = 6_755_399_441_055_744.0;

/// `(sin x, cos x)` for an `f64`: see the [module docs](self).
///
/// ```
/// use semdyn::semantics::trig::sin_cos_f64;
/// for x in [0.0, 0.3, -1.2, 2.9, 7.5, -40.0] {
///     let (s, c) = sin_cos_f64(x);
///     assert!((s - x.sin()).abs() <= 4e-16 && (c - x.cos()).abs() <= 4e-16);
/// }
/// ```
#[inline]
pub fn sin_cos_f64(x: f64) -> (f64, f64) {
    if x.is_nan() || x.abs() > FAST_RANGE {
        return x.sin_cos(); // large, infinite or NaN
    }
    in_range(x)
}

/// [`sin_cos_f64`] of every entry, as `(sines, cosines)`: the same values, bit for
/// bit, computed side by side (the entries' polynomials are independent, so the
/// compiler pairs them in vector registers). A joint chain's poses take every joint's
/// sine and cosine at once.
///
/// ```
/// use semdyn::semantics::trig::{sin_cos_each, sin_cos_f64};
/// let q = [0.1, -2.3, 3.9, 1e4, f64::NAN];
/// let (s, c) = sin_cos_each(&q);
/// for i in 0..4 {
///     assert_eq!((s[i], c[i]), sin_cos_f64(q[i]));
/// }
/// assert!(s[4].is_nan() && c[4].is_nan());
/// ```
#[inline]
pub fn sin_cos_each<const N: usize>(x: &[f64; N]) -> ([f64; N], [f64; N]) {
    let (mut s, mut c) = ([0.0; N], [0.0; N]);
    if x.iter().any(|x| x.is_nan() || x.abs() > FAST_RANGE) {
        for i in 0..N {
            (s[i], c[i]) = sin_cos_f64(x[i]);
        }
    } else {
        let mut i = 0;
        while i + 2 <= N {
            let (s2, c2) = in_range_pair([x[i], x[i + 1]]);
            (s[i], s[i + 1], c[i], c[i + 1]) = (s2[0], s2[1], c2[0], c2[1]);
            i += 2;
        }
        if i < N {
            (s[i], c[i]) = in_range(x[i]);
        }
    }
    (s, c)
}

/// The inline sines and cosines of `L` values `x` within [`FAST_RANGE`], each step
/// written for every lane so that the compiler pairs them in vector registers: no
/// branch, and the quadrant's selection on the bits.
#[inline(always)]
pub(crate) fn in_range_lanes<const L: usize>(x: [f64; L]) -> ([f64; L], [f64; L]) {
    let map = |f: &dyn Fn(usize) -> f64| -> [f64; L] { core::array::from_fn(f) };
    let shifted = map(&|i| x[i] * core::f64::consts::FRAC_2_PI + ROUND);
    let k = map(&|i| shifted[i] - ROUND);
    let r = map(&|i| ((x[i] - k[i] * PIO2_HI) - k[i] * PIO2_MID) - k[i] * PIO2_LO);
    let z = map(&|i| r[i] * r[i]);
    let ps = map(&|i| poly(&SIN, z[i]));
    let pc = map(&|i| poly(&COS, z[i]));
    let sin_r = map(&|i| r[i] + r[i] * z[i] * ps[i]);
    let cos_r = map(&|i| 1.0 - 0.5 * z[i] + z[i] * z[i] * pc[i]);
    // x = k·π/2 + r: quadrant k mod 4 gives (sin r, cos r), (cos r, −sin r),
    // (−sin r, −cos r), (−cos r, sin r). Selected and negated on the bits: the quadrant
    // of a random angle is unpredictable, and a mispredicted branch costs more than
    // the polynomials. The bits of the rounding sum hold k's low bits (ROUND's
    // mantissa is 2⁵¹ above them, a multiple of 4), so k mod 4 needs no conversion.
    let mut s = [0.0; L];
    let mut c = [0.0; L];
    for i in 0..L {
        let quadrant = shifted[i].to_bits();
        let odd = (quadrant & 1).wrapping_neg();
        let (sin_bits, cos_bits) = (sin_r[i].to_bits(), cos_r[i].to_bits());
        let sb = (cos_bits & odd) | (sin_bits & !odd);
        let cb = (sin_bits & odd) | (cos_bits & !odd);
        s[i] = f64::from_bits(sb ^ ((quadrant & 2) << 62));
        c[i] = f64::from_bits(cb ^ ((quadrant.wrapping_add(1) & 2) << 62));
    }
    (s, c)
}

/// [`in_range_lanes`] of two.
#[inline(always)]
fn in_range_pair(x: [f64; 2]) -> ([f64; 2], [f64; 2]) {
    in_range_lanes(x)
}

/// The inline sine and cosine of an `x` within [`FAST_RANGE`]: [`in_range_pair`]'s
/// arithmetic, one lane of it.
#[inline(always)]
fn in_range(x: f64) -> (f64, f64) {
    let (s, c) = in_range_pair([x, x]);
    (s[0], c[0])
}

/// `c[0] + z·c[1] + … + z⁵·c[5]` by Horner's rule.
#[inline(always)]
fn poly(c: &[f64; 6], z: f64) -> f64 {
    c[0] + z * (c[1] + z * (c[2] + z * (c[3] + z * (c[4] + z * c[5]))))
}

/// `(sin x, cos x)` for any [`Real`]: [`sin_cos_f64`] for `f64` (the type test is
/// resolved at compile time), the scalar type's own `sin_cos` otherwise.
#[inline]
pub fn sin_cos<T: Real>(x: T) -> (T, T) {
    if let Some(x) = (&x as &dyn Any).downcast_ref::<f64>() {
        let sc = sin_cos_f64(*x);
        if let Some(sc) = (&sc as &dyn Any).downcast_ref::<(T, T)>() {
            return *sc;
        }
    }
    x.sin_cos()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Within 1.5 ulp of the library everywhere in the fast range (sampled densely
    /// where joints live, sparsely out to the edge), and exactly the library beyond.
    #[test]
    fn agrees_with_the_library_to_two_ulps() {
        let mut worst: f64 = 0.0;
        let mut check = |x: f64| {
            let (s, c) = sin_cos_f64(x);
            let (s0, c0) = x.sin_cos();
            // An ulp of the result, floored at an ulp of 1/4 (absolute error near a zero).
            let ulp = |v: f64| v.abs().max(0.25) * f64::EPSILON;
            worst = worst
                .max((s - s0).abs() / ulp(s0))
                .max((c - c0).abs() / ulp(c0));
        };
        for i in -200_000..=200_000 {
            check(i as f64 * 1e-4 * core::f64::consts::PI); // ±20π, ten thousand per π
        }
        for i in 0..=10_000 {
            let x = i as f64 * (FAST_RANGE / 10_000.0);
            check(x);
            check(-x);
            check(x.next_down());
        }
        for k in -64..=64 {
            check(k as f64 * core::f64::consts::FRAC_PI_2); // quadrant edges
        }
        assert!(worst <= 1.5, "worst error {worst} ulp");
        for x in [1.0e3 + 1e-9, -3.0e7, 1.0e300] {
            assert_eq!(sin_cos_f64(x), x.sin_cos());
        }
        let (s, c) = sin_cos_f64(f64::NAN);
        assert!(s.is_nan() && c.is_nan());
        let (s, c) = sin_cos_f64(f64::INFINITY);
        assert!(s.is_nan() && c.is_nan());
        assert_eq!(sin_cos_f64(0.0), (0.0, 1.0));
    }

    #[test]
    fn each_entry_is_the_single_result_to_the_bit() {
        // Odd and even lengths (the last entry of an odd one is computed alone), every
        // quadrant, and an array with one argument beyond the fast range.
        let mut x = [0.0; 7];
        for k in 0..20_000 {
            for (i, xi) in x.iter_mut().enumerate() {
                *xi = ((k * 7 + i) as f64 * 0.618_033_988_75).sin() * 12.0;
            }
            let (s, c) = sin_cos_each(&x);
            for i in 0..7 {
                assert_eq!((s[i].to_bits(), c[i].to_bits()), {
                    let (s1, c1) = sin_cos_f64(x[i]);
                    (s1.to_bits(), c1.to_bits())
                });
            }
            let pair = [x[0], x[1]];
            let (s2, c2) = sin_cos_each(&pair);
            assert_eq!((s2[1], c2[1]), sin_cos_f64(x[1]));
        }
        let (s, c) = sin_cos_each(&[0.5, 2.0e3, f64::INFINITY]);
        assert_eq!((s[0], c[0]), sin_cos_f64(0.5));
        assert_eq!((s[1], c[1]), 2.0e3f64.sin_cos());
        assert!(s[2].is_nan() && c[2].is_nan());
    }

    #[test]
    fn any_real_takes_the_fast_path_for_f64_only() {
        // An argument where the inline result and the library's differ in the last
        // bit, so that the dispatch is seen, not assumed.
        let x = (1..10_000)
            .map(|k| k as f64 * 1e-3)
            .find(|x| sin_cos_f64(*x) != x.sin_cos())
            .expect("the two differ somewhere in the last bit");
        assert_eq!(sin_cos(x), sin_cos_f64(x));
        assert_ne!(sin_cos(x), x.sin_cos());
        assert_eq!(sin_cos(0.7_f32), 0.7_f32.sin_cos());
    }
}
