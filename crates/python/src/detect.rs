//! The NASA point-versus-moving-polygon detectors (`corners_detect`), as `corners call` answers
//! them: the same functions, the same argument names, the same error messages (as
//! `ValueError`). Vectors are any sequence of two numbers, polygons sequences of vectors
//! (counterclockwise), NumPy arrays included.

use corners::detect::{self as d, DetectError, IntervalList, Vect2};
use pyo3::exceptions::PyValueError;
use pyo3::prelude::*;

/// The most conflict intervals one call reports, as `corners call` (more are merged, never
/// dropped).
const MAX_INTERVALS: usize = 256;

fn de(e: DetectError) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// A number argument.
fn num(v: &Bound<'_, PyAny>, key: &str) -> PyResult<f64> {
    if v.is_instance_of::<pyo3::types::PyBool>() {
        return Err(PyValueError::new_err(format!(
            "argument `{key}` must be a number"
        )));
    }
    v.extract::<f64>()
        .map_err(|_| PyValueError::new_err(format!("argument `{key}` must be a number")))
}

/// A vector argument `[x, y]`.
fn vect(v: &Bound<'_, PyAny>, key: &str) -> PyResult<Vect2> {
    let err = || PyValueError::new_err(format!("argument `{key}` must be a vector [x, y]"));
    if v.is_instance_of::<pyo3::types::PyString>() {
        return Err(err());
    }
    let items: Vec<Bound<'_, PyAny>> = v
        .try_iter()
        .map_err(|_| err())?
        .collect::<PyResult<_>>()
        .map_err(|_| err())?;
    match items.as_slice() {
        [x, y] => Ok(Vect2::new(
            num(x, key).map_err(|_| err())?,
            num(y, key).map_err(|_| err())?,
        )),
        _ => Err(err()),
    }
}

/// A polygon (or velocity list) argument `[[x, y], ...]`.
fn vects(v: &Bound<'_, PyAny>, key: &str) -> PyResult<Vec<Vect2>> {
    let err = || {
        PyValueError::new_err(format!(
            "argument `{key}` must be an array of vectors [[x, y], ...]"
        ))
    };
    if v.is_instance_of::<pyo3::types::PyString>() {
        return Err(err());
    }
    v.try_iter()
        .map_err(|_| err())?
        .map(|item| vect(&item.map_err(|_| err())?, key).map_err(|_| err()))
        .collect()
}

macro_rules! detector {
    ($(#[$doc:meta])* fn $name:ident($($arg:ident : $kind:ident),*) => |$($v:ident),*| $body:expr) => {
        detector! { $(#[$doc])* fn $name($($arg: $kind),*) -> bool => |$($v),*| $body }
    };
    ($(#[$doc:meta])* fn $name:ident($($arg:ident : $kind:ident),*) -> $ret:ty
        => |$($v:ident),*| $body:expr) => {
        $(#[$doc])*
        #[pyfunction]
        #[allow(clippy::too_many_arguments)]
        fn $name($($arg: &Bound<'_, PyAny>),*) -> PyResult<$ret> {
            $(let $v = $kind($arg, stringify!($arg))?;)*
            $body.map_err(de)
        }
    };
}

detector! {
    /// Is the minimum of `a t^2 + b t + c` over `t` in `[0, 1]` at most `bound`? (NASA paper,
    /// Sec. II.C)
    fn quad_min_le_d(a: num, b: num, c: num, bound: num) => |a, b, c, bound|
        d::quad_min_le_d(a, b, c, bound)
}

detector! {
    /// Is the minimum of the quadratic form `a x^2 + b xy + c y^2 + d x + e y + f` over the
    /// unit box at most `bound`? (NASA paper, Sec. II.C)
    fn quad_min_box_le_d(a: num, b: num, c: num, d: num, e: num, f: num, bound: num)
        => |a, b, c, dd, e, f, bound| d::quad_min_box_le_d(a, b, c, dd, e, f, bound)
}

detector! {
    /// Is the point `s` within `buff` of the edge from `pi` to `pj`? (Sec. II.D)
    fn near_edge(pi: vect, pj: vect, s: vect, buff: num) => |pi, pj, s, buff|
        d::near_edge(pi, pj, s, buff)
}

detector! {
    /// Is `s` definitely outside the counterclockwise polygon `poly` (by more than `buff`)?
    /// (Sec. II.E)
    fn definitely_outside(poly: vects, s: vect, buff: num) => |poly, s, buff|
        d::definitely_outside(&poly, s, buff)
}

detector! {
    /// Is `s` definitely inside the counterclockwise polygon `poly` (by more than `buff`)?
    fn definitely_inside(poly: vects, s: vect, buff: num) => |poly, s, buff|
        d::definitely_inside(&poly, s, buff)
}

detector! {
    /// Do the segments `c`-`d` and `e`-`f` come within `buff` of each other? (Sec. II.F)
    fn segments_close(c: vect, d: vect, e: vect, f: vect, buff: num) => |c, dd, e, f, buff|
        d::segments_close(c, dd, e, f, buff)
}

detector! {
    /// Does the point `s + t v` meet the polygon `poly` moving with the one velocity `vel`
    /// within time `t`? (Sec. II.G)
    fn detect_same_2d(t: num, s: vect, v: vect, poly: vects, vel: vect, buff: num)
        => |t, s, v, poly, vel, buff| d::detect_same_2d(t, s, v, &poly, vel, buff)
}

detector! {
    /// Does the point meet the edge `pi`-`pj` whose ends move with `vi`, `vj` within time
    /// `t`? (Sec. II.H)
    fn edge_detect(t: num, s: vect, v: vect, pi: vect, pj: vect, vi: vect, vj: vect, f: num)
        => |t, s, v, pi, pj, vi, vj, f| d::edge_detect(t, s, v, pi, pj, vi, vj, f)
}

detector! {
    /// Does the point meet the polygon whose vertices move with `vels` (one per vertex)
    /// within time `t`? (Sec. II.I)
    fn detect_diff_2d(t: num, s: vect, v: vect, poly: vects, vels: vects, f: num, buff: num)
        => |t, s, v, poly, vels, f, buff| d::detect_diff_2d(t, s, v, &poly, &vels, f, buff)
}

detector! {
    /// Is `poly` well formed for the detectors (counterclockwise, convex within the angle
    /// `kappa` in radians, edges longer than `buff`)? (Sec. II.J)
    fn well_formed(poly: vects, buff: num, kappa: num) => |poly, buff, kappa|
        d::well_formed(&poly, buff, kappa)
}

detector! {
    /// Does the point (horizontal `s`, `v`; vertical `sz`, `vz`) meet the moving polygon
    /// (`poly`, `vels`) between altitudes `pmin` and `pmax` (moving at `vsp`) within time
    /// `t`? (Sec. II.K)
    fn detect_3d(t: num, s: vect, v: vect, sz: num, vz: num, poly: vects, vels: vects,
                 pmin: num, pmax: num, vsp: num, buff: num, f: num)
        => |t, s, v, sz, vz, poly, vels, pmin, pmax, vsp, buff, f|
        d::detect_3d(t, s, v, sz, vz, &poly, &vels, pmin, pmax, vsp, buff, f)
}

detector! {
    /// Keep-in: does the point leave the moving 3D polygon within time `t`? (arguments as
    /// `detect_3d`)
    fn detect_exit_3d(t: num, s: vect, v: vect, sz: num, vz: num, poly: vects, vels: vects,
                      pmin: num, pmax: num, vsp: num, buff: num, f: num)
        => |t, s, v, sz, vz, poly, vels, pmin, pmax, vsp, buff, f|
        d::detect_exit_3d(t, s, v, sz, vz, &poly, &vels, pmin, pmax, vsp, buff, f)
}

detector! {
    /// The time intervals `[(t_in, t_out), ...]` within `[0, t]` during which the point is
    /// inside the moving 3D polygon (arguments as `detect_3d`); at most 256 intervals, more are
    /// merged. As `corners call` does it (the same checks in the same order, so the same
    /// messages): the arguments, the polygon, then the query.
    fn conflict_intervals(t: num, s: vect, v: vect, sz: num, vz: num, poly: vects, vels: vects,
                          pmin: num, pmax: num, vsp: num, buff: num, f: num) -> Vec<(f64, f64)>
        => |t, s, v, sz, vz, poly, vels, pmin, pmax, vsp, buff, f|
        d::Polygon3d::new(&poly, &vels, pmin, pmax, vsp, buff, f, t)
            .and_then(|p| p.conflict_intervals(t, s, v, sz, vz))
            .map(|l: IntervalList<MAX_INTERVALS>| l.as_slice().iter().map(|i| (i.lo, i.hi)).collect())
}

/// `m.add_function(wrap_pyfunction!(f, m)?)?` for each function `f`, in order.
macro_rules! add_functions {
    ($m:ident: $($f:ident),* $(,)?) => {
        $( $m.add_function(wrap_pyfunction!($f, $m)?)?; )*
    };
}

/// Add the detectors to the extension module (`corners.detect` re-exports them).
pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    add_functions!(m:
        quad_min_le_d, quad_min_box_le_d, near_edge, definitely_outside, definitely_inside,
        segments_close, detect_same_2d, edge_detect, detect_diff_2d, well_formed, detect_3d,
        detect_exit_3d, conflict_intervals,
    );
    Ok(())
}
