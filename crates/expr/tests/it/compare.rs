//! The one decider of constant comparisons: sound at every scale, exact at ties.

use corners_expr::compare::{compare, decide, enclose, sign};
use corners_expr::{Expr, Formula, Interval, Rel};
use num_bigint::BigInt;
use num_rational::BigRational;
use std::cmp::Ordering;

/// `10^k` exactly.
fn ten(k: i64) -> Expr {
    Expr::int(10).powi(k)
}

#[test]
fn rational_cross_products_are_exact_at_any_scale() {
    // The cross product of a square's corners, side 10^k: (10^k)^2 > 0 exactly, where f64
    // overflows (k = 155) or underflows (k = -200) and a relative or absolute tolerance fails.
    for k in [-200, -12, -6, 0, 6, 155, 300] {
        let s = ten(k);
        let cross = s.clone() * s.clone() - Expr::zero() * s;
        assert_eq!(sign(&cross), Some(Ordering::Greater), "k = {k}");
    }
}

#[test]
fn radicals_far_outside_f64_range_are_decided() {
    // regular(6, 1e300): cross products are (1e300)^2 * sqrt(3) / 2 and the like.
    let r = ten(300);
    let e = r.clone() * r.clone() * Expr::int(3).sqrt() - r.clone() * r * Expr::rat(17, 10);
    assert_eq!(sign(&e), Some(Ordering::Greater));
    let tiny = ten(-300);
    let e = tiny.clone() * tiny.clone() * Expr::int(2).sqrt()
        - tiny.clone() * tiny * Expr::rat(141, 100);
    assert_eq!(sign(&e), Some(Ordering::Greater));
}

#[test]
fn a_difference_below_every_f64_tolerance_is_decided() {
    // sqrt(2) - 1.41421356237309504880168872420969807 (38 digits): positive by 8.5e-38,
    // far below the old margins of 1e-9 and 1e-12 relative, and below f64's resolution.
    let approx: BigRational =
        "141421356237309504880168872420969807/100000000000000000000000000000000000"
            .parse()
            .unwrap();
    let e = Expr::int(2).sqrt() - Expr::num(approx.clone());
    assert_eq!(sign(&e), Some(Ordering::Greater));
    let above = approx + BigRational::new(BigInt::from(1), BigInt::from(10).pow(35));
    assert_eq!(
        sign(&(Expr::int(2).sqrt() - Expr::num(above))),
        Some(Ordering::Less)
    );
}

#[test]
fn exact_ties_are_equal_and_true_ties_are_undecided() {
    let s2 = Expr::int(2).sqrt();
    assert_eq!(
        compare(&(s2.clone() * ten(200) * s2), &(Expr::int(2) * ten(200))),
        Some(Ordering::Equal)
    );
    // (1 + sqrt(5))^2 - (6 + 2 sqrt(5)) = 0: equal after multiplying out.
    let s5 = Expr::int(5).sqrt();
    let sq = (Expr::one() + s5.clone()) * (Expr::one() + s5.clone());
    assert_eq!(
        compare(&sq, &(Expr::int(6) + Expr::int(2) * s5)),
        Some(Ordering::Equal)
    );
    // cos(pi/7) - cos(2 pi/7) + cos(3 pi/7) = 1/2 is true, and no algebra here proves it:
    // the decider says "undecided", never a wrong sign.
    let c = |k: i64| (Expr::Pi * Expr::rat(k, 7)).apply(corners_expr::Func::Cos);
    let e = c(1) - c(2) + c(3) - Expr::rat(1, 2);
    assert_eq!(sign(&e), None);
}

#[test]
fn formulas_and_symbols() {
    let f = Formula::rel(Expr::Pi, Rel::Gt, Expr::rat(314159, 100000));
    assert_eq!(decide(&f), Some(true));
    assert_eq!(sign(&Expr::sym("a")), None);
    assert_eq!(sign(&Expr::int(-1).sqrt()), None);
}

#[test]
fn enclosures_contain_the_exact_value() {
    // sqrt(2) * 10^-250 enclosed with rational bounds whose squares bracket 2 * 10^-500.
    let e = Expr::int(2).sqrt() * ten(-250);
    let iv = enclose(&e, 200).unwrap();
    let exact: BigRational = BigRational::new(BigInt::from(2), BigInt::from(10).pow(500));
    assert!(&iv.lo * &iv.lo <= exact && exact <= &iv.hi * &iv.hi);
    assert!(iv.lo > BigRational::from_integer(0.into()));
}

#[test]
fn interval_products_that_underflow_are_not_zero() {
    // 1e-200 * 1e-200 rounds to 0 in f64; the enclosure must still exclude a false "= 0".
    let a = Interval::point(1e-200).unwrap();
    let p = a.mul(&a).unwrap();
    assert!(p.lo <= 0.0 && p.hi > 0.0, "{p:?}");
    let sq = a.powi(2).unwrap();
    assert!(sq.hi > 0.0, "{sq:?}");
    // Overflow: a lower bound of a finite power is finite.
    let big = Interval::point(1e200).unwrap().powi(2).unwrap();
    assert!(big.lo.is_finite() && big.lo > 1e300 && big.hi == f64::INFINITY);
}
