//! Accuracy against closed forms: at and between steps, with a time-dependent f (the stage
//! times), the continuous extension, and the order of convergence.

use crate::systems::{samples, tight, uniform, Decay, Oscillator, Quadrature};
use sepa::integrator::{Options, System};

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
