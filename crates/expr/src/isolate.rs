//! Exact real roots of polynomials with rational coefficients: Sturm sequences (each member
//! scaled to coprime integer coefficients, evaluated on integers) isolate each real root in an
//! open interval with rational ends; rational roots
//! are found exactly (rational root theorem), the others stay exact as real algebraic roots.
//!
//! Sturm's theorem: for a square-free `p` with Sturm chain `p0 = p, p1 = p', p_{k+1} =
//! -rem(p_{k-1}, p_k)`, the number of distinct real roots in `(a, b]` is `V(a) - V(b)`, `V(x)`
//! the sign variations of the chain at `x`. Every real root lies strictly inside `(-B, B)`,
//! `B = 1 + max_k |c_k / c_n|` (Cauchy).

use crate::{Expr, Rational};
use num_bigint::BigInt;
use num_integer::Integer;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// A polynomial, coefficients lowest degree first, no trailing zeros.
pub type Poly = Vec<Rational>;

/// One real root of a polynomial: `exact` when it is rational, otherwise the only root of the
/// polynomial's square-free part in the open interval `(lo, hi)` (neither end a root).
#[derive(Clone, Debug, PartialEq)]
pub struct RootInterval {
    /// Lower end (a rational root: the root itself lies inside).
    pub lo: Rational,
    /// Upper end.
    pub hi: Rational,
    /// The root, when it is rational.
    pub exact: Option<Rational>,
}

fn trim(mut p: Poly) -> Poly {
    while p.last().is_some_and(Zero::is_zero) {
        p.pop();
    }
    p
}

/// `p(x)`, exactly (Horner; for integer coefficients on integers, `homogeneous`, with one
/// reduction at the end instead of one per step).
pub fn eval(p: &[Rational], x: &Rational) -> Rational {
    match homogeneous(p, x) {
        Some((n, d)) => Rational::new(n, d),
        None => p.iter().rev().fold(Rational::zero(), |acc, c| acc * x + c),
    }
}

/// For integer coefficients `c_k` and `x = a/b` (`b > 0`, lowest terms, as `Rational` keeps
/// it): `(sum c_k a^k b^(n-k), b^n)`, so `p(x)` is their quotient and has the sign of the first
/// (Horner on integers: no greatest common divisor on the way).
fn homogeneous(p: &[Rational], x: &Rational) -> Option<(BigInt, BigInt)> {
    if !p.iter().all(Rational::is_integer) {
        return None;
    }
    let (a, b) = (x.numer(), x.denom());
    let mut acc = BigInt::zero();
    let mut pow = BigInt::one();
    for (i, c) in p.iter().rev().enumerate() {
        if i > 0 {
            pow *= b;
        }
        acc = acc * a + c.numer() * &pow;
    }
    Some((acc, pow))
}

/// The sign of `p(x)` (`-1`, `0`, `1`), exactly.
fn sign_at(p: &[Rational], x: &Rational) -> i8 {
    let v = match homogeneous(p, x) {
        Some((n, _)) => n.signum(),
        None => eval(p, x).numer().signum(),
    };
    if v.is_positive() {
        1
    } else if v.is_negative() {
        -1
    } else {
        0
    }
}

/// `p` times a positive rational: integer coefficients without a common factor (a Sturm chain
/// keeps its sign variations, a remainder sequence its greatest common divisor up to a
/// constant, and the coefficients stop growing as rational remainders do).
fn content_free(p: Poly) -> Poly {
    let lcm = p.iter().fold(BigInt::one(), |l, c| l.lcm(c.denom()));
    let ints: Vec<BigInt> = p.iter().map(|c| (c * &lcm).to_integer()).collect();
    let g = ints.iter().fold(BigInt::zero(), |g, c| g.gcd(c)).abs();
    if g.is_zero() {
        return p;
    }
    ints.into_iter()
        .map(|c| Rational::from_integer(c / &g))
        .collect()
}

fn derivative(p: &[Rational]) -> Poly {
    trim(
        p.iter()
            .enumerate()
            .skip(1)
            .map(|(k, c)| c * Rational::from_integer(BigInt::from(k)))
            .collect(),
    )
}

/// Quotient and remainder of `a / b` (`b` nonzero).
fn div_rem(a: &[Rational], b: &[Rational]) -> (Poly, Poly) {
    let mut r: Poly = trim(a.to_vec());
    let db = b.len() - 1;
    let lead = &b[db];
    let mut q = vec![Rational::zero(); r.len().saturating_sub(db).max(1)];
    while r.len() > db && !r.is_empty() {
        let k = r.len() - 1 - db;
        let c = &r[r.len() - 1] / lead;
        for (i, bi) in b.iter().enumerate() {
            r[k + i] -= &c * bi;
        }
        q[k] = c;
        r.pop();
        r = trim(r);
    }
    (trim(q), r)
}

fn gcd(a: &[Rational], b: &[Rational]) -> Poly {
    let (mut a, mut b) = (trim(a.to_vec()), trim(b.to_vec()));
    while !b.is_empty() {
        let (_, r) = div_rem(&a, &b);
        a = b;
        b = content_free(r);
    }
    a
}

/// The square-free part `p / gcd(p, p')`: the same real roots, each simple.
pub fn square_free(p: &[Rational]) -> Poly {
    let p = trim(p.to_vec());
    if p.len() <= 2 {
        return p;
    }
    let g = gcd(&p, &derivative(&p));
    div_rem(&p, &g).0
}

/// `p` scaled to integer coefficients with no common factor and a positive leading one.
pub fn primitive(p: &[Rational]) -> Poly {
    let p = content_free(trim(p.to_vec()));
    if p.last().is_some_and(Signed::is_negative) {
        p.into_iter().map(|c| -c).collect()
    } else {
        p
    }
}

fn sturm_chain(p: &[Rational]) -> Vec<Poly> {
    // Each member scaled by a positive number ([`content_free`]): the same sign variations.
    let mut chain = vec![p.to_vec(), content_free(derivative(p))];
    while chain.last().is_some_and(|q| q.len() > 1) {
        let n = chain.len();
        let (_, r) = div_rem(&chain[n - 2], &chain[n - 1]);
        if r.is_empty() {
            break;
        }
        chain.push(content_free(r.into_iter().map(|c| -c).collect()));
    }
    chain
}

fn variations(chain: &[Poly], x: &Rational) -> usize {
    let signs: Vec<bool> = chain
        .iter()
        .map(|q| sign_at(q, x))
        .filter(|&v| v != 0)
        .map(|v| v > 0)
        .collect();
    signs.windows(2).filter(|w| w[0] != w[1]).count()
}

/// `1 + max |c_k / c_n|`: every real root lies strictly inside `(-B, B)`.
fn cauchy_bound(p: &[Rational]) -> Rational {
    let lead = p[p.len() - 1].abs();
    Rational::one()
        + p[..p.len() - 1]
            .iter()
            .map(|c| c.abs() / &lead)
            .fold(Rational::zero(), |m, v| if v > m { v } else { m })
}

/// A point of `(lo, hi)` that is no root of `p`: the midpoint, or a point near it.
fn split_point(p: &[Rational], lo: &Rational, hi: &Rational) -> Rational {
    let two = Rational::from_integer(BigInt::from(2));
    let mut k = BigInt::from(3);
    let mut m = (lo + hi) / &two;
    while sign_at(p, &m) == 0 {
        // (lo + hi)/2 + (hi - lo)/k for k = 3, 5, 9, ...: finitely many roots, so this ends.
        m = (lo + hi) / &two + (hi - lo) / Rational::from_integer(k.clone());
        k = k * 2 - 1;
    }
    m
}

/// The distinct real roots of `p` (nonzero), ascending.
pub fn real_roots(p: &[Rational]) -> Vec<RootInterval> {
    let sqf = primitive(&square_free(p));
    if sqf.len() <= 1 {
        return Vec::new();
    }
    let chain = sturm_chain(&sqf);
    let b = cauchy_bound(&sqf);
    let mut stack = vec![(-b.clone(), b)];
    let mut found = Vec::new();
    while let Some((lo, hi)) = stack.pop() {
        let n = variations(&chain, &lo) - variations(&chain, &hi);
        match n {
            0 => {}
            1 => found.push((lo, hi)),
            _ => {
                let m = split_point(&sqf, &lo, &hi);
                stack.push((m.clone(), hi));
                stack.push((lo, m));
            }
        }
    }
    found.sort_by(|a, b| a.0.cmp(&b.0));
    found
        .into_iter()
        .map(|(lo, hi)| refine_rational(&sqf, lo, hi))
        .collect()
}

/// The roots where `p` changes sign (odd multiplicity), ascending.
pub fn odd_roots(p: &[Rational]) -> Vec<RootInterval> {
    real_roots(p)
        .into_iter()
        .filter(|r| (sign_at(p, &r.lo) > 0) != (sign_at(p, &r.hi) > 0))
        .collect()
}

/// An enclosure of `r` (a root of `p`, [`odd_roots`]) narrower than `2^-bits` relative to
/// its magnitude (and at least `2^-bits` wide in absolute terms), by bisection on the sign of
/// `p`'s square-free part.
pub fn narrow(p: &[Rational], r: &RootInterval, bits: u32) -> (Rational, Rational) {
    if let Some(q) = &r.exact {
        return (q.clone(), q.clone());
    }
    let sqf = primitive(&square_free(p));
    let (mut lo, mut hi) = (r.lo.clone(), r.hi.clone());
    let scale = Rational::one() + lo.abs().max(hi.abs());
    let width = scale / Rational::from_integer(BigInt::one() << bits);
    let lo_positive = sign_at(&sqf, &lo) > 0;
    while &hi - &lo > width {
        let m = split_point(&sqf, &lo, &hi);
        if (sign_at(&sqf, &m) > 0) == lo_positive {
            lo = m;
        } else {
            hi = m;
        }
    }
    (lo, hi)
}

/// The number of distinct real roots of `p` in `(lo, hi]` (`lo = None`: below `hi`).
pub fn roots_in(p: &[Rational], lo: Option<&Rational>, hi: &Rational) -> usize {
    let sqf = primitive(&square_free(p));
    if sqf.len() <= 1 {
        return 0;
    }
    let chain = sturm_chain(&sqf);
    let lo = lo.cloned().unwrap_or_else(|| -cauchy_bound(&sqf));
    variations(&chain, &lo).saturating_sub(variations(&chain, hi))
}

/// The divisors of `n > 0` when it is small enough to factor (`None` otherwise).
fn divisors(n: &BigInt) -> Option<Vec<BigInt>> {
    let n = n.to_u64().filter(|&n| n <= 1 << 40)?;
    let mut out = Vec::new();
    let mut d = 1u64;
    while d * d <= n {
        if n % d == 0 {
            out.push(BigInt::from(d));
            if d * d != n {
                out.push(BigInt::from(n / d));
            }
        }
        d += 1;
    }
    Some(out)
}

/// The root of the primitive square-free `p` in `(lo, hi)`: exactly when it is rational (a
/// rational root `a/b` in lowest terms has `b | c_n`; once the interval is narrower than
/// `1/c_n`, each `b` leaves one candidate `a/b` in it, tested exactly).
fn refine_rational(p: &[Rational], mut lo: Rational, mut hi: Rational) -> RootInterval {
    let lead = p[p.len() - 1].numer().abs();
    if let Some(ds) = divisors(&lead) {
        let width = Rational::new(BigInt::one(), lead.clone() * 2);
        let lo_positive = sign_at(p, &lo) > 0;
        while &hi - &lo >= width {
            let m = split_point(p, &lo, &hi);
            if (sign_at(p, &m) > 0) == lo_positive {
                lo = m;
            } else {
                hi = m;
            }
        }
        for b in ds {
            let b = Rational::from_integer(b);
            let a = (&lo * &b).ceil();
            let q = a / &b;
            if q > lo && q < hi && sign_at(p, &q) == 0 {
                return RootInterval {
                    lo,
                    hi,
                    exact: Some(q),
                };
            }
        }
    }
    RootInterval {
        lo,
        hi,
        exact: None,
    }
}

/// The exact expression of the root `r` of `p` ([`real_roots`] or [`odd_roots`]): the
/// rational, or `root_k(q)` with `q` the primitive square-free part of `p` without its
/// rational roots, `k` the root's rank among the real roots of `q`; a quadratic `q` gives the
/// closed form with `sqrt`. `None` when `q` has a degree above the evaluators' limit.
pub fn root_expr(p: &[Rational], r: &RootInterval) -> Option<Expr> {
    if let Some(q) = &r.exact {
        return Some(Expr::num(q.clone()));
    }
    let mut q = primitive(&square_free(p));
    for other in real_roots(&q) {
        if let Some(x) = other.exact {
            q = div_rem(&q, &[-x, Rational::one()]).0;
        }
    }
    let q = primitive(&q);
    // r.lo is no root of p: the roots of q up to it are those below r's root.
    let k = roots_in(&q, None, &r.lo);
    if q.len() == 3 {
        // q0 + q1 t + q2 t^2, q2 > 0: the roots -q1/(2 q2) -+ sqrt(q1^2 - 4 q0 q2)/(2 q2).
        let (q0, q1, q2) = (&q[0], &q[1], &q[2]);
        let two_a = Rational::from_integer(BigInt::from(2)) * q2;
        let disc = q1 * q1 - Rational::from_integer(BigInt::from(4)) * q0 * q2;
        let centre = Expr::num(-q1 / &two_a);
        let half = Expr::num(disc).sqrt() / Expr::num(two_a);
        return Some(if k == 0 { centre - half } else { centre + half }.simplify());
    }
    if q.len() - 1 > crate::root::MAX_DEGREE {
        return None;
    }
    Some(Expr::root(
        q.into_iter().map(Expr::num).collect(),
        k as u32 + 1,
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ints(c: &[i64]) -> Poly {
        c.iter()
            .map(|&k| Rational::from_integer(BigInt::from(k)))
            .collect()
    }

    #[test]
    fn rational_roots_are_exact() {
        // 8t^3 - 4t = 4t (2t^2 - 1): 0 exactly, and -+sqrt(1/2).
        let p = ints(&[0, -4, 0, 8]);
        let r = odd_roots(&p);
        assert_eq!(r.len(), 3);
        assert_eq!(r[1].exact, Some(Rational::zero()));
        let e: Vec<String> = r
            .iter()
            .map(|x| root_expr(&p, x).expect("exact").to_string())
            .collect();
        assert_eq!(e[1], "0");
        let v: Vec<f64> = r
            .iter()
            .map(|x| root_expr(&p, x).unwrap().eval(&[]).unwrap())
            .collect();
        assert!((v[0] + 0.5f64.sqrt()).abs() < 1e-15 && (v[2] - 0.5f64.sqrt()).abs() < 1e-15);
        // (3t - 1)^2 (t + 2): a touching root at 1/3 is no sign change; -2 is.
        let p = ints(&[2, -11, 12, 9]);
        let r = odd_roots(&p);
        assert_eq!(r.len(), 1);
        assert_eq!(r[0].exact, Some(Rational::from_integer((-2).into())));
        assert_eq!(real_roots(&p).len(), 2);
        assert_eq!(
            real_roots(&p)[1].exact,
            Some(Rational::new(1.into(), 3.into()))
        );
    }

    #[test]
    fn irrational_roots_stay_algebraic() {
        // t^3 - 2: the one real root 2^(1/3), as root_1(t^3 - 2), isolated exactly.
        let p = ints(&[-2, 0, 0, 1]);
        let r = odd_roots(&p);
        assert_eq!(r.len(), 1);
        assert!(r[0].exact.is_none());
        assert!(eval(&p, &r[0].lo).is_negative() && eval(&p, &r[0].hi).is_positive());
        let e = root_expr(&p, &r[0]).expect("exact");
        assert_eq!(e.to_string(), "root_1(t^3 - 2)");
        assert!((e.eval(&[]).unwrap() - 2f64.cbrt()).abs() < 1e-15);
        // (t - 1/2)(t^3 - 3t + 1): three irrational roots and 1/2; the cubic keeps the index.
        let p = ints(&[-1, 5, -6, -1, 2]);
        let rs = odd_roots(&p);
        assert_eq!(rs.len(), 4);
        let names: Vec<String> = rs
            .iter()
            .map(|r| root_expr(&p, r).unwrap().to_string())
            .collect();
        assert_eq!(
            names,
            [
                "root_1(t^3 - 3*t + 1)",
                "root_2(t^3 - 3*t + 1)",
                "1/2",
                "root_3(t^3 - 3*t + 1)"
            ]
        );
    }
}
