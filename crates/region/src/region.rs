//! The result of generation and its entry point.

use corners_expr::{Expr, Formula};
use corners_lang::Spec;
use serde::{Deserialize, Serialize};

/// The symbol of the obstacle's x coordinate in generated formulas.
pub const XO: &str = "xo";
/// The symbol of the obstacle's y coordinate in generated formulas.
pub const YO: &str = "yo";

/// A point of a piece where the tangent is parallel to a polygon side (or a piece endpoint).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TransitionPoint {
    /// Index of the piece in the spec.
    pub piece: usize,
    /// Value of the piece's independent variable.
    pub t: Expr,
    /// The trajectory point `(x, y)`.
    pub point: (Expr, Expr),
}

/// The polygon placed at a transition point or piece endpoint (Sec. IV), as a formula.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Notch {
    /// The trajectory point the polygon is placed at.
    pub at: (Expr, Expr),
    /// `O in at + P`, as linear inequalities in `xo`, `yo`.
    pub formula: Formula,
}

/// Sizes of a generated region.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stats {
    /// Trajectory pieces.
    pub pieces: usize,
    /// Transition points (endpoints excluded).
    pub transition_points: usize,
    /// Top-level disjuncts of the formula.
    pub clauses: usize,
    /// Relations in the formula.
    pub atoms: usize,
    /// Parameter-ordering cases (1 for a numeric instance).
    pub cases: usize,
}

/// A generated unsafe region.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Region {
    /// Parameter names in declaration order (the leading arguments of exports).
    pub params: Vec<String>,
    /// Counterclockwise vertices of the effective polygon (vehicle + reflected obstacle).
    pub polygon: Vec<(Expr, Expr)>,
    /// Transition points of every piece, in order along each piece.
    pub transition_points: Vec<TransitionPoint>,
    /// Notches at transition points and piece endpoints.
    pub notches: Vec<Notch>,
    /// `unsafe(xo, yo)`: Eq. 6, exactly the implicit formulation.
    pub formula: Formula,
    /// Sizes.
    pub stats: Stats,
}

/// Why generation failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RegionError {
    /// The generator does not handle this input yet.
    #[error("unsupported: {0}")]
    Unsupported(String),
}

/// Generate the unsafe region of `spec` (Eq. 6).
pub fn generate(spec: &Spec) -> Result<Region, RegionError> {
    let _ = spec;
    Err(RegionError::Unsupported("the generator is being written".into()))
}
