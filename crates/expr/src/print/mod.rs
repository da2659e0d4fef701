//! Printers of expressions and formulas, one module per output language.

pub mod latex;
pub mod mathematica;
pub mod rust;
pub mod sympy;
pub mod text;
