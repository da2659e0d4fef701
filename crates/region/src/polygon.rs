//! The effective polygon: the vehicle, Minkowski-summed with the reflected obstacle (App. B).

use crate::exact::{approx, compare};
use crate::RegionError;
use corners_expr::{Expr, Formula, Rel};
use corners_lang::Shape;
use std::cmp::Ordering;

/// A point with exact coordinates.
pub type Point = (Expr, Expr);

/// A convex polygon with exact vertices, counterclockwise, no repeated or collinear vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    /// The vertices (offsets from the reference point), counterclockwise.
    pub vertices: Vec<Point>,
    /// Their `f64` values, for geometric decisions that are far from ties.
    approx: Vec<(f64, f64)>,
}

impl Polygon {
    /// The convex polygon with these vertices (any order), or an error when it is degenerate.
    pub fn hull(points: Vec<Point>) -> Result<Polygon, RegionError> {
        let mut pts: Vec<(Point, (f64, f64))> = points
            .into_iter()
            .map(|p| {
                let a = (approx(&p.0), approx(&p.1));
                (p, a)
            })
            .collect();
        if pts
            .iter()
            .any(|(_, (x, y))| !x.is_finite() || !y.is_finite())
        {
            return Err(RegionError::Polygon(
                "a vertex has no finite value (are all parameters set?)".into(),
            ));
        }
        // Andrew's monotone chain on the f64 values; near-collinear triples decided exactly.
        pts.sort_by(|a, b| {
            a.1 .0
                .partial_cmp(&b.1 .0)
                .unwrap_or(Ordering::Equal)
                .then(a.1 .1.partial_cmp(&b.1 .1).unwrap_or(Ordering::Equal))
        });
        pts.dedup_by(|a, b| same_point(&a.0, &b.0));
        if pts.len() < 3 {
            return Err(RegionError::Polygon(
                "fewer than 3 distinct vertices".into(),
            ));
        }
        let mut hull: Vec<(Point, (f64, f64))> = Vec::new();
        for pass in 0..2 {
            let start = hull.len();
            let iter: Box<dyn Iterator<Item = &(Point, (f64, f64))>> = if pass == 0 {
                Box::new(pts.iter())
            } else {
                Box::new(pts.iter().rev())
            };
            for p in iter {
                while hull.len() >= start + 2 {
                    let n = hull.len();
                    // Undecided (a tie below 1e-12 that algebra cannot settle): keep the vertex,
                    // never shrink the polygon.
                    match turn(&hull[n - 2].0, &hull[n - 1].0, &p.0) {
                        Some(Ordering::Less) | Some(Ordering::Equal) => {}
                        _ => break,
                    }
                    hull.pop();
                }
                hull.push(p.clone());
            }
            hull.pop();
        }
        if hull.len() < 3 {
            return Err(RegionError::Polygon("the vertices are collinear".into()));
        }
        let (vertices, approx) = hull.into_iter().unzip();
        Ok(Polygon { vertices, approx })
    }

    /// The effective polygon `vehicle + (-obstacle)`.
    pub fn effective(vehicle: &Shape, obstacle: &Shape) -> Result<Polygon, RegionError> {
        let p = corners_lang::shape::vertices(vehicle);
        let q = match obstacle {
            Shape::Point => vec![(Expr::zero(), Expr::zero())],
            s => corners_lang::shape::vertices(s),
        };
        let mut sums = Vec::with_capacity(p.len() * q.len());
        for (px, py) in &p {
            for (qx, qy) in &q {
                sums.push((
                    (px.clone() - qx.clone()).simplify(),
                    (py.clone() - qy.clone()).simplify(),
                ));
            }
        }
        Polygon::hull(sums)
    }

    /// The number of vertices.
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Always false: a polygon has at least 3 vertices.
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// The `f64` value of vertex `i`.
    pub fn approx(&self, i: usize) -> (f64, f64) {
        self.approx[i]
    }

    /// The exact side vectors `v[k+1] - v[k]`.
    pub fn sides(&self) -> Vec<Point> {
        let n = self.len();
        (0..n)
            .map(|k| {
                let (a, b) = (&self.vertices[k], &self.vertices[(k + 1) % n]);
                (
                    (b.0.clone() - a.0.clone()).simplify(),
                    (b.1.clone() - a.1.clone()).simplify(),
                )
            })
            .collect()
    }

    /// The vertices farthest along `+n` and along `-n` (ties: the first found).
    pub fn extremes(&self, n: (f64, f64)) -> (usize, usize) {
        let dot = |i: usize| self.approx[i].0 * n.0 + self.approx[i].1 * n.1;
        let (mut hi, mut lo) = (0, 0);
        for i in 1..self.len() {
            if dot(i) > dot(hi) {
                hi = i;
            }
            if dot(i) < dot(lo) {
                lo = i;
            }
        }
        (hi, lo)
    }

    /// The notch: `O in c + P` as one linear inequality per side (Sec. III-C, `in_polygon`).
    pub fn contains(&self, c: &Point, o: &Point) -> Formula {
        let n = self.len();
        Formula::and((0..n).map(|k| {
            let (a, b) = (&self.vertices[k], &self.vertices[(k + 1) % n]);
            let (ex, ey) = (b.0.clone() - a.0.clone(), b.1.clone() - a.1.clone());
            // cross(e, O - c - a) >= 0, written as ex*yo - ey*xo >= ex*(cy + ay) - ey*(cx + ax).
            let lhs = ex.clone() * o.1.clone() - ey.clone() * o.0.clone();
            let rhs = ex * (c.1.clone() + a.1.clone()) - ey * (c.0.clone() + a.0.clone());
            Formula::rel(lhs.simplify(), Rel::Ge, rhs.simplify())
        }))
    }
}

/// Whether two exact points are equal.
fn same_point(a: &Point, b: &Point) -> bool {
    compare(&a.0, &b.0) == Some(Ordering::Equal) && compare(&a.1, &b.1) == Some(Ordering::Equal)
}

/// The orientation of `a, b, c`: `Greater` for a left turn, `Equal` when collinear.
fn turn(a: &Point, b: &Point, c: &Point) -> Option<Ordering> {
    let cross = (b.0.clone() - a.0.clone()) * (c.1.clone() - a.1.clone())
        - (b.1.clone() - a.1.clone()) * (c.0.clone() - a.0.clone());
    compare(&cross.expand(), &Expr::zero())
}
