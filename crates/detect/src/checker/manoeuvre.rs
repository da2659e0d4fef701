//! Manoeuvres: obstacles and swept cells moved into the manoeuvre's frame and evaluated by its
//! generated region.

use super::*;

impl Checker<'_> {
    /// Manoeuvre `k` against every cell and obstacle.
    pub(super) fn check_manoeuvre(
        &self,
        k: usize,
        m: &Manoeuvre<'_>,
        scratch: &mut Scratch<'_>,
        sink: &mut impl FnMut(Conflict<'_>),
    ) -> Result<(), CheckError> {
        let window = [Interval::new(m.t0, m.t1)];
        let mut report = |target| {
            sink(Conflict {
                leg: k,
                target,
                intervals: &window,
                coarsened: false,
            })
        };
        let verdict = |r: Result<bool, ProgramError>| match r {
            Ok(u) => Ok(u),
            Err(ProgramError::NoBranch) => Ok(true),
            Err(error) => Err(CheckError::Region { leg: k, error }),
        };
        let np = m.params.len();
        let mut params = [0.0; MAX_PARAMS];
        params[..np].copy_from_slice(m.params);
        // An obstacle box through the area region: its centre and half-sizes (> 0).
        let mut boxed =
            |b: frame::FrameBox, scratch: &mut Scratch<'_>| -> Result<bool, CheckError> {
                let Some(area) = m.area else {
                    return Ok(true); // unreachable: `new` requires it
                };
                let (cx, cy) = (0.5 * b.lo.x + 0.5 * b.hi.x, 0.5 * b.lo.y + 0.5 * b.hi.y);
                // Half-sizes from the centre to the far side, rounded up by an ulp of the
                // coordinates (the centre itself is rounded).
                let e = 2.0
                    * f64::EPSILON
                    * (cx.abs().max(cy.abs()) + (b.hi.x - b.lo.x) + (b.hi.y - b.lo.y));
                params[np] = (b.hi.x - cx).max(cx - b.lo.x) + e + f64::MIN_POSITIVE;
                params[np + 1] = (b.hi.y - cy).max(cy - b.lo.y) + e + f64::MIN_POSITIVE;
                verdict(area.is_unsafe(&params[..np + 2], cx, cy, scratch))
            };
        // The broad phase: the world box of the swept vehicle, when the region bounds it.
        let near = match (self.broad_phase, m.region.unsafe_box()) {
            (true, Some(r)) => Some(broad::manoeuvre_box(&m.place, &r)),
            _ => None,
        };
        let far = |b: broad::Aabb| near.is_some_and(|n| n.apart(&b));
        for (i, c) in self.cells.iter().enumerate() {
            if far(broad::cell_box(c, m.t0, m.t1)) {
                continue;
            }
            let (d0, d1) = (m.t0 - c.time, m.t1 - c.time);
            let ends = c.vertices.iter().zip(c.velocities).flat_map(|(p, w)| {
                [p.linear(*w, d0), p.linear(*w, d1)].map(|q| Point2::new(q.x, q.y))
            });
            let ez = 4.0
                * f64::EPSILON
                * (c.floor.abs().max(c.ceiling.abs())
                    + (c.vertical_speed * d0)
                        .abs()
                        .max((c.vertical_speed * d1).abs()));
            let lo = (c.floor + c.vertical_speed * d0).min(c.floor + c.vertical_speed * d1) - ez;
            let hi =
                (c.ceiling + c.vertical_speed * d0).max(c.ceiling + c.vertical_speed * d1) + ez;
            if let Some(b) = m.place.frame_box(ends, [lo, hi]) {
                if boxed(b, scratch)? {
                    report(Target::Cell(i));
                }
            }
        }
        for (i, o) in self.obstacles.iter().enumerate() {
            if far(broad::obstacle_box(o)) {
                continue;
            }
            let hit = match o {
                Obstacle::Point { at, z } => match (m.place.plane, m.area) {
                    (Plane::Horizontal { .. }, None) => {
                        let band = m.place.across_band();
                        if z[1] < band[0] || z[0] > band[1] {
                            false
                        } else {
                            let q = m.place.iso.inverse_transform_point(at);
                            verdict(m.region.is_unsafe(m.params, q.x, q.y, scratch))?
                        }
                    }
                    _ => match m.place.frame_box(core::iter::once(*at), *z) {
                        Some(b) => boxed(b, scratch)?,
                        None => false,
                    },
                },
                Obstacle::Polygon { vertices, z } => {
                    let pts = vertices.iter().map(|p| Point2::new(p.x, p.y));
                    match m.place.frame_box(pts, *z) {
                        Some(b) => boxed(b, scratch)?,
                        None => false,
                    }
                }
            };
            if hit {
                report(Target::Obstacle(i));
            }
        }
        Ok(())
    }
}
