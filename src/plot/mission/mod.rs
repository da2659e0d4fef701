//! `corners plot PLAN.json`: a mission (docs/plan.md) in the horizontal world frame.
//!
//! What is drawn, bottom to top:
//! - the **raster**: each pixel cell is unsafe (grey) when its centre, moved into the frame of
//!   a horizontal manoeuvre by the inverse of the placement's isometry, is in that
//!   manoeuvre's generated region (the compiled program `corners plan` evaluates; undefined
//!   counts as unsafe), safe (light green) otherwise: the world points where a point obstacle
//!   would meet the vehicle on some manoeuvre;
//! - a **vertical** (side-view) manoeuvre's region lives in its vertical plane: it is drawn as
//!   its corridor (the ground track widened by `half_width`), outlined;
//! - the **cells** at the time `at` (outlines), each with its drift over the mission (an arrow
//!   from its centroid at the mission's start to its centroid at the end);
//! - the **ground obstacles** (buildings filled, masts as squares);
//! - the **straight legs** (blue), their parts in conflict (thick red), the **manoeuvres'
//!   paths** (the spec's trajectory placed in the world, dashed purple, red when in conflict)
//!   and the vehicle at `at` on a straight leg (a black dot);
//! - a cell or obstacle in conflict is red; axes, the title (`PLAN at t = T`) and a legend.

use super::*;
use crate::detect::checker::Plane;
use crate::plan::mission::MissionConflict;
use crate::plan::mission::ParsedLeg;
use crate::plan::Mission;
use draw::px;
use nalgebra::Point2;
use window::{pad_window, BBox};

mod picture;

/// Straight legs.
pub const LEG: RGBColor = RGBColor(0, 90, 200);
/// Conflicting leg parts, cells and obstacles.
pub const CONFLICT: RGBColor = RGBColor(230, 0, 0);
/// Cell outlines and drift arrows.
pub const CELL: RGBColor = RGBColor(0, 150, 150);
/// Ground obstacles.
pub const OBSTACLE: RGBColor = RGBColor(120, 72, 24);
/// A vertical manoeuvre's corridor.
pub const CORRIDOR: RGBColor = RGBColor(90, 90, 110);
/// The vehicle at the figure's time.
pub const VEHICLE: RGBColor = RGBColor(0, 0, 0);

/// Room right of a mission's plot area: its legend.
const MISSION_RIGHT: u32 = 260;
/// Half-side of a mast's square, pixels.
const MAST_HALF: i32 = 4;
/// Width of a straight leg, and of its parts in conflict.
const LEG_WIDTH: u32 = 2;
const CONFLICT_WIDTH: u32 = 5;
/// Samples per manoeuvre piece.
const MANOEUVRE_SAMPLES: usize = 1000;
/// How far an unbounded manoeuvre piece is followed, in its variable (metres).
const UNBOUNDED_REACH: f64 = 1e4;

/// A polygon as drawn, in pixels (clipped to the plot area), and whether it is in conflict.
#[derive(Clone, Debug, PartialEq)]
pub struct Outline {
    /// The name of the cell or obstacle (for a corridor: `leg K`).
    pub name: String,
    /// Vertices in pixels (clipped; empty when outside the plot area).
    pub pixels: Vec<(f64, f64)>,
    /// In conflict with some leg.
    pub conflict: bool,
}

/// A cell at the figure's time, and its drift.
#[derive(Clone, Debug, PartialEq)]
pub struct CellMark {
    /// The cell's outline at `at` (pixels, clipped). Non-convex cells are drawn unclipped
    /// where they are in the plot area and dropped where not (the outline is clipped
    /// segment by segment).
    pub outline: Vec<Vec<(f64, f64)>>,
    /// Its vertices at `at`, in world coordinates.
    pub vertices: Vec<(f64, f64)>,
    /// The centroid's path from the mission's start to its end (world coordinates).
    pub drift: [(f64, f64); 2],
    /// The name.
    pub name: String,
    /// In conflict with some leg.
    pub conflict: bool,
}

/// A ground obstacle as drawn.
#[derive(Clone, Debug, PartialEq)]
pub struct ObstacleMark {
    /// The name.
    pub name: String,
    /// A mast: its position; a building: its vertices (world coordinates).
    pub vertices: Vec<(f64, f64)>,
    /// In conflict with some leg.
    pub conflict: bool,
}

/// Everything the picture of a mission shows, computed once and rendered to SVG or PNG.
#[derive(Clone, Debug)]
pub struct MissionFigure {
    /// The title: the plan's file name and the time.
    pub title: String,
    /// The time of the cells and the vehicle drawn.
    pub at: f64,
    /// The window (world coordinates), the picture's size, the plot area, and its raster: the
    /// union of the horizontal manoeuvres' regions, placed in the world.
    pub frame: Frame,
    /// Straight legs: pixel polylines (clipped).
    pub legs: Vec<Vec<(f64, f64)>>,
    /// The parts of straight legs flown during a conflict interval: pixel polylines.
    pub conflict_parts: Vec<Vec<(f64, f64)>>,
    /// Manoeuvres' paths: pixel polylines, and whether the manoeuvre is in conflict.
    pub paths: Vec<(Vec<(f64, f64)>, bool)>,
    /// Vertical manoeuvres' corridors.
    pub corridors: Vec<Outline>,
    /// The cells at `at`.
    pub cells: Vec<CellMark>,
    /// The ground obstacles.
    pub obstacles: Vec<ObstacleMark>,
    /// The vehicle's position at `at`, when it is then on a straight leg (world coordinates).
    pub vehicle: Option<(f64, f64)>,
}

/// Draw `mission` with its conflicts into `out`, SVG or PNG by its extension, at time `at`
/// (default: the first conflict's start, else the mission's start) over `window` (default:
/// everything drawn).
pub fn plot_mission(
    mission: &Mission,
    conflicts: &[MissionConflict],
    title: &str,
    out: &Path,
    at: Option<f64>,
    window: Option<[f64; 4]>,
) -> Result<(), PlotError> {
    let ext = out
        .extension()
        .map(|e| e.to_string_lossy().to_ascii_lowercase());
    let fig = || MissionFigure::new(mission, conflicts, title, at, window);
    let bytes = match ext.as_deref() {
        Some("svg") => fig()?.svg()?.into_bytes(),
        Some("png") => fig()?.png()?,
        _ => return Err(PlotError::Format(out.to_path_buf())),
    };
    std::fs::write(out, bytes).map_err(|source| PlotError::Io {
        path: out.to_path_buf(),
        source,
    })
}

/// The world point of a straight leg at time `t` (clamped to the leg).
fn leg_point(s: &crate::detect::checker::StraightLeg, t: f64) -> (f64, f64) {
    let u = ((t - s.t0) / (s.t1 - s.t0)).clamp(0.0, 1.0);
    (
        s.from.x + u * (s.to.x - s.from.x),
        s.from.y + u * (s.to.y - s.from.y),
    )
}

/// A sampled line: `None` where it is undefined.
type Sampled = Vec<Option<(f64, f64)>>;

/// A manoeuvre's trajectory in its own frame: one sampled line per piece. An unbounded piece
/// is followed from its finite end for as long as the bounded part is wide (at least
/// [`UNBOUNDED_REACH`] when nothing is bounded), and for at most 1.5 times that along the curve.
fn manoeuvre_samples(spec: &Spec) -> Vec<Sampled> {
    let sample = |piece: &Piece, lo: f64, hi: f64| -> Vec<Option<(f64, f64)>> {
        (0..=MANOEUVRE_SAMPLES)
            .map(|k| piece_point(piece, lo + (hi - lo) * k as f64 / MANOEUVRE_SAMPLES as f64))
            .collect()
    };
    let mut bounded = BBox::EMPTY;
    for piece in &spec.pieces {
        if let (Some(lo), Some(hi)) = (bound(piece, true), bound(piece, false)) {
            sample(piece, lo, hi)
                .into_iter()
                .flatten()
                .for_each(|p| bounded.add(p));
        }
    }
    let reach = if bounded.is_empty() {
        UNBOUNDED_REACH
    } else {
        bounded.width().max(bounded.height())
    };
    spec.pieces
        .iter()
        .map(|piece| {
            let (start, dir) = match (bound(piece, true), bound(piece, false)) {
                (Some(lo), Some(hi)) => return sample(piece, lo, hi),
                (Some(lo), None) => (lo, 1.0),
                (None, Some(hi)) => (hi, -1.0),
                (None, None) => return sample(piece, -reach / 2.0, reach / 2.0),
            };
            let mut arc = 0.0;
            let mut last: Option<(f64, f64)> = None;
            let mut out = Vec::new();
            for p in sample(piece, start, start + dir * reach) {
                if let (Some(p), Some(q)) = (p, last) {
                    arc += (p.0 - q.0).hypot(p.1 - q.1);
                }
                if arc > 1.5 * reach {
                    break;
                }
                last = p.or(last);
                out.push(p);
            }
            out
        })
        .collect()
}

/// The ground track of a manoeuvre's path: the frame's `(x, y)` for a horizontal one, `(x, 0)`
/// for a vertical one (its `y` is the altitude), in world coordinates.
fn world_track(m: &crate::plan::mission::ManoeuvreLeg, p: (f64, f64)) -> (f64, f64) {
    let q = match m.place.plane {
        Plane::Horizontal { .. } => Point2::new(p.0, p.1),
        Plane::Vertical { .. } => Point2::new(p.0, 0.0),
    };
    let w = m.place.iso.transform_point(&q);
    (w.x, w.y)
}

/// A vertical manoeuvre's corridor: the ground track's span along the heading, widened by the
/// vehicle's extent (the spec's polygon) and `half_width` across (world coordinates).
fn corridor(m: &crate::plan::mission::ManoeuvreLeg, half_width: f64) -> Vec<(f64, f64)> {
    let xs = manoeuvre_samples(&m.spec)
        .into_iter()
        .flatten()
        .flatten()
        .map(|p| p.0);
    let (mut lo, mut hi) = (f64::INFINITY, f64::NEG_INFINITY);
    for x in xs {
        lo = lo.min(x);
        hi = hi.max(x);
    }
    let reach = vehicle_reach(&m.spec);
    let (lo, hi) = (lo - reach, hi + reach);
    [
        (lo, -half_width),
        (hi, -half_width),
        (hi, half_width),
        (lo, half_width),
    ]
    .iter()
    .map(|&(x, y)| {
        let w = m.place.iso.transform_point(&Point2::new(x, y));
        (w.x, w.y)
    })
    .collect()
}

/// The largest distance of the spec's vehicle polygon from its reference point (0 when it
/// cannot be evaluated).
fn vehicle_reach(spec: &Spec) -> f64 {
    crate::region::generate(spec)
        .ok()
        .and_then(|r| polygon_f64(&r).ok())
        .map_or(0.0, |p| {
            p.iter().map(|v| v.0.hypot(v.1)).fold(0.0, f64::max)
        })
}

impl MissionFigure {
    /// Compute the picture of `mission` and its `conflicts` (from [`Mission::check`]) at time
    /// `at` over `window` (defaults: see [`plot_mission`]).
    pub fn new(
        mission: &Mission,
        conflicts: &[MissionConflict],
        title: &str,
        at: Option<f64>,
        window: Option<[f64; 4]>,
    ) -> Result<MissionFigure, PlotError> {
        let at = at.unwrap_or_else(|| {
            conflicts
                .iter()
                .map(|c| c.intervals[0][0])
                .fold(f64::INFINITY, f64::min)
        });
        let at = if at.is_finite() { at } else { mission.start() };
        let (start, end) = (mission.start(), mission.end());
        let hit = |target: &str, i: usize| {
            conflicts
                .iter()
                .any(|c| c.target == target && c.index == i + 1)
        };
        let leg_hit = |k: usize| conflicts.iter().any(|c| c.leg == k + 1);

        // World-frame geometry first: it makes the default window.
        let cells: Vec<CellMark> = mission
            .cells
            .iter()
            .enumerate()
            .map(|(i, c)| {
                let moved = |t: f64| -> Vec<(f64, f64)> {
                    c.vertices
                        .iter()
                        .zip(&c.velocities)
                        .map(|(p, v)| (p[0] + (t - c.time) * v[0], p[1] + (t - c.time) * v[1]))
                        .collect()
                };
                let centroid = |t: f64| {
                    let vs = moved(t);
                    let n = vs.len() as f64;
                    let s = vs.iter().fold((0.0, 0.0), |a, p| (a.0 + p.0, a.1 + p.1));
                    (s.0 / n, s.1 / n)
                };
                CellMark {
                    outline: Vec::new(),
                    vertices: moved(at),
                    drift: [centroid(start), centroid(end)],
                    name: c.name.clone(),
                    conflict: hit("cell", i),
                }
            })
            .collect();
        let obstacles: Vec<ObstacleMark> = mission
            .obstacles
            .iter()
            .enumerate()
            .map(|(i, o)| ObstacleMark {
                name: o.name.clone(),
                vertices: o.vertices.iter().map(|v| (v.x, v.y)).collect(),
                conflict: hit("obstacle", i),
            })
            .collect();
        let mut tracks: Vec<(Vec<Sampled>, bool)> = Vec::new();
        let mut corridors_world: Vec<Outline> = Vec::new();
        let mut bbox = BBox::EMPTY;
        for (k, leg) in mission.legs.iter().enumerate() {
            match leg {
                ParsedLeg::Straight(s) => {
                    bbox.add((s.from.x, s.from.y));
                    bbox.add((s.to.x, s.to.y));
                }
                ParsedLeg::Manoeuvre(m) => {
                    let lines: Vec<Sampled> = manoeuvre_samples(&m.spec)
                        .into_iter()
                        .map(|l| {
                            l.into_iter()
                                .map(|p| p.map(|p| world_track(m, p)))
                                .collect()
                        })
                        .collect();
                    for p in lines.iter().flatten().flatten() {
                        bbox.add(*p);
                    }
                    if let Plane::Vertical { half_width, .. } = m.place.plane {
                        // In world coordinates until the window is known.
                        let c = corridor(m, half_width);
                        c.iter().for_each(|&p| bbox.add(p));
                        corridors_world.push(Outline {
                            name: format!("leg {}", k + 1),
                            pixels: c,
                            conflict: leg_hit(k),
                        });
                    }
                    tracks.push((lines, leg_hit(k)));
                }
            }
        }
        for c in &cells {
            c.vertices.iter().for_each(|&p| bbox.add(p));
            bbox.add(c.drift[0]);
            bbox.add(c.drift[1]);
        }
        for o in &obstacles {
            o.vertices.iter().for_each(|&p| bbox.add(p));
        }
        let window = match window {
            Some(w) => w,
            None => pad_window([bbox.x0, bbox.x1, bbox.y0, bbox.y1]),
        };
        let frame = Frame::new(window, MISSION_RIGHT)?;
        let name = Path::new(title)
            .file_name()
            .map_or_else(|| title.to_string(), |n| n.to_string_lossy().into_owned());
        let mut fig = MissionFigure {
            title: format!("{name} at t = {}", draw::tick_label(at)),
            at,
            frame,
            legs: Vec::new(),
            conflict_parts: Vec::new(),
            paths: Vec::new(),
            corridors: Vec::new(),
            cells,
            obstacles,
            vehicle: None,
        };
        let bounds = fig.frame.plot_bounds();
        let pixels = |pts: &[(f64, f64)]| -> Vec<Option<(f64, f64)>> {
            pts.iter().map(|&p| Some(fig.to_pixel(p))).collect()
        };
        let mut legs = Vec::new();
        let mut parts = Vec::new();
        let mut vehicle = None;
        for (k, leg) in mission.legs.iter().enumerate() {
            if let ParsedLeg::Straight(s) = leg {
                legs.extend(clip_polyline(
                    &pixels(&[(s.from.x, s.from.y), (s.to.x, s.to.y)]),
                    bounds,
                ));
                for c in conflicts.iter().filter(|c| c.leg == k + 1) {
                    for &[lo, hi] in &c.intervals {
                        parts.extend(clip_polyline(
                            &pixels(&[leg_point(s, lo), leg_point(s, hi)]),
                            bounds,
                        ));
                    }
                }
                if (s.t0..=s.t1).contains(&at) {
                    vehicle = Some(leg_point(s, at));
                }
            }
        }
        let mut paths = Vec::new();
        for (lines, hit) in &tracks {
            for l in lines {
                let px: Vec<Option<(f64, f64)>> =
                    l.iter().map(|p| p.map(|p| fig.to_pixel(p))).collect();
                for line in clip_polyline(&px, bounds) {
                    let line = thin(&line, 1.5);
                    if line.len() >= 2 {
                        paths.push((line, *hit));
                    }
                }
            }
        }
        let corridors = corridors_world
            .into_iter()
            .map(|c| Outline {
                pixels: clip_polygon(
                    &c.pixels
                        .iter()
                        .map(|&p| fig.to_pixel(p))
                        .collect::<Vec<_>>(),
                    bounds,
                ),
                ..c
            })
            .collect();
        let (win, rect) = (fig.frame.window, fig.frame.plot);
        for c in &mut fig.cells {
            let mut ring: Vec<Option<(f64, f64)>> = c
                .vertices
                .iter()
                .map(|&p| Some(to_pixel(win, rect, p)))
                .collect();
            ring.push(ring[0]);
            c.outline = clip_polyline(&ring, bounds);
        }
        fig.legs = legs;
        fig.conflict_parts = parts;
        fig.paths = paths;
        fig.corridors = corridors;
        fig.vehicle = vehicle;
        fig.frame.raster = fig.rasterize(mission)?;
        Ok(fig)
    }

    /// World coordinates to picture pixels (not rounded).
    pub fn to_pixel(&self, p: (f64, f64)) -> (f64, f64) {
        self.frame.to_pixel(p)
    }

    /// The centre of the cell in column `col`, row `row`, in world coordinates.
    pub fn cell_centre(&self, col: usize, row: usize) -> (f64, f64) {
        self.frame.cell_centre(col, row)
    }

    /// The horizontal manoeuvres' regions at every cell centre, each centre moved into the
    /// manoeuvre's frame by the placement's inverse isometry.
    fn rasterize(&self, mission: &Mission) -> Result<Raster, PlotError> {
        let mut placed = Vec::new();
        for leg in &mission.legs {
            if let ParsedLeg::Manoeuvre(m) = leg {
                if let Plane::Horizontal { .. } = m.place.plane {
                    let program = m
                        .point
                        .program()
                        .map_err(|e| PlotError::Eval(e.to_string()))?;
                    placed.push((m.place.iso, program));
                }
            }
        }
        let n_regs = placed.iter().map(|p| p.1.n_regs()).max().unwrap_or(0);
        par_raster(
            self.frame.raster.width,
            self.frame.raster.height,
            || vec![0.0; n_regs],
            |scratch, col, row| {
                let (x, y) = self.cell_centre(col, row);
                for (iso, program) in &placed {
                    let q = iso.inverse_transform_point(&Point2::new(x, y));
                    match program.eval(&[], q.x, q.y, scratch) {
                        Ok(true) | Err(crate::detect::program::ProgramError::NoBranch) => {
                            return Ok(true)
                        }
                        Ok(false) => {}
                        Err(e) => return Err(e.to_string()),
                    }
                }
                Ok(false)
            },
        )
    }

    /// The picture as an SVG document.
    pub fn svg(&self) -> Result<String, PlotError> {
        svg_of(self)
    }

    /// The picture as a PNG file (8-bit RGB).
    pub fn png(&self) -> Result<Vec<u8>, PlotError> {
        png_of(self)
    }
}
