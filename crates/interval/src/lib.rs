//! Outward-rounded interval arithmetic for `no_std`: the enclosures of conservative region
//! evaluation. A leaf crate (no dependency of ours), shared by the flight runtime
//! (`corners-detect`'s `Program::eval_conservative`, which re-exports [`Enclosure`]) and the
//! generated Rust modules' `is_unsafe_conservative`, which embed [`SOURCE`]; and the balls of
//! their fast path ([`ball`]: plain evaluation with a running error bound).
//!
//! ```
//! use corners_interval::{le, Enclosure};
//! // 3 * 0.1 rounds to 0.30000000000000004, but 3 * (1/10) = 0.3 exactly: undecided.
//! let x = Enclosure::point(3.0) * Enclosure::constant(0.1);
//! let t = le(x, Enclosure::point(0.30000000000000004));
//! assert!(t.may && !t.must);
//! ```
#![no_std]

/// The elementary functions the enclosures call: `libm`'s here; a generated module supplies
/// std's under the same names.
mod elementary {
    pub use libm::{acos, asin, atan, cos, exp, log as ln, pow as powf, sin, sqrt, tan};
}

pub mod ball;
mod interval;
mod root;
mod truth;

pub use interval::*;
pub use root::*;
pub use truth::*;

/// The source of the arithmetic (`core` only; the elementary functions are named
/// `super::elementary::NAME`), which generated Rust modules embed as
/// `mod corners_interval { mod elementary { .. } mod interval { SOURCE } mod truth { TRUTH_SOURCE }
/// mod root { ROOT_SOURCE } }`.
pub const SOURCE: &str = include_str!("interval.rs");

/// The source of the comparisons ([`Truth`], `core` only, the enclosures named
/// `super::interval::Enclosure`), embedded beside [`SOURCE`].
pub const TRUTH_SOURCE: &str = include_str!("truth.rs");

/// The source of the midpoint-radius enclosures ([`ball`], `core` only, the elementary
/// functions named `super::elementary::NAME`), embedded as `pub mod ball { BALL_SOURCE }`.
pub const BALL_SOURCE: &str = include_str!("ball.rs");

/// The source of the enclosure of `root_k` ([`root_enclosure`], `core` only, the enclosures
/// named `super::interval::Enclosure`), embedded beside [`SOURCE`].
pub const ROOT_SOURCE: &str = include_str!("root.rs");
