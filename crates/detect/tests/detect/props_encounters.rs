//! Detector level: random encounters at adversarial scales against exact brute force. Each
//! encounter has a witness time `t*` at which the exact point is in the exact moving polygon
//! (checked in integer arithmetic): `detect_3d` must say "conflict" and `conflict_intervals`
//! must contain `t*`, with no error on these well-posed inputs (convex, well formed at time 0,
//! warping or not, polygons that stop being simple included).

use crate::exact::z;
use crate::props_exact::{cases, dir, mag, polygon_far};
use corners_detect::*;
use num_bigint::BigInt;
use proptest::prelude::*;

/// `p + t·v` exactly, as a vector scaled by `2^2K`.
fn moved(p: Vect2, v: Vect2, t: f64) -> z::ZV {
    let (zp, zv, zt) = (z::zv(p), z::zv(v), z::zi(t));
    let k = z::K as usize;
    let s = |a: &BigInt, b: &BigInt| (a << k) + &zt * b;
    z::ZV {
        x: s(&zp.x, &zv.x),
        y: s(&zp.y, &zv.y),
    }
}

/// A random encounter with its witness time `t*` (the point just inside an edge at `t*`,
/// checked exactly by the test), at the scales of issue 11.
#[derive(Debug, Clone)]
struct Encounter {
    poly: Vec<Vect2>,
    vels: Vec<Vect2>,
    s: Vect2,
    v: Vect2,
    t: f64,
    ts: f64,
    buff: f64,
    f: f64,
}

impl Encounter {
    /// Whether the exact point is in the exact closed polygon at `t*`.
    fn witnessed(&self) -> bool {
        let zpoly: Vec<z::ZV> = self
            .poly
            .iter()
            .zip(&self.vels)
            .map(|(p, w)| moved(*p, *w, self.ts))
            .collect();
        z::inside_closed(&zpoly, &moved(self.s, self.v, self.ts))
    }
}

prop_compose! {
    fn encounter()(
        (poly, r) in polygon_far(),
        vc in (dir(), mag(-2.0, 3.0)),
        warp in proptest::collection::vec((dir(), 0.0f64..1.0), 16),
        kind in 0u8..3, kw in mag(-4.0, 0.0),
        t in mag(-1.0, 2.5), frac in 0.0f64..1.0,
        edge in 0usize..16, along in 0.0f64..1.0, depth in mag(-12.0, -0.5),
        pv in (dir(), mag(-2.0, 3.0)), parallel in any::<bool>(),
        kb in mag(-9.0, -3.0), f in mag(-4.0, -2.0),
    ) -> Encounter {
        let n = poly.len();
        let vc = vc.1 * vc.0;
        // kind 0: one velocity (statically shaped); 1: slow warping; 2: strong warping, which
        // may make the polygon non-simple within T.
        let vels: Vec<Vect2> = (0..n).map(|i| match kind {
            0 => vc,
            1 => vc + (kw * r / t * 0.01 * warp[i].1) * warp[i].0,
            _ => vc + (kw * r / t * 3.0 * warp[i].1) * warp[i].0,
        }).collect();
        let buff = (r * kb).max(1e-9);
        let ts = t * frac;
        // The target: just inside edge `edge` of the polygon at t* (by a relative depth).
        let at: Vec<Vect2> = poly.iter().zip(&vels).map(|(p, v)| p.linear(*v, ts)).collect();
        let e = edge % n;
        let (a, b) = (at[e], at[(e + 1) % n]);
        let centroid = (1.0 / n as f64) * at.iter().fold(Vect2::ZERO, |acc, p| acc + *p);
        let rim = a.linear(b - a, along);
        let target = rim.linear(centroid - rim, depth);
        // The aircraft: any velocity, or nearly along the edge (a grazing path).
        let v = if parallel { vels[e] + ((1.0 + 1e-9 * pv.1) / t) * (b - a) } else { pv.1 * pv.0 };
        let s = target - ts * v;
        Encounter { poly, vels, s, v, t, ts, buff, f }
    }
}

proptest! {
    #![proptest_config(ProptestConfig { max_global_rejects: 4 * cases(100_000), ..ProptestConfig::with_cases(cases(100_000)) })]

    /// 100,000 encounters: zero missed detections, zero errors.
    #[test]
    fn encounters_with_an_exact_witness_are_detected(x in encounter()) {
        prop_assume!(x.witnessed());
        let got = detect_3d(x.t, x.s, x.v, 0.0, 0.0, &x.poly, &x.vels, -1.0, 1.0, 0.0, x.buff, x.f);
        prop_assert!(got.is_ok(), "an error on a well-posed encounter: {:?}", got);
        prop_assert!(got.unwrap(), "missed: the point is inside at t* = {}", x.ts);
    }
}

proptest! {
    #![proptest_config(ProptestConfig { max_global_rejects: 4 * cases(20_000), ..ProptestConfig::with_cases(cases(20_000)) })]

    /// 20,000 encounters (warping or not; grazing paths at 1e7 m included, the point as little
    /// as 1e-12 of the polygon's size inside an edge it runs along): the witness time is in an
    /// interval, and `detect_3d` on the same polygon agrees that there is a conflict
    /// (regression: rounded swap times and a one-sample gap classification once missed these).
    #[test]
    fn conflict_intervals_contain_the_exact_witness(x in encounter()) {
        prop_assume!(x.witnessed());
        let p = Polygon3d::new(&x.poly, &x.vels, -1.0, 1.0, 0.0, x.buff, x.f, x.t).unwrap();
        let l: IntervalList<64> = p.conflict_intervals(x.t, x.s, x.v, 0.0, 0.0).unwrap();
        prop_assert!(l.contains(x.ts), "t* = {} not in {:?}", x.ts, l.as_slice());
        prop_assert_eq!(p.detect_3d(x.t, x.s, x.v, 0.0, 0.0), Ok(true));
    }
}

prop_compose! {
    /// An encounter whose exact relative path touches vertex `i` at `t* = 1` and nothing else
    /// near it (a supporting line there: the direction between its two edges), polygon radius
    /// 1e-3..1e3, far from the origin (coordinates 4e6..1e7) with BUFF = 1e-9, where the
    /// rounding of every position a detector computes (`s + t·(v − vel)`, a vertex at the window's start) is as large as
    /// BUFF. Vertex `i` at `t = 1` and the point at `t = 1` are one `f64` (each velocity a
    /// difference that Sterbenz's lemma makes exact; `witnessed` checks it in integers). The
    /// aircraft may enter the altitude slab at `a` in `[0, 0.9]`, so the warping polygon is
    /// classified at `a > 0`.
    fn vertex_graze()(
        n in 3usize..=8, cx in 4e6f64..1e7, cy in 4e6f64..1e7, neg in (any::<bool>(), any::<bool>()),
        r in mag(-3.0, 3.0), rot in 0.0..std::f64::consts::TAU,
        rad in proptest::collection::vec(0.97f64..1.0, 8),
        warp in any::<bool>(), w in proptest::collection::vec((dir(), 0.0f64..1.0), 8),
        vc in (dir(), mag(-2.0, 3.0)), i in 0usize..8, k in mag(-1.0, 3.0),
        tail in mag(-6.0, 0.0), a in 0.0f64..0.9,
    ) -> (Encounter, f64, f64) {
        let c = Vect2::new(if neg.0 { -cx } else { cx }, if neg.1 { -cy } else { cy });
        let poly: Vec<Vect2> = (0..n)
            .map(|j| {
                let t = rot + std::f64::consts::TAU * j as f64 / n as f64;
                c + (r * rad[j]) * Vect2::new(t.cos(), t.sin())
            })
            .collect();
        let i = i % n;
        let vc = vc.1 * vc.0;
        let mut vels: Vec<Vect2> = (0..n)
            .map(|j| if warp { vc + (0.01 * r * w[j].1) * w[j].0 } else { vc })
            .collect();
        // Vertex i's velocity made so that its position at t = 1 is exactly an f64 (for one
        // velocity, every vertex gets it: the polygon stays rigid).
        let exact_vel = (poly[i] + vels[i]) - poly[i];
        if warp {
            vels[i] = exact_vel;
        } else {
            vels = vec![exact_vel; n];
        }
        let at: Vec<Vect2> = poly.iter().zip(&vels).map(|(p, v)| p.linear(*v, 1.0)).collect();
        let v1 = at[i];
        let unit = |d: Vect2| (1.0 / d.sqv().sqrt()) * d;
        let d = unit(v1 - at[(i + n - 1) % n]) + unit(at[(i + 1) % n] - v1);
        let v = vels[i] + k * d;
        let s = v1 - v;
        let v = v1 - s;
        let t = 1.0 + tail;
        let vz = 2.0 / (t + 1.0);
        let sz = -1.0 - a * vz;
        (Encounter { poly, vels, s, v, t, ts: 1.0, buff: 1e-9, f: 1e-3 }, sz, vz)
    }
}

proptest! {
    #![proptest_config(ProptestConfig { max_global_rejects: 4 * cases(20_000), ..ProptestConfig::with_cases(cases(20_000)) })]

    /// 20,000 vertex-touching encounters at 1e7 with BUFF = 1e-9 (see `vertex_graze`):
    /// `detect_3d` and `conflict_intervals` see every one (regression: the same-velocity path
    /// compared the rounded relative path with the bare BUFF, and a warping polygon was
    /// re-based at the altitude window's start in rounded arithmetic).
    #[test]
    fn vertex_touching_paths_far_out_are_detected((x, sz, vz) in vertex_graze()) {
        prop_assume!(x.witnessed());
        let got = detect_3d(x.t, x.s, x.v, sz, vz, &x.poly, &x.vels, -1.0, 1.0, 0.0, x.buff, x.f);
        prop_assert_eq!(got, Ok(true), "missed: the point touches a vertex at t* = 1");
        let p = Polygon3d::new(&x.poly, &x.vels, -1.0, 1.0, 0.0, x.buff, x.f, x.t).unwrap();
        let l: IntervalList<64> = p.conflict_intervals(x.t, x.s, x.v, sz, vz).unwrap();
        prop_assert!(l.contains(1.0), "t* = 1 not in {:?}", l.as_slice());
    }
}
