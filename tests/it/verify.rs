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
    brute_force, smt_queries, verify, z3_available, Confirmation, QueryKind, Solver, SolverAnswer,
    Verdict, VerifyError,
};
use std::process::Command;
use std::time::Duration;

fn load(name: &str) -> (Spec, Region) {
    let spec = load_spec(name);
    let region = corners::region::generate(&spec).expect("generates");
    (spec, region)
}

fn load_spec(name: &str) -> Spec {
    let path = format!("examples/{name}.corners");
    let src = std::fs::read_to_string(&path).expect("example");
    corners::lang::parse(&src, &path).expect("parses")
}

fn z3() -> bool {
    crate::tools::available("z3", z3_available(), ".ci/verify-deps.sh")
}

const TIMEOUT: Duration = Duration::from_secs(20);

#[test]
fn smt_of_figure1() {
    let (spec, region) = load("figure1");
    let q = smt_queries(&spec, &region).expect("encodes");
    // Soundness per cell and piece, then completeness per clause and cell.
    let first = q.iter().position(|q| q.kind == QueryKind::Completeness);
    assert!(first.is_some_and(|i| i > 0), "both directions");
    assert!(q[first.unwrap_or(0)..]
        .iter()
        .all(|q| q.kind == QueryKind::Completeness));
    insta::assert_snapshot!("figure1_soundness", joined(&q, QueryKind::Soundness));
    insta::assert_snapshot!("figure1_completeness", joined(&q, QueryKind::Completeness));
}

/// Every query of direction `kind`, one after the other, each followed by its witness query.
fn joined(q: &[corners::verify::SmtQuery], kind: QueryKind) -> String {
    q.iter()
        .filter(|q| q.kind == kind)
        .flat_map(|q| std::iter::once(q).chain(q.witness.as_deref()))
        .map(|q| q.smt2.as_str())
        .collect::<Vec<_>>()
        .join("\n")
}

#[test]
fn smt_of_acasx() {
    let (spec, region) = load("acasx");
    let q = smt_queries(&spec, &region).expect("encodes");
    insta::assert_snapshot!("acasx_soundness", joined(&q, QueryKind::Soundness));
    insta::assert_snapshot!("acasx_completeness", joined(&q, QueryKind::Completeness));
}

#[test]
fn radicals_get_auxiliaries() {
    // A hexagon has sqrt(3) in its vertices, the trajectory too: one auxiliary s > 0 with
    // s*s = 3 for both (its sign shown exactly, so no guard).
    let spec = corners::lang::parse(
        "vehicle regular(6, 1)\ntrajectory\n    y = sqrt(3)*x^2 for 0 <= x <= 1\n",
        "hex",
    )
    .expect("parses");
    let region = corners::region::generate(&spec).expect("generates");
    let q = smt_queries(&spec, &region).expect("encodes");
    for q in &q {
        assert!(
            q.smt2
                .contains("(assert (and (> k_sqrt1 0.0) (= (* k_sqrt1 k_sqrt1) 3.0)))"),
            "{}",
            q.smt2
        );
        assert!(
            !q.smt2.contains("k_sqrt2") && !q.smt2.contains("(ite "),
            "{}",
            q.smt2
        );
    }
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
        assert_eq!(
            r.outcomes.len(),
            smt_queries(&spec, &region).expect("encodes").len()
        );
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
        let o = r
            .outcomes
            .iter()
            .find(|o| matches!(o.answer, SolverAnswer::Sat { .. }))
            .expect("a model");
        assert_eq!(o.kind, QueryKind::Soundness);
        // It really is missed: the broken formula says safe, the implicit formulation unsafe
        // (the model may lie on the boundary of P: closed, so depth 0 counts), and the
        // complete formula says unsafe.
        assert_eq!(o.formula, Some(false), "{name}: {r}");
        assert!(
            matches!(o.exact, Some(Confirmation::Confirmed(_))),
            "{name}: the missed point is confirmed exactly: {r}"
        );
        assert!(!r.to_string().contains("on the boundary"), "{r}");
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
    assert!(
        matches!(o.exact, Some(Confirmation::Confirmed(_))),
        "the false alarm is confirmed exactly: {r}"
    );
}

/// `corners verify examples/NAME.corners --formula F.json --timeout 20 EXTRA..`, the formula
/// `f` written to `DIR/NAME-TAG.json`: exit code, standard output, standard error.
pub(crate) fn verify_formula(
    dir: &std::path::Path,
    name: &str,
    tag: &str,
    f: Formula,
    extra: &[&str],
) -> (i32, String, String) {
    let file = corners::load::FormulaFile {
        params: Vec::new(),
        formula: f,
    };
    let path = dir.join(format!("{name}-{tag}.json"));
    std::fs::write(&path, serde_json::to_string(&file).expect("json")).expect("writes");
    let spec = format!("examples/{name}.corners");
    let json = path.display().to_string();
    let mut args = vec![spec.as_str(), "--formula", &json, "--timeout", "20"];
    args.extend_from_slice(extra);
    cli(&args)
}

/// `corners verify ARGS`: exit code, standard output, standard error.
pub(crate) fn cli(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_corners"))
        .arg("verify")
        .args(args)
        .output()
        .expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8_lossy(&out.stdout).into_owned(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

#[test]
fn bad_timeouts_are_errors_not_panics() {
    for t in ["1e20", "-1", "NaN", "0", "inf"] {
        let (code, _, err) = cli(&["examples/figure1.corners", "--timeout", t]);
        assert_eq!(code, 1, "--timeout {t}: {err}");
        assert!(
            err.contains("--timeout") && !err.contains("panicked"),
            "{t}: {err}"
        );
    }
}

#[test]
fn options_come_before_the_logic() {
    let (spec, region) = load("figure1");
    for q in smt_queries(&spec, &region).expect("encodes") {
        let opt = q
            .smt2
            .find("(set-option :produce-models true)")
            .expect("option");
        let logic = q.smt2.find("(set-logic").expect("logic");
        assert!(opt < logic, "{}", q.smt2);
    }
}

#[test]
fn exit_codes_say_whether_everything_was_proved() {
    if !z3() {
        return;
    }
    let (code, out, _) = cli(&["examples/figure1.corners", "--timeout", "20"]);
    assert_eq!(code, 0, "{out}");
    assert!(out.starts_with("verified\n"), "{out}");
    // Unknown (a timeout far too short to finish) exits 1 and says which query.
    let (code, out, err) = cli(&["examples/acasx.corners", "--timeout", "0.001"]);
    assert_eq!(code, 1, "{out}");
    assert!(
        out.starts_with("unknown (") && out.contains("timeout"),
        "{out}"
    );
    assert!(
        err.contains("not verified:") && err.contains("timeout"),
        "{err}"
    );
}

#[test]
fn every_installed_solver_runs() {
    let (spec, region) = load("figure1");
    for solver in [Solver::Cvc5, Solver::Yices] {
        if !crate::tools::available(solver.name(), solver.available(), ".ci/verify-deps.sh") {
            continue;
        }
        let r = verify(&spec, &region, solver, TIMEOUT).expect("runs");
        assert!(r.proved_in(QueryKind::Soundness), "{}: {r}", solver.name());
        assert!(r.proved(), "{}: {r}", solver.name());
        if solver == Solver::Yices {
            // No quantifiers: completeness is proved by the quantifier-free witness queries
            // alone (the quantified fallback is never run by yices).
            assert!(
                r.outcomes
                    .iter()
                    .filter(|o| o.kind == QueryKind::Completeness)
                    .all(|o| o.method == "witnesses"),
                "{r}"
            );
        }
    }
    if !z3() {
        return;
    }
    let (code, out, _) = cli(&[
        "examples/figure1.corners",
        "--solver",
        "all",
        "--timeout",
        "20",
    ]);
    assert!(out.contains("soundness: proved by z3"), "{out}");
    assert!(out.contains("completeness: proved by z3"), "{out}");
    assert_eq!(code, 0, "{out}");
}

#[test]
fn quartic_transition_points_are_exact() {
    // 8t^3 - 4t = 0 at a = b = 1: the transition points 0 and -+sqrt(2)/2, exactly (once a
    // bisected float, and z3 found the real missed point (0, 1/4 - 3e-123)).
    let path = "examples/quartic_symbolic.corners";
    let src = std::fs::read_to_string(path).expect("example");
    let spec = corners::lang::parse(&src, path).expect("parses");
    let spec = spec
        .instantiate(&[("a".into(), Expr::int(1)), ("b".into(), Expr::int(1))])
        .expect("sets a, b");
    let region = corners::region::generate(&spec).expect("generates");
    let text = region.formula.to_string();
    assert!(text.contains("sqrt(2)/2") && !text.contains("e-"), "{text}");
    if !z3() {
        return;
    }
    let r = verify(&spec, &region, Solver::Z3, TIMEOUT).expect("runs");
    assert!(r.proved_in(QueryKind::Soundness), "soundness: {r}");
    assert!(
        !matches!(r.verdict, Verdict::Counterexample { .. }),
        "no counterexample: {r}"
    );
}

/// A deliberately wrong (or equivalent) formula.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Mutation {
    /// The `k`-th non-strict relation of the clause structure made strict.
    Strict(usize),
    /// The `k`-th top-level clause dropped (the last ones are notches).
    Drop(usize),
    /// The `k`-th number of a relation changed by 1e-3.
    Shift(usize),
    /// The `k`-th piecewise guard negated.
    Negate(usize),
}

fn mutate_expr(e: &Expr, m: Mutation, k: &mut usize) -> Expr {
    match (e, m) {
        (Expr::Num(q), Mutation::Shift(_)) => {
            let hit = *k == 0;
            *k = k.wrapping_sub(1);
            if hit {
                Expr::num(q.clone() + corners::expr::Rational::new(1.into(), 1000.into()))
            } else {
                e.clone()
            }
        }
        (Expr::Add(ts), _) => Expr::Add(ts.iter().map(|t| mutate_expr(t, m, k)).collect()),
        (Expr::Mul(ts), _) => Expr::Mul(ts.iter().map(|t| mutate_expr(t, m, k)).collect()),
        (Expr::Pow(b, x), _) => Expr::Pow(Box::new(mutate_expr(b, m, k)), x.clone()),
        (Expr::Piecewise(bs), _) => Expr::Piecewise(
            bs.iter()
                .map(|(v, c)| {
                    let c = match (m, c) {
                        (Mutation::Negate(_), Formula::Rel(..)) => {
                            let hit = *k == 0;
                            *k = k.wrapping_sub(1);
                            if hit {
                                c.clone().not()
                            } else {
                                c.clone()
                            }
                        }
                        _ => c.clone(),
                    };
                    (mutate_expr(v, m, k), c)
                })
                .collect(),
        ),
        _ => e.clone(),
    }
}

fn mutate(f: &Formula, m: Mutation, k: &mut usize) -> Formula {
    use corners::expr::Rel;
    match f {
        Formula::Rel(a, r, b) => {
            let (a, b) = (mutate_expr(a, m, k), mutate_expr(b, m, k));
            let r = match (m, r) {
                (Mutation::Strict(_), Rel::Le | Rel::Ge) => {
                    let hit = *k == 0;
                    *k = k.wrapping_sub(1);
                    match (hit, r) {
                        (true, Rel::Le) => Rel::Lt,
                        (true, _) => Rel::Gt,
                        _ => *r,
                    }
                }
                _ => *r,
            };
            Formula::Rel(a, r, b)
        }
        Formula::And(ps) => Formula::And(ps.iter().map(|p| mutate(p, m, k)).collect()),
        Formula::Or(ps) => Formula::Or(ps.iter().map(|p| mutate(p, m, k)).collect()),
        Formula::Not(p) => Formula::Not(Box::new(mutate(p, m, k))),
        _ => f.clone(),
    }
}

pub(crate) fn mutant(region: &Region, m: Mutation) -> Option<Formula> {
    let Formula::Or(cs) = &region.formula else {
        return None;
    };
    let f = match m {
        Mutation::Drop(i) => {
            let mut cs = cs.clone();
            (i < cs.len()).then(|| cs.remove(i))?;
            Formula::Or(cs)
        }
        Mutation::Strict(i) | Mutation::Shift(i) | Mutation::Negate(i) => {
            let mut k = i;
            let f = mutate(&region.formula, m, &mut k);
            (f != region.formula).then_some(f)?
        }
    };
    Some(f)
}

#[test]
fn mutants_are_refuted_with_confirmed_counterexamples() {
    if !z3() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("corners-mutants-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (mut refuted, mut equivalent) = (Vec::new(), Vec::new());
    for name in ["figure1", "acasx", "asymmetric", "xofy"] {
        let (_, region) = load(name);
        let n = match &region.formula {
            Formula::Or(cs) => cs.len(),
            _ => 1,
        };
        let ms = [
            Mutation::Strict(0),
            Mutation::Strict(2),
            Mutation::Strict(3),
            Mutation::Drop(0),
            Mutation::Drop(1),
            Mutation::Drop(n - 1),
            Mutation::Shift(0),
            Mutation::Shift(2),
            Mutation::Shift(5),
            Mutation::Negate(0),
            Mutation::Negate(1),
        ];
        for m in ms {
            let Some(f) = mutant(&region, m) else {
                continue;
            };
            let (code, out, err) = verify_formula(&dir, name, &format!("{m:?}"), f, &[]);
            if code == 0 {
                assert!(out.starts_with("verified\n"), "{name} {m:?}: {out}");
                equivalent.push(format!("{name} {m:?}"));
                continue;
            }
            // Wrong: a counterexample that exact arithmetic confirms; never unknown.
            assert!(
                out.starts_with("counterexample: ")
                    && out.contains("(confirmed in exact arithmetic)"),
                "{name} {m:?}: exit {code}\n{out}{err}"
            );
            refuted.push(format!("{name} {m:?}"));
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
    mutant_tally(
        "mutants",
        &refuted,
        "equivalent (verified)",
        &equivalent,
        20,
    );
}

/// Prints how many mutants were refuted and how many were not (`others`, what they were),
/// and asserts at least `at_least` were refuted.
pub(crate) fn mutant_tally(
    what: &str,
    refuted: &[String],
    others_are: &str,
    others: &[String],
    at_least: usize,
) {
    crate::tools::notice(&format!(
        "{what}: {} refuted, {} {others_are}: {others:?}",
        refuted.len(),
        others.len()
    ));
    assert!(
        refuted.len() >= at_least,
        "only {} refuted: {refuted:?}",
        refuted.len()
    );
}

/// Every polynomial and radical example (the quartic at a = b = 1), and the symbolic ACAS X for
/// every admissible c, b, w, h > 0: both directions proved, every query `unsat`, each
/// completeness query saying how (the witnesses, or nlqsat).
#[test]
fn every_algebraic_example_verifies() {
    if !z3() {
        return;
    }
    let quartic = [("a", 1), ("b", 1)];
    for (name, sets) in [
        ("figure1", &[][..]),
        ("acasx", &[]),
        ("asymmetric", &[]),
        ("xofy", &[]),
        ("acasx_symbolic", &[]),
        ("uav", &[]),
        ("dubins", &[]),
        ("quartic_symbolic", &quartic[..]),
    ] {
        let spec = load_spec(name);
        let sets: Vec<(String, Expr)> = sets
            .iter()
            .map(|(k, v)| (k.to_string(), Expr::int(*v)))
            .collect();
        let spec = spec.instantiate(&sets).expect("sets");
        let region = corners::region::generate(&spec).expect("generates");
        let r = verify(&spec, &region, Solver::Z3, Duration::from_secs(60)).expect("runs");
        for kind in [QueryKind::Soundness, QueryKind::Completeness] {
            assert!(r.proved_in(kind), "{name} {}: {r}", kind.name());
        }
        assert!(r.proved() && r.to_string().starts_with("verified\n"), "{r}");
        for o in r
            .outcomes
            .iter()
            .filter(|o| o.kind == QueryKind::Completeness)
        {
            assert!(
                ["witnesses", "nlqsat", "witnesses and nlqsat"].contains(&o.method.as_str()),
                "{name} [{}]: {:?}",
                o.case,
                o.method
            );
        }
        let text = r.to_string();
        assert!(text.contains("unsat by "), "{text}");
    }
}

/// The curved examples' completeness is proved by the witnesses alone (each cell's
/// quantifier-free query `unsat`), which nlqsat could not do within a minute.
#[test]
fn curved_completeness_by_witnesses() {
    if !z3() {
        return;
    }
    for name in ["uav", "dubins"] {
        let (spec, region) = load(name);
        let q = smt_queries(&spec, &region).expect("encodes");
        let complete: Vec<_> = q
            .iter()
            .filter(|q| q.kind == QueryKind::Completeness)
            .collect();
        assert!(complete.len() > 10, "{name}: split in cells");
        for q in complete {
            let w = q.witness.as_ref().expect("a witness query");
            assert!(!w.smt2.contains("(forall ") && w.smt2.contains("(set-logic QF_NRA)"));
            let a =
                corners::verify::run_solver(w, Solver::Z3, Duration::from_secs(60)).expect("runs");
            assert_eq!(a, SolverAnswer::Unsat, "{name} [{}]", w.case);
        }
    }
}

/// Wrong formulas for the curved examples, through `--formula`: each refuted with a
/// counterexample that exact arithmetic confirms.
#[test]
fn curved_mutants_are_refuted() {
    if !z3() {
        return;
    }
    let dir = std::env::temp_dir().join(format!("corners-curved-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    for (name, ms) in [
        (
            "uav",
            [Mutation::Drop(0), Mutation::Drop(1), Mutation::Shift(0)],
        ),
        (
            "dubins",
            [Mutation::Drop(0), Mutation::Drop(2), Mutation::Shift(1)],
        ),
    ] {
        let (_, region) = load(name);
        for m in ms {
            let f = mutant(&region, m).expect("a mutant");
            let (code, out, err) = verify_formula(&dir, name, &format!("{m:?}"), f, &[]);
            assert_eq!(code, 1, "{name} {m:?}: {out}{err}");
            assert!(
                out.starts_with("counterexample: ")
                    && out.contains("(confirmed in exact arithmetic)"),
                "{name} {m:?}: exit {code}\n{out}{err}"
            );
        }
    }
    let _ = std::fs::remove_dir_all(&dir);
}

/// The witnesses rely on each piece being defined (so continuous) on its whole domain, and
/// their query proves that too: with the UAV arc `sqrt(100 - x^2)` given the domain
/// `5 <= x <= 11` (where it is undefined past 10) and the region left as generated, no witness
/// query is `unsat` (its auxiliary for the arc's value could take any value there).
#[test]
fn witnesses_need_the_pieces_defined_on_their_domains() {
    if !z3() {
        return;
    }
    let (mut spec, region) = load("uav");
    spec.pieces[0].hi = Some(corners::lang::Bound {
        value: Expr::int(11),
        inclusive: true,
    });
    let q = smt_queries(&spec, &region).expect("encodes");
    let complete: Vec<_> = q
        .iter()
        .filter(|q| q.kind == QueryKind::Completeness)
        .collect();
    for q in complete.iter().take(4) {
        let w = q.witness.as_ref().expect("a witness query");
        assert!(w.smt2.contains("(<= w_u1 11.0)"), "{}", w.smt2);
        let a = corners::verify::run_solver(w, Solver::Z3, TIMEOUT).expect("runs");
        assert!(matches!(a, SolverAnswer::Sat { .. }), "[{}]: {a:?}", w.case);
    }
}
