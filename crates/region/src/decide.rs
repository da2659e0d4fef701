//! The one authority for comparisons during generation, numeric and symbolic.
//!
//! Every geometric decision of the generator (which transition points exist, in which order,
//! which corners are active) is a comparison of two expressions. With numbers only, the
//! comparison is the workspace's one decider of constants ([`corners_expr::compare`]: a sound
//! `f64` filter, exact algebra at ties); a tie it cannot settle counts as equal. With symbolic
//! parameters the assumptions decide where they can (sign determination); where they cannot,
//! the decider *forks*: this run takes `a <= b` (or `a >= b`) as a guard, and the driver of
//! [`crate::region::generate`] runs the generator again for the other choice. Each run is one
//! case of the final formula, `guards => formula`; guards are closed, so at parameter values
//! on a case boundary both neighbouring cases apply, and each is exact there by continuity.

use crate::witness::{holds, Pool};
use crate::RegionError;
use corners_expr::{Assumptions, Expr, Formula, Rel, Sign};
use std::cell::RefCell;
use std::cmp::Ordering;
use std::collections::HashMap;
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
    /// Simplifications shared by the runs of one generation.
    memo: Option<Rc<RefCell<Memo>>>,
    /// The memo's id of `taken` (the facts in force are a function of it).
    context: u32,
}

/// Results shared across the runs of one symbolic generation.
///
/// Every run replays the choices of a script from the start, so runs that share a prefix of
/// choices repeat the same simplifications under the same facts. The facts in force are
/// determined by the choices taken so far, so `(choices, e)` keys the result of simplifying `e`.
#[derive(Debug, Default)]
pub struct Memo {
    /// An id per sequence of choices taken.
    contexts: HashMap<Vec<bool>, u32>,
    /// `simplify_under(facts of context, e)`.
    simplified: HashMap<(u32, Expr), Expr>,
}

impl Memo {
    /// A memo to share among the deciders of one generation.
    pub fn shared() -> Rc<RefCell<Memo>> {
        Rc::new(RefCell::new(Memo::default()))
    }

    /// The id of the context after `taken` (0 for no choice taken yet).
    fn context(&mut self, taken: &[bool]) -> u32 {
        if taken.is_empty() {
            return 0;
        }
        let next = self.contexts.len() as u32 + 1;
        *self.contexts.entry(taken.to_vec()).or_insert(next)
    }
}

impl Decider {
    /// A decider for a fully numeric instance (it never forks).
    pub fn numeric() -> Decider {
        Decider::symbolic(Assumptions::new(), Vec::new(), None, None)
    }

    /// A decider under `facts` that replays `script` at its first forks; a fork none of the
    /// `witnesses` satisfies is infeasible. `memo`, if any, is shared by the runs of one generation
    /// under the same declared `facts`.
    pub fn symbolic(
        facts: Assumptions,
        script: Vec<bool>,
        witnesses: Option<Rc<Pool>>,
        memo: Option<Rc<RefCell<Memo>>>,
    ) -> Decider {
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
            context: 0,
            memo,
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
        let Some(memo) = &self.memo else {
            return e.simplify_under(&self.facts);
        };
        let key = (self.context, e);
        if let Some(done) = memo.borrow().simplified.get(&key) {
            return done.clone();
        }
        let done = key.1.clone().simplify_under(&self.facts);
        memo.borrow_mut().simplified.insert(key, done.clone());
        done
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
        // Disjoint f64 enclosures decide at once (numeric polygons compare thousands of
        // side directions, nearly all far apart): no simplification, no exact algebra.
        if let Some(ord) = crate::exact::filtered(a, b) {
            return Ok(ord);
        }
        let d = self.simplify(a.clone() - b.clone());
        if d.is_zero() {
            return Ok(Ordering::Equal);
        }
        if d.is_constant() {
            return Ok(constant_order(&d));
        }
        let (d, flip) = self.without_signed_factors(d);
        let ord = self.sign_reduced(d)?;
        Ok(if flip { ord.reverse() } else { ord })
    }

    /// `d` divided by the symbolic factors common to all its terms whose sign the facts
    /// decide, and whether their product is negative: `R*sqrt(3)/2 - R` is `sqrt(3)/2 - 1`
    /// when `R > 0`, so its sign is decided and a guard on it is smaller.
    fn without_signed_factors(&self, d: Expr) -> (Expr, bool) {
        let common = match &d {
            Expr::Add(ts) => Expr::common_factors(ts),
            t => Expr::common_factors(std::slice::from_ref(t)),
        };
        let (mut divisor, mut negative) = (Vec::new(), false);
        for f in common {
            match self.facts.sign(&f) {
                Sign::Positive => divisor.push(f),
                Sign::Negative => {
                    negative = !negative;
                    divisor.push(f);
                }
                _ => {}
            }
        }
        if divisor.is_empty() {
            return (d, false);
        }
        let reduced = self.simplify((d / Expr::mul_all(divisor)).expand());
        (reduced, negative)
    }

    /// The sign of a simplified, reduced difference `d`, forking when the facts do not decide.
    fn sign_reduced(&mut self, d: Expr) -> Result<Ordering, RegionError> {
        if let Some(ord) = self.decided(&d) {
            return Ok(ord);
        }
        // Products of sums hide cancellations (`(a/sqrt(q) + b/sqrt(q)) sqrt(q)` is `a + b`):
        // multiplied out, the difference may be decided, or at least smaller.
        let expanded = self.simplify(d.clone().expand());
        if expanded == d || expanded.node_count() > d.node_count() {
            return self.fork_once(d);
        }
        match self.decided(&expanded) {
            Some(ord) => Ok(ord),
            None => self.fork_once(expanded),
        }
    }

    /// The sign of `d` where it is a number or the facts decide it.
    fn decided(&self, d: &Expr) -> Option<Ordering> {
        if d.is_zero() {
            return Some(Ordering::Equal);
        }
        if d.is_constant() {
            return Some(constant_order(d));
        }
        match self.facts.sign(d) {
            Sign::Positive => Some(Ordering::Greater),
            Sign::Negative => Some(Ordering::Less),
            Sign::Zero => Some(Ordering::Equal),
            _ => None,
        }
    }

    /// Fork on the sign of `d`, unless this run forked on `d` (or `-d`) before.
    fn fork_once(&mut self, d: Expr) -> Result<Ordering, RegionError> {
        // The same difference (or its negation) forked before in this run: answer as then,
        // without a second guard.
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
        // A guard the facts already imply (`acos(w) >= 0` where they only knew `>= 0`, the
        // other side being the tie) restricts nothing: it is taken, not written.
        if self.facts.implies(&guard) == Some(true) {
            return Ok(if choice {
                Ordering::Less
            } else {
                Ordering::Greater
            });
        }
        self.facts.assume(guard.clone());
        if !self.facts.is_consistent() {
            return Err(RegionError::Infeasible);
        }
        self.guards.push(guard);
        if let Some(memo) = &self.memo {
            self.context = memo.borrow_mut().context(&self.taken);
        }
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

/// The sign of the constant `d`: the decider's, and a tie it cannot settle (its refined
/// enclosures contain 0, so `d` is 0 or within far less than an ulp of the values compared)
/// counts as 0.
fn constant_order(d: &Expr) -> Ordering {
    corners_expr::compare::sign(d).unwrap_or(Ordering::Equal)
}
