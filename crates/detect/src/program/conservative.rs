//! Conservative evaluation: the program run on outward-rounded enclosures instead of `f64`
//! values, so that rounding can only turn "safe" into "unsafe".
//!
//! # Enclosures
//! Each register holds an [`Enclosure`]: a closed interval `[lo, hi]` of reals and a flag
//! `nan`, "the value may be undefined". The inputs (`xo`, `yo`, the parameters) are points.
//! A constant `c` of the program is widened to `[c⁻, c⁺]` (its neighbouring floats), which holds
//! every real that rounds to `c`: the formula's rational constants and `pi`. Each operation
//! maps enclosures of its operands to an enclosure of every real result:
//!
//! - `+ - * /`, `sqrt` and `powi` (repeated squaring, each product rounded outward) are
//!   correctly rounded in IEEE 754, so their bounds are widened by one unit in the last place
//!   (`x ± max(|x| 2^-52, 2^-1074)`, which reaches past the neighbouring float);
//! - `sin cos tan asin acos atan exp ln` and `powf` (also the odd roots) are the `libm`
//!   crate's (a port of musl, whose documented error is below 1 ulp for each of them), with or
//!   without `std`, and their bounds are widened by `4 |x| 2^-52 + 4 2^-1074` (three ulps and
//!   more, after the rounding of the widening itself). Monotone functions are evaluated at the
//!   ends; `sin` and `cos` also where the derivative's sign at the ends does not prove
//!   monotonicity (then an extremum `±1` is added), `tan` only between poles;
//! - a division by an interval holding 0, `powf` of a base not surely positive, and
//!   [`Op::Root`] (the transition points `root_k`, whose isolation is not done on intervals)
//!   give the unknown value `[-inf, inf]`, maybe undefined.
//!
//! An operand outside a function's domain over its whole enclosure (`sqrt` of a negative
//! interval, an input NaN) is *surely undefined*; partly outside, the result is the image of
//! the part inside, maybe undefined.
//!
//! # Comparisons and control
//! `a CMP b` is decided only when it holds, or fails, for every pair of values in the
//! enclosures, with plain evaluation's rule for undefined values (a relation with an undefined
//! operand is false, `Ne` true). A decided branch goes one way, as in [`Program::eval`]; an
//! undecided one goes both ways: from there on every instruction some path reaches runs (jumps
//! go forward, so one pass in order sees them all), and a register written on several paths
//! (the value of a `piecewise`) holds the hull of what they write. The verdict is "unsafe" as
//! soon as a reachable `Ret { value: true }` is met.
//!
//! # Guarantee
//! For a program from `corners::compile` of a formula `F` (every register a path reads was
//! written earlier on that path), at the exact point `(xo, yo)` and parameters: if `F` is true
//! there over the reals, with the rule above for undefined subexpressions, then
//! [`Program::eval_conservative`] answers `Ok(true)` or `Err(NoBranch)` (which callers treat as
//! unsafe). `Ok(false)` ("safe") is therefore a proof that `F` is false at that point, whatever
//! the rounding of plain evaluation. Away from the boundary of `F` (and from the domain edges of
//! its radicals, poles, and the transition points of a [`Op::Root`]) every atom is decided
//! and the verdict is plain evaluation's.
//!
//! # Cost
//! No allocation; the registers live in a caller's `&mut [Enclosure]`, the reach flags of the
//! undecided case in a `&mut [bool]`. While every branch is decided, each instruction costs a
//! few more floating-point operations than plain evaluation (a product takes four, a bound's
//! widening three); an undecided branch adds two passes over the code. See `BENCHMARKS.md`
//! for the measured ratio.

use super::{Cmp, Op, Program, ProgramError};

const INF: f64 = f64::INFINITY;
/// `2^-52`: one ulp of a number in `[1, 2)`.
const U: f64 = f64::EPSILON;
/// `2^-1074`: the smallest subnormal, the spacing of the floats near zero.
const TINY: f64 = f64::from_bits(1);

/// An enclosure of a register's value: every real in `[lo, hi]`, and NaN too when `nan`.
///
/// ```
/// use corners_detect::program::Enclosure;
/// let e = Enclosure::point(2.0);
/// assert!(e.lo == 2.0 && e.hi == 2.0 && !e.nan);
/// assert!(Enclosure::point(f64::NAN).nan);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Enclosure {
    /// The least real value.
    pub lo: f64,
    /// The greatest real value.
    pub hi: f64,
    /// Whether the value may be undefined (NaN in plain evaluation).
    pub nan: bool,
}

impl Enclosure {
    /// A register no instruction has written yet (reads as [`Enclosure::UNKNOWN`]).
    pub const UNWRITTEN: Enclosure = Enclosure {
        lo: INF,
        hi: -INF,
        nan: false,
    };
    /// Any value, defined or not.
    pub const UNKNOWN: Enclosure = Enclosure {
        lo: -INF,
        hi: INF,
        nan: true,
    };
    /// Surely undefined (no real value).
    const UNDEFINED: Enclosure = Enclosure {
        lo: INF,
        hi: -INF,
        nan: true,
    };

    /// The exact value `x` (surely undefined if `x` is NaN).
    pub fn point(x: f64) -> Enclosure {
        if x.is_nan() {
            Enclosure::UNDEFINED
        } else {
            Enclosure {
                lo: x,
                hi: x,
                nan: false,
            }
        }
    }

    fn new(lo: f64, hi: f64, nan: bool) -> Enclosure {
        Enclosure { lo, hi, nan }
    }

    /// Whether some real value is possible (false: surely undefined).
    #[inline(always)]
    fn defined(self) -> bool {
        self.lo <= self.hi
    }

    /// The smallest enclosure of both.
    #[inline(always)]
    fn hull(self, o: Enclosure) -> Enclosure {
        Enclosure::new(self.lo.min(o.lo), self.hi.max(o.hi), self.nan | o.nan)
    }

    #[inline(always)]
    fn neg(self) -> Enclosure {
        Enclosure::new(-self.hi, -self.lo, self.nan)
    }

    #[inline(always)]
    fn or_nan(self, nan: bool) -> Enclosure {
        Enclosure::new(self.lo, self.hi, self.nan | nan)
    }

    /// A result as stored: bounds that are NaN or out of order (an overflow met an infinity)
    /// become [`Enclosure::UNKNOWN`], except the surely undefined value.
    #[inline(always)]
    fn normal(self) -> Enclosure {
        if self.lo <= self.hi || (self.nan && self.lo == INF && self.hi == -INF) {
            self
        } else {
            Enclosure::UNKNOWN
        }
    }
}

/// A lower bound of every real that a correctly rounded result `x` may stand for.
#[inline(always)]
fn dn(x: f64) -> f64 {
    x - (x.abs() * U).max(TINY)
}

/// An upper bound of every real that a correctly rounded result `x` may stand for.
#[inline(always)]
fn up(x: f64) -> f64 {
    x + (x.abs() * U).max(TINY)
}

/// [`dn`] for a `libm` result (error below 1 ulp): four ulps of widening.
#[inline(always)]
fn dn4(x: f64) -> f64 {
    x - (x.abs() * (4.0 * U)).max(4.0 * TINY)
}

/// [`up`] for a `libm` result.
#[inline(always)]
fn up4(x: f64) -> f64 {
    x + (x.abs() * (4.0 * U)).max(4.0 * TINY)
}

/// The register `a`, an unwritten one read as unknown.
#[inline(always)]
fn get(r: &[Enclosure], a: u32) -> Enclosure {
    let v = r[a as usize];
    if v.lo <= v.hi || v.nan {
        v
    } else {
        Enclosure::UNKNOWN
    }
}

/// Whether `x CMP y` holds for every pair of values (`Some(true)`), for none
/// (`Some(false)`), or is undecided (`None`). Undefined compares as NaN: false, `Ne` true.
#[inline(always)]
pub(crate) fn decide(x: Enclosure, cmp: Cmp, y: Enclosure) -> Option<bool> {
    let nan = x.nan | y.nan;
    let surely = |holds: bool, fails: bool| match (holds, fails) {
        (true, _) => Some(true),
        (false, true) => Some(false),
        (false, false) => None,
    };
    if !x.defined() || !y.defined() {
        return Some(cmp == Cmp::Ne);
    }
    let equal_points = x.lo == x.hi && y.lo == y.hi && x.lo == y.lo;
    let apart = x.hi < y.lo || y.hi < x.lo;
    match cmp {
        Cmp::Lt => surely(!nan && x.hi < y.lo, x.lo >= y.hi),
        Cmp::Le => surely(!nan && x.hi <= y.lo, x.lo > y.hi),
        Cmp::Gt => surely(!nan && y.hi < x.lo, y.lo >= x.hi),
        Cmp::Ge => surely(!nan && y.hi <= x.lo, y.lo > x.hi),
        Cmp::Eq => surely(!nan && equal_points, apart),
        Cmp::Ne => surely(apart, !nan && equal_points),
    }
}

impl Program<'_> {
    /// Evaluate `unsafe(xo, yo)` conservatively (see [`conservative`](crate::program::conservative)):
    /// `Ok(false)` only where the formula is false at the exact point over the reals.
    /// `regs` needs [`Program::n_regs`] entries, `reach`
    /// [`Program::conservative_reach_len`]; their contents on entry do not matter (for
    /// programs that write every register before reading it, as `compile`'s do).
    /// Allocation-free; at most `code.len()` instructions run.
    ///
    /// Errors: as [`Program::eval`]; [`ProgramError::NoBranch`] where no path says unsafe
    /// but one may reach [`Op::Fail`].
    ///
    /// ```
    /// use corners_detect::program::{Cmp, Enclosure, Op, Program};
    /// // unsafe(xo, yo) = xo * 0.1 >= yo
    /// let code = [
    ///     Op::Const { dst: 2, k: 0 },
    ///     Op::Mul { dst: 3, a: 0, b: 2 },
    ///     Op::Branch { a: 3, cmp: Cmp::Ge, b: 1, then: 3, other: 4 },
    ///     Op::Ret { value: true },
    ///     Op::Ret { value: false },
    /// ];
    /// let p = Program::new(&code, &[0.1], 4, 0).unwrap();
    /// let (mut regs, mut reach) = ([Enclosure::UNWRITTEN; 4], [false; 5 + 4]);
    /// // 3 * 0.1 rounds to 0.30000000000000004, but 3 * (1/10) = 0.3 exactly: undecided, unsafe.
    /// assert_eq!(p.eval(&[], 3.0, 0.30000000000000004, &mut [0.0; 4]), Ok(true));
    /// assert_eq!(p.eval_conservative(&[], 3.0, 0.30000000000000004, &mut regs, &mut reach), Ok(true));
    /// assert_eq!(p.eval_conservative(&[], 3.0, 0.31, &mut regs, &mut reach), Ok(false));
    /// ```
    pub fn eval_conservative(
        &self,
        params: &[f64],
        xo: f64,
        yo: f64,
        regs: &mut [Enclosure],
        reach: &mut [bool],
    ) -> Result<bool, ProgramError> {
        if params.len() != self.n_params {
            return Err(ProgramError::ParamCount {
                expected: self.n_params,
                found: params.len(),
            });
        }
        let too_small =
            |needed: usize, found: usize| ProgramError::ScratchTooSmall { needed, found };
        let (n_regs, n_code) = (self.n_regs, self.conservative_reach_len());
        let found = regs.len();
        let r = regs.get_mut(..n_regs).ok_or(too_small(n_regs, found))?;
        let found = reach.len();
        let reach = reach.get_mut(..n_code).ok_or(too_small(n_code, found))?;
        r[0] = Enclosure::point(xo);
        r[1] = Enclosure::point(yo);
        for (ri, &p) in r[2..].iter_mut().zip(params) {
            *ri = Enclosure::point(p);
        }
        run(self.code, self.consts, r, reach)
    }

    /// The length [`Program::eval_conservative`] needs of its `reach` slice: a flag per
    /// instruction and per register.
    pub fn conservative_reach_len(&self) -> usize {
        self.code.len() + self.n_regs
    }
}

/// One path while every branch is decided (plain evaluation's control flow), then all
/// reachable paths from the first undecided branch on.
fn run(
    code: &[Op],
    consts: &[f64],
    r: &mut [Enclosure],
    reach: &mut [bool],
) -> Result<bool, ProgramError> {
    let mut pc = 0usize;
    loop {
        match code[pc] {
            Op::Branch {
                a,
                cmp,
                b,
                then,
                other,
            } => match decide(get(r, a), cmp, get(r, b)) {
                Some(taken) => pc = if taken { then } else { other } as usize,
                None => {
                    fork(code, r, reach, pc);
                    reach[then as usize] = true;
                    reach[other as usize] = true;
                    return all_paths(code, consts, r, reach, pc + 1);
                }
            },
            Op::Jump { to } => pc = to as usize,
            Op::Ret { value } => return Ok(value),
            Op::Fail => return Err(ProgramError::NoBranch),
            op => {
                let (dst, v) = step(op, consts, r);
                r[dst as usize] = v;
                pc += 1;
            }
        }
    }
}

/// Prepare the pass over all paths after the undecided branch at `pc`: no instruction after
/// it reached yet, and every register that only later instructions write set to
/// [`Enclosure::UNWRITTEN`] (so that their writes hull nothing older; a register also written
/// before keeps its value, which its later writes then hull: sound, if loose). `reach` holds
/// a flag per instruction, then one per register.
fn fork(code: &[Op], r: &mut [Enclosure], reach: &mut [bool], pc: usize) {
    let (flags, written) = reach.split_at_mut(code.len());
    flags[pc + 1..].fill(false);
    written.fill(false);
    for op in &code[..=pc] {
        if let (Some(d), _) = op.regs() {
            written[d as usize] = true;
        }
    }
    for op in &code[pc + 1..] {
        if let (Some(d), _) = op.regs() {
            if !written[d as usize] {
                r[d as usize] = Enclosure::UNWRITTEN;
            }
        }
    }
}

/// Every instruction from `start` on that some path reaches (`reach`), writes hulled.
fn all_paths(
    code: &[Op],
    consts: &[f64],
    r: &mut [Enclosure],
    reach: &mut [bool],
    start: usize,
) -> Result<bool, ProgramError> {
    let mut may_fail = false;
    for pc in start..code.len() {
        if !reach[pc] {
            continue;
        }
        match code[pc] {
            Op::Branch {
                a,
                cmp,
                b,
                then,
                other,
            } => {
                let d = decide(get(r, a), cmp, get(r, b));
                reach[then as usize] |= d != Some(false);
                reach[other as usize] |= d != Some(true);
            }
            Op::Jump { to } => reach[to as usize] = true,
            Op::Ret { value: true } => return Ok(true),
            Op::Ret { value: false } => {}
            Op::Fail => may_fail = true,
            op => {
                let (dst, v) = step(op, consts, r);
                let d = &mut r[dst as usize];
                *d = d.hull(v);
                // Not a terminator, so not the last instruction (validated).
                reach[pc + 1] = true;
            }
        }
    }
    if may_fail {
        Err(ProgramError::NoBranch)
    } else {
        Ok(false)
    }
}

/// The destination and the enclosure of a value instruction (not a jump or terminator).
#[inline(always)]
fn step(op: Op, consts: &[f64], r: &[Enclosure]) -> (u32, Enclosure) {
    let un = |a: u32, f: fn(Enclosure) -> Enclosure| un_with(r, a, f);
    match op {
        Op::Const { dst, k } => {
            let c = consts[k as usize];
            (dst, Enclosure::new(dn(c), up(c), false).normal())
        }
        Op::Copy { dst, a } => (dst, get(r, a)),
        Op::Add { dst, a, b } | Op::AddZ { dst, a, b } => (
            dst,
            bin(r, a, b, |x, y| {
                Enclosure::new(dn(x.lo + y.lo), up(x.hi + y.hi), false)
            }),
        ),
        Op::Sub { dst, a, b } | Op::SubZ { dst, a, b } => (
            dst,
            bin(r, a, b, |x, y| {
                Enclosure::new(dn(x.lo - y.hi), up(x.hi - y.lo), false)
            }),
        ),
        Op::Mul { dst, a, b } if a == b => (dst, un(a, square)),
        Op::Mul { dst, a, b } => (dst, bin(r, a, b, mul)),
        Op::Div { dst, a, b } => (dst, bin(r, a, b, div)),
        Op::Neg { dst, a } => (dst, un(a, Enclosure::neg)),
        Op::Abs { dst, a } => (dst, un(a, abs)),
        Op::Powi { dst, a: _, n: 0 } => (dst, Enclosure::point(1.0)),
        Op::Powi { dst, a, n } => (dst, un_with(r, a, |x| powi(x, n))),
        Op::Sqrt { dst, a } => (dst, un(a, sqrt)),
        Op::OddRoot { dst, a, k, odd } => {
            let q = consts[k as usize];
            let q = Enclosure::new(dn(q), up(q), false);
            (dst, un_with(r, a, |x| odd_root(x, q, odd)))
        }
        Op::Powf { dst, a, b } => (dst, bin(r, a, b, pow_positive_base)),
        Op::Root { dst, .. } => (dst, Enclosure::UNKNOWN),
        Op::Sin { dst, a } => (dst, un(a, |x| periodic(x, libm::sin, libm::cos))),
        Op::Cos { dst, a } => (dst, un(a, |x| periodic(x, libm::cos, |t| -libm::sin(t)))),
        Op::Tan { dst, a } => (dst, un(a, tan)),
        Op::Asin { dst, a } => (dst, un(a, |x| arc(x, libm::asin, false))),
        Op::Acos { dst, a } => (dst, un(a, |x| arc(x, libm::acos, true))),
        Op::Atan { dst, a } => (
            dst,
            un(a, |x| {
                Enclosure::new(dn4(libm::atan(x.lo)), up4(libm::atan(x.hi)), false)
            }),
        ),
        Op::Exp { dst, a } => (
            dst,
            un(a, |x| {
                Enclosure::new(dn4(libm::exp(x.lo)).max(0.0), up4(libm::exp(x.hi)), false)
            }),
        ),
        Op::Log { dst, a } => (dst, un(a, log)),
        // Control instructions are handled by the callers.
        Op::Branch { .. } | Op::Jump { .. } | Op::Ret { .. } | Op::Fail => (0, r[0]),
    }
}

/// `f` of the operand `a`; surely undefined in, surely undefined out.
#[inline(always)]
fn un_with(r: &[Enclosure], a: u32, f: impl Fn(Enclosure) -> Enclosure) -> Enclosure {
    let x = get(r, a);
    if x.defined() {
        f(x).or_nan(x.nan).normal()
    } else {
        x
    }
}

/// `f` of the operands `a`, `b`; surely undefined if either is.
#[inline(always)]
fn bin(
    r: &[Enclosure],
    a: u32,
    b: u32,
    f: impl Fn(Enclosure, Enclosure) -> Enclosure,
) -> Enclosure {
    let (x, y) = (get(r, a), get(r, b));
    if x.defined() && y.defined() {
        f(x, y).or_nan(x.nan | y.nan).normal()
    } else {
        Enclosure::UNDEFINED
    }
}

/// `x * x`: never negative.
fn square(x: Enclosure) -> Enclosure {
    let (l, h) = (x.lo * x.lo, x.hi * x.hi);
    if x.lo >= 0.0 {
        Enclosure::new(dn(l).max(0.0), up(h), false)
    } else if x.hi <= 0.0 {
        Enclosure::new(dn(h).max(0.0), up(l), false)
    } else {
        Enclosure::new(0.0, up(l.max(h)), false)
    }
}

/// The four end products; `0 * inf` (NaN) is skipped by `min`/`max`, as the product of 0 and
/// any finite value is 0.
fn mul(x: Enclosure, y: Enclosure) -> Enclosure {
    let (a, b, c, d) = (x.lo * y.lo, x.lo * y.hi, x.hi * y.lo, x.hi * y.hi);
    Enclosure::new(
        dn(a.min(b).min(c.min(d))),
        up(a.max(b).max(c.max(d))),
        false,
    )
}

/// `x / y`: unknown when `y` may be 0.
fn div(x: Enclosure, y: Enclosure) -> Enclosure {
    if y.lo <= 0.0 && y.hi >= 0.0 {
        return Enclosure::UNKNOWN;
    }
    let (a, b, c, d) = (x.lo / y.lo, x.lo / y.hi, x.hi / y.lo, x.hi / y.hi);
    Enclosure::new(
        dn(a.min(b).min(c.min(d))),
        up(a.max(b).max(c.max(d))),
        false,
    )
}

fn abs(x: Enclosure) -> Enclosure {
    if x.lo >= 0.0 {
        x
    } else if x.hi <= 0.0 {
        x.neg()
    } else {
        Enclosure::new(0.0, (-x.lo).max(x.hi), false)
    }
}

/// `v^m` for `v >= 0` by repeated squaring, each product rounded down (`up` false) or up.
fn pow_dir(v: f64, mut m: u32, upward: bool) -> f64 {
    let round = |x: f64| if upward { up(x) } else { dn(x).max(0.0) };
    let (mut acc, mut b) = (1.0, v);
    loop {
        if m & 1 == 1 {
            acc = round(acc * b);
        }
        m >>= 1;
        if m == 0 {
            return acc;
        }
        b = round(b * b);
    }
}

/// `x^n`, `n != 0`: `x^|n|` from the ends (monotone on each sign), then its reciprocal.
fn powi(x: Enclosure, n: i32) -> Enclosure {
    let m = n.unsigned_abs();
    let p = |v: f64, upward: bool| pow_dir(v, m, upward);
    let pos = if x.lo >= 0.0 {
        Enclosure::new(p(x.lo, false), p(x.hi, true), false)
    } else if m & 1 == 1 {
        // Odd: increasing through 0.
        let lo = -p(-x.lo, true);
        let hi = if x.hi >= 0.0 {
            p(x.hi, true)
        } else {
            -p(-x.hi, false)
        };
        Enclosure::new(lo, hi, false)
    } else if x.hi <= 0.0 {
        Enclosure::new(p(-x.hi, false), p(-x.lo, true), false)
    } else {
        Enclosure::new(0.0, p((-x.lo).max(x.hi), true), false)
    };
    if n > 0 {
        pos
    } else if pos.lo <= 0.0 && pos.hi >= 0.0 {
        Enclosure::UNKNOWN
    } else {
        Enclosure::new(dn(1.0 / pos.hi), up(1.0 / pos.lo), false)
    }
}

fn sqrt(x: Enclosure) -> Enclosure {
    if x.hi < 0.0 {
        return Enclosure::UNDEFINED;
    }
    let lo = if x.lo > 0.0 {
        dn(libm::sqrt(x.lo)).max(0.0)
    } else {
        0.0
    };
    Enclosure::new(lo, up(libm::sqrt(x.hi)), x.lo < 0.0)
}

/// `b^q` for `b >= 0` from the corners of the box: `b^q = exp(q ln b)` is monotone in `b` for
/// each `q` and in `q` for each `b`, so its extremes over the box are at corners.
fn pow_corners(b: Enclosure, q: Enclosure) -> Enclosure {
    let (w, x, y, z) = (
        libm::pow(b.lo, q.lo),
        libm::pow(b.lo, q.hi),
        libm::pow(b.hi, q.lo),
        libm::pow(b.hi, q.hi),
    );
    let lo = dn4(w.min(x).min(y.min(z))).max(0.0);
    // 0 to a negative power: undefined over the reals.
    Enclosure::new(lo, up4(w.max(x).max(y.max(z))), b.lo <= 0.0 && q.lo < 0.0)
}

/// [`Op::OddRoot`]: `|x|^q`, negated for a negative `x` when `odd`.
fn odd_root(x: Enclosure, q: Enclosure, odd: bool) -> Enclosure {
    let mag = |lo: f64, hi: f64| pow_corners(Enclosure::new(lo, hi, false), q);
    let sign = |e: Enclosure| if odd { e.neg() } else { e };
    if x.lo >= 0.0 {
        mag(x.lo, x.hi)
    } else if x.hi <= 0.0 {
        sign(mag(-x.hi, -x.lo))
    } else {
        sign(mag(0.0, -x.lo)).hull(mag(0.0, x.hi))
    }
}

/// [`Op::Powf`]: defined here only for a base surely positive.
fn pow_positive_base(x: Enclosure, y: Enclosure) -> Enclosure {
    if x.lo > 0.0 {
        pow_corners(x, y)
    } else {
        Enclosure::UNKNOWN
    }
}

/// `sin` or `cos` (`f`, with derivative `df`) over `x`. On an interval narrower than 1 (< pi),
/// `df` surely of one sign at both ends has no zero inside, so `f` is monotone; otherwise an
/// extremum may lie inside, a maximum only if `f > 0` at both ends (a minimum, where `f = -1`,
/// is more than pi/2 from any point where `f > 0`), a minimum only if `f < 0` at both.
fn periodic(x: Enclosure, f: fn(f64) -> f64, df: fn(f64) -> f64) -> Enclosure {
    let all = Enclosure::new(-1.0, 1.0, false);
    let width = x.hi - x.lo;
    if width.is_nan() || width >= 1.0 {
        return all;
    }
    let (a, b) = (f(x.lo), f(x.hi));
    let (da, db) = (df(x.lo), df(x.hi));
    let e = if dn4(da) > 0.0 && dn4(db) > 0.0 {
        Enclosure::new(dn4(a), up4(b), false)
    } else if up4(da) < 0.0 && up4(db) < 0.0 {
        Enclosure::new(dn4(b), up4(a), false)
    } else if dn4(a) > 0.0 && dn4(b) > 0.0 {
        Enclosure::new(dn4(a.min(b)), 1.0, false)
    } else if up4(a) < 0.0 && up4(b) < 0.0 {
        Enclosure::new(-1.0, up4(a.max(b)), false)
    } else {
        all
    };
    Enclosure::new(e.lo.max(-1.0), e.hi.min(1.0), false)
}

/// `tan` between two poles (`cos` surely of one sign at both ends of an interval < pi).
fn tan(x: Enclosure) -> Enclosure {
    let width = x.hi - x.lo;
    if width.is_nan() || width >= 1.0 {
        return Enclosure::UNKNOWN;
    }
    let (ca, cb) = (libm::cos(x.lo), libm::cos(x.hi));
    if (dn4(ca) > 0.0 && dn4(cb) > 0.0) || (up4(ca) < 0.0 && up4(cb) < 0.0) {
        Enclosure::new(dn4(libm::tan(x.lo)), up4(libm::tan(x.hi)), false)
    } else {
        Enclosure::UNKNOWN
    }
}

/// `asin` (increasing) or `acos` (`decreasing`) on the part of `x` in `[-1, 1]`.
fn arc(x: Enclosure, f: fn(f64) -> f64, decreasing: bool) -> Enclosure {
    if x.hi < -1.0 || x.lo > 1.0 {
        return Enclosure::UNDEFINED;
    }
    let (a, b) = (f(x.lo.max(-1.0)), f(x.hi.min(1.0)));
    let (l, h) = if decreasing { (b, a) } else { (a, b) };
    Enclosure::new(dn4(l), up4(h), x.lo < -1.0 || x.hi > 1.0)
}

/// `ln` on the positive part of `x` (`ln 0 = -inf`, as in plain evaluation).
fn log(x: Enclosure) -> Enclosure {
    if x.hi < 0.0 {
        return Enclosure::UNDEFINED;
    }
    let lo = if x.lo > 0.0 {
        dn4(libm::log(x.lo))
    } else {
        -INF
    };
    let hi = if x.hi > 0.0 {
        up4(libm::log(x.hi))
    } else {
        -INF
    };
    Enclosure::new(lo, hi, x.lo <= 0.0)
}
