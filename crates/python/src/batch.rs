//! Evaluation of a compiled region over many obstacles at once: `Program::eval_batch` of
//! `corners_detect::program` (64 obstacles per batch, bit for bit the scalar verdicts), the
//! work spread over threads in chunks.

pub use corners::detect::program::BatchError;
use corners::detect::program::{Lanes, Program, ProgramError, LANES};

/// Points per unit of work handed to a thread.
const CHUNK: usize = 1 << 16;

/// Points below which the work is not split over threads.
const PARALLEL_MIN: usize = 1 << 14;

/// A program prepared for batch evaluation.
#[derive(Clone, Debug)]
pub struct Batch<'p> {
    program: Program<'p>,
}

impl<'p> Batch<'p> {
    /// Prepare `program` (the parameter count is checked at evaluation).
    pub fn new(program: Program<'p>) -> Self {
        Batch { program }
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
        let mut regs: Vec<Lanes> = vec![[0.0; LANES]; self.program.n_regs()];
        let mut reach = vec![0u64; self.program.batch_reach_len()];
        self.program
            .eval_batch(params, xo, yo, out, &mut regs, &mut reach)
            .map_err(|e| BatchError {
                index: e.index + offset,
                error: e.error,
            })
    }
}
