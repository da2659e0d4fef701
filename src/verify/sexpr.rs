//! A small S-expression reader for solver models, exact where the solver is.
//!
//! Values come as decimals (`1.5`), fractions (`(/ 1.0 4.0)`, `(/ 1 3)`), negations, z3's
//! algebraic numbers `(root-obj POLY K)` (the `K`-th real root of `POLY` in `x`) and cvc5's
//! `(_ real_algebraic_number <POLY, (LO, HI)>)` (the root of `POLY` in the interval).

use crate::expr::{Expr, Rational};
use num_traits::{One, Zero};

/// An s-expression.
#[derive(Debug)]
pub(super) enum Sx {
    Atom(String),
    List(Vec<Sx>),
}

/// One value of a model: its `f64` approximation and, where the solver printed it exactly, the
/// constant expression it is (a rational, or a real algebraic root).
#[derive(Clone, Debug, PartialEq)]
pub struct ModelValue {
    /// Nearest `f64` (NaN when unreadable).
    pub approx: f64,
    /// The exact value, when the output determines it.
    pub exact: Option<Expr>,
}

pub(super) fn sx_parse(tokens: &mut std::iter::Peekable<std::vec::IntoIter<String>>) -> Option<Sx> {
    let tok = tokens.next()?;
    if tok == "(" {
        let mut items = Vec::new();
        while tokens.peek().is_some_and(|t| t != ")") {
            items.push(sx_parse(tokens)?);
        }
        tokens.next();
        Some(Sx::List(items))
    } else {
        Some(Sx::Atom(tok))
    }
}

/// A decimal or integer literal, exactly (`1.5`, `-2`, `3/4`); `None` for `1.41?`.
fn exact_atom(a: &str) -> Option<Rational> {
    if a.ends_with('?') {
        return None;
    }
    if let Some((n, d)) = a.split_once('/') {
        let (n, d) = (exact_atom(n)?, exact_atom(d)?);
        return (!d.is_zero()).then(|| n / d);
    }
    let (neg, body) = match a.strip_prefix('-') {
        Some(b) => (true, b),
        None => (false, a),
    };
    let (int, frac) = body.split_once('.').unwrap_or((body, ""));
    if int.is_empty() && frac.is_empty()
        || !int.chars().chain(frac.chars()).all(|c| c.is_ascii_digit())
    {
        return None;
    }
    let digits: num_bigint::BigInt = format!("{int}{frac}").parse().ok()?;
    let scale = num_bigint::BigInt::from(10u32).pow(frac.len() as u32);
    let q = Rational::new(digits, scale);
    Some(if neg { -q } else { q })
}

/// The exact rational value of a term, if it is one.
/// `dx`: whether decimals are exact (yices rounds irrational values to decimals).
fn sx_rational(s: &Sx, dx: bool) -> Option<Rational> {
    match s {
        Sx::Atom(a) if a.contains('.') && !dx => None,
        Sx::Atom(a) => exact_atom(a),
        Sx::List(items) => match items.as_slice() {
            [Sx::Atom(op), x] if op == "-" => Some(-sx_rational(x, dx)?),
            [Sx::Atom(op), x, y] if op == "/" => {
                let d = sx_rational(y, dx)?;
                (!d.is_zero()).then(|| sx_rational(x, dx).map(|n| n / d))?
            }
            [Sx::Atom(op), x, y] if op == "-" => Some(sx_rational(x, dx)? - sx_rational(y, dx)?),
            _ => None,
        },
    }
}

/// A polynomial in `x` (coefficients lowest degree first) from z3's s-expression form.
fn sx_poly(s: &Sx, dx: bool) -> Option<Vec<Rational>> {
    fn add(a: Vec<Rational>, b: Vec<Rational>) -> Vec<Rational> {
        let n = a.len().max(b.len());
        (0..n)
            .map(|i| {
                a.get(i).cloned().unwrap_or_else(Rational::zero)
                    + b.get(i).cloned().unwrap_or_else(Rational::zero)
            })
            .collect()
    }
    fn mul(a: &[Rational], b: &[Rational]) -> Vec<Rational> {
        let mut out = vec![Rational::zero(); a.len() + b.len() - 1];
        for (i, x) in a.iter().enumerate() {
            for (j, y) in b.iter().enumerate() {
                out[i + j] += x * y;
            }
        }
        out
    }
    if let Some(q) = sx_rational(s, dx) {
        return Some(vec![q]);
    }
    match s {
        Sx::Atom(a) if a == "x" => Some(vec![Rational::zero(), Rational::one()]),
        Sx::Atom(_) => None,
        Sx::List(items) => match items.as_slice() {
            [Sx::Atom(op), rest @ ..] if op == "+" => rest
                .iter()
                .try_fold(Vec::new(), |acc, t| Some(add(acc, sx_poly(t, dx)?))),
            [Sx::Atom(op), x] if op == "-" => {
                Some(sx_poly(x, dx)?.into_iter().map(|c| -c).collect())
            }
            [Sx::Atom(op), x, y] if op == "-" => {
                let y = sx_poly(y, dx)?.into_iter().map(|c| -c).collect();
                Some(add(sx_poly(x, dx)?, y))
            }
            [Sx::Atom(op), rest @ ..] if op == "*" => {
                rest.iter().try_fold(vec![Rational::one()], |acc, t| {
                    Some(mul(&acc, &sx_poly(t, dx)?))
                })
            }
            [Sx::Atom(op), b, Sx::Atom(n)] if op == "^" => {
                let n: u32 = exact_atom(n)?.to_integer().try_into().ok()?;
                let b = sx_poly(b, dx)?;
                Some((0..n).fold(vec![Rational::one()], |acc, _| mul(&acc, &b)))
            }
            _ => None,
        },
    }
}

fn constant(coeffs: Vec<Rational>) -> Vec<Expr> {
    coeffs.into_iter().map(Expr::num).collect()
}

/// The value of a model term.
fn sx_value(s: &Sx, dx: bool) -> ModelValue {
    if let Some(q) = sx_rational(s, dx) {
        let approx = Expr::num(q.clone()).eval(&[]).unwrap_or(f64::NAN);
        return ModelValue {
            approx,
            exact: Some(Expr::num(q)),
        };
    }
    let exact = match s {
        // z3: (root-obj POLY K), the K-th real root.
        Sx::List(items) => match items.as_slice() {
            [Sx::Atom(op), p, Sx::Atom(k)] if op == "root-obj" => {
                let k: u32 = k.parse().unwrap_or(0);
                sx_poly(p, dx)
                    .filter(|_| k >= 1)
                    .map(|c| Expr::root(constant(c), k))
            }
            [Sx::Atom(op), Sx::Atom(lo), Sx::Atom(hi), Sx::Atom(p)] if op == "cvc5-algebraic" => {
                cvc5_root(p, lo, hi)
            }
            _ => None,
        },
        Sx::Atom(_) => None,
    };
    let approx = match (&exact, s) {
        (Some(e), _) => e.eval(&[]).unwrap_or(f64::NAN),
        // An inexact decimal (`1.73205?`, yices's rounded algebraic numbers).
        (None, Sx::Atom(a)) => a.trim_end_matches('?').parse().unwrap_or(f64::NAN),
        _ => f64::NAN,
    };
    ModelValue { approx, exact }
}

/// cvc5's `<POLY, (LO, HI)>`: the root of `POLY` (`1*x^2 + (-2)`) in `(LO, HI)`, as a
/// [`Expr::Root`] (its index: the odd-multiplicity roots below `LO`, plus one).
fn cvc5_root(poly: &str, lo: &str, hi: &str) -> Option<Expr> {
    let mut coeffs: Vec<Rational> = Vec::new();
    for term in poly.split(" + ") {
        let term = term.trim().trim_start_matches('[').trim_end_matches(']');
        let (c, k) = match term.split_once("*x") {
            Some((c, pow)) => (
                exact_atom(c.trim_matches(|ch| ch == '[' || ch == ']'))?,
                match pow.strip_prefix('^') {
                    Some(k) => k.parse::<usize>().ok()?,
                    None => 1,
                },
            ),
            None if term == "x" => (Rational::one(), 1),
            None => (exact_atom(term)?, 0),
        };
        if coeffs.len() <= k {
            coeffs.resize(k + 1, Rational::zero());
        }
        coeffs[k] += c;
    }
    let (lo, hi) = (exact_atom(lo)?, exact_atom(hi)?);
    use crate::expr::isolate::{eval, root_expr, roots_in, RootInterval};
    // Checked, not trusted: exactly one root in (lo, hi), and hi is none.
    if roots_in(&coeffs, Some(&lo), &hi) != 1 || eval(&coeffs, &hi).is_zero() {
        return None;
    }
    root_expr(
        &coeffs,
        &RootInterval {
            lo,
            hi,
            exact: None,
        },
    )
}

/// Rewrites cvc5's `(_ real_algebraic_number <1*x^2 + (-2), (5/4, 3/2)>)` as the
/// s-expression `(cvc5-algebraic 5/4 3/2 "1*x^2 + (-2)")` with the polynomial as one atom.
fn cvc5_algebraic(text: &str) -> String {
    let mut out = String::new();
    let mut rest = text;
    while let Some(start) = rest.find("(_ real_algebraic_number <") {
        out.push_str(&rest[..start]);
        let after = &rest[start + "(_ real_algebraic_number <".len()..];
        let Some(end) = after.find(">)") else {
            break;
        };
        let inner = &after[..end];
        let (poly, interval) = inner.rsplit_once(", (").unwrap_or((inner, ""));
        let interval = interval.trim_end_matches(')');
        let (lo, hi) = interval.split_once(',').unwrap_or(("?", "?"));
        out.push_str(&format!(
            "(cvc5-algebraic {} {} {})",
            lo.trim(),
            hi.trim(),
            poly.replace(' ', "\u{1}")
                .replace('(', "[")
                .replace(')', "]")
        ));
        rest = &after[end + 2..];
    }
    out.push_str(rest);
    out
}

/// The value of `name` in a `get-value` answer `((xo 1.5) (yo (- 2.0)))`; decimals count as
/// exact only when `decimals_exact`.
pub(super) fn value_of(text: &str, name: &str, decimals_exact: bool) -> Option<ModelValue> {
    let text = cvc5_algebraic(text);
    let spaced = text.replace('(', " ( ").replace(')', " ) ");
    let tokens: Vec<String> = spaced
        .split_whitespace()
        .map(|t| t.replace('\u{1}', " "))
        .collect();
    let mut it = tokens.into_iter().peekable();
    let mut all = Vec::new();
    while it.peek().is_some() {
        all.push(sx_parse(&mut it)?);
    }
    fn find(s: &Sx, name: &str, dx: bool) -> Option<ModelValue> {
        match s {
            Sx::List(items) => match items.as_slice() {
                [Sx::Atom(n), v] if n == name => Some(sx_value(v, dx)),
                _ => items.iter().find_map(|i| find(i, name, dx)),
            },
            Sx::Atom(_) => None,
        }
    }
    all.iter().find_map(|s| find(s, name, decimals_exact))
}
