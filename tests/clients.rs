//! Real clients read our exports and must agree with `Formula::eval` (DESIGN.md, Testing):
//! KaTeX renders the LaTeX, Mathics3 evaluates the Mathematica module, SymPy parses and
//! lambdifies the SymPy form, rustc compiles the Rust module, and serde_json round-trips.
//!
//! The clients are installed by `.ci/clients.sh`. A missing client fails its test with a
//! message saying so, unless `CORNERS_SKIP_CLIENTS=1`, which skips it with a printed notice.
//!
//! Agreement is checked where `eval`'s computation is real-valued (every intermediate value
//! finite): there NaN, `Indeterminate`, complex results and `zoo` of the different tools do not
//! enter. The Rust export must agree bit for bit everywhere `eval` succeeds, boundary points
//! included. The other clients get points near the boundary (relative 1e-9 and 1e-7 along a
//! bisected segment); a disagreement is tolerated only where `eval`'s verdict changes within
//! 1e-12 (rounding differs between tools there), and such points are printed and counted, and
//! must stay under 0.1%.

#[path = "clients/corpus.rs"]
mod corpus;
#[path = "clients/points.rs"]
mod points;

use corners::expr::{print, Formula};
use corpus::Case;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::sync::OnceLock;
use std::time::Instant;

/// Every case, built once per test binary.
fn cases() -> &'static [Case] {
    static CASES: OnceLock<Vec<Case>> = OnceLock::new();
    CASES.get_or_init(corpus::all)
}

// ---- clients ------------------------------------------------------------------------------

fn root() -> &'static Path {
    Path::new(env!("CARGO_MANIFEST_DIR"))
}

fn python() -> String {
    std::env::var("PYTHON").unwrap_or_else(|_| "python3".to_string())
}

/// Whether `cmd args` runs and exits 0.
fn runs(cmd: &str, args: &[&str]) -> bool {
    Command::new(cmd)
        .args(args)
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success())
}

/// `Some(())` when the client is usable; else a skip notice (with `CORNERS_SKIP_CLIENTS=1`) or
/// a failure saying how to install it.
fn require(client: &str, available: bool) -> Option<()> {
    if available {
        return Some(());
    }
    if std::env::var("CORNERS_SKIP_CLIENTS").is_ok_and(|v| v == "1") {
        eprintln!("clients: SKIPPED the {client} test: {client} is not installed (CORNERS_SKIP_CLIENTS=1)");
        return None;
    }
    panic!(
        "{client} is not installed: run `.ci/clients.sh` (or set CORNERS_SKIP_CLIENTS=1 to skip)"
    );
}

fn katex_dir() -> PathBuf {
    root().join(".ci/node/node_modules/katex")
}

/// Run `cmd args` with `input` on standard input; its standard output, or a panic with stderr.
fn pipe(cmd: &str, args: &[&str], input: &str) -> String {
    let mut child = Command::new(cmd)
        .args(args)
        .stdin(Stdio::piped())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot run {cmd}: {e}"));
    let mut stdin = child.stdin.take().expect("piped stdin");
    let input = input.to_string();
    let writer = std::thread::spawn(move || stdin.write_all(input.as_bytes()));
    let out = child
        .wait_with_output()
        .unwrap_or_else(|e| panic!("{cmd} failed: {e}"));
    let _ = writer.join();
    assert!(
        out.status.success(),
        "{cmd} {args:?} failed:\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    String::from_utf8_lossy(&out.stdout).into_owned()
}

fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

// ---- comparison ---------------------------------------------------------------------------

/// Points for a client: grid, random and near-boundary points where the evaluation is
/// real-valued, with their verdicts (at least `min` of them, else the case is too undefined).
fn defined_points(case: &Case, random: usize, near: usize, seed: u64) -> Vec<((f64, f64), bool)> {
    let mut pts = points::grid(case, 9);
    pts.extend(points::uniform(case, random, seed));
    let classify = |x: f64, y: f64| points::defined(case, x, y);
    let (_, near_pts) = points::boundary(case, near / 4, seed + 1, &classify);
    pts.extend(near_pts);
    pts.into_iter()
        .filter_map(|(x, y)| points::defined(case, x, y).map(|v| ((x, y), v)))
        .collect()
}

/// Counts of one client's comparison over all cases.
#[derive(Default)]
struct Tally {
    compared: usize,
    tolerated: usize,
}

impl Tally {
    /// Compare `got` with `want` for `case`; panic on a disagreement away from the boundary.
    fn check(&mut self, client: &str, case: &Case, pts: &[((f64, f64), bool)], got: &[i64]) {
        assert_eq!(
            got.len(),
            pts.len(),
            "{client}: {} verdicts for {} points in {}",
            got.len(),
            pts.len(),
            case.name
        );
        let mut bad = Vec::new();
        for (&((x, y), want), &g) in pts.iter().zip(got) {
            self.compared += 1;
            if g == i64::from(want) {
                continue;
            }
            if g >= 0 && points::at_boundary(case, x, y) {
                eprintln!("{client}: tolerated boundary disagreement in {} at ({x:e}, {y:e}): eval {want}, {client} {g}", case.name);
                self.tolerated += 1;
            } else {
                bad.push(format!(
                    "({x:e}, {y:e}): eval says {want}, {client} says {g}"
                ));
            }
        }
        assert!(
            bad.is_empty(),
            "{client} disagrees with Formula::eval on {} of {} points of {}:\n  {}\nformula: {}",
            bad.len(),
            pts.len(),
            case.name,
            bad.iter()
                .take(10)
                .cloned()
                .collect::<Vec<_>>()
                .join("\n  "),
            case.formula
        );
    }

    fn finish(&self, client: &str, started: Instant) {
        eprintln!(
            "clients: {client}: {} points compared, {} tolerated boundary disagreements, {:.1}s",
            self.compared,
            self.tolerated,
            started.elapsed().as_secs_f64()
        );
        assert!(
            self.tolerated * 1000 < self.compared.max(1),
            "{client}: {} boundary disagreements in {} points is not under 0.1%",
            self.tolerated,
            self.compared
        );
    }
}

// ---- the tests ----------------------------------------------------------------------------

#[test]
fn corpus_is_rich_enough() {
    let cases = cases();
    assert!(cases.len() >= 14, "only {} cases", cases.len());
    assert!(
        cases
            .iter()
            .filter(|c| c.name.starts_with("random_"))
            .count()
            >= 8
    );
    eprintln!(
        "clients: {} cases: {}",
        cases.len(),
        cases
            .iter()
            .map(|c| c.name.as_str())
            .collect::<Vec<_>>()
            .join(" ")
    );
}

#[test]
fn json_round_trip_is_the_identity() {
    for case in cases() {
        let text = serde_json::to_string(&case.formula).expect("formulas serialise");
        let back: Formula = serde_json::from_str(&text).expect("and deserialise");
        assert_eq!(back, case.formula, "{}", case.name);
    }
}

#[test]
fn katex_renders_every_latex_export() {
    let node_ok = runs("node", &["--version"]) && katex_dir().join("package.json").is_file();
    let Some(()) = require("KaTeX (node + .ci/node/node_modules/katex)", node_ok) else {
        return;
    };
    let started = Instant::now();
    let mut bodies = Vec::new();
    for case in cases() {
        bodies.push((case.name.clone(), print::latex::formula(&case.formula)));
        let doc = print::latex::standalone(&case.formula, &case.name);
        let (Some(a), Some(b)) = (doc.find("\\begin{align*}"), doc.find("\\end{align*}")) else {
            panic!(
                "{}: the standalone document has no align*:\n{doc}",
                case.name
            )
        };
        bodies.push((
            format!("{} (standalone)", case.name),
            doc[a..b + "\\end{align*}".len()].to_string(),
        ));
    }
    let input =
        serde_json::to_string(&bodies.iter().map(|(_, b)| b).collect::<Vec<_>>()).expect("json");
    let script = root().join("tests/clients/katex_check.js");
    let out = pipe(
        "node",
        &[&script.to_string_lossy(), &katex_dir().to_string_lossy()],
        &input,
    );
    let results: Vec<Option<String>> =
        serde_json::from_str(&out).expect("the KaTeX script prints JSON");
    assert_eq!(results.len(), bodies.len());
    let failures: Vec<String> = bodies
        .iter()
        .zip(&results)
        .filter_map(|((name, body), r)| r.as_ref().map(|e| format!("{name}: {e}\n    {body}")))
        .collect();
    assert!(
        failures.is_empty(),
        "KaTeX rejects:\n{}",
        failures.join("\n")
    );
    eprintln!(
        "clients: KaTeX rendered {} LaTeX bodies in {:.1}s",
        bodies.len(),
        started.elapsed().as_secs_f64()
    );
}

#[test]
fn sympy_agrees_with_eval() {
    let ok = runs(&python(), &["-c", "import sympy, numpy"]);
    let Some(()) = require("SymPy + NumPy (python)", ok) else {
        return;
    };
    let started = Instant::now();
    let mut jobs = Vec::new();
    let mut all_pts = Vec::new();
    for (k, case) in cases().iter().enumerate() {
        let pts = defined_points(case, 1100, 400, 100 + k as u64);
        assert!(
            pts.len() >= 1000,
            "{}: only {} defined points for SymPy",
            case.name,
            pts.len()
        );
        let mut names = case.names();
        names.extend(["xo".to_string(), "yo".to_string()]);
        jobs.push(serde_json::json!({
            "expr": print::sympy::formula(&case.formula),
            "helper": print::sympy::ROOT_HELPER,
            "names": names,
            "values": case.params.iter().map(|(_, v)| *v).collect::<Vec<_>>(),
            "points": pts.iter().map(|((x, y), _)| [*x, *y]).collect::<Vec<_>>(),
        }));
        all_pts.push(pts);
    }
    let script = root().join("tests/clients/sympy_check.py");
    let out = pipe(
        &python(),
        &[&script.to_string_lossy()],
        &serde_json::to_string(&jobs).expect("json"),
    );
    let results: Vec<serde_json::Value> =
        serde_json::from_str(&out).expect("the SymPy script prints JSON");
    let mut tally = Tally::default();
    for ((case, pts), r) in cases().iter().zip(&all_pts).zip(&results) {
        if let Some(e) = r.get("error") {
            panic!(
                "SymPy cannot read the export of {}: {e}\n{}",
                case.name,
                print::sympy::formula(&case.formula)
            );
        }
        let got: Vec<i64> = r["verdicts"]
            .as_array()
            .expect("verdicts")
            .iter()
            .filter_map(|v| v.as_i64())
            .collect();
        tally.check("SymPy", case, pts, &got);
    }
    tally.finish("SymPy", started);
}

/// A Wolfram machine real: shortest round-trip digits, `` ` `` for machine precision.
fn wolfram_real(v: f64) -> String {
    let t = format!("{v:e}");
    let (m, e) = t.split_once('e').unwrap_or((&t, "0"));
    format!("{m}`*^{e}")
}

#[test]
fn mathics_agrees_with_eval() {
    let ok = runs(&python(), &["-c", "import mathics.session"]);
    let Some(()) = require("Mathics3 (python)", ok) else {
        return;
    };
    let started = Instant::now();
    // Mathics3 evaluates some 20 to 50 points a second: every hand-built and example case, and
    // the first few random ones, 200 points each, split over two Mathics processes.
    let chosen: Vec<&Case> = cases()
        .iter()
        .filter(|c| !c.name.starts_with("random_") || c.name.as_str() < "random_3")
        .collect();
    let mut jobs = Vec::new();
    let mut all_pts = Vec::new();
    for (k, case) in chosen.iter().enumerate() {
        let mut pts = defined_points(case, 200, 80, 200 + k as u64);
        // Keep the near-boundary points (at the end) and enough of the others.
        let excess = pts.len().saturating_sub(200);
        pts.drain(..excess);
        assert!(
            pts.len() >= 200,
            "{}: only {} defined points for Mathics",
            case.name,
            pts.len()
        );
        let module = print::mathematica::module(&case.formula, &case.names(), case.window);
        let args: Vec<Vec<String>> = pts
            .iter()
            .map(|((x, y), _)| {
                let mut a: Vec<String> =
                    case.params.iter().map(|(_, v)| wolfram_real(*v)).collect();
                a.push(wolfram_real(*x));
                a.push(wolfram_real(*y));
                a
            })
            .collect();
        jobs.push(serde_json::json!({ "module": module, "points": args }));
        all_pts.push(pts);
    }
    let script = root()
        .join("tests/clients/mathics_check.py")
        .to_string_lossy()
        .into_owned();
    let halves: Vec<Vec<serde_json::Value>> = (0..2)
        .map(|h| jobs.iter().skip(h).step_by(2).cloned().collect())
        .collect();
    let workers: Vec<_> = halves
        .into_iter()
        .map(|half| {
            let script = script.clone();
            std::thread::spawn(move || {
                pipe(
                    &python(),
                    &[&script],
                    &serde_json::to_string(&half).expect("json"),
                )
            })
        })
        .collect();
    let outs: Vec<Vec<serde_json::Value>> = workers
        .into_iter()
        .map(|w| {
            serde_json::from_str(&w.join().expect("a Mathics worker"))
                .expect("the Mathics script prints JSON")
        })
        .collect();
    let results: Vec<&serde_json::Value> = (0..jobs.len()).map(|k| &outs[k % 2][k / 2]).collect();
    let mut tally = Tally::default();
    for ((case, pts), r) in chosen.iter().zip(&all_pts).zip(results) {
        if let Some(e) = r.get("error") {
            panic!(
                "Mathics3 cannot use the export of {}: {e}\n{}",
                case.name,
                print::mathematica::module(&case.formula, &case.names(), case.window)
            );
        }
        let got: Vec<i64> = r["verdicts"]
            .as_array()
            .expect("verdicts")
            .iter()
            .filter_map(|v| v.as_i64())
            .collect();
        eprintln!(
            "clients: Mathics3: {} in {:.1}s",
            case.name,
            r["seconds"].as_f64().unwrap_or(0.0)
        );
        tally.check("Mathics3", case, pts, &got);
    }
    tally.finish("Mathics3", started);
}

#[test]
fn rustc_compiled_export_agrees_with_eval_bit_for_bit() {
    let Some(()) = require("rustc", runs("rustc", &["--version"])) else {
        return;
    };
    let started = Instant::now();
    let dir = scratch("clients_rustc");
    let cases = cases();
    // Each module compiles alone as a library with warnings denied ...
    let mut libs = Vec::new();
    let mut main = String::from("use std::io::{BufRead, Write};\n");
    for (k, case) in cases.iter().enumerate() {
        let module = print::rust::module(&case.formula, &case.names(), "is_unsafe");
        let file = dir.join(format!("f{k}.rs"));
        std::fs::write(&file, &module).expect("write the module");
        libs.push(
            Command::new("rustc")
                .args([
                    "--edition",
                    "2021",
                    "--crate-type",
                    "rlib",
                    "-D",
                    "warnings",
                    "--crate-name",
                ])
                .arg(format!("f{k}"))
                .arg("--out-dir")
                .arg(&dir)
                .arg(&file)
                .stderr(Stdio::piped())
                .spawn()
                .expect("rustc runs"),
        );
        main.push_str(&format!("#[path = \"f{k}.rs\"]\nmod f{k};\n"));
    }
    // ... and all of them in one binary that reads `case x y` lines and prints verdicts.
    main.push_str(
        "fn main() {\n    let stdin = std::io::stdin();\n    let mut out = std::io::BufWriter::new(std::io::stdout());\n    for line in stdin.lock().lines() {\n        let line = line.unwrap();\n        let mut it = line.split(' ');\n        let k: usize = it.next().unwrap().parse().unwrap();\n        let x = f64::from_bits(it.next().unwrap().parse().unwrap());\n        let y = f64::from_bits(it.next().unwrap().parse().unwrap());\n        let v = match k {\n",
    );
    for (k, case) in cases.iter().enumerate() {
        let args: Vec<String> = case
            .params
            .iter()
            .map(|(_, v)| format!("f64::from_bits({})", v.to_bits()))
            .collect();
        let sep = if args.is_empty() { "" } else { ", " };
        main.push_str(&format!(
            "            {k} => f{k}::is_unsafe({}{sep}x, y),\n",
            args.join(", ")
        ));
    }
    main.push_str("            _ => unreachable!(),\n        };\n        writeln!(out, \"{}\", u8::from(v)).unwrap();\n    }\n}\n");
    std::fs::write(dir.join("main.rs"), &main).expect("write main.rs");
    let bin = dir.join("verdicts");
    let status = Command::new("rustc")
        .args(["--edition", "2021", "-D", "warnings", "-o"])
        .arg(&bin)
        .arg(dir.join("main.rs"))
        .status()
        .expect("rustc runs");
    assert!(
        status.success(),
        "the combined binary does not compile: see {}",
        dir.display()
    );
    for (k, lib) in libs.into_iter().enumerate() {
        let out = lib.wait_with_output().expect("rustc finishes");
        assert!(
            out.status.success(),
            "the Rust export of {} does not compile as an rlib with -D warnings:\n{}\n{}",
            cases[k].name,
            String::from_utf8_lossy(&out.stderr),
            std::fs::read_to_string(dir.join(format!("f{k}.rs"))).unwrap_or_default()
        );
    }
    // Points: grid, random, exactly at and near the boundary, signed zeros.
    let mut input = String::new();
    let mut expected = Vec::new();
    for (k, case) in cases.iter().enumerate() {
        let mut pts = points::grid(case, 21);
        pts.extend(points::uniform(case, 10_000, 300 + k as u64));
        let classify = |x: f64, y: f64| points::eval(case, x, y);
        let (at, near) = points::boundary(case, 300, 400 + k as u64, &classify);
        pts.extend(at);
        pts.extend(near);
        pts.extend([
            (0.0, 0.0),
            (-0.0, -0.0),
            (-0.0, 0.0),
            (0.0, -0.0),
            (f64::NAN, 0.0),
            (f64::INFINITY, 1.0),
        ]);
        let mut n = 0;
        for (x, y) in pts {
            if let Some(v) = points::eval(case, x, y) {
                input.push_str(&format!("{k} {} {}\n", x.to_bits(), y.to_bits()));
                expected.push((k, x, y, v));
                n += 1;
            }
        }
        assert!(
            n >= 10_000,
            "{}: only {n} points where eval succeeds",
            case.name
        );
    }
    let out = pipe(&bin.to_string_lossy(), &[], &input);
    let got: Vec<&str> = out.lines().collect();
    assert_eq!(got.len(), expected.len());
    let bad: Vec<String> = expected
        .iter()
        .zip(&got)
        .filter(|((_, _, _, v), g)| **g != if *v { "1" } else { "0" })
        .map(|((k, x, y, v), _)| format!("{} at ({x:e}, {y:e}): eval {v}", cases[*k].name))
        .collect();
    assert!(
        bad.is_empty(),
        "the compiled Rust export disagrees with eval at {} points:\n{}",
        bad.len(),
        bad[..bad.len().min(20)].join("\n")
    );
    eprintln!(
        "clients: rustc: {} modules compiled, {} points compared bit for bit, {:.1}s",
        cases.len(),
        expected.len(),
        started.elapsed().as_secs_f64()
    );
}

#[test]
fn export_snapshots() {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("clients/snapshots");
    settings.set_prepend_module_to_snapshot(false);
    let _guard = settings.bind_to_scope();
    for case in corpus::hand_built().iter().filter(|c| {
        [
            "appendix_a",
            "acas_corner_pairs",
            "radicals",
            "partial_piecewise",
        ]
        .contains(&c.name.as_str())
    }) {
        let names = case.names();
        let text = format!(
            "## text\n{}\n\n## latex\n{}\n\n## latex standalone\n{}\n## mathematica\n{}\n## sympy\n{}\n\n## rust\n{}\n## json\n{}\n",
            case.formula,
            print::latex::formula(&case.formula),
            print::latex::standalone(&case.formula, &case.name),
            print::mathematica::module(&case.formula, &names, case.window),
            print::sympy::formula(&case.formula),
            print::rust::module(&case.formula, &names, "is_unsafe"),
            serde_json::to_string(&case.formula).expect("json"),
        );
        insta::assert_snapshot!(case.name.clone(), text);
    }
}
