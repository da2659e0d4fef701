//! `corners verify SPEC`: an independent check, by an SMT solver, that the generated formula is
//! exactly the implicit formulation of DESIGN.md:
//!
//! ```text
//! unsafe(O)  <=>  exists a piece k and t in its domain:  O - c_k(t) in P
//! ```
//!
//! where `c_k(t)` is `(t, f_k(t))` for a `y = f(x)` piece and `(f_k(t), t)` for `x = f(y)`, and
//! `P` is the effective polygon (the vehicle plus the reflected obstacle, [`Region::polygon`]),
//! closed: `O - c in P` is "on the inner side of every edge, or on it".
//!
//! The equivalence `formula XOR implicit` must be unsatisfiable. The inner existential sits
//! under the XOR, so [`smt_queries`] splits it in two directions, each a list of small
//! queries that must all be `unsat`:
//!
//! - **soundness** (no missed detection): `not formula(xo, yo)` and, for one real `t`,
//!   `t in dom_k and O - c_k(t) in P`, one query per piece `k` and per *cell*. Purely
//!   existential: `QF_NRA` when the pieces are algebraic. A model is an unsafe point the
//!   formula calls safe.
//! - **completeness** (no false alarm): `formula(xo, yo)` and
//!   `forall t. not (t in dom_k and O - c_k(t) in P)` for every piece `k` (one universal
//!   quantifier over the reals per piece, `NRA`), one query per cell, with the same per clause
//!   as its [`SmtQuery::parts`] (run when the whole cell gets no answer). A model is a point
//!   the formula calls unsafe that no trajectory point reaches.
//!
//! The cells are the formula's own breakpoints: the constants its `piecewise` guards compare
//! `xo` (or `yo`) with, ordered exactly, cut the line into open intervals and points, on each
//! of which every `piecewise` is one branch (`cells.rs`); the queries have no `ite`, and the
//! cells together cover the line, so all of them `unsat` is the one unsplit query `unsat`.
//! z3 runs the existential queries with `(then simplify elim-term-ite tseitin-cnf
//! qfnra-nlsat)` and the quantified ones with `(then elim-term-ite nlqsat)`.
//!
//! Parameters are real constants constrained by their assumptions (`param c > 0`), existential
//! at the top of every query: `unsat` proves the direction for every admissible value (the
//! symbolic ACAS X spec verifies without `--set`). A model of a symbolic query is not checked
//! in exact arithmetic (its parameter values are not read).
//!
//! # Encoding
//!
//! Numbers are exact (`(/ 1.0 4.0)`); `x^n` is a product (`n <= 8`) or `(^ x n)`, `x^-n` is
//! `(/ 1.0 x^n)`; `sqrt(e)` and every rational power `e^(p/q)` get an auxiliary real `r` with
//! `r^q = e` (and `r >= 0`, guarded by `e >= 0`, for even `q`), then `r^p`; a constant `e`
//! (`sqrt(3)`) gets one auxiliary for the whole query, shared by the formula, the polygon and
//! the pieces, with its sign decided exactly (`k > 0 and k*k = 3`, no guard); `abs` and
//! `piecewise` are `ite` chains (a piecewise with no `true` branch gets a fresh unconstrained
//! value where no branch applies). Auxiliaries of the formula are existential (top level);
//! those of the trajectory are bound with `t` under the `forall`, as a premise. `pi` and the
//! transcendental functions (`sin cos tan asin acos atan exp log`) are not expressible in
//! nonlinear real arithmetic: [`smt_queries`] refuses them with
//! [`VerifyError::Unsupported`] (`unsupported for SMT: sin`).
//!
//! The files are plain SMT-LIB 2 (`set-logic`, `declare-const`, `assert`, `check-sat`,
//! `get-value (xo yo)`), readable by z3, cvc5 and yices (yices has no quantifiers).
//!
//! # Running a solver
//!
//! [`run_solver`] runs `z3`, `cvc5` or `yices-smt2` from `PATH` on one query with a time limit
//! (z3 and cvc5 without an executable: their Python modules, PyPI `z3-solver` and `cvc5`,
//! driven through `python3`; yices never on the quantified query: it has no quantifiers).
//! [`verify`] runs the queries and gives a [`VerifyReport`] with one line per query (its
//! direction, case, answer and seconds), stopping at the first model:
//!
//! - `verified`: every query is `unsat` (the only outcome `corners verify` exits 0 for);
//! - `counterexample: xo=.. yo=..`: a model, read exactly (rationals and real algebraic
//!   numbers), then confirmed or refuted in exact arithmetic ([`confirm`]) before it is
//!   reported; the formula's `f64` value and a brute-force sampling are shown beside it, for
//!   information only;
//! - `unknown (QUERY: timeout)` or `unknown (QUERY: REASON)`: the solver gave no answer.
//!
//! [`verify_all`] runs every installed solver and says which proved what.
//!
//! A real algebraic root `root_k(p)` with rational coefficients (an exact transition point of
//! degree >= 3, [`crate::expr::isolate`]) is an auxiliary `r` with `p(r) = 0` and `lo < r <
//! hi`, its isolating interval.
//!
//! ```
//! use corners::verify::{smt_queries, QueryKind};
//! let spec = corners::lang::parse("vehicle rectangle(2, 2)\ntrajectory\n    y = x for 0 <= x <= 1\n", "s").unwrap();
//! let region = corners::region::generate(&spec).unwrap();
//! let q = smt_queries(&spec, &region).unwrap();
//! assert_eq!(q[0].kind, QueryKind::Soundness);
//! let last = q.last().unwrap();
//! assert_eq!(last.kind, QueryKind::Completeness);
//! assert!(q[0].smt2.contains("(check-sat)") && last.smt2.contains("(forall ((t Real)"));
//! ```

mod brute;
mod cells;
mod certificate;
mod confirm;
mod proofs;
mod sexpr;
mod smt;
mod solver;

pub use brute::{brute_force, BruteForce};
pub use certificate::{certify, Certificate, CertificateOptions, Disagreement, ProvedCell};
pub use confirm::{confirm, Confirmation};
pub use proofs::{write_proofs, ProofEntry};
pub use sexpr::ModelValue;
use smt::point_query;
pub use smt::{emit, smt_queries};
pub use solver::{run_solver, z3_available};

use crate::expr::{Expr, Formula, Func, Rational, Rel};
use crate::lang::{Axis, Spec};
use crate::region::Region;
use std::fmt::{self, Write as _};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Why a spec cannot be verified, or the solver could not be run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum VerifyError {
    /// The formula or the trajectory uses something nonlinear real arithmetic cannot express.
    #[error("unsupported for SMT: {0}")]
    Unsupported(String),
    /// A parameter (or another symbol) has no value.
    #[error("the symbol `{0}` has no value: set every parameter with --set")]
    Unset(String),
    /// The solver could not be started or failed.
    #[error("solver: {0}")]
    Solver(String),
    /// Writing the `.smt2` files failed.
    #[error("{0}")]
    Io(String),
    /// The interval certificate cannot be run as asked (its window, its delta, its polygon).
    #[error("certificate: {0}")]
    Certificate(String),
}

/// Which half of the equivalence a query checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum QueryKind {
    /// `not formula and exists t: hit` (a model is a missed detection).
    Soundness,
    /// `formula and forall t: not hit` (a model is a false alarm).
    Completeness,
}

impl QueryKind {
    /// `soundness` or `completeness`.
    pub fn name(self) -> &'static str {
        match self {
            QueryKind::Soundness => "soundness",
            QueryKind::Completeness => "completeness",
        }
    }

    /// What a model of the query means.
    pub fn meaning(self) -> &'static str {
        match self {
            QueryKind::Soundness => "missed detection: the formula says safe, the point is unsafe",
            QueryKind::Completeness => {
                "false alarm: the formula says unsafe, no trajectory point reaches the point"
            }
        }
    }
}

/// One SMT-LIB 2 query; `unsat` is the good answer.
#[derive(Clone, Debug, PartialEq)]
pub struct SmtQuery {
    /// Which half it checks.
    pub kind: QueryKind,
    /// The case it covers: `piece 1, 4 < xo < 6`, `clause 2, xo = 4`.
    pub case: String,
    /// The same obligation split per clause: all `unsat` proves it where this query has no
    /// answer (empty for most queries).
    pub parts: Vec<SmtQuery>,
    /// A completeness query's cell and resolved formula (to split an unknown cell further).
    pub(crate) cell: Option<Box<smt::Refinable>>,
    /// The SMT-LIB 2 text, ending with `(check-sat)` and `(get-value (xo yo))`.
    pub smt2: String,
}

/// A supported SMT solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solver {
    /// Z3 (`z3`, or the `z3` Python module).
    Z3,
    /// cvc5 (`cvc5`).
    Cvc5,
    /// Yices 2 (`yices-smt2`; no quantifiers).
    Yices,
}

impl std::str::FromStr for Solver {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "z3" => Ok(Solver::Z3),
            "cvc5" => Ok(Solver::Cvc5),
            "yices" => Ok(Solver::Yices),
            _ => Err(format!("unknown solver `{s}` (expected z3, cvc5 or yices)")),
        }
    }
}

impl Solver {
    /// Every supported solver.
    pub const ALL: [Solver; 3] = [Solver::Z3, Solver::Cvc5, Solver::Yices];

    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Solver::Z3 => "z3",
            Solver::Cvc5 => "cvc5",
            Solver::Yices => "yices",
        }
    }
}

/// A solver's model: the obstacle point, and the trajectory parameter for soundness.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// `xo`.
    pub xo: ModelValue,
    /// `yo`.
    pub yo: ModelValue,
    /// `t` (the soundness query's witness on the trajectory).
    pub t: Option<ModelValue>,
}

/// What a solver said about one query.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverAnswer {
    /// No model: this half holds.
    Unsat,
    /// A model: the values of `xo`, `yo` (NaN when unreadable), and the model as printed.
    Sat {
        /// `xo`, nearest `f64`.
        xo: f64,
        /// `yo`, nearest `f64`.
        yo: f64,
        /// The model, exact where the solver printed it exactly.
        model: Box<Model>,
    },
    /// No answer: `timeout`, or the solver's reason.
    Unknown(String),
}

/// What [`verify`] found for one query.
#[derive(Clone, Debug, PartialEq)]
pub struct QueryOutcome {
    /// The query.
    pub kind: QueryKind,
    /// The case it covers ([`SmtQuery::case`]).
    pub case: String,
    /// The solver's answer.
    pub answer: SolverAnswer,
    /// For a model: the formula's value there in `f64` (`None` when it cannot be evaluated).
    pub formula: Option<bool>,
    /// For a model: the brute-force check there (`f64` sampling; informative only).
    pub brute: Option<BruteForce>,
    /// For a model: the check in exact arithmetic ([`confirm`]).
    pub exact: Option<Confirmation>,
    /// Wall-clock seconds the query took.
    pub seconds: f64,
}

impl QueryOutcome {
    /// Whether the query is proved (`unsat`).
    pub fn proved(&self) -> bool {
        self.answer == SolverAnswer::Unsat
    }
}

/// The overall verdict.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Both queries are `unsat`.
    Verified,
    /// A model of one query.
    Counterexample {
        /// `xo`.
        xo: f64,
        /// `yo`.
        yo: f64,
    },
    /// No answer (`timeout`, or a reason).
    Unknown(String),
}

/// The result of [`verify`]; its `Display` starts with the verdict line.
#[derive(Clone, Debug, PartialEq)]
pub struct VerifyReport {
    /// The solver used.
    pub solver: Solver,
    /// One outcome per query run (running stops at the first model).
    pub outcomes: Vec<QueryOutcome>,
    /// The verdict.
    pub verdict: Verdict,
}

impl VerifyReport {
    /// Whether every query is proved: the only outcome `corners verify` exits 0 for.
    pub fn proved(&self) -> bool {
        self.verdict == Verdict::Verified
    }

    /// Whether every query of direction `kind` ran and is proved (and there is one).
    pub fn proved_in(&self, kind: QueryKind) -> bool {
        let mut of = self.outcomes.iter().filter(|o| o.kind == kind).peekable();
        of.peek().is_some() && of.all(QueryOutcome::proved) && self.ran_all(kind)
    }

    fn ran_all(&self, kind: QueryKind) -> bool {
        self.outcomes
            .iter()
            .filter(|o| o.kind == kind)
            .all(|o| !matches!(o.answer, SolverAnswer::Sat { .. }))
    }

    /// One line per query not proved: `soundness (z3): unknown (timeout)`.
    pub fn failures(&self) -> Vec<String> {
        self.outcomes
            .iter()
            .filter(|o| !o.proved())
            .map(|o| {
                format!(
                    "{} ({}) [{}]: {}",
                    o.kind.name(),
                    self.solver.name(),
                    o.case,
                    answer_text(o)
                )
            })
            .collect()
    }
}

fn answer_text(o: &QueryOutcome) -> String {
    match &o.answer {
        SolverAnswer::Unsat => "unsat".to_string(),
        SolverAnswer::Sat { .. } => format!("sat ({})", o.kind.meaning()),
        SolverAnswer::Unknown(r) => format!("unknown ({r})"),
    }
}

impl fmt::Display for VerifyReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.verdict {
            Verdict::Verified => writeln!(f, "verified")?,
            Verdict::Counterexample { xo, yo } => {
                write!(f, "counterexample: xo={xo} yo={yo}")?;
                let exact = self.outcomes.iter().find_map(|o| o.exact.as_ref());
                match exact {
                    Some(Confirmation::Confirmed(_)) => {
                        writeln!(f, " (confirmed in exact arithmetic)")?
                    }
                    Some(Confirmation::Spurious(_)) => {
                        writeln!(f, " (spurious: exact arithmetic refutes the model)")?
                    }
                    _ => writeln!(f, " (not confirmed in exact arithmetic)")?,
                }
            }
            Verdict::Unknown(r) => writeln!(f, "unknown ({r})")?,
        }
        for o in &self.outcomes {
            writeln!(
                f,
                "  {} ({}) [{}]: {} [{:.2} s]",
                o.kind.name(),
                self.solver.name(),
                o.case,
                answer_text(o),
                o.seconds
            )?;
            let SolverAnswer::Sat { model, .. } = &o.answer else {
                continue;
            };
            let show = |v: &ModelValue| match &v.exact {
                Some(e) if e.to_string().len() <= 60 => format!("{e}"),
                Some(_) => format!("{} (exact value held)", v.approx),
                None => format!("{} (approximate)", v.approx),
            };
            write!(
                f,
                "    model: xo = {}, yo = {}",
                show(&model.xo),
                show(&model.yo)
            )?;
            if let Some(t) = &model.t {
                write!(f, ", t = {}", show(t))?;
            }
            writeln!(f)?;
            if let Some(c) = &o.exact {
                writeln!(f, "    exact check: {c}")?;
            }
            if let Some(v) = o.formula {
                writeln!(
                    f,
                    "    formula there (f64): {}",
                    if v { "unsafe" } else { "safe" }
                )?;
            } else {
                writeln!(f, "    formula there (f64): cannot be evaluated")?;
            }
            if let Some(b) = o.brute {
                let decided = matches!(
                    o.exact,
                    Some(Confirmation::Confirmed(_) | Confirmation::Spurious(_))
                );
                let what = if b.is_unsafe(1e-9) {
                    "unsafe"
                } else if b.is_safe(1e-9) {
                    "safe"
                } else if decided {
                    "too close to the boundary for f64 sampling (the exact check decides)"
                } else {
                    "too close to the boundary for f64 sampling to tell"
                };
                write!(f, "    brute force there: {what} (depth {:.3e}", b.depth)?;
                if let Some((k, t)) = b.at {
                    write!(f, " at piece {}, t = {t}", k + 1)?;
                }
                writeln!(f, ")")?;
            }
        }
        Ok(())
    }
}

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
        let (answer, case) = run_with_parts(spec, region, q, solver, timeout, 0)?;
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

/// Runs `q`; when it has no answer, its [`SmtQuery::parts`] one by one (proved when every
/// part is), then, still open, its cell split in three ([`smt::bisect`], proved when every
/// third is); refuted by any model. Returns the answer and the case it is about.
fn run_with_parts(
    spec: &Spec,
    region: &Region,
    q: &SmtQuery,
    solver: Solver,
    timeout: Duration,
    depth: u32,
) -> Result<(SolverAnswer, String), VerifyError> {
    let answer = run_solver(q, solver, timeout)?;
    let SolverAnswer::Unknown(why) = &answer else {
        return Ok((answer, q.case.clone()));
    };
    // A query the solver cannot take (yices: quantifiers) is not split either.
    if why.starts_with("not run") {
        return Ok((answer, q.case.clone()));
    }
    let mut open = Vec::new();
    for p in &q.parts {
        match run_solver(p, solver, timeout)? {
            SolverAnswer::Unsat => {}
            SolverAnswer::Unknown(r) => open.push(format!("{}: {r}", p.case)),
            sat => return Ok((sat, p.case.clone())),
        }
    }
    if open.is_empty() && !q.parts.is_empty() {
        return Ok((
            SolverAnswer::Unsat,
            format!("{} (clause by clause, {} queries)", q.case, q.parts.len()),
        ));
    }
    // Still open: a bounded cell split in three, each part whole (MAX_BISECT times at most).
    let mut split = None;
    if let Some(sub) = (depth < MAX_BISECT)
        .then(|| smt::bisect(spec, region, q))
        .flatten()
    {
        let mut still = Vec::new();
        for p in &sub {
            match run_with_parts(spec, region, p, solver, timeout, depth + 1)? {
                (SolverAnswer::Unsat, _) => {}
                (SolverAnswer::Unknown(r), case) => still.push(format!("{case}: {r}")),
                sat => return Ok(sat),
            }
        }
        if still.is_empty() {
            return Ok((
                SolverAnswer::Unsat,
                format!("{} (split in {} cells)", q.case, sub.len()),
            ));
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
    Ok((SolverAnswer::Unknown(reason), q.case.clone()))
}

/// [`verify`] with every installed solver ([`Solver::available`]), one report each.
#[derive(Clone, Debug, PartialEq)]
pub struct MultiReport {
    /// One report per installed solver.
    pub reports: Vec<VerifyReport>,
}

impl MultiReport {
    /// Every query proved by some solver and refuted by none.
    pub fn proved(&self) -> bool {
        let all = self.reports.iter().flat_map(|r| &r.outcomes);
        let mut cases: Vec<(QueryKind, &str)> = Vec::new();
        for o in all.clone() {
            if !cases.contains(&(o.kind, o.case.as_str())) {
                cases.push((o.kind, o.case.as_str()));
            }
        }
        let of = |k: QueryKind| cases.iter().filter(move |c| c.0 == k);
        !self.reports.is_empty()
            && [QueryKind::Soundness, QueryKind::Completeness]
                .iter()
                .all(|&k| of(k).count() > 0)
            && cases.iter().all(|&(k, c)| {
                let same = all.clone().filter(|o| o.kind == k && o.case == c);
                same.clone().any(QueryOutcome::proved)
                    && !same
                        .clone()
                        .any(|o| matches!(o.answer, SolverAnswer::Sat { .. }))
            })
    }

    /// `soundness: proved by z3 (34 of 34); unknown with cvc5 (2 of 34: timeout)`, per direction.
    pub fn summary(&self) -> Vec<String> {
        [QueryKind::Soundness, QueryKind::Completeness]
            .iter()
            .map(|&k| {
                let (mut proved, mut refuted, mut unknown) = (Vec::new(), Vec::new(), Vec::new());
                for r in &self.reports {
                    let name = r.solver.name();
                    let os: Vec<&QueryOutcome> =
                        r.outcomes.iter().filter(|o| o.kind == k).collect();
                    let n = os.len();
                    let p = os.iter().filter(|o| o.proved()).count();
                    if p > 0 {
                        proved.push(format!("{name} ({p} of {n})"));
                    }
                    let s = os
                        .iter()
                        .filter(|o| matches!(o.answer, SolverAnswer::Sat { .. }))
                        .count();
                    if s > 0 {
                        refuted.push(format!("{name} ({s} of {n})"));
                    }
                    let why: Vec<String> = os
                        .iter()
                        .filter_map(|o| match &o.answer {
                            SolverAnswer::Unknown(w) => Some(format!("{}: {w}", o.case)),
                            _ => None,
                        })
                        .collect();
                    if !why.is_empty() {
                        unknown.push(format!("{name} ({} of {n}: {})", why.len(), why.join(", ")));
                    }
                }
                let mut parts = Vec::new();
                for (what, who) in [
                    ("proved by", proved),
                    ("refuted by", refuted),
                    ("unknown with", unknown),
                ] {
                    if !who.is_empty() {
                        parts.push(format!("{what} {}", who.join(", ")));
                    }
                }
                format!("{}: {}", k.name(), parts.join("; "))
            })
            .collect()
    }
}

impl fmt::Display for MultiReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "{}",
            if self.proved() {
                "verified"
            } else {
                "not verified"
            }
        )?;
        for line in self.summary() {
            writeln!(f, "  {line}")?;
        }
        for r in &self.reports {
            writeln!(f, "\n{}:", r.solver.name())?;
            write!(f, "{r}")?;
        }
        Ok(())
    }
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
    use super::smt::{power, real};
    use super::solver::parse_answer;
    use super::*;

    fn model(out: &str, solver: Solver) -> Model {
        match parse_answer(out, solver) {
            SolverAnswer::Sat { model, .. } => *model,
            other => panic!("no model: {other:?}"),
        }
    }

    #[test]
    fn reads_models() {
        let m = model("sat\n((xo 1.5)\n (yo (- 2.25)))\n", Solver::Z3);
        assert_eq!((m.xo.approx, m.yo.approx), (1.5, -2.25));
        assert_eq!(m.yo.exact, Some(Expr::rat(-9, 4)));
        // z3's exact forms: a rational, and an algebraic number (the 2nd root of x^2 - 2).
        let m = model(
            "sat\n((xo (/ 1.0 4.0)) (yo (root-obj (+ (^ x 2) (- 2)) 2)) (t (- (/ 3.0 1000000000000000000000.0))))",
            Solver::Z3,
        );
        assert_eq!(m.xo.exact, Some(Expr::rat(1, 4)));
        let yo = m.yo.exact.clone().expect("exact");
        assert_eq!(yo.to_string(), "root_2(t^2 - 2)");
        assert!((m.yo.approx - std::f64::consts::SQRT_2).abs() < 1e-15);
        assert_eq!(
            m.t.and_then(|t| t.exact),
            Some(Expr::num(Rational::new(
                (-3).into(),
                num_bigint::BigInt::from(10u32).pow(21)
            )))
        );
        // cvc5: an algebraic number with its isolating interval.
        let m = model(
            "sat\n((xo (_ real_algebraic_number <1*x^2 + (-2), (5/4, 3/2)>)) (yo (/ 1 3)))",
            Solver::Cvc5,
        );
        assert_eq!(m.yo.exact, Some(Expr::rat(1, 3)));
        let xo = m.xo.exact.expect("exact");
        assert_eq!(xo.to_string(), "sqrt(2)");
        // yices rounds irrational values: a decimal is only an approximation.
        let m = model("sat\n((xo 1.414215)\n (yo (/ 1 3)))", Solver::Yices);
        assert_eq!((m.xo.exact, m.xo.approx), (None, 1.414215));
        assert_eq!(m.yo.exact, Some(Expr::rat(1, 3)));
        let m = model("sat\n((xo 1.73205?) (yo 2))", Solver::Z3);
        assert_eq!((m.xo.exact, m.xo.approx), (None, 1.73205));
        assert_eq!(
            parse_answer("unsat\n(error \"model not available\")", Solver::Z3),
            SolverAnswer::Unsat
        );
        assert_eq!(
            parse_answer("unknown\n(:reason-unknown \"canceled\")", Solver::Z3),
            SolverAnswer::Unknown("timeout".into())
        );
    }

    #[test]
    fn numbers() {
        assert_eq!(
            real(&Rational::new((-3).into(), 4.into())),
            "(- (/ 3.0 4.0))"
        );
        assert_eq!(power("x", 3), "(* x x x)");
    }
}
