//! Real algebraic roots: `root_k(p)`, the `k`-th sign change of a polynomial whose
//! coefficients may hold parameters ([`Expr::Root`]).
//!
//! The region generator needs the points where `phi = s_a f' - s_b` **changes sign** (the
//! transition points, Sec. III-B): a root where `phi` touches zero leaves the active corners
//! unchanged, and extra split points are harmless while a missed one is not. For a transition
//! equation of degree >= 3 with symbolic coefficients there is no usable closed form, so the
//! generator names the candidates `root_1(phi), ..., root_n(phi)` and lets the decider fork on
//! whether each lies in the piece's domain.
//!
//! **Semantics.** `root_k(c_0 + c_1 t + ... + c_n t^n)` at a parameter point is the `k`-th
//! smallest real root of odd multiplicity of the polynomial *as evaluated there* (a leading
//! coefficient that vanishes there lowers the degree; the zero or a constant polynomial has
//! none), and **`-infinity` when there are fewer than `k`**. So at every parameter point the
//! finite values among `root_1 .. root_n` are exactly the sign changes of `phi` (a superset
//! in `f64`, where rounding may split a double root into two), in ascending order.
//!
//! **Forms.** Text `root_2(a*t^4 - t)` (the polynomial in `t`, or `t1`, ... when a coefficient
//! holds `t`); LaTeX `\mathrm{root}_{2}\left(...\right)`; Mathematica
//! `cornersRoot[{c0, ..., cn}, k]` and SymPy `corners_root(k, c0, ..., cn)`, each with a helper
//! of the same semantics ([`crate::print::mathematica::ROOT_HELPER`],
//! [`crate::print::sympy::ROOT_HELPER`]); Rust `corners_roots::sign_change_root(&[c0, ..], k)`
//! with the helper module emitted once. JSON (serde, stable): `{"root": {"coeffs": [c0, ...,
//! cn], "index": k}}`, coefficients lowest degree first, `index` from 1. SMT export
//! (`corners verify`) supports numeric roots with rational coefficients (an isolating interval).
//!
//! **Why `-infinity` is sound, and where it flows.**
//! - *Guards.* The first comparison the generator makes with a candidate is against the
//!   domain's lower end (`root - lo > 0`?), or, on a domain unbounded below, against a bound
//!   below every real root ([`Expr::root_lower_bound`]). Where the root does not exist the
//!   difference is `-inf`: the guard `root - lo <= 0` (candidate dropped) holds and its
//!   complement `root - lo >= 0` fails, so the case that keeps the candidate never applies
//!   there. Relations on `-inf` are ordinary IEEE comparisons; no NaN is produced by a
//!   candidate before its existence guard.
//! - *Later guards* (ordering two candidates, the slope at a midpoint) may compare `-inf`
//!   with `-inf` (NaN, so false both ways), but only in cases whose existence guards already
//!   fail at that point, i.e. in conjunctions that are false anyway. The catch-all
//!   `not(any case's guards)` of `corners_region::region::generate` is false wherever some case
//!   applies, and the case that dropped the missing candidate applies; where every case's
//!   guards are false or NaN, the catch-all makes the point unsafe: never a silent "safe".
//! - *Evaluation* ([`Expr::eval`], compiled programs, the Rust export) uses one `f64`
//!   algorithm, [`corners_roots::sign_change_root`]; a coefficient that is not finite
//!   gives NaN (every relation on it false).
//! - *Interval evaluation* ([`Expr::eval_interval`]) is a verified enclosure: boxes around the
//!   roots of the midpoint polynomial, each proven to hold exactly one simple root of every
//!   polynomial in the coefficient box (end values of strict opposite signs, derivative free
//!   of zero), and the rest of `[-B, B]` proven root-free; otherwise `None` (no enclosure).
//! - *Sign under assumptions* ([`crate::Assumptions::sign`]) answers from that enclosure with
//!   the symbols' intervals, so in practice "unknown" for symbolic coefficients.
//! - *Substitution and simplification* rebuild the coefficients; [`Expr::root`] folds only a
//!   linear polynomial with a nonzero numeric leading coefficient (`root_1(c0 + c1 t) =
//!   -c0/c1`).
//! - *Derivative*: implicit, `d root / dv = -(sum c_k' r^k) / (sum k c_k r^(k-1))`, defined
//!   where the root is simple.

use crate::expr::{Child, Expr};
use crate::interval::{next_up, Interval};
use corners_roots::sign_change_roots;

/// The largest degree of a root's polynomial that evaluation handles (NaN beyond).
pub const MAX_DEGREE: usize = corners_roots::MAX_DEGREE;

impl Expr {
    /// The canonical `root_index(c0 + c1 t + ...)` (coefficients lowest degree first, free of
    /// the polynomial's variable): trailing zero coefficients dropped, and the root of a
    /// linear polynomial with a nonzero numeric leading coefficient folded to `-c0/c1`.
    ///
    /// ```
    /// use corners_expr::Expr;
    /// let r = Expr::root(vec![Expr::int(-2), Expr::zero(), Expr::one()], 2);
    /// assert_eq!(r.to_string(), "root_2(t^2 - 2)");
    /// assert!((r.eval(&[]).unwrap() - 2f64.sqrt()).abs() < 1e-15);
    /// assert_eq!(Expr::root(vec![Expr::int(-3), Expr::int(2)], 1), Expr::rat(3, 2));
    /// ```
    pub fn root(mut coeffs: Vec<Expr>, index: u32) -> Expr {
        while coeffs.last().is_some_and(Expr::is_zero) {
            coeffs.pop();
        }
        if coeffs.len() == 2 && index == 1 && matches!(coeffs[1], Expr::Num(_)) {
            return -coeffs[0].clone() / coeffs[1].clone();
        }
        Expr::Root { coeffs, index }
    }

    /// `c0 + c1 var + ... + cn var^n`.
    pub fn root_polynomial(coeffs: &[Expr], var: &str) -> Expr {
        Expr::add_all(
            coeffs
                .iter()
                .enumerate()
                .map(|(k, c)| c.clone() * Expr::sym(var).powi(k as i64)),
        )
    }

    /// A name for the polynomial's variable in printed forms: `t`, or `t1`, `t2`, ... when a
    /// coefficient holds `t`.
    pub fn root_variable(coeffs: &[Expr]) -> String {
        let taken = |v: &str| coeffs.iter().any(|c| c.contains_symbol(v));
        if !taken("t") {
            return "t".to_string();
        }
        (1..)
            .map(|k| format!("t{k}"))
            .find(|v| !taken(v))
            .unwrap_or_else(|| "t".to_string())
    }

    /// `-(1 + sum_k |c_k / c_n|)`, below every real root of `c0 + ... + cn t^n` where
    /// `c_n != 0` (Cauchy: `|r| <= max(1, sum |c_k / c_n|)`), so `root > root_lower_bound`
    /// holds exactly where the root exists.
    pub fn root_lower_bound(coeffs: &[Expr]) -> Expr {
        let n = coeffs.len().saturating_sub(1);
        let lead = coeffs.last().cloned().unwrap_or_else(Expr::one);
        -(Expr::one()
            + Expr::add_all(
                coeffs[..n]
                    .iter()
                    .map(|c| (c.clone() / lead.clone()).apply(crate::Func::Abs)),
            ))
    }

    /// The derivative of `root_index(coeffs)` with respect to `var` (implicit
    /// differentiation; undefined where the root is multiple).
    pub(crate) fn root_diff(&self, coeffs: &[Expr], var: &str) -> Expr {
        let r = self.clone();
        let num = Expr::add_all(
            coeffs
                .iter()
                .enumerate()
                .map(|(k, c)| c.diff(var) * r.clone().powi(k as i64)),
        );
        let den = Expr::add_all(
            coeffs
                .iter()
                .enumerate()
                .skip(1)
                .map(|(k, c)| Expr::int(k as i64) * c.clone() * r.clone().powi(k as i64 - 1)),
        );
        -(num / den)
    }
}

/// The `f64` value of `root_index` of the polynomial with coefficients `c`.
pub(crate) fn eval_root(c: &[f64], index: u32) -> f64 {
    corners_roots::sign_change_root(c, index)
}

/// A verified enclosure of `root_index` over every polynomial whose coefficients lie in the
/// boxes `c` (see the module doc); `None` when it cannot be verified.
pub(crate) fn enclose_root(c: &[Interval], index: u32) -> Option<Interval> {
    let minus_inf = Interval::new(f64::NEG_INFINITY, f64::NEG_INFINITY);
    let mut n = c.len();
    while n > 0 && c[n - 1].lo == 0.0 && c[n - 1].hi == 0.0 {
        n -= 1;
    }
    if n <= 1 {
        // A constant (or zero) polynomial has no sign change.
        return minus_inf;
    }
    let c = &c[..n];
    let lead = c[n - 1];
    if n - 1 > MAX_DEGREE || (lead.lo <= 0.0 && lead.hi >= 0.0) {
        return None;
    }
    let mut mid = [0.0; MAX_DEGREE + 1];
    for (m, k) in mid.iter_mut().zip(c) {
        if !(k.lo.is_finite() && k.hi.is_finite()) {
            return None;
        }
        *m = 0.5 * k.lo + 0.5 * k.hi;
    }
    let mut roots = [0.0; MAX_DEGREE];
    let m = sign_change_roots(&mid[..n], &mut roots)?;
    let inf_lead = lead.lo.abs().min(lead.hi.abs());
    let sup = c[..n - 1]
        .iter()
        .map(|k| k.lo.abs().max(k.hi.abs()))
        .fold(0.0, f64::max);
    let bound = next_up(next_up(1.0 + next_up(sup / inf_lead)) * 1.0001);
    if !bound.is_finite() {
        return None;
    }
    let dc: Vec<Interval> = c
        .iter()
        .enumerate()
        .skip(1)
        .map(|(k, ck)| Interval::point(k as f64).and_then(|f| ck.mul(&f)))
        .collect::<Option<_>>()?;
    let strict = |v: Option<Interval>| {
        v.map(|v| {
            if v.lo > 0.0 {
                1
            } else if v.hi < 0.0 {
                -1
            } else {
                0
            }
        })
    };
    let mut boxes: Vec<(f64, f64)> = Vec::with_capacity(m);
    for &r in &roots[..m] {
        let mut w = (r.abs() * 1e-13).max(1e-300);
        let mut found = None;
        for _ in 0..40 {
            let (a, b) = (r - w, r + w);
            let sa = strict(horner(c, Interval::point(a)?));
            let sb = strict(horner(c, Interval::point(b)?));
            let monotone = strict(horner(&dc, Interval::new(a, b)?)).is_some_and(|s| s != 0);
            if monotone && matches!((sa, sb), (Some(x), Some(y)) if x * y == -1) {
                found = Some((a, b));
                break;
            }
            w *= 4.0;
        }
        boxes.push(found?);
    }
    // The rest of [-B, B] holds no root of any member.
    let mut left = -bound;
    for &(a, b) in &boxes {
        if a <= left || !root_free(c, left, a) {
            return None;
        }
        left = b;
    }
    if left >= bound || !root_free(c, left, bound) {
        return None;
    }
    match index as usize {
        k if (1..=m).contains(&k) => Interval::new(boxes[k - 1].0, boxes[k - 1].1),
        _ => minus_inf,
    }
}

/// Whether the interval polynomial `c` provably has no zero on `[a, b]` (bisection, bounded).
fn root_free(c: &[Interval], a: f64, b: f64) -> bool {
    let mut stack = vec![(a, b)];
    let mut budget = 4000usize;
    while let Some((a, b)) = stack.pop() {
        let Some(range) = Interval::new(a, b) else {
            return false;
        };
        match horner(c, range) {
            Some(v) if v.lo > 0.0 || v.hi < 0.0 => continue,
            _ => {}
        }
        budget = budget.saturating_sub(1);
        let m = 0.5 * (a + b);
        if budget == 0 || m <= a || m >= b {
            return false;
        }
        stack.push((a, m));
        stack.push((m, b));
    }
    true
}

/// An enclosure of `c0 + c1 x + ...` over `x` (Horner's rule in interval arithmetic).
fn horner(c: &[Interval], x: Interval) -> Option<Interval> {
    let mut acc = Interval::point(0.0)?;
    for k in c.iter().rev() {
        acc = acc.mul(&x)?.add(k)?;
    }
    Some(acc)
}

impl Expr {
    /// Whether a [`Expr::Root`] occurs in the expression.
    pub fn has_root(&self) -> bool {
        matches!(self, Expr::Root { .. }) || self.children().any(Child::has_root)
    }
}

impl crate::Formula {
    /// Whether a [`Expr::Root`] occurs in the formula.
    pub fn has_root(&self) -> bool {
        self.children().any(Child::has_root)
    }
}

impl Child<'_> {
    fn has_root(self) -> bool {
        match self {
            Child::Expr(e) => e.has_root(),
            Child::Formula(f) => f.has_root(),
        }
    }
}
