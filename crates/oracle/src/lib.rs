//! An independent brute-force oracle of the implicit formulation (DESIGN, "What it computes"):
//!
//! ```text
//! U = { O : there is a point c of the trajectory with O in c + P }
//! ```
//!
//! where `P` is the closed convex effective polygon: the vehicle's vertices, Minkowski-summed
//! with the reflected obstacle `-Q` when the obstacle has area (active-corners paper, App. B).
//!
//! Nothing here uses the region generator's geometry: the polygon, the convex hull, the
//! point-in-polygon test and the enclosures of the trajectory are written from scratch.
//!
//! [`Oracle::classify`] decides a point with a *certified* verdict. Each piece's parameter
//! interval (truncated to the window `|c - O| <= max vertex norm of P`, which holds every `c`
//! that can matter) is bisected adaptively. On a sub-interval the curve is enclosed, with an
//! outward-rounded interval arithmetic over the `Expr` tree (value and derivative, forward
//! mode), in three convex sets: its bounding box, a first-order (mean value) parallelogram
//! along the tangent, and, where the derivative has a fixed sign, the same parallelogram of the
//! inverse function (this one stays thin at vertical tangents). If one of them plus `P` is
//! separated from `O` by more than a margin `delta`, the sub-interval is safe; if the
//! sub-interval's midpoint `c` puts `O` inside `c + P` by more than `delta`, the point is unsafe;
//! otherwise it is bisected, down to a width limit (then that part is uncertain). The verdict is
//! `Unsafe` as soon as one witness is found, `Safe` when every sub-interval of every piece is
//! separated, else `Uncertain` (only points within about `delta` of the boundary).
//!
//! An unpublished dev crate: the integration tests of the workspace share it.

pub mod build_specs;
mod curve;
mod interval;
mod oracle;
mod polygon;
pub mod random_instances;
mod rng;
mod text;

pub use build_specs as build;
pub use interval::Iv;
pub use oracle::{Oracle, QueryStats};
pub use polygon::{convex_hull, effective_polygon, polygon_level, shape_points, Pt};
pub use rng::Rng;
pub use text::{expr_text, spec_text};

/// The oracle's decision for one obstacle position.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Verdict {
    /// Certainly in `U` (inside some `c + P` by more than the margin).
    Unsafe,
    /// Certainly outside `U` (farther than the margin from every `c + P`).
    Safe,
    /// Within about the margin of the boundary, or the refinement budget ran out.
    Uncertain,
}
