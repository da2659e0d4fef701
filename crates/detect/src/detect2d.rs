//! 2D detection against a moving polygon: `detect_same_2D` (Sec. II.H) and
//! `detect_diff_2D` (Sec. II.I).

use crate::edge::segments_close_raw;
use crate::edge_detect::edge_detect_raw;
use crate::error::{check_buff, check_fraction, check_motion, finite_v, DetectError};
use crate::polygon::{check_polygon, classify, Containment, Frame, Vels};
use crate::position::{relative_path_error, PositionScale};
use crate::Vect2;

/// The containment that needs no detection: outside a keep-out polygon (`inside_bad`), inside a
/// keep-in one.
fn fine(inside_bad: bool) -> Containment {
    if inside_bad {
        Containment::Outside
    } else {
        Containment::Inside
    }
}

/// The core of `detect_same_2D` in the polygon's own frame: the point moves relative to the
/// fixed polygon `poly` with velocity `v − vel` (its velocity minus the polygon's), over
/// `[t0, t1]`. With `inside_bad` it detects entry (Sec. II.H); otherwise exit (keep-in).
///
/// Sound in floating point: the rounded ends of the relative path are within
/// [`relative_path_error`] of the exact ones, so every point of the rounded segment is within
/// it of the exact path. The tests run with a buffer at least that large: a verdict of
/// "outside" (every edge farther than the buffer, by [`classify`]) or "far" (by
/// [`segments_close_raw`]) on the rounded data then holds for the exact path.
#[allow(clippy::too_many_arguments)]
pub(crate) fn same_2d_core(
    poly: &[Vect2],
    s: Vect2,
    v: Vect2,
    vel: Vect2,
    t0: f64,
    t1: f64,
    buff: f64,
    inside_bad: bool,
) -> bool {
    let fine = fine(inside_bad);
    let p = Frame::fixed(poly);
    let vrel = v - vel;
    let q0 = s.linear(vrel, t0);
    let q1 = s.linear(vrel, t1);
    let buff = buff.max(relative_path_error(s, v, vel, t1));
    // Steps 1-2: the state at both ends.
    if classify(&p, q0, buff) != fine || classify(&p, q1, buff) != fine {
        return true;
    }
    // Step 3: the relative path comes within BUFF of an edge.
    let n = poly.len();
    (0..n).any(|i| segments_close_raw(q0, q1, poly[i], poly[(i + 1) % n], buff))
}

/// The core of `detect_diff_2D` for the polygon `p` (its motion from time 0) and the point
/// `s + t·v` over the window `[p.t, t1]`.
///
/// Sound in floating point: at `p.t > 0` the state is classified on the rounded positions at
/// `p.t` with a buffer at least their rounding bound ([`PositionScale`]) (a proven "outside" on them holds for
/// the exact ones), and the edges are swept from the exact data at time 0 over the window
/// ([`edge_detect_raw`]), never from rounded re-based positions.
#[allow(clippy::too_many_arguments)]
pub(crate) fn diff_2d_core(
    p: &Frame<'_>,
    s: Vect2,
    v: Vect2,
    t1: f64,
    f: f64,
    buff: f64,
    inside_bad: bool,
) -> bool {
    let fine = fine(inside_bad);
    let n = p.len();
    let t0 = p.t;
    // Step 1: the state at the start (exact data at t0 = 0).
    let state = if t0 == 0.0 {
        classify(p, s, buff)
    } else {
        let floor = PositionScale::of(p, s, v).error(t0);
        classify(p, s.linear(v, t0), buff.max(floor))
    };
    if state != fine {
        return true;
    }
    // Step 2: the point may meet some moving edge within the window.
    (0..n).any(|i| {
        let j = if i + 1 == n { 0 } else { i + 1 };
        edge_detect_raw(t0, t1, s, v, p.poly[i], p.poly[j], p.vel(i), p.vel(j), f)
    })
}

/// `detect_same_2D(T, s, v, P, V, BUFF)` (Sec. II.H): may the point `s + t·v` be in the
/// polygon `P + t·vel` (every vertex moving with the one velocity `vel`) for some `t ∈ [0, T]`?
///
/// Steps 1–2 ask `definitely_outside` at `t = 0` and `t = T`; step 3 asks `segments_close`
/// between each edge and the point's path relative to the polygon, `s + t·(v − vel)`.
///
/// **Conservative** (no missed detection), in floating point too: if `s + t·v ∈ P + t·vel` for
/// some `t ∈ [0, T]`, the result is `true`. The tests run on the rounded relative path with the
/// buffer `B = max(BUFF, e)`, `e` a bound on its rounding (about `4u·(|s| + 3·T·(|v| +
/// |vel|))`, `u = 2^-53`: 9e-9 at 1e7 m), so a verdict on it holds for the exact path. A `true`
/// without a conflict means the relative path came within `B` of an edge, or an end point is
/// within `3·B` of the polygon (see [`crate::definitely_outside`]).
///
/// Errors on non-finite input, `T < 0`, `BUFF <= 0`, fewer than 3 vertices, or a clockwise
/// polygon.
///
/// ```
/// use corners_detect::{detect_same_2d, Vect2};
/// let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(Vect2::from);
/// let (s, v, z) = (Vect2::new(-5.0, 1.0), Vect2::new(1.0, 0.0), Vect2::ZERO);
/// assert_eq!(detect_same_2d(10.0, s, v, &sq, z, 0.01), Ok(true));
/// assert_eq!(detect_same_2d(4.0, s, v, &sq, z, 0.01), Ok(false));
/// ```
pub fn detect_same_2d(
    t: f64,
    s: Vect2,
    v: Vect2,
    poly: &[Vect2],
    vel: Vect2,
    buff: f64,
) -> Result<bool, DetectError> {
    check_motion(t, s, v)?;
    check_polygon(poly)?;
    finite_v(vel, "vel")?;
    check_buff(buff)?;
    Ok(same_2d_core(poly, s, v, vel, 0.0, t, buff, true))
}

/// Checks a polygon with one velocity per vertex.
pub(crate) fn check_moving(poly: &[Vect2], vels: &[Vect2]) -> Result<(), DetectError> {
    check_polygon(poly)?;
    if vels.len() != poly.len() {
        return Err(DetectError::VelocityCount {
            vertices: poly.len(),
            velocities: vels.len(),
        });
    }
    for &v in vels {
        finite_v(v, "vels")?;
    }
    Ok(())
}

/// `detect_diff_2D(T, s, v, P, V, F, BUFF)` (Sec. II.I): may the point `s + t·v` be in the
/// warping polygon `P + t·V` (vertex `i` moving with `vels[i]`) for some `t ∈ [0, T]`?
///
/// Step 1 asks `definitely_outside` at `t = 0`; step 2 asks `edge_detect` of every edge.
///
/// **Conservative** (no missed detection): a point that is in `P + t·V` at some `t` either is
/// not definitely outside at `t = 0`, or meets an edge on the way in, which `edge_detect`
/// never misses. This holds for any polygon whose boundary moves continuously, taking
/// "inside" as a nonzero winding number. Both steps read the exact inputs (no position is
/// computed), so this holds in floating point. A `true` without a conflict means the start is
/// within `3·BUFF` of the polygon, or the point came within `F` of an edge's half length of
/// that edge (see [`crate::edge_detect`]).
///
/// Errors on non-finite input, `T < 0`, `BUFF <= 0`, `F <= 0`, fewer than 3 vertices, a
/// velocity count different from the vertex count, or a clockwise polygon.
///
/// ```
/// use corners_detect::{detect_diff_2d, Vect2};
/// let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(Vect2::from);
/// // The square grows to the right: its right side moves at speed 1.
/// let vels = [[0.0, 0.0], [1.0, 0.0], [1.0, 0.0], [0.0, 0.0]].map(Vect2::from);
/// let (s, z) = (Vect2::new(5.0, 1.0), Vect2::ZERO);
/// assert_eq!(detect_diff_2d(4.0, s, z, &sq, &vels, 1e-3, 0.01), Ok(true));
/// assert_eq!(detect_diff_2d(2.0, s, z, &sq, &vels, 1e-3, 0.01), Ok(false));
/// ```
#[allow(clippy::too_many_arguments)]
pub fn detect_diff_2d(
    t: f64,
    s: Vect2,
    v: Vect2,
    poly: &[Vect2],
    vels: &[Vect2],
    f: f64,
    buff: f64,
) -> Result<bool, DetectError> {
    check_motion(t, s, v)?;
    check_moving(poly, vels)?;
    check_fraction(f)?;
    check_buff(buff)?;
    let p = Frame {
        poly,
        vels: Vels::Each(vels),
        t: 0.0,
    };
    Ok(diff_2d_core(&p, s, v, t, f, buff, true))
}
