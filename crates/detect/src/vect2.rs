//! The 2D vector of the paper (Narkawicz & Hagen, Sec. I, "Mathematical Background").

use core::ops::{Add, Mul, Neg, Sub};

/// A horizontal position or velocity, `(x, y)`, in any consistent unit (SI in practice).
///
/// ```
/// use corners_detect::Vect2;
/// let v = Vect2::new(3.0, 4.0);
/// assert_eq!(v.sqv(), 25.0);
/// assert_eq!(v.perp_r(), Vect2::new(4.0, -3.0));
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Vect2 {
    /// The first (east) coordinate.
    pub x: f64,
    /// The second (north) coordinate.
    pub y: f64,
}

impl Vect2 {
    /// The zero vector `0 = (0, 0)`.
    pub const ZERO: Vect2 = Vect2 { x: 0.0, y: 0.0 };

    /// The vector `(x, y)`.
    #[inline]
    pub const fn new(x: f64, y: f64) -> Self {
        Vect2 { x, y }
    }

    /// The dot product `self · o`.
    #[inline]
    pub fn dot(self, o: Vect2) -> f64 {
        self.x * o.x + self.y * o.y
    }

    /// The square `self · self` (the paper's `s²`).
    #[inline]
    pub fn sqv(self) -> f64 {
        self.dot(self)
    }

    /// The Euclidean norm `‖self‖`.
    #[inline]
    pub fn norm(self) -> f64 {
        libm::sqrt(self.sqv())
    }

    /// The determinant `self.x·o.y − self.y·o.x` (positive when `o` turns left from `self`).
    #[inline]
    pub fn det(self, o: Vect2) -> f64 {
        self.x * o.y - self.y * o.x
    }

    /// The right perpendicular `(y, −x)` (the paper's `v⊥`; its printed `(v_y, v_x)` drops a sign).
    #[inline]
    pub fn perp_r(self) -> Vect2 {
        Vect2::new(self.y, -self.x)
    }

    /// Both coordinates are finite (neither NaN nor infinite).
    #[inline]
    pub fn is_finite(self) -> bool {
        self.x.is_finite() && self.y.is_finite()
    }

    /// `self + t·v`: the position at time `t` of a point starting at `self` with velocity `v`.
    #[inline]
    pub fn linear(self, v: Vect2, t: f64) -> Vect2 {
        Vect2::new(self.x + t * v.x, self.y + t * v.y)
    }
}

impl Add for Vect2 {
    type Output = Vect2;
    #[inline]
    fn add(self, o: Vect2) -> Vect2 {
        Vect2::new(self.x + o.x, self.y + o.y)
    }
}

impl Sub for Vect2 {
    type Output = Vect2;
    #[inline]
    fn sub(self, o: Vect2) -> Vect2 {
        Vect2::new(self.x - o.x, self.y - o.y)
    }
}

impl Neg for Vect2 {
    type Output = Vect2;
    #[inline]
    fn neg(self) -> Vect2 {
        Vect2::new(-self.x, -self.y)
    }
}

impl Mul<Vect2> for f64 {
    type Output = Vect2;
    #[inline]
    fn mul(self, v: Vect2) -> Vect2 {
        Vect2::new(self * v.x, self * v.y)
    }
}

impl From<[f64; 2]> for Vect2 {
    #[inline]
    fn from(a: [f64; 2]) -> Self {
        Vect2::new(a[0], a[1])
    }
}
