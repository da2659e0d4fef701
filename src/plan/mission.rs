//! Missions: `corners plan` with `"legs"` (straight legs and placed manoeuvres), ground
//! `"obstacles"` and a `"vehicle"`, checked by [`corners_detect::checker`]. See docs/plan.md.

use super::{
    as_obj, field_err, kind, millis, number, parse_cells, vect, vects, write_intervals, Obj,
    PlanError, PlanReport,
};
use crate::compile::{compile, CompiledRegion};
use crate::detect::checker::{
    Bounded, Cell as RtCell, Checker, Leg, Manoeuvre, Obstacle as RtObstacle, Placement, Plane,
    Rect, Region, Scratch, StraightLeg, Target, Vehicle,
};
use crate::detect::program::Enclosure;
use crate::detect::Vect2;
use nalgebra::{Point2, Point3};
use serde::Serialize;
use serde_json::Value;
use std::fmt;
use std::path::Path;

use super::regions::{area_spec, unsafe_rect, HO, WO};

/// What `corners plan` reports: a waypoint plan (the original format) or a mission.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Report {
    /// A plan of `"waypoints"`.
    Plan(PlanReport),
    /// A plan of `"legs"`.
    Mission(MissionReport),
}

impl Report {
    /// The report as JSON (full-precision times).
    pub fn to_json(&self) -> String {
        match self {
            Report::Plan(r) => r.to_json(),
            Report::Mission(r) => serde_json::to_string_pretty(r)
                .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}")),
        }
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Report::Plan(r) => r.fmt(f),
            Report::Mission(r) => r.fmt(f),
        }
    }
}

/// One conflict of a mission.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MissionConflict {
    /// The 1-based leg.
    pub leg: usize,
    /// `"straight"` or `"manoeuvre"`.
    pub leg_kind: &'static str,
    /// `"cell"` or `"obstacle"`.
    pub target: &'static str,
    /// The 1-based cell or obstacle number.
    pub index: usize,
    /// Its name.
    pub name: String,
    /// Straight legs: the conflict intervals; manoeuvres: the manoeuvre's window.
    pub intervals: Vec<[f64; 2]>,
    /// Whether intervals were merged past the capacity.
    pub coarsened: bool,
}

/// The result of a mission check.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MissionReport {
    /// The number of legs.
    pub legs: usize,
    /// The number of cells.
    pub cells: usize,
    /// The number of obstacles.
    pub obstacles: usize,
    /// The conflicts, in leg, then cell, then obstacle order.
    pub conflicts: Vec<MissionConflict>,
}

impl fmt::Display for MissionReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.conflicts.is_empty() {
            return writeln!(f, "no conflict");
        }
        for c in &self.conflicts {
            write!(
                f,
                "leg {} ({}), {} {} {:?}: ",
                c.leg, c.leg_kind, c.target, c.index, c.name
            )?;
            if c.leg_kind == "manoeuvre" {
                let [lo, hi] = c.intervals[0];
                write!(
                    f,
                    "in the unsafe region, during [{}, {}]",
                    millis(lo, -1.0),
                    millis(hi, 1.0)
                )?;
                if c.coarsened {
                    write!(f, " (later intervals merged)")?;
                }
                writeln!(f)?;
            } else {
                write_intervals(f, &c.intervals, c.coarsened)?;
            }
        }
        Ok(())
    }
}

/// A manoeuvre leg as read: its regions compiled, and where it is.
struct ManoeuvreLeg {
    point: CompiledRegion,
    area: CompiledRegion,
    rect: Option<Rect>,
    t0: f64,
    t1: f64,
    place: Placement,
}

enum ParsedLeg {
    Straight(StraightLeg),
    Manoeuvre(Box<ManoeuvreLeg>),
}

struct ParsedObstacle {
    name: String,
    vertices: Vec<Vect2>,
    z: [f64; 2],
}

fn point3(v: &Value, path: &str) -> Result<[f64; 3], PlanError> {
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

/// The manoeuvre's spec, instantiated, its point and area regions, compiled, and the bound of
/// its swept vehicle.
fn manoeuvre_regions(
    o: &Obj<'_>,
    base: &Path,
) -> Result<(CompiledRegion, CompiledRegion, Option<Rect>), PlanError> {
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
    Ok((point, area, unsafe_rect(&spec)))
}

fn parse_leg(v: &Value, k: usize, base: &Path) -> Result<ParsedLeg, PlanError> {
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
            from: Point3::from(point3(o.req("from")?, &o.sub("from"))?),
            to: Point3::from(point3(o.req("to")?, &o.sub("to"))?),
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
    let at = vect(o.req("at")?, &o.sub("at"))?;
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
    let (point, area, rect) = manoeuvre_regions(&o, base)?;
    Ok(ParsedLeg::Manoeuvre(Box::new(ManoeuvreLeg {
        point,
        area,
        rect,
        t0,
        t1,
        place: Placement::new(Point2::from(at), heading, plane),
    })))
}

/// Checks a mission plan (a `"legs"` plan), with manoeuvre specs relative to `base`.
pub fn run_mission(text: &str, base: &Path) -> Result<MissionReport, PlanError> {
    let root: Value = serde_json::from_str(text).map_err(|e| PlanError::Json(e.to_string()))?;
    let top = as_obj(&root, "PLAN.json")?;
    let top = Obj {
        path: String::new(),
        ..top
    };
    top.only(&["buff", "f", "legs", "cells", "obstacles", "vehicle"])?;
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
        .map(|(k, v)| parse_leg(v, k, base))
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
        Some(_) => parse_cells(&top, now)?,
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
                (Some(a), None) => vec![Vect2::from(vect(a, &o.sub("at"))?)],
                (None, Some(vs)) => {
                    let vs = vects(vs, &o.sub("vertices"))?;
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
    // The point regions with the bound of their swept vehicle (the broad phase).
    let bounded: Vec<Option<Bounded<'_>>> = legs
        .iter()
        .zip(&programs)
        .map(|(l, p)| match (l, p) {
            (ParsedLeg::Manoeuvre(m), Some((point, _))) => m.rect.map(|rect| Bounded {
                region: point as &dyn Region,
                rect,
            }),
            _ => None,
        })
        .collect();
    let rt_legs: Vec<Leg<'_>> = legs
        .iter()
        .zip(programs.iter().zip(&bounded))
        .map(|(l, (p, b))| match (l, p) {
            (ParsedLeg::Manoeuvre(m), Some((point, area))) => Leg::Manoeuvre(Manoeuvre {
                t0: m.t0,
                t1: m.t1,
                place: m.place,
                region: b
                    .as_ref()
                    .map_or(point as &dyn Region, |b| b as &dyn Region),
                params: &[],
                area: Some(area as &dyn Region),
            }),
            (ParsedLeg::Straight(s), _) => Leg::Straight(*s),
            (ParsedLeg::Manoeuvre(_), None) => unreachable!("every manoeuvre has its programs"),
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
        polygon: &vehicle_poly,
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
            })
        })
        .map_err(|e| field_err("PLAN.json", e.to_string()))?;
    Ok(MissionReport {
        legs: legs.len(),
        cells: cells.len(),
        obstacles: obstacles.len(),
        conflicts,
    })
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
