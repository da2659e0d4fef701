//! Quadratic minimisation over the unit interval and the unit box (Narkawicz & Hagen, Sec. I).

use crate::error::{finite, DetectError};
use crate::exact::Exp;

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

/// `quad_min_le_D` over exact coefficients: is `A·t² + B·t + C < D` for some `t ∈ [0, 1]`?
/// Every test is the exact sign of an expansion; an expansion out of the exact range answers
/// "yes" (the conservative side).
pub(crate) fn quad_min_le_exact(a: &Exp, b: &Exp, c: &Exp, d: &Exp) -> bool {
    let neg = |x: &Exp| x.sign().is_none_or(|s| s < 0);
    // Step 1: an endpoint is below D: C − D < 0 or A + B + C − D < 0.
    let c_d = c.minus(d);
    if neg(&c_d) || neg(&a.plus(b).plus(&c_d)) {
        return true;
    }
    // Step 2: A > 0, the vertex −B/(2A) in [0, 1] (B ≤ 0 and 2A + B ≥ 0), and the minimum
    // C − B²/(4A) below D: B² − 4A(C − D) > 0.
    let pos = |x: &Exp| x.sign().is_none_or(|s| s > 0);
    let nonneg = |x: &Exp| x.sign().is_none_or(|s| s >= 0);
    let two_a = a.scale(2.0);
    pos(a)
        && nonneg(&b.scale(-1.0))
        && nonneg(&two_a.plus(b))
        && pos(&b.mul(b).minus(&a.mul(&c_d).scale(4.0)))
}

/// `quad_min_le_D(a, b, c, D)` (Sec. I): is there `t ∈ [0, 1]` with `a·t² + b·t + c < D`?
///
/// **Exact**, in floating point too, for every sign of `a` (for `a ≤ 0` the minimum is at an
/// endpoint; for `a > 0` at the clamped vertex): each test is the exact sign of a polynomial in
/// the inputs, by expansions (Shewchuk). Only when a product leaves `[2^-960, 2^960]` does it
/// answer `true` without being sure (the conservative side). Errors on non-finite input.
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
    let e = Exp::from;
    Ok(quad_min_le_exact(&e(a), &e(b), &e(c), &e(d)))
}

/// `quad_min_box_le_D` in exact arithmetic; see [`quad_min_box_le_d`].
#[allow(clippy::too_many_arguments)]
fn quad_min_box_le_exact(a: f64, b: f64, c: f64, d: f64, e: f64, f: f64, bound: f64) -> bool {
    let x = Exp::from;
    let (ea, eb, ec, ed, ee, ef, eq) = (x(a), x(b), x(c), x(d), x(e), x(f), x(bound));
    // Steps 1-4: the four sides of the box, t = 1, t = 0, r = 1, r = 0.
    if quad_min_le_exact(&ea, &ec.plus(&ed), &eb.plus(&ee).plus(&ef), &eq)
        || quad_min_le_exact(&ea, &ed, &ef, &eq)
        || quad_min_le_exact(&eb, &ec.plus(&ee), &ea.plus(&ed).plus(&ef), &eq)
        || quad_min_le_exact(&eb, &ee, &ef, &eq)
    {
        return true;
    }
    // Steps 5-6: the critical point (mx, my)/disc in the box, and the value there below the
    // bound, all multiplied through by disc² (division-free).
    let unsure_or = |x: &Exp, ok: fn(i8) -> bool| x.sign().is_none_or(ok);
    let disc = ec.mul(&ec).minus(&ea.mul(&eb).scale(4.0));
    let mx = eb.mul(&ed).scale(2.0).minus(&ec.mul(&ee));
    let my = ea.mul(&ee).scale(2.0).minus(&ec.mul(&ed));
    let d2 = disc.mul(&disc);
    let (xd, yd) = (mx.mul(&disc), my.mul(&disc));
    if !(unsure_or(&xd, |s| s >= 0)
        && unsure_or(&d2.minus(&xd), |s| s >= 0)
        && unsure_or(&yd, |s| s >= 0)
        && unsure_or(&d2.minus(&yd), |s| s >= 0))
    {
        return false;
    }
    let value = ea
        .mul(&mx.mul(&mx))
        .plus(&eb.mul(&my.mul(&my)))
        .plus(&ec.mul(&mx.mul(&my)))
        .plus(&ed.mul(&xd))
        .plus(&ee.mul(&yd))
        .plus(&ef.minus(&eq).mul(&d2));
    unsure_or(&value, |s| s < 0)
}

/// `quad_min_box_le_D(a, b, c, d, e, f, D)` (Sec. I): is there `(r, t) ∈ [0, 1]²` with
/// `a·r² + b·t² + c·r·t + d·r + e·t + f < D`?
///
/// **Exact**, in floating point too, for every coefficient sign: steps 1–4 search the four
/// sides, and the interior critical point (when it lies in the box) is tested division-free;
/// a critical point in the box is a point of the box, so the test is sound for indefinite and
/// concave forms too, and for a positive definite form it is the minimum. Every sign is that
/// of an exact expansion (Shewchuk), so no cancellation can flip it; only when a product
/// leaves `[2^-960, 2^960]` does it answer `true` without being sure (the conservative side).
/// Errors on non-finite input.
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
    Ok(quad_min_box_le_exact(a, b, c, d, e, f, bound))
}
