//! Transition points: where the tangent of a piece turns across a polygon side (Sec. III-B).
//!
//! For a side direction `s = (s_a, s_b)` (local frame) the tangent `(1, f'(t))` is parallel to the
//! side where `phi(t) = s_a f'(t) - s_b = 0`. The active corners switch only where `phi` changes
//! sign: a root where `phi` touches zero without a sign change leaves the closed angular sector,
//! and hence the active corners, unchanged. Extra split points are harmless (the notch at any
//! trajectory point lies inside the unsafe region), so every strategy below may over-report,
//! and none may miss a sign change.
//!
//! Strategies, most exact first:
//! 1. `phi` polynomial: closed form up to degree 2; beyond, exact isolation when its
//!    coefficients are rational, and the real algebraic roots `root_k(phi)`
//!    ([`corners_expr::root`]) when they are symbolic or irrational constants (a hexagon's
//!    `sqrt(3)`); f64 isolation only beyond the root evaluators' degree.
//! 2. `f = A(t) + k sqrt(q(t))`, `A` linear, `q` quadratic (circle arcs): isolate the radical,
//!    square, solve the quadratic exactly, keep roots where `phi` vanishes.
//! 3. Anything else: sign-change isolation on the domain, refined to adjacent floats.

use crate::decide::Decider;
use crate::exact::{approx, enclosure};
use crate::polygon::{Point, Polygon};
use crate::trajectory::LocalPiece;
use crate::RegionError;
use corners_expr::interval::Interval;
use corners_expr::{Expr, Rational};
use num_traits::Zero;
use std::cmp::Ordering;

/// The parameters of the transition points strictly inside the piece's domain, ascending.
pub fn transition_points(
    piece: &LocalPiece,
    polygon: &Polygon,
    d: &mut Decider,
) -> Result<Vec<Expr>, RegionError> {
    let mut found: Vec<Expr> = Vec::new();
    for side in unique_directions(piece, polygon.sides(), d)? {
        for t in side_roots(piece, &side, d)? {
            if inside(piece, &t, d)? {
                found.push(t);
            }
        }
    }
    d.sort_by_key(&mut found, |t| t)?;
    let mut out: Vec<Expr> = Vec::with_capacity(found.len());
    for t in found {
        match out.last() {
            Some(last) if d.equal(last, &t)? => {}
            _ => out.push(t),
        }
    }
    Ok(out)
}

/// Side directions in the local frame, one per direction modulo 180 degrees.
fn unique_directions(
    piece: &LocalPiece,
    sides: &[Point],
    d: &mut Decider,
) -> Result<Vec<Point>, RegionError> {
    let mut out: Vec<Point> = Vec::new();
    // The f64 enclosures of the kept directions: a numeric polygon of N sides makes N^2/2
    // cross products, nearly all far from 0, which interval arithmetic decides alone.
    let mut enclosures: Vec<Option<(Interval, Interval)>> = Vec::new();
    for s in sides {
        let (sa, sb) = piece.local(s);
        let here = enclosure(&sa).zip(enclosure(&sb));
        let mut parallel = false;
        for ((ua, ub), there) in out.iter().zip(&enclosures) {
            if let (Some((xa, xb)), Some((ya, yb))) = (there, &here) {
                let cross = xa.mul(yb).zip(xb.mul(ya)).and_then(|(p, q)| p.sub(&q));
                if cross.is_some_and(|c| c.lo > 0.0 || c.hi < 0.0) {
                    continue;
                }
            }
            let cross = ua.clone() * sb.clone() - ub.clone() * sa.clone();
            if d.sign(&cross)? == Ordering::Equal {
                parallel = true;
                break;
            }
        }
        if !parallel {
            out.push((sa, sb));
            enclosures.push(here);
        }
    }
    Ok(out)
}

/// Whether `t` lies strictly inside the domain.
pub(crate) fn inside(piece: &LocalPiece, t: &Expr, d: &mut Decider) -> Result<bool, RegionError> {
    if let Some(lo) = &piece.lo {
        if d.cmp(t, lo)? != Ordering::Greater {
            return Ok(false);
        }
    }
    if let Some(hi) = &piece.hi {
        if d.cmp(t, hi)? != Ordering::Less {
            return Ok(false);
        }
    }
    Ok(true)
}

/// Candidate parameters where `phi = s_a f' - s_b` changes sign, for one side direction.
fn side_roots(piece: &LocalPiece, side: &Point, d: &mut Decider) -> Result<Vec<Expr>, RegionError> {
    let var = piece.var.name();
    let (sa, sb) = side;
    let phi = d.simplify((sa.clone() * piece.df.clone() - sb.clone()).expand());
    if let Some(coeffs) = coefficients(&phi, var) {
        return polynomial_roots(piece, coeffs, d);
    }
    if let Some(roots) = radical_roots(piece, side, d)? {
        return Ok(roots);
    }
    if let Some(roots) = crate::invert::kernel_roots(piece, &phi, d)? {
        return Ok(roots);
    }
    if !piece.is_numeric() {
        return Err(RegionError::Unsupported(format!(
            "piece {}: the transition points of `{}` with symbolic parameters have no closed \
             form here (polynomial, circle-arc and single-kernel sin|cos|tan|exp|log pieces do); instantiate the parameters with --set",
            piece.index + 1,
            piece.f
        )));
    }
    numeric_sign_changes(piece, &phi)
}

/// The coefficients of `e` as a polynomial in `var` (they may hold parameters).
fn coefficients(e: &Expr, var: &str) -> Option<Vec<Expr>> {
    let coeffs = e.as_polynomial(var)?;
    coeffs
        .iter()
        .all(|c| !c.contains_symbol(var))
        .then_some(coeffs)
}

/// Real roots of the polynomial with these coefficients, lowest degree first.
fn polynomial_roots(
    piece: &LocalPiece,
    mut c: Vec<Expr>,
    d: &mut Decider,
) -> Result<Vec<Expr>, RegionError> {
    while let Some(k) = c.last() {
        if d.sign(k)? != Ordering::Equal {
            break;
        }
        c.pop();
    }
    Ok(match c.len() {
        0 | 1 => Vec::new(),
        2 => vec![d.simplify(-c[0].clone() / c[1].clone())],
        3 => quadratic_roots(&c[0], &c[1], &c[2], d)?,
        _ if !c.iter().all(Expr::is_constant) => symbolic_roots(piece, c, d)?,
        // Rational coefficients up to the root evaluators' degree: exact isolation (Sturm);
        // each sign change is a rational or a real algebraic root, exactly (crate::isolate),
        // never a rounded float. Beyond it (a Sturm chain of degree 2000 takes minutes) the
        // sign changes are isolated in f64 intervals as before.
        _ if c.len() - 1 <= corners_expr::root::MAX_DEGREE
            && c.iter().all(|k| k.as_rational().is_some()) =>
        {
            let p: Vec<Rational> = c.iter().filter_map(|k| k.as_rational().cloned()).collect();
            let roots = corners_expr::isolate::odd_roots(&p);
            match roots
                .iter()
                .map(|r| corners_expr::isolate::root_expr(&p, r))
                .collect::<Option<Vec<_>>>()
            {
                Some(exact) => exact,
                None => float_roots(piece, &c)?,
            }
        }
        // Constant but irrational coefficients (a `sqrt(3)` of a hexagon side) up to the
        // evaluators' degree: the exact real algebraic roots `root_k(phi)`, as for symbolic
        // coefficients, never a rounded float.
        _ if c.len() - 1 <= corners_expr::root::MAX_DEGREE => symbolic_roots(piece, c, d)?,
        _ => float_roots(piece, &c)?,
    })
}

/// Sign changes of the constant polynomial `c` by `f64` interval isolation: for coefficients
/// that are not all rational, or an exact root of degree beyond the evaluators' limit.
fn float_roots(piece: &LocalPiece, c: &[Expr]) -> Result<Vec<Expr>, RegionError> {
    // Sign-change isolation on a bounded window holding every real root.
    let bound = cauchy_bound(c);
    let phi = Expr::add_all(
        c.iter()
            .enumerate()
            .map(|(k, ck)| ck.clone() * Expr::sym(piece.var.name()).powi(k as i64)),
    );
    let (lo, hi) = piece.approx_domain();
    sign_changes_on(piece, &phi, lo.max(-bound), hi.min(bound))
}

/// Degree >= 3 with symbolic coefficients: the candidates `root_1(phi), ..., root_n(phi)`
/// ([`Expr::Root`]: the k-th sign change of `phi`, `-inf` where there are fewer).
///
/// At every parameter point the finite candidates are exactly the sign changes of `phi`, so
/// keeping those inside the domain (the decider forks on `lo < root_k`, see
/// [`corners_expr::root`]) misses none. The first comparison of a candidate must tell
/// "exists" from "-inf": on a domain bounded below `inside` makes it (`root_k - lo > 0`);
/// unbounded below, it is `root_k > -(1 + sum |c_i / c_n|)` (Cauchy's bound, below every real
/// root), made here.
fn symbolic_roots(
    piece: &LocalPiece,
    c: Vec<Expr>,
    d: &mut Decider,
) -> Result<Vec<Expr>, RegionError> {
    let degree = c.len() - 1;
    if degree > corners_expr::root::MAX_DEGREE {
        return Err(RegionError::Unsupported(format!(
            "piece {}: a transition equation of degree {degree} with symbolic coefficients (at \
             most {} is supported); instantiate the parameters with --set",
            piece.index + 1,
            corners_expr::root::MAX_DEGREE
        )));
    }
    let bound = d.simplify(Expr::root_lower_bound(&c));
    let mut out = Vec::with_capacity(degree);
    for k in 1..=degree as u32 {
        let r = Expr::root(c.clone(), k);
        if piece.lo.is_none() && d.cmp(&r, &bound)? != Ordering::Greater {
            continue;
        }
        out.push(r);
    }
    Ok(out)
}

/// `1 + max |c_k / c_n|`: every real root lies in `[-bound, bound]`.
fn cauchy_bound(c: &[Expr]) -> f64 {
    let lead = approx(&c[c.len() - 1]).abs();
    1.0 + c[..c.len() - 1]
        .iter()
        .map(|k| approx(k).abs() / lead)
        .fold(0.0, f64::max)
        * (1.0 + 1e-9)
}

/// Roots of `c0 + c1 t + c2 t^2` (`c2 != 0`), exact. A double root is kept: it is no sign
/// change of a polynomial `phi`, but squaring the radical equation of strategy 2 turns simple
/// roots into double ones (and an extra split point is harmless).
pub(crate) fn quadratic_roots(
    c0: &Expr,
    c1: &Expr,
    c2: &Expr,
    d: &mut Decider,
) -> Result<Vec<Expr>, RegionError> {
    // Monic first (t^2 + p t + q): parameters common to the coefficients cancel, so radicals
    // such as sqrt(R^2 r^4) never appear.
    let p = d.simplify((c1.clone() / c2.clone()).expand());
    let q = d.simplify((c0.clone() / c2.clone()).expand());
    let half = d.simplify(-p / Expr::int(2));
    let disc = d.simplify((half.clone().powi(2) - q).expand());
    Ok(match d.sign(&disc)? {
        Ordering::Less => Vec::new(),
        Ordering::Equal => vec![half],
        Ordering::Greater => {
            let r = d.simplify(disc.sqrt());
            vec![d.simplify(half.clone() - r.clone()), d.simplify(half + r)]
        }
    })
}

/// Strategy 2: `f = A + k sqrt(q)` with `A` of degree <= 1 and `q` of degree <= 2 in `t`.
///
/// `phi = s_a (c1 + k q' / (2 sqrt q)) - s_b = 0` iff `s_a k q' = 2 (s_b - s_a c1) sqrt q`:
/// squared, `(s_a k q')^2 - 4 (s_b - s_a c1)^2 q = 0`, of degree <= 2; a root of the square is
/// kept when `q > 0` there and both sides of the unsquared equation have the same sign.
fn radical_roots(
    piece: &LocalPiece,
    side: &Point,
    d: &mut Decider,
) -> Result<Option<Vec<Expr>>, RegionError> {
    let var = piece.var.name();
    let terms = match piece.f.clone().expand() {
        Expr::Add(ts) => ts,
        t => vec![t],
    };
    let (mut k, mut q, mut rest) = (Vec::new(), None, Vec::new());
    for t in terms {
        let factors = match t.clone() {
            Expr::Mul(fs) => fs,
            f => vec![f],
        };
        let half = Rational::new(1.into(), 2.into());
        let root = factors
            .iter()
            .position(|f| matches!(f, Expr::Pow(_, e) if e.as_rational() == Some(&half)));
        match root {
            Some(pos) if q.is_none() || q.as_ref() == Some(&factors[pos]) => {
                let Expr::Pow(base, _) = factors[pos].clone() else {
                    unreachable!("matched a power above")
                };
                let coef = Expr::mul_all(
                    factors
                        .iter()
                        .enumerate()
                        .filter(|(i, _)| *i != pos)
                        .map(|(_, f)| f.clone()),
                );
                if coef.contains_symbol(var) {
                    return Ok(None);
                }
                q = Some(factors[pos].clone());
                k.push((coef, *base));
            }
            _ => rest.push(t),
        }
    }
    let Some(_) = q else { return Ok(None) };
    let base = k[0].1.clone();
    let k = Expr::add_all(k.into_iter().map(|(c, _)| c));
    let a = Expr::add_all(rest);
    let (Some(a_c), Some(q_c)) = (coefficients(&a, var), coefficients(&base.expand(), var)) else {
        return Ok(None);
    };
    if a_c.len() > 2 || q_c.len() > 3 {
        return Ok(None);
    }
    let c1 = a_c.get(1).cloned().unwrap_or_else(Expr::zero);
    let dq = d.simplify(base.diff(var).expand());
    let (sa, sb) = side;
    let lhs = (sa.clone() * k.clone() * dq.clone()).powi(2);
    let rhs = Expr::int(4) * (sb.clone() - sa.clone() * c1.clone()).powi(2) * base.clone();
    let squared = d.simplify((lhs - rhs).expand());
    let Some(coeffs) = coefficients(&squared, var) else {
        return Ok(None);
    };
    let mut kept = Vec::new();
    for r in polynomial_roots(piece, coeffs, d)? {
        if d.sign(&base.subs(var, &r))? != Ordering::Greater {
            continue;
        }
        let left = sa.clone() * k.clone() * dq.subs(var, &r);
        let right = sb.clone() - sa.clone() * c1.clone();
        if d.sign(&left)? == d.sign(&right)? {
            kept.push(r);
        }
    }
    Ok(Some(kept))
}

/// Strategy 4 on the whole domain; an unbounded end is cut where a tail `[T, oo)` provably has
/// no sign change (its enclosure of `phi` has one closed sign).
fn numeric_sign_changes(piece: &LocalPiece, phi: &Expr) -> Result<Vec<Expr>, RegionError> {
    let (mut lo, mut hi) = piece.approx_domain();
    let var = piece.var.name();
    let one_sign = |a: f64, b: f64| {
        Interval::new(a, b)
            .and_then(|range| phi.eval_interval(&|s: &str| (s == var).then_some(range)))
            .is_some_and(|r| r.lo >= 0.0 || r.hi <= 0.0)
    };
    let cut = |from: f64, dir: f64| -> Option<f64> {
        (0..64).map(|k| from + dir * 2f64.powi(k)).find(|&t| {
            if dir > 0.0 {
                one_sign(t, f64::INFINITY)
            } else {
                one_sign(f64::NEG_INFINITY, t)
            }
        })
    };
    let unbounded = || {
        RegionError::Unsupported(format!(
            "piece {}: cannot bound the transition points of this non-polynomial piece on its              unbounded domain; bound the domain",
            piece.index + 1
        ))
    };
    match (lo.is_finite(), hi.is_finite()) {
        (true, true) => {}
        (true, false) => hi = cut(lo, 1.0).ok_or_else(unbounded)?,
        (false, true) => lo = cut(hi, -1.0).ok_or_else(unbounded)?,
        (false, false) => {
            let (l, h) = (cut(0.0, -1.0), cut(0.0, 1.0));
            lo = l.ok_or_else(unbounded)?;
            hi = h.ok_or_else(unbounded)?;
        }
    }
    sign_changes_on(piece, phi, lo, hi)
}

/// Sign changes of `phi` on `[lo, hi]`, by interval bisection (verified isolation).
///
/// A sub-interval where the interval enclosure of `phi` has one closed sign has no sign change; one where
/// the enclosure of `phi'` excludes zero has at most one, present iff the end values differ in
/// sign, and bisected to adjacent floats. Otherwise it is halved, down to a width of `1e-12`
/// relative, where the end values decide. Two sign changes closer together than that width
/// would go unseen; the active corners are then wrong on a sliver of that width, far below
/// the resolution of `f64` evaluation of the formula.
fn sign_changes_on(
    piece: &LocalPiece,
    phi: &Expr,
    lo: f64,
    hi: f64,
) -> Result<Vec<Expr>, RegionError> {
    if lo.partial_cmp(&hi) != Some(Ordering::Less) {
        return Ok(Vec::new());
    }
    let var = piece.var.name();
    let dphi = phi.diff(var).simplify();
    let point = |t: f64| phi.eval(&[(var, t)]).unwrap_or(f64::NAN);
    let enclose = |e: &Expr, a: f64, b: f64| {
        let range = Interval::new(a, b)?;
        e.eval_interval(&|s: &str| (s == var).then_some(range))
    };
    let min_width = 1e-12 * lo.abs().max(hi.abs()).max(1.0);
    let mut out = Vec::new();
    let mut stack = vec![(lo, hi)];
    let mut budget = 200_000usize;
    while let Some((a, b)) = stack.pop() {
        budget = budget.saturating_sub(1);
        // One closed sign on [a, b]: no sign change there.
        if enclose(phi, a, b).is_some_and(|r| r.lo >= 0.0 || r.hi <= 0.0) {
            continue;
        }
        let (pa, pb) = (point(a), point(b));
        let monotone = enclose(&dphi, a, b).is_some_and(|r| r.lo > 0.0 || r.hi < 0.0);
        if monotone || b - a <= min_width || budget == 0 {
            if pa == 0.0 {
                out.push(a);
            } else if pb == 0.0 {
                out.push(b);
            } else if pa.is_finite() && pb.is_finite() && (pa > 0.0) != (pb > 0.0) {
                out.push(bisect(&point, a, b, pa));
            }
            continue;
        }
        let m = 0.5 * (a + b);
        stack.push((m, b));
        stack.push((a, m));
    }
    out.sort_by(|a, b| a.partial_cmp(b).unwrap_or(Ordering::Equal));
    out.dedup();
    Ok(out
        .into_iter()
        .map(|t| Expr::num(Rational::from_float(t).unwrap_or_else(Rational::zero)))
        .collect())
}

/// Bisect a sign change of `g` on `[a, b]` (`g(a)` has sign `ga`) to adjacent floats.
fn bisect(g: &dyn Fn(f64) -> f64, mut a: f64, mut b: f64, ga: f64) -> f64 {
    for _ in 0..200 {
        let m = 0.5 * (a + b);
        if m <= a || m >= b {
            break;
        }
        let gm = g(m);
        if gm == 0.0 {
            a = m;
            b = m;
            break;
        }
        if (gm > 0.0) == (ga > 0.0) {
            a = m;
        } else {
            b = m;
        }
    }
    0.5 * (a + b)
}
