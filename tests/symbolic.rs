//! Symbolic regions (issue #6): each symbolic example, instantiated at random admissible
//! parameter points, agrees with the numeric generation at those values and with the
//! independent brute-force oracle.

mod oracle;

use corners::expr::Expr;
use corners::lang::Spec;
use oracle::{Oracle, Rng, Verdict};

/// A sampler of admissible parameter points for one example.
type Sampler = fn(&mut Rng) -> Vec<(&'static str, f64)>;

fn load(name: &str) -> Spec {
    let path = format!("{}/examples/{name}.corners", env!("CARGO_MANIFEST_DIR"));
    let src = std::fs::read_to_string(&path).expect("example exists");
    corners::lang::parse(&src, &path).unwrap_or_else(|e| panic!("{e}"))
}

/// `spec` with every parameter set to the exact decimal of its value.
fn instantiate(spec: &Spec, values: &[(&str, f64)]) -> Spec {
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
    spec.instantiate(&sets).unwrap_or_else(|e| panic!("{e}"))
}

/// The values actually used by [`instantiate`] (rounded to 12 decimals).
fn rounded(values: &[(&'static str, f64)]) -> Vec<(&'static str, f64)> {
    values
        .iter()
        .map(|(n, v)| (*n, format!("{v:.12}").parse().expect("a decimal")))
        .collect()
}

fn check(name: &str, sampler: Sampler, params: usize, points: usize) {
    check_spec(name, &load(name), sampler, params, points);
}

fn check_spec(name: &str, spec: &Spec, sampler: Sampler, params: usize, points: usize) {
    let spec = spec.clone();
    let symbolic = corners::region::generate(&spec).unwrap_or_else(|e| panic!("{name}: {e}"));
    let mut rng = Rng::new(7);
    let (mut compared, mut certain) = (0, 0);
    for _ in 0..params {
        let values = rounded(&sampler(&mut rng));
        let numeric_spec = instantiate(&spec, &values);
        let numeric = match corners::region::generate(&numeric_spec) {
            Ok(region) => region,
            // The assumptions do not make every Dubins piece real (a square root of a
            // negative): such parameter points describe no trajectory.
            Err(corners::region::RegionError::Undefined { .. }) if name.starts_with("dubins") => {
                continue;
            }
            Err(e) => panic!("{name} at {values:?}: {e}"),
        };
        let oracle = Oracle::with_params(&spec, &values).expect("oracle");
        let (x0, x1, y0, y1) = oracle.window(10.0, 2.0);
        for k in 0..points {
            let o = (rng.range(x0, x1), rng.range(y0, y1));
            let mut env: Vec<(&str, f64)> = values.clone();
            env.push(("xo", o.0));
            env.push(("yo", o.1));
            let s = symbolic
                .formula
                .eval(env.as_slice())
                .expect("symbolic evaluates");
            let n = numeric
                .formula
                .eval(&[("xo", o.0), ("yo", o.1)])
                .expect("numeric evaluates");
            compared += 1;
            // The oracle is slow: every fourth point, and every point where the two disagree.
            if k % 4 == 0 || s != n {
                let truth = oracle.classify(o);
                if truth == Verdict::Uncertain {
                    continue;
                }
                certain += 1;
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
        }
    }
    eprintln!("{name}: {compared} points compared, {certain} certified by the oracle");
    assert!(certain > params * points / 8, "too few certified points");
}

#[test]
fn acasx_symbolic_agrees_with_numeric_and_oracle() {
    check(
        "acasx_symbolic",
        |r| {
            vec![
                ("c", r.range(0.05, 2.0)),
                ("b", r.range(0.2, 5.0)),
                ("w", r.range(0.1, 3.0)),
                ("h", r.range(0.1, 3.0)),
            ]
        },
        50,
        400,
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
        50,
        400,
    );
}

#[test]
fn obstacle_area_agrees_with_numeric_and_oracle() {
    check(
        "obstacle_area",
        |r| {
            vec![
                ("w", r.range(0.1, 3.0)),
                ("h", r.range(0.1, 3.0)),
                ("wo", r.range(0.1, 3.0)),
                ("ho", r.range(0.1, 3.0)),
            ]
        },
        50,
        400,
    );
}

#[test]
fn dubins_symbolic_rectangle_agrees_with_numeric_and_oracle() {
    check(
        "dubins_symbolic",
        |r| {
            let big_r = r.range(2.0, 20.0);
            let theta = r.range(1.05, 1.5);
            let p = r.range(0.1, 0.95) * big_r * theta.cos();
            vec![
                ("R", big_r),
                ("theta", theta),
                ("p", p),
                ("b", r.range(0.05, 0.95) * p),
                ("w", r.range(0.1, 2.0)),
                ("h", r.range(0.1, 2.0)),
            ]
        },
        50,
        200,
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

/// Random obstacles in the window, then points within 1e-10 .. 1e-4 of the boundary (bisection
/// between an unsafe point, a trajectory sample plus an interior point of the polygon, and a
/// safe one along a random ray).
fn points_with_boundary(
    oracle: &Oracle,
    rng: &mut Rng,
    random: usize,
    near: usize,
) -> Vec<(f64, f64)> {
    let (x0, x1, y0, y1) = oracle.window(6.0, 1.0);
    let mut pts: Vec<(f64, f64)> = (0..random)
        .map(|_| (rng.range(x0, x1), rng.range(y0, y1)))
        .collect();
    let samples = oracle.trajectory_samples(64, 6.0);
    let diag = (x1 - x0).hypot(y1 - y0);
    let target = pts.len() + near;
    let mut guard = 0;
    while pts.len() < target && guard < 50 * near {
        guard += 1;
        let c = samples[rng.int(0, samples.len() as i64 - 1) as usize];
        let (mut ix, mut iy, mut tw) = (0.0, 0.0, 0.0);
        for v in &oracle.polygon {
            let w = rng.unit() + 0.05;
            ix += w * v.0;
            iy += w * v.1;
            tw += w;
        }
        let u = (c.0 + ix / tw, c.1 + iy / tw);
        if oracle.classify(u) != Verdict::Unsafe {
            continue;
        }
        let th = rng.range(0.0, std::f64::consts::TAU);
        let dir = (th.cos(), th.sin());
        let mut r = 0.25 * oracle.radius.max(0.1);
        let mut safe = None;
        while r < 2.0 * diag + 4.0 * oracle.radius {
            let p = (u.0 + r * dir.0, u.1 + r * dir.1);
            if oracle.classify(p) == Verdict::Safe {
                safe = Some(p);
                break;
            }
            r *= 2.0;
        }
        let Some(s) = safe else { continue };
        let b = oracle.boundary_point(u, s, 1e-13);
        for _ in 0..10 {
            let d = rng.log_range(1e-10, 1e-4) * if rng.chance(0.5) { 1.0 } else { -1.0 };
            pts.push((b.0 + d * dir.0, b.1 + d * dir.1));
        }
    }
    pts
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
        let numeric = corners::region::generate(&instantiate(&spec, &values))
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
        let pts = points_with_boundary(&oracle, &mut rng, 1000, 500);
        near += pts.len() - 1000;
        for o in pts {
            let mut env: Vec<(&str, f64)> = values.clone();
            env.push(("xo", o.0));
            env.push(("yo", o.1));
            let s = symbolic
                .formula
                .eval(env.as_slice())
                .expect("symbolic evaluates");
            let s2 = substituted
                .eval(&[("xo", o.0), ("yo", o.1)])
                .expect("substituted evaluates");
            let n = numeric
                .formula
                .eval(&[("xo", o.0), ("yo", o.1)])
                .expect("numeric evaluates");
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
        50,
        400,
    );
}
