//! Helpers to build specs as structs (for hand-derived and random instances).

use corners_expr::Expr;
use corners_lang::{Axis, Bound, Piece, Shape, Span, Spec};

/// `x` or `y`.
pub fn var(axis: Axis) -> Expr {
    Expr::sym(axis.name())
}

/// The rational `n / d`.
pub fn q(n: i64, d: i64) -> Expr {
    Expr::rat(n, d)
}

/// A bound.
pub fn bound(value: Expr, inclusive: bool) -> Option<Bound> {
    Some(Bound { value, inclusive })
}

/// A piece `dep = f(var)` for `lo (<|<=) var (<|<=) hi`.
pub fn piece(axis: Axis, f: Expr, lo: Option<Bound>, hi: Option<Bound>) -> Piece {
    Piece {
        var: axis,
        f,
        lo,
        hi,
        span: Span::default(),
    }
}

/// `y = f(x)` for `lo <= x <= hi`.
pub fn yx(f: Expr, lo: Expr, hi: Expr) -> Piece {
    piece(Axis::X, f, bound(lo, true), bound(hi, true))
}

/// A numeric spec.
pub fn spec(vehicle: Shape, obstacle: Shape, pieces: Vec<Piece>) -> Spec {
    Spec {
        params: Vec::new(),
        vehicle,
        obstacle,
        pieces,
        origin: Default::default(),
    }
}

/// `rectangle(w, h)`.
pub fn rect(w: Expr, h: Expr) -> Shape {
    Shape::Rectangle { w, h }
}

/// `polygon(...)` of rational vertices `(n/d, m/d)`.
pub fn poly(d: i64, vs: &[(i64, i64)]) -> Shape {
    Shape::Polygon(vs.iter().map(|&(x, y)| (q(x, d), q(y, d))).collect())
}
