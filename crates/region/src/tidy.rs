//! Readable relations: `4*yo >= -4` becomes `yo >= -1`, `xo - 2 <= 0` becomes `xo <= 2`.

use crate::region::{XO, YO};
use corners_expr::{Expr, Formula, Rel};
use num_traits::{Signed, Zero};

/// `lhs REL rhs` with the obstacle coordinates alone on the left when that is exact:
/// the relation is solved for `yo` (else `xo`) when its coefficient is a nonzero number.
pub fn relation(lhs: Expr, rel: Rel, rhs: Expr) -> Formula {
    let d = (lhs.clone() - rhs.clone()).expand();
    let terms = match &d {
        Expr::Add(ts) => ts.clone(),
        t => vec![t.clone()],
    };
    for var in [YO, XO] {
        let mut coefficient = None;
        let mut rest = Vec::new();
        for t in &terms {
            let (c, core) = t.clone().split_coefficient();
            if core == Expr::sym(var) && coefficient.is_none() {
                coefficient = Some(c);
            } else {
                rest.push(t.clone());
            }
        }
        let Some(c) = coefficient.filter(|c| !c.is_zero()) else {
            continue;
        };
        if rest.iter().any(|t| t.contains_symbol(var)) {
            continue;
        }
        // c*var + rest REL 0  <=>  var REL' -rest/c  (REL flipped when c < 0).
        let value = (-Expr::add_all(rest) / Expr::num(c.clone())).simplify();
        let rel = if c.is_negative() { rel.flip() } else { rel };
        return Formula::rel(Expr::sym(var), rel, value);
    }
    Formula::rel(lhs, rel, rhs)
}
