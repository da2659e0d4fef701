//! Facts as relations `d REL 0`, and the bounds they give each symbol.

use crate::expr::Expr;
use crate::formula::{Formula, Rel};
use num_traits::Signed;

/// A fact as `d REL 0` with `REL` one of `>`, `>=`, `=`, `!=`.
pub(crate) fn fact_difference(f: &Formula) -> Option<(Expr, Rel)> {
    match f {
        Formula::Rel(a, r, b) => {
            let d = difference(a, b);
            Some(match r {
                Rel::Gt | Rel::Ge | Rel::Eq | Rel::Ne => (d, *r),
                Rel::Lt => (-d, Rel::Gt),
                Rel::Le => (-d, Rel::Ge),
            })
        }
        _ => None,
    }
}

/// `a - b` (without rebuilding `a` when `b` is 0).
pub(crate) fn difference(a: &Expr, b: &Expr) -> Expr {
    if b.is_zero() {
        a.clone()
    } else if a.is_zero() {
        -b.clone()
    } else {
        a.clone() - b.clone()
    }
}

/// The facts as relations, conjunctions flattened (other formulas are ignored).
pub(crate) fn relations(facts: &[Formula]) -> Vec<(Expr, Rel)> {
    fn walk(f: &Formula, out: &mut Vec<(Expr, Rel)>) {
        match f {
            Formula::And(ps) => ps.iter().for_each(|p| walk(p, out)),
            Formula::Not(p) => {
                if let Formula::Rel(a, r, b) = &**p {
                    walk(&Formula::Rel(a.clone(), r.negate(), b.clone()), out);
                }
            }
            f => out.extend(fact_difference(f)),
        }
    }
    let mut out = Vec::new();
    facts.iter().for_each(|f| walk(f, &mut out));
    out
}

/// A bound on a symbol: `s > value` (strict) or `s >= value`, or the upper analogues.
#[derive(Debug)]
pub(crate) struct Bound {
    /// The bounding expression (free of the symbol).
    pub(crate) value: Expr,
    /// Whether the bound excludes `value` itself.
    pub(crate) strict: bool,
}

/// Lower and upper bounds of the symbol `s` from relations linear in `s`.
pub(crate) fn bounds(s: &str, rels: &[(Expr, Rel)]) -> (Vec<Bound>, Vec<Bound>) {
    let mut lower = Vec::new();
    let mut upper = Vec::new();
    for (d, r) in rels {
        if !matches!(r, Rel::Gt | Rel::Ge | Rel::Eq) || !d.contains_symbol(s) {
            continue;
        }
        // d = c*s + rest, rest free of s, c a nonzero rational.
        let terms = match d {
            Expr::Add(ts) => ts.as_slice(),
            t => std::slice::from_ref(t),
        };
        let mut coefficient = None;
        let mut rest = Vec::new();
        let mut linear = true;
        for t in terms {
            let (c, u) = t.clone().split_coefficient();
            if matches!(&u, Expr::Sym(n) if n == s) && coefficient.is_none() {
                coefficient = Some(c);
            } else if t.contains_symbol(s) {
                linear = false;
                break;
            } else {
                rest.push(t.clone());
            }
        }
        let Some(c) = coefficient.filter(|_| linear) else {
            continue;
        };
        // c*s + rest REL 0  <=>  s REL' -rest/c.
        let value = -Expr::add_all(rest) / Expr::Num(c.clone());
        let positive = c.is_positive();
        match r {
            Rel::Gt | Rel::Ge => {
                let b = Bound {
                    value,
                    strict: *r == Rel::Gt,
                };
                if positive {
                    lower.push(b)
                } else {
                    upper.push(b)
                }
            }
            _ => {
                lower.push(Bound {
                    value: value.clone(),
                    strict: false,
                });
                upper.push(Bound {
                    value,
                    strict: false,
                });
            }
        }
    }
    (lower, upper)
}
