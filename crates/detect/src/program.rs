//! Evaluation of compiled unsafe regions: a flat register machine, no allocation.
//!
//! A generated region is a quantifier-free formula `unsafe(xo, yo)` (active-corners paper,
//! Eq. 6). The `corners` crate compiles it (`corners::compile`) into a [`Program`]: a flat
//! list of [`Op`]s over `f64` registers, in the manner of egg's `RecExpr` arena, with every
//! common subexpression computed once, `and`/`or` short-circuiting through forward jumps and
//! `piecewise` expressions as conditional jumps. This module runs it: no recursion, no
//! allocation, the registers in a caller-provided scratch slice.
//!
//! # Register layout
//! Register 0 holds `xo`, register 1 `yo`, registers `2 .. 2 + n_params` the parameters in
//! declaration order; the others are temporaries written by the program.
//!
//! # Semantics
//! The program computes the same `f64` operations, in the same order, as the tree walk
//! `Formula::eval` of `corners-expr`: a relation with a NaN operand is false (and its
//! negation true), a `piecewise` with no applicable branch is an error
//! ([`ProgramError::NoBranch`]). With the `std` feature, the elementary functions are std's,
//! so the verdicts agree bit for bit with `Formula::eval`; without it they are `libm`'s, which
//! may differ from the platform's in the last unit in the last place.
//!
//! # Conservative evaluation
//! [`Program::eval_conservative`] runs the same program on outward-rounded enclosures
//! ([`conservative`]): rounding can only turn "safe" into "unsafe", so its "safe" is a proof
//! over the reals. Away from the boundary its verdict is [`Program::eval`]'s. It first certifies
//! plain evaluation's path with running error bounds, and evaluates on enclosures only where
//! those do not decide a branch.
//!
//! # Batches
//! [`Program::eval_batch`] evaluates a slice of obstacles [`LANES`] at a time, with the verdicts
//! of [`Program::eval`] bit for bit; with the `rayon` feature, `Program::eval_batch_par`
//! spreads a large slice over a thread pool.
//!
//! # Safety of untrusted programs
//! A [`Program`] is validated when it is made ([`Program::new`]): every register, constant
//! and jump target is in range, jumps go forward only, and control cannot run past the last
//! instruction. So evaluation always terminates (in at most `code.len()` steps) and never
//! panics, whatever the program's origin (e.g. JSON from `corners region --format program`).
//!
//! ```
//! use corners_detect::program::{Cmp, Op, Program};
//! // unsafe(xo, yo) = xo^2 + yo^2 <= p0  (a disc of radius sqrt(p0))
//! let code = [
//!     Op::Mul { dst: 3, a: 0, b: 0 },
//!     Op::Mul { dst: 4, a: 1, b: 1 },
//!     Op::AddZ { dst: 5, a: 3, b: 4 },
//!     Op::Branch { a: 5, cmp: Cmp::Le, b: 2, then: 4, other: 5 },
//!     Op::Ret { value: true },
//!     Op::Ret { value: false },
//! ];
//! let program = Program::new(&code, &[], 6, 1).unwrap();
//! let mut scratch = [0.0; 6];
//! assert_eq!(program.eval(&[4.0], 1.0, 1.0, &mut scratch), Ok(true));
//! assert_eq!(program.eval(&[4.0], 2.0, 1.0, &mut scratch), Ok(false));
//! ```

use core::fmt;

mod ball;
mod batch;
pub mod conservative;
#[cfg(feature = "rayon")]
mod par;
pub use batch::{BatchError, Lanes, LANES};
pub use conservative::Enclosure;
#[cfg(feature = "rayon")]
pub use par::PAR_CHUNK;

/// A register index (into the scratch slice).
pub type Reg = u32;

/// A comparison of two registers; NaN compares false with everything (IEEE 754), so
/// `Ne` is the only one that holds for a NaN operand.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "lowercase"))]
pub enum Cmp {
    /// `a < b`
    Lt,
    /// `a <= b`
    Le,
    /// `a == b`
    Eq,
    /// `a != b`
    Ne,
    /// `a >= b`
    Ge,
    /// `a > b`
    Gt,
}

impl Cmp {
    /// Whether `a CMP b` holds (with IEEE 754 comparisons).
    ///
    /// ```
    /// use corners_detect::program::Cmp;
    /// assert!(Cmp::Le.holds(1.0, 1.0));
    /// assert!(!Cmp::Ge.holds(f64::NAN, 0.0) && Cmp::Ne.holds(f64::NAN, 0.0));
    /// ```
    #[inline]
    pub fn holds(self, a: f64, b: f64) -> bool {
        match self {
            Cmp::Lt => a < b,
            Cmp::Le => a <= b,
            Cmp::Eq => a == b,
            Cmp::Ne => a != b,
            Cmp::Ge => a >= b,
            Cmp::Gt => a > b,
        }
    }
}

/// One instruction. `dst`, `a`, `b` are registers, `k` an index into the constants; `then`,
/// `other`, `to` are instruction indices, always later than the instruction itself.
/// Every instruction but the jumps and `Ret`/`Fail` continues with the next one.
///
/// ```
/// use corners_detect::program::Op;
/// assert!(Op::Ret { value: true }.is_terminator());
/// assert!(!Op::Add { dst: 2, a: 0, b: 1 }.is_terminator());
/// ```
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
#[cfg_attr(feature = "serde", derive(serde::Serialize, serde::Deserialize))]
#[cfg_attr(feature = "serde", serde(rename_all = "snake_case"))]
pub enum Op {
    /// `r[dst] = consts[k]`
    Const {
        /// Destination register.
        dst: Reg,
        /// Constant index.
        k: u32,
    },
    /// `r[dst] = r[a]`
    Copy {
        /// Destination register.
        dst: Reg,
        /// Source register.
        a: Reg,
    },
    /// `r[dst] = r[a] + r[b]`
    Add {
        /// Destination register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `r[dst] = r[a] - r[b]`
    Sub {
        /// Destination register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `r[dst] = (r[a] + r[b]) + 0.0`: the last step of a sum. The tree walk starts a sum
    /// from `+0.0`, which turns a sum of negative zeros into `+0.0`; adding `+0.0` at the end
    /// does the same and changes nothing else.
    AddZ {
        /// Destination register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `r[dst] = (r[a] - r[b]) + 0.0`, as [`Op::AddZ`].
    SubZ {
        /// Destination register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `r[dst] = r[a] * r[b]`
    Mul {
        /// Destination register.
        dst: Reg,
        /// Left operand.
        a: Reg,
        /// Right operand.
        b: Reg,
    },
    /// `r[dst] = r[a] / r[b]`
    Div {
        /// Destination register.
        dst: Reg,
        /// Dividend.
        a: Reg,
        /// Divisor.
        b: Reg,
    },
    /// `r[dst] = -r[a]`
    Neg {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// `r[dst] = r[a]^n` by repeated squaring (std's `f64::powi`, compiler-rt's `__powidf2`).
    Powi {
        /// Destination register.
        dst: Reg,
        /// Base.
        a: Reg,
        /// Exponent.
        n: i32,
    },
    /// `r[dst] = sqrt(r[a])` (NaN for a negative operand).
    Sqrt {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// The real power `r[a]^q` of a rational `q = consts[k]` with an odd denominator:
    /// `|r[a]|^q`, negated when `r[a] < 0` and `odd` (the numerator of `q` is odd), so
    /// `(-8)^(1/3) = -2`.
    OddRoot {
        /// Destination register.
        dst: Reg,
        /// Base.
        a: Reg,
        /// Index of the exponent `q` in the constants.
        k: u32,
        /// Whether the numerator of `q` is odd.
        odd: bool,
    },
    /// `r[dst] = root_index(r[a] + r[a+1] t + ... + r[a+n-1] t^(n-1))`: the `index`-th
    /// smallest real root of odd multiplicity of the polynomial whose `n` coefficients (lowest
    /// degree first) are in consecutive registers from `a`, `-inf` when there are fewer
    /// ([`crate::roots::sign_change_root`]).
    Root {
        /// Destination register.
        dst: Reg,
        /// The first coefficient's register.
        a: Reg,
        /// How many coefficients.
        n: u32,
        /// Which sign change, from 1.
        index: u32,
    },
    /// `r[dst] = r[a]^r[b]` (`powf`).
    Powf {
        /// Destination register.
        dst: Reg,
        /// Base.
        a: Reg,
        /// Exponent.
        b: Reg,
    },
    /// `r[dst] = |r[a]|`
    Abs {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// `r[dst] = sin(r[a])`
    Sin {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// `r[dst] = cos(r[a])`
    Cos {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// `r[dst] = tan(r[a])`
    Tan {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// `r[dst] = asin(r[a])`
    Asin {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// `r[dst] = acos(r[a])`
    Acos {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// `r[dst] = atan(r[a])`
    Atan {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// `r[dst] = exp(r[a])`
    Exp {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// `r[dst] = ln(r[a])`
    Log {
        /// Destination register.
        dst: Reg,
        /// Operand.
        a: Reg,
    },
    /// Continue at `then` if `r[a] CMP r[b]` holds, else at `other`.
    Branch {
        /// Left operand.
        a: Reg,
        /// The comparison.
        cmp: Cmp,
        /// Right operand.
        b: Reg,
        /// Where to continue when it holds.
        then: u32,
        /// Where to continue when it does not (NaN operands included, except for `Ne`).
        other: u32,
    },
    /// Continue at `to`.
    Jump {
        /// Where to continue.
        to: u32,
    },
    /// Stop: the formula's value is `value`.
    Ret {
        /// The verdict (`true`: unsafe).
        value: bool,
    },
    /// Stop: no branch of a `piecewise` expression applies ([`ProgramError::NoBranch`]).
    Fail,
}

impl Op {
    /// Whether evaluation stops at this instruction.
    pub fn is_terminator(&self) -> bool {
        matches!(self, Op::Ret { .. } | Op::Fail)
    }

    /// The registers the instruction writes and reads, `(dst, [operands])`.
    fn regs(&self) -> (Option<Reg>, [Option<Reg>; 2]) {
        use Op::*;
        match *self {
            Const { dst, .. } => (Some(dst), [None, None]),
            Copy { dst, a }
            | Neg { dst, a }
            | Powi { dst, a, .. }
            | Sqrt { dst, a }
            | OddRoot { dst, a, .. }
            | Root { dst, a, .. }
            | Abs { dst, a }
            | Sin { dst, a }
            | Cos { dst, a }
            | Tan { dst, a }
            | Asin { dst, a }
            | Acos { dst, a }
            | Atan { dst, a }
            | Exp { dst, a }
            | Log { dst, a } => (Some(dst), [Some(a), None]),
            Add { dst, a, b }
            | Sub { dst, a, b }
            | AddZ { dst, a, b }
            | SubZ { dst, a, b }
            | Mul { dst, a, b }
            | Div { dst, a, b }
            | Powf { dst, a, b } => (Some(dst), [Some(a), Some(b)]),
            Branch { a, b, .. } => (None, [Some(a), Some(b)]),
            Jump { .. } | Ret { .. } | Fail => (None, [None, None]),
        }
    }
}

/// Why a program was rejected or its evaluation failed.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ProgramError {
    /// No branch of a `piecewise` expression applies at this point: the formula is undefined
    /// there, as `Formula::eval`'s `EvalError::NoBranch`. Generated regions end every
    /// `piecewise` with a `true` branch, so they never fail; treat it as unsafe.
    NoBranch,
    /// [`Program::eval`] got `found` parameters; the program takes `expected`.
    ParamCount {
        /// The program's number of parameters.
        expected: usize,
        /// The length of the slice given.
        found: usize,
    },
    /// The scratch slice has `found` registers; the program needs `needed`
    /// ([`Program::n_regs`]).
    ScratchTooSmall {
        /// The program's number of registers.
        needed: usize,
        /// The length of the slice given.
        found: usize,
    },
    /// [`Program::eval_batch`] got slices of different lengths.
    LengthMismatch {
        /// The length of `xo`.
        xo: usize,
        /// The length of `yo`.
        yo: usize,
        /// The length of `out`.
        out: usize,
    },
    /// The program has no instructions.
    Empty,
    /// `n_regs < 2 + n_params`: no room for `xo`, `yo` and the parameters.
    TooFewRegisters,
    /// Instruction `pc` names register `reg`, not below `n_regs`.
    BadRegister {
        /// The instruction index.
        pc: usize,
        /// The register named.
        reg: Reg,
    },
    /// Instruction `pc` names constant `k`, not below the number of constants.
    BadConst {
        /// The instruction index.
        pc: usize,
        /// The constant index named.
        k: u32,
    },
    /// Instruction `pc` jumps to `target`, which is not a later instruction.
    BadJump {
        /// The instruction index.
        pc: usize,
        /// The target named.
        target: u32,
    },
    /// The last instruction is not `Ret` or `Fail`: control would run off the end.
    FallsOffEnd,
}

impl fmt::Display for ProgramError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            ProgramError::NoBranch => f.write_str("no branch of a piecewise expression applies"),
            ProgramError::ParamCount { expected, found } => {
                write!(f, "the program takes {expected} parameters, {found} given")
            }
            ProgramError::ScratchTooSmall { needed, found } => {
                write!(
                    f,
                    "the program needs {needed} scratch registers, {found} given"
                )
            }
            ProgramError::LengthMismatch { xo, yo, out } => write!(
                f,
                "batch slices of different lengths: xo {xo}, yo {yo}, out {out}"
            ),
            ProgramError::Empty => f.write_str("the program has no instructions"),
            ProgramError::TooFewRegisters => {
                f.write_str("fewer registers than xo, yo and the parameters need")
            }
            ProgramError::BadRegister { pc, reg } => {
                write!(f, "instruction {pc}: register {reg} out of range")
            }
            ProgramError::BadConst { pc, k } => {
                write!(f, "instruction {pc}: constant {k} out of range")
            }
            ProgramError::BadJump { pc, target } => {
                write!(
                    f,
                    "instruction {pc}: jump to {target} is not a later instruction"
                )
            }
            ProgramError::FallsOffEnd => f.write_str("the last instruction is not ret or fail"),
        }
    }
}

/// A validated program over borrowed instructions and constants: see the module docs.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Program<'a> {
    code: &'a [Op],
    consts: &'a [f64],
    n_regs: usize,
    n_params: usize,
}

impl<'a> Program<'a> {
    /// Check `code` and wrap it: every register below `n_regs`, every constant index below
    /// `consts.len()`, every jump to a later instruction, the last instruction `Ret` or
    /// `Fail`, and `n_regs >= 2 + n_params`. A program that passes cannot panic or loop.
    ///
    /// ```
    /// use corners_detect::program::{Op, Program, ProgramError};
    /// let bad = [Op::Jump { to: 0 }, Op::Fail];
    /// assert_eq!(Program::new(&bad, &[], 2, 0), Err(ProgramError::BadJump { pc: 0, target: 0 }));
    /// ```
    pub fn new(
        code: &'a [Op],
        consts: &'a [f64],
        n_regs: usize,
        n_params: usize,
    ) -> Result<Self, ProgramError> {
        validate(code, consts.len(), n_regs, n_params)?;
        Ok(Program {
            code,
            consts,
            n_regs,
            n_params,
        })
    }

    /// The instructions.
    pub fn code(&self) -> &'a [Op] {
        self.code
    }

    /// The constants.
    pub fn consts(&self) -> &'a [f64] {
        self.consts
    }

    /// The number of registers: the minimum length of the scratch slice.
    pub fn n_regs(&self) -> usize {
        self.n_regs
    }

    /// The number of parameters.
    pub fn n_params(&self) -> usize {
        self.n_params
    }

    /// Evaluate `unsafe(xo, yo)` with the parameters `params` (declaration order), using
    /// `scratch` (at least [`Program::n_regs`] long) for the registers. Allocation-free;
    /// at most `code.len()` instructions run.
    ///
    /// Errors: [`ProgramError::ParamCount`], [`ProgramError::ScratchTooSmall`] for wrong
    /// slices, [`ProgramError::NoBranch`] where the formula is undefined.
    pub fn eval(
        &self,
        params: &[f64],
        xo: f64,
        yo: f64,
        scratch: &mut [f64],
    ) -> Result<bool, ProgramError> {
        check_param_count(self.n_params, params)?;
        let found = scratch.len();
        let r = scratch
            .get_mut(..self.n_regs)
            .ok_or(ProgramError::ScratchTooSmall {
                needed: self.n_regs,
                found,
            })?;
        r[0] = xo;
        r[1] = yo;
        r[2..2 + params.len()].copy_from_slice(params);
        run(self.code, self.consts, r)
    }
}

/// The checks of [`Program::new`].
fn validate(
    code: &[Op],
    n_consts: usize,
    n_regs: usize,
    n_params: usize,
) -> Result<(), ProgramError> {
    if n_params.checked_add(2).is_none_or(|n| n > n_regs) {
        return Err(ProgramError::TooFewRegisters);
    }
    let last = code.last().ok_or(ProgramError::Empty)?;
    if !last.is_terminator() {
        return Err(ProgramError::FallsOffEnd);
    }
    for (pc, op) in code.iter().enumerate() {
        let (dst, operands) = op.regs();
        for reg in core::iter::once(dst).chain(operands).flatten() {
            if reg as usize >= n_regs {
                return Err(ProgramError::BadRegister { pc, reg });
            }
        }
        match *op {
            Op::Const { k, .. } | Op::OddRoot { k, .. } if k as usize >= n_consts => {
                return Err(ProgramError::BadConst { pc, k });
            }
            Op::Root { a, n, .. }
                if n == 0
                    || n as usize > crate::roots::MAX_DEGREE + 1
                    || a as usize + n as usize > n_regs =>
            {
                return Err(ProgramError::BadRegister {
                    pc,
                    reg: a.saturating_add(n),
                });
            }
            Op::Branch { then, other, .. } => {
                for target in [then, other] {
                    check_target(pc, target, code.len())?;
                }
            }
            Op::Jump { to } => check_target(pc, to, code.len())?,
            _ => {}
        }
    }
    Ok(())
}

fn check_target(pc: usize, target: u32, len: usize) -> Result<(), ProgramError> {
    if (target as usize) <= pc || target as usize >= len {
        Err(ProgramError::BadJump { pc, target })
    } else {
        Ok(())
    }
}

/// The interpreter loop. `r` is exactly `n_regs` long and the program is validated, so no
/// index below is out of range.
fn run(code: &[Op], consts: &[f64], r: &mut [f64]) -> Result<bool, ProgramError> {
    let mut pc = 0usize;
    loop {
        let (dst, v) = match code[pc] {
            Op::Const { dst, k } => (dst, consts[k as usize]),
            Op::Copy { dst, a } => (dst, r[a as usize]),
            Op::Add { dst, a, b } => (dst, r[a as usize] + r[b as usize]),
            Op::Sub { dst, a, b } => (dst, r[a as usize] - r[b as usize]),
            Op::AddZ { dst, a, b } => (dst, (r[a as usize] + r[b as usize]) + 0.0),
            Op::SubZ { dst, a, b } => (dst, (r[a as usize] - r[b as usize]) + 0.0),
            Op::Mul { dst, a, b } => (dst, r[a as usize] * r[b as usize]),
            Op::Div { dst, a, b } => (dst, r[a as usize] / r[b as usize]),
            Op::Neg { dst, a } => (dst, -r[a as usize]),
            Op::Powi { dst, a, n } => (dst, math::powi(r[a as usize], n)),
            Op::Sqrt { dst, a } => (dst, math::sqrt(r[a as usize])),
            Op::OddRoot { dst, a, k, odd } => {
                let x = r[a as usize];
                let v = math::powf(math::abs(x), consts[k as usize]);
                (dst, if x < 0.0 && odd { -v } else { v })
            }
            Op::Root { dst, a, n, index } => {
                let c = &r[a as usize..a as usize + n as usize];
                (dst, crate::roots::sign_change_root(c, index))
            }
            Op::Powf { dst, a, b } => (dst, math::powf(r[a as usize], r[b as usize])),
            Op::Abs { dst, a } => (dst, math::abs(r[a as usize])),
            Op::Sin { dst, a } => (dst, math::sin(r[a as usize])),
            Op::Cos { dst, a } => (dst, math::cos(r[a as usize])),
            Op::Tan { dst, a } => (dst, math::tan(r[a as usize])),
            Op::Asin { dst, a } => (dst, math::asin(r[a as usize])),
            Op::Acos { dst, a } => (dst, math::acos(r[a as usize])),
            Op::Atan { dst, a } => (dst, math::atan(r[a as usize])),
            Op::Exp { dst, a } => (dst, math::exp(r[a as usize])),
            Op::Log { dst, a } => (dst, math::ln(r[a as usize])),
            Op::Branch {
                a,
                cmp,
                b,
                then,
                other,
            } => {
                pc = if cmp.holds(r[a as usize], r[b as usize]) {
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
            Op::Ret { value } => return Ok(value),
            Op::Fail => return Err(ProgramError::NoBranch),
        };
        r[dst as usize] = v;
        pc += 1;
    }
}

/// The elementary functions: std's with the `std` feature, `libm`'s without.
mod math;

/// [`ProgramError::ParamCount`] unless `params` holds the `expected` number of values.
pub(crate) fn check_param_count(expected: usize, params: &[f64]) -> Result<(), ProgramError> {
    if params.len() == expected {
        Ok(())
    } else {
        Err(ProgramError::ParamCount {
            expected,
            found: params.len(),
        })
    }
}

#[cfg(test)]
mod tests;
