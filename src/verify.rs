//! `corners verify SPEC`: an independent check, by an SMT solver, that the generated formula is
//! exactly the implicit formulation of DESIGN.md:
//!
//! ```text
//! unsafe(O)  <=>  exists a piece k and t in its domain:  O - c_k(t) in P
//! ```
//!
//! where `c_k(t)` is `(t, f_k(t))` for a `y = f(x)` piece and `(f_k(t), t)` for `x = f(y)`, and
//! `P` is the effective polygon (the vehicle plus the reflected obstacle, [`Region::polygon`]),
//! closed: `O - c in P` is "on the inner side of every edge, or on it".
//!
//! The equivalence `formula XOR implicit` must be unsatisfiable. The inner existential sits
//! under the XOR, so [`smt_queries`] splits it in two queries, each of which must be `unsat`:
//!
//! - **soundness** (no missed detection): `not formula(xo, yo)` and, for one real `t`,
//!   `OR_k (t in dom_k and O - c_k(t) in P)`. Purely existential: `QF_NRA` when the pieces are
//!   algebraic. A model is an unsafe point the formula calls safe.
//! - **completeness** (no false alarm): `formula(xo, yo)` and
//!   `forall t. not (t in dom_k and O - c_k(t) in P)` for every piece `k` (one universal
//!   quantifier over the reals per piece, `NRA`); z3 decides it for polynomial pieces with its
//!   `nlqsat` tactic (`corners` runs z3 with `(check-sat-using (then elim-term-ite nlqsat))`). A model is a point the formula calls
//!   unsafe that no trajectory point reaches.
//!
//! # Encoding
//!
//! Numbers are exact (`(/ 1.0 4.0)`); `x^n` is a product (`n <= 8`) or `(^ x n)`, `x^-n` is
//! `(/ 1.0 x^n)`; `sqrt(e)` and every rational power `e^(p/q)` get an auxiliary real `r` with
//! `r^q = e` (and `r >= 0`, guarded by `e >= 0`, for even `q`), then `r^p`; `abs` and
//! `piecewise` are `ite` chains (a piecewise with no `true` branch gets a fresh unconstrained
//! value where no branch applies). Auxiliaries of the formula are existential (top level);
//! those of the trajectory are bound with `t` under the `forall`, as a premise. `pi` and the
//! transcendental functions (`sin cos tan asin acos atan exp log`) are not expressible in
//! nonlinear real arithmetic: [`smt_queries`] refuses them with
//! [`VerifyError::Unsupported`] (`unsupported for SMT: sin`). Every parameter must be set.
//!
//! The files are plain SMT-LIB 2 (`set-logic`, `declare-const`, `assert`, `check-sat`,
//! `get-value (xo yo)`), readable by z3, cvc5 and yices (yices has no quantifiers).
//!
//! # Running a solver
//!
//! [`run_solver`] runs `z3`, `cvc5` or `yices-smt2` from `PATH` on one query with a time limit
//! (for z3, when no `z3` executable is found, the `z3` Python module — PyPI `z3-solver` — is
//! driven through `python3`). [`verify`] runs both queries and gives a [`VerifyReport`]:
//!
//! - `verified`: both queries are `unsat`;
//! - `counterexample: xo=.. yo=..`: a model, followed by the formula's value there and a
//!   brute-force check of the implicit formulation (dense sampling of every piece, exact
//!   geometry in `f64`), so a reader sees whether the point really is a missed point or a
//!   false alarm;
//! - `unknown (timeout)` or `unknown (REASON)`: the solver gave no answer.
//!
//! ```
//! use corners::verify::{smt_queries, QueryKind};
//! let spec = corners::lang::parse("vehicle rectangle(2, 2)\ntrajectory\n    y = x for 0 <= x <= 1\n", "s").unwrap();
//! let region = corners::region::generate(&spec).unwrap();
//! let q = smt_queries(&spec, &region).unwrap();
//! assert_eq!(q[0].kind, QueryKind::Soundness);
//! assert!(q[0].smt2.contains("(check-sat)") && q[1].smt2.contains("(forall ((t Real)"));
//! ```

use crate::expr::{Expr, Formula, Func, Rational, Rel};
use crate::lang::{Axis, Spec};
use crate::region::Region;
use std::fmt::{self, Write as _};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

/// Why a spec cannot be verified, or the solver could not be run.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum VerifyError {
    /// The formula or the trajectory uses something nonlinear real arithmetic cannot express.
    #[error("unsupported for SMT: {0}")]
    Unsupported(String),
    /// A parameter (or another symbol) has no value.
    #[error("the symbol `{0}` has no value: set every parameter with --set")]
    Unset(String),
    /// The solver could not be started or failed.
    #[error("solver: {0}")]
    Solver(String),
    /// Writing the `.smt2` files failed.
    #[error("{0}")]
    Io(String),
}

/// Which half of the equivalence a query checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum QueryKind {
    /// `not formula and exists t: hit` (a model is a missed detection).
    Soundness,
    /// `formula and forall t: not hit` (a model is a false alarm).
    Completeness,
}

impl QueryKind {
    /// `soundness` or `completeness`.
    pub fn name(self) -> &'static str {
        match self {
            QueryKind::Soundness => "soundness",
            QueryKind::Completeness => "completeness",
        }
    }

    /// What a model of the query means.
    pub fn meaning(self) -> &'static str {
        match self {
            QueryKind::Soundness => "missed detection: the formula says safe, the point is unsafe",
            QueryKind::Completeness => {
                "false alarm: the formula says unsafe, no trajectory point reaches the point"
            }
        }
    }
}

/// One SMT-LIB 2 query; `unsat` is the good answer.
#[derive(Clone, Debug, PartialEq)]
pub struct SmtQuery {
    /// Which half it checks.
    pub kind: QueryKind,
    /// The SMT-LIB 2 text, ending with `(check-sat)` and `(get-value (xo yo))`.
    pub smt2: String,
}

/// A supported SMT solver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Solver {
    /// Z3 (`z3`, or the `z3` Python module).
    Z3,
    /// cvc5 (`cvc5`).
    Cvc5,
    /// Yices 2 (`yices-smt2`; no quantifiers).
    Yices,
}

impl std::str::FromStr for Solver {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        match s {
            "z3" => Ok(Solver::Z3),
            "cvc5" => Ok(Solver::Cvc5),
            "yices" => Ok(Solver::Yices),
            _ => Err(format!("unknown solver `{s}` (expected z3, cvc5 or yices)")),
        }
    }
}

impl Solver {
    /// Its name on the command line.
    pub fn name(self) -> &'static str {
        match self {
            Solver::Z3 => "z3",
            Solver::Cvc5 => "cvc5",
            Solver::Yices => "yices",
        }
    }
}

/// What a solver said about one query.
#[derive(Clone, Debug, PartialEq)]
pub enum SolverAnswer {
    /// No model: this half holds.
    Unsat,
    /// A model: the values of `xo`, `yo` (and `t` for soundness), NaN when unreadable.
    Sat {
        /// `xo`.
        xo: f64,
        /// `yo`.
        yo: f64,
    },
    /// No answer: `timeout`, or the solver's reason.
    Unknown(String),
}

// ---------------------------------------------------------------------------------------------
// Encoding
// ---------------------------------------------------------------------------------------------

/// Terms under construction: symbol names, and the auxiliaries introduced so far.
struct Enc<'a> {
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
fn real(q: &Rational) -> String {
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
fn small(n: &impl ToString) -> Option<i64> {
    n.to_string().parse().ok()
}

fn power(base: &str, n: u32) -> String {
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
            Expr::Root { .. } => {
                return Err(VerifyError::Unsupported(
                    "a real algebraic root (root_k, a symbolic transition point)".into(),
                ))
            }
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
struct PieceHit {
    aux: Vec<String>,
    defs: Vec<String>,
    hit: String,
}

/// Every piece's [`PieceHit`]; the polygon's auxiliaries (constants) go to `top`.
///
/// Domains are closed, as the generator's (an open end `x > 5` becomes `5 <= x`): the unsafe
/// region is the closed set of DESIGN.md, the closure of the union over the open domain.
fn piece_hits(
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

fn header(out: &mut String, kind: QueryKind, logic: &str) {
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
    let _ = writeln!(out, "(set-logic {logic})");
    let _ = writeln!(out, "(set-option :produce-models true)");
    let _ = writeln!(out, "(declare-const xo Real)");
    let _ = writeln!(out, "(declare-const yo Real)");
}

fn declare(out: &mut String, enc: &Enc<'_>) {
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

// ---------------------------------------------------------------------------------------------
// Running a solver
// ---------------------------------------------------------------------------------------------

/// The executable `name` on `PATH`, if any.
fn on_path(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

/// The Python script that drives the `z3` module on an `.smt2` file (argv: file, timeout ms).
const Z3_PY: &str = r#"
import sys, z3
s = z3.Then("elim-term-ite", "nlqsat").solver() if sys.argv[3] == "qe" else z3.Solver()
s.set(timeout=int(sys.argv[2]))
s.from_file(sys.argv[1])
r = s.check()
print(r)
if r == z3.sat:
    m = s.model()
    out = []
    for d in m.decls():
        if d.name() in ("xo", "yo", "t"):
            v = m[d]
            if z3.is_algebraic_value(v):
                v = v.approx(30)
            out.append("(%s %s)" % (d.name(), v.as_decimal(30)))
    print("(" + " ".join(out) + ")")
elif r == z3.unknown:
    print(s.reason_unknown())
"#;

/// Whether `z3` can run: an executable on `PATH`, or the Python module.
pub fn z3_available() -> bool {
    z3_command().is_some()
}

fn z3_command() -> Option<Vec<String>> {
    if let Some(p) = on_path("z3") {
        if Command::new(&p)
            .arg("-version")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
        {
            return Some(vec![p.display().to_string()]);
        }
    }
    let ok = Command::new("python3")
        .args(["-c", "import z3"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    ok.then(|| vec!["python3".into(), "-c".into(), Z3_PY.into()])
}

/// Runs a command with a wall-clock limit; `None` when it was killed.
fn run_limited(mut cmd: Command, limit: Duration) -> Result<Option<String>, VerifyError> {
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| VerifyError::Solver(format!("cannot start {cmd:?}: {e}")))?;
    let start = Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(_)) => break,
            Ok(None) if start.elapsed() > limit => {
                let _ = child.kill();
                let _ = child.wait();
                return Ok(None);
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => return Err(VerifyError::Solver(e.to_string())),
        }
    }
    let mut out = String::new();
    if let Some(mut s) = child.stdout.take() {
        let _ = s.read_to_string(&mut out);
    }
    let mut err = String::new();
    if let Some(mut s) = child.stderr.take() {
        let _ = s.read_to_string(&mut err);
    }
    out.push_str(&err);
    Ok(Some(out))
}

/// Runs `solver` on one query with a time limit and reads its answer.
///
/// z3 runs as `z3 -smt2 -t:MS pp.decimal=true FILE` (or through the Python module), cvc5 as
/// `cvc5 --lang=smt2 --tlimit-per=MS FILE`, yices as `yices-smt2 --timeout=S FILE`; the query
/// goes through a temporary file. The process is killed one second past the limit.
pub fn run_solver(
    query: &SmtQuery,
    solver: Solver,
    timeout: Duration,
) -> Result<SolverAnswer, VerifyError> {
    let dir = std::env::temp_dir().join(format!(
        "corners-verify-{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
    ));
    // z3's default tactic gives up on the quantified query; nlqsat (after removing
    // term-level ite) decides it.
    let qe = solver == Solver::Z3 && query.kind == QueryKind::Completeness;
    let mut run = query.clone();
    if qe {
        run.smt2 = run.smt2.replace(
            "(check-sat)",
            "(check-sat-using (then elim-term-ite nlqsat))",
        );
    }
    let path = emit(std::slice::from_ref(&run), &dir)?.remove(0);
    let ms = timeout.as_millis().max(1).to_string();
    let secs = timeout.as_secs().max(1).to_string();
    let file = path.display().to_string();
    let cmd = match solver {
        Solver::Z3 => {
            let z3 = z3_command().ok_or_else(|| {
                VerifyError::Solver(
                    "z3 not found: install it (python3 -m pip install z3-solver)".into(),
                )
            })?;
            let mut c = Command::new(&z3[0]);
            if z3.len() == 1 {
                c.args([
                    "-smt2",
                    &format!("-t:{ms}"),
                    "pp.decimal=true",
                    "pp.decimal_precision=30",
                    &file,
                ]);
            } else {
                c.args(&z3[1..])
                    .arg(&file)
                    .arg(&ms)
                    .arg(if qe { "qe" } else { "" });
            }
            c
        }
        Solver::Cvc5 => {
            let p = on_path("cvc5").ok_or_else(|| VerifyError::Solver("cvc5 not found".into()))?;
            let mut c = Command::new(p);
            c.args(["--lang=smt2", &format!("--tlimit-per={ms}"), &file]);
            c
        }
        Solver::Yices => {
            let p = on_path("yices-smt2")
                .ok_or_else(|| VerifyError::Solver("yices-smt2 not found".into()))?;
            let mut c = Command::new(p);
            c.args([format!("--timeout={secs}"), file.clone()]);
            c
        }
    };
    let out = run_limited(cmd, timeout + Duration::from_secs(1));
    let _ = std::fs::remove_dir_all(&dir);
    let Some(out) = out? else {
        return Ok(SolverAnswer::Unknown("timeout".into()));
    };
    Ok(parse_answer(&out))
}

static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Reads `sat` / `unsat` / `unknown` and the `get-value` list.
fn parse_answer(out: &str) -> SolverAnswer {
    let mut lines = out.lines().map(str::trim).filter(|l| !l.is_empty());
    match lines.next() {
        Some("unsat") => SolverAnswer::Unsat,
        Some("sat") => {
            let rest: String = lines.collect::<Vec<_>>().join(" ");
            let get = |name: &str| value_of(&rest, name).unwrap_or(f64::NAN);
            SolverAnswer::Sat {
                xo: get("xo"),
                yo: get("yo"),
            }
        }
        Some("timeout") => SolverAnswer::Unknown("timeout".into()),
        Some("unknown") => {
            let reason = lines
                .next()
                .unwrap_or("")
                .trim_matches(|c| c == '"' || c == ')');
            let reason = if reason.contains("timeout") || reason.contains("canceled") {
                "timeout".to_string()
            } else if reason.is_empty() || reason.starts_with('(') {
                "the solver said unknown".to_string()
            } else {
                reason.to_string()
            };
            SolverAnswer::Unknown(reason)
        }
        Some(other) => SolverAnswer::Unknown(format!("unexpected solver output: {other}")),
        None => SolverAnswer::Unknown("no solver output".into()),
    }
}

/// An s-expression.
#[derive(Debug)]
enum Sx {
    Atom(String),
    List(Vec<Sx>),
}

fn sx_parse(tokens: &mut std::iter::Peekable<std::vec::IntoIter<String>>) -> Option<Sx> {
    let tok = tokens.next()?;
    if tok == "(" {
        let mut items = Vec::new();
        while tokens.peek().is_some_and(|t| t != ")") {
            items.push(sx_parse(tokens)?);
        }
        tokens.next();
        Some(Sx::List(items))
    } else {
        Some(Sx::Atom(tok))
    }
}

fn sx_value(s: &Sx) -> Option<f64> {
    match s {
        Sx::Atom(a) => a.trim_end_matches('?').parse().ok(),
        Sx::List(items) => match items.as_slice() {
            [Sx::Atom(op), x] if op == "-" => Some(-sx_value(x)?),
            [Sx::Atom(op), x, y] if op == "/" => Some(sx_value(x)? / sx_value(y)?),
            [Sx::Atom(op), x, y] if op == "-" => Some(sx_value(x)? - sx_value(y)?),
            _ => None,
        },
    }
}

/// The value of `name` in a `get-value` answer `((xo 1.5) (yo (- 2.0)))`.
fn value_of(text: &str, name: &str) -> Option<f64> {
    let spaced = text.replace('(', " ( ").replace(')', " ) ");
    let tokens: Vec<String> = spaced.split_whitespace().map(String::from).collect();
    let mut it = tokens.into_iter().peekable();
    let mut all = Vec::new();
    while it.peek().is_some() {
        all.push(sx_parse(&mut it)?);
    }
    fn find(s: &Sx, name: &str) -> Option<f64> {
        match s {
            Sx::List(items) => match items.as_slice() {
                [Sx::Atom(n), v] if n == name => sx_value(v),
                _ => items.iter().find_map(|i| find(i, name)),
            },
            Sx::Atom(_) => None,
        }
    }
    all.iter().find_map(|s| find(s, name))
}

// ---------------------------------------------------------------------------------------------
// Brute force and the report
// ---------------------------------------------------------------------------------------------

/// The brute-force check of the implicit formulation at one point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct BruteForce {
    /// The largest depth found: the signed distance of `O - c(t)` inside `P` (positive inside,
    /// negative outside), maximised over the samples of every piece.
    pub depth: f64,
    /// The piece (0-based) and the independent variable's value where it was found.
    pub at: Option<(usize, f64)>,
}

impl BruteForce {
    /// Clearly unsafe (deeper than `tol` inside).
    pub fn is_unsafe(&self, tol: f64) -> bool {
        self.depth > tol
    }

    /// Clearly safe (farther than `tol` outside).
    pub fn is_safe(&self, tol: f64) -> bool {
        self.depth < -tol
    }
}

/// Picks a coordinate of a vertex.
type Coord = fn(&(f64, f64)) -> f64;

/// Samples every piece where it can reach `(xo, yo)` (the range of the independent variable
/// within the polygon's extent of the point) at `samples` points and keeps the deepest.
pub fn brute_force(spec: &Spec, region: &Region, xo: f64, yo: f64, samples: usize) -> BruteForce {
    let env: [(&str, f64); 0] = [];
    let poly: Vec<(f64, f64)> = region
        .polygon
        .iter()
        .map(|(x, y)| {
            (
                x.eval(&env).unwrap_or(f64::NAN),
                y.eval(&env).unwrap_or(f64::NAN),
            )
        })
        .collect();
    let n = poly.len();
    let depth_at = |dx: f64, dy: f64| -> f64 {
        (0..n)
            .map(|i| {
                let (xi, yi) = poly[i];
                let (xj, yj) = poly[(i + 1) % n];
                let (ex, ey) = (xj - xi, yj - yi);
                (ex * (dy - yi) - ey * (dx - xi)) / ex.hypot(ey)
            })
            .fold(f64::INFINITY, f64::min)
    };
    let mut best = BruteForce {
        depth: f64::NEG_INFINITY,
        at: None,
    };
    for (k, piece) in spec.pieces.iter().enumerate() {
        let var = piece.var.name();
        let (along, pick): (f64, Coord) = match piece.var {
            Axis::X => (xo, |p| p.0),
            Axis::Y => (yo, |p| p.1),
        };
        let (lo_e, hi_e) = poly
            .iter()
            .map(pick)
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), v| {
                (a.min(v), b.max(v))
            });
        let b = |b: &Option<crate::lang::Bound>, d: f64| {
            b.as_ref()
                .map(|b| b.value.eval(&env).unwrap_or(d))
                .unwrap_or(d)
        };
        let lo = b(&piece.lo, f64::NEG_INFINITY).max(along - hi_e);
        let hi = b(&piece.hi, f64::INFINITY).min(along - lo_e);
        if lo.is_nan() || hi.is_nan() || lo > hi {
            continue;
        }
        for i in 0..=samples {
            let t = lo + (hi - lo) * (i as f64) / (samples.max(1) as f64);
            let Ok(v) = piece.f.eval(&[(var, t)]) else {
                continue;
            };
            let (cx, cy) = match piece.var {
                Axis::X => (t, v),
                Axis::Y => (v, t),
            };
            let d = depth_at(xo - cx, yo - cy);
            if d > best.depth {
                best = BruteForce {
                    depth: d,
                    at: Some((k, t)),
                };
            }
        }
    }
    best
}

/// What [`verify`] found for one query.
#[derive(Clone, Debug, PartialEq)]
pub struct QueryOutcome {
    /// The query.
    pub kind: QueryKind,
    /// The solver's answer.
    pub answer: SolverAnswer,
    /// For a model: the formula's value there (`None` when it cannot be evaluated).
    pub formula: Option<bool>,
    /// For a model: the brute-force check there.
    pub brute: Option<BruteForce>,
}

/// The overall verdict.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict {
    /// Both queries are `unsat`.
    Verified,
    /// A model of one query.
    Counterexample {
        /// `xo`.
        xo: f64,
        /// `yo`.
        yo: f64,
    },
    /// No answer (`timeout`, or a reason).
    Unknown(String),
}

/// The result of [`verify`]; its `Display` starts with the verdict line.
#[derive(Clone, Debug, PartialEq)]
pub struct VerifyReport {
    /// The solver used.
    pub solver: Solver,
    /// One outcome per query run (running stops at the first model).
    pub outcomes: Vec<QueryOutcome>,
    /// The verdict.
    pub verdict: Verdict,
}

impl fmt::Display for VerifyReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match &self.verdict {
            Verdict::Verified => writeln!(f, "verified")?,
            Verdict::Counterexample { xo, yo } => writeln!(f, "counterexample: xo={xo} yo={yo}")?,
            Verdict::Unknown(r) => writeln!(f, "unknown ({r})")?,
        }
        for o in &self.outcomes {
            let answer = match &o.answer {
                SolverAnswer::Unsat => "unsat".to_string(),
                SolverAnswer::Sat { .. } => format!("sat ({})", o.kind.meaning()),
                SolverAnswer::Unknown(r) => format!("unknown ({r})"),
            };
            writeln!(f, "  {} ({}): {answer}", o.kind.name(), self.solver.name())?;
            if let Some(v) = o.formula {
                writeln!(
                    f,
                    "    formula there: {}",
                    if v { "unsafe" } else { "safe" }
                )?;
            } else if matches!(o.answer, SolverAnswer::Sat { .. }) {
                writeln!(f, "    formula there: cannot be evaluated")?;
            }
            if let Some(b) = o.brute {
                let what = if b.is_unsafe(1e-9) {
                    "unsafe"
                } else if b.is_safe(1e-9) {
                    "safe"
                } else {
                    "on the boundary"
                };
                write!(f, "    brute force there: {what} (depth {:.3e}", b.depth)?;
                if let Some((k, t)) = b.at {
                    write!(f, " at piece {}, t = {t}", k + 1)?;
                }
                writeln!(f, ")")?;
            }
        }
        Ok(())
    }
}

/// `corners verify`: builds both queries, runs `solver` on each (soundness first, stopping at
/// the first model) and checks a model by evaluating the formula and by brute force.
pub fn verify(
    spec: &Spec,
    region: &Region,
    solver: Solver,
    timeout: Duration,
) -> Result<VerifyReport, VerifyError> {
    let queries = smt_queries(spec, region)?;
    let mut outcomes = Vec::new();
    let mut verdict = Verdict::Verified;
    for q in &queries {
        let answer = run_solver(q, solver, timeout)?;
        let (mut formula, mut brute) = (None, None);
        match &answer {
            SolverAnswer::Unsat => {}
            SolverAnswer::Sat { xo, yo } => {
                formula = region.formula.eval(&[("xo", *xo), ("yo", *yo)]).ok();
                brute = Some(brute_force(spec, region, *xo, *yo, 200_000));
                verdict = Verdict::Counterexample { xo: *xo, yo: *yo };
            }
            SolverAnswer::Unknown(r) => {
                if verdict == Verdict::Verified {
                    verdict = Verdict::Unknown(r.clone());
                }
            }
        }
        let stop = matches!(answer, SolverAnswer::Sat { .. });
        outcomes.push(QueryOutcome {
            kind: q.kind,
            answer,
            formula,
            brute,
        });
        if stop {
            break;
        }
    }
    Ok(VerifyReport {
        solver,
        outcomes,
        verdict,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_models() {
        assert_eq!(
            parse_answer("sat\n((xo 1.5)\n (yo (- 2.25)))\n"),
            SolverAnswer::Sat { xo: 1.5, yo: -2.25 }
        );
        assert_eq!(
            parse_answer("sat\n((xo (/ 1.0 4.0)) (yo 1.73205?))"),
            SolverAnswer::Sat {
                xo: 0.25,
                yo: 1.73205
            }
        );
        assert_eq!(
            parse_answer("unsat\n(error \"model not available\")"),
            SolverAnswer::Unsat
        );
        assert_eq!(
            parse_answer("unknown\n(:reason-unknown \"canceled\")"),
            SolverAnswer::Unknown("timeout".into())
        );
    }

    #[test]
    fn numbers() {
        assert_eq!(
            real(&Rational::new((-3).into(), 4.into())),
            "(- (/ 3.0 4.0))"
        );
        assert_eq!(power("x", 3), "(* x x x)");
    }
}
