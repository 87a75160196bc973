//! The steps, read back from the evaluation times: the work counters, Hairer's starting step and
//! the step-size controller's bounds.

use crate::systems::{samples, uniform, Decay, Oscillator, Quadrature, Recorded, Wall};
use sepa::integrator::{integrate, IntegrationError, Options, Stats, System};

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
