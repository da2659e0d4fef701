//! Encoding the soundness and completeness obligations of a region as SMT-LIB queries.

use super::cells::{split_var, Cell, Split};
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
    /// The roots already named: `(base term, degree, name)`, so `sqrt(x)` gets one auxiliary.
    roots: Vec<(String, u32, String)>,
    /// The constant radicals and algebraic roots, one auxiliary each for the whole query
    /// (the polygon's `sqrt(3)` and a piece's `sqrt(3)` are one variable).
    consts: Consts,
    /// Where the terms encoded so far are defined (and continuous): `(>= base 0.0)` per even
    /// root, `(not (= d 0.0))` per division, `false` for a `piecewise`; read by the
    /// witnesses ([`super::witness`]), which need the pieces continuous on their domains.
    pub(super) guards: Vec<String>,
}

/// Auxiliaries for constants (`sqrt(3)`, `root_2(p)`), declared once at the top of a query.
#[derive(Default)]
pub(super) struct Consts {
    aux: Vec<String>,
    defs: Vec<String>,
    roots: Vec<(String, u32, String)>,
}

impl<'a> Enc<'a> {
    /// An encoder for the symbols `syms` whose auxiliaries are named `prefix...`.
    pub(super) fn new(syms: &'a [(&'a str, &'a str)], prefix: &'a str) -> Enc<'a> {
        Enc {
            syms,
            prefix,
            aux: Vec::new(),
            defs: Vec::new(),
            roots: Vec::new(),
            consts: Consts::default(),
            guards: Vec::new(),
        }
    }
}

impl<'a> Enc<'a> {
    /// Runs `f` with an encoder that also knows `name` as the SMT symbol `smt` (its
    /// auxiliaries named `prefix...`), sharing this one's constants; its auxiliaries and
    /// definitions join this encoder's (existential, at the top of the query).
    pub(super) fn with_symbol<R>(
        &mut self,
        (name, smt): (&str, &str),
        prefix: &str,
        f: impl FnOnce(&mut Enc<'_>) -> R,
    ) -> R {
        let mut syms: Vec<(&str, &str)> = self.syms.to_vec();
        syms.push((name, smt));
        let mut local = Enc::new(&syms, prefix);
        local.consts = std::mem::take(&mut self.consts);
        let out = f(&mut local);
        self.consts = std::mem::take(&mut local.consts);
        self.aux.extend(local.aux);
        self.defs.extend(local.defs);
        self.guards.extend(local.guards);
        out
    }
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

    /// `(OP a b ..)` of the encoded operands.
    fn nary(&mut self, op: &str, operands: &[Expr]) -> Result<String, VerifyError> {
        let parts = operands
            .iter()
            .map(|t| self.expr(t))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(format!("({op} {})", parts.join(" ")))
    }

    pub(super) fn expr(&mut self, e: &Expr) -> Result<String, VerifyError> {
        Ok(match e {
            Expr::Num(q) => real(q),
            Expr::Pi => return Err(VerifyError::Unsupported("pi".into())),
            Expr::Sym(s) => match self.syms.iter().find(|(n, _)| n == s) {
                Some((_, smt)) => (*smt).to_string(),
                None => return Err(VerifyError::Unset(s.clone())),
            },
            Expr::Add(ts) => self.nary("+", ts)?,
            Expr::Mul(fs) => self.nary("*", fs)?,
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
                let constant = b.is_constant();
                let table = if constant {
                    &self.consts.roots
                } else {
                    &self.roots
                };
                let known = table
                    .iter()
                    .find(|(b, k, _)| *b == base && *k == d)
                    .map(|(_, _, n)| n.clone());
                let sign = || crate::expr::compare::sign(b);
                if d % 2 == 0 && !(constant && sign().is_some_and(|s| s.is_ge())) {
                    self.guards.push(if constant && sign() == Some(std::cmp::Ordering::Less) {
                        "false".into()
                    } else {
                        format!("(>= {base} 0.0)")
                    });
                }
                if p < 0 && !(constant && sign().is_some_and(|s| s.is_ne())) {
                    self.guards.push(format!("(not (= {base} 0.0))"));
                }
                let root = if d == 1 {
                    base
                } else if let Some(r) = known {
                    r
                } else if constant {
                    self.constant_root(b, &base, d)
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
                // Not continuous in general: no witness relies on it.
                self.guards.push("false".into());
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

    /// The auxiliary `r = base^(1/d)` of a constant `base` (shared by the whole query): for
    /// even `d`, `r > 0` and `r^d = base` when `base > 0` is shown exactly, `r = 0` when
    /// `base = 0`, nothing when `base < 0` (no real value), and the guarded definition when
    /// the sign is not decided.
    fn constant_root(&mut self, b: &Expr, base: &str, d: u32) -> String {
        let r = format!(
            "k_{}{}",
            if d == 2 { "sqrt" } else { "root" },
            self.consts.aux.len() + 1
        );
        self.consts.aux.push(r.clone());
        let def = format!("(= {} {base})", power(&r, d));
        let def = if d % 2 == 1 {
            Some(def)
        } else {
            match crate::expr::compare::sign(b) {
                Some(std::cmp::Ordering::Greater) => Some(format!("(and (> {r} 0.0) {def})")),
                Some(std::cmp::Ordering::Equal) => Some(format!("(= {r} 0.0)")),
                Some(std::cmp::Ordering::Less) => None,
                None => Some(format!("(=> (>= {base} 0.0) (and (>= {r} 0.0) {def}))")),
            }
        };
        self.consts.defs.extend(def);
        self.consts.roots.push((base.to_string(), d, r.clone()));
        r
    }

    /// `root_k(p)` with rational coefficients: the rational itself, or an auxiliary `r` with
    /// `p(r) = 0` and `lo < r < hi`, an isolating interval of the `k`-th sign change of `p`
    /// (exact: `p` has no other root there, so `r` is determined).
    fn algebraic(&mut self, e: &Expr, coeffs: &[Expr], k: u32) -> Result<String, VerifyError> {
        let key = e.to_string();
        if let Some((_, _, name)) = self
            .consts
            .roots
            .iter()
            .find(|(b, d, _)| *b == key && *d == 0)
        {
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
        let name = format!("k_alg{}", self.consts.aux.len() + 1);
        self.consts.aux.push(name.clone());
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
        self.consts.defs.push(format!(
            "(and (= (+ {}) 0.0) (< {} {name}) (< {name} {}))",
            terms.join(" "),
            real(&r.lo),
            real(&r.hi)
        ));
        self.consts.roots.push((key, 0, name.clone()));
        Ok(name)
    }

    pub(super) fn formula(&mut self, f: &Formula) -> Result<String, VerifyError> {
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

/// Piece `k`'s [`PieceHit`]; constants (the polygon's and the piece's `sqrt(3)`) go to
/// `top`'s shared table.
///
/// The edge conditions are built as expressions and simplified before they are encoded
/// (`sqrt(3)*sqrt(3)` is 3, not a product of two auxiliaries). Domains are closed, as the
/// generator's (an open end `x > 5` becomes `5 <= x`): the unsafe region is the closed set
/// of DESIGN.md, the closure of the union over the open domain.
pub(super) fn piece_hit(
    spec: &Spec,
    region: &Region,
    k: usize,
    top: &mut Enc<'_>,
) -> Result<PieceHit, VerifyError> {
    let piece = &spec.pieces[k];
    let var = piece.var.name();
    let mut syms: Vec<(&str, &str)> = top.syms.to_vec();
    syms.push((var, "t"));
    let prefix = format!("{}p{}_", top.prefix, k + 1);
    let mut local = Enc::new(&syms, &prefix);
    local.consts = std::mem::take(&mut top.consts);
    let hit = local.formula(&hit_formula(spec, region, k, &piece.f));
    top.consts = std::mem::take(&mut local.consts);
    Ok(PieceHit {
        aux: local.aux,
        defs: local.defs,
        hit: hit?,
    })
}

/// `t in dom_k and O - c_k(t) in P` as a formula in the piece's variable, with `f` for the
/// piece's function.
pub(super) fn hit_formula(spec: &Spec, region: &Region, k: usize, f: &Expr) -> Formula {
    let piece = &spec.pieces[k];
    let var = piece.var.name();
    let t = Expr::sym(var);
    let f = f.clone();
    let (cx, cy) = match piece.var {
        Axis::X => (t.clone(), f),
        Axis::Y => (f, t.clone()),
    };
    let (dx, dy) = (Expr::sym("xo") - cx, Expr::sym("yo") - cy);
    let mut conj = Vec::new();
    if let Some(b) = &piece.lo {
        conj.push(Formula::rel(b.value.clone(), Rel::Le, t.clone()));
    }
    if let Some(b) = &piece.hi {
        conj.push(Formula::rel(t.clone(), Rel::Le, b.value.clone()));
    }
    let v = &region.polygon;
    for i in 0..v.len() {
        let (xi, yi) = &v[i];
        let (xj, yj) = &v[(i + 1) % v.len()];
        // d = O - c inside the closed CCW polygon: cross(v_j - v_i, d - v_i) >= 0 per edge.
        let cross = (xj.clone() - xi.clone()) * (dy.clone() - yi.clone())
            - (yj.clone() - yi.clone()) * (dx.clone() - xi.clone());
        conj.push(Formula::Rel(cross.simplify(), Rel::Ge, Expr::int(0)));
    }
    Formula::And(conj)
}

/// The obstacle coordinates and the parameters, as SMT symbols (`par_NAME` for a parameter).
pub(super) fn symbols(spec: &Spec) -> Vec<(String, String)> {
    let mut out = vec![
        ("xo".to_string(), "xo".to_string()),
        ("yo".into(), "yo".into()),
    ];
    out.extend(
        spec.params
            .iter()
            .map(|p| (p.name.clone(), format!("par_{}", p.name))),
    );
    out
}

pub(super) fn header(out: &mut String, kind: QueryKind, logic: &str, case: &str, params: &[&str]) {
    let _ = writeln!(
        out,
        "; corners verify: {} query. unsat means it holds; a model is a {}.",
        kind.name(),
        kind.meaning()
    );
    if !case.is_empty() {
        let _ = writeln!(out, "; case: {case}");
    }
    let _ = writeln!(
        out,
        "; z3: corners runs it with (check-sat-using {}) in place of (check-sat).",
        if !logic.starts_with("QF_") {
            Z3_QUANTIFIED
        } else {
            Z3_EXISTENTIAL
        }
    );
    // Options before the logic: yices (and the standard) reject `set-option` after it.
    let _ = writeln!(out, "(set-option :produce-models true)");
    let _ = writeln!(out, "(set-logic {logic})");
    let _ = writeln!(out, "(declare-const xo Real)");
    let _ = writeln!(out, "(declare-const yo Real)");
    for p in params {
        let _ = writeln!(out, "(declare-const par_{p} Real)");
    }
}

/// z3's tactic for the existential queries: `ite` out, clauses, then nlsat.
pub(super) const Z3_EXISTENTIAL: &str = "(then simplify elim-term-ite tseitin-cnf qfnra-nlsat)";
/// z3's tactic for the quantified queries.
pub(super) const Z3_QUANTIFIED: &str = "(then elim-term-ite nlqsat)";

/// The parameters' assumptions (each parameter is a real constant `par_NAME`, declared in
/// the header, existential at the top, so `unsat` holds for every admissible value).
fn parameters(out: &mut String, spec: &Spec, enc: &mut Enc<'_>) -> Result<(), VerifyError> {
    for p in &spec.params {
        for a in &p.assumptions {
            let a = enc.formula(a)?;
            let _ = writeln!(out, "(assert {a})");
        }
    }
    Ok(())
}

pub(super) fn declare(out: &mut String, enc: &Enc<'_>) {
    for a in enc.consts.aux.iter().chain(&enc.aux) {
        let _ = writeln!(out, "(declare-const {a} Real)");
    }
    for d in enc.consts.defs.iter().chain(&enc.defs) {
        let _ = writeln!(out, "(assert {d})");
    }
}

/// The cell's constraint on its coordinate: `(< lo var)`, `(= var b)`, ...
pub(super) fn cell_constraint(enc: &mut Enc<'_>, cell: &Cell, var: &str) -> Result<Vec<String>, VerifyError> {
    Ok(match cell {
        Cell::Line => Vec::new(),
        Cell::Open(lo, hi) => {
            let mut out = Vec::new();
            if let Some(lo) = lo {
                out.push(format!("(< {} {var})", enc.expr(lo)?));
            }
            if let Some(hi) = hi {
                out.push(format!("(< {var} {})", enc.expr(hi)?));
            }
            out
        }
        Cell::Point(b) => vec![format!("(= {var} {})", enc.expr(b)?)],
    })
}

/// `piece 2, 4 < xo < 6`: the case a query covers.
pub(super) fn case(what: &str, cell: &Cell, var: &str) -> String {
    match cell {
        Cell::Line => what.to_string(),
        _ => format!("{what}, {}", cell.describe(var)),
    }
}

/// The start of a query: its header (`head`: kind, logic, case, parameter names), `decls`,
/// the declarations of what `enc` holds once the parameters' assumptions are encoded, those
/// assumptions, and the cell's `bounds`.
pub(super) fn open_query(
    head: (QueryKind, &str, &str, &[&str]),
    decls: &str,
    spec: &Spec,
    enc: &mut Enc<'_>,
    bounds: &[String],
) -> Result<String, VerifyError> {
    let mut q = String::new();
    header(&mut q, head.0, head.1, head.2, head.3);
    q.push_str(decls);
    let mut assumed = String::new();
    parameters(&mut assumed, spec, enc)?;
    declare(&mut q, enc);
    q.push_str(&assumed);
    for b in bounds {
        let _ = writeln!(q, "(assert {b})");
    }
    Ok(q)
}

/// The queries whose `unsat` proves `formula <=> implicit`, each small:
///
/// - soundness per piece `k` and per cell of the formula's own breakpoints ([`Split`]):
///   `cell(O) and not formula_cell(O) and t in dom_k and O - c_k(t) in P`;
/// - completeness per cell: `cell(O) and formula_cell(O) and forall t: not hit_k(t)` for
///   every piece `k`, with the same per clause `C_i` as its [`SmtQuery::parts`].
///
/// The cells of a split cover the line exactly and each piecewise is resolved exactly on its
/// cell, so all the queries of one direction are `unsat` if and only if the one unsplit query
/// is.
///
/// Errors: [`VerifyError::Unsupported`] for `pi` or a transcendental function (in the formula,
/// the polygon or a piece), [`VerifyError::Unset`] for a parameter without a value.
pub fn smt_queries(spec: &Spec, region: &Region) -> Result<Vec<SmtQuery>, VerifyError> {
    let owned = symbols(spec);
    let names: Vec<&str> = spec.params.iter().map(|p| p.name.as_str()).collect();
    let syms: Vec<(&str, &str)> = owned
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str()))
        .collect();
    let var = split_var(&region.formula);
    let mut queries = Vec::new();

    // Soundness: everything existential.
    let split = Split::of(&region.formula, var);
    for (cell, at) in &split.cells {
        let formula = split.resolve(&region.formula, at);
        for k in 0..spec.pieces.len() {
            let mut enc = Enc::new(&syms, "a_");
            let bounds = cell_constraint(&mut enc, cell, var)?;
            let formula = enc.formula(&formula)?;
            let h = piece_hit(spec, region, k, &mut enc)?;
            enc.aux.extend(h.aux);
            enc.defs.extend(h.defs);
            let case = case(&format!("piece {}", k + 1), cell, var);
            let head = (QueryKind::Soundness, "QF_NRA", &*case, &names[..]);
            let mut q = open_query(head, "(declare-const t Real)\n", spec, &mut enc, &bounds)?;
            let _ = writeln!(q, "(assert (not {formula}))");
            let _ = writeln!(q, "(assert {})", h.hit);
            let _ = writeln!(q, "(check-sat)\n(get-value (xo yo t))\n(exit)");
            queries.push(SmtQuery {
                kind: QueryKind::Soundness,
                case,
                smt2: q,
                parts: Vec::new(),
                witness: None,
                cell: None,
            });
        }
    }

    // Completeness: the formula's auxiliaries existential, each piece's bound with t under
    // its own forall (not (or hits)) = (and (not hit_k)); one query per cell, and the same
    // per clause as its parts (nlqsat decides the whole cell faster in some cases, the
    // clauses one by one in others).
    let completeness = |formula: &Formula, cell: &Cell, case: String| {
        completeness_query(spec, region, formula, var, cell, case)
    };
    for (cell, at) in &split.cells {
        let resolved = split.resolve(&region.formula, at);
        let mut q = completeness(&resolved, cell, case("the formula", cell, var))?;
        if let Formula::Or(cs) = &resolved {
            for (i, c) in cs.iter().enumerate() {
                let what = format!("clause {} of {}", i + 1, cs.len());
                q.parts.push(completeness(c, cell, case(&what, cell, var))?);
            }
        }
        queries.push(q);
    }
    Ok(queries)
}

/// The completeness query over `cell` (of the coordinate `var`) with `formula` resolved on it.
pub(super) fn completeness_query(
    spec: &Spec,
    region: &Region,
    formula: &Formula,
    var: &str,
    cell: &Cell,
    case: String,
) -> Result<SmtQuery, VerifyError> {
    let owned = symbols(spec);
    let syms: Vec<(&str, &str)> = owned
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str()))
        .collect();
    let names: Vec<&str> = spec.params.iter().map(|p| p.name.as_str()).collect();
    let mut enc = Enc::new(&syms, "c_");
    let bounds = cell_constraint(&mut enc, cell, var)?;
    let encoded = enc.formula(formula)?;
    let hits = (0..spec.pieces.len())
        .map(|k| piece_hit(spec, region, k, &mut enc))
        .collect::<Result<Vec<_>, _>>()?;
    let head = (QueryKind::Completeness, "NRA", &*case, &names[..]);
    let mut q = open_query(head, "", spec, &mut enc, &bounds)?;
    let _ = writeln!(q, "(assert {encoded})");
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
    let witness = super::witness::witness_query(spec, region, formula, var, cell, &case)?;
    Ok(SmtQuery {
        kind: QueryKind::Completeness,
        case,
        smt2: q,
        parts: Vec::new(),
        witness: witness.map(Box::new),
        cell: Some(Box::new(Refinable {
            cell: cell.clone(),
            formula: formula.clone(),
            var: var.to_string(),
        })),
    })
}

/// What a completeness query is about, kept to split its cell further.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Refinable {
    cell: Cell,
    formula: Formula,
    var: String,
}

/// An unknown completeness query over a bounded open cell `lo < var < hi`, split at a
/// rational `m` inside: `lo < var < m`, `var = m`, `m < var < hi` (the formula resolved on the
/// cell is the same on each part); `None` for any other query.
pub(super) fn bisect(spec: &Spec, region: &Region, q: &SmtQuery) -> Option<Vec<SmtQuery>> {
    let r = q.cell.as_ref()?;
    let Cell::Open(Some(lo), Some(hi)) = &r.cell else {
        return None;
    };
    let m = super::cells::between(Some(lo), Some(hi))?;
    let what = q
        .case
        .split(',')
        .next()
        .unwrap_or("the formula")
        .to_string();
    [
        Cell::Open(Some(lo.clone()), Some(m.clone())),
        Cell::Point(m.clone()),
        Cell::Open(Some(m), Some(hi.clone())),
    ]
    .iter()
    .map(|c| completeness_query(spec, region, &r.formula, &r.var, c, case(&what, c, &r.var)).ok())
    .collect()
}

/// `exists t: O - c(t) in P` with the obstacle fixed at the constant point `(xo, yo)`: `unsat`
/// means no trajectory point reaches it (the check of a false alarm, [`super::confirm`]).
pub(super) fn point_query(
    spec: &Spec,
    region: &Region,
    xo: &Expr,
    yo: &Expr,
) -> Result<SmtQuery, VerifyError> {
    let syms = [("xo", "xo"), ("yo", "yo")];
    let mut enc = Enc::new(&syms, "p_");
    let (x, y) = (enc.expr(xo)?, enc.expr(yo)?);
    let mut any = Vec::new();
    for k in 0..spec.pieces.len() {
        let h = piece_hit(spec, region, k, &mut enc)?;
        enc.aux.extend(h.aux);
        enc.defs.extend(h.defs);
        any.push(h.hit);
    }
    let mut q = String::new();
    header(&mut q, QueryKind::Soundness, "QF_NRA", "the point", &[]);
    let _ = writeln!(q, "(declare-const t Real)");
    declare(&mut q, &enc);
    let _ = writeln!(q, "(assert (= xo {x}))\n(assert (= yo {y}))");
    let _ = writeln!(q, "(assert (or false {}))", any.join(" "));
    let _ = writeln!(q, "(check-sat)\n(get-value (xo yo t))\n(exit)");
    Ok(SmtQuery {
        kind: QueryKind::Soundness,
        case: "the point".into(),
        smt2: q,
        parts: Vec::new(),
        witness: None,
        cell: None,
    })
}

/// Writes each query to `DIR/<kind>.smt2` (`DIR/<kind>-<n>.smt2` when a direction has several,
/// numbered from 1 in order), and its witness query, if any, beside it
/// (`DIR/<kind>-<n>.witnesses.smt2`), creating `DIR`; returns the paths.
pub fn emit(queries: &[SmtQuery], dir: &Path) -> Result<Vec<PathBuf>, VerifyError> {
    let io = |e: std::io::Error, p: &Path| VerifyError::Io(format!("{}: {e}", p.display()));
    std::fs::create_dir_all(dir).map_err(|e| io(e, dir))?;
    let mut seen = std::collections::HashMap::new();
    queries
        .iter()
        .map(|q| {
            let of_kind = queries.iter().filter(|o| o.kind == q.kind).count();
            let n = seen.entry(q.kind.name()).or_insert(0);
            *n += 1;
            let name = if of_kind == 1 {
                format!("{}.smt2", q.kind.name())
            } else {
                format!("{}-{:02}.smt2", q.kind.name(), n)
            };
            let path = dir.join(&name);
            std::fs::write(&path, &q.smt2).map_err(|e| io(e, &path))?;
            let mut paths = vec![path];
            if let Some(w) = &q.witness {
                let path = dir.join(name.replace(".smt2", ".witnesses.smt2"));
                std::fs::write(&path, &w.smt2).map_err(|e| io(e, &path))?;
                paths.push(path);
            }
            Ok(paths)
        })
        .collect::<Result<Vec<_>, _>>()
        .map(|ps| ps.into_iter().flatten().collect())
}
