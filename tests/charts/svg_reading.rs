//! Reading an SVG back: tags, attributes, texts with their styles, polyline points, and the
//! pixel ↔ data maps from the tick labels.

use sepa::charts::style;

/// The value of attribute `name` in one tag's text.
pub fn attr<'a>(tag: &'a str, name: &str) -> Option<&'a str> {
    let key = format!(" {name}=\"");
    let start = tag.find(&key)? + key.len();
    let len = tag[start..].find('"')?;
    Some(&tag[start..start + len])
}

/// Every element `<name ...>` as its tag text.
pub fn tags<'a>(svg: &'a str, name: &str) -> Vec<&'a str> {
    let open = format!("<{name} ");
    svg.match_indices(&open)
        .map(|(i, _)| &svg[i..i + svg[i..].find('>').unwrap()])
        .collect()
}

/// (x, y, anchor, content) of every `<text>`.
pub fn texts(svg: &str) -> Vec<(f64, f64, String, String)> {
    svg.match_indices("<text ")
        .map(|(i, _)| {
            let rest = &svg[i..];
            let tag_end = rest.find('>').unwrap();
            let tag = &rest[..tag_end];
            let body = &rest[tag_end + 1..rest.find("</text>").unwrap()];
            (
                attr(tag, "x").unwrap().parse().unwrap(),
                attr(tag, "y").unwrap().parse().unwrap(),
                attr(tag, "text-anchor").unwrap().to_string(),
                body.trim().to_string(),
            )
        })
        .collect()
}

pub fn points(tag: &str) -> Vec<(f64, f64)> {
    attr(tag, "points")
        .unwrap()
        .split_whitespace()
        .map(|p| {
            let (x, y) = p.split_once(',').unwrap();
            (x.parse().unwrap(), y.parse().unwrap())
        })
        .collect()
}

pub fn tick_value(s: &str) -> Option<f64> {
    s.replace('−', "-").parse().ok()
}

/// A linear map pixel → data fitted through the first and last tick (pixel, value).
pub fn fit(ticks: &[(f64, f64)]) -> impl Fn(f64) -> f64 {
    assert!(ticks.len() >= 2, "need two ticks, got {ticks:?}");
    let (p0, v0) = ticks[0];
    let (p1, v1) = ticks[ticks.len() - 1];
    let slope = (v1 - v0) / (p1 - p0);
    move |p| v0 + (p - p0) * slope
}

/// Pixel → data maps of a one-panel chart from its tick labels: x ticks are centred under the
/// plot, y ticks right-aligned beside it.
pub fn axes_maps(svg: &str) -> (impl Fn(f64) -> f64, impl Fn(f64) -> f64) {
    let texts = texts(svg);
    let mut x_ticks: Vec<(f64, f64)> = Vec::new();
    let mut y_ticks: Vec<(f64, f64)> = Vec::new();
    let bottom = texts
        .iter()
        .filter(|t| t.2 == "middle" && tick_value(&t.3).is_some())
        .map(|t| t.1)
        .fold(f64::NEG_INFINITY, f64::max);
    for (x, y, anchor, body) in &texts {
        if let Some(v) = tick_value(body) {
            if anchor == "middle" && *y == bottom {
                x_ticks.push((*x, v));
            } else if anchor == "end" {
                y_ticks.push((*y, v));
            }
        }
    }
    (fit(&x_ticks), fit(&y_ticks))
}

pub fn hex(c: plotters::style::RGBColor) -> String {
    format!("#{:02X}{:02X}{:02X}", c.0, c.1, c.2)
}

/// Every `<text>` as (x, y, anchor, font size, bold, rotated, content with entities decoded).
#[allow(clippy::type_complexity)]
pub fn styled_texts(svg: &str) -> Vec<(f64, f64, String, f64, bool, bool, String)> {
    svg.match_indices("<text ")
        .map(|(i, _)| {
            let rest = &svg[i..];
            let tag_end = rest.find('>').unwrap();
            let tag = &rest[..tag_end];
            let body = rest[tag_end + 1..rest.find("</text>").unwrap()]
                .trim()
                .replace("&lt;", "<")
                .replace("&gt;", ">")
                .replace("&amp;", "&");
            (
                attr(tag, "x").unwrap().parse().unwrap(),
                attr(tag, "y").unwrap().parse().unwrap(),
                attr(tag, "text-anchor").unwrap().to_string(),
                attr(tag, "font-size").unwrap().parse().unwrap(),
                attr(tag, "font-weight") == Some("bold"),
                attr(tag, "transform").is_some(),
                body,
            )
        })
        .collect()
}

/// Where a text of [`styled_texts`] (`x, y, anchor, font, bold, rotated, body`) spans along its
/// own direction in a figure of `w` × `h` px, by the layout's generous width estimate: (from, to)
/// in px, and the figure's extent that way.
pub fn span(
    (x, y, anchor, font, bold, rotated, body): &(f64, f64, String, f64, bool, bool, String),
    (w, h): (u32, u32),
) -> (f64, f64, u32) {
    let width = style::text_width(body, *font) as f64 * if *bold { 1.1 } else { 1.0 };
    let (centre, limit) = if *rotated { (*y, h) } else { (*x, w) };
    let (from, to) = match anchor.as_str() {
        "start" => (centre, centre + width),
        "end" => (centre - width, centre),
        _ => (centre - width / 2.0, centre + width / 2.0),
    };
    (from, to, limit)
}

/// Asserts that every text of `svg` (a figure of `w` × `h` px) lies inside it, by the layout's
/// own generous width estimates.
pub fn assert_texts_inside(svg: &str, (w, h): (u32, u32), what: &str) {
    let texts = styled_texts(svg);
    assert!(texts.len() > 5, "{what}: {} texts", texts.len());
    for text in texts {
        let (from, to, limit) = span(&text, (w, h));
        let (x, y, _, _, _, rotated, body) = text;
        assert!(
            from >= -0.5 && to <= limit as f64 + 0.5,
            "{what}: {body:?} spans {from:.0}..{to:.0} of {limit}"
        );
        let across = if rotated { x } else { y };
        let other = if rotated { w } else { h };
        assert!(
            (0.0..=other as f64).contains(&across),
            "{what}: {body:?} at {across} of {other}"
        );
    }
}
