//! Polygons: convex hull, the effective polygon P = vehicle + (-obstacle), the level function.

use crate::curve::const_value;
use corners_lang::Shape;
use corners_lang::Spec;
use std::collections::HashMap;

/// A point or vector.
pub type Pt = (f64, f64);

pub(crate) fn cross(o: Pt, a: Pt, b: Pt) -> f64 {
    (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
}

/// The convex hull, counterclockwise, without collinear points (Andrew's monotone chain).
pub fn convex_hull(points: &[Pt]) -> Vec<Pt> {
    let mut pts: Vec<Pt> = points.to_vec();
    pts.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut lower: Vec<Pt> = Vec::new();
    for &p in &pts {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], p) <= 0.0 {
            lower.pop();
        }
        lower.push(p);
    }
    let mut upper: Vec<Pt> = Vec::new();
    for &p in pts.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], p) <= 0.0 {
            upper.pop();
        }
        upper.push(p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// The vertex offsets of a shape (not necessarily counterclockwise), numerically.
pub fn shape_points(shape: &Shape, env: &HashMap<String, f64>) -> Result<Vec<Pt>, String> {
    Ok(match shape {
        Shape::Point => vec![(0.0, 0.0)],
        Shape::Rectangle { w, h } => {
            let (w, h) = (const_value(w, env)? / 2.0, const_value(h, env)? / 2.0);
            vec![(w, h), (-w, h), (-w, -h), (w, -h)]
        }
        Shape::Regular { n, r } => {
            let r = const_value(r, env)?;
            (0..*n)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / *n as f64;
                    (r * a.cos(), r * a.sin())
                })
                .collect()
        }
        Shape::Polygon(vs) => vs
            .iter()
            .map(|(x, y)| Ok((const_value(x, env)?, const_value(y, env)?)))
            .collect::<Result<_, String>>()?,
    })
}

/// The effective polygon `P = vehicle + (-obstacle)`, counterclockwise.
pub fn effective_polygon(spec: &Spec, env: &HashMap<String, f64>) -> Result<Vec<Pt>, String> {
    let v = shape_points(&spec.vehicle, env)?;
    let q = shape_points(&spec.obstacle, env)?;
    let mut sums = Vec::new();
    for a in &v {
        for b in &q {
            sums.push((a.0 - b.0, a.1 - b.1));
        }
    }
    let hull = convex_hull(&sums);
    if hull.len() < 3 {
        return Err(format!("the effective polygon is degenerate: {hull:?}"));
    }
    Ok(hull)
}

/// `max_i n_i . p - h_i` over the edges of a ccw convex polygon with unit outward normals: `<= 0`
/// iff `p` is in the polygon; for `p` inside it is minus the distance to the boundary, for `p`
/// outside it is at most the distance.
pub fn polygon_level(poly: &[Pt], p: Pt) -> f64 {
    let n = poly.len();
    let mut m = f64::NEG_INFINITY;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let (ex, ey) = (b.0 - a.0, b.1 - a.1);
        let len = ex.hypot(ey);
        let (nx, ny) = (ey / len, -ex / len);
        m = m.max(nx * (p.0 - a.0) + ny * (p.1 - a.1));
    }
    m
}
