//! The package's exceptions and the conversions of our error types into them.

use pyo3::create_exception;
use pyo3::exceptions::PyException;
use pyo3::prelude::*;

create_exception!(
    corners,
    SpecError,
    PyException,
    "A spec, an expression or a parameter value was rejected. `str(e)` is the CLI's message \
     (file:line:col, the line and a caret); `e.file`, `e.line`, `e.column`, `e.width`, \
     `e.source_line` and `e.caret` locate it (None where the error has no place in a source)."
);

create_exception!(
    corners,
    RegionError,
    PyException,
    "The unsafe region could not be generated or evaluated (the CLI's message, located at the \
     trajectory piece it is about where there is one)."
);

/// A [`SpecError`] with the location attributes of `e`.
pub fn spec_error(py: Python<'_>, e: &corners::lang::SpecError) -> PyErr {
    located(py, e.to_string(), e.loc())
}

/// A [`SpecError`] with `message` and, when known, its location.
pub fn located(py: Python<'_>, message: String, loc: Option<&corners::lang::Loc>) -> PyErr {
    let err = SpecError::new_err(message.trim_end().to_string());
    let value = err.value(py);
    // Setting an attribute of a fresh exception instance cannot fail; a failure would only
    // lose the attribute, never the exception.
    match loc {
        Some(l) => {
            let caret = format!(
                "{}{}",
                " ".repeat(l.col.saturating_sub(1) as usize),
                "^".repeat(l.width.max(1) as usize)
            );
            let _ = value.setattr("file", l.file.as_str());
            let _ = value.setattr("line", l.line);
            let _ = value.setattr("column", l.col);
            let _ = value.setattr("width", l.width);
            let _ = value.setattr("source_line", l.source_line.as_str());
            let _ = value.setattr("caret", caret);
        }
        None => {
            for k in ["file", "line", "column", "width", "source_line", "caret"] {
                let _ = value.setattr(k, py.None());
            }
        }
    }
    err
}
