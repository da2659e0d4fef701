//! `corners plot`: pictures of an unsafe region in the style of the active-corners paper's
//! Figures 1, 9 and 10.
//!
//! What is drawn, bottom to top:
//! - the **raster**: the plot area is cut into one cell per pixel, and each cell is unsafe
//!   (grey) or safe (light green) by `region.formula` evaluated at the cell's centre, exactly
//!   as `corners check` would answer for that point. In SVG the unsafe cells are emitted as
//!   rectangles, one per run of a row, runs repeated in consecutive rows merged into one;
//! - the **notches**: the effective polygon placed at each notch point, outlined and hatched
//!   in red (Figs. 9, 10);
//! - the **trajectory**, dashed purple (Figs. 1, 9, 10), each piece sampled densely within the
//!   window (unbounded pieces are simply clipped to it);
//! - the **transition points** as black dots;
//! - axes with ticks and the labels `xo`, `yo`, a title (the spec's file name) and a legend.
//!
//! The same [`Figure`] renders to SVG (plotters' SVG backend: text stays `<text>`, the output
//! is deterministic) and to PNG (plotters' bitmap backend into an RGB buffer, encoded by the
//! `png` crate). The bitmap backend needs glyphs for its text: plotters is built without its
//! default features (which pull system font libraries) and with `ab_glyph`, and the Noto Sans
//! Regular font embedded by the `ttf-noto-sans` crate is registered as `sans-serif`, so PNGs
//! carry their labels on any machine, fonts installed or not.
//!
//! ```
//! use corners::plot::Figure;
//! let spec = corners::lang::parse(
//!     "vehicle rectangle(2, 2)\ntrajectory\n    y = 0 for 0 <= x <= 4\n",
//!     "bar.corners",
//! )
//! .unwrap();
//! let region = corners::region::generate(&spec).unwrap();
//! let fig = Figure::new(&spec, &region, None).unwrap();
//! // The raster is the formula at the cell centres.
//! let (x, y) = fig.cell_centre(fig.raster.width / 2, fig.raster.height / 2);
//! assert_eq!(fig.raster.get(fig.raster.width / 2, fig.raster.height / 2),
//!            region.formula.eval(&[("xo", x), ("yo", y)]).unwrap());
//! assert!(fig.svg().unwrap().contains("<svg"));
//! ```

use crate::expr::Expr;
use crate::lang::{Axis, Piece, Spec};
use crate::region::Region;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

/// Pixels of the plot area's longer side (a window wider than tall is this wide).
const PLOT_SIDE: u32 = 600;
/// The plot area's shorter side is never smaller than this (equal aspect is given up then).
const PLOT_MIN: u32 = 160;
/// Room left of the plot area: y tick labels and `yo`.
const LEFT: u32 = 72;
/// Room right of the plot area: the legend.
const RIGHT: u32 = 190;
/// Room above: the title.
const TOP: u32 = 44;
/// Room below: x tick labels and `xo`.
const BOTTOM: u32 = 56;

/// Unsafe cells.
pub const UNSAFE: RGBColor = RGBColor(176, 176, 188);
/// Safe cells (light green, as Fig. 1's safe region).
pub const SAFE: RGBColor = RGBColor(206, 236, 198);
/// The trajectory (dashed).
pub const TRAJECTORY: RGBColor = RGBColor(128, 0, 128);
/// Notch outlines and hatching.
pub const NOTCH: RGBColor = RGBColor(214, 0, 0);
/// Transition-point dots.
pub const TRANSITION: RGBColor = RGBColor(0, 0, 0);

/// Stroke width of notch outlines (hatch lines are 1 pixel wide).
const NOTCH_OUTLINE_WIDTH: u32 = 2;
/// Distance between hatch lines, pixels.
const HATCH_SPACING: f64 = 7.0;
/// Radius of a transition-point dot, pixels.
const DOT_RADIUS: i32 = 4;
/// Samples per trajectory piece within the window.
const PIECE_SAMPLES: usize = 2000;

/// Why a plot could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The region still has symbolic parameters: every parameter needs a value to be drawn.
    #[error("unset parameters: {} (use --set NAME=VALUE)", .0.join(", "))]
    Unset(Vec<String>),
    /// The window is empty, inverted or not finite.
    #[error("bad window {0:?}: need finite XMIN < XMAX and YMIN < YMAX")]
    Window([f64; 4]),
    /// A number of the region (a polygon vertex, a notch point) or the formula could not be
    /// evaluated.
    #[error("cannot evaluate: {0}")]
    Eval(String),
    /// The output file's extension is neither `.svg` nor `.png`.
    #[error("{}: unknown picture format (use .svg or .png)", .0.display())]
    Format(PathBuf),
    /// Writing the output failed.
    #[error("cannot write {}: {source}", .path.display())]
    Io {
        /// The output file.
        path: PathBuf,
        /// What went wrong.
        source: std::io::Error,
    },
    /// The drawing backend or the PNG encoder failed.
    #[error("drawing failed: {0}")]
    Draw(String),
}

/// Draw the unsafe region of `spec` into `out`, SVG or PNG by its extension, over `window`
/// (`[xmin, xmax, ymin, ymax]`; [`default_window`] when `None`).
pub fn plot(
    spec: &Spec,
    region: &Region,
    out: &Path,
    window: Option<[f64; 4]>,
) -> Result<(), PlotError> {
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let bytes = match ext.as_deref() {
        Some("svg") => Figure::new(spec, region, window)?.svg()?.into_bytes(),
        Some("png") => Figure::new(spec, region, window)?.png()?,
        _ => return Err(PlotError::Format(out.to_path_buf())),
    };
    std::fs::write(out, bytes).map_err(|source| PlotError::Io {
        path: out.to_path_buf(),
        source,
    })
}

/// The window `[xmin, xmax, ymin, ymax]` a plot uses by default: the trajectory's bounded part
/// (an unbounded piece is followed from its finite end, in its variable, for as long as the
/// bounded part is wide, at least two polygon diameters, ten when nothing is bounded, and for
/// at most 1.5 times that length along the curve), widened by
/// the polygon's extent and a margin, then padded so that the aspect ratio stays between 1:2
/// and 3:2 (the figure keeps equal scales on both axes).
///
/// Values that cannot be evaluated (a symbolic spec) fall back to `[-10, 10, -10, 10]`.
pub fn default_window(spec: &Spec, region: &Region) -> [f64; 4] {
    let poly = match polygon_f64(region) {
        Ok(p) if !p.is_empty() => p,
        _ => return [-10.0, 10.0, -10.0, 10.0],
    };
    let diam = poly
        .iter()
        .flat_map(|a| poly.iter().map(move |b| (a.0 - b.0).hypot(a.1 - b.1)))
        .fold(0.0_f64, f64::max)
        .max(f64::MIN_POSITIVE);

    // The bounded part.
    let mut bounded = BBox::EMPTY;
    for piece in &spec.pieces {
        if let (Some(lo), Some(hi)) = (bound(piece, true), bound(piece, false)) {
            for k in 0..=512 {
                let t = lo + (hi - lo) * k as f64 / 512.0;
                if let Some(p) = piece_point(piece, t) {
                    bounded.add(p);
                }
            }
        }
    }
    let reach = if bounded.is_empty() {
        10.0 * diam
    } else {
        bounded.width().max(bounded.height()).max(2.0 * diam)
    };

    // Unbounded pieces, followed for `reach` in their variable (and at most 1.5 * reach of arc).
    let mut all = bounded;
    for piece in &spec.pieces {
        let (lo, hi) = (bound(piece, true), bound(piece, false));
        let runs: Vec<(f64, f64)> = match (lo, hi) {
            (Some(_), Some(_)) => continue,
            (Some(lo), None) => vec![(lo, 1.0)],
            (None, Some(hi)) => vec![(hi, -1.0)],
            (None, None) => vec![(0.0, 1.0), (0.0, -1.0)],
        };
        for (t0, dir) in runs {
            let mut arc = 0.0;
            let mut last: Option<(f64, f64)> = None;
            for k in 0..=512 {
                let t = t0 + dir * reach * k as f64 / 512.0;
                let Some(p) = piece_point(piece, t) else {
                    continue;
                };
                if let Some(q) = last {
                    arc += (p.0 - q.0).hypot(p.1 - q.1);
                }
                if arc > 1.5 * reach {
                    break;
                }
                all.add(p);
                last = Some(p);
            }
        }
    }
    if all.is_empty() {
        all.add((0.0, 0.0));
    }

    // Minkowski sum with the polygon's box, then a margin.
    let pb = poly.iter().fold(BBox::EMPTY, |mut b, &p| {
        b.add(p);
        b
    });
    let mut w = [
        all.x0 + pb.x0,
        all.x1 + pb.x1,
        all.y0 + pb.y0,
        all.y1 + pb.y1,
    ];
    let margin = 0.06 * (w[1] - w[0]).max(w[3] - w[2]);
    w = [w[0] - margin, w[1] + margin, w[2] - margin, w[3] + margin];
    let (dx, dy) = (w[1] - w[0], w[3] - w[2]);
    if dy < 0.5 * dx {
        let grow = (0.5 * dx - dy) / 2.0;
        w[2] -= grow;
        w[3] += grow;
    } else if dy > 1.5 * dx {
        let grow = (dy / 1.5 - dx) / 2.0;
        w[0] -= grow;
        w[1] += grow;
    }
    w
}

/// A rectangle of pixels: the plot area within the picture.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct PixelRect {
    /// Leftmost column.
    pub left: u32,
    /// Top row.
    pub top: u32,
    /// Columns.
    pub width: u32,
    /// Rows.
    pub height: u32,
}

/// Unsafe/safe verdicts of the plot area's cells, one cell per pixel, row 0 at the top.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Raster {
    /// Columns.
    pub width: usize,
    /// Rows.
    pub height: usize,
    /// `cells[row * width + col]`: is the cell's centre unsafe?
    pub cells: Vec<bool>,
}

impl Raster {
    /// The verdict of the cell in column `col`, row `row` (row 0 at the top).
    pub fn get(&self, col: usize, row: usize) -> bool {
        self.cells[row * self.width + col]
    }

    /// Runs of unsafe cells `(row, first col, last col + 1, rows)`, each run of a row merged
    /// with the same run of the rows just below it: the rectangles that cover the unsafe cells.
    pub fn unsafe_rects(&self) -> Vec<(usize, usize, usize, usize)> {
        let mut done = Vec::new();
        // Open rectangles: (col0, col1, first row, rows).
        let mut open: Vec<(usize, usize, usize, usize)> = Vec::new();
        for row in 0..self.height {
            let runs = self.row_runs(row);
            let mut next = Vec::with_capacity(runs.len());
            for (a, b) in runs {
                if let Some(i) = open.iter().position(|o| o.0 == a && o.1 == b) {
                    let o = open.swap_remove(i);
                    next.push((a, b, o.2, o.3 + 1));
                } else {
                    next.push((a, b, row, 1));
                }
            }
            done.extend(open.drain(..).map(|(a, b, r, n)| (r, a, b, n)));
            open = next;
        }
        done.extend(open.drain(..).map(|(a, b, r, n)| (r, a, b, n)));
        done.sort_unstable();
        done
    }

    fn row_runs(&self, row: usize) -> Vec<(usize, usize)> {
        let cells = &self.cells[row * self.width..(row + 1) * self.width];
        let mut runs = Vec::new();
        let mut start = None;
        for (col, &u) in cells.iter().enumerate() {
            match (u, start) {
                (true, None) => start = Some(col),
                (false, Some(a)) => {
                    runs.push((a, col));
                    start = None;
                }
                _ => {}
            }
        }
        if let Some(a) = start {
            runs.push((a, self.width));
        }
        runs
    }
}

/// A notch as drawn: the polygon at a notch point, clipped to the window, and its hatching.
#[derive(Clone, Debug, PartialEq)]
pub struct NotchShape {
    /// The notch point.
    pub at: (f64, f64),
    /// Outline in pixels (clipped to the plot area; empty when the notch is outside).
    pub outline: Vec<(f64, f64)>,
    /// Hatch segments in pixels.
    pub hatch: Vec<[(f64, f64); 2]>,
}

/// Everything a picture shows, computed once and rendered to SVG or PNG.
#[derive(Clone, Debug)]
pub struct Figure {
    /// The title (the spec's file name).
    pub title: String,
    /// `[xmin, xmax, ymin, ymax]`.
    pub window: [f64; 4],
    /// Size of the whole picture, pixels.
    pub size: (u32, u32),
    /// Where the plot area is.
    pub plot: PixelRect,
    /// The cells of the plot area.
    pub raster: Raster,
    /// The trajectory: polylines in pixels, clipped to the plot area.
    pub trajectory: Vec<Vec<(f64, f64)>>,
    /// The transition points within the window, in data coordinates.
    pub transition_points: Vec<(f64, f64)>,
    /// The notches.
    pub notches: Vec<NotchShape>,
}

impl Figure {
    /// Compute the picture of `region` over `window` ([`default_window`] when `None`).
    pub fn new(
        spec: &Spec,
        region: &Region,
        window: Option<[f64; 4]>,
    ) -> Result<Figure, PlotError> {
        if !region.params.is_empty() {
            return Err(PlotError::Unset(region.params.clone()));
        }
        let window = window.unwrap_or_else(|| default_window(spec, region));
        let [x0, x1, y0, y1] = window;
        if !(window.iter().all(|v| v.is_finite()) && x0 < x1 && y0 < y1) {
            return Err(PlotError::Window(window));
        }
        let (dx, dy) = (x1 - x0, y1 - y0);
        let aspect = dy / dx;
        let (pw, ph) = if aspect <= 1.0 {
            (
                PLOT_SIDE,
                ((PLOT_SIDE as f64 * aspect).round() as u32).max(PLOT_MIN),
            )
        } else {
            (
                ((PLOT_SIDE as f64 / aspect).round() as u32).max(PLOT_MIN),
                PLOT_SIDE,
            )
        };
        let plot = PixelRect {
            left: LEFT,
            top: TOP,
            width: pw,
            height: ph,
        };
        let title = Path::new(&spec.origin.file)
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .filter(|n| !n.is_empty())
            .unwrap_or_else(|| "corners".to_string());
        let mut fig = Figure {
            title,
            window,
            size: (LEFT + pw + RIGHT, TOP + ph + BOTTOM),
            plot,
            raster: Raster {
                width: pw as usize,
                height: ph as usize,
                cells: Vec::new(),
            },
            trajectory: Vec::new(),
            transition_points: Vec::new(),
            notches: Vec::new(),
        };
        fig.raster = fig.rasterize(region)?;
        fig.trajectory = spec
            .pieces
            .iter()
            .flat_map(|p| fig.trace_piece(p))
            .collect();
        for tp in &region.transition_points {
            let p = point_f64(&tp.point)?;
            if x0 <= p.0 && p.0 <= x1 && y0 <= p.1 && p.1 <= y1 {
                fig.transition_points.push(p);
            }
        }
        let poly = polygon_f64(region)?;
        for notch in &region.notches {
            let at = point_f64(&notch.at)?;
            let placed: Vec<(f64, f64)> = poly
                .iter()
                .map(|v| fig.to_pixel((at.0 + v.0, at.1 + v.1)))
                .collect();
            let outline = clip_polygon(&placed, fig.plot_bounds());
            let hatch = hatch(&outline);
            fig.notches.push(NotchShape { at, outline, hatch });
        }
        Ok(fig)
    }

    /// The centre of the cell in column `col`, row `row`, in data coordinates `(xo, yo)`.
    pub fn cell_centre(&self, col: usize, row: usize) -> (f64, f64) {
        let [x0, x1, y0, y1] = self.window;
        (
            x0 + (col as f64 + 0.5) / self.raster.width as f64 * (x1 - x0),
            y1 - (row as f64 + 0.5) / self.raster.height as f64 * (y1 - y0),
        )
    }

    /// Data coordinates to picture pixels (not rounded).
    pub fn to_pixel(&self, (x, y): (f64, f64)) -> (f64, f64) {
        let [x0, x1, y0, y1] = self.window;
        let p = self.plot;
        (
            p.left as f64 + (x - x0) / (x1 - x0) * p.width as f64,
            p.top as f64 + (y1 - y) / (y1 - y0) * p.height as f64,
        )
    }

    /// The picture as an SVG document.
    pub fn svg(&self) -> Result<String, PlotError> {
        register_font();
        let mut out = String::new();
        {
            let root = SVGBackend::with_string(&mut out, self.size).into_drawing_area();
            self.draw(&root)?;
            root.present().map_err(draw_err)?;
        }
        Ok(out)
    }

    /// The picture as a PNG file (8-bit RGB).
    pub fn png(&self) -> Result<Vec<u8>, PlotError> {
        register_font();
        let (w, h) = self.size;
        let mut buf = vec![255u8; (w * h * 3) as usize];
        {
            let root = BitMapBackend::with_buffer(&mut buf, self.size).into_drawing_area();
            self.draw(&root)?;
            root.present().map_err(draw_err)?;
        }
        let mut png_bytes = Vec::new();
        {
            let mut enc = png::Encoder::new(&mut png_bytes, w, h);
            enc.set_color(png::ColorType::Rgb);
            enc.set_depth(png::BitDepth::Eight);
            let mut writer = enc.write_header().map_err(draw_err)?;
            writer.write_image_data(&buf).map_err(draw_err)?;
            writer.finish().map_err(draw_err)?;
        }
        Ok(png_bytes)
    }

    fn plot_bounds(&self) -> [f64; 4] {
        let p = self.plot;
        [
            p.left as f64,
            (p.left + p.width) as f64,
            p.top as f64,
            (p.top + p.height) as f64,
        ]
    }

    /// `region.formula` at every cell centre (rows split over the available cores).
    fn rasterize(&self, region: &Region) -> Result<Raster, PlotError> {
        let (w, h) = (self.raster.width, self.raster.height);
        let threads = std::thread::available_parallelism()
            .map_or(1, |n| n.get())
            .clamp(1, 8);
        let rows_per = h.div_ceil(threads);
        // The compiled program gives `Formula::eval`'s verdicts (crate::compile), which are
        // `corners check`'s.
        let compiled = crate::compile::compile(&region.formula, &[])
            .map_err(|e| PlotError::Eval(e.to_string()))?;
        let program = &compiled
            .program()
            .map_err(|e| PlotError::Eval(e.to_string()))?;
        let chunks: Vec<Result<Vec<bool>, String>> = std::thread::scope(|s| {
            let handles: Vec<_> = (0..threads)
                .map(|k| {
                    s.spawn(move || {
                        let mut cells = Vec::new();
                        let mut scratch = vec![0.0; program.n_regs()];
                        for row in (k * rows_per)..((k + 1) * rows_per).min(h) {
                            for col in 0..w {
                                let (x, y) = self.cell_centre(col, row);
                                let v = program
                                    .eval(&[], x, y, &mut scratch)
                                    .map_err(|e| e.to_string())?;
                                cells.push(v);
                            }
                        }
                        Ok(cells)
                    })
                })
                .collect();
            handles
                .into_iter()
                .map(|hd| hd.join().unwrap_or_else(|_| Err("panic".to_string())))
                .collect()
        });
        let mut cells = Vec::with_capacity(w * h);
        for c in chunks {
            cells.extend(c.map_err(PlotError::Eval)?);
        }
        Ok(Raster {
            width: w,
            height: h,
            cells,
        })
    }

    /// One piece as pixel polylines: sampled densely over its domain within the window,
    /// split where it is undefined, clipped to the plot area.
    fn trace_piece(&self, piece: &Piece) -> Vec<Vec<(f64, f64)>> {
        let [x0, x1, y0, y1] = self.window;
        let (wlo, whi) = match piece.var {
            Axis::X => (x0, x1),
            Axis::Y => (y0, y1),
        };
        let lo = bound(piece, true).map_or(wlo, |b| b.max(wlo));
        let hi = bound(piece, false).map_or(whi, |b| b.min(whi));
        if lo > hi {
            return Vec::new();
        }
        let bounds = self.plot_bounds();
        let mut lines = Vec::new();
        let mut cur: Vec<(f64, f64)> = Vec::new();
        let mut prev: Option<(f64, f64)> = None;
        for k in 0..=PIECE_SAMPLES {
            let t = lo + (hi - lo) * k as f64 / PIECE_SAMPLES as f64;
            let p = piece_point(piece, t).map(|p| self.to_pixel(p));
            let seg = match (prev, p) {
                (Some(a), Some(b)) => clip_segment(a, b, bounds).map(|c| (c, b)),
                _ => None,
            };
            match seg {
                Some(((ca, cb), b)) => {
                    if cur.last().is_some_and(|l| *l != ca) {
                        // Re-entered the plot area.
                        lines.push(std::mem::take(&mut cur));
                    }
                    if cur.is_empty() {
                        cur.push(ca);
                    }
                    cur.push(cb);
                    if cb != b {
                        lines.push(std::mem::take(&mut cur));
                    }
                }
                // Outside the plot area, or undefined here: the line breaks.
                None if !cur.is_empty() => lines.push(std::mem::take(&mut cur)),
                None => {}
            }
            prev = p;
        }
        if !cur.is_empty() {
            lines.push(cur);
        }
        // Thin to about one point per 1.5 pixels (keeping each line's ends).
        lines
            .into_iter()
            .map(|l| thin(&l, 1.5))
            .filter(|l| l.len() >= 2)
            .collect()
    }

    fn draw<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        root.fill(&WHITE).map_err(draw_err)?;
        let [x0, x1, y0, y1] = self.window;
        let p = self.plot;
        let (pl, pt) = (p.left as i32, p.top as i32);
        let (pr, pb) = (pl + p.width as i32, pt + p.height as i32);

        // Axes, ticks and labels: a chart whose plot area is exactly `self.plot`.
        let mut chart = ChartBuilder::on(root)
            .margin_top(TOP)
            .margin_right(RIGHT)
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

        // The raster: the safe colour under the whole plot area, unsafe runs above it.
        root.draw(&Rectangle::new([(pl, pt), (pr, pb)], SAFE.filled()))
            .map_err(draw_err)?;
        for (row, a, b, rows) in self.raster.unsafe_rects() {
            let (r, a, b, n) = (row as i32, a as i32, b as i32, rows as i32);
            root.draw(&Rectangle::new(
                [(pl + a, pt + r), (pl + b, pt + r + n)],
                UNSAFE.filled(),
            ))
            .map_err(draw_err)?;
        }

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
        let fmt = |v: &f64| tick_label(*v);
        chart
            .configure_mesh()
            .disable_mesh()
            .x_labels(8)
            .y_labels(8)
            .x_desc("xo")
            .y_desc("yo")
            .label_style(("sans-serif", 20))
            .axis_desc_style(("sans-serif", 22))
            .x_label_formatter(&fmt)
            .y_label_formatter(&fmt)
            .draw()
            .map_err(draw_err)?;
        root.draw(&Text::new(
            self.title.clone(),
            (pl + p.width as i32 / 2, pt / 2),
            ("sans-serif", 28).into_font().into_text_style(root).pos(
                plotters::style::text_anchor::Pos::new(
                    plotters::style::text_anchor::HPos::Center,
                    plotters::style::text_anchor::VPos::Center,
                ),
            ),
        ))
        .map_err(draw_err)?;

        self.draw_legend(root, pr + 18, pt + 8)
    }

    /// The legend, top left corner at `(lx, ty)`: a swatch and a label per kind of mark.
    fn draw_legend<DB: DrawingBackend>(
        &self,
        root: &DrawingArea<DB, Shift>,
        lx: i32,
        ty: i32,
    ) -> Result<(), PlotError> {
        let text = ("sans-serif", 19).into_font();
        let row = 26;
        let (sw, sh) = (26, 14);
        let entries = [
            "unsafe region",
            "safe region",
            "trajectory",
            "transition point",
            "notch",
        ];
        for (k, label) in entries.iter().enumerate() {
            let y = ty + row * k as i32;
            let (a, b) = ((lx, y), (lx + sw, y + sh));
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
            root.draw(&Text::new(
                label.to_string(),
                (lx + sw + 10, y + sh / 2),
                text.clone()
                    .into_text_style(root)
                    .pos(plotters::style::text_anchor::Pos::new(
                        plotters::style::text_anchor::HPos::Left,
                        plotters::style::text_anchor::VPos::Center,
                    )),
            ))
            .map_err(draw_err)?;
        }
        Ok(())
    }
}

/// Register the embedded font as `sans-serif` (once per process).
fn register_font() {
    static ONCE: std::sync::Once = std::sync::Once::new();
    ONCE.call_once(|| {
        // The bytes are a valid font: a failure here only loses the text of PNGs.
        let _ =
            plotters::style::register_font("sans-serif", FontStyle::Normal, ttf_noto_sans::REGULAR);
    });
}

fn draw_err<E: std::fmt::Display>(e: E) -> PlotError {
    PlotError::Draw(e.to_string())
}

/// Round a pixel position.
fn px((x, y): (f64, f64)) -> (i32, i32) {
    (x.round() as i32, y.round() as i32)
}

/// A tick label: at most 4 decimals, no trailing zeros, no `-0`.
fn tick_label(v: f64) -> String {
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

/// The value of one end of a piece's domain (`lo` when `low`), if it is bounded and finite.
fn bound(piece: &Piece, low: bool) -> Option<f64> {
    let b = if low { &piece.lo } else { &piece.hi };
    b.as_ref()
        .and_then(|b| b.value.eval(NO_ENV).ok())
        .filter(|v| v.is_finite())
}

const NO_ENV: &[(&str, f64)] = &[];

/// The trajectory point of `piece` at the value `t` of its variable, if it is defined there.
fn piece_point(piece: &Piece, t: f64) -> Option<(f64, f64)> {
    let v = piece.f.eval(&[(piece.var.name(), t)]).ok()?;
    if !v.is_finite() {
        return None;
    }
    Some(match piece.var {
        Axis::X => (t, v),
        Axis::Y => (v, t),
    })
}

fn eval_num(e: &Expr) -> Result<f64, PlotError> {
    let v = e
        .eval(NO_ENV)
        .map_err(|err| PlotError::Eval(err.to_string()))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(PlotError::Eval(format!("{e} is not a finite number")))
    }
}

fn point_f64(p: &(Expr, Expr)) -> Result<(f64, f64), PlotError> {
    Ok((eval_num(&p.0)?, eval_num(&p.1)?))
}

fn polygon_f64(region: &Region) -> Result<Vec<(f64, f64)>, PlotError> {
    region.polygon.iter().map(point_f64).collect()
}

/// An axis-aligned box of data points.
#[derive(Clone, Copy, Debug)]
struct BBox {
    x0: f64,
    x1: f64,
    y0: f64,
    y1: f64,
}

impl BBox {
    const EMPTY: BBox = BBox {
        x0: f64::INFINITY,
        x1: f64::NEG_INFINITY,
        y0: f64::INFINITY,
        y1: f64::NEG_INFINITY,
    };
    fn add(&mut self, (x, y): (f64, f64)) {
        self.x0 = self.x0.min(x);
        self.x1 = self.x1.max(x);
        self.y0 = self.y0.min(y);
        self.y1 = self.y1.max(y);
    }
    fn is_empty(&self) -> bool {
        self.x0 > self.x1
    }
    fn width(&self) -> f64 {
        self.x1 - self.x0
    }
    fn height(&self) -> f64 {
        self.y1 - self.y0
    }
}

/// Liang–Barsky: the part of segment `a b` inside `[x0, x1] x [y0, y1]`.
fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    [x0, x1, y0, y1]: [f64; 4],
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-dx, a.0 - x0),
        (dx, x1 - a.0),
        (-dy, a.1 - y0),
        (dy, y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| {
        if t == 0.0 {
            a
        } else if t == 1.0 {
            b
        } else {
            (a.0 + t * dx, a.1 + t * dy)
        }
    };
    Some((at(t0), at(t1)))
}

/// Sutherland–Hodgman: the convex polygon `poly` clipped to `[x0, x1] x [y0, y1]`.
fn clip_polygon(poly: &[(f64, f64)], [x0, x1, y0, y1]: [f64; 4]) -> Vec<(f64, f64)> {
    type Inside = fn((f64, f64), f64) -> bool;
    type Cut = fn((f64, f64), (f64, f64), f64) -> (f64, f64);
    let cut_x: Cut = |a, b, x| (x, a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0));
    let cut_y: Cut = |a, b, y| (a.0 + (b.0 - a.0) * (y - a.1) / (b.1 - a.1), y);
    let planes: [(Inside, Cut, f64); 4] = [
        (|p, v| p.0 >= v, cut_x, x0),
        (|p, v| p.0 <= v, cut_x, x1),
        (|p, v| p.1 >= v, cut_y, y0),
        (|p, v| p.1 <= v, cut_y, y1),
    ];
    let mut out = poly.to_vec();
    for (inside, cut, v) in planes {
        let input = std::mem::take(&mut out);
        for i in 0..input.len() {
            let cur = input[i];
            let prev = input[(i + input.len() - 1) % input.len()];
            match (inside(prev, v), inside(cur, v)) {
                (true, true) => out.push(cur),
                (true, false) => out.push(cut(prev, cur, v)),
                (false, true) => {
                    out.push(cut(prev, cur, v));
                    out.push(cur);
                }
                (false, false) => {}
            }
        }
    }
    if out.len() < 3 {
        out.clear();
    }
    out
}

/// Hatch lines `x + y = c` (pixels; `/` on screen) across a convex polygon, `c` on a fixed
/// lattice so that overlapping notches hatch alike.
fn hatch(poly: &[(f64, f64)]) -> Vec<[(f64, f64); 2]> {
    if poly.len() < 3 {
        return Vec::new();
    }
    let s = |p: &(f64, f64)| p.0 + p.1;
    let lo = poly.iter().map(s).fold(f64::INFINITY, f64::min);
    let hi = poly.iter().map(s).fold(f64::NEG_INFINITY, f64::max);
    let mut out = Vec::new();
    let mut c = (lo / HATCH_SPACING).floor() * HATCH_SPACING + HATCH_SPACING;
    while c < hi {
        // Points where the polygon's edges cross x + y = c; the line's chord runs between the
        // extreme ones (sorted along the line by x).
        let mut pts: Vec<(f64, f64)> = Vec::new();
        for i in 0..poly.len() {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            let (sa, sb) = (s(&a) - c, s(&b) - c);
            if (sa <= 0.0 && sb > 0.0) || (sa > 0.0 && sb <= 0.0) {
                let t = sa / (sa - sb);
                pts.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
            }
        }
        if pts.len() >= 2 {
            let first = pts
                .iter()
                .copied()
                .fold(pts[0], |m, p| if p.0 < m.0 { p } else { m });
            let last = pts
                .iter()
                .copied()
                .fold(pts[0], |m, p| if p.0 > m.0 { p } else { m });
            out.push([first, last]);
        }
        c += HATCH_SPACING;
    }
    out
}

/// Drop points closer than `d` to the last kept one (the last point is always kept).
fn thin(line: &[(f64, f64)], d: f64) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(line.len());
    for (i, &p) in line.iter().enumerate() {
        let keep = match out.last() {
            None => true,
            Some(q) => i + 1 == line.len() || (p.0 - q.0).hypot(p.1 - q.1) >= d,
        };
        if keep {
            out.push(p);
        }
    }
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tick_labels_are_short() {
        assert_eq!(tick_label(2.0), "2");
        assert_eq!(tick_label(-0.00001), "0");
        assert_eq!(tick_label(2.5), "2.5");
        assert_eq!(tick_label(1.0 / 3.0), "0.3333");
    }

    #[test]
    fn clipping() {
        let b = [0.0, 10.0, 0.0, 10.0];
        assert_eq!(
            clip_segment((-5.0, 5.0), (5.0, 5.0), b),
            Some(((0.0, 5.0), (5.0, 5.0)))
        );
        assert_eq!(clip_segment((-5.0, -5.0), (-1.0, 20.0), b), None);
        let sq = [(-5.0, -5.0), (5.0, -5.0), (5.0, 5.0), (-5.0, 5.0)];
        let c = clip_polygon(&sq, b);
        assert_eq!(c.len(), 4);
        assert!(c.iter().all(|p| p.0 >= 0.0 && p.1 >= 0.0));
        assert!(clip_polygon(&sq, [20.0, 30.0, 0.0, 1.0]).is_empty());
    }

    #[test]
    fn runs_cover_exactly_the_unsafe_cells() {
        let cells = vec![
            false, true, true, false, //
            false, true, true, false, //
            true, false, false, true, //
        ];
        let r = Raster {
            width: 4,
            height: 3,
            cells,
        };
        assert_eq!(
            r.unsafe_rects(),
            vec![(0, 1, 3, 2), (2, 0, 1, 1), (2, 3, 4, 1)]
        );
    }
}
