//! Printers of expressions and formulas, one module per output language.

pub mod latex;
pub mod mathematica;
pub mod sympy;
pub mod text;

use crate::expr::Expr;
use crate::number::Rational;
use num_traits::{One, Signed};

/// The rational 1/2 (the exponent of `sqrt`).
fn half() -> Rational {
    Rational::new(1.into(), 2.into())
}

/// Whether `b` is a positive number or pi (whose real and principal roots agree).
fn positive_constant(b: &Expr) -> bool {
    matches!(b, Expr::Num(n) if n.is_positive()) || *b == Expr::Pi
}

/// `(negative?, magnitude)` of a term: `-3*x` is `(true, 3*x)`.
fn split_sign(e: &Expr) -> (bool, Expr) {
    match e {
        Expr::Num(q) if q.is_negative() => (true, Expr::Num(-q)),
        Expr::Mul(fs) => match fs.first() {
            Some(Expr::Num(q)) if q.is_negative() => {
                let m = -q;
                let mut rest: Vec<Expr> = fs[1..].to_vec();
                if !m.is_one() {
                    rest.insert(0, Expr::Num(m));
                }
                let mag = if rest.len() == 1 {
                    rest.pop().unwrap_or_else(Expr::one)
                } else {
                    Expr::Mul(rest)
                };
                (true, mag)
            }
            _ => (false, e.clone()),
        },
        _ => (false, e.clone()),
    }
}
