//! Closed intervals of reals with outward rounding, and sound interval evaluation.
//!
//! Every operation returns an enclosure of the exact real result: the arithmetic operations
//! round their bounds outward by one ulp (IEEE operations are correctly rounded to nearest, so
//! the exact result lies within one ulp); `sqrt` likewise; the transcendental functions of
//! `std` (not correctly rounded, but within one or two ulps on the supported platforms) are
//! widened by [`LIBM_ULPS`] ulps. `None` means no enclosure could be given: a possible domain
//! violation (`log` of an interval reaching 0, division by an interval containing 0, `tan`
//! across a pole, an unset symbol, a piecewise expression where possibly no branch applies).

use crate::expr::{Expr, Func};
use crate::formula::{Formula, Rel};
use crate::number::Rational;
use num_traits::ToPrimitive;

/// Ulps added on each side of a `std` transcendental function's result.
pub const LIBM_ULPS: u32 = 4;

/// A closed interval `[lo, hi]` of reals (bounds may be infinite, never NaN, `lo <= hi`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// Lower bound.
    pub lo: f64,
    /// Upper bound.
    pub hi: f64,
}

/// The next `f64` above `x` (`f64::next_up`, spelled out for the MSRV).
pub fn next_up(x: f64) -> f64 {
    if x.is_nan() || x == f64::INFINITY {
        return x;
    }
    if x == 0.0 {
        return f64::from_bits(1);
    }
    let bits = x.to_bits();
    if x > 0.0 {
        f64::from_bits(bits + 1)
    } else {
        f64::from_bits(bits - 1)
    }
}

/// The next `f64` below `x`.
pub fn next_down(x: f64) -> f64 {
    -next_up(-x)
}

/// `x` moved down by `n` ulps.
fn down_by(mut x: f64, n: u32) -> f64 {
    for _ in 0..n {
        x = next_down(x);
    }
    x
}

/// `x` moved up by `n` ulps.
fn up_by(mut x: f64, n: u32) -> f64 {
    for _ in 0..n {
        x = next_up(x);
    }
    x
}

impl Interval {
    /// `[lo, hi]`, or `None` when a bound is NaN or `lo > hi`.
    pub fn new(lo: f64, hi: f64) -> Option<Interval> {
        if lo.is_nan() || hi.is_nan() || lo > hi {
            None
        } else {
            Some(Interval { lo, hi })
        }
    }

    /// The one-point interval `[x, x]` (`None` for NaN).
    pub fn point(x: f64) -> Option<Interval> {
        Interval::new(x, x)
    }

    /// An enclosure of the exact rational `q`.
    pub fn of_rational(q: &Rational) -> Option<Interval> {
        let v = q.to_f64()?;
        if q.is_integer() && v.abs() < 9.0e15 {
            return Interval::point(v);
        }
        Interval::new(next_down(v), next_up(v))
    }

    /// An enclosure of pi.
    pub fn pi() -> Interval {
        // The f64 nearest pi is below pi by about 1.2e-16.
        Interval {
            lo: std::f64::consts::PI,
            hi: next_up(std::f64::consts::PI),
        }
    }

    /// Whether `x` lies in the interval.
    pub fn contains(&self, x: f64) -> bool {
        self.lo <= x && x <= self.hi
    }

    /// The width `hi - lo` (rounded up).
    pub fn width(&self) -> f64 {
        next_up(self.hi - self.lo)
    }

    /// The smallest interval containing both.
    pub fn hull(&self, other: &Interval) -> Interval {
        Interval {
            lo: self.lo.min(other.lo),
            hi: self.hi.max(other.hi),
        }
    }

    /// Outward-rounded `self + other`.
    pub fn add(&self, other: &Interval) -> Option<Interval> {
        Interval::new(next_down(self.lo + other.lo), next_up(self.hi + other.hi))
    }

    /// `-self` (exact).
    pub fn neg(&self) -> Interval {
        Interval {
            lo: -self.hi,
            hi: -self.lo,
        }
    }

    /// Outward-rounded `self - other`.
    pub fn sub(&self, other: &Interval) -> Option<Interval> {
        self.add(&other.neg())
    }

    /// Outward-rounded `self * other`.
    pub fn mul(&self, other: &Interval) -> Option<Interval> {
        let mut lo = f64::INFINITY;
        let mut hi = f64::NEG_INFINITY;
        for a in [self.lo, self.hi] {
            for b in [other.lo, other.hi] {
                // 0 * inf: the true product of a zero bound with anything finite is 0, and
                // exact; every other product is rounded outward (one that underflowed to 0
                // is not 0: it widens to the smallest subnormals on both sides).
                let (l, h) = if a == 0.0 || b == 0.0 {
                    (0.0, 0.0)
                } else {
                    let p = a * b;
                    if p.is_nan() {
                        return None;
                    }
                    (next_down(p), next_up(p))
                };
                lo = lo.min(l);
                hi = hi.max(h);
            }
        }
        Interval::new(lo, hi)
    }

    /// Outward-rounded `1 / self`; `None` when `self` contains 0.
    pub fn recip(&self) -> Option<Interval> {
        if self.contains(0.0) {
            return None;
        }
        Interval::new(next_down(1.0 / self.hi), next_up(1.0 / self.lo))
    }

    /// Outward-rounded `self / other`; `None` when `other` contains 0.
    pub fn div(&self, other: &Interval) -> Option<Interval> {
        self.mul(&other.recip()?)
    }

    /// `|self|`.
    pub fn abs(&self) -> Interval {
        if self.lo >= 0.0 {
            *self
        } else if self.hi <= 0.0 {
            self.neg()
        } else {
            Interval {
                lo: 0.0,
                hi: (-self.lo).max(self.hi),
            }
        }
    }

    /// `self ^ n` for an integer `n`.
    pub fn powi(&self, n: i64) -> Option<Interval> {
        if n == 0 {
            return Interval::point(1.0);
        }
        if n < 0 {
            return self.powi(n.checked_neg()?)?.recip();
        }
        let n = u64::try_from(n).ok()?;
        if n % 2 == 0 {
            let a = self.abs();
            Interval::new(pow_round(a.lo, n, false), pow_round(a.hi, n, true))
        } else {
            Interval::new(signed_pow(self.lo, n, false), signed_pow(self.hi, n, true))
        }
    }

    /// Outward-rounded square root; `None` when the interval reaches below 0.
    pub fn sqrt(&self) -> Option<Interval> {
        if self.lo < 0.0 {
            return None;
        }
        Interval::new(next_down(self.lo.sqrt()).max(0.0), next_up(self.hi.sqrt()))
    }

    /// The real `q`-th root (`q >= 1`); `None` for even `q` when the interval reaches below 0.
    pub fn root(&self, q: u64) -> Option<Interval> {
        match q {
            0 => None,
            1 => Some(*self),
            2 => self.sqrt(),
            _ => {
                if q % 2 == 0 && self.lo < 0.0 {
                    return None;
                }
                Interval::new(odd_root(self.lo, q, false), odd_root(self.hi, q, true))
            }
        }
    }

    /// `self ^ (p/q)` with the real-root convention of [`Expr::eval`].
    pub fn pow_rational(&self, e: &Rational) -> Option<Interval> {
        let p = e.numer().to_i64()?;
        let q = e.denom().to_u64()?;
        self.root(q)?.powi(p)
    }

    /// `exp(self)`.
    pub fn exp(&self) -> Option<Interval> {
        Interval::new(
            down_by(self.lo.exp(), LIBM_ULPS).max(0.0),
            up_by(self.hi.exp(), LIBM_ULPS),
        )
    }

    /// `log(self)`; `None` unless the interval is positive.
    pub fn log(&self) -> Option<Interval> {
        if self.lo <= 0.0 {
            return None;
        }
        Interval::new(
            down_by(self.lo.ln(), LIBM_ULPS),
            up_by(self.hi.ln(), LIBM_ULPS),
        )
    }

    /// An upper bound of `log` over the interval (`hi > 0`).
    fn log_of_upper(&self) -> Option<f64> {
        (self.hi > 0.0).then(|| up_by(self.hi.ln(), LIBM_ULPS))
    }

    /// `sin(self)`.
    pub fn sin(&self) -> Option<Interval> {
        periodic(self, f64::sin, std::f64::consts::FRAC_PI_2)
    }

    /// `cos(self)`.
    pub fn cos(&self) -> Option<Interval> {
        periodic(self, f64::cos, 0.0)
    }

    /// `tan(self)`; `None` when the interval may contain a pole.
    pub fn tan(&self) -> Option<Interval> {
        if may_contain_critical(self, std::f64::consts::FRAC_PI_2)?.0 {
            return None;
        }
        Interval::new(
            down_by(self.lo.tan(), LIBM_ULPS),
            up_by(self.hi.tan(), LIBM_ULPS),
        )
    }

    /// `atan(self)`.
    pub fn atan(&self) -> Option<Interval> {
        let lim = next_up(std::f64::consts::FRAC_PI_2);
        Interval::new(
            down_by(self.lo.atan(), LIBM_ULPS).max(-lim),
            up_by(self.hi.atan(), LIBM_ULPS).min(lim),
        )
    }

    /// `asin(self)`; `None` unless the interval lies in `[-1, 1]`.
    pub fn asin(&self) -> Option<Interval> {
        if self.lo < -1.0 || self.hi > 1.0 {
            return None;
        }
        Interval::new(
            down_by(self.lo.asin(), LIBM_ULPS),
            up_by(self.hi.asin(), LIBM_ULPS),
        )
    }

    /// `acos(self)`; `None` unless the interval lies in `[-1, 1]`.
    pub fn acos(&self) -> Option<Interval> {
        if self.lo < -1.0 || self.hi > 1.0 {
            return None;
        }
        Interval::new(
            down_by(self.hi.acos(), LIBM_ULPS).max(0.0),
            up_by(self.lo.acos(), LIBM_ULPS),
        )
    }
}

/// `a ^ n` for `a >= 0`, rounded in the direction `up`.
fn pow_round(a: f64, n: u64, up: bool) -> f64 {
    let mut acc = 1.0;
    for _ in 0..n {
        let p = acc * a;
        acc = if p.is_infinite() {
            // Overflow: the exact power is finite, above the largest f64.
            if up {
                p
            } else {
                f64::MAX
            }
        } else if p == 0.0 {
            // Underflow (or a zero base): the exact power of a nonzero base is above 0.
            if up && a != 0.0 {
                next_up(0.0)
            } else {
                0.0
            }
        } else if up {
            next_up(p)
        } else {
            next_down(p)
        };
    }
    acc
}

/// `a ^ n` for odd `n`, rounded in the direction `up`.
fn signed_pow(a: f64, n: u64, up: bool) -> f64 {
    if a >= 0.0 {
        pow_round(a, n, up)
    } else {
        -pow_round(-a, n, !up)
    }
}

/// The real `q`-th root of `a` (`a >= 0` or `q` odd), rounded generously in the direction `up`.
fn odd_root(a: f64, q: u64, up: bool) -> f64 {
    if a == 0.0 || a.is_infinite() {
        return a;
    }
    let mag = a.abs().powf(1.0 / q as f64);
    // powf's error plus the rounding of 1/q: relative 1e-12 is far beyond both.
    let (small, big) = (mag * (1.0 - 1e-12), mag * (1.0 + 1e-12));
    if a > 0.0 {
        if up {
            big
        } else {
            small
        }
    } else if up {
        -small
    } else {
        -big
    }
}

/// Whether `x` may contain a point `phase + k*pi`, and whether such a `k` may be even / odd:
/// `(any, even, odd)`; `None` when the interval is too wide or too far out to tell.
fn may_contain_critical(x: &Interval, phase: f64) -> Option<(bool, bool, bool)> {
    if !(x.lo.is_finite() && x.hi.is_finite()) || x.lo.abs() > 1e9 || x.hi.abs() > 1e9 {
        return None;
    }
    let pi = std::f64::consts::PI;
    let t_lo = (x.lo - phase) / pi;
    let t_hi = (x.hi - phase) / pi;
    let margin = 1e-9 * (1.0 + t_lo.abs().max(t_hi.abs()));
    let k_lo = (t_lo - margin).ceil();
    let k_hi = (t_hi + margin).floor();
    if k_lo > k_hi {
        return Some((false, false, false));
    }
    let count = k_hi - k_lo + 1.0;
    let first_even = k_lo.rem_euclid(2.0) == 0.0;
    let even = count >= 2.0 || first_even;
    let odd = count >= 2.0 || !first_even;
    Some((true, even, odd))
}

/// The range of `sin` or `cos` over `x`, whose extrema lie at `phase + k*pi` (a maximum for
/// even `k`).
fn periodic(x: &Interval, f: fn(f64) -> f64, phase: f64) -> Option<Interval> {
    let full = Interval { lo: -1.0, hi: 1.0 };
    let Some((_, has_max, has_min)) = may_contain_critical(x, phase) else {
        return Some(full);
    };
    let (a, b) = (f(x.lo), f(x.hi));
    let lo = if has_min {
        -1.0
    } else {
        down_by(a.min(b), LIBM_ULPS).max(-1.0)
    };
    let hi = if has_max {
        1.0
    } else {
        up_by(a.max(b), LIBM_ULPS).min(1.0)
    };
    Interval::new(lo, hi)
}

/// A three-valued truth: `Some(b)` when decided, `None` when unknown.
fn rel_interval(d: &Interval, r: Rel) -> Option<bool> {
    let pos = d.lo > 0.0;
    let neg = d.hi < 0.0;
    let nonneg = d.lo >= 0.0;
    let nonpos = d.hi <= 0.0;
    let zero = d.lo == 0.0 && d.hi == 0.0;
    match r {
        Rel::Lt => decide(neg, nonneg),
        Rel::Le => decide(nonpos, pos),
        Rel::Gt => decide(pos, nonpos),
        Rel::Ge => decide(nonneg, neg),
        Rel::Eq => decide(zero, pos || neg),
        Rel::Ne => decide(pos || neg, zero),
    }
}

/// `Some(true)` if `yes`, `Some(false)` if `no`, else `None`.
fn decide(yes: bool, no: bool) -> Option<bool> {
    if yes {
        Some(true)
    } else if no {
        Some(false)
    } else {
        None
    }
}

/// Where an enclosure may leave out the points at which a function is applied outside its
/// real domain (`sqrt` of a negative, `log` of a nonpositive, `asin` beyond 1, ...): `None`
/// gives no enclosure when the box may reach such a point; `Some(flag)` encloses the values at
/// the points where the expression is defined and sets `flag` when it left some out.
type Partial<'a> = Option<&'a std::cell::Cell<bool>>;

/// `x` intersected with `[lo, hi]` in the partial mode (setting its flag when it cuts), `x`
/// itself when it lies inside, `None` otherwise.
fn restrict(x: Interval, lo: f64, hi: f64, partial: Partial) -> Option<Interval> {
    if x.lo >= lo && x.hi <= hi {
        return Some(x);
    }
    let flag = partial?;
    flag.set(true);
    Interval::new(x.lo.max(lo), x.hi.min(hi))
}

/// The last bound `narrowed` holds for `s`.
fn lookup(narrowed: &[(&str, Interval)], s: &str) -> Option<Interval> {
    narrowed
        .iter()
        .rev()
        .find(|(n, _)| *n == s)
        .map(|(_, i)| *i)
}

/// Where `cond` is `holds` and it bounds one symbol by a constant (`x <= c`, `c < x`, ...),
/// pushes that symbol's interval narrowed by the bound; `false` when nothing is left of it.
fn narrow<'a>(
    cond: &'a Formula,
    holds: bool,
    env: &dyn Fn(&str) -> Option<Interval>,
    narrowed: &mut Vec<(&'a str, Interval)>,
) -> bool {
    let Formula::Rel(a, r, b) = cond else {
        return true;
    };
    let (s, r, k) = match (a, b) {
        (Expr::Sym(s), k) => (s, *r, k),
        (k, Expr::Sym(s)) => (s, r.flip(), k),
        _ => return true,
    };
    let (Some(x), Some(k)) = (env(s), k.eval_interval(env)) else {
        return true;
    };
    let r = if holds { r } else { r.negate() };
    let (lo, hi) = match r {
        Rel::Lt | Rel::Le => (x.lo, x.hi.min(k.hi)),
        Rel::Gt | Rel::Ge => (x.lo.max(k.lo), x.hi),
        Rel::Eq | Rel::Ne => return true,
    };
    match Interval::new(lo, hi) {
        Some(i) => {
            narrowed.push((s.as_str(), i));
            true
        }
        None => false,
    }
}

impl Expr {
    /// A sound enclosure of the value when every symbol lies in the interval `env` gives it;
    /// `None` when none can be given (unset symbol, possible domain violation).
    pub fn eval_interval(&self, env: &dyn Fn(&str) -> Option<Interval>) -> Option<Interval> {
        self.enclose(env, None)
    }

    /// A sound enclosure of the value at the points of the box where the expression is defined
    /// (where [`Expr::eval`] is not NaN for a domain violation); `left_out` is set when the box
    /// may contain points where it is not, which the enclosure leaves out.
    pub fn eval_interval_where_defined(
        &self,
        env: &dyn Fn(&str) -> Option<Interval>,
        left_out: &std::cell::Cell<bool>,
    ) -> Option<Interval> {
        self.enclose(env, Some(left_out))
    }

    fn enclose(
        &self,
        env: &dyn Fn(&str) -> Option<Interval>,
        partial: Partial,
    ) -> Option<Interval> {
        let eval_interval =
            |e: &Expr, env: &dyn Fn(&str) -> Option<Interval>| e.enclose(env, partial);
        match self {
            Expr::Num(q) => Interval::of_rational(q),
            Expr::Pi => Some(Interval::pi()),
            Expr::Sym(s) => env(s),
            Expr::Add(ts) => {
                let mut acc = Interval::point(0.0)?;
                for t in ts {
                    acc = acc.add(&eval_interval(t, env)?)?;
                }
                Some(acc)
            }
            Expr::Mul(fs) => {
                let mut acc = Interval::point(1.0)?;
                for f in fs {
                    acc = acc.mul(&eval_interval(f, env)?)?;
                }
                Some(acc)
            }
            Expr::Pow(b, e) => {
                let base = eval_interval(b, env)?;
                match e.as_rational() {
                    Some(q) => {
                        let even = q.denom().to_u64().is_some_and(|d| d % 2 == 0);
                        let base = if even {
                            restrict(base, 0.0, f64::INFINITY, partial)?
                        } else {
                            base
                        };
                        base.pow_rational(q)
                    }
                    None => {
                        if base.lo <= 0.0 {
                            return None;
                        }
                        eval_interval(e, env)?.mul(&base.log()?)?.exp()
                    }
                }
            }
            Expr::Func(f, a) => {
                let x = eval_interval(a, env)?;
                match f {
                    Func::Abs => Some(x.abs()),
                    Func::Sin => x.sin(),
                    Func::Cos => x.cos(),
                    Func::Tan => x.tan(),
                    Func::Asin => restrict(x, -1.0, 1.0, partial)?.asin(),
                    Func::Acos => restrict(x, -1.0, 1.0, partial)?.acos(),
                    Func::Atan => x.atan(),
                    Func::Exp => x.exp(),
                    Func::Log if x.lo <= 0.0 && x.hi > 0.0 && partial.is_some() => {
                        // Near 0 the logarithm is unbounded below.
                        restrict(x, f64::MIN_POSITIVE, f64::INFINITY, partial)?;
                        Interval::new(f64::NEG_INFINITY, x.log_of_upper()?)
                    }
                    Func::Log => x.log(),
                }
            }
            Expr::Piecewise(branches) => {
                let mut acc: Option<Interval> = None;
                // In the partial mode, the bounds on single symbols that hold where the branch
                // at hand applies (earlier guards false, its own true): a branch is enclosed
                // only where it is taken, so `sqrt(100 - x^2)` behind `x >= 10` is defined.
                let mut excluded: Vec<(&str, Interval)> = Vec::new();
                for (value, cond) in branches {
                    let here = |s: &str| lookup(&excluded, s).or_else(|| env(s));
                    match cond.decide(&here, partial) {
                        Some(false) => continue,
                        decided => {
                            let mut taken = excluded.clone();
                            if partial.is_some() && !narrow(cond, true, &here, &mut taken) {
                                continue;
                            }
                            let v = value
                                .enclose(&|s| lookup(&taken, s).or_else(|| env(s)), partial)?;
                            acc = Some(match acc {
                                Some(a) => a.hull(&v),
                                None => v,
                            });
                            if decided == Some(true) {
                                return acc;
                            }
                            if partial.is_some() {
                                let mut rest = excluded.clone();
                                if !narrow(cond, false, &here, &mut rest) {
                                    // The later branches never apply.
                                    return acc;
                                }
                                excluded = rest;
                            }
                        }
                    }
                }
                // Possibly no branch applies.
                None
            }
            Expr::Root { coeffs, index } => {
                let c = coeffs
                    .iter()
                    .map(|k| eval_interval(k, env))
                    .collect::<Option<Vec<_>>>()?;
                crate::root::enclose_root(&c, *index)
            }
        }
    }
}

impl Formula {
    /// The truth value when every symbol lies in the interval `env` gives it: `Some(b)` when
    /// decided for every such point, `None` when unknown.
    pub fn eval_interval(&self, env: &dyn Fn(&str) -> Option<Interval>) -> Option<bool> {
        self.decide(env, None)
    }

    /// The truth value, as [`Formula::eval`] defines it, when every symbol lies in the interval
    /// `env` gives it, also where a function is applied outside its domain on part of the box:
    /// a relation with an undefined side is false there (NaN compares false; `!=` true).
    pub fn eval_interval_where_defined(
        &self,
        env: &dyn Fn(&str) -> Option<Interval>,
    ) -> Option<bool> {
        let flag = std::cell::Cell::new(false);
        self.decide(env, Some(&flag))
    }

    fn decide(&self, env: &dyn Fn(&str) -> Option<Interval>, partial: Partial) -> Option<bool> {
        let eval_interval =
            |p: &Formula, env: &dyn Fn(&str) -> Option<Interval>| p.decide(env, partial);
        match self {
            Formula::True => Some(true),
            Formula::False => Some(false),
            Formula::Rel(a, r, b) => {
                let Some(flag) = partial else {
                    let d = a.eval_interval(env)?.sub(&b.eval_interval(env)?)?;
                    return rel_interval(&d, *r);
                };
                let outer = flag.replace(false);
                let d = a.enclose(env, partial).zip(b.enclose(env, partial));
                let left_out = flag.replace(outer);
                let value = rel_interval(&d.and_then(|(a, b)| a.sub(&b))?, *r);
                // Where a side is undefined the relation is `*r == Ne`.
                match (left_out, value) {
                    (false, v) => v,
                    (true, Some(v)) if v == (*r == Rel::Ne) => Some(v),
                    _ => None,
                }
            }
            Formula::And(ps) => {
                let mut all = Some(true);
                for p in ps {
                    match eval_interval(p, env) {
                        Some(false) => return Some(false),
                        Some(true) => {}
                        None => all = None,
                    }
                }
                all
            }
            Formula::Or(ps) => {
                let mut any = Some(false);
                for p in ps {
                    match eval_interval(p, env) {
                        Some(true) => return Some(true),
                        Some(false) => {}
                        None => any = None,
                    }
                }
                any
            }
            Formula::Not(p) => eval_interval(p, env).map(|b| !b),
        }
    }
}
