//! Typed errors of the detectors: every bad input is reported, never a panic, never a silent `false`.

use core::fmt;

/// Why a polygon is not well formed (Sec. II.J), as found by [`crate::check_well_formed`].
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Defect {
    /// Vertices `i` and `j` are closer than `2·BUFF` (Sec. II.J, step 1).
    CloseVertices {
        /// The first vertex index.
        i: usize,
        /// The second vertex index.
        j: usize,
    },
    /// The non-adjacent edges `i` and `j` come within `BUFF` of each other (step 2).
    CloseEdges {
        /// The first edge index (edge `i` runs from vertex `i` to vertex `i+1`).
        i: usize,
        /// The second edge index.
        j: usize,
    },
    /// The corner at vertex `i` is sharper than `kappa` (step 3), or folds back onto its
    /// neighbouring edge within `BUFF`.
    SharpCorner {
        /// The vertex index.
        i: usize,
    },
    /// The polygon turns right at its extremal vertex: it is clockwise (step 4).
    NotCounterclockwise,
    /// Over the lookahead window, vertex `vertex` may meet the non-incident edge `edge`: the
    /// warping polygon may stop being simple.
    SweepsEdge {
        /// The moving vertex.
        vertex: usize,
        /// The edge it may meet.
        edge: usize,
    },
}

/// A rejected input of a detector: say which argument is wrong, so the caller can fix it.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DetectError {
    /// An argument holds NaN or an infinite value; `arg` names it.
    NonFinite {
        /// The argument's name, as in the paper (`"s"`, `"poly"`, `"T"`, ...).
        arg: &'static str,
    },
    /// The lookahead time `T` is negative.
    NegativeTime,
    /// `BUFF <= 0`: the buffer distance must be positive (Sec. II.A).
    NonPositiveBuffer,
    /// `F <= 0`: the edge fraction must be positive (Sec. II.I).
    NonPositiveFraction,
    /// `kappa` is outside `[0, pi]` (Sec. II.J).
    InvalidAngle,
    /// A polygon has fewer than 3 vertices.
    TooFewVertices {
        /// The number of vertices given.
        found: usize,
    },
    /// The number of vertex velocities differs from the number of vertices.
    VelocityCount {
        /// The number of vertices.
        vertices: usize,
        /// The number of velocities.
        velocities: usize,
    },
    /// The polygon is clockwise (negative signed area); the detectors need counterclockwise.
    Clockwise,
    /// The polygon has zero signed area: it has no interior.
    ZeroArea,
    /// `pmin > pmax`: the altitude range of a 3D polygon is empty.
    InvalidAltitudeRange,
    /// The polygon is not well formed (Sec. II.J): the detectors cannot vouch for it.
    NotWellFormed(Defect),
    /// A query on a checked polygon looks further ahead than the horizon it was checked for.
    HorizonExceeded,
}

impl fmt::Display for Defect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            Defect::CloseVertices { i, j } => {
                write!(f, "vertices {i} and {j} are closer than 2*buff")
            }
            Defect::CloseEdges { i, j } => {
                write!(f, "non-adjacent edges {i} and {j} come within buff")
            }
            Defect::SharpCorner { i } => write!(f, "the corner at vertex {i} is too sharp"),
            Defect::NotCounterclockwise => write!(f, "the vertices are not counterclockwise"),
            Defect::SweepsEdge { vertex, edge } => {
                write!(
                    f,
                    "vertex {vertex} may meet edge {edge} while the polygon warps"
                )
            }
        }
    }
}

impl fmt::Display for DetectError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match *self {
            DetectError::NonFinite { arg } => write!(f, "argument `{arg}` is NaN or infinite"),
            DetectError::NegativeTime => write!(f, "the lookahead time T is negative"),
            DetectError::NonPositiveBuffer => write!(f, "buff must be positive"),
            DetectError::NonPositiveFraction => write!(f, "f must be positive"),
            DetectError::InvalidAngle => write!(f, "kappa must lie in [0, pi]"),
            DetectError::TooFewVertices { found } => {
                write!(f, "a polygon needs at least 3 vertices, found {found}")
            }
            DetectError::VelocityCount {
                vertices,
                velocities,
            } => write!(
                f,
                "{velocities} velocities given for {vertices} vertices (need one per vertex)"
            ),
            DetectError::Clockwise => {
                write!(
                    f,
                    "the polygon is clockwise; give its vertices counterclockwise"
                )
            }
            DetectError::ZeroArea => write!(f, "the polygon has zero area"),
            DetectError::InvalidAltitudeRange => write!(f, "pmin is greater than pmax"),
            DetectError::NotWellFormed(d) => write!(f, "the polygon is not well formed: {d}"),
            DetectError::HorizonExceeded => {
                write!(f, "T exceeds the horizon the polygon was checked for")
            }
        }
    }
}

/// Checks that a scalar argument is finite.
#[inline]
pub(crate) fn finite(x: f64, arg: &'static str) -> Result<(), DetectError> {
    if x.is_finite() {
        Ok(())
    } else {
        Err(DetectError::NonFinite { arg })
    }
}

/// Checks that a vector argument is finite.
#[inline]
pub(crate) fn finite_v(v: crate::Vect2, arg: &'static str) -> Result<(), DetectError> {
    if v.is_finite() {
        Ok(())
    } else {
        Err(DetectError::NonFinite { arg })
    }
}

/// Checks that each vector argument is finite, in order (the first that is not is named).
#[inline]
pub(crate) fn finite_vs<const N: usize>(
    args: [(crate::Vect2, &'static str); N],
) -> Result<(), DetectError> {
    args.into_iter().try_for_each(|(v, arg)| finite_v(v, arg))
}

/// Checks `T` and the point's motion `s + t·v`.
#[inline]
pub(crate) fn check_motion(t: f64, s: crate::Vect2, v: crate::Vect2) -> Result<(), DetectError> {
    check_time(t)?;
    finite_vs([(s, "s"), (v, "v")])
}

/// Checks `T` and the vectors of Eq. 2's frame: the point `ww + t·vv` relative to the edge's
/// midpoint, the half edge `aa + t·bb`.
#[inline]
pub(crate) fn check_edge_frame(
    t: f64,
    [ww, vv, aa, bb]: [crate::Vect2; 4],
) -> Result<(), DetectError> {
    check_time(t)?;
    finite_vs([(ww, "ww"), (vv, "vv"), (aa, "aa"), (bb, "bb")])
}

/// Checks `T`: finite and not negative.
#[inline]
pub(crate) fn check_time(t: f64) -> Result<(), DetectError> {
    finite(t, "T")?;
    if t < 0.0 {
        Err(DetectError::NegativeTime)
    } else {
        Ok(())
    }
}

/// Checks `BUFF`: finite and positive.
#[inline]
pub(crate) fn check_buff(buff: f64) -> Result<(), DetectError> {
    check_positive(buff, "buff", DetectError::NonPositiveBuffer)
}

/// Checks `F`: finite and positive.
#[inline]
pub(crate) fn check_fraction(f: f64) -> Result<(), DetectError> {
    check_positive(f, "f", DetectError::NonPositiveFraction)
}

/// Checks that the argument `arg` is finite, then that it is positive (else `not_positive`).
#[inline]
fn check_positive(x: f64, arg: &'static str, not_positive: DetectError) -> Result<(), DetectError> {
    finite(x, arg)?;
    if x > 0.0 {
        Ok(())
    } else {
        Err(not_positive)
    }
}
