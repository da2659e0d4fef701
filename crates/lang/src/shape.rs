//! Vertex lists of the shapes of a spec, counterclockwise.

use crate::spec::Shape;
use corners_expr::{Assumptions, Expr, Func};
use std::cmp::Ordering;

/// Exact `(cos, sin)` of the angle `2 pi k / n` when it is a multiple of 30 or 45 degrees (or
/// of 36 degrees, via the golden ratio), else `None`.
fn exact_unit(k: u32, n: u32) -> Option<(Expr, Expr)> {
    let g = num_integer_gcd(k, n);
    let (k, n) = (k / g, n / g);
    let half = || Expr::rat(1, 2);
    let s = |v: i64| Expr::int(v).sqrt();
    // First-quadrant values (cos, sin) of the angle 2 pi k / n for n dividing 12 or 8.
    let (k12, base) = match n {
        1 | 2 | 3 | 4 | 6 | 12 => (k * (12 / n), 12),
        8 => (k, 8),
        5 | 10 => (k * (10 / n), 10),
        _ => return None,
    };
    let (c, sn) = match (base, k12) {
        (12, m) => {
            // Multiples of 30 degrees.
            let table = [
                (Expr::one(), Expr::zero()),
                (s(3) * half(), half()),
                (half(), s(3) * half()),
            ];
            let quadrant = m / 3;
            let r = m % 3;
            let (c, s0) = if r == 0 {
                (Expr::one(), Expr::zero())
            } else {
                table[r as usize].clone()
            };
            rotate_quadrant(c, s0, quadrant)
        }
        (8, m) => {
            let r2 = s(2) * half();
            let quadrant = m / 2;
            let (c, s0) = if m % 2 == 0 {
                (Expr::one(), Expr::zero())
            } else {
                (r2.clone(), r2)
            };
            rotate_quadrant(c, s0, quadrant)
        }
        (_, m) => {
            // Multiples of 36 degrees: cos 36 = (1 + sqrt5)/4, cos 72 = (sqrt5 - 1)/4.
            let c36 = (Expr::one() + s(5)) * Expr::rat(1, 4);
            let c72 = (s(5) - Expr::one()) * Expr::rat(1, 4);
            let s36 = (Expr::int(10) - Expr::int(2) * s(5)).sqrt() * Expr::rat(1, 4);
            let s72 = (Expr::int(10) + Expr::int(2) * s(5)).sqrt() * Expr::rat(1, 4);
            match m % 10 {
                0 => (Expr::one(), Expr::zero()),
                1 => (c36, s36),
                2 => (c72, s72),
                3 => (-c72, s72),
                4 => (-c36, s36),
                5 => (Expr::int(-1), Expr::zero()),
                6 => (-c36.clone(), -s36),
                7 => (-c72, -s72),
                8 => (c72, -s72),
                _ => (c36, -s36),
            }
        }
    };
    Some((c, sn))
}

/// `(c, s)` rotated by `q` quarter turns.
fn rotate_quadrant(c: Expr, s: Expr, q: u32) -> (Expr, Expr) {
    match q % 4 {
        0 => (c, s),
        1 => (-s, c),
        2 => (-c, -s),
        _ => (s, -c),
    }
}

/// Greatest common divisor (`gcd(0, n) = n`).
fn num_integer_gcd(a: u32, b: u32) -> u32 {
    if b == 0 {
        a.max(1)
    } else {
        num_integer_gcd(b, a % b)
    }
}

/// The vertices of `shape` as offsets from its reference point, counterclockwise.
///
/// - `Rectangle { w, h }`: `(w/2, -h/2), (w/2, h/2), (-w/2, h/2), (-w/2, -h/2)`.
/// - `Regular { n, r }`: `(r cos(2 pi k/n), r sin(2 pi k/n))` for `k = 0..n`, exact for
///   multiples of 30, 36 and 45 degrees (a hexagon has `(r/2, sqrt(3)*r/2)`), else with
///   `cos`/`sin` of the exact angle.
/// - `Polygon`: as written, reversed when it is clockwise and that is decidable (exactly for
///   rational coordinates, by the one decider of constants otherwise; kept as written when
///   undecidable).
/// - `Point`: the single vertex `(0, 0)`.
///
/// ```
/// use corners_lang::{shape::vertices, Shape};
/// use corners_expr::Expr;
/// let v = vertices(&Shape::Regular { n: 6, r: Expr::int(2) });
/// assert_eq!(v[1], (Expr::one(), Expr::int(3).sqrt()));
/// ```
pub fn vertices(shape: &Shape) -> Vec<(Expr, Expr)> {
    vertices_under(shape, &Assumptions::new())
}

/// [`vertices`], deciding the orientation of a symbolic polygon under `asm`.
pub fn vertices_under(shape: &Shape, asm: &Assumptions) -> Vec<(Expr, Expr)> {
    match shape {
        Shape::Point => vec![(Expr::zero(), Expr::zero())],
        Shape::Rectangle { w, h } => {
            let (x, y) = (w.clone() * Expr::rat(1, 2), h.clone() * Expr::rat(1, 2));
            vec![
                (x.clone(), -y.clone()),
                (x.clone(), y.clone()),
                (-x.clone(), y.clone()),
                (-x, -y),
            ]
        }
        Shape::Regular { n, r } => (0..*n)
            .map(|k| {
                let (c, s) = exact_unit(k, *n).unwrap_or_else(|| {
                    let angle = Expr::int(2) * Expr::Pi * Expr::rat(i64::from(k), i64::from(*n));
                    (angle.clone().apply(Func::Cos), angle.apply(Func::Sin))
                });
                (r.clone() * c, r.clone() * s)
            })
            .collect(),
        Shape::Polygon(vs) => {
            let mut area = Expr::zero();
            for i in 0..vs.len() {
                let (a, b) = (&vs[i], &vs[(i + 1) % vs.len()]);
                area = area + a.0.clone() * b.1.clone() - b.0.clone() * a.1.clone();
            }
            let mut out = vs.clone();
            if let crate::util::Decision::Exact(Ordering::Less) = crate::util::decide(&area, asm) {
                out.reverse();
            }
            out
        }
    }
}
