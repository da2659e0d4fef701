//! The lowering of an unsafe-region formula (Eq. 6) to straight-line code, with two back ends:
//!
//! - [`program`]: the register [`corners_detect::program::Program`] of the `no_std` runtime
//!   (`corners region --format program`);
//! - [`rust`]: a self-contained Rust module (`corners region --format rust`);
//!
//! and the build-script API ([`generate_rust`]). Both back ends lower the same view of the
//! formula, [`corners_expr::dag::Dag`] (hash-consed: a subexpression used twice is one node,
//! computed once), and order `and`/`or` operands by the same cost estimate ([`cost`], each
//! with its own weights). Both keep `Formula::eval`'s `f64` semantics bit for bit.
//!
//! A build script needs only this crate (no CLI, plotting or font crates). In `Cargo.toml`:
//!
//! ```toml
//! [build-dependencies]
//! corners-codegen = { path = "…/crates/codegen" }
//! ```
//!
//! `build.rs`:
//!
//! ```no_run
//! // fn main() of build.rs:
//! let out = std::path::Path::new(&std::env::var("OUT_DIR").unwrap()).join("region.rs");
//! corners_codegen::generate_rust("acasx.corners", &out).unwrap();
//! println!("cargo:rerun-if-changed=acasx.corners");
//! ```
//!
//! and in the crate, `include!(concat!(env!("OUT_DIR"), "/region.rs"));` defines
//! `pub fn is_unsafe(params..., xo: f64, yo: f64) -> bool`, whose doc comment lists the
//! arguments in order and the parameters' assumptions. What `generate_rust` writes, compiled
//! as an outside crate would:
//!
//! ```
//! # let spec = "param w > 0\nparam h > 0\nvehicle rectangle(w, h)\ntrajectory\n  y = -2*x for 0 <= x <= 5\n";
//! # let dir = std::env::temp_dir().join(format!("corners-codegen-doc-{}", std::process::id()));
//! # std::fs::create_dir_all(&dir).unwrap();
//! # std::fs::write(dir.join("box.corners"), spec).unwrap();
//! corners_codegen::generate_rust(dir.join("box.corners"), dir.join("region.rs")).unwrap();
//! let code = std::fs::read_to_string(dir.join("region.rs")).unwrap();
//! assert!(code.contains("pub fn is_unsafe(w: f64, h: f64, xo: f64, yo: f64) -> bool"));
//! assert!(code.contains("/// Arguments, in this order: the parameters `w`, `h`, then `xo`, `yo`"));
//! assert!(code.contains("#[allow(clippy::all, clippy::pedantic)]"));
//! # std::fs::remove_dir_all(&dir).unwrap();
//! ```

mod build;
pub mod cost;
pub mod program;
pub mod rust;

pub use build::{generate_rust, rust_source, CodegenError};
pub use program::{compile, CompileError, CompiledRegion};
