//! Splitting a formula at its own breakpoints, so that every query is free of `ite`.
//!
//! A generated formula's `piecewise` guards compare one obstacle coordinate with a constant
//! (`xo <= 4`, `xo >= 5*sqrt(3) - 1`). Ordered exactly ([`compare`]), these constants
//! `b_1 < ... < b_n` cut the line into the open cells `(b_i, b_(i+1))` and the points `b_i`;
//! on each cell every such guard has one truth value, so each `piecewise` resolves to one
//! branch ([`resolve`]) and the query over that cell needs no `ite`. The cells cover the line
//! exactly, so the queries over all cells together say what the one query would have said.
//! A guard whose constant cannot be ordered exactly with the others stays unresolved (its
//! `piecewise` is encoded as an `ite` chain, still exact).

use crate::expr::compare::{compare, decide};
use crate::expr::{Expr, Formula, Rational};
use std::cmp::Ordering;
use std::fmt;

/// A cell of the split coordinate: an open interval (an end `None` is infinite) or a point.
#[derive(Clone, Debug, PartialEq)]
pub(super) enum Cell {
    /// The whole line (no breakpoints).
    Line,
    /// `lo < var < hi`.
    Open(Option<Expr>, Option<Expr>),
    /// `var = at`.
    Point(Expr),
}

/// The split: the coordinate, its breakpoints (every constant a guard compares it with, and
/// ordered exactly), and a value inside each cell where the guards are decided.
pub(super) struct Split {
    /// The split coordinate (`xo` or `yo`).
    pub var: String,
    /// Constants that are breakpoints or equal to one (their guards resolve).
    known: Vec<Expr>,
    /// The cells, each with its exact representative value.
    pub cells: Vec<(Cell, Expr)>,
}

impl fmt::Display for Cell {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Cell::Line => write!(f, "every VAR"),
            Cell::Open(lo, hi) => {
                if let Some(lo) = lo {
                    write!(f, "{lo} < ")?;
                }
                write!(f, "VAR")?;
                if let Some(hi) = hi {
                    write!(f, " < {hi}")?;
                }
                Ok(())
            }
            Cell::Point(b) => write!(f, "VAR = {b}"),
        }
    }
}

impl Cell {
    /// `2 < xo < 4`, `xo = 4`.
    pub fn describe(&self, var: &str) -> String {
        self.to_string().replace("VAR", var)
    }
}

/// `(constant, symbol)` of an atom `var REL c` or `c REL var`.
fn breakpoint<'a>(a: &'a Expr, b: &'a Expr, var: &str) -> Option<&'a Expr> {
    match (a, b) {
        (Expr::Sym(s), c) | (c, Expr::Sym(s)) if s == var && c.is_constant() => Some(c),
        _ => None,
    }
}

fn guard_constants(f: &Formula, var: &str, out: &mut Vec<Expr>) {
    match f {
        Formula::Rel(a, _, b) => {
            if let Some(c) = breakpoint(a, b, var) {
                out.push(c.clone());
            }
        }
        Formula::And(ps) | Formula::Or(ps) => ps.iter().for_each(|p| guard_constants(p, var, out)),
        Formula::Not(p) => guard_constants(p, var, out),
        Formula::True | Formula::False => {}
    }
}

/// The constants `var` is compared with in the guards of every `piecewise` of `f`.
fn piecewise_guards_f(f: &Formula, var: &str, out: &mut Vec<Expr>) {
    match f {
        Formula::Rel(a, _, b) => {
            piecewise_guards(a, var, out);
            piecewise_guards(b, var, out);
        }
        Formula::And(ps) | Formula::Or(ps) => {
            ps.iter().for_each(|p| piecewise_guards_f(p, var, out))
        }
        Formula::Not(p) => piecewise_guards_f(p, var, out),
        Formula::True | Formula::False => {}
    }
}

fn piecewise_guards(e: &Expr, var: &str, out: &mut Vec<Expr>) {
    match e {
        Expr::Piecewise(bs) => {
            for (v, c) in bs {
                guard_constants(c, var, out);
                piecewise_guards(v, var, out);
                piecewise_guards_f(c, var, out);
            }
        }
        Expr::Add(ts) | Expr::Mul(ts) => ts.iter().for_each(|t| piecewise_guards(t, var, out)),
        Expr::Pow(b, x) => {
            piecewise_guards(b, var, out);
            piecewise_guards(x, var, out);
        }
        Expr::Func(_, a) => piecewise_guards(a, var, out),
        Expr::Root { coeffs, .. } => coeffs.iter().for_each(|c| piecewise_guards(c, var, out)),
        Expr::Num(_) | Expr::Pi | Expr::Sym(_) => {}
    }
}

/// `e`'s finite `f64` value, if it has one (no symbols).
pub(super) fn value(e: &Expr) -> Option<f64> {
    e.eval(&[] as &[(&str, f64)]).ok().filter(|v| v.is_finite())
}

/// A rational strictly between `lo` and `hi` (either may be infinite), shown exactly.
pub(super) fn between(lo: Option<&Expr>, hi: Option<&Expr>) -> Option<Expr> {
    let m = match (lo.map(value), hi.map(value)) {
        (Some(Some(a)), Some(Some(b))) => a + (b - a) / 2.0,
        (Some(Some(a)), None) => a.abs().max(1.0).mul_add(1.0, a),
        (None, Some(Some(b))) => b - b.abs().max(1.0),
        (None, None) => 0.0,
        _ => return None,
    };
    let m = Expr::num(Rational::from_float(m)?);
    let below = |b: &Expr| compare(b, &m) == Some(Ordering::Less);
    let above = |b: &Expr| compare(&m, b) == Some(Ordering::Less);
    (lo.is_none_or(below) && hi.is_none_or(above)).then_some(m)
}

impl Split {
    /// The split of `f` along `var`, from its `piecewise` guards (one cell, the whole line, when
    /// it has none).
    pub fn of(f: &Formula, var: &str) -> Split {
        let mut found = Vec::new();
        piecewise_guards_f(f, var, &mut found);
        let mut known: Vec<Expr> = Vec::new();
        let mut points: Vec<Expr> = Vec::new();
        for c in found {
            if known.contains(&c) {
                continue;
            }
            let order: Option<Vec<Ordering>> = points.iter().map(|p| compare(&c, p)).collect();
            match order {
                // Equal to a breakpoint: its guards resolve like that breakpoint's.
                Some(o) if o.contains(&Ordering::Equal) => known.push(c),
                Some(_) if value(&c).is_some() => {
                    known.push(c.clone());
                    points.push(c);
                }
                // Not ordered exactly against every breakpoint: its guards stay `ite`.
                _ => {}
            }
        }
        points.sort_by(|a, b| compare(a, b).unwrap_or(Ordering::Equal));
        let mut cells = Vec::new();
        if points.is_empty() {
            cells.push((Cell::Line, Expr::int(0)));
        }
        for i in 0..=points.len() {
            if points.is_empty() {
                break;
            }
            let lo = i.checked_sub(1).map(|j| points[j].clone());
            let hi = points.get(i).cloned();
            match between(lo.as_ref(), hi.as_ref()) {
                Some(m) => cells.push((Cell::Open(lo, hi), m)),
                // No rational found (cannot happen between distinct ordered constants with
                // f64 values apart; kept unresolved otherwise): the cell, guards as `ite`.
                None => cells.push((Cell::Open(lo, hi), Expr::sym(var))),
            }
            if let Some(b) = points.get(i) {
                cells.push((Cell::Point(b.clone()), b.clone()));
            }
        }
        Split {
            var: var.to_string(),
            known,
            cells,
        }
    }

    /// `f` on the cell whose representative is `at`: each `piecewise` replaced by the branch
    /// that applies on the whole cell, where every guard before it is decided.
    pub fn resolve(&self, f: &Formula, at: &Expr) -> Formula {
        resolve_f(f, &self.var, &self.known, at)
    }
}

/// Whether the guard `g` holds on the cell of `at` (`None`: not decided on the whole cell).
fn truth(g: &Formula, var: &str, known: &[Expr], at: &Expr) -> Option<bool> {
    g.decide_with(&mut |a, r, b| {
        let c = breakpoint(a, b, var)?;
        if !known.contains(c) || at.contains_symbol(var) {
            return None;
        }
        decide(&Formula::Rel(a.subs(var, at), r, b.subs(var, at)))
    })
}

fn resolve_f(f: &Formula, var: &str, known: &[Expr], at: &Expr) -> Formula {
    match f {
        Formula::Rel(a, r, b) => Formula::Rel(
            resolve_e(a, var, known, at),
            *r,
            resolve_e(b, var, known, at),
        ),
        Formula::And(ps) => Formula::and(ps.iter().map(|p| resolve_f(p, var, known, at))),
        Formula::Or(ps) => Formula::or(ps.iter().map(|p| resolve_f(p, var, known, at))),
        Formula::Not(p) => Formula::Not(Box::new(resolve_f(p, var, known, at))),
        Formula::True | Formula::False => f.clone(),
    }
}

fn resolve_e(e: &Expr, var: &str, known: &[Expr], at: &Expr) -> Expr {
    let go = |x: &Expr| resolve_e(x, var, known, at);
    match e {
        Expr::Piecewise(bs) => {
            let mut rest = Vec::new();
            for (v, c) in bs {
                match (rest.is_empty(), truth(c, var, known, at)) {
                    // Never taken on this cell.
                    (_, Some(false)) => {}
                    // Every branch before it is never taken: it is the value.
                    (true, Some(true)) => return go(v),
                    (_, _) => rest.push((go(v), resolve_f(c, var, known, at))),
                }
            }
            // Undecided guards stay a piecewise (empty: undefined on the cell).
            Expr::Piecewise(rest)
        }
        Expr::Add(ts) => Expr::Add(ts.iter().map(go).collect()),
        Expr::Mul(ts) => Expr::Mul(ts.iter().map(go).collect()),
        Expr::Pow(b, x) => Expr::Pow(Box::new(go(b)), Box::new(go(x))),
        Expr::Func(func, a) => Expr::Func(*func, Box::new(go(a))),
        Expr::Root { .. } | Expr::Num(_) | Expr::Pi | Expr::Sym(_) => e.clone(),
    }
}

/// The coordinate to split along: the one the formula's `piecewise` guards compare most
/// often with a constant (`xo` for `y = f(x)` trajectories, `yo` for `x = f(y)`).
pub(super) fn split_var(f: &Formula) -> &'static str {
    let count = |v: &str| {
        let mut found = Vec::new();
        piecewise_guards_f(f, v, &mut found);
        found.len()
    };
    if count("yo") > count("xo") {
        "yo"
    } else {
        "xo"
    }
}
