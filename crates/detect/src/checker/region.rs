//! One trait for a generated unsafe region, whichever way it reached the runtime: a compiled
//! [`Program`] loaded at run time, or a plain function generated at build time
//! (`corners region --format rust`, or `corners_codegen::build`).

use crate::program::{Program, ProgramError};

/// A generated region `unsafe(params, xo, yo)` (active-corners paper, Eq. 6).
pub trait Region {
    /// The number of parameters it takes, in declaration order.
    fn n_params(&self) -> usize;
    /// The scratch length [`Region::is_unsafe`] needs (0 for a plain function).
    fn n_scratch(&self) -> usize;
    /// Whether the obstacle reference point `(xo, yo)` is unsafe, with `params` (exactly
    /// [`Region::n_params`] values) and `scratch` (at least [`Region::n_scratch`] long).
    fn is_unsafe(
        &self,
        params: &[f64],
        xo: f64,
        yo: f64,
        scratch: &mut [f64],
    ) -> Result<bool, ProgramError>;
}

impl Region for Program<'_> {
    fn n_params(&self) -> usize {
        Program::n_params(self)
    }

    fn n_scratch(&self) -> usize {
        self.n_regs()
    }

    fn is_unsafe(
        &self,
        params: &[f64],
        xo: f64,
        yo: f64,
        scratch: &mut [f64],
    ) -> Result<bool, ProgramError> {
        self.eval(params, xo, yo, scratch)
    }
}

/// A region generated at build time: a plain `fn(params, xo, yo) -> bool` (typically a
/// one-line adapter around the generated `is_unsafe(p1, ..., xo, yo)`).
///
/// ```
/// use corners_detect::checker::{FnRegion, Region};
/// // unsafe(xo, yo) = xo^2 + yo^2 <= r^2
/// let disc = FnRegion { n_params: 1, f: |p, x, y| x * x + y * y <= p[0] * p[0] };
/// assert_eq!(disc.is_unsafe(&[2.0], 1.0, 1.0, &mut []), Ok(true));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct FnRegion {
    /// The number of parameters `f` reads from its first argument.
    pub n_params: usize,
    /// `unsafe(params, xo, yo)`.
    pub f: fn(&[f64], f64, f64) -> bool,
}

impl Region for FnRegion {
    fn n_params(&self) -> usize {
        self.n_params
    }

    fn n_scratch(&self) -> usize {
        0
    }

    fn is_unsafe(
        &self,
        params: &[f64],
        xo: f64,
        yo: f64,
        _scratch: &mut [f64],
    ) -> Result<bool, ProgramError> {
        if params.len() != self.n_params {
            return Err(ProgramError::ParamCount {
                expected: self.n_params,
                found: params.len(),
            });
        }
        Ok((self.f)(params, xo, yo))
    }
}
