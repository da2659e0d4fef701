//! Generates `$OUT_DIR/acasx.rs` and `$OUT_DIR/figure1.rs`, the unsafe regions of
//! `examples/acasx.corners` and `examples/figure1.corners` as Rust.

// The library's own entry point (`corners::codegen`), included by path so that this build
// script depends on the generator crates only, not on the `corners` CLI package.
#[allow(dead_code, missing_docs)]
#[path = "../../src/codegen.rs"]
mod codegen;

use std::path::{Path, PathBuf};

fn main() {
    let manifest = PathBuf::from(
        std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"),
    );
    println!("cargo:rerun-if-changed=../../src/codegen.rs");
    for name in ["acasx", "figure1"] {
        let spec = manifest.join(format!("../{name}.corners"));
        let out = Path::new(&std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"))
            .join(format!("{name}.rs"));
        println!("cargo:rerun-if-changed={}", spec.display());
        if let Err(e) = codegen::generate_rust(&spec, &out) {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
