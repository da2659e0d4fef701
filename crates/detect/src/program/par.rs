//! Batch evaluation spread over rayon's thread pool (the `rayon` feature, std only).

extern crate std;

use std::vec;
use std::vec::Vec;

use rayon::prelude::*;

use super::batch::{BatchError, Lanes, LANES};
use super::Program;

/// Obstacles per rayon task of [`Program::eval_batch_par`]: 64 batches, so a task's work
/// (tens of microseconds) dwarfs rayon's cost of handing it out and the scratch allocation.
pub const PAR_CHUNK: usize = 64 * LANES;

impl Program<'_> {
    /// [`Program::eval_batch`] on rayon's current thread pool ([`rayon::ThreadPool::install`]
    /// chooses another): `out[i] = unsafe(xo[i], yo[i])`, the verdicts of [`Program::eval`]
    /// bit for bit, in tasks of [`PAR_CHUNK`] obstacles with their own scratch (allocated
    /// here, once per task at most). A slice of at most one chunk runs on the calling thread.
    ///
    /// Errors: those of [`Program::eval_batch`] for the arguments (`index` 0), and
    /// [`ProgramError::NoBranch`](super::ProgramError::NoBranch) at the first obstacle (in
    /// input order) where the formula is undefined; then every verdict before that obstacle's
    /// batch is written.
    ///
    /// ```
    /// use corners_detect::program::{Cmp, Op, Program};
    /// // unsafe(xo, yo) = xo <= yo
    /// let code = [
    ///     Op::Branch { a: 0, cmp: Cmp::Le, b: 1, then: 1, other: 2 },
    ///     Op::Ret { value: true },
    ///     Op::Ret { value: false },
    /// ];
    /// let p = Program::new(&code, &[], 2, 0).unwrap();
    /// let xo: Vec<f64> = (0..100_000).map(f64::from).collect();
    /// let yo = vec![50_000.0; 100_000];
    /// let mut out = vec![false; 100_000];
    /// p.eval_batch_par(&[], &xo, &yo, &mut out).unwrap();
    /// assert!(out[50_000] && !out[50_001]);
    /// ```
    pub fn eval_batch_par(
        &self,
        params: &[f64],
        xo: &[f64],
        yo: &[f64],
        out: &mut [bool],
    ) -> Result<(), BatchError> {
        self.check_batch(params, xo, yo, out)?;
        let scratch = || {
            let regs: Vec<Lanes> = vec![[0.0; LANES]; self.n_regs];
            (regs, vec![0u64; self.batch_reach_len()])
        };
        if out.len() <= PAR_CHUNK {
            let (mut regs, mut reach) = scratch();
            return self.eval_batch(params, xo, yo, out, &mut regs, &mut reach);
        }
        let first = out
            .par_chunks_mut(PAR_CHUNK)
            .enumerate()
            .map_init(scratch, |(regs, reach), (k, o)| {
                let start = k * PAR_CHUNK;
                let end = start + o.len();
                self.eval_batch(params, &xo[start..end], &yo[start..end], o, regs, reach)
                    .err()
                    .map(|e| BatchError {
                        index: start + e.index,
                        ..e
                    })
            })
            .flatten()
            .min_by_key(|e| e.index);
        first.map_or(Ok(()), Err)
    }
}
