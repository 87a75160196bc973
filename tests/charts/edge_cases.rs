//! Degenerate results and bad options: no NaN or infinity, no panics, typed errors; chart names
//! round-trip.

use crate::results::{custom, default_result, svg, svg_of};
use sepa::charts::{self, Chart, ChartError, Options};
use sepa::controller::Law;
use sepa::robot::Mode;

#[test]
fn no_chart_writes_nan_or_infinity() {
    let zero = custom(Mode::Serial, [2.0; 2], vec![0.0], vec![Law::Npd, Law::Pd]);
    for mode in Mode::ALL {
        for chart in Chart::ALL {
            for result in [default_result(mode), &zero] {
                for scale in [1.0, 2.0] {
                    let options = Options {
                        scale,
                        joint: None,
                        legend: true,
                    };
                    let svg = charts::svg(chart, result, (1100, 520), &options).unwrap();
                    // The robot's caption says "inferred"; no number is written as "inf".
                    let numbers = svg.replace("inferred", "");
                    assert!(
                        !numbers.contains("NaN") && !numbers.contains("inf"),
                        "{mode:?} {chart}"
                    );
                    assert!(svg.contains("</svg>"));
                }
            }
        }
    }
}

#[test]
fn degenerate_results_still_draw() {
    // A single zero step: flat responses, V ≡ 0, the phase trajectory a point.
    let zero = custom(Mode::Parallel, [2.0; 2], vec![0.0], vec![Law::Npd]);
    let mut empty = zero.clone();
    empty.runs.clear();
    let only_pd = custom(Mode::Redundant, [2.0; 2], vec![0.5], vec![Law::Pd]);
    for result in [&zero, &empty, &only_pd] {
        for chart in Chart::ALL {
            for joint in [None, Some(0), Some(1)] {
                let svg = svg(chart, result, joint);
                assert!(svg.contains("</svg>"), "{chart}");
            }
        }
    }
    assert!(svg_of(Chart::Response, &zero).contains("m = 0 rad"));
    assert!(svg_of(Chart::Omega, &only_pd).contains("no NPD runs"));
    assert!(svg_of(Chart::Lyapunov, &zero).contains("V ≡ 0"));
    assert!(svg_of(Chart::Phase, &empty).contains("no runs to show"));
}

#[test]
fn bad_options_and_tiny_areas_are_errors_not_panics() {
    let result = default_result(Mode::Parallel);
    let with = |scale, joint| Options {
        scale,
        joint,
        legend: true,
    };
    assert_eq!(
        charts::svg(Chart::Phase, result, (800, 400), &with(1.0, Some(2))),
        Err(ChartError::NoSuchJoint(2))
    );
    for scale in [0.0, -1.0, f64::NAN, f64::INFINITY, 100.0] {
        assert!(matches!(
            charts::svg(Chart::Response, result, (800, 400), &with(scale, None)),
            Err(ChartError::Scale(_))
        ));
    }
    for size in [(0, 0), (10, 10), (150, 100), (100, 600)] {
        for chart in Chart::ALL {
            match charts::svg(chart, result, size, &Options::default()) {
                Ok(svg) => assert!(svg.contains("</svg>")),
                Err(e) => assert!(matches!(e, ChartError::TooSmall { .. }), "{e}"),
            }
        }
    }
    // Big scale on a small canvas: margins may eat the plot, but nothing panics.
    for chart in Chart::ALL {
        let _ = charts::svg(chart, result, (300, 200), &with(16.0, None));
    }
}

#[test]
fn chart_names_round_trip() {
    for chart in Chart::ALL {
        assert_eq!(chart.name().parse::<Chart>(), Ok(chart));
        assert_eq!(Chart::from_name(chart.name()), Some(chart));
    }
    assert_eq!(
        "bode".parse::<Chart>(),
        Err(ChartError::UnknownChart("bode".into()))
    );
}
