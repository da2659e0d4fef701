//! Sample points: a grid, uniform random points, and points at and near the boundary (found by
//! bisection between differently classified points), plus the reference verdicts.

use corners::expr::{Expr, Formula, Rational};

use super::corpus::Case;

/// The `f64` of `q`, as `Expr::eval` converts it.
fn q64(q: &Rational) -> Option<f64> {
    let empty: [(&str, f64); 0] = [];
    Expr::Num(q.clone()).eval(&empty).ok()
}

/// `Formula::eval` at `(x, y)` with the case's parameter values (`None` where it fails).
pub fn eval(case: &Case, x: f64, y: f64) -> Option<bool> {
    let mut env: Vec<(&str, f64)> = case.params.iter().map(|(n, v)| (n.as_str(), *v)).collect();
    env.push(("xo", x));
    env.push(("yo", y));
    case.formula.eval(env.as_slice()).ok()
}

/// The verdict where every value `Formula::eval` computes on its way is finite (a real-valued
/// evaluation, on which every client must agree; infinite where a missing root makes it), else `None`: there the clients' notions of
/// "undefined" (NaN, `Indeterminate`, complex numbers, `zoo`) legitimately differ.
pub fn defined(case: &Case, x: f64, y: f64) -> Option<bool> {
    let env = |name: &str| -> Option<f64> {
        match name {
            "xo" => Some(x),
            "yo" => Some(y),
            n => case.params.iter().find(|(p, _)| p == n).map(|(_, v)| *v),
        }
    };
    formula(&case.formula, &env)
}

fn formula(f: &Formula, env: &dyn Fn(&str) -> Option<f64>) -> Option<bool> {
    Some(match f {
        Formula::True => true,
        Formula::False => false,
        Formula::Rel(a, r, b) => r.holds(expr(a, env)?, expr(b, env)?),
        Formula::And(ps) => {
            for p in ps {
                if !formula(p, env)? {
                    return Some(false);
                }
            }
            true
        }
        Formula::Or(ps) => {
            for p in ps {
                if formula(p, env)? {
                    return Some(true);
                }
            }
            false
        }
        Formula::Not(p) => !formula(p, env)?,
    })
}

/// The value `Expr::eval` computes, with the same operations, if it and every intermediate
/// value are finite.
fn expr(e: &Expr, env: &dyn Fn(&str) -> Option<f64>) -> Option<f64> {
    let v = match e {
        Expr::Num(q) => q64(q)?,
        Expr::Pi => std::f64::consts::PI,
        Expr::Sym(s) => env(s)?,
        Expr::Add(ts) => {
            let mut acc = 0.0;
            for t in ts {
                acc += expr(t, env)?;
            }
            acc
        }
        Expr::Mul(fs) => {
            let mut acc = 1.0;
            for f in fs {
                acc *= expr(f, env)?;
            }
            acc
        }
        Expr::Pow(b, x) => {
            let base = expr(b, env)?;
            match x.as_rational() {
                Some(q) if q.is_integer() => match i32::try_from(&q.to_integer()).ok() {
                    Some(n) => base.powi(n),
                    None => base.powf(q64(q)?),
                },
                Some(q) if *q == Rational::new(1.into(), 2.into()) => base.sqrt(),
                Some(q) if !q.denom().bit(0) => base.powf(q64(q)?),
                Some(q) => {
                    let v = base.abs().powf(q64(q)?);
                    if base < 0.0 && q.numer().bit(0) {
                        -v
                    } else {
                        v
                    }
                }
                None => base.powf(expr(x, env)?),
            }
        }
        Expr::Func(f, a) => f.eval_f64(expr(a, env)?),
        Expr::Piecewise(bs) => {
            let mut found = None;
            for (value, cond) in bs {
                if formula(cond, env)? {
                    found = Some(expr(value, env)?);
                    break;
                }
            }
            found?
        }
        Expr::Root { coeffs, index } => {
            let c = coeffs
                .iter()
                .map(|k| expr(k, env))
                .collect::<Option<Vec<f64>>>()?;
            corners::detect::roots::sign_change_root(&c, *index)
        }
    };
    // A root that does not exist is -inf, and infinities it makes (`root - lo`, `b*root`) are
    // values every client computes alike; NaN (`-inf - -inf`) is not.
    if e.has_root() {
        (!v.is_nan()).then_some(v)
    } else {
        v.is_finite().then_some(v)
    }
}

/// An obstacle position `(xo, yo)`.
pub type Point = (f64, f64);

/// A small deterministic generator (xorshift64*).
pub struct Rng(u64);

impl Rng {
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1)
    }
    /// Uniform in [0, 1).
    pub fn unit(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// `count` uniform points in the case's window.
pub fn uniform(case: &Case, count: usize, seed: u64) -> Vec<(f64, f64)> {
    let [x0, x1, y0, y1] = case.window;
    let mut rng = Rng::new(seed);
    (0..count)
        .map(|_| (x0 + (x1 - x0) * rng.unit(), y0 + (y1 - y0) * rng.unit()))
        .collect()
}

/// A `k` x `k` grid over the window, corners included (exact small numbers: integers and
/// halves land on the lines `xo = yo`, `xo = 2` ... of the formulas).
pub fn grid(case: &Case, k: usize) -> Vec<(f64, f64)> {
    let [x0, x1, y0, y1] = case.window;
    let mut out = Vec::new();
    for i in 0..k {
        for j in 0..k {
            let t = i as f64 / (k - 1) as f64;
            let u = j as f64 / (k - 1) as f64;
            out.push(((x0 + (x1 - x0) * t).round(), (y0 + (y1 - y0) * u).round()));
        }
    }
    out.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    out.dedup();
    out
}

/// Boundary crossings found by bisecting (to the last bit, 64 steps) along segments between
/// consecutive random points whose `classify` verdicts differ. Returns the crossings'
/// two sides `(at, near)`: `at` the last points on either side (within an ulp or so of the
/// boundary), `near` points at relative distances 1e-9 and 1e-7 of the segment on either side,
/// where every client must agree.
pub fn boundary(
    case: &Case,
    wanted: usize,
    seed: u64,
    classify: &dyn Fn(f64, f64) -> Option<bool>,
) -> (Vec<Point>, Vec<Point>) {
    let mut at = Vec::new();
    let mut near = Vec::new();
    let pts = uniform(case, 40 * wanted.max(10), seed);
    for w in pts.windows(2) {
        if at.len() >= 2 * wanted {
            break;
        }
        let ((ax, ay), (bx, by)) = (w[0], w[1]);
        let (Some(va), Some(vb)) = (classify(ax, ay), classify(bx, by)) else {
            continue;
        };
        if va == vb {
            continue;
        }
        let p = |t: f64| (ax + (bx - ax) * t, ay + (by - ay) * t);
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        let mut ok = true;
        for _ in 0..64 {
            let mid = 0.5 * (lo + hi);
            if mid <= lo || mid >= hi {
                break;
            }
            let (mx, my) = p(mid);
            match classify(mx, my) {
                Some(v) if v == va => lo = mid,
                Some(_) => hi = mid,
                None => {
                    ok = false;
                    break;
                }
            }
        }
        if !ok {
            continue;
        }
        at.push(p(lo));
        at.push(p(hi));
        for d in [1e-9, 1e-7] {
            near.push(p((lo - d).max(0.0)));
            near.push(p((hi + d).min(1.0)));
        }
    }
    (at, near)
}

/// Whether `eval`'s verdict changes within 1e-12 of `(x, y)` (in x, y or both): a point exactly
/// at a boundary, where tools may round differently.
pub fn at_boundary(case: &Case, x: f64, y: f64) -> bool {
    let v = eval(case, x, y);
    let d = 1e-12 * (1.0 + x.abs().max(y.abs()));
    [
        (d, 0.0),
        (-d, 0.0),
        (0.0, d),
        (0.0, -d),
        (d, d),
        (-d, -d),
        (d, -d),
        (-d, d),
    ]
    .iter()
    .any(|&(dx, dy)| eval(case, x + dx, y + dy) != v)
}
