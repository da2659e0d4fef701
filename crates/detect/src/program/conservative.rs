//! Conservative evaluation: the program run on outward-rounded enclosures instead of `f64`
//! values, so that rounding can only turn "safe" into "unsafe".
//!
//! # Enclosures
//! Each register holds an [`Enclosure`] (the `corners-interval` crate, whose source the
//! generated Rust modules embed for their `is_unsafe_conservative`: one arithmetic for both):
//! a closed interval `[lo, hi]` of reals and a flag `nan`, "the value may be undefined". The
//! inputs (`xo`, `yo`, the parameters) are points. A constant `c` of the program is widened to
//! `[c⁻, c⁺]` (its neighbouring floats), which holds every real that rounds to `c`: the
//! formula's rational constants and `pi`. Each operation maps enclosures of its operands to an
//! enclosure of every real result (see `corners_interval` for the rounding and the error
//! bounds of the elementary functions). [`Op::Root`] (the transition points `root_k`) is
//! [`corners_interval::root_enclosure`]: `f64` isolation of the midpoint polynomial's sign
//! changes, then a certificate over the whole coefficient box (around each root an interval
//! where every member changes sign and is monotone, the rest of a root bound proven root-free);
//! where it fails (a leading coefficient that may vanish, a double root or near-tangency in the
//! box) the value is unknown, `[-inf, inf]`, maybe undefined.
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
//! # Fast path: certifying plain evaluation
//! Before any of this, [`Program::eval_conservative`] runs plain evaluation with a running
//! error bound per register (the `ball` module, the instruction loop over
//! `corners_interval::ball`'s rules, which the generated Rust modules share: the value of
//! [`Program::eval`] and a radius that bounds its distance to the exact value, from the
//! operands' radii and the operation's rounding). Where every branch on plain evaluation's
//! path is decided by those bounds, the exact evaluation takes the same path, and its verdict
//! (plain evaluation's) is returned without intervals. At the first branch the bounds do not
//! decide (within rounding distance of an atom's boundary, a NaN, or an operation without a
//! bound: odd roots, `root_k`), the evaluation above starts over on enclosures. So the
//! guarantee is the same, and the fast path changes only the cost.
//!
//! # Cost
//! No allocation; the registers live in a caller's `&mut [Enclosure]`, the reach flags of the
//! undecided case in a `&mut [bool]`. Away from the boundary, the fast path costs about 1.5-1.7
//! times plain evaluation (callgrind instruction counts on uav, dubins, figure1, acasx); a
//! point where it does not decide adds the interval evaluation, a few more floating-point
//! operations per instruction than plain evaluation (a product takes four, a bound's widening
//! three), and an undecided branch there two more passes over the code. See `BENCHMARKS.md`.

use super::{check_param_count, Cmp, Op, Program, ProgramError};

pub use corners_interval::Enclosure;
use corners_interval::{self as iv, dn, up};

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
    let t = match cmp {
        Cmp::Lt => iv::lt(x, y),
        Cmp::Le => iv::le(x, y),
        Cmp::Gt => iv::gt(x, y),
        Cmp::Ge => iv::ge(x, y),
        Cmp::Eq => iv::eq(x, y),
        Cmp::Ne => iv::ne(x, y),
    };
    t.decided()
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
        check_param_count(self.n_params, params)?;
        let too_small =
            |needed: usize, found: usize| ProgramError::ScratchTooSmall { needed, found };
        let (n_regs, n_code) = (self.n_regs, self.conservative_reach_len());
        let found = regs.len();
        let r = regs.get_mut(..n_regs).ok_or(too_small(n_regs, found))?;
        let found = reach.len();
        let reach = reach.get_mut(..n_code).ok_or(too_small(n_code, found))?;
        // The fast path: plain evaluation with error bounds, decided at every branch.
        let exact = |x: f64| Enclosure::new(x, 0.0, false);
        r[0] = exact(xo);
        r[1] = exact(yo);
        for (ri, &p) in r[2..].iter_mut().zip(params) {
            *ri = exact(p);
        }
        if let Some(verdict) = super::ball::run(self.code, self.consts, r) {
            return verdict;
        }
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
    // Each operation is passed as a function item (not a pointer), so that it is inlined.
    let x = |a: u32| get(r, a);
    match op {
        Op::Const { dst, k } => (dst, Enclosure::constant(consts[k as usize])),
        Op::Copy { dst, a } => (dst, x(a)),
        Op::Add { dst, a, b } | Op::AddZ { dst, a, b } => (dst, iv::bin(x(a), x(b), iv::add)),
        Op::Sub { dst, a, b } | Op::SubZ { dst, a, b } => (dst, iv::bin(x(a), x(b), iv::sub)),
        Op::Mul { dst, a, b } if a == b => (dst, iv::un(x(a), iv::square)),
        Op::Mul { dst, a, b } => (dst, iv::bin(x(a), x(b), iv::mul)),
        Op::Div { dst, a, b } => (dst, iv::bin(x(a), x(b), iv::div)),
        Op::Neg { dst, a } => (dst, iv::un(x(a), Enclosure::negated)),
        Op::Abs { dst, a } => (dst, iv::un(x(a), iv::abs)),
        Op::Powi { dst, a, n } => (dst, x(a).powi(n)),
        Op::Sqrt { dst, a } => (dst, iv::un(x(a), iv::sqrt)),
        Op::OddRoot { dst, a, k, odd } => {
            let q = consts[k as usize];
            let q = Enclosure::new(dn(q), up(q), false);
            (dst, x(a).odd_root(q, odd))
        }
        Op::Powf { dst, a, b } => (dst, iv::bin(x(a), x(b), iv::pow_positive_base)),
        Op::Root { dst, a, n, index } => (dst, root(r, a, n, index)),
        Op::Sin { dst, a } => (dst, x(a).sin()),
        Op::Cos { dst, a } => (dst, x(a).cos()),
        Op::Tan { dst, a } => (dst, iv::un(x(a), iv::tan)),
        Op::Asin { dst, a } => (dst, x(a).asin()),
        Op::Acos { dst, a } => (dst, x(a).acos()),
        Op::Atan { dst, a } => (dst, iv::un(x(a), iv::atan)),
        Op::Exp { dst, a } => (dst, iv::un(x(a), iv::exp)),
        Op::Log { dst, a } => (dst, iv::un(x(a), iv::ln)),
        // Control instructions are handled by the callers.
        Op::Branch { .. } | Op::Jump { .. } | Op::Ret { .. } | Op::Fail => (0, r[0]),
    }
}

/// The enclosure of `root_index` of the coefficients in registers `a..a + n` (out of line: the
/// coefficient array stays off the interpreter loop's frame).
#[inline(never)]
fn root(r: &[Enclosure], a: u32, n: u32, index: u32) -> Enclosure {
    let mut c = [Enclosure::UNKNOWN; iv::ROOT_MAX_DEGREE + 1];
    // `Program::new` checks `n <= MAX_DEGREE + 1`; a longer list would be unknown anyway.
    let n = (n as usize).min(c.len());
    for (i, k) in c[..n].iter_mut().enumerate() {
        *k = get(r, a + i as u32);
    }
    let roots: iv::RootIsolation = crate::roots::sign_change_roots;
    iv::root_enclosure(&c[..n], index, roots)
}
