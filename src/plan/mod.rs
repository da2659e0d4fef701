//! `corners plan PLAN.json`: check a flight plan of straight 3D segments against moving
//! weather cells, with the NASA detectors of [`corners_detect`] (Narkawicz & Hagen, Sec. III).
//!
//! A flight plan is a sequence of timed 3D waypoints; the aircraft flies a straight line at
//! constant velocity between two consecutive ones. A weather cell is a convex or non-convex
//! (well-formed, counterclockwise) polygon whose vertices each move at their own constant
//! velocity, with a floor and a ceiling that move at one vertical speed: the 3D polygon of
//! `detect_3D`. For every segment and every cell, [`run_plan`] computes the times, within the
//! lookahead window `[now, now + lookahead]`, at which the aircraft may be inside the cell
//! ([`corners_detect::conflict_intervals`], conservative: every time the aircraft is in the
//! closed cell lies in a reported interval; a reported time has the aircraft within
//! `3·buff` of the cell horizontally), in absolute time.
//!
//! # PLAN.json
//!
//! ```json
//! {
//!   "now": 0,
//!   "lookahead": 600,
//!   "buff": 0.1,
//!   "f": 0.001,
//!   "waypoints": [
//!     {"t": 0,   "x": -20000, "y": 0,    "z": 3000},
//!     {"t": 100, "x": 0,      "y": 0,    "z": 3000},
//!     {"t": 200, "x": 20000,  "y": 1000, "z": 5000}
//!   ],
//!   "cells": [
//!     {"name": "storm",
//!      "vertices": [[-2000, -2000], [2000, -2000], [2000, 2000], [-2000, 2000]],
//!      "velocity": [10, 0],
//!      "floor": 0, "ceiling": 10000, "vertical_speed": 0}
//!   ]
//! }
//! ```
//!
//! Units are any consistent ones (SI in practice: metres, seconds, metres per second).
//!
//! | field | meaning |
//! | --- | --- |
//! | `waypoints` | required, at least 2: objects `{"t", "x", "y", "z"}`, times strictly increasing |
//! | `cells` | required (may be empty): the weather cells |
//! | `now` | optional: the start of the lookahead window (default: the first waypoint's time) |
//! | `lookahead` | optional, `>= 0`: the window's length (default: up to the last waypoint) |
//! | `buff` | optional, `> 0`: the detectors' buffer distance (default 0.1) |
//! | `f` | optional, `> 0`: the detectors' relative edge tolerance (default 0.001) |
//!
//! A cell is an object with
//!
//! | field | meaning |
//! | --- | --- |
//! | `name` | optional string (default: `cell K`, 1-based) |
//! | `vertices` | required, at least 3 `[x, y]`, counterclockwise, well formed (Sec. II.J) |
//! | `velocity` | `[vx, vy]`: one velocity for every vertex (a translating cell) |
//! | `velocities` | one `[vx, vy]` per vertex (a warping cell); give `velocity` or `velocities`, or neither for a still cell |
//! | `floor`, `ceiling` | required, `floor <= ceiling`: the altitude range at time `time` |
//! | `vertical_speed` | optional (default 0): the speed of floor and ceiling |
//! | `time` | optional: the time at which `vertices`, `floor` and `ceiling` hold (default: `now`) |
//!
//! Unknown fields are errors (a misspelt `flor` is not silently ignored). Every error names the
//! field (`cells[1].floor`), the segment (`segment 2 (waypoints 2 -> 3)`) or the cell
//! (`cell 1 "storm"`) and says what is wrong; nothing panics.
//!
//! # Output
//!
//! One line per (segment, cell) pair in conflict, in segment then cell order, segments and
//! waypoints numbered from 1:
//!
//! ```text
//! segment 1 (waypoints 1 -> 2), cell 1 "storm": [80.013, 100.000]
//! segment 2 (waypoints 2 -> 3), cell 1 "storm": [100.000, 110.012]
//! ```
//!
//! Times are absolute, printed to the millisecond, rounded outward (the start down, the end up);
//! or the single line `no conflict`. [`PlanReport::to_json`] gives the same at full precision.
//!
//! # How
//!
//! Each cell is moved to `now` and checked once (well formed, and a warping cell stays simple
//! over the lookahead, as [`corners_detect::Polygon3d::new`] checks). Each segment's line is
//! extrapolated to `now`; the conflict intervals of that line over `[0, end − now]` are clipped
//! to the part of the segment inside the window, so a segment that starts after `now` is
//! checked with the same cell.
//!
//! ```
//! let plan = r#"{"waypoints": [{"t": 0, "x": -10, "y": 1, "z": 50}, {"t": 20, "x": 10, "y": 1, "z": 50}],
//!   "cells": [{"vertices": [[0, 0], [2, 0], [2, 2], [0, 2]], "floor": 0, "ceiling": 100}]}"#;
//! let report = corners::plan::run_plan(plan).unwrap();
//! // In conflict from t = 10 to t = 12: the ends are widened for rounding, then printed
//! // outward to the millisecond.
//! assert_eq!(report.to_string(), "segment 1 (waypoints 1 -> 2), cell 1 \"cell 1\": [9.999, 12.001]\n");
//! let [lo, hi] = report.conflicts[0].intervals[0];
//! assert!((lo - 10.0).abs() < 1e-9 && (hi - 12.0).abs() < 1e-9);
//! ```

use corners_detect::{IntervalList, Polygon3d, Vect2};
use serde::Serialize;
use serde_json::{Map, Value};
use std::fmt;

pub mod exact;
pub mod geodetic;
pub mod mission;
pub mod regions;
pub use mission::{mission_or_plan, parse_mission, run_plan_in, Mission, MissionConflict, Report};

/// The most conflict intervals reported per (segment, cell) pair (more are merged).
const MAX_INTERVALS: usize = 256;

/// The default buffer distance (PolyCARP's `buff`).
pub const DEFAULT_BUFF: f64 = 0.1;
/// The default relative edge tolerance (PolyCARP's `fac`).
pub const DEFAULT_F: f64 = 0.001;

/// Why a plan was rejected.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The text is not JSON.
    #[error("PLAN.json is not valid JSON: {0}")]
    Json(String),
    /// A field is missing, of the wrong type, or out of range.
    #[error("{path}: {message}")]
    Field {
        /// Where, e.g. `cells[1].floor`.
        path: String,
        /// What is wrong.
        message: String,
    },
    /// A segment is wrong (its times do not increase, ...).
    #[error("segment {segment} (waypoints {segment} -> {}): {message}", .segment + 1)]
    Segment {
        /// The 1-based segment number.
        segment: usize,
        /// What is wrong.
        message: String,
    },
    /// A cell is rejected by the detectors (clockwise, not well formed, ...).
    #[error("cell {cell} {name:?}: {message}")]
    Cell {
        /// The 1-based cell number.
        cell: usize,
        /// The cell's name.
        name: String,
        /// What is wrong.
        message: String,
    },
}

/// A timed 3D waypoint.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Waypoint {
    /// Time.
    pub t: f64,
    /// East.
    pub x: f64,
    /// North.
    pub y: f64,
    /// Altitude.
    pub z: f64,
}

/// A weather cell, as read (its vertices at `time`).
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Cell {
    /// Its name.
    pub name: String,
    /// Counterclockwise vertices at `time`.
    pub vertices: Vec<[f64; 2]>,
    /// One velocity per vertex.
    pub velocities: Vec<[f64; 2]>,
    /// The floor at `time`.
    pub floor: f64,
    /// The ceiling at `time`.
    pub ceiling: f64,
    /// The vertical speed of floor and ceiling.
    pub vertical_speed: f64,
    /// When `vertices`, `floor` and `ceiling` hold.
    pub time: f64,
}

/// A parsed, validated flight plan.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Plan {
    /// The start of the lookahead window.
    pub now: f64,
    /// Its length.
    pub lookahead: f64,
    /// The buffer distance.
    pub buff: f64,
    /// The relative edge tolerance.
    pub f: f64,
    /// The waypoints, times strictly increasing.
    pub waypoints: Vec<Waypoint>,
    /// The cells.
    pub cells: Vec<Cell>,
}

/// The conflicts of one segment with one cell.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Conflict {
    /// The 1-based segment number (segment `k` joins waypoints `k` and `k + 1`).
    pub segment: usize,
    /// The 1-based cell number.
    pub cell: usize,
    /// The cell's name.
    pub cell_name: String,
    /// Sorted, disjoint closed intervals `[t_in, t_out]` of absolute time.
    pub intervals: Vec<[f64; 2]>,
    /// Whether intervals beyond the capacity were merged (a superset).
    pub coarsened: bool,
}

/// The result of [`run_plan`].
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct PlanReport {
    /// The lookahead window `[now, now + lookahead]`.
    pub window: [f64; 2],
    /// The number of segments.
    pub segments: usize,
    /// The number of cells.
    pub cells: usize,
    /// One entry per (segment, cell) pair in conflict, in segment then cell order.
    pub conflicts: Vec<Conflict>,
}

impl PlanReport {
    /// The report as one JSON object (full-precision times).
    pub fn to_json(&self) -> String {
        serde_json::to_string_pretty(self).unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}"))
    }
}

/// Rounds down (`dir < 0`) or up to the millisecond, for printing.
/// Conflict intervals as `[lo, hi], ...` in whole milliseconds rounded outward, then a note
/// when later intervals were merged, and the end of the line.
pub(crate) fn write_intervals(
    f: &mut fmt::Formatter<'_>,
    intervals: &[[f64; 2]],
    coarsened: bool,
) -> fmt::Result {
    for (k, [lo, hi]) in intervals.iter().enumerate() {
        if k > 0 {
            write!(f, ", ")?;
        }
        write!(f, "[{}, {}]", millis(*lo, -1.0), millis(*hi, 1.0))?;
    }
    if coarsened {
        write!(f, " (later intervals merged)")?;
    }
    writeln!(f)
}

pub(crate) fn millis(t: f64, dir: f64) -> String {
    let ms = t * 1000.0;
    let r = if dir < 0.0 { ms.floor() } else { ms.ceil() };
    // `ms` itself is rounded: step once more outward when the product was not exact.
    let r = if (r / 1000.0 - t) * dir < 0.0 {
        r + dir
    } else {
        r
    };
    let s = format!("{:.3}", r / 1000.0);
    if s == "-0.000" {
        "0.000".into()
    } else {
        s
    }
}

impl fmt::Display for PlanReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.conflicts.is_empty() {
            return writeln!(f, "no conflict");
        }
        for c in &self.conflicts {
            write!(
                f,
                "segment {} (waypoints {} -> {}), cell {} {:?}: ",
                c.segment,
                c.segment,
                c.segment + 1,
                c.cell,
                c.cell_name
            )?;
            write_intervals(f, &c.intervals, c.coarsened)?;
        }
        Ok(())
    }
}

/// A JSON object being read, with its path for messages and the fields it accepts.
pub(crate) struct Obj<'a> {
    pub(crate) path: String,
    pub(crate) map: &'a Map<String, Value>,
}

pub(crate) fn field_err(path: &str, message: impl Into<String>) -> PlanError {
    PlanError::Field {
        path: path.to_string(),
        message: message.into(),
    }
}

pub(crate) fn as_obj<'a>(v: &'a Value, path: &str) -> Result<Obj<'a>, PlanError> {
    v.as_object()
        .map(|map| Obj {
            path: path.to_string(),
            map,
        })
        .ok_or_else(|| field_err(path, format!("expected an object, found {}", kind(v))))
}

pub(crate) fn kind(v: &Value) -> &'static str {
    match v {
        Value::Null => "null",
        Value::Bool(_) => "a boolean",
        Value::Number(_) => "a number",
        Value::String(_) => "a string",
        Value::Array(_) => "an array",
        Value::Object(_) => "an object",
    }
}

pub(crate) fn number(v: &Value, path: &str) -> Result<f64, PlanError> {
    let x = v
        .as_f64()
        .ok_or_else(|| field_err(path, format!("expected a number, found {}", kind(v))))?;
    if x.is_finite() {
        Ok(x)
    } else {
        Err(field_err(path, "the number is not finite"))
    }
}

pub(crate) fn vect(v: &Value, path: &str) -> Result<[f64; 2], PlanError> {
    match v.as_array().map(Vec::as_slice) {
        Some([x, y]) => Ok([
            number(x, &format!("{path}[0]"))?,
            number(y, &format!("{path}[1]"))?,
        ]),
        _ => Err(field_err(
            path,
            format!("expected a vector [x, y], found {}", kind(v)),
        )),
    }
}

pub(crate) fn vects(v: &Value, path: &str) -> Result<Vec<[f64; 2]>, PlanError> {
    v.as_array()
        .ok_or_else(|| {
            field_err(
                path,
                format!(
                    "expected an array of vectors [[x, y], ...], found {}",
                    kind(v)
                ),
            )
        })?
        .iter()
        .enumerate()
        .map(|(i, x)| vect(x, &format!("{path}[{i}]")))
        .collect()
}

impl<'a> Obj<'a> {
    pub(crate) fn sub(&self, key: &str) -> String {
        if self.path.is_empty() {
            key.to_string()
        } else {
            format!("{}.{key}", self.path)
        }
    }

    pub(crate) fn only(&self, keys: &[&str]) -> Result<(), PlanError> {
        for k in self.map.keys() {
            if !keys.contains(&k.as_str()) {
                let at = if self.path.is_empty() {
                    "PLAN.json"
                } else {
                    &self.path
                };
                return Err(field_err(
                    at,
                    format!("unknown field `{k}` (expected one of: {})", keys.join(", ")),
                ));
            }
        }
        Ok(())
    }

    pub(crate) fn opt(&self, key: &str) -> Option<&'a Value> {
        self.map.get(key)
    }

    pub(crate) fn req(&self, key: &str) -> Result<&'a Value, PlanError> {
        self.map
            .get(key)
            .ok_or_else(|| field_err(&self.sub(key), "missing"))
    }

    pub(crate) fn num(&self, key: &str) -> Result<f64, PlanError> {
        number(self.req(key)?, &self.sub(key))
    }

    pub(crate) fn opt_num(&self, key: &str) -> Result<Option<f64>, PlanError> {
        self.opt(key).map(|v| number(v, &self.sub(key))).transpose()
    }

    pub(crate) fn array(&self, key: &str) -> Result<&'a [Value], PlanError> {
        let v = self.req(key)?;
        v.as_array().map(Vec::as_slice).ok_or_else(|| {
            field_err(
                &self.sub(key),
                format!("expected an array, found {}", kind(v)),
            )
        })
    }
}

/// Parses and validates PLAN.json text.
pub fn parse_plan(text: &str) -> Result<Plan, PlanError> {
    let root: Value = serde_json::from_str(text).map_err(|e| PlanError::Json(e.to_string()))?;
    let top = as_obj(&root, "PLAN.json")?;
    let top = Obj {
        path: String::new(),
        ..top
    };
    top.only(&["now", "lookahead", "buff", "f", "waypoints", "cells"])?;

    let mut waypoints = Vec::new();
    for (i, w) in top.array("waypoints")?.iter().enumerate() {
        let o = as_obj(w, &format!("waypoints[{i}]"))?;
        o.only(&["t", "x", "y", "z"])?;
        waypoints.push(Waypoint {
            t: o.num("t")?,
            x: o.num("x")?,
            y: o.num("y")?,
            z: o.num("z")?,
        });
    }
    if waypoints.len() < 2 {
        return Err(field_err(
            "waypoints",
            format!(
                "a plan needs at least 2 waypoints (one segment), found {}",
                waypoints.len()
            ),
        ));
    }
    for (k, w) in waypoints.windows(2).enumerate() {
        if w[1].t <= w[0].t {
            return Err(PlanError::Segment {
                segment: k + 1,
                message: format!(
                    "times must increase strictly, found t = {} then t = {}",
                    w[0].t, w[1].t
                ),
            });
        }
    }
    let first = waypoints[0].t;
    let last = waypoints[waypoints.len() - 1].t;
    let now = top.opt_num("now")?.unwrap_or(first);
    let lookahead = match top.opt_num("lookahead")? {
        Some(l) if l < 0.0 => return Err(field_err("lookahead", "must be >= 0")),
        Some(l) => l,
        None => (last - now).max(0.0),
    };
    if !(now + lookahead).is_finite() {
        return Err(field_err("lookahead", "now + lookahead is not finite"));
    }
    let buff = top.opt_num("buff")?.unwrap_or(DEFAULT_BUFF);
    if buff <= 0.0 {
        return Err(field_err("buff", "must be > 0"));
    }
    let f = top.opt_num("f")?.unwrap_or(DEFAULT_F);
    if f <= 0.0 {
        return Err(field_err("f", "must be > 0"));
    }

    let cells = parse_cells(&top, now, &geodetic::Frame::Cartesian)?;
    Ok(Plan {
        now,
        lookahead,
        buff,
        f,
        waypoints,
        cells,
    })
}

/// The `cells` array of a plan (every cell's `time` defaults to `now`), vertices in `frame`.
pub(crate) fn parse_cells(
    top: &Obj<'_>,
    now: f64,
    frame: &geodetic::Frame,
) -> Result<Vec<Cell>, PlanError> {
    let mut cells = Vec::new();
    for (i, c) in top.array("cells")?.iter().enumerate() {
        let o = as_obj(c, &format!("cells[{i}]"))?;
        o.only(&[
            "name",
            "vertices",
            "velocity",
            "velocities",
            "floor",
            "ceiling",
            "vertical_speed",
            "time",
        ])?;
        let name = match o.opt("name") {
            None => format!("cell {}", i + 1),
            Some(Value::String(s)) => s.clone(),
            Some(v) => {
                return Err(field_err(
                    &o.sub("name"),
                    format!("expected a string, found {}", kind(v)),
                ))
            }
        };
        let vertices = frame.xys(o.req("vertices")?, &o.sub("vertices"))?;
        if vertices.len() < 3 {
            return Err(field_err(
                &o.sub("vertices"),
                format!("a cell needs at least 3 vertices, found {}", vertices.len()),
            ));
        }
        let velocities = match (o.opt("velocity"), o.opt("velocities")) {
            (Some(_), Some(_)) => return Err(field_err(
                &o.path,
                "give `velocity` (one for all vertices) or `velocities` (one per vertex), not both",
            )),
            (Some(v), None) => vec![vect(v, &o.sub("velocity"))?; vertices.len()],
            (None, Some(v)) => {
                let vs = vects(v, &o.sub("velocities"))?;
                if vs.len() != vertices.len() {
                    return Err(field_err(
                        &o.sub("velocities"),
                        format!(
                            "{} velocities for {} vertices (need one per vertex)",
                            vs.len(),
                            vertices.len()
                        ),
                    ));
                }
                vs
            }
            (None, None) => vec![[0.0, 0.0]; vertices.len()],
        };
        let floor = o.num("floor")?;
        let ceiling = o.num("ceiling")?;
        if floor > ceiling {
            return Err(field_err(
                &o.sub("floor"),
                format!("the floor {floor} is above the ceiling {ceiling}"),
            ));
        }
        cells.push(Cell {
            name,
            vertices,
            velocities,
            floor,
            ceiling,
            vertical_speed: o.opt_num("vertical_speed")?.unwrap_or(0.0),
            time: o.opt_num("time")?.unwrap_or(now),
        });
    }
    Ok(cells)
}

/// A cell moved to `now`.
struct CellAtNow {
    poly: Vec<Vect2>,
    vels: Vec<Vect2>,
    floor: f64,
    ceiling: f64,
    vsp: f64,
}

fn cell_at(c: &Cell, now: f64) -> CellAtNow {
    let dt = now - c.time;
    CellAtNow {
        poly: c
            .vertices
            .iter()
            .zip(&c.velocities)
            .map(|(p, v)| Vect2::new(p[0] + dt * v[0], p[1] + dt * v[1]))
            .collect(),
        vels: c
            .velocities
            .iter()
            .map(|v| Vect2::new(v[0], v[1]))
            .collect(),
        floor: c.floor + dt * c.vertical_speed,
        ceiling: c.ceiling + dt * c.vertical_speed,
        vsp: c.vertical_speed,
    }
}

/// Widens `t` outward by a few ulps of its magnitude (`dir` = -1 down, +1 up).
fn widen(t: f64, dir: f64) -> f64 {
    t + dir * 4.0 * f64::EPSILON * t.abs()
}

/// Checks a parsed plan: the conflicts of every segment with every cell.
pub fn check_plan(plan: &Plan) -> Result<PlanReport, PlanError> {
    let (now, end) = (plan.now, plan.now + plan.lookahead);
    let cells: Vec<CellAtNow> = plan.cells.iter().map(|c| cell_at(c, now)).collect();
    let mut checked = Vec::with_capacity(cells.len());
    for (i, (c, at)) in plan.cells.iter().zip(&cells).enumerate() {
        let p = Polygon3d::new(
            &at.poly,
            &at.vels,
            at.floor,
            at.ceiling,
            at.vsp,
            plan.buff,
            plan.f,
            plan.lookahead,
        )
        .map_err(|e| PlanError::Cell {
            cell: i + 1,
            name: c.name.clone(),
            message: if c.time != now {
                format!("{e} (at now = {now}, moved from time {})", c.time)
            } else {
                e.to_string()
            },
        })?;
        checked.push(p);
    }
    let mut conflicts = Vec::new();
    for (k, w) in plan.waypoints.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let (start, stop) = (a.t.max(now), b.t.min(end));
        if start > stop {
            continue;
        }
        let dt = b.t - a.t;
        let v = Vect2::new((b.x - a.x) / dt, (b.y - a.y) / dt);
        let vz = (b.z - a.z) / dt;
        // The segment's line at `now` (extrapolated when the segment starts later or earlier).
        let back = now - a.t;
        let s = Vect2::new(a.x + back * v.x, a.y + back * v.y);
        let sz = a.z + back * vz;
        let horizon = stop - now;
        let seg_err = |e: corners_detect::DetectError| PlanError::Segment {
            segment: k + 1,
            message: e.to_string(),
        };
        for (i, p) in checked.iter().enumerate() {
            let list: IntervalList<MAX_INTERVALS> = p
                .conflict_intervals(horizon.min(plan.lookahead), s, v, sz, vz)
                .map_err(seg_err)?;
            let intervals: Vec<[f64; 2]> = list
                .as_slice()
                .iter()
                .filter_map(|iv| {
                    let lo = widen(now + iv.lo, -1.0).max(start);
                    let hi = widen(now + iv.hi, 1.0).min(stop);
                    (lo <= hi).then_some([lo, hi])
                })
                .collect();
            if !intervals.is_empty() {
                conflicts.push(Conflict {
                    segment: k + 1,
                    cell: i + 1,
                    cell_name: plan.cells[i].name.clone(),
                    intervals,
                    coarsened: list.coarsened(),
                });
            }
        }
    }
    Ok(PlanReport {
        window: [now, end],
        segments: plan.waypoints.len() - 1,
        cells: plan.cells.len(),
        conflicts,
    })
}

/// `corners plan`: parses, validates and checks PLAN.json text.
pub fn run_plan(text: &str) -> Result<PlanReport, PlanError> {
    check_plan(&parse_plan(text)?)
}
