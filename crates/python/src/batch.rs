//! Evaluation of a compiled region over many obstacles at once: the register program of
//! `corners_detect::program` run 64 points (lanes) at a time, the batches spread over cores.
//!
//! The scalar interpreter pays one dispatch per instruction and point; here each instruction
//! is dispatched once per batch and applied to all its lanes, so cheap arithmetic runs as a
//! vectorisable loop. Control flow is tracked per lane by a bit mask of the lanes that reach
//! each instruction (jumps only go forward, so one pass over the code in order sees every
//! lane's path): a branch splits its mask between its two targets, `Ret` records the verdict
//! of its lanes, and an instruction no lane reaches is skipped.
//!
//! Each lane computes exactly the operations of `Program::eval`, in the same order, with the
//! same (std) functions, so the verdicts are the scalar program's bit for bit. Cheap operations
//! are computed for all 64 lanes, the lanes that do not reach them included; this changes no
//! verdict because a lane only reads a register whose writer it ran: a register written by one
//! instruction holds, for every lane that ran it, that lane's value; a register written by
//! several (the result of a `piecewise`, the inputs) is stored only for the lanes that reach
//! the writer. Costly operations (roots, `sin`, `powf`, ...) run only for the lanes that
//! reach them.

use corners::detect::program::{Cmp, Op, Program, ProgramError};
use corners::detect::roots::sign_change_root;

/// Points per batch (at most 64): one bit of a `u64` mask each.
const LANES: usize = 64;

/// Lanes up to which an instruction runs lane by lane rather than on the whole batch.
const SPARSE_MAX: u32 = 12;

/// Points per unit of work handed to a thread.
const CHUNK: usize = 1 << 16;

/// Points below which the work is not split over threads.
const PARALLEL_MIN: usize = 1 << 14;

/// Why a batch could not be evaluated: the first failing point and why it fails.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct BatchError {
    /// Index of the first point (in input order) whose evaluation fails.
    pub index: usize,
    /// The scalar program's error there.
    pub error: ProgramError,
}

/// A program prepared for batch evaluation.
#[derive(Clone, Debug)]
pub struct Batch<'p> {
    program: Program<'p>,
    /// Registers written by more than one instruction (inputs count as written once):
    /// their stores are masked.
    shared: Vec<bool>,
}

impl<'p> Batch<'p> {
    /// Prepare `program` (the parameter count is checked at evaluation).
    pub fn new(program: Program<'p>) -> Self {
        let mut writers = vec![0u32; program.n_regs()];
        for w in writers.iter_mut().take(2 + program.n_params()) {
            *w = 1;
        }
        for op in program.code() {
            if let Some(d) = dst(op) {
                writers[d as usize] += 1;
            }
        }
        Batch {
            program,
            shared: writers.iter().map(|&n| n > 1).collect(),
        }
    }

    /// `unsafe(xo[i], yo[i])` into `out[i]`, every slice the same length, on up to `threads`
    /// threads. On failure `out` is partly written and the error names the first failing point.
    pub fn eval(
        &self,
        params: &[f64],
        xo: &[f64],
        yo: &[f64],
        out: &mut [bool],
        threads: usize,
    ) -> Result<(), BatchError> {
        assert!(
            xo.len() == yo.len() && yo.len() == out.len(),
            "slices of one length"
        );
        if params.len() != self.program.n_params() {
            return Err(BatchError {
                index: 0,
                error: ProgramError::ParamCount {
                    expected: self.program.n_params(),
                    found: params.len(),
                },
            });
        }
        let n = xo.len();
        let threads = threads.max(1).min(n.div_ceil(CHUNK));
        if threads <= 1 || n < PARALLEL_MIN {
            return self.eval_serial(params, xo, yo, out, 0);
        }
        // Chunks handed out one at a time, so a thread that gets less of the machine (it is
        // shared) takes fewer of them.
        let queue: std::sync::Mutex<Vec<(usize, &mut [bool])>> = std::sync::Mutex::new(
            out.chunks_mut(CHUNK)
                .enumerate()
                .map(|(k, o)| (k * CHUNK, o))
                .rev()
                .collect(),
        );
        let first_error = std::thread::scope(|s| {
            let handles: Vec<_> = (0..threads)
                .map(|_| {
                    s.spawn(|| {
                        let mut first: Option<BatchError> = None;
                        loop {
                            let next = queue.lock().unwrap_or_else(|e| e.into_inner()).pop();
                            let Some((start, o)) = next else { break };
                            let end = start + o.len();
                            if let Err(e) =
                                self.eval_serial(params, &xo[start..end], &yo[start..end], o, start)
                            {
                                first =
                                    Some(
                                        first.map_or(e, |f| if f.index < e.index { f } else { e }),
                                    );
                            }
                        }
                        first
                    })
                })
                .collect();
            handles
                .into_iter()
                .filter_map(|h| h.join().unwrap_or_else(|e| std::panic::resume_unwind(e)))
                .min_by_key(|e| e.index)
        });
        first_error.map_or(Ok(()), Err)
    }

    fn eval_serial(
        &self,
        params: &[f64],
        xo: &[f64],
        yo: &[f64],
        out: &mut [bool],
        offset: usize,
    ) -> Result<(), BatchError> {
        let mut regs = vec![[0.0f64; LANES]; self.program.n_regs()];
        let mut incoming = vec![0u64; self.program.code().len()];
        for (p, r) in params.iter().zip(&mut regs[2..]) {
            *r = [*p; LANES];
        }
        for op in self.program.code() {
            if let Op::Const { dst, k } = *op {
                if !self.shared[dst as usize] {
                    regs[dst as usize] = [self.program.consts()[k as usize]; LANES];
                }
            }
        }
        for (b, ((x, y), o)) in xo
            .chunks(LANES)
            .zip(yo.chunks(LANES))
            .zip(out.chunks_mut(LANES))
            .enumerate()
        {
            let len = x.len();
            regs[0][..len].copy_from_slice(x);
            regs[1][..len].copy_from_slice(y);
            regs[0][len..].fill(0.0);
            regs[1][len..].fill(0.0);
            let all = if len == 64 {
                u64::MAX
            } else {
                (1u64 << len) - 1
            };
            let (verdicts, failed) = self.run(&mut regs, &mut incoming, all);
            if failed != 0 {
                return Err(BatchError {
                    index: offset + b * LANES + failed.trailing_zeros() as usize,
                    error: ProgramError::NoBranch,
                });
            }
            for (i, v) in o.iter_mut().enumerate() {
                *v = verdicts >> i & 1 == 1;
            }
        }
        Ok(())
    }

    /// One batch: the lanes `all` enter at instruction 0; returns the masks of the lanes
    /// that return `true` and of those that fail.
    fn run(&self, r: &mut [[f64; LANES]], incoming: &mut [u64], all: u64) -> (u64, u64) {
        let code = self.program.code();
        let consts = self.program.consts();
        incoming.fill(0);
        let (mut verdicts, mut failed) = (0u64, 0u64);
        let mut fall = all;
        for (pc, op) in code.iter().enumerate() {
            let m = fall | incoming[pc];
            fall = m;
            if m == 0 {
                continue;
            }
            match *op {
                // A constant in a register of its own is loaded once, before the first batch.
                Op::Const { dst, .. } if !self.shared[dst as usize] => {}
                Op::Const { dst, k } => {
                    self.put(r, dst, m, [consts[k as usize]; LANES]);
                }
                Op::Copy { dst, a } => {
                    let t = r[a as usize];
                    self.put(r, dst, m, t);
                }
                Op::Add { dst, a, b } => self.binary(r, dst, a, b, m, |x, y| x + y),
                Op::Sub { dst, a, b } => self.binary(r, dst, a, b, m, |x, y| x - y),
                Op::AddZ { dst, a, b } => self.binary(r, dst, a, b, m, |x, y| (x + y) + 0.0),
                Op::SubZ { dst, a, b } => self.binary(r, dst, a, b, m, |x, y| (x - y) + 0.0),
                Op::Mul { dst, a, b } => self.binary(r, dst, a, b, m, |x, y| x * y),
                Op::Div { dst, a, b } => self.binary(r, dst, a, b, m, |x, y| x / y),
                Op::Neg { dst, a } => self.unary(r, dst, a, m, |x| -x),
                Op::Abs { dst, a } => self.unary(r, dst, a, m, f64::abs),
                Op::Sqrt { dst, a } => self.unary(r, dst, a, m, f64::sqrt),
                Op::Powi { dst, a, n } => sparse(r, dst, m, |r, i| r[a as usize][i].powi(n)),
                Op::OddRoot { dst, a, k, odd } => {
                    let q = consts[k as usize];
                    sparse(r, dst, m, |r, i| {
                        let x = r[a as usize][i];
                        let v = x.abs().powf(q);
                        if x < 0.0 && odd {
                            -v
                        } else {
                            v
                        }
                    })
                }
                Op::Root { dst, a, n, index } => {
                    let mut c = [0.0; corners::detect::roots::MAX_DEGREE + 1];
                    let c = &mut c[..n as usize];
                    sparse(r, dst, m, |r, i| {
                        for (j, cj) in c.iter_mut().enumerate() {
                            *cj = r[a as usize + j][i];
                        }
                        sign_change_root(c, index)
                    })
                }
                Op::Powf { dst, a, b } => {
                    sparse(r, dst, m, |r, i| r[a as usize][i].powf(r[b as usize][i]))
                }
                Op::Sin { dst, a } => sparse(r, dst, m, |r, i| r[a as usize][i].sin()),
                Op::Cos { dst, a } => sparse(r, dst, m, |r, i| r[a as usize][i].cos()),
                Op::Tan { dst, a } => sparse(r, dst, m, |r, i| r[a as usize][i].tan()),
                Op::Asin { dst, a } => sparse(r, dst, m, |r, i| r[a as usize][i].asin()),
                Op::Acos { dst, a } => sparse(r, dst, m, |r, i| r[a as usize][i].acos()),
                Op::Atan { dst, a } => sparse(r, dst, m, |r, i| r[a as usize][i].atan()),
                Op::Exp { dst, a } => sparse(r, dst, m, |r, i| r[a as usize][i].exp()),
                Op::Log { dst, a } => sparse(r, dst, m, |r, i| r[a as usize][i].ln()),
                Op::Branch {
                    a,
                    cmp,
                    b,
                    then,
                    other,
                } => {
                    let holds = compare(&r[a as usize], cmp, &r[b as usize]) & m;
                    incoming[then as usize] |= holds;
                    incoming[other as usize] |= m & !holds;
                    fall = 0;
                }
                Op::Jump { to } => {
                    incoming[to as usize] |= m;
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
            }
        }
        (verdicts, failed)
    }

    /// `r[dst] = t` for every lane, or only for the lanes of `m` when `dst` is shared.
    #[inline(always)]
    fn put(&self, r: &mut [[f64; LANES]], dst: u32, m: u64, t: [f64; LANES]) {
        let d = &mut r[dst as usize];
        if self.shared[dst as usize] {
            for (i, (di, ti)) in d.iter_mut().zip(t).enumerate() {
                *di = if m >> i & 1 == 1 { ti } else { *di };
            }
        } else {
            *d = t;
        }
    }

    #[inline(always)]
    fn unary(&self, r: &mut [[f64; LANES]], dst: u32, a: u32, m: u64, f: impl Fn(f64) -> f64) {
        let (d, a) = (dst as usize, a as usize);
        if m.count_ones() <= SPARSE_MAX {
            sparse(r, dst, m, |r, i| f(r[a][i]));
        } else if !self.shared[d] && d > a {
            // In place (the common case: a fresh register computed from older ones).
            let (lo, hi) = r.split_at_mut(d);
            for (o, x) in hi[0].iter_mut().zip(&lo[a]) {
                *o = f(*x);
            }
        } else {
            let a = &r[a];
            let t = std::array::from_fn(|i| f(a[i]));
            self.put(r, dst, m, t);
        }
    }

    #[inline(always)]
    #[allow(clippy::too_many_arguments)]
    fn binary(
        &self,
        r: &mut [[f64; LANES]],
        dst: u32,
        a: u32,
        b: u32,
        m: u64,
        f: impl Fn(f64, f64) -> f64,
    ) {
        let (d, a, b) = (dst as usize, a as usize, b as usize);
        if m.count_ones() <= SPARSE_MAX {
            sparse(r, dst, m, |r, i| f(r[a][i], r[b][i]));
        } else if !self.shared[d] && d > a && d > b {
            let (lo, hi) = r.split_at_mut(d);
            for ((o, x), y) in hi[0].iter_mut().zip(&lo[a]).zip(&lo[b]) {
                *o = f(*x, *y);
            }
        } else {
            let (a, b) = (&r[a], &r[b]);
            let t = std::array::from_fn(|i| f(a[i], b[i]));
            self.put(r, dst, m, t);
        }
    }
}

/// `r[dst][i] = f(r, i)` for the lanes of `m` only (costly operations).
#[inline(always)]
fn sparse(
    r: &mut [[f64; LANES]],
    dst: u32,
    mut m: u64,
    mut f: impl FnMut(&[[f64; LANES]], usize) -> f64,
) {
    while m != 0 {
        let i = m.trailing_zeros() as usize;
        let v = f(r, i);
        r[dst as usize][i] = v;
        m &= m - 1;
    }
}

/// The mask of the lanes where `a[i] CMP b[i]` holds (IEEE comparisons, as [`Cmp::holds`]).
#[inline(always)]
fn compare(a: &[f64; LANES], cmp: Cmp, b: &[f64; LANES]) -> u64 {
    #[inline(always)]
    fn bits(a: &[f64; LANES], b: &[f64; LANES], f: impl Fn(f64, f64) -> bool) -> u64 {
        let mut out = 0u64;
        for i in 0..LANES {
            out |= (f(a[i], b[i]) as u64) << i;
        }
        out
    }
    match cmp {
        Cmp::Lt => bits(a, b, |x, y| x < y),
        Cmp::Le => bits(a, b, |x, y| x <= y),
        Cmp::Eq => bits(a, b, |x, y| x == y),
        Cmp::Ne => bits(a, b, |x, y| x != y),
        Cmp::Ge => bits(a, b, |x, y| x >= y),
        Cmp::Gt => bits(a, b, |x, y| x > y),
    }
}

/// The register an instruction writes.
fn dst(op: &Op) -> Option<u32> {
    use Op::*;
    match *op {
        Const { dst, .. }
        | Copy { dst, .. }
        | Add { dst, .. }
        | Sub { dst, .. }
        | AddZ { dst, .. }
        | SubZ { dst, .. }
        | Mul { dst, .. }
        | Div { dst, .. }
        | Neg { dst, .. }
        | Powi { dst, .. }
        | Sqrt { dst, .. }
        | OddRoot { dst, .. }
        | Root { dst, .. }
        | Powf { dst, .. }
        | Abs { dst, .. }
        | Sin { dst, .. }
        | Cos { dst, .. }
        | Tan { dst, .. }
        | Asin { dst, .. }
        | Acos { dst, .. }
        | Atan { dst, .. }
        | Exp { dst, .. }
        | Log { dst, .. } => Some(dst),
        Branch { .. } | Jump { .. } | Ret { .. } | Fail => None,
    }
}
