//! Compiled regions (`corners::compile` -> `corners::detect::program`) against the tree walk
//! `Formula::eval`: the same verdict, bit for bit, and an error exactly where it errs.
//!
//! - every example of `examples/*.corners` (symbolic ones instantiated at the values below),
//!   on more than 10,000 points each: uniform ones, then points within a few ulps of the
//!   boundary found by bisecting segments between an unsafe and a safe point;
//! - random formulas (proptest) with radicals, odd roots, trig, piecewise (also without a
//!   final `true` branch), `not`, NaN and signed-zero inputs, built both through the
//!   canonicalising constructors and as raw trees;
//! - programs read back from JSON, and corrupted ones rejected with an error.

use corners::compile::{compile, CompiledRegion};
use corners::detect::program::{Op, Program, ProgramError};
use corners::expr::{Expr, Formula, Func, Rational, Rel};
use proptest::prelude::*;

/// Plausible values of each symbolic example's parameters (within its assumptions).
const VALUES: &[(&str, &[(&str, &str)])] = &[
    (
        "acasx_symbolic",
        &[("c", "1/4"), ("b", "2"), ("w", "2"), ("h", "1")],
    ),
    (
        "dubins_symbolic",
        &[
            ("R", "10"),
            ("theta", "pi/3"),
            ("p", "3"),
            ("b", "1"),
            ("w", "1"),
            ("h", "1/2"),
        ],
    ),
    (
        "dubins_symbolic_hexagon",
        &[
            ("R", "10"),
            ("theta", "pi/3"),
            ("p", "3"),
            ("b", "1"),
            ("r", "1/2"),
        ],
    ),
    (
        "obstacle_area",
        &[("w", "2"), ("h", "1"), ("wo", "1/2"), ("ho", "1/4")],
    ),
    ("exp_symbolic", &[("k", "3/2"), ("c", "1/2")]),
    ("sine_squared", &[("a", "2")]),
    ("quartic_symbolic", &[("a", "1/2"), ("b", "1")]),
    ("transcendental", &[("a", "2")]),
    ("trig_symbolic", &[("a", "3/2"), ("c", "1/2")]),
    (
        "uav_symbolic",
        &[("R", "10"), ("theta", "pi/3"), ("r", "2")],
    ),
];

/// splitmix64: a small deterministic generator, so failures reproduce.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^ (z >> 31)
    }

    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        lo + (hi - lo) * ((self.next() >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// Tree walk and program at one point; panics with the point on disagreement.
struct Checker<'a> {
    name: &'a str,
    formula: &'a Formula,
    region: &'a CompiledRegion,
    /// The region's program, validated once (validation is O(program) and was most of the
    /// cost of a point of a large program).
    program: Program<'a>,
    params: &'a [f64],
    scratch: Vec<f64>,
    checked: usize,
}

impl<'a> Checker<'a> {
    fn new(
        name: &'a str,
        formula: &'a Formula,
        region: &'a CompiledRegion,
        params: &'a [f64],
    ) -> Self {
        let program = region.program().expect("compiled programs validate");
        Checker {
            name,
            formula,
            region,
            scratch: vec![0.0; program.n_regs()],
            program,
            params,
            checked: 0,
        }
    }

    fn tree(&self, xo: f64, yo: f64) -> Result<bool, ()> {
        let mut env: Vec<(&str, f64)> = vec![("xo", xo), ("yo", yo)];
        env.extend(
            self.region
                .params
                .iter()
                .map(String::as_str)
                .zip(self.params.iter().copied()),
        );
        self.formula.eval(env.as_slice()).map_err(|_| ())
    }

    /// The agreed verdict at `(xo, yo)`.
    fn check(&mut self, xo: f64, yo: f64) -> Result<bool, ()> {
        let want = self.tree(xo, yo);
        let got = self.program.eval(self.params, xo, yo, &mut self.scratch);
        let got = got.map_err(|e| assert_eq!(e, ProgramError::NoBranch, "{}", self.name));
        assert_eq!(
            got, want,
            "{}: program and Formula::eval disagree at (xo, yo) = ({xo:?}, {yo:?}), params {:?}\nformula: {}",
            self.name, self.params, self.formula
        );
        self.checked += 1;
        want
    }
}

/// The example's spec text, instantiated where it has parameters.
fn example(name: &str) -> corners::lang::Spec {
    let path = format!("{}/examples/{name}.corners", env!("CARGO_MANIFEST_DIR"));
    let src = std::fs::read_to_string(&path).unwrap();
    let spec = corners::lang::parse(&src, &path).unwrap();
    match VALUES.iter().find(|(n, _)| *n == name) {
        None => spec,
        Some((_, values)) => {
            let sets: Vec<(String, Expr)> = values
                .iter()
                .map(|(n, v)| (n.to_string(), corners::lang::parse_expr(v).unwrap()))
                .collect();
            spec.instantiate(&sets).unwrap()
        }
    }
}

fn example_names() -> Vec<String> {
    let dir = format!("{}/examples", env!("CARGO_MANIFEST_DIR"));
    let mut names: Vec<String> = std::fs::read_dir(dir)
        .unwrap()
        .filter_map(|e| {
            let path = e.unwrap().path();
            (path.extension()? == "corners")
                .then(|| path.file_stem()?.to_str().map(String::from))?
        })
        .collect();
    names.sort();
    names
}

/// The neighbouring `f64` of a finite `x` (`next_up`/`next_down`, which need Rust 1.86).
pub fn step(x: f64, up: bool) -> f64 {
    if x == 0.0 {
        let tiny = f64::from_bits(1);
        return if up { tiny } else { -tiny };
    }
    let bits = x.to_bits();
    f64::from_bits(if (x > 0.0) == up { bits + 1 } else { bits - 1 })
}

/// Uniform points, then bisection towards the boundary between unsafe and safe samples.
fn check_region(ck: &mut Checker, rng: &mut Rng) {
    // A wide look, then the bounding box of what is unsafe, enlarged.
    let mut unsafe_pts = Vec::new();
    let mut safe_pts = Vec::new();
    for _ in 0..4000 {
        let (x, y) = (rng.uniform(-40.0, 40.0), rng.uniform(-40.0, 40.0));
        if ck.check(x, y) == Ok(true) {
            unsafe_pts.push((x, y));
        }
    }
    assert!(
        !unsafe_pts.is_empty(),
        "{}: no unsafe point in [-40, 40]^2",
        ck.name
    );
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for &(x, y) in &unsafe_pts {
        (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
    }
    let (dx, dy) = (0.3 * (x1 - x0) + 1.0, 0.3 * (y1 - y0) + 1.0);
    for _ in 0..4000 {
        let (x, y) = (rng.uniform(x0 - dx, x1 + dx), rng.uniform(y0 - dy, y1 + dy));
        match ck.check(x, y) {
            Ok(true) => unsafe_pts.push((x, y)),
            Ok(false) => safe_pts.push((x, y)),
            Err(()) => {}
        }
    }
    assert!(!safe_pts.is_empty(), "{}: no safe point", ck.name);
    // Near-boundary points: bisect 600 unsafe-safe segments to the last bit.
    for _ in 0..600 {
        let mut u = unsafe_pts[(rng.next() % unsafe_pts.len() as u64) as usize];
        let mut s = safe_pts[(rng.next() % safe_pts.len() as u64) as usize];
        for _ in 0..80 {
            let m = (0.5 * (u.0 + s.0), 0.5 * (u.1 + s.1));
            if m == u || m == s {
                break;
            }
            match ck.check(m.0, m.1) {
                Ok(true) => u = m,
                Ok(false) => s = m,
                Err(()) => break,
            }
        }
        for (x, y) in [u, s] {
            for (x, y) in [
                (step(x, true), y),
                (step(x, false), y),
                (x, step(y, true)),
                (x, step(y, false)),
            ] {
                ck.check(x, y).ok();
            }
        }
    }
}

#[test]
fn examples_agree_with_the_tree_walk() {
    let mut rng = Rng(0x5eed_c0de);
    let names = example_names();
    assert!(names.len() >= 10, "examples: {names:?}");
    for name in &names {
        let spec = example(name);
        let region = corners::region::generate(&spec).unwrap_or_else(|e| panic!("{name}: {e}"));
        let compiled = compile(&region.formula, &region.params).unwrap();
        let params = vec![1.0; region.params.len()];
        let mut ck = Checker::new(name, &region.formula, &compiled, &params);
        check_region(&mut ck, &mut rng);
        assert!(ck.checked >= 10_000, "{name}: only {} points", ck.checked);
        // JSON round trip: the same program.
        let back: CompiledRegion = serde_json::from_str(&compiled.to_json()).unwrap();
        assert_eq!(back, compiled, "{name}");
    }
}

/// A parameter left symbolic lives in a register: its value comes from `eval`'s `params`.
#[test]
fn parameters_are_registers() {
    let r = Expr::sym("r");
    let (x, y) = (Expr::sym("xo"), Expr::sym("yo"));
    let f = Formula::or([
        Formula::rel(
            x.clone().powi(2) + y.clone().powi(2),
            Rel::Le,
            r.clone().powi(2),
        ),
        Formula::rel(x.clone().apply(Func::Sin) * r.clone(), Rel::Gt, y.clone()),
    ]);
    let params = ["r".to_string()];
    let compiled = compile(&f, &params).unwrap();
    let mut rng = Rng(7);
    for value in [0.5, 1.0, 3.0] {
        let p = [value];
        let mut ck = Checker::new("disc", &f, &compiled, &p);
        for _ in 0..2000 {
            ck.check(rng.uniform(-4.0, 4.0), rng.uniform(-4.0, 4.0))
                .ok();
        }
    }
}

/// The symbolic quartic (transition points `root_k(...)` of cubics with parameters, `-inf`
/// where they do not exist): [`Op::Root`] agrees with the tree walk at 8 parameter points
/// (one or three real roots), on uniform points and near the boundary.
#[test]
fn symbolic_roots_agree_with_the_tree_walk() {
    let (region, compiled) = crate::root_enclosure::quartic();
    assert!(region.formula.has_root());
    let mut rng = Rng(11);
    let mut checked = 0;
    for _ in 0..8 {
        let p = [rng.uniform(0.05, 4.0), rng.uniform(-3.0, 6.0)];
        let mut ck = Checker::new("quartic_symbolic", &region.formula, &compiled, &p);
        check_region(&mut ck, &mut rng);
        checked += ck.checked;
    }
    assert!(checked > 8 * 5000, "{checked}");
    // A Root reading past the registers is rejected.
    let mut bad = compiled.clone();
    bad.code.insert(
        0,
        Op::Root {
            dst: 2,
            a: 0,
            n: bad.n_regs as u32 + 1,
            index: 1,
        },
    );
    assert!(matches!(
        bad.program(),
        Err(ProgramError::BadRegister { pc: 0, .. })
    ));
}

#[test]
fn corrupted_json_programs_are_rejected() {
    let f = Formula::rel(Expr::sym("xo").sqrt(), Rel::Lt, Expr::sym("yo"));
    let compiled = compile(&f, &[]).unwrap();
    let mut bad = compiled.clone();
    bad.code.insert(0, Op::Neg { dst: 99, a: 0 });
    assert_eq!(
        bad.program(),
        Err(ProgramError::BadRegister { pc: 0, reg: 99 })
    );
    let mut bad = compiled.clone();
    bad.code.insert(0, Op::Jump { to: 0 });
    assert_eq!(
        bad.program(),
        Err(ProgramError::BadJump { pc: 0, target: 0 })
    );
    let mut bad = compiled.clone();
    bad.code.pop();
    assert!(bad.program().is_err());
    let mut bad = compiled;
    bad.n_regs = 1;
    assert_eq!(bad.program(), Err(ProgramError::TooFewRegisters));
    // Not a program at all: a serde error, no panic.
    assert!(
        serde_json::from_str::<CompiledRegion>(r#"{"params": [], "code": [{"frob": {}}]}"#)
            .is_err()
    );
}

// ---------------------------------------------------------------------------------------
// Random formulas.

fn rational() -> impl Strategy<Value = Rational> {
    prop_oneof![
        (-6i64..7).prop_map(|n| Rational::from_integer(n.into())),
        (-20i64..21, 1i64..7).prop_map(|(n, d)| Rational::new(n.into(), d.into())),
    ]
}

fn exponent() -> impl Strategy<Value = Expr> {
    prop_oneof![
        prop::sample::select(vec![
            (2, 1),
            (3, 1),
            (-1, 1),
            (-2, 1),
            (1, 2),
            (-1, 2),
            (3, 2),
            (1, 3),
            (2, 3),
            (-1, 3),
            (5, 4),
            (-3, 5),
            (0, 1),
            (1, 1),
        ])
        .prop_map(|(n, d)| Expr::rat(n, d)),
        // Beyond i32: the tree walk's powf branch for integers.
        Just(Expr::int(1 << 40)),
        Just(Expr::sym("p0")),
    ]
}

fn leaf() -> impl Strategy<Value = Expr> {
    prop_oneof![
        3 => prop::sample::select(vec!["xo", "yo", "p0"]).prop_map(Expr::sym),
        2 => rational().prop_map(Expr::num),
        1 => Just(Expr::Pi),
        // A raw negative zero-valued term would be `Num(0)`; exercise small constants too.
        1 => Just(Expr::rat(1, 1 << 30)),
    ]
}

/// A node built from its parts by `direct` (the variant itself) when `raw`, else by
/// `canonical` (the folding constructor).
fn built<T, U>(raw: bool, direct: fn(T) -> U, canonical: fn(T) -> U) -> impl Fn(T) -> U {
    move |parts| {
        if raw {
            direct(parts)
        } else {
            canonical(parts)
        }
    }
}

/// `len` parts drawn from `inner`, joined as [`built`] joins them.
fn joined<T: std::fmt::Debug + Clone + 'static>(
    inner: &BoxedStrategy<T>,
    len: std::ops::Range<usize>,
    raw: bool,
    direct: fn(Vec<T>) -> T,
    canonical: fn(Vec<T>) -> T,
) -> impl Strategy<Value = T> {
    prop::collection::vec(inner.clone(), len).prop_map(built(raw, direct, canonical))
}

/// Expressions; `raw` builds the variants directly (no canonicalisation), as a hand-written
/// or JSON formula may be.
fn expr(raw: bool) -> impl Strategy<Value = Expr> {
    leaf().prop_recursive(4, 40, 4, move |inner| {
        let func = prop::sample::select(Func::ALL.to_vec());
        let form = formula_of(inner.clone(), raw);
        prop_oneof![
            joined(&inner, 2..4, raw, Expr::Add, Expr::add_all),
            joined(&inner, 2..4, raw, Expr::Mul, Expr::mul_all),
            (inner.clone(), exponent()).prop_map(built(
                raw,
                |(b, e)| Expr::Pow(Box::new(b), Box::new(e)),
                |(b, e)| Expr::pow(b, e)
            )),
            (func, inner.clone()).prop_map(built(
                raw,
                |(f, a)| Expr::Func(f, Box::new(a)),
                |(f, a)| a.apply(f)
            )),
            (
                prop::collection::vec((inner.clone(), form), 1..3),
                inner,
                any::<bool>()
            )
                .prop_map(move |(mut bs, last, total)| {
                    if total {
                        bs.push((last, Formula::True));
                    }
                    if raw {
                        Expr::Piecewise(bs)
                    } else {
                        Expr::piecewise(bs)
                    }
                }),
        ]
    })
}

fn rel() -> impl Strategy<Value = Rel> {
    prop::sample::select(vec![Rel::Lt, Rel::Le, Rel::Eq, Rel::Ne, Rel::Ge, Rel::Gt])
}

/// Relations over `e`, combined with `and`/`or`/`not`.
fn formula_of(e: BoxedStrategy<Expr>, raw: bool) -> BoxedStrategy<Formula> {
    let atom = (e.clone(), rel(), e).prop_map(built(
        raw,
        |(a, r, b)| Formula::Rel(a, r, b),
        |(a, r, b)| Formula::rel(a, r, b),
    ));
    atom.prop_recursive(2, 8, 3, move |inner| {
        prop_oneof![
            joined(&inner, 0..4, raw, Formula::And, Formula::and),
            joined(&inner, 0..4, raw, Formula::Or, Formula::or),
            inner.prop_map(built(raw, |f| Formula::Not(Box::new(f)), Formula::not)),
            Just(Formula::True),
            Just(Formula::False),
        ]
    })
    .boxed()
}

fn formula(raw: bool) -> BoxedStrategy<Formula> {
    formula_of(expr(raw).boxed(), raw)
}

fn coordinate() -> impl Strategy<Value = f64> {
    prop_oneof![
        6 => -8.0f64..8.0,
        2 => (-8i32..9).prop_map(f64::from),
        1 => prop::sample::select(vec![0.0, -0.0, -0.0, 0.5, -1.0, 1e-300, -1e300, f64::INFINITY, f64::NAN]),
    ]
}

fn agree_at(f: &Formula, points: &[(f64, f64, f64)]) -> Result<(), TestCaseError> {
    let params = ["p0".to_string()];
    let compiled = compile(f, &params).unwrap();
    let program = compiled.program().unwrap();
    let mut scratch = vec![0.0; program.n_regs()];
    for &(xo, yo, p0) in points {
        let env = [("xo", xo), ("yo", yo), ("p0", p0)];
        let want = f.eval(&env).map_err(|_| ProgramError::NoBranch);
        let got = program.eval(&[p0], xo, yo, &mut scratch);
        prop_assert_eq!(
            got,
            want,
            "at ({:?}, {:?}), p0 = {:?}\nformula: {}\n{}",
            xo,
            yo,
            p0,
            f,
            compiled.to_json()
        );
    }
    Ok(())
}

/// The tree walk starts sums from `+0.0`: `1/(xo + yo)` at `(-0, -0)` is `+inf`, not `-inf`.
#[test]
fn signed_zero_sums_match() {
    let (x, y) = (Expr::sym("xo"), Expr::sym("yo"));
    let recip = |e: Expr| Expr::Pow(Box::new(e), Box::new(Expr::int(-1)));
    let sums = [
        x.clone() + y.clone(),
        x.clone() - y.clone(),
        -x.clone() - y.clone(),
        Expr::Add(vec![Expr::int(0), x.clone(), y.clone()]),
        Expr::Add(vec![
            Expr::Mul(vec![Expr::int(-1), x.clone()]),
            y.clone(),
            x.clone(),
        ]),
    ];
    let zeros = [0.0, -0.0];
    let points: Vec<_> = zeros
        .iter()
        .flat_map(|&a| zeros.iter().map(move |&b| (a, b, 0.0)))
        .collect();
    for s in sums {
        agree_at(&Formula::Rel(recip(s), Rel::Gt, Expr::int(0)), &points).unwrap();
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 600, ..ProptestConfig::default() })]

    #[test]
    fn random_formulas_agree(
        f in formula(false),
        points in prop::collection::vec((coordinate(), coordinate(), coordinate()), 24),
    ) {
        agree_at(&f, &points)?;
    }

    #[test]
    fn random_raw_formulas_agree(
        f in formula(true),
        points in prop::collection::vec((coordinate(), coordinate(), coordinate()), 24),
    ) {
        agree_at(&f, &points)?;
    }
}

/// The formula's verdict at the exact point `(xo, yo)` (the `f64` values as rationals) and the
/// parameters, decided in rational arithmetic (`compare::decide`); `None` where undecided.
pub(crate) fn exact_verdict(
    f: &Formula,
    params: &[String],
    values: &[f64],
    xo: f64,
    yo: f64,
) -> Option<bool> {
    let q = |x: f64| Expr::num(Rational::from_float(x).expect("finite"));
    let mut pairs = vec![("xo".to_string(), q(xo)), ("yo".to_string(), q(yo))];
    pairs.extend(params.iter().cloned().zip(values.iter().map(|&v| q(v))));
    corners::expr::compare::decide(&f.subs_all(&pairs))
}

/// Conservative evaluation (`Program::eval_conservative`) on every example: within 1e-12 to
/// 1e-6 of the boundary it is never "safe" where the exact (rational) verdict is "unsafe", nor
/// where plain evaluation says "unsafe"; away from the boundary it rarely differs from plain
/// evaluation (the counts are printed, and bounded).
#[test]
fn conservative_evaluation_never_misses_near_the_boundary() {
    use corners::detect::program::Enclosure;
    let mut rng = Rng(0xc05e_7a71);
    let (mut near, mut exact_unsafe, mut undecided, mut near_differ) = (0, 0, 0, 0);
    let (mut away, mut away_differ, mut plain_misses) = (0usize, 0usize, 0usize);
    for name in &example_names() {
        let spec = example(name);
        let region = corners::region::generate(&spec).unwrap_or_else(|e| panic!("{name}: {e}"));
        let compiled = compile(&region.formula, &region.params).unwrap();
        let program = compiled.program().unwrap();
        let params = vec![1.0; region.params.len()];
        let mut scratch = vec![0.0; program.n_regs()];
        let mut regs = vec![Enclosure::UNWRITTEN; program.n_regs()];
        let mut reach = vec![false; program.conservative_reach_len()];
        let mut both = |x: f64, y: f64| {
            let plain = program.eval(&params, x, y, &mut scratch);
            let cons = program.eval_conservative(&params, x, y, &mut regs, &mut reach);
            (plain, cons)
        };
        // Away from the boundary: uniform points.
        let (mut unsafe_pts, mut safe_pts) = (Vec::new(), Vec::new());
        let (mut differ, mut total) = (0, 0);
        for _ in 0..20_000 {
            let (x, y) = (rng.uniform(-40.0, 40.0), rng.uniform(-40.0, 40.0));
            let (plain, cons) = both(x, y);
            total += 1;
            differ += usize::from(plain != cons);
            match plain {
                Ok(true) => unsafe_pts.push((x, y)),
                Ok(false) => safe_pts.push((x, y)),
                Err(_) => {}
            }
            assert!(
                !(plain == Ok(true) && cons == Ok(false)),
                "{name}: conservative safe where plain is unsafe at ({x:?}, {y:?})"
            );
        }
        // Also the Root example's: its transition points are enclosed (`root_enclosure`).
        assert!(
            differ * 200 <= total,
            "{name}: {differ} of {total} uniform points differ from plain evaluation"
        );
        println!("{name}: {differ} of {total} uniform points differ");
        away += total;
        away_differ += differ;
        assert!(!unsafe_pts.is_empty() && !safe_pts.is_empty(), "{name}");
        // Near the boundary: bisect unsafe-safe segments, then step off by 1e-12 .. 1e-6.
        for _ in 0..40 {
            let u0 = unsafe_pts[(rng.next() % unsafe_pts.len() as u64) as usize];
            let s0 = safe_pts[(rng.next() % safe_pts.len() as u64) as usize];
            let (mut u, mut s) = (u0, s0);
            for _ in 0..200 {
                let m = (0.5 * (u.0 + s.0), 0.5 * (u.1 + s.1));
                if m == u || m == s {
                    break;
                }
                match both(m.0, m.1).0 {
                    Ok(true) => u = m,
                    Ok(false) => s = m,
                    Err(_) => break,
                }
            }
            let len = (s0.0 - u0.0).hypot(s0.1 - u0.1);
            let dir = ((s0.0 - u0.0) / len, (s0.1 - u0.1) / len);
            // The last unsafe and safe floats of the bisection and their neighbours (where
            // plain evaluation may err), then points 1e-12 .. 1e-6 off the boundary.
            let mut pts = vec![u, s, (step(u.0, true), u.1), (u.0, step(u.1, false))];
            pts.extend((0..8).map(|k| {
                let d = 10f64.powf(rng.uniform(-12.0, -6.0)) * if k % 2 == 0 { 1.0 } else { -1.0 };
                (u.0 + d * dir.0, u.1 + d * dir.1)
            }));
            for (x, y) in pts {
                let (plain, cons) = both(x, y);
                let exact = exact_verdict(&region.formula, &region.params, &params, x, y);
                near += 1;
                near_differ += usize::from(plain != cons);
                match exact {
                    None => undecided += 1,
                    Some(true) => {
                        exact_unsafe += 1;
                        plain_misses += usize::from(plain == Ok(false));
                    }
                    Some(false) => {}
                }
                assert!(
                    !(exact == Some(true) && cons == Ok(false)),
                    "{name}: conservative safe where the exact verdict is unsafe at ({x:?}, {y:?})"
                );
                assert!(
                    !(plain == Ok(true) && cons == Ok(false)),
                    "{name}: conservative safe where plain is unsafe at ({x:?}, {y:?})"
                );
            }
        }
    }
    println!(
        "near the boundary: {near} points, {exact_unsafe} exactly unsafe ({plain_misses} of them \
         safe in plain evaluation), {undecided} undecided exactly, {near_differ} differ from \
         plain; away: {away_differ} of {away} differ"
    );
    assert!(
        exact_unsafe * 3 >= near,
        "too few exactly unsafe points: {exact_unsafe} of {near}"
    );
    assert!(
        undecided * 10 <= near,
        "the exact reference decides too few points: {undecided}"
    );
}

/// `Program::eval_batch` on every example (20,000 points each, a last partial batch): the
/// scalar verdicts, bit for bit.
#[test]
fn batch_evaluation_is_scalar_evaluation() {
    use corners::detect::program::{Lanes, LANES};
    let mut rng = Rng(0x0ba7_c4e5);
    for name in &example_names() {
        let spec = example(name);
        let region = corners::region::generate(&spec).unwrap();
        let compiled = compile(&region.formula, &region.params).unwrap();
        let program = compiled.program().unwrap();
        let params = vec![1.0; region.params.len()];
        let n = 20_000 + 17;
        let xo: Vec<f64> = (0..n).map(|_| rng.uniform(-40.0, 40.0)).collect();
        let yo: Vec<f64> = (0..n).map(|_| rng.uniform(-40.0, 40.0)).collect();
        let mut out = vec![false; n];
        let mut regs: Vec<Lanes> = vec![[0.0; LANES]; program.n_regs()];
        let mut reach = vec![0u64; program.batch_reach_len()];
        program
            .eval_batch(&params, &xo, &yo, &mut out, &mut regs, &mut reach)
            .unwrap();
        let mut scratch = vec![0.0; program.n_regs()];
        let mut n_unsafe = 0;
        for i in 0..n {
            let want = program.eval(&params, xo[i], yo[i], &mut scratch).unwrap();
            assert_eq!(out[i], want, "{name} at ({:?}, {:?})", xo[i], yo[i]);
            n_unsafe += usize::from(want);
        }
        assert!(n_unsafe > 0, "{name}: no unsafe point");
    }
}
