//! Evaluation of a compiled region over many obstacles at once: `Program::eval_batch_par` of
//! `corners_detect::program` (bit for bit the scalar verdicts), on rayon's global pool for
//! the default thread count and on a pool of its own for another.

pub use corners::detect::program::BatchError;
use corners::detect::program::Program;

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
    /// threads (`None`: rayon's global pool, one thread per core). On failure `out` is partly
    /// written and the error names the first failing point.
    pub fn eval(
        &self,
        params: &[f64],
        xo: &[f64],
        yo: &[f64],
        out: &mut [bool],
        threads: Option<usize>,
    ) -> Result<(), BatchError> {
        let run = |out: &mut [bool]| self.program.eval_batch_par(params, xo, yo, out);
        let pool = threads.map(|n| {
            rayon::ThreadPoolBuilder::new()
                .num_threads(n.max(1))
                .build()
        });
        match pool {
            Some(Ok(pool)) => pool.install(|| run(out)),
            // The default, or a pool that cannot be had (no threads to spawn): the global one.
            None | Some(Err(_)) => run(out),
        }
    }
}
