//! Small tree utilities over `corners_expr`: free symbols, substitution, numeric decisions.

use crate::syntax::checked_pow;
use corners_expr::{Assumptions, Expr, Formula, Sign};
use std::cmp::Ordering;
use std::collections::{BTreeSet, HashMap};

/// Collect the symbols of `e` into `out`.
pub(crate) fn symbols(e: &Expr, out: &mut BTreeSet<String>) {
    match e {
        Expr::Num(_) | Expr::Pi => {}
        Expr::Sym(s) => {
            out.insert(s.clone());
        }
        Expr::Add(ts) | Expr::Mul(ts) => ts.iter().for_each(|t| symbols(t, out)),
        Expr::Pow(b, x) => {
            symbols(b, out);
            symbols(x, out);
        }
        Expr::Func(_, a) => symbols(a, out),
        Expr::Piecewise(bs) => {
            for (v, c) in bs {
                symbols(v, out);
                formula_symbols(c, out);
            }
        }
        Expr::Root { coeffs, .. } => coeffs.iter().for_each(|c| symbols(c, out)),
    }
}

/// Collect the symbols of `f` into `out`.
pub(crate) fn formula_symbols(f: &Formula, out: &mut BTreeSet<String>) {
    match f {
        Formula::True | Formula::False => {}
        Formula::Rel(a, _, b) => {
            symbols(a, out);
            symbols(b, out);
        }
        Formula::And(ps) | Formula::Or(ps) => ps.iter().for_each(|p| formula_symbols(p, out)),
        Formula::Not(p) => formula_symbols(p, out),
    }
}

/// The symbols of `e`.
pub(crate) fn symbol_set(e: &Expr) -> BTreeSet<String> {
    let mut s = BTreeSet::new();
    symbols(e, &mut s);
    s
}

/// `e` with every symbol in `map` replaced, rebuilt canonically (errors: division by zero,
/// powers too large).
pub(crate) fn subst(e: &Expr, map: &HashMap<String, Expr>) -> Result<Expr, String> {
    Ok(match e {
        Expr::Num(_) | Expr::Pi => e.clone(),
        Expr::Sym(s) => map.get(s).cloned().unwrap_or_else(|| e.clone()),
        Expr::Add(ts) => Expr::add_all(
            ts.iter()
                .map(|t| subst(t, map))
                .collect::<Result<Vec<_>, _>>()?,
        ),
        Expr::Mul(ts) => Expr::mul_all(
            ts.iter()
                .map(|t| subst(t, map))
                .collect::<Result<Vec<_>, _>>()?,
        ),
        Expr::Pow(b, x) => checked_pow(subst(b, map)?, subst(x, map)?)?,
        Expr::Func(f, a) => subst(a, map)?.apply(*f),
        Expr::Piecewise(bs) => Expr::Piecewise(
            bs.iter()
                .map(|(v, c)| Ok((subst(v, map)?, subst_formula(c, map)?)))
                .collect::<Result<Vec<_>, String>>()?,
        ),
        Expr::Root { coeffs, index } => Expr::root(
            coeffs
                .iter()
                .map(|c| subst(c, map))
                .collect::<Result<Vec<_>, _>>()?,
            *index,
        ),
    })
}

/// `f` with every symbol in `map` replaced.
pub(crate) fn subst_formula(f: &Formula, map: &HashMap<String, Expr>) -> Result<Formula, String> {
    Ok(match f {
        Formula::True | Formula::False => f.clone(),
        Formula::Rel(a, r, b) => Formula::rel(subst(a, map)?, *r, subst(b, map)?),
        Formula::And(ps) => Formula::and(
            ps.iter()
                .map(|p| subst_formula(p, map))
                .collect::<Result<Vec<_>, _>>()?,
        ),
        Formula::Or(ps) => Formula::or(
            ps.iter()
                .map(|p| subst_formula(p, map))
                .collect::<Result<Vec<_>, _>>()?,
        ),
        Formula::Not(p) => subst_formula(p, map)?.not(),
    })
}

/// How the sign of an expression was decided.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Decision {
    /// Exactly (rational arithmetic, or the assumptions).
    Exact(Ordering),
    /// In floating point, with a margin of [`MARGIN`] (irrational constants such as `sqrt(3)`).
    Approx(Ordering),
    /// A constant within [`MARGIN`] of zero whose exact sign was not established.
    Tiny,
    /// Not decidable (free symbols the assumptions do not settle).
    Unknown,
}

/// The floating-point margin below which a constant is not trusted to be non-zero.
pub(crate) const MARGIN: f64 = 1e-9;

/// The sign of `e` compared with zero.
pub(crate) fn decide(e: &Expr, asm: &Assumptions) -> Decision {
    if let Some(q) = e.as_rational() {
        return Decision::Exact(q.cmp(&num_traits::Zero::zero()));
    }
    if symbol_set(e).is_empty() {
        let empty: [(&str, f64); 0] = [];
        return match e.eval(&empty) {
            Ok(v) if v.is_finite() && v.abs() > MARGIN => {
                Decision::Approx(v.partial_cmp(&0.0).unwrap_or(Ordering::Equal))
            }
            Ok(v) if v.is_finite() => Decision::Tiny,
            _ => Decision::Unknown,
        };
    }
    // `Assumptions::sign` can be slow on large expressions (trigonometric differences of the
    // Dubins path take seconds); beyond this size the answer is "undecided", which every
    // check treats as acceptance, never as a proof.
    if node_count(e) > MAX_SIGN_NODES {
        return Decision::Unknown;
    }
    match asm.sign(e) {
        Sign::Positive => Decision::Exact(Ordering::Greater),
        Sign::Negative => Decision::Exact(Ordering::Less),
        Sign::Zero => Decision::Exact(Ordering::Equal),
        _ => Decision::Unknown,
    }
}

/// The largest expression handed to `Assumptions::sign`, in nodes.
const MAX_SIGN_NODES: usize = 12;

/// The number of nodes of `e`.
fn node_count(e: &Expr) -> usize {
    1 + match e {
        Expr::Num(_) | Expr::Pi | Expr::Sym(_) => 0,
        Expr::Add(ts) | Expr::Mul(ts) => ts.iter().map(node_count).sum(),
        Expr::Pow(b, x) => node_count(b) + node_count(x),
        Expr::Func(_, a) => node_count(a),
        Expr::Piecewise(bs) => bs.iter().map(|(v, _)| node_count(v) + 1).sum(),
        Expr::Root { coeffs, .. } => coeffs.iter().map(node_count).sum(),
    }
}

/// `a` compared with `b`, when decidable (a tiny difference counts as undecided).
pub(crate) fn compare(a: &Expr, b: &Expr, asm: &Assumptions) -> Option<Ordering> {
    match decide(&(a.clone() - b.clone()), asm) {
        Decision::Exact(o) | Decision::Approx(o) => Some(o),
        Decision::Tiny | Decision::Unknown => None,
    }
}

/// The byte range of the first identifier token `name` in `src[from..to]`.
pub(crate) fn find_token(src: &str, from: usize, to: usize, name: &str) -> Option<(usize, usize)> {
    let to = to.min(src.len());
    if from >= to || !src.is_char_boundary(from) || !src.is_char_boundary(to) {
        return None;
    }
    let text = &src[from..to];
    let is_id = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut i = 0;
    while let Some(k) = text[i..].find(name) {
        let s = i + k;
        let e = s + name.len();
        let before = text[..s].chars().next_back().is_some_and(is_id);
        let after = text[e..].chars().next().is_some_and(is_id);
        if !before && !after {
            return Some((from + s, from + e));
        }
        i = e;
    }
    None
}
