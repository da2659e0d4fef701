//! Every export format of an example, rendered as `corners region --format F` renders it
//! (`src/main.rs`: the same library calls on the same loaded region), for the snapshots.

use super::examples::Example;
use corners::load::{FormulaFile, Loaded};

/// The formats of `corners region --format`, `latex` twice (body, and `--standalone`); `spec`
/// (the parsed spec in normal form) renders without generating, the rest from the region.
pub const FORMATS: [&str; 9] = [
    "spec",
    "text",
    "latex",
    "latex_standalone",
    "mathematica",
    "sympy",
    "rust",
    "json",
    "program",
];

/// The CLI arguments after `region SPEC` that select `format`.
pub fn cli_args(format: &str) -> Vec<&'static str> {
    match format {
        "latex_standalone" => vec!["--format", "latex", "--standalone"],
        "spec" => vec!["--format", "spec"],
        "text" => vec!["--format", "text"],
        "latex" => vec!["--format", "latex"],
        "mathematica" => vec!["--format", "mathematica"],
        "sympy" => vec!["--format", "sympy"],
        "rust" => vec!["--format", "rust"],
        "json" => vec!["--format", "json"],
        "program" => vec!["--format", "program"],
        f => panic!("no format {f}"),
    }
}

/// `corners region --format spec` of the example.
pub fn spec(ex: &Example) -> String {
    format!("{}", ex.spec)
}

/// What `corners region EXAMPLE --format FORMAT` prints for a generated example.
pub fn render(ex: &Example, loaded: &Loaded, format: &str) -> String {
    let formula = loaded.formula();
    let params = loaded.params();
    match format {
        "spec" => spec(ex),
        "text" => format!("{formula}\n"),
        "latex" => corners::expr::print::latex::formula(formula) + "\n",
        "latex_standalone" => {
            corners::expr::print::latex::standalone(formula, &ex.path.display().to_string())
        }
        "mathematica" => corners::expr::print::mathematica::module(
            formula,
            params,
            corners::load::window(loaded),
        ),
        "sympy" => corners::expr::print::sympy::formula(formula) + "\n",
        "rust" => corners::codegen::rust::module(formula, params, "is_unsafe"),
        "json" => {
            let file = FormulaFile {
                params: params.to_vec(),
                formula: formula.clone(),
            };
            serde_json::to_string_pretty(&file).expect("formulas serialise") + "\n"
        }
        "program" => {
            corners::compile::compile(formula, params)
                .unwrap_or_else(|e| panic!("{}: does not compile: {e}", ex.name))
                .to_json()
                + "\n"
        }
        f => panic!("no format {f}"),
    }
}
