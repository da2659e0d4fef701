//! The build-script API: a `.corners` spec in, a dependency-free Rust module with
//! `pub fn is_unsafe(params..., xo: f64, yo: f64) -> bool` out (see the crate docs for a
//! `build.rs`).

use crate::rust::Options;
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
/// `fn_name`: [`crate::rust::module`] of its unsafe region, its doc comment stating the
/// arguments' order and the parameters' assumptions, its items allowing clippy's lints.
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
    let options = Options {
        doc: arguments_doc(&spec),
        allow_clippy: true,
    };
    out.push_str(&crate::rust::module_with(
        &region.formula,
        &region.params,
        fn_name,
        &options,
    ));
    Ok(out)
}

/// The doc lines on the arguments: their order, and what each parameter is assumed to satisfy.
fn arguments_doc(spec: &corners_lang::Spec) -> Vec<String> {
    let mut doc = vec![String::new()];
    let names: Vec<String> = spec
        .params
        .iter()
        .map(|p| format!("`{}`", p.name))
        .collect();
    doc.push(if names.is_empty() {
        "Arguments: `xo`, `yo`, the obstacle's position (the spec has no parameters).".to_string()
    } else {
        format!(
            "Arguments, in this order: the parameters {}, then `xo`, `yo`, the obstacle's position.",
            names.join(", ")
        )
    });
    let assumed: Vec<String> = spec
        .params
        .iter()
        .flat_map(|p| p.assumptions.iter().map(|a| format!("`{a}`")))
        .collect();
    if !assumed.is_empty() {
        doc.push(String::new());
        doc.push(format!(
            "Assumes {}: the verdict is the region's only where these hold.",
            assumed.join(", ")
        ));
    }
    doc
}

/// Read the spec at `spec_path`, generate its unsafe region and write [`rust_source`] of it,
/// with the predicate `is_unsafe`, to `out_path` (only when the content changed, so that
/// dependents are not rebuilt needlessly).
pub fn generate_rust(
    spec_path: impl AsRef<Path>,
    out_path: impl AsRef<Path>,
) -> Result<(), CodegenError> {
    let (spec_path, out_path) = (spec_path.as_ref(), out_path.as_ref());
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
