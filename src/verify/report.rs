//! The report of a verification: one line per query (direction, case, answer, method,
//! seconds), the verdict, and the summary over several solvers.

use super::*;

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
    /// How the answer was found: `witnesses` (the quantifier-free witness query),
    /// `nlqsat` (z3 on the quantified query; `quantified` for another solver), both joined
    /// by `and` when a split cell used both; empty for soundness.
    pub method: String,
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
        SolverAnswer::Unsat if !o.method.is_empty() => format!("unsat by {}", o.method),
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
