//! The `corners` binary: exit codes, located errors, and the JSON round trip (DESIGN.md, CLI).

use std::io::Write;
use std::process::{Command, Output, Stdio};

fn corners(args: &[&str], stdin: &str) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_corners"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("the binary runs");
    child
        .stdin
        .take()
        .expect("stdin")
        .write_all(stdin.as_bytes())
        .expect("write");
    child.wait_with_output().expect("it ends")
}

fn text(bytes: &[u8]) -> String {
    String::from_utf8_lossy(bytes).into_owned()
}

fn temp(name: &str, content: &str) -> String {
    let dir = std::env::temp_dir().join(format!("corners-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("temp dir");
    let path = dir.join(name);
    std::fs::write(&path, content).expect("write");
    path.display().to_string()
}

#[test]
fn region_prints_the_formula_and_stats() {
    let out = corners(&["region", "examples/figure1.corners", "--stats"], "");
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let formula = text(&out.stdout);
    assert!(
        formula.contains("xo <= 7") && formula.contains("yo >= -11"),
        "{formula}"
    );
    assert!(
        text(&out.stderr).contains("atoms: 13"),
        "{}",
        text(&out.stderr)
    );
}

#[test]
fn a_syntax_error_names_line_3_with_a_caret() {
    let bad = temp(
        "bad.corners",
        "vehicle rectangle(2, 1)\ntrajectory\n    y = * x for 0 <= x < 1\n",
    );
    let out = corners(&["region", &bad], "");
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(err.contains(":3:9"), "{err}");
    assert!(
        err.lines()
            .any(|l| l.trim_end().ends_with("|         ^ expected an expression")),
        "{err}"
    );
}

#[test]
fn an_undefined_piece_is_located() {
    let bad = temp(
        "undefined.corners",
        "vehicle rectangle(2, 1)\ntrajectory\n    y = sqrt(x) for -1 <= x <= 1\n",
    );
    let out = corners(&["region", &bad], "");
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(
        err.contains("undefined at -1") && err.contains(":3:5") && err.contains("^^^"),
        "{err}"
    );
}

#[test]
fn check_names_every_unset_parameter() {
    let out = corners(&["check", "examples/acasx_symbolic.corners"], "0 0\n");
    assert_eq!(out.status.code(), Some(1));
    let err = text(&out.stderr);
    assert!(err.contains("c, b, w, h"), "{err}");
}

#[test]
fn check_classifies_points_and_rejects_junk() {
    let out = corners(
        &["check", "examples/figure1.corners"],
        "0 0\n# comment\n\n100,100\n5 -10\n",
    );
    assert_eq!(text(&out.stdout), "unsafe\nsafe\nunsafe\n");
    let out = corners(&["check", "examples/figure1.corners"], "0 0\nnan 1\n");
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains(":2:"), "{}", text(&out.stderr));
}

#[test]
fn json_formulas_read_back_with_the_same_verdicts() {
    let out = corners(
        &[
            "region",
            "examples/acasx_symbolic.corners",
            "--format",
            "json",
        ],
        "",
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let json = temp("acasx.json", &text(&out.stdout));
    let points: String = (0..400)
        .map(|k| {
            format!(
                "{} {}\n",
                -4.0 + (k % 20) as f64 * 0.7,
                -3.0 + (k / 20) as f64 * 0.6
            )
        })
        .collect();
    let sets = [
        "--set", "c=1/4", "--set", "b=2", "--set", "w=2", "--set", "h=1",
    ];
    let mut from_json = vec!["check", json.as_str()];
    from_json.extend(sets);
    let mut from_spec = vec!["check", "examples/acasx_symbolic.corners"];
    from_spec.extend(sets);
    let a = corners(&from_json, &points);
    let b = corners(&from_spec, &points);
    let c = corners(&["check", "examples/acasx.corners"], &points);
    assert_eq!(a.status.code(), Some(0), "{}", text(&a.stderr));
    assert_eq!(text(&a.stdout), text(&b.stdout));
    assert_eq!(text(&a.stdout), text(&c.stdout));
    assert!(text(&a.stdout).contains("unsafe") && text(&a.stdout).contains("\nsafe"));
}

#[test]
fn call_answers_the_issue_example() {
    let out = corners(
        &["call"],
        "{\"fn\":\"definitely_outside\",\"poly\":[[0,0],[2,0],[2,2],[0,2]],\"s\":[1,1],\"buff\":0.001}\nnot json\n{\"fn\":\"definitely_outside\",\"poly\":[[0,0],[2,0],[2,2],[0,2]],\"s\":[5,5],\"buff\":0.001}\n",
    );
    let lines: Vec<String> = text(&out.stdout).lines().map(str::to_string).collect();
    assert_eq!(lines[0], "{\"result\":false}");
    assert!(lines[1].starts_with("{\"error\":"), "{}", lines[1]);
    assert_eq!(lines[2], "{\"result\":true}");
}

#[test]
fn bad_usage_exits_2() {
    assert_eq!(corners(&["region"], "").status.code(), Some(2));
    assert_eq!(corners(&["frobnicate"], "").status.code(), Some(2));
}
