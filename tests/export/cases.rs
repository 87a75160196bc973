//! The exported cases: the six laws × every mode under each condition, with their golden rows;
//! the rows saturate, and PID's need its back-calculation.

use sepa::controller::pid::KI;
use sepa::controller::Law;
use sepa::export::golden;
use sepa::realtime::SampledLaw;
use sepa::robot::Mode;
use sepa::scenario::Reference;
use sepa::Scenario;

/// Within this of the golden torque in double (N·m).
pub const TOLERANCE: f64 = 1e-12;

/// The conditions each law and mode is exported under (limits per motor of the mode).
pub fn variants(base: Scenario) -> Vec<(&'static str, Scenario)> {
    let motors = base.mode.motor_count();
    let limits = |l: [f64; 3]| Some(l[..motors].to_vec());
    let mut out = vec![
        (
            "200 Hz, exact q and q̇",
            Scenario {
                control_rate: Some(200.0),
                ..base.clone()
            },
        ),
        (
            "500 Hz, 4096-count encoder, 50 Hz filter, 5 N·m limits",
            Scenario {
                control_rate: Some(500.0),
                encoder: Some(4096),
                velocity_filter_hz: Some(50.0),
                torque_limit: limits([5.0, 5.0, 5.0]),
                ..base.clone()
            },
        ),
        (
            "200 Hz, 4096-count encoder, no filter",
            Scenario {
                control_rate: Some(200.0),
                encoder: Some(4096),
                ..base.clone()
            },
        ),
        (
            "100 Hz, limits 3, 4, 2 N·m, delay 1, double pulse",
            Scenario {
                control_rate: Some(100.0),
                torque_limit: limits([3.0, 4.0, 2.0]),
                delay: 1,
                reference: Reference::DoublePulse {
                    width: 0.75,
                    gap: 0.5,
                },
                ..base.clone()
            },
        ),
    ];
    if base.mode == Mode::Arm {
        out.push((
            "500 Hz, 4096-count encoder, 12 N·m limits, no gravity compensation",
            Scenario {
                control_rate: Some(500.0),
                encoder: Some(4096),
                torque_limit: limits([12.0, 12.0, 12.0]),
                gravity_compensation: Some(false),
                ..base
            },
        ));
    }
    out
}

pub struct Case {
    pub scenario: Scenario,
    pub what: String,
    pub rows: Vec<Vec<f64>>,
    /// `step` (an encoder: the controller estimates q̇) or `step_with_velocity`.
    pub by_step: bool,
}

/// Every case with its golden rows, computed once for the tests of this file.
pub fn cases() -> &'static [Case] {
    static CASES: std::sync::OnceLock<Vec<Case>> = std::sync::OnceLock::new();
    CASES.get_or_init(all_cases)
}

pub fn all_cases() -> Vec<Case> {
    let mut out = Vec::new();
    for mode in Mode::EVERY {
        for law in Law::ALL {
            let base = Scenario {
                controller: law,
                t_end: 3.0,
                samples: 31,
                ..Scenario::new(mode, [0.9, 0.6])
            }
            .with(KI, [4.0, 3.0]);
            for (what, scenario) in variants(base) {
                let text = golden::csv(&scenario).unwrap();
                let rows = golden::read(&text).unwrap();
                out.push(Case {
                    what: format!("{} {} {what}", mode.name(), law.name()),
                    by_step: scenario.encoder.is_some(),
                    scenario,
                    rows,
                });
            }
        }
    }
    out
}

/// The engineer: 500 Hz, a 4096-count encoder, a 50 Hz filter, 20 N·m limits.
pub fn engineers_scenario() -> Scenario {
    Scenario {
        control_rate: Some(500.0),
        encoder: Some(4096),
        velocity_filter_hz: Some(50.0),
        torque_limit: Some(vec![20.0; 3]),
        ..Scenario::new(Mode::Redundant, [1.0, 0.57])
    }
}

#[test]
pub fn the_cases_saturate_and_pid_needs_its_back_calculation_to_match() {
    let cases = cases();
    for case in cases {
        let s = &case.scenario;
        assert!(
            case.rows.len() >= 300,
            "{}: {} rows",
            case.what,
            case.rows.len()
        );
        let Some(limit) = &s.torque_limit else {
            continue;
        };
        let at_limit = case
            .rows
            .iter()
            .filter(|r| (0..limit.len()).any(|m| r[7 + m].abs() == limit[m]))
            .count();
        assert!(
            at_limit >= 10,
            "{}: {at_limit} instants at a limit",
            case.what
        );
        if s.controller != Law::Pid {
            continue;
        }
        // The same measurements through the simulator's law without back-calculation: the
        // torques part from the golden ones, so an export that left it out would fail above.
        let mut law = SampledLaw::new(s, s.control_rate.unwrap(), false);
        let mut apart = 0.0_f64;
        for r in &case.rows {
            let d = law.decide(r[0], [r[1], r[2]], [r[3], r[4]], [r[5], r[6]]);
            for m in 0..limit.len() {
                apart = apart.max((d.tau[m] - r[7 + m]).abs());
            }
        }
        // Far above the 1e-12 N·m of the comparison.
        assert!(
            apart > 1e-3,
            "{}: without back-calculation {apart} N·m apart",
            case.what
        );
    }
}
