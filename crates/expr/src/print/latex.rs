//! LaTeX of formulas: readable mathematics that KaTeX renders (with `throwOnError: true`) and
//! that compiles with plain `amsmath`.
//!
//! [`formula`] and [`expr`] give a display-math body: `\land`, `\lor`, `\lnot`; relations
//! `<`, `\le`, `=`, `\ne`, `\ge`, `>`; `\frac{}{}` for rational coefficients and negative
//! powers, `\sqrt{}` and `\sqrt[n]{}` for roots, `\pi`, `\sin`, `\ln`, `e^{}`,
//! `\left( \right)` and `\left| \right|`; a piecewise expression is a `cases` environment
//! (with a last row "undefined otherwise" unless its last condition is `true`).
//! Symbols: `xo`, `yo` are `x_O`, `y_O` (the paper's notation); Greek names are letters
//! (`theta` is `\theta`); `name_sub` and `name2` are subscripted; other names of several letters
//! are `\mathit{name}`.
//!
//! [`standalone`] wraps a formula in a complete LaTeX document whose `align*` puts each top-level
//! disjunct, and each conjunct of those, on a line of its own, so that long regions do not run
//! off the page.

use super::{fraction, half, write_signed, write_terms, FPrec, FormulaSyntax};
use crate::expr::{Expr, Func};
use crate::formula::{Formula, Rel};
use crate::number::Rational;
use num_traits::{One, Signed};

/// The formula as a display-math body.
///
/// ```
/// use corners_expr::{print, Expr, Formula, Rel};
/// let f = Formula::and([
///     Formula::rel(Expr::sym("xo"), Rel::Ge, Expr::sym("w").sqrt()),
///     Formula::rel(Expr::sym("yo"), Rel::Le, Expr::rat(3, 4)),
/// ]);
/// assert_eq!(print::latex::formula(&f), r"x_{O} \ge \sqrt{w} \land y_{O} \le \frac{3}{4}");
/// ```
pub fn formula(f: &Formula) -> String {
    super::render(|out| write_formula(out, f, FPrec::Or))
}

/// The expression as a display-math body.
///
/// ```
/// use corners_expr::{print, Expr};
/// let e = Expr::sym("theta").apply(corners_expr::Func::Sin) / Expr::int(2);
/// assert_eq!(print::latex::expr(&e), r"\frac{1}{2} \sin\left(\theta\right)");
/// ```
pub fn expr(e: &Expr) -> String {
    super::render(|out| write_expr(out, e, Prec::Lowest))
}

/// A complete LaTeX document (`article`, `amsmath`, `amssymb`) titled `title`, stating the
/// formula in an `align*` with one line per top-level disjunct and per conjunct of those.
///
/// ```
/// use corners_expr::{print, Expr, Formula, Rel};
/// let f = Formula::or([
///     Formula::rel(Expr::sym("xo"), Rel::Le, Expr::int(0)),
///     Formula::rel(Expr::sym("yo"), Rel::Le, Expr::int(0)),
/// ]);
/// let doc = print::latex::standalone(&f, "A & B");
/// assert!(doc.starts_with(r"\documentclass{article}"));
/// assert!(doc.contains(r"A \& B"));
/// assert!(doc.contains(r"\lor{} & y_{O} \le 0"));
/// ```
pub fn standalone(f: &Formula, title: &str) -> String {
    let mut out = String::new();
    out.push_str("\\documentclass{article}\n");
    out.push_str("\\usepackage{amsmath}\n");
    out.push_str("\\usepackage{amssymb}\n");
    out.push_str("\\allowdisplaybreaks\n");
    out.push_str("\\begin{document}\n");
    out.push_str(&format!("\\section*{{{}}}\n", escape_text(title)));
    out.push_str("The obstacle at $(x_O, y_O)$ is in the unsafe region if and only if\n");
    out.push_str(&display_lines(f));
    out.push_str("\\end{document}\n");
    out
}

/// The `align*` environment of [`standalone`].
fn display_lines(f: &Formula) -> String {
    let disjuncts: Vec<&Formula> = match f {
        Formula::Or(ps) => ps.iter().collect(),
        f => vec![f],
    };
    let mut lines: Vec<String> = Vec::new();
    let n = disjuncts.len();
    for (i, d) in disjuncts.iter().enumerate() {
        let lead = if i == 0 { "" } else { "\\lor{} " };
        match d {
            Formula::And(cs) if cs.len() > 1 => {
                let open = if n > 1 { "\\bigl( " } else { "" };
                let close = if n > 1 { " \\bigr)" } else { "" };
                for (j, c) in cs.iter().enumerate() {
                    let mut body = String::new();
                    write_formula(&mut body, c, FPrec::Not);
                    let line = match (j, j + 1 == cs.len()) {
                        (0, last) => {
                            format!("{lead}& {open}{body}{}", if last { close } else { "" })
                        }
                        (_, last) => {
                            format!("& \\qquad \\land {body}{}", if last { close } else { "" })
                        }
                    };
                    lines.push(line);
                }
            }
            d => {
                let mut body = String::new();
                write_formula(&mut body, d, if n > 1 { FPrec::And } else { FPrec::Or });
                lines.push(format!("{lead}& {body}"));
            }
        }
    }
    format!(
        "\\begin{{align*}}\n{}\n\\end{{align*}}\n",
        lines.join(" \\\\\n")
    )
}

/// `s` with LaTeX's special characters escaped, for running text.
fn escape_text(s: &str) -> String {
    let mut out = String::new();
    for c in s.chars() {
        match c {
            '\\' => out.push_str("\\textbackslash{}"),
            '{' | '}' | '$' | '&' | '#' | '_' | '%' => {
                out.push('\\');
                out.push(c);
            }
            '^' => out.push_str("\\textasciicircum{}"),
            '~' => out.push_str("\\textasciitilde{}"),
            c => out.push(c),
        }
    }
    out
}

const GREEK: &[&str] = &[
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega", "Gamma", "Delta", "Theta", "Lambda", "Xi", "Pi", "Sigma", "Upsilon", "Phi", "Psi",
    "Omega",
];

/// A symbol name in mathematical notation.
fn symbol(name: &str) -> String {
    match name {
        "xo" => return "x_{O}".into(),
        "yo" => return "y_{O}".into(),
        _ => {}
    }
    if let Some((base, sub)) = name.split_once('_') {
        if !base.is_empty() && !sub.is_empty() {
            return format!("{}_{{{}}}", symbol(base), subscript(sub));
        }
    }
    let digits = name.trim_start_matches(|c: char| !c.is_ascii_digit());
    let letters = &name[..name.len() - digits.len()];
    if !digits.is_empty() && !letters.is_empty() && digits.chars().all(|c| c.is_ascii_digit()) {
        return format!("{}_{{{digits}}}", symbol(letters));
    }
    if GREEK.contains(&name) {
        return format!("\\{name}");
    }
    if name.chars().count() == 1 {
        return name.to_string();
    }
    format!("\\mathit{{{}}}", name.replace('_', "\\_"))
}

fn subscript(sub: &str) -> String {
    if GREEK.contains(&sub) {
        format!("\\{sub}")
    } else if sub.chars().count() == 1 || sub.chars().all(|c| c.is_ascii_digit()) {
        sub.to_string()
    } else {
        format!("\\mathrm{{{}}}", sub.replace('_', "\\_"))
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum Prec {
    Lowest,
    Sum,
    Product,
    Power,
    Atom,
}

fn prec(e: &Expr) -> Prec {
    match e {
        Expr::Num(q) if q.is_negative() => Prec::Sum,
        Expr::Num(q) if !q.is_integer() => Prec::Product,
        Expr::Num(_) | Expr::Pi | Expr::Sym(_) | Expr::Piecewise(_) => Prec::Atom,
        Expr::Func(..) | Expr::Root { .. } => Prec::Atom,
        Expr::Add(_) => Prec::Sum,
        Expr::Mul(fs) => match fs.first() {
            Some(Expr::Num(q)) if q.is_negative() => Prec::Sum,
            _ => Prec::Product,
        },
        Expr::Pow(_, x) => match x.as_rational() {
            Some(q) if q.is_negative() => Prec::Product,
            Some(q) if !q.is_integer() && q.numer().is_one() => Prec::Atom,
            _ => Prec::Power,
        },
    }
}

fn paren(out: &mut String, f: impl FnOnce(&mut String)) {
    out.push_str("\\left(");
    f(out);
    out.push_str("\\right)");
}

fn write_expr(out: &mut String, e: &Expr, min: Prec) {
    if prec(e) < min {
        paren(out, |out| write_expr(out, e, Prec::Lowest));
        return;
    }
    match e {
        Expr::Num(q) => {
            if q.is_negative() {
                out.push('-');
            }
            let a = q.abs();
            if a.is_integer() {
                out.push_str(&a.numer().to_string());
            } else {
                out.push_str(&format!("\\frac{{{}}}{{{}}}", a.numer(), a.denom()));
            }
        }
        Expr::Pi => out.push_str("\\pi"),
        Expr::Sym(s) => out.push_str(&symbol(s)),
        Expr::Add(ts) => write_terms(out, ts, |out, t| write_expr(out, t, Prec::Product)),
        Expr::Mul(_) => write_signed(out, e, write_product),
        Expr::Pow(b, x) => match x.as_rational() {
            Some(q) if q.is_negative() => write_product(out, e),
            _ => write_power(out, b, x),
        },
        Expr::Func(Func::Abs, a) => {
            out.push_str("\\left|");
            write_expr(out, a, Prec::Lowest);
            out.push_str("\\right|");
        }
        Expr::Func(Func::Exp, a) => {
            out.push_str("e^{");
            write_expr(out, a, Prec::Lowest);
            out.push('}');
        }
        Expr::Func(f, a) => {
            out.push_str(match f {
                Func::Sin => "\\sin",
                Func::Cos => "\\cos",
                Func::Tan => "\\tan",
                Func::Asin => "\\arcsin",
                Func::Acos => "\\arccos",
                Func::Atan => "\\arctan",
                Func::Log => "\\ln",
                Func::Abs | Func::Exp => "",
            });
            paren(out, |out| write_expr(out, a, Prec::Lowest));
        }
        Expr::Piecewise(bs) => {
            out.push_str("\\begin{cases} ");
            let last_true = matches!(bs.last(), Some((_, Formula::True)));
            for (i, (v, c)) in bs.iter().enumerate() {
                if i > 0 {
                    out.push_str(" \\\\ ");
                }
                write_expr(out, v, Prec::Lowest);
                if last_true && i + 1 == bs.len() {
                    out.push_str(" & \\text{otherwise}");
                } else {
                    out.push_str(" & \\text{if } ");
                    write_formula(out, c, FPrec::Or);
                }
            }
            if !last_true {
                out.push_str(" \\\\ \\text{undefined} & \\text{otherwise}");
            }
            out.push_str(" \\end{cases}");
        }
        Expr::Root { coeffs, index } => {
            // The index-th sign change of the polynomial: `root_2(a t^4 - t)`. `\mathrm`, not
            // `\operatorname`: a macro, which KaTeX's expansion limit counts per occurrence.
            let var = Expr::root_variable(coeffs);
            out.push_str(&format!("\\mathrm{{root}}_{{{index}}}"));
            paren(out, |out| {
                write_expr(out, &Expr::root_polynomial(coeffs, &var), Prec::Lowest)
            });
        }
    }
}

/// Factors joined by a space, or `\cdot` before a factor that starts with a digit.
fn join_factors(out: &mut String, fs: &[Expr]) {
    for (i, f) in fs.iter().enumerate() {
        let mut s = String::new();
        write_expr(&mut s, f, Prec::Power);
        if i > 0 {
            out.push_str(if s.starts_with(|c: char| c.is_ascii_digit()) {
                " \\cdot "
            } else {
                " "
            });
        }
        out.push_str(&s);
    }
}

/// A product with nonnegative coefficient: `\frac{3}{4} x`, `\frac{x y}{2 z^{2}}`.
fn write_product(out: &mut String, e: &Expr) {
    let (factors, mut den) = fraction(e);
    let mut coeff = Rational::one();
    let mut num = Vec::new();
    for f in factors {
        match f {
            Expr::Num(q) => coeff *= q,
            f => num.push(f),
        }
    }
    let p = Expr::Num(Rational::from_integer(coeff.numer().clone()));
    let q = Expr::Num(Rational::from_integer(coeff.denom().clone()));
    if den.is_empty() {
        if !coeff.is_one() {
            write_expr(out, &Expr::Num(coeff.clone()), Prec::Product);
            if !num.is_empty() {
                out.push(' ');
            }
        }
        join_factors(out, &num);
        return;
    }
    if !coeff.numer().is_one() {
        num.insert(0, p);
    }
    if !coeff.denom().is_one() {
        den.insert(0, q);
    }
    out.push_str("\\frac{");
    if num.is_empty() {
        out.push('1');
    } else {
        join_factors(out, &num);
    }
    out.push_str("}{");
    join_factors(out, &den);
    out.push('}');
}

fn write_power(out: &mut String, b: &Expr, x: &Expr) {
    match x.as_rational() {
        Some(q) if *q == half() => {
            out.push_str("\\sqrt{");
            write_expr(out, b, Prec::Lowest);
            out.push('}');
        }
        Some(q) if !q.is_integer() && q.numer().is_one() => {
            out.push_str(&format!("\\sqrt[{}]{{", q.denom()));
            write_expr(out, b, Prec::Lowest);
            out.push('}');
        }
        _ => {
            // A power of a function call or of a root is parenthesised: \left(\sin(x)\right)^{2}.
            let atomic = matches!(b, Expr::Num(n) if !n.is_negative() && n.is_integer())
                || matches!(b, Expr::Pi | Expr::Sym(_) | Expr::Func(Func::Abs, _));
            if atomic {
                write_expr(out, b, Prec::Atom);
            } else {
                paren(out, |out| write_expr(out, b, Prec::Lowest));
            }
            out.push_str("^{");
            match x.as_rational() {
                Some(q) if q.is_integer() => out.push_str(&q.numer().to_string()),
                Some(q) => out.push_str(&format!(
                    "{}{}/{}",
                    if q.is_negative() { "-" } else { "" },
                    q.numer().abs(),
                    q.denom()
                )),
                None => write_expr(out, x, Prec::Lowest),
            }
            out.push('}');
        }
    }
}

fn rel_op(r: Rel) -> &'static str {
    match r {
        Rel::Lt => "<",
        Rel::Le => "\\le",
        Rel::Eq => "=",
        Rel::Ne => "\\ne",
        Rel::Ge => "\\ge",
        Rel::Gt => ">",
    }
}

/// LaTeX's connectives: `\land`, `\lor`, `\lnot`, and `\left( \right)`.
const FORMULA: FormulaSyntax = FormulaSyntax {
    truth: ("\\top", "\\bot"),
    and: " \\land ",
    or: " \\lor ",
    not: "\\lnot ",
    paren: ("\\left(", "\\right)"),
    rel_op,
};

fn write_formula(out: &mut String, f: &Formula, min: FPrec) {
    super::write_infix_formula(out, f, min, &FORMULA, |out, e| {
        write_expr(out, e, Prec::Lowest)
    });
}
