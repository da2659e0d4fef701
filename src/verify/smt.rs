//! Encoding the soundness and completeness obligations of a region as SMT-LIB queries.

use super::*;
use num_traits::Zero;

/// Terms under construction: symbol names, and the auxiliaries introduced so far.
pub(super) struct Enc<'a> {
    /// Symbols and the SMT names they stand for.
    syms: &'a [(&'a str, &'a str)],
    /// Prefix of auxiliary names (so the two scopes never clash).
    prefix: &'a str,
    /// Auxiliary names.
    aux: Vec<String>,
    /// Their defining constraints.
    defs: Vec<String>,
    /// The roots already named: `(base term, degree, name)`, so `sqrt(3)` gets one auxiliary.
    roots: Vec<(String, u32, String)>,
}

/// An exact real literal: `3.0`, `(/ 1.0 4.0)`, `(- (/ 3.0 4.0))`.
pub(super) fn real(q: &Rational) -> String {
    let n = q.numer().to_string();
    let (neg, n) = match n.strip_prefix('-') {
        Some(m) => (true, m.to_string()),
        None => (false, n),
    };
    let body = if q.is_integer() {
        format!("{n}.0")
    } else {
        format!("(/ {n}.0 {}.0)", q.denom())
    };
    if neg {
        format!("(- {body})")
    } else {
        body
    }
}

/// A small integer's value (`None` when it does not fit).
pub(super) fn small(n: &impl ToString) -> Option<i64> {
    n.to_string().parse().ok()
}

pub(super) fn power(base: &str, n: u32) -> String {
    match n {
        0 => "1.0".into(),
        1 => base.into(),
        2..=8 => format!("(* {})", vec![base; n as usize].join(" ")),
        _ => format!("(^ {base} {n}.0)"),
    }
}

impl Enc<'_> {
    fn fresh(&mut self, what: &str) -> String {
        let name = format!("{}{what}{}", self.prefix, self.aux.len() + 1);
        self.aux.push(name.clone());
        name
    }

    fn expr(&mut self, e: &Expr) -> Result<String, VerifyError> {
        Ok(match e {
            Expr::Num(q) => real(q),
            Expr::Pi => return Err(VerifyError::Unsupported("pi".into())),
            Expr::Sym(s) => match self.syms.iter().find(|(n, _)| n == s) {
                Some((_, smt)) => (*smt).to_string(),
                None => return Err(VerifyError::Unset(s.clone())),
            },
            Expr::Add(ts) => {
                let parts = ts
                    .iter()
                    .map(|t| self.expr(t))
                    .collect::<Result<Vec<_>, _>>()?;
                format!("(+ {})", parts.join(" "))
            }
            Expr::Mul(fs) => {
                let parts = fs
                    .iter()
                    .map(|t| self.expr(t))
                    .collect::<Result<Vec<_>, _>>()?;
                format!("(* {})", parts.join(" "))
            }
            Expr::Pow(b, x) => {
                let q = x
                    .as_rational()
                    .ok_or_else(|| VerifyError::Unsupported("a non-constant exponent".into()))?;
                let base = self.expr(b)?;
                let too_big = || VerifyError::Unsupported(format!("the power {q}"));
                let p = small(q.numer())
                    .filter(|p| p.abs() <= 64)
                    .ok_or_else(too_big)?;
                let d = small(q.denom()).filter(|&d| d <= 64).ok_or_else(too_big)? as u32;
                let known = self
                    .roots
                    .iter()
                    .find(|(b, k, _)| *b == base && *k == d)
                    .map(|(_, _, n)| n.clone());
                let root = if d == 1 {
                    base
                } else if let Some(r) = known {
                    r
                } else {
                    let r = self.fresh(if d == 2 { "sqrt" } else { "root" });
                    let def = format!("(= {} {base})", power(&r, d));
                    self.defs.push(if d % 2 == 0 {
                        format!("(=> (>= {base} 0.0) (and (>= {r} 0.0) {def}))")
                    } else {
                        def
                    });
                    self.roots.push((base, d, r.clone()));
                    r
                };
                let pw = power(&root, p.unsigned_abs() as u32);
                if p < 0 {
                    format!("(/ 1.0 {pw})")
                } else {
                    pw
                }
            }
            Expr::Func(Func::Abs, a) => {
                let a = self.expr(a)?;
                format!("(ite (>= {a} 0.0) {a} (- {a}))")
            }
            Expr::Func(f, _) => return Err(VerifyError::Unsupported(f.name().into())),
            Expr::Root { coeffs, index } => self.algebraic(e, coeffs, *index)?,
            Expr::Piecewise(bs) => {
                let mut out = match bs.last() {
                    Some((v, Formula::True)) => self.expr(v)?,
                    _ => self.fresh("undef"),
                };
                let take = if matches!(bs.last(), Some((_, Formula::True))) {
                    bs.len() - 1
                } else {
                    bs.len()
                };
                for (v, c) in bs[..take].iter().rev() {
                    let (c, v) = (self.formula(c)?, self.expr(v)?);
                    out = format!("(ite {c} {v} {out})");
                }
                out
            }
        })
    }

    /// `root_k(p)` with rational coefficients: the rational itself, or an auxiliary `r` with
    /// `p(r) = 0` and `lo < r < hi`, an isolating interval of the `k`-th sign change of `p`
    /// (exact: `p` has no other root there, so `r` is determined).
    fn algebraic(&mut self, e: &Expr, coeffs: &[Expr], k: u32) -> Result<String, VerifyError> {
        let key = e.to_string();
        if let Some((_, _, name)) = self.roots.iter().find(|(b, d, _)| *b == key && *d == 0) {
            return Ok(name.clone());
        }
        let unsupported = || {
            VerifyError::Unsupported(
                "a real algebraic root with symbolic coefficients (root_k, a symbolic transition point)"
                    .into(),
            )
        };
        let p: Vec<Rational> = coeffs
            .iter()
            .map(|c| c.as_rational().cloned())
            .collect::<Option<_>>()
            .ok_or_else(unsupported)?;
        let roots = crate::expr::isolate::odd_roots(&p);
        let r = roots.get(k as usize - 1).ok_or_else(|| {
            VerifyError::Unsupported(format!("{e}: fewer than {k} real roots (-infinity)"))
        })?;
        if let Some(q) = &r.exact {
            return Ok(real(q));
        }
        let name = self.fresh("alg");
        let q = crate::expr::isolate::primitive(&crate::expr::isolate::square_free(&p));
        let terms: Vec<String> = q
            .iter()
            .enumerate()
            .filter(|(_, c)| !c.is_zero())
            .map(|(i, c)| match i {
                0 => real(c),
                _ => format!("(* {} {})", real(c), power(&name, i as u32)),
            })
            .collect();
        self.defs.push(format!(
            "(and (= (+ {}) 0.0) (< {} {name}) (< {name} {}))",
            terms.join(" "),
            real(&r.lo),
            real(&r.hi)
        ));
        self.roots.push((key, 0, name.clone()));
        Ok(name)
    }

    fn formula(&mut self, f: &Formula) -> Result<String, VerifyError> {
        Ok(match f {
            Formula::True => "true".into(),
            Formula::False => "false".into(),
            Formula::Rel(a, r, b) => {
                let (a, b) = (self.expr(a)?, self.expr(b)?);
                match r {
                    Rel::Lt => format!("(< {a} {b})"),
                    Rel::Le => format!("(<= {a} {b})"),
                    Rel::Eq => format!("(= {a} {b})"),
                    Rel::Ne => format!("(not (= {a} {b}))"),
                    Rel::Ge => format!("(>= {a} {b})"),
                    Rel::Gt => format!("(> {a} {b})"),
                }
            }
            Formula::And(ps) | Formula::Or(ps) => {
                let op = if matches!(f, Formula::And(_)) {
                    "and"
                } else {
                    "or"
                };
                let parts = ps
                    .iter()
                    .map(|p| self.formula(p))
                    .collect::<Result<Vec<_>, _>>()?;
                match parts.len() {
                    0 => (if op == "and" { "true" } else { "false" }).into(),
                    1 => parts.into_iter().next().unwrap_or_default(),
                    _ => format!("({op} {})", parts.join(" ")),
                }
            }
            Formula::Not(p) => format!("(not {})", self.formula(p)?),
        })
    }
}

/// One piece's `t in dom_k and O - c_k(t) in P`, in the symbol `t`, with the auxiliaries
/// its function needs (bound with `t`).
pub(super) struct PieceHit {
    aux: Vec<String>,
    defs: Vec<String>,
    hit: String,
}

/// Every piece's [`PieceHit`]; the polygon's auxiliaries (constants) go to `top`.
///
/// Domains are closed, as the generator's (an open end `x > 5` becomes `5 <= x`): the unsafe
/// region is the closed set of DESIGN.md, the closure of the union over the open domain.
pub(super) fn piece_hits(
    spec: &Spec,
    region: &Region,
    top: &mut Enc<'_>,
) -> Result<Vec<PieceHit>, VerifyError> {
    let verts = region
        .polygon
        .iter()
        .map(|(x, y)| Ok((top.expr(x)?, top.expr(y)?)))
        .collect::<Result<Vec<_>, VerifyError>>()?;
    let mut out = Vec::new();
    for (k, piece) in spec.pieces.iter().enumerate() {
        let var = piece.var.name();
        let syms = [(var, "t")];
        let prefix = format!("{}p{}_", top.prefix, k + 1);
        let mut local = Enc {
            syms: &syms,
            prefix: &prefix,
            aux: Vec::new(),
            defs: Vec::new(),
            roots: Vec::new(),
        };
        let f = local.expr(&piece.f)?;
        let mut conj = Vec::new();
        if let Some(b) = &piece.lo {
            conj.push(format!("(<= {} t)", local.expr(&b.value)?));
        }
        if let Some(b) = &piece.hi {
            conj.push(format!("(<= t {})", local.expr(&b.value)?));
        }
        let (cx, cy) = match piece.var {
            Axis::X => ("t".to_string(), f),
            Axis::Y => (f, "t".to_string()),
        };
        // d = O - c; inside the closed CCW polygon: cross(v_j - v_i, d - v_i) >= 0 for every edge.
        let (dx, dy) = (format!("(- xo {cx})"), format!("(- yo {cy})"));
        let n = verts.len();
        for i in 0..n {
            let (xi, yi) = &verts[i];
            let (xj, yj) = &verts[(i + 1) % n];
            conj.push(format!(
                "(>= (- (* (- {xj} {xi}) (- {dy} {yi})) (* (- {yj} {yi}) (- {dx} {xi}))) 0.0)"
            ));
        }
        out.push(PieceHit {
            aux: local.aux,
            defs: local.defs,
            hit: format!("(and {})", conj.join(" ")),
        });
    }
    Ok(out)
}

pub(super) fn header(out: &mut String, kind: QueryKind, logic: &str) {
    let _ = writeln!(
        out,
        "; corners verify: {} query. unsat means it holds; a model is a {}.",
        kind.name(),
        kind.meaning()
    );
    if kind == QueryKind::Completeness {
        let _ = writeln!(
            out,
            "; z3: corners runs it with (check-sat-using (then elim-term-ite nlqsat)) in place of (check-sat)."
        );
    }
    // Options before the logic: yices (and the standard) reject `set-option` after it.
    let _ = writeln!(out, "(set-option :produce-models true)");
    let _ = writeln!(out, "(set-logic {logic})");
    let _ = writeln!(out, "(declare-const xo Real)");
    let _ = writeln!(out, "(declare-const yo Real)");
}

pub(super) fn declare(out: &mut String, enc: &Enc<'_>) {
    for a in &enc.aux {
        let _ = writeln!(out, "(declare-const {a} Real)");
    }
    for d in &enc.defs {
        let _ = writeln!(out, "(assert {d})");
    }
}

/// The two queries (soundness, completeness) whose `unsat` proves `formula <=> implicit`.
///
/// Errors: [`VerifyError::Unsupported`] for `pi` or a transcendental function (in the formula,
/// the polygon or a piece), [`VerifyError::Unset`] for a parameter without a value.
pub fn smt_queries(spec: &Spec, region: &Region) -> Result<Vec<SmtQuery>, VerifyError> {
    if let Some(p) = spec.params.first() {
        return Err(VerifyError::Unset(p.name.clone()));
    }
    let o = [("xo", "xo"), ("yo", "yo")];
    let new = |syms, prefix| Enc {
        syms,
        prefix,
        aux: Vec::new(),
        defs: Vec::new(),
        roots: Vec::new(),
    };

    // Soundness: everything existential.
    let mut enc = new(&o, "a_");
    let formula = enc.formula(&region.formula)?;
    let hits = piece_hits(spec, region, &mut enc)?;
    for h in &hits {
        enc.aux.extend(h.aux.iter().cloned());
        enc.defs.extend(h.defs.iter().cloned());
    }
    let any_hit = match hits.len() {
        1 => hits[0].hit.clone(),
        _ => format!(
            "(or {})",
            hits.iter()
                .map(|h| h.hit.as_str())
                .collect::<Vec<_>>()
                .join(" ")
        ),
    };
    let mut sound = String::new();
    header(&mut sound, QueryKind::Soundness, "QF_NRA");
    let _ = writeln!(sound, "(declare-const t Real)");
    declare(&mut sound, &enc);
    let _ = writeln!(sound, "(assert (not {formula}))");
    let _ = writeln!(sound, "(assert {any_hit})");
    let _ = writeln!(sound, "(check-sat)\n(get-value (xo yo t))\n(exit)");
    let mut queries = vec![SmtQuery {
        kind: QueryKind::Soundness,
        smt2: sound,
    }];

    // Completeness: the formula's auxiliaries existential, each piece's bound with t under
    // its own forall (not (or hits)) = (and (not hit_k)).
    let mut enc = new(&o, "c_");
    let formula = enc.formula(&region.formula)?;
    let hits = piece_hits(spec, region, &mut enc)?;
    let mut q = String::new();
    header(&mut q, QueryKind::Completeness, "NRA");
    declare(&mut q, &enc);
    let _ = writeln!(q, "(assert {formula})");
    for h in &hits {
        let bound: String = std::iter::once("(t Real)".to_string())
            .chain(h.aux.iter().map(|a| format!("({a} Real)")))
            .collect::<Vec<_>>()
            .join(" ");
        let body = match h.defs.len() {
            0 => format!("(not {})", h.hit),
            1 => format!("(=> {} (not {}))", h.defs[0], h.hit),
            _ => format!("(=> (and {}) (not {}))", h.defs.join(" "), h.hit),
        };
        let _ = writeln!(q, "(assert (forall ({bound}) {body}))");
    }
    let _ = writeln!(q, "(check-sat)\n(get-value (xo yo))\n(exit)");
    queries.push(SmtQuery {
        kind: QueryKind::Completeness,
        smt2: q,
    });
    Ok(queries)
}

/// `exists t: O - c(t) in P` with the obstacle fixed at the constant point `(xo, yo)`: `unsat`
/// means no trajectory point reaches it (the check of a false alarm, [`super::confirm`]).
pub(super) fn point_query(
    spec: &Spec,
    region: &Region,
    xo: &Expr,
    yo: &Expr,
) -> Result<SmtQuery, VerifyError> {
    let mut enc = Enc {
        syms: &[],
        prefix: "p_",
        aux: Vec::new(),
        defs: Vec::new(),
        roots: Vec::new(),
    };
    let (x, y) = (enc.expr(xo)?, enc.expr(yo)?);
    let hits = piece_hits(spec, region, &mut enc)?;
    for h in &hits {
        enc.aux.extend(h.aux.iter().cloned());
        enc.defs.extend(h.defs.iter().cloned());
    }
    let any: Vec<&str> = hits.iter().map(|h| h.hit.as_str()).collect();
    let mut q = String::new();
    header(&mut q, QueryKind::Soundness, "QF_NRA");
    let _ = writeln!(q, "(declare-const t Real)");
    declare(&mut q, &enc);
    let _ = writeln!(q, "(assert (= xo {x}))\n(assert (= yo {y}))");
    let _ = writeln!(q, "(assert (or false {}))", any.join(" "));
    let _ = writeln!(q, "(check-sat)\n(get-value (xo yo t))\n(exit)");
    Ok(SmtQuery {
        kind: QueryKind::Soundness,
        smt2: q,
    })
}

/// Writes each query to `DIR/<kind>.smt2` (creating `DIR`); returns the paths.
pub fn emit(queries: &[SmtQuery], dir: &Path) -> Result<Vec<PathBuf>, VerifyError> {
    let io = |e: std::io::Error, p: &Path| VerifyError::Io(format!("{}: {e}", p.display()));
    std::fs::create_dir_all(dir).map_err(|e| io(e, dir))?;
    queries
        .iter()
        .map(|q| {
            let path = dir.join(format!("{}.smt2", q.kind.name()));
            std::fs::write(&path, &q.smt2).map_err(|e| io(e, &path))?;
            Ok(path)
        })
        .collect()
}
