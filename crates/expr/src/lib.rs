//! Exact expression and formula AST for `corners`.
//!
//! Numbers are arbitrary-precision rationals; `pi` and radicals (`Pow` with a rational exponent)
//! stay symbolic. Arithmetic through the `std::ops` operators and the smart constructors of
//! [`Expr`] always yields canonical forms (flattened, like terms collected, constants folded in
//! exact arithmetic), so structural equality is a cheap, sound (not complete) equality test.

pub mod assume;
pub mod diff;
pub mod eval;
pub mod expr;
pub mod formula;
pub mod func;
pub mod interval;
pub mod number;
pub mod piecewise;
pub mod poly;
pub mod print;
pub mod radical;
pub mod simplify;
pub mod subs;

pub use assume::{Assumptions, Sign};
pub use eval::{Env, EvalError};
pub use expr::{Expr, Func};
pub use formula::{Formula, Rel};
pub use interval::Interval;
pub use number::Rational;
