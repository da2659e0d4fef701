//! The one authority for comparisons during generation, numeric and symbolic.
//!
//! Every geometric decision of the generator (which transition points exist, in which order,
//! which corners are active) is a comparison of two expressions. With numbers only, the
//! comparison is exact algebra at ties and `f64` elsewhere ([`crate::exact`]). With symbolic
//! parameters the assumptions decide where they can (sign determination); where they cannot,
//! the decider *forks*: this run takes `a <= b` (or `a >= b`) as a guard, and the driver of
//! [`crate::region::generate`] runs the generator again for the other choice. Each run is one
//! case of the final formula, `guards => formula`; guards are closed, so at parameter values
//! on a case boundary both neighbouring cases apply, and each is exact there by continuity.

use crate::exact::{approx, compare};
use crate::witness::{holds, Pool};
use crate::RegionError;
use corners_expr::{Assumptions, Expr, Formula, Rel, Sign};
use std::cmp::Ordering;
use std::rc::Rc;

/// How many undecided comparisons one case may take.
const MAX_FORKS: usize = 40;

/// Decides comparisons for one run of the generator.
#[derive(Clone, Debug)]
pub struct Decider {
    /// Declared assumptions plus the guards taken so far.
    facts: Assumptions,
    /// The choices to replay at forks (`true`: the `<=` side), then `true` by default.
    script: Vec<bool>,
    /// The choices taken in this run.
    taken: Vec<bool>,
    /// The guards taken in this run, in order.
    guards: Vec<Formula>,
    /// Admissible parameter points, and which of them satisfy this run's guards.
    witnesses: Option<(Rc<Pool>, Vec<usize>)>,
    /// The differences forked on in this run and the side taken.
    forked: Vec<(Expr, Ordering)>,
}

impl Decider {
    /// A decider for a fully numeric instance (it never forks).
    pub fn numeric() -> Decider {
        Decider::symbolic(Assumptions::new(), Vec::new(), None)
    }

    /// A decider under `facts` that replays `script` at its first forks; a fork none of the
    /// `witnesses` satisfies is infeasible.
    pub fn symbolic(facts: Assumptions, script: Vec<bool>, witnesses: Option<Rc<Pool>>) -> Decider {
        let witnesses = witnesses.filter(|p| !p.points.is_empty()).map(|p| {
            let all = (0..p.points.len()).collect();
            (p, all)
        });
        Decider {
            facts,
            script,
            taken: Vec::new(),
            guards: Vec::new(),
            witnesses,
            forked: Vec::new(),
        }
    }

    /// The assumptions in force (declared ones and this case's guards).
    pub fn facts(&self) -> &Assumptions {
        &self.facts
    }

    /// The choices this run took at its forks.
    pub fn taken(&self) -> &[bool] {
        &self.taken
    }

    /// The guards of this case.
    pub fn guards(&self) -> &[Formula] {
        &self.guards
    }

    /// Simplify under the facts in force.
    pub fn simplify(&self, e: Expr) -> Expr {
        e.simplify_under(&self.facts)
    }

    /// Compare `a` with `b`.
    ///
    /// Two roots of one polynomial compare by index (`root_j > root_k` for `j > k` wherever
    /// `root_j` exists; the generator compares candidates only after their existence guard,
    /// see [`crate::transition`]).
    pub fn cmp(&mut self, a: &Expr, b: &Expr) -> Result<Ordering, RegionError> {
        if let (
            Expr::Root {
                coeffs: ca,
                index: ka,
            },
            Expr::Root {
                coeffs: cb,
                index: kb,
            },
        ) = (a, b)
        {
            if ca == cb {
                return Ok(ka.cmp(kb));
            }
        }
        let d = self.simplify(a.clone() - b.clone());
        if d.is_zero() {
            return Ok(Ordering::Equal);
        }
        if d.is_constant() {
            return Ok(compare(a, b).unwrap_or_else(|| {
                // A tie that neither f64 nor algebra can settle: the f64 sign, 0 as equal.
                approx(&d).partial_cmp(&0.0).unwrap_or(Ordering::Equal)
            }));
        }
        match self.facts.sign(&d) {
            Sign::Positive => Ok(Ordering::Greater),
            Sign::Negative => Ok(Ordering::Less),
            Sign::Zero => Ok(Ordering::Equal),
            _ => {
                // The same difference (or its negation) forked before in this run: answer as
                // then, without a second guard.
                let neg = (-d.clone()).simplify();
                for (g, ord) in &self.forked {
                    if *g == d {
                        return Ok(*ord);
                    }
                    if *g == neg {
                        return Ok(ord.reverse());
                    }
                }
                let ord = self.fork(d.clone())?;
                self.forked.push((d, ord));
                Ok(ord)
            }
        }
    }

    /// The sign of `e` as an ordering against zero.
    pub fn sign(&mut self, e: &Expr) -> Result<Ordering, RegionError> {
        self.cmp(e, &Expr::zero())
    }

    /// Whether `a = b` (an undecided case forks).
    pub fn equal(&mut self, a: &Expr, b: &Expr) -> Result<bool, RegionError> {
        Ok(self.cmp(a, b)? == Ordering::Equal)
    }

    /// Take the guard `d <= 0` or `d >= 0` as this run's script says.
    fn fork(&mut self, d: Expr) -> Result<Ordering, RegionError> {
        if self.taken.len() >= MAX_FORKS {
            return Err(RegionError::TooManyCases(format!(
                "more than {MAX_FORKS} undecided comparisons in one case (the last: {d} vs 0); \
                 add assumptions on the parameters"
            )));
        }
        let choice = self.script.get(self.taken.len()).copied().unwrap_or(true);
        self.taken.push(choice);
        let rel = if choice { Rel::Le } else { Rel::Ge };
        let guard = Formula::rel(d, rel, Expr::zero());
        if let Some((pool, alive)) = &mut self.witnesses {
            alive.retain(|&k| holds(&guard, &pool.env(k), 1e-9));
            if alive.is_empty() {
                return Err(RegionError::Infeasible);
            }
        }
        self.facts.assume(guard.clone());
        if !self.facts.is_consistent() {
            return Err(RegionError::Infeasible);
        }
        self.guards.push(guard);
        Ok(if choice {
            Ordering::Less
        } else {
            Ordering::Greater
        })
    }

    /// Sort `items` ascending by the expression `key` gives (insertion sort: few items).
    pub fn sort_by_key<T>(
        &mut self,
        items: &mut [T],
        key: impl Fn(&T) -> &Expr,
    ) -> Result<(), RegionError> {
        for i in 1..items.len() {
            let mut j = i;
            while j > 0 && self.cmp(key(&items[j - 1]), key(&items[j]))? == Ordering::Greater {
                items.swap(j - 1, j);
                j -= 1;
            }
        }
        Ok(())
    }
}
