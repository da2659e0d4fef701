//! Loading what the CLI works on: a `.corners` spec (instantiated with `--set`) or a JSON formula.

use crate::expr::{Expr, Formula};
use crate::lang::Spec;
use crate::region::Region;
use serde::{Deserialize, Serialize};
use std::path::Path;

/// The serde form of a generated formula: `corners region --format json` writes it and every
/// subcommand that takes a SPEC reads it back in place of a `.corners` file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FormulaFile {
    /// Free parameters of the formula, in declaration order.
    pub params: Vec<String>,
    /// `unsafe(xo, yo)`.
    pub formula: Formula,
}

/// What a SPEC argument holds once loaded.
#[derive(Clone, Debug)]
pub enum Loaded {
    /// A spec, instantiated, with its generated region.
    Spec {
        /// The instantiated spec.
        spec: Box<Spec>,
        /// Its unsafe region.
        region: Box<Region>,
    },
    /// A formula read back from JSON (instantiated).
    Formula(FormulaFile),
}

impl Loaded {
    /// The unsafe formula.
    pub fn formula(&self) -> &Formula {
        match self {
            Loaded::Spec { region, .. } => &region.formula,
            Loaded::Formula(f) => &f.formula,
        }
    }

    /// The parameters still free.
    pub fn params(&self) -> &[String] {
        match self {
            Loaded::Spec { region, .. } => &region.params,
            Loaded::Formula(f) => &f.params,
        }
    }
}

/// Parse `NAME=VALUE` pairs of `--set` (VALUE is an expression such as `pi/3`).
pub fn parse_sets(sets: &[String]) -> Result<Vec<(String, Expr)>, String> {
    sets.iter()
        .map(|s| {
            let (name, value) = s
                .split_once('=')
                .ok_or_else(|| format!("--set {s:?}: expected NAME=VALUE"))?;
            let value = crate::lang::parse_expr(value.trim())
                .map_err(|e| format!("--set {}: {e}", name.trim()))?;
            Ok((name.trim().to_string(), value))
        })
        .collect()
}

/// The key of `region --format json` output that carries the spec the formula was generated
/// from (its normal form), so that `plot`, `verify` and `--format spec` can read it back.
pub const SPEC_KEY: &str = "spec";

/// The JSON form of a generated region: the [`FormulaFile`] fields and, under [`SPEC_KEY`],
/// the spec in normal form.
pub fn to_json(file: &FormulaFile, spec: Option<&Spec>) -> Result<String, String> {
    /// The fields in the order of [`FormulaFile`], then the spec.
    #[derive(Serialize)]
    struct Written<'a> {
        params: &'a [String],
        formula: &'a Formula,
        #[serde(skip_serializing_if = "Option::is_none")]
        spec: Option<String>,
    }
    let written = Written {
        params: &file.params,
        formula: &file.formula,
        spec: spec.map(Spec::to_string),
    };
    serde_json::to_string_pretty(&written).map_err(|e| e.to_string())
}

/// The text of a SPEC argument: the file, or standard input for `-`.
fn read_text(path: &Path) -> Result<String, String> {
    let bytes = if path == Path::new("-") {
        let mut buf = Vec::new();
        std::io::Read::read_to_end(&mut std::io::stdin(), &mut buf)
            .map_err(|e| format!("cannot read standard input: {e}"))?;
        buf
    } else {
        std::fs::read(path).map_err(|e| format!("cannot read {}: {e}", path.display()))?
    };
    String::from_utf8(bytes).map_err(|e| {
        format!(
            "{} is not UTF-8 text (invalid byte at offset {})",
            shown(path),
            e.utf8_error().valid_up_to()
        )
    })
}

/// How a SPEC argument is named in messages.
fn shown(path: &Path) -> String {
    if path == Path::new("-") {
        "<stdin>".into()
    } else {
        path.display().to_string()
    }
}

/// Whether a SPEC argument holds a JSON formula: a `.json` file, or text that starts with `{`.
fn is_json(path: &Path, text: &str) -> bool {
    path.extension().is_some_and(|e| e == "json")
        || text
            .trim_start_matches('\u{feff}')
            .trim_start()
            .starts_with('{')
}

/// Parse a `.corners` text, or the spec embedded in a JSON formula, then instantiate it.
fn spec_of(path: &Path, text: &str, sets: &[(String, Expr)]) -> Result<Spec, String> {
    let spec = if is_json(path, text) {
        let value: serde_json::Value = serde_json::from_str(text)
            .map_err(|e| format!("{}: not a corners formula: {e}", shown(path)))?;
        let Some(src) = value.get(SPEC_KEY).and_then(|v| v.as_str()) else {
            return Err(format!(
                "error: {} holds a formula without the spec it came from (written by an older \
                 `corners`, or by hand), and this needs the trajectory; write it again with \
                 `corners region SPEC --format json`",
                shown(path)
            ));
        };
        let file = format!("{} (its spec)", shown(path));
        crate::lang::parse(src, &file).map_err(|e| e.to_string())?
    } else {
        crate::lang::parse(text, &shown(path)).map_err(|e| e.to_string())?
    };
    if sets.is_empty() {
        Ok(spec)
    } else {
        spec.instantiate(sets).map_err(|e| e.to_string())
    }
}

/// Read and parse a spec (a `.corners` file, standard input for `-`, or the spec embedded in
/// a JSON formula), then instantiate it.
pub fn read_spec(path: &Path, sets: &[(String, Expr)]) -> Result<Spec, String> {
    spec_of(path, &read_text(path)?, sets)
}

/// A spec with its generated region, from any SPEC argument (a JSON formula through the spec
/// it embeds): what `plot` and `verify` need.
pub fn load_spec(path: &Path, sets: &[(String, Expr)]) -> Result<(Spec, Region), String> {
    let spec = read_spec(path, sets)?;
    let region = crate::region::generate(&spec).map_err(|e| region_error(&spec, path, &e, sets))?;
    Ok((spec, region))
}

/// Load a SPEC argument: a JSON formula or a `.corners` spec (standard input for `-`),
/// instantiated with `sets`.
pub fn load(path: &Path, sets: &[(String, Expr)]) -> Result<Loaded, String> {
    let text = read_text(path)?;
    if is_json(path, &text) {
        let mut file: FormulaFile = serde_json::from_str(&text)
            .map_err(|e| format!("{}: not a corners formula: {e}", shown(path)))?;
        for (name, value) in sets {
            if !file.params.contains(name) {
                return Err(format!(
                    "--set {name}: the formula has no parameter `{name}` (it has: {})",
                    file.params.join(", ")
                ));
            }
            file.formula = file.formula.subs(name, value).simplify();
        }
        file.params.retain(|p| !sets.iter().any(|(n, _)| n == p));
        return Ok(Loaded::Formula(file));
    }
    let spec = spec_of(path, &text, sets)?;
    let region = crate::region::generate(&spec).map_err(|e| region_error(&spec, path, &e, sets))?;
    Ok(Loaded::Spec {
        spec: Box::new(spec),
        region: Box::new(region),
    })
}

/// A plotting window `[xmin, xmax, ymin, ymax]` around the region: the notch points and
/// transition points, widened by the polygon's extent (a formula read from JSON: `[-10, 10]^2`).
pub fn window(loaded: &Loaded) -> [f64; 4] {
    let Loaded::Spec { region, .. } = loaded else {
        return [-10.0, 10.0, -10.0, 10.0];
    };
    let none: [(&str, f64); 0] = [];
    let value = |e: &Expr| e.eval(&none).ok().filter(|v| v.is_finite());
    let reach = region
        .polygon
        .iter()
        .filter_map(|(x, y)| Some(value(x)?.abs().max(value(y)?.abs())))
        .fold(1.0_f64, f64::max);
    let points: Vec<(f64, f64)> = region
        .notches
        .iter()
        .map(|n| &n.at)
        .chain(region.transition_points.iter().map(|t| &t.point))
        .filter_map(|(x, y)| Some((value(x)?, value(y)?)))
        .collect();
    if points.is_empty() {
        return [-10.0 * reach, 10.0 * reach, -10.0 * reach, 10.0 * reach];
    }
    let (mut w, margin) = (
        [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ],
        2.0 * reach,
    );
    for (x, y) in points {
        w = [w[0].min(x), w[1].max(x), w[2].min(y), w[3].max(y)];
    }
    [w[0] - margin, w[1] + margin, w[2] - margin, w[3] + margin]
}

/// A generation error (also the Python package's message), located at what it is about (`file:line:col`, the line, a caret): the
/// piece, or the `vehicle` statement for a degenerate polygon (with the `--set` values used).
pub fn region_error(
    spec: &Spec,
    path: &Path,
    e: &crate::region::RegionError,
    sets: &[(String, Expr)],
) -> String {
    use crate::region::RegionError;
    let span = match e {
        RegionError::Undefined { piece, .. }
        | RegionError::OpenEnd { piece, .. }
        | RegionError::OutOfRange { piece, .. } => spec.pieces.get(*piece).map(|p| p.span),
        RegionError::Polygon(_) => Some(spec.origin.vehicle),
        _ => None,
    };
    let note = match e {
        RegionError::Polygon(_) if !sets.is_empty() => {
            let values: Vec<String> = sets.iter().map(|(n, v)| format!("{n}={v}")).collect();
            format!("\n  = note: with --set {}", values.join(" --set "))
        }
        _ => String::new(),
    };
    let Some(span) = span else {
        return format!("error: {e}\n --> {}{note}", shown(path));
    };
    let line = spec
        .origin
        .source
        .lines()
        .nth(span.line.saturating_sub(1) as usize)
        .unwrap_or("");
    let width = line
        .get(span.col.saturating_sub(1) as usize..)
        .map_or(1, |rest| rest.trim_end().chars().count().max(1));
    let pad = " ".repeat(span.col.saturating_sub(1) as usize);
    let gutter = " ".repeat(span.line.to_string().len());
    format!(
        "error: {e}\n{gutter}--> {}:{}:{}\n{gutter} |\n{} | {line}\n{gutter} | {pad}{}{note}",
        shown(path),
        span.line,
        span.col,
        span.line,
        "^".repeat(width)
    )
}
