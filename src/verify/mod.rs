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
//! under the XOR, so [`smt_queries`] splits it in two queries, each of which must be `unsat`:
//!
//! - **soundness** (no missed detection): `not formula(xo, yo)` and, for one real `t`,
//!   `OR_k (t in dom_k and O - c_k(t) in P)`. Purely existential: `QF_NRA` when the pieces are
//!   algebraic. A model is an unsafe point the formula calls safe.
//! - **completeness** (no false alarm): `formula(xo, yo)` and
//!   `forall t. not (t in dom_k and O - c_k(t) in P)` for every piece `k` (one universal
//!   quantifier over the reals per piece, `NRA`); z3 decides it for polynomial pieces with its
//!   `nlqsat` tactic (`corners` runs z3 with `(check-sat-using (then elim-term-ite nlqsat))`). A model is a point the formula calls
//!   unsafe that no trajectory point reaches.
//!
//! # Encoding
//!
//! Numbers are exact (`(/ 1.0 4.0)`); `x^n` is a product (`n <= 8`) or `(^ x n)`, `x^-n` is
//! `(/ 1.0 x^n)`; `sqrt(e)` and every rational power `e^(p/q)` get an auxiliary real `r` with
//! `r^q = e` (and `r >= 0`, guarded by `e >= 0`, for even `q`), then `r^p`; `abs` and
//! `piecewise` are `ite` chains (a piecewise with no `true` branch gets a fresh unconstrained
//! value where no branch applies). Auxiliaries of the formula are existential (top level);
//! those of the trajectory are bound with `t` under the `forall`, as a premise. `pi` and the
//! transcendental functions (`sin cos tan asin acos atan exp log`) are not expressible in
//! nonlinear real arithmetic: [`smt_queries`] refuses them with
//! [`VerifyError::Unsupported`] (`unsupported for SMT: sin`). Every parameter must be set.
//!
//! The files are plain SMT-LIB 2 (`set-logic`, `declare-const`, `assert`, `check-sat`,
//! `get-value (xo yo)`), readable by z3, cvc5 and yices (yices has no quantifiers).
//!
//! # Running a solver
//!
//! [`run_solver`] runs `z3`, `cvc5` or `yices-smt2` from `PATH` on one query with a time limit
//! (for z3, when no `z3` executable is found, the `z3` Python module — PyPI `z3-solver` — is
//! driven through `python3`). [`verify`] runs both queries and gives a [`VerifyReport`]:
//!
//! - `verified`: both queries are `unsat`;
//! - `counterexample: xo=.. yo=..`: a model, followed by the formula's value there and a
//!   brute-force check of the implicit formulation (dense sampling of every piece, exact
//!   geometry in `f64`), so a reader sees whether the point really is a missed point or a
//!   false alarm;
//! - `unknown (timeout)` or `unknown (REASON)`: the solver gave no answer.
//!
//! ```
//! use corners::verify::{smt_queries, QueryKind};
//! let spec = corners::lang::parse("vehicle rectangle(2, 2)\ntrajectory\n    y = x for 0 <= x <= 1\n", "s").unwrap();
//! let region = corners::region::generate(&spec).unwrap();
//! let q = smt_queries(&spec, &region).unwrap();
//! assert_eq!(q[0].kind, QueryKind::Soundness);
//! assert!(q[0].smt2.contains("(check-sat)") && q[1].smt2.contains("(forall ((t Real)"));
//! ```

mod brute;
mod sexpr;
mod smt;
mod solver;

pub use brute::{brute_force, BruteForce};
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
    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Solver::Z3 => "z3",
            Solver::Cvc5 => "cvc5",
            Solver::Yices => "yices",
        }
    }
}

/// What a solver said about one query.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverAnswer {
    /// No model: this half holds.
    Unsat,
    /// A model: the values of `xo`, `yo` (and `t` for soundness), NaN when unreadable.
    Sat {
        /// `xo`.
        xo: f64,
        /// `yo`.
        yo: f64,
    },
    /// No answer: `timeout`, or the solver's reason.
    Unknown(String),
}

/// What [`verify`] found for one query.
#[derive(Clone, Debug, PartialEq)]
pub struct QueryOutcome {
    /// The query.
    pub kind: QueryKind,
    /// The solver's answer.
    pub answer: SolverAnswer,
    /// For a model: the formula's value there (`None` when it cannot be evaluated).
    pub formula: Option<bool>,
    /// For a model: the brute-force check there.
    pub brute: Option<BruteForce>,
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

impl fmt::Display for VerifyReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.verdict {
            Verdict::Verified => writeln!(f, "verified")?,
            Verdict::Counterexample { xo, yo } => writeln!(f, "counterexample: xo={xo} yo={yo}")?,
            Verdict::Unknown(r) => writeln!(f, "unknown ({r})")?,
        }
        for o in &self.outcomes {
            let answer = match &o.answer {
                SolverAnswer::Unsat => "unsat".to_string(),
                SolverAnswer::Sat { .. } => format!("sat ({})", o.kind.meaning()),
                SolverAnswer::Unknown(r) => format!("unknown ({r})"),
            };
            writeln!(f, "  {} ({}): {answer}", o.kind.name(), self.solver.name())?;
            if let Some(v) = o.formula {
                writeln!(
                    f,
                    "    formula there: {}",
                    if v { "unsafe" } else { "safe" }
                )?;
            } else if matches!(o.answer, SolverAnswer::Sat { .. }) {
                writeln!(f, "    formula there: cannot be evaluated")?;
            }
            if let Some(b) = o.brute {
                let what = if b.is_unsafe(1e-9) {
                    "unsafe"
                } else if b.is_safe(1e-9) {
                    "safe"
                } else {
                    "on the boundary"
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

/// `corners verify`: builds both queries, runs `solver` on each (soundness first, stopping at
/// the first model) and checks a model by evaluating the formula and by brute force.
pub fn verify(
    spec: &Spec,
    region: &Region,
    solver: Solver,
    timeout: Duration,
) -> Result<VerifyReport, VerifyError> {
    let queries = smt_queries(spec, region)?;
    let mut outcomes = Vec::new();
    let mut verdict = Verdict::Verified;
    for q in &queries {
        let answer = run_solver(q, solver, timeout)?;
        let (mut formula, mut brute) = (None, None);
        match &answer {
            SolverAnswer::Unsat => {}
            SolverAnswer::Sat { xo, yo } => {
                formula = region.formula.eval(&[("xo", *xo), ("yo", *yo)]).ok();
                brute = Some(brute_force(spec, region, *xo, *yo, 200_000));
                verdict = Verdict::Counterexample { xo: *xo, yo: *yo };
            }
            SolverAnswer::Unknown(r) => {
                if verdict == Verdict::Verified {
                    verdict = Verdict::Unknown(r.clone());
                }
            }
        }
        let stop = matches!(answer, SolverAnswer::Sat { .. });
        outcomes.push(QueryOutcome {
            kind: q.kind,
            answer,
            formula,
            brute,
        });
        if stop {
            break;
        }
    }
    Ok(VerifyReport {
        solver,
        outcomes,
        verdict,
    })
}

#[cfg(test)]
mod tests {
    use super::smt::{power, real};
    use super::solver::parse_answer;
    use super::*;

    #[test]
    fn reads_models() {
        assert_eq!(
            parse_answer("sat\n((xo 1.5)\n (yo (- 2.25)))\n"),
            SolverAnswer::Sat { xo: 1.5, yo: -2.25 }
        );
        assert_eq!(
            parse_answer("sat\n((xo (/ 1.0 4.0)) (yo 1.73205?))"),
            SolverAnswer::Sat {
                xo: 0.25,
                yo: 1.73205
            }
        );
        assert_eq!(
            parse_answer("unsat\n(error \"model not available\")"),
            SolverAnswer::Unsat
        );
        assert_eq!(
            parse_answer("unknown\n(:reason-unknown \"canceled\")"),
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
