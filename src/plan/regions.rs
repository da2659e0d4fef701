//! What a mission needs of a manoeuvre's spec besides its region: the area spec (the same
//! manoeuvre against an obstacle rectangle of symbolic half-sizes) and a sound bound of the
//! swept vehicle (the checker's broad phase).

use crate::compile::{compile, CompiledRegion};
use crate::detect::checker::Rect;
use crate::expr::{Expr, Interval};
use crate::lang::{Axis, Shape, Spec};
use nalgebra::Point2;

/// The names of the obstacle half-sizes added to a manoeuvre's spec for its area region.
pub const WO: &str = "obstacle_hw";
/// See [`WO`].
pub const HO: &str = "obstacle_hh";

/// Sub-intervals per trajectory piece in [`unsafe_rect`]'s interval evaluation.
const SLICES: usize = 64;

/// The spec with `obstacle rectangle(2*WO, 2*HO)` and the parameters `WO > 0, HO > 0` last
/// (Appendix B with an obstacle of symbolic size; `examples/obstacle_area.corners`).
pub fn area_spec(spec: &Spec) -> Result<Spec, String> {
    let mut area = spec.clone();
    for name in [WO, HO] {
        area.params.push(crate::lang::spec::Param {
            name: name.into(),
            assumptions: vec![
                crate::lang::parse_formula(&format!("{name} > 0")).map_err(|e| e.to_string())?
            ],
            span: Default::default(),
        });
    }
    let two = |n: &str| crate::lang::parse_expr(&format!("2*{n}")).map_err(|e| e.to_string());
    area.obstacle = Shape::Rectangle {
        w: two(WO)?,
        h: two(HO)?,
    };
    Ok(area)
}

/// A rectangle holding, over the reals, the vehicle swept along the trajectory of an
/// instantiated spec (every obstacle point it meets): the trajectory's box, each piece
/// enclosed by interval evaluation over `SLICES` (64) sub-intervals of its domain (where it is
/// defined: the trajectory exists only there), plus the
/// vehicle's symmetric box (`±` its largest coordinate, so either sign convention of the
/// offsets is covered). `None` when a piece is unbounded or cannot be enclosed (a symbol left,
/// a possible domain violation).
pub fn unsafe_rect(spec: &Spec) -> Option<Rect> {
    let none = |_: &str| None;
    let num = |e: &Expr| e.eval_interval(&none);
    let reach = match &spec.vehicle {
        Shape::Point => Interval::point(0.0)?,
        Shape::Rectangle { w, h } => {
            let m = num(w)?.abs().hull(&num(h)?.abs());
            Interval::new(0.0, 0.5 * m.hi)?
        }
        Shape::Regular { r, .. } => num(r)?.abs(),
        Shape::Polygon(vs) => {
            let mut m = Interval::point(0.0)?;
            for (x, y) in vs {
                m = m.hull(&num(x)?.abs()).hull(&num(y)?.abs());
            }
            m
        }
    }
    .hi;
    let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
    for piece in &spec.pieces {
        let a = num(&piece.lo.as_ref()?.value)?.lo;
        let b = num(&piece.hi.as_ref()?.value)?.hi;
        if !(a.is_finite() && b.is_finite() && a <= b) {
            return None;
        }
        let var = piece.var.name();
        for k in 0..SLICES {
            // Consecutive slices share their computed ends, so together they cover [a, b].
            let at = |j: usize| a + (b - a) * (j as f64 / SLICES as f64);
            let s0 = if k == 0 { a } else { at(k) };
            let s1 = if k + 1 == SLICES { b } else { at(k + 1) };
            let t = Interval::new(s0.min(s1), s0.max(s1))?;
            // Where the piece is undefined there is no trajectory: `left_out` is no concern.
            let left_out = std::cell::Cell::new(false);
            let v = piece.f.eval_interval_where_defined(
                &|s: &str| if s == var { Some(t) } else { None },
                &left_out,
            )?;
            let (x, y) = match piece.var {
                Axis::X => (t, v),
                Axis::Y => (v, t),
            };
            lo = [lo[0].min(x.lo), lo[1].min(y.lo)];
            hi = [hi[0].max(x.hi), hi[1].max(y.hi)];
        }
    }
    if !(lo[0].is_finite() && lo[1].is_finite() && hi[0].is_finite() && hi[1].is_finite()) {
        return None;
    }
    // The sums round: widen by an ulp of the magnitudes (and the subnormal floor).
    let mag = lo.iter().chain(&hi).fold(reach, |m, v| m.max(v.abs()));
    let e = 4.0 * f64::EPSILON * mag + f64::MIN_POSITIVE;
    Some(Rect {
        lo: Point2::new(lo[0] - reach - e, lo[1] - reach - e),
        hi: Point2::new(hi[0] + reach + e, hi[1] + reach + e),
    })
}

/// A manoeuvre's compiled point and area regions and its [`unsafe_rect`], from an
/// instantiated spec (every parameter set) with a point obstacle.
#[derive(Clone, Debug)]
pub struct ManoeuvreRegions {
    /// The region as generated (point obstacles).
    pub point: CompiledRegion,
    /// The region of [`area_spec`] (parameters `WO`, `HO`).
    pub area: CompiledRegion,
    /// The bound of the swept vehicle, if known.
    pub rect: Option<Rect>,
}

impl ManoeuvreRegions {
    /// Generates and compiles both regions; the error says which step failed.
    pub fn new(spec: &Spec) -> Result<Self, String> {
        let gen = |s: &Spec| -> Result<CompiledRegion, String> {
            let r = crate::region::generate(s).map_err(|e| format!("generation: {e}"))?;
            compile(&r.formula, &r.params).map_err(|e| format!("compilation: {e}"))
        };
        Ok(ManoeuvreRegions {
            point: gen(spec)?,
            area: gen(&area_spec(spec)?)?,
            rect: unsafe_rect(spec),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn spec(src: &str) -> Spec {
        crate::lang::parse(src, "t.corners").unwrap()
    }

    #[test]
    fn the_rect_holds_the_swept_vehicle() {
        let s =
            spec("vehicle rectangle(4, 2)\ntrajectory\n    y = sqrt(100 - x^2) for -6 <= x <= 8\n");
        let r = unsafe_rect(&s).unwrap();
        // y runs from sqrt(36) = 6 to 10; the vehicle reaches 2 each way (the larger half-size).
        assert!(r.lo.x <= -8.0 && r.hi.x >= 10.0 && r.lo.y <= 4.0 && r.hi.y >= 12.0);
        // Tight to the slicing: within a slice's variation.
        assert!(r.lo.x > -8.001 && r.hi.y < 12.001 && r.lo.y > 3.5);
    }

    #[test]
    fn a_root_reaching_its_domain_end_is_bounded() {
        // The UAV turn's arc ends where 360000 - x^2 = 0, which rounds outward below 0.
        let path = std::path::Path::new(env!("CARGO_MANIFEST_DIR"))
            .join("examples/missions/uav_turn.corners");
        let s = crate::load::read_spec(&path, &[]).unwrap();
        let r = unsafe_rect(&s).unwrap();
        // x from -220 to 600, y from 0 to about 600 (the arc's top at x = 300 is 519.6;
        // the line reaches 300 sqrt(3) + 520/sqrt(3) = 819.8); the hexagon reaches 15.
        assert!(r.lo.x <= -235.0 && r.hi.x >= 615.0 && r.lo.y <= -15.0 && r.hi.y >= 834.0);
        assert!(r.lo.x > -236.0 && r.hi.x < 616.0 && r.hi.y < 836.0);
    }

    #[test]
    fn unbounded_or_symbolic_pieces_have_no_rect() {
        assert_eq!(
            unsafe_rect(&spec(
                "vehicle rectangle(4, 2)\ntrajectory\n    y = x for x >= 0\n"
            )),
            None
        );
        assert_eq!(
            unsafe_rect(&spec(
                "param a > 0\nvehicle rectangle(4, 2)\ntrajectory\n    y = a*x for 0 <= x <= 1\n"
            )),
            None
        );
    }
}
