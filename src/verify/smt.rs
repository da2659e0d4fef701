//! Encoding the soundness and completeness obligations of a region as SMT-LIB queries.

use super::cells::{split_var, Cell, Split};
use super::encode::Enc;
use super::*;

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

/// [`symbols`] as the `(name, SMT name)` pairs an [`Enc`] reads.
pub(super) fn borrowed(owned: &[(String, String)]) -> Vec<(&str, &str)> {
    owned
        .iter()
        .map(|(a, b)| (a.as_str(), b.as_str()))
        .collect()
}

/// The spec's parameter names, in declaration order.
pub(super) fn param_names(spec: &Spec) -> Vec<&str> {
    spec.params.iter().map(|p| p.name.as_str()).collect()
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
pub(super) fn cell_constraint(
    enc: &mut Enc<'_>,
    cell: &Cell,
    var: &str,
) -> Result<Vec<String>, VerifyError> {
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
/// - soundness per piece `k` and per cell of the formula's own breakpoints (`cells::Split`):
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
    let (syms, names) = (borrowed(&owned), param_names(spec));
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
    let (syms, names) = (borrowed(&owned), param_names(spec));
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
