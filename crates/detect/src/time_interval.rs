//! Closed time intervals, and a fixed-capacity list of them (no allocation).

/// A closed interval `[lo, hi]` of times; empty when `lo > hi` (or either end is NaN).
///
/// The paper encodes the empty interval as `(T, 0)`, which is *not* empty when `T = 0`; here
/// [`Interval::EMPTY`] is `[+∞, −∞]`, empty for every `T`.
///
/// ```
/// use corners_detect::Interval;
/// let i = Interval::new(1.0, 2.0).intersect(Interval::new(1.5, 3.0));
/// assert_eq!(i, Interval::new(1.5, 2.0));
/// assert!(Interval::new(2.0, 1.0).is_empty() && Interval::EMPTY.is_empty());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Interval {
    /// The first time of the interval.
    pub lo: f64,
    /// The last time of the interval.
    pub hi: f64,
}

impl Interval {
    /// The empty interval.
    pub const EMPTY: Interval = Interval {
        lo: f64::INFINITY,
        hi: f64::NEG_INFINITY,
    };

    /// The interval `[lo, hi]`.
    #[inline]
    pub const fn new(lo: f64, hi: f64) -> Self {
        Interval { lo, hi }
    }

    /// Whether no time lies in the interval.
    #[inline]
    pub fn is_empty(&self) -> bool {
        self.lo > self.hi || self.lo.is_nan() || self.hi.is_nan()
    }

    /// Whether `t` lies in the closed interval.
    #[inline]
    pub fn contains(&self, t: f64) -> bool {
        self.lo <= t && t <= self.hi
    }

    /// The intersection of two closed intervals.
    #[inline]
    pub fn intersect(self, o: Interval) -> Interval {
        Interval {
            lo: self.lo.max(o.lo),
            hi: self.hi.min(o.hi),
        }
    }

    /// The interval clipped to `[0, t]`, normalised to [`Interval::EMPTY`] when empty.
    #[inline]
    pub fn clip(self, t: f64) -> Interval {
        let i = self.intersect(Interval::new(0.0, t));
        if i.is_empty() {
            Interval::EMPTY
        } else {
            i
        }
    }
}

/// A list of at most `N` disjoint, sorted closed intervals, stored inline (no allocation).
///
/// Pushing beyond the capacity never fails and never drops time: the new interval is merged
/// into the last one (a superset, the safe direction) and [`IntervalList::coarsened`] is set.
///
/// ```
/// use corners_detect::{Interval, IntervalList};
/// let mut l = IntervalList::<1>::new();
/// l.push(Interval::new(0.0, 1.0));
/// l.push(Interval::new(2.0, 3.0));
/// assert_eq!(l.as_slice(), &[Interval::new(0.0, 3.0)]);
/// assert!(l.coarsened());
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct IntervalList<const N: usize> {
    items: [Interval; N],
    len: usize,
    coarsened: bool,
}

impl<const N: usize> Default for IntervalList<N> {
    fn default() -> Self {
        Self::new()
    }
}

impl<const N: usize> IntervalList<N> {
    /// The empty list.
    pub const fn new() -> Self {
        IntervalList {
            items: [Interval::EMPTY; N],
            len: 0,
            coarsened: false,
        }
    }

    /// Appends an interval at or after the last one; touching or overlapping ones merge.
    /// Empty intervals are ignored.
    pub fn push(&mut self, i: Interval) {
        if i.is_empty() {
            return;
        }
        if self.len > 0 {
            let last = &mut self.items[self.len - 1];
            if i.lo <= last.hi {
                last.hi = last.hi.max(i.hi);
                last.lo = last.lo.min(i.lo);
                return;
            }
        }
        if self.len < N {
            self.items[self.len] = i;
            self.len += 1;
        } else if N > 0 {
            self.coarsened = true;
            self.items[N - 1].hi = self.items[N - 1].hi.max(i.hi);
        } else {
            self.coarsened = true;
        }
    }

    /// The intervals, sorted and disjoint.
    pub fn as_slice(&self) -> &[Interval] {
        &self.items[..self.len]
    }

    /// The number of intervals.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether the list holds no interval.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Whether intervals had to be merged because the capacity `N` was reached (with `N = 0`:
    /// whether any interval was pushed at all).
    pub fn coarsened(&self) -> bool {
        self.coarsened
    }

    /// Whether some interval of the list contains `t`.
    pub fn contains(&self, t: f64) -> bool {
        self.as_slice().iter().any(|i| i.contains(t))
    }
}
