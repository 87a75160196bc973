//! The laws of SPEC §10 against closed forms and against each other.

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
