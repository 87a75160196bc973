//! The decimated path against the path through every sample, both in the backend's pixels
//! (as `backend_coord` maps them, which is what plotters draws).
use super::*;
use plotters::coord::ranged1d::AsRangedCoord;
use plotters::coord::Shift;

/// The distance from `p` to the polyline `path` (pixels).
fn to_path(p: (f64, f64), path: &[(i32, i32)]) -> f64 {
    let at = |q: (i32, i32)| (f64::from(q.0), f64::from(q.1));
    path.windows(2)
        .map(|w| {
            let (a, b) = (at(w[0]), at(w[1]));
            let (dx, dy) = (b.0 - a.0, b.1 - a.1);
            let len2 = dx * dx + dy * dy;
            let s = if len2 == 0.0 {
                0.0
            } else {
                (((p.0 - a.0) * dx + (p.1 - a.1) * dy) / len2).clamp(0.0, 1.0)
            };
            (p.0 - a.0 - s * dx).hypot(p.1 - a.1 - s * dy)
        })
        .fold(f64::INFINITY, f64::min)
}

/// The largest distance from any point of polyline `a` (its vertices and points every
/// 0.25 px along its segments) to polyline `b`.
fn farthest(a: &[(i32, i32)], b: &[(i32, i32)]) -> f64 {
    let mut worst: f64 = 0.0;
    for w in a.windows(2) {
        let (p, q) = (w[0], w[1]);
        let len = f64::from(q.0 - p.0).hypot(f64::from(q.1 - p.1));
        let steps = (len * 4.0).ceil().max(1.0) as usize;
        for k in 0..=steps {
            let s = k as f64 / steps as f64;
            let x = f64::from(p.0) + s * f64::from(q.0 - p.0);
            let y = f64::from(p.1) + s * f64::from(q.1 - p.1);
            worst = worst.max(to_path((x, y), b));
        }
    }
    worst
}

/// Decimates `samples` on a `width` × 200 px chart over `x` × `y` and checks the result
/// against the full path both ways; returns (samples drawn, vertices kept).
fn check<X, Y>(width: u32, x: X, y: Y, samples: &[(f64, f64)]) -> (usize, usize)
where
    X: AsRangedCoord,
    Y: AsRangedCoord,
    X::CoordDescType: Ranged<ValueType = f64>,
    Y::CoordDescType: Ranged<ValueType = f64>,
{
    let mut svg = String::new();
    let root: DrawingArea<SVGBackend<'_>, Shift> =
        SVGBackend::with_string(&mut svg, (width, 200)).into_drawing_area();
    let chart = ChartBuilder::on(&root)
        .margin(7)
        .build_cartesian_2d(x, y)
        .unwrap();
    let mut scratch = Scratch::default();
    decimate(&chart, samples.iter().copied(), &mut scratch);
    let full: Vec<(i32, i32)> = samples
        .iter()
        .filter(|p| p.0.is_finite() && p.1.is_finite())
        .map(|&p| chart.backend_coord(&clamp_point(&chart, p)))
        .collect();
    let kept: Vec<(i32, i32)> = scratch
        .points()
        .iter()
        .map(|p| chart.backend_coord(p))
        .collect();
    assert_eq!(
        kept.first(),
        full.first(),
        "the first sample is kept exactly"
    );
    assert_eq!(kept.last(), full.last(), "the last sample is kept exactly");
    let (there, back) = (farthest(&kept, &full), farthest(&full, &kept));
    // Half a device pixel: the simplification's tolerance, the columns' pass being exact.
    assert!(
        there <= 0.5 + 1e-9 && back <= 0.5 + 1e-9,
        "decimated path {there:.3} px from the full path, full path {back:.3} px from it"
    );
    (full.len(), kept.len())
}

/// A lightly damped step response with a 30 % overshoot, sampled like a run (1001 samples
/// over 10 s).
fn response(n: usize) -> Vec<(f64, f64)> {
    (0..n)
        .map(|i| {
            let t = 10.0 * i as f64 / (n - 1) as f64;
            (t, 1.0 - (-0.4 * t).exp() * (3.0 * t).cos())
        })
        .collect()
}

#[test]
fn a_step_response_is_drawn_within_half_a_pixel_with_far_fewer_vertices() {
    let samples = response(1001);
    for width in [180, 457, 914] {
        let (drawn, kept) = check(width, 0.0..10.0, -0.1..1.5, &samples);
        assert_eq!(drawn, 1001);
        // At most four vertices per pixel column, and the smooth tail folds into few.
        assert!(
            kept <= 4 * width as usize && kept < drawn / 2,
            "{width} px: {kept}"
        );
    }
}

#[test]
fn series_on_a_shared_grid_decimate_exactly_as_points_do() {
    // Runs share their time grid: the second and later series reuse its pixel columns. Each
    // must give the very points `decimate` gives, across a change of chart (new frame) and
    // of grid, with non-finite samples in x and in y.
    let mut t: Vec<f64> = (0..1001).map(|i| 10.0 * f64::from(i) / 1000.0).collect();
    let series: Vec<Vec<f64>> = (1..=4)
        .map(|k| {
            let m = f64::from(k);
            t.iter()
                .map(|&t| m * (1.0 - (-0.4 * t).exp() * (3.0 * t).cos()))
                .collect()
        })
        .collect();
    let mut svg = String::new();
    let root: DrawingArea<SVGBackend<'_>, Shift> =
        SVGBackend::with_string(&mut svg, (457, 300)).into_drawing_area();
    let (left, right) = root.split_horizontally(200);
    let mut shared = Scratch::default();
    for (area, y_max) in [(&left, 2.5), (&right, 6.0)] {
        let chart = ChartBuilder::on(area)
            .margin(7)
            .build_cartesian_2d(0.0..10.0, -0.1..y_max)
            .unwrap();
        for ys in &series {
            let mut alone = Scratch::default();
            decimate(&chart, zip(&t, ys), &mut alone);
            decimate_series(&chart, &t, ys, &mut shared);
            assert_eq!(shared.points(), alone.points());
        }
    }
    t[17] = f64::NAN;
    let mut ys = series[1].clone();
    ys[400] = f64::INFINITY;
    let chart = ChartBuilder::on(&left)
        .build_cartesian_2d(0.0..10.0, -0.1..2.5)
        .unwrap();
    let mut alone = Scratch::default();
    decimate(&chart, zip(&t, &ys), &mut alone);
    decimate_series(&chart, &t, &ys, &mut shared);
    assert_eq!(shared.points(), alone.points());
    assert!(alone.points().len() > 10);
}

#[test]
fn a_log_axis_and_clamped_excursions_keep_the_bound() {
    // Ω-like: 1 + exp(-k(...)) over decades, with a spike beyond the range (clamped).
    let samples: Vec<(f64, f64)> = (0..1001)
        .map(|i| {
            let t = 10.0 * i as f64 / 1000.0;
            let v = 1.0 + 50.0 * (-2.0 * t).exp() * (1.0 + (7.0 * t).sin());
            (t, if i == 500 { 1e9 } else { v })
        })
        .collect();
    check(457, 0.0..10.0, (1.0..200.0).log_scale(), &samples);
}

#[test]
fn a_phase_plane_spiral_that_turns_back_and_noise_keep_the_bound() {
    // The spiral's x is not monotone: columns are left and entered again.
    let spiral: Vec<(f64, f64)> = (0..1001)
        .map(|i| {
            let t = 10.0 * i as f64 / 1000.0;
            let r = (-0.3 * t).exp();
            (r * (4.0 * t).cos(), -r * (4.0 * t).sin())
        })
        .collect();
    check(300, -1.1..1.1, -1.1..1.1, &spiral);
    // Deterministic noise, several samples per column, with non-finite samples skipped.
    let mut state = 1u64;
    let noisy: Vec<(f64, f64)> = (0..600)
        .map(|i| {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            let v = (state >> 11) as f64 / (1u64 << 53) as f64;
            let y = if i % 97 == 0 { f64::NAN } else { v };
            (i as f64, y)
        })
        .collect();
    // A band a tenth of the panel tall: several samples per column, short segments.
    check(200, 0.0..600.0, -4.5..5.5, &noisy);
}
