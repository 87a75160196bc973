//! The time to draw the default view (a measurement, ignored by default).

use crate::results::default_result;
use sepa::charts::{self, Chart, Options};
use sepa::robot::Mode;

/// `cargo test --release --test charts -- --ignored --nocapture draw_time`: median time to draw
/// every chart of the default view (parallel mode, 5 steps × 2 laws × 1001 samples) as SVG text
/// (the native backend; the page's canvas backend does the same work minus the text formatting).
#[test]
#[ignore = "timing, run by hand in release"]
fn draw_time_of_the_default_view() {
    let result = default_result(Mode::Parallel);
    let median = |mut v: Vec<f64>| {
        v.sort_by(f64::total_cmp);
        v[v.len() / 2]
    };
    for (size, scale) in [((900, 420), 1.0), ((1800, 840), 2.0)] {
        let options = Options {
            scale,
            joint: None,
            legend: true,
        };
        let mut svg = Vec::new();
        for _ in 0..50 {
            let t = std::time::Instant::now();
            for chart in Chart::ALL {
                std::hint::black_box(charts::svg(chart, result, size, &options).unwrap());
            }
            svg.push(t.elapsed().as_secs_f64() * 1e3);
        }
        for chart in Chart::ALL {
            let mut v = Vec::new();
            for _ in 0..30 {
                let t = std::time::Instant::now();
                let out = charts::svg(chart, result, size, &options).unwrap();
                v.push(t.elapsed().as_secs_f64() * 1e3);
                if v.len() == 1 {
                    println!(
                        "  {chart}: {} bytes, {} polylines",
                        out.len(),
                        out.matches("<polyline").count()
                    );
                }
            }
            println!("  {chart}: {:.2} ms", median(v));
        }
        println!(
            "{size:?} scale {scale}: all 5 charts into SVG strings, median of 50: {:.2} ms",
            median(svg)
        );
    }
}
