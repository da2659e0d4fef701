//! The ACAS X climb advisory of `examples/acasx.corners` (active-corners paper, Sec. VI-A),
//! compiled into this crate by its build script: no parser, no generator, no allocation at run
//! time, just the generated predicate.
//!
//! ```
//! // The aircraft starts at the origin: an obstacle there is hit.
//! assert!(corners_codegen_example::is_unsafe(0.0, 0.0));
//! assert!(!corners_codegen_example::is_unsafe(-100.0, 100.0));
//! ```

// Generated code, warning-free under rustc and (its items allow clippy's lints) clippy.
mod acasx {
    include!(concat!(env!("OUT_DIR"), "/acasx.rs"));
}
pub use acasx::{is_unsafe, is_unsafe_conservative};

/// Figure 1 of the active-corners paper (`examples/figure1.corners`), generated the same way.
pub mod figure1 {
    include!(concat!(env!("OUT_DIR"), "/figure1.rs"));
}

/// The symbolic ACAS X advisory (`examples/acasx_symbolic.corners`): parameters first, as its
/// doc comment says. Compiled here so that clippy checks generated code with parameters.
pub mod acasx_symbolic {
    include!(concat!(env!("OUT_DIR"), "/acasx_symbolic.rs"));
}

/// A region with real algebraic roots (`examples/quartic_symbolic.corners`): the generated
/// module embeds `corners-roots`' algorithm.
pub mod quartic_symbolic {
    include!(concat!(env!("OUT_DIR"), "/quartic_symbolic.rs"));
}

/// The UAV turn (`examples/uav.corners`): square roots and piecewise pieces.
pub mod uav {
    include!(concat!(env!("OUT_DIR"), "/uav.rs"));
}

/// A sine wave then an exponential decay (`examples/transcendental.corners`): the
/// conservative export's enclosures of `sin`, `cos`, `exp`, `acos` and `log`.
pub mod transcendental {
    include!(concat!(env!("OUT_DIR"), "/transcendental.rs"));
}

/// The paper's own Appendix A, Eq. 15, for Figure 1 (w = 2, h = 1), written by hand: the
/// baseline of the `eq15` benchmark.
pub fn eq15(xo: f64, yo: f64) -> bool {
    let (w, h) = (2.0, 1.0);
    (xo >= -w
        && yo <= h
        && yo >= -2.0 * xo - 2.0 * w - h
        && xo <= 5.0 + w
        && yo <= -2.0 * xo + 2.0 * w + h
        && yo >= -10.0 - h)
        || (xo >= 5.0 - w && yo >= -10.0 - h && yo <= xo + w + h - 15.0 && yo >= xo - w - h - 15.0)
}
