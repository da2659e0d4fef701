//! Transition points by closed-form inversion of one transcendental kernel (issue #6).
//!
//! Strategy 3 of [`crate::transition`]: the piece's variable `t` occurs in
//! `phi = s_a f'(t) - s_b` only through one *kernel* `z = h(L)`, with `h` one of
//! `sin cos tan exp log` and `L = beta t + gamma` linear in `t` (`beta`, `gamma` free of `t`).
//! Then `z^m phi = P(z)` for some `m >= 0` (`m > 0` where `phi` holds negative powers of the
//! kernel, as `tan' = cos^-2` gives) and a polynomial `P` of degree at most 2 whose
//! coefficients are free of `t`. Before matching, `sin(L)^p cos(L)^-p` is read as `tan(L)^p`
//! (the slope of `log(cos(L))`) and `sin(L) cos(L)` as `sin(2 L)/2` (the slope of `sin(L)^2`).
//!
//! Soundness (no sign change of `phi` is missed):
//! 1. `phi` is continuous wherever it is defined, so on the domain it changes sign only where it
//!    vanishes or where it is undefined. It is undefined only at poles: of `tan` (`cos(L) = 0`)
//!    and, when `m > 0`, at `z = 0`. A pole inside the domain makes `f'` unbounded there, so the
//!    piece itself is undefined: generation fails with an error naming the piece.
//! 2. Away from poles, `phi = 0` iff `P(h(L)) = 0` iff `h(L) = r` for a real root `r` of `P`
//!    (`P` identically zero: `phi = 0` on the whole piece, no sign change). The roots come from
//!    the exact linear or quadratic formula; a double root is kept (an extra split point is
//!    harmless).
//! 3. `h(L) = r` is solved in closed form (the math comment at each `h` below), with the
//!    condition for a solution to exist decided by the [`Decider`] (forking into closed
//!    guards when the assumptions do not decide it). On the boundary of such a guard (`r = +-1`
//!    for `sin` and `cos`) the solutions are tangencies: `h(L) - r` touches zero at an extremum
//!    of `h` without changing sign, so both neighbouring cases are exact there. (For a root `r`
//!    of a quadratic `P` likewise: `z = h(L)` stays on one side of `r = +-1`, so `P(z)` keeps
//!    its sign. For `exp(L) = r` at the boundary `r = 0` only the case `r <= 0`, no root, is
//!    exact: the other one's `log(r)` is undefined there, a parameter set of measure zero
//!    that arises only when the sign of `r` is itself undecided, never in the examples.)
//! 4. The periodic solutions `L = c + p k` (`k` integer) are enumerated for every `k` whose
//!    member can reach the enclosure of `L` over the domain, from an enclosure of `c` (so
//!    `acos(w)` in `[0, pi]`, narrowed by what the facts bound `w` by). A periodic `h` on an
//!    unbounded domain (or one whose ends the facts cannot bound) is unsupported: infinitely
//!    many candidates.
//! 5. A candidate is dropped here only if the facts prove it outside the open domain; the rest
//!    go to the domain check of [`crate::transition`], which forks where it cannot decide.
//!    Extra candidates cost split points, never exactness.

use crate::decide::Decider;
use crate::trajectory::LocalPiece;
use crate::transition::{inside, quadratic_roots};
use crate::RegionError;
use corners_expr::{Expr, Func};
use std::cmp::Ordering;
use std::f64::consts::{FRAC_PI_2, PI};

/// The symbol standing for the kernel in `P` (not a possible parameter name: `#` starts a
/// comment in the spec language).
const Z: &str = "#z";

/// The most periodic candidates one family may give before the piece is rejected.
const MAX_CANDIDATES: f64 = 4096.0;

/// The kernel `h(beta t + gamma)` of a transition equation.
#[derive(Clone, Debug, PartialEq)]
pub struct Kernel {
    /// The function `h`.
    pub h: Func,
    /// `beta`, the coefficient of `t` in the argument (free of `t`).
    pub beta: Expr,
    /// `gamma`, the rest of the argument (free of `t`).
    pub gamma: Expr,
    /// The whole subterm `h(L)`, as it occurs in `phi`.
    pub term: Expr,
}

/// `phi` as `z^-m P(z)` in its kernel `z`.
#[derive(Clone, Debug, PartialEq)]
pub struct KernelForm {
    /// The kernel.
    pub kernel: Kernel,
    /// The power of `z` that clears negative powers of the kernel from `phi`.
    pub m: u32,
    /// The coefficients of `P`, lowest degree first (free of `t`), at most three.
    pub coefficients: Vec<Expr>,
}

/// The parameters where `phi` may change sign, or `None` when `phi` is not of the kernel form.
///
/// Every sign change of `phi` strictly inside the domain is among the returned candidates (see
/// the module documentation); a candidate may lie outside the domain or be a tangency.
pub fn kernel_roots(
    piece: &LocalPiece,
    phi: &Expr,
    d: &mut Decider,
) -> Result<Option<Vec<Expr>>, RegionError> {
    let var = piece.var.name();
    let Some(form) = kernel_form(phi, var) else {
        return Ok(None);
    };
    let k = &form.kernel;
    // L constant: phi does not depend on t, so it changes sign nowhere.
    if d.sign(&k.beta)? == Ordering::Equal {
        return Ok(Some(Vec::new()));
    }
    // A numeric piece over thousands of periods: listing them is no better than the
    // sign-change isolation of strategy 4, which handled it before.
    if piece.is_numeric() && matches!(k.h, Func::Sin | Func::Cos | Func::Tan) {
        if let Ok((lo, hi)) = argument_range(piece, k, d) {
            if (hi - lo) / PI > MAX_CANDIDATES / 2.0 {
                return Ok(None);
            }
        }
    }
    check_poles(piece, &form, d)?;
    let mut c = form.coefficients.clone();
    while let Some(lead) = c.last() {
        if d.sign(lead)? != Ordering::Equal {
            break;
        }
        c.pop();
    }
    // The values r of the kernel where P vanishes, each as a fraction (num, den), den != 0.
    let values: Vec<(Expr, Expr)> = match c.len() {
        // P a nonzero constant (no root) or identically zero (phi = 0 on the piece).
        0 | 1 => Vec::new(),
        2 => vec![(d.simplify(-c[0].clone()), c[1].clone())],
        _ => quadratic_roots(&c[0], &c[1], &c[2], d)?
            .into_iter()
            .map(|r| (r, Expr::one()))
            .collect(),
    };
    let mut out = Vec::new();
    for (num, den) in values {
        for family in solve(k.h, &num, &den, d)? {
            out.extend(members(piece, k, &family, d)?);
        }
    }
    Ok(Some(out))
}

/// `phi` in the kernel form, if it has one.
pub fn kernel_form(phi: &Expr, var: &str) -> Option<KernelForm> {
    let phi = &tangents(phi);
    let mut found = None;
    if !find_kernel(phi, var, &mut found) {
        return None;
    }
    let kernel = found?;
    let in_z = replace(phi, &kernel.term, &Expr::sym(Z));
    if in_z.contains_symbol(var) {
        return None;
    }
    for m in 0..=4u32 {
        let cleared = (in_z.clone() * Expr::sym(Z).powi(i64::from(m))).expand();
        let Some(mut coefficients) = cleared.as_polynomial(Z) else {
            continue;
        };
        if coefficients.len() > 3 || coefficients.iter().any(|c| c.contains_symbol(Z)) {
            return None;
        }
        // A factor z of P cancels one negative power: z^-m P = z^-(m-1) (P / z).
        let mut m = m;
        while m > 0 && coefficients.len() > 1 && coefficients[0].is_zero() {
            coefficients.remove(0);
            m -= 1;
        }
        return Some(KernelForm {
            kernel,
            m,
            coefficients,
        });
    }
    None
}

/// Record in `found` the one kernel through which `var` occurs in `e`; `false` when `var`
/// occurs otherwise (bare, under another function, in an exponent) or in two kernels.
fn find_kernel(e: &Expr, var: &str, found: &mut Option<Kernel>) -> bool {
    if !e.contains_symbol(var) {
        return true;
    }
    match e {
        Expr::Add(ts) | Expr::Mul(ts) => ts.iter().all(|t| find_kernel(t, var, found)),
        Expr::Pow(b, x) => !x.contains_symbol(var) && find_kernel(b, var, found),
        Expr::Func(h @ (Func::Sin | Func::Cos | Func::Tan | Func::Exp | Func::Log), arg) => {
            let Some(c) = arg.as_polynomial(var) else {
                return false;
            };
            if c.len() != 2 || c.iter().any(|k| k.contains_symbol(var)) {
                return false;
            }
            match found {
                Some(k) => k.term == *e,
                None => {
                    *found = Some(Kernel {
                        h: *h,
                        beta: c[1].clone(),
                        gamma: c[0].clone(),
                        term: e.clone(),
                    });
                    true
                }
            }
        }
        _ => false,
    }
}

/// `e` with `sin(L)^p cos(L)^-p` written `tan(L)^p` (`log(cos(u))' = -sin(u)/cos(u)`) and
/// `sin(L) cos(L)` written `sin(2 L)/2` (`(sin(u)^2)' = 2 sin(u) cos(u)`) in every product, so
/// that `L` occurs in one kernel.
fn tangents(e: &Expr) -> Expr {
    match e {
        Expr::Num(_) | Expr::Pi | Expr::Sym(_) => e.clone(),
        Expr::Add(ts) => Expr::add_all(ts.iter().map(tangents)),
        Expr::Mul(fs) => {
            let mut fs: Vec<Expr> = fs.iter().map(tangents).collect();
            let split = |f: &Expr| match f {
                Expr::Func(h, a) => Some((*h, (**a).clone(), Expr::one())),
                Expr::Pow(b, x) => match &**b {
                    Expr::Func(h, a) => Some((*h, (**a).clone(), (**x).clone())),
                    _ => None,
                },
                _ => None,
            };
            'pairs: for i in 0..fs.len() {
                let Some((Func::Sin, l, p)) = split(&fs[i]) else {
                    continue;
                };
                for j in 0..fs.len() {
                    if let Some((Func::Cos, l2, q)) = split(&fs[j]) {
                        if l2 == l && (p.clone() + q.clone()).is_zero() {
                            // sin(L)^p / cos(L)^p = tan(L)^p.
                            fs[i] = Expr::pow(l.apply(Func::Tan), p);
                            fs[j] = Expr::one();
                            continue 'pairs;
                        }
                        if l2 == l && p.is_one() && q.is_one() {
                            // sin(L) cos(L) = sin(2 L) / 2 (the slope of sin(L)^2).
                            fs[i] = (Expr::int(2) * l).apply(Func::Sin) / Expr::int(2);
                            fs[j] = Expr::one();
                            continue 'pairs;
                        }
                    }
                }
            }
            Expr::mul_all(fs)
        }
        Expr::Pow(b, x) => Expr::pow(tangents(b), tangents(x)),
        Expr::Func(f, a) => Expr::func(*f, tangents(a)),
        Expr::Piecewise(_) | Expr::Root { .. } => e.clone(),
    }
}

/// `e` with every occurrence of the subterm `from` replaced by `to`, rebuilt canonically.
fn replace(e: &Expr, from: &Expr, to: &Expr) -> Expr {
    if e == from {
        return to.clone();
    }
    match e {
        Expr::Num(_) | Expr::Pi | Expr::Sym(_) => e.clone(),
        Expr::Add(ts) => Expr::add_all(ts.iter().map(|t| replace(t, from, to))),
        Expr::Mul(fs) => Expr::mul_all(fs.iter().map(|f| replace(f, from, to))),
        Expr::Pow(b, x) => Expr::pow(replace(b, from, to), replace(x, from, to)),
        Expr::Func(f, a) => Expr::func(*f, replace(a, from, to)),
        Expr::Piecewise(bs) => {
            Expr::piecewise(bs.iter().map(|(v, c)| (replace(v, from, to), c.clone())))
        }
        Expr::Root { coeffs, index } => Expr::root(
            coeffs.iter().map(|c| replace(c, from, to)).collect(),
            *index,
        ),
    }
}

/// Solutions of `h(L) = r` in `L`: `L = c + p k` for every integer `k` (`p = None`: only `c`).
#[derive(Clone, Debug, PartialEq)]
pub struct Family {
    /// The base solution.
    pub c: Expr,
    /// A numeric enclosure `[lo, hi]` of `c`.
    pub c_range: (f64, f64),
    /// The period, for a periodic `h`.
    pub period: Option<(Expr, f64)>,
}

impl Family {
    /// The solutions `c + k·p` (`k` an integer, `p` the `period`), `c` within `c_range`.
    fn periodic(c: Expr, c_range: (f64, f64), period: (Expr, f64)) -> Family {
        Family {
            c,
            c_range,
            period: Some(period),
        }
    }

    /// The one solution `c` (enclosed by the whole line).
    fn single(c: Expr) -> Family {
        Family {
            c,
            c_range: (f64::NEG_INFINITY, f64::INFINITY),
            period: None,
        }
    }
}

/// The enclosure of `g(w)` for `w` in `[lo, hi]`: `(g(lo), g(hi))` for an increasing `g`,
/// `(g(hi), g(lo))` for a `decreasing` one, or `whole` (g's range) unless `lo <= hi`.
fn image(
    (lo, hi): (f64, f64),
    g: fn(f64) -> f64,
    decreasing: bool,
    whole: (f64, f64),
) -> (f64, f64) {
    match (lo <= hi, decreasing) {
        (true, false) => (g(lo), g(hi)),
        (true, true) => (g(hi), g(lo)),
        // Empty, or NaN ends.
        (false, _) => whole,
    }
}

/// The solution families of `h(L) = num / den` (`den != 0`), under the existence condition
/// decided by `d`.
fn solve(h: Func, num: &Expr, den: &Expr, d: &mut Decider) -> Result<Vec<Family>, RegionError> {
    let w = d.simplify(num.clone() / den.clone());
    let two_pi = (Expr::int(2) * Expr::Pi, 2.0 * PI);
    let pi = (Expr::Pi, PI);
    // What the facts bound w by, within [lo, hi].
    let enclosed = |d: &Decider, lo: f64, hi: f64| {
        d.facts()
            .enclosure(&w)
            .map_or((lo, hi), |iv| (iv.lo.max(lo), iv.hi.min(hi)))
    };
    Ok(match h {
        Func::Sin => {
            if !in_unit_range(num, den, d)? {
                return Ok(Vec::new());
            }
            // sin(L) = w, |w| <= 1  <=>  L = asin(w) + 2 pi k  or  L = pi - asin(w) + 2 pi k,
            // asin(w) in [-pi/2, pi/2] (increasing in w).
            let (a_lo, a_hi) = image(
                enclosed(d, -1.0, 1.0),
                f64::asin,
                false,
                (-FRAC_PI_2, FRAC_PI_2),
            );
            let asin = d.simplify(w.clone().apply(Func::Asin));
            vec![
                Family::periodic(asin.clone(), (a_lo, a_hi), two_pi.clone()),
                Family::periodic(d.simplify(Expr::Pi - asin), (PI - a_hi, PI - a_lo), two_pi),
            ]
        }
        Func::Cos => {
            if !in_unit_range(num, den, d)? {
                return Ok(Vec::new());
            }
            // cos(L) = w, |w| <= 1  <=>  L = +-acos(w) + 2 pi k, acos(w) in [0, pi]
            // (decreasing in w).
            let (a_lo, a_hi) = image(enclosed(d, -1.0, 1.0), f64::acos, true, (0.0, PI));
            let acos = d.simplify(w.clone().apply(Func::Acos));
            vec![
                Family::periodic(acos.clone(), (a_lo, a_hi), two_pi.clone()),
                Family::periodic(d.simplify(-acos), (-a_hi, -a_lo), two_pi),
            ]
        }
        Func::Tan => {
            // tan(L) = w  <=>  L = atan(w) + pi k, atan(w) in (-pi/2, pi/2), for every real w.
            let all = enclosed(d, f64::NEG_INFINITY, f64::INFINITY);
            let range = image(all, f64::atan, false, (-FRAC_PI_2, FRAC_PI_2));
            vec![Family::periodic(
                d.simplify(w.clone().apply(Func::Atan)),
                range,
                pi,
            )]
        }
        Func::Exp => {
            // exp(L) = w  <=>  L = log(w), for w > 0 only (num and den of one sign).
            let sn = d.sign(num)?;
            let sd = d.sign(den)?;
            if sn == Ordering::Equal || sn != sd {
                return Ok(Vec::new());
            }
            vec![Family::single(d.simplify(w.clone().apply(Func::Log)))]
        }
        Func::Log => {
            // log(L) = w  <=>  L = exp(w), for every real w.
            vec![Family::single(d.simplify(w.clone().apply(Func::Exp)))]
        }
        // `find_kernel` admits no other function.
        _ => Vec::new(),
    })
}

/// Whether `-1 <= num / den <= 1`, i.e. `num^2 <= den^2` (`den != 0`); equality, `w = +-1`,
/// is a tangency and counts as inside (harmless).
///
/// Where the facts give the signs of `num` and `den`, the question is `|num| <= |den|` with the
/// absolute values written out: linear when they are, so a guard such as `a >= sqrt(3)` bounds
/// the parameter for every later question.
fn in_unit_range(num: &Expr, den: &Expr, d: &mut Decider) -> Result<bool, RegionError> {
    let abs = |e: &Expr, d: &Decider| {
        let s = d.facts().sign(e);
        if s.is_nonnegative() {
            Some(e.clone())
        } else if s.is_nonpositive() {
            Some(d.simplify(-e.clone()))
        } else {
            None
        }
    };
    let (a, b) = match (abs(num, d), abs(den, d)) {
        (Some(a), Some(b)) => (a, b),
        _ => (num.clone().powi(2).expand(), den.clone().powi(2).expand()),
    };
    Ok(d.cmp(&a, &b)? != Ordering::Greater)
}

/// The parameters `t = (c + p k - gamma) / beta` of the family's members that may lie in the
/// open domain.
fn members(
    piece: &LocalPiece,
    k: &Kernel,
    family: &Family,
    d: &mut Decider,
) -> Result<Vec<Expr>, RegionError> {
    let at = |l: Expr, d: &Decider| d.simplify((l - k.gamma.clone()) / k.beta.clone());
    let Some((p, p_f64)) = &family.period else {
        let t = at(family.c.clone(), d);
        return Ok(if surely_outside(piece, &t, d) {
            Vec::new()
        } else {
            vec![t]
        });
    };
    let (l_lo, l_hi) = argument_range(piece, k, d)?;
    // c + p k in [l_lo, l_hi] with c in [c_lo, c_hi] needs k in
    // [(l_lo - c_hi) / p, (l_hi - c_lo) / p]; widened against rounding.
    let (c_lo, c_hi) = family.c_range;
    let q_lo = (l_lo - c_hi) / p_f64;
    let q_hi = (l_hi - c_lo) / p_f64;
    let k_lo = (q_lo - 1e-9 * (1.0 + q_lo.abs())).floor();
    let k_hi = (q_hi + 1e-9 * (1.0 + q_hi.abs())).ceil();
    if !(k_lo.is_finite() && k_hi.is_finite()) || k_hi - k_lo > MAX_CANDIDATES {
        return Err(RegionError::Unsupported(format!(
            "piece {}: `{}` has too many transition points on its domain to list",
            piece.index + 1,
            piece.f
        )));
    }
    let mut out = Vec::new();
    let mut j = k_lo;
    while j <= k_hi {
        // Exact: |j| <= 2^53 here.
        let shift = Expr::int(j as i64) * p.clone();
        let t = at(family.c.clone() + shift, d);
        if !surely_outside(piece, &t, d) {
            out.push(t);
        }
        j += 1.0;
    }
    Ok(out)
}

/// An enclosure of `L = beta t + gamma` over the domain; a periodic kernel needs it bounded.
fn argument_range(piece: &LocalPiece, k: &Kernel, d: &Decider) -> Result<(f64, f64), RegionError> {
    let unbounded = || {
        RegionError::Unsupported(format!(
            "piece {}: `{}` is periodic in its variable and may have infinitely many \
             transition points on this domain; bound the domain (with ends the assumptions \
             bound)",
            piece.index + 1,
            piece.f
        ))
    };
    let (Some(lo), Some(hi)) = (&piece.lo, &piece.hi) else {
        return Err(unbounded());
    };
    let mut range = (f64::INFINITY, f64::NEG_INFINITY);
    for end in [lo, hi] {
        let l = d.simplify(k.beta.clone() * end.clone() + k.gamma.clone());
        let iv = d.facts().enclosure(&l).ok_or_else(unbounded)?;
        if !(iv.lo.is_finite() && iv.hi.is_finite()) {
            return Err(unbounded());
        }
        range = (range.0.min(iv.lo), range.1.max(iv.hi));
    }
    Ok(range)
}

/// Whether the facts prove `t <= lo` or `t >= hi` (so `t` is no interior point), without
/// forking.
fn surely_outside(piece: &LocalPiece, t: &Expr, d: &Decider) -> bool {
    let facts = d.facts();
    let below = piece.lo.as_ref().is_some_and(|lo| {
        facts
            .sign(&d.simplify(t.clone() - lo.clone()))
            .is_nonpositive()
    });
    let above = piece.hi.as_ref().is_some_and(|hi| {
        facts
            .sign(&d.simplify(t.clone() - hi.clone()))
            .is_nonnegative()
    });
    below || above
}

/// Fail when `phi` has a pole strictly inside the domain (the piece is undefined there).
fn check_poles(piece: &LocalPiece, form: &KernelForm, d: &mut Decider) -> Result<(), RegionError> {
    let k = &form.kernel;
    let pi = Some((Expr::Pi, PI));
    let half_pi = Expr::Pi / Expr::int(2);
    let mut poles = Vec::new();
    if k.h == Func::Tan {
        // tan(L) is undefined where cos(L) = 0: L = pi/2 + pi k.
        poles.push(Family {
            c: half_pi.clone(),
            c_range: (FRAC_PI_2, FRAC_PI_2),
            period: pi.clone(),
        });
    }
    if form.m > 0 {
        // z^-m is undefined where the kernel vanishes: sin(L) = 0 and tan(L) = 0 at L = pi k,
        // cos(L) = 0 at L = pi/2 + pi k, log(L) = 0 at L = 1; exp never vanishes.
        match k.h {
            Func::Sin | Func::Tan => poles.push(Family {
                c: Expr::zero(),
                c_range: (0.0, 0.0),
                period: pi.clone(),
            }),
            Func::Cos => poles.push(Family {
                c: half_pi,
                c_range: (FRAC_PI_2, FRAC_PI_2),
                period: pi,
            }),
            Func::Log => poles.push(Family {
                c: Expr::one(),
                c_range: (1.0, 1.0),
                period: None,
            }),
            _ => {}
        }
    }
    for family in &poles {
        for t in members(piece, k, family, d)? {
            if inside(piece, &t, d)? {
                return Err(RegionError::Unsupported(format!(
                    "piece {}: the slope of `{}` has a pole at {} = {t}, inside its domain \
                     (the piece is undefined there)",
                    piece.index + 1,
                    piece.f,
                    piece.var.name()
                )));
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests;
