//! Expansion, polynomial coefficients and numerator/denominator splitting.

use crate::expr::Expr;
use crate::number::Rational;
use num_traits::{Signed, ToPrimitive};

/// The largest integer power of a sum that [`Expr::expand`] multiplies out.
pub const MAX_EXPAND_POWER: i64 = 64;

impl Expr {
    /// Products of sums and positive integer powers of sums (up to [`MAX_EXPAND_POWER`])
    /// multiplied out, recursively (also inside function arguments and piecewise branches).
    pub fn expand(&self) -> Expr {
        match self {
            Expr::Num(_) | Expr::Pi | Expr::Sym(_) => self.clone(),
            Expr::Add(ts) => Expr::add_all(ts.iter().map(Expr::expand)),
            Expr::Mul(fs) => fs.iter().map(Expr::expand).fold(Expr::one(), multiply_out),
            Expr::Pow(b, e) => {
                let b = b.expand();
                let e = e.expand();
                match (
                    &b,
                    e.as_rational().and_then(|q| {
                        if q.is_integer() {
                            q.to_integer().to_i64()
                        } else {
                            None
                        }
                    }),
                ) {
                    (Expr::Add(_), Some(n)) if (2..=MAX_EXPAND_POWER).contains(&n) => {
                        (0..n).fold(Expr::one(), |acc, _| multiply_out(acc, b.clone()))
                    }
                    _ => Expr::pow(b, e),
                }
            }
            Expr::Func(f, a) => Expr::func(*f, a.expand()),
            Expr::Piecewise(bs) => Expr::piecewise(bs.iter().map(|(v, c)| (v.expand(), c.clone()))),
            Expr::Root { coeffs, index } => {
                Expr::root(coeffs.iter().map(Expr::expand).collect(), *index)
            }
        }
    }

    /// The coefficients of `self` as a polynomial in `var`, lowest degree first (they may
    /// contain other symbols); trailing zero coefficients are dropped, the zero polynomial is
    /// `[0]`. `None` when `self` (expanded) is not a polynomial in `var`.
    pub fn as_polynomial(&self, var: &str) -> Option<Vec<Expr>> {
        let e = self.expand();
        let terms = match e {
            Expr::Add(ts) => ts,
            t => vec![t],
        };
        let mut coeffs: Vec<Vec<Expr>> = Vec::new();
        for t in terms {
            let (k, c) = monomial(&t, var)?;
            if coeffs.len() <= k {
                coeffs.resize(k + 1, Vec::new());
            }
            coeffs[k].push(c);
        }
        let mut out: Vec<Expr> = coeffs.into_iter().map(Expr::add_all).collect();
        while out.len() > 1 && out.last().is_some_and(Expr::is_zero) {
            out.pop();
        }
        if out.is_empty() {
            out.push(Expr::zero());
        }
        Some(out)
    }

    /// The degree in `var` (0 for the zero polynomial); `None` when not a polynomial in `var`.
    pub fn degree_in(&self, var: &str) -> Option<usize> {
        self.as_polynomial(var).map(|c| c.len() - 1)
    }

    /// `(numerator, denominator)` with `self = numerator / denominator`: factors with a
    /// negative rational exponent and the denominator of the numeric coefficient go below,
    /// and sums are brought to a common denominator (the product of the terms' distinct
    /// denominators). Nothing is expanded, and common factors are not searched for.
    pub fn as_numer_denom(&self) -> (Expr, Expr) {
        match self {
            Expr::Num(q) => (
                Expr::Num(Rational::from_integer(q.numer().clone())),
                Expr::Num(Rational::from_integer(q.denom().clone())),
            ),
            Expr::Pow(b, e) => match e.as_rational() {
                Some(q) if q.is_negative() => {
                    (Expr::one(), Expr::pow((**b).clone(), Expr::Num(-q)))
                }
                _ => (self.clone(), Expr::one()),
            },
            Expr::Mul(fs) => {
                let (ns, ds): (Vec<Expr>, Vec<Expr>) = fs.iter().map(Expr::as_numer_denom).unzip();
                (Expr::mul_all(ns), Expr::mul_all(ds))
            }
            Expr::Add(ts) => {
                let parts: Vec<(Expr, Expr)> = ts.iter().map(Expr::as_numer_denom).collect();
                let mut denoms: Vec<Expr> = Vec::new();
                for (_, d) in &parts {
                    if !d.is_one() && !denoms.contains(d) {
                        denoms.push(d.clone());
                    }
                }
                let common = Expr::mul_all(denoms);
                let numer = Expr::add_all(parts.into_iter().map(|(n, d)| n * (common.clone() / d)));
                (numer, common)
            }
            _ => (self.clone(), Expr::one()),
        }
    }
}

/// `a * b` with sums on either side multiplied out termwise.
fn multiply_out(a: Expr, b: Expr) -> Expr {
    let terms = |e: Expr| match e {
        Expr::Add(ts) => ts,
        e => vec![e],
    };
    let (ta, tb) = (terms(a), terms(b));
    Expr::add_all(
        ta.iter()
            .flat_map(|x| tb.iter().map(move |y| x.clone() * y.clone())),
    )
}

/// A term `c * var^k` with `c` free of `var` as `(k, c)`; `None` if the term is not of that form.
fn monomial(t: &Expr, var: &str) -> Option<(usize, Expr)> {
    if !t.contains_symbol(var) {
        return Some((0, t.clone()));
    }
    let power = |f: &Expr| -> Option<usize> {
        match f {
            Expr::Sym(s) if s == var => Some(1),
            Expr::Pow(b, e) if matches!(&**b, Expr::Sym(s) if s == var) => {
                let q = e.as_rational()?;
                if q.is_integer() && !q.is_negative() {
                    q.to_integer().to_usize()
                } else {
                    None
                }
            }
            _ => None,
        }
    };
    match t {
        Expr::Mul(fs) => {
            let mut k = 0;
            let mut rest = Vec::new();
            for f in fs {
                if f.contains_symbol(var) {
                    k += power(f)?;
                } else {
                    rest.push(f.clone());
                }
            }
            Some((k, Expr::mul_all(rest)))
        }
        t => Some((power(t)?, Expr::one())),
    }
}
