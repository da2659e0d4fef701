//! The geometric kernels against exact distances, dense grids and exact point-in-polygon.

use crate::gen::{point_near, polygon, vect};
use crate::oracle::{boundary_dist, inside, point_seg_dist2, seg_seg_dist};
use corners_detect::*;
use proptest::prelude::*;

/// The exact minimum over [0, 1] of a·t² + b·t + c: a dense grid plus the vertex.
fn quad_min_oracle(a: f64, b: f64, c: f64) -> f64 {
    let q = |t: f64| a * t * t + b * t + c;
    let mut m = (0..=1000)
        .map(|i| q(i as f64 / 1000.0))
        .fold(f64::INFINITY, f64::min);
    if a > 0.0 {
        let v = -b / (2.0 * a);
        if (0.0..=1.0).contains(&v) {
            m = m.min(q(v));
        }
    }
    m
}

/// The exact minimum over the unit box: a dense grid, the vertices of the four sides, and the
/// interior critical point.
fn box_min_oracle(k: [f64; 6]) -> f64 {
    let [a, b, c, d, e, f] = k;
    let q = |r: f64, t: f64| a * r * r + b * t * t + c * r * t + d * r + e * t + f;
    let mut m = f64::INFINITY;
    for i in 0..=40 {
        for j in 0..=40 {
            m = m.min(q(i as f64 / 40.0, j as f64 / 40.0));
        }
    }
    // sides: t fixed -> quadratic in r with a, c t + d; r fixed -> in t with b, c r + e
    for fixed in [0.0, 1.0] {
        if a > 0.0 {
            let r = -(c * fixed + d) / (2.0 * a);
            if (0.0..=1.0).contains(&r) {
                m = m.min(q(r, fixed));
            }
        }
        if b > 0.0 {
            let t = -(c * fixed + e) / (2.0 * b);
            if (0.0..=1.0).contains(&t) {
                m = m.min(q(fixed, t));
            }
        }
    }
    let det = 4.0 * a * b - c * c;
    if det != 0.0 {
        let r = (c * e - 2.0 * b * d) / det;
        let t = (c * d - 2.0 * a * e) / det;
        if (0.0..=1.0).contains(&r) && (0.0..=1.0).contains(&t) {
            m = m.min(q(r, t));
        }
    }
    m
}

fn coef() -> impl Strategy<Value = f64> {
    prop_oneof![-10.0f64..10.0, Just(0.0), 0.0f64..1e-6]
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(100_000))]

    #[test]
    fn quad_min_le_d_is_exact(a in coef(), b in coef(), c in coef(), d in -10.0f64..10.0) {
        let m = quad_min_oracle(a, b, c);
        let tol = 1e-9 * (a.abs() + b.abs() + c.abs() + d.abs() + 1.0);
        let got = quad_min_le_d(a, b, c, d).unwrap();
        if m < d - tol { prop_assert!(got, "min {m} < D {d}"); }
        if m > d + tol { prop_assert!(!got, "min {m} > D {d}"); }
    }

    #[test]
    fn near_edge_is_exact(a in vect(10.0), b in vect(10.0), s in vect(10.0), buff in 0.001f64..3.0) {
        let d = point_seg_dist2(s, a, b).sqrt();
        let got = near_edge(a, b, s, buff).unwrap();
        if d < buff * (1.0 - 1e-9) { prop_assert!(got); }
        if d > buff * (1.0 + 1e-9) { prop_assert!(!got); }
    }

    #[test]
    fn definitely_outside_and_inside_against_exact_containment(
        (poly, s) in polygon(9, 4.0, false).prop_flat_map(|p| { let q = p.clone(); (Just(p), point_near(&q)) }),
        buff in 0.001f64..0.05,
    ) {
        let out = definitely_outside(&poly, s, buff).unwrap();
        let ins = definitely_inside(&poly, s, buff).unwrap();
        let truth = inside(&poly, s);
        let d = boundary_dist(&poly, s);
        prop_assert!(!(out && ins), "definitely_exclusive");
        if out { prop_assert!(!truth, "definitely_outside but inside"); }
        if ins { prop_assert!(truth && d > 0.0, "definitely_inside but not inside"); }
        // Within the buffer: never a verdict (near_any_edge_upto_def).
        if d < buff * (1.0 - 1e-9) { prop_assert!(!out && !ins); }
        // Far from the boundary: always the right verdict.
        if d > 3.0 * buff * (1.0 + 1e-9) {
            prop_assert_eq!(out, !truth, "d = {}", d);
            prop_assert_eq!(ins, truth, "d = {}", d);
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(50_000))]

    #[test]
    fn quad_min_box_le_d_is_exact(k in proptest::array::uniform6(coef()), d in -10.0f64..10.0) {
        let m = box_min_oracle(k);
        let tol = 1e-9 * (k.iter().map(|x| x.abs()).sum::<f64>() + d.abs() + 1.0);
        let got = quad_min_box_le_d(k[0], k[1], k[2], k[3], k[4], k[5], d).unwrap();
        if m < d - tol { prop_assert!(got, "min {m} < D {d}"); }
        if m > d + tol { prop_assert!(!got, "min {m} > D {d}"); }
    }

    #[test]
    fn quad_min_box_le_d_on_distance_forms(c in vect(5.0), dd in vect(5.0), e in vect(5.0), f in vect(5.0), bound in 0.0f64..4.0) {
        // The form of segments_close: |q + r·u − t·w|².
        let (q, u, w) = (c - e, dd - c, f - e);
        let k = [u.sqv(), w.sqv(), -2.0 * u.dot(w), 2.0 * q.dot(u), -2.0 * q.dot(w), q.sqv()];
        let m = box_min_oracle(k);
        let tol = 1e-9 * (k.iter().map(|x| x.abs()).sum::<f64>() + 1.0);
        let got = quad_min_box_le_d(k[0], k[1], k[2], k[3], k[4], k[5], bound).unwrap();
        if m < bound - tol { prop_assert!(got); }
        if m > bound + tol { prop_assert!(!got); }
    }

    #[test]
    fn segments_close_is_exact(c in vect(10.0), d in vect(10.0), e in vect(10.0), f in vect(10.0), buff in 0.001f64..3.0) {
        let dist = seg_seg_dist(c, d, e, f);
        let got = segments_close(c, d, e, f, buff).unwrap();
        if dist < buff * (1.0 - 1e-9) { prop_assert!(got, "dist {dist}"); }
        if dist > buff * (1.0 + 1e-9) { prop_assert!(!got, "dist {dist}"); }
    }

    #[test]
    fn segments_close_degenerate_and_touching(c in vect(10.0), e in vect(10.0), f in vect(10.0), r in 0.0f64..1.0, buff in 0.001f64..1.0) {
        // A point-segment, and a segment ending on the other one.
        let on = Vect2::new(e.x + r * (f.x - e.x), e.y + r * (f.y - e.y));
        prop_assert!(segments_close(c, on, e, f, buff).unwrap());
        let dist = point_seg_dist2(c, e, f).sqrt();
        let got = segments_close(c, c, e, f, buff).unwrap();
        if dist < buff * (1.0 - 1e-9) { prop_assert!(got); }
        if dist > buff * (1.0 + 1e-9) { prop_assert!(!got); }
    }
}
