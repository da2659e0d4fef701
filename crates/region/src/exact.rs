//! Decisions on constant expressions: the workspace's one decider ([`corners_expr::compare`]:
//! an outward-rounded `f64` filter, exact algebra and refined rational enclosures at ties), and
//! `f64` values for what is only drawn or sampled.

use corners_expr::Expr;

pub use corners_expr::compare::{compare, decide};

/// No symbols are set: constant expressions only.
const NO_ENV: [(&str, f64); 0] = [];

/// The `f64` value of a constant expression (NaN where undefined or not constant).
pub fn approx(e: &Expr) -> f64 {
    e.eval(&NO_ENV).unwrap_or(f64::NAN)
}
