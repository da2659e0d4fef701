//! Exact rational powers of rationals: `sqrt(12) = 2*sqrt(3)`, `8^(1/3) = 2`, `sqrt(1/2) = sqrt(2)/2`.
//!
//! The canonical form of `b^(p/q)` (rational `b`, `q > 1`) is `k * m^(1/j)` with rational `k`,
//! a positive integer radicand `m` that has no `j`-th power factor found by trial division
//! (primes below [`TRIAL_LIMIT`]) or by a perfect-power test, and `j` dividing `q`. Denominators
//! are rationalised into `k`. Negative bases follow the real-root convention of
//! [`Expr::eval`](crate::Expr::eval): odd roots are real, even roots of negatives stay
//! unevaluated. Operands too large to handle cheaply stay unevaluated.

use crate::expr::Expr;
use crate::number::Rational;
use num_bigint::BigInt;
use num_integer::Integer;
#[allow(unused_imports)]
use num_integer::Roots;
use num_traits::{One, Signed, ToPrimitive, Zero};

/// Trial division runs over the primes below this bound.
pub const TRIAL_LIMIT: u32 = 1000;

/// The largest root index and exponent numerator handled exactly.
const MAX_INDEX: u64 = 64;

/// The largest operand size, in bits, handled exactly.
const MAX_BITS: u64 = 4096;

/// `b ^ e` in canonical form, or `None` when it stays the unevaluated power.
pub fn rational_power(b: &Rational, e: &Rational) -> Option<Expr> {
    if b.is_zero() {
        return if e.is_positive() {
            Some(Expr::zero())
        } else {
            None
        };
    }
    if b.is_one() {
        return Some(Expr::one());
    }
    let p = e.numer().to_i64()?;
    let q = e.denom().to_u64()?;
    if p.unsigned_abs() > MAX_INDEX * 4 || q > MAX_INDEX {
        return None;
    }
    let bits = b.numer().bits() + b.denom().bits();
    if bits.saturating_mul(p.unsigned_abs()) > MAX_BITS {
        return None;
    }
    let mut sign = Rational::one();
    let mut base = b.clone();
    if base.is_negative() {
        if q % 2 == 0 {
            return None;
        }
        if p % 2 != 0 {
            sign = -sign;
        }
        base = -base;
    }
    let powered: Rational = num_traits::pow::Pow::pow(&base, i32::try_from(p).ok()?);
    if q == 1 {
        return Some(Expr::Num(sign * powered));
    }
    // (n/d)^(1/q) = (n d^(q-1))^(1/q) / d.
    let n = powered.numer().clone();
    let d = powered.denom().clone();
    let d_pow = num_traits::pow::Pow::pow(&d, u32::try_from(q - 1).ok()?);
    if n.bits() + d_pow.bits() > MAX_BITS {
        return None;
    }
    let radicand = n * d_pow;
    let (k, m, j) = extract_root(&radicand, q);
    let coefficient = sign * Rational::new(k, d);
    if m.is_one() {
        return Some(Expr::Num(coefficient));
    }
    let root = Expr::Pow(
        Box::new(Expr::Num(Rational::from_integer(m))),
        Box::new(Expr::Num(Rational::new(BigInt::one(), BigInt::from(j)))),
    );
    Some(if coefficient.is_one() {
        root
    } else {
        Expr::Mul(vec![Expr::Num(coefficient), root])
    })
}

/// `n = k^q * m` with `m` free of the `q`-th powers found; returns `(k, m', j)` with
/// `m^(1/q) = m'^(1/j)` after reducing a perfect-power radicand (`4^(1/4) = 2^(1/2)`).
fn extract_root(n: &BigInt, q: u64) -> (BigInt, BigInt, u64) {
    let Ok(qu) = u32::try_from(q) else {
        return (BigInt::one(), n.clone(), q);
    };
    let mut k = BigInt::one();
    let mut m = n.clone();
    let mut p: u32 = 2;
    while p < TRIAL_LIMIT && m > BigInt::one() {
        let pb = BigInt::from(p);
        let pq = num_traits::pow::Pow::pow(&pb, qu);
        if pq > m {
            break;
        }
        while m.is_multiple_of(&pq) {
            m /= &pq;
            k *= &pb;
        }
        p = next_prime(p);
    }
    // A perfect q-th power cofactor beyond the trial bound.
    let r = m.nth_root(qu);
    if num_traits::pow::Pow::pow(&r, qu) == m {
        return (k * r, BigInt::one(), 1);
    }
    // m = s^i with i | q: m^(1/q) = s^(1/(q/i)).
    let mut j = q;
    for i in (2..=qu).rev() {
        if qu % i != 0 {
            continue;
        }
        let s = m.nth_root(i);
        if num_traits::pow::Pow::pow(&s, i) == m {
            m = s;
            j = q / u64::from(i);
            break;
        }
    }
    (k, m, j)
}

/// The smallest prime above `p`.
fn next_prime(p: u32) -> u32 {
    let mut c = p + 1;
    while (2..c).take_while(|d| d * d <= c).any(|d| c % d == 0) {
        c += 1;
    }
    c
}

#[cfg(test)]
mod tests {
    use super::*;

    fn r(n: i64, d: i64) -> Rational {
        Rational::new(n.into(), d.into())
    }

    #[test]
    fn roots_extract_perfect_powers() {
        let (k, m, j) = extract_root(&BigInt::from(72), 2);
        assert_eq!((k, m, j), (BigInt::from(6), BigInt::from(2), 2));
        let (k, m, j) = extract_root(&BigInt::from(4), 4);
        assert_eq!((k, m, j), (BigInt::from(1), BigInt::from(2), 2));
        // 1009 is prime, beyond the trial bound: the perfect-square test finds 1009^2.
        let (k, m, _) = extract_root(&BigInt::from(1009 * 1009 * 4), 2);
        assert_eq!((k, m), (BigInt::from(2018), BigInt::from(1)));
    }

    #[test]
    fn negative_bases_follow_real_roots() {
        assert_eq!(rational_power(&r(-8, 1), &r(1, 3)), Some(Expr::int(-2)));
        assert_eq!(rational_power(&r(-8, 1), &r(2, 3)), Some(Expr::int(4)));
        assert_eq!(rational_power(&r(-4, 1), &r(1, 2)), None);
        assert_eq!(rational_power(&r(0, 1), &r(-1, 2)), None);
    }
}
