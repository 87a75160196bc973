//! The exported constants are the scenario's.

use sepa::controller::seraji::{E_MAX, OMEGA0};
use sepa::controller::Law;
use sepa::export::{self, Lang, Plan};
use sepa::robot::Mode;
use sepa::Scenario;

#[test]
fn the_exported_constants_are_the_scenarios() {
    let s = Scenario {
        controller: Law::Seraji,
        control_rate: Some(333.0),
        velocity_filter_hz: Some(20.0),
        ..Scenario::new(Mode::Redundant, [0.5, 0.5])
    }
    .with(OMEGA0, [0.7, 1.3])
    .with(E_MAX, [0.25, 2.0]);
    let plan = Plan::new(&s).unwrap();
    let c = export::source(&plan, Lang::C);
    let rust = export::source(&plan, Lang::Rust);
    for text in [
        "#define SEPA_OMEGA0 {SEPA_R(0.7), SEPA_R(1.3)}",
        "#define SEPA_EMAX {SEPA_R(0.25), SEPA_R(2.0)}",
        "#define SEPA_RATE_HZ SEPA_R(333.0)",
        &format!("#define SEPA_PERIOD SEPA_R({:?})", 1.0 / 333.0),
    ] {
        assert!(c.contains(text), "{text}");
    }
    for text in [
        "pub const OMEGA0: [f64; 2] = [0.7, 1.3];",
        "pub const E_MAX: [f64; 2] = [0.25, 2.0];",
        &format!(
            "pub const FILTER_ALPHA: f64 = {:?};",
            plan.filter.unwrap().1
        ),
    ] {
        assert!(rust.contains(text), "{text}");
    }
    assert!(!c.contains("SEPA_TORQUE_LIMIT") && !rust.contains("TORQUE_LIMIT"));
}
