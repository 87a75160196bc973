//! The edges: the step cap, a non-finite f, a start with a derivative near f64::MAX, grids not
//! starting at 0, and the shortest interval.

use crate::systems::{samples, tight, uniform, Decay, Oscillator, Wall};
use sepa::integrator::{integrate, IntegrationError, Options, System};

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
