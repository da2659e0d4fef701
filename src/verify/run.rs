//! Running the queries: each completeness cell first by its witnesses, then by the
//! quantified query (clause by clause, then split), and a model checked in exact arithmetic.

use super::*;

/// `corners verify`: builds the queries ([`smt_queries`]), runs `solver` on each, and checks a model in exact
/// arithmetic ([`confirm`]), by evaluating the formula in `f64` and by brute force.
pub fn verify(
    spec: &Spec,
    region: &Region,
    solver: Solver,
    timeout: Duration,
) -> Result<VerifyReport, VerifyError> {
    let queries = smt_queries(spec, region)?;
    let mut outcomes = Vec::new();
    let mut verdict = Verdict::Verified;
    let mut refuted = Vec::new();
    for q in &queries {
        // One model is enough: running stops at the first.
        if !refuted.is_empty() {
            break;
        }
        let start = Instant::now();
        let Ran {
            answer,
            case,
            methods,
        } = run_with_parts(spec, region, q, solver, timeout, 0)?;
        let seconds = start.elapsed().as_secs_f64();
        let (mut formula, mut brute, mut exact) = (None, None, None);
        match &answer {
            SolverAnswer::Unsat => {}
            SolverAnswer::Sat { xo, yo, model } => {
                // A symbolic spec's model has parameter values the checks do not see.
                if spec.params.is_empty() {
                    formula = region.formula.eval(&[("xo", *xo), ("yo", *yo)]).ok();
                    brute = Some(brute_force(spec, region, *xo, *yo, 200_000));
                }
                exact = Some(confirm(spec, region, q.kind, model, solver, timeout));
                refuted.push(q.kind);
                if !matches!(verdict, Verdict::Counterexample { .. }) {
                    verdict = Verdict::Counterexample { xo: *xo, yo: *yo };
                }
            }
            SolverAnswer::Unknown(r) => {
                if verdict == Verdict::Verified {
                    verdict = Verdict::Unknown(format!("{} [{case}]: {r}", q.kind.name()));
                }
            }
        }
        outcomes.push(QueryOutcome {
            kind: q.kind,
            case,
            answer,
            formula,
            brute,
            exact,
            method: methods.join(" and "),
            seconds,
        });
    }
    Ok(VerifyReport {
        solver,
        outcomes,
        verdict,
    })
}

/// How many times an unknown cell is split in three ([`run_with_parts`]).
const MAX_BISECT: u32 = 2;

/// One query's answer, the case it is about, and how it was answered (`witnesses`, `nlqsat`).
pub(super) struct Ran {
    answer: SolverAnswer,
    case: String,
    methods: Vec<&'static str>,
}

impl Ran {
    fn new(answer: SolverAnswer, case: &str, methods: Vec<&'static str>) -> Ran {
        Ran {
            answer,
            case: case.to_string(),
            methods,
        }
    }
}

/// The name of the quantified method: `nlqsat` for z3, `quantified` otherwise.
fn quantified(solver: Solver) -> &'static str {
    if solver == Solver::Z3 {
        "nlqsat"
    } else {
        "quantified"
    }
}

/// Runs one query: a completeness query first by its witness query ([`SmtQuery::witness`]),
/// whose `unsat` proves it and whose model counts only when exact arithmetic confirms it a
/// false alarm ([`confirm`]); otherwise (and for soundness) the query itself.
fn run_one(
    spec: &Spec,
    region: &Region,
    q: &SmtQuery,
    solver: Solver,
    timeout: Duration,
) -> Result<(SolverAnswer, &'static str), VerifyError> {
    // What the witness query said when it proved nothing (kept for an unknown answer).
    let mut witnesses = None;
    if let Some(w) = &q.witness {
        let answer = run_solver(w, solver, timeout)?;
        let confirmed = match &answer {
            SolverAnswer::Unsat => true,
            SolverAnswer::Sat { model, .. } => {
                let kind = QueryKind::Completeness;
                let exact = confirm(spec, region, kind, model, solver, timeout);
                matches!(exact, Confirmation::Confirmed(_))
            }
            SolverAnswer::Unknown(why) => {
                witnesses = Some(why.clone());
                false
            }
        };
        if confirmed {
            return Ok((answer, "witnesses"));
        }
        witnesses.get_or_insert_with(|| "a point no certificate covers".into());
    }
    let method = match q.kind {
        QueryKind::Completeness => quantified(solver),
        QueryKind::Soundness => "",
    };
    Ok(match (run_solver(q, solver, timeout)?, witnesses) {
        (SolverAnswer::Unknown(why), Some(w)) => (
            SolverAnswer::Unknown(format!("{why}; witnesses: {w}")),
            method,
        ),
        (answer, _) => (answer, method),
    })
}

/// Adds `m` to `methods` once.
fn add(methods: &mut Vec<&'static str>, m: &'static str) {
    if !m.is_empty() && !methods.contains(&m) {
        methods.push(m);
    }
}

/// Runs `q` ([`run_one`]); when it has no answer, its [`SmtQuery::parts`] one by one (proved
/// when every part is), then, still open, its cell split in three ([`smt::bisect`], proved
/// when every third is); refuted by any model.
pub(super) fn run_with_parts(
    spec: &Spec,
    region: &Region,
    q: &SmtQuery,
    solver: Solver,
    timeout: Duration,
    depth: u32,
) -> Result<Ran, VerifyError> {
    let (answer, method) = run_one(spec, region, q, solver, timeout)?;
    let mut methods = Vec::new();
    add(&mut methods, method);
    let SolverAnswer::Unknown(why) = &answer else {
        return Ok(Ran::new(answer, &q.case, methods));
    };
    // A query the solver cannot take (yices: quantifiers) is not split either.
    if why.starts_with("not run") {
        return Ok(Ran::new(answer, &q.case, methods));
    }
    let mut open = Vec::new();
    for p in &q.parts {
        let (answer, method) = run_one(spec, region, p, solver, timeout)?;
        match answer {
            SolverAnswer::Unsat => add(&mut methods, method),
            SolverAnswer::Unknown(r) => open.push(format!("{}: {r}", p.case)),
            sat => return Ok(Ran::new(sat, &p.case, vec![method])),
        }
    }
    if open.is_empty() && !q.parts.is_empty() {
        let case = format!("{} (clause by clause, {} queries)", q.case, q.parts.len());
        return Ok(Ran::new(SolverAnswer::Unsat, &case, methods));
    }
    // Still open: a bounded cell split in three, each part whole (MAX_BISECT times at most).
    let mut split = None;
    if let Some(sub) = (depth < MAX_BISECT)
        .then(|| smt::bisect(spec, region, q))
        .flatten()
    {
        let mut still = Vec::new();
        for p in &sub {
            let ran = run_with_parts(spec, region, p, solver, timeout, depth + 1)?;
            match ran.answer {
                SolverAnswer::Unsat => ran.methods.iter().for_each(|m| add(&mut methods, m)),
                SolverAnswer::Unknown(r) => still.push(format!("{}: {r}", ran.case)),
                SolverAnswer::Sat { .. } => return Ok(ran),
            }
        }
        if still.is_empty() {
            let case = format!("{} (split in {} cells)", q.case, sub.len());
            return Ok(Ran::new(SolverAnswer::Unsat, &case, methods));
        }
        split = Some(still.join(", "));
    }
    let mut reason = why.clone();
    if !open.is_empty() {
        reason.push_str(&format!("; clause by clause: {}", open.join(", ")));
    }
    if let Some(s) = split {
        reason.push_str(&format!("; split: {s}"));
    }
    Ok(Ran::new(SolverAnswer::Unknown(reason), &q.case, Vec::new()))
}

/// [`verify`] with each installed solver; an error when none is installed.
pub fn verify_all(
    spec: &Spec,
    region: &Region,
    timeout: Duration,
) -> Result<MultiReport, VerifyError> {
    let installed: Vec<Solver> = Solver::ALL.into_iter().filter(|s| s.available()).collect();
    if installed.is_empty() {
        return Err(VerifyError::Solver(
            "no solver installed (z3, cvc5 or yices: see .ci/verify-deps.sh)".into(),
        ));
    }
    let reports = installed
        .into_iter()
        .map(|s| verify(spec, region, s, timeout))
        .collect::<Result<_, _>>()?;
    Ok(MultiReport { reports })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A model of the witness query proves nothing: at (1000, 1000), which the formula calls
    /// safe, exact arithmetic refutes it as a false alarm, and the quantified query decides.
    #[test]
    fn a_witness_model_is_not_a_counterexample() {
        if !z3_available() {
            assert!(
                std::env::var_os("CORNERS_REQUIRE_CLIENTS").is_none(),
                "z3 is required (CORNERS_REQUIRE_CLIENTS)"
            );
            eprintln!("SKIPPED: z3 not installed (.ci/verify-deps.sh)");
            return;
        }
        let src = "vehicle rectangle(4, 2)\ntrajectory\n    y = -2*x for 0 <= x <= 5\n";
        let spec = crate::lang::parse(src, "s").expect("parses");
        let region = crate::region::generate(&spec).expect("generates");
        let queries = smt_queries(&spec, &region).expect("encodes");
        let mut q = queries
            .into_iter()
            .find(|q| q.kind == QueryKind::Completeness)
            .expect("a completeness query");
        let w = q.witness.as_mut().expect("a witness query");
        w.smt2 = "(set-option :produce-models true)\n(set-logic QF_NRA)\n\
                  (declare-const xo Real)\n(declare-const yo Real)\n\
                  (assert (= xo 1000.0))\n(assert (= yo 1000.0))\n\
                  (check-sat)\n(get-value (xo yo))\n(exit)\n"
            .into();
        let timeout = Duration::from_secs(20);
        let ran = run_with_parts(&spec, &region, &q, Solver::Z3, timeout, 0).expect("runs");
        assert_eq!(ran.answer, SolverAnswer::Unsat, "{}", ran.case);
        assert_eq!(ran.methods, ["nlqsat"]);
    }
}
