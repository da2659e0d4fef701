//! Printers of expressions and formulas, one module per output language.

pub mod text;
