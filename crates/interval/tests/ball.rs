//! The ball rules against the functions themselves: for random balls `(v, e)` built around
//! sample points `x` (so that `|x - v| <= e` holds by construction, `e` rounded up), at scales
//! from 1e-3 to 1e7 and near the domain edges (`asin`, `acos` within 1e-12 of ±1, `ln`,
//! `sqrt` and `powf` bases near 0), the result ball holds `f(x)` (computed within one ulp)
//! wherever its radius is finite; the radius is finite for most in-domain balls, unknown for
//! balls that leave the domain; comparisons decide only what holds at the balls' extremes.

use corners_interval::ball::{self, Ball};
use corners_interval::{dn, up};

/// xorshift64*, uniform in `[lo, hi)`.
struct Rng(u64);

impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        lo + (hi - lo) * ((self.0 >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// A ball around `v` holding every `x` of `xs` (its radius rounded up).
fn around(v: f64, xs: &[f64]) -> Ball {
    let e = xs.iter().map(|&x| up((x - v).abs())).fold(0.0, f64::max);
    Ball::new(v, e)
}

/// Whether `fx`, a result within one ulp of the real value, is in the ball `b` (its bounds
/// rounded outward, one ulp more: the real value may be at the edge).
fn holds(b: Ball, fx: f64) -> bool {
    dn(dn(b.v - b.e)) <= fx && fx <= up(up(b.v + b.e))
}

/// Checks `rule` on balls from `gen` (a centre and sample points), against `f` at the samples;
/// returns how many balls got a finite radius.
fn check(
    name: &str,
    rng: &mut Rng,
    gen: impl Fn(&mut Rng) -> (f64, Vec<f64>),
    rule: impl Fn(Ball) -> Ball,
    f: impl Fn(f64) -> f64,
) -> usize {
    let mut finite = 0;
    for _ in 0..20_000 {
        let (v, xs) = gen(rng);
        let b = around(v, &xs);
        let r = rule(b);
        if !r.e.is_finite() {
            continue;
        }
        finite += 1;
        for &x in xs.iter().chain([&v]) {
            let fx = f(x);
            assert!(
                holds(r, fx),
                "{name}: the ball {r:?} of {b:?} misses f({x:e}) = {fx:e}"
            );
        }
    }
    finite
}

/// A scale from 1e-3 to 1e7.
fn scale(rng: &mut Rng) -> f64 {
    10f64.powf(rng.uniform(-3.0, 7.0))
}

/// `v` and three samples within `w` of it.
fn spread(rng: &mut Rng, v: f64, w: f64) -> (f64, Vec<f64>) {
    let xs = (0..3).map(|_| v + w * rng.uniform(-1.0, 1.0)).collect();
    (v, xs)
}

#[test]
fn arcsine_and_arccosine_hold_near_the_domain_edges() {
    let mut rng = Rng(0x0a5c_0001);
    let gen = |rng: &mut Rng| {
        // Distance to the edge from 1 down to 1e-12, the ball reaching up to 90% of it.
        let gap = 10f64.powf(rng.uniform(-12.0, 0.0));
        let v = (1.0 - gap)
            * if rng.uniform(0.0, 1.0) < 0.5 {
                -1.0
            } else {
                1.0
            };
        let w = gap * rng.uniform(0.0, 0.9);
        spread(rng, v, w)
    };
    let n = check("asin", &mut rng, gen, Ball::asin, libm::asin);
    assert!(n > 19_000, "asin: only {n} finite radii");
    let n = check("acos", &mut rng, gen, Ball::acos, libm::acos);
    assert!(n > 19_000, "acos: only {n} finite radii");
    // Balls reaching past ±1 (or NaN) have no rule; exact points of [-1, 1] do.
    for (v, e) in [
        (0.9, 0.2),
        (-0.999, 0.0011),
        (1.0, 1e-300),
        (f64::NAN, 0.0),
        (1.5, 0.0),
    ] {
        let b = Ball::new(v, e);
        assert_eq!(b.asin().e, f64::INFINITY, "{b:?}");
        assert_eq!(b.acos().e, f64::INFINITY, "{b:?}");
    }
    assert!(Ball::exact(1.0).asin().e < 1e-14 && Ball::exact(-1.0).acos().e < 1e-14);
}

#[test]
fn powers_with_constant_and_ball_exponents_hold() {
    let mut rng = Rng(0x0a5c_0002);
    for q in [0.75, 2.5, -1.5, 1.0 / 3.0, 7.25] {
        let gen = |rng: &mut Rng| {
            let v = scale(rng);
            let w = v * 10f64.powf(rng.uniform(-16.0, -3.0));
            spread(rng, v, w)
        };
        let n = check(
            "powf",
            &mut rng,
            gen,
            |b| b.powf(Ball::exact(q)),
            |x| libm::pow(x, q),
        );
        assert!(n > 19_000, "powf {q}: only {n} finite radii");
    }
    // An exponent ball: every (x, y) of the two balls (the corners and the centres).
    for _ in 0..20_000 {
        let a = scale(&mut rng);
        let (xa, xb) = (a * (1.0 - 1e-9), a * (1.0 + 1e-9));
        let q = rng.uniform(-3.0, 3.0);
        let (ya, yb) = (q - 1e-12, q + 1e-12);
        let (base, exponent) = (around(a, &[xa, xb]), around(q, &[ya, yb]));
        let r = base.powf(exponent);
        assert!(r.e < f64::INFINITY, "{base:?} ^ {exponent:?}");
        for x in [xa, a, xb] {
            for y in [ya, q, yb] {
                assert!(holds(r, libm::pow(x, y)), "{r:?} misses {x:e}^{y:e}");
            }
        }
    }
    // A base that may be 0 or negative has no rule.
    assert_eq!(
        Ball::new(1e-3, 2e-3).powf(Ball::exact(0.5)).e,
        f64::INFINITY
    );
    assert_eq!(Ball::exact(0.0).powf(Ball::exact(2.5)).e, f64::INFINITY);
}

#[test]
fn integer_powers_hold_also_negative_ones() {
    let mut rng = Rng(0x0a5c_0003);
    for n in [2, 3, 5, -1, -2, -3] {
        let gen = |rng: &mut Rng| {
            let v = scale(rng)
                * if rng.uniform(0.0, 1.0) < 0.5 {
                    -1.0
                } else {
                    1.0
                };
            let w = v.abs() * 10f64.powf(rng.uniform(-16.0, -1.0));
            spread(rng, v, w)
        };
        let k = check("powi", &mut rng, gen, |b| b.powi(n), |x| x.powi(n));
        assert!(k > 19_000, "powi {n}: only {k} finite radii");
    }
    // 1 / x^n of a ball around 0 is unknown.
    assert_eq!(Ball::new(1e-3, 2e-3).powi(-1).e, f64::INFINITY);
}

#[test]
fn elementary_functions_and_roots_hold() {
    let mut rng = Rng(0x0a5c_0004);
    let positive = |rng: &mut Rng| {
        let v = scale(rng);
        let w = v * rng.uniform(0.0, 0.99);
        spread(rng, v, w)
    };
    let n = check("sqrt", &mut rng, positive, Ball::sqrt, libm::sqrt);
    assert!(n > 19_000, "sqrt: only {n}");
    let n = check("ln", &mut rng, positive, Ball::ln, libm::log);
    assert!(n > 19_000, "ln: only {n}");
    let any = |rng: &mut Rng| {
        let v = rng.uniform(-1.0, 1.0) * scale(rng);
        let w = 10f64.powf(rng.uniform(-12.0, -1.0));
        spread(rng, v, w)
    };
    for (name, rule, f) in [
        (
            "sin",
            Ball::sin as fn(Ball) -> Ball,
            libm::sin as fn(f64) -> f64,
        ),
        ("cos", Ball::cos, libm::cos),
        ("atan", Ball::atan, libm::atan),
    ] {
        let n = check(name, &mut rng, any, rule, f);
        assert!(n == 20_000, "{name}: only {n}");
    }
    // tan: balls across a pole have no rule; the others hold.
    let n = check("tan", &mut rng, any, Ball::tan, libm::tan);
    assert!(n > 10_000, "tan: only {n}");
    assert_eq!(
        Ball::new(std::f64::consts::FRAC_PI_2, 0.01).tan().e,
        f64::INFINITY
    );
    assert_eq!(Ball::new(0.0, 0.6).tan().e, f64::INFINITY);
    let moderate = |rng: &mut Rng| {
        let v = rng.uniform(-700.0, 700.0);
        let w = 10f64.powf(rng.uniform(-12.0, -0.5));
        spread(rng, v, w)
    };
    let n = check("exp", &mut rng, moderate, Ball::exp, libm::exp);
    assert!(n > 19_000, "exp: only {n}");
    // Balls holding 0 (or negative) have no root or logarithm.
    assert_eq!(Ball::new(1.0, 1.0).sqrt().e, f64::INFINITY);
    assert_eq!(Ball::new(1.0, 1.5).ln().e, f64::INFINITY);
}

#[test]
fn arithmetic_holds_with_ball_and_exact_operands() {
    let mut rng = Rng(0x0a5c_0005);
    for _ in 0..100_000 {
        let (a, b) = (
            rng.uniform(-1.0, 1.0) * scale(&mut rng),
            rng.uniform(-1.0, 1.0) * scale(&mut rng),
        );
        let (wa, wb) = (
            a.abs() * 10f64.powf(rng.uniform(-16.0, -2.0)),
            b.abs() * 10f64.powf(rng.uniform(-16.0, -2.0)),
        );
        let (xs, ys): (Vec<f64>, Vec<f64>) = (0..2)
            .map(|_| {
                (
                    a + wa * rng.uniform(-1.0, 1.0),
                    b + wb * rng.uniform(-1.0, 1.0),
                )
            })
            .unzip();
        let (ba, bb) = (around(a, &xs), around(b, &ys));
        for (x, y) in xs.iter().zip(&ys).map(|(&x, &y)| (x, y)).chain([(a, b)]) {
            for (name, r, fx) in [
                ("+", ba + bb, x + y),
                ("-", ba - bb, x - y),
                ("*", ba * bb, x * y),
                ("/", ba / bb, x / y),
            ] {
                if r.e < f64::INFINITY {
                    assert!(holds(r, fx), "{ba:?} {name} {bb:?} = {r:?} misses {fx:e}");
                }
            }
        }
        // An exact operand: the mixed rules at the centre.
        for (name, r, fx) in [
            ("+", ba + b, a + b),
            ("-", b - ba, b - a),
            ("*", ba * b, a * b),
            ("*", b * ba, a * b),
        ] {
            assert!(holds(r, fx), "{ba:?} {name} {b:e} = {r:?} misses {fx:e}");
        }
    }
}

#[test]
fn comparisons_decide_only_what_holds_for_every_value() {
    let mut rng = Rng(0x0a5c_0006);
    let (mut decided, mut total) = (0, 0);
    for _ in 0..100_000 {
        let s = scale(&mut rng);
        let (a, b) = (s * rng.uniform(-1.0, 1.0), s * rng.uniform(-1.0, 1.0));
        let (ea, eb) = (s * 10f64.powf(rng.uniform(-17.0, 0.0)), s * 1e-16);
        let (x, y) = (Ball::new(a, ea), Ball::new(b, eb));
        // The extreme pairs of values.
        let pairs = [(a - ea, b + eb), (a + ea, b - eb), (a, b)];
        for (rule, holds_at) in [
            (
                ball::lt as fn(Ball, Ball) -> Option<bool>,
                (|p, q| p < q) as fn(f64, f64) -> bool,
            ),
            (ball::le, |p, q| p <= q),
            (ball::gt, |p, q| p > q),
            (ball::ge, |p, q| p >= q),
            (ball::ne, |p, q| p != q),
        ] {
            total += 1;
            if let Some(v) = rule(x, y) {
                decided += 1;
                for (p, q) in pairs {
                    // Strictly inside the balls (the extremes rounded), the relation is `v`.
                    if (p - a).abs() < ea && (q - b).abs() < eb || (p, q) == (a, b) {
                        assert_eq!(holds_at(p, q), v, "{x:?} vs {y:?} at ({p:e}, {q:e})");
                    }
                }
            }
        }
        // Against a constant in [lo, hi]: decided only outside it.
        let (lo, hi) = (b - eb, b + eb);
        if let Some(v) = ball::below(a, lo, hi) {
            assert!(v == (a < lo) && (v || a >= hi));
        }
        if let Some(v) = ball::at_most(a, lo, hi) {
            assert!(v == (a <= lo) && (v || a > hi));
        }
    }
    assert!(decided * 2 > total, "only {decided} of {total} decided");
}
