//! Symbolic regions (issue #6): each symbolic example, instantiated at random admissible
//! parameter points, agrees with the numeric generation at those values and with the
//! independent brute-force oracle.

use corners_oracle as oracle;

use corners::expr::Expr;
use corners::lang::Spec;
use corners::region::Region;
use oracle::{Oracle, Rng, Verdict};

/// A sampler of admissible parameter points for one example.
type Sampler = fn(&mut Rng) -> Vec<(&'static str, f64)>;

fn load(name: &str) -> Spec {
    let path = format!("{}/examples/{name}.corners", env!("CARGO_MANIFEST_DIR"));
    let src = std::fs::read_to_string(&path).expect("example exists");
    corners::lang::parse(&src, &path).unwrap_or_else(|e| panic!("{e}"))
}

/// `spec` with every parameter set to the exact decimal of its value; `None` where a piece has
/// no real value there (admissible Dubins parameters need not make every square root real).
fn instantiate(spec: &Spec, values: &[(&str, f64)]) -> Option<Spec> {
    let sets: Vec<(String, Expr)> = values
        .iter()
        .map(|(n, v)| {
            let text = format!("{v:.12}");
            (
                n.to_string(),
                corners::lang::parse_expr(&text).expect("a decimal parses"),
            )
        })
        .collect();
    match spec.instantiate(&sets) {
        Ok(spec) => Some(spec),
        Err(corners::lang::SpecError::Undefined { .. }) => None,
        Err(e) => panic!("{e}"),
    }
}

/// How many points a check draws: `params` parameter points, at each `points` random obstacles
/// and about `near` near the boundary.
#[derive(Clone, Copy)]
struct Budget {
    params: usize,
    points: usize,
    near: usize,
}

/// The budget of most symbolic examples.
const FULL: Budget = Budget {
    params: 50,
    points: 400,
    near: 40,
};

/// The Dubins examples (larger formulas).
const DUBINS: Budget = Budget {
    params: 50,
    points: 200,
    near: 20,
};

/// The exactness bar of [`check_exact`].
const EXACT: Budget = Budget {
    params: 50,
    points: 1000,
    near: 200,
};

/// A point with each named parameter uniform in its range, drawn in order.
fn uniform(r: &mut Rng, ranges: &[(&'static str, f64, f64)]) -> Vec<(&'static str, f64)> {
    ranges
        .iter()
        .map(|&(name, lo, hi)| (name, r.range(lo, hi)))
        .collect()
}

/// The values actually used by [`instantiate`] (rounded to 12 decimals).
fn rounded(values: &[(&'static str, f64)]) -> Vec<(&'static str, f64)> {
    values
        .iter()
        .map(|(n, v)| (*n, format!("{v:.12}").parse().expect("a decimal")))
        .collect()
}

/// `random` obstacles uniform in the oracle's window (`margin`: its [`Oracle::window`]
/// arguments), then about `near` points within 1e-10 .. 1e-4 of the boundary.
fn points_with_boundary(
    oracle: &Oracle,
    rng: &mut Rng,
    margin: (f64, f64),
    random: usize,
    near: usize,
) -> Vec<(f64, f64)> {
    let (x0, x1, y0, y1) = oracle.window(margin.0, margin.1);
    let mut pts: Vec<(f64, f64)> = (0..random)
        .map(|_| (rng.range(x0, x1), rng.range(y0, y1)))
        .collect();
    pts.extend(oracle.near_boundary_points(rng, near));
    pts
}

/// The verdicts at the obstacle `o` of the symbolic region (at the parameter point `values`)
/// and of the region generated from the instantiated spec.
fn verdicts(
    name: &str,
    symbolic: &Region,
    numeric: &Region,
    values: &[(&'static str, f64)],
    o: (f64, f64),
) -> (bool, bool) {
    let mut env: Vec<(&str, f64)> = values.to_vec();
    env.push(("xo", o.0));
    env.push(("yo", o.1));
    let s = symbolic
        .formula
        .eval(env.as_slice())
        .unwrap_or_else(|e| panic!("{name} at {values:?}, {o:?}: symbolic: {e}"));
    let n = numeric
        .formula
        .eval(&[("xo", o.0), ("yo", o.1)])
        .unwrap_or_else(|e| panic!("{name} at {values:?}, {o:?}: numeric: {e}"));
    (s, n)
}

/// Both verdicts (symbolic `s`, numeric `n`) are the oracle's certain `truth`.
fn assert_agrees(
    name: &str,
    values: &[(&'static str, f64)],
    o: (f64, f64),
    truth: Verdict,
    s: bool,
    n: bool,
) {
    let unsafe_truth = truth == Verdict::Unsafe;
    assert_eq!(
        s, unsafe_truth,
        "{name} at {values:?}, obstacle {o:?}: symbolic formula says {s}, oracle \
         {truth:?}; numeric generation says {n}"
    );
    assert_eq!(
        n, unsafe_truth,
        "{name} at {values:?}, obstacle {o:?}: numeric formula says {n}, oracle {truth:?}"
    );
}

/// `params` admissible parameter points; at each, `points` random obstacles and about `near`
/// obstacles within 1e-4 of the boundary.
fn check(name: &str, sampler: Sampler, budget: Budget) {
    check_spec(name, &load(name), sampler, budget);
}

/// [`check`] of a spec that need not be an example file.
fn check_spec(name: &str, spec: &Spec, sampler: Sampler, budget: Budget) {
    let Budget {
        params,
        points,
        near,
    } = budget;
    let spec = spec.clone();
    let symbolic = corners::region::generate(&spec).unwrap_or_else(|e| panic!("{name}: {e}"));
    let mut rng = Rng::new(7);
    let (mut compared, mut certain, mut near_certain, mut uncertain) = (0, 0, 0, 0);
    // `params` parameter points that describe a trajectory (a Dubins sample may not).
    let (mut used, mut attempts) = (0, 0);
    while used < params {
        attempts += 1;
        assert!(
            attempts <= 10 * params,
            "{name}: too few parameter points describe a trajectory"
        );
        let values = rounded(&sampler(&mut rng));
        let Some(numeric_spec) = instantiate(&spec, &values) else {
            assert!(
                name.starts_with("dubins"),
                "{name} at {values:?}: a piece is undefined"
            );
            continue;
        };
        let numeric = match corners::region::generate(&numeric_spec) {
            Ok(region) => region,
            // The assumptions do not make every Dubins piece real (a square root of a
            // negative): such parameter points describe no trajectory.
            Err(corners::region::RegionError::Undefined { .. }) if name.starts_with("dubins") => {
                continue;
            }
            Err(e) => panic!("{name} at {values:?}: {e}"),
        };
        used += 1;
        let oracle = Oracle::with_params(&spec, &values).expect("oracle");
        let obstacles = points_with_boundary(&oracle, &mut rng, (10.0, 2.0), points, near);
        for (k, &o) in obstacles.iter().enumerate() {
            let (s, n) = verdicts(name, &symbolic, &numeric, &values, o);
            compared += 1;
            // The oracle is slow: every fourth random point, every near-boundary point, and
            // every point where the two formulas disagree.
            if k % 4 == 0 || k >= points || s != n {
                let truth = oracle.classify(o);
                if truth == Verdict::Uncertain {
                    uncertain += 1;
                    continue;
                }
                certain += 1;
                if k >= points {
                    near_certain += 1;
                }
                assert_agrees(name, &values, o, truth, s, n);
            }
        }
    }
    eprintln!("{name}: {used} parameter points ({attempts} drawn), {compared} points compared, {certain} certified by the oracle ({near_certain} near the boundary, {uncertain} uncertain)");
    assert!(certain > params * points / 8, "too few certified points");
    assert!(
        near_certain >= params * near / 2,
        "too few certified near-boundary points"
    );
}

#[test]
fn acasx_symbolic_agrees_with_numeric_and_oracle() {
    check(
        "acasx_symbolic",
        |r| {
            uniform(
                r,
                &[
                    ("c", 0.05, 2.0),
                    ("b", 0.2, 5.0),
                    ("w", 0.1, 3.0),
                    ("h", 0.1, 3.0),
                ],
            )
        },
        FULL,
    );
}

#[test]
fn uav_symbolic_agrees_with_numeric_and_oracle() {
    check(
        "uav_symbolic",
        |r| {
            let big_r = r.range(2.0, 20.0);
            vec![
                ("R", big_r),
                ("theta", r.range(0.05, 1.5)),
                ("r", r.range(0.05, big_r / 3.0)),
            ]
        },
        FULL,
    );
}

#[test]
fn obstacle_area_agrees_with_numeric_and_oracle() {
    check(
        "obstacle_area",
        // Each size uniform in [0.1, 3], drawn in this order.
        |r| {
            ["w", "h", "wo", "ho"]
                .map(|n| (n, r.range(0.1, 3.0)))
                .to_vec()
        },
        FULL,
    );
}

/// An admissible Dubins path: `R > 0`, `0 < theta < pi/2`, `0 < p < R cos(theta)`, `0 < b < p`;
/// then the shape's parameters, [`uniform`] in their ranges.
fn dubins_path(r: &mut Rng, shape: &[(&'static str, f64, f64)]) -> Vec<(&'static str, f64)> {
    let big_r = r.range(2.0, 20.0);
    let theta = r.range(0.05, 1.5);
    let p = r.range(0.1, 0.95) * big_r * theta.cos();
    let mut v = vec![
        ("R", big_r),
        ("theta", theta),
        ("p", p),
        ("b", r.range(0.05, 0.95) * p),
    ];
    v.extend(uniform(r, shape));
    v
}

#[test]
fn dubins_symbolic_rectangle_agrees_with_numeric_and_oracle() {
    check(
        "dubins_symbolic",
        |r| dubins_path(r, &[("w", 0.1, 2.0), ("h", 0.1, 2.0)]),
        DUBINS,
    );
}

#[test]
fn dubins_symbolic_hexagon_agrees_with_numeric_and_oracle() {
    check(
        "dubins_symbolic_hexagon",
        |r| dubins_path(r, &[("r", 0.1, 2.0)]),
        DUBINS,
    );
}

/// The exactness bar for the closed-form transcendental transition points (issue #6): at each
/// of `params` admissible points, `random` uniform obstacles and `near` near-boundary ones, every
/// one classified by the oracle; the symbolic formula and the numeric generation must both match
/// every certain verdict (zero missed detections, zero false alarms).
///
/// `CORNERS_ORACLE_HEAVY=1` takes four times the parameter points.
fn check_exact(name: &str, sampler: Sampler, budget: Budget) {
    let Budget {
        params,
        points: random,
        near,
    } = budget;
    let params = if std::env::var("CORNERS_ORACLE_HEAVY").is_ok_and(|v| v == "1") {
        4 * params
    } else {
        params
    };
    let spec = load(name);
    let symbolic = corners::region::generate(&spec).unwrap_or_else(|e| panic!("{name}: {e}"));
    let mut rng = Rng::new(11);
    let (mut compared, mut certain, mut near_total) = (0, 0, 0);
    for _ in 0..params {
        let values = rounded(&sampler(&mut rng));
        let numeric_spec = instantiate(&spec, &values)
            .unwrap_or_else(|| panic!("{name} at {values:?}: a piece is undefined"));
        let numeric = corners::region::generate(&numeric_spec)
            .unwrap_or_else(|e| panic!("{name} at {values:?}: {e}"));
        let oracle = Oracle::with_params(&spec, &values).expect("oracle");
        let points = points_with_boundary(&oracle, &mut rng, (10.0, 2.0), random, near);
        near_total += points.len() - random;
        for o in points {
            let (s, n) = verdicts(name, &symbolic, &numeric, &values, o);
            compared += 1;
            let truth = oracle.classify(o);
            if truth == Verdict::Uncertain {
                continue;
            }
            certain += 1;
            assert_agrees(name, &values, o, truth, s, n);
        }
    }
    eprintln!(
        "{name}: {params} parameter points, {} cases; {compared} obstacles ({near_total} near \
         the boundary), {certain} certified by the oracle, 0 missed, 0 false alarms",
        symbolic.stats.cases
    );
    assert!(
        near_total >= params * near / 2,
        "too few near-boundary points"
    );
    assert!(certain * 10 >= compared * 9, "too few certified points");
}

/// A value near one of `ties` (relative 1e-6) one time in four, else uniform in `[lo, hi]`.
fn near_ties(r: &mut Rng, lo: f64, hi: f64, ties: &[f64]) -> f64 {
    if !ties.is_empty() && r.chance(0.25) {
        let t = ties[r.int(0, ties.len() as i64 - 1) as usize];
        t * (1.0 + r.range(-1e-6, 1e-6))
    } else {
        r.range(lo, hi)
    }
}

#[test]
fn transcendental_agrees_with_numeric_and_oracle() {
    // a = sqrt(3): the transition points acos(sqrt(3)/a) meet the domain end (a tangency).
    check_exact(
        "transcendental",
        |r| vec![("a", near_ties(r, 0.05, 5.0, &[3f64.sqrt()]))],
        EXACT,
    );
}

#[test]
fn trig_symbolic_agrees_with_numeric_and_oracle() {
    // The existence guards' boundaries (tangencies) of the three pieces.
    check_exact(
        "trig_symbolic",
        |r| {
            vec![
                ("a", near_ties(r, 0.01, 2.99, &[0.25, 2.0 / 3.0, 1.0, 1.5])),
                ("c", r.range(0.01, 0.99)),
            ]
        },
        EXACT,
    );
}

#[test]
fn sine_squared_agrees_with_numeric_and_oracle() {
    // a = sqrt(3): the largest slope a of a*sin(x)^2 is the hexagon's sqrt(3) (a tangency).
    check_exact(
        "sine_squared",
        |r| vec![("a", near_ties(r, 0.01, 2.99, &[3f64.sqrt()]))],
        EXACT,
    );
}

#[test]
fn exp_symbolic_agrees_with_numeric_and_oracle() {
    check_exact(
        "exp_symbolic",
        |r| {
            vec![
                ("k", near_ties(r, 0.01, 2.99, &[3f64.sqrt()])),
                ("c", r.range(0.01, 1.99)),
            ]
        },
        EXACT,
    );
}

#[test]
fn parameters_outside_the_assumptions_are_rejected_by_name() {
    let spec = load("acasx_symbolic");
    let err = spec
        .instantiate(&[("c".to_string(), Expr::int(-1))])
        .expect_err("c = -1 violates c > 0");
    let text = err.to_string();
    assert!(text.contains("c > 0"), "{text}");
}

/// The quartic's transition points are real algebraic roots (`root_k` of a cubic with symbolic
/// coefficients, `-inf` where there are fewer sign changes): at 50 random parameter points
/// (`b` of both signs, so one or three roots), the symbolic formula agrees with the numeric
/// generation and with the oracle on 1,000 random obstacles and 500 near-boundary ones each.
/// Zero missed detections and zero false alarms where the oracle is certain.
#[test]
fn quartic_symbolic_agrees_with_numeric_and_oracle_near_boundaries() {
    let name = "quartic_symbolic";
    let spec = load(name);
    let symbolic = corners::region::generate(&spec).unwrap_or_else(|e| panic!("{name}: {e}"));
    assert!(
        symbolic.formula.has_root(),
        "the example exercises Expr::Root"
    );
    let mut rng = Rng::new(41);
    let (mut compared, mut near, mut certain, mut disagree) = (0usize, 0usize, 0usize, 0usize);
    let mut failures = Vec::new();
    for _ in 0..50 {
        let values = rounded(&[("a", rng.log_range(0.05, 4.0)), ("b", rng.range(-3.0, 6.0))]);
        let numeric_spec = instantiate(&spec, &values).expect("every piece is defined");
        let numeric = corners::region::generate(&numeric_spec)
            .unwrap_or_else(|e| panic!("{name} at {values:?}: {e}"));
        // The parameters substituted into the symbolic formula (exact coefficients in the roots).
        let sets: Vec<(String, Expr)> = values
            .iter()
            .map(|(n, v)| {
                let q = corners::expr::Rational::from_float(*v).expect("finite");
                (n.to_string(), Expr::num(q))
            })
            .collect();
        let substituted = symbolic.formula.subs_all(&sets);
        let oracle = Oracle::with_params(&spec, &values).expect("oracle");
        let pts = points_with_boundary(&oracle, &mut rng, (6.0, 1.0), 1000, 500);
        near += pts.len() - 1000;
        for o in pts {
            let (s, n) = verdicts(name, &symbolic, &numeric, &values, o);
            let s2 = substituted
                .eval(&[("xo", o.0), ("yo", o.1)])
                .expect("substituted evaluates");
            compared += 1;
            disagree += usize::from(s != n || s != s2);
            let truth = oracle.classify(o);
            if truth == Verdict::Uncertain {
                continue;
            }
            certain += 1;
            let u = truth == Verdict::Unsafe;
            if s != u || n != u || s2 != u {
                failures.push(format!(
                    "{values:?}, obstacle {o:?}: oracle {truth:?}, symbolic {s}, substituted {s2}, numeric {n}"
                ));
            }
        }
    }
    eprintln!(
        "{name}: 50 parameter points, {compared} obstacles ({near} near the boundary), {certain} \
         certified by the oracle, {} wrong, {disagree} symbolic/numeric disagreements",
        failures.len()
    );
    assert!(
        failures.is_empty(),
        "{}",
        failures[..failures.len().min(10)].join("\n")
    );
    assert!(near >= 50 * 400, "too few near-boundary points: {near}");
    assert!(certain > compared * 9 / 10, "too few certified points");
}

/// A symbolic quartic on a domain unbounded below: a candidate `root_k` is kept only where it
/// exists, decided against Cauchy's bound `-(1 + sum |c_i / c_n|)` (there is no lower end to
/// compare it with); `b` of both signs gives one or three sign changes of `4 a x^3 - 2 b x`.
#[test]
fn quartic_unbounded_below_agrees_with_numeric_and_oracle() {
    let src = "param a > 0\nparam b\nvehicle rectangle(1, 1/2)\ntrajectory\n    y = a*x^4 - b*x^2 for x <= 1\n";
    let spec = corners::lang::parse(src, "unbounded.corners").unwrap_or_else(|e| panic!("{e}"));
    let region = corners::region::generate(&spec).unwrap_or_else(|e| panic!("{e}"));
    assert!(region.formula.has_root());
    check_spec(
        "quartic_unbounded_below",
        &spec,
        |r| vec![("a", r.log_range(0.1, 4.0)), ("b", r.range(-3.0, 6.0))],
        FULL,
    );
}
