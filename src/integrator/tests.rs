//! Unit tests of the integrator: the sample contract, the step cap, non-finite stages.

use super::*;

struct Decay(f64);
impl System<1> for Decay {
    fn derivative(&self, _t: f64, x: &[f64; 1], dx: &mut [f64; 1]) {
        dx[0] = -self.0 * x[0];
    }
}

#[test]
fn times_in_messages_are_plain_in_the_readable_range_and_scientific_outside() {
    let shown = |t: f64| Seconds(t).to_string();
    assert_eq!(shown(0.0), "0");
    assert_eq!(shown(367.39), "367.39");
    assert_eq!(shown(0.5), "0.5");
    assert_eq!(shown(-2.5e-3), "-0.0025");
    assert_eq!(shown(5.1e-304), "5.1e-304");
    assert_eq!(shown(3e-5), "3e-5");
    assert_eq!(shown(2.5e7), "2.5e7");
    assert_eq!(shown(f64::INFINITY), "inf");
    assert_eq!(shown(f64::NAN), "NaN");
}

#[test]
fn the_error_floor_is_ln_1e_minus_4() {
    assert_eq!(LN_FAC_MIN, libm::log(1e-4));
}

#[test]
fn first_sample_is_the_initial_state_and_every_sample_arrives_once() {
    let grid: Vec<f64> = (0..=10).map(|i| i as f64 * 0.1).collect();
    let mut seen = Vec::new();
    integrate(&Decay(1.0), [2.0], &grid, &Options::default(), |i, t, x| {
        seen.push((i, t, x[0]))
    })
    .unwrap();
    assert_eq!(seen.len(), 11);
    assert_eq!(seen[0], (0, 0.0, 2.0));
    assert!(seen
        .iter()
        .enumerate()
        .all(|(k, s)| s.0 == k && s.1 == grid[k]));
}

#[test]
fn the_step_cap_ends_with_the_time_reached() {
    let opts = Options {
        max_steps: 5,
        rtol: 1e-12,
        atol: 1e-14,
    };
    let err = integrate(&Decay(1.0), [1.0], &[0.0, 100.0], &opts, |_, _, _| {}).unwrap_err();
    match err {
        IntegrationError::TooManySteps { t, max_steps } => {
            assert_eq!(max_steps, 5);
            assert!(t > 0.0 && t < 100.0);
        }
        other => panic!("{other:?}"),
    }
}

struct Blowup;
impl System<1> for Blowup {
    fn derivative(&self, _t: f64, x: &[f64; 1], dx: &mut [f64; 1]) {
        dx[0] = if x[0] > 1.5 { f64::NAN } else { 1.0 };
    }
}

#[test]
fn non_finite_stages_are_rejected_not_returned() {
    // ẋ = 1 until x = 1.5, where f turns NaN: no step may cross x = 1.5, so the run fails
    // at t ≈ 0.5 with an error instead of returning NaN samples.
    let mut last = 0.0;
    let err = integrate(
        &Blowup,
        [1.0],
        &[0.0, 0.25, 2.0],
        &Options::default(),
        |_, _, x| {
            assert!(x[0].is_finite());
            last = x[0];
        },
    )
    .unwrap_err();
    // ẋ = 1 is integrated exactly up to round-off, also by the dense output.
    assert!((last - 1.25).abs() < 1e-14, "last sample {last}");
    let IntegrationError::NonFinite { t } = err else {
        panic!("{err:?}");
    };
    assert!((t - 0.5).abs() < 1e-6, "stopped at {t}");
}
