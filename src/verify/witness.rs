//! Completeness by explicit witnesses: a quantifier-free query tried before the quantified one.
//!
//! Completeness over a cell is `formula(O) => exists k, t: hit_k(t, O)`. A quantifier-free
//! condition `W(O)`, a disjunction of *certificates* each of which implies the existential by
//! elementary mathematics, turns it into the existential query
//!
//! ```text
//! cell(O) and [ (formula(O) and not W(O))  or  (some piece is undefined somewhere on its domain) ]
//! ```
//!
//! (`QF_NRA`, z3's `qfnra-nlsat` like the soundness queries). `unsat` proves the cell: every
//! piece is defined, hence continuous, on its closed domain, and every point the formula calls
//! unsafe satisfies a certificate. The certificates, for a piece `k` in its local frame (`a` its
//! independent coordinate, `b` the other: `(x, y)` for `y = f(x)`, `(y, x)` for `x = f(y)`;
//! vertices `v_i = (a_i, b_i)` of the effective polygon `P`, the obstacle `(ao, bo)`):
//!
//! - **points**: `hit_k(e, O)` for a fixed `e` (a domain end, a transition point) or for a
//!   corner parameter `e = ao - a_i`: `e` is in the domain (part of `hit_k`), so `t = e` is
//!   the witness itself.
//! - **bands** (the intermediate value theorem): for `a_i != a_j` the segment
//!   `S(t) = c(t) + [v_i, v_j]` lies in `c(t) + P` (a chord of a convex polygon); it meets the
//!   line `a = ao` exactly for `t` in `T = [ao - max(a_i, a_j), ao - min(a_i, a_j)]`, at the
//!   height `s(t) = f(t) + b_i + (ao - t - a_i) (b_j - b_i) / (a_j - a_i)`, continuous where `f`
//!   is. If `e1`, `e2` are both in `dom_k` and in `T` (two intervals, so is every `t` between
//!   them) and `bo` lies between `s(e1)` and `s(e2)`, some `t` between them has `s(t) = bo`:
//!   `O` is on `S(t)`, inside `c(t) + P`, with `t` in the domain. The ends used are the corner
//!   parameters `ao - a_i`, `ao - a_j` (where `s` is the corner curve `f(ao - a_i) + b_i`) and
//!   the ends `p`, `q` of a sub-interval (the end chords).
//!
//! `f(e)` at a non-constant `e` is an auxiliary with its guarded definition (`r >= 0`,
//! `r^2 = 100 - e^2` where `100 - e^2 >= 0`); every certificate puts each of its `e` in the
//! domain, where the second disjunct of the query shows `f` defined (every even root's
//! argument `>= 0`, every divisor `!= 0`, no `piecewise`: [`Enc::guards`]), so each auxiliary a
//! certificate reads is the true value of `f(e)`. The certificates are sufficient, never
//! necessary: `unsat` proves the cell whatever candidates were chosen, and a model proves
//! nothing (a point outside `W` may still be reached). Such a model is never reported as a
//! false alarm: it is checked in exact arithmetic ([`super::confirm`]), and otherwise the
//! quantified query decides.
//!
//! Which candidates: by the active-corners exactness argument (the region swept over a
//! sub-interval between consecutive split points is the two end polygons and the band of the
//! active pair, whose section at `a = ao` runs between the corner curves and the end chords:
//! `crates/region/src/active_corners.rs`), the points at every split point, the corner points of
//! the active vertices and the bands of the active pairs cover the whole implicit region when
//! the transition points are right, so for a correct formula the query is `unsat`. A wrong
//! transition point or a wrong active pair only leaves it `sat` (the quantified query then
//! decides). The active pairs are read off the tangent in `f64` at a few samples of each
//! sub-interval (every pair when the piece or the polygon is symbolic), and certificates whose
//! `ao` range misses the cell are dropped: both choices change only how much `W` covers.

use super::cells::{value, Cell};
use super::encode::Enc;
use super::smt::{borrowed, cell_constraint, hit_formula, open_query, param_names, symbols};
use super::*;
use crate::expr::compare::{compare, decide};
use std::cmp::Ordering;

/// Piece `k` in its local frame: `a` its variable, `b` the other coordinate.
struct Local<'a> {
    k: usize,
    piece: &'a crate::lang::Piece,
    var: &'a str,
    /// The polygon's vertices `(a_i, b_i)`.
    verts: Vec<(Expr, Expr)>,
    /// `a_i` in `f64` (`None` when some vertex is symbolic).
    va: Option<Vec<f64>>,
    /// The obstacle `(ao, bo)`.
    ao: Expr,
    bo: Expr,
    /// `hit_k` in the piece's variable.
    hit: Formula,
    /// The parameters' assumptions (asserted in every query, so what they decide holds in
    /// every model).
    asm: crate::expr::Assumptions,
}

/// An end of a band certificate: the height `s(e)` and what puts `e` in `dom ∩ T`.
struct End {
    s: Expr,
    member: Vec<Formula>,
}

/// The parameters' assumptions, for deciding signs.
fn assumptions(spec: &Spec) -> crate::expr::Assumptions {
    let mut a = crate::expr::Assumptions::new();
    for p in &spec.params {
        p.assumptions.iter().for_each(|f| a.assume(f.clone()));
    }
    a
}

/// Whether `[lo, hi]` (either end infinite) meets the cell's range, with a margin (`f64` only
/// chooses candidates).
fn meets(range: Option<(f64, f64)>, lo: f64, hi: f64) -> bool {
    let Some((c0, c1)) = range else {
        return true;
    };
    let margin = 1e-6 * (1.0 + c0.abs().max(c1.abs()).min(1e12));
    !(lo > c1 + margin || hi < c0 - margin)
}

impl<'a> Local<'a> {
    fn new(spec: &'a Spec, region: &Region, k: usize) -> Local<'a> {
        let piece = &spec.pieces[k];
        let (x, y) = (Expr::sym("xo"), Expr::sym("yo"));
        let (verts, ao, bo): (Vec<_>, _, _) = match piece.var {
            Axis::X => (region.polygon.clone(), x, y),
            Axis::Y => (
                region
                    .polygon
                    .iter()
                    .map(|(a, b)| (b.clone(), a.clone()))
                    .collect(),
                y,
                x,
            ),
        };
        let va = verts.iter().map(|v| value(&v.0)).collect();
        Local {
            k,
            piece,
            var: piece.var.name(),
            verts,
            va,
            ao,
            bo,
            hit: hit_formula(spec, region, k, &piece.f),
            asm: assumptions(spec),
        }
    }

    /// The order of `a` and `b`, exactly or under the assumptions.
    fn order(&self, a: &Expr, b: &Expr) -> Option<Ordering> {
        compare(a, b).or_else(|| {
            let s = self.asm.sign(&(a.clone() - b.clone()).simplify());
            if s.is_positive() {
                Some(Ordering::Greater)
            } else if s.is_negative() {
                Some(Ordering::Less)
            } else if s == crate::expr::Sign::Zero {
                Some(Ordering::Equal)
            } else {
                None
            }
        })
    }

    /// `parts` as one conjunction, the parts the assumptions decide dropped or absorbing
    /// (`None`: one is false).
    fn conj(&self, parts: Vec<Formula>) -> Option<Formula> {
        let mut keep = Vec::new();
        for p in parts {
            let decided = if p.free_symbols().is_empty() {
                decide(&p)
            } else if p.free_symbols().iter().any(|s| s == "xo" || s == "yo") {
                None
            } else {
                self.asm.implies(&p)
            };
            match decided {
                Some(true) => continue,
                Some(false) => return None,
                None => keep.push(p),
            }
        }
        Some(Formula::and(keep))
    }

    /// `lo <= x <= hi` where `lo`, `hi` are `a`, `b` in some order.
    fn between(&self, x: &Expr, a: &Expr, b: &Expr) -> Vec<Formula> {
        let (lo, hi) = match self.order(a, b) {
            Some(Ordering::Greater) => (b, a),
            Some(_) => (a, b),
            None => {
                let p = ((x.clone() - a.clone()) * (x.clone() - b.clone())).simplify();
                return vec![Formula::rel(p, Rel::Le, Expr::zero())];
            }
        };
        vec![
            Formula::rel(lo.clone(), Rel::Le, x.clone()),
            Formula::rel(x.clone(), Rel::Le, hi.clone()),
        ]
    }

    fn f_at(&self, e: &Expr) -> Expr {
        self.piece.f.subs(self.var, e).simplify()
    }

    /// `e` in the piece's closed domain.
    fn dom(&self, e: &Expr) -> Vec<Formula> {
        let mut out = Vec::new();
        if let Some(b) = &self.piece.lo {
            out.push(Formula::rel(b.value.clone(), Rel::Le, e.clone()));
        }
        if let Some(b) = &self.piece.hi {
            out.push(Formula::rel(e.clone(), Rel::Le, b.value.clone()));
        }
        out
    }

    /// The corner parameter `ao - a_i`.
    fn corner(&self, i: usize) -> Expr {
        (self.ao.clone() - self.verts[i].0.clone()).simplify()
    }

    /// `hit_k(e, O)`.
    fn point(&self, e: &Expr) -> Formula {
        self.hit.subs(self.var, e).simplify()
    }

    /// The split points: the domain ends (`None`: infinite) and the transition points between.
    fn splits(&self, region: &Region) -> Vec<Option<Expr>> {
        let mut out = vec![self.piece.lo.as_ref().map(|b| b.value.clone())];
        out.extend(
            region
                .transition_points
                .iter()
                .filter(|tp| tp.piece == self.k)
                .map(|tp| Some(tp.t.clone())),
        );
        out.push(self.piece.hi.as_ref().map(|b| b.value.clone()));
        out
    }

    /// The active pairs `(upper, lower)` on `(p, q)`, read off the tangent at a few samples in
    /// `f64`; every pair of distinct vertices when that cannot be evaluated.
    fn active_pairs(&self, p: Option<&Expr>, q: Option<&Expr>) -> Vec<(usize, usize)> {
        let n = self.verts.len();
        let all = || {
            (0..n)
                .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
                .collect()
        };
        let vb: Option<Vec<f64>> = self.verts.iter().map(|v| value(&v.1)).collect();
        let (Some(va), Some(vb)) = (&self.va, vb) else {
            return self.active_pair_symbolic(p, q).unwrap_or_else(all);
        };
        let ends = (p.map(value), q.map(value));
        let samples: Vec<f64> = match ends {
            (Some(Some(a)), Some(Some(b))) => {
                (1..4).map(|k| a + (b - a) * k as f64 / 4.0).collect()
            }
            (Some(Some(a)), None) => (0..3).map(|k| a + 2f64.powi(k)).collect(),
            (None, Some(Some(b))) => (0..3).map(|k| b - 2f64.powi(k)).collect(),
            (None, None) => vec![-1.0, 0.0, 1.0],
            _ => return all(),
        };
        let df = self.piece.f.diff(self.var);
        let mut out = Vec::new();
        for t in samples {
            let Some(m) = df.eval(&[(self.var, t)]).ok().filter(|m| m.is_finite()) else {
                return all();
            };
            let h: Vec<f64> = (0..n).map(|i| vb[i] - m * va[i]).collect();
            let (hi, lo) = h
                .iter()
                .fold((f64::MIN, f64::MAX), |(a, b), &x| (a.max(x), b.min(x)));
            let tol = 1e-9 * (1.0 + hi.abs().max(lo.abs()));
            for u in (0..n).filter(|&i| h[i] >= hi - tol) {
                for l in (0..n).filter(|&i| h[i] <= lo + tol) {
                    let pair = (u.min(l), u.max(l));
                    if u != l && !out.contains(&pair) {
                        out.push(pair);
                    }
                }
            }
        }
        out
    }

    /// The active pair at one interior point of `(p, q)`, decided under the assumptions
    /// (`None` when they do not decide it).
    fn active_pair_symbolic(
        &self,
        p: Option<&Expr>,
        q: Option<&Expr>,
    ) -> Option<Vec<(usize, usize)>> {
        let t = match (p, q) {
            (Some(a), Some(b)) => (a.clone() + b.clone()) / Expr::int(2),
            (Some(a), None) => a.clone() + Expr::one(),
            (None, Some(b)) => b.clone() - Expr::one(),
            (None, None) => Expr::zero(),
        };
        let m = self.piece.f.diff(self.var).subs(self.var, &t).simplify();
        let h: Vec<Expr> = self
            .verts
            .iter()
            .map(|(a, b)| (b.clone() - m.clone() * a.clone()).simplify())
            .collect();
        let n = h.len();
        let extreme = |want: Ordering| {
            (0..n).find(|&i| {
                (0..n).all(|j| i == j || self.order(&h[i], &h[j]).is_some_and(|o| o == want))
            })
        };
        let (u, l) = (extreme(Ordering::Greater)?, extreme(Ordering::Less)?);
        Some(vec![(u.min(l), u.max(l))])
    }

    /// The band certificates of the pair `(i, j)` on the sub-interval `[p, q]`.
    fn bands(&self, i: usize, j: usize, p: Option<&Expr>, q: Option<&Expr>) -> Vec<Formula> {
        let ((ai, bi), (aj, bj)) = (&self.verts[i], &self.verts[j]);
        let mut guard = Vec::new();
        match self.order(ai, aj) {
            // A vertical chord: the corner points cover it.
            Some(Ordering::Equal) => return Vec::new(),
            Some(_) => {}
            None => guard.push(Formula::rel(ai.clone(), Rel::Ne, aj.clone())),
        }
        let slope = ((bj.clone() - bi.clone()) / (aj.clone() - ai.clone())).simplify();
        let mut ends = Vec::new();
        for (c, b) in [(i, bi), (j, bj)] {
            let e = self.corner(c);
            let mut member = self.dom(&e);
            member.extend(p.map(|p| Formula::rel(p.clone(), Rel::Le, e.clone())));
            member.extend(q.map(|q| Formula::rel(e.clone(), Rel::Le, q.clone())));
            let s = (self.f_at(&e) + b.clone()).simplify();
            ends.push(End { s, member });
        }
        for e in [p, q].into_iter().flatten() {
            let mut member = self.dom(e);
            member.extend(self.between(&(self.ao.clone() - e.clone()), ai, aj));
            let run = self.ao.clone() - e.clone() - ai.clone();
            let s = (self.f_at(e) + bi.clone() + run * slope.clone()).simplify();
            ends.push(End { s, member });
        }
        let mut out = Vec::new();
        for x in 0..ends.len() {
            for y in x + 1..ends.len() {
                let (e1, e2) = (&ends[x], &ends[y]);
                let bo = &self.bo;
                let le = |a: &Expr, b: &Expr| Formula::rel(a.clone(), Rel::Le, b.clone());
                let inside = Formula::or([
                    Formula::and([le(&e1.s, bo), le(bo, &e2.s)]),
                    Formula::and([le(&e2.s, bo), le(bo, &e1.s)]),
                ]);
                let parts = guard
                    .iter()
                    .chain(&e1.member)
                    .chain(&e2.member)
                    .cloned()
                    .chain([inside]);
                out.extend(self.conj(parts.collect()));
            }
        }
        out
    }

    /// Every certificate of the piece whose `ao` range meets `range` (`None`: no filter).
    fn certificates(&self, region: &Region, range: Option<(f64, f64)>) -> Vec<Formula> {
        // An end's value; an infinite or symbolic end filters nothing.
        let v = |e: Option<&Expr>, inf: f64| e.and_then(value).unwrap_or(inf);
        let (amin, amax) = match &self.va {
            Some(va) => va
                .iter()
                .fold((f64::MAX, f64::MIN), |(a, b), &x| (a.min(x), b.max(x))),
            None => (f64::NEG_INFINITY, f64::INFINITY),
        };
        let lo = self.piece.lo.as_ref().map(|b| &b.value);
        let hi = self.piece.hi.as_ref().map(|b| &b.value);
        let (dlo, dhi) = (v(lo, f64::NEG_INFINITY), v(hi, f64::INFINITY));
        let splits = self.splits(region);
        let mut out = Vec::new();
        // Points at the split points.
        for e in splits.iter().flatten() {
            let at = value(e);
            if at.is_none_or(|t| meets(range, t + amin, t + amax)) {
                out.push(self.point(e));
            }
        }
        let mut corners = Vec::new();
        for w in splits.windows(2) {
            let (p, q) = (w[0].as_ref(), w[1].as_ref());
            let (pv, qv) = (v(p, f64::NEG_INFINITY), v(q, f64::INFINITY));
            for (i, j) in self.active_pairs(p, q) {
                let (lo, hi) = match &self.va {
                    Some(va) => (va[i].min(va[j]), va[i].max(va[j])),
                    None => (f64::NEG_INFINITY, f64::INFINITY),
                };
                if meets(range, pv + lo, qv + hi) {
                    out.extend(self.bands(i, j, p, q));
                }
                corners.extend([i, j]);
            }
        }
        // Corner points of the active vertices.
        corners.sort_unstable();
        corners.dedup();
        for i in corners {
            let a = self.va.as_ref().map_or(0.0, |va| va[i]);
            if self.va.is_none() || meets(range, dlo + a, dhi + a) {
                out.push(self.point(&self.corner(i)));
            }
        }
        out.retain(|f| *f != Formula::False);
        out
    }
}

/// The cell's range of its coordinate in `f64` (`None`: not evaluable).
fn range(cell: &Cell) -> Option<(f64, f64)> {
    Some(match cell {
        Cell::Line => (f64::NEG_INFINITY, f64::INFINITY),
        Cell::Open(lo, hi) => (
            lo.as_ref().map_or(Some(f64::NEG_INFINITY), value)?,
            hi.as_ref().map_or(Some(f64::INFINITY), value)?,
        ),
        Cell::Point(b) => {
            let b = value(b)?;
            (b, b)
        }
    })
}

/// The witness query of the completeness obligation over `cell` (of the coordinate `var`),
/// `formula` resolved on it; `None` when no certificate applies.
pub(super) fn witness_query(
    spec: &Spec,
    region: &Region,
    formula: &Formula,
    var: &str,
    cell: &Cell,
    case: &str,
) -> Result<Option<SmtQuery>, VerifyError> {
    let owned = symbols(spec);
    let (syms, names) = (borrowed(&owned), param_names(spec));
    let mut enc = Enc::new(&syms, "w_");
    let bounds = cell_constraint(&mut enc, cell, var)?;
    let encoded = enc.formula(formula)?;
    let mut certificates = Vec::new();
    let mut undefined = Vec::new();
    let mut decls = String::new();
    for k in 0..spec.pieces.len() {
        let local = Local::new(spec, region, k);
        let along = match local.piece.var {
            Axis::X => "xo",
            Axis::Y => "yo",
        };
        let within = if along == var { range(cell) } else { None };
        for c in local.certificates(region, within) {
            // A certificate the encoding cannot express (a symbolic root) is left out, and one
            // already listed (the polygon at an end two pieces share) is not repeated.
            if let Ok(s) = enc.formula(&c) {
                if !certificates.contains(&s) {
                    certificates.push(s);
                }
            }
        }
        // Somewhere in the domain where f is undefined (or not known continuous).
        let u = format!("w_u{}", k + 1);
        let prefix = format!("{u}_");
        let dom = Formula::and(local.dom(&Expr::sym(local.var)));
        let undef = enc.with_symbol((local.var, &u), &prefix, |e| {
            e.guards.clear();
            let f = e
                .expr(&local.piece.f)
                .map(|_| std::mem::take(&mut e.guards));
            f.and_then(|g| Ok((e.formula(&dom)?, g)))
        });
        match undef {
            Ok((_, g)) if g.is_empty() => {}
            Ok((dom, g)) => {
                let _ = writeln!(decls, "(declare-const {u} Real)");
                undefined.push(format!("(and {dom} (not (and true {})))", g.join(" ")));
            }
            // Not encodable: no certificate of this piece can be trusted.
            Err(_) => return Ok(None),
        }
    }
    if certificates.is_empty() {
        return Ok(None);
    }
    let case = format!("{case} (witnesses)");
    let head = (QueryKind::Completeness, "QF_NRA", &*case, &names[..]);
    let mut q = open_query(head, &decls, spec, &mut enc, &bounds)?;
    let _ = writeln!(q, "; not W: no certificate holds at O");
    let not_w = format!("(not (or {}))", certificates.join("\n    "));
    let uncovered = format!("(and {encoded}\n  {not_w})");
    let _ = writeln!(
        q,
        "(assert (or {uncovered}{}))",
        undefined
            .iter()
            .map(|u| format!("\n  {u}"))
            .collect::<String>()
    );
    let _ = writeln!(q, "(check-sat)\n(get-value (xo yo))\n(exit)");
    Ok(Some(SmtQuery {
        kind: QueryKind::Completeness,
        case,
        smt2: q,
        parts: Vec::new(),
        witness: None,
        cell: None,
    }))
}
