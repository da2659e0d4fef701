//! The spec language's text form: `Display` for [`Expr`] and [`Formula`].
//!
//! The output re-parses to the same canonical expression with the spec-language parser
//! (`grammars/`): operators `+ - * / ^`, `sqrt(e)` for `e^(1/2)`, `pi`, rationals as `3/4`,
//! relations `< <= = != >= >`, connectives `and`, `or`, `not`, and
//! `piecewise((value, condition), ...)`. Parentheses are minimal for the precedence
//! `or` < `and` < `not` < relation, and `+ -` < `* /` < unary `-` < `^` (so `-x^2` is
//! `-(x^2)`); an exponent is always an atom or parenthesised (`2^(-1)`, `x^(1/3)`).

use super::half;
use crate::expr::Expr;
use crate::formula::Formula;
use crate::number::Rational;
use num_traits::{One, Signed};
use std::fmt::{self, Display, Formatter, Write};

/// Binding strength of a printed expression: higher binds tighter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    /// `a + b`, `a - b`.
    Sum,
    /// `a * b`, `a / b`, `-a`.
    Product,
    /// `a ^ b`.
    Power,
    /// Numbers, symbols, calls, parenthesised expressions.
    Atom,
}

/// The binding strength of `e` as printed.
fn prec(e: &Expr) -> Prec {
    match e {
        Expr::Num(q) => {
            if q.is_negative() || !q.is_integer() {
                Prec::Product
            } else {
                Prec::Atom
            }
        }
        Expr::Pi | Expr::Sym(_) | Expr::Func(..) | Expr::Piecewise(_) | Expr::Root { .. } => {
            Prec::Atom
        }
        Expr::Add(_) => Prec::Sum,
        Expr::Mul(_) => Prec::Product,
        Expr::Pow(_, e) => match e.as_rational() {
            Some(q) if q.is_negative() => Prec::Product,
            Some(q) if *q == half() => Prec::Atom,
            _ => Prec::Power,
        },
    }
}

/// Write `e`, parenthesised when it binds looser than `min`.
fn write_at(f: &mut Formatter<'_>, e: &Expr, min: Prec) -> fmt::Result {
    if prec(e) < min {
        f.write_char('(')?;
        write_expr(f, e)?;
        f.write_char(')')
    } else {
        write_expr(f, e)
    }
}

/// Whether `e` prints with a leading minus sign that a sum can turn into ` - `.
fn is_negative_term(e: &Expr) -> bool {
    match e {
        Expr::Num(q) => q.is_negative(),
        Expr::Mul(fs) => matches!(fs.first(), Some(Expr::Num(q)) if q.is_negative()),
        _ => false,
    }
}

/// Write a sum: constant last, except that a leading positive term is preferred
/// (`1 - x`, `R^2 - x^2`); negative terms print as ` - t`.
fn write_sum(f: &mut Formatter<'_>, terms: &[Expr]) -> fmt::Result {
    let mut ordered: Vec<&Expr> = terms
        .iter()
        .filter(|t| !matches!(t, Expr::Num(_)))
        .collect();
    ordered.extend(terms.iter().filter(|t| matches!(t, Expr::Num(_))));
    if let Some(i) = ordered.iter().position(|t| !is_negative_term(t)) {
        let first = ordered.remove(i);
        ordered.insert(0, first);
    }
    for (i, t) in ordered.into_iter().enumerate() {
        if i == 0 {
            write_at(f, t, Prec::Product)?;
        } else if is_negative_term(t) {
            f.write_str(" - ")?;
            write_at(f, &-(t.clone()), Prec::Product)?;
        } else {
            f.write_str(" + ")?;
            write_at(f, t, Prec::Product)?;
        }
    }
    Ok(())
}

/// Write the factors of a product joined by `*` (an empty list prints `1`).
fn write_factors(f: &mut Formatter<'_>, factors: &[Expr]) -> fmt::Result {
    if factors.is_empty() {
        return f.write_char('1');
    }
    for (i, g) in factors.iter().enumerate() {
        if i > 0 {
            f.write_char('*')?;
        }
        write_at(f, g, Prec::Power)?;
    }
    Ok(())
}

/// Write the product `coefficient * factors` as `[-]numerator[/denominator]`.
///
/// Factors with a negative rational exponent move to the denominator with the exponent negated.
fn write_product(f: &mut Formatter<'_>, coefficient: &Rational, factors: &[Expr]) -> fmt::Result {
    let mut numer: Vec<Expr> = Vec::new();
    let mut denom: Vec<Expr> = Vec::new();
    let c = coefficient.abs();
    if !c.numer().is_one() {
        numer.push(Expr::Num(Rational::from_integer(c.numer().clone())));
    }
    if !c.denom().is_one() {
        denom.push(Expr::Num(Rational::from_integer(c.denom().clone())));
    }
    for g in factors {
        match g {
            Expr::Pow(b, e) if e.as_rational().is_some_and(|q| q.is_negative()) => {
                let positive = e.as_rational().map(|q| -q).unwrap_or_else(Rational::one);
                denom.push(Expr::pow((**b).clone(), Expr::Num(positive)));
            }
            g => numer.push(g.clone()),
        }
    }
    if coefficient.is_negative() {
        f.write_char('-')?;
    }
    write_factors(f, &numer)?;
    if !denom.is_empty() {
        f.write_char('/')?;
        if denom.len() == 1 {
            write_at(f, &denom[0], Prec::Power)?;
        } else {
            f.write_char('(')?;
            write_factors(f, &denom)?;
            f.write_char(')')?;
        }
    }
    Ok(())
}

/// Write `e` without surrounding parentheses.
fn write_expr(f: &mut Formatter<'_>, e: &Expr) -> fmt::Result {
    match e {
        Expr::Num(q) => {
            if q.is_integer() {
                write!(f, "{}", q.numer())
            } else {
                write_product(f, q, &[])
            }
        }
        Expr::Pi => f.write_str("pi"),
        Expr::Sym(s) => f.write_str(s),
        Expr::Add(ts) => write_sum(f, ts),
        Expr::Mul(fs) => {
            let (c, rest) = match fs.first() {
                Some(Expr::Num(q)) => (q.clone(), &fs[1..]),
                _ => (Rational::one(), &fs[..]),
            };
            write_product(f, &c, rest)
        }
        Expr::Pow(b, x) => match x.as_rational() {
            Some(q) if q.is_negative() => {
                write_product(f, &Rational::one(), std::slice::from_ref(e))
            }
            Some(q) if *q == half() => {
                f.write_str("sqrt(")?;
                write_expr(f, b)?;
                f.write_char(')')
            }
            _ => {
                write_at(f, b, Prec::Atom)?;
                f.write_char('^')?;
                write_at(f, x, Prec::Atom)
            }
        },
        Expr::Func(g, a) => {
            write!(f, "{}(", g.name())?;
            write_expr(f, a)?;
            f.write_char(')')
        }
        Expr::Piecewise(branches) => {
            write_pair_call(f, "piecewise", branches.iter().map(|(v, c)| (v, c)))
        }
        Expr::Root { coeffs, index } => {
            // `root_2(a*t^4 - t)`: the polynomial in a variable no coefficient holds.
            let var = Expr::root_variable(coeffs);
            write!(f, "root_{index}(")?;
            write_expr(f, &Expr::root_polynomial(coeffs, &var))?;
            f.write_char(')')
        }
    }
}

impl Display for Expr {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        write_expr(f, self)
    }
}

/// Binding strength of a printed formula: higher binds tighter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum FPrec {
    /// `a or b`.
    Or,
    /// `a and b`.
    And,
    /// Relations, `not (...)`, `true`, `false`, parenthesised formulas.
    Atom,
}

/// The binding strength of `p` as printed.
fn fprec(p: &Formula) -> FPrec {
    match p {
        Formula::Or(ps) | Formula::And(ps) if ps.len() == 1 => fprec(&ps[0]),
        Formula::Or(ps) if ps.len() > 1 => FPrec::Or,
        Formula::And(ps) if ps.len() > 1 => FPrec::And,
        _ => FPrec::Atom,
    }
}

/// Write `p`, parenthesised when it binds looser than `min`.
fn write_formula_at(f: &mut Formatter<'_>, p: &Formula, min: FPrec) -> fmt::Result {
    if fprec(p) < min {
        write!(f, "({p})")
    } else {
        write!(f, "{p}")
    }
}

/// Write the parts of a connective joined by `op`; an empty list prints `empty`.
fn write_connective(
    f: &mut Formatter<'_>,
    parts: &[Formula],
    op: &str,
    min: FPrec,
    empty: &str,
) -> fmt::Result {
    if parts.is_empty() {
        return f.write_str(empty);
    }
    for (i, p) in parts.iter().enumerate() {
        if i > 0 {
            write!(f, " {op} ")?;
        }
        write_formula_at(f, p, min)?;
    }
    Ok(())
}

impl Display for Formula {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match self {
            Formula::True => f.write_str("true"),
            Formula::False => f.write_str("false"),
            Formula::Rel(a, r, b) => write!(f, "{a} {} {b}", r.symbol()),
            // A one-part connective prints as its part, parenthesised by the caller if needed.
            Formula::And(ps) => write_connective(f, ps, "and", FPrec::Atom, "true"),
            Formula::Or(ps) => write_connective(f, ps, "or", FPrec::And, "false"),
            Formula::Not(p) => write!(f, "not ({p})"),
        }
    }
}

/// `name((a1, b1), (a2, b2), ...)`: a call of the spec language whose arguments are pairs
/// (`piecewise` branches, `polygon` vertices).
pub fn write_pair_call<A: fmt::Display, B: fmt::Display>(
    f: &mut fmt::Formatter<'_>,
    name: &str,
    pairs: impl IntoIterator<Item = (A, B)>,
) -> fmt::Result {
    write!(f, "{name}(")?;
    for (i, (a, b)) in pairs.into_iter().enumerate() {
        if i > 0 {
            f.write_str(", ")?;
        }
        write!(f, "({a}, {b})")?;
    }
    f.write_char(')')
}

#[cfg(test)]
mod tests {
    use crate::expr::Expr;

    #[test]
    fn zero_prints_as_zero() {
        assert_eq!(Expr::zero().to_string(), "0");
        assert!(Expr::zero().is_zero());
    }
}
