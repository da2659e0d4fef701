//! The conflict time intervals of a point and a 3D polygon (PolyCARP's `conflictTimes`,
//! built on Sec. II.I and Sec. III), sound in floating point by construction.
//!
//! The containment of the point can only change at an instant where the point is on an edge
//! (PVS `swap_times_ivt`: between two such instants the winding number is constant). Instead
//! of rounded swap times, every edge gets a proven superset of its *contact times* (the point
//! on the closed edge, in exact arithmetic on the exact inputs); those times count as
//! conflict, and each gap between them is classified once, by a sample whose verdict is
//! proven to hold for the exact positions.

use crate::dot_nn::{dot_coefficients_tr, nonneg_superset, Tr, TrV};
use crate::edge_detect::edge_detect_raw;
use crate::error::{check_time, DetectError};
use crate::polygon::{classify, Containment, Frame};
use crate::position::PositionScale;
use crate::{Interval, IntervalList, Polygon3d, Vect2};

/// At most this many disjoint intervals hold the contact times of one edge (the intersection
/// of four sets of at most two intervals each has at most five).
const CONTACT_CAP: usize = 8;

/// `a − b` as a tracked value: `fl(a − b) = (a − b)(1 + δ)`, `|δ| ≤ u`, with no underflow
/// (a difference that small is exact), so its magnitude is that of the rounded difference and
/// the rounding counts as one level of depth (see [`Tr`]).
#[inline]
fn diff(a: f64, b: f64) -> Tr {
    let v = a - b;
    Tr { v, m: v.abs() }
}

/// `a − b` for vectors, tracked coordinate by coordinate (see [`diff`]).
#[inline]
fn diff_v(a: Vect2, b: Vect2) -> TrV {
    TrV {
        x: diff(a.x, b.x),
        y: diff(a.y, b.y),
    }
}

/// The negation of a tracked vector (exact).
#[inline]
fn neg_v(a: TrV) -> TrV {
    let n = |t: Tr| Tr { v: -t.v, m: t.m };
    TrV {
        x: n(a.x),
        y: n(a.y),
    }
}

/// The quadratic with the coefficients of `q`, each widened upward (`sign = 1`) or of `−q`
/// widened upward (`sign = −1`), as a superset of its nonnegative set in `[0, T]`.
#[inline]
fn nonneg(q: &[Tr; 3], sign: f64, t: f64) -> [Interval; 2] {
    let c = |i: usize| {
        Tr {
            v: sign * q[i].v,
            m: q[i].m,
        }
        .upper(1.0)
    };
    nonneg_superset(c(0), c(1), c(2), t)
}

/// Intersects the union of `acc[..len]` (sorted, disjoint) with the union of `with`, in place.
fn intersect_in(acc: &mut [Interval; CONTACT_CAP], len: &mut usize, with: &[Interval; 2]) {
    let mut out = [Interval::EMPTY; CONTACT_CAP];
    let mut k = 0;
    for i in &acc[..*len] {
        for w in with {
            let x = i.intersect(*w);
            if !x.is_empty() && k < CONTACT_CAP {
                out[k] = x;
                k += 1;
            }
        }
    }
    // Both unions are sorted and disjoint, so the pieces come out sorted (a piece of `i₁`
    // lies before every piece of a later `i₂`, and within `i` they follow `with`).
    *acc = out;
    *len = k;
}

/// A proven superset of the times in `[lo, hi]` at which the exact point `s + t·v` is on the
/// exact closed edge `e` of the moving polygon, as at most [`CONTACT_CAP`] sorted closed
/// intervals.
///
/// With `W = s − p_a + t·(v − v_a)` and `E = p_b − p_a + t·(v_b − v_a)`, the point is on the
/// closed edge exactly when `det(E, W) = 0`, `W·E ≥ 0` and `(s − p_b + t·(v − v_b))·(−E) ≥ 0`
/// (for `E ≠ 0`; an instant with `E = 0` satisfies all three and is kept). Each is a quadratic
/// in `t` whose coefficients are rounded with a proven bound (depth ≤ 6, see [`Tr`]);
/// `det = 0` is kept where both `det` widened up is `≥ 0` and `det` widened down is `≤ 0`,
/// and each set is a certified superset ([`nonneg_superset`]). So every exact contact time
/// lies in the result.
fn contacts(
    p: &Frame<'_>,
    e: usize,
    s: Vect2,
    v: Vect2,
    lo: f64,
    hi: f64,
) -> ([Interval; CONTACT_CAP], usize) {
    let n = p.len();
    let j = if e + 1 == n { 0 } else { e + 1 };
    let (pa, pb) = (p.poly[e], p.poly[j]);
    let (va, vb) = (p.vel(e), p.vel(j));
    let (w0, w1) = (diff_v(s, pa), diff_v(v, va));
    let (u0, u1) = (diff_v(s, pb), diff_v(v, vb));
    let (e0, e1) = (diff_v(pb, pa), diff_v(vb, va));
    let mut acc = [Interval::EMPTY; CONTACT_CAP];
    acc[0] = Interval::new(lo, hi);
    let mut len = 1;
    // The two ends first (the selective tests when the point runs along the edge's line).
    let along = dot_coefficients_tr(w0, w1, e0, e1);
    intersect_in(&mut acc, &mut len, &nonneg(&along, 1.0, hi));
    if len == 0 {
        return (acc, 0);
    }
    let back = dot_coefficients_tr(u0, u1, neg_v(e0), neg_v(e1));
    intersect_in(&mut acc, &mut len, &nonneg(&back, 1.0, hi));
    if len == 0 {
        return (acc, 0);
    }
    let det = dot_coefficients_tr(w0, w1, e0.perp_r(), e1.perp_r());
    intersect_in(&mut acc, &mut len, &nonneg(&det, 1.0, hi));
    if len == 0 {
        return (acc, 0);
    }
    intersect_in(&mut acc, &mut len, &nonneg(&det, -1.0, hi));
    (acc, len)
}

/// A sorted list of disjoint closed intervals of bounded length that only ever grows: when it
/// is full, an insertion merges with its nearest neighbour (a superset, the safe direction for
/// times that count as conflict).
struct Uncertain {
    items: [Interval; UNCERTAIN_CAP],
    len: usize,
}

/// The capacity of [`Uncertain`].
const UNCERTAIN_CAP: usize = 16;

impl Uncertain {
    /// Adds `[i.lo, i.hi]` (non-empty), merging what it overlaps.
    fn insert(&mut self, i: Interval) {
        let items = &mut self.items;
        // The first interval that ends at or after i.lo, and the first that starts after i.hi.
        let first = items[..self.len]
            .iter()
            .position(|x| x.hi >= i.lo)
            .unwrap_or(self.len);
        let last = items[..self.len]
            .iter()
            .position(|x| x.lo > i.hi)
            .unwrap_or(self.len);
        if first < last {
            // i overlaps items[first..last]: they become one.
            let merged = Interval::new(i.lo.min(items[first].lo), i.hi.max(items[last - 1].hi));
            items[first] = merged;
            items.copy_within(last..self.len, first + 1);
            self.len -= last - first - 1;
        } else if self.len < UNCERTAIN_CAP {
            items.copy_within(first..self.len, first + 1);
            items[first] = i;
            self.len += 1;
        } else {
            // Full: widen the nearer neighbour over i (and the gap between them).
            let left = first.checked_sub(1).map(|k| i.lo - items[k].hi);
            let right = (first < self.len).then(|| items[first].lo - i.hi);
            match (left, right) {
                (Some(l), Some(r)) if l <= r => items[first - 1].hi = i.hi,
                (Some(_), None) => items[first - 1].hi = i.hi,
                _ => items[first].lo = i.lo,
            }
        }
    }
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
        // The contact times of every edge the point may meet over [0, b] (edge_detect on the
        // exact time-0 data never misses one): the only times the containment may change.
        let mut unc = Uncertain {
            items: [Interval::EMPTY; UNCERTAIN_CAP],
            len: 0,
        };
        for e in 0..n {
            let j = if e + 1 == n { 0 } else { e + 1 };
            let (pe, pj) = (p.poly[e], p.poly[j]);
            if !edge_detect_raw(0.0, b, s, v, pe, pj, p.vel(e), p.vel(j), f) {
                continue;
            }
            let (c, len) = contacts(&p, e, s, v, a, b);
            for &i in &c[..len] {
                unc.insert(i);
            }
        }
        // The classification of a gap by one sample at time `ts` holds for the exact positions
        // when the rounded point is farther from every rounded edge than both have moved
        // (then no edge crosses the point between the rounded and the exact configuration).
        let scale = PositionScale::of(&p, s, v);
        let floor = |ts: f64| scale.error(ts);
        let state_with = |ts: f64, bf: f64| classify(&p.at(ts), s.linear(v, ts), bf);
        // The exact winding number is constant on the open gap (no contact there), so the
        // first sample with a proven verdict decides it: the buffer BUFF first, then ever
        // smaller ones down to the rounding floor. A gap that stays undecided, or has no
        // float inside, counts as a conflict.
        let gap_flagged = |lo: f64, hi: f64| {
            let mid = lo + 0.5 * (hi - lo);
            if !(lo < mid && mid < hi) {
                return true;
            }
            for k in [0.5, 0.25, 0.75, 0.125, 0.375, 0.625, 0.875] {
                let ts = lo + k * (hi - lo);
                if lo < ts && ts < hi {
                    match state_with(ts, buff.max(floor(ts))) {
                        Containment::Inside => return true,
                        Containment::Outside => return false,
                        Containment::Unknown => {}
                    }
                }
            }
            let fl = floor(mid);
            for shrink in [9.765625e-4, 9.5367431640625e-7, 9.313225746154785e-10, 0.0] {
                let bf = (buff * shrink).max(fl);
                match state_with(mid, bf) {
                    Containment::Inside => return true,
                    Containment::Outside => return false,
                    Containment::Unknown if bf <= fl => return true,
                    Containment::Unknown => {}
                }
            }
            true
        };
        // A window end that is not definitely outside (with BUFF) is reported too, so a point
        // that starts in the buffer and leaves yields an interval such as [0, 0].
        let end_flagged = |ts: f64| state_with(ts, buff.max(floor(ts))) != Containment::Outside;
        let mut cur = a;
        if end_flagged(a) {
            out.push(Interval::new(a, a));
        }
        let mut k = 0;
        loop {
            // The contact runs at or before `cur` are conflicts.
            while k < unc.len && unc.items[k].lo <= cur {
                let i = unc.items[k];
                if i.hi >= cur {
                    out.push(Interval::new(cur, i.hi.min(b)));
                    cur = i.hi.min(b);
                }
                k += 1;
            }
            if cur >= b {
                break;
            }
            let next = if k < unc.len {
                unc.items[k].lo.min(b)
            } else {
                b
            };
            if gap_flagged(cur, next) {
                out.push(Interval::new(cur, next));
            }
            cur = next;
            if k >= unc.len {
                break;
            }
        }
        if end_flagged(b) {
            out.push(Interval::new(b, b));
        }
        Ok(out)
    }
}

/// The conflict time intervals: the times `t ∈ [0, T]` where the point
/// `(s + t·v, sz + t·vz)` may be in the 3D polygon of [`crate::detect_3d`], as at most `N`
/// sorted, disjoint closed intervals `[t_in, t_out]` (entry and exit times).
///
/// Within the altitude window, every edge the point may meet (`edge_detect`) gets a proven
/// superset of its *contact times*, the instants at which the exact point is on the exact
/// closed edge: three quadratics in `t` (on the edge's line, past either end's perpendicular)
/// with rounding-bounded coefficients, each kept where it is not certified to have the wrong
/// sign. Contact times count as conflict. Between them the winding number of the polygon
/// about the point is constant (PVS `swap_times_ivt`), so each gap is classified by its first
/// sample (midpoint, quarters, eighths; then the midpoint with ever smaller buffers) that is
/// `definitely_inside` or `definitely_outside` with a buffer at least the rounding error of the
/// sampled positions, which makes the verdict hold for the exact positions; a gap without a
/// verdict counts as conflict. A window end that is not `definitely_outside` (with `BUFF`) is
/// reported too, so a point that starts in the buffer and leaves at once yields an interval
/// such as `[0, 0]` (PolyCARP classifies the midpoints of rounded swap times only).
///
/// **Conservative, in floating point by construction**: every `t ∈ [0, T]` at which the exact
/// point is in the exact closed 3D polygon lies in some interval (no swap time is a rounded
/// root: the contact sets enclose the exact ones). The excess over the exact conflict times is
/// the contact sets' width (the rounding of their quadratics: wide only when the point runs
/// along an edge within that rounding), gaps without a proven verdict, and the reported
/// window ends (within `3·BUFF` of the polygon). When more than `N` intervals arise, the last
/// ones are merged (a superset) and [`IntervalList::coarsened`] says so. Polygon checks and
/// errors as [`crate::detect_3d`].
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

#[cfg(test)]
mod tests {
    use super::*;

    /// Random insertions, past the capacity too: the list stays sorted and disjoint, and
    /// covers every interval inserted (merging only ever widens).
    #[test]
    fn uncertain_times_only_grow() {
        let mut seed = 0x2545_f491_4f6c_dd1d_u64;
        let mut next = || {
            seed ^= seed << 13;
            seed ^= seed >> 7;
            seed ^= seed << 17;
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        for round in 0..200 {
            let mut u = Uncertain {
                items: [Interval::EMPTY; UNCERTAIN_CAP],
                len: 0,
            };
            let mut inserted = [Interval::EMPTY; 64];
            let count = 1 + round % 64;
            for slot in inserted.iter_mut().take(count) {
                let lo = 100.0 * next();
                let i = Interval::new(lo, lo + next() * next() * 10.0);
                *slot = i;
                u.insert(i);
                let items = &u.items[..u.len];
                assert!(items.windows(2).all(|w| w[0].hi < w[1].lo), "{items:?}");
            }
            for i in &inserted[..count] {
                assert!(
                    u.items[..u.len]
                        .iter()
                        .any(|x| x.lo <= i.lo && i.hi <= x.hi),
                    "{i:?} not covered by {:?}",
                    &u.items[..u.len]
                );
            }
        }
    }
}
