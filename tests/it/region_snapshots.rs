//! Snapshots of every example's generated formula (text) and statistics, with the invariants
//! checked first: the formula evaluates, and every notch point is unsafe. The examples are
//! globbed from `examples/` (and generated once per test binary, shared with the client
//! suites), so a new example cannot be forgotten, and the snapshot directory must hold exactly
//! one region snapshot per example.

use crate::clients::examples::{self, Example};
use corners::load::Loaded;
use std::path::Path;

/// The snapshot text of one example, after its invariants are checked.
fn render(ex: &Example) -> String {
    let name = &ex.name;
    let region = match &ex.loaded {
        Ok(Loaded::Spec { region, .. }) => region,
        Ok(Loaded::Formula(_)) => panic!("{name}: a spec, not a formula"),
        Err(e) => panic!("{name}: {e}"),
    };
    let no_params: [(&str, f64); 0] = [];
    assert!(region.stats.atoms > 0, "{name}: an empty formula");
    if region.params.is_empty() {
        for notch in &region.notches {
            let (x, y) = (
                notch.at.0.eval(&no_params).expect("numeric"),
                notch.at.1.eval(&no_params).expect("numeric"),
            );
            assert!(
                region
                    .formula
                    .eval(&[("xo", x), ("yo", y)])
                    .expect("evaluates"),
                "{name}: the notch point ({x}, {y}) is on the trajectory, so unsafe"
            );
        }
    }
    let s = region.stats;
    format!(
        "pieces: {}\ntransition points: {}\nclauses: {}\natoms: {}\ncases: {}\n\
         transition points at: {}\n\n{}\n",
        s.pieces,
        s.transition_points,
        s.clauses,
        s.atoms,
        s.cases,
        region
            .transition_points
            .iter()
            .map(|t| format!("({}, {})", t.point.0, t.point.1))
            .collect::<Vec<_>>()
            .join(", "),
        region.formula
    )
}

#[test]
fn every_example() {
    let all = examples::all();
    assert!(all.len() >= 16, "examples/ lost its specs");
    for ex in all {
        insta::assert_snapshot!(ex.name.clone(), render(ex));
    }
    // No stale snapshot of a removed example.
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/it/snapshots");
    let mut snaps: Vec<String> = std::fs::read_dir(dir)
        .expect("the snapshot directory")
        .filter_map(|e| {
            let name = e.ok()?.file_name().to_string_lossy().into_owned();
            let stem = name.strip_prefix("it__region_snapshots__")?;
            Some(stem.strip_suffix(".snap")?.to_string())
        })
        .collect();
    snaps.sort();
    let names: Vec<&str> = all.iter().map(|e| e.name.as_str()).collect();
    assert_eq!(snaps, names, "one region snapshot per example");
}
