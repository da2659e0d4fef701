//! Convex hulls and Minkowski sums in fixed buffers (no allocation): the cell grown by the
//! vehicle, and the repair that makes a grown cell acceptable to the detectors.

use crate::exact::{orient, Exp};
use crate::well_formed::check_well_formed;
use crate::{Vect2, DEFAULT_KAPPA};

/// The most points a hull is taken of (2 × [`super::MAX_CELL_VERTICES`]).
pub(crate) const MAX_POINTS: usize = 2 * super::MAX_CELL_VERTICES;
/// The most vertices of a grown polygon: a hull plus the grown vehicle.
pub(crate) const MAX_GROWN: usize = MAX_POINTS + super::MAX_VEHICLE_VERTICES + 4;

/// A convex polygon, counterclockwise, in a fixed buffer.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Convex<const N: usize> {
    pub(crate) v: [Vect2; N],
    pub(crate) n: usize,
}

impl<const N: usize> Convex<N> {
    pub(crate) const fn empty() -> Self {
        Convex {
            v: [Vect2::ZERO; N],
            n: 0,
        }
    }

    pub(crate) fn as_slice(&self) -> &[Vect2] {
        &self.v[..self.n]
    }

    fn push(&mut self, p: Vect2) {
        self.v[self.n] = p;
        self.n += 1;
    }
}

/// The convex hull of `pts` (Andrew's monotone chain with the exact orientation predicate:
/// every input point is in the closed hull, exactly). `pts` is sorted in place. A degenerate
/// hull (all points on one line) has fewer than 3 vertices.
pub(crate) fn hull<const N: usize>(pts: &mut [Vect2], out: &mut Convex<N>) {
    pts.sort_unstable_by(|a, b| a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y)));
    out.n = 0;
    let n = pts.len();
    if n == 0 {
        return;
    }
    // `None` (an intermediate product out of range) keeps the point: a larger hull.
    let turns_left =
        |a: Vect2, b: Vect2, c: Vect2| orient(a, b, c) != Some(1) && orient(a, b, c).is_some();
    // Lower chain, then upper chain.
    for &p in pts.iter() {
        while out.n >= 2 && turns_left(out.v[out.n - 2], out.v[out.n - 1], p) {
            out.n -= 1;
        }
        out.push(p);
    }
    let lower = out.n + 1;
    for &p in pts.iter().rev().skip(1) {
        while out.n >= lower && turns_left(out.v[out.n - 2], out.v[out.n - 1], p) {
            out.n -= 1;
        }
        out.push(p);
    }
    if out.n > 1 {
        out.n -= 1; // the first point closes the upper chain
    }
}

/// The exact sign of `det(p1 − p0, q1 − q0)` (expansions; `None` out of range).
fn edge_turn(p0: Vect2, p1: Vect2, q0: Vect2, q1: Vect2) -> Option<i8> {
    let mut d = Exp::diff(p1.x, p0.x).mul(&Exp::diff(q1.y, q0.y));
    d.sub(&Exp::diff(p1.y, p0.y).mul(&Exp::diff(q1.x, q0.x)));
    d.sign()
}

/// The index of the lowest vertex (least y, then least x).
fn bottom(p: &[Vect2]) -> usize {
    let mut k = 0;
    for (i, q) in p.iter().enumerate() {
        if q.y < p[k].y || (q.y == p[k].y && q.x < p[k].x) {
            k = i;
        }
    }
    k
}

/// The Minkowski sum `a + b` of two convex counterclockwise polygons (each at least one
/// point): the edges merged by angle, from the two lowest vertices, the angle comparison
/// decided exactly, then the hull of the vertex sums met on the way (exact). Every vertex
/// of the true sum is a sum `a_i + b_j` met by the merge, so `out` is the sum up to the
/// rounding of each vertex sum (see [`grow_by_rounding`]). Where the exact comparison is out
/// of range, both advances are taken (more sums, a larger hull).
pub(crate) fn minkowski<const A: usize, const B: usize, const N: usize>(
    a: &Convex<A>,
    b: &Convex<B>,
    out: &mut Convex<N>,
) {
    let (pa, pb) = (a.as_slice(), b.as_slice());
    let (na, nb) = (pa.len(), pb.len());
    let (ia, ib) = (bottom(pa), bottom(pb));
    let at = |p: &[Vect2], i: usize| p[i % p.len()];
    let mut pts = [Vect2::ZERO; N];
    let mut k = 0;
    let (mut i, mut j) = (0, 0);
    while (i < na || j < nb) && k < N {
        pts[k] = at(pa, ia + i) + at(pb, ib + j);
        k += 1;
        let turn = if i == na {
            Some(-1)
        } else if j == nb {
            Some(1)
        } else {
            edge_turn(
                at(pa, ia + i),
                at(pa, ia + i + 1),
                at(pb, ib + j),
                at(pb, ib + j + 1),
            )
        };
        match turn {
            Some(1) => i += 1,  // a's edge comes first
            Some(-1) => j += 1, // b's edge comes first
            Some(_) => {
                i += 1;
                j += 1;
            }
            None => {
                if k < N {
                    pts[k] = at(pa, ia + i + 1) + at(pb, ib + j);
                    k += 1;
                }
                i += 1;
                j += 1;
            }
        }
    }
    hull(&mut pts[..k], out);
}

/// The axis-aligned bounding rectangle of `pts`, with every side at least `min_side` long
/// (grown about its centre), counterclockwise: always well formed for `min_side >= 4·BUFF`.
pub(crate) fn bounding_rectangle<const N: usize>(
    pts: &[Vect2],
    min_side: f64,
    out: &mut Convex<N>,
) {
    let (mut lo, mut hi) = (pts[0], pts[0]);
    for p in pts {
        lo = Vect2::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Vect2::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    // Short sides grow by their whole shortfall at each end (at least the shortfall in all).
    let widen = |lo: f64, hi: f64| {
        let d = (min_side - (hi - lo)).max(0.0);
        (lo - d, hi + d)
    };
    let (x0, x1) = widen(lo.x, hi.x);
    let (y0, y1) = widen(lo.y, hi.y);
    out.n = 0;
    for p in [(x0, y0), (x1, y0), (x1, y1), (x0, y1)] {
        out.push(Vect2::new(p.0, p.1));
    }
}

/// Replaces `poly` by a polygon containing it that [`check_well_formed`] accepts with `buff`:
/// itself when it passes, else its bounding rectangle with sides at least `4·buff` (the
/// documented enlargement). Returns whether it was replaced.
pub(crate) fn make_well_formed<const N: usize>(poly: &mut Convex<N>, buff: f64) -> bool {
    if poly.n >= 3 && check_well_formed(poly.as_slice(), buff, DEFAULT_KAPPA).is_ok() {
        return false;
    }
    let pts = *poly;
    bounding_rectangle(&pts.v[..pts.n.max(1)], 4.0 * buff, poly);
    true
}

/// The half-width of the square added to a polygon to cover the rounding of the vertex sums
/// and moves that produced it, for coordinates of magnitude up to `m`: 8 ulps of `m`.
pub(crate) fn grow_by_rounding(m: f64) -> f64 {
    8.0 * f64::EPSILON * m + f64::MIN_POSITIVE
}

#[cfg(test)]
mod tests {
    use super::*;

    fn conv<const N: usize>(pts: &[(f64, f64)]) -> Convex<N> {
        let mut c = Convex::<N>::empty();
        for &(x, y) in pts {
            c.push(Vect2::new(x, y));
        }
        c
    }

    #[test]
    fn hull_of_a_square_with_interior_and_collinear_points() {
        let mut pts = [
            (0.0, 0.0),
            (1.0, 0.0),
            (2.0, 0.0),
            (2.0, 2.0),
            (1.0, 1.0),
            (0.0, 2.0),
        ]
        .map(|(x, y)| Vect2::new(x, y));
        let mut h = Convex::<8>::empty();
        hull(&mut pts, &mut h);
        assert_eq!(
            h.as_slice(),
            &[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)].map(|(x, y)| Vect2::new(x, y))
        );
    }

    #[test]
    fn minkowski_of_two_squares_is_the_big_square() {
        let a = conv::<4>(&[(0.0, 0.0), (2.0, 0.0), (2.0, 2.0), (0.0, 2.0)]);
        let b = conv::<4>(&[(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)]);
        let mut s = Convex::<16>::empty();
        minkowski(&a, &b, &mut s);
        assert_eq!(
            s.as_slice(),
            &[(-1.0, -1.0), (3.0, -1.0), (3.0, 3.0), (-1.0, 3.0)].map(|(x, y)| Vect2::new(x, y))
        );
    }

    #[test]
    fn a_sliver_is_replaced_by_its_bounding_rectangle() {
        let mut p = conv::<8>(&[(0.0, 0.0), (100.0, 0.0), (100.0, 0.001)]);
        assert!(make_well_formed(&mut p, 0.1));
        assert_eq!(p.n, 4);
        assert!(p.v[0].y <= 0.0 && p.v[2].y >= 0.001 && p.v[2].y - p.v[0].y >= 0.4);
    }
}
