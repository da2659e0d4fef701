//! The interval certificate of `corners verify` (src/verify/certificate.rs) on the examples with
//! transcendental pieces, which no SMT solver expresses: it passes on the generated formulas,
//! refutes their mutants with counterexamples that the brute-force oracle confirms, and a
//! mutant it lets pass disagrees with the oracle only within delta of the boundary.

use crate::verify::{cli, mutant, mutant_tally, verify_formula, Mutation};
use corners::expr::{Expr, Formula};
use corners::lang::Spec;
use corners::region::Region;
use corners::verify::{brute_force, certify, CertificateOptions, Disagreement, VerifyError};

/// Parameter values: name, numerator, denominator.
type Sets = &'static [(&'static str, i64, i64)];

/// The transcendental examples, with parameter values inside their assumptions.
const EXAMPLES: [(&str, Sets); 4] = [
    ("transcendental", &[("a", 1, 1)]),
    ("sine_squared", &[("a", 2, 1)]),
    ("exp_symbolic", &[("k", 1, 1), ("c", 1, 2)]),
    ("trig_symbolic", &[("a", 2, 1), ("c", 9, 10)]),
];

fn load(name: &str, sets: &[(&str, i64, i64)]) -> (Spec, Region) {
    let path = format!("examples/{name}.corners");
    let src = std::fs::read_to_string(&path).expect("example");
    let spec = corners::lang::parse(&src, &path).expect("parses");
    let values: Vec<(String, Expr)> = sets
        .iter()
        .map(|(n, p, q)| (n.to_string(), Expr::int(*p) / Expr::int(*q)))
        .collect();
    let spec = spec.instantiate(&values).expect("sets the parameters");
    let region = corners::region::generate(&spec).expect("generates");
    (spec, region)
}

/// The f64 value of `formula` at a point.
fn holds(formula: &Formula, x: f64, y: f64) -> bool {
    formula
        .eval(&[("xo", x), ("yo", y)])
        .expect("numeric formula")
}

#[test]
fn transcendental_examples_are_certified() {
    for (name, sets) in EXAMPLES {
        let (spec, region) = load(name, sets);
        let cert = certify(&spec, &region, &CertificateOptions::default()).expect("runs");
        assert!(cert.passed(), "{name}: {cert}");
        // Nearly all of the window is decided; what is not lies along the boundary.
        assert!(cert.proved_area > 0.97, "{name}: {cert}");
        assert!(
            cert.near_boundary > 0,
            "{name}: the region has a boundary: {cert}"
        );
        assert!(cert.to_string().starts_with("certified: "), "{cert}");
    }
}

#[test]
fn mutants_are_refuted_or_wrong_only_near_the_boundary() {
    let (mut refuted, mut passed) = (Vec::new(), Vec::new());
    for (k, (name, sets)) in EXAMPLES[..3].iter().enumerate() {
        let (spec, region) = load(name, sets);
        let n = match &region.formula {
            Formula::Or(cs) => cs.len(),
            _ => 1,
        };
        let mutations = [
            Mutation::Drop(0),
            Mutation::Drop(n / 2),
            Mutation::Negate(0),
            Mutation::Negate(1),
            Mutation::Drop(n - 1),
            Mutation::Shift(0),
            Mutation::Shift(3),
            Mutation::Strict(1),
        ];
        // The slow ones (a certificate that passes, then the grid) on the first example only.
        for m in mutations.into_iter().take(if k == 0 { 8 } else { 4 }) {
            let Some(f) = mutant(&region, m) else {
                continue;
            };
            let wrong = Region {
                formula: f.clone(),
                ..region.clone()
            };
            let cert = certify(&spec, &wrong, &CertificateOptions::default()).expect("runs");
            if let Some(((x, y), (_, kind))) = cert.counterexample().zip(cert.refuted) {
                // The oracle agrees: the point is not clearly on the formula's side.
                let depth = brute_force(&spec, &region, x, y, 20_000).depth;
                match kind {
                    Disagreement::MissedDetection => {
                        assert!(!holds(&f, x, y), "{name} {m:?}: {cert}");
                        assert!(depth > -1e-6, "{name} {m:?}: depth {depth}: {cert}");
                    }
                    Disagreement::FalseAlarm => {
                        assert!(holds(&f, x, y), "{name} {m:?}: {cert}");
                        assert!(depth < 1e-6, "{name} {m:?}: depth {depth}: {cert}");
                    }
                }
                assert!(!cert.passed());
                refuted.push(format!("{name} {m:?}"));
                continue;
            }
            assert!(
                cert.passed(),
                "{name} {m:?}: neither refuted nor passed: {cert}"
            );
            // Passed: wrong at most within delta of the boundary, on a grid of the window.
            let [x0, x1, y0, y1] = cert.window;
            for i in 0..=40 {
                for j in 0..=40 {
                    let x = x0 + (x1 - x0) * i as f64 / 40.0;
                    let y = y0 + (y1 - y0) * j as f64 / 40.0;
                    let depth = brute_force(&spec, &region, x, y, 2_000).depth;
                    if depth.abs() > 2.0 * cert.delta {
                        assert_eq!(
                            holds(&f, x, y),
                            depth > 0.0,
                            "{name} {m:?} passed but is wrong at ({x}, {y}), depth {depth}"
                        );
                    }
                }
            }
            passed.push(format!("{name} {m:?}"));
        }
    }
    mutant_tally(
        "certificate mutants",
        &refuted,
        "passed (wrong within delta at most)",
        &passed,
        10,
    );
}

#[test]
fn the_cli_certifies_transcendental_specs_and_exits_1_on_a_wrong_formula() {
    let (code, out, err) = cli(&["examples/transcendental.corners", "--set", "a=1"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.starts_with("certified: "), "{out}");
    assert!(out.contains("0 unexplained"), "{out}");

    // The generated formula without its first clause, through --formula.
    let (_, region) = load("transcendental", &[("a", 1, 1)]);
    let f = mutant(&region, Mutation::Drop(0)).expect("a clause to drop");
    let dir = std::env::temp_dir().join(format!("corners-cert-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let (code, out, err) = verify_formula(&dir, "transcendental", "drop0", f, &["--set", "a=1"]);
    let _ = std::fs::remove_dir_all(&dir);
    assert_eq!(code, 1, "{out}{err}");
    assert!(out.starts_with("counterexample: "), "{out}");
    assert!(err.contains("not verified"), "{err}");

    // A polynomial spec is certified on request too.
    let (code, out, err) = cli(&["examples/figure1.corners", "--certificate"]);
    assert_eq!(code, 0, "{out}{err}");
    assert!(out.starts_with("certified: "), "{out}");
}

#[test]
fn bad_certificate_options_are_errors_not_panics() {
    let spec = "examples/transcendental.corners";
    for args in [
        &["--delta", "0"][..],
        &["--delta", "-1"],
        &["--delta", "NaN"],
        &["--window", "1", "0", "0", "1"],
        &["--window", "0", "inf", "0", "1"],
    ] {
        let mut all = vec![spec, "--set", "a=1"];
        all.extend_from_slice(args);
        let (code, out, err) = cli(&all);
        assert_eq!(code, 1, "{args:?}: {out}{err}");
        assert!(err.starts_with("error: certificate: "), "{args:?}: {err}");
        assert!(!err.contains("panicked"), "{args:?}: {err}");
    }
    // An unset parameter is named.
    let (spec, region) = {
        let src = std::fs::read_to_string(spec).expect("example");
        let spec = corners::lang::parse(&src, spec).expect("parses");
        let region = corners::region::generate(&spec).expect("generates symbolically");
        (spec, region)
    };
    let e = certify(&spec, &region, &CertificateOptions::default()).expect_err("a is unset");
    assert_eq!(e, VerifyError::Unset("a".into()));
}
