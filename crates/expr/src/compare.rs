//! The one decider of comparisons between constant expressions (the geo/robust seam).
//!
//! A constant's sign is decided in three stages, each sound on its own:
//! 1. a fast filter: the outward-rounded `f64` enclosure of [`crate::interval`] decides
//!    whenever it excludes 0 (almost always, and in a few hundred nanoseconds);
//! 2. exact algebra at ties: the canonical simplification, then the multiplied-out form,
//!    decide when they reach a rational number (`sqrt(2)^2 - 2` is 0, `(1e155)^2` is exact);
//! 3. a refined enclosure with rational bounds ([`enclose`]): no overflow or underflow
//!    (`1e-300 * 1e-300 > 0`, `1e300*sqrt(3) * 1e300 > 0`), radicals to hundreds of bits.
//!
//! When all three fail the answer is `None`: the constant is 0 or closer to it than the
//! enclosures can resolve (`cos(pi/7) + cos(3*pi/7) + cos(5*pi/7) - 1/2`, which is 0). Callers
//! say what such a tie means for them (a degenerate polygon, an undecided order); no caller
//! compares against a tolerance of its own.

use crate::expr::{Expr, Func};
use crate::formula::Formula;
use crate::interval::{next_down, next_up, Interval};
use crate::number::Rational;
use num_bigint::BigInt;
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::cmp::Ordering;

/// The sign of the constant `e` (`Ordering` against 0), `None` when it cannot be decided (a
/// tie, or `e` has free symbols or no real value).
///
/// ```
/// use corners_expr::{compare::sign, Expr};
/// use std::cmp::Ordering;
/// let tiny = Expr::int(10).powi(-300) * Expr::int(3).sqrt(); // 1e-300*sqrt(3)
/// assert_eq!(sign(&(tiny.clone() * tiny - Expr::int(10).powi(-601))), Some(Ordering::Greater));
/// assert_eq!(sign(&(Expr::int(2).sqrt() * Expr::int(2).sqrt() - Expr::int(2))), Some(Ordering::Equal));
/// ```
pub fn sign(e: &Expr) -> Option<Ordering> {
    if let Some(q) = e.as_rational() {
        return Some(q.cmp(&Rational::zero()));
    }
    if !e.is_constant() {
        return None;
    }
    if let Some(o) = filter(e) {
        return Some(o);
    }
    let simplified = e.simplify();
    if let Some(q) = simplified.as_rational() {
        return Some(q.cmp(&Rational::zero()));
    }
    let expanded = simplified.expand().simplify();
    if let Some(q) = expanded.as_rational() {
        return Some(q.cmp(&Rational::zero()));
    }
    for candidate in [&expanded, &simplified] {
        if let Some(o) = filter(candidate) {
            return Some(o);
        }
        for bits in [96, 320] {
            if let Some(o) = enclose(candidate, bits).and_then(|iv| iv.sign()) {
                return Some(o);
            }
        }
    }
    None
}

/// `a` compared with `b` (both constant), by the sign of `a - b`; `None` when undecided.
///
/// ```
/// use corners_expr::{compare::compare, Expr};
/// use std::cmp::Ordering;
/// let (a, b) = (Expr::int(3).sqrt(), Expr::rat(17321, 10000));
/// assert_eq!(compare(&a, &b), Some(Ordering::Less)); // 1.7320508... < 1.7321
/// ```
pub fn compare(a: &Expr, b: &Expr) -> Option<Ordering> {
    if let (Some(x), Some(y)) = (a.as_rational(), b.as_rational()) {
        return Some(x.cmp(y));
    }
    sign(&(a.clone() - b.clone()))
}

/// Whether the constant formula `f` holds; `None` when a comparison in it is undecided.
pub fn decide(f: &Formula) -> Option<bool> {
    f.decide_with(&mut |a, r, b| Some(r.holds(compare(a, b)?, Ordering::Equal)))
}

/// Stage 1: the sign when the `f64` enclosure of `e` excludes 0.
fn filter(e: &Expr) -> Option<Ordering> {
    let iv = e.eval_interval(&|_| None)?;
    if iv.lo > 0.0 {
        Some(Ordering::Greater)
    } else if iv.hi < 0.0 {
        Some(Ordering::Less)
    } else {
        None
    }
}

/// A closed interval with exact rational bounds.
#[derive(Clone, Debug, PartialEq)]
pub struct RatInterval {
    /// Lower bound.
    pub lo: Rational,
    /// Upper bound.
    pub hi: Rational,
}

impl RatInterval {
    /// The one-point interval `[q, q]`.
    fn point(q: Rational) -> RatInterval {
        RatInterval {
            lo: q.clone(),
            hi: q,
        }
    }

    /// The sign of every point of the interval, when they share one (`[0, 0]` is `Equal`).
    pub fn sign(&self) -> Option<Ordering> {
        if self.lo.is_positive() {
            Some(Ordering::Greater)
        } else if self.hi.is_negative() {
            Some(Ordering::Less)
        } else if self.lo.is_zero() && self.hi.is_zero() {
            Some(Ordering::Equal)
        } else {
            None
        }
    }

    /// Both bounds rounded outward to `bits` significant bits (keeps the numbers small).
    fn rounded(self, bits: u32) -> RatInterval {
        RatInterval {
            lo: round(&self.lo, bits, false),
            hi: round(&self.hi, bits, true),
        }
    }

    /// An enclosure of the `f64` interval `iv` (`None` when a bound is infinite).
    fn of_f64(iv: &Interval) -> Option<RatInterval> {
        Some(RatInterval {
            lo: Rational::from_float(iv.lo)?,
            hi: Rational::from_float(iv.hi)?,
        })
    }

    /// An `f64` interval enclosing `self`.
    fn to_f64(&self) -> Option<Interval> {
        let (lo, hi) = (self.lo.to_f64()?, self.hi.to_f64()?);
        Interval::new(next_down(lo), next_up(hi))
    }

    /// `self * other`.
    fn mul(&self, other: &RatInterval) -> RatInterval {
        let products = [
            &self.lo * &other.lo,
            &self.lo * &other.hi,
            &self.hi * &other.lo,
            &self.hi * &other.hi,
        ];
        let lo = products.iter().min().cloned().unwrap_or_default();
        let hi = products.iter().max().cloned().unwrap_or_default();
        RatInterval { lo, hi }
    }

    /// `self ^ n` for an integer `n` (`None`: `n < 0` and the interval contains 0).
    fn powi(&self, n: i64) -> Option<RatInterval> {
        if n < 0 {
            let p = self.powi(-n)?;
            if p.lo.is_positive() || p.hi.is_negative() {
                return Some(RatInterval {
                    lo: p.hi.recip(),
                    hi: p.lo.recip(),
                });
            }
            return None;
        }
        let n = i32::try_from(n).ok()?;
        let (a, b) = (
            num_traits::pow::Pow::pow(&self.lo, n),
            num_traits::pow::Pow::pow(&self.hi, n),
        );
        Some(if n % 2 == 1 {
            RatInterval { lo: a, hi: b }
        } else if self.lo.is_negative() && self.hi.is_positive() {
            RatInterval {
                lo: Rational::zero(),
                hi: a.max(b),
            }
        } else {
            RatInterval {
                lo: a.clone().min(b.clone()),
                hi: a.max(b),
            }
        })
    }

    /// The real `k`-th root (`None` for even `k` when the interval reaches below 0).
    fn root(&self, k: u32, bits: u32) -> Option<RatInterval> {
        if k == 1 {
            return Some(self.clone());
        }
        let bound = |q: &Rational, up: bool| -> Option<Rational> {
            if q.is_negative() {
                if k % 2 == 0 {
                    return None;
                }
                return Some(-root_bound(&-q, k, bits, !up));
            }
            Some(root_bound(q, k, bits, up))
        };
        Some(RatInterval {
            lo: bound(&self.lo, false)?,
            hi: bound(&self.hi, true)?,
        })
    }
}

/// `q` rounded down (or up) to `bits` significant bits.
fn round(q: &Rational, bits: u32, up: bool) -> Rational {
    if q.is_zero() {
        return q.clone();
    }
    let magnitude = q.numer().bits() as i64 - q.denom().bits() as i64;
    let shift = i64::from(bits) - magnitude;
    let scale = Rational::from_integer(BigInt::one() << shift.unsigned_abs());
    let scaled = if shift >= 0 { q * &scale } else { q / &scale };
    let r = if up { scaled.ceil() } else { scaled.floor() };
    if shift >= 0 {
        r / scale
    } else {
        r * scale
    }
}

/// A bound on the `k`-th root of `q >= 0` to about `bits` bits: below it, or above it if `up`.
fn root_bound(q: &Rational, k: u32, bits: u32, up: bool) -> Rational {
    if q.is_zero() {
        return Rational::zero();
    }
    // q^(1/k) = (n d^(k-1))^(1/k) / d; scaled by 2^s so that the integer root has `bits` bits.
    let (n, d) = (q.numer(), q.denom());
    let m = n * num_traits::pow::Pow::pow(d, k - 1);
    let want = u64::from(k) * u64::from(bits);
    let s = want.saturating_sub(m.bits()) / u64::from(k) + 1;
    let big = &m << (u64::from(k) * s) as usize;
    let mut r = big.nth_root(k);
    if up {
        r += 1;
    }
    Rational::new(r, d << s as usize)
}

/// The digits of pi: 3.14159... to 64 decimals, as a rational enclosure.
fn pi_enclosure() -> RatInterval {
    const DIGITS: &str = "31415926535897932384626433832795028841971693993751058209749445923";
    let lo = DIGITS.parse::<BigInt>().unwrap_or_default();
    let den = num_traits::pow::Pow::pow(BigInt::from(10), 64u32);
    RatInterval {
        lo: Rational::new(lo.clone(), den.clone()),
        hi: Rational::new(lo + 1, den),
    }
}

/// An enclosure of the constant `e` with rational bounds, rounded to `bits` significant bits
/// (radicals and pi refined to that; other functions through their `f64` enclosures of an
/// argument in `f64` range); `None` when none can be given.
pub fn enclose(e: &Expr, bits: u32) -> Option<RatInterval> {
    Some(match e {
        Expr::Num(q) => RatInterval::point(q.clone()),
        Expr::Pi => pi_enclosure(),
        Expr::Sym(_) => return None,
        Expr::Add(ts) => {
            let mut acc = RatInterval::point(Rational::zero());
            for t in ts {
                let v = enclose(t, bits)?;
                acc = RatInterval {
                    lo: acc.lo + v.lo,
                    hi: acc.hi + v.hi,
                }
                .rounded(bits);
            }
            acc
        }
        Expr::Mul(fs) => {
            let mut acc = RatInterval::point(Rational::one());
            for f in fs {
                acc = acc.mul(&enclose(f, bits)?).rounded(bits);
            }
            acc
        }
        Expr::Pow(b, x) => match x.as_rational() {
            Some(q) if q.numer().abs() <= BigInt::from(4096) => {
                let base = enclose(b, bits)?;
                let k = q.denom().to_u32()?;
                let n = q.numer().to_i64()?;
                base.root(k, bits)?.rounded(bits).powi(n)?.rounded(bits)
            }
            _ => RatInterval::of_f64(&e.eval_interval(&|_| None)?)?,
        },
        Expr::Func(f, a) => {
            let arg = enclose(a, bits)?;
            if *f == Func::Abs {
                let (l, h) = (arg.lo.abs(), arg.hi.abs());
                if arg.lo.is_negative() && arg.hi.is_positive() {
                    return Some(RatInterval {
                        lo: Rational::zero(),
                        hi: l.max(h),
                    });
                }
                return Some(RatInterval {
                    lo: l.clone().min(h.clone()),
                    hi: l.max(h),
                });
            }
            let x = arg.to_f64()?;
            let y = x.apply(*f)?;
            RatInterval::of_f64(&y)?
        }
        // A root with rational coefficients: its exact isolating interval, narrowed.
        Expr::Root { coeffs, index } if coeffs.iter().all(|c| c.as_rational().is_some()) => {
            let p: Vec<Rational> = coeffs
                .iter()
                .filter_map(|c| c.as_rational().cloned())
                .collect();
            let roots = crate::isolate::odd_roots(&p);
            let r = roots.get((*index as usize).checked_sub(1)?)?;
            let (lo, hi) = crate::isolate::narrow(&p, r, bits);
            RatInterval { lo, hi }
        }
        Expr::Piecewise(_) | Expr::Root { .. } => {
            RatInterval::of_f64(&e.eval_interval(&|_| None)?)?
        }
    })
}
