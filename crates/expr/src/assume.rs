//! Assumptions on symbols and sign determination under them.
//!
//! [`Assumptions::sign`] is sound: every answer other than `Unknown` holds at every point
//! satisfying the facts (where the expression is defined). It combines, for each subexpression,
//! the answers of independent sound rules by intersection:
//! - structure: numbers, `pi`, sums (a sign algebra over the terms), products, powers (even
//!   powers and even roots are nonnegative), `abs`, `exp`, `log`, the inverse trigonometric
//!   functions, and `sin`/`cos`/`tan` of arguments bounded within a half period (decided
//!   by derived questions: `sin(theta) > 0` from `theta > 0` and `pi - theta > 0`);
//! - symbols: their lower and upper bounds, from facts `s REL e` (also `e REL s` and linear
//!   facts such as `2*s + 1 > 0`), with the bound's own sign decided in turn;
//! - differences: a fact `a > b` gives `d = a - b > 0`, and a sum `e = d + r` with `r >= 0` is
//!   positive;
//! - intervals: outward-rounded [`Interval`] evaluation with every symbol enclosed by its
//!   bounds (so a constant such as `sqrt(3) - 7/4` is decided by its enclosure, and a constant
//!   that is exactly zero, but not syntactically, comes out `Unknown` or `Zero`);
//! - exact signs of quadratic surds `a + b*sqrt(m)`.
//!
//! The facts are preprocessed once per [`Assumptions`] value (cached; the cache follows the
//! public `facts` field): relations, symbol bounds, and, propagated to a fixed point, each
//! symbol's sign and enclosure. One question is then one bottom-up pass over the expression
//! (see the `facts` module), so its cost is about linear in the expression's size.
//! Derived questions nest at most [`DEPTH`] deep.

use crate::expr::Expr;
use crate::facts::{difference, neg_bits, plus_bits, times_bits, Facts};
use crate::formula::{Formula, Rel};
use crate::interval::Interval;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::sync::{Arc, Mutex, PoisonError};

pub use crate::facts::DEPTH;

/// What is known of the sign of an expression; `Unknown` is always a sound answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Sign {
    /// `> 0`.
    Positive,
    /// `< 0`.
    Negative,
    /// `= 0`.
    Zero,
    /// `>= 0`.
    NonNegative,
    /// `<= 0`.
    NonPositive,
    /// `!= 0`.
    NonZero,
    /// Nothing is known.
    Unknown,
}

/// Bit of the possible sign set: negative.
pub(crate) const NEG: u8 = 1;
/// Bit of the possible sign set: zero.
pub(crate) const ZERO: u8 = 2;
/// Bit of the possible sign set: positive.
pub(crate) const POS: u8 = 4;
/// Every sign possible.
pub(crate) const ALL: u8 = 7;

impl Sign {
    /// The set of possible signs, as bits `NEG | ZERO | POS`.
    pub(crate) fn bits(self) -> u8 {
        match self {
            Sign::Positive => POS,
            Sign::Negative => NEG,
            Sign::Zero => ZERO,
            Sign::NonNegative => ZERO | POS,
            Sign::NonPositive => NEG | ZERO,
            Sign::NonZero => NEG | POS,
            Sign::Unknown => ALL,
        }
    }

    /// The sign whose possible set is `bits` (`Unknown` for the empty set: facts inconsistent).
    pub(crate) fn from_bits(bits: u8) -> Sign {
        match bits {
            POS => Sign::Positive,
            NEG => Sign::Negative,
            ZERO => Sign::Zero,
            b if b == ZERO | POS => Sign::NonNegative,
            b if b == NEG | ZERO => Sign::NonPositive,
            b if b == NEG | POS => Sign::NonZero,
            _ => Sign::Unknown,
        }
    }

    /// Whether the value is certainly `> 0`.
    pub fn is_positive(self) -> bool {
        self == Sign::Positive
    }

    /// Whether the value is certainly `< 0`.
    pub fn is_negative(self) -> bool {
        self == Sign::Negative
    }

    /// Whether the value is certainly `>= 0`.
    pub fn is_nonnegative(self) -> bool {
        self.bits() & NEG == 0
    }

    /// Whether the value is certainly `<= 0`.
    pub fn is_nonpositive(self) -> bool {
        self.bits() & POS == 0
    }

    /// Whether the value is certainly `!= 0`.
    pub fn is_nonzero(self) -> bool {
        self.bits() & ZERO == 0
    }

    /// The sign of `-x` for `x` of this sign.
    pub fn negate(self) -> Sign {
        Sign::from_bits(neg_bits(self.bits()))
    }

    /// The sign of `x * y`.
    pub fn times(self, other: Sign) -> Sign {
        Sign::from_bits(times_bits(self.bits(), other.bits()))
    }

    /// The sign of `x + y`.
    pub fn plus(self, other: Sign) -> Sign {
        Sign::from_bits(plus_bits(self.bits(), other.bits()))
    }

    /// What both signs say (sound when both are); `Unknown` if they contradict.
    pub fn meet(self, other: Sign) -> Sign {
        Sign::from_bits(self.bits() & other.bits())
    }

    /// The sign of a number.
    pub fn of_f64_interval(iv: &Interval) -> Sign {
        if iv.lo > 0.0 {
            Sign::Positive
        } else if iv.hi < 0.0 {
            Sign::Negative
        } else if iv.lo == 0.0 && iv.hi == 0.0 {
            Sign::Zero
        } else if iv.lo >= 0.0 {
            Sign::NonNegative
        } else if iv.hi <= 0.0 {
            Sign::NonPositive
        } else {
            Sign::Unknown
        }
    }
}

/// Facts about symbols: each is a relation such as `c > 0` or `b < p`.
#[derive(Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Assumptions {
    /// The facts, in the order they were declared.
    pub facts: Vec<Formula>,
    /// The facts preprocessed, built on demand (not part of the value).
    #[serde(skip)]
    cache: Cache,
}

impl fmt::Debug for Assumptions {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Assumptions")
            .field("facts", &self.facts)
            .finish()
    }
}

/// The preprocessed facts of the last question, checked against the facts before each use.
#[derive(Default)]
struct Cache(Mutex<Option<Arc<Facts>>>);

impl Cache {
    /// The cached preprocessed facts, if any.
    fn get(&self) -> Option<Arc<Facts>> {
        self.0
            .lock()
            .unwrap_or_else(PoisonError::into_inner)
            .clone()
    }
}

impl Clone for Cache {
    fn clone(&self) -> Cache {
        Cache(Mutex::new(self.get()))
    }
}

impl PartialEq for Cache {
    fn eq(&self, _: &Cache) -> bool {
        true
    }
}

impl Assumptions {
    /// No assumptions (every symbol is an unconstrained real).
    pub fn new() -> Assumptions {
        Assumptions::default()
    }

    /// Add the fact `f`.
    pub fn assume(&mut self, f: Formula) {
        self.facts.push(f);
        *self
            .cache
            .0
            .get_mut()
            .unwrap_or_else(PoisonError::into_inner) = None;
    }

    /// These assumptions with the fact `f` added.
    pub fn with(mut self, f: Formula) -> Assumptions {
        self.assume(f);
        self
    }

    /// The facts preprocessed: the cached value if it was built from the current facts.
    fn prepared(&self) -> Arc<Facts> {
        let mut slot = self.cache.0.lock().unwrap_or_else(PoisonError::into_inner);
        if let Some(f) = &*slot {
            if f.snapshot == self.facts {
                return Arc::clone(f);
            }
        }
        let f = Arc::new(Facts::new(&self.facts));
        *slot = Some(Arc::clone(&f));
        f
    }

    /// An enclosure of `e` with every symbol enclosed by its bounds, if one can be given.
    pub fn enclosure(&self, e: &Expr) -> Option<Interval> {
        let facts = self.prepared();
        let env = |name: &str| Some(facts.symbol_interval(name));
        e.eval_interval(&env)
    }

    /// The sign of `e` under these assumptions.
    pub fn sign(&self, e: &Expr) -> Sign {
        Sign::from_bits(self.prepared().info(e, DEPTH).bits)
    }

    /// Whether `f` follows from the facts: `Some(true)` if provably true, `Some(false)` if
    /// provably false, `None` when unknown.
    pub fn implies(&self, f: &Formula) -> Option<bool> {
        let facts = self.prepared();
        self.implies_with(&facts, f, true)
    }

    /// [`Assumptions::implies`] with the facts preprocessed; `shortcut`: a fact is true.
    fn implies_with(&self, facts: &Facts, f: &Formula, shortcut: bool) -> Option<bool> {
        // Without `shortcut`, only `f` itself (a relation) is not looked up among the facts.
        if let (Formula::Rel(a, r, b), false) = (f, shortcut) {
            return rel_implied(facts, a, *r, b);
        }
        f.decide_with(&mut |a, r, b| {
            let is_fact = self
                .facts
                .iter()
                .any(|g| matches!(g, Formula::Rel(x, s, y) if x == a && *s == r && y == b));
            if is_fact {
                Some(true)
            } else {
                rel_implied(facts, a, r, b)
            }
        })
    }

    /// Best-effort consistency: `false` when the facts provably contradict each other
    /// (`x > 0, x < 0`; `x > 3, x < 1`; a fact that is `false`); `true` otherwise.
    ///
    /// Contradictions are found while propagating the symbols' signs and enclosures (a symbol
    /// with no possible sign or an empty enclosure), and by deciding each fact under all of
    /// them: a fact whose relation has no possible sign, or that the facts refute, cannot hold.
    pub fn is_consistent(&self) -> bool {
        if self.facts.contains(&Formula::False) {
            return false;
        }
        let facts = self.prepared();
        if facts.contradictory {
            return false;
        }
        for f in &self.facts {
            if let Formula::Rel(a, r, b) = f {
                let bits = facts.info(&difference(a, b), DEPTH).bits;
                if bits & rel_bits(*r).0 == 0 {
                    return false;
                }
            } else if self.implies_with(&facts, f, false) == Some(false) {
                return false;
            }
        }
        true
    }
}

/// Whether `a REL b` follows from the signs the facts give `a - b`; `None` when unknown.
fn rel_implied(facts: &Facts, a: &Expr, r: Rel, b: &Expr) -> Option<bool> {
    let bits = facts.info(&difference(a, b), DEPTH).bits;
    let (yes, no) = rel_bits(r);
    if bits == 0 || bits == ALL {
        None
    } else if bits & !yes == 0 {
        Some(true)
    } else if bits & !no == 0 {
        Some(false)
    } else {
        None
    }
}

/// The sign sets of `a - b` for which `a REL b` holds and fails.
fn rel_bits(r: Rel) -> (u8, u8) {
    match r {
        Rel::Lt => (NEG, ZERO | POS),
        Rel::Le => (NEG | ZERO, POS),
        Rel::Eq => (ZERO, NEG | POS),
        Rel::Ne => (NEG | POS, ZERO),
        Rel::Ge => (ZERO | POS, NEG),
        Rel::Gt => (POS, NEG | ZERO),
    }
}
