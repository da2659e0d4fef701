//! Seeded, reproducible random instances: convex vehicles (3 to 10 vertices, asymmetric,
//! reference point inside or outside, either orientation), optional obstacles with area, and
//! trajectories of 1 to 4 non-overlapping pieces (polynomials up to degree 4, `a sin(b u) + c`,
//! exponentials, radicals, circle arcs with vertical-tangent ends, lines of any slope including
//! slopes parallel to a vehicle side, constants; `x = f(y)` pieces; gaps; unbounded line tails,
//! and whole lines).
//!
//! Every number is an exact dyadic rational, so the spec is exact and its vertices are exactly
//! representable in `f64`.

use crate::build::{bound, piece, q};
use crate::{convex_hull, Pt, Rng};
use corners_expr::{Expr, Func};
use corners_lang::{Axis, Piece, Shape, Spec};

/// One random instance.
#[derive(Clone, Debug)]
pub struct Instance {
    /// The seed that reproduces it (`instance(seed)`).
    pub seed: u64,
    /// The spec (fully numeric).
    pub spec: Spec,
    /// The families of its pieces, for reports.
    pub families: Vec<&'static str>,
}

/// A dyadic rational `k / den` near `x`, as `(Expr, f64)`.
fn dy(x: f64, den: i64) -> (Expr, f64) {
    let k = (x * den as f64).round() as i64;
    (q(k, den), k as f64 / den as f64)
}

/// A random dyadic in `[a, b]` with denominator `den`.
fn rdy(rng: &mut Rng, a: f64, b: f64, den: i64) -> (Expr, f64) {
    dy(rng.range(a, b), den)
}

/// A random convex polygon, as exact dyadic vertices in counterclockwise order.
fn convex_polygon(rng: &mut Rng, n: usize, scale: f64, far_ref: bool) -> Vec<Pt> {
    loop {
        let a = rng.range(0.5, 3.0) * scale;
        let b = rng.range(0.3, 3.0) * scale;
        let phi = rng.range(0.0, std::f64::consts::TAU);
        let (ox, oy) = if far_ref {
            let r = rng.range(1.0, 2.0) * a.max(b);
            let t = rng.range(0.0, std::f64::consts::TAU);
            (r * t.cos(), r * t.sin())
        } else {
            (rng.range(-0.3, 0.3) * a, rng.range(-0.3, 0.3) * b)
        };
        let mut angles: Vec<f64> = (0..n)
            .map(|_| rng.range(0.0, std::f64::consts::TAU))
            .collect();
        angles.sort_by(|x, y| x.partial_cmp(y).unwrap_or(std::cmp::Ordering::Equal));
        let pts: Vec<Pt> = angles
            .iter()
            .map(|t| {
                let (ex, ey) = (a * t.cos(), b * t.sin());
                let (x, y) = (
                    ex * phi.cos() - ey * phi.sin() + ox,
                    ex * phi.sin() + ey * phi.cos() + oy,
                );
                (dy(x, 32).1, dy(y, 32).1)
            })
            .collect();
        let hull = convex_hull(&pts);
        let area: f64 = (0..hull.len())
            .map(|i| {
                let (p, r) = (hull[i], hull[(i + 1) % hull.len()]);
                p.0 * r.1 - p.1 * r.0
            })
            .sum::<f64>()
            / 2.0;
        if hull.len() >= 3 && area > 0.2 * scale * scale {
            return hull;
        }
    }
}

fn polygon_shape(rng: &mut Rng, pts: &[Pt]) -> Shape {
    let mut vs: Vec<Pt> = pts.to_vec();
    if rng.chance(0.5) {
        vs.reverse();
    }
    let k = rng.int(0, vs.len() as i64 - 1) as usize;
    vs.rotate_left(k);
    Shape::Polygon(
        vs.iter()
            .map(|&(x, y)| (dy(x, 32).0, dy(y, 32).0))
            .collect(),
    )
}

/// The slopes `d(dep)/d(var)` of the vehicle's sides that are exact rationals.
fn side_slopes(vehicle: &Shape, axis: Axis) -> Vec<Expr> {
    let mut out = Vec::new();
    match vehicle {
        Shape::Rectangle { .. } => out.push(Expr::zero()),
        Shape::Polygon(vs) => {
            for i in 0..vs.len() {
                let (a, b) = (&vs[i], &vs[(i + 1) % vs.len()]);
                let (dx, dy) = (b.0.clone() - a.0.clone(), b.1.clone() - a.1.clone());
                let (num, den) = match axis {
                    Axis::X => (dy, dx),
                    Axis::Y => (dx, dy),
                };
                if !den.is_zero() {
                    out.push(num / den);
                }
            }
        }
        _ => {}
    }
    out
}

/// `var - c` (or `var` when `c` is 0).
fn shifted(axis: Axis, c: &Expr) -> Expr {
    Expr::sym(axis.name()) - c.clone()
}

/// A random convex polygon shape of 3 to `max_n` vertices at the scale `size`, sometimes far
/// from the origin.
fn random_polygon(rng: &mut Rng, max_n: i64, size: f64) -> Shape {
    let n = rng.int(3, max_n) as usize;
    let far = rng.chance(0.3);
    let pts = convex_polygon(rng, n, size, far);
    polygon_shape(rng, &pts)
}

/// One random instance.
pub fn instance(seed: u64) -> Instance {
    let mut rng = Rng::new(seed);
    // The vehicle.
    let vehicle = match rng.unit() {
        u if u < 0.12 => Shape::Rectangle {
            w: rdy(&mut rng, 0.5, 4.0, 8).0,
            h: rdy(&mut rng, 0.5, 4.0, 8).0,
        },
        u if u < 0.22 => Shape::Regular {
            n: rng.int(3, 8) as u32,
            r: rdy(&mut rng, 0.5, 2.5, 8).0,
        },
        _ => random_polygon(&mut rng, 10, 1.0),
    };
    // The obstacle.
    let obstacle = match rng.unit() {
        u if u < 0.7 => Shape::Point,
        u if u < 0.85 => Shape::Rectangle {
            w: rdy(&mut rng, 0.25, 1.5, 8).0,
            h: rdy(&mut rng, 0.25, 1.5, 8).0,
        },
        _ => random_polygon(&mut rng, 5, 0.4),
    };
    // The pieces.
    let k = rng.int(1, 4) as usize;
    let mut cursor = rdy(&mut rng, -6.0, 0.0, 4).1;
    let mut pieces: Vec<Piece> = Vec::new();
    let mut families = Vec::new();
    let mut prev_shared = false;
    let mut prev_hi_inclusive = true;
    for i in 0..k {
        let axis = if rng.chance(0.8) { Axis::X } else { Axis::Y };
        let family = match rng.unit() {
            u if u < 0.10 => "constant",
            u if u < 0.35 => "linear",
            u if u < 0.55 => "polynomial",
            u if u < 0.70 => "trigonometric",
            u if u < 0.80 => "exponential",
            u if u < 0.90 => "radical",
            _ => "circle",
        };
        let len = rdy(&mut rng, 1.0, 6.0, 4).1;
        let (lo, hi) = (cursor, cursor + len);
        let (lo_e, hi_e) = (dy(lo, 4).0, dy(hi, 4).0);
        let centre = dy(0.5 * (lo + hi), 4);
        let v = Expr::sym(axis.name());
        let mut lo_b = Some(lo_e.clone());
        let mut hi_b = Some(hi_e.clone());
        let f = match family {
            "constant" => rdy(&mut rng, -4.0, 4.0, 8).0,
            "linear" => {
                let slopes = side_slopes(&vehicle, axis);
                let m = if !slopes.is_empty() && rng.chance(0.3) {
                    slopes[rng.int(0, slopes.len() as i64 - 1) as usize].clone()
                } else if rng.chance(0.2) {
                    let s = rdy(&mut rng, 4.0, 12.0, 4).0;
                    if rng.chance(0.5) {
                        s
                    } else {
                        -s
                    }
                } else {
                    rdy(&mut rng, -3.0, 3.0, 8).0
                };
                if i == 0 && rng.chance(0.3) {
                    lo_b = None;
                }
                // A single line may be unbounded both ways (`for true`).
                if i == k - 1 && (lo_b.is_some() || k == 1) && rng.chance(0.3) {
                    hi_b = None;
                }
                rdy(&mut rng, -3.0, 3.0, 8).0 + m * shifted(axis, &centre.0)
            }
            "polynomial" => {
                let deg = rng.int(2, 4);
                // Coefficients scaled so the variation over the piece stays moderate.
                let s = (len / 2.0).max(0.5);
                let s2 = 2f64.powi(s.log2().round() as i32);
                let u = shifted(axis, &centre.0);
                let mut f = rdy(&mut rng, -3.0, 3.0, 8).0;
                for d in 1..=deg {
                    let c = rdy(&mut rng, -1.5, 1.5, 16).1 / s2.powi(d as i32 - 1);
                    let (c, _) = dy(c, 1024);
                    f = f + c * u.clone().powi(d);
                }
                f
            }
            "trigonometric" => {
                let a = rdy(&mut rng, 0.25, 2.0, 8).0;
                let b = rdy(&mut rng, 0.25, 2.0, 8).0;
                let c = rdy(&mut rng, -2.0, 2.0, 8).0;
                let func = if rng.chance(0.7) {
                    Func::Sin
                } else {
                    Func::Cos
                };
                a * (b * v).apply(func) + c
            }
            "exponential" => {
                let umax = lo.abs().max(hi.abs()).max(1.0);
                let b = rdy(&mut rng, 0.2, 2.0, 8).1 / umax;
                let b = if rng.chance(0.5) { b } else { -b };
                let (b, _) = dy(b, 256);
                let a = rdy(&mut rng, 0.25, 2.0, 8).0;
                let a = if rng.chance(0.5) { a } else { -a };
                let c = rdy(&mut rng, -2.0, 2.0, 8).0;
                a * (b * v).apply(Func::Exp) + c
            }
            "radical" => {
                let p = rdy(&mut rng, 0.25, 2.0, 8).0;
                let r = rdy(&mut rng, 0.25, 4.0, 8).0;
                let u = shifted(axis, &rdy(&mut rng, lo - 1.0, hi + 1.0, 4).0);
                let root = (p * u.powi(2) + r).sqrt();
                let root = if rng.chance(0.5) { root } else { -root };
                root + rdy(&mut rng, -2.0, 2.0, 8).0
            }
            _ => {
                // Circle arc: s sqrt(R^2 - (u - a)^2) + c over a sub-domain of [a - R, a + R].
                let (re, r) = rdy(&mut rng, len / 2.0 + 0.25, len / 2.0 + 3.0, 4);
                let (re, r) = match rng.int(0, 3) {
                    0 => dy(len / 2.0, 8), // the full half circle: both ends vertical
                    _ => (re, r),
                };
                let a = match rng.int(0, 2) {
                    _ if r * 2.0 <= len => lo + r, // the full half circle
                    0 => lo + r,                   // left end vertical
                    1 => lo + len - r,             // right end vertical
                    _ => lo + len / 2.0 + rng.range(-0.8, 0.8) * (r - len / 2.0 - 0.125),
                };
                let (ae, _) = dy(a, 8);
                let arc = (re.clone().powi(2) - shifted(axis, &ae).powi(2)).sqrt();
                let arc = if rng.chance(0.5) { arc } else { -arc };
                arc + rdy(&mut rng, -2.0, 2.0, 8).0
            }
        };
        // Domain ends: a shared end belongs to exactly one of the two pieces.
        let lo_inclusive = if prev_shared {
            !prev_hi_inclusive
        } else {
            rng.chance(0.8)
        };
        let gap = rng.chance(0.3);
        let hi_inclusive = if gap || i == k - 1 {
            rng.chance(0.8)
        } else {
            rng.chance(0.5)
        };
        pieces.push(piece(
            axis,
            f,
            lo_b.and_then(|e| bound(e, lo_inclusive)),
            hi_b.and_then(|e| bound(e, hi_inclusive)),
        ));
        families.push(family);
        cursor = hi
            + if gap {
                rdy(&mut rng, 0.5, 2.0, 4).1
            } else {
                0.0
            };
        prev_shared = !gap;
        prev_hi_inclusive = hi_inclusive;
        if pieces.last().is_some_and(|p| p.hi.is_none()) {
            break;
        }
    }
    Instance {
        seed,
        spec: Spec {
            params: Vec::new(),
            vehicle,
            obstacle,
            pieces,
            origin: Default::default(),
        },
        families,
    }
}

/// `n` instances from consecutive seeds starting at `first_seed`.
pub fn instances(first_seed: u64, n: usize) -> Vec<Instance> {
    (0..n as u64).map(|i| instance(first_seed + i)).collect()
}
