//! Printers of expressions and formulas, one module per output language.

pub mod latex;
pub mod mathematica;
pub mod sympy;
pub mod text;

use crate::expr::Expr;
use crate::formula::{Formula, Rel};
use crate::number::Rational;
use num_traits::{One, Signed};

/// What `write` appends to an empty string.
fn render(write: impl FnOnce(&mut String)) -> String {
    let mut out = String::new();
    write(&mut out);
    out
}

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

/// The factors of a product with nonnegative coefficient, as numerator and denominator: a
/// factor `b^(-q)` (negative rational exponent) goes to the denominator as `b^q` (`b` when
/// `q = 1`); every other factor, numbers included, stays in the numerator, in order.
fn fraction(e: &Expr) -> (Vec<Expr>, Vec<Expr>) {
    let factors: &[Expr] = match e {
        Expr::Mul(fs) => fs,
        e => std::slice::from_ref(e),
    };
    let mut num = Vec::new();
    let mut den = Vec::new();
    for f in factors {
        match f {
            Expr::Pow(b, x) if x.as_rational().is_some_and(|q| q.is_negative()) => {
                let q = -x.as_rational().cloned().unwrap_or_else(Rational::one);
                den.push(if q.is_one() {
                    (**b).clone()
                } else {
                    Expr::Pow(b.clone(), Box::new(Expr::Num(q)))
                });
            }
            f => num.push(f.clone()),
        }
    }
    (num, den)
}

/// Write the terms of a sum with their signs as operators (`-a + b - c`); `term` writes a
/// term's magnitude.
fn write_terms(out: &mut String, terms: &[Expr], mut term: impl FnMut(&mut String, &Expr)) {
    for (i, t) in terms.iter().enumerate() {
        let (neg, mag) = split_sign(t);
        out.push_str(match (i, neg) {
            (0, true) => "-",
            (0, false) => "",
            (_, true) => " - ",
            (_, false) => " + ",
        });
        term(out, &mag);
    }
}

/// Write a product's sign, then its magnitude with `magnitude`.
fn write_signed(out: &mut String, e: &Expr, magnitude: impl FnOnce(&mut String, &Expr)) {
    let (neg, mag) = split_sign(e);
    if neg {
        out.push('-');
    }
    magnitude(out, &mag);
}

/// Write `items` separated by `sep`, each with `item`.
fn write_joined(
    out: &mut String,
    items: &[Expr],
    sep: &str,
    mut item: impl FnMut(&mut String, &Expr),
) {
    for (i, e) in items.iter().enumerate() {
        if i > 0 {
            out.push_str(sep);
        }
        item(out, e);
    }
}

/// Write a product `num/den` in a linear syntax: `1` for an empty numerator, factors joined by
/// `*`, and `/d` or `/(d1*d2)` for a nonempty denominator; `factor` writes one factor.
fn write_quotient(
    out: &mut String,
    num: &[Expr],
    den: &[Expr],
    mut factor: impl FnMut(&mut String, &Expr),
) {
    if num.is_empty() {
        out.push('1');
    }
    write_joined(out, num, "*", &mut factor);
    if !den.is_empty() {
        out.push('/');
        if den.len() > 1 {
            out.push('(');
        }
        write_joined(out, den, "*", &mut factor);
        if den.len() > 1 {
            out.push(')');
        }
    }
}

/// How a power `b^x` is written where roots are real: `b^(1/2)` as a square root, `b^(p/q)`
/// with odd `q` and a base not known positive as a real odd root (`sign(b)*|b|^(p/q)` for odd
/// `p`, `|b|^(p/q)` for even `p`, as [`crate::eval`] evaluates it), anything else as a power.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum PowerForm<'a> {
    /// `sqrt(b)`.
    Sqrt,
    /// A real odd root with exponent `q`; `signed` for an odd numerator.
    OddRoot {
        /// The exponent.
        q: &'a Rational,
        /// Whether `sign(b)` multiplies the root (odd numerator).
        signed: bool,
    },
    /// `b^x`.
    Power,
}

impl PowerForm<'_> {
    /// The form of `b^x`.
    fn of<'a>(b: &Expr, x: &'a Expr) -> PowerForm<'a> {
        match x.as_rational() {
            Some(q) if *q == half() => PowerForm::Sqrt,
            Some(q) if !q.is_integer() && q.denom().bit(0) && !positive_constant(b) => {
                PowerForm::OddRoot {
                    q,
                    signed: q.numer().bit(0),
                }
            }
            _ => PowerForm::Power,
        }
    }
}

/// Binding strength of a formula in the infix syntaxes (LaTeX, Mathematica): higher binds
/// tighter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum FPrec {
    Or,
    And,
    Not,
}

/// How an infix syntax (LaTeX, Mathematica) spells truth values, connectives and parentheses.
struct FormulaSyntax {
    /// `true` and `false`.
    truth: (&'static str, &'static str),
    /// The separators of `and` and `or` parts.
    and: &'static str,
    /// See `and`.
    or: &'static str,
    /// Negation, before the parenthesised formula.
    not: &'static str,
    /// Opening and closing parentheses.
    paren: (&'static str, &'static str),
    /// A relation's operator.
    rel_op: fn(Rel) -> &'static str,
}

/// `f` in `syntax`, parenthesised when it binds looser than `min`; `side` prints a relation's
/// operands. Nested connectives are parenthesised for the reader.
fn write_infix_formula(
    out: &mut String,
    f: &Formula,
    min: FPrec,
    syntax: &FormulaSyntax,
    side: fn(&mut String, &Expr),
) {
    let (open, close) = syntax.paren;
    match f {
        Formula::True => out.push_str(syntax.truth.0),
        Formula::False => out.push_str(syntax.truth.1),
        Formula::Rel(a, r, b) => {
            side(out, a);
            out.push(' ');
            out.push_str((syntax.rel_op)(*r));
            out.push(' ');
            side(out, b);
        }
        Formula::And(ps) | Formula::Or(ps) => {
            let (own, sep) = if matches!(f, Formula::And(_)) {
                (FPrec::And, syntax.and)
            } else {
                (FPrec::Or, syntax.or)
            };
            let wrap = own < min;
            if wrap {
                out.push_str(open);
            }
            for (i, p) in ps.iter().enumerate() {
                if i > 0 {
                    out.push_str(sep);
                }
                write_infix_formula(out, p, FPrec::Not, syntax, side);
            }
            if wrap {
                out.push_str(close);
            }
        }
        Formula::Not(p) => {
            out.push_str(syntax.not);
            out.push_str(open);
            write_infix_formula(out, p, FPrec::Or, syntax, side);
            out.push_str(close);
        }
    }
}

/// How a linear syntax (SymPy, Mathematica) spells a power `b^x`.
struct PowerSyntax {
    /// The brackets around a function's argument.
    call: (char, char),
    /// The names of the square root, sign and absolute value functions.
    sqrt: &'static str,
    /// See `sqrt`.
    sign: &'static str,
    /// See `sqrt`.
    abs: &'static str,
    /// The power operator.
    pow: &'static str,
    /// A rational exponent as it follows `pow`.
    exponent: fn(&Rational) -> String,
}

/// `b^x` in `syntax`, as [`PowerForm::of`] reads it; `write_expr` prints the operands.
fn write_power(
    out: &mut String,
    b: &Expr,
    x: &Expr,
    syntax: &PowerSyntax,
    write_expr: fn(&mut String, &Expr, Prec),
) {
    let call = |out: &mut String, name: &str, e: &Expr| {
        out.push_str(name);
        out.push(syntax.call.0);
        write_expr(out, e, Prec::Lowest);
        out.push(syntax.call.1);
    };
    match PowerForm::of(b, x) {
        PowerForm::Sqrt => call(out, syntax.sqrt, b),
        PowerForm::OddRoot { q, signed } => {
            // Real odd root, as crate::eval.
            if signed {
                call(out, syntax.sign, b);
                out.push('*');
            }
            call(out, syntax.abs, b);
            out.push_str(syntax.pow);
            out.push_str(&(syntax.exponent)(q));
        }
        PowerForm::Power => {
            write_expr(out, b, Prec::Atom);
            out.push_str(syntax.pow);
            match x.as_rational() {
                Some(q) => out.push_str(&(syntax.exponent)(q)),
                None => write_expr(out, x, Prec::Atom),
            }
        }
    }
}

/// Binding strength in the linear syntaxes (SymPy, Mathematica): higher binds tighter.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    /// Top level, function arguments.
    Lowest,
    /// `a + b`.
    Sum,
    /// `a*b`, `a/b`.
    Product,
    /// `-a`.
    Neg,
    /// `a^b`.
    Power,
    /// Numbers, symbols, calls.
    Atom,
}

impl Prec {
    /// The binding strength of `e` as printed; a fraction `p/q` is an atom where the syntax
    /// writes it as one (`Rational(p, q)`), else a product.
    fn of(e: &Expr, rational_is_atom: bool) -> Prec {
        match e {
            Expr::Num(q) if q.is_negative() => Prec::Neg,
            Expr::Num(q) if !q.is_integer() && !rational_is_atom => Prec::Product,
            Expr::Num(_)
            | Expr::Pi
            | Expr::Sym(_)
            | Expr::Func(..)
            | Expr::Piecewise(_)
            | Expr::Root { .. } => Prec::Atom,
            Expr::Add(_) => Prec::Sum,
            Expr::Mul(fs) => match fs.first() {
                Some(Expr::Num(q)) if q.is_negative() => Prec::Neg,
                _ => Prec::Product,
            },
            Expr::Pow(b, x) => match PowerForm::of(b, x) {
                PowerForm::Sqrt => Prec::Atom,
                PowerForm::OddRoot { .. } => Prec::Product,
                PowerForm::Power => Prec::Power,
            },
        }
    }
}
