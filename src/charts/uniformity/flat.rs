//! The linkage's flat configurations on the uniformity map: their dashed lines and labels,
//! placed so that no two labels overlap.

use super::*;

/// The linkage's flat configurations d0 = −π, 0, π (s = |sin d0| = 0, SPEC §9) with their labels.
pub const FLAT: [(f64, &str); 3] = [
    (-std::f64::consts::PI, "folded"),
    (0.0, "flat: stretched"),
    (std::f64::consts::PI, "folded"),
];

/// Draws [`FLAT`]'s lines (white, dashed) across a map and labels each at the top, white on a
/// dark backing so that it reads on any colour of the scale; returns the labels drawn.
///
/// A label sits to the right of its line, else to its left, kept inside the map; it is drawn
/// only where its box meets no label already placed (the stretched configuration's first, then
/// the folded ones). Where the full labels do not all fit, "flat: stretched" becomes "stretched"
/// if more labels fit so. A narrow map (a phone's) thus shows fewer or shorter labels, never two
/// over each other.
pub(super) fn flat_marks<DB, Y>(
    chart: &ChartContext<'_, DB, Cartesian2d<style::Ticked<RangedCoordf64>, Y>>,
    sizes: &Sizes,
    mode: crate::robot::Mode,
) -> Result<Vec<MapLabel>, ChartError>
where
    DB: DrawingBackend,
    Y: Ranged<ValueType = f64>,
{
    let (x, y) = (chart.x_range(), chart.y_range());
    let plot = chart.plotting_area();
    let (columns, _) = plot.get_pixel_range();
    let stroke = style::Stroke {
        color: WHITE,
        width: 1.5,
        dash: Dash::Dashed,
    };
    let font = sizes.font(10.0);
    let pad = sizes.px(2.0);
    let gap = sizes.px(3.0);
    let height = font.round() as i32 + 2 * pad;
    // The labels' places first, the stretched configuration's (d0 = 0) before the folded ones:
    // its label is the one kept when room is short.
    let place = |short: bool| {
        let mut placed: [Option<MapLabel>; 3] = [None, None, None];
        for i in [1, 0, 2] {
            let (d0, label) = FLAT[i];
            if !(x.start..=x.end).contains(&d0) {
                continue;
            }
            // The arm's d0 is its elbow angle q2: stretched at 0, folded at ±π.
            let text = match (mode, label, short) {
                (_, "flat: stretched", true) | (crate::robot::Mode::Arm, "flat: stretched", _) => {
                    "stretched"
                }
                (_, label, _) => label,
            };
            let width = style::text_width(text, font) + 2 * pad;
            // A map narrower than the label shows the line alone.
            if columns.end - columns.start < width {
                continue;
            }
            let (column, row) = chart.backend_coord(&(d0, y.end));
            // To the right of the line, or to its left near the right edge; then the other side.
            let (right, left) = (column + gap, column - gap - width);
            let sides = if right + width > columns.end {
                [left, right]
            } else {
                [right, left]
            };
            placed[i] = sides
                .map(|side| side.clamp(columns.start, columns.end - width))
                .into_iter()
                .map(|side| MapLabel {
                    text: text.to_string(),
                    x: side..side + width,
                    y: row + gap..row + gap + height,
                })
                .find(|candidate| {
                    placed.iter().flatten().all(|other| {
                        candidate.x.end + pad <= other.x.start
                            || other.x.end + pad <= candidate.x.start
                    })
                });
        }
        placed
    };
    // The full labels; where they leave one out, the short ones if those keep the stretched
    // configuration's label where the full ones do not, or fit more labels.
    let score = |p: &[Option<MapLabel>; 3]| (p[1].is_some(), p.iter().flatten().count());
    let full = place(false);
    let shown = FLAT
        .iter()
        .filter(|(d0, _)| (x.start..=x.end).contains(d0))
        .count();
    let placed = if full.iter().flatten().count() < shown {
        let short = place(true);
        if score(&short) > score(&full) {
            short
        } else {
            full
        }
    } else {
        full
    };
    for ((d0, _), label) in FLAT.into_iter().zip(&placed) {
        if !(x.start..=x.end).contains(&d0) {
            continue;
        }
        style::draw_points(chart, sizes, &[(d0, y.start), (d0, y.end)], stroke)?;
        let Some(label) = label else { continue };
        // Drawn at offsets from the top of the line (the backend's pixels).
        let (column, row) = chart.backend_coord(&(d0, y.end));
        let (left, top) = (label.x.start - column, label.y.start - row);
        plot.draw(
            &(EmptyElement::at((d0, y.end))
                + Rectangle::new(
                    [(left, top), (label.x.end - column, label.y.end - row)],
                    style::INK.mix(0.6).filled(),
                )
                + Text::new(
                    label.text.clone(),
                    (left + pad, top + pad),
                    sizes
                        .text(10.0, &WHITE)
                        .pos(Pos::new(HPos::Left, VPos::Top)),
                )),
        )?;
    }
    Ok(placed.into_iter().flatten().collect())
}
