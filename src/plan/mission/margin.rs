//! Margins: the vehicle, the manoeuvres' reach and the area regions grown by the geodetic
//! projection's error.

use super::*;

/// The largest distance from the frame's origin of the bounded pieces of a manoeuvre's path
/// (sampled; an unbounded piece matters only near the plan's obstacles and cells, which
/// count themselves), widened by 1 %.
pub(super) fn path_reach(spec: &crate::lang::Spec) -> f64 {
    let value = |b: &Option<crate::lang::spec::Bound>| {
        b.as_ref()
            .and_then(|b| b.value.eval(&[]).ok())
            .filter(|v| v.is_finite())
    };
    let mut r = 0.0_f64;
    for piece in &spec.pieces {
        if let (Some(lo), Some(hi)) = (value(&piece.lo), value(&piece.hi)) {
            for k in 0..=256 {
                let t = lo + (hi - lo) * k as f64 / 256.0;
                if let Ok(v) = piece.f.eval(&[(piece.var.name(), t)]) {
                    if v.is_finite() {
                        r = r.max(t.hypot(v));
                    }
                }
            }
        }
    }
    1.01 * r
}

/// A manoeuvre's area region with `margin` added to the obstacle half-sizes (its last two
/// parameters, rounded up): every obstacle and cell box it evaluates is grown by `margin`.
pub(super) struct GrownArea<'a> {
    pub(super) area: &'a crate::detect::program::Program<'a>,
    pub(super) margin: f64,
}

impl Region for GrownArea<'_> {
    fn n_params(&self) -> usize {
        self.area.n_params()
    }

    fn n_scratch(&self) -> ScratchLen {
        Region::n_scratch(self.area)
    }

    fn is_unsafe(
        &self,
        params: &[f64],
        xo: f64,
        yo: f64,
        scratch: &mut Scratch<'_>,
    ) -> Result<bool, crate::detect::program::ProgramError> {
        let n = params.len();
        if self.margin == 0.0 {
            return self.area.is_unsafe(params, xo, yo, scratch);
        }
        if !(2..=MAX_PARAMS).contains(&n) {
            // Never from the checker (it passes the half-sizes, at most MAX_PARAMS values).
            return Err(crate::detect::program::ProgramError::ParamCount {
                expected: self.area.n_params(),
                found: n,
            });
        }
        let mut p = [0.0; MAX_PARAMS];
        p[..n].copy_from_slice(params);
        for h in &mut p[n - 2..n] {
            let sum = *h + self.margin;
            *h = sum + 2.0 * f64::EPSILON * sum.abs();
        }
        self.area.is_unsafe(&p[..n], xo, yo, scratch)
    }
}

/// A rectangle grown by `margin` on every side (rounded up).
pub(super) fn grow_rect(r: Rect, margin: f64) -> Rect {
    if margin == 0.0 {
        return r;
    }
    let m =
        margin + 4.0 * f64::EPSILON * (margin + r.lo.coords.abs().max() + r.hi.coords.abs().max());
    Rect {
        lo: Point2::new(r.lo.x - m, r.lo.y - m),
        hi: Point2::new(r.hi.x + m, r.hi.y + m),
    }
}

/// A side-view manoeuvre's lateral reach grown by `margin` (rounded up).
pub(super) fn grow_reach(place: Placement, margin: f64) -> Placement {
    match place.plane {
        Plane::Vertical { z0, half_width } if margin > 0.0 => {
            let w = half_width + margin;
            Placement {
                plane: Plane::Vertical {
                    z0,
                    half_width: w + 2.0 * f64::EPSILON * w,
                },
                ..place
            }
        }
        _ => place,
    }
}

/// The vehicle polygon grown by `margin` (none when `margin` is 0): its bounding box (a point
/// vehicle's is the point) widened by `margin`, rounded up, counterclockwise.
pub(super) fn grow_vehicle(poly: &[Vect2], margin: f64) -> Option<Vec<Vect2>> {
    if margin <= 0.0 {
        return None;
    }
    let (mut lo, mut hi) = (Vect2::new(0.0, 0.0), Vect2::new(0.0, 0.0));
    if let Some(first) = poly.first() {
        (lo, hi) = (*first, *first);
    }
    for p in poly {
        lo = Vect2::new(lo.x.min(p.x), lo.y.min(p.y));
        hi = Vect2::new(hi.x.max(p.x), hi.y.max(p.y));
    }
    let up = |v: f64| v + 2.0 * f64::EPSILON * v.abs();
    let (x0, y0) = (-up(margin - lo.x), -up(margin - lo.y));
    let (x1, y1) = (up(hi.x + margin), up(hi.y + margin));
    Some(vec![
        Vect2::new(x0, y0),
        Vect2::new(x1, y0),
        Vect2::new(x1, y1),
        Vect2::new(x0, y1),
    ])
}
