//! The page's plotters backend: a `<canvas>` 2D context that strokes every run of paths in one
//! style as one canvas path.
//!
//! plotters draws a curve as one `draw_path`, a dashed curve as one `draw_path` per dash and a
//! grid as one `draw_line` per line; plotters-canvas turns each of those into `beginPath`, a
//! colour string parsed by the canvas, `lineWidth`, the points and `stroke`: with 20 steps under
//! both laws, about 1400 strokes per chart. Here consecutive paths and lines of one colour and
//! width are appended to one open canvas path (`moveTo` starts each) and stroked once, when the
//! style changes, before anything else is drawn (a fill, a text, a circle) and at the end (on
//! [`DrawingBackend::present`] or when the backend is dropped), so the painter's order of the
//! figure is kept. The fill and stroke styles and the font are set only when they change.
//!
//! The pixels are those of separate strokes for opaque colours (the charts' curves, axes and
//! grid); where one batch's segments overlap in a translucent colour they are painted once
//! instead of darkening each other. Coordinates are canvas pixels (device pixels), as
//! plotters-canvas's.

use js_sys::JSON;
use plotters_backend::text_anchor::{HPos, VPos};
use plotters_backend::{
    BackendColor, BackendCoord, BackendStyle, BackendTextStyle, DrawingBackend, DrawingErrorKind,
    FontTransform,
};
use wasm_bindgen::{JsCast, JsValue};
use web_sys::{CanvasRenderingContext2d, HtmlCanvasElement, OffscreenCanvasRenderingContext2d};

/// A canvas call that threw (its JSON).
#[derive(Debug)]
pub struct CanvasError(String);

impl std::fmt::Display for CanvasError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "canvas error: {}", self.0)
    }
}

impl std::error::Error for CanvasError {}

fn error_cast(e: JsValue) -> DrawingErrorKind<CanvasError> {
    DrawingErrorKind::DrawingError(CanvasError(
        JSON::stringify(&e)
            .map(|s| String::from(&s))
            .unwrap_or_else(|_| "unknown".into()),
    ))
}

/// A colour as the canvas reads it.
fn css(color: BackendColor) -> String {
    let (r, g, b) = color.rgb;
    format!("rgba({r},{g},{b},{})", color.alpha)
}

/// The key of a stroke style: colour, alpha bits, width.
type StrokeKey = ((u8, u8, u8), u64, u32);

fn stroke_key(style: &impl BackendStyle) -> StrokeKey {
    let c = style.color();
    (c.rgb, c.alpha.to_bits(), style.stroke_width())
}

/// A plotters backend on a canvas's 2D context with batched strokes (see the module doc).
pub struct BatchedCanvas {
    canvas: HtmlCanvasElement,
    context: CanvasRenderingContext2d,
    /// The style of the open path, when one is open.
    open: Option<StrokeKey>,
    stroke: Option<StrokeKey>,
    fill: Option<String>,
    font: Option<String>,
}

impl BatchedCanvas {
    /// The backend of `canvas`, or `None` when it has no 2D context.
    ///
    /// `canvas` may also be an `OffscreenCanvas` (in a worker): its 2D context has the methods
    /// and properties used here under the same names, and wasm-bindgen calls them by name.
    pub fn new(canvas: HtmlCanvasElement) -> Option<Self> {
        let context = canvas.get_context("2d").ok()??;
        if !(context.is_instance_of::<CanvasRenderingContext2d>()
            || context.is_instance_of::<OffscreenCanvasRenderingContext2d>())
        {
            return None;
        }
        let context: CanvasRenderingContext2d = context.unchecked_into();
        Some(BatchedCanvas {
            canvas,
            context,
            open: None,
            stroke: None,
            fill: None,
            font: None,
        })
    }

    /// Strokes the open path, if any.
    fn flush(&mut self) {
        if self.open.take().is_some() {
            self.context.stroke();
        }
    }

    /// Makes `style` the open path's style: strokes the open path if its style differs, sets the
    /// stroke style and begins a new path.
    fn open_path(&mut self, style: &impl BackendStyle) {
        let key = stroke_key(style);
        if self.open == Some(key) {
            return;
        }
        self.flush();
        self.set_stroke(style);
        self.context.begin_path();
        self.open = Some(key);
    }

    fn set_stroke(&mut self, style: &impl BackendStyle) {
        let key = stroke_key(style);
        if self.stroke != Some(key) {
            self.context.set_stroke_style_str(&css(style.color()));
            self.context.set_line_width(f64::from(style.stroke_width()));
            self.stroke = Some(key);
        }
    }

    fn set_fill(&mut self, color: BackendColor) {
        let colour = css(color);
        if self.fill.as_deref() != Some(colour.as_str()) {
            self.context.set_fill_style_str(&colour);
            self.fill = Some(colour);
        }
    }

    /// Adds `start` and then a line to each point of `rest` to the current path (a polyline's
    /// stroke and a polygon's fill trace their points alike).
    fn trace(&self, start: BackendCoord, rest: impl Iterator<Item = BackendCoord>) {
        self.context.move_to(f64::from(start.0), f64::from(start.1));
        for next in rest {
            self.context.line_to(f64::from(next.0), f64::from(next.1));
        }
    }
}

impl Drop for BatchedCanvas {
    fn drop(&mut self) {
        self.flush();
    }
}

impl DrawingBackend for BatchedCanvas {
    type ErrorType = CanvasError;

    fn get_size(&self) -> (u32, u32) {
        (self.canvas.width(), self.canvas.height())
    }

    fn ensure_prepared(&mut self) -> Result<(), DrawingErrorKind<CanvasError>> {
        Ok(())
    }

    fn present(&mut self) -> Result<(), DrawingErrorKind<CanvasError>> {
        self.flush();
        Ok(())
    }

    fn draw_pixel(
        &mut self,
        point: BackendCoord,
        color: BackendColor,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if color.alpha == 0.0 {
            return Ok(());
        }
        self.flush();
        self.set_fill(color);
        self.context
            .fill_rect(f64::from(point.0), f64::from(point.1), 1.0, 1.0);
        Ok(())
    }

    fn draw_line<S: BackendStyle>(
        &mut self,
        from: BackendCoord,
        to: BackendCoord,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        // A horizontal or vertical line moves half a pixel to cover whole pixels, as in
        // plotters-canvas.
        let (mut a, mut b) = ((from.0 as f64, from.1 as f64), (to.0 as f64, to.1 as f64));
        if a.0 == b.0 {
            a.0 -= 0.5;
            b.0 -= 0.5;
        }
        if a.1 == b.1 {
            a.1 -= 0.5;
            b.1 -= 0.5;
        }
        self.open_path(style);
        self.context.move_to(a.0, a.1);
        self.context.line_to(b.0, b.1);
        Ok(())
    }

    fn draw_rect<S: BackendStyle>(
        &mut self,
        upper_left: BackendCoord,
        bottom_right: BackendCoord,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.flush();
        let (x, y) = (f64::from(upper_left.0), f64::from(upper_left.1));
        let (w, h) = (
            f64::from(bottom_right.0 - upper_left.0),
            f64::from(bottom_right.1 - upper_left.1),
        );
        if fill {
            self.set_fill(style.color());
            self.context.fill_rect(x, y, w, h);
        } else {
            self.set_stroke(style);
            self.context.stroke_rect(x, y, w, h);
        }
        Ok(())
    }

    fn draw_path<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        let mut path = path.into_iter();
        if let Some(start) = path.next() {
            self.open_path(style);
            self.trace(start, path);
        }
        Ok(())
    }

    fn fill_polygon<S: BackendStyle, I: IntoIterator<Item = BackendCoord>>(
        &mut self,
        path: I,
        style: &S,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.flush();
        let mut path = path.into_iter();
        self.context.begin_path();
        if let Some(start) = path.next() {
            self.set_fill(style.color());
            self.trace(start, path);
            self.context.close_path();
        }
        self.context.fill();
        Ok(())
    }

    fn draw_circle<S: BackendStyle>(
        &mut self,
        center: BackendCoord,
        radius: u32,
        style: &S,
        fill: bool,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        if style.color().alpha == 0.0 {
            return Ok(());
        }
        self.flush();
        if fill {
            self.set_fill(style.color());
        } else {
            self.set_stroke(style);
        }
        self.context.begin_path();
        self.context
            .arc(
                f64::from(center.0),
                f64::from(center.1),
                f64::from(radius),
                0.0,
                std::f64::consts::TAU,
            )
            .map_err(error_cast)?;
        if fill {
            self.context.fill();
        } else {
            self.context.stroke();
        }
        Ok(())
    }

    fn draw_text<S: BackendTextStyle>(
        &mut self,
        text: &str,
        style: &S,
        pos: BackendCoord,
    ) -> Result<(), DrawingErrorKind<CanvasError>> {
        let color = style.color();
        if color.alpha == 0.0 {
            return Ok(());
        }
        self.flush();
        let degree = match style.transform() {
            FontTransform::None => 0.0,
            FontTransform::Rotate90 => 90.0,
            FontTransform::Rotate180 => 180.0,
            FontTransform::Rotate270 => 270.0,
        } / 180.0
            * std::f64::consts::PI;
        let (mut x, mut y) = (pos.0, pos.1);
        if degree != 0.0 {
            self.context.save();
            self.context
                .translate(f64::from(x), f64::from(y))
                .map_err(error_cast)?;
            self.context.rotate(degree).map_err(error_cast)?;
            (x, y) = (0, 0);
        }
        self.context.set_text_baseline(match style.anchor().v_pos {
            VPos::Top => "top",
            VPos::Center => "middle",
            VPos::Bottom => "bottom",
        });
        self.context.set_text_align(match style.anchor().h_pos {
            HPos::Left => "start",
            HPos::Right => "end",
            HPos::Center => "center",
        });
        self.set_fill(color);
        let font = format!(
            "{} {}px {}",
            style.style().as_str(),
            style.size(),
            style.family().as_str()
        );
        if self.font.as_deref() != Some(font.as_str()) {
            self.context.set_font(&font);
            self.font = Some(font);
        }
        self.context
            .fill_text(text, f64::from(x), f64::from(y))
            .map_err(error_cast)?;
        if degree != 0.0 {
            // restore() brings back the fill and font from before the rotation: forget them.
            self.context.restore();
            (self.fill, self.font) = (None, None);
        }
        Ok(())
    }
}
