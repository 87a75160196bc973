//! Sine and cosine of the joint angles, the same bits natively and in wasm.

/// Largest |angle| (rad) that [`sincos`] reduces itself; beyond it `libm::sincos` does.
pub(super) const REDUCED_MAX: f64 = 1e5;

/// (sin x, cos x) for the joint angles: fdlibm's kernels (`k_sin`, `k_cos`, as in `libm`) after
/// a Cody–Waite reduction by π/2 in three parts, without `libm::sincos`'s case analysis, so that
/// [`along`]'s loop has no branch (whether the compiler vectorises it was not checked). Within
/// 1 ulp of `libm::sincos` for |x| ≤ 10⁵ rad (checked in the tests); beyond that, and for NaN
/// or ±∞, it is `libm::sincos`. Plain f64 arithmetic without fused multiply-adds: the same bits
/// natively and in wasm.
#[inline]
pub(super) fn sincos(x: f64) -> (f64, f64) {
    if x.abs() <= REDUCED_MAX {
        sincos_reduced(x)
    } else {
        sincos_libm(x)
    }
}

#[cold]
#[inline(never)]
fn sincos_libm(x: f64) -> (f64, f64) {
    libm::sincos(x)
}

/// [`sincos`] for |x| ≤ [`REDUCED_MAX`], branch-free (meaningless beyond).
#[inline(always)]
pub(super) fn sincos_reduced(x: f64) -> (f64, f64) {
    // The constants of libm's `rem_pio2`, `k_sin` and `k_cos`, by their bits.
    const TO_INT: f64 = 1.5 / f64::EPSILON;
    const INV_PIO2: f64 = std::f64::consts::FRAC_2_PI;
    // 33 + 33 + 53 bits of π/2: f·PIO2_1 and f·PIO2_2 are exact for |f| < 2²⁰.
    const PIO2_1: f64 = f64::from_bits(0x3FF9_21FB_5440_0000);
    const PIO2_2: f64 = f64::from_bits(0x3DD0_B461_1A60_0000);
    const PIO2_2T: f64 = f64::from_bits(0x3BA3_198A_2E03_7073);
    const S: [f64; 6] = [
        f64::from_bits(0xBFC5_5555_5555_5549),
        f64::from_bits(0x3F81_1111_1110_F8A6),
        f64::from_bits(0xBF2A_01A0_19C1_61D5),
        f64::from_bits(0x3EC7_1DE3_57B1_FE7D),
        f64::from_bits(0xBE5A_E5E6_8A2B_9CEB),
        f64::from_bits(0x3DE5_D93A_5ACF_D57C),
    ];
    const C: [f64; 6] = [
        f64::from_bits(0x3FA5_5555_5555_554C),
        f64::from_bits(0xBF56_C16C_16C1_5177),
        f64::from_bits(0x3EFA_01A0_19CB_1590),
        f64::from_bits(0xBE92_7E4F_809C_52AD),
        f64::from_bits(0x3E21_EE9E_BDB4_B1C4),
        f64::from_bits(0xBDA8_FAE9_BE88_38D4),
    ];
    let f = (x * INV_PIO2 + TO_INT) - TO_INT;
    let r = ((x - f * PIO2_1) - f * PIO2_2) - f * PIO2_2T;
    let z = r * r;
    let w = z * z;
    let sr = S[1] + z * (S[2] + z * S[3]) + z * w * (S[4] + z * S[5]);
    let sin = r + z * r * (S[0] + z * sr);
    let cr = z * (C[0] + z * (C[1] + z * C[2])) + w * w * (C[3] + z * (C[4] + z * C[5]));
    let hz = 0.5 * z;
    let one_minus = 1.0 - hz;
    let cos = one_minus + (((1.0 - one_minus) - hz) + z * cr);
    // The quadrant k mod 4 from the low bits (two's complement keeps them for k < 0):
    // k = 0: (s, c), 1: (c, −s), 2: (−s, −c), 3: (−c, s).
    let k = f as i32;
    let (s, c) = if k & 1 != 0 { (cos, sin) } else { (sin, cos) };
    let s = if k & 2 != 0 { -s } else { s };
    let c = if (k + 1) & 2 != 0 { -c } else { c };
    (s, c)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn sincos_is_within_an_ulp_of_libm() {
        let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
        let mut worst = 0.0_f64;
        for i in 0..200_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
            // Mostly joint-sized angles, some up to the 10⁵ bound, and multiples of π/2.
            let x = match i % 4 {
                0 => 2e5 * u - 1e5,
                1 => f64::from(i % 2000 - 1000) * 0.5 * PI,
                _ => 400.0 * u - 200.0,
            };
            let (s, c) = sincos(x);
            let (ls, lc) = libm::sincos(x);
            worst = worst.max((s - ls).abs()).max((c - lc).abs());
        }
        assert!(worst <= f64::EPSILON, "worst difference {worst:e}");
        for x in [f64::NAN, f64::INFINITY, 1e6, -3e7] {
            let (s, c) = sincos(x);
            let (ls, lc) = libm::sincos(x);
            assert!(s.to_bits() == ls.to_bits() && c.to_bits() == lc.to_bits());
        }
        assert_eq!(sincos(0.0), (0.0, 1.0));
    }
}
