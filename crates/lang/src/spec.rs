//! The typed form of a `.corners` file.

use corners_expr::{Expr, Formula};
use serde::{Deserialize, Serialize};

/// A byte range of the source with its 1-based line and column.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub struct Span {
    /// Byte offset of the first character.
    pub start: usize,
    /// Byte offset one past the last character.
    pub end: usize,
    /// 1-based line of `start`.
    pub line: u32,
    /// 1-based column (in characters) of `start`.
    pub col: u32,
}

/// A symbolic parameter and the assumptions declared with it.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Param {
    /// Its name.
    pub name: String,
    /// Relations such as `c > 0` or `b < p`, as written.
    pub assumptions: Vec<Formula>,
    /// Where it is declared.
    pub span: Span,
}

/// A convex shape given by vertex offsets from its reference point.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Shape {
    /// A single point (the default obstacle).
    Point,
    /// Full width and full height, centred on the reference point.
    Rectangle {
        /// Full width.
        w: Expr,
        /// Full height.
        h: Expr,
    },
    /// Regular `n`-gon of circumradius `r` with one vertex at `(r, 0)`.
    Regular {
        /// Number of vertices (at least 3).
        n: u32,
        /// Circumradius.
        r: Expr,
    },
    /// Explicit vertices (convex, either orientation).
    Polygon(Vec<(Expr, Expr)>),
}

/// A coordinate axis.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Axis {
    /// The `x` axis.
    X,
    /// The `y` axis.
    Y,
}

impl Axis {
    /// The name of the coordinate (`"x"` or `"y"`).
    pub fn name(self) -> &'static str {
        match self {
            Axis::X => "x",
            Axis::Y => "y",
        }
    }

    /// The other axis.
    pub fn other(self) -> Axis {
        match self {
            Axis::X => Axis::Y,
            Axis::Y => Axis::X,
        }
    }
}

/// One end of a piece's domain.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Bound {
    /// The end value.
    pub value: Expr,
    /// Whether the end belongs to the domain (`<=`) or not (`<`).
    pub inclusive: bool,
}

/// One trajectory piece: `dep = f(var)` for `var` in the domain.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Piece {
    /// The independent variable: `X` for `y = f(x)`, `Y` for `x = f(y)`.
    pub var: Axis,
    /// The function of the independent variable (in the symbol `x` or `y`).
    pub f: Expr,
    /// The lower end of the domain (`None`: unbounded below).
    pub lo: Option<Bound>,
    /// The upper end of the domain (`None`: unbounded above).
    pub hi: Option<Bound>,
    /// Where the piece is written.
    pub span: Span,
}

/// A parsed `.corners` file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Spec {
    /// Parameters in declaration order.
    pub params: Vec<Param>,
    /// The vehicle polygon.
    pub vehicle: Shape,
    /// The obstacle shape (`Shape::Point` by default).
    pub obstacle: Shape,
    /// Trajectory pieces in source order.
    pub pieces: Vec<Piece>,
    /// Where the spec was read from (file, text, statement spans), for error messages.
    #[serde(default)]
    pub origin: Origin,
}

/// Provenance of a [`Spec`]: the file and text it was parsed from and the spans of its
/// statements. It does not change what the spec means; [`Spec::without_provenance`] clears it.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Origin {
    /// The file name given to [`crate::parse`].
    pub file: String,
    /// The source text (not serialised).
    #[serde(skip)]
    pub source: String,
    /// The `vehicle` statement.
    pub vehicle: Span,
    /// The `obstacle` statement (default span when absent).
    pub obstacle: Span,
    /// The `trajectory` line.
    pub trajectory: Span,
    /// The domain (`for ...` condition) of each piece, parallel to [`Spec::pieces`].
    pub domains: Vec<Span>,
}

impl Spec {
    /// The same spec with every span and the origin cleared: what the spec means, not where
    /// it was written. Two specs are the same model exactly when these are equal.
    pub fn without_provenance(&self) -> Spec {
        let mut s = self.clone();
        s.origin = Origin::default();
        for p in &mut s.params {
            p.span = Span::default();
        }
        for p in &mut s.pieces {
            p.span = Span::default();
        }
        s
    }
}
