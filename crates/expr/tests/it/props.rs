//! Property tests on random expressions: simplification preserves values, derivatives match
//! finite differences, serde round-trips, and signs never contradict values.

use corners_expr::{Assumptions, Expr, Formula, Func, Rel};
use proptest::prelude::*;

/// The symbols random expressions use.
const SYMS: [&str; 3] = ["x", "y", "z"];

/// A raw (not canonicalised) expression tree: variants built directly, so that `simplify`
/// has work to do.
fn raw() -> impl Strategy<Value = Expr> {
    let leaf = prop_oneof![
        (-6i64..7).prop_map(Expr::int),
        (-6i64..7, 1i64..7).prop_map(|(p, q)| Expr::rat(p, q)),
        Just(Expr::Pi),
        (0usize..3).prop_map(|i| Expr::sym(SYMS[i])),
        (0usize..3).prop_map(|i| Expr::sym(SYMS[i])),
        (1i64..13).prop_map(|n| Expr::Pow(Box::new(Expr::int(n)), Box::new(Expr::rat(1, 2)))),
        (
            -4i64..5,
            prop_oneof![Just(1i64), Just(2), Just(3), Just(4), Just(6)]
        )
            .prop_map(|(p, q)| { Expr::Mul(vec![Expr::rat(p, q), Expr::Pi]) }),
    ];
    leaf.prop_recursive(5, 40, 3, |inner| {
        let exponent = prop_oneof![
            (-3i64..5).prop_map(Expr::int),
            Just(Expr::rat(1, 2)),
            Just(Expr::rat(-1, 2)),
            Just(Expr::rat(1, 3)),
            Just(Expr::rat(2, 3)),
            Just(Expr::rat(3, 2)),
        ];
        let func = prop_oneof![
            Just(Func::Abs),
            Just(Func::Sin),
            Just(Func::Cos),
            Just(Func::Tan),
            Just(Func::Asin),
            Just(Func::Acos),
            Just(Func::Atan),
            Just(Func::Exp),
            Just(Func::Log),
        ];
        prop_oneof![
            3 => prop::collection::vec(inner.clone(), 2..4).prop_map(Expr::Add),
            3 => prop::collection::vec(inner.clone(), 2..4).prop_map(Expr::Mul),
            1 => (inner.clone(), inner.clone()).prop_map(|(a, b)| {
                Expr::Add(vec![a, Expr::Mul(vec![Expr::int(-1), b])])
            }),
            1 => (inner.clone(), inner.clone()).prop_map(|(a, b)| {
                Expr::Mul(vec![a, Expr::Pow(Box::new(b), Box::new(Expr::int(-1)))])
            }),
            2 => (inner.clone(), exponent).prop_map(|(b, e)| Expr::Pow(Box::new(b), Box::new(e))),
            1 => (1i64..4, inner.clone()).prop_map(|(b, e)| Expr::Pow(Box::new(Expr::int(b)), Box::new(e))),
            2 => (func, inner.clone()).prop_map(|(f, a)| Expr::Func(f, Box::new(a))),
            1 => (inner.clone(), inner.clone(), inner, -2i64..3).prop_map(|(a, b, c, k)| {
                Expr::Piecewise(vec![
                    (a, Formula::Rel(c, Rel::Lt, Expr::int(k))),
                    (b, Formula::True),
                ])
            }),
        ]
    })
}

/// A scale of the computation of `e` at `env`: the value with every sum replaced by the sum
/// of absolute values, so that cancellation errors are measured against it.
fn scale(e: &Expr, env: &[(&str, f64)]) -> f64 {
    match e {
        Expr::Add(ts) => ts.iter().map(|t| scale(t, env)).sum(),
        Expr::Mul(fs) => fs.iter().map(|f| scale(f, env)).product(),
        Expr::Pow(b, x) => {
            let v = e.eval(env).unwrap_or(f64::NAN).abs();
            let sb = scale(b, env);
            let bv = b.eval(env).unwrap_or(f64::NAN).abs();
            // Amplify by the base's conditioning: |e| * |x| * scale(b)/|b|.
            let xv = x.eval(env).unwrap_or(f64::NAN).abs();
            v.max(v * (1.0 + xv) * sb / bv.max(1e-300))
        }
        Expr::Func(f, a) => {
            let v = e.eval(env).unwrap_or(f64::NAN).abs();
            let x = a.eval(env).unwrap_or(f64::NAN);
            // The function's slope at the argument amplifies the argument's error.
            let slope = match f {
                Func::Abs | Func::Sin | Func::Cos | Func::Atan => 1.0,
                Func::Tan => 1.0 + x.tan().powi(2),
                Func::Exp => x.exp(),
                Func::Log => 1.0 / x.abs(),
                Func::Asin | Func::Acos => 1.0 / (1.0 - x * x).abs().sqrt(),
            };
            v + scale(a, env) * slope
        }
        _ => e.eval(env).unwrap_or(f64::NAN).abs(),
    }
}

/// Whether every subexpression of `e` has a finite value at `env` (so `e` is defined there,
/// not merely finite by floating-point accident, as `2^log(0) = 0`).
fn defined_at(e: &Expr, env: &[(&str, f64)]) -> bool {
    if !e.eval(env).is_ok_and(f64::is_finite) {
        return false;
    }
    match e {
        Expr::Add(ts) | Expr::Mul(ts) => ts.iter().all(|t| defined_at(t, env)),
        Expr::Pow(b, x) => defined_at(b, env) && defined_at(x, env),
        Expr::Func(_, a) => defined_at(a, env),
        // The conditions up to the selected branch, and the selected value, must be defined.
        Expr::Piecewise(bs) => {
            for (v, c) in bs {
                if !condition_defined_at(c, env) {
                    return false;
                }
                if c.eval(env).unwrap_or(false) {
                    return defined_at(v, env);
                }
            }
            false
        }
        _ => true,
    }
}

/// Whether some power or exponential of `e` underflows to 0 at `env` (its true value is not 0).
fn underflows(e: &Expr, env: &[(&str, f64)]) -> bool {
    let zero = |x: &Expr| x.eval(env).is_ok_and(|v| v == 0.0);
    match e {
        Expr::Add(ts) | Expr::Mul(ts) => ts.iter().any(|t| underflows(t, env)),
        Expr::Pow(b, x) => (zero(e) && !zero(b)) || underflows(b, env) || underflows(x, env),
        Expr::Func(Func::Exp, a) => zero(e) || underflows(a, env),
        Expr::Func(_, a) => underflows(a, env),
        _ => false,
    }
}

/// Whether both sides of every relation of `c` are defined at `env`.
fn condition_defined_at(c: &Formula, env: &[(&str, f64)]) -> bool {
    match c {
        Formula::True | Formula::False => true,
        Formula::Rel(a, _, b) => defined_at(a, env) && defined_at(b, env),
        Formula::And(ps) | Formula::Or(ps) => ps.iter().all(|p| condition_defined_at(p, env)),
        Formula::Not(p) => condition_defined_at(p, env),
    }
}

fn point(vals: (f64, f64, f64)) -> [(&'static str, f64); 3] {
    [("x", vals.0), ("y", vals.1), ("z", vals.2)]
}

proptest! {
    // A fixed seed keeps CI deterministic; set CORNERS_PROPTEST_RANDOM=1 to explore new cases.
    #![proptest_config(ProptestConfig {
        rng_seed: if std::env::var_os("CORNERS_PROPTEST_RANDOM").is_some() {
            proptest::test_runner::RngSeed::Random
        } else {
            proptest::test_runner::RngSeed::Fixed(0x00c0_44e5)
        },
        ..ProptestConfig::with_cases(1000)
    })]

    #[test]
    fn simplify_preserves_value(e in raw(), pts in prop::collection::vec((-3.0f64..3.0, -3.0f64..3.0, -3.0f64..3.0), 4)) {
        let s = e.simplify();
        for p in pts {
            let env = point(p);
            let (Ok(a), Ok(b)) = (e.eval(&env), s.eval(&env)) else { continue };
            if !defined_at(&e, &env) {
                continue;
            }
            let sc = scale(&e, &env);
            if !sc.is_finite() || sc > 1e9 {
                continue;
            }
            let tol = 1e-9 * (1.0 + sc);
            prop_assert!((a - b).abs() <= tol, "{e} = {a}, simplified {s} = {b}, at {env:?} (tol {tol})");
        }
    }

    #[test]
    fn derivative_matches_finite_differences(e in raw(), pts in prop::collection::vec((-3.0f64..3.0, -3.0f64..3.0, -3.0f64..3.0), 3)) {
        let e = e.simplify();
        let d = e.diff("x");
        for (x, y, z) in pts {
            if !defined_at(&e, &point((x, y, z))) {
                continue;
            }
            let f = |t: f64| e.eval(&point((t, y, z))).unwrap_or(f64::NAN);
            let h = 1e-4;
            let vals: Vec<f64> = [-2.0, -1.0, -0.5, 0.5, 1.0, 2.0].iter().map(|k| f(x + k * h)).collect();
            if vals.iter().any(|v| !v.is_finite() || v.abs() > 1e6) {
                continue;
            }
            let d1 = (vals[4] - vals[1]) / (2.0 * h);
            let d2 = (vals[3] - vals[2]) / h;
            let d4 = (vals[5] - vals[0]) / (4.0 * h);
            // Not smooth at this scale (a kink, a branch boundary, a steep region): skip.
            let spread = (d1 - d2).abs().max((d1 - d4).abs());
            if spread > 1e-4 * (1.0 + d2.abs()) {
                continue;
            }
            let Ok(exact) = d.eval(&point((x, y, z))) else { continue };
            // The chain rule's formula may be undefined where the composite is smooth
            // (`u^(1/3)` with `u` identically 0 nearby): not a wrong value, skip.
            if !exact.is_finite() {
                continue;
            }
            prop_assert!(
                (exact - d2).abs() <= 1e-3 * (1.0 + d2.abs()),
                "d/dx {e} = {d} = {exact}, finite differences {d2}, at x={x} y={y} z={z}"
            );
        }
    }

    #[test]
    fn serde_round_trip_is_identity(e in raw(), k in -3i64..4) {
        for x in [e.clone(), e.simplify()] {
            let json = serde_json::to_string(&x).map_err(|err| TestCaseError::fail(err.to_string()))?;
            let back: Expr = serde_json::from_str(&json).map_err(|err| TestCaseError::fail(err.to_string()))?;
            prop_assert_eq!(&back, &x);
        }
        let f = Formula::and([
            Formula::rel(e.simplify(), Rel::Le, Expr::int(k)),
            Formula::or([Formula::rel(Expr::sym("x"), Rel::Ne, e), Formula::True.not()]),
        ]);
        let json = serde_json::to_string(&f).map_err(|err| TestCaseError::fail(err.to_string()))?;
        let back: Formula = serde_json::from_str(&json).map_err(|err| TestCaseError::fail(err.to_string()))?;
        prop_assert_eq!(back, f);
    }

    #[test]
    fn sign_never_contradicts_values(
        e in raw(),
        a in -3i64..3,
        width in 1i64..4,
        z_zero in any::<bool>(),
        samples in prop::collection::vec((0.001f64..0.999, 0.001f64..3.0, 0.0f64..3.0), 4),
    ) {
        let e = e.simplify();
        // x in (a, a + width), y > x, z >= 0.
        let mut facts = Assumptions::new();
        facts.assume(Formula::rel(Expr::sym("x"), Rel::Gt, Expr::int(a)));
        facts.assume(Formula::rel(Expr::sym("x"), Rel::Lt, Expr::int(a + width)));
        facts.assume(Formula::rel(Expr::sym("x"), Rel::Lt, Expr::sym("y")));
        facts.assume(Formula::rel(Expr::sym("z"), Rel::Ge, Expr::zero()));
        let sign = facts.sign(&e);
        for (u, v, w) in samples {
            let x = a as f64 + width as f64 * u;
            let z = if z_zero { 0.0 } else { w };
            let env = point((x, x + v, z));
            let Ok(val) = e.eval(&env) else { continue };
            if !defined_at(&e, &env) || underflows(&e, &env) {
                continue;
            }
            let sc = scale(&e, &env);
            let tol = if sc.is_finite() { 1e-9 * (1.0 + sc) } else { f64::INFINITY };
            let ok = match sign {
                // An exact zero is never positive or negative.
                corners_expr::Sign::Positive => val > -tol && val != 0.0,
                corners_expr::Sign::Negative => val < tol && val != 0.0,
                corners_expr::Sign::Zero => val.abs() <= tol,
                corners_expr::Sign::NonNegative => val >= -tol,
                corners_expr::Sign::NonPositive => val <= tol,
                corners_expr::Sign::NonZero | corners_expr::Sign::Unknown => true,
            };
            prop_assert!(ok, "sign of {e} is {sign:?} but its value at {env:?} is {val}");
        }
    }
}
