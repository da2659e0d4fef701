//! The exact reference: every predicate over the rationals (the `f64` inputs read exactly),
//! for comparison with the floating-point predicates at adversarial scales.

use corners_detect::Vect2;
use num_rational::BigRational;
use num_traits::{Signed, Zero};

/// An exact rational.
pub type Q = BigRational;

/// The exact value of a finite `f64`.
pub fn q(x: f64) -> Q {
    Q::from_float(x).expect("finite")
}

/// A vector of exact numbers `N` (rationals [`QV`] or scaled integers [`z::ZV`]).
#[derive(Clone, Debug)]
pub struct V<N> {
    /// x.
    pub x: N,
    /// y.
    pub y: N,
}

impl<N> V<N>
where
    for<'a> &'a N: std::ops::Sub<&'a N, Output = N> + std::ops::Mul<&'a N, Output = N>,
    N: std::ops::Add<Output = N>,
{
    /// `self − o`.
    pub fn sub(&self, o: &V<N>) -> V<N> {
        V {
            x: &self.x - &o.x,
            y: &self.y - &o.y,
        }
    }
    /// The dot product (for [`z::ZV`], scale `2^2K`).
    pub fn dot(&self, o: &V<N>) -> N {
        &self.x * &o.x + &self.y * &o.y
    }
}

/// An exact vector.
pub type QV = V<Q>;

/// The exact value of a vector.
pub fn qv(v: Vect2) -> QV {
    QV {
        x: q(v.x),
        y: q(v.y),
    }
}

impl QV {
    /// `self + t·o`.
    pub fn lin(&self, o: &QV, t: &Q) -> QV {
        QV {
            x: &self.x + t * &o.x,
            y: &self.y + t * &o.y,
        }
    }
}

/// `min over t ∈ [0, 1] of a t² + b t + c < d`, exactly.
pub fn quad_min_lt(a: &Q, b: &Q, c: &Q, d: &Q) -> bool {
    let one = Q::from_integer(1.into());
    let val = |t: &Q| a * t * t + b * t + c;
    let mut m = c.clone().min(a + b + c);
    if a.is_positive() {
        let v = -b / (Q::from_integer(2.into()) * a);
        if v >= Q::zero() && v <= one {
            m = m.min(val(&v));
        }
    }
    m < *d
}

/// `min over (r, t) ∈ [0, 1]² of a r² + b t² + c r t + d r + e t + f < bound`, exactly.
#[allow(clippy::too_many_arguments)]
pub fn quad_box_min_lt(a: &Q, b: &Q, c: &Q, d: &Q, e: &Q, f: &Q, bound: &Q) -> bool {
    let one = Q::from_integer(1.into());
    // The four sides.
    if quad_min_lt(a, &(c + d), &(b + e + f), bound)
        || quad_min_lt(a, d, f, bound)
        || quad_min_lt(b, &(c + e), &(a + d + f), bound)
        || quad_min_lt(b, e, f, bound)
    {
        return true;
    }
    // A positive definite form: its interior minimum.
    let disc = c * c - Q::from_integer(4.into()) * a * b;
    if a.is_positive() && disc.is_negative() {
        let two = Q::from_integer(2.into());
        let r = (&two * b * d - c * e) / &disc;
        let t = (&two * a * e - c * d) / &disc;
        if r >= Q::zero() && r <= one && t >= Q::zero() && t <= one {
            let v = a * &r * &r + b * &t * &t + c * &r * &t + d * &r + e * &t + f;
            return v < *bound;
        }
    }
    false
}

/// The fast exact reference: every `f64` as an integer multiple of `2^-1074` (exact for all
/// finite values), so distances and orientations are integer arithmetic without gcds.
pub mod z {
    use corners_detect::Vect2;
    use num_bigint::BigInt;
    use num_traits::{Signed, Zero};
    use std::cmp::Ordering;

    /// The scale exponent: a value `x` is held as `x·2^K`.
    pub const K: i32 = 1074;

    /// `x·2^K` exactly.
    pub fn zi(x: f64) -> BigInt {
        if x == 0.0 {
            return BigInt::zero();
        }
        let bits = x.to_bits();
        let neg = bits >> 63 == 1;
        let exp = ((bits >> 52) & 0x7ff) as i32;
        let frac = bits & ((1u64 << 52) - 1);
        let (m, e) = if exp == 0 {
            (frac, -1074)
        } else {
            (frac | (1u64 << 52), exp - 1075)
        };
        let v = BigInt::from(m) << (e + K) as usize;
        if neg {
            -v
        } else {
            v
        }
    }

    /// An exact vector, scaled by `2^K`.
    pub type ZV = super::V<BigInt>;

    /// The scaled exact vector.
    pub fn zv(v: Vect2) -> ZV {
        ZV {
            x: zi(v.x),
            y: zi(v.y),
        }
    }

    impl ZV {
        /// `det(self, o)` (scale `2^2K`).
        pub fn det(&self, o: &ZV) -> BigInt {
            &self.x * &o.y - &self.y * &o.x
        }
        /// `|x| + |y|` (scale `2^K`).
        pub fn l1(&self) -> BigInt {
            self.x.abs() + self.y.abs()
        }
    }

    /// A squared distance as the fraction `num/den` (scale `2^2K`), unreduced.
    pub struct D2 {
        /// Numerator.
        pub num: BigInt,
        /// Denominator (positive).
        pub den: BigInt,
    }

    impl D2 {
        /// Whether the distance² is below `t²` for `t = T·2^-(K + extra)`.
        pub fn below(&self, t: &BigInt, extra: u32) -> bool {
            // num/den < T²/2^(2·extra)  ⇔  num·2^(2·extra) < T²·den
            (&self.num << (2 * extra) as usize) < t * t * &self.den
        }
        /// Whether the distance is zero.
        pub fn is_zero(&self) -> bool {
            self.num.is_zero()
        }
    }

    /// The squared distance from `p` to the segment `[a, b]`.
    pub fn point_seg(p: &ZV, a: &ZV, b: &ZV) -> D2 {
        let one = BigInt::from(1);
        let w = p.sub(a);
        let e = b.sub(a);
        let (we, ee) = (w.dot(&e), e.dot(&e));
        if ee.is_zero() || !we.is_positive() {
            D2 {
                num: w.dot(&w),
                den: one,
            }
        } else if we >= ee {
            let u = p.sub(b);
            D2 {
                num: u.dot(&u),
                den: one,
            }
        } else {
            let d = e.det(&w);
            D2 {
                num: &d * &d,
                den: ee,
            }
        }
    }

    /// The sign of `det(b − a, c − a)`.
    pub fn orient(a: &ZV, b: &ZV, c: &ZV) -> Ordering {
        b.sub(a).det(&c.sub(a)).cmp(&BigInt::zero())
    }

    /// Whether `[a, b]` and `[c, d]` cross properly.
    pub fn proper_cross(a: &ZV, b: &ZV, c: &ZV, d: &ZV) -> bool {
        let opp = |x: Ordering, y: Ordering| x != Ordering::Equal && y != Ordering::Equal && x != y;
        opp(orient(a, b, c), orient(a, b, d)) && opp(orient(c, d, a), orient(c, d, b))
    }

    /// The stated false-alarm bound `buff·(1 + 2^-51) + 2^-46·m + 2^-469` for a scale `m`
    /// (given scaled by `2^K`), scaled by `2^(K + 469)`.
    pub fn close_bound(buff: f64, m: &BigInt) -> BigInt {
        let b = zi(buff);
        ((&b << 51usize) + &b) * (BigInt::from(1) << (469 - 51) as usize)
            + (m << (469 - 46) as usize)
            + (BigInt::from(1) << K as usize)
    }

    /// Checks a "closer than `buff`" verdict against the exact squared distances `d2s` (the
    /// distance is their least): never "not close" where exact is close, never "close"
    /// beyond the stated margin for the scale `m`.
    pub fn check_close(got: bool, d2s: &[D2], buff: f64, m: &BigInt) -> Result<(), String> {
        let b = zi(buff);
        if d2s.iter().any(|d| d.below(&b, 0)) && !got {
            return Err(format!("missed: an exact distance below buff {buff}"));
        }
        let lim = close_bound(buff, m);
        if got && !d2s.iter().any(|d| d.below(&lim, 469)) {
            return Err(format!("false alarm beyond the margin (buff {buff})"));
        }
        Ok(())
    }

    /// Even-odd containment of `p` in the closed polygon, exactly.
    pub fn inside_closed(poly: &[ZV], p: &ZV) -> bool {
        let n = poly.len();
        let mut c = false;
        for i in 0..n {
            let (a, b) = (&poly[i], &poly[(i + 1) % n]);
            if point_seg(p, a, b).is_zero() {
                return true;
            }
            if (a.y > p.y) != (b.y > p.y) {
                let o = orient(a, b, p);
                let up = b.y > a.y;
                if (up && o == Ordering::Greater) || (!up && o == Ordering::Less) {
                    c = !c;
                }
            }
        }
        c
    }
}
