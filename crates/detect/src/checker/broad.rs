//! The broad phase: conservative world-frame boxes of legs, placed manoeuvres, cells and
//! obstacles over a time window. Two things whose boxes are apart cannot meet, so the pair
//! skips the narrow phase (the detectors, or the region's evaluation).
//!
//! Every box holds, over the reals, every point the thing occupies during the window, and
//! is then widened by the rounding of its own computation (4 ulps of the largest magnitude
//! involved, each bound being at most two correctly rounded operations from exact values).

use super::{Cell, Obstacle, Placement, Plane, Rect, StraightLeg, Vehicle};
use nalgebra::Point2;

/// An axis-aligned world box `lo..=hi` in `(x, y, z)`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Aabb {
    pub(crate) lo: [f64; 3],
    pub(crate) hi: [f64; 3],
}

impl Aabb {
    const EMPTY: Aabb = Aabb {
        lo: [f64::INFINITY; 3],
        hi: [f64::NEG_INFINITY; 3],
    };

    fn add_xy(&mut self, x: f64, y: f64) {
        self.lo[0] = self.lo[0].min(x);
        self.hi[0] = self.hi[0].max(x);
        self.lo[1] = self.lo[1].min(y);
        self.hi[1] = self.hi[1].max(y);
    }

    /// The box widened by `d` on every side, and by the rounding of its bounds.
    fn widened(mut self, d: f64) -> Aabb {
        let mut mag = 0.0_f64;
        for k in 0..3 {
            mag = mag.max(self.lo[k].abs()).max(self.hi[k].abs());
        }
        let e = d + 4.0 * f64::EPSILON * mag + f64::MIN_POSITIVE;
        for k in 0..3 {
            self.lo[k] -= e;
            self.hi[k] += e;
        }
        self
    }

    /// Whether the boxes are disjoint (a NaN bound counts as overlapping).
    pub(crate) fn apart(&self, o: &Aabb) -> bool {
        (0..3).any(|k| self.hi[k] < o.lo[k] || o.hi[k] < self.lo[k])
    }
}

/// The box of straight leg `s` with the vehicle's extent around its reference point, widened
/// by `margin`. The reference point stays on the segment `from -> to`, a convex combination
/// of the ends, so in their box.
pub(crate) fn leg_box(s: &StraightLeg, vehicle: &Vehicle<'_>, margin: f64) -> Aabb {
    segment_box(s.from.into(), s.to.into(), vehicle, margin)
}

/// The box of the part of straight leg `s` flown during `[a, b]` (within its window), as
/// [`leg_box`]. The ends `from + r (to − from)` round by at most 3 ulps of the coordinates'
/// magnitude, which the widening covers with room to spare.
pub(crate) fn sub_leg_box(
    s: &StraightLeg,
    a: f64,
    b: f64,
    vehicle: &Vehicle<'_>,
    margin: f64,
) -> Aabb {
    let dt = s.t1 - s.t0;
    let (r0, r1) = ((a - s.t0) / dt, (b - s.t0) / dt);
    let mut mag = 0.0_f64;
    let (mut p, mut q) = ([0.0; 3], [0.0; 3]);
    for k in 0..3 {
        let d = s.to[k] - s.from[k];
        p[k] = s.from[k] + r0 * d;
        q[k] = s.from[k] + r1 * d;
        mag = mag.max(s.from[k].abs()).max(s.to[k].abs());
    }
    segment_box(p, q, vehicle, margin + 8.0 * f64::EPSILON * mag)
}

fn segment_box(from: [f64; 3], to: [f64; 3], vehicle: &Vehicle<'_>, margin: f64) -> Aabb {
    let (mut vlo, mut vhi) = ([0.0_f64; 2], [0.0_f64; 2]);
    for p in vehicle.polygon {
        vlo = [vlo[0].min(p.x), vlo[1].min(p.y)];
        vhi = [vhi[0].max(p.x), vhi[1].max(p.y)];
    }
    let mut b = Aabb::EMPTY;
    for k in 0..3 {
        let (lo, hi) = (from[k].min(to[k]), from[k].max(to[k]));
        let (dlo, dhi) = match k {
            2 => (-vehicle.below, vehicle.above),
            _ => (vlo[k], vhi[k]),
        };
        b.lo[k] = lo + dlo;
        b.hi[k] = hi + dhi;
    }
    b.widened(margin)
}

/// The box of cell `c` over `[t0, t1]`: every vertex moves linearly, so at each time of the
/// window the cell is in the convex hull of its vertices at `t0` and at `t1`; floor and
/// ceiling move linearly too.
pub(crate) fn cell_box(c: &Cell<'_>, t0: f64, t1: f64) -> Aabb {
    let (d0, d1) = (t0 - c.time, t1 - c.time);
    let mut b = Aabb::EMPTY;
    let mut drift = 0.0_f64;
    for (p, w) in c.vertices.iter().zip(c.velocities) {
        for d in [d0, d1] {
            let q = p.linear(*w, d);
            b.add_xy(q.x, q.y);
            drift = drift.max((w.x * d).abs()).max((w.y * d).abs());
        }
    }
    let (z0, z1) = (c.vertical_speed * d0, c.vertical_speed * d1);
    b.lo[2] = (c.floor + z0).min(c.floor + z1);
    b.hi[2] = (c.ceiling + z0).max(c.ceiling + z1);
    drift = drift.max(z0.abs()).max(z1.abs());
    // The products `w·d` round too: an ulp of the largest of them.
    b.widened(4.0 * f64::EPSILON * drift)
}

/// The box of a static obstacle: exact (minima and maxima of the data round nothing).
pub(crate) fn obstacle_box(o: &Obstacle<'_>) -> Aabb {
    let mut b = Aabb::EMPTY;
    let z = match o {
        Obstacle::Point { at, z } => {
            b.add_xy(at.x, at.y);
            z
        }
        Obstacle::Polygon { vertices, z } => {
            for p in *vertices {
                b.add_xy(p.x, p.y);
            }
            z
        }
    };
    b.lo[2] = z[0];
    b.hi[2] = z[1];
    b
}

/// The world box of the unsafe set of a placed manoeuvre whose frame box is `r`: the
/// rectangle's corners placed by the isometry (horizontal), or the frame's `x` range along
/// the heading with the half-width across it and its `y` range above `z0` (vertical). The
/// rotation and translation round each coordinate by at most 4 ulps of the magnitudes.
pub(crate) fn manoeuvre_box(place: &Placement, r: &Rect) -> Aabb {
    let (corners, z) = match place.plane {
        Plane::Horizontal { z } => ([r.lo.x, r.hi.x, r.lo.y, r.hi.y], z),
        Plane::Vertical { z0, half_width } => (
            [r.lo.x, r.hi.x, -half_width, half_width],
            [z0 + r.lo.y, z0 + r.hi.y],
        ),
    };
    let mut b = Aabb::EMPTY;
    let mut mag = place.iso.translation.vector.abs().max();
    for x in [corners[0], corners[1]] {
        for y in [corners[2], corners[3]] {
            mag = mag.max(x.abs()).max(y.abs());
            let q = place.iso.transform_point(&Point2::new(x, y));
            b.add_xy(q.x, q.y);
        }
    }
    b.lo[2] = z[0];
    b.hi[2] = z[1];
    b.widened(8.0 * f64::EPSILON * mag)
}

/// The box of a point (a vehicle offset or an obstacle) for tests.
#[cfg(test)]
pub(crate) fn point_box(p: crate::Vect2, z: [f64; 2]) -> Aabb {
    let mut b = Aabb::EMPTY;
    b.add_xy(p.x, p.y);
    b.lo[2] = z[0];
    b.hi[2] = z[1];
    b
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::Vect2;
    use nalgebra::Point3;

    #[test]
    fn a_cell_stays_in_its_swept_box() {
        let v = [
            Vect2::new(0.0, 0.0),
            Vect2::new(10.0, 0.0),
            Vect2::new(0.0, 10.0),
        ];
        let w = [
            Vect2::new(1.0, 0.0),
            Vect2::new(2.0, -1.0),
            Vect2::new(-1.0, 3.0),
        ];
        let c = Cell {
            vertices: &v,
            velocities: &w,
            floor: 0.0,
            ceiling: 5.0,
            vertical_speed: 1.0,
            time: 0.0,
        };
        let b = cell_box(&c, 2.0, 6.0);
        for k in 0..=40 {
            let t = 2.0 + 4.0 * k as f64 / 40.0;
            for (p, q) in v.iter().zip(&w) {
                let at = p.linear(*q, t);
                assert!(!b.apart(&point_box(at, [t, 5.0 + t])), "{at:?} at {t}");
            }
        }
        assert!(b.apart(&point_box(Vect2::new(-1.0, 0.0), [0.0, 1.0])));
        assert!(b.apart(&point_box(Vect2::new(1.0, 1.0), [12.0, 13.0])));
    }

    #[test]
    fn a_leg_box_holds_the_vehicle() {
        let s = StraightLeg {
            t0: 0.0,
            t1: 1.0,
            from: Point3::new(0.0, 0.0, 100.0),
            to: Point3::new(100.0, -50.0, 200.0),
        };
        let poly = [
            Vect2::new(-2.0, -1.0),
            Vect2::new(3.0, -1.0),
            Vect2::new(0.0, 4.0),
        ];
        let veh = Vehicle {
            polygon: &poly,
            below: 5.0,
            above: 7.0,
        };
        let b = leg_box(&s, &veh, 0.0);
        assert!(b.lo[0] <= -2.0 && b.hi[0] >= 103.0 && b.lo[1] <= -51.0 && b.hi[1] >= 4.0);
        assert!(b.lo[2] <= 95.0 && b.hi[2] >= 207.0 && b.hi[2] < 207.001);
    }

    #[test]
    fn a_placed_rectangle_is_boxed_after_the_turn() {
        let r = Rect {
            lo: Point2::new(0.0, -1.0),
            hi: Point2::new(10.0, 1.0),
        };
        let h = Placement::new(
            Point2::new(5.0, 5.0),
            core::f64::consts::FRAC_PI_2,
            Plane::Horizontal { z: [0.0, 3.0] },
        );
        let b = manoeuvre_box(&h, &r);
        // Heading +y: frame x runs along world y from (5, 5) to (5, 15), frame y to world -x.
        assert!(b.lo[0] <= 4.0 && b.hi[0] >= 6.0 && b.lo[1] <= 5.0 && b.hi[1] >= 15.0);
        assert!(b.hi[1] < 15.0001 && b.hi[0] < 6.0001);
        let v = Placement::new(
            Point2::new(0.0, 0.0),
            0.0,
            Plane::Vertical {
                z0: 100.0,
                half_width: 2.0,
            },
        );
        let b = manoeuvre_box(&v, &r);
        assert!(b.lo[1] <= -2.0 && b.hi[1] >= 2.0 && b.lo[2] <= 99.0 && b.hi[2] >= 101.0);
    }
}
