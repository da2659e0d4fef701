//! Quadratic minimisation over the unit interval and the unit box (Narkawicz & Hagen, Sec. I).

use crate::error::{finite, DetectError};

/// `quad(a, b, c)(t) = a·t² + b·t + c` (Sec. I).
#[inline]
pub fn quad(a: f64, b: f64, c: f64, t: f64) -> f64 {
    (a * t + b) * t + c
}

/// `quad2D(a, b, c, d, e, f)(r, t) = a·r² + b·t² + c·r·t + d·r + e·t + f` (Sec. I).
#[inline]
#[allow(clippy::too_many_arguments)]
pub fn quad2d(a: f64, b: f64, c: f64, d: f64, e: f64, f: f64, r: f64, t: f64) -> f64 {
    a * r * r + b * t * t + c * r * t + d * r + e * t + f
}

/// The paper's `quad_min_le_D` without input checks; see [`quad_min_le_d`].
#[inline]
pub(crate) fn quad_min_le_d_raw(a: f64, b: f64, c: f64, d: f64) -> bool {
    // Step 1: an endpoint is below D.
    if c < d || a + b + c < d {
        return true;
    }
    // Step 2: the vertex -b/(2a) lies in [0, 1] (stated without dividing) and the minimum
    // c - b²/(4a) is below D, i.e. b² - 4a(c - D) > 0.
    a > 0.0 && b <= 0.0 && -b <= 2.0 * a && b * b - 4.0 * a * (c - d) > 0.0
}

/// `quad_min_le_D(a, b, c, D)` (Sec. I): is there `t ∈ [0, 1]` with `a·t² + b·t + c < D`?
///
/// **Exact** over the reals for every sign of `a` (for `a ≤ 0` the minimum is at an endpoint;
/// for `a > 0` at the clamped vertex); in floating point, as rounded. Errors on non-finite input.
///
/// ```
/// use corners_detect::quad_min_le_d;
/// // (t - 1/2)² = t² - t + 1/4 dips to 0 at t = 1/2.
/// assert_eq!(quad_min_le_d(1.0, -1.0, 0.25, 0.01), Ok(true));
/// assert_eq!(quad_min_le_d(1.0, -1.0, 0.25, 0.0), Ok(false));
/// ```
pub fn quad_min_le_d(a: f64, b: f64, c: f64, d: f64) -> Result<bool, DetectError> {
    finite(a, "a")?;
    finite(b, "b")?;
    finite(c, "c")?;
    finite(d, "bound")?;
    Ok(quad_min_le_d_raw(a, b, c, d))
}

/// The paper's `quad_min_box_le_D` without input checks; see [`quad_min_box_le_d`].
#[allow(clippy::too_many_arguments)]
pub(crate) fn quad_min_box_le_d_raw(
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
    f: f64,
    bound: f64,
) -> bool {
    // Steps 1-4: the four sides of the box.
    if quad_min_le_d_raw(a, c + d, quad(b, e, f, 1.0), bound)
        || quad_min_le_d_raw(a, d, f, bound)
        || quad_min_le_d_raw(b, c + e, quad(a, d, f, 1.0), bound)
        || quad_min_le_d_raw(b, e, f, bound)
    {
        return true;
    }
    // Steps 5-6: the interior critical point (mx, my)/disc, tested without dividing.
    let disc = c * c - 4.0 * a * b;
    let mx = 2.0 * b * d - c * e;
    let my = 2.0 * a * e - c * d;
    let d2 = disc * disc;
    let in_x = 0.0 <= mx * disc && mx * disc <= d2;
    let in_y = 0.0 <= my * disc && my * disc <= d2;
    in_x && in_y && quad2d(a, b, c, d * disc, e * disc, f * d2, mx, my) < bound * d2
}

/// `quad_min_box_le_D(a, b, c, d, e, f, D)` (Sec. I): is there `(r, t) ∈ [0, 1]²` with
/// `a·r² + b·t² + c·r·t + d·r + e·t + f < D`?
///
/// **Exact** over the reals for every coefficient sign: when the form is not positive
/// definite (`c² − 4ab ≥ 0`, or `a, b` not positive) the infimum lies on the boundary, which
/// steps 1–4 search exactly; otherwise the interior critical point is tested division-free.
/// In floating point, as rounded. Errors on non-finite input.
///
/// ```
/// use corners_detect::quad_min_box_le_d;
/// // (r - 1/2)² + (t - 1/2)² is 0 at the centre of the box.
/// assert_eq!(quad_min_box_le_d(1.0, 1.0, 0.0, -1.0, -1.0, 0.5, 0.01), Ok(true));
/// assert_eq!(quad_min_box_le_d(1.0, 1.0, 0.0, -1.0, -1.0, 0.5, 0.0), Ok(false));
/// ```
#[allow(clippy::too_many_arguments)]
pub fn quad_min_box_le_d(
    a: f64,
    b: f64,
    c: f64,
    d: f64,
    e: f64,
    f: f64,
    bound: f64,
) -> Result<bool, DetectError> {
    for (x, n) in [
        (a, "a"),
        (b, "b"),
        (c, "c"),
        (d, "d"),
        (e, "e"),
        (f, "f"),
        (bound, "bound"),
    ] {
        finite(x, n)?;
    }
    Ok(quad_min_box_le_d_raw(a, b, c, d, e, f, bound))
}
