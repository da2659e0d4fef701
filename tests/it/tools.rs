//! What a suite does when a real tool it drives (KaTeX, SymPy, Mathics3, rustc, z3) is not
//! installed: by default it skips LOUDLY (a line on the real standard error, which the test
//! harness does not capture, naming the tool and the script that installs it) so that
//! `cargo test --workspace` passes on a fresh machine; with `CORNERS_REQUIRE_CLIENTS=1` (set by
//! `.ci/run`) a missing tool fails the test instead. `CORNERS_SKIP_CLIENTS=1` skips the client
//! suites even where the tools are installed (the fast part of the suite alone).

use std::io::Write;

/// Whether a missing tool must fail its test (`CORNERS_REQUIRE_CLIENTS=1`, or the older
/// `CORNERS_REQUIRE_Z3=1` for z3).
fn required(tool: &str) -> bool {
    let set = |v: &str| std::env::var(v).is_ok_and(|v| v == "1");
    set("CORNERS_REQUIRE_CLIENTS")
        || (tool.starts_with("z3") && std::env::var("CORNERS_REQUIRE_Z3").is_ok())
}

/// Whether the client suites are skipped on request (`CORNERS_SKIP_CLIENTS=1`).
pub fn skip_requested() -> bool {
    std::env::var("CORNERS_SKIP_CLIENTS").is_ok_and(|v| v == "1")
}

/// A line on the process's real standard error (not the harness's captured one).
pub fn notice(line: &str) {
    let _ = writeln!(std::io::stderr().lock(), "{line}");
}

/// `true` when `tool` is usable. Otherwise a loud skip notice and `false`, or a failure when
/// missing tools are required. `install` names the script that installs it.
pub fn available(tool: &str, usable: bool, install: &str) -> bool {
    if usable {
        return true;
    }
    assert!(
        !required(tool),
        "{tool} is not installed and CORNERS_REQUIRE_CLIENTS=1: run `{install}`"
    );
    notice(&format!(
        "SKIPPED: {tool} is not installed, so its test did not run (run `{install}` to install it; \
         CORNERS_REQUIRE_CLIENTS=1 makes this a failure)"
    ));
    false
}
