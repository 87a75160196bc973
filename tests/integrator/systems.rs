//! The systems the tests integrate (with their closed forms), a system that records its
//! evaluation times, and `samples`, which runs one on a grid.

use sepa::integrator::{integrate, Options, Stats, System};
use std::cell::RefCell;

/// ẋ = −a·x: x(t) = x0·e^{−at}.
pub struct Decay {
    pub a: f64,
}
impl System<1> for Decay {
    fn derivative(&self, _t: f64, x: &[f64; 1], dx: &mut [f64; 1]) {
        dx[0] = -self.a * x[0];
    }
}

/// ẍ + 2ζω ẋ + ω² x = 0 as a first-order system (x, ẋ).
pub struct Oscillator {
    pub zeta: f64,
    pub omega: f64,
}
impl System<2> for Oscillator {
    fn derivative(&self, _t: f64, x: &[f64; 2], dx: &mut [f64; 2]) {
        dx[0] = x[1];
        dx[1] = -2.0 * self.zeta * self.omega * x[1] - self.omega * self.omega * x[0];
    }
}

impl Oscillator {
    /// The closed form from x(0) = 1, ẋ(0) = 0 (underdamped, ζ < 1):
    /// x = e^{−ζωt}(cos ω_d t + ζω/ω_d sin ω_d t), ẋ = −(ω²/ω_d) e^{−ζωt} sin ω_d t.
    pub fn exact(&self, t: f64) -> [f64; 2] {
        let (z, w) = (self.zeta, self.omega);
        let wd = w * (1.0 - z * z).sqrt();
        let env = (-z * w * t).exp();
        [
            env * ((wd * t).cos() + z * w / wd * (wd * t).sin()),
            -w * w / wd * env * (wd * t).sin(),
        ]
    }
}

pub fn tight() -> Options {
    Options {
        rtol: 1e-12,
        atol: 1e-14,
        ..Options::default()
    }
}

pub fn uniform(t_end: f64, n: usize) -> Vec<f64> {
    (0..n).map(|j| j as f64 * t_end / (n - 1) as f64).collect()
}

/// Runs `system` on `grid` and returns every sample and the stats.
pub fn samples<const N: usize, S: System<N>>(
    system: &S,
    x0: [f64; N],
    grid: &[f64],
    options: &Options,
) -> (Vec<[f64; N]>, Stats) {
    let mut out = Vec::with_capacity(grid.len());
    let stats = integrate(system, x0, grid, options, |i, t, x| {
        assert_eq!(i, out.len(), "samples arrive once, in order");
        assert_eq!(t, grid[i], "sample {i} at its grid time");
        out.push(*x);
    })
    .expect("integration succeeds");
    assert_eq!(out.len(), grid.len());
    (out, stats)
}

/// ẋ = f(t): a quadrature. The robot's closed loop is autonomous, so the stage times c_i·h of the
/// tableau matter only for a time-dependent f; this is that case.
pub struct Quadrature<F: Fn(f64) -> f64>(pub F);
impl<F: Fn(f64) -> f64> System<1> for Quadrature<F> {
    fn derivative(&self, t: f64, _x: &[f64; 1], dx: &mut [f64; 1]) {
        dx[0] = (self.0)(t);
    }
}

/// A system that records the time of every evaluation: it counts them independently of the
/// integrator's counter, and the step sizes the integrator chose can be read back from outside.
pub struct Recorded<S> {
    pub inner: S,
    pub times: RefCell<Vec<f64>>,
}
impl<S> Recorded<S> {
    pub fn new(inner: S) -> Self {
        Recorded {
            inner,
            times: RefCell::new(Vec::new()),
        }
    }
    pub fn calls(&self) -> u64 {
        self.times.borrow().len() as u64
    }
}
impl<const N: usize, S: System<N>> System<N> for Recorded<S> {
    fn derivative(&self, t: f64, x: &[f64; N], dx: &mut [f64; N]) {
        self.times.borrow_mut().push(t);
        self.inner.derivative(t, x, dx);
    }
}

/// ẋ = 1 until x = 1.5, then NaN: forces rejections of non-finite stages.
pub struct Wall;
impl System<1> for Wall {
    fn derivative(&self, _t: f64, x: &[f64; 1], dx: &mut [f64; 1]) {
        dx[0] = if x[0] > 1.5 { f64::NAN } else { 1.0 };
    }
}
