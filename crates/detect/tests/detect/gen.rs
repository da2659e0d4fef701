//! Proptest strategies: star-shaped (simple, counterclockwise) and convex polygons, points
//! near and far, velocities.

use corners_detect::Vect2;
use proptest::prelude::*;
use std::f64::consts::PI;

/// A vector with coordinates in `[-r, r]`.
pub fn vect(r: f64) -> impl Strategy<Value = Vect2> {
    (-r..r, -r..r).prop_map(|(x, y)| Vect2::new(x, y))
}

/// A star-shaped polygon of `n ∈ [3, nmax]` vertices around `c`, radius up to `r`: simple
/// and counterclockwise (angle gaps below π). With `convex`, all radii are equal.
pub fn polygon(nmax: usize, r: f64, convex: bool) -> impl Strategy<Value = Vec<Vect2>> {
    (3..=nmax, vect(5.0), 0.0..(2.0 * PI)).prop_flat_map(move |(n, c, rot)| {
        (
            proptest::collection::vec(1.0f64..1.8, n),
            proptest::collection::vec(0.45f64..1.0, n),
            0.3f64..1.0,
        )
            .prop_map(move |(w, rad, scale)| {
                let total: f64 = w.iter().sum();
                let mut acc = 0.0;
                w.iter()
                    .zip(&rad)
                    .map(|(wi, ri)| {
                        let a = rot + 2.0 * PI * acc / total;
                        acc += wi;
                        let rr = r * scale * if convex { 1.0 } else { *ri };
                        Vect2::new(c.x + rr * a.cos(), c.y + rr * a.sin())
                    })
                    .collect()
            })
    })
}

/// A point near the polygon: a vertex or edge point plus a small offset, or anywhere around.
pub fn point_near(poly: &[Vect2]) -> impl Strategy<Value = Vect2> {
    let poly = poly.to_vec();
    let n = poly.len();
    prop_oneof![
        // on or near an edge
        (0..n, 0.0f64..1.0, vect(0.3)).prop_map({
            let poly = poly.clone();
            move |(i, r, o)| {
                let (a, b) = (poly[i], poly[(i + 1) % n]);
                Vect2::new(a.x + r * (b.x - a.x) + o.x, a.y + r * (b.y - a.y) + o.y)
            }
        }),
        // straight below or above a vertex (the ray meets it)
        (0..n, -6.0f64..6.0).prop_map({
            let poly = poly.clone();
            move |(i, dy)| Vect2::new(poly[i].x, poly[i].y + dy)
        }),
        vect(16.0),
    ]
}

/// Vertex velocities: one common velocity plus small per-vertex deviations (warping), or all
/// the same.
pub fn vels(n: usize, warp: f64) -> impl Strategy<Value = Vec<Vect2>> {
    (vect(3.0), proptest::collection::vec(vect(warp), n))
        .prop_map(|(c, d)| d.into_iter().map(|x| c + x).collect())
}
