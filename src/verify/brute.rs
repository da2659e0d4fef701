//! The brute-force check of the implicit formulation at one point (dense trajectory sampling).

use super::*;

/// The brute-force check of the implicit formulation at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BruteForce {
    /// The largest depth found: the signed distance of `O - c(t)` inside `P` (positive inside,
    /// negative outside), maximised over the samples of every piece.
    pub depth: f64,
    /// The piece (0-based) and the independent variable's value where it was found.
    pub at: Option<(usize, f64)>,
}

impl BruteForce {
    /// Clearly unsafe (deeper than `tol` inside).
    pub fn is_unsafe(&self, tol: f64) -> bool {
        self.depth > tol
    }

    /// Clearly safe (farther than `tol` outside).
    pub fn is_safe(&self, tol: f64) -> bool {
        self.depth < -tol
    }
}

/// Picks a coordinate of a vertex.
pub(super) type Coord = fn(&(f64, f64)) -> f64;

/// Samples every piece where it can reach `(xo, yo)` (the range of the independent variable
/// within the polygon's extent of the point) at `samples` points and keeps the deepest.
pub fn brute_force(spec: &Spec, region: &Region, xo: f64, yo: f64, samples: usize) -> BruteForce {
    let env: [(&str, f64); 0] = [];
    let poly: Vec<(f64, f64)> = region
        .polygon
        .iter()
        .map(|(x, y)| {
            (
                x.eval(&env).unwrap_or(f64::NAN),
                y.eval(&env).unwrap_or(f64::NAN),
            )
        })
        .collect();
    let n = poly.len();
    let depth_at = |dx: f64, dy: f64| -> f64 {
        (0..n)
            .map(|i| {
                let (xi, yi) = poly[i];
                let (xj, yj) = poly[(i + 1) % n];
                let (ex, ey) = (xj - xi, yj - yi);
                (ex * (dy - yi) - ey * (dx - xi)) / ex.hypot(ey)
            })
            .fold(f64::INFINITY, f64::min)
    };
    let mut best = BruteForce {
        depth: f64::NEG_INFINITY,
        at: None,
    };
    for (k, piece) in spec.pieces.iter().enumerate() {
        let var = piece.var.name();
        let (along, pick): (f64, Coord) = match piece.var {
            Axis::X => (xo, |p| p.0),
            Axis::Y => (yo, |p| p.1),
        };
        let (lo_e, hi_e) = poly
            .iter()
            .map(pick)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        let b = |b: &Option<crate::lang::Bound>, d: f64| {
            b.as_ref()
                .map(|b| b.value.eval(&env).unwrap_or(d))
                .unwrap_or(d)
        };
        let lo = b(&piece.lo, f64::NEG_INFINITY).max(along - hi_e);
        let hi = b(&piece.hi, f64::INFINITY).min(along - lo_e);
        if lo.is_nan() || hi.is_nan() || lo > hi {
            continue;
        }
        for i in 0..=samples {
            let t = lo + (hi - lo) * (i as f64) / (samples.max(1) as f64);
            let Ok(v) = piece.f.eval(&[(var, t)]) else {
                continue;
            };
            let (cx, cy) = match piece.var {
                Axis::X => (t, v),
                Axis::Y => (v, t),
            };
            let d = depth_at(xo - cx, yo - cy);
            if d > best.depth {
                best = BruteForce {
                    depth: d,
                    at: Some((k, t)),
                };
            }
        }
    }
    best
}
