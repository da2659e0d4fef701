//! `corners plot`: pictures of an unsafe region in the style of the active-corners paper's
//! Figures 1, 9 and 10; and of a whole plan in the world frame ([`MissionFigure`], the
//! `mission` module), which shares the raster, the clipping, the axes and the encoders.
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
//! let (x, y) = fig.cell_centre(fig.frame.raster.width / 2, fig.frame.raster.height / 2);
//! assert_eq!(fig.frame.raster.get(fig.frame.raster.width / 2, fig.frame.raster.height / 2),
//!            region.formula.eval(&[("xo", x), ("yo", y)]).unwrap());
//! assert!(fig.svg().unwrap().contains("<svg"));
//! ```

mod clip;
mod draw;
mod mission;
mod raster;
mod window;

pub use mission::{
    plot_mission, CellMark, MissionFigure, ObstacleMark, Outline, CELL, CONFLICT, CORRIDOR, LEG,
    OBSTACLE, VEHICLE,
};
pub use raster::Raster;
pub use window::default_window;

use crate::lang::{Axis, Piece, Spec};
use crate::region::Region;
use plotters::coord::Shift;
use plotters::element::DashedPathElement;
use plotters::prelude::*;
use std::path::{Path, PathBuf};

use clip::{clip_polygon, clip_polyline, hatch, thin};
use draw::{draw_err, png_of, svg_of, Picture};
use window::{bound, piece_point, point_f64, polygon_f64};

/// Pixels of the plot area's longer side (a window wider than tall is this wide).
pub(super) const PLOT_SIDE: u32 = 600;
/// The plot area's shorter side is never smaller than this (equal aspect is given up then).
pub(super) const PLOT_MIN: u32 = 160;
/// Room left of the plot area: y tick labels and `yo`.
pub(super) const LEFT: u32 = 72;
/// Room right of the plot area: the legend.
pub(super) const RIGHT: u32 = 190;
/// Room above: the title.
pub(super) const TOP: u32 = 44;
/// Room below: x tick labels and `xo`.
pub(super) const BOTTOM: u32 = 56;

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
pub(super) const NOTCH_OUTLINE_WIDTH: u32 = 2;
/// Distance between hatch lines, pixels.
pub(super) const HATCH_SPACING: f64 = 7.0;
/// Radius of a transition-point dot, pixels.
pub(super) const DOT_RADIUS: i32 = 4;
/// Samples per trajectory piece within the window.
pub(super) const PIECE_SAMPLES: usize = 2000;

/// Why a plot could not be made.
#[derive(Debug, thiserror::Error)]
pub enum PlotError {
    /// The region still has symbolic parameters: every parameter needs a value to be drawn.
    #[error("unset parameters: {} (use --set NAME=VALUE)", .0.join(", "))]
    Unset(Vec<String>),
    /// The window is empty, inverted or not finite, or its width or height overflows.
    #[error(
        "bad window {0:?}: need finite XMIN < XMAX and YMIN < YMAX, with a finite width and height"
    )]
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

/// The plot area for `window`: [`PLOT_SIDE`] pixels on the longer side, equal scales (the
/// shorter side at least [`PLOT_MIN`]); an empty, inverted or overflowing window is an error.
pub(super) fn plot_rect(window: [f64; 4]) -> Result<PixelRect, PlotError> {
    let [x0, x1, y0, y1] = window;
    let (dx, dy) = (x1 - x0, y1 - y0);
    // The width and height must be finite too: `-1e308 .. 1e308` overflows to infinity.
    let finite = window.iter().all(|v| v.is_finite()) && dx.is_finite() && dy.is_finite();
    if !(finite && x0 < x1 && y0 < y1) {
        return Err(PlotError::Window(window));
    }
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
    Ok(PixelRect {
        left: LEFT,
        top: TOP,
        width: pw,
        height: ph,
    })
}

impl Picture for Figure {
    fn size(&self) -> (u32, u32) {
        self.frame.size
    }
    fn draw_on<DB: DrawingBackend>(&self, root: &DrawingArea<DB, Shift>) -> Result<(), PlotError> {
        self.draw(root)
    }
}

/// The centre of the raster cell in column `col`, row `row`, in data coordinates.
pub(super) fn cell_centre(window: [f64; 4], raster: &Raster, col: usize, row: usize) -> (f64, f64) {
    let [x0, x1, y0, y1] = window;
    (
        x0 + (col as f64 + 0.5) / raster.width as f64 * (x1 - x0),
        y1 - (row as f64 + 0.5) / raster.height as f64 * (y1 - y0),
    )
}

/// Data coordinates to picture pixels (not rounded), for the plot area `p` showing `window`.
pub(super) fn to_pixel(window: [f64; 4], p: PixelRect, (x, y): (f64, f64)) -> (f64, f64) {
    let [x0, x1, y0, y1] = window;
    (
        p.left as f64 + (x - x0) / (x1 - x0) * p.width as f64,
        p.top as f64 + (y1 - y) / (y1 - y0) * p.height as f64,
    )
}

/// An 8-bit RGB buffer of `w` x `h` pixels as a PNG file.
pub(super) fn encode_png(w: u32, h: u32, buf: &[u8]) -> Result<Vec<u8>, PlotError> {
    let mut png_bytes = Vec::new();
    {
        let mut enc = png::Encoder::new(&mut png_bytes, w, h);
        enc.set_color(png::ColorType::Rgb);
        enc.set_depth(png::BitDepth::Eight);
        let mut writer = enc.write_header().map_err(draw_err)?;
        writer.write_image_data(buf).map_err(draw_err)?;
        writer.finish().map_err(draw_err)?;
    }
    Ok(png_bytes)
}

/// The verdicts `cell(state, col, row)` of a `w` x `h` raster, rows split over the available
/// cores, each thread with its own `state` from `init` (registers).
pub(super) fn par_raster<S>(
    w: usize,
    h: usize,
    init: impl Fn() -> S + Sync,
    cell: impl Fn(&mut S, usize, usize) -> Result<bool, String> + Sync,
) -> Result<Raster, PlotError> {
    let threads = std::thread::available_parallelism()
        .map_or(1, |n| n.get())
        .clamp(1, 8);
    let rows_per = h.div_ceil(threads);
    let (init, cell) = (&init, &cell);
    let chunks: Vec<Result<Vec<bool>, String>> = std::thread::scope(|s| {
        let handles: Vec<_> = (0..threads)
            .map(|k| {
                s.spawn(move || {
                    let mut cells = Vec::new();
                    let mut state = init();
                    for row in (k * rows_per)..((k + 1) * rows_per).min(h) {
                        for col in 0..w {
                            cells.push(cell(&mut state, col, row)?);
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

/// What every picture is drawn on: the data window, the picture's size, the plot area within
/// it and the raster of the plot area's cells.
#[derive(Clone, Debug)]
pub struct Frame {
    /// `[xmin, xmax, ymin, ymax]`, data coordinates.
    pub window: [f64; 4],
    /// Size of the whole picture, pixels.
    pub size: (u32, u32),
    /// Where the plot area is.
    pub plot: PixelRect,
    /// The cells of the plot area.
    pub raster: Raster,
}

impl Frame {
    /// The frame of `window` with `right` pixels right of the plot area (for the legend); the
    /// raster has its size but no cells yet.
    pub(super) fn new(window: [f64; 4], right: u32) -> Result<Frame, PlotError> {
        let plot = plot_rect(window)?;
        Ok(Frame {
            window,
            size: (LEFT + plot.width + right, TOP + plot.height + BOTTOM),
            plot,
            raster: Raster {
                width: plot.width as usize,
                height: plot.height as usize,
                cells: Vec::new(),
            },
        })
    }

    /// The centre of the cell in column `col`, row `row`, in data coordinates.
    pub fn cell_centre(&self, col: usize, row: usize) -> (f64, f64) {
        cell_centre(self.window, &self.raster, col, row)
    }

    /// Data coordinates to picture pixels (not rounded).
    pub fn to_pixel(&self, p: (f64, f64)) -> (f64, f64) {
        to_pixel(self.window, self.plot, p)
    }

    /// The plot area's `[left, right, top, bottom]`, pixels.
    pub(super) fn plot_bounds(&self) -> [f64; 4] {
        let p = self.plot;
        [
            p.left as f64,
            (p.left + p.width) as f64,
            p.top as f64,
            (p.top + p.height) as f64,
        ]
    }
}

/// Everything a picture shows, computed once and rendered to SVG or PNG.
#[derive(Clone, Debug)]
pub struct Figure {
    /// The title (the spec's file name).
    pub title: String,
    /// The window, the picture's size, the plot area and its cells.
    pub frame: Frame,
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
        let frame = Frame::new(window, RIGHT)?;
        let [x0, x1, y0, y1] = window;
        let title = Path::new(&spec.origin.file)
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .filter(|n| !n.is_empty())
            .unwrap_or_else(|| "corners".to_string());
        let mut fig = Figure {
            title,
            frame,
            trajectory: Vec::new(),
            transition_points: Vec::new(),
            notches: Vec::new(),
        };
        fig.frame.raster = fig.rasterize(region)?;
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
            let outline = clip_polygon(&placed, fig.frame.plot_bounds());
            let hatch = hatch(&outline);
            fig.notches.push(NotchShape { at, outline, hatch });
        }
        Ok(fig)
    }

    /// The centre of the cell in column `col`, row `row`, in data coordinates `(xo, yo)`.
    pub fn cell_centre(&self, col: usize, row: usize) -> (f64, f64) {
        self.frame.cell_centre(col, row)
    }

    /// Data coordinates to picture pixels (not rounded).
    pub fn to_pixel(&self, p: (f64, f64)) -> (f64, f64) {
        self.frame.to_pixel(p)
    }

    /// The picture as an SVG document.
    pub fn svg(&self) -> Result<String, PlotError> {
        svg_of(self)
    }

    /// The picture as a PNG file (8-bit RGB).
    pub fn png(&self) -> Result<Vec<u8>, PlotError> {
        png_of(self)
    }

    /// `region.formula` at every cell centre (rows split over the available cores).
    pub(super) fn rasterize(&self, region: &Region) -> Result<Raster, PlotError> {
        // The compiled program gives `Formula::eval`'s verdicts (crate::compile), which are
        // `corners check`'s.
        let compiled = crate::compile::compile(&region.formula, &[])
            .map_err(|e| PlotError::Eval(e.to_string()))?;
        let program = &compiled
            .program()
            .map_err(|e| PlotError::Eval(e.to_string()))?;
        par_raster(
            self.frame.raster.width,
            self.frame.raster.height,
            || vec![0.0; program.n_regs()],
            |scratch, col, row| {
                let (x, y) = self.cell_centre(col, row);
                program.eval(&[], x, y, scratch).map_err(|e| e.to_string())
            },
        )
    }

    /// One piece as pixel polylines: sampled densely over its domain within the window,
    /// split where it is undefined, clipped to the plot area.
    pub(super) fn trace_piece(&self, piece: &Piece) -> Vec<Vec<(f64, f64)>> {
        let [x0, x1, y0, y1] = self.frame.window;
        let (wlo, whi) = match piece.var {
            Axis::X => (x0, x1),
            Axis::Y => (y0, y1),
        };
        let lo = bound(piece, true).map_or(wlo, |b| b.max(wlo));
        let hi = bound(piece, false).map_or(whi, |b| b.min(whi));
        if lo > hi {
            return Vec::new();
        }
        let samples: Vec<Option<(f64, f64)>> = (0..=PIECE_SAMPLES)
            .map(|k| {
                let t = lo + (hi - lo) * k as f64 / PIECE_SAMPLES as f64;
                piece_point(piece, t).map(|p| self.to_pixel(p))
            })
            .collect();
        let lines = clip_polyline(&samples, self.frame.plot_bounds());
        // Thin to about one point per 1.5 pixels (keeping each line's ends).
        lines
            .into_iter()
            .map(|l| thin(&l, 1.5))
            .filter(|l| l.len() >= 2)
            .collect()
    }
}

#[cfg(test)]
mod tests {
    use super::clip::clip_segment;
    use super::draw::tick_label;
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
