//! Detection against one moving, possibly warping edge: `edge_detect_simp` and
//! `edge_detect` (Narkawicz & Hagen, Sec. II.I, Eq. 1 and Eq. 2).

use crate::dot_nn::{dot_coefficients_tr, nonneg_superset, Tr, TrV};
use crate::error::{check_edge_frame, check_fraction, check_time, finite_vs, DetectError};
use crate::exact::U;
use crate::{Interval, Vect2};

/// Whether some choice of one interval from each of the four sets meets.
#[inline]
fn four_sets_meet(s: &[[Interval; 2]; 4]) -> bool {
    for i1 in &s[0] {
        for i2 in &s[1] {
            let a = i1.intersect(*i2);
            if a.is_empty() {
                continue;
            }
            for i3 in &s[2] {
                let b = a.intersect(*i3);
                if b.is_empty() {
                    continue;
                }
                for i4 in &s[3] {
                    if !b.intersect(*i4).is_empty() {
                        return true;
                    }
                }
            }
        }
    }
    false
}

/// The core of `edge_detect_simp` on tracked inputs (see [`Tr`]): the four sets of Sec. II.I,
/// each the nonnegative set of a quadratic whose coefficients are widened upward by their
/// rounding bound, then taken as a superset (see [`nonneg_superset`]). Every set contains its
/// exact counterpart, so their meeting is never missed; only meetings in `[from, t]` count
/// (each set clipped to it: a superset of the exact set's part there).
fn simp_core(from: f64, t: f64, ww: TrV, vv: TrV, aa: TrV, bb: TrV, f: f64) -> bool {
    // |aa + t·bb|² = an·t² + bn·t + cn (bn = 2·aa·bb: doubling is exact).
    let ab = aa.dot(bb);
    let n = [
        bb.dot(bb),
        Tr {
            v: 2.0 * ab.v,
            m: 2.0 * ab.m,
        },
        aa.dot(aa),
    ];
    let along = dot_coefficients_tr(ww, vv, aa, bb);
    let perp = dot_coefficients_tr(ww, vv, aa.perp_r(), bb.perp_r());
    let g = 1.0 + f; // fl(1 + F) ≥ 1: the along test still holds on the edge
    let (tf, tg) = (Tr::leaf(f), Tr::leaf(g));
    let set = |k: Tr, q: &[Tr; 3], sign: f64| {
        let c = |i: usize| {
            let x = k * n[i];
            let y = q[i];
            let z = if sign > 0.0 { x + y } else { x - y };
            z.upper(g)
        };
        let [i1, i2] = nonneg_superset(c(0), c(1), c(2), t);
        let win = Interval::new(from, t);
        [i1.intersect(win), i2.intersect(win)]
    };
    // The four dot_nn sets of Sec. II.I, each the union of its two dot_nn_lin intervals:
    // F|a|² ± perpendicular ≥ 0 (the selective ones, first) and (1+F)|a|² ± along ≥ 0.
    let empty = |s: &[Interval; 2]| s[0].is_empty() && s[1].is_empty();
    let p1 = set(tf, &perp, 1.0);
    if empty(&p1) {
        return false;
    }
    let p2 = set(tf, &perp, -1.0);
    if empty(&p2) {
        return false;
    }
    let sets = [p1, p2, set(tg, &along, 1.0), set(tg, &along, -1.0)];
    four_sets_meet(&sets)
}

/// `edge_detect_simp` without input checks; see [`edge_detect_simp`].
pub(crate) fn edge_detect_simp_raw(
    t: f64,
    ww: Vect2,
    vv: Vect2,
    aa: Vect2,
    bb: Vect2,
    f: f64,
) -> bool {
    let l = TrV::leaf;
    simp_core(0.0, t, l(ww), l(vv), l(aa), l(bb), f)
}

/// `edge_detect_simp(T, ww, vv, aa, bb, F)` (Sec. II.I, Eq. 1): is there `t ∈ [0, T]` with
/// `|(ww + t·vv)·(aa + t·bb)| ≤ (1 + F)·‖aa + t·bb‖²` and
/// `|(ww + t·vv)·(aa + t·bb)⊥| ≤ F·‖aa + t·bb‖²`?
///
/// In the frame of the edge's midpoint (`ww + t·vv` is the point, `aa + t·bb` the edge's half
/// vector) this asks whether the point enters the rectangle that extends the edge by `F` of its
/// half length along it and `F` of its half length across it.
///
/// **Conservative in floating point**, by construction: whenever some `t ∈ [0, T]` satisfies
/// both inequalities exactly, the answer is `true` (the paper's six-sign enumeration: of its 64
/// sign choices, 16 distinct interval intersections, all checked, each set a proven superset of
/// its exact counterpart). The excess is within rounding: a `true` means the inequalities hold
/// up to `16u` of the magnitude of their terms. Note that an instant where the edge is a single
/// point (`aa + t·bb = 0`) satisfies both inequalities trivially. Errors on non-finite input,
/// `T < 0` or `F <= 0`.
///
/// ```
/// use corners_detect::{edge_detect_simp, Vect2};
/// let z = Vect2::ZERO;
/// // A point moving from (0, 5) to (0, -5) crosses the fixed edge from (-1, 0) to (1, 0).
/// let hit = edge_detect_simp(10.0, Vect2::new(0.0, 5.0), Vect2::new(0.0, -1.0), Vect2::new(1.0, 0.0), z, 1e-3);
/// assert_eq!(hit, Ok(true));
/// ```
pub fn edge_detect_simp(
    t: f64,
    ww: Vect2,
    vv: Vect2,
    aa: Vect2,
    bb: Vect2,
    f: f64,
) -> Result<bool, DetectError> {
    check_edge_frame(t, [ww, vv, aa, bb])?;
    check_fraction(f)?;
    Ok(edge_detect_simp_raw(t, ww, vv, aa, bb, f))
}

/// Whether the boxes `[lo1, hi1]` and `[lo2 − m, hi2 + m]` are disjoint on an axis.
#[inline]
fn disjoint(lo1: f64, hi1: f64, lo2: f64, hi2: f64, m: f64) -> bool {
    hi1 < lo2 - m || lo1 > hi2 + m
}

/// `edge_detect` over the window `[from, t]` (`0 <= from <= t`) of the same motions, given at
/// time 0: the point and the edge are never re-based at `from` (which would round their
/// positions), and only contacts in the window count; `from = 0` is [`edge_detect`] without
/// its input checks.
#[allow(clippy::too_many_arguments)]
#[inline]
pub(crate) fn edge_detect_raw(
    from: f64,
    t: f64,
    s: Vect2,
    v: Vect2,
    pi: Vect2,
    pj: Vect2,
    vi: Vect2,
    vj: Vect2,
    f: f64,
) -> bool {
    // Bounding-box rejection. Over [0, T] the edge stays in the hull of its four endpoint
    // positions, and the rectangle of Eq. 1 is within √2·F·‖aa + t·bb‖ ≤ √2·F·max(‖aa‖,
    // ‖aa + T·bb‖) of the edge (aa, bb the half vectors). The rounding of the positions
    // (at most 2.01u of |x| + T·|v| each) and of the comparison are covered by the slack
    // 8u·S, with S the L1 sum of every position and T times every velocity: a point on the
    // edge is never rejected.
    let l1 = |w: Vect2| w.x.abs() + w.y.abs();
    let scale = (l1(s) + l1(pi) + l1(pj)) + t * (l1(v) + l1(vi) + l1(vj));
    let half_a = 0.5 * pj - 0.5 * pi;
    let half_b = 0.5 * vj - 0.5 * vi;
    let aa_t = half_a.linear(half_b, t);
    let m = 2.0 * f * libm::sqrt(half_a.sqv().max(aa_t.sqv())) + (8.0 * U * scale + 1e-300);
    let s_t = s.linear(v, t);
    let pi_t = pi.linear(vi, t);
    let pj_t = pj.linear(vj, t);
    let ex_lo = pi.x.min(pj.x).min(pi_t.x.min(pj_t.x));
    let ex_hi = pi.x.max(pj.x).max(pi_t.x.max(pj_t.x));
    let ey_lo = pi.y.min(pj.y).min(pi_t.y.min(pj_t.y));
    let ey_hi = pi.y.max(pj.y).max(pi_t.y.max(pj_t.y));
    if disjoint(s.x.min(s_t.x), s.x.max(s_t.x), ex_lo, ex_hi, m)
        || disjoint(s.y.min(s_t.y), s.y.max(s_t.y), ey_lo, ey_hi, m)
    {
        return false;
    }
    // Eq. 2, in the frame of the edge's midpoint, every vector doubled (the inequalities are
    // homogeneous of degree 2, and doubling avoids the inexact halving of tiny values):
    // 2·ww = (s − p_i) + (s − p_j), 2·aa = p_j − p_i, and likewise for the velocities.
    let l = TrV::leaf;
    let (ts, tv) = (l(s), l(v));
    let (tpi, tpj, tvi, tvj) = (l(pi), l(pj), l(vi), l(vj));
    let ww = ts.sub(tpi).add(ts.sub(tpj));
    let vv = tv.sub(tvi).add(tv.sub(tvj));
    simp_core(from, t, ww, vv, tpj.sub(tpi), tvj.sub(tvi), f)
}

/// `edge_detect(T, s, v, p_i, p_j, v_i, v_j, F)` (Sec. II.I, Eq. 2): may the point `s + t·v`
/// meet the moving (possibly warping) edge from `p_i + t·v_i` to `p_j + t·v_j` for some
/// `t ∈ [0, T]`?
///
/// **Conservative** (no missed detection; PVS `edge_detect_def`), in floating point too, by
/// construction: if the exact point is on the exact edge at some `t ∈ [0, T]`, the result is
/// `true` (see [`edge_detect_simp`]; the prefilter's margin covers its rounding). A `true` means that at some `t` the point is
/// in the rectangle of [`edge_detect_simp`], i.e. within `F·‖p_j − p_i‖(t)/√2` of the edge: the
/// false alarms are bounded by `F`. A bounding-box prefilter (exact over the reals) skips far
/// edges. Errors on non-finite input, `T < 0` or `F <= 0`.
///
/// ```
/// use corners_detect::{edge_detect, Vect2};
/// let v = Vect2::new;
/// // The edge from (0, 0) to (2, 0) moves up at speed 1; the point waits at (1, 3).
/// let hit = edge_detect(5.0, v(1.0, 3.0), v(0.0, 0.0), v(0.0, 0.0), v(2.0, 0.0), v(0.0, 1.0), v(0.0, 1.0), 1e-3);
/// assert_eq!(hit, Ok(true));
/// let early = edge_detect(2.0, v(1.0, 3.0), v(0.0, 0.0), v(0.0, 0.0), v(2.0, 0.0), v(0.0, 1.0), v(0.0, 1.0), 1e-3);
/// assert_eq!(early, Ok(false));
/// ```
#[allow(clippy::too_many_arguments)]
pub fn edge_detect(
    t: f64,
    s: Vect2,
    v: Vect2,
    pi: Vect2,
    pj: Vect2,
    vi: Vect2,
    vj: Vect2,
    f: f64,
) -> Result<bool, DetectError> {
    check_time(t)?;
    finite_vs([
        (s, "s"),
        (v, "v"),
        (pi, "pi"),
        (pj, "pj"),
        (vi, "vi"),
        (vj, "vj"),
    ])?;
    check_fraction(f)?;
    Ok(edge_detect_raw(0.0, t, s, v, pi, pj, vi, vj, f))
}
