//! Exact expression and formula AST for `corners`.
//!
//! Numbers are arbitrary-precision rationals; `pi` and radicals (`Pow` with a rational exponent)
//! stay symbolic. Arithmetic through the `std::ops` operators and the smart constructors of
//! [`Expr`] always yields canonical forms (flattened, like terms collected, constants folded in
//! exact arithmetic, exact radicals and trigonometric values), so structural equality is a
//! cheap, sound (not complete) equality test.
//!
//! ```
//! use corners_expr::{Assumptions, Expr, Formula, Func, Rel, Sign};
//! let x = Expr::sym("x");
//! assert_eq!(Expr::int(12).sqrt().to_string(), "2*sqrt(3)");
//! assert_eq!((Expr::Pi / Expr::int(3)).apply(Func::Tan).to_string(), "sqrt(3)");
//! assert_eq!((x.clone().powi(3)).diff("x").to_string(), "3*x^2");
//! let facts = Assumptions::new().with(Formula::rel(Expr::sym("b"), Rel::Lt, Expr::sym("p")));
//! assert_eq!(facts.sign(&(Expr::sym("p") - Expr::sym("b"))), Sign::Positive);
//! ```
//!
//! Modules: [`expr`] (the tree, `add_all`/`mul_all`/`pow`, `children`), [`dag`] (the
//! hash-consed view code generators lower), [`func`] (function rules),
//! [`radical`] (exact rational powers), [`root`] (real algebraic roots), [`piecewise`], [`simplify`], [`diff`], [`subs`]
//! (substitution, free symbols), [`poly`] (expand, coefficients, numerator/denominator),
//! [`eval`] (f64), [`interval`] (sound enclosures), [`compare`] (the one decider of
//! constant comparisons), [`assume`] (sign, implication,
//! consistency), [`print`](mod@print) (text and exporters).

pub mod assume;
pub mod compare;
pub mod dag;
pub mod diff;
pub mod eval;
pub mod expr;
mod facts;
pub mod formula;
pub mod func;
pub mod interval;
pub mod isolate;
pub mod number;
pub mod piecewise;
pub mod poly;
pub mod print;
pub mod radical;
pub mod root;
pub mod simplify;
pub mod subs;

pub use assume::{Assumptions, Sign};
pub use eval::{Env, EvalError};
pub use expr::{Child, Expr, Func};
pub use formula::{Formula, Rel};
pub use interval::Interval;
pub use number::Rational;
