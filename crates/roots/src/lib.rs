//! Real-root isolation for `no_std`: where a small polynomial changes sign, the `f64` value of
//! `corners-expr`'s `root_k` node. A leaf crate (no dependency), shared by the exact algebra
//! (`corners-expr`), the flight runtime (`corners-detect`, re-exported as
//! `corners_detect::roots`) and the generated Rust modules, which embed [`SOURCE`].
//!
//! ```
//! // t^2 - 2: the sign changes at -sqrt(2) and sqrt(2)
//! let r = corners_roots::sign_change_root(&[-2.0, 0.0, 1.0], 2);
//! assert!((r - 2f64.sqrt()).abs() <= 4e-16);
//! ```
#![no_std]

mod roots;

pub use roots::{sign_change_root, sign_change_roots, MAX_DEGREE};

/// The source of the algorithm (self-contained: no `use`, `core` only), which generated Rust
/// modules embed verbatim as `mod corners_roots`.
pub const SOURCE: &str = include_str!("roots.rs");
