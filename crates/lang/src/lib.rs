//! The `corners` spec language: a nom parser into a typed [`Spec`], with spans and caret errors.
//!
//! The grammar is `grammars/corners.ebnf` at the root of the repository. [`parse`] reads a
//! `.corners` file and runs the semantic checks (names, assumptions, shapes, domains);
//! [`parse_expr`] and [`parse_formula`] read single expressions and formulas (`--set` values,
//! printed output read back); [`Spec::instantiate`] substitutes parameter values; `Display`
//! of a [`Spec`] prints its normal form, which parses back to the same spec.
//!
//! ```
//! let src = "param c > 0\nvehicle rectangle(2, 1)\ntrajectory\n    y = c*x^2 for 0 <= x < 1\n";
//! let spec = corners_lang::parse(src, "doc.corners").unwrap();
//! assert_eq!(spec.params[0].name, "c");
//! let again = corners_lang::parse(&spec.to_string(), "again.corners").unwrap();
//! assert_eq!(again.without_provenance(), spec.without_provenance());
//! ```

// Errors carry their location and source line by value: they are built once, on the cold
// path, and a boxed variant would only move the allocation.
#![allow(clippy::result_large_err)]

pub mod check;
pub mod error;
mod instantiate;
mod parser;
mod print;
pub mod shape;
pub mod spec;
pub mod syntax;
mod util;

pub use error::{Loc, SpecError};
pub use spec::{Axis, Bound, Origin, Param, Piece, Shape, Span, Spec};

use corners_expr::{Expr, Formula};

/// Parse and check the `.corners` text `src`; `file` names it in error messages.
///
/// ```
/// let err = corners_lang::parse("vehicle rectangle(2, 1)\ntrajectory\n    y = * x for 0 <= x < 1\n", "bad.corners").unwrap_err();
/// assert!(err.to_string().starts_with("error: expected an expression after `=`"));
/// ```
pub fn parse(src: &str, file: &str) -> Result<Spec, SpecError> {
    // A UTF-8 byte-order mark (some editors write one) is not part of the text.
    let src = src.strip_prefix('\u{feff}').unwrap_or(src);
    let spec = parser::parse_unchecked(src, file)?;
    check::check(&spec)?;
    Ok(spec)
}

/// Parse one expression (the whole of `src`), e.g. a `--set` value such as `pi/3`.
///
/// ```
/// use corners_expr::Expr;
/// assert_eq!(corners_lang::parse_expr("0.75").unwrap(), Expr::rat(3, 4));
/// ```
pub fn parse_expr(src: &str) -> Result<Expr, SpecError> {
    parser::parse_expr_in(src, "<expression>")
}

/// Parse one formula (the whole of `src`), e.g. `0 <= x < b and y > 0`.
///
/// ```
/// assert!(corners_lang::parse_formula("0 <= x < 1").is_ok());
/// ```
pub fn parse_formula(src: &str) -> Result<Formula, SpecError> {
    parser::parse_formula_in(src, "<formula>")
}
