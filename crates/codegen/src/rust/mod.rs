//! Rust source of a formula: a self-contained module with `pub fn is_unsafe(..) -> bool` and
//! `pub fn is_unsafe_conservative(..) -> bool` (and its private fast path
//! `fn is_unsafe_certified(..) -> Option<bool>`).
//!
//! The generated function has the parameters first (in the order given), then `xo: f64,
//! yo: f64`. It needs no crate, allocates nothing and compiles with
//! `rustc --edition 2021 --crate-type rlib -D warnings`.
//!
//! **Semantics.** The verdict equals [`Formula::eval`] at every point where `eval` succeeds,
//! bit for bit: the same `f64` operations in the same order (`0.0 + a + b` where the sign of a
//! zero sum is observable, `powi` for integer powers, `sqrt` for `^(1/2)`, `powf` otherwise, real
//! odd roots of negative bases as in [`corners_expr::eval`]), a relation with a NaN operand is false
//! (`!=` true, as in Rust), and a piecewise expression with no applicable branch is NaN (where
//! `eval` reports [`corners_expr::EvalError::NoBranch`]).
//!
//! **Cost.** The conjuncts and disjuncts of every `and`/`or` are ordered by an estimated cost
//! ([`crate::cost`] with the [`RUST`] weights: linear relations before those with roots or trigonometric functions) and evaluated with
//! short-circuiting `&&`/`||`; reordering is exact because the generated code cannot fail.
//! Common subexpressions (the nodes of the formula's [`Dag`] used twice) are computed once, in a `let` placed in the innermost
//! block that contains all their uses, just before the first conjunct (or piecewise branch)
//! that needs them, so a shared subexpression of a clause that is skipped is never computed.
//! Evaluating a subexpression outside the branch that needs it could never change the verdict
//! (the code is pure and a NaN only matters where it is compared), so placement only affects
//! speed.
//!
//! **Conservative evaluation.** `is_unsafe_conservative` (same arguments) answers `false`
//! ("safe") only where the formula is false at the exact point and parameters over the reals:
//! rounding can only turn "safe" into "unsafe". It runs, in order:
//!
//! 1. `{name}_certified` (private, `-> Option<bool>`): plain evaluation's `f64` operations, each
//!    value with a bound of its distance to the exact real (the midpoint-radius balls of
//!    `corners_interval::ball`, the rules of `Program::eval_conservative`'s fast path: one
//!    copy). Each atom is decided (a comparison the bounds decide is the exact one) or `None`,
//!    which `?` returns at once; `&&`/`||` short-circuit on decided values as plain evaluation
//!    does, and a piecewise branch is chosen only on decided conditions, so `Some(v)` follows
//!    the exact path of the formula and `v` is the exact verdict. Inputs and exact numbers are
//!    passed as `f64` (their radius terms dropped at generation time: two inputs or exact
//!    numbers compare as `f64`, exactly; an input against a constant compares with the
//!    constant's enclosure); constant subexpressions are balls folded at generation time.
//!    Odd roots and `root_k` have no rule here (an unknown value, so a comparison reading one
//!    is undecided and step 3 decides it).
//! 2. Where it is `None` (within rounding of an atom's boundary, a domain edge, or an
//!    operation without a rule): `is_unsafe`'s "unsafe" stands (conservative may always say
//!    unsafe).
//! 3. Else the formula on outward-rounded intervals, with the arithmetic of
//!    `corners_detect::program::Program::eval_conservative`: the `corners-interval` crate's
//!    source, embedded as `mod corners_interval` (on std's elementary functions, assumed within
//!    the crate's 4-ulp widening of their result, as musl and glibc document), so the module
//!    still needs no crate. Every atom is three-valued (it may hold, it must hold), a piecewise
//!    value is the hull of the branches whose conditions may apply, and `and`/`or`
//!    short-circuit on "may hold"; its "safe" is a proof over the reals. A transition point
//!    `root_k` is enclosed by `corners_interval::root_enclosure` (a certified isolation over
//!    the coefficients' enclosures; unknown only at a double root or a near-tangency of its
//!    polynomial). Constant
//!    subexpressions (`sqrt(3)`, multiples of `pi`) are enclosed at generation time, with the
//!    same arithmetic, and emitted as literals.
//!
//! Away from the boundary (and from domain edges, poles and transition points `root_k`, which
//! step 3 encloses) step 1 decides and the verdict is `is_unsafe`'s. At an infinite or NaN
//! argument (no real point, so no exact verdict) step 1 decides an atom reading it only as
//! `is_unsafe` does (inputs compared as `f64`) and otherwise leaves it undecided. Cost: see BENCHMARKS.md ("is_unsafe_conservative
//! against is_unsafe").
//!
//! A symbol that is neither a parameter nor `xo`/`yo` makes the module fail to compile with a
//! `compile_error!` naming it.

use crate::cost::{half, order_by_cost, RUST};
use corners_expr::dag::{Dag, ENode, ExprId, FNode, FormulaId};
use corners_expr::{Formula, Func, Rational};
use num_traits::Signed;
use std::collections::{BTreeMap, BTreeSet, HashMap};
use std::fmt::Write;

mod affine;
mod emit;
mod fold;
mod scope;

use emit::{bare, is_snake_case, rust_ident, Mode, IV};
use std::cell::{Cell, RefCell};

/// The obstacle's coordinates, the trailing arguments of the generated function.
const COORDS: [&str; 2] = ["xo", "yo"];

/// A self-contained Rust module defining
/// `pub fn FN_NAME(p1: f64, ..., xo: f64, yo: f64) -> bool`, true exactly where `formula` is.
///
/// ```
/// use corners_codegen::rust;
/// use corners_expr::{Expr, Formula, Rel};
/// let f = Formula::rel(Expr::sym("xo") * Expr::sym("xo"), Rel::Le, Expr::sym("c"));
/// let src = rust::module(&f, &["c".to_string()], "is_unsafe");
/// assert!(src.contains("pub fn is_unsafe(c: f64, xo: f64, yo: f64) -> bool"));
/// assert!(src.contains("xo.powi(2) <= c"));
/// ```
pub fn module(formula: &Formula, params: &[String], fn_name: &str) -> String {
    module_with(formula, params, fn_name, &Options::default())
}

/// What a module says beyond [`module`]'s (the build-script API's extras; the default adds
/// nothing, which is what `corners region --format rust` prints).
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// More lines of the function's doc comment (without `/// `).
    pub doc: Vec<String>,
    /// Whether the items carry `#[allow(clippy::all, clippy::pedantic)]`, so that the host
    /// crate's lints do not fire on generated code (one comparison per bound, in the formula's
    /// order, rather than `(a..=b).contains(&x)`).
    pub allow_clippy: bool,
}

/// [`module`] with `options`.
pub fn module_with(
    formula: &Formula,
    params: &[String],
    fn_name: &str,
    options: &Options,
) -> String {
    let allow_clippy = if options.allow_clippy {
        "#[allow(clippy::all, clippy::pedantic)]\n"
    } else {
        ""
    };
    let ordered = order_by_cost(formula, &RUST);
    let mut names: Vec<String> = params.to_vec();
    for c in COORDS {
        if !names.iter().any(|n| n == c) {
            names.push(c.to_string());
        }
    }
    let mut g = Gen::new(Dag::new(&ordered), &names);
    let root = g.dag.root();
    g.count_root(root);
    g.build_scopes(root);
    g.place_bindings();
    let body = bare(g.emit_formula(root, 1));
    let body_iv = g.with_mode(Mode::May, || bare(g.emit_formula(root, 1)));
    let body_ball = g.with_mode(Mode::Ball, || bare(g.emit_formula(root, 1)));

    let mut out = String::new();
    out.push_str(
        "// Generated by corners (crates/codegen/src/rust/mod.rs): the unsafe region as a predicate.\n",
    );
    out.push_str("// Do not edit: regenerate from the spec.\n\n");
    let args: Vec<String> = names
        .iter()
        .map(|n| format!("{}: f64", g.ident(n)))
        .collect();
    let header = |out: &mut String, doc: &[&str], attrs: &str| {
        for line in doc {
            let _ = writeln!(out, "/// {line}");
        }
        for line in &options.doc {
            let _ = writeln!(out, "///{}{line}", if line.is_empty() { "" } else { " " });
        }
        out.push_str(attrs);
        out.push_str(allow_clippy);
        if names.iter().any(|n| !is_snake_case(n)) {
            let _ = writeln!(out, "#[allow(non_snake_case)]");
        }
    };
    let prologue = |out: &mut String, mode: Mode| {
        for bad in &g.unknown {
            let _ = writeln!(
                out,
                "    compile_error!(\"the symbol `{bad}` is neither a parameter nor xo/yo\");"
            );
        }
        for n in &names {
            let id = g.ident(n);
            if !g.used_syms.contains(n) {
                let _ = writeln!(out, "    let _ = {id};");
            } else if mode == Mode::May {
                let _ = writeln!(out, "    let {id} = {IV}Enclosure::point({id});");
            }
        }
    };
    header(
        &mut out,
        &["Whether an obstacle at `(xo, yo)` is in the unsafe region (touching counts as unsafe)."],
        "#[inline]\n",
    );
    let _ = writeln!(
        out,
        "pub fn {}({}) -> bool {{",
        rust_ident(fn_name),
        args.join(", ")
    );
    prologue(&mut out, Mode::Plain);
    let _ = writeln!(out, "    {body}");
    out.push_str("}\n\n");
    let certified = rust_ident(&format!("{fn_name}_certified"));
    let call_args = names
        .iter()
        .map(|n| g.ident(n))
        .collect::<Vec<_>>()
        .join(", ");
    header(
        &mut out,
        &[
            &format!("[`{}`]'s verdict where it is the exact one: the same `f64` operations, each value with", rust_ident(fn_name)),
            "a bound of its distance to the exact real (`corners_interval::ball`), `None` at the first",
            "comparison those bounds do not decide. A decided comparison is the exact one, so `Some(v)`",
            "follows the exact path of the formula over the reals and `v` is the exact verdict.",
        ],
        "#[inline(always)]\n",
    );
    let _ = writeln!(
        out,
        "fn {certified}({}) -> Option<bool> {{",
        args.join(", ")
    );
    prologue(&mut out, Mode::Ball);
    let _ = writeln!(out, "    Some({body_ball})");
    out.push_str("}\n\n");
    let conservative = rust_ident(&format!("{fn_name}_conservative"));
    let intervals = rust_ident(&format!("{fn_name}_intervals"));
    header(
        &mut out,
        &[
            &format!("[`{}`] with rounding resolved towards \"unsafe\": `false` (safe) is a proof over the reals", rust_ident(fn_name)),
            "that the exact point is outside the region. The exact verdict where the error bounds of",
            &format!("`{certified}` (private) decide every comparison on the path; else `true` where `is_unsafe` is,"),
            "else the formula on outward-rounded intervals (`corners_interval`), `true` where some atom is",
            "undecided (within rounding of the boundary or of a domain edge, or at a transition point",
            "`root_k` whose polynomial has a double root or a near-tangency there).",
        ],
        "#[inline]\n",
    );
    let _ = writeln!(out, "pub fn {conservative}({}) -> bool {{", args.join(", "));
    // The certified verdict first (exact); the rest out of line (near the boundary only).
    let _ = writeln!(
        out,
        "    if let Some(verdict) = {certified}({call_args}) {{\n        return verdict;\n    }}\n    {intervals}({call_args})\n}}\n"
    );
    header(
        &mut out,
        &[
            &format!("[`{conservative}`] where [`{certified}`] does not decide: `true` where"),
            &format!("[`{}`] is (conservative may always say unsafe), else the formula on outward-rounded", rust_ident(fn_name)),
            "intervals.",
        ],
        "#[cold]\n#[inline(never)]\n",
    );
    let _ = writeln!(out, "fn {intervals}({}) -> bool {{", args.join(", "));
    let _ = writeln!(
        out,
        "    if {}({call_args}) {{\n        return true;\n    }}",
        rust_ident(fn_name),
    );
    prologue(&mut out, Mode::May);
    let _ = writeln!(out, "    {body_iv}");
    out.push_str("}\n");
    if formula.has_root() {
        // The one f64 algorithm of `Expr::Root` (the corners-roots crate, verbatim).
        out.push_str("\n/// Real roots where a polynomial changes sign (corners' `root_k`).\n");
        out.push_str(allow_clippy);
        out.push_str("mod corners_roots {\n");
        embed(&mut out, ROOT_HELPER, 1);
        out.push_str("}\n");
    }
    // The interval arithmetic of `Program::eval_conservative` (the corners-interval crate,
    // verbatim), on std's elementary functions.
    out.push_str("\n/// Outward-rounded interval arithmetic (corners' conservative evaluation).\n");
    out.push_str(allow_clippy);
    out.push_str("#[allow(dead_code)]\nmod corners_interval {\n");
    out.push_str(ELEMENTARY);
    // The enclosure of `root_k` only where the formula has one.
    let root = formula
        .has_root()
        .then_some(("root", corners_interval::ROOT_SOURCE));
    for (name, source) in [
        ("interval", corners_interval::SOURCE),
        ("truth", corners_interval::TRUTH_SOURCE),
    ]
    .into_iter()
    .chain(root)
    {
        let _ = writeln!(out, "    mod {name} {{");
        embed(&mut out, source, 2);
        // `root` may be unused: a formula whose roots all fold to literals.
        let allow = if name == "root" {
            "#[allow(unused_imports)]\n    "
        } else {
            ""
        };
        let _ = writeln!(out, "    }}\n    {allow}pub use {name}::*;");
    }
    out.push_str("    pub mod ball {\n");
    embed(&mut out, corners_interval::BALL_SOURCE, 2);
    out.push_str("    }\n");
    out.push_str("}\n");
    out
}

/// Appends `source` indented by `depth` levels, its doc comments made plain ones (their
/// examples are no doctests of the host crate).
fn embed(out: &mut String, source: &str, depth: usize) {
    let pad = "    ".repeat(depth);
    for line in source.lines() {
        let trimmed = line.trim_start();
        let line = match trimmed
            .strip_prefix("///")
            .or_else(|| trimmed.strip_prefix("//!"))
        {
            Some(rest) => format!("{}//{rest}", &line[..line.len() - trimmed.len()]),
            None => line.to_string(),
        };
        if line.is_empty() {
            out.push('\n');
        } else {
            let _ = writeln!(out, "{pad}{line}");
        }
    }
}

/// std's elementary functions under the names `corners_interval`'s source calls
/// (`super::elementary::NAME`; `libm`'s in the crate).
const ELEMENTARY: &str = "    mod elementary {
        pub fn sin(x: f64) -> f64 { x.sin() }
        pub fn cos(x: f64) -> f64 { x.cos() }
        pub fn tan(x: f64) -> f64 { x.tan() }
        pub fn asin(x: f64) -> f64 { x.asin() }
        pub fn acos(x: f64) -> f64 { x.acos() }
        pub fn atan(x: f64) -> f64 { x.atan() }
        pub fn exp(x: f64) -> f64 { x.exp() }
        pub fn ln(x: f64) -> f64 { x.ln() }
        pub fn powf(x: f64, y: f64) -> f64 { x.powf(y) }
        pub fn sqrt(x: f64) -> f64 { x.sqrt() }
    }
";

/// The source of `corners_roots`, emitted into modules whose formula holds a root.
const ROOT_HELPER: &str = corners_roots::SOURCE;

/// An index into the expression arena (children always have smaller ids than parents).
type EId = ExprId;
/// An index into the formula arena.
type FId = FormulaId;
/// An index into the scope tree.
type SId = usize;

/// Where a scope's bindings may go: before the first child needing them (`Seq`: children are
/// evaluated conditionally, in order) or at the start of the block (`Strict`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Seq,
    Strict,
}

/// A block of the generated code that can hold `let` bindings.
#[derive(Clone, Debug)]
struct Scope {
    parent: Option<SId>,
    depth: usize,
    kind: Kind,
    children: Vec<SId>,
}

/// The code generator's state.
struct Gen {
    dag: Dag,
    /// Syntactic parents of each expression in the DAG.
    count: Vec<usize>,
    /// Whether the expression is bound to a `let`.
    shared: Vec<bool>,
    /// Whether a zero result's sign is observable (then a sum starts from `0.0 +`, as `eval`).
    zero_sign: Vec<bool>,
    scopes: Vec<Scope>,
    /// The scope of each formula node and of each piecewise (node, branch) value.
    f_scope: HashMap<FId, SId>,
    p_scope: HashMap<EId, SId>,
    v_scope: HashMap<(EId, usize), SId>,
    /// Scopes in which a shared expression is referenced outside shared definitions.
    direct: BTreeMap<EId, Vec<SId>>,
    /// Where each shared expression is bound, and before which child (for `Seq` scopes).
    bind: HashMap<EId, (SId, usize)>,
    at: BTreeMap<SId, BTreeMap<usize, Vec<EId>>>,
    /// Argument names, binding-name prefix, symbols seen.
    names: Vec<String>,
    prefix: String,
    used_syms: BTreeSet<String>,
    unknown: BTreeSet<String>,
    /// How formulas and expressions are being emitted.
    mode: Cell<Mode>,
    /// The affine form of each expression asked about (`affine`), or `None`.
    forms: RefCell<HashMap<EId, Option<affine::Form>>>,
}

impl Gen {
    fn new(dag: Dag, names: &[String]) -> Gen {
        let mut prefix = String::from("t");
        while names.iter().any(|n| n.starts_with(&prefix)) {
            prefix.push('_');
        }
        Gen {
            dag,
            count: Vec::new(),
            shared: Vec::new(),
            zero_sign: Vec::new(),
            scopes: Vec::new(),
            f_scope: HashMap::new(),
            p_scope: HashMap::new(),
            v_scope: HashMap::new(),
            direct: BTreeMap::new(),
            bind: HashMap::new(),
            at: BTreeMap::new(),
            names: names.to_vec(),
            prefix,
            used_syms: BTreeSet::new(),
            unknown: BTreeSet::new(),
            mode: Cell::new(Mode::Plain),
            forms: RefCell::new(HashMap::new()),
        }
    }

    fn ident(&self, name: &str) -> String {
        rust_ident(name)
    }

    // ---- sharing --------------------------------------------------------------------------

    fn count_root(&mut self, root: FId) {
        self.count = vec![0; self.dag.exprs().len()];
        self.zero_sign = vec![false; self.dag.exprs().len()];
        self.count_formula(root);
        self.shared = (0..self.dag.exprs().len())
            .map(|i| {
                self.count[i] >= 2
                    && !matches!(self.dag.expr(i), ENode::Num(_) | ENode::Pi | ENode::Sym(_))
            })
            .collect();
        // Sign-of-zero sensitivity flows from bases of odd negative powers (and of powers with a
        // symbolic exponent) down through the operations that preserve a zero's sign. Parents
        // have larger ids than children, so one descending pass propagates it.
        for id in (0..self.dag.exprs().len()).rev() {
            match self.dag.expr(id).clone() {
                ENode::Pow(b, x) => match self.rational(x) {
                    Some(q) if q.is_integer() => {
                        let odd = q.numer().bit(0);
                        if odd && (q.is_negative() || self.zero_sign[id]) {
                            self.zero_sign[b] = true;
                        }
                    }
                    Some(q) if *q == half() => {
                        if self.zero_sign[id] {
                            self.zero_sign[b] = true;
                        }
                    }
                    Some(_) => {}
                    None => self.zero_sign[b] = true,
                },
                ENode::Mul(fs) if self.zero_sign[id] => {
                    for f in fs {
                        self.zero_sign[f] = true;
                    }
                }
                ENode::Func(Func::Sin | Func::Tan | Func::Asin | Func::Atan, a)
                    if self.zero_sign[id] =>
                {
                    self.zero_sign[a] = true;
                }
                ENode::Piecewise(bs) if self.zero_sign[id] => {
                    for (v, _) in bs {
                        self.zero_sign[v] = true;
                    }
                }
                // A root's zero sign follows its coefficients' (`-c0 / c1`).
                ENode::Root(cs, _) if self.zero_sign[id] => {
                    for c in cs {
                        self.zero_sign[c] = true;
                    }
                }
                _ => {}
            }
        }
    }

    fn count_formula(&mut self, f: FId) {
        match self.dag.formula(f).clone() {
            FNode::True | FNode::False => {}
            FNode::Rel(a, _, b) => {
                self.count_expr(a);
                self.count_expr(b);
            }
            FNode::And(ps) | FNode::Or(ps) => {
                for p in ps {
                    self.count_formula(p);
                }
            }
            FNode::Not(p) => self.count_formula(p),
        }
    }

    fn count_expr(&mut self, e: EId) {
        self.count[e] += 1;
        if self.count[e] > 1 {
            return;
        }
        match self.dag.expr(e).clone() {
            ENode::Num(_) | ENode::Pi => {}
            ENode::Sym(s) => {
                if self.names.contains(&s) {
                    self.used_syms.insert(s);
                } else {
                    self.unknown.insert(s);
                }
            }
            ENode::Add(cs) | ENode::Mul(cs) => {
                for c in cs {
                    self.count_expr(c);
                }
            }
            ENode::Pow(b, x) => {
                self.count_expr(b);
                self.count_expr(x);
            }
            ENode::Func(_, a) => self.count_expr(a),
            ENode::Piecewise(bs) => {
                for (v, c) in bs {
                    self.count_formula(c);
                    self.count_expr(v);
                }
            }
            ENode::Root(cs, _) => {
                for c in cs {
                    self.count_expr(c);
                }
            }
        }
    }

    fn rational(&self, e: EId) -> Option<&Rational> {
        self.dag.rational(e)
    }
}

#[cfg(test)]
mod tests {
    use super::emit::f64_lit;
    use super::*;
    use corners_expr::{Expr, Rel};

    /// The plain, certified and conservative functions of a module `all`.
    fn parts(all: &str) -> (&str, &str, &str) {
        let (plain, rest) = all.split_once("fn is_unsafe_certified").unwrap();
        let (certified, rest) = rest.split_once("pub fn is_unsafe_conservative").unwrap();
        (
            plain,
            certified,
            rest.split("mod corners_interval").next().unwrap(),
        )
    }

    fn x() -> Expr {
        Expr::sym("xo")
    }
    fn y() -> Expr {
        Expr::sym("yo")
    }

    #[test]
    fn shared_subexpressions_are_bound_once() {
        let s = (x() + Expr::int(1)).sqrt();
        let f = Formula::and([
            Formula::rel(y(), Rel::Le, Expr::int(3)),
            Formula::rel(s.clone() * y(), Rel::Le, Expr::int(1)),
            Formula::rel(s.clone() + y(), Rel::Ge, Expr::int(0)),
        ]);
        let all = module(&f, &[], "is_unsafe");
        let (src, certified, conservative) = parts(&all);
        assert_eq!(src.matches(".sqrt()").count(), 1, "{src}");
        assert_eq!(certified.matches(".sqrt()").count(), 1, "{certified}");
        assert_eq!(conservative.matches(".sqrt()").count(), 1, "{conservative}");
        assert!(certified.contains("let t"), "{certified}");
        assert!(src.contains("let t"), "{src}");
        // The cheap linear test comes first, the binding after it.
        let cheap = src.find("yo <= 3e0").unwrap_or(usize::MAX);
        let bind = src.find("let t").unwrap_or(0);
        assert!(cheap < bind, "{src}");
    }

    #[test]
    fn constants_are_enclosed_at_generation_time() {
        let three = Expr::int(3);
        let f = Formula::rel(x(), Rel::Le, three.sqrt() * y() + Expr::Pi * Expr::int(2));
        let all = module(&f, &[], "is_unsafe");
        let (plain, certified, conservative) = parts(&all);
        assert!(plain.contains(".sqrt()"), "{plain}");
        assert!(
            conservative.starts_with(
                "(xo: f64, yo: f64) -> bool {\n    if let Some(verdict) = is_unsafe_certified(xo, yo) {\n        return verdict;\n    }\n    is_unsafe_intervals(xo, yo)\n}"
            ) && conservative.contains(
                "fn is_unsafe_intervals(xo: f64, yo: f64) -> bool {\n    if is_unsafe(xo, yo) {\n        return true;\n    }"
            ),
            "{conservative}"
        );
        for body in [certified, conservative] {
            assert!(!body.contains(".sqrt()") && !body.contains("PI"), "{body}");
        }
        // On balls the atom is affine: `ball::affine(m0, R0, [(m, R, input), ..])`, with
        // `[m - R, m + R]` holding 2 pi (the constant) and sqrt(3) (yo's coefficient).
        let (_, call) = certified.split_once("ball::affine(").unwrap();
        let numbers: Vec<f64> = call
            .split([',', '(', ')', '[', ']'])
            .map_while(|t| (!t.contains('?')).then_some(t))
            .filter_map(|t| t.trim().parse::<f64>().ok())
            .collect();
        let balls: Vec<(f64, f64)> = numbers.chunks(2).map(|c| (c[0], c[1])).collect();
        let q = |v: f64| Rational::from_float(v).unwrap();
        let three = Rational::from_integer(3.into());
        let tau = std::f64::consts::TAU;
        assert_eq!(balls.len(), 3, "{certified}");
        assert!(
            balls.iter().any(|&(v, e)| {
                let (lo, hi) = (q(v) - q(e), q(v) + q(e));
                lo.clone() * lo < three && three < hi.clone() * hi && e < 2e-15
            }),
            "{balls:?}"
        );
        assert!(
            balls
                .iter()
                .any(|&(v, e)| v - e < tau && tau < v + e && e < 1e-14),
            "{balls:?}"
        );
        // Two literals: one encloses sqrt(3) (lo^2 < 3 < hi^2 in exact arithmetic), the other
        // 2 pi (its bounds either side of the nearest float, at most a few ulps apart).
        let lits: Vec<(f64, f64)> = conservative
            .split("Enclosure::new(")
            .skip(1)
            .map(|lit| {
                let mut b = lit.split(", ").map(|t| t.parse::<f64>().unwrap());
                (b.next().unwrap(), b.next().unwrap())
            })
            .collect();
        assert_eq!(lits.len(), 2, "{conservative}");
        assert!(
            lits.iter()
                .any(|&(lo, hi)| q(lo) * q(lo) < three && three < q(hi) * q(hi)),
            "{lits:?}"
        );
        assert!(
            lits.iter()
                .any(|&(lo, hi)| lo < tau && tau < hi && hi - lo < 1e-14),
            "{lits:?}"
        );
    }

    #[test]
    fn unused_parameters_are_silenced() {
        let f = Formula::rel(x(), Rel::Lt, Expr::int(0));
        let src = module(&f, &["w".into(), "h".into()], "is_unsafe");
        assert!(
            src.contains("let _ = w;") && src.contains("let _ = h;") && src.contains("let _ = yo;"),
            "{src}"
        );
    }

    #[test]
    fn unknown_symbols_fail_loudly() {
        let f = Formula::rel(Expr::sym("z"), Rel::Lt, Expr::int(0));
        assert!(module(&f, &[], "is_unsafe").contains("compile_error!"));
    }

    #[test]
    fn literals_round_trip() {
        assert_eq!(f64_lit(0.75, false), "7.5e-1");
        assert_eq!(f64_lit(-2.0, true), "(-2e0_f64)");
        let third = 1.0f64 / 3.0;
        assert_eq!(f64_lit(third, false).parse::<f64>().ok(), Some(third));
    }

    #[test]
    fn roots_call_the_embedded_helper_only_when_needed() {
        let a = Expr::sym("a");
        let cubic = Expr::root(
            vec![Expr::zero(), Expr::int(-1), Expr::zero(), a.clone()],
            3,
        );
        let f = Formula::rel(cubic, Rel::Le, x());
        let r = module(&f, &["a".to_string()], "is_unsafe");
        assert!(
            r.contains("corners_roots::sign_change_root(&[0e0, -1e0, 0e0, a], 3)"),
            "{r}"
        );
        assert!(r.contains("mod corners_roots {"), "{r}");
        assert!(r.contains("pub fn sign_change_root("), "{r}");
        let plain = Formula::rel(a, Rel::Le, x());
        assert!(!module(&plain, &["a".to_string()], "f").contains("corners_roots"));
    }

    #[test]
    fn build_options_add_the_doc_and_the_lint_allowances() {
        let f = Formula::rel(x(), Rel::Le, Expr::sym("w"));
        let plain = module(&f, &["w".to_string()], "is_unsafe");
        let options = Options {
            doc: vec![String::new(), "Arguments: `w`, `xo`, `yo`.".to_string()],
            allow_clippy: true,
        };
        let built = module_with(&f, &["w".to_string()], "is_unsafe", &options);
        assert!(
            !plain.contains("clippy") && !plain.contains("Arguments"),
            "{plain}"
        );
        assert!(
            built.contains("///\n/// Arguments: `w`, `xo`, `yo`.\n#[inline]\n#[allow(clippy::all, clippy::pedantic)]\npub fn"),
            "{built}"
        );
    }
}
