//! The first step of a segment: Hairer's HINIT, with its norms taken in the log domain.

use super::{Options, Stats};
use crate::exp::exp;

/// Hairer's starting step (DOPRI5's HINIT): an explicit Euler step probes the second derivative.
///
/// The norms are taken in the log domain ([`log_norm`]): in a velocity kick f can be ~1e300
/// while the weights are ~1e-9, and plain sums of squares would overflow to ∞, giving h = 0 and
/// a "step size underflow at t = 0" for a perfectly integrable start.
pub(super) fn initial_step<const N: usize, R>(
    rhs: &R,
    t: f64,
    x: &[f64; N],
    f0: &[f64; N],
    h_max: f64,
    options: &Options,
    stats: &mut Stats,
) -> f64
where
    R: Fn(f64, &[f64; N], &mut [f64; N], &mut Stats),
{
    let mut sk = [0.0; N];
    for i in 0..N {
        sk[i] = options.atol + options.rtol * x[i].abs();
    }
    // ln ‖f0‖ and ln ‖x‖ in the weighted 2-norm; HINIT's test `Σ(·)² ≤ 1e-10` is `‖·‖ ≤ 1e-5`.
    let (ln_dnf, ln_dny) = (log_norm(f0, &sk), log_norm(x, &sk));
    let tiny = libm::log(1e-5);
    let mut h = if ln_dnf <= tiny || ln_dny <= tiny {
        1e-6
    } else {
        0.01 * exp(ln_dny - ln_dnf)
    };
    h = h.min(h_max);
    if h <= 0.0 {
        // ‖x‖/‖f0‖ below the f64 range: the smallest normal step; the underflow test decides.
        h = f64::MIN_POSITIVE;
    }
    let mut x1 = [0.0; N];
    for i in 0..N {
        x1[i] = x[i] + h * f0[i];
    }
    let mut f1 = [0.0; N];
    rhs(t + h, &x1, &mut f1, stats);
    let mut df = [0.0; N];
    for i in 0..N {
        df[i] = f1[i] - f0[i];
    }
    // ln der2 = ln(‖f1 − f0‖ / h); der12 = max(der2, ‖f0‖).
    let ln_der2 = log_norm(&df, &sk) - libm::log(h);
    let ln_der12 = ln_der2.max(ln_dnf);
    let h1 = if ln_der2.is_nan() || ln_der2 == f64::INFINITY {
        // The probe left the finite range: start tiny and let rejection find the scale.
        h * 1e-3
    } else if ln_der12 <= libm::log(1e-15) {
        (h * 1e-3).max(1e-6)
    } else {
        exp(0.2 * (libm::log(0.01) - ln_der12))
    };
    let h = (100.0 * h).min(h1).min(h_max);
    if h >= f64::MIN_POSITIVE {
        h
    } else {
        f64::MIN_POSITIVE
    }
}

/// ln sqrt(Σ (v_i / w_i)²) without overflow or underflow (−∞ for v = 0; ∞ or NaN if v is not
/// finite).
fn log_norm<const N: usize>(v: &[f64; N], w: &[f64; N]) -> f64 {
    let mut logs = [f64::NEG_INFINITY; N];
    for i in 0..N {
        logs[i] = libm::log(v[i].abs()) - libm::log(w[i]);
    }
    if logs.iter().any(|l| l.is_nan()) {
        return f64::NAN;
    }
    let top = logs.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    if !top.is_finite() {
        return top;
    }
    let sum: f64 = logs.iter().map(|l| exp(2.0 * (l - top))).sum();
    top + 0.5 * libm::log(sum)
}
