//! File-driven tests (ruff style): every `tests/corpus/ok/*.corners` and `examples/*.corners`
//! parses, its normal form re-parses to the same spec, and a snapshot holds the parse tree and
//! the normal form; every `tests/corpus/err/*.corners` fails with an error whose location and
//! caret are checked before its rendered message is snapshotted.

use std::path::{Path, PathBuf};

/// The `.corners` files of `dir`, sorted.
fn corners_files(dir: &Path) -> Vec<PathBuf> {
    let mut out: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap_or_else(|e| panic!("cannot read {}: {e}", dir.display()))
        .map(|e| e.expect("directory entry").path())
        .filter(|p| p.extension().is_some_and(|x| x == "corners"))
        .collect();
    out.sort();
    out
}

/// The crate's directory.
fn here() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// The snapshot text of a spec that parsed: the parse tree (one JSON line per item) and the
/// normal form.
fn describe(spec: &corners_lang::Spec) -> String {
    let plain = spec.without_provenance();
    let mut out = String::from("--- parse tree\n");
    for p in &plain.params {
        out += &format!("param {}\n", serde_json::to_string(p).expect("json"));
    }
    out += &format!(
        "vehicle {}\n",
        serde_json::to_string(&plain.vehicle).expect("json")
    );
    out += &format!(
        "obstacle {}\n",
        serde_json::to_string(&plain.obstacle).expect("json")
    );
    for p in &plain.pieces {
        out += &format!("piece {}\n", serde_json::to_string(p).expect("json"));
    }
    out += "--- normal form\n";
    out += &spec.to_string();
    out
}

/// Parse `path`, check the round trip of its normal form, and snapshot it under `prefix`.
fn check_ok(path: &Path, prefix: &str) {
    let src = std::fs::read_to_string(path).expect("readable");
    let name = path
        .file_stem()
        .and_then(|s| s.to_str())
        .expect("file name");
    let spec = corners_lang::parse(&src, &path.display().to_string())
        .unwrap_or_else(|e| panic!("{}:\n{e}", path.display()));
    // Invariants before the snapshot: spans inside the file and on the piece's own text.
    for piece in &spec.pieces {
        assert!(
            piece.span.end <= src.len() && piece.span.start < piece.span.end,
            "{name}: piece span {:?}",
            piece.span
        );
        let text = &src[piece.span.start..piece.span.end];
        assert!(
            text.starts_with(piece.var.other().name()),
            "{name}: piece span covers {text:?}"
        );
        assert_eq!(
            src.lines()
                .nth(piece.span.line as usize - 1)
                .map(|l| l.contains(text)),
            Some(true)
        );
    }
    for p in &spec.params {
        assert_eq!(&src[p.span.start..p.span.end], p.name, "{name}: param span");
    }
    let printed = spec.to_string();
    let again = corners_lang::parse(&printed, "normal-form")
        .unwrap_or_else(|e| panic!("{name}: normal form does not parse:\n{printed}\n{e}"));
    assert_eq!(
        again.without_provenance(),
        spec.without_provenance(),
        "{name}: normal form changes the spec:\n{printed}"
    );
    assert_eq!(
        again.to_string(),
        printed,
        "{name}: the normal form is not a fixed point"
    );
    insta::assert_snapshot!(format!("{prefix}__{name}"), describe(&spec));
}

#[test]
fn ok_corpus() {
    let files = corners_files(&here().join("tests/corpus/ok"));
    assert!(files.len() >= 3);
    for f in files {
        check_ok(&f, "ok");
    }
}

#[test]
fn examples() {
    let files = corners_files(&here().join("../../examples"));
    assert!(files.len() >= 12, "examples/ has {} specs", files.len());
    for f in files {
        check_ok(&f, "example");
    }
}

#[test]
fn err_corpus() {
    let files = corners_files(&here().join("tests/corpus/err"));
    assert!(files.len() >= 15);
    let mut kinds = std::collections::HashSet::new();
    for path in files {
        let src = std::fs::read_to_string(&path).expect("readable");
        let name = path
            .file_stem()
            .and_then(|s| s.to_str())
            .expect("file name")
            .to_string();
        let file = format!("tests/corpus/err/{name}.corners");
        let err = match corners_lang::parse(&src, &file) {
            Ok(spec) => panic!("{name}: parsed, but should not:\n{spec}"),
            Err(e) => e,
        };
        kinds.insert(std::mem::discriminant(&err));
        let loc = err.loc().unwrap_or_else(|| panic!("{name}: no location"));
        let lines: Vec<&str> = src.split('\n').map(|l| l.trim_end_matches('\r')).collect();
        // Invariants before the snapshot: the location is inside the file, its line is the
        // file's line, and the caret stands under the column.
        assert!(
            loc.line >= 1 && (loc.line as usize) <= lines.len(),
            "{name}: line {}",
            loc.line
        );
        assert_eq!(
            loc.source_line,
            lines[loc.line as usize - 1],
            "{name}: source line"
        );
        assert!(
            loc.col as usize <= loc.source_line.chars().count() + 1,
            "{name}: column {}",
            loc.col
        );
        let rendered = err.to_string();
        assert!(rendered.starts_with("error: "), "{name}");
        assert!(
            rendered.contains(&format!("--> {file}:{}:{}", loc.line, loc.col)),
            "{name}: {rendered}"
        );
        if !loc.source_line.is_empty() {
            let caret_line = rendered.lines().last().expect("caret line");
            let gutter = format!("{} | ", " ".repeat(loc.line.to_string().len()));
            let after = caret_line
                .strip_prefix(&gutter)
                .unwrap_or_else(|| panic!("{name}: caret line {caret_line:?}"));
            let caret_col = after
                .chars()
                .take_while(|c| *c == ' ' || *c == '\t')
                .count()
                + 1;
            assert_eq!(caret_col, loc.col as usize, "{name}: caret column");
            assert!(
                after.trim_start().starts_with('^'),
                "{name}: {caret_line:?}"
            );
        }
        insta::assert_snapshot!(format!("err__{name}"), rendered);
    }
    assert!(kinds.len() >= 15, "only {} kinds of error", kinds.len());
}
