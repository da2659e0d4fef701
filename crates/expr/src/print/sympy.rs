//! SymPy source of a formula: one expression that `sympy.parsing.sympy_parser.parse_expr`
//! reads, in the names SymPy itself prints.
//!
//! Symbols keep their names (`xo`, `yo`, the parameters), except names SymPy's namespace or
//! Python already gives a meaning (`gamma`, `E`, `lambda`, ...), which become `Symbol('name')`.
//! Numbers are exact (`Rational(3, 4)`, `pi`, `sqrt(3)`); relations are `Le(a, b)`, `Lt`, `Eq`,
//! `Ne`, `Ge`, `Gt`; connectives `And(...)`, `Or(...)`, `Not(...)`, `true`, `false`;
//! `Piecewise((v, c), ..., (nan, True))` is undefined (`nan`) where no branch applies, as in
//! [`crate::eval`]. A real odd root `x^(p/q)` (odd `q`) is written `sign(x)*Abs(x)**Rational(p, q)`
//! (odd `p`) or `Abs(x)**Rational(p, q)` (even `p`), because SymPy's `x**Rational(1, 3)` is the
//! complex principal root.
//!
//! A root [`Expr::Root`] is `corners_root(k, c0, c1, ..., cn)`, which `parse_expr` reads as an
//! undefined function; [`ROOT_HELPER`] is the Python (NumPy) definition of its value, to pass to
//! `lambdify` as `modules=[{"corners_root": corners_root}, "numpy"]`.

use super::{fraction, write_quotient, write_signed, write_terms, PowerSyntax, Prec};
use crate::expr::{Expr, Func};
use crate::formula::{Formula, Rel};
use crate::number::Rational;
use num_traits::Signed;

/// The formula as one SymPy expression.
///
/// ```
/// use corners_expr::{print, Expr, Formula, Rel};
/// let f = Formula::rel(Expr::sym("xo").sqrt(), Rel::Le, Expr::rat(3, 4));
/// assert_eq!(print::sympy::formula(&f), "Le(sqrt(xo), Rational(3, 4))");
/// ```
pub fn formula(f: &Formula) -> String {
    super::render(|out| write_formula(out, f))
}

/// The expression as SymPy source.
///
/// ```
/// use corners_expr::{print, Expr};
/// assert_eq!(print::sympy::expr(&(Expr::sym("xo") * Expr::rat(-1, 2))), "-Rational(1, 2)*xo");
/// ```
pub fn expr(e: &Expr) -> String {
    super::render(|out| write_expr(out, e, Prec::Lowest))
}

/// The name of the function a root is written as.
pub const ROOT_FN: &str = "corners_root";

/// Python source defining `corners_root(k, c0, ..., cn)` with the semantics of [`Expr::Root`]
/// (the algorithm of `corners_roots`, vectorised over NumPy arrays).
pub const ROOT_HELPER: &str = include_str!("sympy_root.py");

/// Names that `parse_expr` would not turn into plain symbols.
const RESERVED: &[&str] = &[
    // Python keywords and builtins that parse_expr's namespace keeps.
    "and",
    "as",
    "assert",
    "async",
    "await",
    "break",
    "class",
    "continue",
    "def",
    "del",
    "elif",
    "else",
    "except",
    "finally",
    "for",
    "from",
    "global",
    "if",
    "import",
    "in",
    "is",
    "lambda",
    "nonlocal",
    "not",
    "or",
    "pass",
    "raise",
    "return",
    "try",
    "while",
    "with",
    "yield",
    "None",
    "True",
    "False",
    "abs",
    "max",
    "min",
    "sum",
    "range",
    "print",
    "type",
    "id",
    "len",
    "list",
    "set",
    "dict",
    "tuple",
    "int",
    "float",
    "str",
    "bool",
    "map",
    "filter",
    "round",
    "pow",
    "hash",
    "all",
    "any",
    "iter",
    "next",
    "complex",
    "object",
    "eval",
    "exec",
    "input",
    "open",
    "vars",
    "dir",
    "format",
    "slice",
    "zip",
    // SymPy's single letters and common function/constant names.
    "E",
    "I",
    "N",
    "O",
    "Q",
    "S",
    "pi",
    "oo",
    "nan",
    "zoo",
    "true",
    "false",
    "beta",
    "gamma",
    "zeta",
    "sqrt",
    "exp",
    "log",
    "ln",
    "sin",
    "cos",
    "tan",
    "cot",
    "sec",
    "csc",
    "asin",
    "acos",
    "atan",
    "sinh",
    "cosh",
    "tanh",
    "sign",
    "re",
    "im",
    "arg",
    "li",
    "Li",
    "Ei",
    "Si",
    "Ci",
    "erf",
    "factorial",
    "binomial",
    "Symbol",
    "Rational",
    "Integer",
    "Float",
    "Abs",
    "And",
    "Or",
    "Not",
    "Eq",
    "Ne",
    "Le",
    "Lt",
    "Ge",
    "Gt",
    "Piecewise",
    "root",
    "real_root",
    "cbrt",
    "floor",
    "ceiling",
    "diff",
    "limit",
    "series",
    "integrate",
    "solve",
    "simplify",
    "expand",
    "factor",
    "Max",
    "Min",
    "Function",
    "Poly",
    "Matrix",
    "var",
    "symbols",
    "lowergamma",
    "uppergamma",
    "polygamma",
    "digamma",
    "loggamma",
    "mod",
    "Mod",
    "Heaviside",
    "DiracDelta",
    "KroneckerDelta",
    "LeviCivita",
    "euler",
    "catalan",
    "EulerGamma",
    "GoldenRatio",
    "Catalan",
    "stieltjes",
    "bernoulli",
    "fibonacci",
    "lucas",
    "harmonic",
    "bell",
    "tribonacci",
    "partition",
    "totient",
    "prime",
    "divisors",
    "test",
    "plot",
    "latex",
    "pprint",
];

fn rational(q: &Rational) -> String {
    if q.is_integer() {
        q.numer().to_string()
    } else {
        format!("Rational({}, {})", q.numer(), q.denom())
    }
}

fn symbol(name: &str) -> String {
    if RESERVED.contains(&name) || name.starts_with("__") {
        format!("Symbol('{name}')")
    } else {
        name.to_string()
    }
}

fn func_name(f: Func) -> &'static str {
    match f {
        Func::Abs => "Abs",
        f => f.name(),
    }
}

fn prec(e: &Expr) -> Prec {
    Prec::of(e, true)
}

fn write_expr(out: &mut String, e: &Expr, min: Prec) {
    let p = prec(e);
    if p < min {
        out.push('(');
    }
    match e {
        Expr::Num(q) => out.push_str(&if q.is_negative() {
            format!("-{}", rational(&-q))
        } else {
            rational(q)
        }),
        Expr::Pi => out.push_str("pi"),
        Expr::Sym(s) => out.push_str(&symbol(s)),
        Expr::Add(ts) => write_terms(out, ts, |out, t| write_expr(out, t, Prec::Product)),
        Expr::Mul(_) => write_signed(out, e, write_product),
        Expr::Pow(b, x) => write_power(out, b, x),
        Expr::Func(f, a) => {
            out.push_str(func_name(*f));
            out.push('(');
            write_expr(out, a, Prec::Lowest);
            out.push(')');
        }
        Expr::Piecewise(bs) => {
            out.push_str("Piecewise(");
            for (v, c) in bs {
                out.push('(');
                write_expr(out, v, Prec::Lowest);
                out.push_str(", ");
                write_formula(out, c);
                out.push_str("), ");
            }
            out.push_str("(nan, True))");
        }
        Expr::Root { coeffs, index } => {
            // An undefined function for `parse_expr`; [`ROOT_HELPER`] gives it its value.
            out.push_str(&format!("{ROOT_FN}({index}"));
            for c in coeffs {
                out.push_str(", ");
                write_expr(out, c, Prec::Lowest);
            }
            out.push(')');
        }
    }
    if p < min {
        out.push(')');
    }
}

/// A product with nonnegative coefficient, `a*b/(c*d)` (a `Rational(p, q)` factor is one atom).
fn write_product(out: &mut String, e: &Expr) {
    let (num, den) = fraction(e);
    write_quotient(out, &num, &den, |out, f| write_expr(out, f, Prec::Power));
}

/// SymPy powers: `sqrt(b)`, `b**2`, `b**(-2)`, `b**Rational(1, 3)`.
const POWER: PowerSyntax = PowerSyntax {
    call: ('(', ')'),
    sqrt: "sqrt",
    sign: "sign",
    abs: "Abs",
    pow: "**",
    exponent: |q| {
        if q.is_integer() && q.is_negative() {
            format!("({})", q)
        } else {
            rational(q)
        }
    },
};

fn write_power(out: &mut String, b: &Expr, x: &Expr) {
    super::write_power(out, b, x, &POWER, write_expr);
}

fn rel_name(r: Rel) -> &'static str {
    match r {
        Rel::Lt => "Lt",
        Rel::Le => "Le",
        Rel::Eq => "Eq",
        Rel::Ne => "Ne",
        Rel::Ge => "Ge",
        Rel::Gt => "Gt",
    }
}

fn write_formula(out: &mut String, f: &Formula) {
    match f {
        Formula::True => out.push_str("true"),
        Formula::False => out.push_str("false"),
        Formula::Rel(a, r, b) => {
            out.push_str(rel_name(*r));
            out.push('(');
            write_expr(out, a, Prec::Lowest);
            out.push_str(", ");
            write_expr(out, b, Prec::Lowest);
            out.push(')');
        }
        Formula::And(ps) | Formula::Or(ps) => {
            out.push_str(if matches!(f, Formula::And(_)) {
                "And("
            } else {
                "Or("
            });
            for (i, p) in ps.iter().enumerate() {
                if i > 0 {
                    out.push_str(", ");
                }
                write_formula(out, p);
            }
            out.push(')');
        }
        Formula::Not(p) => {
            out.push_str("Not(");
            write_formula(out, p);
            out.push(')');
        }
    }
}
