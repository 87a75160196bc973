//! What the SEPA robot looks like, and how close it comes to a singular configuration (SPEC §9).
//!
//! **The geometry is inferred from eq. 9**, not taken from the robot's own description (the
//! paper's reference 16 is not available): it is the planar linkage that reproduces eq. 9's M
//! from the paper's data (uniform 1 kg rods of length 2L = ℓ = 1 m: M11 = M22 = 1/3 + 1 + 1/3 =
//! 1.667 against 1.66, coupling 1.0 against 0.996). It is used to **draw** the robot and to
//! measure closeness to singular configurations; the dynamics stay eqs. 9–11 ([`crate::robot`]).
//!
//! Positions in metres in the horizontal plane, x to the right and y up, angles in rad measured
//! anticlockwise from x:
//! - base: joints A and B coaxial at the origin;
//! - `parallel`, `redundant`: the rhombus A–C–P–D with C = ℓ(cos q1, sin q1) (link AC),
//!   D = ℓ(cos q2, sin q2) (link BD) and P = C + D (CP ∥ BD, DP ∥ AC);
//! - `serial`: AC and BD clamped together at q1 and CP and DP together at q2, a two-link arm:
//!   D = C = ℓ(cos q1, sin q1) and P = C + ℓ(cos q2, sin q2).
//!
//! So the end effector P(q) = ℓ(cos q1 + cos q2, sin q1 + sin q2) is the same function of q in
//! every mode; the modes differ in what is drawn (D, and which motors act:
//! [`crate::robot::Mode::active_motors`]).
//!
//! # Singularity
//! J = ∂P/∂q has det J = ℓ² sin(q2 − q1), the cross product C × D of the two links (computed so,
//! from the links' cosines and sines). The measure is s = |det J| / ℓ² = |sin(q2 − q1)|: s = 0
//! when the rhombus is flat — d = q2 − q1 ≡ 0 (stretched, |P| = 2 m) or d ≡ π (folded, P at the
//! base) mod 2π; in `serial` that is the arm's stretched/folded boundary. Along a run,
//! [`Singularity`] gives s_min, its first time, the sign changes of sin d on the grid
//! (`crossings`) and the number the straight path from q0 to the target needs (`pathCrossings`,
//! the multiples of π strictly between d0 and d_target). `crossings > pathCrossings` means the
//! response itself (overshoot) carried the linkage through a flat configuration the move did not
//! need.
//!
//! # Inverse kinematics
//! [`inverse_kinematics`] inverts P(q) for the page's drag: C and D are the two solutions of
//! |C| = |D| = ℓ, C + D = P (in `serial`, C is the elbow and P − C the second link, the same
//! equations). The elbow side — the sign of sin(q2 − q1) — is kept from the current q, and each
//! angle is the representative nearest the current one (no 2π jumps while dragging).

use crate::robot::Mode;
use serde::Serialize;
use std::f64::consts::{PI, TAU};
use thiserror::Error;

mod geometry;
pub use geometry::Geometry;

/// Link length ℓ = 2L of every link with the default parameters (m); `robot.link` scales the
/// linkage (SPEC §17).
pub use crate::robot::LINK;

/// How far inside the outer boundary |P| = 2ℓ an out-of-reach point is put (m): the exactly
/// stretched pose has no elbow side, so a drag beyond reach and back would lose it.
pub const REACH_MARGIN: f64 = 1e-9;

/// A point of the plane (m).
pub type Point = [f64; 2];

/// The joint positions of one configuration (m).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Pose {
    /// Joint A (base, motor A): the origin.
    #[serde(rename = "A")]
    pub a: Point,
    /// Joint B (base, motor B), coaxial with A: the origin.
    #[serde(rename = "B")]
    pub b: Point,
    /// Joint C, the far end of link AC (motor C).
    #[serde(rename = "C")]
    pub c: Point,
    /// Joint D, the far end of link BD (= C in `serial`).
    #[serde(rename = "D")]
    pub d: Point,
    /// The end effector P.
    #[serde(rename = "P")]
    pub p: Point,
}

/// Largest |angle| (rad) that [`sincos`] reduces itself; beyond it `libm::sincos` does.
const REDUCED_MAX: f64 = 1e5;

/// (sin x, cos x) for the joint angles: fdlibm's kernels (`k_sin`, `k_cos`, as in `libm`) after
/// a Cody–Waite reduction by π/2 in three parts, without `libm::sincos`'s case analysis, so that
/// [`along`]'s loop has no branch (whether the compiler vectorises it was not checked). Within
/// 1 ulp of `libm::sincos` for |x| ≤ 10⁵ rad (checked in the tests); beyond that, and for NaN
/// or ±∞, it is `libm::sincos`. Plain f64 arithmetic without fused multiply-adds: the same bits
/// natively and in wasm.
#[inline]
fn sincos(x: f64) -> (f64, f64) {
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
fn sincos_reduced(x: f64) -> (f64, f64) {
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

/// The joint positions of `mode` at q (SPEC §9).
///
/// ```
/// use sepa::{linkage, robot::Mode};
/// let pose = linkage::pose(Mode::Parallel, [0.0, std::f64::consts::FRAC_PI_2]);
/// assert_eq!(pose.c, [1.0, 0.0]);
/// assert!((pose.p[0] - 1.0).abs() < 1e-15 && (pose.p[1] - 1.0).abs() < 1e-15);
/// ```
pub fn pose(mode: Mode, q: [f64; 2]) -> Pose {
    Geometry::of_mode(mode).pose(q)
}

/// [`pose`] of the SEPA in `mode` with links of length `link` (m).
fn sepa_pose(mode: Mode, link: f64, q: [f64; 2]) -> Pose {
    let (s1, c1) = sincos(q[0]);
    let (s2, c2) = sincos(q[1]);
    let c = [link * c1, link * s1];
    let second = [link * c2, link * s2];
    let p = [c[0] + second[0], c[1] + second[1]];
    let d = match mode {
        Mode::Parallel | Mode::Redundant | Mode::Arm => second,
        Mode::Serial => c,
    };
    Pose {
        a: [0.0; 2],
        b: [0.0; 2],
        c,
        d,
        p,
    }
}

/// The end effector P(q) = ℓ(cos q1 + cos q2, sin q1 + sin q2) (m), the same in every SEPA mode
/// (default ℓ; [`Geometry::end_effector`] for another robot).
pub fn end_effector(q: [f64; 2]) -> Point {
    pose(Mode::Parallel, q).p
}

/// sin(q2 − q1) as the cross product C × D / ℓ² of the unit link directions: det J / ℓ².
#[inline]
fn signed_measure(sc1: (f64, f64), sc2: (f64, f64)) -> f64 {
    let ((s1, c1), (s2, c2)) = (sc1, sc2);
    c1 * s2 - s1 * c2
}

/// det J / ℓ² = sin(q2 − q1), J = ∂P/∂q, signed (positive when D is anticlockwise of C): the
/// SEPA's ([`Geometry::det_j`] for the arm's sin q2).
pub fn det_j(q: [f64; 2]) -> f64 {
    signed_measure(sincos(q[0]), sincos(q[1]))
}

/// The singularity measure s = |sin(q2 − q1)| = |det J| / ℓ² (0 at a flat rhombus, 1 when the
/// links are perpendicular).
pub fn measure(q: [f64; 2]) -> f64 {
    det_j(q).abs()
}

/// A value with the sign of [`det_j`]`(q)` (and exactly `det_j(q)` where that sign is in any
/// doubt), for counting [`Crossings`] without the two `sincos`: where d = q2 − q1 lies more than
/// 10⁻⁹·π from every multiple of π, the sign of sin d is that of its half period's parity (the
/// rounding of d and of det J is below 10⁻¹² there for |q| ≤ 10³ rad), and ±1 is returned;
/// otherwise, and for larger or non-finite angles, `det_j(q)` itself. So a count over these
/// values equals the count over `det_j`, which the sweep's cells rely on.
#[inline]
pub fn det_j_sign(q: [f64; 2]) -> f64 {
    sign_of_sin(q, q[1] - q[0], det_j)
}

/// A value with the sign of sin `d` (d = q2 − q1, or the arm's q2), ±1 where d lies more than
/// 10⁻⁹·π from every multiple of π, else `det(q)` itself (see [`det_j_sign`]).
#[inline]
fn sign_of_sin(q: [f64; 2], d: f64, det: impl Fn([f64; 2]) -> f64) -> f64 {
    const TO_INT: f64 = 1.5 / f64::EPSILON;
    let h = d * std::f64::consts::FRAC_1_PI;
    let k = (h + TO_INT) - TO_INT;
    let frac = h - k;
    if q[0].abs() <= 1e3 && q[1].abs() <= 1e3 && frac.abs() > 1e-9 {
        // d in (kπ, (k + 1)π) if frac > 0, else in ((k − 1)π, kπ); sin > 0 on even half periods.
        let half = if frac > 0.0 { k as i64 } else { k as i64 - 1 };
        if half & 1 == 0 {
            1.0
        } else {
            -1.0
        }
    } else {
        det(q)
    }
}

/// The sign changes of sin(q2 − q1) along the samples (q1[j], q2[j]): a sample where it is
/// exactly 0 is skipped, so touching a flat configuration and leaving on the same side is not a
/// crossing.
pub fn crossings(q1: &[f64], q2: &[f64]) -> usize {
    let mut tracker = Crossings::default();
    for (&a, &b) in q1.iter().zip(q2) {
        tracker.push(det_j([a, b]));
    }
    tracker.count
}

/// Counts sign changes of a series pushed one value at a time (zeros skipped).
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Crossings {
    last: f64,
    /// Sign changes so far.
    pub count: usize,
}

impl Crossings {
    /// Takes the next value.
    #[inline]
    pub fn push(&mut self, v: f64) {
        if v != 0.0 {
            if self.last * v < 0.0 {
                self.count += 1;
            }
            self.last = v;
        }
    }
}

/// The half period of sin holding d: the integer k with kπ < d < (k + 1)π for the true π
/// (decided by the sign of sin d where d/π rounds to a whole number: the float `PI` lies below
/// π, so d = −`PI` is just above −π).
fn half_period(d: f64) -> f64 {
    let k = (d / PI).floor();
    let positive = libm::sin(d) > 0.0;
    let even = k.rem_euclid(2.0) == 0.0;
    if positive == even {
        k
    } else if d - k * PI < 0.5 * PI {
        k - 1.0
    } else {
        k + 1.0
    }
}

/// The flat configurations the straight path from d0 to `d_target` must pass: the multiples of
/// π strictly between them (for the true π; an end exactly at 0 is not counted).
///
/// ```
/// use sepa::linkage::path_crossings;
/// use std::f64::consts::PI;
/// assert_eq!(path_crossings(PI / 2.0, PI / 2.0 - 2.0), 1); // through d = 0
/// assert_eq!(path_crossings(0.0, 3.0), 0);
/// assert_eq!(path_crossings(-1.0, 7.0), 3); // 0, π, 2π
/// ```
pub fn path_crossings(d0: f64, d_target: f64) -> usize {
    if !(d0.is_finite() && d_target.is_finite()) || d0 == d_target {
        return 0;
    }
    let (lo, hi) = if d0 < d_target {
        (d0, d_target)
    } else {
        (d_target, d0)
    };
    // An end exactly at 0 sits on the boundary of the half periods either side of it: it is
    // taken on the side of the other end.
    let k_lo = if lo == 0.0 { 0.0 } else { half_period(lo) };
    let k_hi = if hi == 0.0 { -1.0 } else { half_period(hi) };
    (k_hi - k_lo).max(0.0) as usize
}

/// How close one run came to a flat rhombus (result field `singularity`, SPEC §9).
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Singularity {
    /// s_min: the least s = |sin(q2 − q1)| on the output grid.
    pub min: f64,
    /// The first sample time at which s is least (s).
    pub t_min: f64,
    /// Sign changes of sin(q2 − q1) along the grid.
    pub crossings: usize,
    /// The multiples of π strictly between d0 and d_target ([`path_crossings`]).
    pub path_crossings: usize,
}

impl Singularity {
    /// Crossings the move did not need: `crossings − pathCrossings` (negative when the run has
    /// not yet made a crossing its path needs by the end of the grid).
    pub fn extra(&self) -> i64 {
        self.crossings as i64 - self.path_crossings as i64
    }
}

/// Follows s and the sign of sin d sample by sample (the sweep's lean path and
/// [`Singularity::of`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tracker {
    min: f64,
    t_min: f64,
    crossings: Crossings,
}

impl Default for Tracker {
    fn default() -> Self {
        Tracker {
            min: f64::INFINITY,
            t_min: f64::NAN,
            crossings: Crossings::default(),
        }
    }
}

impl Tracker {
    /// Takes det J / ℓ² = sin(q2 − q1) at time t.
    #[inline]
    pub fn push(&mut self, t: f64, det: f64) {
        let s = det.abs();
        if s < self.min {
            self.min = s;
            self.t_min = t;
        }
        self.crossings.push(det);
    }

    /// The summary, with the path's crossings from d0 = q0₂ − q0₁ to the target's d.
    pub fn finish(&self, q0: [f64; 2], target: [f64; 2]) -> Singularity {
        self.finish_between(q0[1] - q0[0], target[1] - target[0])
    }

    /// The summary, with the path's crossings from the shape angle `d0` to `d_target` (rad).
    pub fn finish_between(&self, d0: f64, d_target: f64) -> Singularity {
        Singularity {
            min: self.min,
            t_min: self.t_min,
            crossings: self.crossings.count,
            path_crossings: path_crossings(d0, d_target),
        }
    }
}

impl Singularity {
    /// The summary of the samples (t[j], q1[j], q2[j]) of a run from q0 to `target`.
    pub fn of(t: &[f64], q: [&[f64]; 2], q0: [f64; 2], target: [f64; 2]) -> Self {
        let mut tracker = Tracker::default();
        for ((&t, &a), &b) in t.iter().zip(q[0]).zip(q[1]) {
            tracker.push(t, det_j([a, b]));
        }
        tracker.finish(q0, target)
    }
}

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
fn along_with(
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

/// Why a pose or an inverse kinematics was not computed.
#[derive(Debug, Clone, PartialEq, Error)]
pub enum LinkageError {
    /// An input coordinate is NaN or infinite.
    #[error("{field} must be a finite number, got {value}")]
    NotFinite {
        /// The argument and index (`p[0]`, `qNear[1]`).
        field: String,
        /// The value.
        value: f64,
    },
}

/// What [`inverse_kinematics`] found.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
#[serde(rename_all = "camelCase")]
pub struct Inverse {
    /// The joint angles (rad), each the representative nearest the given q.
    pub q: [f64; 2],
    /// The end effector they give, P(q): the asked point, or where it was clamped to (m).
    pub p: Point,
    /// Whether the asked point was out of reach and clamped onto |P| = 2ℓ − [`REACH_MARGIN`].
    pub clamped: bool,
}

/// The angle θ + 2πk nearest `near`.
fn nearest(theta: f64, near: f64) -> f64 {
    theta + TAU * ((near - theta) / TAU).round()
}

/// Of an inverse kinematics' two solutions `branch(1.0)` and `branch(-1.0)`, the one on the side
/// `side` (the sign of det J at `q_near`) is kept; at a flat `q_near` (side 0), the one nearer it.
fn pick_branch(side: f64, q_near: [f64; 2], branch: impl Fn(f64) -> [f64; 2]) -> [f64; 2] {
    if side > 0.0 {
        branch(1.0)
    } else if side < 0.0 {
        branch(-1.0)
    } else {
        let (a, b) = (branch(1.0), branch(-1.0));
        let dist = |q: [f64; 2]| (q[0] - q_near[0]).abs() + (q[1] - q_near[1]).abs();
        if dist(a) <= dist(b) {
            a
        } else {
            b
        }
    }
}

/// The joint angles that put the end effector at `p` (m), for the page's drag (SPEC §9, §14).
///
/// C and D solve |C| = |D| = ℓ, C + D = P: C, D = P/2 ± h·n with n the unit normal of P and
/// h = √(ℓ² − |P|²/4) (in `serial` the elbow C and the second link P − C: the same solutions,
/// since P(q) is the same function in every mode). Of the two, the one whose sin(q2 − q1) has
/// the sign of `q_near`'s is taken (the elbow side is kept); where `q_near` is itself flat
/// (sin = 0) the one nearer `q_near` is. Each angle is returned as the representative nearest
/// `q_near`'s.
///
/// Out of reach: a point with |P| > 2ℓ − [`REACH_MARGIN`] is clamped radially onto that circle
/// (`clamped` is then true), just inside the stretched boundary, so that the elbow side survives
/// a drag out of reach and back. The base point P = 0 (folded) is reachable with any C: q1
/// stays `q_near`'s and q2 = q1 ± π, the nearer.
///
/// # Errors
/// [`LinkageError::NotFinite`] for a NaN or infinite coordinate of `p` or `q_near`.
///
/// ```
/// use sepa::{linkage, robot::Mode};
/// let q = [0.3, 1.9];
/// let p = linkage::end_effector(q);
/// let back = linkage::inverse_kinematics(Mode::Parallel, p, [0.0, 1.5]).unwrap();
/// assert!((back.q[0] - q[0]).abs() < 1e-12 && (back.q[1] - q[1]).abs() < 1e-12);
/// ```
pub fn inverse_kinematics(mode: Mode, p: Point, q_near: [f64; 2]) -> Result<Inverse, LinkageError> {
    Geometry::of_mode(mode).inverse_kinematics(p, q_near)
}

/// Refuses a NaN or infinite coordinate of `p` or `q_near`.
fn check_finite(p: Point, q_near: [f64; 2]) -> Result<(), LinkageError> {
    for (name, v) in [("p", p), ("qNear", q_near)] {
        for (i, &x) in v.iter().enumerate() {
            if !x.is_finite() {
                return Err(LinkageError::NotFinite {
                    field: format!("{name}[{i}]"),
                    value: x,
                });
            }
        }
    }
    Ok(())
}

/// [`inverse_kinematics`] of the SEPA with links of length `link` (m); `p` and `q_near` finite.
fn sepa_inverse(link: f64, p: Point, q_near: [f64; 2]) -> Inverse {
    let end_effector = |q: [f64; 2]| sepa_pose(Mode::Parallel, link, q).p;
    let reach = 2.0 * link - REACH_MARGIN;
    let r = libm::hypot(p[0], p[1]);
    if r == 0.0 {
        let q1 = q_near[0];
        let up = nearest(q1 + PI, q_near[1]);
        let down = nearest(q1 - PI, q_near[1]);
        let q2 = if (up - q_near[1]).abs() <= (down - q_near[1]).abs() {
            up
        } else {
            down
        };
        return Inverse {
            q: [q1, q2],
            p: end_effector([q1, q2]),
            clamped: false,
        };
    }
    let clamped = r > reach;
    let (r, p) = if clamped {
        (reach, [p[0] * reach / r, p[1] * reach / r])
    } else {
        (r, p)
    };
    let h = (link * link - 0.25 * r * r).max(0.0).sqrt();
    let n = [-p[1] / r, p[0] / r];
    let mid = [0.5 * p[0], 0.5 * p[1]];
    // D anticlockwise of C (sin d > 0): C = P/2 − h n, D = P/2 + h n.
    let branch = |side: f64| {
        let c = [mid[0] - side * h * n[0], mid[1] - side * h * n[1]];
        let d = [mid[0] + side * h * n[0], mid[1] + side * h * n[1]];
        [
            nearest(libm::atan2(c[1], c[0]), q_near[0]),
            nearest(libm::atan2(d[1], d[0]), q_near[1]),
        ]
    };
    let q = pick_branch(det_j(q_near), q_near, branch);
    Inverse {
        q,
        p: end_effector(q),
        clamped,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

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

    #[test]
    fn det_j_sign_has_the_sign_of_det_j() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        for i in 0..200_000 {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
            let q1 = 20.0 * u - 10.0;
            // Near multiples of π too, where the fallback decides.
            let d = match i % 3 {
                0 => f64::from(i % 41 - 20) * PI + (u - 0.5) * 1e-8,
                _ => 40.0 * u - 20.0,
            };
            let q = [q1, q1 + d];
            let (a, b) = (det_j_sign(q), det_j(q));
            assert!(a.signum() == b.signum() || a == b, "{q:?}: {a} vs {b}");
        }
        assert_eq!(det_j_sign([0.0, 0.0]), 0.0);
        assert_eq!(det_j_sign([0.0, 2e3]), det_j([0.0, 2e3]));
    }

    #[test]
    fn half_periods_follow_the_true_pi() {
        assert_eq!(half_period(0.5), 0.0);
        assert_eq!(half_period(-0.5), -1.0);
        assert_eq!(half_period(PI), 0.0, "PI is below π");
        assert_eq!(half_period(-PI), -1.0, "−PI is above −π");
        assert_eq!(half_period(3.0 * PI + 0.1), 3.0);
    }
}
