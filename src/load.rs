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

/// Read and parse a spec, then instantiate it.
pub fn read_spec(path: &Path, sets: &[(String, Expr)]) -> Result<Spec, String> {
    let src = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let spec = crate::lang::parse(&src, &path.display().to_string()).map_err(|e| e.to_string())?;
    if sets.is_empty() {
        Ok(spec)
    } else {
        spec.instantiate(sets).map_err(|e| e.to_string())
    }
}

/// Load a SPEC argument: a `.json` formula or a `.corners` spec, instantiated with `sets`.
pub fn load(path: &Path, sets: &[(String, Expr)]) -> Result<Loaded, String> {
    if path.extension().is_some_and(|e| e == "json") {
        let text = std::fs::read_to_string(path)
            .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
        let mut file: FormulaFile = serde_json::from_str(&text)
            .map_err(|e| format!("{}: not a corners formula: {e}", path.display()))?;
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
    let spec = read_spec(path, sets)?;
    let region = crate::region::generate(&spec).map_err(|e| region_error(&spec, path, &e))?;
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

/// A generation error, located at the piece it is about (`file:line:col`, the line, a caret).
pub fn region_error(spec: &Spec, path: &Path, e: &crate::region::RegionError) -> String {
    let piece = match e {
        crate::region::RegionError::Undefined { piece, .. } => Some(*piece),
        _ => None,
    };
    let Some(span) = piece.and_then(|i| spec.pieces.get(i)).map(|p| p.span) else {
        return format!("error: {e}\n --> {}", path.display());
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
        "error: {e}\n{gutter}--> {}:{}:{}\n{gutter} |\n{} | {line}\n{gutter} | {pad}{}",
        path.display(),
        span.line,
        span.col,
        span.line,
        "^".repeat(width)
    )
}
