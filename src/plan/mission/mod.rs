//! Missions: `corners plan` with `"legs"` (straight legs and placed manoeuvres), ground
//! `"obstacles"` and a `"vehicle"`, checked by [`corners_detect::checker`]. See docs/plan.md.

use super::geodetic::{projection_error, Frame, GeodeticNote, MAX_EXTENT};
use super::{
    as_obj, field_err, kind, millis, number, parse_cells, vect, vects, write_intervals, Obj,
    PlanError, PlanReport,
};
use crate::compile::{compile, CompiledRegion};
use crate::detect::checker::{
    Bounded, Cell as RtCell, Checker, Leg, Manoeuvre, Obstacle as RtObstacle, Placement, Plane,
    Rect, Region, Scratch, ScratchLen, StraightLeg, Target, Vehicle, MAX_PARAMS,
};
use crate::detect::program::Enclosure;
use crate::detect::Vect2;
use nalgebra::{Point2, Point3};
use serde::Serialize;
use serde_json::Value;
use std::fmt;
use std::path::Path;

use super::regions::{area_spec, unsafe_rect, HO, WO};

mod margin;
mod refine;
mod report;

use margin::*;
use refine::refine;
pub use report::{MissionConflict, MissionReport, Report};

/// A manoeuvre leg as read: its spec (instantiated), its regions compiled, and where it is.
pub(crate) struct ManoeuvreLeg {
    pub(crate) spec: crate::lang::Spec,
    pub(crate) point: CompiledRegion,
    pub(crate) area: CompiledRegion,
    pub(crate) t0: f64,
    pub(crate) t1: f64,
    pub(crate) place: Placement,
}

/// A leg as read.
pub(crate) enum ParsedLeg {
    Straight(StraightLeg),
    Manoeuvre(Box<ManoeuvreLeg>),
}

/// A ground obstacle as read: one vertex for a point.
pub(crate) struct ParsedObstacle {
    pub(crate) name: String,
    pub(crate) vertices: Vec<Vect2>,
    pub(crate) z: [f64; 2],
}

/// A parsed, validated mission (a `"legs"` plan): what [`Mission::check`] checks and
/// `corners plot` draws.
pub struct Mission {
    pub(crate) buff: f64,
    pub(crate) f: f64,
    pub(crate) legs: Vec<ParsedLeg>,
    pub(crate) cells: Vec<super::Cell>,
    pub(crate) obstacles: Vec<ParsedObstacle>,
    pub(crate) vehicle: (Vec<Vect2>, f64, f64),
    pub(crate) geodetic: Option<GeodeticNote>,
}

pub(crate) fn point3(v: &Value, path: &str) -> Result<[f64; 3], PlanError> {
    match v.as_array().map(Vec::as_slice) {
        Some([x, y, z]) => Ok([
            number(x, &format!("{path}[0]"))?,
            number(y, &format!("{path}[1]"))?,
            number(z, &format!("{path}[2]"))?,
        ]),
        _ => Err(field_err(
            path,
            format!("expected [x, y, z], found {}", kind(v)),
        )),
    }
}

fn range(v: &Value, path: &str) -> Result<[f64; 2], PlanError> {
    let r = vect(v, path)?;
    if r[0] > r[1] {
        return Err(field_err(
            path,
            format!("expected [low, high], found [{}, {}]", r[0], r[1]),
        ));
    }
    Ok(r)
}

/// The manoeuvre's spec, instantiated, and its point and area regions, compiled.
fn manoeuvre_regions(
    o: &Obj<'_>,
    base: &Path,
) -> Result<(crate::lang::Spec, CompiledRegion, CompiledRegion), PlanError> {
    let spec_path = match o.req("spec")? {
        Value::String(s) => base.join(s),
        v => {
            return Err(field_err(
                &o.sub("spec"),
                format!("expected a path, found {}", kind(v)),
            ))
        }
    };
    let mut sets = Vec::new();
    if let Some(v) = o.opt("set") {
        let m = v.as_object().ok_or_else(|| {
            field_err(
                &o.sub("set"),
                format!("expected an object, found {}", kind(v)),
            )
        })?;
        for (name, value) in m {
            let text = match value {
                Value::Number(n) => n.to_string(),
                Value::String(s) => s.clone(),
                v => {
                    return Err(field_err(
                        &o.sub("set"),
                        format!(
                            "{name}: expected a number or an expression, found {}",
                            kind(v)
                        ),
                    ))
                }
            };
            sets.push(format!("{name}={text}"));
        }
    }
    let sets = crate::load::parse_sets(&sets).map_err(|e| field_err(&o.sub("set"), e))?;
    let spec = crate::load::read_spec(&spec_path, &sets).map_err(|e| {
        let key = if e.contains("--set") { "set" } else { "spec" };
        field_err(&o.sub(key), e)
    })?;
    if spec.obstacle != crate::lang::Shape::Point {
        return Err(field_err(
            &o.sub("spec"),
            "the spec's obstacle must be a point: the plan gives the obstacles",
        ));
    }
    if let Some(p) = spec.params.iter().find(|p| p.name == WO || p.name == HO) {
        return Err(field_err(
            &o.sub("spec"),
            format!("the parameter name `{}` is reserved", p.name),
        ));
    }
    let gen = |spec: &crate::lang::Spec| -> Result<CompiledRegion, PlanError> {
        let r = crate::region::generate(spec).map_err(|e| {
            field_err(
                &o.sub("spec"),
                crate::load::region_error(spec, &spec_path, &e, &sets),
            )
        })?;
        if !r.params.is_empty() {
            let unset: Vec<&String> = r.params.iter().filter(|p| *p != WO && *p != HO).collect();
            if !unset.is_empty() {
                return Err(field_err(
                    &o.sub("set"),
                    format!("the parameters {unset:?} are not set"),
                ));
            }
        }
        compile(&r.formula, &r.params).map_err(|e| field_err(&o.sub("spec"), e.to_string()))
    };
    let point = gen(&spec)?;
    let area = gen(&area_spec(&spec).map_err(|e| field_err("spec", e))?)?;
    if area.params != [WO, HO] {
        return Err(field_err(
            &o.sub("spec"),
            "the area region must take only the obstacle half-sizes",
        ));
    }
    Ok((spec, point, area))
}

fn parse_leg(v: &Value, k: usize, base: &Path, frame: &Frame) -> Result<ParsedLeg, PlanError> {
    let o = as_obj(v, &format!("legs[{k}]"))?;
    let t0 = o.num("t0")?;
    let t1 = o.num("t1")?;
    if o.opt("spec").is_none() {
        o.only(&["t0", "t1", "from", "to"])?;
        if t1 <= t0 {
            return Err(field_err(
                &o.sub("t1"),
                format!("must be after t0 = {t0}, found {t1}"),
            ));
        }
        return Ok(ParsedLeg::Straight(StraightLeg {
            t0,
            t1,
            from: Point3::from(frame.xyz(o.req("from")?, &o.sub("from"))?),
            to: Point3::from(frame.xyz(o.req("to")?, &o.sub("to"))?),
        }));
    }
    o.only(&[
        "t0",
        "t1",
        "spec",
        "set",
        "at",
        "heading",
        "z",
        "plane",
        "z0",
        "half_width",
    ])?;
    if t1 < t0 {
        return Err(field_err(
            &o.sub("t1"),
            format!("must not be before t0 = {t0}, found {t1}"),
        ));
    }
    let at = frame.xy(o.req("at")?, &o.sub("at"))?;
    let heading = o.num("heading")?.to_radians();
    let plane = match o.opt("plane") {
        None => Plane::Horizontal {
            z: range(o.req("z")?, &o.sub("z"))?,
        },
        Some(Value::String(s)) if s == "horizontal" => Plane::Horizontal {
            z: range(o.req("z")?, &o.sub("z"))?,
        },
        Some(Value::String(s)) if s == "vertical" => {
            let half_width = o.num("half_width")?;
            if half_width < 0.0 {
                return Err(field_err(&o.sub("half_width"), "must be >= 0"));
            }
            Plane::Vertical {
                z0: o.num("z0")?,
                half_width,
            }
        }
        Some(v) => {
            return Err(field_err(
                &o.sub("plane"),
                format!("expected \"horizontal\" or \"vertical\", found {v}"),
            ))
        }
    };
    let (spec, point, area) = manoeuvre_regions(&o, base)?;
    Ok(ParsedLeg::Manoeuvre(Box::new(ManoeuvreLeg {
        spec,
        point,
        area,
        t0,
        t1,
        place: Placement::new(Point2::from(at), heading, plane),
    })))
}

/// Checks a mission plan (a `"legs"` plan), with manoeuvre specs relative to `base`.
pub fn run_mission(text: &str, base: &Path) -> Result<MissionReport, PlanError> {
    parse_mission(text, base)?.check()
}

/// Parses and validates a mission plan (a `"legs"` plan), with manoeuvre specs relative to
/// `base`: every spec is read, generated and compiled.
pub fn parse_mission(text: &str, base: &Path) -> Result<Mission, PlanError> {
    let root: Value = serde_json::from_str(text).map_err(|e| PlanError::Json(e.to_string()))?;
    let top = as_obj(&root, "PLAN.json")?;
    let top = Obj {
        path: String::new(),
        ..top
    };
    top.only(&[
        "buff",
        "f",
        "legs",
        "cells",
        "obstacles",
        "vehicle",
        "reference",
    ])?;
    let frame = Frame::of(&top)?;
    let buff = top.opt_num("buff")?.unwrap_or(super::DEFAULT_BUFF);
    if buff <= 0.0 {
        return Err(field_err("buff", "must be > 0"));
    }
    let f = top.opt_num("f")?.unwrap_or(super::DEFAULT_F);
    if f <= 0.0 {
        return Err(field_err("f", "must be > 0"));
    }
    let legs: Vec<ParsedLeg> = top
        .array("legs")?
        .iter()
        .enumerate()
        .map(|(k, v)| parse_leg(v, k, base, &frame))
        .collect::<Result<_, _>>()?;
    if legs.is_empty() {
        return Err(field_err("legs", "a mission needs at least one leg"));
    }
    let window = |l: &ParsedLeg| match l {
        ParsedLeg::Straight(s) => (s.t0, s.t1),
        ParsedLeg::Manoeuvre(m) => (m.t0, m.t1),
    };
    for k in 1..legs.len() {
        if window(&legs[k]).0 < window(&legs[k - 1]).1 {
            return Err(field_err(
                &format!("legs[{k}].t0"),
                format!(
                    "starts before leg {} ends (t1 = {})",
                    k,
                    window(&legs[k - 1]).1
                ),
            ));
        }
    }
    let now = window(&legs[0]).0;
    let cells = match top.opt("cells") {
        Some(_) => parse_cells(&top, now, &frame)?,
        None => Vec::new(),
    };
    let mut obstacles = Vec::new();
    if let Some(v) = top.opt("obstacles") {
        let arr = v.as_array().ok_or_else(|| {
            field_err("obstacles", format!("expected an array, found {}", kind(v)))
        })?;
        for (i, v) in arr.iter().enumerate() {
            let o = as_obj(v, &format!("obstacles[{i}]"))?;
            o.only(&["name", "at", "vertices", "z"])?;
            let name = match o.opt("name") {
                None => format!("obstacle {}", i + 1),
                Some(Value::String(s)) => s.clone(),
                Some(v) => {
                    return Err(field_err(
                        &o.sub("name"),
                        format!("expected a string, found {}", kind(v)),
                    ))
                }
            };
            let vertices: Vec<Vect2> = match (o.opt("at"), o.opt("vertices")) {
                (Some(a), None) => vec![Vect2::from(frame.xy(a, &o.sub("at"))?)],
                (None, Some(vs)) => {
                    let vs = frame.xys(vs, &o.sub("vertices"))?;
                    if vs.len() < 3 || vs.len() > 64 {
                        return Err(field_err(
                            &o.sub("vertices"),
                            format!("a polygon needs 3 to 64 vertices, found {}", vs.len()),
                        ));
                    }
                    vs.into_iter().map(Vect2::from).collect()
                }
                _ => {
                    return Err(field_err(
                        &o.path,
                        "give `at` (a point) or `vertices` (a polygon)",
                    ))
                }
            };
            obstacles.push(ParsedObstacle {
                name,
                vertices,
                z: range(o.req("z")?, &o.sub("z"))?,
            });
        }
    }
    let (vehicle_poly, below, above) = match top.opt("vehicle") {
        None => (Vec::new(), 0.0, 0.0),
        Some(v) => {
            let o = as_obj(v, "vehicle")?;
            o.only(&["polygon", "below", "above"])?;
            let poly: Vec<Vect2> = vects(o.req("polygon")?, &o.sub("polygon"))?
                .into_iter()
                .map(Vect2::from)
                .collect();
            if poly.len() > 16 {
                return Err(field_err(&o.sub("polygon"), "at most 16 vertices"));
            }
            let below = o.opt_num("below")?.unwrap_or(0.0);
            let above = o.opt_num("above")?.unwrap_or(0.0);
            if below < 0.0 || above < 0.0 {
                return Err(field_err("vehicle", "`below` and `above` must be >= 0"));
            }
            (poly, below, above)
        }
    };
    let mut mission = Mission {
        buff,
        f,
        legs,
        cells,
        obstacles,
        vehicle: (vehicle_poly, below, above),
        geodetic: None,
    };
    if let Frame::Geodetic(enu) = frame {
        let extent = mission.extent();
        if extent > MAX_EXTENT {
            return Err(field_err(
                "reference",
                format!(
                    "the plan reaches {:.1} km from the reference; geodetic plans must stay within {} km",
                    extent / 1000.0,
                    MAX_EXTENT / 1000.0
                ),
            ));
        }
        mission.geodetic = Some(GeodeticNote {
            reference: [enu.lat0, enu.lon0],
            extent,
            projection_error: projection_error(extent),
        });
    }
    Ok(mission)
}

impl Mission {
    /// The largest plane distance from the origin of the plan's points: the legs' ends, the
    /// manoeuvres' placements and the bounded parts of their paths, the cells' vertices at the
    /// first leg's start and the last leg's end (each vertex moves linearly, and the distance
    /// is convex), the obstacles.
    fn extent(&self) -> f64 {
        let mut r = 0.0_f64;
        let mut add = |x: f64, y: f64| r = r.max(x.hypot(y));
        for leg in &self.legs {
            match leg {
                ParsedLeg::Straight(s) => {
                    add(s.from.x, s.from.y);
                    add(s.to.x, s.to.y);
                }
                ParsedLeg::Manoeuvre(m) => {
                    let t = m.place.iso.translation.vector;
                    let reach = path_reach(&m.spec);
                    add(t.x.abs() + reach, t.y.abs() + reach);
                }
            }
        }
        let (t0, t1) = (self.start(), self.end());
        for c in &self.cells {
            for (p, v) in c.vertices.iter().zip(&c.velocities) {
                for t in [t0, t1] {
                    add(p[0] + (t - c.time) * v[0], p[1] + (t - c.time) * v[1]);
                }
            }
        }
        for o in &self.obstacles {
            for v in &o.vertices {
                add(v.x, v.y);
            }
        }
        r
    }

    /// The first leg's start: the mission's clock starts there.
    pub fn start(&self) -> f64 {
        leg_window(&self.legs[0])[0]
    }

    /// The last leg's end.
    pub fn end(&self) -> f64 {
        leg_window(&self.legs[self.legs.len() - 1])[1]
    }

    /// Checks the mission with [`Checker`]: every conflict, by leg and cell or obstacle.
    pub fn check(&self) -> Result<MissionReport, PlanError> {
        check_mission(self)
    }
}

fn check_mission(mission: &Mission) -> Result<MissionReport, PlanError> {
    let Mission {
        buff,
        f,
        legs,
        cells,
        obstacles,
        vehicle: (vehicle_poly, below, above),
        geodetic,
    } = mission;
    let (buff, f, below, above) = (*buff, *f, *below, *above);
    // A geodetic plan's projection error, added to every margin (geodetic.rs).
    let margin = geodetic.map_or(0.0, |g| g.projection_error);
    let grown_vehicle = grow_vehicle(vehicle_poly, margin);
    let vehicle_poly = grown_vehicle.as_ref().unwrap_or(vehicle_poly);
    let programs: Vec<Option<(_, _)>> = legs
        .iter()
        .enumerate()
        .map(|(k, l)| match l {
            ParsedLeg::Manoeuvre(m) => {
                let bad = |e: crate::detect::program::ProgramError| {
                    field_err(&format!("legs[{k}].spec"), e.to_string())
                };
                Ok(Some((
                    m.point.program().map_err(bad)?,
                    m.area.program().map_err(bad)?,
                )))
            }
            ParsedLeg::Straight(_) => Ok(None),
        })
        .collect::<Result<_, PlanError>>()?;
    // The point regions with the bound of their swept vehicle (the broad phase), grown by
    // the projection error like every other margin.
    let bounded: Vec<Option<Bounded<'_>>> = legs
        .iter()
        .zip(&programs)
        .map(|(l, p)| match (l, p) {
            (ParsedLeg::Manoeuvre(m), Some((point, _))) => unsafe_rect(&m.spec).map(|r| Bounded {
                region: point as &dyn Region,
                rect: grow_rect(r, margin),
            }),
            _ => None,
        })
        .collect();
    let grown: Vec<Option<GrownArea<'_>>> = programs
        .iter()
        .map(|p| p.as_ref().map(|(_, area)| GrownArea { area, margin }))
        .collect();
    let rt_legs: Vec<Leg<'_>> = legs
        .iter()
        .zip(programs.iter().zip(grown.iter().zip(&bounded)))
        .map(|(l, (p, (g, b)))| match (l, p, g) {
            (ParsedLeg::Manoeuvre(m), Some((point, _)), Some(area)) => Leg::Manoeuvre(Manoeuvre {
                t0: m.t0,
                t1: m.t1,
                place: grow_reach(m.place, margin),
                region: b
                    .as_ref()
                    .map_or(point as &dyn Region, |b| b as &dyn Region),
                params: &[],
                area: Some(area as &dyn Region),
            }),
            (ParsedLeg::Straight(s), _, _) => Leg::Straight(*s),
            (ParsedLeg::Manoeuvre(_), _, _) => unreachable!("every manoeuvre has its programs"),
        })
        .collect();
    let cell_data: Vec<(Vec<Vect2>, Vec<Vect2>)> = cells
        .iter()
        .map(|c| {
            (
                c.vertices.iter().map(|&v| Vect2::from(v)).collect(),
                c.velocities.iter().map(|&v| Vect2::from(v)).collect(),
            )
        })
        .collect();
    let rt_cells: Vec<RtCell<'_>> = cells
        .iter()
        .zip(&cell_data)
        .map(|(c, (vs, ws))| RtCell {
            vertices: vs,
            velocities: ws,
            floor: c.floor,
            ceiling: c.ceiling,
            vertical_speed: c.vertical_speed,
            time: c.time,
        })
        .collect();
    let rt_obstacles: Vec<RtObstacle<'_>> = obstacles
        .iter()
        .map(|o| match o.vertices.len() {
            1 => RtObstacle::Point {
                at: Point2::new(o.vertices[0].x, o.vertices[0].y),
                z: o.z,
            },
            _ => RtObstacle::Polygon {
                vertices: &o.vertices,
                z: o.z,
            },
        })
        .collect();
    let vehicle = Vehicle {
        polygon: vehicle_poly,
        below,
        above,
    };
    let checker = Checker::new(&rt_legs, &rt_cells, &rt_obstacles, vehicle, buff, f)
        .map_err(|e| field_err("PLAN.json", e.to_string()))?;
    let len = checker.scratch_len();
    let (mut regs, mut reach) = (vec![Enclosure::UNWRITTEN; len.regs], vec![false; len.reach]);
    let mut scratch = Scratch {
        regs: &mut regs,
        reach: &mut reach,
    };
    let mut conflicts = Vec::new();
    checker
        .check(&mut scratch, |c| {
            let (target, index, name) = match c.target {
                Target::Cell(i) => ("cell", i + 1, cells[i].name.clone()),
                Target::Obstacle(i) => ("obstacle", i + 1, obstacles[i].name.clone()),
            };
            conflicts.push(MissionConflict {
                leg: c.leg + 1,
                leg_kind: match legs[c.leg] {
                    ParsedLeg::Straight(_) => "straight",
                    ParsedLeg::Manoeuvre(_) => "manoeuvre",
                },
                target,
                index,
                name,
                intervals: c.intervals.iter().map(|i| [i.lo, i.hi]).collect(),
                coarsened: c.coarsened,
                refinement: None,
                refinement_error: None,
            })
        })
        .map_err(|e| field_err("PLAN.json", e.to_string()))?;
    let conflicts = refine(conflicts, legs, obstacles, margin);
    Ok(MissionReport {
        legs: legs.len(),
        cells: cells.len(),
        obstacles: obstacles.len(),
        conflicts,
        geodetic: *geodetic,
    })
}

/// A leg's time window `[t0, t1]`.
pub(crate) fn leg_window(l: &ParsedLeg) -> [f64; 2] {
    match l {
        ParsedLeg::Straight(s) => [s.t0, s.t1],
        ParsedLeg::Manoeuvre(m) => [m.t0, m.t1],
    }
}

/// `corners plan`: a `"waypoints"` plan as [`super::run_plan`], a `"legs"` plan as a mission
/// (manoeuvre specs relative to `base`, the plan file's directory).
pub fn run_plan_in(text: &str, base: &Path) -> Result<Report, PlanError> {
    let is_mission = serde_json::from_str::<Value>(text)
        .ok()
        .and_then(|v| v.as_object().map(|m| m.contains_key("legs")))
        .unwrap_or(false);
    if is_mission {
        run_mission(text, base).map(Report::Mission)
    } else {
        super::run_plan(text).map(Report::Plan)
    }
}

/// A plan as a mission with its conflicts, for `corners plot`: a `"legs"` plan is parsed and
/// checked as [`run_mission`]; a `"waypoints"` plan as [`super::run_plan`], its segments
/// becoming straight legs (segment `k` is leg `k`).
pub fn mission_or_plan(
    text: &str,
    base: &Path,
) -> Result<(Mission, Vec<MissionConflict>), PlanError> {
    let is_mission = serde_json::from_str::<Value>(text)
        .ok()
        .and_then(|v| v.as_object().map(|m| m.contains_key("legs")))
        .unwrap_or(false);
    if is_mission {
        let mission = parse_mission(text, base)?;
        let report = mission.check()?;
        return Ok((mission, report.conflicts));
    }
    let plan = super::parse_plan(text)?;
    let report = super::check_plan(&plan)?;
    let legs = plan
        .waypoints
        .windows(2)
        .map(|w| {
            ParsedLeg::Straight(StraightLeg {
                t0: w[0].t,
                t1: w[1].t,
                from: Point3::new(w[0].x, w[0].y, w[0].z),
                to: Point3::new(w[1].x, w[1].y, w[1].z),
            })
        })
        .collect();
    let conflicts = report
        .conflicts
        .into_iter()
        .map(|c| MissionConflict {
            leg: c.segment,
            leg_kind: "straight",
            target: "cell",
            index: c.cell,
            name: c.cell_name,
            intervals: c.intervals,
            coarsened: c.coarsened,
            refinement: None,
            refinement_error: None,
        })
        .collect();
    let mission = Mission {
        buff: plan.buff,
        f: plan.f,
        legs,
        cells: plan.cells,
        obstacles: Vec::new(),
        vehicle: (Vec::new(), 0.0, 0.0),
        geodetic: None,
    };
    Ok((mission, conflicts))
}
