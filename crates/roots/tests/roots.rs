//! `roots::sign_change_root`: known roots and multiplicities, the "fewer roots" convention,
//! near-double roots, and a property test against a brute-force sign scan.

use corners_roots::{sign_change_root, sign_change_roots, MAX_DEGREE};
use proptest::prelude::*;

/// Coefficients (lowest degree first) of `lead * prod (t - r)^m`.
fn from_roots(lead: f64, roots: &[(f64, u32)]) -> Vec<f64> {
    let mut c = vec![lead];
    for &(r, m) in roots {
        for _ in 0..m {
            let mut next = vec![0.0; c.len() + 1];
            for (i, &k) in c.iter().enumerate() {
                next[i + 1] += k;
                next[i] -= r * k;
            }
            c = next;
        }
    }
    c
}

fn all(c: &[f64]) -> Vec<f64> {
    let mut out = [0.0; MAX_DEGREE];
    let n = sign_change_roots(c, &mut out).expect("finite coefficients");
    out[..n].to_vec()
}

#[test]
fn known_roots_and_multiplicities() {
    // Simple roots of a quartic.
    let c = from_roots(2.0, &[(-3.0, 1), (-0.5, 1), (1.0, 1), (4.0, 1)]);
    assert_eq!(all(&c), vec![-3.0, -0.5, 1.0, 4.0]);
    // A triple root counts once, a double root not at all (exact in f64 near a double root:
    // t^2 (t - 3)).
    let c = from_roots(-1.0, &[(1.0, 3), (5.0, 1)]);
    let r = all(&c);
    assert!(
        r.len() == 2 && (r[0] - 1.0).abs() < 1e-5 && r[1] == 5.0,
        "{r:?}"
    );
    assert_eq!(all(&[0.0, 0.0, -3.0, 1.0]), vec![3.0]);
    // Only even multiplicities: no sign change.
    let c = from_roots(1.0, &[(0.0, 2), (3.0, 4)]);
    assert_eq!(all(&c), Vec::<f64>::new());
    assert_eq!(sign_change_root(&c, 1), f64::NEG_INFINITY);
    // Index past the count, index 0, constant and zero polynomials.
    assert_eq!(
        sign_change_root(&[0.0, -1.0, 0.0, 1.0], 4),
        f64::NEG_INFINITY
    );
    assert_eq!(
        sign_change_root(&[0.0, -1.0, 0.0, 1.0], 0),
        f64::NEG_INFINITY
    );
    assert_eq!(sign_change_root(&[3.0], 1), f64::NEG_INFINITY);
    assert_eq!(sign_change_root(&[0.0, 0.0, 0.0], 1), f64::NEG_INFINITY);
    // A vanishing leading coefficient: the lower-degree polynomial.
    assert_eq!(sign_change_root(&[-2.0, 1.0, 0.0, 0.0], 1), 2.0);
    // x^4 + 1 has no real root; t^5 one at 0.
    assert_eq!(
        sign_change_root(&[1.0, 0.0, 0.0, 0.0, 1.0], 1),
        f64::NEG_INFINITY
    );
    assert_eq!(sign_change_root(&[0.0, 0.0, 0.0, 0.0, 0.0, 1.0], 1), 0.0);
    // Not finite, or too high a degree: NaN.
    assert!(sign_change_root(&[f64::NAN, 1.0], 1).is_nan());
    assert!(sign_change_root(&[1.0, f64::INFINITY], 1).is_nan());
    let mut high = vec![0.0; MAX_DEGREE + 2];
    high[MAX_DEGREE + 1] = 1.0;
    high[0] = -1.0;
    assert!(sign_change_root(&high, 1).is_nan());
}

#[test]
fn near_double_roots_are_separated() {
    // (t - 1)^2 - eps^2: roots 1 -+ eps.
    for eps in [1e-3, 1e-5, 1e-7] {
        let c = [1.0 - eps * eps, -2.0, 1.0];
        let r = all(&c);
        assert_eq!(r.len(), 2, "eps {eps}: {r:?}");
        assert!((r[0] - (1.0 - eps)).abs() < 1e-9 && (r[1] - (1.0 + eps)).abs() < 1e-9);
    }
    // A cubic with two roots 1e-6 apart and a third far away.
    let c = from_roots(1.0, &[(2.0, 1), (2.000001, 1), (-7.0, 1)]);
    let r = all(&c);
    assert_eq!(r.len(), 3, "{r:?}");
    assert!((r[1] - 2.0).abs() < 1e-9 && (r[2] - 2.000001).abs() < 1e-9);
    // Touching zero from above at a point that is no root: (t - 1)^2 + tiny.
    assert_eq!(all(&[1.0 + 1e-12, -2.0, 1.0]), Vec::<f64>::new());
}

#[test]
fn roots_are_bracketed_to_adjacent_floats() {
    let c = from_roots(3.0, &[(-1.25, 1), (0.1, 1), (0.7, 1), (2.5, 1)]);
    for r in all(&c) {
        let change = |a: f64, b: f64| {
            let (pa, pb) = (horner(&c, a), horner(&c, b));
            pa == 0.0 || pb == 0.0 || (pa > 0.0) != (pb > 0.0)
        };
        assert!(change(-next(-r), r) || change(r, next(r)), "{r}");
    }
}

fn next(x: f64) -> f64 {
    if x == 0.0 {
        f64::from_bits(1)
    } else if x > 0.0 {
        f64::from_bits(x.to_bits() + 1)
    } else {
        f64::from_bits(x.to_bits() - 1)
    }
}

fn horner(c: &[f64], x: f64) -> f64 {
    c.iter().rev().fold(0.0, |acc, &k| acc * x + k)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(2000))]

    /// Polynomials built from integer roots with multiplicities: exactly the odd ones.
    #[test]
    fn odd_multiplicity_roots(
        lead in prop_oneof![-4.0..-0.25f64, 0.25..4.0f64],
        roots in prop::collection::btree_map(-6i32..=6, 1u32..=3, 0..=4),
    ) {
        let list: Vec<(f64, u32)> = roots.iter().map(|(&r, &m)| (f64::from(r) / 2.0, m)).collect();
        let degree: u32 = list.iter().map(|(_, m)| m).sum();
        prop_assume!(degree as usize <= MAX_DEGREE);
        let c = from_roots(lead, &list);
        let expect: Vec<f64> = list.iter().filter(|(_, m)| m % 2 == 1).map(|(r, _)| *r).collect();
        let got = all(&c);
        // Multiple roots are ill-conditioned (within 1e-3 is the f64 limit at a triple root),
        // and rounding may split an even one into sign changes close to it: those extra split
        // points are harmless; a missing odd root is not.
        for e in &expect {
            prop_assert!(got.iter().any(|g| (g - e).abs() < 1e-3), "c = {:?}: {:?} vs {:?}", c, got, expect);
        }
        for g in &got {
            prop_assert!(
                list.iter().any(|(r, _)| (g - r).abs() < 1e-3),
                "c = {:?}: {} is far from every root", c, g
            );
        }
        if list.iter().all(|(_, m)| *m == 1) {
            prop_assert_eq!(got.len(), expect.len());
        }
        for k in got.len() + 1..=MAX_DEGREE {
            prop_assert_eq!(sign_change_root(&c, k as u32), f64::NEG_INFINITY);
        }
    }

    /// Random coefficients: every sign change a dense scan sees lies within a scan cell of a
    /// reported root (none is missed), and every reported root is a sign change.
    #[test]
    fn no_sign_change_is_missed(c in prop::collection::vec(-10.0..10.0f64, 2..=MAX_DEGREE + 1)) {
        let got = all(&c);
        let lead = c.iter().rposition(|&k| k != 0.0);
        prop_assume!(lead.is_some_and(|n| n >= 1));
        let n = lead.unwrap_or(0);
        let bound = 1.0 + c[..n].iter().map(|k| (k / c[n]).abs()).fold(0.0, f64::max);
        let steps = 20_000;
        let h = 2.0 * bound / steps as f64;
        let mut prev = horner(&c, -bound);
        for i in 1..=steps {
            let t = -bound + h * i as f64;
            let v = horner(&c, t);
            if v != 0.0 && prev != 0.0 && (v > 0.0) != (prev > 0.0) {
                prop_assert!(
                    got.iter().any(|&r| r >= t - h - 1e-12 && r <= t + 1e-12),
                    "c = {:?}: sign change in [{}, {}] missed; roots {:?}", c, t - h, t, got
                );
            }
            prev = v;
        }
        for &r in &got {
            let d = 1e-9 * r.abs().max(1.0);
            let (a, b) = (horner(&c, r - d), horner(&c, r + d));
            prop_assert!(a == 0.0 || b == 0.0 || (a > 0.0) != (b > 0.0) || horner(&c, r).abs() < 1e-9,
                "c = {:?}: {} is no sign change", c, r);
        }
    }
}
