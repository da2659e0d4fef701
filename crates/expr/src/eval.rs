//! Floating-point evaluation of expressions and formulas.

use crate::expr::{Expr, Func};
use crate::formula::Formula;
use num_bigint::BigInt;
use num_traits::{One, ToPrimitive};
use std::collections::HashMap;

/// Values of the free symbols during evaluation.
pub trait Env {
    /// The value of `name`, if it is set.
    fn get(&self, name: &str) -> Option<f64>;
}

impl Env for HashMap<String, f64> {
    fn get(&self, name: &str) -> Option<f64> {
        HashMap::get(self, name).copied()
    }
}

impl Env for [(&str, f64)] {
    fn get(&self, name: &str) -> Option<f64> {
        self.iter().find(|(n, _)| *n == name).map(|(_, v)| *v)
    }
}

impl<const N: usize> Env for [(&str, f64); N] {
    fn get(&self, name: &str) -> Option<f64> {
        Env::get(self.as_slice(), name)
    }
}

/// Why an evaluation failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EvalError {
    /// A symbol has no value.
    #[error("the symbol `{0}` has no value")]
    Unset(String),
    /// No branch of a piecewise expression applies.
    #[error("no branch of a piecewise expression applies")]
    NoBranch,
}

impl Func {
    /// The function at `x` in `f64` (std's functions; NaN outside the domain).
    pub fn eval_f64(self, x: f64) -> f64 {
        match self {
            Func::Abs => x.abs(),
            Func::Sin => x.sin(),
            Func::Cos => x.cos(),
            Func::Tan => x.tan(),
            Func::Asin => x.asin(),
            Func::Acos => x.acos(),
            Func::Atan => x.atan(),
            Func::Exp => x.exp(),
            Func::Log => x.ln(),
        }
    }
}

impl Expr {
    /// The `f64` value under `env` (NaN where the expression is undefined, e.g. `sqrt(-1)`).
    pub fn eval<E: Env + ?Sized>(&self, env: &E) -> Result<f64, EvalError> {
        Ok(match self {
            Expr::Num(q) => rational_to_f64(q),
            Expr::Pi => std::f64::consts::PI,
            Expr::Sym(s) => env.get(s).ok_or_else(|| EvalError::Unset(s.clone()))?,
            Expr::Add(ts) => {
                let mut acc = 0.0;
                for t in ts {
                    acc += t.eval(env)?;
                }
                acc
            }
            Expr::Mul(fs) => {
                let mut acc = 1.0;
                for f in fs {
                    acc *= f.eval(env)?;
                }
                acc
            }
            Expr::Pow(b, e) => {
                let base = b.eval(env)?;
                match e.as_rational() {
                    Some(q) if q.is_integer() => match q.to_integer().to_i32() {
                        Some(n) => base.powi(n),
                        None => base.powf(rational_to_f64(q)),
                    },
                    Some(q) if q.numer().is_one() && q.denom() == &BigInt::from(2) => base.sqrt(),
                    Some(q) if !q.denom().bit(0) => base.powf(rational_to_f64(q)),
                    // Odd denominators: real odd roots of negative bases.
                    Some(q) => {
                        let v = base.abs().powf(rational_to_f64(q));
                        if base < 0.0 && q.numer().bit(0) {
                            -v
                        } else {
                            v
                        }
                    }
                    None => base.powf(e.eval(env)?),
                }
            }
            Expr::Func(f, a) => f.eval_f64(a.eval(env)?),
            Expr::Piecewise(branches) => {
                for (value, cond) in branches {
                    if cond.eval(env)? {
                        return value.eval(env);
                    }
                }
                return Err(EvalError::NoBranch);
            }
            Expr::Root { coeffs, index } => {
                let mut c = Vec::with_capacity(coeffs.len());
                for k in coeffs {
                    c.push(k.eval(env)?);
                }
                crate::root::eval_root(&c, *index)
            }
        })
    }
}

impl Formula {
    /// The truth value under `env`, with `f64` arithmetic (a NaN operand makes a relation false).
    pub fn eval<E: Env + ?Sized>(&self, env: &E) -> Result<bool, EvalError> {
        Ok(match self {
            Formula::True => true,
            Formula::False => false,
            Formula::Rel(a, r, b) => r.holds(a.eval(env)?, b.eval(env)?),
            Formula::And(ps) => {
                for p in ps {
                    if !p.eval(env)? {
                        return Ok(false);
                    }
                }
                true
            }
            Formula::Or(ps) => {
                for p in ps {
                    if p.eval(env)? {
                        return Ok(true);
                    }
                }
                false
            }
            Formula::Not(f) => !f.eval(env)?,
        })
    }
}

/// The `f64` nearest to `q`: one correctly rounded division when numerator and denominator are
/// exact in `f64` (below 2^53), else `num-rational`'s correctly rounded conversion.
pub fn rational_to_f64(q: &crate::Rational) -> f64 {
    const EXACT: i64 = 1 << 53;
    if let (Some(n), Some(d)) = (q.numer().to_i64(), q.denom().to_i64()) {
        if n.unsigned_abs() < EXACT.unsigned_abs() && d < EXACT {
            return n as f64 / d as f64;
        }
    }
    q.to_f64().unwrap_or(f64::NAN)
}
