//! Table-style tests of the rewrite rules: each line is an expression built with the
//! constructors and the printed canonical form it must take.

use crate::build::{n, s};
use corners_expr::{Assumptions, Expr, Formula, Func, Rel};

fn r(p: i64, q: i64) -> Expr {
    Expr::rat(p, q)
}
fn pi() -> Expr {
    Expr::Pi
}
fn f(g: Func, a: Expr) -> Expr {
    a.apply(g)
}

fn check(rules: Vec<(Expr, &str)>) {
    for (i, (e, want)) in rules.into_iter().enumerate() {
        assert_eq!(e.to_string(), want, "rule {i}: {e:?}");
        // Canonical forms are fixed points of simplify.
        assert_eq!(
            e.simplify(),
            e,
            "rule {i}: simplify is not idempotent on {e}"
        );
    }
}

#[test]
fn arithmetic() {
    use Func::*;
    let _ = Abs;
    check(vec![
        (s("x") * s("y") - s("y") * s("x"), "0"),
        (n(2) * s("x") + n(3) * s("x"), "5*x"),
        (s("x") - s("x"), "0"),
        (s("x") / s("x"), "1"),
        (s("x") * s("x"), "x^2"),
        (s("x").powi(2) / s("x"), "x"),
        (n(2) * (s("x") + n(1)), "2*x + 2"),
        (-(s("x") - s("y")), "y - x"),
        ((s("x") + n(1)) - (s("x") + n(1)), "0"),
        (r(1, 2) + r(1, 3), "5/6"),
        (pi() + pi(), "2*pi"),
        (n(2).powi(10), "1024"),
        (r(2, 3).powi(-2), "9/4"),
        ((s("x") * s("y")).powi(2), "x^2*y^2"),
        (s("x").powi(2).powi(3), "x^6"),
    ]);
}

#[test]
fn radicals() {
    check(vec![
        (n(12).sqrt(), "2*sqrt(3)"),
        (r(4, 9).sqrt(), "2/3"),
        (Expr::pow(n(8), r(1, 3)), "2"),
        (Expr::pow(n(-8), r(1, 3)), "-2"),
        (n(3).sqrt().powi(2), "3"),
        (n(3).sqrt() * n(3).sqrt(), "3"),
        (n(2).sqrt() * n(3).sqrt(), "sqrt(6)"),
        (n(2).sqrt() * n(6).sqrt(), "2*sqrt(3)"),
        (r(1, 2).sqrt(), "sqrt(2)/2"),
        (n(1) / n(3).sqrt(), "sqrt(3)/3"),
        (Expr::pow(n(2), r(3, 2)), "2*sqrt(2)"),
        (Expr::pow(n(4), r(1, 4)), "sqrt(2)"),
        (Expr::pow(n(16), r(3, 4)), "8"),
        (n(-4).sqrt(), "sqrt(-4)"),
        (n(0).sqrt(), "0"),
        (n(8).sqrt() - n(2) * n(2).sqrt(), "0"),
        (s("x").powi(2).sqrt(), "abs(x)"),
        (Expr::pow(s("x").powi(3), r(1, 3)), "x"),
        (Expr::pow(s("x").sqrt(), r(1, 3)), "x^(1/6)"),
        ((n(4) * s("x")).sqrt(), "2*sqrt(x)"),
        ((n(-8) * s("x")).powi(1).sqrt(), "sqrt(-8*x)"),
        (Expr::pow(n(-8) * s("x"), r(1, 3)), "-2*x^(1/3)"),
        (s("x").sqrt().powi(2), "x"),
    ]);
}

#[test]
fn functions() {
    use Func::*;
    check(vec![
        (f(Tan, pi() / n(3)), "sqrt(3)"),
        (f(Cos, n(2) * pi() / n(3)), "-1/2"),
        (f(Sin, pi() / n(6)), "1/2"),
        (f(Sin, pi() / n(4)), "sqrt(2)/2"),
        (f(Cos, pi()), "-1"),
        (f(Sin, n(7) * pi() / n(3)), "sqrt(3)/2"),
        (f(Cos, -(n(5) * pi()) / n(3)), "1/2"),
        (f(Tan, pi() / n(6)), "sqrt(3)/3"),
        (f(Tan, n(3) * pi() / n(4)), "-1"),
        (f(Tan, pi() / n(2)), "tan(pi/2)"),
        (f(Sin, pi() / n(5)), "sqrt(2)*sqrt(5 - sqrt(5))/4"),
        (f(Cos, n(2) * pi() / n(5)), "sqrt(5)/4 - 1/4"),
        (f(Cos, n(4) * pi() / n(5)), "-sqrt(5)/4 - 1/4"),
        (f(Sin, n(8) * pi() / n(5)), "-sqrt(2)*sqrt(sqrt(5) + 5)/4"),
        (
            f(Tan, pi() / n(5)),
            "sqrt(2)*sqrt(5 - sqrt(5))/(sqrt(5) + 1)",
        ),
        (f(Sin, pi() / n(7)), "sin(pi/7)"),
        (f(Cos, n(3) * pi() / n(10)), "cos(3*pi/10)"),
        (f(Sin, -s("x")), "-sin(x)"),
        (f(Cos, -s("x")), "cos(x)"),
        (f(Tan, -s("x")), "-tan(x)"),
        (f(Sin, s("x") + n(2) * pi()), "sin(x)"),
        (f(Sin, s("x") + pi()), "-sin(x)"),
        (f(Cos, n(1) - s("x")), "cos(x - 1)"),
        (f(Exp, n(0)), "1"),
        (f(Log, n(1)), "0"),
        (f(Log, f(Exp, s("x"))), "x"),
        (f(Exp, f(Log, s("x"))), "x"),
        (f(Exp, s("x")).powi(2), "exp(2*x)"),
        (f(Abs, n(-3)), "3"),
        (f(Abs, -s("x")), "abs(x)"),
        (f(Abs, n(-2) * s("x")), "2*abs(x)"),
        (f(Abs, s("x").powi(2)), "x^2"),
        (f(Abs, n(3).sqrt() - n(2)), "2 - sqrt(3)"),
        (f(Abs, pi() - n(4)), "4 - pi"),
        (f(Abs, s("x")).powi(2), "x^2"),
        (f(Asin, r(1, 2)), "pi/6"),
        (f(Acos, r(-1, 2)), "2*pi/3"),
        (f(Atan, n(1)), "pi/4"),
        (f(Atan, -n(3).sqrt()), "-pi/3"),
        (f(Asin, -s("x")), "-asin(x)"),
    ]);
}

#[test]
fn rewriting_under_assumptions() {
    let mut facts = Assumptions::new();
    facts.assume(Formula::rel(s("x"), Rel::Ge, n(0)));
    facts.assume(Formula::rel(s("b"), Rel::Lt, s("p")));
    facts.assume(Formula::rel(s("b"), Rel::Gt, n(0)));
    let rules = vec![
        (s("x").powi(2).sqrt(), "x"),
        (f(Func::Abs, s("x") + n(1)), "x + 1"),
        (f(Func::Abs, s("b") - s("p")), "p - b"),
        (f(Func::Abs, s("y")), "abs(y)"),
        (Expr::pow(s("x").powi(2), r(3, 2)), "x^3"),
        (
            Expr::piecewise([
                (s("b"), Formula::rel(s("p"), Rel::Lt, s("b"))),
                (s("p"), Formula::rel(s("p"), Rel::Gt, s("b"))),
            ]),
            "p",
        ),
    ];
    for (i, (e, want)) in rules.into_iter().enumerate() {
        assert_eq!(e.simplify_under(&facts).to_string(), want, "rule {i}: {e}");
    }
    let cond = Formula::and([
        Formula::rel(s("b"), Rel::Le, s("p")),
        Formula::rel(s("y"), Rel::Gt, n(0)),
    ]);
    assert_eq!(cond.simplify_under(&facts).to_string(), "y > 0");
}

/// Every exact value of the trigonometric table agrees with `f64` (multiples of `pi/4`,
/// `pi/5`, `pi/6` over several turns, both signs); other multiples stay unevaluated.
#[test]
fn exact_trigonometric_values_agree_with_f64() {
    use Func::*;
    let mut exact = 0;
    for q in 1..=12i64 {
        for p in -30..=30i64 {
            let x = std::f64::consts::PI * p as f64 / q as f64;
            // p/q is a multiple of 1/4, 1/5 or 1/6; tan is undefined at odd multiples of 1/2.
            let tabled = [4, 5, 6].iter().any(|d| (p * d) % q == 0);
            let pole = (2 * p) % q == 0 && ((2 * p) / q) % 2 != 0;
            for (g, want) in [(Sin, x.sin()), (Cos, x.cos()), (Tan, x.tan())] {
                let e = f(g, r(p, q) * pi());
                let text = e.to_string();
                let unevaluated = ["sin(", "cos(", "tan("].iter().any(|t| text.contains(t));
                assert_eq!(
                    unevaluated,
                    !tabled || (g == Tan && pole),
                    "{g:?}({p}*pi/{q}) = {e}"
                );
                if unevaluated {
                    continue;
                }
                let got = e.eval(&[("", 0.0)]).expect("value");
                assert!(
                    (got - want).abs() <= 1e-12 * want.abs().max(1.0),
                    "{g:?}({p}*pi/{q}) = {e} = {got}, not {want}"
                );
                exact += 1;
            }
        }
    }
    assert!(exact > 1000, "{exact}");
}

/// Like terms are collected alike in short sums (found by a linear search) and long ones
/// (through a hash map, past 16 terms): the same terms in any order and grouping give one sum,
/// and a long sum whose extra terms cancel is the short one.
#[test]
fn like_terms_in_short_and_long_sums() {
    let x = s("x");
    let term = |k: i64| n(k + 1) * x.clone().powi(k) + s("y").sqrt() * n(k);
    let short: Vec<Expr> = (0..3).map(term).collect();
    let long: Vec<Expr> = (0..12).map(term).chain((0..12).rev().map(term)).collect();
    let want = Expr::add_all(short.clone());
    assert_eq!(want.to_string(), "2*x + 3*x^2 + 3*sqrt(y) + 1");
    // 24 terms (past the linear search) with 9 pairs cancelling and 3 left of each kind.
    let cancel: Vec<Expr> = (3..12).flat_map(|k| [-term(k), -term(k)]).collect();
    let mixed = Expr::add_all(long.into_iter().chain(cancel).chain(short.iter().cloned()));
    assert_eq!(mixed, (n(3) * want.clone()).expand());
    let reversed = Expr::add_all(short.into_iter().rev());
    assert_eq!(reversed, want);
}
