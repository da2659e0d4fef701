//! Generates `$OUT_DIR/NAME.rs`, the unsafe region of `examples/NAME.corners` as Rust, for
//! six examples (numeric, symbolic, transcendental, with real roots), through the build-script API of
//! `corners-codegen` (an ordinary build-dependency, as in an outside crate).

use std::path::{Path, PathBuf};

fn main() {
    let manifest = PathBuf::from(
        std::env::var_os("CARGO_MANIFEST_DIR").expect("cargo sets CARGO_MANIFEST_DIR"),
    );
    for name in [
        "acasx",
        "figure1",
        "acasx_symbolic",
        "quartic_symbolic",
        "uav",
        "transcendental",
    ] {
        let spec = manifest.join(format!("../{name}.corners"));
        let out = Path::new(&std::env::var_os("OUT_DIR").expect("cargo sets OUT_DIR"))
            .join(format!("{name}.rs"));
        println!("cargo:rerun-if-changed={}", spec.display());
        if let Err(e) = corners_codegen::generate_rust(&spec, &out) {
            eprintln!("{e}");
            std::process::exit(1);
        }
    }
}
