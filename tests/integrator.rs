//! The DOPRI5 integrator (`sepa::integrator`) against closed forms (autonomous and
//! time-dependent), its order of convergence, its starting step and step-size bounds (read back
//! from the evaluation times), its work counters, and its behaviour at the edges (step cap,
//! non-finite f, a start with a derivative near f64::MAX, grids not starting at 0, the shortest
//! interval).
// Native only: `wasm-pack test` builds every test target for wasm32.
#![cfg(not(target_arch = "wasm32"))]

use sepa::integrator::{integrate, IntegrationError, Options, Stats, System};
use std::cell::RefCell;

/// ẋ = −a·x: x(t) = x0·e^{−at}.
struct Decay {
    a: f64,
}
impl System<1> for Decay {
    fn derivative(&self, _t: f64, x: &[f64; 1], dx: &mut [f64; 1]) {
        dx[0] = -self.a * x[0];
    }
}

/// ẍ + 2ζω ẋ + ω² x = 0 as a first-order system (x, ẋ).
struct Oscillator {
    zeta: f64,
    omega: f64,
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
    fn exact(&self, t: f64) -> [f64; 2] {
        let (z, w) = (self.zeta, self.omega);
        let wd = w * (1.0 - z * z).sqrt();
        let env = (-z * w * t).exp();
        [
            env * ((wd * t).cos() + z * w / wd * (wd * t).sin()),
            -w * w / wd * env * (wd * t).sin(),
        ]
    }
}

fn tight() -> Options {
    Options {
        rtol: 1e-12,
        atol: 1e-14,
        ..Options::default()
    }
}

fn uniform(t_end: f64, n: usize) -> Vec<f64> {
    (0..n).map(|j| j as f64 * t_end / (n - 1) as f64).collect()
}

/// Runs `system` on `grid` and returns every sample and the stats.
fn samples<const N: usize, S: System<N>>(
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

#[test]
fn exponential_decay_matches_its_closed_form_at_and_between_steps() {
    let sys = Decay { a: 1.3 };
    // 2001 samples over 5 s: far more output points than steps, so most of them come from the
    // continuous extension, not from step end points.
    let grid = uniform(5.0, 2001);
    let (xs, stats) = samples(&sys, [2.0], &grid, &tight());
    assert!(
        (stats.accepted_steps as usize) < grid.len() / 4,
        "the grid must be denser than the steps to test dense output: {stats:?}"
    );
    let mut worst = 0.0_f64;
    for (x, &t) in xs.iter().zip(&grid) {
        let exact = 2.0 * (-1.3 * t).exp();
        worst = worst.max((x[0] - exact).abs());
    }
    println!(
        "decay: max |error| = {worst:.2e} over {} steps",
        stats.accepted_steps
    );
    assert!(worst <= 1e-9, "max error {worst:e}");
}

#[test]
fn damped_oscillator_matches_its_closed_form_at_and_between_steps() {
    let sys = Oscillator {
        zeta: 0.1,
        omega: 2.0,
    };
    let grid = uniform(10.0, 10_001);
    let (xs, stats) = samples(&sys, [1.0, 0.0], &grid, &tight());
    assert!(
        (stats.accepted_steps as usize) < grid.len() / 4,
        "{stats:?}"
    );
    let mut worst = [0.0_f64; 2];
    for (x, &t) in xs.iter().zip(&grid) {
        let exact = sys.exact(t);
        for i in 0..2 {
            worst[i] = worst[i].max((x[i] - exact[i]).abs());
        }
    }
    println!(
        "oscillator: max |error| x {:.2e}, xdot {:.2e} over {} steps",
        worst[0], worst[1], stats.accepted_steps
    );
    assert!(worst[0] <= 1e-9 && worst[1] <= 1e-9, "{worst:?}");
}

/// ẋ = f(t): a quadrature. The robot's closed loop is autonomous, so the stage times c_i·h of the
/// tableau matter only for a time-dependent f; this is that case.
struct Quadrature<F: Fn(f64) -> f64>(F);
impl<F: Fn(f64) -> f64> System<1> for Quadrature<F> {
    fn derivative(&self, t: f64, _x: &[f64; 1], dx: &mut [f64; 1]) {
        dx[0] = (self.0)(t);
    }
}

/// ẋ = −t·x: x = x0·e^{−t²/2}, time-dependent and state-dependent at once.
struct Chirp;
impl System<1> for Chirp {
    fn derivative(&self, t: f64, x: &[f64; 1], dx: &mut [f64; 1]) {
        dx[0] = -t * x[0];
    }
}

/// The stage times: on ẋ = f(t) a step of Dormand–Prince 5(4) is a quadrature rule with nodes
/// c = (0, 1/5, 3/10, 4/5, 8/9, 1). Its 5th-order weights integrate polynomials of degree ≤ 4
/// exactly, the embedded 4th-order ones degree ≤ 3, and the 4th-order continuous extension
/// reproduces a quartic solution. So ẋ = 4t³ from x(0) = 0 gives x(t) = t⁴ up to round-off at
/// every sample, at step ends and inside steps alike, whatever the step sizes; and ẋ = 5t⁴ gives
/// x(t) = t⁵ at the step ends (the last sample is one). A wrong node breaks the exactness at
/// once; ẋ = −t·x checks the same nodes on a state-dependent f, against its closed form.
#[test]
fn time_dependent_right_hand_sides_use_the_stage_times() {
    let cubic = Quadrature(|t: f64| 4.0 * t.powi(3));
    let grid = [0.0, 0.3, 1.0, 1.7, 2.0];
    let (xs, stats) = samples(&cubic, [0.0], &grid, &Options::default());
    println!("4t³: {xs:?}, {stats:?}");
    for (x, &t) in xs.iter().zip(&grid) {
        let exact = t.powi(4);
        assert!(
            (x[0] - exact).abs() <= 1e-13 * exact.max(1.0),
            "x({t}) = {} against t⁴ = {exact}",
            x[0]
        );
    }
    let quartic = Quadrature(|t: f64| 5.0 * t.powi(4));
    let (xs, _) = samples(&quartic, [0.0], &[0.0, 2.0], &Options::default());
    assert!(
        (xs[1][0] - 32.0).abs() <= 1e-13 * 32.0,
        "x(2) = {} against 2⁵",
        xs[1][0]
    );

    let grid = uniform(4.0, 401);
    let (xs, stats) = samples(&Chirp, [1.5], &grid, &tight());
    let worst = xs
        .iter()
        .zip(&grid)
        .map(|(x, &t)| (x[0] - 1.5 * (-t * t / 2.0).exp()).abs())
        .fold(0.0_f64, f64::max);
    println!(
        "chirp: max |error| = {worst:.2e} over {} steps",
        stats.accepted_steps
    );
    assert!(worst <= 1e-9, "max error {worst:e}");
    // And at the work of a 5th-order method: tol^(−1/5) ≈ 250 steps per unit of scale at 1e-12
    // (it takes ~500). k2 has no weight in the solution or the error estimate, so a wrong c2 only
    // shows here: the later stages then carry an O(1) error that the controller fights with
    // ~10⁶ steps.
    assert!(stats.accepted_steps < 2_000, "{stats:?}");
}

/// The continuous extension on its own: one grid point strictly inside every step would be a
/// weak test if steps and grid were aligned, so use an irrational-ish grid spacing and compare
/// the interior points only with the closed form.
#[test]
fn dense_output_is_fourth_order_accurate_inside_steps() {
    let sys = Oscillator {
        zeta: 0.3,
        omega: 1.7,
    };
    let grid: Vec<f64> = (0..=4000).map(|j| j as f64 * 0.001_773_205).collect();
    let opts = Options {
        rtol: 1e-8,
        atol: 1e-10,
        ..Options::default()
    };
    let (xs, _) = samples(&sys, [1.0, 0.0], &grid, &opts);
    let worst = xs
        .iter()
        .zip(&grid)
        .map(|(x, &t)| (x[0] - sys.exact(t)[0]).abs())
        .fold(0.0, f64::max);
    // Global error at rtol 1e-8 is ~1e-8·|x|; the interpolant (order 4) must not add more than
    // that order of magnitude.
    assert!(worst <= 1e-7, "dense output error {worst:e}");
}

/// Order of convergence.
///
/// DOPRI5 controls the error of the embedded 4th-order solution, ‖C h⁵‖ ≈ tol, so h ∝ tol^{1/5}
/// and the number of steps N ∝ T/h ∝ tol^{−1/5}. It advances with the 5th-order solution, whose
/// local error is O(h⁶); summed over N steps the global error is O(N h⁶) = O(h⁵) ∝ tol. Hence
/// the two checks below: log(error) against log(tol) has slope ≈ 1 ("tolerance
/// proportionality"), and log(error) against log(N) has slope ≈ −5 (the method's order). Both are
/// asymptotic; the tolerances are chosen inside the regime where they hold (well above round-off,
/// small enough that the step-size controller is not limited by the interval length).
#[test]
fn global_error_falls_at_the_method_order() {
    let sys = Oscillator {
        zeta: 0.05,
        omega: 3.0,
    };
    let t_end = 10.0;
    let exact = sys.exact(t_end);
    let mut pts = Vec::new(); // (log10 tol, log10 steps, log10 error)
    for exp in [4, 5, 6, 7, 8, 9, 10] {
        let tol = 10f64.powi(-exp);
        let opts = Options {
            rtol: tol,
            atol: tol,
            ..Options::default()
        };
        let (xs, stats) = samples(&sys, [1.0, 0.0], &[0.0, t_end], &opts);
        let x = xs[1];
        let err = ((x[0] - exact[0]).powi(2) + (x[1] - exact[1]).powi(2)).sqrt();
        pts.push((
            tol.log10(),
            (stats.accepted_steps as f64).log10(),
            err.log10(),
        ));
    }
    let slope = |xs: &[(f64, f64)]| {
        let n = xs.len() as f64;
        let (mx, my) = (
            xs.iter().map(|p| p.0).sum::<f64>() / n,
            xs.iter().map(|p| p.1).sum::<f64>() / n,
        );
        let sxy: f64 = xs.iter().map(|p| (p.0 - mx) * (p.1 - my)).sum();
        let sxx: f64 = xs.iter().map(|p| (p.0 - mx).powi(2)).sum();
        sxy / sxx
    };
    let vs_tol = slope(&pts.iter().map(|p| (p.0, p.2)).collect::<Vec<_>>());
    let vs_steps = slope(&pts.iter().map(|p| (p.1, p.2)).collect::<Vec<_>>());
    println!("error vs tol slope {vs_tol:.3}, error vs steps slope {vs_steps:.3}");
    for p in &pts {
        println!(
            "  tol 1e{:.0}: steps {:.0}, error {:.2e}",
            p.0,
            10f64.powf(p.1),
            10f64.powf(p.2)
        );
    }
    assert!((0.8..=1.2).contains(&vs_tol), "error ∝ tol^{vs_tol}");
    assert!((-6.0..=-4.2).contains(&vs_steps), "error ∝ N^{vs_steps}");
    // And the error itself stays within a modest factor of the tolerance.
    for p in &pts {
        assert!(p.2 - p.0 < 2.0, "error 100× above tol at tol 1e{}", p.0);
    }
}

/// A system that records the time of every evaluation: it counts them independently of the
/// integrator's counter, and the step sizes the integrator chose can be read back from outside.
struct Recorded<S> {
    inner: S,
    times: RefCell<Vec<f64>>,
}
impl<S> Recorded<S> {
    fn new(inner: S) -> Self {
        Recorded {
            inner,
            times: RefCell::new(Vec::new()),
        }
    }
    fn calls(&self) -> u64 {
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
struct Wall;
impl System<1> for Wall {
    fn derivative(&self, _t: f64, x: &[f64; 1], dx: &mut [f64; 1]) {
        dx[0] = if x[0] > 1.5 { f64::NAN } else { 1.0 };
    }
}

/// The counters, derived from the code: f is evaluated once at the start (k1), once by the
/// starting-step probe (an explicit Euler step), and six times per attempted step (k2 … k7;
/// k1 of the next step is k7 of the last, FSAL), whether the step is then accepted or rejected.
/// So rhs_evals = 2 + 6·(accepted + rejected), and the closure's own count must agree.
#[test]
fn stats_count_every_evaluation_and_step() {
    let check = |stats: Stats, calls: u64, what: &str| {
        assert_eq!(stats.rhs_evals, calls, "{what}: rhs_evals vs actual calls");
        assert_eq!(
            stats.rhs_evals,
            2 + 6 * (stats.accepted_steps + stats.rejected_steps),
            "{what}: {stats:?}"
        );
    };
    // Smooth problems at several tolerances: loose ones reject some steps.
    for tol in [1e-3, 1e-6, 1e-10] {
        let sys = Recorded::new(Oscillator {
            zeta: 0.02,
            omega: 5.0,
        });
        let opts = Options {
            rtol: tol,
            atol: tol,
            ..Options::default()
        };
        let (_, stats) = samples(&sys, [1.0, 0.0], &uniform(20.0, 11), &opts);
        check(stats, sys.calls(), &format!("oscillator at {tol}"));
    }
    // A stiff start forces rejections by the error test.
    let sys = Recorded::new(Decay { a: 1e4 });
    let (_, stats) = samples(&sys, [1.0], &uniform(1e-2, 5), &Options::default());
    assert!(stats.rejected_steps > 0, "expected rejections: {stats:?}");
    check(stats, sys.calls(), "stiff decay");

    // Non-finite stages are rejected and counted the same way; the run then fails, so count
    // through the step cap instead: with max_steps = m the run ends after exactly m attempts.
    let sys = Recorded::new(Wall);
    let opts = Options {
        max_steps: 40,
        ..Options::default()
    };
    let err = integrate(&sys, [1.0], &[0.0, 2.0], &opts, |_, _, _| {}).unwrap_err();
    assert!(matches!(
        err,
        IntegrationError::TooManySteps { max_steps: 40, .. }
    ));
    assert_eq!(sys.calls(), 2 + 6 * 40);

    // A degenerate grid (one point, or all at t0) evaluates nothing and repeats x0.
    let sys = Recorded::new(Decay { a: 1.0 });
    let (xs, stats) = samples(&sys, [3.0], &[1.0, 1.0, 1.0], &Options::default());
    assert_eq!(xs, vec![[3.0]; 3]);
    assert_eq!((stats, sys.calls()), (Stats::default(), 0));
}

#[test]
fn the_step_cap_stops_at_a_time_before_the_end_and_delivers_only_earlier_samples() {
    let grid = uniform(100.0, 101);
    let opts = Options {
        max_steps: 50,
        ..tight()
    };
    let mut last_t = -1.0;
    let err = integrate(
        &Oscillator {
            zeta: 0.0,
            omega: 1.0,
        },
        [1.0, 0.0],
        &grid,
        &opts,
        |_, t, _| last_t = t,
    )
    .unwrap_err();
    let IntegrationError::TooManySteps { t, max_steps } = err else {
        panic!("{err:?}");
    };
    assert_eq!(max_steps, 50);
    assert!(t > 0.0 && t < 100.0, "stopped at {t}");
    assert!(last_t <= t, "sample at {last_t} after the stop at {t}");
    assert!(err.to_string().contains(&format!("at t = {t} s")), "{err}");
}

/// f not finite at the initial state: no step can be taken, and the error says so at t0.
#[test]
fn non_finite_start_is_an_error_at_the_start_time() {
    struct Nan;
    impl System<2> for Nan {
        fn derivative(&self, _t: f64, _x: &[f64; 2], dx: &mut [f64; 2]) {
            *dx = [1.0, f64::INFINITY];
        }
    }
    let mut delivered = 0;
    let err = integrate(
        &Nan,
        [0.0, 0.0],
        &[2.5, 3.0, 4.0],
        &Options::default(),
        |_, _, _| delivered += 1,
    )
    .unwrap_err();
    assert_eq!(err, IntegrationError::NonFinite { t: 2.5 });
    assert_eq!(delivered, 1, "only x0 itself");
    assert!(err.to_string().contains("t = 2.5 s"), "{err}");
}

/// A wall where f turns NaN: the integrator must stop with an error at the wall, never deliver
/// a non-finite or garbage sample, and the samples it did deliver are exact (ẋ = 1).
#[test]
fn a_nan_wall_ends_in_an_error_at_the_wall_not_in_garbage() {
    let grid = uniform(2.0, 41);
    let mut last = (0.0, 0.0);
    let err = integrate(&Wall, [1.0], &grid, &Options::default(), |_, t, x| {
        assert!((x[0] - (1.0 + t)).abs() < 1e-12, "x({t}) = {}", x[0]);
        last = (t, x[0]);
    })
    .unwrap_err();
    // Rejections all for non-finite stages: the error says so (not "step size underflow").
    let IntegrationError::NonFinite { t } = err else {
        panic!("{err:?}");
    };
    assert!((t - 0.5).abs() < 1e-6, "stopped at {t}");
    assert!(last.0 <= 0.5, "{last:?}");
}

/// ẋ = −x·e^{kx} from x0 = 5 with k = 138: f(0) ≈ −5·e^{690} ≈ −1e300, the shape of a velocity
/// kick under NPD (Ω ∝ e^{k|q̇|}). The relief is exponential: every 1/k drop in x divides the
/// rate by e. A starting-step heuristic with plain sums of squares overflows here and returns
/// h = 0 ("step size underflow at t = 0"). The run must succeed and agree with the implicit closed form
/// t(x) = ∫_x^{x0} e^{−ks}/s ds, evaluated by quadrature (Simpson in u = ln s).
#[test]
fn a_start_with_a_derivative_near_f64_max_is_integrated_accurately() {
    struct Kick {
        k: f64,
    }
    impl System<1> for Kick {
        fn derivative(&self, _t: f64, x: &[f64; 1], dx: &mut [f64; 1]) {
            dx[0] = -x[0] * (self.k * x[0]).exp();
        }
    }
    let (k, x0) = (138.0, 5.0);
    let grid = uniform(2.0, 9);
    let opts = Options {
        rtol: 1e-10,
        atol: 1e-12,
        ..Options::default()
    };
    let (xs, stats) = samples(&Kick { k }, [x0], &grid, &opts);
    println!("kick: {stats:?}");
    let t_of = |x: f64| {
        // ∫_{ln x}^{ln x0} exp(−k e^u) du, composite Simpson with 20000 panels.
        let (a, b, n) = (x.ln(), f64::ln(x0), 20_000);
        let h = (b - a) / n as f64;
        let f = |u: f64| (-k * u.exp()).exp();
        let mut s = f(a) + f(b);
        for i in 1..n {
            s += f(a + i as f64 * h) * if i % 2 == 1 { 4.0 } else { 2.0 };
        }
        s * h / 3.0
    };
    for (x, &t) in xs.iter().zip(&grid).skip(1) {
        assert!(x[0] > 0.0 && x[0] < x0, "x({t}) = {}", x[0]);
        let t_back = t_of(x[0]);
        // dt/dx = −e^{−kx}/x, so a time error δt is an x error |ẋ|·δt; compare in x.
        let xdot = x[0] * (k * x[0]).exp();
        assert!(
            ((t_back - t) * xdot).abs() < 1e-8,
            "x({t}) = {:e} corresponds to t = {t_back}",
            x[0]
        );
    }
}

/// The nodes c2 … c7 of Dormand–Prince 5(4) (Hairer, Nørsett & Wanner, Table II.5.2).
const NODES: [f64; 6] = [1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0, 1.0];

/// The attempted steps (t, h), read from the evaluation times: after k1 at the start and the
/// starting-step probe, every attempt evaluates f at t + c·h for the six nodes (k2 … k7, FSAL),
/// accepted or not. Each attempt's six times are checked against its (t, h).
fn attempts(times: &[f64]) -> Vec<(f64, f64)> {
    let rest = &times[2..];
    assert_eq!(rest.len() % 6, 0, "six evaluations per attempt");
    rest.chunks_exact(6)
        .map(|c| {
            let h = (c[4] - c[0]) / (NODES[4] - NODES[0]);
            let t = c[4] - h;
            for (ci, &time) in NODES.iter().zip(c) {
                assert!(
                    (time - (t + ci * h)).abs() <= 1e-12 * (1.0 + t.abs()),
                    "{c:?}"
                );
            }
            (t, h)
        })
        .collect()
}

/// ẋ = A·x with A = diag(−1, −3).
struct Diagonal;
impl System<2> for Diagonal {
    fn derivative(&self, _t: f64, x: &[f64; 2], dx: &mut [f64; 2]) {
        *dx = [-x[0], -3.0 * x[1]];
    }
}

/// The first step is Hairer's starting step (DOPRI5's HINIT, *Solving ODEs I* §II.4), computed
/// here from its formulas: with weights sk = atol + rtol·|x0| and ‖v‖ = sqrt(Σ(v/sk)²),
/// h0 = 0.01·‖x0‖/‖f0‖, an Euler probe x1 = x0 + h0·f0, der2 = ‖f(x1) − f0‖/h0,
/// h1 = (0.01 / max(der2, ‖f0‖))^(1/5), and h = min(100·h0, h1, t_end − t0).
#[test]
fn the_first_step_is_hairers_starting_step() {
    let sys = Recorded::new(Diagonal);
    let opts = Options::default();
    let (t0, t_end, x0) = (0.5, 10.0, [1.0, 2.0]);
    samples(&sys, x0, &[t0, t_end], &opts);

    let f = |x: [f64; 2]| [-x[0], -3.0 * x[1]];
    let sk = x0.map(|x| opts.atol + opts.rtol * x.abs());
    let norm = |v: [f64; 2]| ((v[0] / sk[0]).powi(2) + (v[1] / sk[1]).powi(2)).sqrt();
    let f0 = f(x0);
    let h0 = 0.01 * norm(x0) / norm(f0);
    let f1 = f([x0[0] + h0 * f0[0], x0[1] + h0 * f0[1]]);
    let der2 = norm([f1[0] - f0[0], f1[1] - f0[1]]) / h0;
    let h1 = (0.01 / der2.max(norm(f0))).powf(0.2);
    let h = (100.0 * h0).min(h1).min(t_end - t0);

    let times = sys.times.borrow();
    assert_eq!(times[0], t0, "k1 at the start");
    assert!(
        (times[1] - (t0 + h0)).abs() <= 1e-14,
        "the probe at t0 + h0 = {}: {}",
        t0 + h0,
        times[1]
    );
    let (t, first) = attempts(&times)[0];
    assert_eq!(t, t0);
    assert!(
        (first - h).abs() <= 1e-12 * h,
        "first step {first} against HINIT's {h}"
    );

    // Where 100·h0 is the smallest of the three: ẋ = 1 from a tiny x0 (der2 = 0, so
    // h1 = (0.01·sk)^(1/5) ≈ 6e-3, while h0 = 0.01·x0/1 = 1e-8).
    let sys = Recorded::new(Quadrature(|_| 1.0));
    samples(&sys, [1e-6], &[0.0, 1.0], &opts);
    let (h0, h1) = (
        0.01 * 1e-6,
        (0.01 * (opts.atol + opts.rtol * 1e-6)).powf(0.2),
    );
    assert!(100.0 * h0 < h1);
    let first = attempts(&sys.times.borrow())[0].1;
    assert!(
        (first - 100.0 * h0).abs() <= 1e-12 * first,
        "first step {first} against 100·h0 = {}",
        100.0 * h0
    );
}

/// The step-size controller's bounds, on the default NPD run (which rejects a few steps): an
/// accepted step's successor is 0.2 to 10 times as long (FAC_MIN, FAC_MAX), a rejected step is
/// retried from the same time 0.2 to 1 times as long, and the step after a rejection does not
/// grow (Hairer's DOPRI5). The last step may be cut short to end on the grid.
#[test]
fn step_sizes_stay_within_the_controllers_bounds() {
    use sepa::{robot::Mode, simulation::ClosedLoop, Scenario};
    let scenario = Scenario::new(Mode::Parallel, [1.0, std::f64::consts::FRAC_PI_2 - 1.0]);
    let sys = Recorded::new(ClosedLoop::new(&scenario));
    let x0 = [scenario.q0[0], scenario.q0[1], 0.0, 0.0];
    let (_, stats) = samples(&sys, x0, &[0.0, 10.0], &Options::default());
    let steps = attempts(&sys.times.borrow());
    assert_eq!(
        steps.len() as u64,
        stats.accepted_steps + stats.rejected_steps
    );
    // A retry starts where the rejected attempt did (up to the round-off of reading t back).
    let retried = |k: usize| (steps[k + 1].0 - steps[k].0).abs() <= 1e-12 * (1.0 + steps[k].0);
    assert_eq!(
        (0..steps.len() - 1).filter(|&k| retried(k)).count() as u64,
        stats.rejected_steps
    );
    assert!(
        stats.rejected_steps > 0,
        "the test needs a rejection: {stats:?}"
    );
    let last = steps.len() - 1;
    for k in 0..last {
        let ratio = steps[k + 1].1 / steps[k].1;
        if retried(k) {
            assert!((0.2..1.0).contains(&ratio), "retry {k}: ×{ratio}");
        } else if k + 1 < last {
            assert!((0.2..=10.0).contains(&ratio), "step {k}: ×{ratio}");
            if k > 0 && retried(k - 1) {
                assert!(
                    ratio <= 1.0,
                    "step {k} grew ×{ratio} right after a rejection"
                );
            }
        }
    }
}

/// The integrator works on the grid's own times, not from t = 0: an autonomous system integrated
/// over [t0, t0 + 2] gives the same samples (up to the round-off of the shifted times) and the
/// same work whatever t0, a negative one included.
#[test]
fn a_grid_may_start_at_any_time() {
    let run = |t0: f64| {
        let grid: Vec<f64> = uniform(2.0, 21).iter().map(|t| t0 + t).collect();
        samples(&Decay { a: 1.0 }, [1.0], &grid, &Options::default())
    };
    let (reference, work) = run(0.0);
    for t0 in [-1.0, -1000.0, 0.5, 1000.0] {
        let (xs, stats) = run(t0);
        assert_eq!(
            (stats.accepted_steps, stats.rejected_steps),
            (work.accepted_steps, work.rejected_steps),
            "t0 = {t0}"
        );
        for (x, r) in xs.iter().zip(&reference) {
            assert!(
                (x[0] - r[0]).abs() <= 1e-9,
                "t0 = {t0}: {} against {}",
                x[0],
                r[0]
            );
        }
    }
    assert!(
        (reference[20][0] - (-2.0f64).exp()).abs() <= 1e-6,
        "rtol 1e-6"
    );
}

/// The shortest interval there is: the starting step falls back to f64::MIN_POSITIVE, which the
/// step-size test must still accept as a step (one step, the state unchanged), not call an
/// underflow.
#[test]
fn an_interval_of_the_smallest_normal_length_is_one_step() {
    let (xs, stats) = samples(
        &Decay { a: 1.0 },
        [1.0],
        &[0.0, f64::MIN_POSITIVE],
        &Options::default(),
    );
    assert_eq!(stats.accepted_steps, 1, "{stats:?}");
    assert_eq!(xs, vec![[1.0], [1.0]]);
}
