//! Derivatives, substitution, free symbols, expansion and polynomial helpers.

use crate::build::{n, s};
use corners_expr::{Expr, Formula, Func, Rel};

#[test]
fn derivatives() {
    use Func::*;
    let x = || s("x");
    let table = vec![
        (x().powi(3), "3*x^2"),
        (s("c") * x().powi(2), "2*c*x"),
        (x().sqrt(), "1/(2*sqrt(x))"),
        (x().apply(Sin), "cos(x)"),
        (x().apply(Cos), "-sin(x)"),
        (x().apply(Exp), "exp(x)"),
        (x().apply(Log), "1/x"),
        (x().apply(Atan), "1/(x^2 + 1)"),
        (x().apply(Abs), "x/abs(x)"),
        ((n(2) * x()).apply(Sin), "2*cos(2*x)"),
        (x() * x().apply(Log), "log(x) + 1"),
        (s("y"), "0"),
        (Expr::pow(n(2), x()), "2^x*log(2)"),
        (Expr::pow(x(), x()), "(log(x) + 1)*x^x"),
        (
            (s("R").powi(2) - (x() - s("a")).powi(2)).sqrt(),
            "(a - x)/sqrt(R^2 - (x - a)^2)",
        ),
    ];
    for (e, want) in table {
        assert_eq!(e.diff("x").to_string(), want, "d/dx {e}");
    }
    let pw = Expr::piecewise([
        (x().powi(2), Formula::rel(x(), Rel::Lt, s("b"))),
        (n(2) * s("b") * x(), Formula::True),
    ]);
    assert_eq!(
        pw.diff("x").to_string(),
        "piecewise((2*x, x < b), (2*b, true))"
    );
}

#[test]
fn substitution_and_symbols() {
    let e = s("c") * s("x").powi(2) + s("b");
    assert_eq!(
        e.subs("x", &(s("x") - s("w"))).to_string(),
        "b + c*(x - w)^2"
    );
    assert_eq!(e.subs("x", &n(2)).subs("c", &n(3)).subs("b", &n(1)), n(13));
    // Simultaneous: x -> y and y -> x swap.
    let swap = [("x".to_string(), s("y")), ("y".to_string(), s("x"))];
    assert_eq!(
        (s("x") - n(2) * s("y")).subs_all(&swap).to_string(),
        "y - 2*x"
    );
    let syms: Vec<String> = e.free_symbols().into_iter().collect();
    assert_eq!(syms, ["b", "c", "x"]);
    assert!(!e.is_constant());
    assert!((n(2).sqrt() + Expr::Pi).is_constant());
    let f = Formula::and([
        Formula::rel(s("x"), Rel::Lt, s("b")),
        Formula::rel(s("y"), Rel::Gt, n(0)),
    ]);
    assert_eq!(f.free_symbols().len(), 3);
    assert_eq!(f.subs("b", &n(1)).subs("x", &n(0)).to_string(), "y > 0");
    assert_eq!(f.subs("y", &n(-1)), Formula::False);
}

#[test]
fn expansion_and_polynomials() {
    let x = || s("x");
    let e = (x() + n(1)) * (x() - n(1));
    assert_eq!(e.to_string(), "(x - 1)*(x + 1)");
    assert_eq!(e.expand().to_string(), "x^2 - 1");
    assert_eq!(
        (x() + s("y")).powi(2).expand().to_string(),
        "2*x*y + x^2 + y^2"
    );
    let p = (s("c") * x().powi(2) + s("b") * x() - n(3)) * (x() + n(1));
    let coeffs = p.as_polynomial("x").expect("a polynomial");
    let printed: Vec<String> = coeffs.iter().map(|c| c.to_string()).collect();
    assert_eq!(printed, ["-3", "b - 3", "b + c", "c"]);
    assert_eq!(p.degree_in("x"), Some(3));
    assert_eq!(p.degree_in("c"), Some(1));
    assert_eq!(x().sqrt().as_polynomial("x"), None);
    assert_eq!((n(1) / x()).degree_in("x"), None);
    assert_eq!(x().apply(Func::Sin).degree_in("x"), None);
    assert_eq!(
        s("y").apply(Func::Sin).as_polynomial("x"),
        Some(vec![s("y").apply(Func::Sin)])
    );
    assert_eq!(Expr::zero().as_polynomial("x"), Some(vec![Expr::zero()]));
    assert_eq!((x() - x()).degree_in("x"), Some(0));
}

#[test]
fn numerator_and_denominator() {
    let x = || s("x");
    let (num, den) = (x() / s("y") + n(1) / n(2)).as_numer_denom();
    assert_eq!(
        (num.to_string(), den.to_string()),
        ("y + 2*x".to_string(), "2*y".to_string())
    );
    let (num, den) = (Expr::rat(3, 4) * x() / n(2).sqrt()).as_numer_denom();
    // 3*x/(4*sqrt(2)) is canonically 3*x*sqrt(2)/8.
    assert_eq!(
        (num.to_string(), den.to_string()),
        ("3*x*sqrt(2)".to_string(), "8".to_string())
    );
    let e = x().powi(2) / (x() + n(1)) - n(1);
    let (num, den) = e.as_numer_denom();
    let at = [("x", 1.7)];
    let lhs = e.eval(&at).expect("evaluates");
    let rhs = num.eval(&at).expect("evaluates") / den.eval(&at).expect("evaluates");
    assert!((lhs - rhs).abs() < 1e-12, "{num} / {den}");
    assert_eq!(den.to_string(), "x + 1");
}
