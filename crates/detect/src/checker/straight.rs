//! Straight legs: every cell grown by the reflected vehicle (and, for a warping cell, per
//! sub-window), then the NASA detectors' conflict intervals of the reference point.

use super::*;

impl Checker<'_> {
    /// The broad phase's margin on straight legs: what the narrow phase may add to a cell (its
    /// over-approximation), so that skipping changes almost no report (past
    /// [`MAX_SUB_WINDOWS`] the narrow phase adds more).
    fn broad_margin(&self) -> f64 {
        4.0 * self.buff + self.warp_growth
    }

    /// The vehicle reflected (`−V`) and grown by the rounding square for magnitude `mag`.
    pub(super) fn reflected_vehicle(&self, mag: f64) -> Convex<{ MAX_VEHICLE_VERTICES + 4 }> {
        let mut mv = mag;
        for p in self.vehicle.polygon {
            mv = mv.max(p.x.abs()).max(p.y.abs());
        }
        let e = grow_by_rounding(mv);
        let mut pts = [Vect2::ZERO; MAX_VEHICLE_VERTICES];
        let n = self.vehicle.polygon.len();
        for (q, p) in pts.iter_mut().zip(self.vehicle.polygon) {
            *q = -*p;
        }
        let mut v = Convex::<MAX_VEHICLE_VERTICES>::empty();
        if n == 0 {
            v.v[0] = Vect2::ZERO;
            v.n = 1;
        } else {
            hull(&mut pts[..n], &mut v);
        }
        let mut sq = Convex::<4>::empty();
        for (x, y) in [(-e, -e), (e, -e), (e, e), (-e, e)] {
            sq.v[sq.n] = Vect2::new(x, y);
            sq.n += 1;
        }
        let mut out = Convex::empty();
        minkowski(&v, &sq, &mut out);
        out
    }

    /// The straight leg `k` against every cell and obstacle.
    pub(super) fn check_straight(
        &self,
        k: usize,
        s: &StraightLeg,
        sink: &mut impl FnMut(Conflict<'_>),
    ) -> Result<(), CheckError> {
        let dt = s.t1 - s.t0;
        let v = Vect2::new((s.to.x - s.from.x) / dt, (s.to.y - s.from.y) / dt);
        let vz = (s.to.z - s.from.z) / dt;
        let start = Vect2::new(s.from.x, s.from.y);
        let leg = broad::leg_box(s, &self.vehicle, self.broad_margin());
        let far = |b: broad::Aabb| self.broad_phase && leg.apart(&b);
        for (i, c) in self.cells.iter().enumerate() {
            if far(broad::cell_box(c, s.t0, s.t1)) {
                continue;
            }
            let list = self.straight_cell(k, s, start, v, vz, c, Where::Cell(i))?;
            if !list.is_empty() {
                sink(Conflict {
                    leg: k,
                    target: Target::Cell(i),
                    intervals: list.as_slice(),
                    coarsened: list.coarsened(),
                });
            }
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            if far(broad::obstacle_box(o)) {
                continue;
            }
            let one;
            let (vertices, z): (&[Vect2], [f64; 2]) = match o {
                Obstacle::Point { at, z } => {
                    one = [Vect2::new(at.x, at.y)];
                    (&one, *z)
                }
                Obstacle::Polygon { vertices, z } => (vertices, *z),
            };
            let still = [Vect2::ZERO; MAX_CELL_VERTICES];
            let cell = Cell {
                vertices,
                velocities: &still[..vertices.len()],
                floor: z[0],
                ceiling: z[1],
                vertical_speed: 0.0,
                time: s.t0,
            };
            let list = self.straight_cell(k, s, start, v, vz, &cell, Where::Obstacle(i))?;
            if !list.is_empty() {
                sink(Conflict {
                    leg: k,
                    target: Target::Obstacle(i),
                    intervals: list.as_slice(),
                    coarsened: list.coarsened(),
                });
            }
        }
        Ok(())
    }

    /// The conflict intervals (absolute time) of straight leg `k` with one cell, grown by
    /// the vehicle; see the module docs.
    #[allow(clippy::too_many_arguments)]
    pub(super) fn straight_cell(
        &self,
        k: usize,
        s: &StraightLeg,
        start: Vect2,
        v: Vect2,
        vz: f64,
        c: &Cell<'_>,
        at: Where,
    ) -> Result<IntervalList<MAX_INTERVALS>, CheckError> {
        let n = c.vertices.len();
        let dt = s.t1 - s.t0;
        // The mean velocity and the largest deviation from it.
        let mut mean = Vect2::ZERO;
        for w in c.velocities {
            mean = mean + *w;
        }
        let mean = Vect2::new(mean.x / n as f64, mean.y / n as f64);
        let same = c.velocities.iter().all(|w| *w == c.velocities[0]);
        let mean = if same { c.velocities[0] } else { mean };
        let dev = c
            .velocities
            .iter()
            .map(|w| (*w - mean).norm())
            .fold(0.0, f64::max);
        let subs = if same || dev == 0.0 {
            1
        } else {
            let want = dev * dt / self.warp_growth;
            if want >= MAX_SUB_WINDOWS as f64 {
                MAX_SUB_WINDOWS
            } else {
                (libm::ceil(want) as usize).max(1)
            }
        };
        let mut out = IntervalList::<MAX_INTERVALS>::new();
        let err = |error| CheckError::Detect {
            at,
            leg: Some(k),
            error,
        };
        for j in 0..subs {
            let a = s.t0 + dt * (j as f64) / (subs as f64);
            let b = if j + 1 == subs {
                s.t1
            } else {
                s.t0 + dt * ((j + 1) as f64) / (subs as f64)
            };
            let h = b - a;
            // The broad phase per sub-window: the leg's part and the cell's sweep over [a, b].
            if self.broad_phase && subs > 1 {
                let leg = broad::sub_leg_box(s, a, b, &self.vehicle, self.broad_margin());
                if leg.apart(&broad::cell_box(c, a, b)) {
                    continue;
                }
            }
            // The cell's vertices at `a`, and their drift relative to the mean over [a, b].
            let mut pts = [Vect2::ZERO; MAX_POINTS];
            let mut m = 0;
            let mut mag = start.x.abs().max(start.y.abs());
            for (p, w) in c.vertices.iter().zip(c.velocities) {
                let pa = p.linear(*w, a - c.time);
                pts[m] = pa;
                m += 1;
                if !same {
                    pts[m] = pa.linear(*w - mean, h);
                    m += 1;
                }
            }
            for p in &pts[..m] {
                mag = mag.max(p.x.abs()).max(p.y.abs());
            }
            let mut ch = Convex::<MAX_POINTS>::empty();
            hull(&mut pts[..m], &mut ch);
            let veh = self.reflected_vehicle(mag + (mean.x.abs() + mean.y.abs()) * h);
            let mut grown = Convex::<MAX_GROWN>::empty();
            minkowski(&ch, &veh, &mut grown);
            make_well_formed(&mut grown, self.buff);
            let g = grown.as_slice();
            let vels = [mean; MAX_GROWN];
            let vels = &vels[..g.len()];
            // The slab at `a`, grown by the vehicle's vertical reach, and widened by the
            // rounding of the move.
            let da = a - c.time;
            let ez = 4.0
                * f64::EPSILON
                * (c.floor.abs().max(c.ceiling.abs()) + (c.vertical_speed * da).abs());
            let floor = c.floor + c.vertical_speed * da - self.vehicle.above - ez;
            let ceiling = c.ceiling + c.vertical_speed * da + self.vehicle.below + ez;
            let poly = Polygon3d::new(
                g,
                vels,
                floor,
                ceiling,
                c.vertical_speed,
                self.buff,
                self.f,
                h,
            )
            .map_err(err)?;
            let sa = start.linear(v, a - s.t0);
            let sz = s.from.z + vz * (a - s.t0);
            let list: IntervalList<MAX_INTERVALS> =
                poly.conflict_intervals(h, sa, v, sz, vz).map_err(err)?;
            for iv in list.as_slice() {
                // Back to absolute time, widened outward by the rounding of the sum.
                let lo = a + iv.lo;
                let hi = a + iv.hi;
                let e = 4.0 * f64::EPSILON * lo.abs().max(hi.abs());
                out.push(Interval::new((lo - e).max(s.t0), (hi + e).min(s.t1)));
            }
            if list.coarsened() {
                out.push(Interval::new(out.as_slice().last().map_or(a, |l| l.hi), b));
            }
        }
        Ok(out)
    }
}
