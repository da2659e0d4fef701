//! Short constructors shared by the suites: `s("x")`, `n(2)`, `rel(a, Rel::Le, b)`.

use corners_expr::{Expr, Formula, Rel};

/// The symbol `name`.
pub fn s(name: &str) -> Expr {
    Expr::sym(name)
}

/// The integer `k`.
pub fn n(k: i64) -> Expr {
    Expr::int(k)
}

/// The relation `a r b`.
pub fn rel(a: Expr, r: Rel, b: Expr) -> Formula {
    Formula::rel(a, r, b)
}
