//! A verified enclosure of corners' `root_k`: the `k`-th smallest real root of odd
//! multiplicity (a sign change) of `c_0 + c_1 t + ... + c_n t^n`, `-inf` when there are fewer,
//! for every coefficient vector in a box of enclosures.
//!
//! Like `interval.rs`, this file is also emitted into generated Rust modules (inside
//! `mod corners_interval`, beside `mod interval`), so it stays self-contained: `core` only, no
//! allocation, the enclosures named `super::interval::Enclosure`. The `f64` isolation that
//! proposes the roots is passed in (`corners_roots::sign_change_roots`, emitted as
//! `mod corners_roots`); nothing depends on it being right.
//!
//! # Certificate
//! For the box `C = c_0 × ... × c_n` ([`root_enclosure`]):
//!
//! 1. **Degree.** Trailing coefficients that are exactly `[0, 0]` are zero for every member, so
//!    they are dropped (plain evaluation's "a vanishing leading coefficient lowers the
//!    degree"). The leading enclosure must then exclude 0: every member has the same degree
//!    `n`. (Otherwise: unknown.) A constant polynomial has no sign change: `-inf`.
//! 2. **Bound.** With `q_i >= max |c_{n-i}| / min |c_n|` (rounded up) and `mu = 2^m >= q_i^(1/i)`
//!    for every `i` (`m` from the exponents of the `q_i`, exact powers of two), every root `z`
//!    of every member satisfies `|z| < 2 mu` (Fujiwara): for `|z| >= 2 mu`,
//!    `|c_{n-i} z^{n-i}| <= mu^i |c_n| |z|^{n-i} <= 2^-i |c_n z^n|`, whose sum over
//!    `i = 1..n` is below `|c_n z^n|`, so `p(z) != 0`. Outside `(-B, B)`, `B = 4 mu`, there is
//!    no root.
//! 3. **Candidates.** The isolation gives the sign changes `r_1 < ... < r_s` of the midpoint
//!    polynomial. Around each, an interval `I_j = [a_j, b_j]` is accepted when the interval
//!    Horner values `P(a_j)` and `P(b_j)` (outward-rounded, over the whole box) are of strictly
//!    opposite signs and the derivative's interval `P'(I_j)` excludes 0: then every member is
//!    strictly monotone on `I_j` and changes sign there, so it has exactly one root in `I_j`, a
//!    simple one (odd multiplicity). The widths tried start at a Newton estimate
//!    `|P(r_j)| / |P'(r_j)|` (at least a few ulps) and grow by 4, the intervals kept disjoint
//!    and ordered (each inside the midpoints to its neighbours' candidates).
//! 4. **Gaps.** The rest of `[-B, B]` is cut into pieces (bisection, a bounded number of
//!    pieces in all), each proven root-free for every member: Horner's rule over the piece
//!    excludes 0; or, from the Taylor expansion at its middle `m` (coefficients
//!    `b_k = p^(k)(m) / k!` enclosed by synthetic division on enclosures), over `|u| <= w`,
//!    `p(m + u)` lies in `b_0 ± sum |b_k| w^k`, which excludes 0; or `p'` lies in
//!    `b_1 ± sum k |b_k| w^(k-1)`, which excludes 0 (each member is monotone on the piece), and
//!    the ends' values `P(lo)`, `P(hi)` are of the same strict sign.
//!
//! Then every member's real roots are exactly one simple root in each `I_j`, so its `k`-th sign
//! change lies in `I_k`, and it has none when `k > s` (the value is `-inf`: [`NO_ROOT`]). The
//! certificate never trusts the candidates: a wrong, missing or extra candidate only makes a
//! step fail. Any step that fails (a double root or near-tangency in the box, a coefficient
//! that is not finite or may be undefined, a degree above 8, the budget spent) gives the
//! unknown enclosure, which is always sound.

/// The enclosures (a path, not a `use`: generated modules embed this file verbatim).
type Enclosure = super::interval::Enclosure;

/// An upper bound of the real a correctly rounded `x` stands for (`interval.rs`'s `up`).
#[inline(always)]
fn up(x: f64) -> f64 {
    super::interval::up(x)
}

/// A lower bound of the real a correctly rounded `x` stands for (`interval.rs`'s `dn`).
#[inline(always)]
fn dn(x: f64) -> f64 {
    super::interval::dn(x)
}

/// The enclosure of a root that no member has (plain evaluation's `-inf`): `[-inf, -MAX]`, not
/// the point `-inf`, whose outward rounding `up(-inf + c)` would be NaN (unknown). Sound for the
/// value `-inf` (its lower end) and for a sum `-inf + c` (plain evaluation's is `-inf`), and
/// it keeps the guards `root - lo >= 0` decided (false) where the root does not exist.
pub const NO_ROOT: Enclosure = Enclosure {
    lo: f64::NEG_INFINITY,
    hi: -f64::MAX,
    nan: false,
};

/// The largest degree [`root_enclosure`] certifies: `corners_roots::MAX_DEGREE`, the size of
/// the isolation's output.
pub const ROOT_MAX_DEGREE: usize = 8;

/// The `f64` isolation [`root_enclosure`] takes its candidates from (the signature of
/// `corners_roots::sign_change_roots`): the sign changes of a polynomial, ascending.
pub type RootIsolation = fn(&[f64], &mut [f64; ROOT_MAX_DEGREE]) -> Option<usize>;

/// How many pieces the gaps between the certified roots may be cut into, in all.
const GAP_BUDGET: usize = 200;
/// How many widths are tried around one candidate (each 4 times the last).
const WIDTHS: usize = 24;

/// An enclosure of `root_index(c_0 + c_1 t + ...)` for every coefficient vector in the box `c`
/// (lowest degree first): an interval holding the `index`-th sign change of each member, or
/// [`NO_ROOT`] (`-inf`) when no member has that many (or `index` is 0); the unknown enclosure when
/// the certificate of the module doc fails. `roots` proposes the candidates.
///
/// ```
/// use corners_interval::{root_enclosure, Enclosure};
/// // A stand-in isolation: t^2 - 2 changes sign at -sqrt(2) and sqrt(2).
/// fn roots(c: &[f64], out: &mut [f64; 8]) -> Option<usize> {
///     let r = (-c[0] / c[2]).sqrt();
///     out[0] = -r;
///     out[1] = r;
///     Some(2)
/// }
/// let c = [Enclosure::point(-2.0), Enclosure::point(0.0), Enclosure::point(1.0)];
/// let e = root_enclosure(&c, 2, roots);
/// assert!(e.lo < 2f64.sqrt() && 2f64.sqrt() < e.hi && e.hi - e.lo < 1e-12 && !e.nan);
/// assert_eq!(root_enclosure(&c, 3, roots), corners_interval::NO_ROOT);
/// ```
pub fn root_enclosure(c: &[Enclosure], index: u32, roots: RootIsolation) -> Enclosure {
    let mut boxes = [(0.0, 0.0); ROOT_MAX_DEGREE];
    match certified_roots(c, roots, &mut boxes) {
        Some(s) if index >= 1 && index as usize <= s => {
            let (a, b) = boxes[index as usize - 1];
            Enclosure::new(a, b, false)
        }
        Some(_) => NO_ROOT,
        None => Enclosure::UNKNOWN,
    }
}

/// The certified intervals `I_1 < ... < I_s` of the module doc in `boxes`, and `s`; `None`
/// where a step fails.
fn certified_roots(
    c: &[Enclosure],
    roots: RootIsolation,
    boxes: &mut [(f64, f64); ROOT_MAX_DEGREE],
) -> Option<usize> {
    for k in c {
        if k.nan || !k.lo.is_finite() || !k.hi.is_finite() || k.lo > k.hi {
            return None;
        }
    }
    let mut n = c.len();
    while n > 0 && c[n - 1].lo == 0.0 && c[n - 1].hi == 0.0 {
        n -= 1;
    }
    if n <= 1 {
        return Some(0);
    }
    let deg = n - 1;
    if deg > ROOT_MAX_DEGREE {
        return None;
    }
    let c = &c[..n];
    let lead = c[deg];
    if lead.lo <= 0.0 && lead.hi >= 0.0 {
        return None;
    }
    let bound = root_bound(c)?;
    let mut d = [Enclosure::point(0.0); ROOT_MAX_DEGREE];
    for i in 0..deg {
        d[i] = c[i + 1] * Enclosure::point((i + 1) as f64);
    }
    let d = &d[..deg];
    let mut mid = [0.0; ROOT_MAX_DEGREE + 1];
    for (m, k) in mid.iter_mut().zip(c) {
        *m = 0.5 * k.lo + 0.5 * k.hi;
    }
    let mut cand = [0.0; ROOT_MAX_DEGREE];
    let s = roots(&mid[..n], &mut cand)?;
    if s > ROOT_MAX_DEGREE {
        return None;
    }
    let cand = &cand[..s];
    for j in 0..s {
        let lower = if j == 0 {
            -bound
        } else {
            0.5 * cand[j - 1] + 0.5 * cand[j]
        };
        let upper = if j + 1 == s {
            bound
        } else {
            0.5 * cand[j] + 0.5 * cand[j + 1]
        };
        boxes[j] = simple_root(c, d, cand[j], lower, upper)?;
    }
    let mut budget = GAP_BUDGET;
    let mut left = -bound;
    for &(a, b) in boxes[..s].iter() {
        // Finite ends: no NaN in the comparisons.
        if left >= a || !root_free(c, left, a, &mut budget) {
            return None;
        }
        left = b;
    }
    if left >= bound || !root_free(c, left, bound, &mut budget) {
        return None;
    }
    Some(s)
}

/// `B` of the module doc (a power of two above every root of every member), from the box of a
/// polynomial whose leading enclosure excludes 0.
fn root_bound(c: &[Enclosure]) -> Option<f64> {
    let deg = c.len() - 1;
    let lead = c[deg];
    let min_lead = lead.lo.abs().min(lead.hi.abs());
    let mut m = -1022i32;
    for i in 1..=deg {
        let k = c[deg - i];
        let big = k.lo.abs().max(k.hi.abs());
        if big == 0.0 {
            continue;
        }
        let q = up(big / min_lead);
        if !q.is_finite() {
            return None;
        }
        // q < 2^e.
        let biased = ((q.to_bits() >> 52) & 0x7ff) as i32;
        let e = if biased == 0 { -1022 } else { biased - 1022 };
        let i = i as i32;
        // ceil(e / i), so that q^(1/i) < 2^(e/i) <= 2^m.
        let mi = if e >= 0 { (e + i - 1) / i } else { -((-e) / i) };
        m = m.max(mi);
    }
    let e = (m + 2).max(-1022);
    if e > 1023 {
        return None;
    }
    Some(f64::from_bits(((e + 1023) as u64) << 52))
}

/// `c_0 + c_1 x + ...` over `x` (Horner's rule on enclosures).
fn horner(c: &[Enclosure], x: Enclosure) -> Enclosure {
    let mut acc = c[c.len() - 1];
    for &k in c[..c.len() - 1].iter().rev() {
        acc = acc * x + k;
    }
    acc
}

/// 1 or -1 when `v` is surely positive or surely negative (and defined), 0 otherwise.
fn strict_sign(v: Enclosure) -> i32 {
    if v.nan {
        0
    } else if v.lo > 0.0 {
        1
    } else if v.hi < 0.0 {
        -1
    } else {
        0
    }
}

/// An interval around the candidate `r`, inside `(lower, upper)`, in which every member has
/// exactly one root, a simple one (step 3 of the module doc); `None` if no width tried works.
fn simple_root(
    c: &[Enclosure],
    d: &[Enclosure],
    r: f64,
    lower: f64,
    upper: f64,
) -> Option<(f64, f64)> {
    if !(lower < r && r < upper) {
        return None;
    }
    let at_r = horner(c, Enclosure::point(r));
    let slope = horner(d, Enclosure::point(r));
    let floor = (r.abs() * (4.0 * f64::EPSILON)).max(4.0 * f64::from_bits(1));
    let mut w = floor;
    if strict_sign(slope) != 0 {
        let est = at_r.lo.abs().max(at_r.hi.abs()) / slope.lo.abs().min(slope.hi.abs());
        if est.is_finite() && est > w {
            w = est;
        }
    }
    for _ in 0..WIDTHS {
        let (a, b) = (r - w, r + w);
        if !(lower < a && b < upper) {
            return None;
        }
        let sa = strict_sign(horner(c, Enclosure::point(a)));
        let sb = strict_sign(horner(c, Enclosure::point(b)));
        if sa * sb == -1 && strict_sign(horner(d, Enclosure::new(a, b, false))) != 0 {
            return Some((a, b));
        }
        w *= 4.0;
    }
    None
}

/// Whether no member has a root in `[lo, hi]` (step 4 of the module doc), cutting it into at
/// most `budget` more pieces (spent from it).
fn root_free(c: &[Enclosure], lo: f64, hi: f64, budget: &mut usize) -> bool {
    // Depth-first: a piece that fails is replaced by its two halves.
    let mut stack = [(0.0, 0.0); 80];
    stack[0] = (lo, hi);
    let mut top = 1;
    while top > 0 {
        top -= 1;
        let (l, h) = stack[top];
        if piece_root_free(c, l, h) {
            continue;
        }
        if *budget == 0 || top + 2 > stack.len() {
            return false;
        }
        *budget -= 1;
        let m = 0.5 * l + 0.5 * h;
        if !(l < m && m < h) {
            return false;
        }
        stack[top] = (m, h);
        stack[top + 1] = (l, m);
        top += 2;
    }
    true
}

/// Whether no member has a root in `[l, h]`, by the tests of step 4: Horner's rule on the
/// piece, then the Taylor expansion at the middle `m`: with `p(m + u) = sum b_k u^k` (each
/// `b_k` enclosed over the box) and `|u| <= w`, `p` lies in `b_0 ± sum_{k>=1} |b_k| w^k` and
/// `p'` in `b_1 ± sum_{k>=2} k |b_k| w^(k-1)`.
fn piece_root_free(c: &[Enclosure], l: f64, h: f64) -> bool {
    // First the cheap test: Horner's rule over the piece.
    if strict_sign(horner(c, Enclosure::new(l, h, false))) != 0 {
        return true;
    }
    let m = 0.5 * l + 0.5 * h;
    let w = up((h - m).max(m - l));
    let b = taylor(c, m);
    let deg = c.len() - 1;
    // sum_{k>=1} |b_k| w^k and sum_{k>=2} k |b_k| w^(k-1), rounded up.
    let (mut r0, mut r1, mut wk) = (0.0, 0.0, 1.0);
    for (k, bk) in b.iter().enumerate().take(deg + 1).skip(1) {
        let mag = bk.lo.abs().max(bk.hi.abs());
        if k >= 2 {
            r1 = up(r1 + up(up(k as f64 * mag) * wk));
        }
        wk = up(wk * w);
        r0 = up(r0 + up(mag * wk));
    }
    let outside = |v: Enclosure, r: f64| dn(v.lo - r) > 0.0 || up(v.hi + r) < 0.0;
    if outside(b[0], r0) {
        return true;
    }
    // Monotone on the piece for every member: the ends' values of one strict sign.
    if !outside(b[1], r1) {
        return false;
    }
    let (sl, sh) = (
        strict_sign(horner(c, Enclosure::point(l))),
        strict_sign(horner(c, Enclosure::point(h))),
    );
    sl != 0 && sl == sh
}

/// The Taylor coefficients `b_k` of `p(m + u) = sum b_k u^k` over the box (repeated synthetic
/// division by `t - m` on enclosures).
fn taylor(c: &[Enclosure], m: f64) -> [Enclosure; ROOT_MAX_DEGREE + 1] {
    let mut b = [Enclosure::point(0.0); ROOT_MAX_DEGREE + 1];
    let deg = c.len() - 1;
    b[..=deg].copy_from_slice(c);
    let m = Enclosure::point(m);
    for i in 0..deg {
        for j in (i..deg).rev() {
            b[j] = b[j] + b[j + 1] * m;
        }
    }
    b
}
