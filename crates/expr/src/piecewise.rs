//! The canonical piecewise constructor.

use crate::expr::Expr;
use crate::formula::Formula;

impl Expr {
    /// The canonical piecewise expression: branches whose condition is `False` are dropped,
    /// branches after one whose condition is `True` are dropped, and a first branch with
    /// condition `True` is its value. No branch at all stays an (undefined) empty piecewise.
    pub fn piecewise(branches: impl IntoIterator<Item = (Expr, Formula)>) -> Expr {
        let mut out = Vec::new();
        for (v, c) in branches {
            match c {
                Formula::False => continue,
                Formula::True => {
                    if out.is_empty() {
                        return v;
                    }
                    out.push((v, Formula::True));
                    break;
                }
                c => out.push((v, c)),
            }
        }
        Expr::Piecewise(out)
    }
}
