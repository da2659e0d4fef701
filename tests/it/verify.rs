//! `corners verify`: the emitted SMT-LIB of the papers' instances (snapshots), and, when z3 is
//! installed (`.ci/verify-deps.sh`), end-to-end verification, a dropped clause caught as a
//! real missed point, and a spurious clause caught as a real false alarm.
//!
//! Without z3 the solver tests skip loudly, or fail under `CORNERS_REQUIRE_CLIENTS=1` (see
//! `tools.rs`).

use corners::expr::{Expr, Formula};
use corners::lang::Spec;
use corners::region::Region;
use corners::verify::{
    brute_force, smt_queries, verify, z3_available, QueryKind, Solver, SolverAnswer, Verdict,
    VerifyError,
};
use std::time::Duration;

fn load(name: &str) -> (Spec, Region) {
    let path = format!("examples/{name}.corners");
    let src = std::fs::read_to_string(&path).expect("example");
    let spec = corners::lang::parse(&src, &path).expect("parses");
    let region = corners::region::generate(&spec).expect("generates");
    (spec, region)
}

fn z3() -> bool {
    crate::tools::available("z3", z3_available(), ".ci/verify-deps.sh")
}

const TIMEOUT: Duration = Duration::from_secs(20);

#[test]
fn smt_of_figure1() {
    let (spec, region) = load("figure1");
    let q = smt_queries(&spec, &region).expect("encodes");
    assert_eq!(q.len(), 2);
    assert_eq!(
        (q[0].kind, q[1].kind),
        (QueryKind::Soundness, QueryKind::Completeness)
    );
    insta::assert_snapshot!("figure1_soundness", q[0].smt2);
    insta::assert_snapshot!("figure1_completeness", q[1].smt2);
}

#[test]
fn smt_of_acasx() {
    let (spec, region) = load("acasx");
    let q = smt_queries(&spec, &region).expect("encodes");
    insta::assert_snapshot!("acasx_soundness", q[0].smt2);
    insta::assert_snapshot!("acasx_completeness", q[1].smt2);
}

#[test]
fn radicals_get_auxiliaries() {
    // A hexagon has sqrt(3) in its vertices: an auxiliary s >= 0 with s*s = 3.
    let spec = corners::lang::parse(
        "vehicle regular(6, 1)\ntrajectory\n    y = x^2 for 0 <= x <= 1\n",
        "hex",
    )
    .expect("parses");
    let region = corners::region::generate(&spec).expect("generates");
    let q = smt_queries(&spec, &region).expect("encodes");
    assert!(
        q[0].smt2.contains("(= (* a_sqrt1 a_sqrt1) 3.0)"),
        "{}",
        q[0].smt2
    );
    // z3 5.4 does not settle this one within seconds (the algebraic constant doubles the
    // degrees nlsat works with); whatever it answers, it must not be a counterexample.
    if z3() {
        let r = verify(&spec, &region, Solver::Z3, Duration::from_secs(2)).expect("runs");
        assert!(
            matches!(r.verdict, Verdict::Verified | Verdict::Unknown(_)),
            "{r}"
        );
    }
}

#[test]
fn transcendental_is_unsupported() {
    let path = "examples/transcendental.corners";
    let src = std::fs::read_to_string(path).expect("example");
    let spec = corners::lang::parse(&src, path).expect("parses");
    let spec = spec
        .instantiate(&[("a".into(), Expr::int(1))])
        .expect("sets a");
    let region = corners::region::generate(&spec).expect("generates");
    let e = smt_queries(&spec, &region).expect_err("sin is not NRA");
    assert!(matches!(e, VerifyError::Unsupported(_)));
    // The formula meets `pi` (the domain end 2*pi) or `sin` first.
    let msg = e.to_string();
    assert!(
        ["unsupported for SMT: sin", "unsupported for SMT: pi"].contains(&msg.as_str()),
        "{msg}"
    );
}

#[test]
fn figure1_and_acasx_are_verified() {
    if !z3() {
        return;
    }
    for name in ["figure1", "acasx"] {
        let (spec, region) = load(name);
        let r = verify(&spec, &region, Solver::Z3, TIMEOUT).expect("runs");
        assert_eq!(r.verdict, Verdict::Verified, "{name}: {r}");
        assert!(r.to_string().starts_with("verified\n"));
        assert_eq!(r.outcomes.len(), 2);
    }
}

/// `region` with its formula's top-level clauses replaced by `f(clauses)`.
fn with_clauses(region: &Region, f: impl FnOnce(&mut Vec<Formula>)) -> Region {
    let Formula::Or(cs) = &region.formula else {
        panic!("a disjunction of clauses")
    };
    let mut cs = cs.clone();
    f(&mut cs);
    Region {
        formula: Formula::or(cs),
        ..region.clone()
    }
}

#[test]
fn a_dropped_clause_is_a_real_missed_point() {
    if !z3() {
        return;
    }
    for name in ["figure1", "acasx"] {
        let (spec, region) = load(name);
        // Drop the band of the first piece (the clause the region needs most).
        let broken = with_clauses(&region, |cs| {
            cs.remove(0);
        });
        let r = verify(&spec, &broken, Solver::Z3, TIMEOUT).expect("runs");
        let Verdict::Counterexample { xo, yo } = r.verdict else {
            panic!("{name}: no counterexample: {r}")
        };
        assert!(r.to_string().starts_with("counterexample: xo="), "{r}");
        let o = &r.outcomes[0];
        assert_eq!(o.kind, QueryKind::Soundness);
        assert!(matches!(o.answer, SolverAnswer::Sat { .. }));
        // It really is missed: the broken formula says safe, the implicit formulation unsafe
        // (the model may lie on the boundary of P: closed, so depth 0 counts), and the
        // complete formula says unsafe.
        assert_eq!(o.formula, Some(false), "{name}: {r}");
        let brute = brute_force(&spec, &region, xo, yo, 200_000);
        assert!(
            brute.depth > -1e-6,
            "{name}: brute force says safe at ({xo}, {yo}): {r}"
        );
        let env = [("xo", xo), ("yo", yo)];
        let near = [
            (0.0, 0.0),
            (1e-7, 0.0),
            (-1e-7, 0.0),
            (0.0, 1e-7),
            (0.0, -1e-7),
        ];
        assert!(
            near.iter().any(|(dx, dy)| region
                .formula
                .eval(&[("xo", xo + dx), ("yo", yo + dy)])
                .unwrap_or(false)),
            "{name}: the full formula says safe at ({xo}, {yo}): {:?}",
            region.formula.eval(&env)
        );
    }
}

#[test]
fn a_spurious_clause_is_a_real_false_alarm() {
    if !z3() {
        return;
    }
    let (spec, region) = load("figure1");
    // A box far from the trajectory: 100 <= xo <= 101, 100 <= yo <= 101.
    let (x, y) = (Expr::sym("xo"), Expr::sym("yo"));
    let bogus = Formula::and([
        Formula::rel(x.clone(), corners::expr::Rel::Ge, Expr::int(100)),
        Formula::rel(x, corners::expr::Rel::Le, Expr::int(101)),
        Formula::rel(y.clone(), corners::expr::Rel::Ge, Expr::int(100)),
        Formula::rel(y, corners::expr::Rel::Le, Expr::int(101)),
    ]);
    let broken = with_clauses(&region, |cs| cs.push(bogus));
    let r = verify(&spec, &broken, Solver::Z3, TIMEOUT).expect("runs");
    let Verdict::Counterexample { xo, yo } = r.verdict else {
        panic!("no counterexample: {r}")
    };
    let o = r.outcomes.last().expect("an outcome");
    assert_eq!(o.kind, QueryKind::Completeness, "{r}");
    assert_eq!(o.formula, Some(true));
    assert!(
        (100.0..=101.0).contains(&xo) && (100.0..=101.0).contains(&yo),
        "{r}"
    );
    assert!(
        brute_force(&spec, &region, xo, yo, 100_000).is_safe(1e-6),
        "{r}"
    );
    assert!(r.to_string().contains("brute force there: safe"), "{r}");
}
