//! The end-effector path and the singularity summary of a run in one branch-free pass.

use super::sincos::{sincos_reduced, REDUCED_MAX};
use super::*;

/// P = C + D and det J / ℓ² = C × D at (q1, q2) = (a, b), with the sines and cosines of `sc`.
#[inline(always)]
fn point(link: f64, a: f64, b: f64, sc: impl Fn(f64) -> (f64, f64)) -> (f64, f64, f64) {
    let (s1, c1) = sc(a);
    let (s2, c2) = sc(b);
    (
        link * c1 + link * c2,
        link * s1 + link * s2,
        signed_measure((s1, c1), (s2, c2)),
    )
}

/// The arm's tip P = l1·(cos q1, sin q1) + l2·(cos(q1 + q2), sin(q1 + q2)) and sin q2 as the
/// cross product of the links' directions, at (q1, q2) = (a, b).
#[inline(always)]
fn arm_point(l: [f64; 2], a: f64, b: f64, sc: impl Fn(f64) -> (f64, f64)) -> (f64, f64, f64) {
    let (s1, c1) = sc(a);
    let (s12, c12) = sc(a + b);
    (
        l[0] * c1 + l[1] * c12,
        l[0] * s1 + l[1] * s12,
        signed_measure((s1, c1), (s12, c12)),
    )
}

/// The end-effector path and the singularity summary of a run: one branch-free
/// pass computes P and det J / ℓ² = C × D from two [`sincos`] per sample, a second, scalar one
/// takes s_min, its time and the sign changes from det J. Every value equals what [`pose`],
/// [`det_j`] and [`Singularity::of`] give for the same samples.
pub fn along(
    t: &[f64],
    q: [&[f64]; 2],
    q0: [f64; 2],
    target: [f64; 2],
) -> ([Vec<f64>; 2], Singularity) {
    Geometry::of_mode(Mode::Parallel).along(t, q, q0, target)
}

/// [`along`] for `geometry`: the SEPA's P and sin(q2 − q1), or the arm's tip and sin q2.
pub(super) fn along_with(
    geometry: &Geometry,
    t: &[f64],
    q: [&[f64]; 2],
    q0: [f64; 2],
    target: [f64; 2],
) -> ([Vec<f64>; 2], Singularity) {
    let n = t.len().min(q[0].len()).min(q[1].len());
    let (q1, q2) = (&q[0][..n], &q[1][..n]);
    let (mut x, mut y, mut det) = (vec![0.0; n], vec![0.0; n], vec![0.0; n]);
    let at = |a: f64, b: f64, sc: fn(f64) -> (f64, f64)| match *geometry {
        Geometry::Sepa { link, .. } => point(link, a, b, sc),
        Geometry::Arm { lengths } => arm_point(lengths, a, b, sc),
    };
    match *geometry {
        Geometry::Sepa { link, .. } => {
            for ((((x, y), det), &a), &b) in x.iter_mut().zip(&mut y).zip(&mut det).zip(q1).zip(q2)
            {
                (*x, *y, *det) = point(link, a, b, sincos_reduced);
            }
        }
        Geometry::Arm { lengths } => {
            for ((((x, y), det), &a), &b) in x.iter_mut().zip(&mut y).zip(&mut det).zip(q1).zip(q2)
            {
                (*x, *y, *det) = arm_point(lengths, a, b, sincos_reduced);
            }
        }
    }
    // The rare angle beyond the reduction's range (or not finite): libm's, as `sincos` does.
    // The angles reduced are q1 and q2 for the SEPA, q1 and q1 + q2 for the arm.
    let far = |v: f64| v.is_nan() || v.abs() > REDUCED_MAX;
    let second = |a: f64, b: f64| match geometry {
        Geometry::Sepa { .. } => b,
        Geometry::Arm { .. } => a + b,
    };
    if q1
        .iter()
        .zip(q2)
        .any(|(&a, &b)| far(a) || far(second(a, b)))
    {
        for j in 0..n {
            if far(q1[j]) || far(second(q1[j], q2[j])) {
                (x[j], y[j], det[j]) = at(q1[j], q2[j], sincos);
            }
        }
    }
    let mut tracker = Tracker::default();
    for (&t, &d) in t.iter().zip(&det) {
        tracker.push(t, d);
    }
    let singularity = tracker.finish_between(geometry.shape(q0), geometry.shape(target));
    ([x, y], singularity)
}
