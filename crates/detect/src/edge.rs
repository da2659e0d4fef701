//! Proximity of a point to a segment (`near_edge`, Sec. II.C) and of two segments
//! (`segments_close`, Sec. II.G).

use crate::error::{check_buff, finite_v, DetectError};
use crate::quad::{quad_min_box_le_d_raw, quad_min_le_d_raw};
use crate::Vect2;

/// Both coordinates of `s − p` and `s − q` exceed `m` in size with one sign on some axis:
/// the whole segment `[p, q]` is farther than `m` from `s` along that axis.
#[inline]
fn far_apart(p: Vect2, q: Vect2, s: Vect2, m: f64) -> bool {
    let (ax, bx) = (s.x - p.x, s.x - q.x);
    let (ay, by) = (s.y - p.y, s.y - q.y);
    (ax > m && bx > m) || (ax < -m && bx < -m) || (ay > m && by > m) || (ay < -m && by < -m)
}

/// `near_edge` without input checks; see [`near_edge`].
#[inline]
pub(crate) fn near_edge_raw(pi: Vect2, pj: Vect2, s: Vect2, buff: f64) -> bool {
    // A bounding-box rejection (exact over the reals with margin 2·BUFF > BUFF).
    if far_apart(pi, pj, s, 2.0 * buff) {
        return false;
    }
    let b2 = buff * buff;
    // Step 1: an endpoint is within BUFF.
    if (s - pi).sqv() < b2 || (s - pj).sqv() < b2 {
        return true;
    }
    // Step 2: the squared distance to pi + r(pj - pi) dips below BUFF² for some r in [0, 1].
    let e = pj - pi;
    let a = e.sqv();
    if a > 0.0 {
        let w = pi - s;
        quad_min_le_d_raw(a, 2.0 * w.dot(e), w.sqv(), b2)
    } else {
        false
    }
}

/// `near_edge(p_i, p_j, s, BUFF)` (Sec. II.C): is `s` closer than `BUFF` to some point of the
/// segment from `p_i` to `p_j`?
///
/// **Exact** over the reals (strict `< BUFF`; a degenerate segment is its one point); in
/// floating point, as rounded. Errors on non-finite input or `BUFF <= 0`.
///
/// ```
/// use corners_detect::{near_edge, Vect2};
/// let (a, b) = (Vect2::new(0.0, 0.0), Vect2::new(2.0, 0.0));
/// assert_eq!(near_edge(a, b, Vect2::new(1.0, 0.05), 0.1), Ok(true));
/// assert_eq!(near_edge(a, b, Vect2::new(1.0, 0.2), 0.1), Ok(false));
/// ```
pub fn near_edge(pi: Vect2, pj: Vect2, s: Vect2, buff: f64) -> Result<bool, DetectError> {
    finite_v(pi, "pi")?;
    finite_v(pj, "pj")?;
    finite_v(s, "s")?;
    check_buff(buff)?;
    Ok(near_edge_raw(pi, pj, s, buff))
}

/// `segments_close` without input checks; see [`segments_close`].
pub(crate) fn segments_close_raw(c: Vect2, d: Vect2, e: Vect2, f: Vect2, buff: f64) -> bool {
    // A bounding-box rejection: every endpoint difference exceeds 2·BUFF with one sign.
    let m = 2.0 * buff;
    let xs = [c.x - e.x, c.x - f.x, d.x - e.x, d.x - f.x];
    let ys = [c.y - e.y, c.y - f.y, d.y - e.y, d.y - f.y];
    if xs.iter().all(|&x| x > m)
        || xs.iter().all(|&x| x < -m)
        || ys.iter().all(|&y| y > m)
        || ys.iter().all(|&y| y < -m)
    {
        return false;
    }
    // Steps 1-2: an endpoint of one segment is near the other segment.
    if near_edge_raw(e, f, c, buff)
        || near_edge_raw(e, f, d, buff)
        || near_edge_raw(c, d, e, buff)
        || near_edge_raw(c, d, f, buff)
    {
        return true;
    }
    // Steps 3-4: |q + r·u − t·w|² < BUFF² for some (r, t) in the unit box.
    let q = c - e;
    let u = d - c;
    let w = f - e;
    quad_min_box_le_d_raw(
        u.sqv(),
        w.sqv(),
        -2.0 * u.dot(w),
        2.0 * q.dot(u),
        -2.0 * q.dot(w),
        q.sqv(),
        buff * buff,
    )
}

/// `segments_close(c, d, e, f, BUFF)` (Sec. II.G): do the segments `[c, d]` and `[e, f]` come
/// closer than `BUFF` to each other?
///
/// **Exact** over the reals (strict `< BUFF`; degenerate segments allowed); in floating
/// point, as rounded. Errors on non-finite input or `BUFF <= 0`.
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
    finite_v(c, "c")?;
    finite_v(d, "d")?;
    finite_v(e, "e")?;
    finite_v(f, "f")?;
    check_buff(buff)?;
    Ok(segments_close_raw(c, d, e, f, buff))
}
