//! Snapshots of every example's generated formula (text) and statistics, with the invariants
//! checked first: the formula evaluates, and every notch point is unsafe. The examples are
//! globbed from `examples/`, so a new example cannot be forgotten, and the snapshot directory
//! must hold exactly one region snapshot per example.

use std::path::{Path, PathBuf};

/// The `.corners` files of `examples/`, sorted by name.
pub(crate) fn example_paths() -> Vec<PathBuf> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut paths: Vec<PathBuf> = std::fs::read_dir(&dir)
        .expect("examples/ exists")
        .map(|e| e.expect("a directory entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "corners"))
        .collect();
    paths.sort();
    paths
}

fn name_of(path: &Path) -> String {
    path.file_stem()
        .expect("a file name")
        .to_string_lossy()
        .into_owned()
}

/// The snapshot text of one example, after its invariants are checked.
fn render(path: &Path) -> String {
    let name = name_of(path);
    let src = std::fs::read_to_string(path).expect("example exists");
    let spec =
        corners::lang::parse(&src, &path.display().to_string()).unwrap_or_else(|e| panic!("{e}"));
    let region = corners::region::generate(&spec).unwrap_or_else(|e| panic!("{name}: {e}"));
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
    let paths = example_paths();
    assert!(paths.len() >= 16, "examples/ lost its specs");
    // Generate on two threads (the suite's machine has two cores), snapshot in order.
    let half = paths.len().div_ceil(2);
    let texts: Vec<String> = std::thread::scope(|s| {
        let parts: Vec<_> = paths
            .chunks(half)
            .map(|part| s.spawn(move || part.iter().map(|p| render(p)).collect::<Vec<_>>()))
            .collect();
        parts
            .into_iter()
            .flat_map(|h| h.join().expect("generation panicked"))
            .collect()
    });
    for (path, text) in paths.iter().zip(texts) {
        insta::assert_snapshot!(name_of(path), text);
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
    let names: Vec<String> = paths.iter().map(|p| name_of(p)).collect();
    assert_eq!(snaps, names, "one region snapshot per example");
}
