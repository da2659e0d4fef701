//! Confirming or refuting a solver's model in exact arithmetic, before it is reported.
//!
//! The model's values are read exactly (rationals, or real algebraic roots,
//! [`ModelValue::exact`]); the formula is decided at that exact point
//! ([`crate::expr::compare::decide`]: exact algebra, rational enclosures), never at an
//! `f64`-rounded one. Whether the trajectory reaches the point:
//! - a missed detection (soundness) carries its witness `t`: `t in dom_k` and `O - c_k(t) in P`
//!   are decided exactly at the model's `t`;
//! - otherwise (a false alarm, or a witness that is not exact) a second query with the point
//!   fixed to its exact value, `exists t: O - c(t) in P`, univariate in `t`, is put to the
//!   same solver: `sat` means reached, `unsat` not reached.

use super::*;
use crate::expr::compare::decide;

/// The exact verdict on a model.
#[derive(Clone, Debug, PartialEq)]
pub enum Confirmation {
    /// The model is a real counterexample, shown in exact arithmetic.
    Confirmed(String),
    /// Exact arithmetic refutes the model (the solver's point is no counterexample).
    Spurious(String),
    /// Neither could be shown.
    Undecided(String),
}

impl fmt::Display for Confirmation {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Confirmation::Confirmed(why) => write!(f, "confirmed: {why}"),
            Confirmation::Spurious(why) => write!(f, "spurious: {why}"),
            Confirmation::Undecided(why) => write!(f, "undecided: {why}"),
        }
    }
}

/// Whether some piece reaches `(xo, yo)` at exactly `t` (`None`: a tie the decider cannot
/// settle).
fn reached_at(
    spec: &Spec,
    region: &Region,
    xo: &Expr,
    yo: &Expr,
    t: &Expr,
) -> Option<(usize, bool)> {
    let mut undecided = false;
    for (k, piece) in spec.pieces.iter().enumerate() {
        let at = [
            (piece.var.name().to_string(), t.clone()),
            ("xo".to_string(), xo.clone()),
            ("yo".to_string(), yo.clone()),
        ];
        let hit = super::smt::hit_formula(spec, region, k, &piece.f).subs_all(&at);
        match decide(&hit) {
            Some(true) => return Some((k, true)),
            Some(false) => {}
            None => undecided = true,
        }
    }
    (!undecided).then_some((0, false))
}

/// The exact check of a model of the `kind` query ([`Confirmation`]); `solver` answers the
/// point query where one is needed.
pub fn confirm(
    spec: &Spec,
    region: &Region,
    kind: QueryKind,
    model: &Model,
    solver: Solver,
    timeout: Duration,
) -> Confirmation {
    let (Some(xo), Some(yo)) = (&model.xo.exact, &model.yo.exact) else {
        return Confirmation::Undecided(format!(
            "{} printed the point only approximately",
            solver.name()
        ));
    };
    let at = format!("({xo}, {yo})");
    let at = if at.len() > 120 {
        format!("({}, {})", model.xo.approx, model.yo.approx)
    } else {
        at
    };
    let formula = region.formula.subs_all(&[
        ("xo".to_string(), xo.clone()),
        ("yo".to_string(), yo.clone()),
    ]);
    let says_unsafe = match decide(&formula) {
        Some(v) => v,
        None => {
            return Confirmation::Undecided(format!(
            "the formula's value at the exact point {at} is a tie exact arithmetic cannot settle"
        ))
        }
    };
    let wants_unsafe = kind == QueryKind::Completeness;
    if says_unsafe != wants_unsafe {
        return Confirmation::Spurious(format!(
            "the formula says {} at the exact point {at}",
            if says_unsafe { "unsafe" } else { "safe" }
        ));
    }
    let said = if says_unsafe { "unsafe" } else { "safe" };
    // The witness t of a missed detection, exactly.
    if kind == QueryKind::Soundness {
        if let Some(t) = model.t.as_ref().and_then(|t| t.exact.as_ref()) {
            if let Some((k, true)) = reached_at(spec, region, xo, yo, t) {
                return Confirmation::Confirmed(format!(
                    "the formula says {said} at the exact point {at}, and piece {} reaches it at \
                     the exact t = {}",
                    k + 1,
                    if t.to_string().len() <= 60 {
                        t.to_string()
                    } else {
                        format!("{}", model.t.as_ref().map_or(f64::NAN, |t| t.approx))
                    }
                ));
            }
        }
    }
    let reached = match point_query(spec, region, xo, yo) {
        Ok(q) => match run_solver(&q, solver, timeout) {
            Ok(SolverAnswer::Sat { .. }) => Some(true),
            Ok(SolverAnswer::Unsat) => Some(false),
            _ => None,
        },
        Err(_) => None,
    };
    match (kind, reached) {
        (_, None) => Confirmation::Undecided(format!(
            "the formula says {said} at the exact point {at}; whether the trajectory reaches it \
             is not settled"
        )),
        (QueryKind::Soundness, Some(true)) | (QueryKind::Completeness, Some(false)) => {
            Confirmation::Confirmed(format!(
                "the formula says {said} at the exact point {at}, and a query with the point \
                 fixed there (exists t: O - c(t) in P) is {}",
                if reached == Some(true) {
                    "sat: the trajectory reaches it"
                } else {
                    "unsat: no trajectory point reaches it"
                }
            ))
        }
        (_, Some(r)) => Confirmation::Spurious(format!(
            "the formula says {said} at the exact point {at}, but the trajectory {} it",
            if r { "reaches" } else { "does not reach" }
        )),
    }
}
