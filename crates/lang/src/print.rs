//! The normal form of a spec: `Display` for [`Spec`] prints canonical `.corners` text that
//! parses back to the same spec (up to spans, see [`Spec::without_provenance`]).

use crate::spec::{Axis, Piece, Shape, Spec};
use corners_expr::print::text::write_pair_call;
use std::fmt::{self, Display, Formatter};

impl Display for Shape {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        match self {
            Shape::Point => f.write_str("point"),
            Shape::Rectangle { w, h } => write!(f, "rectangle({w}, {h})"),
            Shape::Regular { n, r } => write!(f, "regular({n}, {r})"),
            Shape::Polygon(vs) => write_pair_call(f, "polygon", vs.iter().map(|(x, y)| (x, y))),
        }
    }
}

impl Display for Piece {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        let var = self.var.name();
        let dep = match self.var {
            Axis::X => "y",
            Axis::Y => "x",
        };
        write!(f, "{dep} = {} for ", self.f)?;
        let op = |inclusive: bool| if inclusive { "<=" } else { "<" };
        match (&self.lo, &self.hi) {
            (Some(lo), Some(hi)) => write!(
                f,
                "{} {} {var} {} {}",
                lo.value,
                op(lo.inclusive),
                op(hi.inclusive),
                hi.value
            ),
            (Some(lo), None) => write!(
                f,
                "{var} {} {}",
                if lo.inclusive { ">=" } else { ">" },
                lo.value
            ),
            (None, Some(hi)) => write!(f, "{var} {} {}", op(hi.inclusive), hi.value),
            // Not produced by the parser; printed as a domain it rejects rather than silently.
            (None, None) => f.write_str("true"),
        }
    }
}

impl Display for Spec {
    fn fmt(&self, f: &mut Formatter<'_>) -> fmt::Result {
        for p in &self.params {
            // `param c > 0` when the first assumption has the name on its left, else
            // `param c, ...` (a relation with another left side constrains the name declared).
            let me = corners_expr::Expr::sym(&p.name);
            let named_first = matches!(p.assumptions.first(), Some(corners_expr::Formula::Rel(a, _, _)) if *a == me);
            if !named_first {
                write!(f, "param {}", p.name)?;
            }
            for (i, a) in p.assumptions.iter().enumerate() {
                if i == 0 && named_first {
                    write!(f, "param {a}")?;
                } else {
                    write!(f, ", {a}")?;
                }
            }
            writeln!(f)?;
        }
        writeln!(f, "vehicle {}", self.vehicle)?;
        if self.obstacle != Shape::Point {
            writeln!(f, "obstacle {}", self.obstacle)?;
        }
        writeln!(f, "trajectory")?;
        for piece in &self.pieces {
            writeln!(f, "    {piece}")?;
        }
        Ok(())
    }
}
