//! The ACAS X climb advisory of `examples/acasx.corners` (active-corners paper, Sec. VI-A),
//! compiled into this crate by its build script: no parser, no generator, no allocation at run
//! time, just the generated predicate.
//!
//! ```
//! // The aircraft starts at the origin: an obstacle there is hit.
//! assert!(corners_codegen_example::is_unsafe(0.0, 0.0));
//! assert!(!corners_codegen_example::is_unsafe(-100.0, 100.0));
//! ```

include!(concat!(env!("OUT_DIR"), "/acasx.rs"));
