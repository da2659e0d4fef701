//! The fast path of conservative evaluation: plain evaluation with a running error bound
//! (midpoint-radius enclosures, the "balls" of Rump's and Arb's arithmetic), which certifies
//! the path plain evaluation takes.
//!
//! Each register holds plain evaluation's value `v` (the same `f64` operations as
//! [`Program::eval`](super::Program::eval), in its `lo` field) and a radius `e` (in `hi`) with
//! `|x - v| <= e` for the exact real value `x` the register stands for. The per-operation
//! rules, their rounding argument and the decision of a comparison are
//! [`corners_interval::ball`]'s (one copy, which the generated Rust modules embed for their
//! `{name}_certified`): this module is the instruction loop that applies them. Odd roots and
//! `root_k` have no rule (an unknown radius).
//!
//! # Branches
//! A branch is decided where [`corners_interval::ball`] decides its comparison. A decided
//! branch is the exact branch, so a run in which every branch is decided follows the exact
//! path of the formula over the reals and returns its verdict. It stops at the first
//! undecided branch; the caller then runs the interval evaluation on all paths.

use super::{math, Cmp, Enclosure, Op, ProgramError};
use corners_interval::ball::{self, Ball};

/// Whether `x CMP y` is decided over the balls: `Some(holds)`, or `None`.
#[inline(always)]
fn decide(x: Ball, cmp: Cmp, y: Ball) -> Option<bool> {
    match cmp {
        Cmp::Lt => ball::lt(x, y),
        Cmp::Le => ball::le(x, y),
        Cmp::Gt => ball::gt(x, y),
        Cmp::Ge => ball::ge(x, y),
        Cmp::Eq => ball::eq(x, y),
        Cmp::Ne => ball::ne(x, y),
    }
}

/// Plain evaluation with error bounds from `pc = 0` (see the module docs); the registers'
/// inputs are set (`lo` the value, `hi` 0). `None` at the first undecided branch.
pub(super) fn run(
    code: &[Op],
    consts: &[f64],
    r: &mut [Enclosure],
) -> Option<Result<bool, ProgramError>> {
    let mut pc = 0usize;
    loop {
        let x = |a: u32| {
            let e = &r[a as usize];
            Ball::new(e.lo, e.hi)
        };
        let (dst, v, e) = match code[pc] {
            Op::Const { dst, k } => {
                let c = consts[k as usize];
                (dst, c, ball::constant(c))
            }
            Op::Copy { dst, a } => {
                let a = x(a);
                (dst, a.v, a.e)
            }
            Op::Add { dst, a, b } => linear(dst, x(a), x(b), |a, b| a + b),
            // `+ 0.0` changes only the sign of a zero result, as in plain evaluation.
            Op::AddZ { dst, a, b } => linear(dst, x(a), x(b), |a, b| (a + b) + 0.0),
            Op::Sub { dst, a, b } => linear(dst, x(a), x(b), |a, b| a - b),
            Op::SubZ { dst, a, b } => linear(dst, x(a), x(b), |a, b| (a - b) + 0.0),
            Op::Mul { dst, a, b } => {
                let (a, b) = (x(a), x(b));
                let v = a.v * b.v;
                (dst, v, ball::product(a, b, v))
            }
            Op::Div { dst, a, b } => {
                let (a, b) = (x(a), x(b));
                let v = a.v / b.v;
                (dst, v, ball::quotient(a, b, v))
            }
            Op::Neg { dst, a } => {
                let a = x(a);
                (dst, -a.v, a.e)
            }
            Op::Abs { dst, a } => {
                let a = x(a);
                (dst, math::abs(a.v), a.e)
            }
            Op::Powi { dst, a, n } => {
                let a = x(a);
                let v = math::powi(a.v, n);
                (dst, v, ball::power(a, n, v))
            }
            Op::Sqrt { dst, a } => unary(dst, x(a), math::sqrt, ball::root),
            Op::Sin { dst, a } => unary(dst, x(a), math::sin, ball::lipschitz),
            Op::Cos { dst, a } => unary(dst, x(a), math::cos, ball::lipschitz),
            Op::Atan { dst, a } => unary(dst, x(a), math::atan, ball::lipschitz),
            Op::Exp { dst, a } => unary(dst, x(a), math::exp, ball::exponential),
            Op::Log { dst, a } => unary(dst, x(a), math::ln, ball::logarithm),
            Op::Asin { dst, a } => unary(dst, x(a), math::asin, ball::arc),
            Op::Acos { dst, a } => unary(dst, x(a), math::acos, ball::arc),
            Op::Powf { dst, a, b } => {
                let (a, b) = (x(a), x(b));
                let v = math::powf(a.v, b.v);
                (dst, v, ball::powf(a, b, v))
            }
            Op::Tan { dst, a } => unary(dst, x(a), math::tan, ball::tangent),
            Op::OddRoot { dst, .. } | Op::Root { dst, .. } => {
                // No bound here: the first branch that reads it is undecided.
                (dst, Ball::UNKNOWN.v, Ball::UNKNOWN.e)
            }
            Op::Branch {
                a,
                cmp,
                b,
                then,
                other,
            } => {
                pc = if decide(x(a), cmp, x(b))? {
                    then
                } else {
                    other
                } as usize;
                continue;
            }
            Op::Jump { to } => {
                pc = to as usize;
                continue;
            }
            Op::Ret { value } => return Some(Ok(value)),
            Op::Fail => return Some(Err(ProgramError::NoBranch)),
        };
        let d = &mut r[dst as usize];
        d.lo = v;
        d.hi = e;
        pc += 1;
    }
}

/// A sum or difference `f(a, b)` and its error bound.
#[inline(always)]
fn linear(dst: u32, a: Ball, b: Ball, f: fn(f64, f64) -> f64) -> (u32, f64, f64) {
    let v = f(a.v, b.v);
    (dst, v, ball::sum(a, b, v))
}

/// A function `f(a)` of plain evaluation and the error bound `rule` gives it.
#[inline(always)]
fn unary(dst: u32, a: Ball, f: fn(f64) -> f64, rule: fn(Ball, f64) -> f64) -> (u32, f64, f64) {
    let v = f(a.v);
    (dst, v, rule(a, v))
}
