//! Sign determination, implication and consistency under assumptions; interval enclosures.

use crate::build::{n, rel, s};
use corners_expr::{Assumptions, Expr, Formula, Func, Interval, Rel, Sign};

/// The paper's parameters: c > 0, b > 0, b < p, w > 0, h > 0, 0 < theta < pi/2, R >= 1, z >= 0.
fn paper_facts() -> Assumptions {
    let mut a = Assumptions::new();
    for f in [
        rel(s("c"), Rel::Gt, n(0)),
        rel(s("b"), Rel::Gt, n(0)),
        rel(s("b"), Rel::Lt, s("p")),
        rel(s("w"), Rel::Gt, n(0)),
        rel(s("h"), Rel::Gt, n(0)),
        rel(s("theta"), Rel::Gt, n(0)),
        rel(s("theta"), Rel::Lt, Expr::Pi / n(2)),
        rel(s("R"), Rel::Ge, n(1)),
        rel(s("z"), Rel::Ge, n(0)),
    ] {
        a.assume(f);
    }
    a
}

#[test]
fn signs_under_the_papers_assumptions() {
    use Func::*;
    use Sign::*;
    let a = paper_facts();
    let th = || s("theta");
    let table = vec![
        (n(3), Positive),
        (Expr::rat(-1, 2), Negative),
        (n(0), Zero),
        (Expr::Pi, Positive),
        (s("c"), Positive),
        (s("z"), NonNegative),
        (s("q"), Unknown),
        (s("p"), Positive),
        (s("p") - s("b"), Positive),
        (s("b") - s("p"), Negative),
        (s("p") - s("b") + s("c"), Positive),
        (s("b") * s("c") * n(2) + s("w"), Positive),
        (-(s("w") * s("h")), Negative),
        (s("q").powi(2), NonNegative),
        (s("q").powi(2) + n(1), Positive),
        (s("z").sqrt(), NonNegative),
        (s("c").sqrt(), Positive),
        (s("q").apply(Exp), Positive),
        (s("q").apply(Abs), NonNegative),
        (s("R") - n(1), NonNegative),
        (s("R").apply(Log), NonNegative),
        (th().apply(Sin), Positive),
        (th().apply(Cos), Positive),
        (th().apply(Tan), Positive),
        ((-th()).apply(Sin), Negative),
        (Expr::Pi / n(2) - th(), Positive),
        (
            s("R") * th().apply(Sin) - s("R") * th().apply(Cos) * th().apply(Tan),
            Unknown,
        ),
        (n(3).sqrt() - Expr::rat(7, 4), Negative),
        (n(2).sqrt() - Expr::rat(141, 100), Positive),
        (Expr::Pi - Expr::rat(355, 113), Negative),
        // Closer than any f64 enclosure can tell (sqrt(2) = 1.41421356237309504880168872420969807...):
        // decided exactly, a^2 against b^2 m.
        (
            n(2).sqrt()
                - Expr::num(
                    "14142135623730950488016887242097/10000000000000000000000000000000"
                        .parse()
                        .expect("a rational"),
                ),
            Negative,
        ),
        (
            Expr::num(
                "14142135623730950488016887242097/10000000000000000000000000000000"
                    .parse()
                    .expect("a rational"),
            ) - n(2).sqrt(),
            Positive,
        ),
        // Exactly zero but not syntactically: must not be called positive or negative.
        (
            (n(2).sqrt() + n(3).sqrt()).powi(2) - n(5) - n(2) * n(6).sqrt(),
            Zero,
        ),
    ];
    for (i, (e, want)) in table.into_iter().enumerate() {
        let got = a.sign(&e);
        if want == Zero {
            assert!(
                matches!(got, Zero | Unknown | NonNegative | NonPositive),
                "{i}: sign of {e} is {got:?}"
            );
        } else {
            assert_eq!(got, want, "{i}: sign of {e}");
        }
    }
}

#[test]
fn an_exactly_zero_transcendental_constant_is_never_strict() {
    let a = Assumptions::new();
    // sin(pi/7)^2 + cos(pi/7)^2 - 1 = 0, which no rule knows.
    let t = Expr::Pi / n(7);
    let e = t.clone().apply(Func::Sin).powi(2) + t.apply(Func::Cos).powi(2) - n(1);
    assert!(!e.is_zero());
    let got = a.sign(&e);
    assert!(
        !matches!(got, Sign::Positive | Sign::Negative | Sign::NonZero),
        "{got:?}"
    );
}

#[test]
fn implication_and_consistency() {
    let a = paper_facts();
    assert_eq!(a.implies(&rel(s("b"), Rel::Lt, s("p"))), Some(true));
    assert_eq!(a.implies(&rel(s("p"), Rel::Le, s("b"))), Some(false));
    assert_eq!(a.implies(&rel(s("p"), Rel::Gt, n(0))), Some(true));
    assert_eq!(a.implies(&rel(s("q"), Rel::Gt, n(0))), None);
    assert_eq!(a.implies(&rel(s("z"), Rel::Ge, n(0))), Some(true));
    assert_eq!(a.implies(&rel(s("z"), Rel::Gt, n(0))), None);
    assert_eq!(a.implies(&rel(s("theta"), Rel::Lt, n(2))), Some(true));
    assert_eq!(
        a.implies(&Formula::or([
            rel(s("q"), Rel::Gt, n(0)),
            rel(s("c"), Rel::Gt, n(0))
        ])),
        Some(true)
    );
    assert_eq!(
        a.implies(&Formula::and([
            rel(s("q"), Rel::Gt, n(0)),
            rel(s("c"), Rel::Lt, n(0))
        ])),
        Some(false)
    );
    assert!(a.is_consistent());

    let contradictory = Assumptions::new()
        .with(rel(s("x"), Rel::Gt, n(0)))
        .with(rel(s("x"), Rel::Lt, n(0)));
    assert!(!contradictory.is_consistent());
    let numeric = Assumptions::new()
        .with(rel(s("x"), Rel::Gt, n(3)))
        .with(rel(s("x"), Rel::Lt, n(1)));
    assert!(!numeric.is_consistent());
    let touching = Assumptions::new()
        .with(rel(s("x"), Rel::Ge, n(1)))
        .with(rel(s("x"), Rel::Le, n(1)));
    assert!(touching.is_consistent());
    let chained = Assumptions::new()
        .with(rel(s("a"), Rel::Gt, n(5)))
        .with(rel(s("b"), Rel::Gt, s("a")))
        .with(rel(s("b"), Rel::Lt, n(2)));
    assert!(!chained.is_consistent());
}

#[test]
fn interval_enclosures_are_sound_and_tight() {
    let none = |_: &str| None;
    let sqrt3 = n(3).sqrt().eval_interval(&none).expect("sqrt(3) encloses");
    assert!(sqrt3.lo < 3f64.sqrt() && 3f64.sqrt() < sqrt3.hi || sqrt3.contains(3f64.sqrt()));
    assert!(sqrt3.width() < 1e-14);
    let pi = Interval::pi();
    assert!(pi.lo <= std::f64::consts::PI && pi.hi > std::f64::consts::PI);

    let x = |name: &str| {
        if name == "x" {
            Interval::new(0.5, 2.0)
        } else {
            None
        }
    };
    let e = s("x").apply(Func::Log);
    let iv = e.eval_interval(&x).expect("log on a positive interval");
    assert!(iv.lo <= 0.5f64.ln() && iv.hi >= 2f64.ln());
    // Domain violations give no enclosure.
    let reach0 = |_: &str| Interval::new(-1.0, 1.0);
    assert_eq!(s("x").apply(Func::Log).eval_interval(&reach0), None);
    assert_eq!((n(1) / s("x")).eval_interval(&reach0), None);
    assert_eq!(s("x").sqrt().eval_interval(&reach0), None);
    assert_eq!(s("x").eval_interval(&none), None);
    // tan across its pole.
    let wide = |_: &str| Interval::new(1.0, 2.0);
    assert_eq!(s("x").apply(Func::Tan).eval_interval(&wide), None);
    // sin over an interval containing its maximum.
    let sin = s("x")
        .apply(Func::Sin)
        .eval_interval(&wide)
        .expect("sin encloses");
    assert_eq!(sin.hi, 1.0);
    assert!(sin.lo <= 1f64.sin() && sin.lo > 0.8);
    // cos over [1, 2] is decreasing, no extremum inside.
    let cos = s("x")
        .apply(Func::Cos)
        .eval_interval(&wide)
        .expect("cos encloses");
    assert!(cos.lo <= 2f64.cos() && cos.hi >= 1f64.cos() && cos.hi < 0.6);
    // Even powers of intervals straddling 0 start at 0.
    let sq = s("x")
        .powi(2)
        .eval_interval(&reach0)
        .expect("square encloses");
    assert_eq!(sq.lo, 0.0);
    assert!(sq.hi >= 1.0);
    // Piecewise: a decided condition selects one branch.
    let pw = Expr::piecewise([(n(5), rel(s("x"), Rel::Gt, n(3))), (n(7), Formula::True)]);
    let v = pw.eval_interval(&wide).expect("piecewise encloses");
    assert!(v.contains(7.0) && !v.contains(5.0));
}
