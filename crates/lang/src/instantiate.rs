//! `Spec::instantiate`: substitute values for parameters (`--set NAME=VALUE`).

use crate::error::{Loc, SpecError};
use crate::spec::{Bound, Param, Piece, Shape, Spec};
use crate::util::{decide, subst, subst_formula, Decision};
use corners_expr::{Assumptions, Expr, Formula};
use std::cmp::Ordering;
use std::collections::BTreeSet;

impl Spec {
    /// The spec with each `(name, value)` of `sets` substituted everywhere and those parameters
    /// dropped; the result is checked again like a parsed spec.
    ///
    /// Errors: a name that is not a parameter, a parameter set twice, a value that uses a name
    /// other than a parameter left unset, and a value that violates an assumption (the message
    /// names it: `c = -1 violates the assumption c > 0 (line 2)`). Assumptions that still have
    /// free parameters after substitution move to the last-declared parameter they mention.
    ///
    /// ```
    /// use corners_lang::{parse, parse_expr};
    /// let spec = parse("param c > 0\nvehicle rectangle(2, 1)\ntrajectory\n    y = c*x for 0 <= x <= 1\n", "t.corners").unwrap();
    /// let one = spec.instantiate(&[("c".to_string(), parse_expr("1/2").unwrap())]).unwrap();
    /// assert!(one.params.is_empty());
    /// let bad = spec.instantiate(&[("c".to_string(), parse_expr("-1").unwrap())]).unwrap_err();
    /// assert!(bad.to_string().contains("c = -1 violates the assumption c > 0 (line 1)"));
    /// ```
    pub fn instantiate(&self, sets: &[(String, Expr)]) -> Result<Spec, SpecError> {
        let declared: Vec<&str> = self.params.iter().map(|p| p.name.as_str()).collect();
        let mut map: Vec<(String, Expr)> = Vec::new();
        for (name, value) in sets {
            if !declared.contains(&name.as_str()) {
                return Err(SpecError::UnknownSet {
                    name: name.clone(),
                    declared: declared.join(", "),
                });
            }
            if map.iter().any(|(n, _)| n == name) {
                return Err(SpecError::SetTwice { name: name.clone() });
            }
            map.push((name.clone(), value.clone()));
        }
        let remaining: BTreeSet<&str> = declared
            .iter()
            .copied()
            .filter(|n| !map.iter().any(|(m, _)| m == *n))
            .collect();
        for (name, value) in sets {
            if let Some(other) = value
                .free_symbols()
                .into_iter()
                .find(|s| !remaining.contains(s.as_str()))
            {
                return Err(SpecError::BadSetValue {
                    name: name.clone(),
                    other,
                });
            }
        }
        let file = &self.origin.file;
        let src = &self.origin.source;
        let undefined = |detail: String, p: &Param| SpecError::Undefined {
            loc: Loc::of_span(file, src, p.span),
            detail,
        };
        let mut params: Vec<Param> = self
            .params
            .iter()
            .filter(|p| remaining.contains(p.name.as_str()))
            .cloned()
            .collect();
        for p in &mut params {
            p.assumptions.clear();
        }
        for p in &self.params {
            for a in &p.assumptions {
                let inst = subst_formula(a, &map).map_err(|d| undefined(d, p))?;
                if inst.free_symbols().is_empty() {
                    if !holds(&inst) {
                        let name = if map.iter().any(|(n, _)| *n == p.name) {
                            p.name.clone()
                        } else {
                            first_set(a, &map).unwrap_or_else(|| p.name.clone())
                        };
                        let value = map
                            .iter()
                            .find(|(n, _)| *n == name)
                            .map_or_else(|| "?".into(), |(_, v)| v.to_string());
                        return Err(SpecError::Violates {
                            loc: Loc::of_span(file, src, p.span),
                            name,
                            value,
                            assumption: a.to_string(),
                        });
                    }
                    continue;
                }
                attach(&mut params, inst);
            }
        }
        let shape = |s: &Shape| -> Result<Shape, String> {
            Ok(match s {
                Shape::Point => Shape::Point,
                Shape::Rectangle { w, h } => Shape::Rectangle {
                    w: subst(w, &map)?,
                    h: subst(h, &map)?,
                },
                Shape::Regular { n, r } => Shape::Regular {
                    n: *n,
                    r: subst(r, &map)?,
                },
                Shape::Polygon(vs) => Shape::Polygon(
                    vs.iter()
                        .map(|(x, y)| Ok((subst(x, &map)?, subst(y, &map)?)))
                        .collect::<Result<_, String>>()?,
                ),
            })
        };
        let at = |span, detail| SpecError::Undefined {
            loc: Loc::of_span(file, src, span),
            detail,
        };
        let vehicle = shape(&self.vehicle).map_err(|d| at(self.origin.vehicle, d))?;
        let obstacle = shape(&self.obstacle).map_err(|d| at(self.origin.obstacle, d))?;
        let bound = |b: &Option<Bound>| -> Result<Option<Bound>, String> {
            b.as_ref()
                .map(|b| {
                    Ok(Bound {
                        value: subst(&b.value, &map)?,
                        inclusive: b.inclusive,
                    })
                })
                .transpose()
        };
        let pieces = self
            .pieces
            .iter()
            .map(|p| {
                let build = || -> Result<Piece, String> {
                    Ok(Piece {
                        var: p.var,
                        f: subst(&p.f, &map)?,
                        lo: bound(&p.lo)?,
                        hi: bound(&p.hi)?,
                        span: p.span,
                    })
                };
                build().map_err(|d| at(p.span, d))
            })
            .collect::<Result<Vec<_>, SpecError>>()?;
        let out = Spec {
            params,
            vehicle,
            obstacle,
            pieces,
            origin: self.origin.clone(),
        };
        crate::check::check(&out)?;
        Ok(out)
    }
}

/// The first parameter of `a` that is being set.
fn first_set(a: &Formula, map: &[(String, Expr)]) -> Option<String> {
    a.free_symbols()
        .into_iter()
        .find(|s| map.iter().any(|(n, _)| n == s))
}

/// Whether a formula without symbols holds, by the one decider of constants (a tie it cannot
/// settle does not hold, the safe reading).
fn holds(f: &Formula) -> bool {
    match f {
        Formula::True => true,
        Formula::False => false,
        Formula::Rel(a, r, b) => match decide(&(a.clone() - b.clone()), &Assumptions::new()) {
            Decision::Exact(o) => r.holds(o, Ordering::Equal),
            Decision::Tiny | Decision::Unknown => false,
        },
        Formula::And(ps) => ps.iter().all(holds),
        Formula::Or(ps) => ps.iter().any(holds),
        Formula::Not(p) => !holds(p),
    }
}

/// Attach a residual assumption to the last-declared parameter it mentions, written with that
/// parameter alone on the left when it stands alone on a side, so that the printed spec
/// parses back.
fn attach(params: &mut [Param], f: Formula) {
    let used = f.free_symbols();
    let Some(k) = params.iter().rposition(|p| used.contains(&p.name)) else {
        return;
    };
    let me = Expr::sym(&params[k].name);
    let f = match f {
        Formula::Rel(a, r, b) if b == me && a != me => Formula::Rel(b, r.flip(), a),
        Formula::Rel(a, r, b) if matches!(a, Expr::Sym(_)) && a != me => {
            Formula::Rel(b, r.flip(), a)
        }
        f => f,
    };
    params[k].assumptions.push(f);
}
