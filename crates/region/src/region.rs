//! The result of generation and its entry point (Eq. 6).

use crate::active_corners::{active_corners, band, SubInterval};
use crate::polygon::Polygon;
use crate::trajectory::LocalPiece;
use crate::transition::transition_points;
use corners_expr::{Expr, Formula};
use corners_lang::Spec;
use serde::{Deserialize, Serialize};

/// The symbol of the obstacle's x coordinate in generated formulas.
pub const XO: &str = "xo";
/// The symbol of the obstacle's y coordinate in generated formulas.
pub const YO: &str = "yo";

/// A point of a piece where the tangent is parallel to a polygon side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TransitionPoint {
    /// Index of the piece in the spec.
    pub piece: usize,
    /// Value of the piece's independent variable.
    pub t: Expr,
    /// The trajectory point `(x, y)`.
    pub point: (Expr, Expr),
}

/// The polygon placed at a transition point or piece endpoint (Sec. III-C), as a formula.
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
    /// The generator does not handle this input.
    #[error("unsupported: {0}")]
    Unsupported(String),
    /// The vehicle or obstacle polygon is degenerate.
    #[error("bad polygon: {0}")]
    Polygon(String),
    /// A piece is not a finite real number somewhere on its domain.
    #[error("piece {} is undefined at {at} (its value is not a finite real number)", .piece + 1)]
    Undefined {
        /// Index of the piece.
        piece: usize,
        /// The value of the independent variable where it is undefined.
        at: f64,
    },
}

/// Generate the unsafe region of `spec` (Eq. 6).
pub fn generate(spec: &Spec) -> Result<Region, RegionError> {
    if !spec.params.is_empty() {
        return Err(RegionError::Unsupported(format!(
            "symbolic parameters ({}): instantiate them with --set",
            spec.params
                .iter()
                .map(|p| p.name.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        )));
    }
    let polygon = Polygon::effective(&spec.vehicle, &spec.obstacle)?;
    let o = (Expr::sym(XO), Expr::sym(YO));
    let mut transitions = Vec::new();
    let mut bands = Vec::new();
    let mut notches: Vec<Notch> = Vec::new();
    for (index, piece) in spec.pieces.iter().enumerate() {
        let piece = LocalPiece::new(index, piece)?;
        let inner = transition_points(&piece, &polygon)?;
        for t in &inner {
            transitions.push(TransitionPoint {
                piece: index,
                t: t.clone(),
                point: piece.point(t),
            });
        }
        // Split points: the finite domain ends and the transition points, in order.
        let mut ends: Vec<Option<Expr>> = vec![piece.lo.clone()];
        ends.extend(inner.into_iter().map(Some));
        ends.push(piece.hi.clone());
        for t in ends.iter().flatten() {
            let at = piece.point(t);
            if !notches.iter().any(|n| n.at == at) {
                let formula = polygon.contains(&at, &o);
                notches.push(Notch { at, formula });
            }
        }
        for w in ends.windows(2) {
            let (upper, lower) = active_corners(&piece, &polygon, w[0].as_ref(), w[1].as_ref());
            let sub = SubInterval {
                t0: w[0].clone(),
                t1: w[1].clone(),
                upper,
                lower,
            };
            bands.push(band(&piece, &polygon, &sub, &o));
        }
    }
    let clauses: Vec<Formula> = bands
        .into_iter()
        .chain(notches.iter().map(|n| n.formula.clone()))
        .collect();
    let formula = Formula::or(clauses);
    let stats = Stats {
        pieces: spec.pieces.len(),
        transition_points: transitions.len(),
        clauses: match &formula {
            Formula::Or(ps) => ps.len(),
            Formula::False => 0,
            _ => 1,
        },
        atoms: formula.atom_count(),
        cases: 1,
    };
    Ok(Region {
        params: spec.params.iter().map(|p| p.name.clone()).collect(),
        polygon: polygon.vertices.clone(),
        transition_points: transitions,
        notches,
        formula,
        stats,
    })
}
