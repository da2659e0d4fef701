//! Three-valued comparisons of enclosures ([`Truth`]) and the piecewise pick.
//!
//! Like `interval.rs`, this file is also emitted into generated Rust modules (inside
//! `mod corners_interval`, beside `mod interval`), so it stays self-contained: `core` only, the
//! enclosures named `super::interval::Enclosure`.
//!
//! # Comparisons
//! `a CMP b` is a [`Truth`]: it *must* hold when it holds for every pair of values in the
//! enclosures, and *may* hold unless it fails for every pair, with plain evaluation's rule for
//! undefined values (a relation with an undefined operand is false, `!=` true).

/// The enclosures compared (a path, not a `use`: generated modules embed this file verbatim).
type Enclosure = super::interval::Enclosure;

/// What a relation between enclosures says: whether it may hold (for some pair of values) and
/// whether it must (for every pair). `must` implies `may`.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Truth {
    /// Whether the relation holds for some pair of values.
    pub may: bool,
    /// Whether it holds for every pair.
    pub must: bool,
}

impl Truth {
    /// A decided truth value.
    pub const fn of(b: bool) -> Truth {
        Truth { may: b, must: b }
    }

    /// `Some(value)` when decided, `None` when it may go either way.
    #[inline(always)]
    pub fn decided(self) -> Option<bool> {
        if self.must {
            Some(true)
        } else if !self.may {
            Some(false)
        } else {
            None
        }
    }
}

impl core::ops::BitAnd for Truth {
    type Output = Truth;
    #[inline(always)]
    fn bitand(self, o: Truth) -> Truth {
        Truth {
            may: self.may && o.may,
            must: self.must && o.must,
        }
    }
}

impl core::ops::BitOr for Truth {
    type Output = Truth;
    #[inline(always)]
    fn bitor(self, o: Truth) -> Truth {
        Truth {
            may: self.may || o.may,
            must: self.must || o.must,
        }
    }
}

impl core::ops::Not for Truth {
    type Output = Truth;
    #[inline(always)]
    fn not(self) -> Truth {
        Truth {
            may: !self.must,
            must: !self.may,
        }
    }
}

/// A relation from whether it surely holds and whether it surely fails.
#[inline(always)]
fn truth(holds: bool, fails: bool) -> Truth {
    Truth {
        may: holds || !fails,
        must: holds,
    }
}

/// The relation between an undefined operand and anything: false, `!=` true.
#[inline(always)]
fn undefined_pair(x: Enclosure, y: Enclosure) -> bool {
    !x.defined() || !y.defined()
}

/// `x < y`.
#[inline(always)]
pub fn lt(x: Enclosure, y: Enclosure) -> Truth {
    if undefined_pair(x, y) {
        return Truth::of(false);
    }
    truth(!(x.nan | y.nan) && x.hi < y.lo, x.lo >= y.hi)
}

/// `x <= y`.
#[inline(always)]
pub fn le(x: Enclosure, y: Enclosure) -> Truth {
    if undefined_pair(x, y) {
        return Truth::of(false);
    }
    truth(!(x.nan | y.nan) && x.hi <= y.lo, x.lo > y.hi)
}

/// `x > y`.
#[inline(always)]
pub fn gt(x: Enclosure, y: Enclosure) -> Truth {
    lt(y, x)
}

/// `x >= y`.
#[inline(always)]
pub fn ge(x: Enclosure, y: Enclosure) -> Truth {
    le(y, x)
}

/// `x == y`.
#[inline(always)]
pub fn eq(x: Enclosure, y: Enclosure) -> Truth {
    if undefined_pair(x, y) {
        return Truth::of(false);
    }
    let equal_points = x.lo == x.hi && y.lo == y.hi && x.lo == y.lo;
    let apart = x.hi < y.lo || y.hi < x.lo;
    truth(!(x.nan | y.nan) && equal_points, apart)
}

/// `x != y`.
#[inline(always)]
pub fn ne(x: Enclosure, y: Enclosure) -> Truth {
    !eq(x, y)
}

/// The value of a piecewise branch with condition `c` and value `v`, `rest` the value of the
/// later branches: `v` where `c` must hold, `rest` where it cannot, their hull otherwise.
#[inline(always)]
pub fn pick(
    c: Truth,
    v: impl FnOnce() -> Enclosure,
    rest: impl FnOnce() -> Enclosure,
) -> Enclosure {
    if c.must {
        v()
    } else if !c.may {
        rest()
    } else {
        v().hull(rest())
    }
}
