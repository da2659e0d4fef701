//! The sets where a product of two linearly moving vectors is nonnegative: `dot_nn_lin`
//! (derived here; Sec. II.I omits it) and `dot_nn` (Sec. II.I).

use crate::error::{check_edge_frame, finite, DetectError};
use crate::exact::{Exp, U};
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

/// `2^-1000`: an absolute allowance for underflow in the error bounds below.
const TINY: f64 = 9.332636185032189e-302;

/// A rounded value `v` of a sum-of-products expression in exact `f64` inputs, with `m`, the
/// same expression evaluated on the inputs' absolute values (all terms added).
///
/// Higham's bound for an expression in which every term passes through at most `k` roundings:
/// `|v − exact| ≤ γ_k·m_exact`, and `m_exact ≤ m·(1 + (k + 0.01)·u)`. Every quantity built here
/// has depth `k ≤ 6`, so `|v − exact| ≤ 6.01u·m` (plus `TINY` for underflow).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tr {
    /// The rounded value.
    pub v: f64,
    /// The magnitude of the expression.
    pub m: f64,
}

impl Tr {
    /// An input, exact.
    #[inline]
    pub fn leaf(x: f64) -> Tr {
        Tr { v: x, m: x.abs() }
    }

    /// The value widened upward by its error bound: `fl(v + 16u·m + TINY·(1 + g)) ≥ exact`
    /// for depth ≤ 6 (the widening's own two roundings included), where `g ≥ 1` bounds the
    /// scalars that multiplied an underflowed product.
    #[inline]
    pub fn upper(self, g: f64) -> f64 {
        self.v + (16.0 * U * self.m + TINY * (1.0 + g))
    }
}

/// `impl core::ops::$op for Tr`: the value by `$v`, the error magnitude by `$m`.
macro_rules! tr_ops {
    ($($op:ident $method:ident $v:tt $m:tt;)*) => {$(
        impl core::ops::$op for Tr {
            type Output = Tr;
            #[inline]
            fn $method(self, o: Tr) -> Tr {
                Tr {
                    v: self.v $v o.v,
                    m: self.m $m o.m,
                }
            }
        }
    )*};
}

// Magnitudes add under `+` and `-`, multiply under `*`.
tr_ops! {
    Add add + +;
    Sub sub - +;
    Mul mul * *;
}

/// A vector of [`Tr`].
#[derive(Clone, Copy, Debug)]
pub(crate) struct TrV {
    /// The first coordinate.
    pub x: Tr,
    /// The second coordinate.
    pub y: Tr,
}

impl TrV {
    /// An input vector, exact.
    #[inline]
    pub fn leaf(v: Vect2) -> TrV {
        TrV {
            x: Tr::leaf(v.x),
            y: Tr::leaf(v.y),
        }
    }

    /// `self − o`.
    #[inline]
    pub fn sub(self, o: TrV) -> TrV {
        TrV {
            x: self.x - o.x,
            y: self.y - o.y,
        }
    }

    /// `self + o`.
    #[inline]
    pub fn add(self, o: TrV) -> TrV {
        TrV {
            x: self.x + o.x,
            y: self.y + o.y,
        }
    }

    /// The dot product.
    #[inline]
    pub fn dot(self, o: TrV) -> Tr {
        self.x * o.x + self.y * o.y
    }

    /// The right perpendicular `(y, −x)` (negation is exact).
    #[inline]
    pub fn perp_r(self) -> TrV {
        TrV {
            x: self.y,
            y: Tr {
                v: -self.x.v,
                m: self.x.m,
            },
        }
    }
}

/// The coefficients `(A, B, C)` of `(ww + t·vv)·(aa + t·bb) = A·t² + B·t + C`, tracked.
#[inline]
pub(crate) fn dot_coefficients_tr(ww: TrV, vv: TrV, aa: TrV, bb: TrV) -> [Tr; 3] {
    [vv.dot(bb), ww.dot(bb) + aa.dot(vv), ww.dot(aa)]
}

/// Whether `W(x) = a·x² + b·x + c` is certainly negative at `x ≥ 0`: Horner's rounded value
/// plus its error bound (`γ_4·(|a|x² + |b|x + |c|)`, Higham Eq. 5.7, bounded by `8u` times the
/// rounded magnitude) is negative, and rounding to nearest is monotone.
#[inline]
fn certainly_negative(a: f64, b: f64, c: f64, x: f64) -> bool {
    let w = (a * x + b) * x + c;
    let m = (a.abs() * x + b.abs()) * x + c.abs();
    w + (8.0 * U * m + TINY * (1.0 + x)) < 0.0
}

/// The sign of `W'(x) = 2a·x + b` when certain (`+1` or `−1`), else `0`.
#[inline]
fn certain_slope(a: f64, b: f64, x: f64) -> i8 {
    let w = 2.0 * a * x + b;
    let err = 4.0 * U * (2.0 * a.abs() * x + b.abs()) + TINY * (1.0 + x);
    if w - err > 0.0 {
        1
    } else if w + err < 0.0 {
        -1
    } else {
        0
    }
}

/// The relative steps by which an approximate root is moved into the negative region before
/// the certification is tried: `2^-44`, `2^-30`, `2^-16` of `|r| + T`.
const SHRINK: [f64; 3] = [
    5.684341886080802e-14,
    9.313225746154785e-10,
    1.52587890625e-5,
];

/// A superset of `{t ∈ [0, T] : A·t² + B·t + C ≥ 0}` (exact polynomial in the `f64`
/// coefficients) as at most two closed intervals, the second possibly empty.
///
/// **Conservative in floating point**, by construction: the roots are only candidates; a time
/// range is excluded only where `W < 0` is certified by error-bounded evaluation plus the
/// shape of the quadratic (convex: negative at two points, negative between; concave or
/// linear: negative at a point and sloping away from the range, negative beyond it). A claim
/// that a concave `W` has no real root is the exact sign of `B² − 4AC`. Where no certificate
/// is found, nothing is excluded.
pub(crate) fn nonneg_superset(a: f64, b: f64, c: f64, t: f64) -> [Interval; 2] {
    let all = [Interval::new(0.0, t), Interval::EMPTY];
    let none = [Interval::EMPTY, Interval::EMPTY];
    if !(a.is_finite() && b.is_finite() && c.is_finite()) {
        return all;
    }
    let neg = |x: f64| certainly_negative(a, b, c, x);
    let step = |r: f64, k: f64| k * (r.abs() + t);
    // Roots far outside [0, T] (or overflowed: a tiny leading coefficient) are only
    // candidates: bring them just outside the window.
    let near = |r: f64| r.clamp(-1.0 - t, 2.0 * t + 1.0);
    let roots = || quadratic_roots(a, b, c).map(|(r1, r2)| (near(r1), near(r2)));
    if a > 0.0 {
        // Convex: negative (at most) between the roots.
        let Some((r1, r2)) = roots() else {
            return all;
        };
        for k in SHRINK {
            let l = (r1 + step(r1, k)).clamp(0.0, t);
            let h = (r2 - step(r2, k)).clamp(0.0, t);
            if l > h {
                break;
            }
            if neg(l) && neg(h) {
                // W < 0 on [l, h]: keep [0, l] and [h, T], minus an end where W < 0.
                let left = if l == 0.0 {
                    Interval::EMPTY
                } else {
                    Interval::new(0.0, l)
                };
                let right = if h == t {
                    Interval::EMPTY
                } else {
                    Interval::new(h, t)
                };
                return [left, right];
            }
        }
        all
    } else if a < 0.0 {
        // Concave: nonnegative (at most) between the roots.
        let Some((r1, r2)) = roots() else {
            let disc = Exp::from(b)
                .mul(&Exp::from(b))
                .minus(&Exp::from(a).mul(&Exp::from(c)).scale(4.0));
            return if disc.sign() == Some(-1) { none } else { all };
        };
        let mut lo = 0.0;
        for k in SHRINK {
            let l = r1 - step(r1, k);
            if l <= 0.0 {
                break;
            }
            let l = l.min(t);
            if neg(l) && certain_slope(a, b, l) > 0 {
                if l == t {
                    return none; // W < 0 on [0, T]
                }
                lo = l; // W < 0 on [0, l]
                break;
            }
        }
        let mut hi = t;
        for k in SHRINK {
            let h = r2 + step(r2, k);
            if h >= t {
                break;
            }
            let h = h.max(0.0);
            if neg(h) && certain_slope(a, b, h) < 0 {
                if h == 0.0 {
                    return none; // W < 0 on [0, T]
                }
                hi = h; // W < 0 on [h, T]
                break;
            }
        }
        [Interval::new(lo, hi).clip(t), Interval::EMPTY]
    } else if b != 0.0 {
        // Linear: W < 0 below the root (b > 0) or above it (b < 0).
        let r = near(-c / b);
        for k in SHRINK {
            if b > 0.0 {
                let l = r - step(r, k);
                if l <= 0.0 {
                    return all;
                }
                if l <= t && neg(l) {
                    return [Interval::new(l, t).clip(t), Interval::EMPTY];
                }
                if l > t && neg(t) {
                    return none;
                }
            } else {
                let h = r + step(r, k);
                if h >= t {
                    return all;
                }
                if h <= 0.0 {
                    if neg(0.0) {
                        return none;
                    }
                } else if neg(h) {
                    return [Interval::new(0.0, h), Interval::EMPTY];
                }
            }
        }
        all
    } else if c >= 0.0 {
        all
    } else {
        none
    }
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
/// **Conservative in floating point**, by construction: the union of the two intervals
/// contains every `t ∈ [0, T]` where the exact product is `≥ 0`. The coefficients are widened
/// upward by their proven rounding bound, and a time is left out only where the widened
/// quadratic is certified negative (see `nonneg_superset`); the excess over the exact set is
/// within rounding of its ends. The empty interval is [`Interval::EMPTY`] (the paper's
/// `(T, 0)` is not empty when `T = 0`).
/// Errors on non-finite input or `T < 0`.
///
/// ```
/// use corners_detect::{dot_nn_lin, Sign, Vect2};
/// // (t - 1)·(t - 3) ≥ 0 on [0, 4]: t in [0, 1] or [3, 4].
/// let (ww, vv) = (Vect2::new(-1.0, 0.0), Vect2::new(1.0, 0.0));
/// let (aa, bb) = (Vect2::new(-3.0, 0.0), Vect2::new(1.0, 0.0));
/// let (lo, hi) = (dot_nn_lin(4.0, ww, vv, aa, bb, Sign::Minus)?, dot_nn_lin(4.0, ww, vv, aa, bb, Sign::Plus)?);
/// // [0, 1] and [3, 4], each end widened outward by at most a rounding error.
/// assert!(lo.lo == 0.0 && lo.hi >= 1.0 && lo.hi < 1.0 + 1e-9);
/// assert!(hi.lo <= 3.0 && hi.lo > 3.0 - 1e-9 && hi.hi == 4.0);
/// # Ok::<(), corners_detect::DetectError>(())
/// ```
pub fn dot_nn_lin(
    t: f64,
    ww: Vect2,
    vv: Vect2,
    aa: Vect2,
    bb: Vect2,
    eps: Sign,
) -> Result<Interval, DetectError> {
    check_edge_frame(t, [ww, vv, aa, bb])?;
    let l = TrV::leaf;
    let [a, b, c] = dot_coefficients_tr(l(ww), l(vv), l(aa), l(bb));
    let [lo, hi] = nonneg_superset(a.upper(1.0), b.upper(1.0), c.upper(1.0), t);
    Ok(match eps {
        Sign::Minus => lo,
        Sign::Plus => hi,
    })
}

/// `dot_nn(T, ww, vv, aa, bb, σ1, σ2, F)` (Sec. II.I): `dot_nn_lin(T, F·aa + σ2·ww,
/// F·bb + σ2·vv, aa, bb, σ1)`, one of the two intervals whose union is
/// `{t ∈ [0, T] : σ2·(ww + t·vv)·(aa + t·bb) ≥ −F·(aa + t·bb)²}`.
///
/// **Conservative in floating point**, as [`dot_nn_lin`] (the combination `F·aa + σ2·ww` is
/// rounded first; the result is the superset for the rounded arguments). Errors on non-finite
/// input, `T < 0` or `F < 0`.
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
