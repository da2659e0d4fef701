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

/// The error `corners region` prints (exit code 1) for a rectangle on the one trajectory
/// piece `piece`, written to the file `name`.
fn piece_error(name: &str, piece: &str) -> String {
    let spec = format!("vehicle rectangle(2, 1)\ntrajectory\n    {piece}\n");
    let out = corners(&["region", &temp(name, &spec)], "");
    assert_eq!(out.status.code(), Some(1));
    text(&out.stderr)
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
    let err = piece_error("bad.corners", "y = * x for 0 <= x < 1");
    assert!(err.contains(":3:9"), "{err}");
    assert!(
        err.lines()
            .any(|l| l.trim_end().ends_with("|         ^ expected an expression")),
        "{err}"
    );
}

#[test]
fn an_undefined_piece_is_located() {
    let err = piece_error("undefined.corners", "y = sqrt(x) for -1 <= x <= 1");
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

#[test]
fn json_formulas_are_read_back_by_plot_verify_and_format_spec() {
    // Issue 15, item 5: `--format json` embeds the spec, which every subcommand reads back.
    let json = temp("figure1.json", "");
    let out = corners(
        &[
            "region",
            "examples/figure1.corners",
            "--format",
            "json",
            "-o",
            &json,
        ],
        "",
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    let spec = corners(&["region", &json, "--format", "spec"], "");
    assert_eq!(spec.status.code(), Some(0), "{}", text(&spec.stderr));
    assert!(
        text(&spec.stdout).contains("y = -2*x for 0 <= x <= 5"),
        "{}",
        text(&spec.stdout)
    );
    let svg = temp("figure1.svg", "");
    let plot = corners(&["plot", &json, "-o", &svg], "");
    assert_eq!(plot.status.code(), Some(0), "{}", text(&plot.stderr));
    assert!(std::fs::read_to_string(&svg).unwrap().contains("<svg"));
    let dir = temp("figure1-smt", "");
    std::fs::remove_file(&dir).ok();
    let verify = corners(&["verify", &json, "--emit", &dir], "");
    assert_eq!(verify.status.code(), Some(0), "{}", text(&verify.stderr));
    assert!(text(&verify.stdout).contains(".smt2"));
    // A formula without its spec: a clear error, not "needs a .corners spec" or a parse of `{`.
    let bare = temp("bare.json", r#"{"params": [], "formula": "true"}"#);
    for args in [
        vec!["plot", &bare, "-o", &svg],
        vec!["region", &bare, "--format", "spec"],
    ] {
        let out = corners(&args, "");
        assert_eq!(out.status.code(), Some(1));
        let err = text(&out.stderr);
        assert!(
            err.starts_with("error: ") && err.contains("without the spec"),
            "{err}"
        );
    }
}

#[test]
fn tiny_and_huge_vehicles_generate() {
    // Issue 15, item 3: exact geometry does not depend on scale.
    for (v, hi) in [
        ("rectangle(1e-6, 1e-6)", "1"),
        ("rectangle(1e-12, 1e-12)", "1"),
        ("rectangle(1e155, 1e155)", "1"),
        ("regular(6, 1e300)", "1"),
    ] {
        let spec = temp(
            "scale.corners",
            &format!("vehicle {v}\ntrajectory\n    y = x for 0 <= x <= {hi}\n"),
        );
        let out = corners(&["region", &spec], "");
        assert_eq!(out.status.code(), Some(0), "{v}: {}", text(&out.stderr));
    }
    let out = corners(
        &[
            "region",
            "examples/acasx_symbolic.corners",
            "--set",
            "w=1e-7",
            "--set",
            "h=1e-7",
        ],
        "",
    );
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
}

#[test]
fn figure1_with_closed_intervals_generates() {
    // Issue 15, item 2: pieces sharing the endpoint x = 5 (Eq. 2 as the paper writes it).
    let spec = temp(
        "closed.corners",
        "vehicle rectangle(4, 2)\ntrajectory\n    y = -2*x for 0 <= x <= 5\n    y = x - 15 for 5 <= x\n",
    );
    let closed = corners(&["region", &spec], "");
    assert_eq!(closed.status.code(), Some(0), "{}", text(&closed.stderr));
    // The rectangle's half-height is 1: at x = 5 it covers y in [-11, -9] (and more beside).
    let check = corners(&["check", &spec], "5 -10\n5 -10.9\n5 -12\n20 5\n20 9\n");
    assert_eq!(
        text(&check.stdout),
        "unsafe\nunsafe\nsafe\nunsafe\nsafe\n",
        "{}",
        text(&check.stderr)
    );
}

#[test]
fn small_rough_edges_of_the_cli() {
    // Issue 15, item 8. Standard input as `-`.
    let spec = std::fs::read_to_string("examples/figure1.corners").unwrap();
    let out = corners(&["region", "-"], &spec);
    assert_eq!(out.status.code(), Some(0), "{}", text(&out.stderr));
    assert!(text(&out.stdout).contains("xo <= 7"));
    // Invalid UTF-8: an `error:` line.
    let dir = std::env::temp_dir().join(format!("corners-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let bad = dir.join("latin1.corners");
    std::fs::write(&bad, b"vehicle rectangle(2, 1) # caf\xe9\n").unwrap();
    let out = corners(&["region", &bad.display().to_string()], "");
    let err = text(&out.stderr);
    assert!(
        err.starts_with("error: ") && err.contains("not UTF-8"),
        "{err}"
    );
    // `--standalone` outside LaTeX is refused, not ignored.
    let out = corners(&["region", "examples/figure1.corners", "--standalone"], "");
    assert_eq!(out.status.code(), Some(1));
    assert!(text(&out.stderr).contains("--standalone applies to --format latex only"));
    // A pole at an excluded end is explained, not "undefined at 0" without a word.
    let err = piece_error("pole.corners", "y = 1/x for 0 < x <= 1");
    assert!(
        err.contains("the open end of its domain") && err.contains(":3:5"),
        "{err}"
    );
    // Overflow is blamed on f64's range, not called "undefined".
    let err = piece_error("cube.corners", "y = x^3 for -1e300 <= x <= 1e300");
    assert!(
        err.contains("beyond the range of f64") && err.contains("x = -1e300"),
        "{err}"
    );
}

/// `check --conservative` answers `unsafe` where rounding decides plain evaluation's `safe`,
/// and agrees with `check` elsewhere. The formula `xo + yo < 1` at `(0.1, 0.9)`: the doubles sum
/// to `1 + 2.8e-17` exactly (safe), `fl(0.1 + 0.9) = 1` (plain: safe, by luck of rounding); the
/// conservative mode cannot tell the sum from 1 within its bound and says unsafe.
#[test]
fn check_conservative_resolves_rounding_towards_unsafe() {
    let json = temp(
        "sum.json",
        r#"{"params": [], "formula": {"rel": [{"add": [{"sym": "xo"}, {"sym": "yo"}]}, "lt", {"num": "1"}]}}"#,
    );
    let points = "0.1 0.9\n0 0\n5 5\n0.25 0.5\n0.5 0.75\n";
    let plain = corners(&["check", &json], points);
    assert_eq!(plain.status.code(), Some(0), "{}", text(&plain.stderr));
    assert_eq!(text(&plain.stdout), "safe\nunsafe\nsafe\nunsafe\nsafe\n");
    let cons = corners(&["check", &json, "--conservative"], points);
    assert_eq!(cons.status.code(), Some(0), "{}", text(&cons.stderr));
    assert_eq!(text(&cons.stdout), "unsafe\nunsafe\nsafe\nunsafe\nsafe\n");
}
