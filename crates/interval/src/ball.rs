//! Midpoint-radius enclosures ("balls", as in Rump's and Arb's arithmetic): plain evaluation
//! with a running error bound, which certifies the path plain evaluation takes. The fast path
//! of conservative evaluation, shared by `corners-detect`'s `Program::eval_conservative` (its
//! `ball` module, the instruction loop) and the generated Rust modules (`{name}_certified`).
//!
//! This file is also emitted into the generated modules (as `corners_interval::ball`), so it
//! stays self-contained: no `use`, no allocation, `core` only; the elementary functions are
//! `super::elementary::{sin, cos, tan, atan, asin, acos, exp, ln, powf, sqrt}` (`libm`'s in the
//! crate, std's in a generated module).
//!
//! # Balls
//! A [`Ball`] holds a value `v` (plain evaluation's `f64`: the same operations on the same
//! values) and a radius `e` with `|x - v| <= e` for the exact real value `x` it stands for.
//! Inputs are exact (`e = 0`); a constant `c` stands for any real that rounds to it (`e =
//! 2^-52 |c| + 2^-1074`, widened). With `U = 2^-52` and `T = 2^-1074` (so a correctly rounded
//! `fl(t)` has `|t - fl(t)| <= U |fl(t)| + T`) each operation bounds its result's error by the
//! propagated error plus its own rounding:
//!
//! - `a ± b`: `ea + eb + U |v|`; `a * b`: `|a| eb + |b| ea + ea eb + U |v| + T`;
//! - `a / b`, only where `|b| > eb`: `(ea + (|v| (1 + 2U) + T) eb) / (|b| - eb) + U |v| + T`
//!   (from `x/y - a/b = ((x - a) b - a (y - b)) / (y b)`);
//! - `-a`, `|a|`: `ea`; `a^n` (`n >= 1`, repeated squaring, [`powi`]: at most 62 roundings,
//!   each a relative `U/2`): `n (|a| + ea)^(n-1) ea (1 + 64U) + 64U |v|` (the mean value
//!   theorem), only for `|v| >= 2^-960` (no underflow in the squarings); `a^0 = 1` exactly;
//!   `a^-n` is `1 / a^n` (so computed by [`powi`]): the quotient rule on the ball of `a^n`;
//! - `sqrt a`, only where `a > ea` (the operand is surely positive): `ea (1 + 2U) / v + U v +
//!   T` (`|sqrt x - sqrt a| = |x - a| / (sqrt x + sqrt a)`), and `U v + T` where `ea = 0 <= a`;
//! - `sin`, `cos`, `atan` (1-Lipschitz): `ea + 4U |v| + 4T`, the 4-ulp bound the
//!   `corners-interval` crate assumes of the elementary functions; `exp`, only where `ea <
//!   1/2` (then `e^ea - 1 <= 2 ea`): `(v (1 + 8U) + 4T) 2 ea + 4U |v| + 4T`; `ln`, only
//!   where `a > ea`: `ea / (a - ea) + 4U |v| + 4T` (the denominator rounded down);
//! - `asin`, `acos`, only where `m = |a| + ea < 1` (rounded up, so the ball is inside the
//!   domain `[-1, 1]`): `ea / sqrt(1 - m^2) + 4U |v| + 4T` (the derivative's largest
//!   magnitude `1 / sqrt(1 - t^2)` over the ball, at `|t| = m`; `1 - m^2` is computed as
//!   `(1 - m)(1 + m)` in three roundings and lowered by `4U` relative, its square root lowered
//!   by `2U`, so the denominator is below the real one), and `4U |v| + 4T` where `ea = 0` and
//!   `|a| <= 1`;
//! - `a^b` (`powf`), only where `a > ea` (the base surely positive, where `a^b = exp(b ln a)`)
//!   and `d = (|b| + eb) l + eb |ln a| < 1/2`, with `l = ea / (a - ea)` the bound of `|ln x
//!   - ln a|` and `|ln a|` from `fl(ln a)` plus its 4 ulps: `d` bounds `|y ln x - b ln a|`, so
//!   `|x^y - a^b| <= a^b (e^d - 1) <= (|v| (1 + 8U) + 4T) 2d`, plus `4U |v| + 4T`;
//! - `tan`, only where `ea <= 1/2` and `A 9/8 ea <= 1/4` with `A = |v| (1 + 8U) + 4T >= |tan
//!   a|`: `tan x - tan a = tan h (1 + tan^2 a) / (1 - tan a tan h)` for `h = x - a`, `|tan h|
//!   <= 9/8 |h|` for `|h| <= 1/2`, and the denominator stays above `3/4` (so no pole is in the
//!   ball): `2 (9/8 ea) (1 + A^2) + 4U |v| + 4T`;
//! - everything else (odd roots, `root_k`, and every case excluded above) has an unknown
//!   error (`e = inf`).
//!
//! Each bound is computed in `f64` from nonnegative terms in at most eight roundings, then
//! widened by `16U` relative and `8T` absolute ([`widen`]), which covers those roundings, so
//! the stored radius is at least the real bound. A NaN or infinite value or radius is
//! unknown.
//!
//! # Comparisons
//! At `a CMP b`, `d = fl(b - a)` and `t = widen(ea + eb + U |d|)` bound the exact difference:
//! `|(y - x) - d| <= t`. The relation is decided when `d` is farther than `t` from 0 on one
//! side (`<`: holds where `d > t`, fails where `d <= -t`, and so on; `==` only fails, where
//! `|d| > t`; `!=` only holds there), and undecided otherwise (also for an unknown operand).
//! A decided comparison is the exact one, so an evaluation in which every comparison on its
//! path is decided follows the exact path of the formula over the reals and returns its
//! verdict; its caller stops at the first undecided comparison and evaluates on intervals.
//!
//! # Affine forms
//! An expression that is affine in exact inputs, `c0 + c1 x1 + ... + cN xN` with constant
//! real coefficients, is one ball ([`affine`]) whose midpoints `m_i` and radii `R_i` the code
//! generator computes in exact rational arithmetic: with `|c_i - m_i| <= r_i` (the
//! coefficient's own enclosure), `u = U/2` and `g = N u / (1 - N u)` (Higham's `gamma_N`),
//! `d = fl(m0 + fl(m1 x1) + ... + fl(mN xN))` (left to right) has
//! `|exact - d| <= r0 + g |m0| + N (1 + g) T/2 + sum |x_i| (r_i + (u + g (1 + u)) |m_i|)`:
//! the coefficients' error `r0 + sum r_i |x_i|`, each product's rounding `u |m_i x_i| + T/2`,
//! and recursive summation's `g sum |p_i|` over the rounded products `|p_i| <= (1 + u) |m_i
//! x_i| + T/2` (sums round without an absolute term: a subnormal sum is exact). That bound is
//! `B = R0' + sum R_i' |x_i|`. The run time computes `t = fl(R0 + fl(R1 |x1|) + ...)` from
//! nonnegative terms: each product at least `(1 - u) R_i |x_i| - T/2`, each sum at least `(1 -
//! u)` times the exact one, so `t >= (1 - u)^(N+1) (R0 + sum R_i |x_i|) - N T/2`, which is at
//! least `B` for `R_i >= R_i' / (1 - u)^(N+1)` and `R0 >= (R0' + N T/2) / (1 - u)^(N+1)`, the
//! radii the generator rounds up to `f64`. A finite `d` had no overflow (an infinite partial
//! sum or product stays infinite or NaN); an infinite or NaN `d` or `t` is unknown. An affine
//! atom `L CMP R` is the sign of such a ball of `R - L` (or `L - R`): [`positive`],
//! [`nonnegative`], [`zero`], decided as the comparisons above.
//!
//! # Products against zero
//! `f1 f2 ... fN CMP 0` (Eq. 6's notches `(yo - g1)(yo - g2) <= 0`) is decided by the exact
//! signs of the factors: [`sign`] of each factor's ball is `1` or `-1` where the ball lies
//! strictly on one side of 0, `0` for an exact zero, and their product (exact in `f64`) is the
//! exact sign of the product, compared with 0 exactly. A factor whose ball contains 0 (and is
//! not exactly 0) leaves the atom undecided, as the product's ball would.

/// `2^-52`.
const U: f64 = f64::EPSILON;
/// `2^-1074`.
const T: f64 = f64::from_bits(1);
/// An unknown error.
const UNKNOWN: f64 = f64::INFINITY;

/// A value and a bound of its distance to the exact real value (see the module docs).
///
/// ```
/// use corners_interval::ball::{self, Ball};
/// // 3 * 0.1 rounds to 0.30000000000000004, but 3 * (1/10) = 0.3 exactly: undecided.
/// let x = Ball::exact(3.0) * Ball::constant(0.1);
/// assert_eq!(ball::le(x, Ball::exact(0.30000000000000004)), None);
/// assert_eq!(ball::le(x, Ball::exact(0.31)), Some(true));
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Ball {
    /// Plain evaluation's value.
    pub v: f64,
    /// A bound of `|exact - v|`.
    pub e: f64,
}

/// A bound computed in at most eight roundings of nonnegative terms, made an upper bound of
/// the real one: the real `r'` has `r >= r' (1 - U/2)^8 - 4T`, so `r' <= (r + 4T) (1 + 4.1U)`,
/// which `fl(fl(r (1 + 16U)) + 8T) >= r (1 + 15U) + 7T` exceeds (`1 + 16U` is a float).
#[inline(always)]
pub fn widen(r: f64) -> f64 {
    r * (1.0 + 16.0 * U) + 8.0 * T
}

/// The error of a correctly rounded result `v` of exact operands.
#[inline(always)]
fn rounded(v: f64) -> f64 {
    U * v.abs() + T
}

/// The error of an elementary function's result `v` (below 4 ulps, see `corners-interval`).
#[inline(always)]
fn elementary(v: f64) -> f64 {
    4.0 * U * v.abs() + 4.0 * T
}

/// The radius of a constant `c` of a program (any real that rounds to it).
#[inline(always)]
pub fn constant(c: f64) -> f64 {
    widen(rounded(c))
}

/// The radius of a sum or difference `v` of `a` and `b`.
#[inline(always)]
pub fn sum(a: Ball, b: Ball, v: f64) -> f64 {
    widen(a.e + b.e + U * v.abs())
}

/// The radius of the product `v` of `a` and `b`.
#[inline(always)]
pub fn product(a: Ball, b: Ball, v: f64) -> f64 {
    widen(a.v.abs() * b.e + b.v.abs() * a.e + a.e * b.e + rounded(v))
}

/// The radius of the quotient `v` of `a` by `b`; unknown unless `b` is surely nonzero.
#[inline(always)]
pub fn quotient(a: Ball, b: Ball, v: f64) -> f64 {
    let den = (b.v.abs() - b.e) * (1.0 - 2.0 * U);
    if den > 0.0 {
        widen((a.e + (v.abs() * (1.0 + 2.0 * U) + T) * b.e) / den + rounded(v))
    } else {
        UNKNOWN
    }
}

/// `x^n` by repeated squaring, the algorithm of compiler-rt's `__powidf2` (which std's
/// `f64::powi` calls), so the results agree with it.
#[inline(always)]
pub fn powi(mut x: f64, n: i32) -> f64 {
    let mut m = n.unsigned_abs();
    let mut acc = 1.0;
    loop {
        if m & 1 == 1 {
            acc *= x;
        }
        m >>= 1;
        if m == 0 {
            break;
        }
        x *= x;
    }
    if n < 0 {
        1.0 / acc
    } else {
        acc
    }
}

/// The radius of `v = a^n` computed by [`powi`]; unknown for a tiny `a^|n|`. A negative power
/// is [`powi`]'s `1 / a^|n|`: the quotient rule on the ball of `a^|n|`.
#[inline(always)]
pub fn power(a: Ball, n: i32, v: f64) -> f64 {
    if n >= 0 {
        positive_power(a, n, v)
    } else if n > i32::MIN {
        let p = powi(a.v, -n);
        quotient(Ball::exact(1.0), Ball::new(p, positive_power(a, -n, p)), v)
    } else {
        UNKNOWN
    }
}

/// [`power`] for `n >= 0`.
#[inline(always)]
fn positive_power(a: Ball, n: i32, v: f64) -> f64 {
    if n == 0 {
        0.0
    } else if v.abs() >= f64::from_bits(0x03f0_0000_0000_0000) {
        let m = n.unsigned_abs();
        let base = (a.v.abs() + a.e) * (1.0 + 2.0 * U);
        let slope = f64::from(m) * powi(base, (m - 1) as i32) * (1.0 + 64.0 * U);
        widen(slope * a.e + 64.0 * U * v.abs())
    } else {
        UNKNOWN
    }
}

/// The radius of `v = sqrt a`; unknown unless `a` is surely nonnegative.
#[inline(always)]
pub fn root(a: Ball, v: f64) -> f64 {
    if a.v > a.e {
        widen(a.e * (1.0 + 2.0 * U) / v + rounded(v))
    } else if a.e == 0.0 && a.v >= 0.0 {
        widen(rounded(v))
    } else {
        UNKNOWN
    }
}

/// The radius of `v = f(a)` for a 1-Lipschitz elementary `f` (`sin`, `cos`, `atan`).
#[inline(always)]
pub fn lipschitz(a: Ball, v: f64) -> f64 {
    widen(a.e + elementary(v))
}

/// The radius of `v = exp a`; unknown for `ea >= 1/2`.
#[inline(always)]
pub fn exponential(a: Ball, v: f64) -> f64 {
    if a.e < 0.5 {
        widen((v * (1.0 + 8.0 * U) + 4.0 * T) * (2.0 * a.e) + elementary(v))
    } else {
        UNKNOWN
    }
}

/// The radius of `v = tan a`; unknown unless the ball is well inside a branch (see the
/// module docs).
#[inline(always)]
pub fn tangent(a: Ball, v: f64) -> f64 {
    let big = v.abs() * (1.0 + 8.0 * U) + 4.0 * T;
    let h = 1.125 * a.e;
    if a.e <= 0.5 && big * h <= 0.25 {
        widen(2.0 * h * (1.0 + big * big) + elementary(v))
    } else {
        UNKNOWN
    }
}

/// A lower bound of `a - ea` (positive where the ball is surely positive).
#[inline(always)]
fn lowest(a: Ball) -> f64 {
    (a.v - a.e) * (1.0 - 2.0 * U)
}

/// The radius of `v = ln a`; unknown unless `a` is surely positive.
#[inline(always)]
pub fn logarithm(a: Ball, v: f64) -> f64 {
    let den = lowest(a);
    if a.v > a.e && den > 0.0 {
        widen(a.e / den + elementary(v))
    } else {
        UNKNOWN
    }
}

/// The radius of `v = asin a` or `v = acos a`; unknown unless the ball is inside `(-1, 1)`
/// (or is an exact point of `[-1, 1]`).
#[inline(always)]
pub fn arc(a: Ball, v: f64) -> f64 {
    if a.e == 0.0 {
        return if a.v.abs() <= 1.0 {
            widen(elementary(v))
        } else {
            UNKNOWN
        };
    }
    let m = a.v.abs() + a.e;
    let m = m + m * (2.0 * U);
    // `1 - m^2` from below: three roundings, each a relative `U/2`, then `4U` off.
    let w = (1.0 - m) * (1.0 + m);
    let w = w - w * (4.0 * U);
    if w > 0.0 {
        let s = super::elementary::sqrt(w);
        let s = s - s * (2.0 * U);
        widen(a.e / s + elementary(v))
    } else {
        UNKNOWN
    }
}

/// The radius of `v = powf(a, b)`; unknown unless `a` is surely positive and the error of
/// `b ln a` is below `1/2`.
#[inline(always)]
pub fn powf(a: Ball, b: Ball, v: f64) -> f64 {
    let den = lowest(a);
    if !(a.v > a.e && den > 0.0) {
        return UNKNOWN;
    }
    let l = widen(a.e / den);
    let ln = super::elementary::ln(a.v);
    let ln = widen(ln.abs() + elementary(ln));
    let d = widen((b.v.abs() + b.e) * l + b.e * ln);
    if d < 0.5 {
        widen((v.abs() * (1.0 + 8.0 * U) + 4.0 * T) * (2.0 * d) + elementary(v))
    } else {
        UNKNOWN
    }
}

/// The difference `fl(y - x)` and its error bound, or `None` where either is unknown.
#[inline(always)]
fn gap(x: Ball, y: Ball) -> Option<(f64, f64)> {
    let d = y.v - x.v;
    let t = widen(x.e + y.e + U * d.abs());
    // False for an unknown (infinite or NaN) bound, and so for an infinite or NaN difference.
    if t < UNKNOWN {
        Some((d, t))
    } else {
        None
    }
}

/// `exact > 0` for `|exact - d| <= t`, where the bound decides it.
#[inline(always)]
fn above((d, t): (f64, f64)) -> Option<bool> {
    if d > t {
        Some(true)
    } else if d <= -t {
        Some(false)
    } else {
        None
    }
}

/// `exact >= 0` for `|exact - d| <= t`, where the bound decides it.
#[inline(always)]
fn at_least((d, t): (f64, f64)) -> Option<bool> {
    if d >= t {
        Some(true)
    } else if d < -t {
        Some(false)
    } else {
        None
    }
}

/// `exact == 0` for `|exact - d| <= t`, where the bound decides it (only ever false).
#[inline(always)]
fn nil((d, t): (f64, f64)) -> Option<bool> {
    if d.abs() > t {
        Some(false)
    } else {
        None
    }
}

/// The value and radius of a ball, or `None` where it is unknown.
#[inline(always)]
fn known(b: Ball) -> Option<(f64, f64)> {
    // False for an unknown (infinite or NaN) radius; an affine ball's value is finite.
    if b.e < UNKNOWN {
        Some((b.v, b.e))
    } else {
        None
    }
}

/// The ball of the affine form `c0 + c1 x1 + ... + cN xN` in exact inputs `x_i`, from the
/// generator's midpoints and radii: `(m0, R0)` and `[(m_i, R_i, x_i)]` (see the module docs,
/// "Affine forms", for the bound and the radii it needs); unknown where the value or the
/// radius is infinite or NaN.
///
/// ```
/// use corners_interval::ball;
/// // y - x sqrt 3 at x = 1: undecided at y = 1.7320508075688772 (the nearest f64 to sqrt 3),
/// // decided at 1.75 (radii above the generator's, which are below 1e-15 here).
/// let b = ball::affine(0.0, 0.0, [(-1.7320508075688772, 8.9e-16, 1.0), (1.0, 6.7e-16, 1.7320508075688772)]);
/// assert_eq!(ball::positive(b), None);
/// let b = ball::affine(0.0, 0.0, [(-1.7320508075688772, 8.9e-16, 1.0), (1.0, 6.7e-16, 1.75)]);
/// assert_eq!(ball::positive(b), Some(true));
/// ```
#[inline(always)]
pub fn affine<const N: usize>(m0: f64, r0: f64, terms: [(f64, f64, f64); N]) -> Ball {
    let mut d = m0;
    let mut t = r0;
    for (m, r, x) in terms {
        d += m * x;
        t += r * x.abs();
    }
    // `0 d` is 0 for a finite `d` and NaN otherwise, so this is false for an infinite or NaN
    // `d` or `t` (`t >= 0`), in two operations and one test.
    if 0.0 * d + t < UNKNOWN {
        Ball { v: d, e: t }
    } else {
        Ball::UNKNOWN
    }
}

/// `b > 0` where the ball decides it (an affine atom: see [`affine`]).
#[inline(always)]
pub fn positive(b: Ball) -> Option<bool> {
    above(known(b)?)
}

/// `b >= 0` where the ball decides it.
#[inline(always)]
pub fn nonnegative(b: Ball) -> Option<bool> {
    at_least(known(b)?)
}

/// `b == 0` where the ball decides it (only ever false).
#[inline(always)]
pub fn zero(b: Ball) -> Option<bool> {
    nil(known(b)?)
}

/// The sign of the exact value (`1`, `-1`, or `0` for an exact zero) where the ball decides
/// it: a product's factors' signs multiply to the product's exact sign, so `f g CMP 0` is
/// decided by the factors alone (no rounding of the product, no bound of its error).
///
/// ```
/// use corners_interval::ball::{self, Ball};
/// assert_eq!(ball::sign(Ball::new(-2.0, 1.0)), Some(-1.0));
/// assert_eq!(ball::sign(Ball::exact(0.0)), Some(0.0));
/// assert_eq!(ball::sign(Ball::new(0.5, 1.0)), None);
/// assert_eq!(ball::sign(Ball::new(1.0, 1.0)), None); // the exact value may be 0
/// assert_eq!(ball::sign(Ball::exact(f64::INFINITY)), None); // no real sign
/// ```
#[inline(always)]
pub fn sign(b: Ball) -> Option<f64> {
    let (v, e) = known(b)?;
    // An exact input's ball (`Ball::exact(x)`, radius 0) may hold an infinite value, whose
    // sign is no real number's (`inf * 0` is NaN, not 0): it stays undecided.
    if v > e && v < UNKNOWN {
        Some(1.0)
    } else if v < -e && v > -UNKNOWN {
        Some(-1.0)
    } else if v == 0.0 && e == 0.0 {
        Some(0.0)
    } else {
        None
    }
}

/// `x < y` where the balls decide it.
#[inline(always)]
pub fn lt(x: Ball, y: Ball) -> Option<bool> {
    above(gap(x, y)?)
}

/// `x <= y` where the balls decide it.
#[inline(always)]
pub fn le(x: Ball, y: Ball) -> Option<bool> {
    at_least(gap(x, y)?)
}

/// `x > y` where the balls decide it.
#[inline(always)]
pub fn gt(x: Ball, y: Ball) -> Option<bool> {
    lt(y, x)
}

/// `x >= y` where the balls decide it.
#[inline(always)]
pub fn ge(x: Ball, y: Ball) -> Option<bool> {
    le(y, x)
}

/// `x == y` where the balls decide it (only ever false).
#[inline(always)]
pub fn eq(x: Ball, y: Ball) -> Option<bool> {
    nil(gap(x, y)?)
}

/// `x != y` where the balls decide it (only ever true).
#[inline(always)]
pub fn ne(x: Ball, y: Ball) -> Option<bool> {
    Some(!eq(x, y)?)
}

/// `x < c` for an exact `x` and a constant `c` in `[lo, hi]` (its enclosure, from generation
/// time), where the bounds decide it; generated code writes `x >= c` as `!below(..)?`.
#[inline(always)]
pub fn below(x: f64, lo: f64, hi: f64) -> Option<bool> {
    if x < lo {
        Some(true)
    } else if x >= hi {
        Some(false)
    } else {
        None
    }
}

/// `x <= c` for an exact `x` and a constant `c` in `[lo, hi]`, where the bounds decide it;
/// `x > c` is `!at_most(..)?`.
#[inline(always)]
pub fn at_most(x: f64, lo: f64, hi: f64) -> Option<bool> {
    if x <= lo {
        Some(true)
    } else if x > hi {
        Some(false)
    } else {
        None
    }
}

/// `x == c` for an exact `x` and a constant `c` in `[lo, hi]`, where the bounds decide it
/// (only ever false); `x != c` is `!equal(..)?`.
#[inline(always)]
pub fn equal(x: f64, lo: f64, hi: f64) -> Option<bool> {
    if x < lo || x > hi {
        Some(false)
    } else {
        None
    }
}

/// A value not computed on balls (corners' `root_k` of the given coefficients): unknown.
#[inline(always)]
pub fn unknown(_coefficients: &[Ball]) -> Ball {
    Ball::UNKNOWN
}

/// The ball of every real in `[lo, hi]` (finite bounds in order; else unknown): the
/// midpoint and the larger distance to a bound, widened over their roundings.
pub fn enclosing(lo: f64, hi: f64) -> Ball {
    if lo == hi {
        return Ball::exact(lo);
    }
    let m = 0.5 * lo + 0.5 * hi;
    let e = widen((hi - m).abs().max((m - lo).abs()));
    if lo < hi && e < UNKNOWN {
        Ball { v: m, e }
    } else {
        Ball::UNKNOWN
    }
}

/// The operations of generated code, named as `f64`'s methods.
impl Ball {
    /// An unknown value.
    pub const UNKNOWN: Ball = Ball {
        v: f64::NAN,
        e: UNKNOWN,
    };

    /// The value `v`, with the radius `e`.
    #[inline(always)]
    pub const fn new(v: f64, e: f64) -> Ball {
        Ball { v, e }
    }

    /// The exact value `v` (an input).
    #[inline(always)]
    pub const fn exact(v: f64) -> Ball {
        Ball { v, e: 0.0 }
    }

    /// A constant: every real that rounds to `c`.
    #[inline(always)]
    pub fn constant(c: f64) -> Ball {
        Ball::new(c, constant(c))
    }

    /// Any value, for an operation without a rule (the operand is evaluated, then ignored).
    #[inline(always)]
    pub fn unknown(self) -> Ball {
        Ball::UNKNOWN
    }

    /// `self^n` (integer `n`).
    #[inline(always)]
    pub fn powi(self, n: i32) -> Ball {
        let v = powi(self.v, n);
        Ball::new(v, power(self, n, v))
    }

    /// `self^q`, defined here only for a base surely positive.
    #[inline(always)]
    pub fn powf(self, q: Ball) -> Ball {
        let v = super::elementary::powf(self.v, q.v);
        Ball::new(v, powf(self, q, v))
    }

    /// `√self`.
    #[inline(always)]
    pub fn sqrt(self) -> Ball {
        let v = super::elementary::sqrt(self.v);
        Ball::new(v, root(self, v))
    }

    /// `|self|`.
    #[inline(always)]
    pub fn abs(self) -> Ball {
        Ball::new(self.v.abs(), self.e)
    }

    /// `sin self`.
    #[inline(always)]
    pub fn sin(self) -> Ball {
        let v = super::elementary::sin(self.v);
        Ball::new(v, lipschitz(self, v))
    }

    /// `cos self`.
    #[inline(always)]
    pub fn cos(self) -> Ball {
        let v = super::elementary::cos(self.v);
        Ball::new(v, lipschitz(self, v))
    }

    /// `tan self`.
    #[inline(always)]
    pub fn tan(self) -> Ball {
        let v = super::elementary::tan(self.v);
        Ball::new(v, tangent(self, v))
    }

    /// `asin self`.
    #[inline(always)]
    pub fn asin(self) -> Ball {
        let v = super::elementary::asin(self.v);
        Ball::new(v, arc(self, v))
    }

    /// `acos self`.
    #[inline(always)]
    pub fn acos(self) -> Ball {
        let v = super::elementary::acos(self.v);
        Ball::new(v, arc(self, v))
    }

    /// `atan self`.
    #[inline(always)]
    pub fn atan(self) -> Ball {
        let v = super::elementary::atan(self.v);
        Ball::new(v, lipschitz(self, v))
    }

    /// `exp self`.
    #[inline(always)]
    pub fn exp(self) -> Ball {
        let v = super::elementary::exp(self.v);
        Ball::new(v, exponential(self, v))
    }

    /// `ln self`.
    #[inline(always)]
    pub fn ln(self) -> Ball {
        let v = super::elementary::ln(self.v);
        Ball::new(v, logarithm(self, v))
    }
}

impl core::ops::Add for Ball {
    type Output = Ball;
    #[inline(always)]
    fn add(self, o: Ball) -> Ball {
        let v = self.v + o.v;
        Ball::new(v, sum(self, o, v))
    }
}

impl core::ops::Sub for Ball {
    type Output = Ball;
    #[inline(always)]
    fn sub(self, o: Ball) -> Ball {
        let v = self.v - o.v;
        Ball::new(v, sum(self, o, v))
    }
}

impl core::ops::Mul for Ball {
    type Output = Ball;
    #[inline(always)]
    fn mul(self, o: Ball) -> Ball {
        let v = self.v * o.v;
        Ball::new(v, product(self, o, v))
    }
}

impl core::ops::Div for Ball {
    type Output = Ball;
    #[inline(always)]
    fn div(self, o: Ball) -> Ball {
        let v = self.v / o.v;
        Ball::new(v, quotient(self, o, v))
    }
}

// With an exact `f64` operand (an input, an exact number): the rules above without its
// radius' terms (0 where the values are finite; where they are not, `v` is infinite or NaN,
// and so is the rounding term). Generated code passes inputs and exact numbers as `f64`.

/// The radius of a sum or difference `v` of `a` and an exact value.
#[inline(always)]
fn sum_exact(a: Ball, v: f64) -> f64 {
    widen(a.e + U * v.abs())
}

/// The radius of the product `v` of `a` and the exact value `b`.
#[inline(always)]
fn product_exact(a: Ball, b: f64, v: f64) -> f64 {
    widen(b.abs() * a.e + rounded(v))
}

impl core::ops::Add<f64> for Ball {
    type Output = Ball;
    #[inline(always)]
    fn add(self, b: f64) -> Ball {
        let v = self.v + b;
        Ball::new(v, sum_exact(self, v))
    }
}

impl core::ops::Add<Ball> for f64 {
    type Output = Ball;
    #[inline(always)]
    fn add(self, o: Ball) -> Ball {
        let v = self + o.v;
        Ball::new(v, sum_exact(o, v))
    }
}

impl core::ops::Sub<f64> for Ball {
    type Output = Ball;
    #[inline(always)]
    fn sub(self, b: f64) -> Ball {
        let v = self.v - b;
        Ball::new(v, sum_exact(self, v))
    }
}

impl core::ops::Sub<Ball> for f64 {
    type Output = Ball;
    #[inline(always)]
    fn sub(self, o: Ball) -> Ball {
        let v = self - o.v;
        Ball::new(v, sum_exact(o, v))
    }
}

impl core::ops::Mul<f64> for Ball {
    type Output = Ball;
    #[inline(always)]
    fn mul(self, b: f64) -> Ball {
        let v = self.v * b;
        Ball::new(v, product_exact(self, b, v))
    }
}

impl core::ops::Mul<Ball> for f64 {
    type Output = Ball;
    #[inline(always)]
    fn mul(self, o: Ball) -> Ball {
        let v = self * o.v;
        Ball::new(v, product_exact(o, self, v))
    }
}

impl core::ops::Neg for Ball {
    type Output = Ball;
    #[inline(always)]
    fn neg(self) -> Ball {
        Ball::new(-self.v, self.e)
    }
}
