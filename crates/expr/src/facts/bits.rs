//! Sign sets `NEG | ZERO | POS` as bits: their arithmetic, and exact signs of numbers, intervals
//! and quadratic surds.

use super::EVERYTHING;
use crate::assume::{Sign, ALL, NEG, POS, ZERO};
use crate::expr::Expr;
use crate::interval::Interval;
use crate::number::Rational;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;

/// The sign set of `-x` for `x` in `b`.
pub(crate) fn neg_bits(b: u8) -> u8 {
    (b & ZERO) | ((b & NEG) << 2) | ((b & POS) >> 2)
}

/// The sign set of `x * y` for `x` in `a`, `y` in `b`.
pub(crate) fn times_bits(a: u8, b: u8) -> u8 {
    let mut out = 0;
    for x in [NEG, ZERO, POS] {
        for y in [NEG, ZERO, POS] {
            if a & x != 0 && b & y != 0 {
                out |= if x == ZERO || y == ZERO {
                    ZERO
                } else if x == y {
                    POS
                } else {
                    NEG
                };
            }
        }
    }
    out
}

/// The sign set of `x + y` for `x` in `a`, `y` in `b`.
pub(crate) fn plus_bits(a: u8, b: u8) -> u8 {
    let mut out = 0;
    for x in [NEG, ZERO, POS] {
        for y in [NEG, ZERO, POS] {
            if a & x != 0 && b & y != 0 {
                out |= if x == ZERO {
                    y
                } else if y == ZERO || x == y {
                    x
                } else {
                    ALL
                };
            }
        }
    }
    out
}

/// The sign set of a rational.
pub(crate) fn rational_bits(q: &Rational) -> u8 {
    if q.is_positive() {
        POS
    } else if q.is_negative() {
        NEG
    } else {
        ZERO
    }
}

/// The sign set of every point of `iv`.
pub(crate) fn interval_bits(iv: &Interval) -> u8 {
    Sign::of_f64_interval(iv).bits()
}

/// Whether the set is one sign exactly.
pub(crate) fn is_exact(b: u8) -> bool {
    matches!(b, POS | NEG | ZERO)
}

/// `iv` narrowed to the half-lines the sign set allows (an enclosure where the value is
/// defined); `None` when nothing is known.
pub(crate) fn refine(iv: Option<Interval>, bits: u8) -> Option<Interval> {
    if bits == 0 || bits == ALL {
        return iv;
    }
    let mut v = iv.unwrap_or(EVERYTHING);
    if bits & NEG == 0 {
        v.lo = v.lo.max(0.0);
    }
    if bits & POS == 0 {
        v.hi = v.hi.min(0.0);
    }
    (v.lo <= v.hi).then_some(v)
}

/// The exact sign of `a + b*sqrt(m)` (rationals `a`, `b`, `m > 0`), decided by comparing
/// `a^2` with `b^2 m` where `a` and `b` have opposite signs; `None` for other forms.
pub(crate) fn quadratic_surd_sign(e: &Expr) -> Option<u8> {
    fn root(p: &Expr) -> Option<&Rational> {
        match p {
            Expr::Pow(m, x) => match (&**m, x.as_rational()) {
                (Expr::Num(m), Some(h))
                    if h.numer().is_one() && *h.denom() == 2.into() && m.is_positive() =>
                {
                    Some(m)
                }
                _ => None,
            },
            _ => None,
        }
    }
    fn surd(t: &Expr) -> Option<(Rational, &Rational)> {
        match t {
            Expr::Mul(fs) if fs.len() == 2 => Some((fs[0].as_rational()?.clone(), root(&fs[1])?)),
            t => Some((Rational::one(), root(t)?)),
        }
    }
    let (a, (b, m)) = match e {
        Expr::Add(ts) if ts.len() == 2 => (ts[0].as_rational()?.clone(), surd(&ts[1])?),
        t => (Rational::zero(), surd(t)?),
    };
    let (sa, sb) = (rational_bits(&a), rational_bits(&b));
    if sa == ZERO || sa == sb {
        return Some(if sa == ZERO { sb } else { sa });
    }
    if sb == ZERO {
        return Some(sa);
    }
    let lhs = &a * &a;
    let rhs = &b * &b * m;
    Some(match lhs.cmp(&rhs) {
        Ordering::Greater => sa,
        Ordering::Less => sb,
        Ordering::Equal => ZERO,
    })
}

/// `x` intersected with `[-1, 1]` (`None` when they do not meet).
pub(crate) fn unit_part(x: Interval) -> Option<Interval> {
    Interval::new(x.lo.max(-1.0), x.hi.min(1.0))
}

/// The possible signs of `x ^ r` for `x` of possible signs `sb`.
pub(crate) fn power_bits(sb: u8, r: &Rational) -> u8 {
    if r.is_integer() {
        if !r.numer().bit(0) {
            // Even power.
            if sb & ZERO == 0 {
                POS
            } else {
                ZERO | POS
            }
        } else if r.is_negative() {
            // Odd negative power: the base is nonzero where defined.
            sb & !ZERO
        } else {
            sb
        }
    } else if !r.denom().bit(0) {
        // Even root: nonnegative, positive for a positive base.
        if sb == POS || r.is_negative() {
            POS
        } else {
            ZERO | POS
        }
    } else {
        // Odd root: the sign of the base, raised to the numerator.
        let s = if r.numer().bit(0) {
            sb
        } else {
            times_bits(sb, sb)
        };
        if r.is_negative() {
            s & !ZERO
        } else {
            s
        }
    }
}
