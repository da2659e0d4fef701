//! Real roots where a small polynomial changes sign: the `f64` value of the `Root` node of
//! `corners-expr` (`root_k(p)`, the `k`-th smallest real root of odd multiplicity of `p`).
//!
//! This file is also emitted verbatim into the Rust modules `corners region --format rust`
//! generates (inside `mod corners_roots`), so it stays self-contained: no `use`, no allocation,
//! `core` only, and every function is reachable from [`sign_change_root`].
//!
//! **Method** (recursive isolation, as in Collins & Loos's derivative sequence): the sign
//! changes of `p'` split the line into pieces on which `p` is monotone; on each piece `p`
//! changes sign at most once, where the values at the ends have opposite signs, and that root
//! is bisected to adjacent floats (on the ordered bit patterns, so at most 64 steps). The outer
//! ends are `-B, B` with `B = 2 (1 + max |c_i / c_n|)` (twice Cauchy's bound: every real root
//! lies in `(-B/2, B/2)`), where the signs of `p` are those of its leading term. A zero of `p`
//! exactly at a critical point counts when the signs on its two sides differ (odd
//! multiplicity) and not otherwise (a double root is no sign change).
//!
//! **Degenerate cases.** Trailing (leading-degree) coefficients equal to `0.0` are dropped, so
//! a polynomial whose leading coefficient vanishes at some parameter value is the
//! lower-degree polynomial there; a constant (or zero) polynomial has no sign change. A
//! coefficient that is not finite, a degree above [`MAX_DEGREE`], or an evaluation that
//! overflows gives NaN. The roots are those of the polynomial as evaluated in `f64` (Horner's
//! rule): two sign changes closer together than the evaluation error may go unseen as a pair.

/// The largest degree [`sign_change_root`] handles.
pub const MAX_DEGREE: usize = 8;

/// The `index`-th smallest (from 1) real root of odd multiplicity of
/// `c[0] + c[1] t + ... + c[n] t^n`; `-inf` when there are fewer (or `index` is 0); NaN when a
/// coefficient is not finite, the degree exceeds [`MAX_DEGREE`] or the evaluation overflows.
///
/// ```
/// use corners_detect::roots::sign_change_root;
/// // t^3 - t = (t + 1) t (t - 1)
/// assert_eq!(sign_change_root(&[0.0, -1.0, 0.0, 1.0], 1), -1.0);
/// assert_eq!(sign_change_root(&[0.0, -1.0, 0.0, 1.0], 3), 1.0);
/// // (t - 1)^2 (t - 2): the double root is no sign change
/// assert!((sign_change_root(&[-2.0, 5.0, -4.0, 1.0], 1) - 2.0).abs() < 1e-15);
/// assert_eq!(sign_change_root(&[-2.0, 5.0, -4.0, 1.0], 2), f64::NEG_INFINITY);
/// ```
pub fn sign_change_root(c: &[f64], index: u32) -> f64 {
    let mut roots = [0.0; MAX_DEGREE];
    match sign_change_roots(c, &mut roots) {
        Some(n) if index >= 1 && (index as usize) <= n => roots[index as usize - 1],
        Some(_) => f64::NEG_INFINITY,
        None => f64::NAN,
    }
}

/// The real roots of odd multiplicity of `c[0] + c[1] t + ...`, ascending, in `out`; how many
/// there are, `None` where [`sign_change_root`] is NaN.
pub fn sign_change_roots(c: &[f64], out: &mut [f64; MAX_DEGREE]) -> Option<usize> {
    let mut n = c.len();
    for &k in c {
        if !k.is_finite() {
            return None;
        }
    }
    while n > 0 && c[n - 1] == 0.0 {
        n -= 1;
    }
    if n <= 1 {
        return Some(0);
    }
    let deg = n - 1;
    if deg > MAX_DEGREE {
        return None;
    }
    let c = &c[..n];
    let lead = c[deg];
    if deg == 1 {
        let r = -c[0] / lead;
        if !r.is_finite() {
            return None;
        }
        out[0] = r;
        return Some(1);
    }
    let mut m = 0.0f64;
    for &k in &c[..deg] {
        let q = (k / lead).abs();
        if q > m {
            m = q;
        }
    }
    let bound = 2.0 * (1.0 + m);
    if !bound.is_finite() {
        return None;
    }
    // p' and its sign changes: the ends of the pieces on which p is monotone.
    let mut dc = [0.0; MAX_DEGREE];
    for i in 0..deg {
        dc[i] = (i + 1) as f64 * c[i + 1];
    }
    let mut crit = [0.0; MAX_DEGREE];
    let n_crit = sign_change_roots(&dc[..deg], &mut crit)?;
    let sign_hi = if lead > 0.0 { 1.0 } else { -1.0 };
    let sign_lo = if deg % 2 == 0 { sign_hi } else { -sign_hi };
    let mut found = 0;
    // The sign of p just left of the current point (never 0), where it was last nonzero, and
    // a zero of p met since then.
    let mut last_sign = sign_lo;
    let mut last_x = -bound;
    let mut zero_at: Option<f64> = None;
    for point in crit[..n_crit]
        .iter()
        .map(Some)
        .chain(core::iter::once(None))
    {
        let (x, v) = match point {
            Some(&x) => {
                if x <= -bound || x >= bound {
                    continue;
                }
                (x, horner(c, x))
            }
            None => (bound, sign_hi),
        };
        if v.is_nan() {
            return None;
        }
        if v == 0.0 {
            if zero_at.is_none() {
                zero_at = Some(x);
            }
            continue;
        }
        let sign = if v > 0.0 { 1.0 } else { -1.0 };
        if sign != last_sign {
            let r = match zero_at {
                Some(z) => z,
                None => bisect(c, last_x, x, last_sign)?,
            };
            if found < MAX_DEGREE {
                out[found] = r;
                found += 1;
            }
        }
        zero_at = None;
        last_sign = sign;
        last_x = x;
    }
    Some(found)
}

/// `p(x)` by Horner's rule.
fn horner(c: &[f64], x: f64) -> f64 {
    let mut acc = 0.0;
    let mut i = c.len();
    while i > 0 {
        i -= 1;
        acc = acc * x + c[i];
    }
    acc
}

/// The sign change of `p` in `(a, b)` (`p(a)` has sign `sa`, `p(b)` the other), bisected on
/// the ordered bit patterns of `f64` to adjacent floats; the one nearer zero in `|p|`.
fn bisect(c: &[f64], a: f64, b: f64, sa: f64) -> Option<f64> {
    let (mut ka, mut kb) = (ordered(a), ordered(b));
    while kb - ka > 1 {
        let km = ka + (kb - ka) / 2;
        let m = unordered(km);
        let v = horner(c, m);
        if v.is_nan() {
            return None;
        }
        if v == 0.0 {
            return Some(m);
        }
        if (v > 0.0) == (sa > 0.0) {
            ka = km;
        } else {
            kb = km;
        }
    }
    // Adjacent floats: the one where |p| is smaller (an exact zero when there is one).
    let (a, b) = (unordered(ka), unordered(kb));
    Some(if horner(c, b).abs() < horner(c, a).abs() {
        b
    } else {
        a
    })
}

/// An integer that orders like the `f64` (for finite values; -0.0 just below 0.0).
fn ordered(x: f64) -> i128 {
    let b = x.to_bits() as i64;
    (if b < 0 { b ^ i64::MAX } else { b }) as i128
}

/// The inverse of [`ordered`].
fn unordered(k: i128) -> f64 {
    let k = k as i64;
    f64::from_bits((if k < 0 { k ^ i64::MAX } else { k }) as u64)
}
