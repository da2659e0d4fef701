//! The sets where a product of two linearly moving vectors is nonnegative: `dot_nn_lin`
//! (derived here; Sec. II.I omits it) and `dot_nn` (Sec. II.I).

use crate::error::{check_time, finite, finite_v, DetectError};
use crate::{Interval, Vect2};

/// A sign `σ = ±1` of the paper.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Sign {
    /// `−1`.
    Minus,
    /// `+1`.
    Plus,
}

impl Sign {
    /// The sign as `−1.0` or `+1.0`.
    #[inline]
    pub fn value(self) -> f64 {
        match self {
            Sign::Minus => -1.0,
            Sign::Plus => 1.0,
        }
    }
}

/// The real roots `r1 ≤ r2` of `A·t² + B·t + C` for `A ≠ 0`, by the cancellation-free form of
/// the quadratic formula (`q = −(B + sign(B)·√Δ)/2`, roots `q/A` and `C/q`); `None` when
/// `Δ = B² − 4AC < 0`.
#[inline]
pub(crate) fn quadratic_roots(a: f64, b: f64, c: f64) -> Option<(f64, f64)> {
    let disc = b * b - 4.0 * a * c;
    if disc.is_nan() || disc < 0.0 {
        return None;
    }
    let sq = libm::sqrt(disc);
    let q = -0.5 * (b + if b >= 0.0 { sq } else { -sq });
    if q == 0.0 {
        // b = 0 and Δ = 0, hence c = 0: the double root 0.
        return Some((0.0, 0.0));
    }
    let (x, y) = (q / a, c / q);
    Some(if x <= y { (x, y) } else { (y, x) })
}

/// The set `{t ∈ [0, T] : A·t² + B·t + C ≥ 0}` as (at most) two closed intervals, the second
/// possibly empty. Every quadratic term is kept, however small.
pub(crate) fn nonneg_set(a: f64, b: f64, c: f64, t: f64) -> [Interval; 2] {
    let all = Interval::new(0.0, t);
    if a > 0.0 {
        // Convex: nonnegative outside the roots.
        match quadratic_roots(a, b, c) {
            None => [all, Interval::EMPTY],
            Some((r1, r2)) => [
                Interval::new(f64::NEG_INFINITY, r1).clip(t),
                Interval::new(r2, f64::INFINITY).clip(t),
            ],
        }
    } else if a < 0.0 {
        // Concave: nonnegative between the roots.
        match quadratic_roots(a, b, c) {
            None => [Interval::EMPTY, Interval::EMPTY],
            Some((r1, r2)) => [Interval::new(r1, r2).clip(t), Interval::EMPTY],
        }
    } else if b > 0.0 {
        [
            Interval::new(-c / b, f64::INFINITY).clip(t),
            Interval::EMPTY,
        ]
    } else if b < 0.0 {
        [
            Interval::new(f64::NEG_INFINITY, -c / b).clip(t),
            Interval::EMPTY,
        ]
    } else if c >= 0.0 {
        [all, Interval::EMPTY]
    } else {
        [Interval::EMPTY, Interval::EMPTY]
    }
}

/// The coefficients `(A, B, C)` of `(ww + t·vv)·(aa + t·bb) = A·t² + B·t + C`.
#[inline]
pub(crate) fn dot_coefficients(ww: Vect2, vv: Vect2, aa: Vect2, bb: Vect2) -> (f64, f64, f64) {
    (vv.dot(bb), ww.dot(bb) + aa.dot(vv), ww.dot(aa))
}

/// `dot_nn_lin(T, ww, vv, aa, bb, ε)` (Sec. II.I; its definition is omitted from the paper and
/// derived here): one of the two closed intervals whose union is
/// `{t ∈ [0, T] : (ww + t·vv)·(aa + t·bb) ≥ 0}`.
///
/// With `g(t) = A·t² + B·t + C`, `A = vv·bb`, `B = ww·bb + aa·vv`, `C = ww·aa`:
/// for `A > 0` the set is `[0, r1] ∪ [r2, T]` (`ε = −1` gives the first, `ε = +1` the
/// second; all of `[0, T]` when `Δ < 0`); for `A < 0` it is `[r1, r2]` (from `ε = −1`; `ε = +1`
/// gives the empty interval); for `A = 0` it is the linear case `B·t + C ≥ 0` (from `ε = −1`).
/// Unlike PolyCARP, no small `A` is treated as zero: the roots are taken in a cancellation-free
/// form instead, so no quadratic term is dropped.
///
/// **Exact** over the reals; in floating point, the roots as rounded. The empty interval is
/// [`Interval::EMPTY`] (the paper's `(T, 0)` is not empty when `T = 0`).
/// Errors on non-finite input or `T < 0`.
///
/// ```
/// use corners_detect::{dot_nn_lin, Interval, Sign, Vect2};
/// // (t - 1)·(t - 3) ≥ 0 on [0, 4]: t in [0, 1] or [3, 4].
/// let (ww, vv) = (Vect2::new(-1.0, 0.0), Vect2::new(1.0, 0.0));
/// let (aa, bb) = (Vect2::new(-3.0, 0.0), Vect2::new(1.0, 0.0));
/// assert_eq!(dot_nn_lin(4.0, ww, vv, aa, bb, Sign::Minus), Ok(Interval::new(0.0, 1.0)));
/// assert_eq!(dot_nn_lin(4.0, ww, vv, aa, bb, Sign::Plus), Ok(Interval::new(3.0, 4.0)));
/// ```
pub fn dot_nn_lin(
    t: f64,
    ww: Vect2,
    vv: Vect2,
    aa: Vect2,
    bb: Vect2,
    eps: Sign,
) -> Result<Interval, DetectError> {
    check_time(t)?;
    finite_v(ww, "ww")?;
    finite_v(vv, "vv")?;
    finite_v(aa, "aa")?;
    finite_v(bb, "bb")?;
    let (a, b, c) = dot_coefficients(ww, vv, aa, bb);
    let [lo, hi] = nonneg_set(a, b, c, t);
    Ok(match eps {
        Sign::Minus => lo,
        Sign::Plus => hi,
    })
}

/// `dot_nn(T, ww, vv, aa, bb, σ1, σ2, F)` (Sec. II.I): `dot_nn_lin(T, F·aa + σ2·ww,
/// F·bb + σ2·vv, aa, bb, σ1)`, one of the two intervals whose union is
/// `{t ∈ [0, T] : σ2·(ww + t·vv)·(aa + t·bb) ≥ −F·(aa + t·bb)²}`.
///
/// **Exact** over the reals, as [`dot_nn_lin`]. Errors on non-finite input, `T < 0` or
/// `F < 0`.
///
/// ```
/// use corners_detect::{dot_nn, Sign, Vect2};
/// let z = Vect2::ZERO;
/// let i = dot_nn(1.0, Vect2::new(5.0, 0.0), z, Vect2::new(1.0, 0.0), z, Sign::Minus, Sign::Minus, 0.5);
/// assert!(i.unwrap().is_empty()); // -5 >= -0.5 never holds
/// ```
#[allow(clippy::too_many_arguments)]
pub fn dot_nn(
    t: f64,
    ww: Vect2,
    vv: Vect2,
    aa: Vect2,
    bb: Vect2,
    sigma1: Sign,
    sigma2: Sign,
    f: f64,
) -> Result<Interval, DetectError> {
    finite(f, "f")?;
    if f < 0.0 {
        return Err(DetectError::NonPositiveFraction);
    }
    let s = sigma2.value();
    dot_nn_lin(t, f * aa + s * ww, f * bb + s * vv, aa, bb, sigma1)
}
