//! Assumptions on symbols and sign determination under them.

use crate::expr::Expr;
use crate::formula::Formula;
use serde::{Deserialize, Serialize};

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

/// Facts about symbols: each is a relation such as `c > 0` or `b < p`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Assumptions {
    /// The facts, in the order they were declared.
    pub facts: Vec<Formula>,
}

impl Assumptions {
    /// No assumptions (every symbol is an unconstrained real).
    pub fn new() -> Assumptions {
        Assumptions::default()
    }

    /// Add the fact `f`.
    pub fn assume(&mut self, f: Formula) {
        self.facts.push(f);
    }

    /// The sign of `e` under these assumptions.
    pub fn sign(&self, e: &Expr) -> Sign {
        match e.as_rational() {
            Some(q) if *q > num_traits::Zero::zero() => Sign::Positive,
            Some(q) if *q < num_traits::Zero::zero() => Sign::Negative,
            Some(_) => Sign::Zero,
            None => Sign::Unknown,
        }
    }
}
