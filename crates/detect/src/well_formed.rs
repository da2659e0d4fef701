//! Well-formed 2D polygons (Narkawicz & Hagen, Sec. II.J), with the angle threshold `κ`.

use crate::edge::{seg_dist, surely_below, surely_near_edge, surely_segments_close};
use crate::error::{check_buff, finite, finite_v, DetectError};
use crate::exact::{norm2, orient, U};
use crate::{Defect, Vect2};

/// PolyCARP's spike threshold, 3° in radians: the `κ` that [`crate::detect_3d`] and
/// [`crate::Polygon3d`] use.
pub const DEFAULT_KAPPA: f64 = core::f64::consts::PI / 60.0;

/// The first defect of a polygon in the order of Sec. II.J, or `None`. No input checks.
///
/// Every defect reported is certain in exact arithmetic (each test is resolved towards "no
/// defect": a refusal is never caused by rounding). The detectors' guarantees do not rest on
/// well-formedness (see [`crate::detect_diff_2d`]), so this is the direction that removes
/// refusals without losing a detection.
pub(crate) fn first_defect(poly: &[Vect2], buff: f64, cos_kappa: f64) -> Option<Defect> {
    let n = poly.len();
    let next = |i: usize| if i + 1 == n { 0 } else { i + 1 };
    let prev = |i: usize| if i == 0 { n - 1 } else { i - 1 };
    // Step 1: distinct vertices, at least 2·BUFF apart.
    for i in 0..n {
        for j in i + 1..n {
            if surely_below(seg_dist(poly[i], poly[i], poly[j]), 2.0 * buff) {
                return Some(Defect::CloseVertices { i, j });
            }
        }
    }
    // Step 2: non-adjacent edges at least BUFF apart.
    for i in 0..n {
        for j in i + 2..n {
            if i == 0 && j == n - 1 {
                continue; // edges n-1 and 0 are adjacent
            }
            if surely_segments_close(poly[i], poly[next(i)], poly[j], poly[next(j)], buff) {
                return Some(Defect::CloseEdges { i, j });
            }
        }
    }
    // Step 3: no corner sharper than κ; and (PolyCARP) no corner folding its far vertex back
    // within BUFF of the neighbouring edge.
    for i in 0..n {
        let (a, b, c) = (poly[prev(i)], poly[i], poly[next(i)]);
        if surely_sharp(b - a, c - b, cos_kappa)
            || surely_near_edge(a, b, c, buff)
            || surely_near_edge(b, c, a, buff)
        {
            return Some(Defect::SharpCorner { i });
        }
    }
    // Step 4: a left turn at an extremal vertex. The paper's "p_jx ≥ p_ix and p_jy > p_iy for
    // every other j" need not exist (a diamond has none); the lexicographic minimum (least x,
    // then least y) is always a strict vertex of the convex hull, and serves the same purpose.
    let mut k = 0;
    for i in 1..n {
        let (p, q) = (poly[i], poly[k]);
        if p.x < q.x || (p.x == q.x && p.y < q.y) {
            k = i;
        }
    }
    let (a, b, c) = (poly[prev(k)], poly[k], poly[next(k)]);
    // det(b − a, c − b) = det(b − a, c − a), exactly: ≤ 0 is a right turn or no turn.
    if orient(a, b, c).is_some_and(|o| o <= 0) {
        return Some(Defect::NotCounterclockwise);
    }
    None
}

/// Whether the turn from `g` to `h` is certainly sharper than the angle whose cosine is
/// `cos_kappa`: `g·h + cos κ·|g|·|h| < 0` with the rounding error (at most `14u·|g|·|h|`
/// for the rounded `g`, `h`; bounded here by `32u·|ĝ|·|ĥ|`) resolved towards "not sharp".
#[inline]
fn surely_sharp(g: Vect2, h: Vect2, cos_kappa: f64) -> bool {
    let nn = norm2(g.x, g.y) * norm2(h.x, h.y);
    g.dot(h) + cos_kappa * nn + 32.0 * U * nn < 0.0
}

/// Checks the scalar and vertex arguments of [`well_formed`].
fn check_args(poly: &[Vect2], buff: f64, kappa: f64) -> Result<f64, DetectError> {
    if poly.len() < 3 {
        return Err(DetectError::TooFewVertices { found: poly.len() });
    }
    for &p in poly {
        finite_v(p, "poly")?;
    }
    check_buff(buff)?;
    finite(kappa, "kappa")?;
    if !(0.0..=core::f64::consts::PI).contains(&kappa) {
        return Err(DetectError::InvalidAngle);
    }
    Ok(libm::cos(kappa))
}

/// `well_formed(P, BUFF)` with the angle threshold `κ` (Sec. II.J): are the vertices at least
/// `2·BUFF` apart, the non-adjacent edges at least `BUFF` apart, every corner at least `κ`
/// (radians) wide, and the vertices counterclockwise?
///
/// The four tests of the paper (step 4 at the lexicographically least vertex, since the
/// paper's extremal vertex need not exist), plus PolyCARP's fold test (no vertex within `BUFF`
/// of its neighbouring edge). A clockwise polygon gives `false`.
///
/// **Never refuses for rounding**, by construction: a `false` means the exact polygon fails a
/// test (orientation and proper edge crossings exactly; distances by residual vectors with a
/// proven error bound, resolved towards "far enough"). A polygon that fails a distance test by
/// less than the margin of [`crate::near_edge`] (`2^-46` of the coordinates' scale) may pass.
/// Errors on non-finite input, fewer than 3 vertices, `BUFF <= 0` or `κ ∉ [0, π]`.
///
/// ```
/// use corners_detect::{well_formed, Vect2};
/// let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(Vect2::from);
/// assert_eq!(well_formed(&sq, 0.01, 0.05), Ok(true));
/// let cw = [[0.0, 0.0], [0.0, 2.0], [2.0, 2.0], [2.0, 0.0]].map(Vect2::from);
/// assert_eq!(well_formed(&cw, 0.01, 0.05), Ok(false));
/// ```
pub fn well_formed(poly: &[Vect2], buff: f64, kappa: f64) -> Result<bool, DetectError> {
    let cos_kappa = check_args(poly, buff, kappa)?;
    Ok(first_defect(poly, buff, cos_kappa).is_none())
}

/// [`well_formed`] that says why not: `Err(DetectError::NotWellFormed(defect))` names the
/// first failed test of Sec. II.J.
///
/// ```
/// use corners_detect::{check_well_formed, Defect, DetectError, Vect2};
/// let cw = [[0.0, 0.0], [0.0, 2.0], [2.0, 2.0], [2.0, 0.0]].map(Vect2::from);
/// assert_eq!(
///     check_well_formed(&cw, 0.01, 0.05),
///     Err(DetectError::NotWellFormed(Defect::NotCounterclockwise))
/// );
/// ```
pub fn check_well_formed(poly: &[Vect2], buff: f64, kappa: f64) -> Result<(), DetectError> {
    let cos_kappa = check_args(poly, buff, kappa)?;
    match first_defect(poly, buff, cos_kappa) {
        None => Ok(()),
        Some(d) => Err(DetectError::NotWellFormed(d)),
    }
}
