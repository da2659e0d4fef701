//! `corners.Formula`: a generated unsafe region `unsafe(xo, yo)` (Eq. 6), its exports, and
//! its evaluation at points and over NumPy arrays.

use crate::batch::{Batch, BatchError};
use crate::compiled::{compile, CompiledRegion};
use crate::errors::{located, RegionError};
use corners::expr::print;
use corners::lang::Spec;
use corners::load::{FormulaFile, Loaded};
use corners::region::Region;
use numpy::{PyArrayDyn, PyArrayMethods, PyUntypedArray, PyUntypedArrayMethods};
use pyo3::exceptions::{PyTypeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyFloat, PyInt};
use serde::{Deserialize, Serialize};

/// A generated unsafe region: `f.is_unsafe(xo, yo)` evaluates it; `f.text()`, `f.latex()`,
/// `f.mathematica()`, `f.rust()`, `f.sympy()`, `f.json()` export it as `corners region
/// --format ...` does; `f.to_sympy()` gives a SymPy Boolean; `f.plot()` draws it.
#[pyclass(frozen, module = "corners")]
pub struct Formula {
    state: State,
    compiled: CompiledRegion,
}

/// What a formula is made of; its JSON is the pickled form (Dask ships formulas to workers).
#[derive(Clone, Serialize, Deserialize)]
struct State {
    /// The spec's file name (or the JSON formula's).
    name: String,
    /// The instantiated spec and its region, for a formula generated from a spec.
    spec: Option<Spec>,
    /// The spec's source text (not part of `Spec`'s serde form).
    source: String,
    region: Option<Region>,
    /// The formula and its free parameters.
    file: FormulaFile,
}

impl Formula {
    /// Generate the region of an instantiated spec (the GIL released meanwhile).
    pub fn generate(py: Python<'_>, spec: Spec) -> PyResult<Formula> {
        let result = py.detach(|| corners::region::generate(&spec));
        let region = result.map_err(|e| crate::spec::region_error(&spec, &e))?;
        let state = State {
            name: spec.origin.file.clone(),
            source: spec.origin.source.clone(),
            file: FormulaFile {
                params: region.params.clone(),
                formula: region.formula.clone(),
            },
            spec: Some(spec),
            region: Some(region),
        };
        Formula::new(state)
    }

    /// A formula read back from JSON (with the spec it embeds, if any).
    pub fn from_file(
        _py: Python<'_>,
        file: FormulaFile,
        name: &str,
        spec: Option<Spec>,
    ) -> PyResult<Formula> {
        Formula::new(State {
            name: name.to_string(),
            spec,
            source: String::new(),
            region: None,
            file,
        })
    }

    fn new(state: State) -> PyResult<Formula> {
        let compiled = compile(&state.file.formula, &state.file.params)
            .map_err(|e| RegionError::new_err(format!("{}: {e}", state.name)))?;
        compiled
            .program()
            .map_err(|e| RegionError::new_err(format!("{}: {e}", state.name)))?;
        Ok(Formula { state, compiled })
    }

    fn loaded(&self) -> Loaded {
        match (&self.state.spec, &self.state.region) {
            (Some(spec), Some(region)) => Loaded::Spec {
                spec: Box::new(spec.clone()),
                region: Box::new(region.clone()),
            },
            _ => Loaded::Formula(self.state.file.clone()),
        }
    }

    /// Parameter values in declaration order from keyword arguments (all must be given).
    fn param_values(&self, params: Option<&Bound<'_, PyDict>>) -> PyResult<Vec<f64>> {
        let names = &self.state.file.params;
        let mut values = vec![f64::NAN; names.len()];
        let mut seen = vec![false; names.len()];
        if let Some(params) = params {
            for (k, v) in params.iter() {
                let k: String = k.extract()?;
                let Some(i) = names.iter().position(|n| *n == k) else {
                    return Err(PyTypeError::new_err(format!(
                        "is_unsafe() got an unexpected keyword argument `{k}` (the formula's parameters: {})",
                        if names.is_empty() { "none".to_string() } else { names.join(", ") }
                    )));
                };
                let x: f64 = v.extract().map_err(|_| {
                    PyTypeError::new_err(format!("the value of parameter `{k}` must be a number"))
                })?;
                if !x.is_finite() {
                    return Err(PyValueError::new_err(format!(
                        "the value of parameter `{k}` must be finite, not {x}"
                    )));
                }
                values[i] = x;
                seen[i] = true;
            }
        }
        let unset: Vec<&str> = names
            .iter()
            .zip(&seen)
            .filter(|(_, s)| !**s)
            .map(|(n, _)| n.as_str())
            .collect();
        if !unset.is_empty() {
            return Err(PyValueError::new_err(format!(
                "{}: unset parameters: {} (pass them as keyword arguments, e.g. is_unsafe(xo, yo, {}=1.0), or set them in spec.region(...))",
                self.state.name,
                unset.join(", "),
                unset[0]
            )));
        }
        Ok(values)
    }

    /// `is_unsafe(..., conservative=True)`: floats or arrays, point by point with
    /// [`corners::detect::program::Program::eval_conservative`].
    fn eval_conservative(
        &self,
        py: Python<'_>,
        xo: &Bound<'_, PyAny>,
        yo: &Bound<'_, PyAny>,
        params: &[f64],
    ) -> PyResult<Py<PyAny>> {
        use corners::detect::program::Enclosure;
        let program = self
            .compiled
            .program()
            .map_err(|e| RegionError::new_err(e.to_string()))?;
        let scalar = is_scalar(xo) && is_scalar(yo);
        let (xs, ys, shape): (Vec<f64>, Vec<f64>, Vec<usize>) = if scalar {
            let x: f64 = xo
                .extract()
                .map_err(|_| PyTypeError::new_err("xo must be a float"))?;
            let y: f64 = yo
                .extract()
                .map_err(|_| PyTypeError::new_err("yo must be a float"))?;
            (vec![x], vec![y], Vec::new())
        } else {
            let (xa, ya) = (float_array(xo, "xo")?, float_array(yo, "yo")?);
            if xa.shape() != ya.shape() {
                return Err(PyValueError::new_err(format!(
                    "xo and yo must have the same shape, got {:?} and {:?}",
                    xa.shape(),
                    ya.shape()
                )));
            }
            let shape = xa.shape().to_vec();
            let (xr, yr) = (xa.readonly(), ya.readonly());
            let xv = c_order(&xr, xa.is_c_contiguous()).to_vec();
            let yv = c_order(&yr, ya.is_c_contiguous()).to_vec();
            (xv, yv, shape)
        };
        let result = py.detach(|| -> Result<Vec<bool>, String> {
            let mut regs = vec![Enclosure::UNWRITTEN; program.n_regs()];
            let mut reach = vec![false; program.conservative_reach_len()];
            xs.iter()
                .zip(&ys)
                .map(|(&x, &y)| {
                    if !(x.is_finite() && y.is_finite()) {
                        return Err(format!(
                            "expected a point of two finite numbers, got (xo, yo) = ({x}, {y})"
                        ));
                    }
                    program
                        .eval_conservative(params, x, y, &mut regs, &mut reach)
                        .map_err(|e| format!("(xo, yo) = ({x}, {y}): {e}"))
                })
                .collect()
        });
        let out = result.map_err(|e| {
            if e.starts_with("expected") {
                PyValueError::new_err(e)
            } else {
                RegionError::new_err(e)
            }
        })?;
        if scalar {
            return Ok(pyo3::types::PyBool::new(py, out[0])
                .to_owned()
                .into_any()
                .unbind());
        }
        let arr = numpy::PyArray1::from_vec(py, out);
        Ok(arr.reshape(shape)?.into_any().unbind())
    }

    fn eval_arrays(
        &self,
        py: Python<'_>,
        xo: &Bound<'_, PyAny>,
        yo: &Bound<'_, PyAny>,
        params: &[f64],
        threads: Option<usize>,
    ) -> PyResult<Py<PyAny>> {
        let (xa, ya) = (float_array(xo, "xo")?, float_array(yo, "yo")?);
        let shape = xa.shape().to_vec();
        if shape != ya.shape() {
            return Err(PyValueError::new_err(format!(
                "xo and yo must have the same shape, got {:?} and {:?} (numpy.broadcast_arrays makes them so)",
                shape,
                ya.shape()
            )));
        }
        let (xr, yr) = (xa.readonly(), ya.readonly());
        // Contiguous arrays are read in place; others are copied once, in logical order.
        let xv = c_order(&xr, xa.is_c_contiguous());
        let yv = c_order(&yr, ya.is_c_contiguous());
        let program = self
            .compiled
            .program()
            .map_err(|e| RegionError::new_err(e.to_string()))?;
        let (xs, ys) = (&*xv, &*yv);
        let result = py.detach(|| -> Result<Vec<bool>, EvalFailure> {
            if let Some(i) = xs
                .iter()
                .zip(ys)
                .position(|(x, y)| !(x.is_finite() && y.is_finite()))
            {
                return Err(EvalFailure::NonFinite(i, xs[i], ys[i]));
            }
            let mut out = vec![false; xs.len()];
            Batch::new(program)
                .eval(params, xs, ys, &mut out, threads)
                .map_err(EvalFailure::Program)?;
            Ok(out)
        });
        let out = result.map_err(|e| e.to_py(&shape, xs, ys))?;
        let array = numpy::PyArray1::from_vec(py, out);
        Ok(array.reshape(shape)?.into_any().unbind())
    }
}

/// The elements in C (row-major) order: the array's memory when it is C-contiguous, else a
/// copy (a Fortran-ordered or strided array's memory is not in that order).
fn c_order<'a>(
    a: &'a numpy::PyReadonlyArrayDyn<'_, f64>,
    c_contiguous: bool,
) -> std::borrow::Cow<'a, [f64]> {
    match a.as_slice() {
        Ok(s) if c_contiguous => s.into(),
        _ => a.as_array().iter().copied().collect::<Vec<_>>().into(),
    }
}

/// Why an array evaluation failed.
enum EvalFailure {
    NonFinite(usize, f64, f64),
    Program(BatchError),
}

impl EvalFailure {
    fn to_py(&self, shape: &[usize], xs: &[f64], ys: &[f64]) -> PyErr {
        let at = |i: usize| index_of(shape, i);
        match *self {
            EvalFailure::NonFinite(i, x, y) => PyValueError::new_err(format!(
                "point {} is not finite: (xo, yo) = ({x}, {y}); every point must be two finite numbers",
                at(i)
            )),
            EvalFailure::Program(e) => RegionError::new_err(format!(
                "point {} (xo, yo) = ({}, {}): {}",
                at(e.index),
                xs.get(e.index).copied().unwrap_or(f64::NAN),
                ys.get(e.index).copied().unwrap_or(f64::NAN),
                e.error
            )),
        }
    }
}

/// The NumPy index `(i, j, ...)` of flat (C-order) position `i` in an array of `shape`.
fn index_of(shape: &[usize], mut i: usize) -> String {
    let mut idx = vec![0; shape.len()];
    for (k, &n) in shape.iter().enumerate().rev() {
        if n > 0 {
            idx[k] = i % n;
            i /= n;
        }
    }
    match idx.as_slice() {
        [one] => one.to_string(),
        _ => format!("{idx:?}").replace('[', "(").replace(']', ")"),
    }
}

/// `v` as a float64 NumPy array, or a clear error naming the argument.
fn float_array<'py>(v: &Bound<'py, PyAny>, name: &str) -> PyResult<Bound<'py, PyArrayDyn<f64>>> {
    let untyped = v.cast::<PyUntypedArray>().map_err(|_| {
        PyTypeError::new_err(format!(
            "{name} must be a float or a NumPy array of float64, not {} (use numpy.asarray({name}, dtype=float))",
            v.get_type().name().map_or("?".to_string(), |n| n.to_string())
        ))
    })?;
    let dtype = untyped.dtype().str()?.to_string();
    v.cast::<PyArrayDyn<f64>>().cloned().map_err(|_| {
        PyTypeError::new_err(format!(
            "{name} must be a NumPy array of float64, not of {dtype} (use {name}.astype(numpy.float64))"
        ))
    })
}

/// A plain Python number (not an array).
fn is_scalar(v: &Bound<'_, PyAny>) -> bool {
    v.is_instance_of::<PyFloat>() || v.is_instance_of::<PyInt>()
}

#[pymethods]
impl Formula {
    /// Whether the obstacle at `(xo, yo)` is in the unsafe region (touching counts as unsafe).
    ///
    /// `xo`, `yo` are floats (the result is a `bool`) or NumPy float64 arrays of one shape
    /// (the result is a bool array of that shape, computed with the GIL released, in batches,
    /// over `threads` threads, all cores by default). Symbolic parameters are given as keyword
    /// arguments. The verdicts are those of `corners check`, bit for bit. Non-finite points
    /// raise `ValueError`. `conservative=True` evaluates every atom with outward-rounded
    /// intervals (`corners check --conservative`): a `False` is then a proof over the reals that
    /// the point is safe, and rounding can only turn safe into unsafe (about 3x the cost; arrays
    /// are evaluated on one thread, point by point).
    #[pyo3(signature = (xo, yo, *, conservative = false, threads = None, **params))]
    fn is_unsafe(
        &self,
        py: Python<'_>,
        xo: &Bound<'_, PyAny>,
        yo: &Bound<'_, PyAny>,
        conservative: bool,
        threads: Option<usize>,
        params: Option<&Bound<'_, PyDict>>,
    ) -> PyResult<Py<PyAny>> {
        let values = self.param_values(params)?;
        if conservative {
            return self.eval_conservative(py, xo, yo, &values);
        }
        if !(is_scalar(xo) && is_scalar(yo))
            && (xo.cast::<PyUntypedArray>().is_ok() || yo.cast::<PyUntypedArray>().is_ok())
        {
            return self.eval_arrays(py, xo, yo, &values, threads);
        }
        let scalar = |v: &Bound<'_, PyAny>, name: &str| -> PyResult<f64> {
            v.extract::<f64>().map_err(|_| {
                PyTypeError::new_err(format!(
                    "{name} must be a float or a NumPy array of float64, not {}",
                    v.get_type()
                        .name()
                        .map_or("?".to_string(), |n| n.to_string())
                ))
            })
        };
        let (x, y) = (scalar(xo, "xo")?, scalar(yo, "yo")?);
        if !(x.is_finite() && y.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "expected a point of two finite numbers, got (xo, yo) = ({x}, {y})"
            )));
        }
        let program = self
            .compiled
            .program()
            .map_err(|e| RegionError::new_err(e.to_string()))?;
        let mut scratch = vec![0.0; program.n_regs()];
        let v = program
            .eval(&values, x, y, &mut scratch)
            .map_err(|e| RegionError::new_err(format!("(xo, yo) = ({x}, {y}): {e}")))?;
        Ok(pyo3::types::PyBool::new(py, v)
            .to_owned()
            .into_any()
            .unbind())
    }

    /// The parameters still free, in declaration order (the keyword arguments `is_unsafe`
    /// needs, and the leading arguments of the Rust export).
    #[getter]
    fn params(&self) -> Vec<String> {
        self.state.file.params.clone()
    }

    /// The declared assumptions of the free parameters, as SymPy source per parameter
    /// (`{"c": ["StrictGreaterThan(c, 0)"]}`); empty for a formula read from JSON.
    #[getter]
    fn assumptions(&self) -> Vec<(String, Vec<String>)> {
        let Some(spec) = &self.state.spec else {
            return Vec::new();
        };
        spec.params
            .iter()
            .filter(|p| self.state.file.params.contains(&p.name))
            .map(|p| {
                (
                    p.name.clone(),
                    p.assumptions.iter().map(print::sympy::formula).collect(),
                )
            })
            .collect()
    }

    /// Sizes of the region, as `corners region --stats` prints them: `pieces`,
    /// `transition_points`, `clauses`, `atoms`, `cases` (only `atoms` for a JSON formula).
    #[getter]
    fn stats<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        match &self.state.region {
            Some(r) => {
                let s = r.stats;
                d.set_item("pieces", s.pieces)?;
                d.set_item("transition_points", s.transition_points)?;
                d.set_item("clauses", s.clauses)?;
                d.set_item("atoms", s.atoms)?;
                d.set_item("cases", s.cases)?;
            }
            None => d.set_item("atoms", self.state.file.formula.atom_count())?,
        }
        Ok(d)
    }

    /// A window `(xmin, xmax, ymin, ymax)` around the region (the notch and transition points
    /// widened by the polygon; `(-10, 10, -10, 10)` for a JSON formula), as the Mathematica
    /// export's `RegionPlot` uses.
    #[getter]
    fn window(&self) -> (f64, f64, f64, f64) {
        let [a, b, c, d] = corners::load::window(&self.loaded());
        (a, b, c, d)
    }

    /// The file the formula comes from.
    #[getter]
    fn file(&self) -> String {
        self.state.name.clone()
    }

    /// The formula in the spec language's syntax (`corners region --format text`).
    fn text(&self) -> String {
        format!("{}", self.state.file.formula)
    }

    /// LaTeX: a display-math body, or with `standalone=True` a complete document.
    #[pyo3(signature = (standalone = false))]
    fn latex(&self, standalone: bool) -> String {
        if standalone {
            print::latex::standalone(&self.state.file.formula, &self.state.name)
        } else {
            print::latex::formula(&self.state.file.formula)
        }
    }

    /// A Wolfram Language module with a `RegionPlot` line (`--format mathematica`).
    fn mathematica(&self) -> String {
        let window = corners::load::window(&self.loaded());
        print::mathematica::module(&self.state.file.formula, &self.state.file.params, window)
    }

    /// A self-contained Rust module with `pub fn FN_NAME(params..., xo, yo) -> bool`
    /// (`--format rust`).
    #[pyo3(signature = (fn_name = "is_unsafe"))]
    fn rust(&self, fn_name: &str) -> String {
        corners::codegen::rust::module(&self.state.file.formula, &self.state.file.params, fn_name)
    }

    /// SymPy source of the formula (`--format sympy`); `to_sympy()` parses it.
    fn sympy(&self) -> String {
        print::sympy::formula(&self.state.file.formula)
    }

    /// The serde form (`--format json`), which `corners.load` and every CLI subcommand read.
    fn json(&self) -> PyResult<String> {
        // The CLI's writer: the formula, and the spec it came from (read back by plot/verify).
        corners::load::to_json(&self.state.file, self.state.spec.as_ref())
            .map(|s| s + "\n")
            .map_err(PyValueError::new_err)
    }

    /// The compiled register program (`--format program`).
    fn program(&self) -> String {
        self.compiled.to_json() + "\n"
    }

    /// The formula as a SymPy Boolean in the symbols `xo`, `yo` and the parameters.
    ///
    /// Parameters get the SymPy assumptions their declarations imply (`param c > 0` gives
    /// `Symbol("c", positive=True)`); `symbols` (a dict from name to SymPy Symbol) overrides
    /// any of them. Real roots of polynomials of degree >= 3 appear as the undefined function
    /// `corners_root(k, c0, ..., cn)`; `corners.lambdify_modules()` evaluates them.
    #[pyo3(signature = (symbols = None))]
    fn to_sympy(slf: &Bound<'_, Self>, symbols: Option<&Bound<'_, PyAny>>) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        Ok(py
            .import("corners._sympy")?
            .call_method1("to_sympy", (slf, symbols))?
            .unbind())
    }

    /// Draw the region, the trajectory, the transition points and the notches on a
    /// matplotlib axis (a new figure's when `ax` is None), as `corners plot` does; returns
    /// the axis. `window` is `(xmin, xmax, ymin, ymax)`.
    #[pyo3(signature = (ax = None, window = None))]
    fn plot(
        slf: &Bound<'_, Self>,
        ax: Option<&Bound<'_, PyAny>>,
        window: Option<(f64, f64, f64, f64)>,
    ) -> PyResult<Py<PyAny>> {
        let py = slf.py();
        Ok(py
            .import("corners._plot")?
            .call_method1("plot", (slf, ax, window))?
            .unbind())
    }

    /// What `plot` draws, in data coordinates: `window`, `raster` (rows of bools, top row
    /// first), `trajectory` (polylines), `transition_points`, `notches` (outlines).
    #[pyo3(signature = (window = None))]
    fn figure_data<'py>(
        &self,
        py: Python<'py>,
        window: Option<(f64, f64, f64, f64)>,
    ) -> PyResult<Bound<'py, PyDict>> {
        let (Some(spec), Some(region)) = (&self.state.spec, &self.state.region) else {
            return Err(PyValueError::new_err(format!(
                "{}: plot needs a formula generated from a spec (a JSON formula has no trajectory)",
                self.state.name
            )));
        };
        let window = window.map(|(a, b, c, d)| [a, b, c, d]);
        let fig = py
            .detach(|| corners::plot::Figure::new(spec, region, window))
            .map_err(|e| RegionError::new_err(format!("{}: {e}", self.state.name)))?;
        let [x0, x1, y0, y1] = fig.frame.window;
        let p = fig.frame.plot;
        let data = |(px, py): (f64, f64)| {
            (
                x0 + (px - p.left as f64) / p.width as f64 * (x1 - x0),
                y1 - (py - p.top as f64) / p.height as f64 * (y1 - y0),
            )
        };
        let d = PyDict::new(py);
        d.set_item("window", (x0, x1, y0, y1))?;
        let rows: Vec<Vec<bool>> = fig
            .frame
            .raster
            .cells
            .chunks(fig.frame.raster.width.max(1))
            .map(|r| r.to_vec())
            .collect();
        d.set_item("raster", rows)?;
        let lines: Vec<Vec<(f64, f64)>> = fig
            .trajectory
            .iter()
            .map(|l| l.iter().map(|&q| data(q)).collect())
            .collect();
        d.set_item("trajectory", lines)?;
        d.set_item("transition_points", fig.transition_points.clone())?;
        let notches: Vec<Vec<(f64, f64)>> = fig
            .notches
            .iter()
            .map(|n| n.outline.iter().map(|&q| data(q)).collect())
            .collect();
        d.set_item("notches", notches)?;
        d.set_item("title", fig.title.clone())?;
        Ok(d)
    }

    fn __str__(&self) -> String {
        self.text()
    }

    fn __repr__(&self) -> String {
        format!(
            "<corners.Formula {} params=[{}] atoms={}>",
            self.state.name,
            self.state.file.params.join(", "),
            self.state.file.formula.atom_count()
        )
    }

    fn __reduce__(&self, py: Python<'_>) -> PyResult<(Py<PyAny>, (String,))> {
        let f = py
            .import("corners._corners")?
            .getattr("formula_from_state")?
            .unbind();
        let state =
            serde_json::to_string(&self.state).map_err(|e| PyValueError::new_err(e.to_string()))?;
        Ok((f, (state,)))
    }
}

/// Rebuild a pickled `Formula` (internal: the target of `Formula.__reduce__`).
#[pyfunction]
pub fn formula_from_state(py: Python<'_>, state: &str) -> PyResult<Formula> {
    let mut state: State = serde_json::from_str(state)
        .map_err(|e| located(py, format!("not a pickled corners formula: {e}"), None))?;
    if let Some(spec) = &mut state.spec {
        spec.origin.source = state.source.clone();
    }
    Formula::new(state)
}
