//! `root_enclosure` against exact arithmetic: for random polynomials of degree 1..8 (rational
//! roots, random coefficients, double roots and near-tangencies) at scales 1e-3..1e7, with point
//! and small-interval coefficient boxes, the enclosure holds the exact `k`-th sign change of
//! every member checked (the box's corners and random rational points, by Sturm isolation in
//! rational arithmetic), and it is narrow in the generic case.

use corners_expr::isolate::{odd_roots, primitive, square_free, RootInterval};
use corners_expr::Rational;
use corners_interval::{root_enclosure, Enclosure, RootIsolation, NO_ROOT, ROOT_MAX_DEGREE};
use num_bigint::BigInt;
use num_traits::{Signed, Zero};

/// xorshift64*: failures reproduce from the seed.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }
    fn below(&mut self, n: u64) -> u64 {
        self.next() % n
    }
    /// `±10^e`, `e` uniform in `[-3, 7]`.
    fn scaled(&mut self) -> f64 {
        let m = 10f64.powf(-3.0 + 10.0 * self.unit());
        if self.next() & 1 == 0 {
            m
        } else {
            -m
        }
    }
}

fn rat(x: f64) -> Rational {
    Rational::from_float(x).expect("finite")
}

/// `p` expanded from its roots (each with a multiplicity) and a leading coefficient.
fn from_roots(lead: f64, roots: &[(f64, usize)]) -> Vec<Rational> {
    let mut p = vec![rat(lead)];
    for &(r, m) in roots {
        for _ in 0..m {
            let mut q = vec![Rational::zero(); p.len() + 1];
            for (i, c) in p.iter().enumerate() {
                q[i + 1] += c;
                q[i] -= c * rat(r);
            }
            p = q;
        }
    }
    p
}

fn sign(p: &[Rational], x: &Rational) -> i32 {
    let v = corners_expr::isolate::eval(p, x);
    if v.is_zero() {
        0
    } else if v.is_positive() {
        1
    } else {
        -1
    }
}

/// Whether the root `r` of `p` (from [`odd_roots`]) lies in `[lo, hi]`, exactly.
fn contains(p: &[Rational], r: &RootInterval, lo: f64, hi: f64) -> bool {
    if !(lo.is_finite() && hi.is_finite()) {
        // Only the unknown enclosure holds a root and has an infinite end.
        return lo == f64::NEG_INFINITY && hi == f64::INFINITY;
    }
    let (lo, hi) = (rat(lo), rat(hi));
    if let Some(q) = &r.exact {
        return lo <= *q && *q <= hi;
    }
    // The root is the only one of the square-free part in (r.lo, r.hi), neither end a root.
    let sqf = primitive(&square_free(p));
    let above_lo = if lo <= r.lo {
        true
    } else if lo >= r.hi {
        false
    } else {
        let s = sign(&sqf, &lo);
        s == 0 || s == sign(&sqf, &r.lo)
    };
    let below_hi = if hi >= r.hi {
        true
    } else if hi <= r.lo {
        false
    } else {
        let s = sign(&sqf, &hi);
        s == 0 || s == sign(&sqf, &r.hi)
    };
    above_lo && below_hi
}

fn is_unknown(e: Enclosure) -> bool {
    e.lo == f64::NEG_INFINITY && e.hi == f64::INFINITY && e.nan
}

/// What the checks of one box found.
#[derive(Default, Debug)]
struct Tally {
    /// Enclosures asked for (a box and an index).
    asked: usize,
    /// Of those, certified (not unknown).
    certified: usize,
    /// Certified finite enclosures wider than 1e-6 relative.
    wide: usize,
    /// Members checked exactly.
    members: usize,
}

/// Checks `root_enclosure(boxes, k)` for `k = 0..=deg+1` against the exact sign changes of the
/// members: the corners `corners` picks and `random` random rational points of the box.
fn check_box(
    boxes: &[Enclosure],
    roots: RootIsolation,
    rng: &mut Rng,
    corners: usize,
    random: usize,
    tally: &mut Tally,
) {
    let n = boxes.len();
    let es: Vec<Enclosure> = (0..=n as u32)
        .map(|k| root_enclosure(boxes, k, roots))
        .collect();
    for (k, e) in es.iter().enumerate().skip(1) {
        tally.asked += 1;
        if is_unknown(*e) && std::env::var("ROOT_DEBUG").is_ok() {
            eprintln!("unknown: k {k} box {boxes:?}");
        }
        if !is_unknown(*e) {
            tally.certified += 1;
            assert!(!e.nan && e.lo <= e.hi, "{boxes:?} {k}: {e:?}");
            if e.lo.is_finite() && (e.hi - e.lo) > 1e-6 * e.lo.abs().max(e.hi.abs()).max(1e-3) {
                tally.wide += 1;
            }
        }
    }
    let index_0 = es[0];
    assert!(is_unknown(index_0) || index_0 == NO_ROOT);
    if es.iter().all(|e| is_unknown(*e)) {
        return;
    }
    let point = boxes.iter().all(|b| b.lo == b.hi);
    let members = if point { 1 } else { corners + random };
    for m in 0..members {
        let member: Vec<Rational> = boxes
            .iter()
            .map(|b| {
                if point {
                    rat(b.lo)
                } else if m < corners {
                    rat(if rng.next() & 1 == 0 { b.lo } else { b.hi })
                } else {
                    // lo + (hi - lo) u, u a random dyadic rational in [0, 1].
                    let u = Rational::new(BigInt::from(rng.below(1 << 30)), BigInt::from(1 << 30));
                    rat(b.lo) + (rat(b.hi) - rat(b.lo)) * u
                }
            })
            .collect();
        tally.members += 1;
        let exact = odd_roots(&member);
        for (k, e) in es.iter().enumerate().skip(1) {
            match exact.get(k - 1) {
                Some(r) => assert!(
                    contains(&member, r, e.lo, e.hi),
                    "root {k} of {member:?} (box {boxes:?}) not in {e:?}: {r:?}"
                ),
                None => assert!(
                    is_unknown(*e) || *e == NO_ROOT,
                    "{member:?} (box {boxes:?}) has no root {k} but got {e:?}"
                ),
            }
        }
    }
}

/// The box around `c` of relative half-width `eps` (points when `eps` is 0).
fn widen(c: &[f64], eps: f64) -> Vec<Enclosure> {
    c.iter()
        .map(|&x| {
            if eps == 0.0 {
                Enclosure::point(x)
            } else {
                let r = x.abs() * eps;
                Enclosure::new(x - r, x + r, false)
            }
        })
        .collect()
}

fn to_f64(p: &[Rational]) -> Vec<f64> {
    use num_traits::ToPrimitive;
    p.iter().map(|c| c.to_f64().unwrap()).collect()
}

/// Random boxes per scenario and box width: 25, or `ROOT_ENCLOSURE_CASES` (the exact reference
/// takes about 0.2 s per member of degree 8).
fn cases() -> usize {
    std::env::var("ROOT_ENCLOSURE_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(25)
}

const ISOLATE: RootIsolation = corners_roots::sign_change_roots;

#[test]
fn max_degree_matches_the_isolation() {
    assert_eq!(ROOT_MAX_DEGREE, corners_roots::MAX_DEGREE);
}

/// Simple rational roots at one scale, point and interval coefficients: always sound, and
/// certified and narrow in the generic case.
#[test]
fn rational_roots_are_enclosed_and_certified() {
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for eps in [0.0, 1e-15, 1e-12, 1e-9] {
        let mut tally = Tally::default();
        for _ in 0..cases() {
            let deg = 1 + rng.below(8) as usize;
            let scale = 10f64.powf(-3.0 + 10.0 * rng.unit());
            // Distinct roots in [-scale, scale], at least scale/20 apart.
            let mut roots: Vec<f64> = Vec::new();
            while roots.len() < deg {
                let r = scale * (2.0 * rng.unit() - 1.0);
                if roots.iter().all(|&q| (q - r).abs() > scale / 20.0) {
                    roots.push(r);
                }
            }
            let lead = rng.scaled();
            let rs: Vec<(f64, usize)> = roots.iter().map(|&r| (r, 1)).collect();
            let c = to_f64(&from_roots(lead, &rs));
            check_box(&widen(&c, eps), ISOLATE, &mut rng, 1, 1, &mut tally);
        }
        eprintln!("rational roots, eps {eps:e}: {tally:?}");
        // The rational-root polynomials are generic: all certified when the box is tight.
        let rate = tally.certified as f64 / tally.asked as f64;
        let need = if eps <= 1e-12 { 0.99 } else { 0.9 };
        assert!(rate >= need, "eps {eps:e}: {tally:?}");
        if eps <= 1e-12 {
            assert!(tally.wide == 0, "eps {eps:e}: {tally:?}");
        }
    }
}

/// Random coefficients from 1e-3 to 1e7 in magnitude (roots at mixed scales, complex pairs).
#[test]
fn random_coefficients_are_sound() {
    let mut rng = Rng(0x1234_5678_9abc_def1);
    for eps in [0.0, 1e-14, 1e-10, 1e-6] {
        let mut tally = Tally::default();
        for _ in 0..cases() {
            let deg = 1 + rng.below(8) as usize;
            let c: Vec<f64> = (0..=deg).map(|_| rng.scaled()).collect();
            check_box(&widen(&c, eps), ISOLATE, &mut rng, 1, 1, &mut tally);
        }
        eprintln!("random coefficients, eps {eps:e}: {tally:?}");
        let rate = tally.certified as f64 / tally.asked as f64;
        if eps <= 1e-10 {
            assert!(rate >= 0.9, "eps {eps:e}: {tally:?}");
        }
    }
}

/// Double roots, and pairs of roots closer than the box can separate: unknown or right.
#[test]
fn double_roots_and_near_tangency_are_never_wrong() {
    let mut rng = Rng(0xdead_beef_cafe_f00d);
    let mut tally = Tally::default();
    for case in 0..4 * cases() {
        let scale = 10f64.powf(-3.0 + 10.0 * rng.unit());
        let deg_rest = rng.below(5) as usize;
        let a = scale * (2.0 * rng.unit() - 1.0);
        let mut roots = vec![(a, 2)];
        if case % 2 == 1 {
            // Near-tangency instead: two simple roots a relative 1e-16..1e-6 apart.
            let gap = a.abs().max(scale * 1e-3) * 10f64.powf(-16.0 + 10.0 * rng.unit());
            roots = vec![(a, 1), (a + gap, 1)];
        }
        for _ in 0..deg_rest {
            roots.push((scale * (2.0 * rng.unit() - 1.0), 1 + rng.below(2) as usize));
        }
        roots.retain({
            let mut deg = 0;
            move |r| {
                deg += r.1;
                deg <= 8
            }
        });
        let mut p = from_roots(rng.scaled(), &roots);
        if case % 4 == 0 {
            // A parabola's vertex just above or below zero.
            let shift = rat(scale * scale * 1e-14 * (2.0 * rng.unit() - 1.0));
            p[0] += shift;
        }
        let c = to_f64(&p);
        for eps in [0.0, 1e-15, 1e-10] {
            check_box(&widen(&c, eps), ISOLATE, &mut rng, 2, 1, &mut tally);
        }
    }
    eprintln!("double roots and tangencies: {tally:?}");
    assert!(tally.members > cases() / 2, "{tally:?}");
}

/// The certificate trusts no candidate: an isolation that lies (an extra root, a root moved,
/// one dropped) can only make it unknown.
#[test]
fn a_lying_isolation_is_caught() {
    fn extra(c: &[f64], out: &mut [f64; ROOT_MAX_DEGREE]) -> Option<usize> {
        let n = corners_roots::sign_change_roots(c, out)?;
        if n == ROOT_MAX_DEGREE {
            return Some(n);
        }
        // A point between the roots (or beside the only one) where p does not vanish.
        out[n] = if n == 0 { 0.5 } else { out[n - 1] + 1.0 };
        out[..=n].sort_by(f64::total_cmp);
        Some(n + 1)
    }
    fn moved(c: &[f64], out: &mut [f64; ROOT_MAX_DEGREE]) -> Option<usize> {
        let n = corners_roots::sign_change_roots(c, out)?;
        if n > 0 {
            // Off by 1e-7 relative: still certifiable, by the Newton estimate of the width.
            out[0] -= 1e-7 * (1.0 + out[0].abs());
        }
        Some(n)
    }
    fn dropped(c: &[f64], out: &mut [f64; ROOT_MAX_DEGREE]) -> Option<usize> {
        let n = corners_roots::sign_change_roots(c, out)?;
        Some(n.saturating_sub(1))
    }
    /// An extra candidate in `[-2, 2]` (from the coefficients' bits), where `p` need not vanish.
    fn invented(c: &[f64], out: &mut [f64; ROOT_MAX_DEGREE]) -> Option<usize> {
        let n = corners_roots::sign_change_roots(c, out)?;
        if n == ROOT_MAX_DEGREE {
            return Some(n);
        }
        out[n] = (c[0].to_bits() % 1001) as f64 / 250.0 - 2.0;
        out[..=n].sort_by(f64::total_cmp);
        Some(n + 1)
    }
    let mut rng = Rng(0x0bad_5eed_0bad_5eed);
    let liars: [RootIsolation; 4] = [extra, moved, dropped, invented];
    let mut tally = Tally::default();
    for _ in 0..2 * cases() {
        let deg = 1 + rng.below(6) as usize;
        let roots: Vec<(f64, usize)> = (0..deg)
            .map(|i| (i as f64 * 3.0 - 4.0 + rng.unit(), 1))
            .collect();
        let mut p = from_roots(1.0 + rng.unit(), &roots);
        // Times a factor (t - u)^2 + v^2 without real roots, half of the time.
        if rng.next() & 1 == 0 {
            let (u, v) = (rat(4.0 * rng.unit() - 2.0), rat(0.5 + rng.unit()));
            let q = [
                &u * &u + &v * &v,
                -(&u + &u),
                Rational::from_integer(1.into()),
            ];
            let mut pq = vec![Rational::zero(); p.len() + 2];
            for (i, a) in p.iter().enumerate() {
                for (j, b) in q.iter().enumerate() {
                    pq[i + j] += a * b;
                }
            }
            p = pq;
        }
        let c = to_f64(&p);
        for liar in liars {
            for eps in [0.0, 1e-12] {
                check_box(&widen(&c, eps), liar, &mut rng, 1, 1, &mut tally);
            }
        }
    }
    eprintln!("lying isolation: {tally:?}");
    assert!(tally.members > cases() / 2, "{tally:?}");
}

/// The degenerate inputs: a leading coefficient that may vanish, NaN, infinity, too high a
/// degree, exact zeros on top, constants.
#[test]
fn degenerate_boxes() {
    let p = Enclosure::point;
    let unknown = |e: Enclosure| is_unknown(e);
    let neg_inf = NO_ROOT;
    // t - 1 with a leading coefficient in [-1, 1]: unknown.
    assert!(unknown(root_enclosure(
        &[p(-1.0), Enclosure::new(-1.0, 1.0, false)],
        1,
        ISOLATE
    )));
    assert!(unknown(root_enclosure(&[p(f64::NAN), p(1.0)], 1, ISOLATE)));
    assert!(unknown(root_enclosure(
        &[p(f64::INFINITY), p(1.0)],
        1,
        ISOLATE
    )));
    assert!(unknown(root_enclosure(
        &[Enclosure::new(0.0, 1.0, true), p(1.0)],
        1,
        ISOLATE
    )));
    assert!(unknown(root_enclosure(&[p(1.0); 10], 1, ISOLATE)));
    // 2 - t with exact zeros above: degree 1.
    let e = root_enclosure(&[p(2.0), p(-1.0), p(0.0), p(0.0)], 1, ISOLATE);
    assert!(e.lo <= 2.0 && 2.0 <= e.hi && e.hi - e.lo < 1e-14, "{e:?}");
    assert_eq!(
        root_enclosure(&[p(2.0), p(-1.0), p(0.0)], 2, ISOLATE),
        neg_inf
    );
    // Constants and the zero polynomial: no sign change.
    assert_eq!(root_enclosure(&[p(3.0), p(0.0)], 1, ISOLATE), neg_inf);
    assert_eq!(root_enclosure(&[p(0.0)], 1, ISOLATE), neg_inf);
    assert_eq!(root_enclosure(&[], 1, ISOLATE), neg_inf);
    // t^2 + 1: none; t^2 exactly: a double root, no sign change, but not certifiable.
    assert_eq!(
        root_enclosure(&[p(1.0), p(0.0), p(1.0)], 1, ISOLATE),
        neg_inf
    );
    assert!(unknown(root_enclosure(
        &[p(0.0), p(0.0), p(1.0)],
        1,
        ISOLATE
    )));
    // t exactly: the root 0.
    let e = root_enclosure(&[p(0.0), p(1.0)], 1, ISOLATE);
    assert!(e.lo <= 0.0 && 0.0 <= e.hi && e.hi - e.lo < 1e-300, "{e:?}");
    // Extreme magnitudes: roots near 1e-150 and 1e150 of a quadratic.
    let e = root_enclosure(&[p(1.0), p(-(1e150 + 1e-150)), p(1.0)], 2, ISOLATE);
    assert!(
        e.lo <= 1e150 && 1e150 <= e.hi && e.hi - e.lo < 1e138,
        "{e:?}"
    );
    let e = root_enclosure(&[p(1.0), p(-(1e150 + 1e-150)), p(1.0)], 1, ISOLATE);
    assert!(
        e.lo <= 1e-150 && 1e-150 <= e.hi && e.hi - e.lo < 1e-162,
        "{e:?}"
    );
}
