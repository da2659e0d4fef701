//! Sample parameter points that satisfy the declared assumptions: witnesses of feasible cases.
//!
//! A case of a symbolic generation is kept only if some sample point satisfies its guards
//! ([`crate::decide`]); this prunes the orderings the assumptions rule out but the sign engine
//! cannot refute. Cases left without a witness are covered by a conservative catch-all in
//! [`crate::region::generate`] (unsafe everywhere outside every kept case's guards), so a
//! feasible case that sampling misses can cost false alarms, never a missed detection.

use corners_expr::{Expr, Formula, Rel};
use corners_lang::Param;

/// How many admissible points to draw.
const POOL: usize = 3000;
/// How many draws to try for them.
const TRIES: usize = 200_000;

/// Admissible parameter points, each a value per parameter in declaration order.
#[derive(Clone, Debug, Default)]
pub struct Pool {
    /// Parameter names.
    pub names: Vec<String>,
    /// The points.
    pub points: Vec<Vec<f64>>,
}

impl Pool {
    /// Draw admissible points for `params` (deterministic: a fixed seed).
    pub fn sample(params: &[Param]) -> Pool {
        let names: Vec<String> = params.iter().map(|p| p.name.clone()).collect();
        // Each parameter's symbol, made once (not once per draw).
        let symbols: Vec<Expr> = names.iter().map(|n| Expr::sym(n)).collect();
        let mut rng = XorShift(0x9e37_79b9_7f4a_7c15);
        let mut points = Vec::new();
        // The values drawn so far in this try, by name: one buffer for all the tries, whose
        // prefix `env[..i]` is what the bounds of parameter `i` may use.
        let mut env: Vec<(&str, f64)> = Vec::with_capacity(params.len());
        for _ in 0..TRIES {
            if points.len() >= POOL {
                break;
            }
            env.clear();
            let mut ok = true;
            for ((p, name), me) in params.iter().zip(&names).zip(&symbols) {
                let (lo, hi) = bounds(p, me, &env);
                env.push((name, draw(&mut rng, lo, hi)));
                if !p.assumptions.iter().all(|a| holds(a, &env, 0.0)) {
                    ok = false;
                    break;
                }
            }
            if ok {
                points.push(env.iter().map(|&(_, v)| v).collect());
            }
        }
        Pool { names, points }
    }

    /// The environment of point `k`.
    pub fn env(&self, k: usize) -> Vec<(&str, f64)> {
        self.names
            .iter()
            .map(String::as_str)
            .zip(self.points[k].iter().copied())
            .collect()
    }
}

/// Whether `f` holds at `env`, with relations relaxed by `slack` (relative).
pub fn holds(f: &Formula, env: &[(&str, f64)], slack: f64) -> bool {
    match f {
        Formula::True => true,
        Formula::False => false,
        Formula::Rel(a, r, b) => {
            let (Ok(x), Ok(y)) = (a.eval(env), b.eval(env)) else {
                return false;
            };
            if x.is_nan() || y.is_nan() {
                return false;
            }
            if x.is_infinite() || y.is_infinite() {
                // A root that does not exist at this point is -inf (corners_expr::root): the
                // IEEE comparison is its meaning (`root - lo <= 0` holds, `>= 0` does not).
                return r.holds(x, y);
            }
            if slack == 0.0 {
                return r.holds(x, y);
            }
            // Relaxed: strict and non-strict alike, within the slack.
            let tol = slack * (1.0 + x.abs().max(y.abs()));
            match r {
                Rel::Lt | Rel::Le => x <= y + tol,
                Rel::Gt | Rel::Ge => x + tol >= y,
                Rel::Eq => (x - y).abs() <= tol,
                Rel::Ne => true,
            }
        }
        Formula::And(ps) => ps.iter().all(|p| holds(p, env, slack)),
        Formula::Or(ps) => ps.iter().any(|p| holds(p, env, slack)),
        Formula::Not(p) => !holds(p, env, 0.0),
    }
}

/// Numeric bounds on `p` (whose symbol is `me`) from its assumptions `p REL e` / `e REL p`
/// (e in earlier parameters).
fn bounds(p: &Param, me: &Expr, env: &[(&str, f64)]) -> (f64, f64) {
    let (mut lo, mut hi) = (f64::NEG_INFINITY, f64::INFINITY);
    for a in &p.assumptions {
        let Some((rel, other)) = a.relation_of(me) else {
            continue;
        };
        let Ok(v) = other.eval(env) else { continue };
        if !v.is_finite() {
            continue;
        }
        match rel {
            Rel::Gt | Rel::Ge => lo = lo.max(v),
            Rel::Lt | Rel::Le => hi = hi.min(v),
            Rel::Eq => {
                lo = v;
                hi = v;
            }
            Rel::Ne => {}
        }
    }
    (lo, hi)
}

/// A value in `[lo, hi]`: uniform when bounded, log-uniform over six decades past one bound.
fn draw(rng: &mut XorShift, lo: f64, hi: f64) -> f64 {
    let (u, w) = (rng.next(), rng.next());
    let spread = || 10f64.powf(-3.0 + 6.0 * w);
    match (lo.is_finite(), hi.is_finite()) {
        (true, true) => lo + (hi - lo) * u,
        (true, false) => lo + spread() * lo.abs().max(1.0) * if u < 0.5 { 0.1 } else { 1.0 },
        (false, true) => hi - spread() * hi.abs().max(1.0) * if u < 0.5 { 0.1 } else { 1.0 },
        (false, false) => 20.0 * u - 10.0,
    }
}

/// A small deterministic generator (xorshift64*).
#[derive(Clone, Debug)]
struct XorShift(u64);

impl XorShift {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let x = self.0.wrapping_mul(0x2545_f491_4f6c_dd1d);
        (x >> 11) as f64 / (1u64 << 53) as f64
    }
}
