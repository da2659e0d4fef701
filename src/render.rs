//! The export formats of `corners region`: one [`render`] that the CLI and the export snapshot
//! tests share, so a test cannot drift from what the command prints.

use crate::load::{FormulaFile, Loaded};
use std::path::Path;

/// An output format of `corners region`.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Format {
    /// The formula in the spec language's syntax.
    Text,
    /// LaTeX (display-math body; `--standalone` for a document).
    Latex,
    /// Wolfram Language with a `RegionPlot` line.
    Mathematica,
    /// A self-contained Rust module with `is_unsafe`.
    Rust,
    /// One SymPy expression.
    Sympy,
    /// The serde form, read back by every subcommand.
    Json,
    /// The parsed spec in normal form.
    Spec,
    /// The compiled, allocation-free program of `corners_detect::program` (JSON).
    Program,
}

impl Format {
    /// The name `--format` takes.
    pub fn name(self) -> &'static str {
        match self {
            Format::Text => "text",
            Format::Latex => "latex",
            Format::Mathematica => "mathematica",
            Format::Rust => "rust",
            Format::Sympy => "sympy",
            Format::Json => "json",
            Format::Spec => "spec",
            Format::Program => "program",
        }
    }
}

/// Whether `--standalone` goes with `format` (LaTeX only).
pub fn check_options(format: Format, standalone: bool) -> Result<(), String> {
    if standalone && format != Format::Latex {
        return Err(format!(
            "--standalone applies to --format latex only (not {})",
            format.name()
        ));
    }
    Ok(())
}

/// What `corners region PATH --format FORMAT [--standalone]` prints for `loaded` (the spec or
/// formula loaded from `path`, instantiated). `standalone` applies to LaTeX only (a complete
/// document titled with `path`); with any other format it is an error, as on the command line.
pub fn render(
    loaded: &Loaded,
    path: &Path,
    format: Format,
    standalone: bool,
) -> Result<String, String> {
    check_options(format, standalone)?;
    let formula = loaded.formula();
    let params = loaded.params();
    Ok(match format {
        Format::Text => format!("{formula}\n"),
        Format::Spec => match loaded {
            Loaded::Spec { spec, .. } => format!("{spec}"),
            Loaded::Formula(_) => {
                return Err(format!(
                    "{}: a formula without its spec has no spec form",
                    path.display()
                ))
            }
        },
        Format::Json => {
            let file = FormulaFile {
                params: params.to_vec(),
                formula: formula.clone(),
            };
            let spec = match loaded {
                Loaded::Spec { spec, .. } => Some(spec.as_ref()),
                Loaded::Formula(_) => None,
            };
            crate::load::to_json(&file, spec)? + "\n"
        }
        Format::Latex if standalone => {
            crate::expr::print::latex::standalone(formula, &path.display().to_string())
        }
        Format::Latex => crate::expr::print::latex::formula(formula) + "\n",
        Format::Mathematica => {
            crate::expr::print::mathematica::module(formula, params, crate::load::window(loaded))
        }
        Format::Sympy => crate::expr::print::sympy::formula(formula) + "\n",
        Format::Rust => crate::codegen::rust::module(formula, params, "is_unsafe"),
        Format::Program => {
            crate::compile::compile(formula, params)
                .map_err(|e| e.to_string())?
                .to_json()
                + "\n"
        }
    })
}
