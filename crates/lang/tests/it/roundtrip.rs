//! Print -> parse round trips: random expressions built with `corners_expr`'s constructors,
//! printed with `Display` and read back with `parse_expr`, must come back equal (or, where
//! canonicalisation differs, equal in value at random points).

use corners_expr::{Expr, Func};
use corners_lang::{parse_expr, parse_formula};
use proptest::prelude::*;

/// Random expressions over the symbols `a`, `b`, `x`.
fn arb_expr() -> impl Strategy<Value = Expr> {
    let leaf = prop_oneof![
        (-20i64..20).prop_map(Expr::int),
        ((-20i64..20), (1i64..9)).prop_map(|(n, d)| Expr::rat(n, d)),
        Just(Expr::Pi),
        prop_oneof![Just("a"), Just("b"), Just("x")].prop_map(Expr::sym),
    ];
    leaf.prop_recursive(4, 24, 3, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(p, q)| p + q),
            (inner.clone(), inner.clone()).prop_map(|(p, q)| p - q),
            (inner.clone(), inner.clone()).prop_map(|(p, q)| p * q),
            (inner.clone(), inner.clone()).prop_map(|(p, q)| if q.is_zero() { p } else { p / q }),
            inner.clone().prop_map(|p| -p),
            (inner.clone(), -3i64..4).prop_map(|(p, n)| if p.is_zero() && n < 0 {
                p
            } else {
                p.powi(n)
            }),
            inner.clone().prop_map(Expr::sqrt),
            (inner.clone(), 0usize..9).prop_map(|(p, k)| p.apply(Func::ALL[k])),
        ]
    })
}

/// Whether `p` and `q` agree (relatively, or both undefined) at a few points.
fn same_values(p: &Expr, q: &Expr) -> bool {
    for (a, b, x) in [(0.7, -1.3, 2.1), (-0.4, 2.5, 0.3), (1.9, 0.2, -1.1)] {
        let env = [("a", a), ("b", b), ("x", x)];
        let (u, v) = (p.eval(&env), q.eval(&env));
        match (u, v) {
            (Ok(u), Ok(v)) if u.is_finite() && v.is_finite() => {
                if (u - v).abs() > 1e-9 * (1.0 + u.abs().max(v.abs())) {
                    return false;
                }
            }
            (Ok(u), Ok(v)) => {
                if u.is_finite() != v.is_finite() {
                    return false;
                }
            }
            (u, v) => {
                if u.is_ok() != v.is_ok() {
                    return false;
                }
            }
        }
    }
    true
}

/// Whether `p` and `q` have the same connectives and relations, with operands equal or of the
/// same values (the canonical form of an operand may change through printing).
fn same_formula(p: &corners_expr::Formula, q: &corners_expr::Formula) -> bool {
    use corners_expr::Formula as F;
    match (p, q) {
        (F::True, F::True) | (F::False, F::False) => true,
        (F::Rel(a, r, b), F::Rel(c, s, d)) => {
            r == s && (a == c || same_values(a, c)) && (b == d || same_values(b, d))
        }
        (F::And(ps), F::And(qs)) | (F::Or(ps), F::Or(qs)) => {
            ps.len() == qs.len() && ps.iter().zip(qs).all(|(p, q)| same_formula(p, q))
        }
        (F::Not(p), F::Not(q)) => same_formula(p, q),
        _ => false,
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 1200, ..ProptestConfig::default() })]

    #[test]
    fn printed_expressions_parse_back(e in arb_expr()) {
        let text = e.to_string();
        let back = parse_expr(&text).map_err(|err| TestCaseError::fail(format!("{text}\n{err}")))?;
        prop_assert!(back == e || same_values(&back, &e), "{text}: {back:?} vs {e:?}");
    }

    #[test]
    fn printed_relations_parse_back(p in arb_expr(), q in arb_expr(), k in 0usize..6) {
        let rels = [corners_expr::Rel::Lt, corners_expr::Rel::Le, corners_expr::Rel::Eq, corners_expr::Rel::Ne, corners_expr::Rel::Ge, corners_expr::Rel::Gt];
        let f = corners_expr::Formula::and([corners_expr::Formula::rel(p.clone(), rels[k], q), corners_expr::Formula::rel(p, corners_expr::Rel::Gt, Expr::zero()).not()]);
        let text = f.to_string();
        let back = parse_formula(&text).map_err(|err| TestCaseError::fail(format!("{text}\n{err}")))?;
        prop_assert!(same_formula(&back, &f), "{text}: {back:?} vs {f:?}");
    }
}

#[test]
fn precedence_and_exact_numbers() {
    let e = |s: &str| parse_expr(s).unwrap_or_else(|err| panic!("{s}: {err}"));
    assert_eq!(e("-x^2"), -(Expr::sym("x").powi(2)));
    assert_eq!(e("2^-1"), Expr::rat(1, 2));
    assert_eq!(e("2^3^2"), Expr::int(512));
    assert_eq!(e("0.75"), Expr::rat(3, 4));
    assert_eq!(e("1e-3"), Expr::rat(1, 1000));
    assert_eq!(e("2.5E+2"), Expr::int(250));
    assert_eq!(e("1 - 2 - 3"), Expr::int(-4));
    assert_eq!(e("12 / 2 / 3"), Expr::int(2));
    assert_eq!(
        e("sqrt(4*x^2)"),
        (Expr::int(4) * Expr::sym("x").powi(2)).sqrt()
    );
    assert!(parse_expr("1/0").is_err());
    assert!(parse_expr("x +").is_err());
    assert!(parse_expr("sinh(x)")
        .unwrap_err()
        .to_string()
        .contains("unknown function `sinh`; expected one of sqrt abs sin"));
    let f = parse_formula("0 <= x < 1 or not x > 2 and true").expect("formula");
    let g = parse_formula("(0 <= x and x < 1) or (x <= 2)").expect("formula");
    assert_eq!(f, g);
}
