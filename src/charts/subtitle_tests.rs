use super::*;
use crate::contender::{Contender, CONTENDERS_MAX};
use crate::controller::{lewis, npd, pid, Law, KP, KV};
use crate::experiment::Experiment;
use crate::robot::Mode;
use crate::scenario::Disturbance;

fn result_of(e: Experiment) -> ExperimentResult {
    ExperimentResult {
        experiment: e,
        runs: Vec::new(),
    }
}

/// Serial mode at 500 Hz with a delay, an encoder, a filter and a torque limit (SPEC §12).
fn at_500_hz() -> Experiment {
    let mut e = Experiment::playground_default(Mode::Serial);
    e.study.base.control_rate = Some(500.0);
    e.study.base.delay = 1;
    e.study.base.encoder = Some(4096);
    e.study.base.velocity_filter_hz = Some(50.0);
    e.study.base.torque_limit = Some([20.0; 3]);
    e
}

/// Six contenders, one with its own gains, and every setting off its default.
fn crowded() -> Experiment {
    let mut e = at_500_hz();
    e.study.lineup = Law::ALL.iter().map(|&law| Contender::of(law)).collect();
    e.study.lineup[1] = Contender::of(Law::Pd)
        .with(KV, [9.0, 9.0])
        .labelled("PD, Kv·2");
    e.study.base.params[KP] = [12.0, 9.0];
    e.study.base.friction = [0.5, 0.0];
    e.study.base.q0 = [0.1, 1.2];
    e.study.base.load = [1.0, -1.0];
    e.study.base.reference = Reference::DoublePulse {
        width: 0.5,
        gap: 0.25,
    };
    e.study.base.disturbances = vec![Disturbance {
        t: 1.0,
        duration: 0.2,
        torque: [5.0, 0.0],
    }];
    e.study.base.t_end = 4.0;
    e.study.base.torque_limit = Some([20.0, 20.0, 10.0]);
    e
}

/// `s` without spaces and middle dots: what the lines of a wrapped subtitle must keep in order.
fn ink(s: &str) -> String {
    s.chars().filter(|&c| c != ' ' && c != '·').collect()
}

#[test]
fn names_the_mode_the_laws_and_only_the_gains_that_differ() {
    let paper = result_of(Experiment::playground_default(Mode::Parallel));
    assert_eq!(
        subtitle(&paper),
        "parallel mode · NPD and PD · the paper's gains"
    );
    let mut e = Experiment::playground_default(Mode::Redundant);
    e.study.base.params[KV] = [4.5, 3.25];
    e.study.base.params[npd::K] = [8.0, 2.0];
    assert_eq!(
        subtitle(&result_of(e.clone())),
        "redundant mode · NPD and PD · Kv2 = 3.25, k1 = 8"
    );
    // PD has no λ or k: a changed k is not PD's gain.
    e.study.set_laws(&[Law::Pd]);
    assert_eq!(subtitle(&result_of(e)), "redundant mode · PD · Kv2 = 3.25");
}

#[test]
fn the_controller_as_on_the_robot_is_in_the_subtitle() {
    assert_eq!(
        subtitle(&result_of(at_500_hz())),
        "serial mode · NPD and PD · the paper's gains · \
         500 Hz, delay 1, encoder 4096, filter 50 Hz, limit 20 N·m"
    );
    let mut e = Experiment::playground_default(Mode::Parallel);
    e.study.base.control_rate = Some(500.0);
    assert!(subtitle(&result_of(e)).ends_with(" · 500 Hz"));
}

#[test]
fn every_setting_off_its_default_is_listed_in_order() {
    let mut e = crowded();
    e.study.base.samples = 2001;
    e.study.base.rtol = 1e-8;
    e.study.base.qdot0 = [2.0, -1.0];
    e.study.direction = [1.0, 1.0];
    assert_eq!(
        groups(&e),
        [
            "serial mode",
            "NPD, PD, Kv·2, PID, Seraji, Armstrong and Lewis",
            "Kp1 = 12",
            "PD, Kv·2: Kv = 9",
            "friction (0.5, 0) N·m·s/rad",
            "q0 = (0.1, 1.2) rad",
            "q̇0 = (2, −1) rad/s",
            "direction (1, 1)",
            "double pulse 0.5 s, gap 0.25 s",
            "load (1, −1) N·m",
            "pulse (5, 0) N·m at 1 s for 0.2 s",
            "t end 4 s",
            "500 Hz, delay 1, encoder 4096, filter 50 Hz, limit (20, 20, 10) N·m",
            "2001 samples, rtol 1e-8",
        ]
    );
}

#[test]
fn a_laws_parameters_are_listed_only_when_a_contender_reads_them() {
    let mut e = Experiment::playground_default(Mode::Parallel);
    e.study.base.params[pid::KI] = [3.0, 3.0];
    e.study.base.params[lewis::E0] = [0.2, 0.3];
    assert_eq!(groups(&e)[2], "the paper's gains");
    e.study.lineup = vec![Contender::of(Law::Pid), Contender::of(Law::Lewis)];
    assert_eq!(groups(&e)[2], "Ki = 3, e0 (q2) = 0.3");
    // A contender with its own Ki: the shared one is nobody's, the own one is listed.
    e.study.lineup[0].set(pid::KI, Some([1.0, 2.0]));
    assert_eq!(groups(&e)[2..4], ["e0 (q2) = 0.3", "PID: Ki1 = 1"]);
}

#[test]
fn six_contenders_at_the_smallest_width_wrap_and_every_line_fits() {
    let e = crowded();
    assert_eq!(e.study.lineup.len(), CONTENDERS_MAX);
    let result = result_of(e);
    let whole = subtitle(&result);
    for scale in [1.0, 2.0, 3.0] {
        let sizes = Sizes { scale };
        // The smallest chart: one panel of 80 px (the charts' TooSmall bound), up to a wide one.
        for css in [80, 120, 160, 240, 320, 390, 500, 720, 1000] {
            let width = (f64::from(css) * scale) as u32;
            let lines = lines(&result, width, &sizes);
            let room = width as i32 - 2 * sizes.px(MARGIN);
            for line in &lines {
                let w = text::text_width(line, font(&sizes));
                assert!(w <= room, "{css} px ×{scale}: {line:?} is {w} px > {room}");
                assert!(!line.starts_with(' ') && !line.ends_with(' ') && !line.ends_with('·'));
            }
            assert_eq!(ink(&lines.concat()), ink(&whole), "{css} px: nothing lost");
            // A group that fits a line is never broken.
            for group in groups(&result.experiment) {
                if text::text_width(&group, font(&sizes)) <= room {
                    assert!(
                        lines.iter().any(|l| l.contains(&group)),
                        "{group:?} in {lines:?}"
                    );
                }
            }
            if css <= 500 {
                assert!(lines.len() > 2, "{css} px: {lines:?}");
            }
        }
    }
}

#[test]
fn the_band_grows_by_a_line_per_line() {
    let sizes = Sizes { scale: 2.0 };
    assert_eq!(band(&sizes, 1), 32);
    assert_eq!(band(&sizes, 3), 32 + 2 * 26);
    assert_eq!(band(&sizes, 0), 32);
}
