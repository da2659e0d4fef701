//! The conflict time intervals of a point and a 3D polygon (PolyCARP's `conflictTimes`,
//! built on Sec. II.I and Sec. III), with the endpoints classified too.

use crate::dot_nn::{dot_coefficients, quadratic_roots};
use crate::edge_detect::edge_detect_raw;
use crate::error::{check_time, DetectError};
use crate::polygon::{classify, Containment, Frame};
use crate::{Interval, IntervalList, Polygon3d, Vect2};

/// How far each reported interval end is pushed outward to cover the rounding of the root it
/// comes from, relative to the larger of the time and the window length.
const END_SLACK: f64 = 16.0 * f64::EPSILON;

/// The least root in `(tau, b]` of `A·t² + B·t + C`, together with its vertex time: the
/// quadratic's sign can only change there, and the vertex catches double roots that rounding
/// turns into a negative discriminant.
#[inline]
fn next_root(a: f64, b: f64, c: f64, tau: f64, end: f64, best: &mut f64) {
    let mut take = |r: f64| {
        if r > tau && r < *best && r <= end {
            *best = r;
        }
    };
    if a != 0.0 {
        take(-b / (2.0 * a));
        if let Some((r1, r2)) = quadratic_roots(a, b, c) {
            take(r1);
            take(r2);
        }
    } else if b != 0.0 {
        take(-c / b);
    }
}

/// The swap times of the point against edge `e` (PolyCARP's `swap_times`, PVS
/// `swap_times_ivt`): the roots of the point crossing the edge's line and the perpendiculars
/// through its two ends. Between two consecutive swap times, "the point is on the edge" does
/// not change.
#[inline]
fn next_swap_time(p: &Frame<'_>, e: usize, s: Vect2, v: Vect2, tau: f64, end: f64, best: &mut f64) {
    let n = p.len();
    let j = if e + 1 == n { 0 } else { e + 1 };
    let (pa, pb) = (p.vertex(e), p.vertex(j));
    let (va, vb) = (p.vel(e), p.vel(j));
    let (w0, w1) = (s - pa, v - va);
    let (u0, u1) = (s - pb, v - vb);
    let (e0, e1) = (pb - pa, vb - va);
    let (a, b, c) = dot_coefficients(w0, w1, e0.perp_r(), e1.perp_r());
    next_root(a, b, c, tau, end, best);
    let (a, b, c) = dot_coefficients(w0, w1, e0, e1);
    next_root(a, b, c, tau, end, best);
    let (a, b, c) = dot_coefficients(u0, u1, -e0, -e1);
    next_root(a, b, c, tau, end, best);
}

impl Polygon3d<'_> {
    /// The conflict intervals on this polygon; see [`conflict_intervals`].
    pub fn conflict_intervals<const N: usize>(
        &self,
        t: f64,
        s: Vect2,
        v: Vect2,
        sz: f64,
        vz: f64,
    ) -> Result<IntervalList<N>, DetectError> {
        let w = self.query(t, s, v, sz, vz)?;
        let mut out = IntervalList::<N>::new();
        if w.is_empty() {
            return Ok(out);
        }
        let (a, b) = (w.lo, w.hi);
        let (buff, f) = self.tolerances();
        let p = self.frame();
        let n = p.len();
        // Edges the point may meet within the window (edge_detect never misses one); only
        // their swap times can change the containment. Edges past 256 are always kept.
        let mut relevant = [0u64; 4];
        let pa = p.at(a);
        let sa = s.linear(v, a);
        for e in 0..n.min(256) {
            let j = if e + 1 == n { 0 } else { e + 1 };
            if edge_detect_raw(
                b - a,
                sa,
                v,
                pa.vertex(e),
                pa.vertex(j),
                p.vel(e),
                p.vel(j),
                f,
            ) {
                relevant[e / 64] |= 1 << (e % 64);
            }
        }
        let is_relevant = |e: usize| e >= 256 || relevant[e / 64] & (1 << (e % 64)) != 0;
        let state_with = |tau: f64, b: f64| classify(&p.at(tau), s.linear(v, tau), b);
        let state = |tau: f64| state_with(tau, buff);
        let flagged = |tau: f64| state(tau) != Containment::Outside;
        // Containment is constant on the open gap between two candidate times, so the first
        // sample of the gap with a definite verdict decides it. Any positive buffer gives a
        // sound verdict (the winding number is exact), so where every sample is within BUFF
        // the midpoint is asked again with buffers 2^-10, 2^-20 and 2^-30 as wide; a gap that
        // stays undecided (the point runs along an edge) counts as a conflict.
        let gap_flagged = |lo: f64, hi: f64| {
            for k in [0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875] {
                match state(lo + k * (hi - lo)) {
                    Containment::Inside => return true,
                    Containment::Outside => return false,
                    Containment::Unknown => {}
                }
            }
            for shrink in [9.765625e-4, 9.5367431640625e-7, 9.313225746154785e-10] {
                match state_with(lo + 0.5 * (hi - lo), buff * shrink) {
                    Containment::Inside => return true,
                    Containment::Outside => return false,
                    Containment::Unknown => {}
                }
            }
            true
        };
        let slack = |x: f64| END_SLACK * x.abs().max(b - a);
        let mut push = |lo: f64, hi: f64| {
            let lo = if lo > a { (lo - slack(lo)).max(a) } else { lo };
            let hi = if hi < b { (hi + slack(hi)).min(b) } else { hi };
            out.push(Interval::new(lo, hi));
        };
        // Sweep the candidate times in order: classify every candidate time and every gap
        // between two (PolyCARP classifies the gaps' midpoints only).
        let mut start = if flagged(a) { Some(a) } else { None };
        let mut tau = a;
        while tau < b {
            let mut next = b;
            for e in (0..n).filter(|&e| is_relevant(e)) {
                next_swap_time(&p, e, s, v, tau, b, &mut next);
            }
            match (start, gap_flagged(tau, next)) {
                (None, true) => start = Some(tau),
                (Some(st), false) => {
                    push(st, tau);
                    start = None;
                }
                _ => {}
            }
            match (start, flagged(next)) {
                (None, true) => start = Some(next),
                (Some(st), false) => {
                    push(st, next);
                    start = None;
                }
                _ => {}
            }
            tau = next;
        }
        if let Some(st) = start {
            push(st, b);
        }
        Ok(out)
    }
}

/// The conflict time intervals: the times `t ∈ [0, T]` where the point
/// `(s + t·v, sz + t·vz)` may be in the 3D polygon of [`crate::detect_3d`], as at most `N`
/// sorted, disjoint closed intervals `[t_in, t_out]` (entry and exit times).
///
/// Within the altitude window, the candidate times are the window's ends and the swap times
/// of every edge the point may meet (PVS `swap_times_ivt`: containment is constant between
/// consecutive ones). Each gap is classified by its first sample (midpoint, quarters, eighths)
/// that is `definitely_inside` or `definitely_outside` (then its midpoint with ever smaller
/// buffers; a conflict if none decides), *and each
/// candidate time itself* by "not `definitely_outside`", so a point that starts in the buffer
/// and leaves before the first swap time yields an interval such as `[0, 0]` instead of
/// nothing (PolyCARP classifies the midpoints only, by "not `definitely_outside`"). Interval ends that come from roots are widened outward by
/// their rounding bound.
///
/// **Conservative**: every `t ∈ [0, T]` at which the point is in the closed 3D polygon lies in
/// some interval. An interval time without conflict has the point within `3·BUFF` of the
/// polygon horizontally. When more than `N` intervals arise, the last ones are merged (a
/// superset) and [`IntervalList::coarsened`] says so. Polygon checks and errors as
/// [`crate::detect_3d`].
///
/// ```
/// use corners_detect::{conflict_intervals, IntervalList, Vect2};
/// let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(Vect2::from);
/// let vels = [Vect2::ZERO; 4];
/// let (s, v) = (Vect2::new(-5.0, 1.0), Vect2::new(1.0, 0.0));
/// let l: IntervalList<4> =
///     conflict_intervals(10.0, s, v, 50.0, 0.0, &sq, &vels, 0.0, 100.0, 0.0, 0.01, 1e-3).unwrap();
/// let i = l.as_slice()[0];
/// assert_eq!(l.len(), 1);
/// assert!((i.lo - 5.0).abs() < 1e-9 && (i.hi - 7.0).abs() < 1e-9);
/// ```
#[allow(clippy::too_many_arguments)]
pub fn conflict_intervals<const N: usize>(
    t: f64,
    s: Vect2,
    v: Vect2,
    sz: f64,
    vz: f64,
    poly: &[Vect2],
    vels: &[Vect2],
    pmin: f64,
    pmax: f64,
    vsp: f64,
    buff: f64,
    f: f64,
) -> Result<IntervalList<N>, DetectError> {
    check_time(t)?;
    Polygon3d::new(poly, vels, pmin, pmax, vsp, buff, f, t)?.conflict_intervals(t, s, v, sz, vz)
}
