//! Decisions on constant expressions: `f64` where the margin is clear, exact algebra at ties.

use corners_expr::{Expr, Formula};
use std::cmp::Ordering;

/// No symbols are set: constant expressions only.
const NO_ENV: [(&str, f64); 0] = [];

/// The `f64` value of a constant expression (NaN where undefined or not constant).
pub fn approx(e: &Expr) -> f64 {
    e.eval(&NO_ENV).unwrap_or(f64::NAN)
}

/// Compare two constant expressions; `None` when they cannot be told apart (or are not constant).
///
/// Exactly equal values (the difference simplifies to 0) compare `Equal`; otherwise the `f64`
/// values decide when they differ by more than a relative `1e-12`.
pub fn compare(a: &Expr, b: &Expr) -> Option<Ordering> {
    let diff = (a.clone() - b.clone()).simplify();
    if diff.is_zero() {
        return Some(Ordering::Equal);
    }
    let (x, y, d) = (approx(a), approx(b), approx(&diff));
    if !(x.is_finite() && y.is_finite() && d.is_finite()) {
        return None;
    }
    let scale = x.abs().max(y.abs()).max(1.0);
    if d.abs() > 1e-12 * scale {
        d.partial_cmp(&0.0)
    } else {
        None
    }
}

/// Whether the constant formula holds, `None` when undecided.
pub fn decide(f: &Formula) -> Option<bool> {
    match f {
        Formula::True => Some(true),
        Formula::False => Some(false),
        Formula::Rel(a, r, b) => {
            let ord = compare(a, b)?;
            Some(r.holds(ord, Ordering::Equal))
        }
        Formula::And(ps) => {
            let mut all = Some(true);
            for p in ps {
                match decide(p) {
                    Some(false) => return Some(false),
                    Some(true) => {}
                    None => all = None,
                }
            }
            all
        }
        Formula::Or(ps) => {
            let mut any = Some(false);
            for p in ps {
                match decide(p) {
                    Some(true) => return Some(true),
                    Some(false) => {}
                    None => any = None,
                }
            }
            any
        }
        Formula::Not(f) => decide(f).map(|b| !b),
    }
}
