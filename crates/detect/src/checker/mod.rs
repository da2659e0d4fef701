//! The mission checker: one plan of straight 3D legs and placed curved manoeuvres, on one
//! clock, against moving weather cells and static ground obstacles (issue 12).
//!
//! # Straight legs (Narkawicz & Hagen, Sec. III, with the vehicle's extent)
//! A straight leg flies from `from` at `t0` to `to` at `t1` at constant velocity. The
//! detectors treat the aircraft as a point; a vehicle polygon `V` (offsets from the reference
//! point) meets a cell `C` exactly when the reference point is in `C ⊕ (−V)` (the Minkowski
//! sum with the reflected vehicle). The checker grows each cell so:
//! - a **translating** cell (one velocity) becomes `hull(C) ⊕ (−V)`, translating with it: exact
//!   for a convex cell; a non-convex cell is replaced by its convex hull (the documented
//!   enlargement);
//! - a **warping** cell (one velocity per vertex) is checked over sub-windows `[a, b]` of the
//!   leg; on each, in the frame moving at the mean velocity `v̄`, every vertex stays on the
//!   segment from `p_i(a)` to `p_i(a) + (v_i − v̄)(b − a)` (it is a convex combination of the
//!   two), so `hull{p_i(a), p_i(a) + (v_i − v̄)(b − a)} ⊕ (−V)` translating at `v̄` contains
//!   every position of the grown cell. The sub-windows are as many as make
//!   `max |v_i − v̄| (b − a)` at most [`Checker::warp_growth`] (at most [`MAX_SUB_WINDOWS`]);
//! - the vehicle is first grown by a square of 8 ulps of the coordinates' magnitude, which
//!   covers the rounding of the vertex sums and moves; a grown polygon that the detectors
//!   would refuse (vertices closer than `2·BUFF`, a corner sharper than 3°) is replaced by its
//!   bounding rectangle with sides at least `4·BUFF`.
//!
//! Vertically, the vehicle reaches `below` under and `above` over its reference point, so the
//! cell's slab grows by those. The conflict intervals then come from
//! [`Polygon3d::conflict_intervals`]: every time the vehicle polygon meets the closed cell lies
//! in a reported interval. **Over-approximation**: a reported time has the grown, hulled cell
//! within `3·BUFF` of the reference point, where the hull adds the cell's concavities and a
//! warping cell adds at most `warp_growth` (or, past [`MAX_SUB_WINDOWS`], its actual drift).
//!
//! # Manoeuvres (active-corners paper, Eq. 6, placed by an isometry)
//! A manoeuvre is a generated region `unsafe(xo, yo)` in its own frame, placed in the world by
//! a [`Placement`] (start point and heading, [`nalgebra::Isometry2`]), flown during
//! `[t0, t1]`. The region is the set of obstacle reference points the vehicle meets anywhere
//! on its trajectory, so it holds whatever the timing on the manoeuvre.
//! - A **static point** is moved into the manoeuvre's frame and evaluated. With the area region
//!   (below), it is evaluated as a square of 8 ulps of its coordinates, which covers the
//!   rounding of the frame change.
//! - A **static polygon** and a **moving cell** are boxed: the cell's swept bounding rectangle
//!   over `[t0, t1]`, in the manoeuvre frame, is an obstacle with area, evaluated through a
//!   region generated once with symbolic obstacle half-width and half-height (the manoeuvre's
//!   spec with `obstacle rectangle(2*wo, 2*ho)`, Appendix B; `examples/obstacle_area.corners`),
//!   its last two parameters. Nothing is generated at run time. **Soundness**: every vertex
//!   moves linearly, so at each `t ∈ [t0, t1]` the cell lies in the convex hull of its
//!   vertices at `t0` and at `t1` (a convex combination of the two), and so in the frame
//!   rectangle bounding those `2n` points (widened by the rotation's rounding); the region of
//!   an obstacle rectangle contains every reference point where the vehicle meets any point of
//!   that rectangle. The altitudes (the plane's other axis) are checked the same way: the
//!   cell's floor-to-ceiling range over the window against the vehicle's band.
//!   **Over-approximation**: the rectangle adds the cell's sweep over the whole window (the
//!   vehicle is taken to be anywhere on the manoeuvre at any time of it) and the corners of
//!   the bounding box; a polygon obstacle adds the corners of its box. The checker stays with
//!   the box (nothing is generated at run time); `corners plan` refines, at plan load, each
//!   (horizontal manoeuvre, polygon obstacle) pair this test reports by the region generated
//!   with the obstacle's own shape (`corners::plan::exact` in the root package).
//!
//! A region undefined at an obstacle ([`ProgramError::NoBranch`]) counts as a conflict.
//! Rounding inside the region's own evaluation is the region's business: a compiled
//! [`Program`](crate::program::Program) is evaluated by
//! [`Program::eval_conservative`](crate::program::Program::eval_conservative) (outward-rounded
//! enclosures, issue 11), so its "safe" is a proof over the reals at the point or box it is
//! given; with the area region that box covers the frame change's rounding (the ulps
//! above), while a point region alone (no area region) is given the rounded frame point. What
//! it adds to the
//! exact region is a band of a few ulps of the coordinates around the region's boundary
//! (where an atom is undecided), and the whole undecided part of a `root_k` transition.
//! An [`FnRegion`] is as sound as its function.
//!
//! # Broad phase
//! Before the narrow phase above, a pair is skipped when conservative world boxes say the
//! two cannot meet during the leg's window ([`Checker::broad_phase`], on by default): a
//! straight leg's segment grown by the vehicle and by the narrow phase's own
//! over-approximation (`4·buff + warp_growth`, so that skipping changes almost no report),
//! and each sub-window of it against a warping cell; a cell's vertices at both ends of the
//! window (every position between is a convex combination of them); an obstacle's exact box;
//! a manoeuvre's swept vehicle, when its region bounds it ([`Region::unsafe_box`], e.g. a
//! [`Bounded`] region with the box computed at plan-load time), placed by the isometry. Each
//! box is widened by the rounding of its own computation, so a skipped pair is apart over the
//! reals.
//!
//! Nothing allocates: polygons are borrowed slices, the grown polygons live in fixed buffers
//! (cells up to [`MAX_CELL_VERTICES`] vertices, vehicles up to [`MAX_VEHICLE_VERTICES`]), the
//! registers in a caller-provided [`Scratch`], and conflicts go to a callback.
//!
//! ```
//! use corners_detect::checker::{Checker, Target, FnRegion, Leg, Manoeuvre, Placement, Plane, Scratch, StraightLeg, Cell, Vehicle};
//! use corners_detect::Vect2;
//! use nalgebra::{Point2, Point3};
//! // A manoeuvre whose unsafe region is the disc of radius 50 around its start (a hover),
//! // and the same with an obstacle rectangle of half-sizes (p0, p1): the grown disc's box.
//! let hover = FnRegion { n_params: 0, f: |_, x, y| x * x + y * y <= 2500.0 };
//! let hover_area = FnRegion { n_params: 2, f: |p, x, y| x.abs() <= 50.0 + p[0] && y.abs() <= 50.0 + p[1] };
//! let legs = [
//!     Leg::Straight(StraightLeg { t0: 0.0, t1: 100.0, from: Point3::new(-10000.0, 0.0, 3000.0), to: Point3::new(0.0, 0.0, 3000.0) }),
//!     Leg::Manoeuvre(Manoeuvre {
//!         t0: 100.0, t1: 160.0,
//!         place: Placement::new(Point2::new(0.0, 0.0), 0.0, Plane::Horizontal { z: [2900.0, 3100.0] }),
//!         region: &hover, params: &[], area: Some(&hover_area),
//!     }),
//! ];
//! let square = [[-1000.0, -1000.0], [1000.0, -1000.0], [1000.0, 1000.0], [-1000.0, 1000.0]].map(Vect2::from);
//! let vels = [Vect2::new(-5.0, 0.0); 4];
//! let cells = [Cell { vertices: &square, velocities: &vels, floor: 0.0, ceiling: 10000.0, vertical_speed: 0.0, time: 0.0 }];
//! let checker = Checker::new(&legs, &cells, &[], Vehicle::POINT, 0.1, 1e-3).unwrap();
//! let mut found = Vec::new();
//! checker.check(&mut Scratch::none(), |c| found.push((c.leg, c.target, c.intervals[0]))).unwrap();
//! // The leg enters the cell at t = 9000/105 (closing at 105 m/s); the hover is in its sweep.
//! assert_eq!(found.len(), 2);
//! assert!((found[0].2.lo - 9000.0 / 105.0).abs() < 1e-6 && found[0].2.hi == 100.0);
//! assert_eq!((found[1].0, found[1].1, found[1].2.lo), (1, Target::Cell(0), 100.0));
//! ```

mod broad;
mod frame;
mod hull;
mod manoeuvre;
mod region;
mod straight;

pub use frame::{Placement, Plane};
pub use region::{Bounded, FnRegion, Rect, Region, Scratch, ScratchLen};

use crate::program::ProgramError;
use crate::{DetectError, Interval, IntervalList, Polygon3d, Vect2};
use core::fmt;
use hull::{grow_by_rounding, hull, make_well_formed, minkowski, Convex, MAX_GROWN, MAX_POINTS};
use nalgebra::{Point2, Point3};

/// The most vertices of a cell or polygon obstacle.
pub const MAX_CELL_VERTICES: usize = 64;
/// The most vertices of the vehicle polygon.
pub const MAX_VEHICLE_VERTICES: usize = 16;
/// The most parameters of a manoeuvre's area region (its own and the two half-sizes).
pub const MAX_PARAMS: usize = 32;
/// The most sub-windows a warping cell is split into on one straight leg.
pub const MAX_SUB_WINDOWS: usize = 64;
/// The most conflict intervals reported per (leg, cell) pair (more are merged).
pub const MAX_INTERVALS: usize = 64;

/// The vehicle: a convex polygon of offsets from its reference point (either orientation;
/// empty for a point), and its vertical reach below and above the reference point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Vehicle<'a> {
    /// Offsets from the reference point (the vehicle is their convex hull).
    pub polygon: &'a [Vect2],
    /// How far it reaches below its reference point.
    pub below: f64,
    /// How far it reaches above it.
    pub above: f64,
}

impl Vehicle<'_> {
    /// A point vehicle (the detectors' aircraft).
    pub const POINT: Vehicle<'static> = Vehicle {
        polygon: &[],
        below: 0.0,
        above: 0.0,
    };
}

/// A straight 3D leg: from `from` at `t0` to `to` at `t1`, at constant velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StraightLeg {
    /// Start time.
    pub t0: f64,
    /// End time (`> t0`).
    pub t1: f64,
    /// Where the reference point is at `t0`.
    pub from: Point3<f64>,
    /// Where it is at `t1`.
    pub to: Point3<f64>,
}

/// A curved manoeuvre: a generated region placed in the world, flown during `[t0, t1]`.
#[derive(Clone, Copy)]
pub struct Manoeuvre<'a> {
    /// Start time.
    pub t0: f64,
    /// End time (`>= t0`).
    pub t1: f64,
    /// Where the region's frame is in the world.
    pub place: Placement,
    /// The region as generated (point obstacles).
    pub region: &'a dyn Region,
    /// Its parameter values.
    pub params: &'a [f64],
    /// The region with `obstacle rectangle(2*wo, 2*ho)`: parameters `params`, then `wo`, `ho`.
    /// Needed for cells and polygon obstacles.
    pub area: Option<&'a dyn Region>,
}

impl fmt::Debug for Manoeuvre<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Manoeuvre")
            .field("t0", &self.t0)
            .field("t1", &self.t1)
            .field("place", &self.place)
            .field("params", &self.params)
            .field("area", &self.area.is_some())
            .finish()
    }
}

/// One leg of a plan.
#[derive(Clone, Copy, Debug)]
pub enum Leg<'a> {
    /// A straight 3D leg.
    Straight(StraightLeg),
    /// A placed manoeuvre.
    Manoeuvre(Manoeuvre<'a>),
}

impl Leg<'_> {
    /// The leg's time window.
    pub fn window(&self) -> [f64; 2] {
        match self {
            Leg::Straight(s) => [s.t0, s.t1],
            Leg::Manoeuvre(m) => [m.t0, m.t1],
        }
    }
}

/// A moving weather cell: vertices at `time`, one velocity per vertex, a floor and a ceiling
/// at `time` moving at `vertical_speed` (the 3D polygon of Sec. III).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Cell<'a> {
    /// Counterclockwise, well-formed vertices at `time`.
    pub vertices: &'a [Vect2],
    /// One velocity per vertex.
    pub velocities: &'a [Vect2],
    /// The floor at `time`.
    pub floor: f64,
    /// The ceiling at `time`.
    pub ceiling: f64,
    /// The speed of floor and ceiling.
    pub vertical_speed: f64,
    /// When `vertices`, `floor` and `ceiling` hold.
    pub time: f64,
}

/// A static ground obstacle with an altitude range `z = [bottom, top]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Obstacle<'a> {
    /// A point (a mast): `at`, from `z[0]` to `z[1]`.
    Point {
        /// Where.
        at: Point2<f64>,
        /// Bottom and top.
        z: [f64; 2],
    },
    /// A polygon (a building), counterclockwise, from `z[0]` to `z[1]`.
    Polygon {
        /// The vertices.
        vertices: &'a [Vect2],
        /// Bottom and top.
        z: [f64; 2],
    },
}

/// What a leg meets.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Target {
    /// Cell `k` (0-based, in the order given).
    Cell(usize),
    /// Obstacle `k` (0-based).
    Obstacle(usize),
}

/// A conflict found by [`Checker::check`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Conflict<'c> {
    /// The 0-based leg.
    pub leg: usize,
    /// What it meets.
    pub target: Target,
    /// Straight legs: the conflict intervals (absolute time, sorted, disjoint). Manoeuvres:
    /// the manoeuvre's window `[t0, t1]` (the region does not say when).
    pub intervals: &'c [Interval],
    /// Whether intervals beyond [`MAX_INTERVALS`] were merged (a superset).
    pub coarsened: bool,
}

/// Why a plan cannot be checked.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CheckError {
    /// A value is not finite or out of range; the field is named.
    Invalid {
        /// The 0-based leg, cell or obstacle, with its kind.
        at: Where,
        /// The field.
        field: &'static str,
        /// What is wrong.
        problem: &'static str,
    },
    /// The detectors refuse a (grown) cell or a query.
    Detect {
        /// Where.
        at: Where,
        /// The leg being checked, if any.
        leg: Option<usize>,
        /// The detectors' error.
        error: DetectError,
    },
    /// A region's evaluation failed (other than being undefined, which is a conflict).
    Region {
        /// The 0-based leg.
        leg: usize,
        /// The evaluation error.
        error: ProgramError,
    },
}

/// The part of a plan an error is about.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Where {
    /// A leg.
    Leg(usize),
    /// A cell.
    Cell(usize),
    /// An obstacle.
    Obstacle(usize),
    /// The vehicle.
    Vehicle,
    /// The checker's tolerances.
    Tolerances,
}

impl fmt::Display for Where {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Where::Leg(k) => write!(f, "leg {}", k + 1),
            Where::Cell(k) => write!(f, "cell {}", k + 1),
            Where::Obstacle(k) => write!(f, "obstacle {}", k + 1),
            Where::Vehicle => f.write_str("the vehicle"),
            Where::Tolerances => f.write_str("the tolerances"),
        }
    }
}

impl fmt::Display for CheckError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CheckError::Invalid { at, field, problem } => write!(f, "{at}: `{field}` {problem}"),
            CheckError::Detect {
                at,
                leg: Some(l),
                error,
            } => write!(f, "{at}, on leg {}: {error}", l + 1),
            CheckError::Detect { at, error, .. } => write!(f, "{at}: {error}"),
            CheckError::Region { leg, error } => write!(f, "leg {}: region: {error}", leg + 1),
        }
    }
}

fn invalid(at: Where, field: &'static str, problem: &'static str) -> CheckError {
    CheckError::Invalid { at, field, problem }
}

fn finite(x: f64, at: Where, field: &'static str) -> Result<(), CheckError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(invalid(at, field, "is not finite"))
    }
}

fn finite_all(v: &[Vect2], at: Where, field: &'static str) -> Result<(), CheckError> {
    v.iter()
        .try_for_each(|p| finite(p.x, at, field).and_then(|()| finite(p.y, at, field)))
}

/// A checked plan; see the module docs.
#[derive(Clone, Copy, Debug)]
pub struct Checker<'a> {
    legs: &'a [Leg<'a>],
    cells: &'a [Cell<'a>],
    obstacles: &'a [Obstacle<'a>],
    vehicle: Vehicle<'a>,
    buff: f64,
    f: f64,
    /// The most a warping cell's sub-window hull may add to the cell on a straight leg.
    pub warp_growth: f64,
    /// Whether pairs whose world boxes are apart skip the narrow phase (default `true`;
    /// `false` only to measure or test the broad phase).
    pub broad_phase: bool,
}

impl<'a> Checker<'a> {
    /// Checks the plan's data: finite values, legs in time order (`t0 < t1` on straight
    /// legs, `t0 <= t1` on manoeuvres, each leg starting no earlier than the previous one
    /// ends), parameter counts, cells with one velocity per vertex and `floor <= ceiling`,
    /// polygon sizes within the buffers, `buff > 0`, `f > 0`. `warp_growth` starts at
    /// `100·buff`.
    pub fn new(
        legs: &'a [Leg<'a>],
        cells: &'a [Cell<'a>],
        obstacles: &'a [Obstacle<'a>],
        vehicle: Vehicle<'a>,
        buff: f64,
        f: f64,
    ) -> Result<Self, CheckError> {
        let tol = Where::Tolerances;
        if !(buff > 0.0 && buff.is_finite()) {
            return Err(invalid(tol, "buff", "must be finite and > 0"));
        }
        if !(f > 0.0 && f.is_finite()) {
            return Err(invalid(tol, "f", "must be finite and > 0"));
        }
        let veh = Where::Vehicle;
        if vehicle.polygon.len() > MAX_VEHICLE_VERTICES {
            return Err(invalid(veh, "polygon", "has more than 16 vertices"));
        }
        finite_all(vehicle.polygon, veh, "polygon")?;
        for (x, name) in [(vehicle.below, "below"), (vehicle.above, "above")] {
            if !(x >= 0.0 && x.is_finite()) {
                return Err(invalid(veh, name, "must be finite and >= 0"));
            }
        }
        let mut prev_end = f64::NEG_INFINITY;
        for (k, leg) in legs.iter().enumerate() {
            let at = Where::Leg(k);
            let [t0, t1] = leg.window();
            finite(t0, at, "t0")?;
            finite(t1, at, "t1")?;
            if t0 < prev_end {
                return Err(invalid(at, "t0", "is before the previous leg ends"));
            }
            prev_end = t1;
            match leg {
                Leg::Straight(s) => {
                    if t1 <= t0 {
                        return Err(invalid(at, "t1", "must be after t0"));
                    }
                    for c in s.from.coords.iter() {
                        finite(*c, at, "from")?;
                    }
                    for c in s.to.coords.iter() {
                        finite(*c, at, "to")?;
                    }
                }
                Leg::Manoeuvre(m) => {
                    if t1 < t0 {
                        return Err(invalid(at, "t1", "must not be before t0"));
                    }
                    let iso = &m.place.iso;
                    for c in iso.translation.vector.iter() {
                        finite(*c, at, "at")?;
                    }
                    finite(iso.rotation.angle(), at, "heading")?;
                    match m.place.plane {
                        Plane::Horizontal { z } => {
                            finite(z[0], at, "z")?;
                            finite(z[1], at, "z")?;
                            if z[0] > z[1] {
                                return Err(invalid(at, "z", "is not [low, high]"));
                            }
                        }
                        Plane::Vertical { z0, half_width } => {
                            finite(z0, at, "z0")?;
                            if !(half_width >= 0.0 && half_width.is_finite()) {
                                return Err(invalid(at, "half_width", "must be finite and >= 0"));
                            }
                        }
                    }
                    if m.params.iter().any(|p| !p.is_finite()) {
                        return Err(invalid(at, "params", "are not all finite"));
                    }
                    if m.region.n_params() != m.params.len() {
                        return Err(invalid(
                            at,
                            "params",
                            "do not match the region's parameters",
                        ));
                    }
                    if let Some(a) = m.area {
                        if a.n_params() != m.params.len() + 2 || a.n_params() > MAX_PARAMS {
                            return Err(invalid(
                                at,
                                "area",
                                "must take the region's parameters and then wo, ho",
                            ));
                        }
                    } else if !cells.is_empty()
                        || obstacles
                            .iter()
                            .any(|o| matches!(o, Obstacle::Polygon { .. }))
                        || matches!(m.place.plane, Plane::Vertical { .. }) && !obstacles.is_empty()
                    {
                        return Err(invalid(
                            at,
                            "area",
                            "is needed: the plan has cells or obstacles with area",
                        ));
                    }
                }
            }
        }
        for (k, c) in cells.iter().enumerate() {
            let at = Where::Cell(k);
            if c.vertices.len() < 3 || c.vertices.len() > MAX_CELL_VERTICES {
                return Err(invalid(at, "vertices", "must number 3 to 64"));
            }
            if c.velocities.len() != c.vertices.len() {
                return Err(invalid(at, "velocities", "must be one per vertex"));
            }
            finite_all(c.vertices, at, "vertices")?;
            finite_all(c.velocities, at, "velocities")?;
            for (x, name) in [
                (c.floor, "floor"),
                (c.ceiling, "ceiling"),
                (c.vertical_speed, "vertical_speed"),
                (c.time, "time"),
            ] {
                finite(x, at, name)?;
            }
            if c.floor > c.ceiling {
                return Err(invalid(at, "floor", "is above the ceiling"));
            }
        }
        for (k, o) in obstacles.iter().enumerate() {
            let at = Where::Obstacle(k);
            let z = match o {
                Obstacle::Point { at: p, z } => {
                    finite(p.x, at, "at")?;
                    finite(p.y, at, "at")?;
                    z
                }
                Obstacle::Polygon { vertices, z } => {
                    if vertices.len() < 3 || vertices.len() > MAX_CELL_VERTICES {
                        return Err(invalid(at, "vertices", "must number 3 to 64"));
                    }
                    finite_all(vertices, at, "vertices")?;
                    z
                }
            };
            finite(z[0], at, "z")?;
            finite(z[1], at, "z")?;
            if z[0] > z[1] {
                return Err(invalid(at, "z", "is not [bottom, top]"));
            }
        }
        Ok(Checker {
            legs,
            cells,
            obstacles,
            vehicle,
            buff,
            f,
            warp_growth: 100.0 * buff,
            broad_phase: true,
        })
    }

    /// The scratch [`Checker::check`] needs: the largest region's.
    pub fn scratch_len(&self) -> ScratchLen {
        self.legs
            .iter()
            .filter_map(|l| match l {
                Leg::Manoeuvre(m) => Some(
                    m.region
                        .n_scratch()
                        .max(m.area.map_or(ScratchLen::default(), |a| a.n_scratch())),
                ),
                Leg::Straight(_) => None,
            })
            .fold(ScratchLen::default(), ScratchLen::max)
    }

    /// Checks every leg against every cell and obstacle, in leg then cell then obstacle
    /// order, and gives each conflict to `sink`. `scratch` is at least
    /// [`Checker::scratch_len`] long. Allocation-free.
    pub fn check(
        &self,
        scratch: &mut Scratch<'_>,
        mut sink: impl FnMut(Conflict<'_>),
    ) -> Result<(), CheckError> {
        for (k, leg) in self.legs.iter().enumerate() {
            match leg {
                Leg::Straight(s) => self.check_straight(k, s, &mut sink)?,
                Leg::Manoeuvre(m) => self.check_manoeuvre(k, m, scratch, &mut sink)?,
            }
        }
        Ok(())
    }
}
