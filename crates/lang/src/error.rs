//! Typed errors of the spec language, rendered rustc-style with the offending line and a caret.

use crate::spec::Span;
use std::fmt;

/// Where an error is: the file, the 1-based line and column, the width of the caret and the
/// text of the line (empty when the source is unknown).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Loc {
    /// The file name as given to [`crate::parse`] (`--set` for command-line values).
    pub file: String,
    /// 1-based line.
    pub line: u32,
    /// 1-based column, in characters.
    pub col: u32,
    /// Width of the caret, in characters (at least 1).
    pub width: u32,
    /// The full text of the line, without its line break.
    pub source_line: String,
}

impl Loc {
    /// The location of the byte range `start..end` of `src`.
    pub fn of(file: &str, src: &str, start: usize, end: usize) -> Loc {
        let start = floor_char_boundary(src, start.min(src.len()));
        let end = floor_char_boundary(src, end.clamp(start, src.len()));
        let line_start = src[..start].rfind('\n').map_or(0, |i| i + 1);
        let line_end = src[start..].find('\n').map_or(src.len(), |i| start + i);
        let line_text = src[line_start..line_end].trim_end_matches('\r');
        let line = 1 + src[..start].matches('\n').count();
        let col = 1 + src[line_start..start].chars().count();
        let width = src[start..end.min(line_end).max(start)]
            .chars()
            .count()
            .max(1);
        Loc {
            file: file.to_string(),
            line: u32::try_from(line).unwrap_or(u32::MAX),
            col: u32::try_from(col).unwrap_or(u32::MAX),
            width: u32::try_from(width).unwrap_or(u32::MAX),
            source_line: line_text.to_string(),
        }
    }

    /// The location of `span` in `src`.
    pub fn of_span(file: &str, src: &str, span: Span) -> Loc {
        Loc::of(file, src, span.start, span.end)
    }
}

/// The largest char boundary of `s` at or below `i`.
fn floor_char_boundary(s: &str, mut i: usize) -> usize {
    while i > 0 && !s.is_char_boundary(i) {
        i -= 1;
    }
    i
}

/// Why a spec, an expression or a `--set` value was rejected.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SpecError {
    /// The text does not follow the grammar (`grammars/corners.ebnf`).
    #[error("{}", render(loc, &format!("expected {what}{context}"), &format!("expected {what}")))]
    Syntax {
        /// Where.
        loc: Loc,
        /// What was expected, e.g. "an expression".
        what: String,
        /// Where in the construct, e.g. " after `=`" (may be empty).
        context: String,
    },
    /// A name that is neither a declared parameter nor the piece's variable.
    #[error("{}", render(loc, &format!("unknown name `{name}`{hint}"), "not declared"))]
    UnknownName {
        /// Where.
        loc: Loc,
        /// The name.
        name: String,
        /// Extra advice (may be empty).
        hint: String,
    },
    /// A call of a function the language does not have.
    #[error("{}", render(loc, &format!("unknown function `{name}`; expected one of {}", crate::syntax::FUNCTION_NAMES.join(" ")), "unknown function"))]
    UnknownFunction {
        /// Where.
        loc: Loc,
        /// The name called.
        name: String,
    },
    /// A piece `y = f(...)` whose function uses the dependent variable.
    #[error("{}", render(loc, &format!("the piece defines `{dep}` as a function of `{var}`, but its right-hand side uses `{dep}`"), &format!("expected a function of `{var}` only")))]
    WrongVariable {
        /// Where.
        loc: Loc,
        /// The dependent variable (left of `=`).
        dep: String,
        /// The independent variable.
        var: String,
    },
    /// A domain that is not an interval of the piece's variable.
    #[error("{}", render(loc, &format!("the domain must bound `{var}`: {detail}"), &format!("expected bounds on `{var}`")))]
    BadDomain {
        /// Where.
        loc: Loc,
        /// The independent variable.
        var: String,
        /// What is wrong.
        detail: String,
    },
    /// A domain that contains no interval.
    #[error("{}", render(loc, &format!("empty domain: {detail}"), "empty domain"))]
    EmptyDomain {
        /// Where.
        loc: Loc,
        /// Why it is empty.
        detail: String,
    },
    /// Two pieces of the same variable whose domains share a point. Not produced any more:
    /// pieces may overlap (the region of a union of curves is the union of their regions);
    /// kept so that code matching on it still compiles.
    #[error("{}", render(loc, &format!("this piece's domain overlaps the domain of the piece on line {other_line}"), "overlapping domain"))]
    Overlap {
        /// Where (the later piece).
        loc: Loc,
        /// Line of the earlier piece.
        other_line: u32,
    },
    /// A polygon that is not a proper convex polygon.
    #[error("{}", render(loc, &format!("invalid polygon: {detail}"), "invalid polygon"))]
    BadPolygon {
        /// Where.
        loc: Loc,
        /// What is wrong.
        detail: String,
    },
    /// A size (width, height, radius, vertex count) that is not positive.
    #[error("{}", render(loc, &format!("{what} must be positive, but it is {value}"), "not positive"))]
    NonPositiveSize {
        /// Where.
        loc: Loc,
        /// Which size, e.g. "the width".
        what: String,
        /// Its value.
        value: String,
    },
    /// A regular polygon with fewer than 3 or absurdly many vertices.
    #[error("{}", render(loc, &format!("a regular polygon needs between 3 and {} vertices, not {n}", crate::syntax::MAX_REGULAR_SIDES), "bad vertex count"))]
    BadVertexCount {
        /// Where.
        loc: Loc,
        /// The count written.
        n: String,
    },
    /// Assumptions on a parameter that no value satisfies.
    #[error("{}", render(loc, &format!("the assumptions on `{name}` contradict each other: {detail}"), "contradictory assumptions"))]
    Contradiction {
        /// Where.
        loc: Loc,
        /// The parameter.
        name: String,
        /// The two assumptions.
        detail: String,
    },
    /// A parameter declared twice.
    #[error("{}", render(loc, &format!("the parameter `{name}` is already declared on line {first_line}"), "declared again"))]
    DuplicateParam {
        /// Where (the second declaration).
        loc: Loc,
        /// The name.
        name: String,
        /// Line of the first declaration.
        first_line: u32,
    },
    /// A name that cannot be a parameter (a keyword, a function, a coordinate).
    #[error("{}", render(loc, &format!("`{name}` is reserved and cannot be a parameter"), "reserved name"))]
    ReservedName {
        /// Where.
        loc: Loc,
        /// The name.
        name: String,
    },
    /// A statement that may appear once appears again.
    #[error("{}", render(loc, &format!("a second `{what}` statement (the first is on line {first_line})"), "duplicate statement"))]
    DuplicateStatement {
        /// Where (the second one).
        loc: Loc,
        /// The keyword.
        what: String,
        /// Line of the first one.
        first_line: u32,
    },
    /// A required statement is missing.
    #[error("{}", render(loc, &format!("missing {what}: {hint}"), &format!("expected {what}")))]
    Missing {
        /// Where (the end of the file).
        loc: Loc,
        /// What is missing, e.g. "a `vehicle` statement".
        what: String,
        /// What to write.
        hint: String,
    },
    /// A value with no real meaning: division by zero, `sqrt(-1)`, a number too large to hold.
    #[error("{}", render(loc, detail, "undefined value"))]
    Undefined {
        /// Where.
        loc: Loc,
        /// What is wrong.
        detail: String,
    },
    /// A real constant beyond the range of `f64` (`1e400`), in which regions are evaluated.
    #[error("{}", render(loc, &format!("the value {value} is beyond the range of f64 (about 1.8e308), in which regions are evaluated; rescale the units"), "too large for f64"))]
    OutOfRange {
        /// Where.
        loc: Loc,
        /// Its magnitude, printed (`1e400`).
        value: String,
    },
    /// Expressions nested deeper than the parser allows.
    #[error("{}", render(loc, &format!("nested more than {} levels deep", crate::syntax::MAX_DEPTH), "too deep"))]
    TooDeep {
        /// Where the limit was reached.
        loc: Loc,
    },
    /// An instantiated value that violates a declared assumption.
    #[error("{}", render(loc, &format!("{name} = {value} violates the assumption {assumption} (line {})", loc.line), "assumption declared here"))]
    Violates {
        /// Where the assumption is declared.
        loc: Loc,
        /// The parameter set (or the one the assumption belongs to).
        name: String,
        /// The value it was set to.
        value: String,
        /// The assumption, printed.
        assumption: String,
    },
    /// `--set NAME=VALUE` of a name that is not a parameter.
    #[error("error: `--set {name}=...`: there is no parameter `{name}` ({})", if declared.is_empty() { "the spec declares no parameters".to_string() } else { format!("declared: {declared}") })]
    UnknownSet {
        /// The name.
        name: String,
        /// The declared parameters, comma-separated.
        declared: String,
    },
    /// `--set` of the same parameter twice.
    #[error("error: the parameter `{name}` is set twice")]
    SetTwice {
        /// The name.
        name: String,
    },
    /// A `--set` value that uses a name it may not.
    #[error("error: the value of `{name}` uses `{other}`, which is not a parameter left unset")]
    BadSetValue {
        /// The parameter set.
        name: String,
        /// The offending name in its value.
        other: String,
    },
}

impl SpecError {
    /// The location the error points at, when it has one.
    pub fn loc(&self) -> Option<&Loc> {
        match self {
            SpecError::Syntax { loc, .. }
            | SpecError::UnknownName { loc, .. }
            | SpecError::UnknownFunction { loc, .. }
            | SpecError::WrongVariable { loc, .. }
            | SpecError::BadDomain { loc, .. }
            | SpecError::EmptyDomain { loc, .. }
            | SpecError::Overlap { loc, .. }
            | SpecError::BadPolygon { loc, .. }
            | SpecError::NonPositiveSize { loc, .. }
            | SpecError::BadVertexCount { loc, .. }
            | SpecError::Contradiction { loc, .. }
            | SpecError::DuplicateParam { loc, .. }
            | SpecError::ReservedName { loc, .. }
            | SpecError::DuplicateStatement { loc, .. }
            | SpecError::Missing { loc, .. }
            | SpecError::Undefined { loc, .. }
            | SpecError::OutOfRange { loc, .. }
            | SpecError::TooDeep { loc }
            | SpecError::Violates { loc, .. } => Some(loc),
            SpecError::UnknownSet { .. }
            | SpecError::SetTwice { .. }
            | SpecError::BadSetValue { .. } => None,
        }
    }
}

/// The rustc-style rendering: message, `-->` location, the line, a caret run and its label.
fn render(loc: &Loc, message: &str, label: &str) -> String {
    struct R<'a>(&'a Loc, &'a str, &'a str);
    impl fmt::Display for R<'_> {
        fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
            let R(loc, message, label) = *self;
            let num = loc.line.to_string();
            let pad = " ".repeat(num.len());
            writeln!(f, "error: {message}")?;
            writeln!(f, "{pad}--> {}:{}:{}", loc.file, loc.line, loc.col)?;
            if loc.source_line.is_empty() && loc.col <= 1 {
                return write!(f, "{pad} |");
            }
            writeln!(f, "{pad} |")?;
            writeln!(f, "{num} | {}", loc.source_line)?;
            // Tabs before the caret are copied so that the caret lines up in any tab width.
            let lead: String = loc
                .source_line
                .chars()
                .take(loc.col.saturating_sub(1) as usize)
                .map(|c| if c == '\t' { '\t' } else { ' ' })
                .collect();
            write!(
                f,
                "{pad} | {lead}{} {label}",
                "^".repeat(loc.width.max(1) as usize)
            )
        }
    }
    R(loc, message, label).to_string()
}
