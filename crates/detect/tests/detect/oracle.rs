//! Independent brute force: exact point/segment geometry, point-in-polygon with a horizontal
//! ray (the implementation casts a vertical one), and fine time stepping.

use corners_detect::Vect2;

/// Squared distance from `p` to the segment `[a, b]`, by clamped projection.
pub fn point_seg_dist2(p: Vect2, a: Vect2, b: Vect2) -> f64 {
    let (dx, dy) = (b.x - a.x, b.y - a.y);
    let l2 = dx * dx + dy * dy;
    let mut r = if l2 > 0.0 {
        ((p.x - a.x) * dx + (p.y - a.y) * dy) / l2
    } else {
        0.0
    };
    r = r.clamp(0.0, 1.0);
    let (qx, qy) = (a.x + r * dx - p.x, a.y + r * dy - p.y);
    qx * qx + qy * qy
}

/// Orientation of `c` relative to the line `a → b`.
fn orient(a: Vect2, b: Vect2, c: Vect2) -> f64 {
    (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x)
}

/// Whether the segments `[a, b]` and `[c, d]` properly cross (strict orientations).
fn proper_cross(a: Vect2, b: Vect2, c: Vect2, d: Vect2) -> bool {
    let (o1, o2) = (orient(a, b, c), orient(a, b, d));
    let (o3, o4) = (orient(c, d, a), orient(c, d, b));
    ((o1 > 0.0 && o2 < 0.0) || (o1 < 0.0 && o2 > 0.0))
        && ((o3 > 0.0 && o4 < 0.0) || (o3 < 0.0 && o4 > 0.0))
}

/// Distance between two segments.
pub fn seg_seg_dist(a: Vect2, b: Vect2, c: Vect2, d: Vect2) -> f64 {
    if proper_cross(a, b, c, d) {
        return 0.0;
    }
    point_seg_dist2(a, c, d)
        .min(point_seg_dist2(b, c, d))
        .min(point_seg_dist2(c, a, b))
        .min(point_seg_dist2(d, a, b))
        .sqrt()
}

/// Distance from `p` to the boundary of the polygon.
pub fn boundary_dist(poly: &[Vect2], p: Vect2) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| point_seg_dist2(p, poly[i], poly[(i + 1) % n]))
        .fold(f64::INFINITY, f64::min)
        .sqrt()
}

/// Even-odd point-in-polygon with a rightward horizontal ray; points on the boundary (within
/// `1e-12`) count as inside (the polygon is closed).
pub fn inside(poly: &[Vect2], p: Vect2) -> bool {
    if boundary_dist(poly, p) <= 1e-12 {
        return true;
    }
    let n = poly.len();
    let mut c = false;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) {
            let x = a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y);
            if x > p.x {
                c = !c;
            }
        }
    }
    c
}

/// The polygon `P + t·V`, into `out`.
pub fn moved(poly: &[Vect2], vels: &[Vect2], t: f64, out: &mut Vec<Vect2>) {
    out.clear();
    out.extend(
        poly.iter()
            .zip(vels)
            .map(|(p, v)| Vect2::new(p.x + t * v.x, p.y + t * v.y)),
    );
}

/// The longest edge.
pub fn max_edge(poly: &[Vect2]) -> f64 {
    let n = poly.len();
    (0..n)
        .map(|i| (poly[(i + 1) % n] - poly[i]).norm())
        .fold(0.0, f64::max)
}

/// Even-odd containment only (no boundary test): the fast path of the stepping.
fn crossing_parity(poly: &[Vect2], p: Vect2) -> bool {
    let n = poly.len();
    let mut c = false;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        if (a.y > p.y) != (b.y > p.y) && a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) > p.x {
            c = !c;
        }
    }
    c
}

/// What fine time stepping saw over some times.
#[derive(Debug, Default)]
pub struct Stepped {
    /// Times at which the point was in the (closed) polygon.
    pub inside_at: Vec<f64>,
    /// Times at which the point was not in the polygon.
    pub outside_at: Vec<f64>,
}

/// The sample times: `k + 1` equally spaced over `[t0, t1]`.
pub fn times(t0: f64, t1: f64, k: usize) -> impl Iterator<Item = f64> {
    (0..=k).map(move |i| {
        if k == 0 {
            t0
        } else {
            t0 + (t1 - t0) * (i as f64) / (k as f64)
        }
    })
}

/// Samples `k + 1` equally spaced times over `[t0, t1]`: where the point is inside (closed:
/// on the boundary within 1e-12 counts; the boundary test runs only when parity says out).
pub fn step(
    poly: &[Vect2],
    vels: &[Vect2],
    s: Vect2,
    v: Vect2,
    t0: f64,
    t1: f64,
    k: usize,
) -> Stepped {
    let mut st = Stepped::default();
    let mut buf = Vec::with_capacity(poly.len());
    for t in times(t0, t1, k) {
        moved(poly, vels, t, &mut buf);
        let p = s.linear(v, t);
        if crossing_parity(&buf, p) || boundary_dist(&buf, p) <= 1e-12 {
            st.inside_at.push(t);
        } else {
            st.outside_at.push(t);
        }
    }
    st
}

/// The least distance from the point to the boundary over the sample times (only those where
/// the point is inside, with `inside_only`), and the longest edge seen.
#[allow(clippy::too_many_arguments)]
pub fn min_dist(
    poly: &[Vect2],
    vels: &[Vect2],
    s: Vect2,
    v: Vect2,
    t0: f64,
    t1: f64,
    k: usize,
    inside_only: bool,
) -> (f64, f64) {
    let mut buf = Vec::with_capacity(poly.len());
    let (mut m, mut e) = (f64::INFINITY, 0.0f64);
    for t in times(t0, t1, k) {
        moved(poly, vels, t, &mut buf);
        let p = s.linear(v, t);
        e = e.max(max_edge(&buf));
        if !inside_only || inside(&buf, p) {
            m = m.min(boundary_dist(&buf, p));
        }
    }
    (m, e)
}

/// The altitude window, independently: `{t ∈ [0, T] : pmin + t·vsp ≤ sz + t·vz ≤ pmax + t·vsp}`
/// as `(lo, hi)`, empty when `lo > hi`.
pub fn window(t: f64, sz: f64, vz: f64, pmin: f64, pmax: f64, vsp: f64) -> (f64, f64) {
    let (mut lo, mut hi) = (0.0f64, t);
    // sz - pmin + t (vz - vsp) >= 0  and  pmax - sz + t (vsp - vz) >= 0
    for (c, d) in [(sz - pmin, vz - vsp), (pmax - sz, vsp - vz)] {
        if d > 0.0 {
            lo = lo.max(-c / d);
        } else if d < 0.0 {
            hi = hi.min(-c / d);
        } else if c < 0.0 {
            return (1.0, 0.0);
        }
    }
    (lo, hi)
}

/// Whether the altitude is in the slab at `t`.
pub fn in_slab(t: f64, sz: f64, vz: f64, pmin: f64, pmax: f64, vsp: f64) -> bool {
    let z = sz + t * vz;
    pmin + t * vsp <= z && z <= pmax + t * vsp
}
