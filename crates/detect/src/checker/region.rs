//! One trait for a generated unsafe region, whichever way it reached the runtime: a compiled
//! [`Program`] loaded at run time, or a plain function generated at build time
//! (`corners region --format rust`, or `corners_codegen::build`).

use crate::program::{Enclosure, Program, ProgramError};
use nalgebra::Point2;

/// The working memory of a region's evaluation: registers (enclosures, for the conservative
/// evaluation of a [`Program`]) and reach flags. Contents on entry do not matter.
#[derive(Debug)]
pub struct Scratch<'s> {
    /// Registers.
    pub regs: &'s mut [Enclosure],
    /// Reach flags.
    pub reach: &'s mut [bool],
}

impl Scratch<'_> {
    /// No memory (enough for a plain function).
    pub fn none() -> Scratch<'static> {
        Scratch {
            regs: &mut [],
            reach: &mut [],
        }
    }
}

/// How long the slices of a [`Scratch`] must be.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ScratchLen {
    /// `Scratch::regs`.
    pub regs: usize,
    /// `Scratch::reach`.
    pub reach: usize,
}

impl ScratchLen {
    /// Enough for both.
    pub fn max(self, o: ScratchLen) -> ScratchLen {
        ScratchLen {
            regs: self.regs.max(o.regs),
            reach: self.reach.max(o.reach),
        }
    }
}

/// A closed rectangle `lo..=hi` in a region's frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Rect {
    /// The least corner.
    pub lo: Point2<f64>,
    /// The greatest corner.
    pub hi: Point2<f64>,
}

/// A generated region `unsafe(params, xo, yo)` (active-corners paper, Eq. 6).
pub trait Region {
    /// The number of parameters it takes, in declaration order.
    fn n_params(&self) -> usize;
    /// The scratch [`Region::is_unsafe`] needs (none for a plain function).
    fn n_scratch(&self) -> ScratchLen;
    /// Whether the obstacle reference point `(xo, yo)` is unsafe, with `params` (exactly
    /// [`Region::n_params`] values) and `scratch` (at least [`Region::n_scratch`] long).
    /// `Ok(false)` must be a proof over the reals that the point is outside the region (so
    /// rounding can only err towards unsafe).
    fn is_unsafe(
        &self,
        params: &[f64],
        xo: f64,
        yo: f64,
        scratch: &mut Scratch<'_>,
    ) -> Result<bool, ProgramError>;

    /// A rectangle holding, over the reals, every obstacle point the vehicle meets on the
    /// trajectory (the swept vehicle, for a point obstacle), with the parameters it is given; `None` when
    /// unknown or unbounded. The checker's broad phase skips what lies outside it, so it must
    /// hold the true geometry, not only the region's verdicts. Default: `None`.
    fn unsafe_box(&self) -> Option<Rect> {
        None
    }
}

/// A region with a known bound of its unsafe set ([`Region::unsafe_box`]), for example the
/// trajectory's box grown by the vehicle's, computed at plan-load time.
///
/// ```
/// use corners_detect::checker::{Bounded, FnRegion, Rect, Region, Scratch};
/// use nalgebra::Point2;
/// let disc = FnRegion { n_params: 0, f: |_, x, y| x * x + y * y <= 1.0 };
/// let b = Bounded { region: &disc, rect: Rect { lo: Point2::new(-1.0, -1.0), hi: Point2::new(1.0, 1.0) } };
/// assert_eq!(b.unsafe_box(), Some(b.rect));
/// assert_eq!(b.is_unsafe(&[], 0.5, 0.5, &mut Scratch::none()), Ok(true));
/// ```
#[derive(Clone, Copy)]
pub struct Bounded<'r> {
    /// The region.
    pub region: &'r dyn Region,
    /// The bound of its unsafe set.
    pub rect: Rect,
}

impl Region for Bounded<'_> {
    fn n_params(&self) -> usize {
        self.region.n_params()
    }

    fn n_scratch(&self) -> ScratchLen {
        self.region.n_scratch()
    }

    fn is_unsafe(
        &self,
        params: &[f64],
        xo: f64,
        yo: f64,
        scratch: &mut Scratch<'_>,
    ) -> Result<bool, ProgramError> {
        self.region.is_unsafe(params, xo, yo, scratch)
    }

    fn unsafe_box(&self) -> Option<Rect> {
        Some(self.rect)
    }
}

impl Region for Program<'_> {
    fn n_params(&self) -> usize {
        Program::n_params(self)
    }

    fn n_scratch(&self) -> ScratchLen {
        ScratchLen {
            regs: self.n_regs(),
            reach: self.conservative_reach_len(),
        }
    }

    fn is_unsafe(
        &self,
        params: &[f64],
        xo: f64,
        yo: f64,
        scratch: &mut Scratch<'_>,
    ) -> Result<bool, ProgramError> {
        // Outward-rounded: "safe" is a proof over the reals (issue 11).
        self.eval_conservative(params, xo, yo, scratch.regs, scratch.reach)
    }
}

/// A region generated at build time: a plain `fn(params, xo, yo) -> bool` (typically a
/// one-line adapter around the generated `is_unsafe(p1, ..., xo, yo)`). Its "safe" is the
/// function's: sound over the reals only if the function is (the conservative export).
///
/// ```
/// use corners_detect::checker::{FnRegion, Region, Scratch};
/// // unsafe(xo, yo) = xo^2 + yo^2 <= r^2
/// let disc = FnRegion { n_params: 1, f: |p, x, y| x * x + y * y <= p[0] * p[0] };
/// assert_eq!(disc.is_unsafe(&[2.0], 1.0, 1.0, &mut Scratch::none()), Ok(true));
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

    fn n_scratch(&self) -> ScratchLen {
        ScratchLen::default()
    }

    fn is_unsafe(
        &self,
        params: &[f64],
        xo: f64,
        yo: f64,
        _scratch: &mut Scratch<'_>,
    ) -> Result<bool, ProgramError> {
        crate::program::check_param_count(self.n_params, params)?;
        Ok((self.f)(params, xo, yo))
    }
}
