//! The detectors against fine time stepping with exact geometry: zero missed detections, and
//! every unconfirmed detection explained by the buffers.

use crate::gen::{point_near, polygon, vect, vels};
use crate::oracle::{in_slab, min_dist, step, window};
use corners_detect::*;
use proptest::prelude::*;

const STEPS: usize = 128;
const CASES: u32 = 100_000;

/// A polygon, a target point near it and a start from which the point heads for the target.
fn scene(nmax: usize, convex: bool) -> impl Strategy<Value = (Vec<Vect2>, Vect2, Vect2, f64)> {
    polygon(nmax, 3.0, convex).prop_flat_map(|p| {
        let q = p.clone();
        (
            Just(p),
            point_near(&q),
            vect(16.0),
            0.1f64..10.0,
            0.2f64..1.5,
        )
            .prop_map(|(p, target, s, t, k)| {
                // reach the target at k·T (before or after T)
                let v = (1.0 / (k * t)) * (target - s);
                (p, s, v, t)
            })
    })
}

/// The most the distance from the point to the boundary can change between two samples.
fn gap(v: Vect2, vels: &[Vect2], dt: f64) -> f64 {
    let vmax = vels.iter().map(|w| (*w - v).norm()).fold(0.0, f64::max);
    0.5 * dt * (vmax + vels.iter().map(|w| w.norm()).fold(0.0, f64::max) + v.norm())
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    #[test]
    fn detect_same_2d_against_stepping((poly, s, v, t) in scene(7, false), vel in vect(3.0), buff in 0.001f64..0.1) {
        let v = v + vel; // the point heads for the target relative to the polygon
        let got = detect_same_2d(t, s, v, &poly, vel, buff).unwrap();
        let vs = vec![vel; poly.len()];
        let st = step(&poly, &vs, s, v, 0.0, t, STEPS);
        if !st.inside_at.is_empty() { prop_assert!(got, "missed a conflict at {:?}", st.inside_at[0]); }
        if got && st.inside_at.is_empty() {
            let (m, _) = min_dist(&poly, &vs, s, v, 0.0, t, STEPS, false);
            let b = 3.0 * buff + gap(v, &vs, t / STEPS as f64) + 1e-9;
            prop_assert!(m <= b, "unexplained: min dist {} > {}", m, b);
        }
    }

    #[test]
    fn detect_diff_2d_against_stepping((poly, s, v, t) in scene(7, false), vs in vels(7, 0.4), buff in 0.001f64..0.1, f in 0.0001f64..0.01) {
        let vs = &vs[..poly.len()];
        let got = detect_diff_2d(t, s, v, &poly, vs, f, buff).unwrap();
        let st = step(&poly, vs, s, v, 0.0, t, STEPS);
        if !st.inside_at.is_empty() { prop_assert!(got, "missed a conflict at {:?}", st.inside_at[0]); }
        if got && st.inside_at.is_empty() {
            let (m, e) = min_dist(&poly, vs, s, v, 0.0, t, STEPS, false);
            let b = (3.0 * buff).max(f * e) + gap(v, vs, t / STEPS as f64) + 1e-9;
            prop_assert!(m <= b, "unexplained: min dist {} > {}", m, b);
        }
    }
}

/// Vertical data: (sz, vz, pmin, pmax, vsp), equal speeds included.
fn vertical() -> impl Strategy<Value = (f64, f64, f64, f64, f64)> {
    (
        -30.0f64..30.0,
        -5.0f64..5.0,
        -10.0f64..10.0,
        0.5f64..20.0,
        -2.0f64..2.0,
        0..4,
    )
        .prop_map(|(sz, vz, pmin, h, vsp, k)| {
            (sz, if k == 0 { vsp } else { vz }, pmin, pmin + h, vsp)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(CASES))]

    #[test]
    fn detect_3d_against_stepping((poly, s, v, t) in scene(7, true), vs in vels(7, 0.02), same in any::<bool>(),
        (sz, vz, pmin, pmax, vsp) in vertical(), buff in 0.001f64..0.05, f in 0.0001f64..0.01) {
        let vs: Vec<Vect2> = if same { vec![vs[0]; poly.len()] } else { vs[..poly.len()].to_vec() };
        let v = v + vs[0];
        let got = match detect_3d(t, s, v, sz, vz, &poly, &vs, pmin, pmax, vsp, buff, f) {
            Err(DetectError::NotWellFormed(_)) => return Ok(()),
            r => r.unwrap(),
        };
        let st = step(&poly, &vs, s, v, 0.0, t, STEPS);
        let hit = st.inside_at.iter().any(|&ti| in_slab(ti, sz, vz, pmin, pmax, vsp));
        if hit { prop_assert!(got, "missed a conflict"); }
        let (a, b) = window(t, sz, vz, pmin, pmax, vsp);
        if got && !hit && a <= b {
            let sw = step(&poly, &vs, s, v, a, b, STEPS);
            if sw.inside_at.is_empty() {
                let (m, e) = min_dist(&poly, &vs, s, v, a, b, STEPS, false);
                let bound = (3.0 * buff).max(f * e) + gap(v, &vs, (b - a) / STEPS as f64) + 1e-9;
                prop_assert!(m <= bound, "unexplained: min dist {} > {}", m, bound);
            }
        }
        if got { prop_assert!(a <= b + 1e-9 * (1.0 + t), "a detection outside the altitude window"); }
    }

    #[test]
    fn detect_exit_3d_against_stepping((poly, _s, v, t) in scene(7, true), vs in vels(7, 0.02), same in any::<bool>(),
        (sz, vz, pmin, pmax, vsp) in vertical(), buff in 0.001f64..0.05, f in 0.0001f64..0.01, w in 0.0f64..1.0) {
        let vs: Vec<Vect2> = if same { vec![vs[0]; poly.len()] } else { vs[..poly.len()].to_vec() };
        // start inside, near the centroid, so that exits are interesting
        let n = poly.len() as f64;
        let c = Vect2::new(poly.iter().map(|p| p.x).sum::<f64>() / n, poly.iter().map(|p| p.y).sum::<f64>() / n);
        let s = Vect2::new(c.x * (1.0 - w) + poly[0].x * w, c.y * (1.0 - w) + poly[0].y * w);
        let v = 0.2 * v + vs[0];
        let got = match detect_exit_3d(t, s, v, sz, vz, &poly, &vs, pmin, pmax, vsp, buff, f) {
            Err(DetectError::NotWellFormed(_)) => return Ok(()),
            r => r.unwrap(),
        };
        let st = step(&poly, &vs, s, v, 0.0, t, STEPS);
        let exits = !st.outside_at.is_empty() || !in_slab(0.0, sz, vz, pmin, pmax, vsp) || !in_slab(t, sz, vz, pmin, pmax, vsp);
        if exits { prop_assert!(got, "missed an exit"); }
        if got && !exits {
            let (m, e) = min_dist(&poly, &vs, s, v, 0.0, t, STEPS, true);
            let bound = (3.0 * buff).max(f * e) + gap(v, &vs, t / STEPS as f64) + 1e-9;
            prop_assert!(m <= bound, "unexplained: min dist {} > {}", m, bound);
        }
    }

    #[test]
    fn conflict_intervals_against_stepping((poly, s, v, t) in scene(7, true), vs in vels(7, 0.02), same in any::<bool>(),
        (sz, vz, pmin, pmax, vsp) in vertical(), buff in 0.001f64..0.05, f in 0.0001f64..0.01) {
        let vs: Vec<Vect2> = if same { vec![vs[0]; poly.len()] } else { vs[..poly.len()].to_vec() };
        let v = v + vs[0];
        let l: IntervalList<16> = match conflict_intervals(t, s, v, sz, vz, &poly, &vs, pmin, pmax, vsp, buff, f) {
            Err(DetectError::NotWellFormed(_)) => return Ok(()),
            r => r.unwrap(),
        };
        prop_assert!(!l.coarsened());
        let iv = l.as_slice();
        for w in iv.windows(2) { prop_assert!(w[0].hi < w[1].lo, "not sorted and disjoint: {:?}", iv); }
        for i in iv { prop_assert!(0.0 <= i.lo && i.lo <= i.hi && i.hi <= t, "{:?}", i); }
        // Zero missed conflict times.
        let st = step(&poly, &vs, s, v, 0.0, t, STEPS);
        for &ti in &st.inside_at {
            if in_slab(ti, sz, vz, pmin, pmax, vsp) {
                prop_assert!(l.contains(ti), "conflict at {} not in {:?}", ti, iv);
            }
        }
        // Every interval is explained: in the altitude window, and horizontally inside or
        // within the buffer at its sampled times (for a polygon that stays simple; one that
        // may not is answered, soundly, with a warning, and its "inside" may differ from the
        // even-odd one of the oracle).
        let warned = Polygon3d::new(&poly, &vs, pmin, pmax, vsp, buff, f, t).unwrap().warning().is_some();
        let (a, b) = window(t, sz, vz, pmin, pmax, vsp);
        let mut buf = Vec::new();
        for i in iv {
            prop_assert!(a - 1e-9 * (1.0 + t) <= i.lo && i.hi <= b + 1e-9 * (1.0 + t), "{:?} outside [{a}, {b}]", i);
            for k in 0..=4 {
                let tk = i.lo + (i.hi - i.lo) * k as f64 / 4.0;
                crate::oracle::moved(&poly, &vs, tk, &mut buf);
                let p = s.linear(v, tk);
                let ok = warned || crate::oracle::inside(&buf, p) || crate::oracle::boundary_dist(&buf, p) <= 3.0 * buff * (1.0 + 1e-9) + 1e-9;
                prop_assert!(ok, "interval {:?} unexplained at {}", i, tk);
            }
        }
    }
}
