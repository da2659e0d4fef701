//! The fast path of conservative evaluation: plain evaluation with a running error bound
//! (midpoint-radius enclosures, the "balls" of Rump's and Arb's arithmetic), which certifies
//! the path plain evaluation takes.
//!
//! # Balls
//! Each register holds plain evaluation's value `v` (the same `f64` operations as
//! [`Program::eval`](super::Program::eval), in its `lo` field) and a radius `e` (in `hi`) with
//! `|x - v| <= e` for the exact real value `x` the register stands for. Inputs are exact
//! (`e = 0`); a constant `c` stands for any real that rounds to it (`e = 2^-52 |c| + 2^-1074`).
//! With `U = 2^-52` and `T = 2^-1074` (so a correctly rounded `fl(t)` has `|t - fl(t)| <= U
//! |fl(t)| + T`) each operation bounds its result's error by the propagated error plus its
//! own rounding:
//!
//! - `a ± b`: `ea + eb + U |v|`; `a * b`: `|a| eb + |b| ea + ea eb + U |v| + T`;
//! - `a / b`, only where `|b| > eb`: `(ea + (|v| (1 + 2U) + T) eb) / (|b| - eb) + U |v| + T`
//!   (from `x/y - a/b = ((x - a) b - a (y - b)) / (y b)`);
//! - `-a`, `|a|`: `ea`; `a^n` (`n >= 1`, repeated squaring: at most 62 roundings, each a
//!   relative `U/2`): `n (|a| + ea)^(n-1) ea (1 + 64U) + 64U |v|` (the mean value theorem),
//!   only for `|v| >= 2^-960` (no underflow in the squarings); `a^0 = 1` exactly;
//! - `sqrt a`, only where `a > ea` (the operand is surely positive): `ea (1 + 2U) / v + U v +
//!   T` (`|sqrt x - sqrt a| = |x - a| / (sqrt x + sqrt a)`), and `U v + T` where `ea = 0 <= a`;
//! - `sin`, `cos`, `atan` (1-Lipschitz): `ea + 4U |v| + 4T`, the 4-ulp bound the
//!   `corners-interval` crate assumes of the elementary functions; `exp`, only where `ea <
//!   1/2` (then `e^ea - 1 <= 2 ea`): `(v (1 + 8U) + 4T) 2 ea + 4U |v| + 4T`; `ln`, only
//!   where `a > ea`: `ea / (a - ea) + 4U |v| + 4T` (the denominator rounded down);
//! - everything else (`tan`, `asin`, `acos`, `powf`, odd roots, `root_k`, a negative power,
//!   and every case excluded above) has an unknown error (`e = inf`).
//!
//! Each bound is computed in `f64` from nonnegative terms in at most eight roundings, then
//! widened by `16U` relative and `8T` absolute ([`widen`]), which covers those roundings, so
//! the stored radius is at least the real bound. A NaN or infinite value or radius is
//! unknown.
//!
//! # Branches
//! At `a CMP b`, `d = fl(b - a)` and `t = widen(ea + eb + U |d|)` bound the exact difference:
//! `|(y - x) - d| <= t`. The relation is decided when `d` is farther than `t` from 0 on one
//! side (`<`: holds where `d > t`, fails where `d <= -t`, and so on; `==` only fails, where
//! `|d| > t`), and undecided otherwise (also for an unknown operand). A decided branch is the
//! exact branch, so a run in which every branch is decided follows the exact path of the
//! formula over the reals and returns its verdict. It stops at the first undecided branch;
//! the caller then runs the interval evaluation on all paths.

use super::{math, Cmp, Enclosure, Op, ProgramError};

/// `2^-52`.
const U: f64 = f64::EPSILON;
/// `2^-1074`.
const T: f64 = f64::from_bits(1);
/// An unknown error.
const UNKNOWN: f64 = f64::INFINITY;

/// A bound computed in at most eight roundings of nonnegative terms, made an upper bound of
/// the real one: `r (1 + 16U) + 8T >= r (1 + U/2)^8 + 8 T/2`.
#[inline(always)]
fn widen(r: f64) -> f64 {
    r + r * (16.0 * U) + 8.0 * T
}

/// The error of a correctly rounded result `v` of exact operands.
#[inline(always)]
fn rounded(v: f64) -> f64 {
    U * v.abs() + T
}

/// The error of an elementary function's result `v` (below 4 ulps, see `corners-interval`).
#[inline(always)]
fn elementary(v: f64) -> f64 {
    4.0 * U * v.abs() + 4.0 * T
}

/// A sum or difference `f(a, b)` and its error bound.
#[inline(always)]
fn linear(
    dst: u32,
    (a, ea): (f64, f64),
    (b, eb): (f64, f64),
    f: fn(f64, f64) -> f64,
) -> (u32, f64, f64) {
    let v = f(a, b);
    (dst, v, widen(ea + eb + U * v.abs()))
}

/// Whether `x CMP y` is decided over the balls `(x, ex)`, `(y, ey)`: `Some(holds)`, or `None`.
#[inline(always)]
fn decide(x: f64, ex: f64, cmp: Cmp, y: f64, ey: f64) -> Option<bool> {
    let d = y - x;
    let t = widen(ex + ey + U * d.abs());
    // Also false for a NaN difference or an unknown bound.
    if !(t < UNKNOWN && d.abs() < UNKNOWN) {
        return None;
    }
    let (pos, neg) = (d > t, d < -t);
    let (pos_or_zero, neg_or_zero) = (d >= t, d <= -t);
    match cmp {
        Cmp::Lt if pos => Some(true),
        Cmp::Lt if neg_or_zero => Some(false),
        Cmp::Le if pos_or_zero => Some(true),
        Cmp::Le if neg => Some(false),
        Cmp::Gt if neg => Some(true),
        Cmp::Gt if pos_or_zero => Some(false),
        Cmp::Ge if neg_or_zero => Some(true),
        Cmp::Ge if pos => Some(false),
        Cmp::Eq if pos || neg => Some(false),
        Cmp::Ne if pos || neg => Some(true),
        _ => None,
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
            (e.lo, e.hi)
        };
        let (dst, v, e) = match code[pc] {
            Op::Const { dst, k } => {
                let c = consts[k as usize];
                (dst, c, widen(rounded(c)))
            }
            Op::Copy { dst, a } => {
                let (v, e) = x(a);
                (dst, v, e)
            }
            Op::Add { dst, a, b } => linear(dst, x(a), x(b), |a, b| a + b),
            // `+ 0.0` changes only the sign of a zero result, as in plain evaluation.
            Op::AddZ { dst, a, b } => linear(dst, x(a), x(b), |a, b| (a + b) + 0.0),
            Op::Sub { dst, a, b } => linear(dst, x(a), x(b), |a, b| a - b),
            Op::SubZ { dst, a, b } => linear(dst, x(a), x(b), |a, b| (a - b) + 0.0),
            Op::Mul { dst, a, b } => {
                let ((a, ea), (b, eb)) = (x(a), x(b));
                let v = a * b;
                (
                    dst,
                    v,
                    widen(a.abs() * eb + b.abs() * ea + ea * eb + rounded(v)),
                )
            }
            Op::Div { dst, a, b } => {
                let ((a, ea), (b, eb)) = (x(a), x(b));
                let v = a / b;
                let den = (b.abs() - eb) * (1.0 - 2.0 * U);
                let e = if den > 0.0 {
                    widen((ea + (v.abs() * (1.0 + 2.0 * U) + T) * eb) / den + rounded(v))
                } else {
                    UNKNOWN
                };
                (dst, v, e)
            }
            Op::Neg { dst, a } => {
                let (a, ea) = x(a);
                (dst, -a, ea)
            }
            Op::Abs { dst, a } => {
                let (a, ea) = x(a);
                (dst, math::abs(a), ea)
            }
            Op::Powi { dst, a, n } => {
                let (a, ea) = x(a);
                let v = math::powi(a, n);
                let e = if n == 0 {
                    0.0
                } else if n > 0 && v.abs() >= f64::from_bits(0x03f0_0000_0000_0000) {
                    let m = n.unsigned_abs();
                    let base = (a.abs() + ea) * (1.0 + 2.0 * U);
                    let slope = f64::from(m) * math::powi(base, (m - 1) as i32) * (1.0 + 64.0 * U);
                    widen(slope * ea + 64.0 * U * v.abs())
                } else {
                    UNKNOWN
                };
                (dst, v, e)
            }
            Op::Sqrt { dst, a } => {
                let (a, ea) = x(a);
                let v = math::sqrt(a);
                let e = if a > ea {
                    widen(ea * (1.0 + 2.0 * U) / v + rounded(v))
                } else if ea == 0.0 && a >= 0.0 {
                    widen(rounded(v))
                } else {
                    UNKNOWN
                };
                (dst, v, e)
            }
            Op::Sin { dst, a } | Op::Cos { dst, a } | Op::Atan { dst, a } => {
                let (a, ea) = x(a);
                let v = match code[pc] {
                    Op::Sin { .. } => math::sin(a),
                    Op::Cos { .. } => math::cos(a),
                    _ => math::atan(a),
                };
                (dst, v, widen(ea + elementary(v)))
            }
            Op::Exp { dst, a } => {
                let (a, ea) = x(a);
                let v = math::exp(a);
                let e = if ea < 0.5 {
                    widen((v * (1.0 + 8.0 * U) + 4.0 * T) * (2.0 * ea) + elementary(v))
                } else {
                    UNKNOWN
                };
                (dst, v, e)
            }
            Op::Log { dst, a } => {
                let (a, ea) = x(a);
                let v = math::ln(a);
                let den = (a - ea) * (1.0 - 2.0 * U);
                let e = if a > ea && den > 0.0 {
                    widen(ea / den + elementary(v))
                } else {
                    UNKNOWN
                };
                (dst, v, e)
            }
            Op::Tan { dst, .. }
            | Op::Asin { dst, .. }
            | Op::Acos { dst, .. }
            | Op::Powf { dst, .. }
            | Op::OddRoot { dst, .. }
            | Op::Root { dst, .. } => {
                // No bound here: the first branch that reads it is undecided.
                (dst, f64::NAN, UNKNOWN)
            }
            Op::Branch {
                a,
                cmp,
                b,
                then,
                other,
            } => {
                let ((a, ea), (b, eb)) = (x(a), x(b));
                pc = if decide(a, ea, cmp, b, eb)? {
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
