//! Semantic checks of a parsed [`Spec`]: names, assumptions, shapes, domains (pieces may
//! overlap: their regions are united).
//!
//! Constants are decided by the workspace's one decider ([`corners_expr::compare`], the same
//! the generator uses: exact rationals, sound enclosures, exact algebra at ties); a tie it
//! cannot settle counts as zero for degeneracy checks and as undecided elsewhere. Symbolic
//! quantities are decided by `corners_expr::Assumptions::sign` and are accepted when it
//! cannot decide.

use crate::error::{Loc, SpecError};
use crate::spec::{Piece, Shape, Span, Spec};
use crate::util::{compare, decide, Decision};
use corners_expr::{Assumptions, Expr, Formula, Rel};
use std::cmp::Ordering;
use std::collections::BTreeSet;

/// Everything a check needs: where to locate its error, the parameters' names and what their
/// assumptions give.
struct Ctx<'a> {
    file: &'a str,
    src: &'a str,
    names: BTreeSet<String>,
    asm: Assumptions,
}

impl Ctx<'_> {
    /// The location of `span`.
    fn loc(&self, span: Span) -> Loc {
        Loc::of_span(self.file, self.src, span)
    }

    /// The location of the token `name` inside `span`, else of `span`.
    fn token(&self, span: Span, name: &str) -> Loc {
        match crate::util::find_token(self.src, span.start, self.line_end(span), name) {
            Some((s, e)) => Loc::of(self.file, self.src, s, e),
            None => self.loc(span),
        }
    }

    /// The end of the line of `span`.
    fn line_end(&self, span: Span) -> usize {
        let s = span.start.min(self.src.len());
        if !self.src.is_char_boundary(s) {
            return s;
        }
        self.src[s..].find('\n').map_or(self.src.len(), |k| s + k)
    }
}

/// The assumptions the checks decide signs under: the parameters' bounds by constants
/// (`c > 0`, `theta < pi/2`). Relations between parameters (`b < p`) are left out: sign
/// determination through chains of them is too slow for a parser (seconds on the Dubins
/// path), and leaving facts out only makes more questions undecided, which the checks accept.
pub(crate) fn assumptions(spec: &Spec) -> Assumptions {
    let mut a = Assumptions::new();
    for p in &spec.params {
        for f in &p.assumptions {
            if let Formula::Rel(l, _, r) = f {
                if l.free_symbols().len() + r.free_symbols().len() == 1 {
                    a.assume(f.clone());
                }
            }
        }
    }
    a
}

/// Run every check on `spec`.
pub(crate) fn check(spec: &Spec) -> Result<(), SpecError> {
    let cx = Ctx {
        file: &spec.origin.file,
        src: &spec.origin.source,
        names: spec.params.iter().map(|p| p.name.clone()).collect(),
        asm: assumptions(spec),
    };
    check_params(spec, &cx)?;
    check_shape(&spec.vehicle, "vehicle", spec.origin.vehicle, &cx)?;
    check_shape(&spec.obstacle, "obstacle", spec.origin.obstacle, &cx)?;
    for (k, piece) in spec.pieces.iter().enumerate() {
        let domain = spec.origin.domains.get(k).copied().unwrap_or(piece.span);
        // Pieces may share endpoints or overlap: the unsafe region of a union of curves is
        // the union of their regions (DESIGN.md, "Trajectories").
        check_piece(piece, domain, &cx)?;
    }
    Ok(())
}

/// A hint for names that look like attempts at special values.
fn hint(name: &str) -> String {
    match name {
        "nan" | "inf" | "NaN" | "Inf" | "infinity" => {
            "; numbers are exact, there is no NaN or infinity".into()
        }
        "e" => "; write `exp(1)` for Euler's number".into(),
        "x" | "y" => "; the coordinates may appear only in trajectory pieces".into(),
        _ => "; declare it with `param`".into(),
    }
}

/// Names, undefined constants and contradictions of the parameters' assumptions.
fn check_params(spec: &Spec, cx: &Ctx<'_>) -> Result<(), SpecError> {
    let mut known = BTreeSet::new();
    for p in &spec.params {
        known.insert(p.name.clone());
        for f in &p.assumptions {
            let used = f.free_symbols();
            if let Some(bad) = used.iter().find(|s| !known.contains(*s)) {
                let later = spec.params.iter().any(|q| &q.name == bad);
                let h = if later {
                    "; a parameter's assumptions may use only parameters declared before it".into()
                } else {
                    hint(bad)
                };
                return Err(SpecError::UnknownName {
                    loc: cx.token(p.span, bad),
                    name: bad.clone(),
                    hint: h,
                });
            }
            defined_formula(f, p.span, cx)?;
        }
        contradiction(p, cx)?;
    }
    Ok(())
}

/// Reject `param a > 1, a < 0`: two bounds on the bare name that no value satisfies.
fn contradiction(p: &crate::spec::Param, cx: &Ctx<'_>) -> Result<(), SpecError> {
    let me = Expr::sym(&p.name);
    let asm = Assumptions::new();
    let mut lower: Vec<(&Formula, &Expr, bool)> = Vec::new();
    let mut upper: Vec<(&Formula, &Expr, bool)> = Vec::new();
    for f in &p.assumptions {
        if let Formula::False = f {
            return Err(SpecError::Contradiction {
                loc: cx.loc(p.span),
                name: p.name.clone(),
                detail: "an assumption is false".into(),
            });
        }
        let Some((r, v)) = f.relation_of(&me) else {
            continue;
        };
        match r {
            Rel::Gt => lower.push((f, v, true)),
            Rel::Ge => lower.push((f, v, false)),
            Rel::Lt => upper.push((f, v, true)),
            Rel::Le => upper.push((f, v, false)),
            Rel::Eq => {
                lower.push((f, v, false));
                upper.push((f, v, false));
            }
            Rel::Ne => {}
        }
    }
    for (fl, lo, ls) in &lower {
        for (fu, hi, us) in &upper {
            let empty = match compare(hi, lo, &asm) {
                Some(Ordering::Less) => true,
                Some(Ordering::Equal) => *ls || *us,
                _ => false,
            };
            if empty {
                let detail = if fl == fu {
                    format!("`{fl}`")
                } else {
                    format!("`{fl}` and `{fu}`")
                };
                return Err(SpecError::Contradiction {
                    loc: cx.loc(p.span),
                    name: p.name.clone(),
                    detail,
                });
            }
        }
    }
    Ok(())
}

/// Reject constants with no real value (`sqrt(-1)`, `log(0)`) inside `e`.
fn defined(e: &Expr, span: Span, cx: &Ctx<'_>) -> Result<(), SpecError> {
    if e.is_constant() {
        let empty: [(&str, f64); 0] = [];
        return match e.eval(&empty) {
            Ok(v) if v.is_finite() => Ok(()),
            _ if crate::util::beyond_f64(e).is_some() => Err(SpecError::OutOfRange {
                loc: cx.loc(span),
                value: crate::util::beyond_f64(e).unwrap_or_default(),
            }),
            _ => Err(SpecError::Undefined {
                loc: cx.loc(span),
                detail: format!("`{e}` has no real value"),
            }),
        };
    }
    match e {
        Expr::Num(_) | Expr::Pi | Expr::Sym(_) => Ok(()),
        Expr::Add(ts) | Expr::Mul(ts) => ts.iter().try_for_each(|t| defined(t, span, cx)),
        Expr::Pow(b, x) => {
            defined(b, span, cx)?;
            defined(x, span, cx)
        }
        Expr::Func(_, a) => defined(a, span, cx),
        Expr::Piecewise(bs) => bs.iter().try_for_each(|(v, c)| {
            defined(v, span, cx)?;
            defined_formula(c, span, cx)
        }),
        // Not written in specs; its coefficients are what must be defined.
        Expr::Root { coeffs, .. } => coeffs.iter().try_for_each(|c| defined(c, span, cx)),
    }
}

/// [`defined`] for every expression of `f`.
fn defined_formula(f: &Formula, span: Span, cx: &Ctx<'_>) -> Result<(), SpecError> {
    match f {
        Formula::True | Formula::False => Ok(()),
        Formula::Rel(a, _, b) => {
            defined(a, span, cx)?;
            defined(b, span, cx)
        }
        Formula::And(ps) | Formula::Or(ps) => {
            ps.iter().try_for_each(|p| defined_formula(p, span, cx))
        }
        Formula::Not(p) => defined_formula(p, span, cx),
    }
}

/// Only parameters in `e`; error at its first other name.
fn only_params(e: &Expr, span: Span, cx: &Ctx<'_>) -> Result<(), SpecError> {
    if let Some(bad) = e.free_symbols().into_iter().find(|s| !cx.names.contains(s)) {
        return Err(SpecError::UnknownName {
            loc: cx.token(span, &bad),
            hint: hint(&bad),
            name: bad,
        });
    }
    defined(e, span, cx)
}

/// Require `e > 0` unless it is undecidable.
fn positive(e: &Expr, what: &str, span: Span, cx: &Ctx<'_>) -> Result<(), SpecError> {
    let bad = match decide(e, &cx.asm) {
        Decision::Exact(o) => o != Ordering::Greater,
        Decision::Tiny => true,
        Decision::Unknown => false,
    };
    if bad {
        return Err(SpecError::NonPositiveSize {
            loc: cx.loc(span),
            what: what.into(),
            value: e.to_string(),
        });
    }
    Ok(())
}

/// Names, sizes and polygon validity of a shape.
fn check_shape(shape: &Shape, role: &str, span: Span, cx: &Ctx<'_>) -> Result<(), SpecError> {
    match shape {
        Shape::Point => Ok(()),
        Shape::Rectangle { w, h } => {
            only_params(w, span, cx)?;
            only_params(h, span, cx)?;
            positive(w, &format!("the {role}'s width"), span, cx)?;
            positive(h, &format!("the {role}'s height"), span, cx)
        }
        Shape::Regular { n, r } => {
            if *n < 3 || *n > crate::syntax::MAX_REGULAR_SIDES {
                return Err(SpecError::BadVertexCount {
                    loc: cx.loc(span),
                    n: n.to_string(),
                });
            }
            only_params(r, span, cx)?;
            positive(r, &format!("the {role}'s circumradius"), span, cx)
        }
        Shape::Polygon(vs) => {
            for (x, y) in vs {
                only_params(x, span, cx)?;
                only_params(y, span, cx)?;
            }
            polygon(vs, &cx.asm).map_err(|detail| SpecError::BadPolygon {
                loc: cx.loc(span),
                detail,
            })
        }
    }
}

/// The cross product `(b - a) x (c - a)`.
pub(crate) fn cross(a: &(Expr, Expr), b: &(Expr, Expr), c: &(Expr, Expr)) -> Expr {
    let (ux, uy) = (b.0.clone() - a.0.clone(), b.1.clone() - a.1.clone());
    let (vx, vy) = (c.0.clone() - a.0.clone(), c.1.clone() - a.1.clone());
    ux * vy - uy * vx
}

/// How the polygon errors number vertices.
const NUMBERED: &str = "; vertices are numbered from 1 in the order written";

/// Why `vs` is not a strictly convex polygon, when that is decidable.
fn polygon(vs: &[(Expr, Expr)], asm: &Assumptions) -> Result<(), String> {
    let n = vs.len();
    if n < 3 {
        return Err(format!(
            "a polygon needs at least 3 vertices, this one has {n}"
        ));
    }
    let approx_note = " (as far as exact algebra and enclosures to hundreds of bits tell)";
    for i in 0..n {
        for j in i + 1..n {
            let dx = decide(&(vs[i].0.clone() - vs[j].0.clone()), asm);
            let dy = decide(&(vs[i].1.clone() - vs[j].1.clone()), asm);
            let zero = |d: Decision| matches!(d, Decision::Exact(Ordering::Equal) | Decision::Tiny);
            if zero(dx) && zero(dy) {
                let note = if matches!((dx, dy), (Decision::Exact(_), Decision::Exact(_))) {
                    ""
                } else {
                    approx_note
                };
                return Err(format!(
                    "vertices {} and {} are the same point{note}{NUMBERED}",
                    i + 1,
                    j + 1
                ));
            }
        }
    }
    // Orientation from twice the signed area.
    let mut area = Expr::zero();
    for i in 0..n {
        let (a, b) = (&vs[i], &vs[(i + 1) % n]);
        area = area + a.0.clone() * b.1.clone() - b.0.clone() * a.1.clone();
    }
    let orientation = match decide(&area, asm) {
        Decision::Exact(o) => Some(o),
        _ => None,
    };
    for i in 0..n {
        let (a, b) = (&vs[i], &vs[(i + 1) % n]);
        for (k, c) in vs.iter().enumerate() {
            if k == i || k == (i + 1) % n {
                continue;
            }
            let side = decide(&cross(a, b, c), asm);
            let (o, exact) = match side {
                Decision::Exact(o) => (o, true),
                Decision::Tiny => (Ordering::Equal, false),
                Decision::Unknown => continue,
            };
            let note = if exact { "" } else { approx_note };
            if o == Ordering::Equal {
                return Err(format!(
                    "vertices {}, {} and {} are collinear{note}{NUMBERED}",
                    i + 1,
                    (i + 1) % n + 1,
                    k + 1
                ));
            }
            if orientation.is_some_and(|w| w != o) {
                return Err(format!(
                    "it is not convex: vertex {} lies on the wrong side of the edge from vertex {} to vertex {}{note}{NUMBERED}",
                    k + 1,
                    i + 1,
                    (i + 1) % n + 1
                ));
            }
        }
    }
    Ok(())
}

/// Names of a piece and emptiness of its domain.
fn check_piece(piece: &Piece, domain: Span, cx: &Ctx<'_>) -> Result<(), SpecError> {
    let var = piece.var.name();
    let dep = piece.var.other().name();
    let used = piece.f.free_symbols();
    if used.contains(dep) {
        return Err(SpecError::WrongVariable {
            loc: cx.token(piece.span_after_eq(), dep),
            dep: dep.into(),
            var: var.into(),
        });
    }
    if let Some(bad) = used.into_iter().find(|s| !cx.names.contains(s) && s != var) {
        return Err(SpecError::UnknownName {
            loc: cx.token(piece.span, &bad),
            hint: hint(&bad),
            name: bad,
        });
    }
    defined(&piece.f, piece.span, cx)?;
    for b in [&piece.lo, &piece.hi].into_iter().flatten() {
        only_params(&b.value, domain, cx)?;
    }
    if let (Some(lo), Some(hi)) = (&piece.lo, &piece.hi) {
        let detail = match compare(&hi.value, &lo.value, &cx.asm) {
            Some(Ordering::Less) => Some(format!(
                "the lower bound {} is above the upper bound {}",
                lo.value, hi.value
            )),
            Some(Ordering::Equal) if !(lo.inclusive && hi.inclusive) => {
                Some(format!("both bounds are {} and one excludes it", lo.value))
            }
            Some(Ordering::Equal) => Some(format!(
                "the domain is the single point {var} = {}",
                lo.value
            )),
            _ => None,
        };
        if let Some(detail) = detail {
            return Err(SpecError::EmptyDomain {
                loc: cx.loc(domain),
                detail,
            });
        }
    }
    Ok(())
}

impl Piece {
    /// The span of the piece from its dependent variable on (used to point at a wrong name in
    /// the right-hand side rather than at the left-hand side).
    fn span_after_eq(&self) -> Span {
        Span {
            start: self.span.start + 1,
            ..self.span
        }
    }
}
