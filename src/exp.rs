//! e^x in f64, the same bits on every target, at a third of `libm::exp`'s latency.
//!
//! Ω = 1 + exp(−kψ) of eq. 4 costs one exponential per joint in every right-hand side of the
//! closed loop and at every output sample: about 3,300 per default run, each on the critical
//! path of the integration. `libm::exp` (FreeBSD's algorithm: a rational approximation with a
//! division and a branchy scalbn) takes about three times as long from argument to result as the
//! exponential here, which is glibc's algorithm. The platform's `f64::exp` is not an option: its last bit
//! differs between glibc and the wasm build's libm, and the CLI and the page must compute the
//! same trajectories.
//!
//! The algorithm is the exp of Arm's Optimized Routines (the one glibc 2.28+ and musl 1.1.20+
//! ship), written without fused multiply-adds so that every operation is a correctly rounded IEEE
//! `+`, `−` or `×` on every target:
//!
//! 1. x = k·ln2/128 + r with integer k and |r| ≤ ln2/256, by the round-to-integer trick
//!    (adding 1.5·2^52) and a two-part ln2/128;
//! 2. 2^(k/128) = 2^⌊k/128⌋·H·(1 + T) from a 128-entry table ([`crate::exp_table`], written by
//!    `scripts/gen_exp_table.py` with exact decimal arithmetic), the power of two added to H's
//!    exponent bits with one integer add;
//! 3. e^r − 1 by a degree-5 polynomial (absolute error 1.555·2^−66 on |r| < ln2/256).
//!
//! Worst-case error 0.511 ulp (the published bound without FMA), so it differs from the correctly
//! rounded result by at most one ulp and rarely at all; `tests/exp.rs` checks both against a
//! correctly rounded exponential over the whole range, subnormal results included.

use crate::exp_table::TABLE;

/// log2 of the table size: 2^(k/128) comes from the table.
const TABLE_BITS: u32 = 7;
const N: u64 = 1 << TABLE_BITS;
/// 128/ln2.
const INV_LN2_N: f64 = f64::from_bits(0x4067_1547_652b_82fe);
/// −ln2/128 in two parts; the high part is a multiple of 2^−43 with 36 significant bits, so k·hi
/// is exact while |k·hi| < 1024, which holds for every x reduced here (|x| < 1024).
const NEG_LN2_HI_N: f64 = f64::from_bits(0xbf76_2e42_fefa_0000);
const NEG_LN2_LO_N: f64 = f64::from_bits(0xbd0c_f79a_bc9e_3b3a);
/// 1.5·2^52: x + SHIFT rounds x to an integer held in the low bits of the sum.
const SHIFT: f64 = f64::from_bits(0x4338_0000_0000_0000);
/// e^r − 1 − r ≈ r²·(C2 + r·C3) + r⁴·(C4 + r·C5).
const C2: f64 = f64::from_bits(0x3fdf_ffff_ffff_fdbd);
const C3: f64 = f64::from_bits(0x3fc5_5555_5555_543c);
const C4: f64 = f64::from_bits(0x3fa5_5555_cf17_2b91);
const C5: f64 = f64::from_bits(0x3f81_1111_67a4_d017);

/// The top 12 bits (sign and exponent) of x.
fn top12(x: f64) -> u32 {
    (x.to_bits() >> 52) as u32
}

/// e^x. Exact special values: e^0 = 1, e^−∞ = 0, e^+∞ = +∞, NaN for NaN; +∞ above ~709.78,
/// subnormal results down to ~−745.13 and 0 below.
#[inline]
pub fn exp(x: f64) -> f64 {
    const TINY: u32 = 0x3c9; // top12(2^−54)
    const LARGE: u32 = 0x408; // top12(512)
    let abstop = top12(x) & 0x7ff;
    let mut extreme = false;
    if abstop.wrapping_sub(TINY) >= LARGE - TINY {
        if abstop < TINY {
            // |x| < 2^−54 (0 included): e^x rounds to 1 + x.
            return 1.0 + x;
        }
        if abstop >= 0x409 {
            // |x| ≥ 1024, ±∞ or NaN.
            if x == f64::NEG_INFINITY {
                return 0.0;
            }
            if abstop == 0x7ff {
                return 1.0 + x; // NaN stays NaN, +∞ stays +∞
            }
            return if x < 0.0 { 0.0 } else { f64::INFINITY };
        }
        // 512 ≤ |x| < 1024: the scale below may leave the normal range; see `extreme_scale`.
        extreme = true;
    }
    let (tmp, sbits, ki) = reduce(x);
    if extreme {
        return extreme_scale(tmp, sbits, ki);
    }
    let scale = f64::from_bits(sbits);
    scale + scale * tmp
}

/// e^x for −512 ≤ x ≤ 708, by the main path of [`exp`] alone: no branch, so a loop of them
/// vectorises (which [`exp`]'s special cases prevent). Bit for bit [`exp`] on that range: for
/// |x| < 2^−54 both give 1 + x, and from 512 up [`exp`]'s rescaling by 2^1009 is exact, since
/// scale and scale·tmp are normal numbers there. (Far below −512 scale·tmp becomes subnormal
/// and the last bit may differ; past ~709.78 the result overflows wrongly.)
#[inline]
pub fn exp_in_range(x: f64) -> f64 {
    let (tmp, sbits, _) = reduce(x);
    let scale = f64::from_bits(sbits);
    scale + scale * tmp
}

/// The reduction and polynomial shared by [`exp`] and [`exp_in_range`]: e^x = scale·(1 + tmp)
/// with scale = 2^(k/128) as the bits `sbits` (valid while it is a normal number) and k in the
/// low bits of `ki`.
#[inline(always)]
fn reduce(x: f64) -> (f64, u64, u64) {
    // k = round(x·128/ln2), r = x − k·ln2/128.
    let kd = INV_LN2_N * x + SHIFT;
    let ki = kd.to_bits();
    let kd = kd - SHIFT;
    let r = x + kd * NEG_LN2_HI_N + kd * NEG_LN2_LO_N;
    // 2^(k/128) = scale·(1 + tail): the table entry for k mod 128, with ⌊k/128⌋ added to the
    // exponent bits.
    let idx = 2 * (ki % N) as usize;
    let tail = f64::from_bits(TABLE[idx]);
    let sbits = TABLE[idx + 1].wrapping_add(ki << (52 - TABLE_BITS));
    // e^x = scale·e^r ≈ scale + scale·(tail + e^r − 1), independent terms for a pipelined CPU.
    let r2 = r * r;
    let tmp = tail + r + r2 * (C2 + r * C3) + r2 * r2 * (C4 + r * C5);
    (tmp, sbits, ki)
}

/// scale·(1 + tmp) when scale = 2^(k/128) is not a normal f64: the exponent is shifted into range,
/// the product taken, and shifted back (with one correctly rounded step for subnormal results).
#[cold]
fn extreme_scale(tmp: f64, sbits: u64, ki: u64) -> f64 {
    if ki & 0x8000_0000 == 0 {
        // k > 0: the exponent may have overflowed by up to 460; scale down by 2^1009 and back.
        let scale = f64::from_bits(sbits.wrapping_sub(1009 << 52));
        let two_1009 = f64::from_bits((1023 + 1009) << 52);
        return two_1009 * (scale + scale * tmp);
    }
    // k < 0: scale up by 2^1022, multiply, and scale back into the subnormal range.
    let scale = f64::from_bits(sbits.wrapping_add(1022 << 52));
    let mut y = scale + scale * tmp;
    if y < 1.0 {
        // Round y to the precision the subnormal result keeps before scaling, avoiding a double
        // rounding: y + 1 in two parts, then the sum rounded once.
        let lo = scale - y + scale * tmp;
        let hi = 1.0 + y;
        let lo = 1.0 - hi + y + lo;
        y = (hi + lo) - 1.0;
    }
    f64::MIN_POSITIVE * y
}

#[cfg(test)]
mod tests {
    use super::exp;

    #[test]
    fn special_values_are_exact() {
        assert_eq!(exp(0.0), 1.0);
        assert_eq!(exp(-0.0), 1.0);
        assert_eq!(exp(f64::NEG_INFINITY), 0.0);
        assert_eq!(exp(f64::INFINITY), f64::INFINITY);
        assert!(exp(f64::NAN).is_nan());
        assert_eq!(exp(709.8), f64::INFINITY);
        assert_eq!(exp(2000.0), f64::INFINITY);
        assert_eq!(exp(-746.0), 0.0);
        assert_eq!(exp(-1e10), 0.0);
        assert_eq!(exp(1e-300), 1.0);
        // e^1 to the last bit (the nearest f64 is std's E).
        assert_eq!(exp(1.0), std::f64::consts::E);
    }

    #[test]
    #[cfg(not(target_arch = "wasm32"))]
    fn the_table_holds_2_to_the_k_over_128_correctly_rounded() {
        for k in 0..128u64 {
            let h = f64::from_bits(super::TABLE[2 * k as usize + 1] + (k << 45));
            assert_eq!(h, pxfm::f_exp2(k as f64 / 128.0), "H_{k}");
            // The tail is below half an ulp of H, relative.
            let t = f64::from_bits(super::TABLE[2 * k as usize]);
            assert!(t.abs() <= f64::EPSILON / 2.0, "T_{k} = {t:e}");
        }
    }

    #[test]
    fn exp_in_range_is_exp_on_its_range() {
        // Every binade of the range, both signs, 2^−54 and below included, and the ends.
        let mut xs = vec![
            0.0,
            -0.0,
            708.0,
            691.0,
            512.0,
            -512.0,
            511.999_999_999_999_9,
        ];
        for e in -80..10 {
            for m in 0..2000 {
                let x = (1.0 + m as f64 / 2000.0 + 1e-7 * e as f64) * 2f64.powi(e);
                if x <= 708.0 {
                    xs.push(x);
                }
                if x <= 512.0 {
                    xs.push(-x);
                }
            }
        }
        for x in xs {
            assert_eq!(
                super::exp_in_range(x).to_bits(),
                exp(x).to_bits(),
                "x = {x:e}"
            );
        }
    }

    #[test]
    fn the_table_rebuilds_powers_of_two() {
        // k·ln2/128 for k = 128·j is j·ln2, whose exponential is 2^j up to the rounding of
        // j·ln2: within an ulp or two of the power of two, across the whole normal range.
        for j in -1020..=1023 {
            let x = j as f64 * std::f64::consts::LN_2;
            let y = exp(x);
            let p = 2f64.powi(j);
            assert!(
                (y / p - 1.0).abs() < 1e-15 * j.abs().max(1) as f64,
                "exp({x}) = {y}, 2^{j} = {p}"
            );
        }
    }
}
