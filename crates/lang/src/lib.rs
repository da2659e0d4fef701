//! The `corners` spec language: a nom parser into a typed [`Spec`], with spans and caret errors.

pub mod spec;

pub use spec::{Axis, Bound, Param, Piece, Shape, Span, Spec};
