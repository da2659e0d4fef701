//! Trajectory pieces in their local frame: `b = f(a)` with `a` the independent variable.
//!
//! A `y = f(x)` piece has `(a, b) = (x, y)`; an `x = f(y)` piece has `(a, b) = (y, x)`. Every
//! construction of the generator runs in the local frame; points are mapped back with
//! [`LocalPiece::global`].

use crate::exact::approx;
use crate::polygon::Point;
use crate::RegionError;
use corners_expr::Expr;
use corners_lang::{Axis, Piece};

/// A piece `b = f(a)` on the closed domain `[lo, hi]` (`None`: unbounded).
#[derive(Clone, Debug, PartialEq)]
pub struct LocalPiece {
    /// Index of the piece in the spec.
    pub index: usize,
    /// The independent variable.
    pub var: Axis,
    /// `f` in the symbol of `var`.
    pub f: Expr,
    /// `f'`.
    pub df: Expr,
    /// Lower end of the domain.
    pub lo: Option<Expr>,
    /// Upper end of the domain.
    pub hi: Option<Expr>,
}

impl LocalPiece {
    /// The local form of spec piece `index`; the domain is closed (the unsafe region is closed).
    pub fn new(index: usize, piece: &Piece) -> Result<LocalPiece, RegionError> {
        let var = piece.var;
        let f = piece.f.simplify();
        let df = f.diff(var.name()).simplify();
        let lo = piece.lo.as_ref().map(|b| b.value.simplify());
        let hi = piece.hi.as_ref().map(|b| b.value.simplify());
        let local = LocalPiece {
            index,
            var,
            f,
            df,
            lo,
            hi,
        };
        if local.is_numeric() {
            let open = |b: &Option<corners_lang::Bound>| b.as_ref().is_some_and(|b| !b.inclusive);
            local.check_defined([open(&piece.lo), open(&piece.hi)])?;
        }
        Ok(local)
    }

    /// Whether the piece has no parameters: `f` in its variable only, constant domain ends.
    pub fn is_numeric(&self) -> bool {
        let var = self.var.name();
        self.f.free_symbols().iter().all(|s| s == var)
            && self.lo.as_ref().is_none_or(Expr::is_constant)
            && self.hi.as_ref().is_none_or(Expr::is_constant)
    }

    /// `f(t)`, simplified.
    pub fn at(&self, t: &Expr) -> Expr {
        self.f.subs(self.var.name(), t).simplify()
    }

    /// `f(t)` in `f64`.
    pub fn value(&self, t: f64) -> f64 {
        self.f.eval(&[(self.var.name(), t)]).unwrap_or(f64::NAN)
    }

    /// `f'(t)` in `f64`.
    pub fn slope(&self, t: f64) -> f64 {
        self.df.eval(&[(self.var.name(), t)]).unwrap_or(f64::NAN)
    }

    /// The global point `(x, y)` of the local point `(a, b)`.
    pub fn global(&self, a: Expr, b: Expr) -> Point {
        match self.var {
            Axis::X => (a, b),
            Axis::Y => (b, a),
        }
    }

    /// The local point `(a, b)` of the global point `(x, y)`.
    pub fn local(&self, p: &Point) -> Point {
        match self.var {
            Axis::X => p.clone(),
            Axis::Y => (p.1.clone(), p.0.clone()),
        }
    }

    /// The trajectory point at parameter `t`, in global coordinates.
    pub fn point(&self, t: &Expr) -> Point {
        self.global(t.clone(), self.at(t))
    }

    /// The `f64` domain, with infinite ends where unbounded.
    pub fn approx_domain(&self) -> (f64, f64) {
        (
            self.lo.as_ref().map_or(f64::NEG_INFINITY, approx),
            self.hi.as_ref().map_or(f64::INFINITY, approx),
        )
    }

    /// Reject a piece that is undefined (not a finite real) somewhere on its domain.
    ///
    /// Sampled at 513 points of the bounded part of the domain, endpoints included; a piece
    /// undefined only between samples is caught by the interval checks of transition points.
    /// `open`: whether the lower and the upper end are excluded from the spec's domain.
    fn check_defined(&self, open: [bool; 2]) -> Result<(), RegionError> {
        let (lo, hi) = self.approx_domain();
        let (a, b) = match (lo.is_finite(), hi.is_finite()) {
            (true, true) => (lo, hi),
            (true, false) => (lo, lo + 1e3_f64.max(lo.abs())),
            (false, true) => (hi - 1e3_f64.max(hi.abs()), hi),
            (false, false) => (-1e3, 1e3),
        };
        // The ends exactly (sqrt(R^2 - x^2) at x = R is 0, though f64 may round it below),
        // the inside in f64.
        for (end, open) in [&self.lo, &self.hi].into_iter().zip(open) {
            let Some(end) = end else { continue };
            let value = self.at(end);
            let v = approx(&value);
            if !v.is_finite() {
                // Real but beyond f64 (`x^3` at `x = 1e300`): say so, not "undefined".
                if let Some(big) = beyond_f64(&value) {
                    return Err(RegionError::OutOfRange {
                        piece: self.index,
                        at: format!(
                            "{} = {}",
                            self.var.name(),
                            crate::region::short(approx(end))
                        ),
                        value: big,
                    });
                }
                if open {
                    return Err(RegionError::OpenEnd {
                        piece: self.index,
                        var: self.var.name().to_string(),
                        at: end.to_string(),
                    });
                }
                return Err(RegionError::Undefined {
                    piece: self.index,
                    at: approx(end),
                });
            }
        }
        const N: usize = 512;
        for k in 1..N {
            let t = a + (b - a) * (k as f64) / (N as f64);
            let v = self.value(t);
            if v.is_infinite() && self.at(&Expr::num(exact(t))).is_constant() {
                let value = self.at(&Expr::num(exact(t)));
                if let Some(big) = beyond_f64(&value) {
                    return Err(RegionError::OutOfRange {
                        piece: self.index,
                        at: format!("{} = {}", self.var.name(), crate::region::short(t)),
                        value: big,
                    });
                }
            }
            if !v.is_finite() {
                return Err(RegionError::Undefined {
                    piece: self.index,
                    at: t,
                });
            }
        }
        Ok(())
    }
}

/// The exact rational value of a finite `f64`.
fn exact(t: f64) -> corners_expr::Rational {
    corners_expr::Rational::from_float(t).unwrap_or_default()
}

/// `e`'s approximate value, printed, when it is a real number beyond the range of `f64`.
fn beyond_f64(e: &Expr) -> Option<String> {
    let iv = corners_expr::compare::enclose(e, 64)?;
    let mid = (&iv.lo + &iv.hi) / corners_expr::Rational::from_integer(2.into());
    let digits = num_traits::Signed::abs(&mid).to_integer().to_string().len();
    if digits < 309 {
        return None;
    }
    let sign = if mid < corners_expr::Rational::from_integer(0.into()) {
        "-"
    } else {
        ""
    };
    Some(format!("{sign}1e{}", digits - 1))
}
