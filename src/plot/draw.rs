//! Drawing a computed [`Figure`] with plotters: raster, notches, trajectory, axes, legend.

use super::*;

impl Figure {
    pub(super) fn draw<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
    ) -> Result<(), PlotError> {
        let p = self.frame.plot;
        let (pl, pt) = (p.left as i32, p.top as i32);
        let (pr, pb) = (pl + p.width as i32, pt + p.height as i32);
        let mut chart = raster_area(root, self.frame.window, p, RIGHT, &self.frame.raster)?;

        // Notches: hatch, then outline.
        for n in &self.notches {
            for seg in &n.hatch {
                root.draw(&PathElement::new(
                    vec![px(seg[0]), px(seg[1])],
                    NOTCH.stroke_width(1),
                ))
                .map_err(draw_err)?;
            }
            if n.outline.len() >= 3 {
                let mut pts: Vec<(i32, i32)> = n.outline.iter().map(|&q| px(q)).collect();
                pts.push(pts[0]);
                root.draw(&PathElement::new(
                    pts,
                    NOTCH.stroke_width(NOTCH_OUTLINE_WIDTH),
                ))
                .map_err(draw_err)?;
            }
        }

        // The trajectory, dashed.
        for line in &self.trajectory {
            let pts: Vec<(i32, i32)> = line.iter().map(|&q| px(q)).collect();
            root.draw(&DashedPathElement::new(
                pts,
                9,
                6,
                TRAJECTORY.stroke_width(2),
            ))
            .map_err(draw_err)?;
        }

        // Transition points.
        for &tp in &self.transition_points {
            root.draw(&Circle::new(
                px(self.to_pixel(tp)),
                DOT_RADIUS,
                TRANSITION.filled(),
            ))
            .map_err(draw_err)?;
        }

        // Frame, axes, title.
        root.draw(&Rectangle::new([(pl, pt), (pr, pb)], BLACK.stroke_width(1)))
            .map_err(draw_err)?;
        axes_and_title(root, &mut chart, &self.title, p, ("xo", "yo"), 8)?;

        self.draw_legend(root, pr + 18, pt + 8)
    }

    /// The legend, top left corner at `(lx, ty)`: a swatch and a label per kind of mark.
    pub(super) fn draw_legend<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        lx: i32,
        ty: i32,
    ) -> Result<(), PlotError> {
        let entries = [
            "unsafe region",
            "safe region",
            "trajectory",
            "transition point",
            "notch",
        ];
        legend_rows(root, (lx, ty), 19, &entries, |k, a, b| {
            let (lx, y) = a;
            let (sw, sh) = (b.0 - a.0, b.1 - a.1);
            match k {
                0 | 1 => {
                    let c = if k == 0 { UNSAFE } else { SAFE };
                    root.draw(&Rectangle::new([a, b], c.filled()))
                        .map_err(draw_err)?;
                    root.draw(&Rectangle::new([a, b], BLACK.stroke_width(1)))
                        .map_err(draw_err)?;
                }
                2 => {
                    root.draw(&DashedPathElement::new(
                        vec![(lx, y + sh / 2), (lx + sw, y + sh / 2)],
                        9,
                        6,
                        TRAJECTORY.stroke_width(2),
                    ))
                    .map_err(draw_err)?;
                }
                3 => {
                    root.draw(&Circle::new(
                        (lx + sw / 2, y + sh / 2),
                        DOT_RADIUS,
                        TRANSITION.filled(),
                    ))
                    .map_err(draw_err)?;
                }
                _ => {
                    // Hatch lines of the legend swatch, then its frame (a rectangle, so that
                    // notch outlines stay the only closed red paths).
                    let sq = [
                        (a.0 as f64, a.1 as f64),
                        (b.0 as f64, a.1 as f64),
                        (b.0 as f64, b.1 as f64),
                        (a.0 as f64, b.1 as f64),
                    ];
                    for seg in hatch(&sq) {
                        root.draw(&PathElement::new(
                            vec![px(seg[0]), px(seg[1])],
                            NOTCH.stroke_width(1),
                        ))
                        .map_err(draw_err)?;
                    }
                    root.draw(&Rectangle::new(
                        [a, b],
                        NOTCH.stroke_width(NOTCH_OUTLINE_WIDTH),
                    ))
                    .map_err(draw_err)?;
                }
            }
            Ok(())
        })
    }
}

/// The rows of a legend, top left corner at `(lx, ty)`: for each label, `swatch(k, a, b)`
/// draws row `k`'s swatch in the box from `a` to `b` (pixels), and the label follows it.
pub(super) fn legend_rows<DB: DrawingBackend, S: AsRef<str>>(
    root: &DrawingArea<DB, Shift>,
    (lx, ty): (i32, i32),
    font_size: u32,
    labels: &[S],
    mut swatch: impl FnMut(usize, (i32, i32), (i32, i32)) -> Result<(), PlotError>,
) -> Result<(), PlotError> {
    use plotters::style::text_anchor::{HPos, Pos, VPos};
    let text = ("sans-serif", font_size).into_font();
    let row = 26;
    let (sw, sh) = (26, 14);
    for (k, label) in labels.iter().enumerate() {
        let y = ty + row * k as i32;
        swatch(k, (lx, y), (lx + sw, y + sh))?;
        root.draw(&Text::new(
            label.as_ref().to_string(),
            (lx + sw + 10, y + sh / 2),
            text.clone()
                .into_text_style(root)
                .pos(Pos::new(HPos::Left, VPos::Center)),
        ))
        .map_err(draw_err)?;
    }
    Ok(())
}

/// The chart of `window` with its plot area exactly at `p` (`right` pixels left for the
/// legend), on a white picture, with `raster` drawn: the safe colour under the whole plot
/// area, unsafe runs above it.
pub(super) fn raster_area<'a, DB: DrawingBackend>(
    root: &'a DrawingArea<DB, Shift>,
    window: [f64; 4],
    p: PixelRect,
    right: u32,
    raster: &Raster,
) -> Result<Chart<'a, DB>, PlotError> {
    root.fill(&WHITE).map_err(draw_err)?;
    let [x0, x1, y0, y1] = window;
    let (pl, pt) = (p.left as i32, p.top as i32);
    let (pr, pb) = (pl + p.width as i32, pt + p.height as i32);
    let chart = ChartBuilder::on(root)
        .margin_top(TOP)
        .margin_right(right)
        .x_label_area_size(BOTTOM)
        .y_label_area_size(LEFT)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(draw_err)?;
    let (xr, yr) = chart.plotting_area().get_pixel_range();
    if xr != (pl..pr) || yr != (pt..pb) {
        return Err(PlotError::Draw(format!(
            "plot area at {xr:?} x {yr:?}, expected {:?} x {:?}",
            pl..pr,
            pt..pb
        )));
    }
    root.draw(&Rectangle::new([(pl, pt), (pr, pb)], SAFE.filled()))
        .map_err(draw_err)?;
    for (row, a, b, rows) in raster.unsafe_rects() {
        let (r, a, b, n) = (row as i32, a as i32, b as i32, rows as i32);
        root.draw(&Rectangle::new(
            [(pl + a, pt + r), (pl + b, pt + r + n)],
            UNSAFE.filled(),
        ))
        .map_err(draw_err)?;
    }
    Ok(chart)
}

/// A chart in data coordinates.
pub(super) type Chart<'a, DB> = ChartContext<
    'a,
    DB,
    Cartesian2d<plotters::coord::types::RangedCoordf64, plotters::coord::types::RangedCoordf64>,
>;

/// The axes of `chart` (ticks, `n_labels` labels per axis, the axis names `desc`) and the
/// title centred above the plot area `p`.
pub(super) fn axes_and_title<DB: DrawingBackend>(
    root: &DrawingArea<DB, Shift>,
    chart: &mut Chart<'_, DB>,
    title: &str,
    p: PixelRect,
    desc: (&str, &str),
    n_labels: usize,
) -> Result<(), PlotError> {
    let (pl, pt) = (p.left as i32, p.top as i32);
    let fmt = |v: &f64| tick_label(*v);
    chart
        .configure_mesh()
        .disable_mesh()
        .x_labels(n_labels)
        .y_labels(n_labels)
        .x_desc(desc.0)
        .y_desc(desc.1)
        .label_style(("sans-serif", 20))
        .axis_desc_style(("sans-serif", 22))
        .x_label_formatter(&fmt)
        .y_label_formatter(&fmt)
        .draw()
        .map_err(draw_err)?;
    root.draw(&Text::new(
        title.to_string(),
        (pl + p.width as i32 / 2, pt / 2),
        ("sans-serif", 28).into_font().into_text_style(root).pos(
            plotters::style::text_anchor::Pos::new(
                plotters::style::text_anchor::HPos::Center,
                plotters::style::text_anchor::VPos::Center,
            ),
        ),
    ))
    .map_err(draw_err)?;
    Ok(())
}

/// A picture drawn by plotters on any backend.
pub(super) trait Picture {
    /// The picture's size, pixels.
    fn size(&self) -> (u32, u32);
    /// Draw the whole picture on `root`.
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError>;
}

/// A picture as an SVG document.
pub(super) fn svg_of(pic: &impl Picture) -> Result<String, PlotError> {
    register_font();
    let mut out = String::new();
    {
        let root = SVGBackend::with_string(&mut out, pic.size()).into_drawing_area();
        pic.draw_on(&root)?;
        root.present().map_err(draw_err)?;
    }
    Ok(out)
}

/// A picture as a PNG file (8-bit RGB).
pub(super) fn png_of(pic: &impl Picture) -> Result<Vec<u8>, PlotError> {
    register_font();
    let (w, h) = pic.size();
    let mut buf = vec![255u8; (w * h * 3) as usize];
    {
        let root = BitMapBackend::with_buffer(&mut buf, (w, h)).into_drawing_area();
        pic.draw_on(&root)?;
        root.present().map_err(draw_err)?;
    }
    encode_png(w, h, &buf)
}

/// Register the embedded font as `sans-serif` (once per process).
pub(super) fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid font: a failure here only loses the text of PNGs.
        let _ =
            plotters::style::register_font("sans-serif", FontStyle::Normal, ttf_noto_sans::REGULAR);
    });
}

pub(super) fn draw_err<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// Round a pixel position.
pub(super) fn px((x, y): (f64, f64)) -> (i32, i32) {
    (x.round() as i32, y.round() as i32)
}

/// A tick label: at most 4 decimals, no trailing zeros, no `-0`.
pub(super) fn tick_label(v: f64) -> String {
    let s = format!("{v:.4}");
    let s = if s.contains('.') {
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        s
    };
    if s == "-0" {
        "0".to_string()
    } else {
        s
    }
}
