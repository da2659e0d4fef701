//! Proximity of a point to a segment (`near_edge`, Sec. II.C) and of two segments
//! (`segments_close`, Sec. II.G).

use crate::error::{check_buff, finite_vs, DetectError};
use crate::exact::{norm2, orient};
use crate::Vect2;

/// Both coordinates of `s − p` and `s − q` exceed `m` in size with one sign on some axis:
/// the whole segment `[p, q]` is farther than `m` from `s` along that axis.
#[inline]
fn far_apart(p: Vect2, q: Vect2, s: Vect2, m: f64) -> bool {
    let (ax, bx) = (s.x - p.x, s.x - q.x);
    let (ay, by) = (s.y - p.y, s.y - q.y);
    (ax > m && bx > m) || (ax < -m && bx < -m) || (ay > m && by > m) || (ay < -m && by < -m)
}

/// The distance from `s` to the segment `[pi, pj]` as computed in floating point, with a bound
/// on its error: `|d − dist(s, [pi, pj])| ≤ err` for the exact distance of the exact inputs.
///
/// The distance is the norm of the residual `(perp, out)`: `perp` is the distance from `s` to
/// the segment's line, `out = max(0, −along, along − |E|)` how far the foot of the
/// perpendicular falls outside the segment (`along = W·E/|E|`, `W = s − pi`, `E = pj − pi`).
/// No squared distance is formed, so no term exceeds the scale `M = |W|₁ + |E|₁` of the
/// inputs. Error analysis (Higham's `γ_n = n·u/(1 − n·u)`, `u = 2^-53`): the rounded `W` and
/// `E` carry a relative error `u` per coordinate, so `W·E` and `det(W, E)` are within
/// `γ_4·|W|·|E|`; dividing by `|E|` (relative error `3.1u`) puts `along` and `perp` within
/// `8.3u·|W|`, `out` within `9.4u·|W| + 4.2u·|E|` (max is 1-Lipschitz), and the final norm
/// (1-Lipschitz in each argument, then one ulp) within `20u·|W| + 4.3u·|E|` in all, which
/// `err = 2^-48·M̂` covers with room for the rounding of `M̂` itself. Underflow adds at most
/// `2^-470` while `|E| ≥ 2^-600`; a shorter edge is taken as its point (`d = |W|`, the error
/// grows by `|E|`). A non-finite result (overflow) is returned as such.
#[inline]
pub(crate) fn seg_dist(pi: Vect2, pj: Vect2, s: Vect2) -> (f64, f64) {
    let w = s - pi;
    let e = pj - pi;
    let m = (w.x.abs() + w.y.abs()) + (e.x.abs() + e.y.abs());
    let err = m * SEG_ERR + SEG_ABS;
    let len = norm2(e.x, e.y);
    if len < 1e-180 {
        // (fl(a − b) = 0 exactly when a = b.) The segment is within |E| of its first point.
        return (norm2(w.x, w.y), err + 2.0 * len);
    }
    let along = w.dot(e) / len;
    let perp = w.det(e).abs() / len;
    let out = (-along).max(along - len).max(0.0);
    (norm2(perp, out), err)
}

/// `2^-48`: the relative error bound of [`seg_dist`], against the scale of its inputs.
const SEG_ERR: f64 = 3.552713678800501e-15;
/// `2^-470`: the absolute error bound of [`seg_dist`] for underflow.
const SEG_ABS: f64 = 3.3e-142;

/// Whether an exact distance `dist` with `|d − dist| ≤ err` may be below `buff`: sound, since
/// rounding to nearest is monotone and `buff` is a float (`d − err < buff` implies
/// `fl(d − err) ≤ buff`). Non-finite values answer "may".
#[inline]
pub(crate) fn may_be_below((d, err): (f64, f64), buff: f64) -> bool {
    !d.is_finite() || d - err <= buff
}

/// Whether an exact distance `dist` with `|d − dist| ≤ err` is certainly below `buff`
/// (`fl(d + err) < buff` implies `d + err < buff`). Non-finite values answer "not certain".
#[inline]
pub(crate) fn surely_below((d, err): (f64, f64), buff: f64) -> bool {
    d + err < buff
}

/// `near_edge` without input checks, resolved towards "near"; see [`near_edge`].
#[inline]
pub(crate) fn near_edge_raw(pi: Vect2, pj: Vect2, s: Vect2, buff: f64) -> bool {
    // A bounding-box rejection: fl(x) > 2·BUFF implies x > BUFF, so it never rejects a near s.
    if far_apart(pi, pj, s, 2.0 * buff) {
        return false;
    }
    may_be_below(seg_dist(pi, pj, s), buff)
}

/// `near_edge` resolved towards "not near": `true` only if `s` is certainly within `BUFF`.
#[inline]
pub(crate) fn surely_near_edge(pi: Vect2, pj: Vect2, s: Vect2, buff: f64) -> bool {
    !far_apart(pi, pj, s, 2.0 * buff) && surely_below(seg_dist(pi, pj, s), buff)
}

/// `near_edge(p_i, p_j, s, BUFF)` (Sec. II.C): is `s` closer than `BUFF` to some point of the
/// segment from `p_i` to `p_j`?
///
/// **Conservative in floating point**, by construction: whenever the exact distance of the exact
/// inputs is below `BUFF`, the answer is `true`. A `true` means the exact distance is below
/// `BUFF·(1 + 2^-51) + 2^-46·M + 2^-469`, with `M = |s − p_i|₁ + |p_j − p_i|₁` the scale of the
/// inputs (the false-alarm margin). The distance is the norm of a residual vector with a proven
/// forward error bound, never an expanded quadratic (whose terms cancel). A degenerate segment
/// is its one point. Errors on non-finite input or `BUFF <= 0`.
///
/// ```
/// use corners_detect::{near_edge, Vect2};
/// let (a, b) = (Vect2::new(0.0, 0.0), Vect2::new(2.0, 0.0));
/// assert_eq!(near_edge(a, b, Vect2::new(1.0, 0.05), 0.1), Ok(true));
/// assert_eq!(near_edge(a, b, Vect2::new(1.0, 0.2), 0.1), Ok(false));
/// ```
pub fn near_edge(pi: Vect2, pj: Vect2, s: Vect2, buff: f64) -> Result<bool, DetectError> {
    finite_vs([(pi, "pi"), (pj, "pj"), (s, "s")])?;
    check_buff(buff)?;
    Ok(near_edge_raw(pi, pj, s, buff))
}

/// Whether `[c, d]` and `[e, f]` cross properly (each separates the other's endpoints), by
/// exact orientations; `None` when an orientation is out of the exact range.
#[inline]
fn proper_crossing(c: Vect2, d: Vect2, e: Vect2, f: Vect2) -> Option<bool> {
    let o1 = orient(e, f, c)?;
    let o2 = orient(e, f, d)?;
    if o1 * o2 >= 0 {
        return Some(false);
    }
    let o3 = orient(c, d, e)?;
    let o4 = orient(c, d, f)?;
    Some(o3 * o4 < 0)
}

/// Both segments' endpoint differences exceed `2·BUFF` with one sign on some axis.
#[inline]
fn boxes_apart(c: Vect2, d: Vect2, e: Vect2, f: Vect2, buff: f64) -> bool {
    let m = 2.0 * buff;
    let xs = [c.x - e.x, c.x - f.x, d.x - e.x, d.x - f.x];
    let ys = [c.y - e.y, c.y - f.y, d.y - e.y, d.y - f.y];
    xs.iter().all(|&x| x > m)
        || xs.iter().all(|&x| x < -m)
        || ys.iter().all(|&y| y > m)
        || ys.iter().all(|&y| y < -m)
}

/// `segments_close` with the endpoint test `near` and the verdict `crossing` on the (exact)
/// proper-crossing test: the distance between two segments is 0 when they cross properly, and
/// otherwise the least distance from an endpoint of one to the other.
#[inline]
fn segments_close_by(
    [c, d, e, f]: [Vect2; 4],
    buff: f64,
    near: fn(Vect2, Vect2, Vect2, f64) -> bool,
    crossing: fn(Option<bool>) -> bool,
) -> bool {
    // A bounding-box rejection (fl(x) > 2·BUFF implies x > BUFF: never rejects a close pair).
    !boxes_apart(c, d, e, f, buff)
        && (near(e, f, c, buff)
            || near(e, f, d, buff)
            || near(c, d, e, buff)
            || near(c, d, f, buff)
            || crossing(proper_crossing(c, d, e, f)))
}

/// `segments_close` without input checks, resolved towards "close"; see [`segments_close`].
pub(crate) fn segments_close_raw(c: Vect2, d: Vect2, e: Vect2, f: Vect2, buff: f64) -> bool {
    segments_close_by([c, d, e, f], buff, near_edge_raw, |x| x != Some(false))
}

/// `segments_close` resolved towards "not close": `true` only if the segments are certainly
/// within `BUFF` of each other.
pub(crate) fn surely_segments_close(c: Vect2, d: Vect2, e: Vect2, f: Vect2, buff: f64) -> bool {
    segments_close_by([c, d, e, f], buff, surely_near_edge, |x| x == Some(true))
}

/// `segments_close(c, d, e, f, BUFF)` (Sec. II.G): do the segments `[c, d]` and `[e, f]` come
/// closer than `BUFF` to each other?
///
/// **Conservative in floating point**, by construction: whenever the exact distance between the
/// exact segments is below `BUFF`, the answer is `true`. The distance is 0 when the segments
/// cross properly (decided by exact orientations, whatever `BUFF`), and otherwise the least
/// endpoint-to-segment distance of [`near_edge`]; a `true` thus means the exact distance is
/// below `BUFF·(1 + 2^-51) + 2^-46·M + 2^-469`, `M` the largest scale of the four
/// [`near_edge`] tests (so nearly parallel, far-apart segments are not "close"). This replaces
/// the paper's division-free quadratic minimum (steps 3-4), whose terms cancel. Degenerate
/// segments allowed. Errors on non-finite input or `BUFF <= 0`.
///
/// ```
/// use corners_detect::{segments_close, Vect2};
/// let v = |x, y| Vect2::new(x, y);
/// // Two crossing diagonals of the unit square.
/// assert_eq!(segments_close(v(0.0, 0.0), v(1.0, 1.0), v(0.0, 1.0), v(1.0, 0.0), 1e-3), Ok(true));
/// // Two parallel sides, 1 apart.
/// assert_eq!(segments_close(v(0.0, 0.0), v(1.0, 0.0), v(0.0, 1.0), v(1.0, 1.0), 0.5), Ok(false));
/// ```
pub fn segments_close(
    c: Vect2,
    d: Vect2,
    e: Vect2,
    f: Vect2,
    buff: f64,
) -> Result<bool, DetectError> {
    finite_vs([(c, "c"), (d, "d"), (e, "e"), (f, "f")])?;
    check_buff(buff)?;
    Ok(segments_close_raw(c, d, e, f, buff))
}
