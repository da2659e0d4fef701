//! `corners`: exact unsafe regions for convex vehicles on piecewise trajectories, and the NASA
//! point-versus-moving-polygon detectors. This facade re-exports the workspace crates.

pub use corners_codegen as codegen;
/// Compiling a region to the register program (`corners_codegen::program`).
pub use corners_codegen::program as compile;
pub use corners_detect as detect;
pub use corners_expr as expr;
pub use corners_lang as lang;
pub use corners_region as region;

pub mod call;
pub mod load;
pub mod plan;
pub mod plot;
pub mod render;
pub mod verify;
