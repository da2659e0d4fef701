//! `Expr::Root`: evaluation (known roots, multiplicities, the `-inf` convention, near-double
//! roots), the verified interval enclosure, substitution, the derivative, printers and serde.

use corners_expr::interval::Interval;
use corners_expr::{print, Assumptions, Expr, Formula, Rel, Sign};
use proptest::prelude::*;

fn a() -> Expr {
    Expr::sym("a")
}

/// `a t^3 - t` (lowest degree first): roots -1/sqrt(a), 0, 1/sqrt(a) for a > 0; 0 for a <= 0.
fn cubic(k: u32) -> Expr {
    Expr::root(vec![Expr::zero(), Expr::int(-1), Expr::zero(), a()], k)
}

fn at(e: &Expr, v: f64) -> f64 {
    e.eval(&[("a", v)]).unwrap()
}

#[test]
fn evaluation_and_the_missing_root_convention() {
    assert!((at(&cubic(1), 4.0) + 0.5).abs() < 1e-15);
    assert_eq!(at(&cubic(2), 4.0), 0.0);
    assert!((at(&cubic(3), 4.0) - 0.5).abs() < 1e-15);
    // a < 0: only the root at 0; the others do not exist and are -inf.
    assert_eq!(at(&cubic(1), -1.0), 0.0);
    assert_eq!(at(&cubic(2), -1.0), f64::NEG_INFINITY);
    assert_eq!(at(&cubic(3), -1.0), f64::NEG_INFINITY);
    // a = 0: the leading coefficient vanishes, the polynomial is -t.
    assert_eq!(at(&cubic(1), 0.0), 0.0);
    assert_eq!(at(&cubic(2), 0.0), f64::NEG_INFINITY);
    // A NaN coefficient: NaN, so every relation on it is false.
    assert!(at(&cubic(1), f64::NAN).is_nan());
    // (t - 1)^2 (t + 2) = t^3 - 3t + 2: the double root is no sign change.
    let r = |k| {
        Expr::root(
            vec![Expr::int(2), Expr::int(-3), Expr::zero(), Expr::one()],
            k,
        )
    };
    assert_eq!(r(1).eval(&[]).unwrap(), -2.0);
    assert_eq!(r(2).eval(&[]).unwrap(), f64::NEG_INFINITY);
    // The guards the generator writes: `root - lo <= 0` holds where the root is missing.
    let guard = Formula::rel(cubic(3) + Expr::int(2), Rel::Le, Expr::zero());
    assert!(guard.eval(&[("a", -1.0)]).unwrap());
    let keep = Formula::rel(cubic(3) + Expr::int(2), Rel::Ge, Expr::zero());
    assert!(!keep.eval(&[("a", -1.0)]).unwrap());
    assert!(keep.eval(&[("a", 1.0)]).unwrap());
}

#[test]
fn near_double_roots() {
    // t^2 - e: two roots +-sqrt(e) while e > 0, none at e <= 0.
    let r = |k| Expr::root(vec![-Expr::sym("e"), Expr::zero(), Expr::one()], k);
    for e in [1e-6, 1e-12, 1e-20] {
        let (lo, hi) = (
            r(1).eval(&[("e", e)]).unwrap(),
            r(2).eval(&[("e", e)]).unwrap(),
        );
        assert!(
            (lo + e.sqrt()).abs() <= 1e-15 * e.sqrt().max(1e-300) + 1e-300,
            "{e}: {lo}"
        );
        assert!(
            (hi - e.sqrt()).abs() <= 1e-15 * e.sqrt() + 1e-300,
            "{e}: {hi}"
        );
    }
    assert_eq!(r(1).eval(&[("e", 0.0)]).unwrap(), f64::NEG_INFINITY);
    assert_eq!(r(1).eval(&[("e", -1e-9)]).unwrap(), f64::NEG_INFINITY);
}

#[test]
fn constructor_folds_and_keeps() {
    assert_eq!(
        Expr::root(vec![Expr::int(-3), Expr::int(2)], 1),
        Expr::rat(3, 2)
    );
    // Trailing zeros dropped; a symbolic linear coefficient is kept (it may vanish).
    let r = Expr::root(vec![Expr::int(-3), a(), Expr::zero()], 1);
    assert!(matches!(&r, Expr::Root { coeffs, .. } if coeffs.len() == 2));
    assert_eq!(r.subs("a", &Expr::int(3)), Expr::one());
    assert!(!cubic(1).is_constant() && cubic(1).contains_symbol("a"));
    assert!(cubic(1).subs("a", &Expr::int(4)).is_constant());
    assert_eq!(
        cubic(2).free_symbols().into_iter().collect::<Vec<_>>(),
        ["a"]
    );
}

#[test]
fn interval_enclosure_is_verified() {
    let exact = |v: f64| Interval::point(v).unwrap();
    // a in [3.9, 4.1]: root_3 = 1/sqrt(a) in [0.4938, 0.5064].
    let iv = |lo: f64, hi: f64| move |s: &str| (s == "a").then(|| Interval::new(lo, hi).unwrap());
    let e = cubic(3).eval_interval(&iv(3.9, 4.1)).expect("verified");
    assert!(
        e.lo <= 1.0 / 4.1f64.sqrt() && e.hi >= 1.0 / 3.9f64.sqrt(),
        "{e:?}"
    );
    assert!(e.hi - e.lo < 0.05);
    // Point coefficients: a tight enclosure of the true root.
    let e = cubic(1)
        .eval_interval(&|s: &str| (s == "a").then(|| exact(4.0)))
        .unwrap();
    assert!(e.contains(-0.5) && e.width() < 1e-12);
    // Missing for every a in the box: -inf.
    let e = cubic(2).eval_interval(&iv(-2.0, -1.0)).unwrap();
    assert_eq!((e.lo, e.hi), (f64::NEG_INFINITY, f64::NEG_INFINITY));
    // The count changes inside the box (a crosses 0): no enclosure.
    assert_eq!(cubic(1).eval_interval(&iv(-1.0, 1.0)), None);
    // The sign engine: unknown for symbolic coefficients.
    let facts = Assumptions::new().with(Formula::rel(a(), Rel::Gt, Expr::zero()));
    assert_eq!(facts.sign(&cubic(3)), Sign::Unknown);
}

#[test]
fn derivative_is_implicit() {
    // root_3(a t^3 - t) = a^(-1/2): derivative -a^(-3/2)/2.
    let d = cubic(3).diff("a");
    let v = d.eval(&[("a", 4.0)]).unwrap();
    assert!((v + 0.5 * 4f64.powf(-1.5)).abs() < 1e-12, "{v}");
    assert_eq!(cubic(3).diff("x"), Expr::zero());
}

#[test]
fn printers() {
    assert_eq!(cubic(2).to_string(), "root_2(a*t^3 - t)");
    let with_t = Expr::root(
        vec![Expr::sym("t"), Expr::zero(), Expr::zero(), Expr::one()],
        1,
    );
    assert_eq!(with_t.to_string(), "root_1(t + t1^3)");
    assert_eq!(
        print::latex::expr(&cubic(2)),
        "\\mathrm{root}_{2}\\left(-t + a t^{3}\\right)"
    );
    assert_eq!(
        print::mathematica::expr(&cubic(2)),
        "cornersRoot[{0, -1, 0, a}, 2]"
    );
    assert_eq!(
        print::sympy::expr(&cubic(2)),
        "corners_root(2, 0, -1, 0, a)"
    );
    let f = Formula::rel(cubic(3), Rel::Le, Expr::sym("xo"));
    let m = print::mathematica::module(&f, &["a".to_string()], [-1.0, 1.0, -1.0, 1.0]);
    assert!(m.contains("cornersRoot[c_List, k_Integer] :="), "{m}");
    // No root, no helper (the Rust export's helper is tested in corners-codegen).
    let plain = Formula::rel(a(), Rel::Le, Expr::sym("xo"));
    assert!(
        !print::mathematica::module(&plain, &["a".to_string()], [0.0, 1.0, 0.0, 1.0])
            .contains("cornersRoot")
    );
}

#[test]
fn serde_round_trip() {
    let f = Formula::rel(cubic(3) - Expr::sym("xo"), Rel::Le, Expr::zero());
    let json = serde_json::to_string(&f).unwrap();
    assert!(json.contains(r#""root":{"coeffs":"#), "{json}");
    let back: Formula = serde_json::from_str(&json).unwrap();
    assert_eq!(back, f);
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(500))]

    /// Against a brute-force sign scan of the polynomial at the parameter value: every sign
    /// change the scan sees is within a scan step of some root_k, and root_k is -inf exactly
    /// past the number found.
    #[test]
    fn roots_match_a_sign_scan(av in -3.0..3.0f64, bv in -3.0..3.0f64, cv in -3.0..3.0f64) {
        // a t^4 + b t^3 + c t - 1 with parameters a, b, c.
        let coeffs = vec![Expr::int(-1), Expr::sym("c"), Expr::zero(), Expr::sym("b"), a()];
        let env = [("a", av), ("b", bv), ("c", cv)];
        let roots: Vec<f64> = (1..=4).map(|k| Expr::root(coeffs.clone(), k).eval(&env).unwrap()).collect();
        let found: Vec<f64> = roots.iter().copied().filter(|r| r.is_finite()).collect();
        prop_assert!(roots[found.len()..].iter().all(|r| *r == f64::NEG_INFINITY));
        prop_assert!(found.windows(2).all(|w| w[0] < w[1]));
        let p = |t: f64| -1.0 + cv * t + bv * t.powi(3) + av * t.powi(4);
        let (lo, hi, n) = (-40.0, 40.0, 80_000);
        let h = (hi - lo) / n as f64;
        let mut prev = p(lo);
        for i in 1..=n {
            let t = lo + h * i as f64;
            let v = p(t);
            if v != 0.0 && prev != 0.0 && (v > 0.0) != (prev > 0.0) {
                prop_assert!(found.iter().any(|r| *r >= t - h - 1e-9 && *r <= t + 1e-9),
                    "sign change in [{}, {}] missed: {:?}", t - h, t, roots);
            }
            prev = v;
        }
    }
}
