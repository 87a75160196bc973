//! A path drawn with a dash pattern of any length (dash, dot, dash-dot, …): plotters'
//! `DashedPathElement` has one dash and one gap only. The pattern is in device pixels and runs
//! along the whole path, across its vertices, so a decimated curve keeps an even rhythm.

use plotters::element::{Drawable, PointCollection};
use plotters::prelude::*;
use plotters_backend::{BackendCoord, DrawingErrorKind};

/// A path through `points` in `style`, drawn as on/off lengths `pattern` (device pixels,
/// starting with an "on", repeated). A pattern with no positive "on" length draws nothing.
pub struct PatternPath<I: Iterator + Clone> {
    points: I,
    pattern: Vec<i32>,
    style: ShapeStyle,
}

impl<I: Iterator + Clone> PatternPath<I> {
    /// The path through `points`, stroked with `style` in `pattern`.
    pub fn new<I0: IntoIterator<IntoIter = I>>(
        points: I0,
        pattern: Vec<i32>,
        style: ShapeStyle,
    ) -> Self {
        PatternPath {
            points: points.into_iter(),
            pattern,
            style,
        }
    }
}

impl<'a, I: Iterator + Clone> PointCollection<'a, I::Item> for &'a PatternPath<I> {
    type Point = I::Item;
    type IntoIter = I;
    fn point_iter(self) -> I {
        self.points.clone()
    }
}

impl<I0: Iterator + Clone, DB: DrawingBackend> Drawable<DB> for PatternPath<I0> {
    fn draw<I: Iterator<Item = BackendCoord>>(
        &self,
        points: I,
        backend: &mut DB,
        _: (u32, u32),
    ) -> Result<(), DrawingErrorKind<DB::ErrorType>> {
        for piece in pieces(points, &self.pattern) {
            backend.draw_path(piece, &self.style)?;
        }
        Ok(())
    }
}

/// The "on" pieces of the path through `points` under `pattern` (see [`PatternPath`]), each a
/// polyline of at least two points.
pub fn pieces(
    points: impl Iterator<Item = BackendCoord>,
    pattern: &[i32],
) -> Vec<Vec<BackendCoord>> {
    let lengths: Vec<f64> = pattern.iter().map(|&v| f64::from(v.max(0))).collect();
    let mut out = Vec::new();
    if lengths.iter().step_by(2).all(|&v| v <= 0.0) {
        return out;
    }
    let round = |(x, y): (f64, f64)| (x.round() as i32, y.round() as i32);
    let (mut k, mut left) = (0, lengths[0]); // the pattern's entry and what is left of it
    let mut points = points.map(|(x, y)| (f64::from(x), f64::from(y)));
    let Some(mut at) = points.next() else {
        return out;
    };
    let mut piece = vec![round(at)];
    for end in points {
        loop {
            let (dx, dy) = (end.0 - at.0, end.1 - at.1);
            let d = dx.hypot(dy);
            // A vertex exactly at the end of an entry ends that entry (no repeated point).
            if d < left || d == 0.0 {
                left -= d;
                at = end;
                if k % 2 == 0 && d > 0.0 {
                    piece.push(round(at));
                }
                break;
            }
            let t = left / d;
            at = (at.0 + dx * t, at.1 + dy * t);
            if k % 2 == 0 {
                piece.push(round(at));
                if piece.len() > 1 {
                    out.push(std::mem::take(&mut piece));
                }
            } else {
                piece = vec![round(at)];
            }
            k = (k + 1) % lengths.len();
            left = lengths[k];
        }
    }
    if k % 2 == 0 && piece.len() > 1 {
        out.push(piece);
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_line_is_cut_into_the_patterns_pieces() {
        // 0..30 along x under dash 6, gap 2, dot 1, gap 2 (11 px a period).
        let got = pieces([(0, 0), (30, 0)].into_iter(), &[6, 2, 1, 2]);
        let spans: Vec<(i32, i32)> = got.iter().map(|p| (p[0].0, p[p.len() - 1].0)).collect();
        // The last "on" starts at 30, the path's end: a single point, not drawn.
        assert_eq!(spans, vec![(0, 6), (8, 9), (11, 17), (19, 20), (22, 28)]);
    }

    #[test]
    fn the_pattern_runs_on_across_vertices() {
        // An L: 4 px right then 4 px down, dash 6 gap 10: one dash bending round the corner.
        let got = pieces([(0, 0), (4, 0), (4, 4)].into_iter(), &[6, 10]);
        assert_eq!(got, vec![vec![(0, 0), (4, 0), (4, 2)]]);
    }

    #[test]
    fn a_vertex_where_a_dash_ends_is_not_repeated() {
        // Dash 4 gap 2 from (0, 0): the first dash ends exactly at the vertex (4, 0).
        let got = pieces([(0, 0), (4, 0), (4, 6)].into_iter(), &[4, 2]);
        assert_eq!(got, vec![vec![(0, 0), (4, 0)], vec![(4, 2), (4, 6)]]);
    }

    #[test]
    fn a_pattern_without_ink_draws_nothing() {
        assert!(pieces([(0, 0), (9, 9)].into_iter(), &[0, 3]).is_empty());
    }
}
