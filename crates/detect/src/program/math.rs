//! The elementary functions of plain evaluation: std's with the `std` feature (bit-identical
//! to the tree walk of `corners-expr`), `libm`'s without.

#[cfg(feature = "std")]
mod imp {
    extern crate std;

    pub fn powi(x: f64, n: i32) -> f64 {
        x.powi(n)
    }
    pub fn sqrt(x: f64) -> f64 {
        x.sqrt()
    }
    pub fn powf(x: f64, y: f64) -> f64 {
        x.powf(y)
    }
    pub fn abs(x: f64) -> f64 {
        x.abs()
    }
    pub fn sin(x: f64) -> f64 {
        x.sin()
    }
    pub fn cos(x: f64) -> f64 {
        x.cos()
    }
    pub fn tan(x: f64) -> f64 {
        x.tan()
    }
    pub fn asin(x: f64) -> f64 {
        x.asin()
    }
    pub fn acos(x: f64) -> f64 {
        x.acos()
    }
    pub fn atan(x: f64) -> f64 {
        x.atan()
    }
    pub fn exp(x: f64) -> f64 {
        x.exp()
    }
    pub fn ln(x: f64) -> f64 {
        x.ln()
    }
}

#[cfg(not(feature = "std"))]
mod imp {
    pub use libm::{
        acos, asin, atan, cos, exp, fabs as abs, log as ln, pow as powf, sin, sqrt, tan,
    };

    /// `x^n` by repeated squaring (compiler-rt's `__powidf2`, which std's `f64::powi` calls).
    pub use corners_interval::ball::powi;
}

pub use imp::*;
