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
