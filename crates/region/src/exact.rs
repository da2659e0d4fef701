//! Decisions on constant expressions: the workspace's one decider ([`corners_expr::compare`]:
//! an outward-rounded `f64` filter, exact algebra and refined rational enclosures at ties), and
//! `f64` values for what is only drawn or sampled.

use corners_expr::interval::Interval;
use corners_expr::Expr;
use std::cmp::Ordering;

pub use corners_expr::compare::{compare, decide};

/// No symbols are set: constant expressions only.
const NO_ENV: [(&str, f64); 0] = [];

/// The `f64` value of a constant expression (NaN where undefined or not constant).
pub fn approx(e: &Expr) -> f64 {
    e.eval(&NO_ENV).unwrap_or(f64::NAN)
}

/// The outward-rounded `f64` enclosure of a constant expression (`None` with a symbol, or where
/// none can be given).
pub fn enclosure(e: &Expr) -> Option<Interval> {
    if !e.is_constant() {
        return None;
    }
    e.eval_interval(&|_| None)
}

/// The order of two enclosures when they are disjoint: the first stage of
/// [`corners_expr::compare`], sound on its own; `None` when they overlap.
pub fn disjoint(x: &Interval, y: &Interval) -> Option<Ordering> {
    if x.hi < y.lo {
        Some(Ordering::Less)
    } else if x.lo > y.hi {
        Some(Ordering::Greater)
    } else {
        None
    }
}

/// The order of two constants when their `f64` enclosures are disjoint (see [`disjoint`]).
pub fn filtered(a: &Expr, b: &Expr) -> Option<Ordering> {
    disjoint(&enclosure(a)?, &enclosure(b)?)
}
