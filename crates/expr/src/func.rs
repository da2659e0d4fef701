//! Canonical application of the elementary functions: exact values and symmetries.
//!
//! Rules (each exact where the function is defined; cancellations such as `exp(log(u)) = u`
//! assume the expression is defined):
//! - `abs`: exact on numbers and on constants whose sign an interval enclosure decides;
//!   `abs(c*u) = |c|*abs(u)`; `abs` of an even power, an even root, `exp(u)`, `abs(u)` is itself.
//! - `sin`, `cos`, `tan`: the argument's multiple of `pi` is reduced (`sin(u + pi) = -sin(u)`),
//!   odd/even symmetry makes the argument's leading term positive (`sin(-x) = -sin(x)`,
//!   `cos(-x) = cos(x)`), and rational multiples of `pi` with denominator 1, 2, 3, 4, 5 or 6
//!   have exact values (`tan(pi/3) = sqrt(3)`, `cos(2*pi/5) = (sqrt(5) - 1)/4`); `tan(pi/2)`
//!   stays unevaluated (undefined).
//! - `asin`, `acos`, `atan` at `0, 1/2, sqrt(2)/2, sqrt(3)/2, 1` (and `sqrt(3)/3, sqrt(3)` for
//!   `atan`) and their negatives; `asin(-u) = -asin(u)`, `atan(-u) = -atan(u)`.
//! - `exp(0) = 1`, `log(1) = 0`, `log(exp(u)) = u`, `exp(log(u)) = u`.

use crate::expr::{Expr, Func};
use crate::number::Rational;
use num_traits::{One, Signed, Zero};

impl Expr {
    /// The canonical form of `f(arg)`.
    pub fn func(f: Func, arg: Expr) -> Expr {
        match f {
            Func::Abs => abs(arg),
            Func::Sin | Func::Cos | Func::Tan => trig(f, arg),
            Func::Asin | Func::Acos | Func::Atan => inverse_trig(f, arg),
            Func::Exp => match arg {
                a if a.is_zero() => Expr::one(),
                Expr::Func(Func::Log, u) => *u,
                a => Expr::Func(Func::Exp, Box::new(a)),
            },
            Func::Log => match arg {
                a if a.is_one() => Expr::zero(),
                Expr::Func(Func::Exp, u) => *u,
                a => Expr::Func(Func::Log, Box::new(a)),
            },
        }
    }

    /// `pi * k` for a rational `k`.
    pub fn pi_times(k: Rational) -> Expr {
        Expr::mul_all([Expr::Num(k), Expr::Pi])
    }
}

/// Whether `e` is nonnegative wherever it is defined, by its form alone.
fn nonnegative_by_form(e: &Expr) -> bool {
    match e {
        Expr::Num(q) => !q.is_negative(),
        Expr::Pi => true,
        Expr::Func(Func::Abs | Func::Exp | Func::Acos, _) => true,
        Expr::Pow(b, x) => match x.as_rational() {
            Some(r) => !r.numer().bit(0) || !r.denom().bit(0) || nonnegative_by_form(b),
            None => nonnegative_by_form(b),
        },
        Expr::Mul(fs) => fs.iter().all(nonnegative_by_form),
        Expr::Add(ts) => ts.iter().all(nonnegative_by_form),
        _ => false,
    }
}

/// `abs(arg)`.
fn abs(arg: Expr) -> Expr {
    if nonnegative_by_form(&arg) {
        return arg;
    }
    if let Expr::Num(q) = &arg {
        return Expr::Num(q.abs());
    }
    if let Expr::Mul(fs) = &arg {
        if let Some(Expr::Num(c)) = fs.first() {
            let c = c.abs();
            let (_, rest) = arg.split_coefficient();
            return Expr::mul_all([Expr::Num(c), abs(rest)]);
        }
    }
    if arg.is_constant() {
        match crate::assume::Assumptions::new().sign(&arg) {
            crate::assume::Sign::Positive | crate::assume::Sign::NonNegative => return arg,
            crate::assume::Sign::Negative | crate::assume::Sign::NonPositive => return -arg,
            crate::assume::Sign::Zero => return Expr::zero(),
            _ => {}
        }
    }
    Expr::Func(Func::Abs, Box::new(arg))
}

/// Split `e` into `k*pi + rest` with rational `k`.
fn split_pi(e: Expr) -> (Rational, Expr) {
    fn pi_coefficient(t: &Expr) -> Option<Rational> {
        match t {
            Expr::Pi => Some(Rational::one()),
            Expr::Mul(fs) if fs.len() == 2 && fs[1] == Expr::Pi => fs[0].as_rational().cloned(),
            _ => None,
        }
    }
    match e {
        Expr::Add(ts) => {
            let mut k = Rational::zero();
            let mut rest = Vec::new();
            for t in ts {
                match pi_coefficient(&t) {
                    Some(c) => k += c,
                    None => rest.push(t),
                }
            }
            (k, Expr::add_all(rest))
        }
        e => match pi_coefficient(&e) {
            Some(k) => (k, Expr::zero()),
            None => (Rational::zero(), e),
        },
    }
}

/// Whether the canonical form of `e` leads with a negative sign: a negative number, a product
/// with a negative coefficient, or a sum whose least term (ignoring coefficients and the
/// constant) has a negative coefficient. Stable under negation, so flipping terminates.
pub(crate) fn leads_negative(e: &Expr) -> bool {
    match e {
        Expr::Num(q) => q.is_negative(),
        Expr::Mul(fs) => matches!(fs.first(), Some(Expr::Num(q)) if q.is_negative()),
        Expr::Add(ts) => ts
            .iter()
            .filter(|t| !matches!(t, Expr::Num(_)))
            .map(|t| t.clone().split_coefficient())
            .min_by(|a, b| a.1.cmp(&b.1))
            .is_some_and(|(c, _)| c.is_negative()),
        _ => false,
    }
}

/// `x mod m` in `[0, m)` for rationals.
fn rem_euclid(x: &Rational, m: &Rational) -> Rational {
    let q = (x / m).floor();
    x - q * m
}

/// `(cos(k*pi), sin(k*pi))` for `k` in `[0, 1/2]` a multiple of `1/4`, `1/5` or `1/6`, else
/// `None`. The one table of exact trigonometric values (the shapes' vertices use it too):
/// `cos(pi/5) = (1 + sqrt(5))/4`, `cos(2 pi/5) = (sqrt(5) - 1)/4`,
/// `sin(pi/5) = sqrt(10 - 2 sqrt(5))/4`, `sin(2 pi/5) = sqrt(10 + 2 sqrt(5))/4`.
fn first_quadrant(k: &Rational) -> Option<(Expr, Expr)> {
    let sixty = k * Rational::from_integer(60.into());
    if !sixty.is_integer() {
        return None;
    }
    let half_sqrt = |n: i64| Expr::int(n).sqrt() / Expr::int(2);
    let sqrt5 = || Expr::int(5).sqrt();
    let quarter = || Expr::rat(1, 4);
    Some(
        match num_traits::ToPrimitive::to_i64(&sixty.to_integer())? {
            0 => (Expr::one(), Expr::zero()),
            10 => (half_sqrt(3), Expr::rat(1, 2)),
            12 => (
                (Expr::one() + sqrt5()) * quarter(),
                (Expr::int(10) - Expr::int(2) * sqrt5()).sqrt() * quarter(),
            ),
            15 => (half_sqrt(2), half_sqrt(2)),
            20 => (Expr::rat(1, 2), half_sqrt(3)),
            24 => (
                (sqrt5() - Expr::one()) * quarter(),
                (Expr::int(10) + Expr::int(2) * sqrt5()).sqrt() * quarter(),
            ),
            30 => (Expr::zero(), Expr::one()),
            _ => return None,
        },
    )
}

/// `sin(k*pi)` for `k` in `[0, 1)`, from [`first_quadrant`] (`sin(pi - x) = sin(x)`).
fn exact_sin(k: &Rational) -> Option<Expr> {
    let half = Rational::new(1.into(), 2.into());
    if *k <= half {
        first_quadrant(k).map(|(_, s)| s)
    } else {
        first_quadrant(&(Rational::one() - k)).map(|(_, s)| s)
    }
}

/// `cos(k*pi)` for `k` in `[0, 1)`, from [`first_quadrant`] (`cos(pi - x) = -cos(x)`).
fn exact_cos(k: &Rational) -> Option<Expr> {
    let half = Rational::new(1.into(), 2.into());
    if *k <= half {
        first_quadrant(k).map(|(c, _)| c)
    } else {
        first_quadrant(&(Rational::one() - k)).map(|(c, _)| -c)
    }
}

/// `sin`, `cos` or `tan` of `arg`.
fn trig(f: Func, arg: Expr) -> Expr {
    let (mut k, mut rest) = split_pi(arg);
    let mut negate = false;
    if leads_negative(&rest) || (rest.is_zero() && k.is_negative()) {
        rest = -rest;
        k = -k;
        negate = f != Func::Cos;
    }
    let one = Rational::one();
    if f == Func::Tan {
        k = rem_euclid(&k, &one);
    } else {
        k = rem_euclid(&k, &Rational::from_integer(2.into()));
        if k >= one {
            k -= &one;
            negate = !negate;
        }
    }
    let value = if rest.is_zero() {
        match f {
            Func::Sin => exact_sin(&k),
            Func::Cos => exact_cos(&k),
            _ => match (exact_sin(&k), exact_cos(&k)) {
                (Some(s), Some(c)) if !c.is_zero() => Some(s / c),
                _ => None,
            },
        }
    } else {
        None
    };
    let v =
        value.unwrap_or_else(|| Expr::Func(f, Box::new(Expr::add_all([rest, Expr::pi_times(k)]))));
    if negate {
        -v
    } else {
        v
    }
}

/// The angle `a` in `[0, pi/2]` with `sin(a) = v`, for the standard values `v`.
fn standard_asin(v: &Expr) -> Option<Expr> {
    let half_sqrt = |n: i64| Expr::int(n).sqrt() / Expr::int(2);
    let table = [
        (Expr::zero(), Rational::zero()),
        (Expr::rat(1, 2), Rational::new(1.into(), 6.into())),
        (half_sqrt(2), Rational::new(1.into(), 4.into())),
        (half_sqrt(3), Rational::new(1.into(), 3.into())),
        (Expr::one(), Rational::new(1.into(), 2.into())),
    ];
    table
        .into_iter()
        .find(|(s, _)| s == v)
        .map(|(_, k)| Expr::pi_times(k))
}

/// `asin`, `acos` or `atan` of `arg`.
fn inverse_trig(f: Func, arg: Expr) -> Expr {
    if leads_negative(&arg) {
        let pos = inverse_trig(f, -arg);
        return match f {
            Func::Acos => Expr::Pi - pos,
            _ => -pos,
        };
    }
    let exact = match f {
        Func::Asin => standard_asin(&arg),
        Func::Acos => {
            standard_asin(&arg).map(|a| Expr::pi_times(Rational::new(1.into(), 2.into())) - a)
        }
        _ => {
            let sqrt3 = Expr::int(3).sqrt();
            let table = [
                (Expr::zero(), Rational::zero()),
                (
                    sqrt3.clone() / Expr::int(3),
                    Rational::new(1.into(), 6.into()),
                ),
                (Expr::one(), Rational::new(1.into(), 4.into())),
                (sqrt3, Rational::new(1.into(), 3.into())),
            ];
            table
                .into_iter()
                .find(|(s, _)| *s == arg)
                .map(|(_, k)| Expr::pi_times(k))
        }
    };
    exact.unwrap_or_else(|| Expr::Func(f, Box::new(arg)))
}
