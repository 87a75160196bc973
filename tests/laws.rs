//! The laws of SPEC §10 against closed forms and against each other.
#![allow(clippy::needless_range_loop)] // joints are indexed as in the paper: i = 0, 1

use approx::assert_relative_eq;
use sepa::controller::Law;
use sepa::robot::Mode;
use sepa::simulation::simulate_piecewise;
use sepa::{simulate, Scenario};

fn base(mode: Mode, law: Law) -> Scenario {
    Scenario {
        controller: law,
        ..Scenario::new(mode, [1.0, 0.5])
    }
}

/// Asserts two results equal, naming the first field that differs (a whole result is too long
/// to print).
fn same(a: &sepa::SimResult, b: &sepa::SimResult, what: &str) {
    let (va, vb) = (
        serde_json::to_value(a).unwrap(),
        serde_json::to_value(b).unwrap(),
    );
    for (k, x) in va.as_object().unwrap() {
        assert!(x == &vb[k], "{what}: field {k} differs");
    }
}

#[test]
fn the_piecewise_path_is_the_closed_loop_bit_for_bit_on_a_plain_step() {
    // One segment, no switch, no external force: the same arithmetic as the four-state
    // ClosedLoop, so the same bits in every series and counter.
    for mode in [Mode::Parallel, Mode::Redundant, Mode::Serial] {
        for law in [Law::Npd, Law::Pd] {
            let mut s = base(mode, law);
            s.qdot0 = [1.5, -2.0];
            s.friction = [0.2, 0.0];
            same(
                &simulate_piecewise(&s).unwrap(),
                &simulate(&s).unwrap(),
                &format!("{mode:?} {law:?}"),
            );
        }
    }
}

fn tight(mut s: Scenario) -> Scenario {
    s.rtol = 1e-10;
    s.atol = 1e-12;
    s
}

#[test]
fn pid_with_a_constant_load_settles_on_the_target_and_pd_settles_off_it_by_the_load_over_kp() {
    // At rest u = Kp e (+ Ki z), and the plant's input u + load is zero: PD stops where
    // Kp e = −load, e = −load/Kp; PID's integral takes up the load (Ki z = −load) and e → 0.
    let load = [1.8, -0.9];
    for mode in [Mode::Parallel, Mode::Serial] {
        let mut s = tight(base(mode, Law::Pd));
        s.load = load;
        s.t_end = 60.0;
        s.samples = 601;
        let pd = simulate(&s).unwrap();
        for i in 0..2 {
            let e_end = *pd.e[i].last().unwrap();
            let want = -load[i] / s.params[sepa::controller::KP][i];
            assert!(
                (e_end - want).abs() < 1e-9,
                "{mode:?} PD e{i} = {e_end}, want {want}"
            );
        }
        s.controller = Law::Pid;
        s.t_end = 200.0;
        s.samples = 2001;
        let pid = simulate(&s).unwrap();
        for i in 0..2 {
            let e_end = pid.e[i].last().unwrap().abs();
            assert!(e_end < 1e-9, "{mode:?} PID |e{i}| = {e_end}");
            // And PD's offset is not small: the two are told apart.
            assert!(load[i].abs() / s.params[sepa::controller::KP][i] > 0.05);
        }
    }
}

#[test]
fn seraji_with_a_vanishing_e_max_is_pd() {
    // g = cosh(ω0·min(|e|, eMax)) → 1: at eMax = 1e-9, cosh(1e-9) rounds to 1 and the force is
    // 1·(Kp e − Kv q̇), PD's bits; the piecewise path equals PD's path bit for bit.
    let pd = simulate(&base(Mode::Redundant, Law::Pd)).unwrap();
    let mut s = base(Mode::Redundant, Law::Seraji);
    s.params[sepa::controller::seraji::E_MAX] = [1e-9; 2];
    same(&simulate(&s).unwrap(), &pd, "seraji eMax 1e-9");
    // And on the way there the distance shrinks like g − 1 ≈ ½ω0²eMax², by ~100 per decade.
    let gap = |e_max: f64| {
        let mut s = tight(base(Mode::Redundant, Law::Seraji));
        s.params[sepa::controller::seraji::E_MAX] = [e_max; 2];
        let r = simulate(&s).unwrap();
        let pd = simulate(&tight(base(Mode::Redundant, Law::Pd))).unwrap();
        (0..2)
            .flat_map(|i| r.q[i].iter().zip(&pd.q[i]).map(|(a, b)| (a - b).abs()))
            .fold(0.0, f64::max)
    };
    let (g1, g2) = (gap(1e-2), gap(1e-3));
    assert!(g1 > 1e-7 && g2 < g1 / 50.0, "{g1:e} → {g2:e}");
}

#[test]
fn armstrong_without_extra_gains_is_pd() {
    // ΔKp = ΔKv = 0: the switch changes nothing but still restarts the integrator at each
    // located crossing, so the runs agree to the integration tolerance, not bit for bit.
    for mode in [Mode::Parallel, Mode::Serial] {
        let pd = simulate(&tight(base(mode, Law::Pd))).unwrap();
        let mut s = tight(base(mode, Law::Armstrong));
        s.params[sepa::controller::armstrong::DKP] = [0.0; 2];
        s.params[sepa::controller::armstrong::DKV] = [0.0; 2];
        let a = simulate(&s).unwrap();
        for i in 0..2 {
            for (x, y) in a.q[i].iter().zip(&pd.q[i]) {
                assert_relative_eq!(*x, *y, epsilon = 1e-8);
            }
            for (x, y) in a.u[i].iter().zip(&pd.u[i]) {
                assert_relative_eq!(*x, *y, epsilon = 1e-6);
            }
        }
        assert!(
            a.stats.rhs_evals > pd.stats.rhs_evals,
            "the switches were located"
        );
    }
}

#[test]
fn lewis_with_beta_zero_is_pd_with_twice_kv() {
    // ℓ = 2 − 0·(…) = 2 exactly and (2·Kv)·q̇ is PD's (1·(2Kv))·q̇: every series is PD's with
    // Kv·2, bit for bit, except `omega`, which reports ℓ = 2.
    for mode in [Mode::Parallel, Mode::Redundant, Mode::Serial] {
        let mut pd = base(mode, Law::Pd);
        pd.params[sepa::controller::KV] = [9.0, 9.0];
        let mut pd = simulate(&pd).unwrap();
        let mut s = base(mode, Law::Lewis);
        s.params[sepa::controller::lewis::BETA] = [0.0; 2];
        let lewis = simulate(&s).unwrap();
        assert!(lewis.omega.iter().flatten().all(|&w| w == 2.0));
        pd.omega = lewis.omega.clone();
        same(&lewis, &pd, &format!("{mode:?}"));
    }
}

/// The largest |q_i − q_ref,i| over both joints and the grid.
fn distance(a: &sepa::SimResult, b: &sepa::SimResult) -> f64 {
    (0..2)
        .flat_map(|i| a.q[i].iter().zip(&b.q[i]).map(|(x, y)| (x - y).abs()))
        .fold(0.0, f64::max)
}

/// The rtols of the self-convergence checks, loosest first.
const RTOLS: [f64; 4] = [1e-5, 1e-6, 1e-7, 1e-8];

/// The distance of runs at each of [`RTOLS`] (atol = rtol/100) from a run at rtol 1e-12.
fn convergence_errors(s: &Scenario) -> Vec<f64> {
    let at = |rtol: f64| {
        let mut s = s.clone();
        s.rtol = rtol;
        s.atol = rtol * 1e-2;
        simulate(&s).unwrap()
    };
    let reference = at(1e-12);
    RTOLS
        .iter()
        .map(|&r| distance(&at(r), &reference))
        .collect()
}

/// Self-convergence: the error against a run at rtol 1e-12 falls with rtol (DOPRI5's global
/// error is about proportional to the tolerance), by ≥ 4× for every 10× in rtol and within
/// 100·rtol of the reference. A switch or a jump stepped over would leave an O(h) error that
/// does not fall this way.
pub fn assert_self_convergence(s: &Scenario, what: &str) {
    let errors = convergence_errors(s);
    for (k, pair) in errors.windows(2).enumerate() {
        assert!(
            pair[1] < pair[0] / 4.0,
            "{what}: errors {errors:?} (step {k})"
        );
    }
    for (e, r) in errors.iter().zip(RTOLS) {
        assert!(*e < 100.0 * r, "{what}: error {e:e} at rtol {r:e}");
    }
}

#[test]
fn armstrong_converges_across_its_switch() {
    for mode in [Mode::Parallel, Mode::Serial] {
        let s = base(mode, Law::Armstrong);
        // The run does cross the switch (|e| from 1 to 0 through eSwitch = 0.2).
        let r = simulate(&s).unwrap();
        assert!(r.omega[0].iter().any(|&w| w > 1.0) && r.omega[0].contains(&1.0));
        assert_self_convergence(&s, &format!("armstrong {mode:?}"));
    }
}

#[test]
fn pid_and_seraji_converge_with_rtol() {
    assert_self_convergence(&base(Mode::Parallel, Law::Pid), "pid");
    assert_self_convergence(&base(Mode::Serial, Law::Seraji), "seraji");
}

#[test]
fn lewis_converges_with_rtol_despite_its_kink_at_zero_error() {
    // ℓ(e) has |e| in it: u is only continuous where e crosses 0, and that kink is left to the
    // step control (as NPD's |e| and |q̇| are). Measured: errors 6.3e-6, 5.3e-7, 2.3e-7, 5.2e-8
    // at rtol 1e-5 … 1e-8, a 120× fall over three decades rather than 1000×; still within
    // 100·rtol and falling.
    let errors = convergence_errors(&base(Mode::Redundant, Law::Lewis));
    assert!(errors.windows(2).all(|p| p[1] < p[0]), "{errors:?}");
    assert!(errors[3] < errors[0] / 50.0, "{errors:?}");
    for (e, r) in errors.iter().zip(RTOLS) {
        assert!(*e < 100.0 * r, "error {e:e} at rtol {r:e}");
    }
}
