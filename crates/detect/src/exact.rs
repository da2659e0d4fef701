//! Exact signs of small polynomials in `f64` values, and forward error bounds: the tools that
//! make the predicates sound in floating point (error-free transformations of Knuth and
//! Dekker, and nonoverlapping expansions of Shewchuk, *Adaptive Precision Floating-Point
//! Arithmetic and Fast Robust Geometric Predicates*, 1997).
//!
//! An [`Exp`] holds a real number exactly as a sum of `f64` components (fixed capacity, no
//! allocation). Its operations are exact while every product stays in `[2^-960, 2^960]` in
//! magnitude and the capacity suffices; otherwise the expansion is marked inexact and
//! [`Exp::sign`] answers `None`, which every caller resolves in its conservative direction.

use crate::Vect2;

/// The unit roundoff `u = 2^-53` of `f64` (round to nearest).
pub(crate) const U: f64 = f64::EPSILON / 2.0;

/// Products below this magnitude may lose bits to underflow in [`two_product`].
const TINY_PRODUCT: f64 = 1.0e-289; // < 2^-960
/// Products above this magnitude may overflow in Dekker's split.
const HUGE_PRODUCT: f64 = 1.0e289; // > 2^960

/// Knuth's two-sum: `a + b = s + e` exactly, `s = fl(a + b)`.
#[inline]
pub(crate) fn two_sum(a: f64, b: f64) -> (f64, f64) {
    let s = a + b;
    let bv = s - a;
    let av = s - bv;
    (s, (a - av) + (b - bv))
}

/// Dekker's split of `a` into two 26-bit halves, `a = hi + lo`.
#[inline]
fn split(a: f64) -> (f64, f64) {
    let c = 134_217_729.0 * a; // 2^27 + 1
    let hi = c - (c - a);
    (hi, a - hi)
}

/// Dekker's two-product: `a·b = p + e` exactly, `p = fl(a·b)` (no FMA needed), while
/// `a·b` neither underflows nor overflows.
#[inline]
pub(crate) fn two_product(a: f64, b: f64) -> (f64, f64) {
    let p = a * b;
    let (ah, al) = split(a);
    let (bh, bl) = split(b);
    let e = al * bl - (((p - ah * bh) - al * bh) - ah * bl);
    (p, e)
}

/// The capacity of an [`Exp`].
const CAP: usize = 48;

/// A real number held exactly as a sum of nonoverlapping `f64` components, smallest first.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Exp {
    c: [f64; CAP],
    len: usize,
    exact: bool,
}

impl Exp {
    /// Zero.
    pub const ZERO: Exp = Exp {
        c: [0.0; CAP],
        len: 0,
        exact: true,
    };

    /// The value `x`.
    #[inline]
    pub fn from(x: f64) -> Exp {
        let mut e = Exp::ZERO;
        e.add_f64(x);
        e
    }

    /// `a − b`, exactly.
    #[inline]
    pub fn diff(a: f64, b: f64) -> Exp {
        let mut e = Exp::from(a);
        e.add_f64(-b);
        e
    }

    /// Adds one `f64` (Shewchuk's grow-expansion with zero elimination).
    pub fn add_f64(&mut self, b: f64) {
        if !b.is_finite() {
            self.exact = false;
            return;
        }
        let mut q = b;
        let mut k = 0;
        for i in 0..self.len {
            let (s, e) = two_sum(q, self.c[i]);
            q = s;
            if e != 0.0 {
                self.c[k] = e;
                k += 1;
            }
        }
        if q != 0.0 {
            if k == CAP {
                self.exact = false;
                return;
            }
            self.c[k] = q;
            k += 1;
        }
        if !q.is_finite() {
            self.exact = false;
        }
        self.len = k;
    }

    /// Adds another expansion.
    pub fn add(&mut self, o: &Exp) {
        self.exact &= o.exact;
        for i in 0..o.len {
            self.add_f64(o.c[i]);
        }
        if self.len > 16 {
            self.compress();
        }
    }

    /// Subtracts another expansion.
    pub fn sub(&mut self, o: &Exp) {
        self.exact &= o.exact;
        for i in 0..o.len {
            self.add_f64(-o.c[i]);
        }
        if self.len > 16 {
            self.compress();
        }
    }

    /// The sum of two expansions.
    pub fn plus(mut self, o: &Exp) -> Exp {
        self.add(o);
        self
    }

    /// The difference of two expansions.
    pub fn minus(mut self, o: &Exp) -> Exp {
        self.sub(o);
        self
    }

    /// The product of two expansions.
    pub fn mul(&self, o: &Exp) -> Exp {
        let mut out = Exp::ZERO;
        out.exact = self.exact && o.exact;
        for i in 0..self.len {
            for j in 0..o.len {
                let (p, e) = two_product(self.c[i], o.c[j]);
                if !(TINY_PRODUCT..=HUGE_PRODUCT).contains(&p.abs()) {
                    out.exact = false;
                }
                out.add_f64(e);
                out.add_f64(p);
            }
        }
        out.compress();
        out
    }

    /// The product with one `f64`.
    pub fn scale(&self, b: f64) -> Exp {
        self.mul(&Exp::from(b))
    }

    /// Shewchuk's compression: the same value in as few components as it takes.
    fn compress(&mut self) {
        if self.len <= 1 {
            return;
        }
        let m = self.len;
        let mut g = [0.0; CAP];
        let mut bottom = m - 1;
        let mut q = self.c[m - 1];
        for i in (0..m - 1).rev() {
            let (s, e) = two_sum(q, self.c[i]);
            q = s;
            if e != 0.0 {
                g[bottom] = q;
                bottom -= 1;
                q = e;
            }
        }
        g[bottom] = q;
        let mut top = 0;
        for &h in &g[bottom + 1..m] {
            let (s, e) = two_sum(h, q);
            q = s;
            if e != 0.0 {
                self.c[top] = e;
                top += 1;
            }
        }
        self.c[top] = q;
        self.len = top + 1;
    }

    /// The exact sign (−1, 0 or +1), or `None` when the value could not be held exactly.
    #[inline]
    pub fn sign(&self) -> Option<i8> {
        if !self.exact {
            return None;
        }
        // Nonoverlapping, smallest first: the last nonzero component has the sign.
        Some(match self.c[..self.len].iter().rev().find(|&&x| x != 0.0) {
            None => 0,
            Some(&x) if x > 0.0 => 1,
            Some(_) => -1,
        })
    }
}

/// Shewchuk's error bound for the filtered orientation: `|fl(det) − det| ≤ (3 + 16u)·u·Σ|terms|`.
const CCW_ERR: f64 = (3.0 + 16.0 * U) * U;

/// The sign of the orientation `det(b − a, c − a)` of `(a, b, c)`: `+1` for a left turn,
/// `−1` for a right turn, `0` for collinear points; `None` only when an intermediate
/// product leaves `[2^-960, 2^960]` (the caller then answers conservatively).
///
/// **Exact**: an error-bounded floating-point filter decides whenever the rounded determinant
/// exceeds Shewchuk's bound; otherwise the determinant is evaluated as an exact expansion.
#[inline]
pub(crate) fn orient(a: Vect2, b: Vect2, c: Vect2) -> Option<i8> {
    let l = (a.x - c.x) * (b.y - c.y);
    let r = (a.y - c.y) * (b.x - c.x);
    let det = l - r;
    let sum = l.abs() + r.abs();
    if sum.is_finite() && sum > 1e-250 {
        let bound = CCW_ERR * sum;
        if det > bound {
            return Some(1);
        }
        if -det > bound {
            return Some(-1);
        }
    }
    orient_exact(a, b, c)
}

/// The exact orientation by expansions (the filter's fallback).
#[cold]
fn orient_exact(a: Vect2, b: Vect2, c: Vect2) -> Option<i8> {
    let mut d = Exp::diff(a.x, c.x).mul(&Exp::diff(b.y, c.y));
    d.sub(&Exp::diff(a.y, c.y).mul(&Exp::diff(b.x, c.x)));
    d.sign()
}

/// `√(x² + y²)` with relative error at most `2u` (one ulp), without spurious underflow or
/// overflow.
#[inline]
pub(crate) fn norm2(x: f64, y: f64) -> f64 {
    let m = x.abs().max(y.abs());
    if m > 1e-120 && m < 1e120 {
        // No square underflows enough to matter (a lost y² is below u·x²) or overflows.
        libm::sqrt(x * x + y * y)
    } else {
        libm::hypot(x, y)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn orientation_is_exact_where_the_filter_cannot_decide() {
        let v = Vect2::new;
        // Nearly collinear: c sits one ulp off the line through a and b.
        let (a, b) = (v(0.5, 0.5), v(12.0, 12.0));
        assert_eq!(orient(a, b, v(24.0, 24.0)), Some(0));
        assert_eq!(orient(a, b, v(24.0, 24.000000000000004)), Some(1));
        assert_eq!(orient(a, b, v(24.000000000000004, 24.0)), Some(-1));
        assert_eq!(orient(v(0.0, 0.0), v(1.0, 0.0), v(0.0, 1.0)), Some(1));
    }

    #[test]
    fn expansions_cancel_exactly() {
        // (1 + 2^-60)² − 1 − 2^-59 = 2^-120 > 0.
        let x = Exp::from(1.0).mul(&Exp::from(1.0));
        let mut y = Exp::from(1.0);
        y.add_f64(libm::ldexp(1.0, -60));
        let mut z = y.mul(&y);
        z.sub(&x);
        z.add_f64(-libm::ldexp(1.0, -59));
        assert_eq!(z.sign(), Some(1));
        z.add_f64(-libm::ldexp(1.0, -120));
        assert_eq!(z.sign(), Some(0));
        assert_eq!(Exp::from(1e300).mul(&Exp::from(1e300)).sign(), None);
    }
}
