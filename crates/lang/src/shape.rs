//! Vertex lists of the shapes of a spec, counterclockwise.

use crate::spec::Shape;
use corners_expr::{Assumptions, Expr, Func, Rational};
use num_traits::One;
use std::cmp::Ordering;

/// `(cos, sin)` of the angle `2 pi k / n`: the angle is reduced to `[0, pi/2]` by the
/// reflections in the axes (`cos(2 pi - a) = cos(a)`, `sin(pi - a) = sin(a)`), then
/// [`Expr::func`] gives the exact value of its one table of angles (multiples of 30, 36 and
/// 45 degrees) or keeps `cos`/`sin` of the reduced angle. Mirror-image vertices thus share their
/// coordinates syntactically: vertex `n - k` is vertex `k` with `-sin`, and so on, which keeps
/// exact ties between them (equal `x` of two vertices) decidable by algebra.
fn unit(k: u32, n: u32) -> (Expr, Expr) {
    let one = Rational::one();
    let half = Rational::new(1.into(), 2.into());
    // The angle in units of pi, in [0, 2).
    let mut a = Rational::new((2 * u64::from(k)).into(), u64::from(n).into());
    let (mut negate_cos, mut negate_sin) = (false, false);
    if a > one {
        a = Rational::from_integer(2.into()) - a;
        negate_sin = true;
    }
    if a > half {
        a = one - a;
        negate_cos = true;
    }
    let angle = Expr::pi_times(a);
    let (c, s) = (
        Expr::func(Func::Cos, angle.clone()),
        Expr::func(Func::Sin, angle),
    );
    (
        if negate_cos { -c } else { c },
        if negate_sin { -s } else { s },
    )
}

/// The vertices of `shape` as offsets from its reference point, counterclockwise.
///
/// - `Rectangle { w, h }`: `(w/2, -h/2), (w/2, h/2), (-w/2, h/2), (-w/2, -h/2)`.
/// - `Regular { n, r }`: `(r cos(2 pi k/n), r sin(2 pi k/n))` for `k = 0..n`, exact for
///   multiples of 30, 36 and 45 degrees (a hexagon has `(r/2, sqrt(3)*r/2)`), else with
///   `cos`/`sin` of the angle reduced to `[0, pi/2]` (vertex 6 of `regular(7, 1)` is
///   `(cos(2*pi/7), -sin(2*pi/7))`).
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
                let (c, s) = unit(k, *n);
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
