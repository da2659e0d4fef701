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
    let spec = load(name);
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
