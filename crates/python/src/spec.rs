//! `corners.Spec`, `corners.load` and `corners.parse`: a `.corners` spec, instantiated and
//! generated as `corners region SPEC --set NAME=VALUE` does.

use crate::errors::{located, spec_error, RegionError};
use crate::formula::Formula;
use corners::expr::Expr;
use corners::load::FormulaFile;
use pyo3::exceptions::{PyFileNotFoundError, PyOSError, PyTypeError};
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyInt, PyString};
use std::path::Path;

/// A parsed `.corners` spec (the spec language of DESIGN.md). `spec.region(**values)` sets
/// parameters and generates the unsafe region; `str(spec)` is the spec in normal form.
#[pyclass(frozen, module = "corners")]
pub struct Spec {
    pub(crate) spec: corners::lang::Spec,
}

#[pymethods]
impl Spec {
    /// The unsafe region of the spec with the given parameters set, as a `Formula`.
    ///
    /// Each value is a number (an `int` is exact, a `float` is read as its shortest decimal
    /// form, as if typed on the command line), an expression string in the spec language such
    /// as `"pi/3"`, or a SymPy expression. Parameters left unset stay symbolic. Raises
    /// `SpecError` for a bad value or a violated assumption and `RegionError` when the region
    /// cannot be generated.
    #[pyo3(signature = (**values))]
    fn region(&self, py: Python<'_>, values: Option<&Bound<'_, PyDict>>) -> PyResult<Formula> {
        let mut sets = Vec::new();
        if let Some(values) = values {
            for (k, v) in values.iter() {
                let name: String = k.extract()?;
                let value = value_expr(py, &name, &v)?;
                sets.push((name, value));
            }
        }
        let spec = if sets.is_empty() {
            self.spec.clone()
        } else {
            self.spec
                .instantiate(&sets)
                .map_err(|e| spec_error(py, &e))?
        };
        Formula::generate(py, spec)
    }

    /// The parameter names still free, in declaration order.
    #[getter]
    fn params(&self) -> Vec<String> {
        self.spec.params.iter().map(|p| p.name.clone()).collect()
    }

    /// The file name the spec was read from (`"<string>"` for `corners.parse` by default).
    #[getter]
    fn file(&self) -> String {
        self.spec.origin.file.clone()
    }

    /// The source text the spec was parsed from.
    #[getter]
    fn source(&self) -> String {
        self.spec.origin.source.clone()
    }

    fn __str__(&self) -> String {
        self.spec.to_string()
    }

    fn __repr__(&self) -> String {
        format!(
            "<corners.Spec {} params=[{}]>",
            self.spec.origin.file,
            self.params().join(", ")
        )
    }
}

/// A `--set` value: an expression string, an exact integer, a float as typed, or SymPy.
fn value_expr(py: Python<'_>, name: &str, v: &Bound<'_, PyAny>) -> PyResult<Expr> {
    let text: String = if v.is_instance_of::<PyString>() {
        v.extract::<String>()?
    } else if v.is_instance_of::<PyBool>() {
        return Err(PyTypeError::new_err(format!(
            "the value of `{name}` must be a number or an expression, not a bool"
        )));
    } else if v.is_instance_of::<PyInt>() {
        v.str()?.to_string()
    } else if is_sympy(py, v)? {
        py.import("corners._sympy")?
            .call_method1("spec_text", (v,))?
            .extract()?
    } else if let Ok(x) = v.extract::<f64>() {
        if !x.is_finite() {
            return Err(located(
                py,
                format!("error: the value of `{name}` must be finite, not {x}"),
                None,
            ));
        }
        // Rust prints the shortest decimal that reads back as `x`, never in exponent form.
        format!("{x}")
    } else {
        return Err(PyTypeError::new_err(format!(
            "the value of `{name}` must be a number, an expression string or a SymPy expression, not {}",
            v.get_type().name()?
        )));
    };
    corners::lang::parse_expr(text.trim()).map_err(|e| {
        // As `--set NAME=VALUE` reports it.
        let err = spec_error(py, &e);
        let msg = format!("--set {name}: {e}");
        let _ = err.value(py).setattr("args", (msg,));
        err
    })
}

/// Whether `v` is a SymPy object (without importing SymPy when it is not loaded).
fn is_sympy(py: Python<'_>, v: &Bound<'_, PyAny>) -> PyResult<bool> {
    let modules = py.import("sys")?.getattr("modules")?;
    if !modules.contains("sympy")? {
        return Ok(false);
    }
    let basic = py.import("sympy")?.getattr("Basic")?;
    v.is_instance(&basic)
}

/// Read a spec (`.corners`) or a generated formula (`.json`, as `corners region --format json`
/// writes it).
///
/// A `.corners` file gives a `Spec`; a `.json` file gives its `Formula` directly. Raises
/// `SpecError` (with line, column and caret) for a spec that does not parse,
/// `FileNotFoundError`/`OSError` when the file cannot be read.
#[pyfunction]
pub fn load(py: Python<'_>, path: std::path::PathBuf) -> PyResult<Py<PyAny>> {
    let text = std::fs::read_to_string(&path).map_err(|e| {
        let msg = format!("cannot read {}: {e}", path.display());
        if e.kind() == std::io::ErrorKind::NotFound {
            PyFileNotFoundError::new_err(msg)
        } else {
            PyOSError::new_err(msg)
        }
    })?;
    let name = path.display().to_string();
    if path.extension().is_some_and(|e| e == "json") {
        let file: FormulaFile = serde_json::from_str(&text)
            .map_err(|e| located(py, format!("{name}: not a corners formula: {e}"), None))?;
        // The spec the CLI embeds (`"spec"`), kept so that json() writes the file back as read.
        let embedded = serde_json::from_str::<serde_json::Value>(&text)
            .ok()
            .and_then(|v| v.get(corners::load::SPEC_KEY)?.as_str().map(str::to_string));
        let spec = match embedded {
            Some(src) => Some(corners::lang::parse(&src, &name).map_err(|e| spec_error(py, &e))?),
            None => None,
        };
        let f = Formula::from_file(py, file, &name, spec)?;
        return Ok(Py::new(py, f)?.into_any());
    }
    let spec = parse_spec(py, &text, &name)?;
    Ok(Py::new(py, spec)?.into_any())
}

/// Parse spec text (the `.corners` language) into a `Spec`; `file` names it in messages.
///
/// Raises `SpecError` (with line, column and caret) when the text does not parse.
#[pyfunction]
#[pyo3(signature = (text, file = "<string>"))]
pub fn parse(py: Python<'_>, text: &str, file: &str) -> PyResult<Spec> {
    parse_spec(py, text, file)
}

fn parse_spec(py: Python<'_>, text: &str, file: &str) -> PyResult<Spec> {
    let spec = corners::lang::parse(text, file).map_err(|e| spec_error(py, &e))?;
    Ok(Spec { spec })
}

/// The CLI's message for a generation error of `spec`.
pub fn region_error(spec: &corners::lang::Spec, e: &corners::region::RegionError) -> PyErr {
    let msg = corners::load::region_error(spec, Path::new(&spec.origin.file), e, &[]);
    RegionError::new_err(msg.trim_end().to_string())
}
