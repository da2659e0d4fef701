//! Rust code generation for build scripts: a `.corners` spec in, a dependency-free Rust module
//! with `pub fn is_unsafe(params..., xo: f64, yo: f64) -> bool` out.
//!
//! ```no_run
//! // build.rs
//! use std::path::Path;
//! let out = Path::new(&std::env::var("OUT_DIR").unwrap()).join("region.rs");
//! corners::codegen::generate_rust(Path::new("acasx.corners"), &out).unwrap();
//! println!("cargo:rerun-if-changed=acasx.corners");
//! // and in the crate: include!(concat!(env!("OUT_DIR"), "/region.rs"));
//! ```
//!
//! This file names only the workspace crates (`corners_lang`, `corners_region`,
//! `corners_expr`), never `crate::`, so a build script may also `#[path]`-include it without
//! depending on the whole `corners` package.

use std::fmt;
use std::path::{Path, PathBuf};

/// Why [`generate_rust`] failed; every variant names the file concerned.
#[derive(Debug)]
pub enum CodegenError {
    /// The spec could not be read.
    Read {
        /// The spec's path.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
    /// The spec does not parse or check (the message has the caret-style location).
    Spec {
        /// The spec's path.
        path: PathBuf,
        /// The rendered error.
        message: String,
    },
    /// The region generator rejected the spec.
    Region {
        /// The spec's path.
        path: PathBuf,
        /// The generator's message.
        message: String,
    },
    /// The output could not be written.
    Write {
        /// The output path.
        path: PathBuf,
        /// The I/O error.
        source: std::io::Error,
    },
}

impl fmt::Display for CodegenError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            CodegenError::Read { path, source } => {
                write!(f, "cannot read {}: {source}", path.display())
            }
            CodegenError::Spec { message, .. } => write!(f, "{message}"),
            CodegenError::Region { path, message } => {
                write!(
                    f,
                    "{}: cannot generate the unsafe region: {message}",
                    path.display()
                )
            }
            CodegenError::Write { path, source } => {
                write!(f, "cannot write {}: {source}", path.display())
            }
        }
    }
}

impl std::error::Error for CodegenError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            CodegenError::Read { source, .. } | CodegenError::Write { source, .. } => Some(source),
            _ => None,
        }
    }
}

/// The Rust module of the spec text `src` (named `file` in errors), with the predicate
/// `fn_name`.
pub fn rust_source(src: &str, file: &Path, fn_name: &str) -> Result<String, CodegenError> {
    let name = file.display().to_string();
    let spec = corners_lang::parse(src, &name).map_err(|e| CodegenError::Spec {
        path: file.to_path_buf(),
        message: e.to_string(),
    })?;
    let region = corners_region::generate(&spec).map_err(|e| CodegenError::Region {
        path: file.to_path_buf(),
        message: e.to_string(),
    })?;
    let mut out = format!(
        "// From {}.\n",
        file.file_name()
            .map_or(name.clone(), |n| n.to_string_lossy().into_owned())
    );
    out.push_str(&corners_expr::print::rust::module(
        &region.formula,
        &region.params,
        fn_name,
    ));
    Ok(out)
}

/// Read the spec at `spec_path`, generate its unsafe region and write
/// `print::rust::module(&region.formula, &region.params, "is_unsafe")` to `out_path`
/// (only when the content changed, so that dependents are not rebuilt needlessly).
pub fn generate_rust(spec_path: &Path, out_path: &Path) -> Result<(), CodegenError> {
    let src = std::fs::read_to_string(spec_path).map_err(|source| CodegenError::Read {
        path: spec_path.to_path_buf(),
        source,
    })?;
    let code = rust_source(&src, spec_path, "is_unsafe")?;
    if std::fs::read_to_string(out_path).is_ok_and(|old| old == code) {
        return Ok(());
    }
    std::fs::write(out_path, code).map_err(|source| CodegenError::Write {
        path: out_path.to_path_buf(),
        source,
    })
}
