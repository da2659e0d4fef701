//! 3D detection against a polygon with an altitude range (Narkawicz & Hagen, Sec. III):
//! the exact altitude sub-interval, `detect_3D`, and PolyCARP's exit detection for keep-in
//! regions.

use crate::detect2d::{check_moving, diff_2d_core, same_2d_core};
use crate::edge_detect::edge_detect_raw;
use crate::error::{check_buff, check_fraction, check_time, finite, finite_v, DetectError};
use crate::polygon::{Frame, Vels};
use crate::well_formed::{first_defect, DEFAULT_KAPPA};
use crate::{Defect, Interval, Vect2};

/// A bound on the relative rounding error of `(p − sz)/(vz − vsp)`: three correctly rounded
/// operations, with room to spare.
const ROOT_SLACK: f64 = 4.0 * f64::EPSILON;

/// The times where `sz + t·vz` crosses `pmin + t·vsp` and `pmax + t·vsp`, sorted, with their
/// rounding widened outward (`dir = 1`) or inward (`dir = −1`); `None` when `vz = vsp`.
#[inline]
fn slab_roots(sz: f64, vz: f64, pmin: f64, pmax: f64, vsp: f64, dir: f64) -> Option<(f64, f64)> {
    let d = vz - vsp;
    if d == 0.0 {
        return None;
    }
    let r1 = (pmin - sz) / d;
    let r2 = (pmax - sz) / d;
    let (lo, hi) = if r1 <= r2 { (r1, r2) } else { (r2, r1) };
    Some((
        lo - dir * ROOT_SLACK * lo.abs(),
        hi + dir * ROOT_SLACK * hi.abs(),
    ))
}

/// The altitude window without input checks, widened outward for rounding.
pub(crate) fn altitude_window_raw(
    t: f64,
    sz: f64,
    vz: f64,
    pmin: f64,
    pmax: f64,
    vsp: f64,
) -> Interval {
    match slab_roots(sz, vz, pmin, pmax, vsp, 1.0) {
        // Equal vertical speeds: the relative altitude is constant (exact comparisons).
        None if pmin <= sz && sz <= pmax => Interval::new(0.0, t),
        None => Interval::EMPTY,
        Some((lo, hi)) => Interval::new(lo, hi).clip(t),
    }
}

/// Whether `sz + t·vz` stays in `[pmin + t·vsp, pmax + t·vsp]` for every `t ∈ [0, T]`, with
/// rounding resolved towards "it may leave".
pub(crate) fn stays_in_slab(t: f64, sz: f64, vz: f64, pmin: f64, pmax: f64, vsp: f64) -> bool {
    match slab_roots(sz, vz, pmin, pmax, vsp, -1.0) {
        None => pmin <= sz && sz <= pmax,
        Some((lo, hi)) => lo <= 0.0 && t <= hi,
    }
}

/// The exact altitude sub-interval `[a, b]` of `[0, T]` of `detect_3D` step 1 (Sec. III):
/// the times where `pmin + t·vsp ≤ sz + t·vz ≤ pmax + t·vsp`.
///
/// Every case of the vertical speeds: with `vz ≠ vsp` the window runs between the two
/// crossing times `(pmin − sz)/(vz − vsp)` and `(pmax − sz)/(vz − vsp)` (in either order),
/// clipped to `[0, T]`; with equal speeds (`vz = vsp`, compared exactly) it is `[0, T]` or
/// empty, by exact comparisons of `sz` with `pmin` and `pmax`. The slab is closed: touching it
/// for one instant gives a one-point window.
///
/// **Exact** over the reals; in floating point each crossing time is widened outward by its
/// rounding bound (4 ulps), so the window contains the true one (the safe direction): a point
/// that reaches the slab exactly at `T` gets the window `[T, T]`. No buffer is applied
/// vertically. Errors on non-finite input, `T < 0` or `pmin > pmax`.
///
/// ```
/// use corners_detect::{altitude_window, Interval};
/// // Climbing at 10 from 0 into the slab [100, 200]: inside from t = 10 to t = 20.
/// let w = altitude_window(100.0, 0.0, 10.0, 100.0, 200.0, 0.0).unwrap();
/// assert!((w.lo - 10.0).abs() < 1e-12 && (w.hi - 20.0).abs() < 1e-12);
/// // Level flight below the slab: never.
/// assert!(altitude_window(100.0, 0.0, 0.0, 100.0, 200.0, 0.0).unwrap().is_empty());
/// ```
pub fn altitude_window(
    t: f64,
    sz: f64,
    vz: f64,
    pmin: f64,
    pmax: f64,
    vsp: f64,
) -> Result<Interval, DetectError> {
    check_time(t)?;
    check_slab(sz, vz, pmin, pmax, vsp)?;
    Ok(altitude_window_raw(t, sz, vz, pmin, pmax, vsp))
}

/// Checks the vertical arguments.
fn check_slab(sz: f64, vz: f64, pmin: f64, pmax: f64, vsp: f64) -> Result<(), DetectError> {
    finite(sz, "sz")?;
    finite(vz, "vz")?;
    finite(pmin, "pmin")?;
    finite(pmax, "pmax")?;
    finite(vsp, "vsp")?;
    if pmin > pmax {
        return Err(DetectError::InvalidAltitudeRange);
    }
    Ok(())
}

/// A 3D polygon of Sec. III, checked once: a counterclockwise, well-formed 2D polygon with
/// per-vertex velocities, an altitude range `[pmin, pmax]` moving at `vsp`, the tolerances
/// `BUFF` and `F`, and the horizon over which a warping polygon was checked to stay simple.
///
/// Checking is `O(n²)`; the queries are `O(n)`. [`detect_3d`] and the other free functions
/// build one per call; build it once to query it often.
///
/// ```
/// use corners_detect::{Polygon3d, Vect2};
/// let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(Vect2::from);
/// let vels = [Vect2::ZERO; 4];
/// let p = Polygon3d::new(&sq, &vels, 0.0, 100.0, 0.0, 0.01, 1e-3, 60.0).unwrap();
/// let (s, v) = (Vect2::new(-5.0, 1.0), Vect2::new(1.0, 0.0));
/// assert_eq!(p.detect_3d(10.0, s, v, 50.0, 0.0), Ok(true));
/// assert_eq!(p.detect_3d(10.0, s, v, 150.0, 0.0), Ok(false));
/// ```
#[derive(Clone, Copy, Debug)]
pub struct Polygon3d<'a> {
    poly: &'a [Vect2],
    warning: Option<Defect>,
    vels: &'a [Vect2],
    same: Option<Vect2>,
    pmin: f64,
    pmax: f64,
    vsp: f64,
    buff: f64,
    f: f64,
    horizon: f64,
}

impl<'a> Polygon3d<'a> {
    /// Checks the polygon: finite values, at least 3 vertices, one velocity per vertex,
    /// `pmin ≤ pmax`, `BUFF > 0`, `F > 0`, `horizon ≥ 0`, counterclockwise and well formed at
    /// time 0 (Sec. II.J with `κ` = [`DEFAULT_KAPPA`]). Runs on every branch, whatever the
    /// orientation or the velocities.
    ///
    /// A warping polygon that may stop being simple over `[0, horizon]` (a vertex may meet a
    /// non-incident edge, by [`warping_defect`]) is accepted: the queries stay sound (see
    /// [`detect_diff_2d`](crate::detect_diff_2d)), and [`Polygon3d::warning`] reports the
    /// defect. [`Polygon3d::new_strict`] refuses it instead.
    #[allow(clippy::too_many_arguments)]
    pub fn new(
        poly: &'a [Vect2],
        vels: &'a [Vect2],
        pmin: f64,
        pmax: f64,
        vsp: f64,
        buff: f64,
        f: f64,
        horizon: f64,
    ) -> Result<Self, DetectError> {
        check_moving(poly, vels)?;
        finite(pmin, "pmin")?;
        finite(pmax, "pmax")?;
        finite(vsp, "vsp")?;
        if pmin > pmax {
            return Err(DetectError::InvalidAltitudeRange);
        }
        check_buff(buff)?;
        check_fraction(f)?;
        check_time(horizon)?;
        if let Some(d) = first_defect(poly, buff, libm::cos(DEFAULT_KAPPA)) {
            return Err(DetectError::NotWellFormed(d));
        }
        let v0 = vels[0];
        let same = vels.iter().all(|&v| v == v0).then_some(v0);
        let warning = match same {
            Some(_) => None,
            None => sweep_defect(poly, vels, horizon, f),
        };
        Ok(Polygon3d {
            poly,
            warning,
            vels,
            same,
            pmin,
            pmax,
            vsp,
            buff,
            f,
            horizon,
        })
    }

    /// [`Polygon3d::new`] that refuses a warping polygon that may stop being simple over the
    /// horizon: `Err(DetectError::NotWellFormed(Defect::SweepsEdge { .. }))`.
    #[allow(clippy::too_many_arguments)]
    pub fn new_strict(
        poly: &'a [Vect2],
        vels: &'a [Vect2],
        pmin: f64,
        pmax: f64,
        vsp: f64,
        buff: f64,
        f: f64,
        horizon: f64,
    ) -> Result<Self, DetectError> {
        let p = Self::new(poly, vels, pmin, pmax, vsp, buff, f, horizon)?;
        match p.warning {
            Some(d) => Err(DetectError::NotWellFormed(d)),
            None => Ok(p),
        }
    }

    /// The defect found while checking, if any: `Some(Defect::SweepsEdge { .. })` when the
    /// warping polygon may stop being simple over the horizon. The answers stay sound; this
    /// says that "inside" may then have more than one reading (both are covered).
    pub fn warning(&self) -> Option<Defect> {
        self.warning
    }

    /// The vertices at time 0.
    pub fn vertices(&self) -> &'a [Vect2] {
        self.poly
    }

    /// Whether all vertices share one velocity (the statically shaped case of Sec. II.F).
    pub fn is_statically_shaped(&self) -> bool {
        self.same.is_some()
    }

    /// The polygon as read by the 2D cores.
    pub(crate) fn frame(&self) -> Frame<'a> {
        Frame {
            poly: self.poly,
            vels: match self.same {
                Some(v) => Vels::Same(v),
                None => Vels::Each(self.vels),
            },
            t: 0.0,
        }
    }

    /// The tolerances `(BUFF, F)`.
    pub(crate) fn tolerances(&self) -> (f64, f64) {
        (self.buff, self.f)
    }

    /// Checks the arguments of a query and returns the altitude window.
    pub(crate) fn query(
        &self,
        t: f64,
        s: Vect2,
        v: Vect2,
        sz: f64,
        vz: f64,
    ) -> Result<Interval, DetectError> {
        check_time(t)?;
        if t > self.horizon {
            return Err(DetectError::HorizonExceeded);
        }
        finite_v(s, "s")?;
        finite_v(v, "v")?;
        finite(sz, "sz")?;
        finite(vz, "vz")?;
        Ok(altitude_window_raw(
            t, sz, vz, self.pmin, self.pmax, self.vsp,
        ))
    }

    /// `detect_3D` (Sec. III) on this polygon; see [`detect_3d`].
    pub fn detect_3d(
        &self,
        t: f64,
        s: Vect2,
        v: Vect2,
        sz: f64,
        vz: f64,
    ) -> Result<bool, DetectError> {
        let w = self.query(t, s, v, sz, vz)?;
        if w.is_empty() {
            return Ok(false);
        }
        let (a, b) = (w.lo, w.hi);
        Ok(match self.same {
            Some(vel) => same_2d_core(self.poly, s, v, vel, a, b, self.buff, true),
            None => diff_2d_core(&self.frame().at(a), s, v, b, self.f, self.buff, true),
        })
    }

    /// Exit detection (PolyCARP) on this keep-in polygon; see [`detect_exit_3d`].
    pub fn detect_exit_3d(
        &self,
        t: f64,
        s: Vect2,
        v: Vect2,
        sz: f64,
        vz: f64,
    ) -> Result<bool, DetectError> {
        self.query(t, s, v, sz, vz)?;
        if !stays_in_slab(t, sz, vz, self.pmin, self.pmax, self.vsp) {
            return Ok(true);
        }
        Ok(match self.same {
            Some(vel) => same_2d_core(self.poly, s, v, vel, 0.0, t, self.buff, false),
            None => diff_2d_core(&self.frame(), s, v, t, self.f, self.buff, false),
        })
    }
}

/// The first vertex that may meet a non-incident edge over `[0, horizon]`, by `edge_detect`
/// (conservative: a polygon that stops being simple is always reported). No input checks.
pub(crate) fn sweep_defect(poly: &[Vect2], vels: &[Vect2], horizon: f64, f: f64) -> Option<Defect> {
    let n = poly.len();
    for i in 0..n {
        for e in 0..n {
            let j = (e + 1) % n;
            if e == i || j == i {
                continue;
            }
            if edge_detect_raw(
                0.0, horizon, poly[i], vels[i], poly[e], poly[j], vels[e], vels[j], f,
            ) {
                return Some(Defect::SweepsEdge { vertex: i, edge: e });
            }
        }
    }
    None
}

/// Whether the warping polygon `P + t·V` may stop being simple over `[0, T]`: the first vertex
/// that may meet a non-incident edge, as `Some(Defect::SweepsEdge { .. })`, or `None` when
/// it certainly stays simple.
///
/// **Conservative** (by `edge_detect`, sound in floating point): a polygon that stops being
/// simple is always reported; a report may be a false alarm within `F` of an edge. `O(n²)`.
/// This is the warning the detectors attach to their verdict; it never changes the verdict.
/// Errors on non-finite input, `T < 0`, `F <= 0`, fewer than 3 vertices, a clockwise polygon
/// or a velocity count different from the vertex count.
///
/// ```
/// use corners_detect::{warping_defect, Defect, Vect2};
/// let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(Vect2::from);
/// // Vertex 2 moves down through edge 0 within 1 s.
/// let vs = [[0.0, 0.0], [0.0, 0.0], [0.0, -3.0], [0.0, 0.0]].map(Vect2::from);
/// assert_eq!(warping_defect(&sq, &vs, 1.0, 1e-3), Ok(Some(Defect::SweepsEdge { vertex: 1, edge: 2 })));
/// assert_eq!(warping_defect(&sq, &vs, 0.1, 1e-3), Ok(None));
/// ```
pub fn warping_defect(
    poly: &[Vect2],
    vels: &[Vect2],
    t: f64,
    f: f64,
) -> Result<Option<Defect>, DetectError> {
    check_time(t)?;
    check_moving(poly, vels)?;
    check_fraction(f)?;
    Ok(sweep_defect(poly, vels, t, f))
}

/// `detect_3D(T, s, v, sz, vz, P, V, pmin, pmax, vsp, BUFF, F)` (Sec. III): may the point
/// `(s + t·v, sz + t·vz)` be in the 3D polygon — horizontally in `P + t·V`, vertically in
/// `[pmin + t·vsp, pmax + t·vsp]` — for some `t ∈ [0, T]`?
///
/// Step 1 computes the altitude window `[a, b]` ([`altitude_window`]); step 2 runs
/// `detect_same_2D` on `[a, b]` when every vertex has the same velocity (compared exactly),
/// and `detect_diff_2D` over `[a, b]` otherwise: the state at `a` classified on the rounded
/// positions at `a` with a buffer at least their rounding bound, every edge swept by
/// `edge_detect` from the exact data at time 0 over `[a, b]` (never from rounded re-based
/// positions).
///
/// **Conservative** (no missed detection), in floating point too, as the 2D detector it picks;
/// the vertical part is exact up to an outward rounding bound. Before detecting, the polygon is checked as
/// [`Polygon3d::new`] does, with horizon `T`: a polygon that is clockwise or not well formed
/// at time 0 is an error, never a silent answer. A warping polygon that may stop being simple
/// later gets a sound answer all the same (its defect: [`warping_defect`], or
/// [`Polygon3d::warning`]). Errors also on
/// non-finite input, `T < 0`, `BUFF <= 0`, `F <= 0`, `pmin > pmax`, fewer than 3 vertices, or a
/// velocity count different from the vertex count.
///
/// ```
/// use corners_detect::{detect_3d, Vect2};
/// let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(Vect2::from);
/// let vels = [Vect2::ZERO; 4];
/// let (s, v) = (Vect2::new(-5.0, 1.0), Vect2::new(1.0, 0.0));
/// // Level at 50 through a cell from 0 to 100: conflict. Climbing from 150: none.
/// assert_eq!(detect_3d(10.0, s, v, 50.0, 0.0, &sq, &vels, 0.0, 100.0, 0.0, 0.01, 1e-3), Ok(true));
/// assert_eq!(detect_3d(10.0, s, v, 150.0, 1.0, &sq, &vels, 0.0, 100.0, 0.0, 0.01, 1e-3), Ok(false));
/// ```
#[allow(clippy::too_many_arguments)]
pub fn detect_3d(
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
) -> Result<bool, DetectError> {
    check_time(t)?;
    Polygon3d::new(poly, vels, pmin, pmax, vsp, buff, f, t)?.detect_3d(t, s, v, sz, vz)
}

/// Exit detection for a keep-in 3D polygon (PolyCARP's `exitDetection`; the dual of
/// `detect_3D`, Sec. III): may the point `(s + t·v, sz + t·vz)` be outside the 3D polygon for
/// some `t ∈ [0, T]`?
///
/// Vertically, it asks whether the point leaves the slab (rounding resolved towards "leaves");
/// horizontally, whether it is not `definitely_inside` at the start (and, for a statically
/// shaped polygon, at the end), or may meet an edge (`segments_close` within `BUFF`, or
/// `edge_detect` within `F`).
///
/// **Conservative** (no missed exit): if the point is outside the closed 3D polygon at some
/// `t ∈ [0, T]`, the result is `true`. Polygon checks and errors as [`detect_3d`].
///
/// ```
/// use corners_detect::{detect_exit_3d, Vect2};
/// let sq = [[0.0, 0.0], [10.0, 0.0], [10.0, 10.0], [0.0, 10.0]].map(Vect2::from);
/// let vels = [Vect2::ZERO; 4];
/// let (s, v) = (Vect2::new(5.0, 5.0), Vect2::new(1.0, 0.0));
/// assert_eq!(detect_exit_3d(2.0, s, v, 50.0, 0.0, &sq, &vels, 0.0, 100.0, 0.0, 0.01, 1e-3), Ok(false));
/// assert_eq!(detect_exit_3d(8.0, s, v, 50.0, 0.0, &sq, &vels, 0.0, 100.0, 0.0, 0.01, 1e-3), Ok(true));
/// ```
#[allow(clippy::too_many_arguments)]
pub fn detect_exit_3d(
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
) -> Result<bool, DetectError> {
    check_time(t)?;
    Polygon3d::new(poly, vels, pmin, pmax, vsp, buff, f, t)?.detect_exit_3d(t, s, v, sz, vz)
}
