//! Outward-rounded interval arithmetic, written for the oracle alone.

/// A closed interval `[lo, hi]` (possibly with infinite ends).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iv {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

/// Relative widening applied after every floating-point operation (a few ulps: covers the
/// correctly rounded basic operations and libm's transcendental functions).
pub(crate) const REL: f64 = 8.0 * f64::EPSILON;
/// Absolute widening (covers underflow).
pub(crate) const ABS: f64 = 1e-300;

pub(crate) fn down(x: f64) -> f64 {
    if x.is_nan() {
        f64::NEG_INFINITY
    } else if x.is_infinite() {
        x
    } else {
        x - x.abs() * REL - ABS
    }
}

pub(crate) fn up(x: f64) -> f64 {
    if x.is_nan() {
        f64::INFINITY
    } else if x.is_infinite() {
        x
    } else {
        x + x.abs() * REL + ABS
    }
}

impl Iv {
    /// `[lo, hi]`, widened outward by a few ulps.
    pub fn out(lo: f64, hi: f64) -> Iv {
        Iv {
            lo: down(lo),
            hi: up(hi),
        }
    }

    /// The exact interval `[lo, hi]` (no widening).
    pub fn exact(lo: f64, hi: f64) -> Iv {
        Iv { lo, hi }
    }

    /// The whole real line.
    pub fn entire() -> Iv {
        Iv {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
        }
    }

    /// The point `x` (exact).
    pub fn point(x: f64) -> Iv {
        Iv { lo: x, hi: x }
    }

    pub(crate) fn is_finite(self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }

    pub(crate) fn contains_zero(self) -> bool {
        self.lo <= 0.0 && self.hi >= 0.0
    }

    pub(crate) fn mid(self) -> f64 {
        0.5 * self.lo + 0.5 * self.hi
    }

    pub(crate) fn rad(self) -> f64 {
        0.5 * self.hi - 0.5 * self.lo
    }

    pub(crate) fn hull(self, o: Iv) -> Iv {
        Iv {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    pub(crate) fn add(self, o: Iv) -> Iv {
        Iv::out(self.lo + o.lo, self.hi + o.hi)
    }

    pub(crate) fn neg(self) -> Iv {
        Iv {
            lo: -self.hi,
            hi: -self.lo,
        }
    }

    pub(crate) fn mul(self, o: Iv) -> Iv {
        let ps = [
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ];
        if ps.iter().any(|p| p.is_nan()) {
            // 0 * inf: stay sound.
            return Iv::entire();
        }
        let lo = ps.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = ps.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Iv::out(lo, hi)
    }

    pub(crate) fn recip(self) -> Iv {
        if self.contains_zero() {
            return Iv::entire();
        }
        Iv::out(1.0 / self.hi, 1.0 / self.lo)
    }

    pub(crate) fn abs(self) -> Iv {
        if self.lo >= 0.0 {
            self
        } else if self.hi <= 0.0 {
            self.neg()
        } else {
            Iv {
                lo: 0.0,
                hi: (-self.lo).max(self.hi),
            }
        }
    }

    pub(crate) fn sign(self) -> Iv {
        if self.lo > 0.0 {
            Iv::point(1.0)
        } else if self.hi < 0.0 {
            Iv::point(-1.0)
        } else {
            Iv::exact(-1.0, 1.0)
        }
    }

    pub(crate) fn powi(self, n: i32) -> Iv {
        if n == 0 {
            return Iv::point(1.0);
        }
        if n < 0 {
            return self.powi(-n).recip();
        }
        let (a, b) = (self.lo.powi(n), self.hi.powi(n));
        if n % 2 == 1 || self.lo >= 0.0 {
            Iv::out(a, b)
        } else if self.hi <= 0.0 {
            Iv::out(b, a)
        } else {
            Iv::out(0.0, a.max(b))
        }
    }

    pub(crate) fn sin(self) -> Iv {
        use std::f64::consts::{FRAC_PI_2, TAU};
        if !self.is_finite() || self.hi - self.lo >= TAU {
            return Iv::exact(-1.0, 1.0);
        }
        // Widen the argument a little so that extrema near the ends are not missed.
        let w = 1e-12 * (1.0 + self.lo.abs().max(self.hi.abs()));
        let (lo, hi) = (self.lo - w, self.hi + w);
        let mut r = Iv::out(
            self.lo.sin().min(self.hi.sin()),
            self.lo.sin().max(self.hi.sin()),
        );
        let k = ((lo - FRAC_PI_2) / TAU).ceil();
        if FRAC_PI_2 + k * TAU <= hi {
            r.hi = 1.0;
        }
        let k = ((lo + FRAC_PI_2) / TAU).ceil();
        if -FRAC_PI_2 + k * TAU <= hi {
            r.lo = -1.0;
        }
        Iv {
            lo: r.lo.max(-1.0),
            hi: r.hi.min(1.0),
        }
    }

    pub(crate) fn cos(self) -> Iv {
        self.add(Iv::out(
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::FRAC_PI_2,
        ))
        .sin()
    }
}
