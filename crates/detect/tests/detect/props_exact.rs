//! The floating-point predicates against the exact reference (`exact`), at adversarial
//! scales: coordinates 1e-3..1e7, BUFF 1e-9..10, velocities to 1e3, nearly parallel paths and
//! edges, grazing vertices, edges 1e-3..1e5 long. Never "not close" where the exact answer is
//! "close"; never "close" beyond the stated margin; exact predicates equal the reference.
//! `CORNERS_HEAVY=1` runs ten times as many cases.

use crate::exact::*;
use corners_detect::*;
use proptest::prelude::*;

/// Cases per test: `base`, or ten times as many under `CORNERS_HEAVY=1`.
pub fn cases(base: u32) -> u32 {
    if std::env::var("CORNERS_HEAVY").is_ok_and(|v| v == "1") {
        base * 10
    } else {
        base
    }
}

/// `10^e` for `e` uniform in `[lo, hi]`: a log-uniform magnitude.
pub fn mag(lo: f64, hi: f64) -> impl Strategy<Value = f64> {
    (lo..hi).prop_map(|e| 10f64.powf(e))
}

/// A far-flung origin: coordinates up to 1e7 (or small ones).
pub fn origin() -> impl Strategy<Value = Vect2> {
    prop_oneof![
        (-1e7f64..1e7, -1e7f64..1e7).prop_map(|(x, y)| Vect2::new(x, y)),
        (-1e3f64..1e3, -1e3f64..1e3).prop_map(|(x, y)| Vect2::new(x, y)),
        (-1e-3f64..1e-3, -1e-3f64..1e-3).prop_map(|(x, y)| Vect2::new(x, y)),
    ]
}

/// A unit direction.
pub fn dir() -> impl Strategy<Value = Vect2> {
    (0.0..std::f64::consts::TAU).prop_map(|a| Vect2::new(a.cos(), a.sin()))
}

/// A factor `1 + δ` with `|δ|` log-uniform in `[1e-17, 1]` (grazing the threshold), or any
/// factor in `[0, 3]`.
pub fn graze() -> impl Strategy<Value = f64> {
    prop_oneof![
        3 => (mag(-17.0, 0.0), any::<bool>()).prop_map(|(d, s)| if s { 1.0 + d } else { 1.0 - d }),
        1 => 0.0f64..3.0,
    ]
}

/// A segment `[a, b]` from a far origin, 1e-3..1e5 long, and its direction.
fn segment() -> impl Strategy<Value = (Vect2, Vect2, Vect2)> {
    (origin(), dir(), mag(-3.0, 5.0)).prop_map(|(a, u, l)| (a, a + l * u, u))
}

/// A point grazing `[a, b]`: at `buff·(1 ± δ)` across it or beyond an end, or anywhere near.
fn grazing_point(a: Vect2, b: Vect2, u: Vect2, buff: f64) -> impl Strategy<Value = Vect2> {
    let n = Vect2::new(-u.y, u.x);
    prop_oneof![
        (-0.2f64..1.2, graze(), any::<bool>()).prop_map(move |(r, k, side)| {
            let h = if side { k * buff } else { -k * buff };
            a.linear(b - a, r) + h * n
        }),
        (graze(), dir(), any::<bool>())
            .prop_map(move |(k, w, end)| { (if end { b } else { a }) + (k * buff) * w }),
        (-0.5f64..1.5, mag(-9.0, 4.0), any::<bool>())
            .prop_map(move |(r, h, side)| { a.linear(b - a, r) + (if side { h } else { -h }) * n }),
    ]
}

fn near_case() -> impl Strategy<Value = (Vect2, Vect2, Vect2, f64)> {
    (segment(), mag(-9.0, 1.0)).prop_flat_map(|((a, b, u), buff)| {
        (Just(a), Just(b), grazing_point(a, b, u, buff), Just(buff))
    })
}

/// Two segments: nearly parallel (angle 1e-16..1e-2) at a grazing distance or far, crossing
/// at a grazing angle, or sharing a grazing endpoint.
fn seg_pair() -> impl Strategy<Value = (Vect2, Vect2, Vect2, Vect2, f64)> {
    (segment(), mag(-9.0, 1.0)).prop_flat_map(|((c, d, u), buff)| {
        let n = Vect2::new(-u.y, u.x);
        let l = (d - c).norm();
        let parallel = (
            graze(),
            mag(-16.0, -2.0),
            -0.5f64..1.5,
            mag(-3.0, 5.0),
            any::<bool>(),
            prop_oneof![Just(1.0), mag(0.0, 4.0)],
        )
            .prop_map(move |(k, eps, shift, l2, flip, far)| {
                let h = k * buff * far;
                let e = c + (shift * l) * u + h * n;
                let w = Vect2::new(u.x - eps * u.y, u.y + eps * u.x);
                let f = e + (if flip { -l2 } else { l2 }) * w;
                (e, f)
            });
        let crossing = (0.0f64..1.0, mag(-12.0, 0.0), mag(-3.0, 5.0), -1.0f64..1.0).prop_map(
            move |(r, ang, l2, off)| {
                let m = c.linear(d - c, r);
                let w = Vect2::new(u.x - ang * u.y, u.y + ang * u.x);
                (m + (off * l2) * w, m + ((off - 1.0) * l2) * w)
            },
        );
        (
            Just(c),
            Just(d),
            prop_oneof![parallel, crossing],
            Just(buff),
        )
            .prop_map(|(c, d, (e, f), buff)| (c, d, e, f, buff))
    })
}

/// Coefficients of a quadratic with its minimum grazing the bound: `a (t − t0)² + m0` with
/// `m0 = D·(1 ± δ)`, expanded and rounded, `a` of any sign and scale.
fn quad_case() -> impl Strategy<Value = (f64, f64, f64, f64)> {
    (
        mag(-6.0, 14.0),
        any::<bool>(),
        -0.5f64..1.5,
        mag(-12.0, 12.0),
        graze(),
        any::<bool>(),
    )
        .prop_map(|(a, pos, t0, d, k, dneg)| {
            let a = if pos { a } else { -a };
            let d = if dneg { -d } else { d };
            (a, -2.0 * a * t0, a * t0 * t0 + k * d, d)
        })
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(300_000)))]

    /// near_edge: 300,000 cases.
    #[test]
    fn near_edge_is_sound_with_its_margin((a, b, s, buff) in near_case()) {
        let got = near_edge(a, b, s, buff).unwrap();
        let (za, zb, zs) = (z::zv(a), z::zv(b), z::zv(s));
        let scale = zs.sub(&za).l1() + zb.sub(&za).l1();
        z::check_close(got, &[z::point_seg(&zs, &za, &zb)], buff, &scale).map_err(TestCaseError::fail)?;
    }

    /// segments_close: 300,000 cases.
    #[test]
    fn segments_close_is_sound_with_its_margin((c, d, e, f, buff) in seg_pair()) {
        let got = segments_close(c, d, e, f, buff).unwrap();
        let (zc, zd, ze, zf) = (z::zv(c), z::zv(d), z::zv(e), z::zv(f));
        let sc = |p: &z::ZV, a: &z::ZV, b: &z::ZV| p.sub(a).l1() + b.sub(a).l1();
        let scale = [sc(&zc, &ze, &zf), sc(&zd, &ze, &zf), sc(&ze, &zc, &zd), sc(&zf, &zc, &zd)].into_iter().max().unwrap();
        let d2s = if z::proper_cross(&zc, &zd, &ze, &zf) {
            vec![z::D2 { num: 0.into(), den: 1.into() }]
        } else {
            vec![z::point_seg(&zc, &ze, &zf), z::point_seg(&zd, &ze, &zf), z::point_seg(&ze, &zc, &zd), z::point_seg(&zf, &zc, &zd)]
        };
        z::check_close(got, &d2s, buff, &scale).map_err(TestCaseError::fail)?;
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(150_000)))]

    /// quad_min_le_d is exact: 150,000 cases.
    #[test]
    fn quad_min_le_d_is_exact((a, b, c, d) in quad_case()) {
        let want = quad_min_lt(&q(a), &q(b), &q(c), &q(d));
        prop_assert_eq!(quad_min_le_d(a, b, c, d).unwrap(), want);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(25_000)))]

    /// quad_min_box_le_d is exact, on the distance forms of segment pairs (whose `c² − 4ab`
    /// cancels for nearly parallel segments) and on perturbed ones: 25,000 cases.
    #[test]
    fn quad_min_box_le_d_is_exact((c, d, e, f, buff) in seg_pair(), k in graze(), shake in 0.0f64..1.0) {
        let (qq, u, w) = (c - e, d - c, f - e);
        let mut co = [u.sqv(), w.sqv(), -2.0 * u.dot(w), 2.0 * qq.dot(u), -2.0 * qq.dot(w), qq.sqv(), buff * buff * k];
        if shake < 0.3 {
            co[2] *= 1.0 + (shake - 0.15);
        }
        let x: Vec<Q> = co.iter().map(|&v| q(v)).collect();
        let want = quad_box_min_lt(&x[0], &x[1], &x[2], &x[3], &x[4], &x[5], &x[6]);
        prop_assert_eq!(quad_min_box_le_d(co[0], co[1], co[2], co[3], co[4], co[5], co[6]).unwrap(), want);
    }

    /// dot_nn_lin: the union of its intervals contains every sampled time where the exact
    /// product is nonnegative: 25,000 cases (17 times each).
    #[test]
    fn dot_nn_lin_contains_the_exact_nonnegative_set(o in origin(), ww in origin(), vv in (dir(), mag(-3.0, 3.0)), aa in (dir(), mag(-3.0, 5.0)), bb in (dir(), mag(-3.0, 3.0)), t in mag(-1.0, 3.0)) {
        let (vv, aa, bb) = (vv.1 * vv.0, aa.1 * aa.0, bb.1 * bb.0);
        let ww = ww - o; // far apart, or near: cancellation in the coefficients
        let i1 = dot_nn_lin(t, ww, vv, aa, bb, Sign::Minus).unwrap();
        let i2 = dot_nn_lin(t, ww, vv, aa, bb, Sign::Plus).unwrap();
        let (qw, qvv, qa, qb) = (qv(ww), qv(vv), qv(aa), qv(bb));
        for k in 0..=16 {
            let tk = t * k as f64 / 16.0;
            let qt = q(tk);
            let g = qw.lin(&qvv, &qt).dot(&qa.lin(&qb, &qt));
            if g >= Q::from_integer(0.into()) {
                prop_assert!(i1.contains(tk) || i2.contains(tk), "g({}) >= 0 but not in {:?} {:?}", tk, i1, i2);
            }
        }
    }
}

/// A convex, counterclockwise polygon of 3..16 vertices, radius 1e-3..1e5, around a far
/// origin, with jittered radii.
pub fn polygon_far() -> impl Strategy<Value = (Vec<Vect2>, f64)> {
    (
        3usize..=16,
        origin(),
        mag(-3.0, 5.0),
        0.0..std::f64::consts::TAU,
    )
        .prop_flat_map(|(n, c, r, rot)| {
            proptest::collection::vec(0.97f64..1.0, n).prop_map(move |rad| {
                let p = (0..n)
                    .map(|i| {
                        let a = rot + std::f64::consts::TAU * i as f64 / n as f64;
                        c + (r * rad[i]) * Vect2::new(a.cos(), a.sin())
                    })
                    .collect();
                (p, r)
            })
        })
}

proptest! {
    #![proptest_config(ProptestConfig { max_global_rejects: 4 * cases(100_000), ..ProptestConfig::with_cases(cases(100_000)) })]

    /// definitely_outside / definitely_inside: a `true` is exact (outside or inside, farther
    /// than BUFF from every edge), for points grazing edges and below vertices (the ray meets
    /// them): 100,000 cases.
    #[test]
    fn ray_casting_verdicts_are_exact((poly, r) in polygon_far(), i in 0usize..16, along in -0.1f64..1.1, h in prop_oneof![graze(), mag(-12.0, 0.0)], side in any::<bool>(), below in any::<bool>(), kb in mag(-8.0, -2.0)) {
        let n = poly.len();
        let i = i % n;
        let buff = (r * kb).max(1e-9);
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let u = (b - a).linear(Vect2::ZERO, 0.0);
        let nrm = Vect2::new(-u.y, u.x);
        let nrm = (1.0 / nrm.norm()) * nrm;
        let s = if below {
            Vect2::new(a.x, a.y + if side { h * buff } else { -h * buff })
        } else {
            a.linear(b - a, along) + (if side { h * buff } else { -h * buff }) * nrm
        };
        let out = definitely_outside(&poly, s, buff).unwrap();
        let inn = definitely_inside(&poly, s, buff).unwrap();
        prop_assert!(!(out && inn));
        if out || inn {
            let zp: Vec<z::ZV> = poly.iter().map(|&p| z::zv(p)).collect();
            let zs = z::zv(s);
            let b = z::zi(buff);
            for i in 0..n {
                prop_assert!(!z::point_seg(&zs, &zp[i], &zp[(i + 1) % n]).below(&b, 0), "a verdict within BUFF of edge {}", i);
            }
            prop_assert_eq!(z::inside_closed(&zp, &zs), inn, "wrong side");
        }
    }

    /// edge_detect: an exact contact is always detected. The contact is built in dyadic
    /// arithmetic (checked exact), at scales 2^-10..2^23, with the point's velocity near the
    /// edge's (grazing and nearly parallel paths): 100,000 cases.
    #[test]
    fn edge_detect_never_misses_an_exact_contact(e in -10i32..23, dv in -3i32..3, k in proptest::collection::vec(-(1i64 << 20)..(1i64 << 20), 8), tn in 0i64..256, ln in 0i64..=256, par in 0.0f64..1.0, f in mag(-4.0, -1.0), extra in 0i64..256) {
        let s_ = |m: i64, ex: i32| m as f64 * 2f64.powi(ex);
        let pi = Vect2::new(s_(k[0], e), s_(k[1], e));
        let pj = Vect2::new(s_(k[2], e), s_(k[3], e));
        let vi = Vect2::new(s_(k[4], e + dv - 12), s_(k[5], e + dv - 12));
        let vj = Vect2::new(s_(k[6], e + dv - 12), s_(k[7], e + dv - 12));
        // nearly parallel: the point moves with the edge's first end, plus a little
        let v = if par < 0.5 { vi + Vect2::new(s_(k[0] >> 10, e + dv - 12), 0.0) } else { vj - vi };
        let (ts, lam) = (tn as f64 / 256.0, ln as f64 / 256.0);
        let at = |p: Vect2, w: Vect2| p.linear(w, ts);
        let contact = at(pi, vi).linear(at(pj, vj) - at(pi, vi), lam);
        let s = contact - ts * v;
        // exactness of the construction, checked
        let (qt, ql) = (q(ts), q(lam));
        let (qa, qb) = (qv(pi).lin(&qv(vi), &qt), qv(pj).lin(&qv(vj), &qt));
        let qc = qa.lin(&qb.sub(&qa), &ql);
        let qp = qv(s).lin(&qv(v), &qt);
        prop_assume!(qc.x == qp.x && qc.y == qp.y);
        let t = ts + extra as f64 / 64.0;
        prop_assert!(edge_detect(t, s, v, pi, pj, vi, vj, f).unwrap(), "missed an exact contact at t = {}", ts);
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(cases(50_000)))]

    /// The orientation test every detector's input check rests on is exact: a thin triangle
    /// (apex `w` of its base off the base's line, `w` from 1e-17 to 1e-3 of the base, or on
    /// it), either way round, at a far origin: `definitely_outside` accepts it exactly when
    /// its exact area is positive, says `Clockwise` when negative, `ZeroArea` when 0 (the
    /// shoelace in `f64` once decided this alone and could refuse a counterclockwise sliver):
    /// 50,000 cases.
    #[test]
    fn polygon_orientation_is_exact(o in origin(), u in dir(), l in mag(-3.0, 5.0), along in 0.0f64..1.0, w in prop_oneof![mag(-17.0, -3.0), Just(0.0)], flip in any::<bool>()) {
        let (a, b) = (o, o + l * u);
        let c = a.linear(b - a, along) + (w * l) * Vect2::new(-u.y, u.x);
        let poly = if flip { vec![a, c, b] } else { vec![a, b, c] };
        let z: Vec<z::ZV> = poly.iter().map(|&p| z::zv(p)).collect();
        let area = z[1].sub(&z[0]).det(&z[2].sub(&z[0]));
        let far = o + Vect2::new(3.0 * l + 1.0, 0.0);
        let got = definitely_outside(&poly, far, 1e-3 * l);
        let zero = num_bigint::BigInt::from(0);
        if area > zero {
            prop_assert!(got.is_ok(), "a counterclockwise triangle refused: {:?}", got);
        } else if area < zero {
            prop_assert_eq!(got, Err(DetectError::Clockwise));
        } else {
            prop_assert_eq!(got, Err(DetectError::ZeroArea));
        }
    }
}
