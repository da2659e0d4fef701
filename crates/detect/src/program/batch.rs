//! Batch evaluation: the program run on [`LANES`] obstacles at a time, bit for bit the
//! verdicts of [`Program::eval`].
//!
//! The scalar interpreter pays one dispatch per instruction and point; here each instruction
//! is dispatched once per batch and applied to all its lanes, so cheap arithmetic runs as a
//! vectorisable loop. Control flow is tracked per lane by a bit mask of the lanes that reach
//! each instruction (jumps only go forward, so one pass over the code in order sees every
//! lane's path): a branch splits its mask between its two targets, `Ret` records the verdict
//! of its lanes, and an instruction no lane reaches is skipped.
//!
//! Each lane computes exactly the operations of [`Program::eval`], in the same order, with the
//! same elementary functions, so the verdicts are the scalar program's bit for bit. Cheap
//! operations are computed for all lanes, the lanes that do not reach them included; this
//! changes no verdict because a lane only reads a register whose writer it ran: a register
//! written by one instruction holds, for every lane that ran it, that lane's value; a register
//! written by several (the value of a `piecewise`, the inputs) is stored only for the lanes
//! that reach the writer. Costly operations (roots, `sin`, `powf`, ...), and every operation
//! or comparison that few lanes reach, run only for the lanes that reach them.
//!
//! Uniform registers (constants, parameters the program does not write, and operations on
//! those only, each in a register of its own) are computed once per call, before the first
//! batch, by lane 0 and copied to every lane, and their instructions are left out of the
//! batches' pass: a lane that reaches one finds the value it would have computed.

use super::{check_param_count, math, Cmp, Op, Program, ProgramError, Reg};
use crate::roots::{sign_change_root, MAX_DEGREE};

/// Obstacles per batch: one bit of a `u64` mask each.
pub const LANES: usize = 64;

// The masks are `u64`s; lanes are packed and unpacked eight at a time.
const _: () = assert!(LANES <= 64 && LANES % 8 == 0);

/// One register of a batch: a value per lane.
pub type Lanes = [f64; LANES];

/// Reaching lanes up to which an instruction runs lane by lane rather than on the whole batch
/// (a lane costs about five times its share of a whole-batch operation).
const SPARSE_MAX: u32 = LANES as u32 / 5;

/// Why a batch could not be evaluated: the first failing obstacle and why.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BatchError {
    /// Index of the first obstacle (in input order) whose evaluation fails; 0 for errors of
    /// the arguments.
    pub index: usize,
    /// The scalar program's error there, or the argument error.
    pub error: ProgramError,
}

impl Program<'_> {
    /// The argument checks every batch entry point makes: the parameter count, and one
    /// verdict slot per point.
    pub(crate) fn check_batch(
        &self,
        params: &[f64],
        xo: &[f64],
        yo: &[f64],
        out: &[bool],
    ) -> Result<(), BatchError> {
        let arg = |error| BatchError { index: 0, error };
        check_param_count(self.n_params, params).map_err(arg)?;
        if xo.len() != out.len() || yo.len() != out.len() {
            return Err(arg(ProgramError::LengthMismatch {
                xo: xo.len(),
                yo: yo.len(),
                out: out.len(),
            }));
        }
        Ok(())
    }

    /// `unsafe(xo[i], yo[i])` into `out[i]` for every `i`, as [`Program::eval`] would answer,
    /// bit for bit. `regs` needs [`Program::n_regs`] entries and `reach`
    /// [`Program::batch_reach_len`]; their contents on entry do not matter. Allocation-free.
    ///
    /// Errors: [`ProgramError::ParamCount`], [`ProgramError::ScratchTooSmall`],
    /// [`ProgramError::LengthMismatch`] for the arguments (`index` 0);
    /// [`ProgramError::NoBranch`] at the first obstacle where the formula is undefined (then
    /// `out` is written up to that obstacle's batch).
    ///
    /// ```
    /// use corners_detect::program::{Cmp, Lanes, Op, Program, LANES};
    /// // unsafe(xo, yo) = xo <= yo
    /// let code = [
    ///     Op::Branch { a: 0, cmp: Cmp::Le, b: 1, then: 1, other: 2 },
    ///     Op::Ret { value: true },
    ///     Op::Ret { value: false },
    /// ];
    /// let p = Program::new(&code, &[], 2, 0).unwrap();
    /// let xo: Vec<f64> = (0..100).map(f64::from).collect();
    /// let yo = vec![50.0; 100];
    /// let mut out = vec![false; 100];
    /// let mut regs = [[0.0; LANES]; 2];
    /// let mut reach = vec![0u64; p.batch_reach_len()];
    /// p.eval_batch(&[], &xo, &yo, &mut out, &mut regs, &mut reach).unwrap();
    /// assert!(out[50] && !out[51]);
    /// ```
    pub fn eval_batch(
        &self,
        params: &[f64],
        xo: &[f64],
        yo: &[f64],
        out: &mut [bool],
        regs: &mut [Lanes],
        reach: &mut [u64],
    ) -> Result<(), BatchError> {
        let arg = |error| BatchError { index: 0, error };
        self.check_batch(params, xo, yo, out)?;
        let too_small = |needed, found| arg(ProgramError::ScratchTooSmall { needed, found });
        let (n_regs, n_reach) = (self.n_regs, self.batch_reach_len());
        let found = regs.len();
        let r = regs.get_mut(..n_regs).ok_or(too_small(n_regs, found))?;
        let found = reach.len();
        let reach = reach.get_mut(..n_reach).ok_or(too_small(n_reach, found))?;
        let (masks, rest) = reach.split_at_mut(self.code.len());
        let (flags, rest) = rest.split_at_mut(n_regs);
        let (live, next) = rest.split_at_mut(self.code.len());
        let live = prepare(self.code, self.consts, params, r, flags, live, next);
        for (b, ((x, y), o)) in xo
            .chunks(LANES)
            .zip(yo.chunks(LANES))
            .zip(out.chunks_mut(LANES))
            .enumerate()
        {
            let len = x.len();
            r[0][..len].copy_from_slice(x);
            r[1][..len].copy_from_slice(y);
            r[0][len..].fill(0.0);
            r[1][len..].fill(0.0);
            // Every batch, as every scalar evaluation, when the program writes them.
            for ((p, ri), f) in params.iter().zip(&mut r[2..]).zip(&flags[2..]) {
                if *f == SHARED {
                    *ri = [*p; LANES];
                }
            }
            // Chunks are not empty: 1 <= len <= LANES <= 64.
            let all = u64::MAX >> (64 - len);
            let (verdicts, failed) = run(self.code, self.consts, r, masks, flags, live, next, all);
            if failed != 0 {
                return Err(BatchError {
                    index: b * LANES + failed.trailing_zeros() as usize,
                    error: ProgramError::NoBranch,
                });
            }
            for (v, bit) in o.iter_mut().zip(&BIT) {
                *v = verdicts & bit != 0;
            }
        }
        Ok(())
    }

    /// The length [`Program::eval_batch`] needs of its `reach` slice: a mask, a list entry
    /// and a jump target per instruction, and a flag per register.
    pub fn batch_reach_len(&self) -> usize {
        3 * self.code.len() + self.n_regs
    }
}

/// Register flag: written by several instructions (the inputs count as one).
const SHARED: u64 = 1;

/// Register flag: the same value in every lane and batch of a call (a constant, a parameter
/// the program does not write, or an operation on such registers only, in a register of its
/// own), computed once per call before the first batch.
const UNIFORM: u64 = 2;

/// The work of a call before its first batch: the register `flags`, the uniform registers
/// computed and the parameters loaded, `next[pc]` the first instruction from `pc` on that a
/// batch runs, and the list of those instructions (the returned prefix of `live`).
///
/// A uniform instruction is skipped by every batch: its register already holds, in every
/// lane, the value the instruction computes, because its operands hold the same values in
/// every lane (induction over the code, in order: every operand is a constant, a parameter
/// or an earlier uniform register).
fn prepare<'l>(
    code: &[Op],
    consts: &[f64],
    params: &[f64],
    r: &mut [Lanes],
    flags: &mut [u64],
    live: &'l mut [u64],
    next: &mut [u64],
) -> &'l [u64] {
    flags.fill(0);
    flags[..2 + params.len()].fill(1);
    for op in code {
        if let (Some(d), _) = op.regs() {
            flags[d as usize] += 1;
        }
    }
    for f in flags.iter_mut() {
        *f = if *f > 1 { SHARED } else { 0 };
    }
    for ((p, ri), f) in params.iter().zip(&mut r[2..]).zip(&mut flags[2..]) {
        *ri = [*p; LANES];
        if *f == 0 {
            *f = UNIFORM;
        }
    }
    for op in code {
        let d = match op.regs() {
            (Some(d), _) if flags[d as usize] == 0 && reads_uniform(op, flags) => d as usize,
            _ => continue,
        };
        // Lane 0 computes it (as every lane would), then every lane gets it.
        let w = Write {
            m: 1,
            few: true,
            flags,
        };
        exec(op, consts, r, w);
        r[d] = [r[d][0]; LANES];
        flags[d] = UNIFORM;
    }
    let mut n = 0;
    let mut first = code.len() as u64;
    for pc in (0..code.len()).rev() {
        let uniform = matches!(code[pc].regs(), (Some(d), _) if flags[d as usize] == UNIFORM);
        if !uniform {
            first = pc as u64;
            n += 1;
        }
        next[pc] = first;
    }
    let live = &mut live[..n];
    let mut k = 0;
    for (pc, op) in code.iter().enumerate() {
        if !matches!(op.regs(), (Some(d), _) if flags[d as usize] == UNIFORM) {
            live[k] = pc as u64;
            k += 1;
        }
    }
    live
}

/// Whether every register `op` reads is uniform.
fn reads_uniform(op: &Op, flags: &[u64]) -> bool {
    let uniform = |reg: Reg| flags[reg as usize] == UNIFORM;
    match *op {
        Op::Root { a, n, .. } => (a..a + n).all(uniform),
        _ => op.regs().1.into_iter().flatten().all(uniform),
    }
}

/// One batch: the lanes `all` enter at instruction 0 and run the instructions of `live`
/// (every other one is uniform, see [`prepare`]); returns the masks of the lanes that return
/// `true` and of those that fail.
#[allow(clippy::too_many_arguments)]
fn run(
    code: &[Op],
    consts: &[f64],
    r: &mut [Lanes],
    masks: &mut [u64],
    flags: &[u64],
    live: &[u64],
    next: &[u64],
    all: u64,
) -> (u64, u64) {
    masks.fill(0);
    let (mut verdicts, mut failed) = (0u64, 0u64);
    let mut fall = all;
    // Whether `m` has few lanes, recounted only when it changes (no `popcnt` instruction
    // in baseline x86-64, and a run of straight-line code keeps its mask).
    let (mut counted, mut few) = (0u64, true);
    for &pc in live {
        let pc = pc as usize;
        let m = fall | masks[pc];
        fall = m;
        if m == 0 {
            continue;
        }
        if m != counted {
            (counted, few) = (m, m.count_ones() <= SPARSE_MAX);
        }
        let op = &code[pc];
        match *op {
            Op::Branch {
                a,
                cmp,
                b,
                then,
                other,
            } => {
                let (a, b) = (&r[a as usize], &r[b as usize]);
                let holds = compare(a, cmp, b, m, few);
                masks[next[then as usize] as usize] |= holds;
                masks[next[other as usize] as usize] |= m & !holds;
                fall = 0;
            }
            Op::Jump { to } => {
                masks[next[to as usize] as usize] |= m;
                fall = 0;
            }
            Op::Ret { value } => {
                if value {
                    verdicts |= m;
                }
                fall = 0;
            }
            Op::Fail => {
                failed |= m;
                fall = 0;
            }
            _ => exec(op, consts, r, Write { m, few, flags }),
        }
    }
    (verdicts, failed)
}

/// The instruction `op` (not a jump, `Ret` or `Fail`) for the lanes of `w.m`.
#[inline(always)]
fn exec(op: &Op, consts: &[f64], r: &mut [Lanes], w: Write<'_>) {
    let m = w.m;
    match *op {
        // (Register 0 is read and ignored.)
        Op::Const { dst, k } => {
            let k = consts[k as usize];
            w.unary(r, dst, 0, |_| k)
        }
        Op::Copy { dst, a } => w.unary(r, dst, a, |x| x),
        Op::Add { dst, a, b } => w.binary(r, dst, a, b, |x, y| x + y),
        Op::Sub { dst, a, b } => w.binary(r, dst, a, b, |x, y| x - y),
        Op::AddZ { dst, a, b } => w.binary(r, dst, a, b, |x, y| (x + y) + 0.0),
        Op::SubZ { dst, a, b } => w.binary(r, dst, a, b, |x, y| (x - y) + 0.0),
        Op::Mul { dst, a, b } => w.binary(r, dst, a, b, |x, y| x * y),
        Op::Div { dst, a, b } => w.binary(r, dst, a, b, |x, y| x / y),
        Op::Neg { dst, a } => w.unary(r, dst, a, |x| -x),
        Op::Abs { dst, a } => w.unary(r, dst, a, math::abs),
        Op::Sqrt { dst, a } => w.unary(r, dst, a, math::sqrt),
        Op::Powi { dst, a, n } => sparse(r, dst, m, |r, i| math::powi(r[a as usize][i], n)),
        Op::OddRoot { dst, a, k, odd } => {
            let q = consts[k as usize];
            sparse(r, dst, m, |r, i| {
                let x = r[a as usize][i];
                let v = math::powf(math::abs(x), q);
                if x < 0.0 && odd {
                    -v
                } else {
                    v
                }
            })
        }
        Op::Root { dst, a, n, index } => {
            let mut c = [0.0; MAX_DEGREE + 1];
            let c = &mut c[..n as usize];
            sparse(r, dst, m, |r, i| {
                for (j, cj) in c.iter_mut().enumerate() {
                    *cj = r[a as usize + j][i];
                }
                sign_change_root(c, index)
            })
        }
        Op::Powf { dst, a, b } => sparse(r, dst, m, |r, i| {
            math::powf(r[a as usize][i], r[b as usize][i])
        }),
        Op::Sin { dst, a } => sparse(r, dst, m, |r, i| math::sin(r[a as usize][i])),
        Op::Cos { dst, a } => sparse(r, dst, m, |r, i| math::cos(r[a as usize][i])),
        Op::Tan { dst, a } => sparse(r, dst, m, |r, i| math::tan(r[a as usize][i])),
        Op::Asin { dst, a } => sparse(r, dst, m, |r, i| math::asin(r[a as usize][i])),
        Op::Acos { dst, a } => sparse(r, dst, m, |r, i| math::acos(r[a as usize][i])),
        Op::Atan { dst, a } => sparse(r, dst, m, |r, i| math::atan(r[a as usize][i])),
        Op::Exp { dst, a } => sparse(r, dst, m, |r, i| math::exp(r[a as usize][i])),
        Op::Log { dst, a } => sparse(r, dst, m, |r, i| math::ln(r[a as usize][i])),
        Op::Branch { .. } | Op::Jump { .. } | Op::Ret { .. } | Op::Fail => {}
    }
}

/// How an instruction stores: `m` the lanes that reach it, `few` whether they are at most
/// [`SPARSE_MAX`], `flags` those of the registers.
#[derive(Clone, Copy)]
struct Write<'s> {
    m: u64,
    few: bool,
    flags: &'s [u64],
}

impl Write<'_> {
    #[inline(always)]
    fn shared(self, d: usize) -> bool {
        self.flags[d] == SHARED
    }

    /// `r[dst] = t` for every lane, or only for the lanes of `m` when `dst` is shared.
    #[inline(always)]
    fn put(self, r: &mut [Lanes], dst: u32, t: Lanes) {
        let d = &mut r[dst as usize];
        if !self.shared(dst as usize) {
            *d = t;
        } else {
            // A branch-free select on the bits, which the compiler vectorises.
            for ((di, ti), bit) in d.iter_mut().zip(t).zip(&BIT) {
                *di = if self.m & bit != 0 { ti } else { *di };
            }
        }
    }

    #[inline(always)]
    fn unary(self, r: &mut [Lanes], dst: u32, a: u32, f: impl Fn(f64) -> f64) {
        let (d, a) = (dst as usize, a as usize);
        if self.few {
            sparse(r, dst, self.m, |r, i| f(r[a][i]));
        } else if !self.shared(d) && d > a {
            // In place (the common case: a fresh register computed from older ones).
            let (lo, hi) = r.split_at_mut(d);
            for (o, x) in hi[0].iter_mut().zip(&lo[a]) {
                *o = f(*x);
            }
        } else {
            let a = &r[a];
            let t = core::array::from_fn(|i| f(a[i]));
            self.put(r, dst, t);
        }
    }

    #[inline(always)]
    fn binary(self, r: &mut [Lanes], dst: u32, a: u32, b: u32, f: impl Fn(f64, f64) -> f64) {
        let (d, a, b) = (dst as usize, a as usize, b as usize);
        if self.few {
            sparse(r, dst, self.m, |r, i| f(r[a][i], r[b][i]));
        } else if !self.shared(d) && d > a && d > b {
            let (lo, hi) = r.split_at_mut(d);
            for ((o, x), y) in hi[0].iter_mut().zip(&lo[a]).zip(&lo[b]) {
                *o = f(*x, *y);
            }
        } else {
            let (a, b) = (&r[a], &r[b]);
            let t = core::array::from_fn(|i| f(a[i], b[i]));
            self.put(r, dst, t);
        }
    }
}

/// `BIT[i]`: lane `i`'s bit in a mask.
const BIT: [u64; LANES] = {
    let mut bit = [0u64; LANES];
    let mut i = 0;
    while i < LANES {
        bit[i] = 1 << i;
        i += 1;
    }
    bit
};

/// `r[dst][i] = f(r, i)` for the lanes of `m` only.
#[inline(always)]
fn sparse(r: &mut [Lanes], dst: u32, mut m: u64, mut f: impl FnMut(&[Lanes], usize) -> f64) {
    while m != 0 {
        let i = m.trailing_zeros() as usize;
        let v = f(r, i);
        r[dst as usize][i] = v;
        m &= m - 1;
    }
}

/// The lanes of `m` where `a[i] CMP b[i]` holds ([`Cmp::holds`]): lane by lane when they
/// are `few`, else for the whole batch, each lane's bit selected and OR-ed together, a loop
/// the compiler vectorises (a shift by the lane index would not be).
#[inline(always)]
fn compare(a: &Lanes, cmp: Cmp, b: &Lanes, m: u64, few: bool) -> u64 {
    #[inline(always)]
    fn bits(a: &Lanes, b: &Lanes, m: u64, few: bool, f: impl Fn(f64, f64) -> bool) -> u64 {
        let mut holds = 0u64;
        if few {
            let mut rest = m;
            while rest != 0 {
                let i = rest.trailing_zeros() as usize;
                if f(a[i], b[i]) {
                    holds |= 1 << i;
                }
                rest &= rest - 1;
            }
        } else {
            for ((x, y), bit) in a.iter().zip(b).zip(&BIT) {
                holds |= if f(*x, *y) { *bit } else { 0 };
            }
            holds &= m;
        }
        holds
    }
    match cmp {
        Cmp::Lt => bits(a, b, m, few, |x, y| x < y),
        Cmp::Le => bits(a, b, m, few, |x, y| x <= y),
        Cmp::Eq => bits(a, b, m, few, |x, y| x == y),
        Cmp::Ne => bits(a, b, m, few, |x, y| x != y),
        Cmp::Ge => bits(a, b, m, few, |x, y| x >= y),
        Cmp::Gt => bits(a, b, m, few, |x, y| x > y),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    proptest! {
        /// Comparisons packed into masks, whole-batch and lane by lane, against one bit at a time.
        #[test]
        fn masks_bit_by_bit(
            m in any::<u64>().prop_map(|m| m & (u64::MAX >> (64 - LANES))),
            a in proptest::array::uniform32(prop_oneof![-2.0f64..2.0, Just(f64::NAN), Just(-0.0)]),
            b in proptest::array::uniform32(prop_oneof![-2.0f64..2.0, Just(f64::NAN), Just(0.0)]),
        ) {
            // 64 lanes from 32 values each, b rotated against a.
            let a: Lanes = core::array::from_fn(|i| a[i % 32]);
            let b: Lanes = core::array::from_fn(|i| b[(i + 7) % 32]);
            for cmp in [Cmp::Lt, Cmp::Le, Cmp::Eq, Cmp::Ne, Cmp::Ge, Cmp::Gt] {
                let want = (0..LANES).fold(0u64, |w, i| w | u64::from(cmp.holds(a[i], b[i])) << i);
                prop_assert_eq!(compare(&a, cmp, &b, m, false), want & m, "{:?} on {:x}", cmp, m);
                prop_assert_eq!(compare(&a, cmp, &b, m, true), want & m, "{:?} on {:x}", cmp, m);
            }
        }
    }
}
