//! Active corners and the band they sweep between two consecutive split points (Eqs. 4, 5).
//!
//! On a sub-interval `[t0, t1]` where no transition point lies inside, the tangent stays in one
//! closed angular sector between polygon side directions, so the vertices extreme along the
//! normal, `v_i` (one side) and `v_j` (the other), stay the same: they are the active corners
//! (Sec. III-B; for asymmetric polygons the two switch independently, App. B). The band
//! `B = U_t (c(t) + [v_j, v_i])` together with the polygons at `t0` and `t1` is exactly the
//! region swept by the polygon over the sub-interval (Sec. IV, App. C).
//!
//! A vertical line `a = ao` meets `B` in one segment whose ends lie on the corner curves
//! `b = f(ao - da_k) + db_k` or, past the ends of the sub-interval, on the lines through the end
//! chords, of slope `m = (b_i - b_j) / (a_i - a_j)`. That is the clipped `g` of Eq. 5, extended
//! along the chord direction instead of horizontally, which makes the band exact with only the
//! `a`-range guard (no between-lines guard is needed).

use crate::decide::Decider;
use crate::exact::approx;
use crate::polygon::{Point, Polygon};
use crate::tidy;
use crate::trajectory::LocalPiece;
use crate::RegionError;
use corners_expr::{Expr, Formula, Rel};
use std::cmp::Ordering;

/// One sub-interval of a piece with its active corners (indices into the polygon).
#[derive(Clone, Debug, PartialEq)]
pub struct SubInterval {
    /// Lower end (`None`: unbounded).
    pub t0: Option<Expr>,
    /// Upper end (`None`: unbounded).
    pub t1: Option<Expr>,
    /// The active corner extreme along the normal `(-f', 1)` (local frame).
    pub upper: usize,
    /// The active corner extreme along `(f', -1)`.
    pub lower: usize,
}

/// The active corners `(upper, lower)` on `(t0, t1)`.
///
/// Numeric pieces: read off the tangent at the sample where it is farthest from every side
/// direction. Symbolic pieces: off the tangent at one interior point, with exact comparisons
/// (forking where the assumptions do not decide).
pub fn active_corners(
    piece: &LocalPiece,
    polygon: &Polygon,
    t0: Option<&Expr>,
    t1: Option<&Expr>,
    d: &mut Decider,
) -> Result<(usize, usize), RegionError> {
    if piece.is_numeric() && polygon.is_numeric() {
        return Ok(active_corners_numeric(piece, polygon, t0, t1));
    }
    let t = match (t0, t1) {
        (Some(a), Some(b)) => d.simplify((a.clone() + b.clone()) / Expr::int(2)),
        (Some(a), None) => d.simplify(a.clone() + Expr::one()),
        (None, Some(b)) => d.simplify(b.clone() - Expr::one()),
        (None, None) => Expr::zero(),
    };
    let slope = d.simplify(piece.df.subs(piece.var.name(), &t));
    // The local normal (-f', 1), in global coordinates.
    let normal = piece.global((-slope).simplify(), Expr::one());
    polygon.extremes_exact(&normal, d)
}

/// [`active_corners`] for a numeric piece and polygon.
fn active_corners_numeric(
    piece: &LocalPiece,
    polygon: &Polygon,
    t0: Option<&Expr>,
    t1: Option<&Expr>,
) -> (usize, usize) {
    let (a, b) = (t0.map(approx), t1.map(approx));
    // On an unbounded sub-interval the samples step away from its end by 2^-60 to 2^60: no
    // step is right for every scale (a piece 1e-6 wide whose slope underflows to 0 at a step
    // of 1, where the tangent is parallel to a side), and the best clearance picks the sample.
    let steps = || (-15..=15).map(|k| 2f64.powi(4 * k));
    let samples: Vec<f64> = match (a, b) {
        (Some(a), Some(b)) => (1..8).map(|k| a + (b - a) * k as f64 / 8.0).collect(),
        (Some(a), None) => steps().map(|s| a + s).collect(),
        (None, Some(b)) => steps().map(|s| b - s).collect(),
        (None, None) => steps().flat_map(|s| [s, -s]).chain([0.0]).collect(),
    };
    // A step that rounds to the end (large ends) would read the tangent at the end itself.
    let inside = |t: &f64| a.is_none_or(|a| *t > a) && b.is_none_or(|b| *t < b);
    let samples: Vec<f64> = samples.into_iter().filter(inside).collect();
    let sides: Vec<(f64, f64)> = polygon
        .sides()
        .iter()
        .map(|s| {
            let (sa, sb) = piece.local(s);
            normalise((approx(&sa), approx(&sb)))
        })
        .collect();
    let mut best = (f64::NEG_INFINITY, (0.0, 1.0));
    for t in samples {
        let slope = piece.slope(t);
        if !slope.is_finite() {
            continue;
        }
        let tangent = normalise((1.0, slope));
        let clearance = sides
            .iter()
            .map(|s| (s.0 * tangent.1 - s.1 * tangent.0).abs())
            .fold(f64::INFINITY, f64::min);
        if clearance > best.0 {
            best = (clearance, tangent);
        }
    }
    let tangent = best.1;
    // The local normal (-ta, tb) mapped to global coordinates.
    let normal_local = (-tangent.1, tangent.0);
    let n = match piece.var {
        corners_lang::Axis::X => normal_local,
        corners_lang::Axis::Y => (normal_local.1, normal_local.0),
    };
    polygon.extremes(n)
}

fn normalise(v: (f64, f64)) -> (f64, f64) {
    let n = v.0.hypot(v.1);
    (v.0 / n, v.1 / n)
}

/// The band of a sub-interval: the `a`-range guard and the corner-pair product test of Eq. 4,
/// with the clipped corner curves of Eq. 5.
pub fn band(
    piece: &LocalPiece,
    polygon: &Polygon,
    sub: &SubInterval,
    o: &Point,
    d: &mut Decider,
) -> Result<Formula, RegionError> {
    let (ao, bo) = piece.local(o);
    let vi = piece.local(&polygon.vertices[sub.upper]);
    let vj = piece.local(&polygon.vertices[sub.lower]);
    let ua = d.simplify(vi.0.clone() - vj.0.clone());
    let ub = d.simplify(vi.1.clone() - vj.1.clone());
    let chord_vertical = d.sign(&ua)? == Ordering::Equal;
    let (amin, amax) = match d.cmp(&vi.0, &vj.0)? {
        Ordering::Greater => (vj.0.clone(), vi.0.clone()),
        _ => (vi.0.clone(), vj.0.clone()),
    };
    let mut parts = Vec::new();
    if let Some(t0) = &sub.t0 {
        parts.push(tidy::relation(ao.clone(), Rel::Ge, t0.clone() + amin));
    }
    if let Some(t1) = &sub.t1 {
        parts.push(tidy::relation(ao.clone(), Rel::Le, t1.clone() + amax));
    }
    let slope = (!chord_vertical).then(|| d.simplify(ub / ua));
    let g = |v: &Point| clipped_g(piece, sub, &ao, v, slope.as_ref());
    let product = (bo.clone() - g(&vi)) * (bo - g(&vj));
    parts.push(Formula::rel(product, Rel::Le, Expr::zero()));
    Ok(Formula::and(parts))
}

/// Eq. 5 for the corner at offset `v`: `f(ao - da) + db` inside the sub-interval, continued
/// along the chord slope `m` beyond its ends (`m = None`: vertical chord, no continuation needed
/// since the guard keeps `ao - da` inside).
fn clipped_g(
    piece: &LocalPiece,
    sub: &SubInterval,
    ao: &Expr,
    v: &Point,
    slope: Option<&Expr>,
) -> Expr {
    let arg = (ao.clone() - v.0.clone()).simplify();
    let inner = (piece.f.subs(piece.var.name(), &arg) + v.1.clone()).simplify();
    let Some(m) = slope else {
        return inner;
    };
    let mut branches = Vec::new();
    for (end, rel) in [(&sub.t0, Rel::Le), (&sub.t1, Rel::Ge)] {
        if let Some(t) = end {
            let value = piece.at(t) + v.1.clone() + (arg.clone() - t.clone()) * m.clone();
            branches.push((
                value.simplify(),
                tidy::relation(arg.clone(), rel, t.clone()),
            ));
        }
    }
    if branches.is_empty() {
        return inner;
    }
    branches.push((inner, Formula::True));
    Expr::Piecewise(branches)
}
