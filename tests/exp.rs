//! `sepa::exp::exp` against a correctly rounded exponential (pxfm's port of CORE-MATH): at most one
//! ulp apart anywhere, and apart at all only for the rare arguments whose e^x lies within ~0.011
//! ulp of a rounding boundary (the published worst case without FMA is 0.511 ulp): about 0.1 % of
//! arguments. A wrong table shows in that rate: one zeroed tail of the 128 reads ~0.4 %, all of
//! them ~26 %, a dropped low part of ln2/128 ~100 %, a missing subnormal rounding step ~0.8 %
//! of subnormal results (each measured on a bit-exact port of this code); the limit is 0.2 %.
#![cfg(not(target_arch = "wasm32"))]

use proptest::prelude::*;
use sepa::exp::exp;

/// Distance in ulps between two finite f64s of the same sign (0 and subnormals included).
fn ulps(a: f64, b: f64) -> u64 {
    assert_eq!(a.is_sign_negative(), b.is_sign_negative(), "{a} vs {b}");
    a.to_bits().abs_diff(b.to_bits())
}

/// Checks `count` arguments spread over [lo, hi] (a low-discrepancy sequence, so every part of
/// the interval and every table entry is visited) and returns the fraction that differ from the
/// correctly rounded result.
fn mismatch_rate(lo: f64, hi: f64, count: u32) -> f64 {
    let golden = 0.618_033_988_749_894_8;
    let mut differ = 0u32;
    for i in 0..count {
        let x = lo + (hi - lo) * ((f64::from(i) * golden).fract());
        let (got, want) = (exp(x), pxfm::f_exp(x));
        assert!(
            ulps(got, want) <= 1,
            "exp({x:e}) = {got:e}, correctly rounded {want:e}"
        );
        differ += u32::from(got != want);
    }
    f64::from(differ) / f64::from(count)
}

#[test]
fn within_one_ulp_and_almost_always_correctly_rounded() {
    // The range Ω uses most (the exponent −kψ of a transient) and the full normal range.
    for (lo, hi) in [
        (-40.0, 40.0),
        (-708.0, 709.7),
        (-1e-3, 1e-3),
        (-1e-12, 1e-12),
    ] {
        let rate = mismatch_rate(lo, hi, 400_000);
        eprintln!("[{lo}, {hi}]: {:.4} % not correctly rounded", 100.0 * rate);
        assert!(
            rate < 2e-3,
            "[{lo}, {hi}]: {:.3} % not correctly rounded",
            100.0 * rate
        );
    }
}

#[test]
fn subnormal_results_and_the_overflow_edge() {
    // e^x is subnormal for x below ~−708.4 and 0 below ~−745.13: the rescaled path.
    let rate = mismatch_rate(-745.2, -708.0, 200_000);
    assert!(rate < 2e-3, "{:.3} %", 100.0 * rate);
    // The largest finite result and the first infinite one.
    let edge = 709.782_712_893_383_9;
    assert_eq!(exp(edge), pxfm::f_exp(edge));
    assert!(exp(edge).is_finite());
    assert_eq!(exp(709.782_712_893_384_1), f64::INFINITY);
    assert_eq!(
        exp(-745.133_219_101_941_1),
        pxfm::f_exp(-745.133_219_101_941_1)
    );
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(20_000))]

    #[test]
    fn any_argument(x in -800.0f64..800.0) {
        let (got, want) = (exp(x), pxfm::f_exp(x));
        if want.is_finite() {
            prop_assert!(ulps(got, want) <= 1, "exp({:e}) = {:e}, correctly rounded {:e}", x, got, want);
        } else {
            prop_assert_eq!(got, want);
        }
    }

    #[test]
    fn any_bit_pattern(bits in any::<u64>()) {
        let x = f64::from_bits(bits);
        let (got, want) = (exp(x), pxfm::f_exp(x));
        if want.is_nan() {
            prop_assert!(got.is_nan());
        } else if want.is_finite() {
            prop_assert!(ulps(got, want) <= 1, "exp({:e}) = {:e}, correctly rounded {:e}", x, got, want);
        } else {
            prop_assert_eq!(got, want);
        }
    }
}
