//! `golden.csv` (SPEC §18): one row per control instant t_k of the scenario's sampled run, with
//! what the simulator's sampled law measured there (q with its encoder, q̇ as it estimated it or,
//! without an encoder, exactly), the reference, and the motor torques it decided (clipped,
//! before the delay). Header `t,q1,q2,qdot1,qdot2,qref1,qref2,tau1,tau2,tau3` (the SEPA's motors
//! A, B, C; the arm's two, shoulder and elbow, end at `tau2`); every number is the shortest
//! decimal that reads back to the simulator's f64.

use super::literal;
use crate::integrator::IntegrationError;
use crate::realtime::Decision;
use crate::scenario::Scenario;
use crate::segments;

/// The golden vectors of `scenario`'s sampled run (empty of rows without a `controlRate`).
///
/// # Errors
/// What the integrator reports for the run.
pub fn csv(scenario: &Scenario) -> Result<String, IntegrationError> {
    let trace = segments::control_trace(scenario)?;
    Ok(write(&trace, scenario.mode.motor_count()))
}

/// The CSV of `decisions`, in order, with the torques of `motors` motors.
pub fn write(decisions: &[Decision], motors: usize) -> String {
    let mut out = String::from("t,q1,q2,qdot1,qdot2,qref1,qref2");
    for m in 1..=motors {
        out.push_str(&format!(",tau{m}"));
    }
    out.push('\n');
    for d in decisions {
        let row: Vec<String> = [d.t]
            .iter()
            .chain(&d.q)
            .chain(&d.qdot)
            .chain(&d.target)
            .chain(&d.tau[..motors])
            .map(|&v| literal(v))
            .collect();
        out.push_str(&row.join(","));
        out.push('\n');
    }
    out
}

/// The rows of a golden CSV as numbers (the header skipped), for tests and the page.
///
/// # Errors
/// The first field that is not a number, with its line (1-based) and column.
pub fn read(text: &str) -> Result<Vec<Vec<f64>>, String> {
    text.lines()
        .enumerate()
        .skip(1)
        .filter(|(_, l)| !l.is_empty())
        .map(|(n, line)| {
            line.split(',')
                .enumerate()
                .map(|(col, field)| {
                    field
                        .parse()
                        .map_err(|_| format!("line {}, column {}: {field:?}", n + 1, col + 1))
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::controller::Law;
    use crate::robot::Mode;

    #[test]
    fn one_row_per_control_instant_with_the_held_torques_before_the_delay() {
        let s = Scenario {
            controller: Law::Pd,
            control_rate: Some(100.0),
            delay: 2,
            encoder: Some(4096),
            t_end: 0.5,
            ..Scenario::new(Mode::Serial, [0.5, 1.0])
        };
        let text = csv(&s).unwrap();
        let rows = read(&text).unwrap();
        assert_eq!(rows.len(), 50);
        assert!(text.starts_with("t,q1,q2,qdot1,qdot2,qref1,qref2,tau1,tau2,tau3\n"));
        // The hold of the simulation is these torques two periods later.
        let hold = crate::simulate(&s).unwrap().hold.unwrap();
        for (k, row) in rows.iter().enumerate() {
            assert_eq!(row[0], k as f64 / 100.0);
            let held = if k >= 2 {
                rows[k - 2][7..10].to_vec()
            } else {
                vec![0.0; 3]
            };
            assert_eq!(hold.tau[k].to_vec(), held, "instant {k}");
        }
        // PD at the first instant: q̇ = 0 (no previous reading), e = target − quantised q0.
        let delta = std::f64::consts::TAU / 4096.0;
        let q2 = delta * (std::f64::consts::FRAC_PI_2 / delta).round();
        assert_eq!(rows[0][1..5], [0.0, q2, 0.0, 0.0]);
        let u = [9.0 * 0.5, 9.0 * (1.0 - q2)];
        assert_eq!(rows[0][7..10], Mode::Serial.motor_torques(u));
    }

    #[test]
    fn reading_names_the_bad_field() {
        assert_eq!(
            read("t,q1\n0,1\n0.5,x\n").unwrap_err(),
            "line 3, column 2: \"x\""
        );
    }
}
