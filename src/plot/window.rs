//! The default plot window, and the numeric values of a region's pieces, points and polygon.

use super::PlotError;
use crate::expr::Expr;
use crate::lang::{Axis, Piece, Spec};
use crate::region::Region;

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
    let w = [
        all.x0 + pb.x0,
        all.x1 + pb.x1,
        all.y0 + pb.y0,
        all.y1 + pb.y1,
    ];
    pad_window(w)
}

/// `w` widened by a margin of 6 % of its longer side, then padded so that its aspect ratio
/// stays between 1:2 and 3:2.
pub(super) fn pad_window(mut w: [f64; 4]) -> [f64; 4] {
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

/// The value of one end of a piece's domain (`lo` when `low`), if it is bounded and finite.
pub(super) fn bound(piece: &Piece, low: bool) -> Option<f64> {
    let b = if low { &piece.lo } else { &piece.hi };
    b.as_ref()
        .and_then(|b| b.value.eval(NO_ENV).ok())
        .filter(|v| v.is_finite())
}

pub(super) const NO_ENV: &[(&str, f64)] = &[];

/// The trajectory point of `piece` at the value `t` of its variable, if it is defined there.
pub(super) fn piece_point(piece: &Piece, t: f64) -> Option<(f64, f64)> {
    let v = piece.f.eval(&[(piece.var.name(), t)]).ok()?;
    if !v.is_finite() {
        return None;
    }
    Some(match piece.var {
        Axis::X => (t, v),
        Axis::Y => (v, t),
    })
}

pub(super) fn eval_num(e: &Expr) -> Result<f64, PlotError> {
    let v = e
        .eval(NO_ENV)
        .map_err(|err| PlotError::Eval(err.to_string()))?;
    if v.is_finite() {
        Ok(v)
    } else {
        Err(PlotError::Eval(format!("{e} is not a finite number")))
    }
}

pub(super) fn point_f64(p: &(Expr, Expr)) -> Result<(f64, f64), PlotError> {
    Ok((eval_num(&p.0)?, eval_num(&p.1)?))
}

pub(super) fn polygon_f64(region: &Region) -> Result<Vec<(f64, f64)>, PlotError> {
    region.polygon.iter().map(point_f64).collect()
}

/// An axis-aligned box of data points.
#[derive(Clone, Copy, Debug)]
pub(super) struct BBox {
    pub(super) x0: f64,
    pub(super) x1: f64,
    pub(super) y0: f64,
    pub(super) y1: f64,
}

impl BBox {
    pub(super) const EMPTY: BBox = BBox {
        x0: f64::INFINITY,
        x1: f64::NEG_INFINITY,
        y0: f64::INFINITY,
        y1: f64::NEG_INFINITY,
    };
    pub(super) fn add(&mut self, (x, y): (f64, f64)) {
        self.x0 = self.x0.min(x);
        self.x1 = self.x1.max(x);
        self.y0 = self.y0.min(y);
        self.y1 = self.y1.max(y);
    }
    pub(super) fn is_empty(&self) -> bool {
        self.x0 > self.x1
    }
    pub(super) fn width(&self) -> f64 {
        self.x1 - self.x0
    }
    pub(super) fn height(&self) -> f64 {
        self.y1 - self.y0
    }
}
