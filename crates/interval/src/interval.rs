//! Outward-rounded enclosures of real values, and their arithmetic.
//!
//! This file is also emitted into the Rust modules `corners region --format rust` generates
//! (inside `mod corners_interval`), so it stays self-contained: no `use`, no allocation,
//! `core` only; the elementary functions are `super::elementary::{sin, cos, tan, asin, acos,
//! atan, exp, ln, powf, sqrt}` (`libm`'s in the crate, std's in a generated module).
//!
//! # Enclosures
//! An [`Enclosure`] is a closed interval `[lo, hi]` of reals and a flag `nan`, "the value may
//! be undefined". Each operation maps enclosures of its operands to an enclosure of every real
//! result:
//!
//! - `+ - * /`, `sqrt` and `powi` (repeated squaring, each product rounded outward) are
//!   correctly rounded in IEEE 754, so their bounds are widened by one unit in the last place
//!   (`x ± max(|x| 2^-52, 2^-1074)`, which reaches past the neighbouring float);
//! - `sin cos tan asin acos atan exp ln` and `powf` (also the odd roots) have an error below 1
//!   ulp in `libm` (a port of musl, whose documented error is below 1 ulp for each of them; so
//!   is glibc's, std's on Linux, for these functions on x86_64), and their bounds are widened
//!   by `4 |x| 2^-52 + 4 2^-1074` (three ulps and more, after the rounding of the widening
//!   itself). Monotone functions are evaluated at the ends; `sin` and `cos` also where the
//!   derivative's sign at the ends does not prove monotonicity (then an extremum `±1` is
//!   added), `tan` only between poles;
//! - a division by an interval holding 0 and `powf` of a base not surely positive give the
//!   unknown value `[-inf, inf]`, maybe undefined.
//!
//! An operand outside a function's domain over its whole enclosure (`sqrt` of a negative
//! interval, an input NaN) is *surely undefined*; partly outside, the result is the image of
//! the part inside, maybe undefined.
//!
//! Comparisons of enclosures and the piecewise pick are in the sibling file `truth.rs`.

const INF: f64 = f64::INFINITY;
/// `2^-52`: one ulp of a number in `[1, 2)`.
const U: f64 = f64::EPSILON;
/// `2^-1074`: the smallest subnormal, the spacing of the floats near zero.
const TINY: f64 = f64::from_bits(1);

/// An enclosure of a register's value: every real in `[lo, hi]`, and NaN too when `nan`.
///
/// ```
/// use corners_interval::Enclosure;
/// let e = Enclosure::point(2.0);
/// assert!(e.lo == 2.0 && e.hi == 2.0 && !e.nan);
/// assert!(Enclosure::point(f64::NAN).nan);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Enclosure {
    /// The least real value.
    pub lo: f64,
    /// The greatest real value.
    pub hi: f64,
    /// Whether the value may be undefined (NaN in plain evaluation).
    pub nan: bool,
}

impl Enclosure {
    /// A register no instruction has written yet (reads as [`Enclosure::UNKNOWN`]).
    pub const UNWRITTEN: Enclosure = Enclosure {
        lo: INF,
        hi: -INF,
        nan: false,
    };
    /// Any value, defined or not.
    pub const UNKNOWN: Enclosure = Enclosure {
        lo: -INF,
        hi: INF,
        nan: true,
    };
    /// Surely undefined (no real value).
    pub const UNDEFINED: Enclosure = Enclosure {
        lo: INF,
        hi: -INF,
        nan: true,
    };

    /// The exact value `x` (surely undefined if `x` is NaN).
    pub fn point(x: f64) -> Enclosure {
        if x.is_nan() {
            Enclosure::UNDEFINED
        } else {
            Enclosure {
                lo: x,
                hi: x,
                nan: false,
            }
        }
    }

    /// The enclosure `[lo, hi]`, maybe undefined when `nan`.
    #[inline(always)]
    pub fn new(lo: f64, hi: f64, nan: bool) -> Enclosure {
        Enclosure { lo, hi, nan }
    }

    /// Whether some real value is possible (false: surely undefined).
    #[inline(always)]
    pub fn defined(self) -> bool {
        self.lo <= self.hi
    }

    /// The smallest enclosure of both.
    #[inline(always)]
    pub fn hull(self, o: Enclosure) -> Enclosure {
        Enclosure::new(self.lo.min(o.lo), self.hi.max(o.hi), self.nan | o.nan)
    }

    /// The negation (exact).
    #[inline(always)]
    pub fn negated(self) -> Enclosure {
        Enclosure::new(-self.hi, -self.lo, self.nan)
    }

    /// The same, maybe undefined also when `nan`.
    #[inline(always)]
    pub fn or_nan(self, nan: bool) -> Enclosure {
        Enclosure::new(self.lo, self.hi, self.nan | nan)
    }

    /// A result as stored: bounds that are NaN or out of order (an overflow met an infinity)
    /// become [`Enclosure::UNKNOWN`], except the surely undefined value.
    #[inline(always)]
    pub fn normal(self) -> Enclosure {
        // Built from its fields, not copied whole: a whole copy of the struct (its padding
        // included) through the stack cost store-forwarding stalls in `Program::eval_conservative`.
        let keep = self.lo <= self.hi || (self.nan && self.lo == INF && self.hi == -INF);
        Enclosure {
            lo: if keep { self.lo } else { -INF },
            hi: if keep { self.hi } else { INF },
            nan: self.nan || !keep,
        }
    }
}

/// A lower bound of every real that a correctly rounded result `x` may stand for.
#[inline(always)]
pub fn dn(x: f64) -> f64 {
    x - (x.abs() * U).max(TINY)
}

/// An upper bound of every real that a correctly rounded result `x` may stand for.
#[inline(always)]
pub fn up(x: f64) -> f64 {
    x + (x.abs() * U).max(TINY)
}

/// [`dn`] for a `libm` result (error below 1 ulp): four ulps of widening.
#[inline(always)]
pub fn dn4(x: f64) -> f64 {
    x - (x.abs() * (4.0 * U)).max(4.0 * TINY)
}

/// [`up`] for a `libm` result.
#[inline(always)]
pub fn up4(x: f64) -> f64 {
    x + (x.abs() * (4.0 * U)).max(4.0 * TINY)
}

/// `f` of `x`; surely undefined in, surely undefined out.
#[inline(always)]
pub fn un(x: Enclosure, f: impl Fn(Enclosure) -> Enclosure) -> Enclosure {
    if x.defined() {
        f(x).or_nan(x.nan).normal()
    } else {
        x
    }
}

/// `f` of `x` and `y`; surely undefined if either is.
#[inline(always)]
pub fn bin(x: Enclosure, y: Enclosure, f: impl Fn(Enclosure, Enclosure) -> Enclosure) -> Enclosure {
    if x.defined() && y.defined() {
        f(x, y).or_nan(x.nan | y.nan).normal()
    } else {
        Enclosure::UNDEFINED
    }
}

/// `x + y` of the enclosed values.
#[inline(always)]
pub fn add(x: Enclosure, y: Enclosure) -> Enclosure {
    Enclosure::new(dn(x.lo + y.lo), up(x.hi + y.hi), false)
}

/// `x − y` of the enclosed values.
#[inline(always)]
pub fn sub(x: Enclosure, y: Enclosure) -> Enclosure {
    Enclosure::new(dn(x.lo - y.hi), up(x.hi - y.lo), false)
}

/// `exp` (increasing, positive).
#[inline(always)]
pub fn exp(x: Enclosure) -> Enclosure {
    Enclosure::new(
        dn4(super::elementary::exp(x.lo)).max(0.0),
        up4(super::elementary::exp(x.hi)),
        false,
    )
}

/// `atan` (increasing).
#[inline(always)]
pub fn atan(x: Enclosure) -> Enclosure {
    Enclosure::new(
        dn4(super::elementary::atan(x.lo)),
        up4(super::elementary::atan(x.hi)),
        false,
    )
}

impl core::ops::Add for Enclosure {
    type Output = Enclosure;
    #[inline(always)]
    fn add(self, o: Enclosure) -> Enclosure {
        bin(self, o, add)
    }
}

impl core::ops::Sub for Enclosure {
    type Output = Enclosure;
    #[inline(always)]
    fn sub(self, o: Enclosure) -> Enclosure {
        bin(self, o, sub)
    }
}

impl core::ops::Mul for Enclosure {
    type Output = Enclosure;
    #[inline(always)]
    fn mul(self, o: Enclosure) -> Enclosure {
        bin(self, o, mul)
    }
}

impl core::ops::Div for Enclosure {
    type Output = Enclosure;
    #[inline(always)]
    fn div(self, o: Enclosure) -> Enclosure {
        bin(self, o, div)
    }
}

impl core::ops::Neg for Enclosure {
    type Output = Enclosure;
    #[inline(always)]
    fn neg(self) -> Enclosure {
        un(self, Enclosure::negated)
    }
}

/// The operations of generated code, named as `f64`'s methods.
impl Enclosure {
    /// A constant of a program or a formula: every real that rounds to `c` (its neighbouring
    /// floats included), such as `1/10` for `0.1` or pi for `PI`.
    #[inline(always)]
    pub fn constant(c: f64) -> Enclosure {
        Enclosure::new(dn(c), up(c), false).normal()
    }

    /// `self^n` (integer `n`).
    #[inline(always)]
    pub fn powi(self, n: i32) -> Enclosure {
        if n == 0 {
            return Enclosure::point(1.0);
        }
        un(self, |x| powi(x, n))
    }

    /// `self^q`, defined here only for a base surely positive.
    #[inline(always)]
    pub fn powf(self, q: Enclosure) -> Enclosure {
        bin(self, q, pow_positive_base)
    }

    /// `|self|^q`, negated for a negative value when `odd` (a real odd root).
    #[inline(always)]
    pub fn odd_root(self, q: Enclosure, odd: bool) -> Enclosure {
        un(self, |x| odd_root(x, q, odd))
    }

    /// `√self`.
    #[inline(always)]
    pub fn sqrt(self) -> Enclosure {
        un(self, sqrt)
    }

    /// `|self|`.
    #[inline(always)]
    pub fn abs(self) -> Enclosure {
        un(self, abs)
    }

    /// `sin self`.
    #[inline(always)]
    pub fn sin(self) -> Enclosure {
        un(self, |x| {
            periodic(x, super::elementary::sin, super::elementary::cos)
        })
    }

    /// `cos self`.
    #[inline(always)]
    pub fn cos(self) -> Enclosure {
        un(self, |x| {
            periodic(x, super::elementary::cos, |t| -super::elementary::sin(t))
        })
    }

    /// `tan self`.
    #[inline(always)]
    pub fn tan(self) -> Enclosure {
        un(self, tan)
    }

    /// `asin self`.
    #[inline(always)]
    pub fn asin(self) -> Enclosure {
        un(self, |x| arc(x, super::elementary::asin, false))
    }

    /// `acos self`.
    #[inline(always)]
    pub fn acos(self) -> Enclosure {
        un(self, |x| arc(x, super::elementary::acos, true))
    }

    /// `atan self`.
    #[inline(always)]
    pub fn atan(self) -> Enclosure {
        un(self, atan)
    }

    /// `exp self`.
    #[inline(always)]
    pub fn exp(self) -> Enclosure {
        un(self, exp)
    }

    /// `ln self` (`ln 0 = −∞`, as in plain evaluation).
    #[inline(always)]
    pub fn ln(self) -> Enclosure {
        un(self, ln)
    }
}

/// `x * x`: never negative.
#[inline]
pub fn square(x: Enclosure) -> Enclosure {
    let (l, h) = (x.lo * x.lo, x.hi * x.hi);
    if x.lo >= 0.0 {
        Enclosure::new(dn(l).max(0.0), up(h), false)
    } else if x.hi <= 0.0 {
        Enclosure::new(dn(h).max(0.0), up(l), false)
    } else {
        Enclosure::new(0.0, up(l.max(h)), false)
    }
}

/// The four end products; `0 * inf` (NaN) is skipped by `min`/`max`, as the product of 0 and
/// any finite value is 0.
#[inline]
pub fn mul(x: Enclosure, y: Enclosure) -> Enclosure {
    let (a, b, c, d) = (x.lo * y.lo, x.lo * y.hi, x.hi * y.lo, x.hi * y.hi);
    Enclosure::new(
        dn(a.min(b).min(c.min(d))),
        up(a.max(b).max(c.max(d))),
        false,
    )
}

/// `x / y`: unknown when `y` may be 0.
#[inline]
pub fn div(x: Enclosure, y: Enclosure) -> Enclosure {
    if y.lo <= 0.0 && y.hi >= 0.0 {
        return Enclosure::UNKNOWN;
    }
    let (a, b, c, d) = (x.lo / y.lo, x.lo / y.hi, x.hi / y.lo, x.hi / y.hi);
    Enclosure::new(
        dn(a.min(b).min(c.min(d))),
        up(a.max(b).max(c.max(d))),
        false,
    )
}

/// `|x|`.
#[inline]
pub fn abs(x: Enclosure) -> Enclosure {
    if x.lo >= 0.0 {
        x
    } else if x.hi <= 0.0 {
        x.negated()
    } else {
        Enclosure::new(0.0, (-x.lo).max(x.hi), false)
    }
}

/// `v^m` for `v >= 0` by repeated squaring, each product rounded down (`up` false) or up.
#[inline]
pub fn pow_dir(v: f64, mut m: u32, upward: bool) -> f64 {
    let round = |x: f64| if upward { up(x) } else { dn(x).max(0.0) };
    let (mut acc, mut b) = (1.0, v);
    loop {
        if m & 1 == 1 {
            acc = round(acc * b);
        }
        m >>= 1;
        if m == 0 {
            return acc;
        }
        b = round(b * b);
    }
}

/// `x^n`, `n != 0`: `x^|n|` from the ends (monotone on each sign), then its reciprocal.
#[inline]
pub fn powi(x: Enclosure, n: i32) -> Enclosure {
    let m = n.unsigned_abs();
    let p = |v: f64, upward: bool| pow_dir(v, m, upward);
    let pos = if x.lo >= 0.0 {
        Enclosure::new(p(x.lo, false), p(x.hi, true), false)
    } else if m & 1 == 1 {
        // Odd: increasing through 0.
        let lo = -p(-x.lo, true);
        let hi = if x.hi >= 0.0 {
            p(x.hi, true)
        } else {
            -p(-x.hi, false)
        };
        Enclosure::new(lo, hi, false)
    } else if x.hi <= 0.0 {
        Enclosure::new(p(-x.hi, false), p(-x.lo, true), false)
    } else {
        Enclosure::new(0.0, p((-x.lo).max(x.hi), true), false)
    };
    if n > 0 {
        pos
    } else if pos.lo <= 0.0 && pos.hi >= 0.0 {
        Enclosure::UNKNOWN
    } else {
        Enclosure::new(dn(1.0 / pos.hi), up(1.0 / pos.lo), false)
    }
}

/// `√x` on the nonnegative part of `x`.
#[inline]
pub fn sqrt(x: Enclosure) -> Enclosure {
    if x.hi < 0.0 {
        return Enclosure::UNDEFINED;
    }
    let lo = if x.lo > 0.0 {
        dn(super::elementary::sqrt(x.lo)).max(0.0)
    } else {
        0.0
    };
    Enclosure::new(lo, up(super::elementary::sqrt(x.hi)), x.lo < 0.0)
}

/// `b^q` for `b >= 0` from the corners of the box: `b^q = exp(q ln b)` is monotone in `b` for
/// each `q` and in `q` for each `b`, so its extremes over the box are at corners.
#[inline]
pub fn pow_corners(b: Enclosure, q: Enclosure) -> Enclosure {
    let (w, x, y, z) = (
        super::elementary::powf(b.lo, q.lo),
        super::elementary::powf(b.lo, q.hi),
        super::elementary::powf(b.hi, q.lo),
        super::elementary::powf(b.hi, q.hi),
    );
    let lo = dn4(w.min(x).min(y.min(z))).max(0.0);
    // 0 to a negative power: undefined over the reals.
    Enclosure::new(lo, up4(w.max(x).max(y.max(z))), b.lo <= 0.0 && q.lo < 0.0)
}

/// An odd root: `|x|^q`, negated for a negative `x` when `odd`.
#[inline]
pub fn odd_root(x: Enclosure, q: Enclosure, odd: bool) -> Enclosure {
    let mag = |lo: f64, hi: f64| pow_corners(Enclosure::new(lo, hi, false), q);
    let sign = |e: Enclosure| if odd { e.negated() } else { e };
    if x.lo >= 0.0 {
        mag(x.lo, x.hi)
    } else if x.hi <= 0.0 {
        sign(mag(-x.hi, -x.lo))
    } else {
        sign(mag(0.0, -x.lo)).hull(mag(0.0, x.hi))
    }
}

/// `x^y`: defined here only for a base surely positive.
#[inline]
pub fn pow_positive_base(x: Enclosure, y: Enclosure) -> Enclosure {
    if x.lo > 0.0 {
        pow_corners(x, y)
    } else {
        Enclosure::UNKNOWN
    }
}

/// `sin` or `cos` (`f`, with derivative `df`) over `x`. On an interval narrower than 1 (< pi),
/// `df` surely of one sign at both ends has no zero inside, so `f` is monotone; otherwise an
/// extremum may lie inside, a maximum only if `f > 0` at both ends (a minimum, where `f = -1`,
/// is more than pi/2 from any point where `f > 0`), a minimum only if `f < 0` at both. An
/// infinite end may stand for an infinite value (an infinite input, or an overflow in plain
/// evaluation), whose `sin` and `cos` are NaN: the result may then be undefined.
#[inline]
pub fn periodic(x: Enclosure, f: fn(f64) -> f64, df: fn(f64) -> f64) -> Enclosure {
    if !(x.lo > -INF && x.hi < INF) {
        return Enclosure::new(-1.0, 1.0, true);
    }
    let all = Enclosure::new(-1.0, 1.0, false);
    let width = x.hi - x.lo;
    if width.is_nan() || width >= 1.0 {
        return all;
    }
    let (a, b) = (f(x.lo), f(x.hi));
    let (da, db) = (df(x.lo), df(x.hi));
    let e = if dn4(da) > 0.0 && dn4(db) > 0.0 {
        Enclosure::new(dn4(a), up4(b), false)
    } else if up4(da) < 0.0 && up4(db) < 0.0 {
        Enclosure::new(dn4(b), up4(a), false)
    } else if dn4(a) > 0.0 && dn4(b) > 0.0 {
        Enclosure::new(dn4(a.min(b)), 1.0, false)
    } else if up4(a) < 0.0 && up4(b) < 0.0 {
        Enclosure::new(-1.0, up4(a.max(b)), false)
    } else {
        all
    };
    Enclosure::new(e.lo.max(-1.0), e.hi.min(1.0), false)
}

/// `tan` between two poles (`cos` surely of one sign at both ends of an interval < pi).
#[inline]
pub fn tan(x: Enclosure) -> Enclosure {
    let width = x.hi - x.lo;
    if width.is_nan() || width >= 1.0 {
        return Enclosure::UNKNOWN;
    }
    let (ca, cb) = (super::elementary::cos(x.lo), super::elementary::cos(x.hi));
    if (dn4(ca) > 0.0 && dn4(cb) > 0.0) || (up4(ca) < 0.0 && up4(cb) < 0.0) {
        Enclosure::new(
            dn4(super::elementary::tan(x.lo)),
            up4(super::elementary::tan(x.hi)),
            false,
        )
    } else {
        Enclosure::UNKNOWN
    }
}

/// `asin` (increasing) or `acos` (`decreasing`) on the part of `x` in `[-1, 1]`.
#[inline]
pub fn arc(x: Enclosure, f: fn(f64) -> f64, decreasing: bool) -> Enclosure {
    if x.hi < -1.0 || x.lo > 1.0 {
        return Enclosure::UNDEFINED;
    }
    let (a, b) = (f(x.lo.max(-1.0)), f(x.hi.min(1.0)));
    let (l, h) = if decreasing { (b, a) } else { (a, b) };
    Enclosure::new(dn4(l), up4(h), x.lo < -1.0 || x.hi > 1.0)
}

/// `ln` on the positive part of `x` (`ln 0 = -inf`, as in plain evaluation).
#[inline]
pub fn ln(x: Enclosure) -> Enclosure {
    if x.hi < 0.0 {
        return Enclosure::UNDEFINED;
    }
    let lo = if x.lo > 0.0 {
        dn4(super::elementary::ln(x.lo))
    } else {
        -INF
    };
    let hi = if x.hi > 0.0 {
        up4(super::elementary::ln(x.hi))
    } else {
        -INF
    };
    Enclosure::new(lo, hi, x.lo <= 0.0)
}
