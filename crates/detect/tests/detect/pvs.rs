//! The properties proved in the paper and in PolyCARP's PVS (see the reference page), as
//! property tests over floats with margins away from the thresholds.

use crate::gen::{point_near, polygon, vect};
use crate::oracle::{boundary_dist, inside};
use corners_detect::*;
use proptest::prelude::*;

fn g(ww: Vect2, vv: Vect2, aa: Vect2, bb: Vect2, t: f64) -> f64 {
    ww.linear(vv, t).dot(aa.linear(bb, t))
}

/// The scale of g's terms at t, for tolerances.
fn g_scale(ww: Vect2, vv: Vect2, aa: Vect2, bb: Vect2, t: f64) -> f64 {
    (ww.norm() + t * vv.norm()) * (aa.norm() + t * bb.norm()) + 1e-300
}

/// Naive real roots of A t² + B t + C (all of them, any A).
fn roots(a: f64, b: f64, c: f64, out: &mut Vec<f64>) {
    if a != 0.0 {
        let d = b * b - 4.0 * a * c;
        if d >= 0.0 {
            out.push((-b + d.sqrt()) / (2.0 * a));
            out.push((-b - d.sqrt()) / (2.0 * a));
        }
        out.push(-b / (2.0 * a));
    } else if b != 0.0 {
        out.push(-c / b);
    }
}

/// The inequalities of Eq. 1 at t, each with slack `tol·scale` (positive tol: loosened).
fn eq1_holds(ww: Vect2, vv: Vect2, aa: Vect2, bb: Vect2, f: f64, t: f64, tol: f64) -> bool {
    let w = ww.linear(vv, t);
    let a = aa.linear(bb, t);
    let n = a.sqv();
    let sc = (w.norm() * a.norm() + n) * tol + 1e-300 * tol.signum();
    w.dot(a).abs() <= (1.0 + f) * n + sc && w.dot(a.perp_r()).abs() <= f * n + sc
}

fn small_vect() -> impl Strategy<Value = Vect2> {
    prop_oneof![vect(5.0), Just(Vect2::ZERO), vect(1e-4)]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100_000))]

    /// PVS dot_nneg_linear_2D_alg_def (and _alt_typ): for t in [0, T],
    /// g(t) ≥ 0 ⇔ t ∈ I(−1) ∪ I(+1), and both intervals lie in [0, T].
    #[test]
    fn dot_nn_lin_is_the_nonnegative_set(t in 0.0f64..100.0, ww in small_vect(), vv in small_vect(), aa in small_vect(), bb in small_vect()) {
        let i1 = dot_nn_lin(t, ww, vv, aa, bb, Sign::Minus).unwrap();
        let i2 = dot_nn_lin(t, ww, vv, aa, bb, Sign::Plus).unwrap();
        for i in [i1, i2] {
            prop_assert!(i.is_empty() || (0.0 <= i.lo && i.hi <= t), "{:?}", i);
        }
        for k in 0..=64 {
            let tk = t * k as f64 / 64.0;
            let gv = g(ww, vv, aa, bb, tk);
            let tol = 1e-9 * g_scale(ww, vv, aa, bb, tk);
            let inside = i1.contains(tk) || i2.contains(tk);
            if gv > tol { prop_assert!(inside, "g({tk}) = {gv} but not in {:?} {:?}", i1, i2); }
            if gv < -tol { prop_assert!(!inside, "g({tk}) = {gv} but in {:?} {:?}", i1, i2); }
        }
    }

    /// PVS dot_nneg_spec_def: t ∈ [0, T] ∧ |g(t)| ≤ F·|a + t·b|² ⇔ t in
    /// (I(−1,+1) ∪ I(+1,+1)) ∩ (I(−1,−1) ∪ I(+1,−1)).
    #[test]
    fn dot_nn_is_the_f_band(t in 0.0f64..50.0, ww in small_vect(), vv in small_vect(), aa in small_vect(), bb in small_vect(), f in 0.0001f64..2.0) {
        let i = |s1, s2| dot_nn(t, ww, vv, aa, bb, s1, s2, f).unwrap();
        let (pm, pp, mm, mp) = (i(Sign::Minus, Sign::Plus), i(Sign::Plus, Sign::Plus), i(Sign::Minus, Sign::Minus), i(Sign::Plus, Sign::Minus));
        for k in 0..=32 {
            let tk = t * k as f64 / 32.0;
            let lhs = g(ww, vv, aa, bb, tk).abs() - f * aa.linear(bb, tk).sqv();
            let tol = 1e-9 * (g_scale(ww, vv, aa, bb, tk) + aa.linear(bb, tk).sqv());
            let rhs = (pm.contains(tk) || pp.contains(tk)) && (mm.contains(tk) || mp.contains(tk));
            if lhs < -tol { prop_assert!(rhs); }
            if lhs > tol { prop_assert!(!rhs); }
        }
    }

    /// PVS edge_detect_simple_def: edge_detect_simp ⇔ ∃t ∈ [0, T] satisfying Eq. 1. The
    /// witness search: 0, T, every root and vertex of the four quadratics, and a grid.
    #[test]
    fn edge_detect_simp_is_eq1(t in 0.0f64..20.0, ww in vect(4.0), vv in vect(2.0), aa in vect(2.0), bb in vect(0.5), f in 0.0001f64..0.1) {
        let got = edge_detect_simp(t, ww, vv, aa, bb, f).unwrap();
        let n = (bb.sqv(), 2.0 * aa.dot(bb), aa.sqv());
        let ga = (vv.dot(bb), ww.dot(bb) + aa.dot(vv), ww.dot(aa));
        let (ap, bp) = (aa.perp_r(), bb.perp_r());
        let gp = (vv.dot(bp), ww.dot(bp) + ap.dot(vv), ww.dot(ap));
        let mut cand = vec![0.0, t];
        for (k, q) in [(1.0 + f, ga), (f, gp)] {
            for s in [1.0, -1.0] {
                roots(k * n.0 + s * q.0, k * n.1 + s * q.1, k * n.2 + s * q.2, &mut cand);
            }
        }
        cand.extend((0..=50).map(|i| t * i as f64 / 50.0));
        cand.retain(|&x| (0.0..=t).contains(&x));
        let strict = cand.iter().any(|&x| eq1_holds(ww, vv, aa, bb, f, x, -1e-9));
        let loose = cand.iter().any(|&x| eq1_holds(ww, vv, aa, bb, f, x, 1e-7));
        if strict { prop_assert!(got, "a witness satisfies Eq. 1 strictly"); }
        if got { prop_assert!(loose, "no witness of Eq. 1"); }
    }

    /// PVS edge_detect_def: a point on the moving segment at some t ∈ [0, T] is detected.
    #[test]
    fn edge_detect_never_misses_a_hit(t in 0.0f64..20.0, frac in 0.0f64..=1.0, r in 0.0f64..=1.0,
        pi in vect(10.0), pj in vect(10.0), vi in vect(3.0), vj in vect(3.0), v in vect(5.0), f in 0.0001f64..0.01) {
        let th = t * frac;
        let hit = Vect2::new(
            (1.0 - r) * (pi.x + th * vi.x) + r * (pj.x + th * vj.x),
            (1.0 - r) * (pi.y + th * vi.y) + r * (pj.y + th * vj.y),
        );
        let s = hit - th * v;
        prop_assert!(edge_detect(t, s, v, pi, pj, vi, vj, f).unwrap());
    }

    /// PVS dot_nneg_linear_2D_alg_eq_0: every simple zero of g in [0, T] is an endpoint of one
    /// of the two intervals.
    #[test]
    fn zeros_of_g_are_interval_endpoints(t in 0.1f64..50.0, frac in 0.0f64..=1.0, vv in vect(3.0), aa in vect(3.0), bb in vect(1.0), lam in -3.0f64..3.0) {
        let t0 = t * frac;
        let at0 = aa.linear(bb, t0);
        prop_assume!(at0.norm() > 1e-3);
        // ww chosen so that g(t0) = 0.
        let ww = lam * at0.perp_r() - t0 * vv;
        let (a, b, _) = (vv.dot(bb), ww.dot(bb) + aa.dot(vv), 0.0);
        let slope = 2.0 * a * t0 + b;
        prop_assume!(slope.abs() > 1e-2);
        let i1 = dot_nn_lin(t, ww, vv, aa, bb, Sign::Minus).unwrap();
        let i2 = dot_nn_lin(t, ww, vv, aa, bb, Sign::Plus).unwrap();
        let ends = [i1.lo, i1.hi, i2.lo, i2.hi];
        let tol = 1e-6 * (1.0 + t);
        prop_assert!(ends.iter().any(|e| (e - t0).abs() <= tol), "t0 = {t0}, {:?} {:?}", i1, i2);
    }

    /// PVS upshot_crosses_edge_def, as parity: off the boundary, num_cross is odd exactly
    /// inside (half-open rule; any point, vertices on the ray included).
    #[test]
    fn num_cross_parity_is_containment((poly, s) in polygon(9, 4.0, false).prop_flat_map(|p| { let q = p.clone(); (Just(p), point_near(&q)) })) {
        prop_assume!(boundary_dist(&poly, s) > 1e-9);
        prop_assert_eq!(num_cross(&poly, s).unwrap() % 2 == 1, inside(&poly, s));
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(5_000))]

    /// Sec. II.J: a well-formed counterclockwise polygon reversed is not well formed.
    #[test]
    fn reversing_a_well_formed_polygon_breaks_it(poly in polygon(9, 4.0, false), buff in 0.001f64..0.01) {
        prop_assume!(well_formed(&poly, buff, DEFAULT_KAPPA).unwrap());
        let mut rev = poly.clone();
        rev.reverse();
        prop_assert!(!well_formed(&rev, buff, DEFAULT_KAPPA).unwrap());
        prop_assert_eq!(definitely_outside(&rev, poly[0], buff), Err(DetectError::Clockwise));
    }

    /// Sec. II.J, steps 1-2: a well-formed polygon is simple, with vertices 2·BUFF apart.
    #[test]
    fn well_formed_polygons_are_simple(poly in polygon(9, 4.0, false), buff in 0.001f64..0.2) {
        if well_formed(&poly, buff, 0.0).unwrap() {
            let n = poly.len();
            for i in 0..n {
                for j in i + 1..n {
                    prop_assert!((poly[i] - poly[j]).norm() >= 2.0 * buff * (1.0 - 1e-9));
                    let adjacent = j == i + 1 || (i == 0 && j == n - 1);
                    if !adjacent {
                        let d = crate::oracle::seg_seg_dist(poly[i], poly[(i + 1) % n], poly[j], poly[(j + 1) % n]);
                        prop_assert!(d >= buff * (1.0 - 1e-9));
                    }
                }
            }
        }
    }
}
