//! Sign determination with preprocessed facts: bounds through other symbols, the cache that
//! follows the facts, contradictions, and expressions deep enough to expose any blow-up.

use crate::build::{n, rel, s};
use corners_expr::{Assumptions, Expr, Formula, Func, Rel, Sign};

/// `R > 0`, `0 < theta < pi/2`, `0 < p < R*cos(theta)`, `b < p`.
fn arc_facts() -> Assumptions {
    Assumptions::new()
        .with(rel(s("R"), Rel::Gt, n(0)))
        .with(rel(s("theta"), Rel::Gt, n(0)))
        .with(rel(s("theta"), Rel::Lt, Expr::Pi / n(2)))
        .with(rel(s("p"), Rel::Gt, n(0)))
        .with(rel(s("p"), Rel::Lt, s("R") * s("theta").apply(Func::Cos)))
        .with(rel(s("b"), Rel::Lt, s("p")))
}

#[test]
fn bounds_through_other_symbols_and_functions() {
    use Sign::*;
    let a = arc_facts();
    let th = || s("theta");
    let rc = || s("R") * th().apply(Func::Cos);
    let table = vec![
        (rc(), Positive),
        (rc() - s("p"), Positive),
        (s("p") - rc(), Negative),
        (rc() - s("b"), Unknown),
        (s("p") - s("b"), Positive),
        ((s("p") - s("b")) * s("R"), Positive),
        ((s("p") - s("b")).sqrt() + th().apply(Func::Sin), Positive),
        (
            (rc() - s("p")) * th().apply(Func::Tan) + (s("p") - s("b")).powi(2),
            Positive,
        ),
        (-(rc() - s("p")).apply(Func::Abs) - n(1), Negative),
        ((Expr::Pi / n(2) - th()).apply(Func::Sin), Positive),
        ((th() - Expr::Pi).apply(Func::Sin), Negative),
        ((s("R") + n(1)).apply(Func::Log), Positive),
        (s("b").apply(Func::Exp) - n(0), Positive),
    ];
    for (i, (e, want)) in table.into_iter().enumerate() {
        assert_eq!(a.sign(&e), want, "{i}: sign of {e}");
    }
}

#[test]
fn the_cache_follows_the_facts() {
    let mut a = Assumptions::new();
    assert_eq!(a.sign(&s("x")), Sign::Unknown);
    a.assume(rel(s("x"), Rel::Gt, n(0)));
    assert_eq!(a.sign(&s("x")), Sign::Positive);
    // Through the public field too.
    a.facts.push(rel(s("y"), Rel::Lt, -s("x")));
    assert_eq!(a.sign(&s("y")), Sign::Negative);
    a.facts.clear();
    assert_eq!(a.sign(&s("y")), Sign::Unknown);
    // Clones, equality and serialisation see the facts only.
    let b = arc_facts();
    let _ = b.sign(&s("p"));
    let c = b.clone();
    assert_eq!(b, c);
    assert_eq!(c.sign(&s("p")), Sign::Positive);
    let json = serde_json::to_string(&b).expect("serialises");
    let back: Assumptions = serde_json::from_str(&json).expect("deserialises");
    assert_eq!(back, b);
    assert_eq!(back.sign(&(s("p") - s("b"))), Sign::Positive);
    assert_eq!(
        format!("{b:?}"),
        format!("Assumptions {{ facts: {:?} }}", b.facts)
    );
}

#[test]
fn contradictions_through_differences_and_bounds() {
    let a = Assumptions::new()
        .with(rel(s("p"), Rel::Gt, s("b")))
        .with(rel(s("b"), Rel::Gt, s("p")));
    assert!(!a.is_consistent());
    let b = arc_facts().with(rel(s("p"), Rel::Gt, s("R")));
    // p < R*cos(theta) < R.
    assert!(!b
        .with(rel(s("theta"), Rel::Ge, Expr::Pi / n(2)))
        .is_consistent());
    assert!(arc_facts().is_consistent());
    let or = Assumptions::new()
        .with(rel(s("x"), Rel::Gt, n(1)))
        .with(Formula::or([
            rel(s("x"), Rel::Lt, n(0)),
            rel(s("x"), Rel::Lt, n(-3)),
        ]));
    assert!(!or.is_consistent());
    assert!(!Assumptions::new().with(Formula::False).is_consistent());
}

/// A sum of `k` nested layers `t_{i+1} = sin(t_i)*R + (p - b)*t_i + cos(theta)`.
fn nested(k: usize) -> Expr {
    let mut t = s("theta");
    for _ in 0..k {
        t = t.clone().apply(Func::Sin) * s("R")
            + (s("p") - s("b")) * t
            + s("theta").apply(Func::Cos);
    }
    t
}

#[test]
fn deep_expressions_are_decided_quickly() {
    let a = arc_facts();
    let start = std::time::Instant::now();
    for k in 1..=12 {
        // Every layer is positive: sin(t) may not be, so only the structure of the sum is
        // known; the answer must be sound, and come fast.
        let e = nested(k);
        let got = a.sign(&e);
        assert!(
            !matches!(got, Sign::Negative | Sign::NonPositive | Sign::Zero),
            "{k}: {got:?}"
        );
        let sq = e.clone().powi(2) + (s("p") - s("b"));
        assert_eq!(a.sign(&sq), Sign::Positive, "{k}");
    }
    assert!(start.elapsed().as_secs() < 20, "{:?}", start.elapsed());
}
