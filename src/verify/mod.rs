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
//!   the formula calls unsafe that no trajectory point reaches. Each cell is first put to its
//!   quantifier-free witness query ([`SmtQuery::witness`], `witness.rs`): `formula(O)` and no
//!   explicit witness (a trajectory point, or a band segment by the intermediate value
//!   theorem) reaches `O`; its `unsat` proves the cell, its model proves nothing unless exact
//!   arithmetic confirms it a false alarm, and otherwise the quantified query decides. The
//!   report says which proved each cell (`unsat by witnesses`, `unsat by nlqsat`).
//!
//! The cells are the formula's own breakpoints: the constants its `piecewise` guards compare
//! `xo` (or `yo`) with, ordered exactly, cut the line into open intervals and points, on each
//! of which every `piecewise` is one branch (`cells.rs`); the queries have no `ite`, and the
//! cells together cover the line, so all of them `unsat` is the one unsplit query `unsat`.
//! z3 runs the existential queries (soundness, witnesses) with `(then simplify elim-term-ite
//! tseitin-cnf qfnra-nlsat)` and the quantified ones with `(then elim-term-ite nlqsat)`.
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
//! driven through `python3`; yices never on the quantified query: it has no quantifiers, so
//! it proves completeness by the witness queries or not at all).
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
mod encode;
mod proofs;
mod report;
mod run;
mod sexpr;
mod smt;
mod solver;
mod witness;

pub use brute::{brute_force, BruteForce};
pub use certificate::{certify, Certificate, CertificateOptions, Disagreement, ProvedCell};
pub use confirm::{confirm, Confirmation};
pub use proofs::{write_proofs, ProofEntry};
pub use report::{MultiReport, QueryOutcome, Verdict, VerifyReport};
pub use run::{verify, verify_all};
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
    /// A completeness query's quantifier-free witness query (`witness.rs`), tried first:
    /// `unsat` proves the same obligation; a model proves nothing (the quantified query, or
    /// the exact check of the model, decides).
    pub witness: Option<Box<SmtQuery>>,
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

#[cfg(test)]
mod tests {
    use super::encode::{power, real};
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
