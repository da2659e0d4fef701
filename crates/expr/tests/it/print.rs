//! The text printer: exact strings for representative expressions, and an insta snapshot.

use corners_expr::{Expr, Formula, Func, Rel};

fn x() -> Expr {
    Expr::sym("x")
}
fn y() -> Expr {
    Expr::sym("y")
}

fn cases() -> Vec<(Expr, &'static str)> {
    vec![
        (Expr::int(3), "3"),
        (Expr::int(-3), "-3"),
        (Expr::rat(3, 4), "3/4"),
        (Expr::rat(-3, 4), "-3/4"),
        (x() + Expr::int(1), "x + 1"),
        (x() - Expr::int(1), "x - 1"),
        (x() - y(), "x - y"),
        (-x(), "-x"),
        (-(x().powi(2)), "-x^2"),
        (Expr::int(2) * x(), "2*x"),
        (Expr::int(-2) * x() * y(), "-2*x*y"),
        (x() / y(), "x/y"),
        (x() / (Expr::int(2) * y()), "x/(2*y)"),
        (Expr::rat(3, 4) * x(), "3*x/4"),
        (Expr::one() / x(), "1/x"),
        (-(Expr::one() / x()), "-1/x"),
        (Expr::one() - x(), "1 - x"),
        (-x() - Expr::one(), "-x - 1"),
        (x().powi(-2), "1/x^2"),
        (x().sqrt(), "sqrt(x)"),
        (Expr::one() / x().sqrt(), "1/sqrt(x)"),
        (Expr::pow(x(), Expr::rat(1, 3)), "x^(1/3)"),
        (Expr::pow(x(), Expr::rat(3, 2)), "x^(3/2)"),
        (Expr::pow(Expr::int(2), x()), "2^x"),
        (Expr::pow(Expr::int(-2), x()), "(-2)^x"),
        (Expr::pow(Expr::rat(1, 2), x()), "(1/2)^x"),
        (Expr::pow(x(), -y()), "x^(-y)"),
        (Expr::pow(x(), y() + Expr::one()), "x^(y + 1)"),
        (Expr::pow(x() + y(), Expr::int(2)), "(x + y)^2"),
        ((x() + y()) * (x() - y()), "(x + y)*(x - y)"),
        (
            Expr::pow(Expr::pow(x(), y()), Expr::rat(1, 3)),
            "(x^y)^(1/3)",
        ),
        (Expr::Pi / Expr::int(3), "pi/3"),
        (Expr::int(2) * Expr::Pi / Expr::int(3), "2*pi/3"),
        (x().apply(Func::Sin), "sin(x)"),
        ((x() + Expr::one()).apply(Func::Log), "log(x + 1)"),
        (
            (Expr::sym("R").powi(2) - (x() - Expr::sym("a")).powi(2)).sqrt(),
            "sqrt(R^2 - (x - a)^2)",
        ),
        (
            Expr::Piecewise(vec![
                (x().powi(2), Formula::rel(x(), Rel::Lt, Expr::zero())),
                (x(), Formula::True),
            ]),
            "piecewise((x^2, x < 0), (x, true))",
        ),
    ]
}

#[test]
fn expressions_print_in_spec_syntax() {
    for (e, want) in cases() {
        assert_eq!(e.to_string(), want, "printing {e:?}");
    }
}

#[test]
fn formulas_print_with_minimal_parentheses() {
    let a = Formula::rel(x(), Rel::Lt, Expr::one());
    let b = Formula::rel(y(), Rel::Ge, Expr::zero());
    let c = Formula::rel(x(), Rel::Ne, y());
    let and_ab = Formula::and([a.clone(), b.clone()]);
    let or_ab = Formula::or([a.clone(), b.clone()]);
    assert_eq!(and_ab.to_string(), "x < 1 and y >= 0");
    assert_eq!(or_ab.to_string(), "x < 1 or y >= 0");
    assert_eq!(
        Formula::or([and_ab.clone(), c.clone()]).to_string(),
        "x < 1 and y >= 0 or x != y"
    );
    assert_eq!(
        Formula::and([or_ab.clone(), c.clone()]).to_string(),
        "(x < 1 or y >= 0) and x != y"
    );
    assert_eq!(
        Formula::Not(Box::new(or_ab)).to_string(),
        "not (x < 1 or y >= 0)"
    );
    assert_eq!(Formula::True.to_string(), "true");
    assert_eq!(Formula::False.to_string(), "false");
    assert_eq!(
        Formula::rel(x(), Rel::Eq, -Expr::one()).to_string(),
        "x = -1"
    );
    // A one-part connective built directly keeps the precedence of its part.
    let lone = Formula::And(vec![Formula::Or(vec![a, b])]);
    assert_eq!(
        Formula::and([lone, c]).to_string(),
        "(x < 1 or y >= 0) and x != y"
    );
}

#[test]
fn snapshot_of_representative_forms() {
    let text: String = cases().into_iter().map(|(e, _)| format!("{e}\n")).collect();
    insta::assert_snapshot!(text);
}
