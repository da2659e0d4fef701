//! Bounds on the rounding of computed positions: how far `fl(p + t·v)` may be from the exact
//! `p + t·v`. A verdict taken on rounded positions holds for the exact ones when its buffer is
//! at least that far (a test that finds the rounded point farther than the buffer from every
//! rounded edge proves that no exact edge reaches the exact point).

use crate::exact::U;
use crate::polygon::Frame;
use crate::Vect2;

/// `2^-1000`: an absolute allowance for underflow in a position bound (far above `2^-1074`).
const TINY: f64 = 9.332636185032189e-302;

/// The largest coordinate, in magnitude, of the points of `it`.
#[inline]
fn max_coord(it: impl Iterator<Item = Vect2>) -> f64 {
    it.fold(0.0, |m: f64, p| m.max(p.x.abs()).max(p.y.abs()))
}

/// A bound on how far the rounded positions `fl(p + fl(t·v))` of the point and of any vertex
/// at time `t` may be from the exact ones, added together (`m`: the largest coordinate of the
/// point plus that of the vertices, `sv` likewise of the velocities): each coordinate is off
/// by at most `u·(|p| + 2.01·t·|v|)` (two roundings), a vector by `√2` times that; `4u` covers
/// both `√2` and the rounding of this bound itself. Underflow adds at most `TINY` per product.
#[inline]
fn position_error(m: f64, sv: f64, t: f64) -> f64 {
    4.0 * U * (m + 2.01 * t * sv) + 4.0 * TINY
}

/// A bound on how far `fl(s + fl(t·fl(v − vel)))`, the point relative to a polygon moving with
/// `vel`, may be from the exact `s + t·(v − vel)`, for every `t` in `[0, t1]`: with `W = |v| +
/// |vel|` per coordinate, the difference is off by `u·W`, its product with `t` by `u·t·W(1 + u)`
/// more, the sum by `u·(|s| + t·W(1 + u)²)`: in all under `u·(|s| + 3.01·t·W)` per coordinate;
/// `4u` covers `√2` for the vector and the rounding of this bound, as in [`position_error`].
#[inline]
pub(crate) fn relative_path_error(s: Vect2, v: Vect2, vel: Vect2, t1: f64) -> f64 {
    let m = max_coord([s].into_iter());
    let w = max_coord([v].into_iter()) + max_coord([vel].into_iter());
    4.0 * U * (m + 3.01 * t1 * w) + 4.0 * TINY
}

/// The largest coordinates of a moving polygon and a moving point, for the [`position_error`]
/// of their rounded positions at any time.
pub(crate) struct PositionScale {
    m: f64,
    sv: f64,
}

impl PositionScale {
    /// The scale of the polygon `p` (its time-0 vertices and velocities) and the point `s + t·v`.
    pub(crate) fn of(p: &Frame<'_>, s: Vect2, v: Vect2) -> Self {
        let n = p.len();
        PositionScale {
            m: max_coord((0..n).map(|i| p.poly[i])) + max_coord([s].into_iter()),
            sv: max_coord((0..n).map(|i| p.vel(i))) + max_coord([v].into_iter()),
        }
    }

    /// [`position_error`] at time `t`.
    pub(crate) fn error(&self, t: f64) -> f64 {
        position_error(self.m, self.sv, t)
    }
}
