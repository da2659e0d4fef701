//! Every export format of an example, rendered by the CLI's own `corners::render`, for the
//! snapshots.

use super::examples::Example;
use clap::ValueEnum;
use corners::load::Loaded;
use corners::render::Format;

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
    let (f, standalone) = options(format);
    let mut args = vec!["--format", f.name()];
    if standalone {
        args.push("--standalone");
    }
    args
}

/// `corners region --format spec` of the example.
pub fn spec(ex: &Example) -> String {
    format!("{}", ex.spec)
}

/// The `corners region` options of a snapshot format name.
fn options(format: &str) -> (Format, bool) {
    match format {
        "latex_standalone" => (Format::Latex, true),
        f => (
            Format::from_str(f, false).unwrap_or_else(|e| panic!("no format {f}: {e}")),
            false,
        ),
    }
}

/// What `corners region EXAMPLE --format FORMAT` prints for a generated example: the CLI's own
/// [`corners::render::render`].
pub fn render(ex: &Example, loaded: &Loaded, format: &str) -> String {
    let (format, standalone) = options(format);
    corners::render::render(loaded, &ex.path, format, standalone)
        .unwrap_or_else(|e| panic!("{}: {e}", ex.name))
}
