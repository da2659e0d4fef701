//! The one place this crate compiles formulas: `corners::compile` (a register program of
//! `corners_detect::program`), so that a move of the compiler changes only this file.

pub use corners::compile::{compile, CompiledRegion};
