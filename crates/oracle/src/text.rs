//! Printing instances as .corners text (our own printer: reproducible failure reports).

use crate::curve::ratio_parts;
use corners_expr::Expr;
use corners_lang::{Shape, Spec};
use std::fmt::Write as _;

/// An expression in the spec language's syntax, fully parenthesised.
pub fn expr_text(e: &Expr) -> String {
    match e {
        Expr::Num(q) => {
            let s = q.to_string();
            if s.starts_with('-') || s.contains('/') {
                format!("({s})")
            } else {
                s
            }
        }
        Expr::Pi => "pi".into(),
        Expr::Sym(s) => s.clone(),
        Expr::Add(ts) => format!(
            "({})",
            ts.iter().map(expr_text).collect::<Vec<_>>().join(" + ")
        ),
        Expr::Mul(fs) => format!(
            "({})",
            fs.iter().map(expr_text).collect::<Vec<_>>().join(" * ")
        ),
        Expr::Pow(b, x) => match ratio_parts(x) {
            Some((1, 2)) => format!("sqrt({})", expr_text(b)),
            Some((-1, 2)) => format!("(1/sqrt({}))", expr_text(b)),
            Some((n, 1)) if n < 0 => format!("(1/{}^{})", expr_text(b), -n),
            _ => format!("({}^{})", expr_text(b), expr_text(x)),
        },
        Expr::Func(f, a) => format!("{}({})", f.name(), expr_text(a)),
        Expr::Piecewise(bs) => format!("piecewise{bs:?}"),
        Expr::Root { coeffs, index } => format!("root_{index}{coeffs:?}"),
    }
}

fn shape_text(s: &Shape) -> String {
    match s {
        Shape::Point => "point".into(),
        Shape::Rectangle { w, h } => format!("rectangle({}, {})", expr_text(w), expr_text(h)),
        Shape::Regular { n, r } => format!("regular({n}, {})", expr_text(r)),
        Shape::Polygon(vs) => format!(
            "polygon({})",
            vs.iter()
                .map(|(x, y)| format!("({}, {})", expr_text(x), expr_text(y)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The spec as `.corners` text.
pub fn spec_text(spec: &Spec) -> String {
    let mut out = String::new();
    for p in &spec.params {
        let _ = writeln!(out, "param {}  # assumptions: {:?}", p.name, p.assumptions);
    }
    let _ = writeln!(out, "vehicle {}", shape_text(&spec.vehicle));
    if spec.obstacle != Shape::Point {
        let _ = writeln!(out, "obstacle {}", shape_text(&spec.obstacle));
    }
    let _ = writeln!(out, "trajectory");
    for p in &spec.pieces {
        let v = p.var.name();
        let dep = p.var.other().name();
        let cond = match (&p.lo, &p.hi) {
            (Some(l), Some(h)) => format!(
                "{} {} {v} {} {}",
                expr_text(&l.value),
                if l.inclusive { "<=" } else { "<" },
                if h.inclusive { "<=" } else { "<" },
                expr_text(&h.value)
            ),
            (Some(l), None) => format!(
                "{v} {} {}",
                if l.inclusive { ">=" } else { ">" },
                expr_text(&l.value)
            ),
            (None, Some(h)) => format!(
                "{v} {} {}",
                if h.inclusive { "<=" } else { "<" },
                expr_text(&h.value)
            ),
            (None, None) => format!("{v} = {v}"),
        };
        let _ = writeln!(out, "    {dep} = {} for {cond}", expr_text(&p.f));
    }
    out
}
