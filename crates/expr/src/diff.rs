//! Symbolic differentiation.

use crate::expr::{Expr, Func};

impl Expr {
    /// The derivative with respect to the symbol `var`.
    ///
    /// Where the expression is not differentiable the result is the derivative where it is:
    /// `abs(u)' = u' * u/abs(u)` (undefined at `u = 0`); piecewise expressions differentiate
    /// branchwise under the same conditions (the one-sided derivatives at branch boundaries
    /// are not checked to agree). A power with a symbolic exponent differentiates as
    /// `exp(e*log(b))`. The chain rule's formula may be undefined at points where the
    /// expression is smooth (`u^(1/3)` where `u` vanishes identically), never wrong where it
    /// is defined. A root ([`Expr::Root`]) differentiates implicitly, where it is simple.
    pub fn diff(&self, var: &str) -> Expr {
        if !self.contains_symbol(var) {
            return Expr::zero();
        }
        match self {
            Expr::Num(_) | Expr::Pi => Expr::zero(),
            Expr::Sym(s) => {
                if s == var {
                    Expr::one()
                } else {
                    Expr::zero()
                }
            }
            Expr::Add(ts) => Expr::add_all(ts.iter().map(|t| t.diff(var))),
            Expr::Mul(fs) => Expr::add_all((0..fs.len()).map(|i| {
                Expr::mul_all(fs.iter().enumerate().map(|(j, f)| {
                    if i == j {
                        f.diff(var)
                    } else {
                        f.clone()
                    }
                }))
            })),
            Expr::Pow(b, e) => {
                let (b, e) = (&**b, &**e);
                if !e.contains_symbol(var) {
                    // (b^e)' = e b^(e-1) b'
                    Expr::mul_all([
                        e.clone(),
                        Expr::pow(b.clone(), e.clone() - Expr::one()),
                        b.diff(var),
                    ])
                } else {
                    // (b^e)' = b^e (e' log b + e b'/b)
                    let log_b = b.clone().apply(Func::Log);
                    let inner = e.diff(var) * log_b + e.clone() * b.diff(var) / b.clone();
                    self.clone() * inner
                }
            }
            Expr::Func(f, u) => {
                let du = u.diff(var);
                let u = (**u).clone();
                let outer = match f {
                    Func::Abs => u.clone() / u.apply(Func::Abs),
                    Func::Sin => u.apply(Func::Cos),
                    Func::Cos => -u.apply(Func::Sin),
                    Func::Tan => u.apply(Func::Cos).powi(-2),
                    Func::Asin => (Expr::one() - u.powi(2)).sqrt().powi(-1),
                    Func::Acos => -(Expr::one() - u.powi(2)).sqrt().powi(-1),
                    Func::Atan => (Expr::one() + u.powi(2)).powi(-1),
                    Func::Exp => u.apply(Func::Exp),
                    Func::Log => u.powi(-1),
                };
                outer * du
            }
            Expr::Piecewise(bs) => {
                Expr::piecewise(bs.iter().map(|(v, c)| (v.diff(var), c.clone())))
            }
            Expr::Root { coeffs, .. } => self.root_diff(coeffs, var),
        }
    }
}
