//! The formulas fed to the real clients: hand-built ones that exercise every construct, random
//! ones (proptest strategies, drawn deterministically), and the generated region of every
//! example, numeric and symbolic (the latter at admissible parameter points).

use corners::expr::{Expr, Formula, Func, Rel};
use proptest::strategy::{Strategy, ValueTree};
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};

use super::points;

/// One formula with values for its parameters and a window to sample.
#[derive(Clone, Debug)]
pub struct Case {
    pub name: String,
    pub formula: Formula,
    /// Parameter names (declaration order) and the values the clients are given.
    pub params: Vec<(String, f64)>,
    /// `[xmin, xmax, ymin, ymax]`.
    pub window: [f64; 4],
    /// The example (`examples/NAME.corners`) the formula is generated from, if any.
    pub example: Option<String>,
}

impl Case {
    pub fn names(&self) -> Vec<String> {
        self.params.iter().map(|(n, _)| n.clone()).collect()
    }
}

fn x() -> Expr {
    Expr::sym("xo")
}
fn y() -> Expr {
    Expr::sym("yo")
}
fn s(n: &str) -> Expr {
    Expr::sym(n)
}
fn n(v: i64) -> Expr {
    Expr::int(v)
}
fn le(a: Expr, b: Expr) -> Formula {
    Formula::rel(a, Rel::Le, b)
}
fn ge(a: Expr, b: Expr) -> Formula {
    Formula::rel(a, Rel::Ge, b)
}

/// The clipped trajectory function `g` of Eq. (5) for `f(t) = c t^2` on `[0, b)`.
fn g(t: Expr, c: Expr, b: Expr) -> Expr {
    Expr::Piecewise(vec![
        (Expr::zero(), le(t.clone(), Expr::zero())),
        (
            c.clone() * t.clone().powi(2),
            Formula::and([
                Formula::rel(t.clone(), Rel::Gt, Expr::zero()),
                Formula::rel(t.clone(), Rel::Lt, b.clone()),
            ]),
        ),
        (c * b.powi(2), Formula::True),
    ])
}

/// The hand-built corpus: every construct of the AST, and the paper's shapes of formula.
pub fn hand_built() -> Vec<Case> {
    let (w, h) = (s("w"), s("h"));
    // Appendix A, Eq. (15), with symbolic w, h (Figure 1: w = 2, h = 1).
    let appendix_a = Formula::or([
        Formula::and([
            ge(x(), -w.clone()),
            le(y(), h.clone()),
            ge(y(), n(-2) * x() - n(2) * w.clone() - h.clone()),
            le(x(), n(5) + w.clone()),
            le(y(), n(-2) * x() + n(2) * w.clone() + h.clone()),
            ge(y(), n(-10) - h.clone()),
        ]),
        Formula::and([
            ge(x(), n(5) - w.clone()),
            ge(y(), n(-10) - h.clone()),
            le(y(), x() + w.clone() + h.clone() - n(15)),
            ge(y(), x() - w.clone() - h.clone() - n(15)),
        ]),
    ]);
    // An ACAS X-like corner-pair product with the clipped g (Eq. 4 with Eq. 5) and a notch.
    let (c, b) = (Expr::rat(1, 4), n(2));
    let corner = |dx: i64, dy: i64| y() - g(x() - n(dx), c.clone(), b.clone()) - n(dy);
    let acas = Formula::or([
        Formula::and([
            ge(x(), n(-2)),
            le(x(), n(4)),
            le(corner(2, -1) * corner(-2, 1), Expr::zero()),
        ]),
        Formula::and([le(x().powi(2), n(4)), le(y().powi(2), n(1))]),
    ]);
    // Radicals: a hexagon-like slope sqrt(3), sqrt of a trajectory, and real cube roots.
    let radicals = Formula::or([
        Formula::and([
            ge(x(), n(-1)),
            le(
                (y() - (x() + n(1)).sqrt()) * (y() - n(3).sqrt() * x()),
                Expr::zero(),
            ),
        ]),
        le(y(), Expr::pow(x() - n(1), Expr::rat(1, 3))),
        ge(y() + n(4), Expr::pow(x(), Expr::rat(2, 3))),
    ]);
    // Trigonometry with a parameter angle, and a rotated strip.
    let theta = s("theta");
    let trig = Formula::and([
        le(
            (x() * theta.clone().apply(Func::Cos) + y() * theta.clone().apply(Func::Sin))
                .apply(Func::Abs),
            s("r"),
        ),
        Formula::or([
            ge(y(), (x() / n(2)).apply(Func::Sin)),
            le(y(), (x() / n(3)).apply(Func::Atan) * n(2) - n(1)),
            Formula::rel(
                (y() / n(4)).apply(Func::Asin),
                Rel::Lt,
                (x() / n(5)).apply(Func::Acos) - n(1),
            ),
        ]),
    ]);
    // exp, log, tan, division, !=, =, not.
    let transcendental = Formula::or([
        Formula::and([
            le(
                (x().apply(Func::Abs) + n(1)).apply(Func::Log),
                (-(y().powi(2))).apply(Func::Exp),
            ),
            Formula::rel(y(), Rel::Ne, Expr::rat(1, 2)),
        ]),
        Formula::and([
            Formula::rel((x() / n(3)).apply(Func::Tan), Rel::Gt, y() - n(2)),
            Formula::Not(Box::new(Formula::rel(x(), Rel::Lt, n(2)))),
            le(Expr::one() / (x().powi(2) + n(1)), y() + Expr::rat(7, 2)),
        ]),
        Formula::rel(x(), Rel::Eq, y()),
        Formula::rel(x() * Expr::Pi, Rel::Eq, n(3) * Expr::Pi),
    ]);
    // A piecewise without a catch-all branch (undefined where no branch applies), nested.
    let partial = Formula::and([
        le(
            Expr::Piecewise(vec![
                (x().sqrt(), ge(x(), Expr::zero())),
                (
                    Expr::Piecewise(vec![
                        (-x(), ge(y(), Expr::zero())),
                        (x() * y(), Formula::True),
                    ]),
                    le(x(), n(-1)),
                ),
            ]),
            y() + n(1),
        ),
        Formula::rel((x() + y()).powi(-1), Rel::Lt, n(2)),
    ]);
    vec![
        Case {
            name: "appendix_a".into(),
            formula: appendix_a,
            params: vec![("w".into(), 2.0), ("h".into(), 1.0)],
            window: [-5.0, 25.0, -14.0, 8.0],
            example: None,
        },
        Case {
            name: "acas_corner_pairs".into(),
            formula: acas,
            params: vec![],
            window: [-6.0, 8.0, -4.0, 6.0],
            example: None,
        },
        Case {
            name: "radicals".into(),
            formula: radicals,
            params: vec![],
            window: [-4.0, 6.0, -5.0, 5.0],
            example: None,
        },
        Case {
            name: "trig".into(),
            formula: trig,
            params: vec![
                ("theta".into(), std::f64::consts::PI / 6.0),
                ("r".into(), 3.0),
            ],
            window: [-6.0, 6.0, -6.0, 6.0],
            example: None,
        },
        Case {
            name: "transcendental".into(),
            formula: transcendental,
            params: vec![],
            window: [-5.0, 5.0, -4.0, 4.0],
            example: None,
        },
        Case {
            name: "partial_piecewise".into(),
            formula: partial,
            params: vec![],
            window: [-4.0, 4.0, -4.0, 4.0],
            example: None,
        },
    ]
}

fn arb_expr() -> impl Strategy<Value = Expr> {
    let leaf = proptest::prop_oneof![
        (-4i64..=4).prop_map(Expr::int),
        (-7i64..=7, 2i64..=5).prop_map(|(a, b)| Expr::rat(a, b)),
        proptest::strategy::Just(x()),
        proptest::strategy::Just(y()),
        proptest::strategy::Just(x()),
        proptest::strategy::Just(y()),
        proptest::strategy::Just(Expr::Pi),
    ];
    leaf.prop_recursive(3, 12, 2, |inner| {
        proptest::prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(a, b)| a + b),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| a - b),
            (inner.clone(), inner.clone()).prop_map(|(a, b)| a * b),
            (inner.clone(), 2i64..=3).prop_map(|(a, k)| a.powi(k)),
            inner
                .clone()
                .prop_map(|a| Expr::one() / (a.powi(2) + Expr::int(1))),
            inner.clone().prop_map(|a| (a + Expr::int(3)).sqrt()),
            inner.clone().prop_map(|a| Expr::pow(a, Expr::rat(1, 3))),
            (
                inner.clone(),
                proptest::sample::select(vec![
                    Func::Sin,
                    Func::Cos,
                    Func::Atan,
                    Func::Abs,
                    Func::Tan
                ])
            )
                .prop_map(|(a, f)| a.apply(f)),
            (
                inner.clone(),
                inner.clone(),
                inner.clone(),
                proptest::bool::ANY
            )
                .prop_map(|(a, b, c, total)| {
                    let cond = Formula::rel(c, Rel::Le, Expr::zero());
                    let last = if total {
                        Formula::True
                    } else {
                        Formula::rel(x(), Rel::Gt, Expr::int(-3))
                    };
                    Expr::Piecewise(vec![(a, cond), (b, last)])
                }),
        ]
    })
}

fn arb_formula() -> impl Strategy<Value = Formula> {
    let rel = proptest::sample::select(vec![Rel::Lt, Rel::Le, Rel::Ge, Rel::Gt, Rel::Le, Rel::Ne]);
    let atom = (arb_expr(), rel, arb_expr()).prop_map(|(a, r, b)| Formula::rel(a, r, b));
    atom.prop_recursive(2, 8, 3, |inner| {
        proptest::prop_oneof![
            proptest::collection::vec(inner.clone(), 2..=3).prop_map(Formula::and),
            proptest::collection::vec(inner.clone(), 2..=3).prop_map(Formula::or),
            inner.prop_map(|f| Formula::Not(Box::new(f))),
        ]
    })
}

/// `count` random formulas over `xo`, `yo` that are defined on at least a third of the window
/// and not constant there (deterministic: a fixed seed).
pub fn random(count: usize) -> Vec<Case> {
    let rng = TestRng::from_seed(RngAlgorithm::ChaCha, &[7; 32]);
    let mut runner = TestRunner::new_with_rng(Config::default(), rng);
    let strategy = arb_formula();
    let window = [-4.0, 4.0, -4.0, 4.0];
    let mut out = Vec::new();
    let mut tries = 0;
    while out.len() < count && tries < 2000 {
        tries += 1;
        let Ok(tree) = strategy.new_tree(&mut runner) else {
            continue;
        };
        let formula = tree.current();
        if formula.atom_count() < 2 {
            continue;
        }
        let case = Case {
            name: format!("random_{}", out.len()),
            formula,
            params: vec![],
            window,
            example: None,
        };
        let sample = points::uniform(&case, 300, 11);
        let verdicts: Vec<bool> = sample
            .iter()
            .filter_map(|&(x, y)| points::defined(&case, x, y))
            .collect();
        let trues = verdicts.iter().filter(|&&v| v).count();
        if verdicts.len() >= 100 && trues >= 15 && verdicts.len() - trues >= 15 {
            out.push(case);
        }
    }
    out
}

/// How many admissible parameter points the clients evaluate each symbolic example at.
pub const PARAMETER_POINTS: usize = 3;

/// The generated region of every example (`examples/*.corners`): a numeric one as it is; a
/// symbolic one, its symbolic formula with values for its parameters (the values `check`
/// evaluates it with), at [`PARAMETER_POINTS`] admissible parameter points. A symbolic example
/// that does not generate is instantiated at those points and generated numerically, with a
/// printed notice; one that still does not generate is left out, with a printed notice.
pub fn examples() -> Vec<Case> {
    let mut out = Vec::new();
    for ex in super::examples::all() {
        let name = &ex.name;
        match (&ex.loaded, ex.spec.params.is_empty()) {
            (Ok(loaded), true) => out.push(Case {
                name: format!("example_{name}"),
                formula: loaded.formula().clone(),
                params: vec![],
                window: window_of(region_of(loaded), &[]),
                example: Some(name.clone()),
            }),
            (Ok(loaded), false) => {
                let region = region_of(loaded);
                assert_eq!(
                    region.params,
                    ex.spec
                        .params
                        .iter()
                        .map(|p| p.name.clone())
                        .collect::<Vec<_>>(),
                    "{name}: the region's parameters are the declared ones, in order"
                );
                let mut accept = |values: &[(String, f64)]| {
                    let env: Vec<(&str, f64)> =
                        values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
                    let case = Case {
                        name: String::new(),
                        formula: region.formula.clone(),
                        params: values.to_vec(),
                        window: window_of(region, &env),
                        example: None,
                    };
                    interesting(&case)
                };
                let points =
                    super::examples::parameter_points(&ex.spec, PARAMETER_POINTS, &mut accept);
                assert_eq!(
                    points.len(),
                    PARAMETER_POINTS,
                    "{name}: too few admissible parameter points where the region is defined and \
                     not constant over its window"
                );
                for (k, values) in points.into_iter().enumerate() {
                    let env: Vec<(&str, f64)> =
                        values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
                    let window = window_of(region, &env);
                    out.push(Case {
                        name: format!("example_{name}_p{k}"),
                        formula: region.formula.clone(),
                        params: values,
                        window,
                        example: Some(name.clone()),
                    });
                }
            }
            (Err(e), true) => eprintln!("clients: example {name} skipped: {e}"),
            (Err(e), false) => {
                eprintln!(
                    "clients: example {name} does not generate symbolically ({}); \
                     instantiated instead",
                    e.lines().next().unwrap_or("")
                );
                // Each try generates a region: a few tries at most.
                let mut tries = 0;
                let mut accept = |values: &[(String, f64)]| {
                    tries += 1;
                    if tries > 10 {
                        return false;
                    }
                    let Some((spec, used)) = super::examples::instantiate(&ex.spec, values) else {
                        return false;
                    };
                    let region = match corners::region::generate(&spec) {
                        Ok(r) => r,
                        Err(e) => {
                            eprintln!("clients: example {name} at {used:?} skipped: {e}");
                            return false;
                        }
                    };
                    let case = Case {
                        name: format!(
                            "example_{name}_set_{}",
                            used.iter()
                                .map(|(n, v)| format!("{n}={v}"))
                                .collect::<Vec<_>>()
                                .join("_")
                        ),
                        formula: region.formula.clone(),
                        params: vec![],
                        window: window_of(&region, &[]),
                        example: Some(name.clone()),
                    };
                    let ok = interesting(&case);
                    if ok {
                        out.push(case);
                    }
                    ok
                };
                let got =
                    super::examples::parameter_points(&ex.spec, PARAMETER_POINTS, &mut accept);
                if got.is_empty() {
                    eprintln!("clients: example {name} skipped: no instance generates");
                }
            }
        }
    }
    out
}

fn region_of(loaded: &corners::load::Loaded) -> &corners::region::Region {
    match loaded {
        corners::load::Loaded::Spec { region, .. } => region,
        corners::load::Loaded::Formula(_) => unreachable!("examples are .corners specs"),
    }
}

/// Whether a case is worth comparing clients on: evaluation is real-valued at nine tenths of
/// 300 random points of its window, and both verdicts occur at least 15 times.
fn interesting(case: &Case) -> bool {
    let verdicts: Vec<bool> = points::uniform(case, 300, 11)
        .iter()
        .filter_map(|&(x, y)| points::defined(case, x, y))
        .collect();
    let trues = verdicts.iter().filter(|&&v| v).count();
    verdicts.len() >= 270 && trues >= 15 && verdicts.len() - trues >= 15
}

/// A window around the region's transition points, notches and polygon, with the parameters
/// at `env`.
fn window_of(region: &corners::region::Region, env: &[(&str, f64)]) -> [f64; 4] {
    let ev = |e: &Expr| super::examples::value(e, env);
    let mut xs = vec![0.0];
    let mut ys = vec![0.0];
    let points = region
        .transition_points
        .iter()
        .map(|t| &t.point)
        .chain(region.notches.iter().map(|n| &n.at));
    for (a, b) in points {
        if let (Some(a), Some(b)) = (ev(a), ev(b)) {
            xs.push(a);
            ys.push(b);
        }
    }
    let mut r: f64 = 1.0;
    for (a, b) in &region.polygon {
        if let (Some(a), Some(b)) = (ev(a), ev(b)) {
            r = r.max(a.abs()).max(b.abs());
        }
    }
    let (x0, x1) = (
        xs.iter().copied().fold(f64::INFINITY, f64::min),
        xs.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let (y0, y1) = (
        ys.iter().copied().fold(f64::INFINITY, f64::min),
        ys.iter().copied().fold(f64::NEG_INFINITY, f64::max),
    );
    let pad = 2.0 * r + 0.25 * ((x1 - x0).max(y1 - y0));
    [x0 - pad, x1 + pad, y0 - pad, y1 + pad]
}

/// Every case: hand-built, random, examples.
pub fn all() -> Vec<Case> {
    let mut out = hand_built();
    out.extend(random(10));
    out.extend(examples());
    out.extend(symbolic_roots());
    out
}

/// The symbolic quartic (transition points `root_k(...)` with parameters), given parameter
/// values with three real roots (`b > 0`) and with one (`b < 0`, so two are `-inf`).
pub fn symbolic_roots() -> Vec<Case> {
    let path = concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/examples/quartic_symbolic.corners"
    );
    let src = std::fs::read_to_string(path).expect("examples/quartic_symbolic.corners");
    let spec = corners::lang::parse(&src, path).unwrap_or_else(|e| panic!("{e}"));
    let region = corners::region::generate(&spec).unwrap_or_else(|e| panic!("{e}"));
    assert!(region.formula.has_root());
    [("three_roots", 0.5, 1.5), ("one_root", 2.0, -1.0)]
        .into_iter()
        .map(|(tag, a, b)| Case {
            name: format!("quartic_symbolic_{tag}"),
            formula: region.formula.clone(),
            params: vec![("a".to_string(), a), ("b".to_string(), b)],
            window: [-3.0, 3.0, -2.0, 6.0],
            example: None,
        })
        .collect()
}
