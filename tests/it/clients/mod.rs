//! Real clients read our exports and must agree with `Formula::eval` (DESIGN.md, Testing):
//! KaTeX renders the LaTeX, Mathics3 evaluates the Mathematica module, SymPy parses and
//! lambdifies the SymPy form, rustc compiles the Rust module, and serde_json round-trips.
//! The formulas: hand-built and random ones, and every example's generated region; a symbolic
//! example at a few admissible parameter points, which every client is given as the leading
//! arguments (the values `Formula::eval`, i.e. `check`, evaluates the formula with).
//!
//! Every example is also snapshotted in every export format of `corners region`
//! (`tests/it/clients/snapshots/exports/export__<example>__<format>.snap`), each export's promised shape
//! asserted first; the CLI must print exactly those snapshots.
//!
//! The clients are installed by `.ci/clients.sh`. A missing client skips its test with a line
//! saying so, or fails it under `CORNERS_REQUIRE_CLIENTS=1` (as in CI); `CORNERS_SKIP_CLIENTS=1`
//! skips every client test (see `tools.rs`).
//!
//! Agreement is checked where `eval`'s computation is real-valued (every intermediate value
//! finite): there NaN, `Indeterminate`, complex results and `zoo` of the different tools do not
//! enter. The Rust export must agree bit for bit everywhere `eval` succeeds, boundary points
//! included. The other clients get points near the boundary (relative 1e-9 and 1e-7 along a
//! bisected segment); a disagreement is tolerated only where `eval`'s verdict changes within
//! 1e-12 (rounding differs between tools there), and such points are printed and counted, and
//! must stay under 0.1%.

mod corpus;
pub(crate) mod examples;
mod exports;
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

/// `Some(())` when the client is usable; else a loud skip (or a failure where clients are
/// required, see [`crate::tools`]). `CORNERS_SKIP_CLIENTS=1` skips every client suite.
fn require(client: &str, available: bool) -> Option<()> {
    if crate::tools::skip_requested() {
        crate::tools::notice(&format!(
            "SKIPPED: the {client} test (CORNERS_SKIP_CLIENTS=1)"
        ));
        return None;
    }
    crate::tools::available(client, available, ".ci/clients.sh").then_some(())
}

/// [`require`] of a client that is a Python package: `python -c "import {modules}"` runs.
fn require_python(client: &str, modules: &str) -> Option<()> {
    require(
        client,
        runs(&python(), &["-c", &format!("import {modules}")]),
    )
}

/// The verdicts (0 or 1 per point) a client script reports for one job.
fn verdicts(result: &serde_json::Value) -> Vec<i64> {
    result["verdicts"]
        .as_array()
        .expect("verdicts")
        .iter()
        .filter_map(|v| v.as_i64())
        .collect()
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

/// `dir/main.rs` compiled by rustc (warnings denied, and `flags`) into `dir/verdicts`.
pub(crate) fn rustc_main(dir: &Path, flags: &[String]) -> PathBuf {
    let bin = dir.join("verdicts");
    let status = Command::new("rustc")
        .args(["--edition", "2021", "-D", "warnings"])
        .args(flags)
        .arg("-o")
        .arg(&bin)
        .arg(dir.join("main.rs"))
        .status()
        .expect("rustc runs");
    assert!(
        status.success(),
        "the combined binary does not compile: see {}",
        dir.display()
    );
    bin
}

/// An empty directory `name` under the test target's scratch directory.
pub(crate) fn scratch(name: &str) -> PathBuf {
    let dir = Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    dir
}

// ---- comparison ---------------------------------------------------------------------------

/// How many cases share `case`'s example (its parameter points; 1 for other cases): a
/// client's points per example are shared between them.
fn share(case: &Case) -> usize {
    cases()
        .iter()
        .filter(|c| c.example.is_some() && c.example == case.example)
        .count()
        .max(1)
}

/// Counts points per example (or per case, for cases of no example), to check a minimum.
#[derive(Default)]
struct PerExample(std::collections::BTreeMap<String, usize>);

impl PerExample {
    fn add(&mut self, case: &Case, n: usize) {
        *self
            .0
            .entry(case.example.clone().unwrap_or_else(|| case.name.clone()))
            .or_default() += n;
    }

    fn require(&self, client: &str, min: usize) {
        for (name, n) in &self.0 {
            assert!(*n >= min, "{client} compared only {n} points of {name}");
        }
    }
}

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
    // Every example that generates is there, a symbolic one at several parameter points.
    for ex in examples::all() {
        let n = cases
            .iter()
            .filter(|c| c.example.as_deref() == Some(ex.name.as_str()))
            .count();
        match (&ex.loaded, ex.spec.params.is_empty()) {
            (Ok(_), true) => assert_eq!(n, 1, "{}", ex.name),
            (Ok(_), false) => assert_eq!(n, corpus::PARAMETER_POINTS, "{}", ex.name),
            (Err(_), _) => eprintln!(
                "clients: example {} (not generated): {n} instances",
                ex.name
            ),
        }
    }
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
    // The LaTeX does not depend on parameter values: one rendering per distinct formula.
    let mut seen: Vec<&Formula> = Vec::new();
    for case in cases() {
        if seen.contains(&&case.formula) {
            continue;
        }
        seen.push(&case.formula);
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
    let script = root().join("tests/it/clients/katex_check.js");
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
    let Some(()) = require_python("SymPy + NumPy (python)", "sympy, numpy") else {
        return;
    };
    let started = Instant::now();
    let mut jobs = Vec::new();
    let mut all_pts = Vec::new();
    let mut counts = PerExample::default();
    for (k, case) in cases().iter().enumerate() {
        // 1000 points per example, shared by its parameter points.
        let n = share(case);
        let pts = defined_points(case, 1100 / n, 400 / n, 100 + k as u64);
        assert!(
            pts.len() >= 1000usize.div_ceil(n),
            "{}: only {} defined points for SymPy",
            case.name,
            pts.len()
        );
        counts.add(case, pts.len());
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
    let script = root().join("tests/it/clients/sympy_check.py");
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
        let got = verdicts(r);
        tally.check("SymPy", case, pts, &got);
    }
    counts.require("SymPy", 1000);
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
    let Some(()) = require_python("Mathics3 (python)", "mathics.session") else {
        return;
    };
    let started = Instant::now();
    // Mathics3 evaluates some 20 to 50 points of a small formula a second, and a symbolic
    // region of some 10 kB in a third of a second or more: every hand-built case, every example
    // and the first few random cases, split over two Mathics processes. Mathics3 is an
    // interpreter: a point costs about 0.1 s plus 0.03 s per kB of module (measured: 85 kB
    // trig_symbolic 2.3 s a point), so a small module gets SMALL_POINTS points and an example's
    // points shrink with its module past SMALL_MODULE (SMALL_POINTS * SMALL_MODULE / size, at
    // least MIN_POINTS), which keeps the suite in proportion (4 minutes, 400 CPU-s, on CI's 2
    // cores; 100 and 24 points took 5 1/2 minutes, 527 CPU-s, a quarter of CI's time);
    // SymPy (>= 1000) and rustc (>= 10,000) carry the volume.
    // A module past HUGE_MODULE gets one point per parameter point, one evaluation each
    // (batches of such modules pass Mathics3's $IterationLimit). The symbolic quartic's corpus
    // cases are left to the other clients: its example runs here (root helpers included).
    const SMALL_MODULE: usize = 8_000;
    const SMALL_POINTS: usize = 60;
    const MIN_POINTS: usize = 15;
    const HUGE_MODULE: usize = 100_000;
    const HUGE_POINTS: usize = corpus::PARAMETER_POINTS;
    let chosen: Vec<&Case> = cases()
        .iter()
        .filter(|c| !c.name.starts_with("random_") || c.name.as_str() < "random_3")
        .filter(|c| !c.name.starts_with("quartic_symbolic_"))
        .collect();
    let mut jobs = Vec::new();
    let mut all_pts = Vec::new();
    let mut per_example_points: std::collections::BTreeMap<String, (usize, usize)> =
        Default::default();
    for (k, case) in chosen.iter().enumerate() {
        let module = print::mathematica::module(&case.formula, &case.names(), case.window);
        let huge = module.len() > HUGE_MODULE;
        let total = if huge {
            HUGE_POINTS
        } else {
            (SMALL_POINTS * SMALL_MODULE / module.len().max(SMALL_MODULE)).max(MIN_POINTS)
        };
        let budget = total.div_ceil(share(case));
        let mut pts = defined_points(case, budget, 2 * budget / 5, 200 + k as u64);
        // Keep the near-boundary points (at the end) and enough of the others.
        let excess = pts.len().saturating_sub(budget);
        pts.drain(..excess);
        assert!(
            pts.len() >= budget,
            "{}: only {} defined points for Mathics",
            case.name,
            pts.len()
        );
        let entry = per_example_points
            .entry(case.example.clone().unwrap_or_else(|| case.name.clone()))
            .or_default();
        entry.0 += pts.len();
        entry.1 = entry.1.max(total);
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
        jobs.push(serde_json::json!({ "module": module, "points": args, "batch": !huge }));
        all_pts.push(pts);
    }
    let script = root()
        .join("tests/it/clients/mathics_check.py")
        .to_string_lossy()
        .into_owned();
    // Two workers; the jobs of one module stay together (the script reads a module in once for
    // consecutive jobs), heaviest first to the less loaded worker.
    let mut groups: Vec<Vec<usize>> = Vec::new();
    for k in 0..jobs.len() {
        match groups.last_mut() {
            Some(g) if jobs[g[0]]["module"] == jobs[k]["module"] => g.push(k),
            _ => groups.push(vec![k]),
        }
    }
    let cost = |g: &Vec<usize>| -> usize {
        let len = jobs[g[0]]["module"].as_str().map_or(0, str::len);
        len * (1 + g.iter().map(|&k| all_pts[k].len()).sum::<usize>())
    };
    groups.sort_by_key(|g| std::cmp::Reverse(cost(g)));
    let mut assigned: [Vec<usize>; 2] = [Vec::new(), Vec::new()];
    let mut load = [0usize; 2];
    for g in groups {
        let w = usize::from(load[1] < load[0]);
        load[w] += cost(&g);
        assigned[w].extend(g);
    }
    let workers: Vec<_> = assigned
        .iter()
        .map(|ks| {
            let script = script.clone();
            let input: Vec<&serde_json::Value> = ks.iter().map(|&k| &jobs[k]).collect();
            let input = serde_json::to_string(&input).expect("json");
            std::thread::spawn(move || pipe(&python(), &[&script], &input))
        })
        .collect();
    let outs: Vec<Vec<serde_json::Value>> = workers
        .into_iter()
        .map(|w| {
            serde_json::from_str(&w.join().expect("a Mathics worker"))
                .expect("the Mathics script prints JSON")
        })
        .collect();
    let mut slots: Vec<Option<&serde_json::Value>> = vec![None; jobs.len()];
    for (w, ks) in assigned.iter().enumerate() {
        assert_eq!(outs[w].len(), ks.len(), "one Mathics result per job");
        for (i, &k) in ks.iter().enumerate() {
            slots[k] = Some(&outs[w][i]);
        }
    }
    let results: Vec<&serde_json::Value> =
        slots.into_iter().map(|r| r.expect("a result")).collect();
    let mut tally = Tally::default();
    for ((case, pts), r) in chosen.iter().zip(&all_pts).zip(results) {
        if let Some(e) = r.get("error") {
            panic!(
                "Mathics3 cannot use the export of {}: {e}\n{}",
                case.name,
                print::mathematica::module(&case.formula, &case.names(), case.window)
            );
        }
        let got = verdicts(r);
        eprintln!(
            "clients: Mathics3: {} in {:.1}s",
            case.name,
            r["seconds"].as_f64().unwrap_or(0.0)
        );
        tally.check("Mathics3", case, pts, &got);
    }
    for (name, (n, want)) in &per_example_points {
        assert!(
            *n >= *want,
            "Mathics3 compared only {n} of {want} points of {name}"
        );
        if *want < 200 {
            eprintln!("clients: Mathics3: {name} is large: {n} points");
        }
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
    // (one module per distinct formula: a symbolic example's parameter points share one;
    // compiled once, as that library, which the binary below links)
    let mut libs = Vec::new();
    let mut main = String::from("use std::io::{BufRead, Write};\n");
    let mut module_of: Vec<usize> = Vec::new();
    let mut distinct: Vec<usize> = Vec::new();
    for (c, case) in cases.iter().enumerate() {
        if let Some(m) = distinct
            .iter()
            .position(|&d| cases[d].formula == case.formula && cases[d].names() == case.names())
        {
            module_of.push(m);
            continue;
        }
        let k = distinct.len();
        module_of.push(k);
        distinct.push(c);
        let module = corners::codegen::rust::module(&case.formula, &case.names(), "is_unsafe");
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
        // The plain verdict and the conservative one (never safe where the plain one is
        // unsafe: its safe is a proof over the reals).
        main.push_str(&format!(
            "            {k} => (f{m}::is_unsafe({a}{sep}x, y), f{m}::is_unsafe_conservative({a}{sep}x, y)),\n",
            m = module_of[k],
            a = args.join(", ")
        ));
    }
    main.push_str("            _ => unreachable!(),\n        };\n        writeln!(out, \"{}\", u8::from(v.0) + 2 * u8::from(v.1)).unwrap();\n    }\n}\n");
    std::fs::write(dir.join("main.rs"), &main).expect("write main.rs");
    for (k, lib) in libs.into_iter().enumerate() {
        let out = lib.wait_with_output().expect("rustc finishes");
        assert!(
            out.status.success(),
            "the Rust export of {} does not compile as an rlib with -D warnings:\n{}\n{}",
            cases[distinct[k]].name,
            String::from_utf8_lossy(&out.stderr),
            std::fs::read_to_string(dir.join(format!("f{k}.rs"))).unwrap_or_default()
        );
    }
    // The binary links the rlibs compiled above.
    let mut flags = vec!["-L".to_string(), dir.display().to_string()];
    for k in 0..distinct.len() {
        flags.push("--extern".into());
        flags.push(format!(
            "f{k}={}",
            dir.join(format!("libf{k}.rlib")).display()
        ));
    }
    let bin = rustc_main(&dir, &flags);
    // Points: grid, random, exactly at and near the boundary, signed zeros.
    // (10,000 points per example, shared by its parameter points)
    let mut input = String::new();
    let mut expected = Vec::new();
    let mut counts = PerExample::default();
    for (k, case) in cases.iter().enumerate() {
        let share = share(case);
        let mut pts = points::grid(case, 21);
        pts.extend(points::uniform(case, 10_000 / share, 300 + k as u64));
        let classify = |x: f64, y: f64| points::eval(case, x, y);
        let (at, near) = points::boundary(case, 300 / share, 400 + k as u64, &classify);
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
            n >= 10_000usize.div_ceil(share),
            "{}: only {n} points where eval succeeds",
            case.name
        );
        counts.add(case, n);
    }
    counts.require("rustc", 10_000);
    let out = pipe(&bin.to_string_lossy(), &[], &input);
    let got: Vec<&str> = out.lines().collect();
    assert_eq!(got.len(), expected.len());
    // Each line is `plain + 2 * conservative`: the plain verdict must be eval's, and the
    // conservative one unsafe wherever the plain one is.
    let bad: Vec<String> = expected
        .iter()
        .zip(&got)
        .filter(|((_, _, _, v), g)| match **g {
            "0" | "2" => *v,
            "3" => !*v,
            _ => true,
        })
        .map(|((k, x, y, v), g)| {
            format!(
                "{} at ({x:e}, {y:e}): eval {v}, export (plain + 2 conservative) {g}",
                cases[*k].name
            )
        })
        .collect();
    assert!(
        bad.is_empty(),
        "the compiled Rust export disagrees with eval at {} points:\n{}",
        bad.len(),
        bad[..bad.len().min(20)].join("\n")
    );
    eprintln!(
        "clients: rustc: {} modules compiled for {} cases, {} points compared bit for bit, {:.1}s",
        distinct.len(),
        cases.len(),
        expected.len(),
        started.elapsed().as_secs_f64()
    );
}

#[test]
fn export_snapshots() {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path("snapshots");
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
            corners::codegen::rust::module(&case.formula, &names, "is_unsafe"),
            serde_json::to_string(&case.formula).expect("json"),
        );
        insta::assert_snapshot!(case.name.clone(), text);
    }
}

// ---- every example in every export format -------------------------------------------------

/// The Wolfram Language name of a symbol (mathematica.rs: `_` is `$`, a capital gets `v$`).
fn wolfram_symbol(name: &str) -> String {
    let s = name.replace('_', "$");
    if s.starts_with(|c: char| c.is_uppercase()) {
        format!("v${s}")
    } else {
        s
    }
}

/// `s` has balanced `open`/`close` pairs, ignoring those escaped with a backslash.
fn balanced(s: &str, open: char, close: char) -> bool {
    let mut depth = 0i64;
    let mut escaped = false;
    for c in s.chars() {
        if escaped {
            escaped = false;
            continue;
        }
        if c == '\\' {
            escaped = true;
        } else if c == open {
            depth += 1;
        } else if c == close {
            depth -= 1;
            if depth < 0 {
                return false;
            }
        }
    }
    depth == 0
}

/// The invariants of one export, checked before its snapshot (so that the snapshot is never
/// the only check): what each format promises in DESIGN.md and in its printer's docs.
fn check_export(ex: &examples::Example, loaded: &corners::load::Loaded, format: &str, out: &str) {
    let name = &ex.name;
    let formula = loaded.formula();
    let params = loaded.params();
    let declared: Vec<String> = ex.spec.params.iter().map(|p| p.name.clone()).collect();
    assert_eq!(
        params,
        declared.as_slice(),
        "{name}: parameters in declaration order"
    );
    assert!(
        out.ends_with('\n') && out.trim().len() > 1,
        "{name} {format}: {out:?}"
    );
    match format {
        "spec" => {
            let back = corners::lang::parse(out, "spec")
                .unwrap_or_else(|e| panic!("{name}: the spec format does not parse back: {e}"));
            assert_eq!(
                back.without_provenance(),
                ex.spec.without_provenance(),
                "{name}: the spec format reads back as the spec"
            );
        }
        // The spec language has no `root_k(...)` (real algebraic roots are output only; the
        // JSON format carries them losslessly): such a text is checked for its notation.
        "text" if formula.has_root() => {
            assert!(
                out.contains("root_1("),
                "{name}: roots print as root_k(...)"
            );
        }
        "text" => {
            let back = corners::lang::parse_formula(out.trim_end())
                .unwrap_or_else(|e| panic!("{name}: the text format does not parse back: {e}"));
            // Equal, or (where the parser's constructors canonicalise, e.g. distribute a
            // negation over a sum) equal in value at random points and parameter points.
            if &back != formula {
                let mut compared = 0;
                for values in examples::parameter_points(&ex.spec, 3, &mut |_| true) {
                    let mut rng = points::Rng::new(compared as u64 + 5);
                    for _ in 0..300 {
                        let mut env: Vec<(&str, f64)> =
                            values.iter().map(|(n, v)| (n.as_str(), *v)).collect();
                        env.push(("xo", 40.0 * rng.unit() - 20.0));
                        env.push(("yo", 40.0 * rng.unit() - 20.0));
                        let (a, b) = (back.eval(env.as_slice()), formula.eval(env.as_slice()));
                        assert_eq!(
                            a.ok(),
                            b.ok(),
                            "{name}: the text format reads back as the formula at {env:?}"
                        );
                        compared += 1;
                    }
                }
                eprintln!("clients: {name}: the text format reads back as an equivalent formula (canonicalised; {compared} points agree)");
            }
        }
        "latex" | "latex_standalone" => {
            for (open, close) in [('{', '}'), ('(', ')')] {
                assert!(
                    balanced(out, open, close),
                    "{name} {format}: unbalanced {open}{close}"
                );
            }
            for (a, b) in [("\\begin{cases}", "\\end{cases}"), ("\\left", "\\right")] {
                assert_eq!(
                    out.matches(a).count(),
                    out.matches(b).count(),
                    "{name} {format}: {a} vs {b}"
                );
            }
            let and_or = |f: &Formula| matches!(f, Formula::And(_) | Formula::Or(_));
            if and_or(formula) {
                assert!(
                    out.contains("\\land") || out.contains("\\lor"),
                    "{name} {format}: connectives"
                );
            }
            assert!(
                !out.contains("&&") && !out.contains("||"),
                "{name} {format}: not LaTeX"
            );
            if format == "latex_standalone" {
                let title = ex.path.display().to_string().replace('_', "\\_");
                assert!(
                    out.starts_with("\\documentclass{article}\n"),
                    "{name}: a document"
                );
                assert!(
                    out.contains(&format!("\\section*{{{title}}}\n")),
                    "{name}: its title"
                );
                assert!(
                    out.ends_with("\\end{document}\n"),
                    "{name}: a whole document"
                );
                assert_eq!(
                    out.matches("\\begin{align*}").count(),
                    1,
                    "{name}: one align*"
                );
                assert_eq!(
                    out.matches("\\end{align*}").count(),
                    1,
                    "{name}: one align*"
                );
                // One line per top-level disjunct, or per conjunct of a conjunctive one.
                let disjuncts: Vec<&Formula> = match formula {
                    Formula::Or(ps) => ps.iter().collect(),
                    f => vec![f],
                };
                let lines: usize = disjuncts
                    .iter()
                    .map(|d| match d {
                        Formula::And(cs) if cs.len() > 1 => cs.len(),
                        _ => 1,
                    })
                    .sum();
                let a = out.find("\\begin{align*}").expect("align*");
                let b = out.find("\\end{align*}").expect("align*");
                let body = &out[a..b];
                assert_eq!(
                    body.matches(" \\\\\n").count() + 1,
                    lines,
                    "{name}: align* lines"
                );
                assert_eq!(
                    body.matches("\n\\lor{} & ").count() + 1,
                    disjuncts.len(),
                    "{name}: disjunct lines"
                );
            } else {
                assert_eq!(out.lines().count(), 1, "{name}: the LaTeX body is one line");
            }
        }
        "mathematica" => {
            let mut args: Vec<String> = params.iter().map(|p| wolfram_symbol(p)).collect();
            args.extend(["xo".to_string(), "yo".to_string()]);
            let patterns: Vec<String> = args.iter().map(|a| format!("{a}_")).collect();
            let lines: Vec<&str> = out.lines().collect();
            assert!(
                lines[0].starts_with("(*") && lines[0].ends_with("*)"),
                "{name}: a comment first"
            );
            // Formulas with real algebraic roots define their helpers (cornersRoot) first.
            let def = lines
                .iter()
                .position(|l| l.starts_with("unsafe["))
                .unwrap_or_else(|| panic!("{name}: no unsafe[...] definition"));
            assert_eq!(
                def > 1,
                formula.has_root(),
                "{name}: helpers only for roots"
            );
            if def > 1 {
                assert!(out.contains("cornersRoot[c_List, k_Integer] :="), "{name}");
            }
            assert!(
                lines[def].starts_with(&format!("unsafe[{}] := ", patterns.join(", "))),
                "{name}: unsafe[params..., xo, yo] := ... in declaration order: {}",
                &lines[def][..lines[def].len().min(120)]
            );
            let [x0, x1, y0, y1] = corners::load::window(loaded);
            assert!(
                x0 < x1 && y0 < y1,
                "{name}: a window {:?}",
                [x0, x1, y0, y1]
            );
            let plot = *lines.last().expect("lines");
            assert!(
                plot.starts_with(&format!("RegionPlot[unsafe[{}], {{xo, ", args.join(", "))),
                "{name}: the RegionPlot line: {plot}"
            );
            assert_eq!(
                out.matches("RegionPlot[").count(),
                1,
                "{name}: one RegionPlot"
            );
            if !params.is_empty() {
                assert!(
                    lines[lines.len() - 2].starts_with("(* Give the parameters values first"),
                    "{name}: the plot says how to set parameters"
                );
            }
            assert!(balanced(out, '[', ']') && balanced(out, '{', '}') && balanced(out, '(', ')'));
            assert!(
                !out.contains("\\land") && !out.contains("Surd["),
                "{name}: Mathics3-safe"
            );
        }
        "sympy" => {
            assert_eq!(out.lines().count(), 1, "{name}: one SymPy expression");
            assert!(
                balanced(out, '(', ')') && balanced(out, '[', ']'),
                "{name}: sympy parens"
            );
        }
        "rust" => {
            let mut args: Vec<String> = params.iter().map(|p| format!("{p}: f64")).collect();
            args.extend(["xo: f64".to_string(), "yo: f64".to_string()]);
            assert_eq!(
                out.matches(&format!("pub fn is_unsafe({}) -> bool {{", args.join(", ")))
                    .count(),
                1,
                "{name}: `is_unsafe(params..., xo, yo)` in declaration order"
            );
            assert_eq!(
                out.matches(&format!(
                    "pub fn is_unsafe_conservative({}) -> bool {{",
                    args.join(", ")
                ))
                .count(),
                1,
                "{name}: `is_unsafe_conservative` with the same arguments"
            );
            assert!(
                !out.contains("compile_error!"),
                "{name}: every symbol is known"
            );
            let code = out.lines().filter(|l| !l.trim_start().starts_with("//"));
            assert!(
                code.clone().all(|l| !l.trim_start().starts_with("use "))
                    && code.clone().all(|l| !l.contains("extern crate")),
                "{name}: no dependencies"
            );
        }
        "json" => {
            let back: corners::load::FormulaFile =
                serde_json::from_str(out).expect("the JSON export reads back");
            assert_eq!(back.params, params, "{name}: JSON parameters");
            assert_eq!(
                &back.formula, formula,
                "{name}: the JSON round trip is the identity"
            );
        }
        "program" => {
            let back: corners::compile::CompiledRegion =
                serde_json::from_str(out).expect("the program reads back");
            assert_eq!(back.params, params, "{name}: program parameters");
            back.program()
                .unwrap_or_else(|e| panic!("{name}: the program does not validate: {e:?}"));
        }
        f => panic!("no format {f}"),
    }
}

/// Exports up to this size are snapshotted whole.
const WHOLE_SNAPSHOT_BYTES: usize = 2_000_000;

/// `text`, or, past [`WHOLE_SNAPSHOT_BYTES`] (the symbolic hexagon's pretty-printed JSON is
/// some 19 MB, too large to review or keep in the repository), its size, a 64-bit FNV-1a hash
/// of all of it, and its first and last lines: any change still changes the snapshot.
fn digest_if_huge(text: &str) -> String {
    if text.len() <= WHOLE_SNAPSHOT_BYTES {
        return text.to_string();
    }
    let hash = text.bytes().fold(0xcbf2_9ce4_8422_2325u64, |h, b| {
        (h ^ u64::from(b)).wrapping_mul(0x0000_0100_0000_01b3)
    });
    let lines: Vec<&str> = text.lines().collect();
    format!(
        "[{} bytes, {} lines, FNV-1a 64 {hash:016x}; the first 150 and the last 50 lines:]\n{}\n[...]\n{}\n",
        text.len(),
        lines.len(),
        lines[..150.min(lines.len())].join("\n"),
        lines[lines.len().saturating_sub(50)..].join("\n")
    )
}

/// The snapshot directory of the exports and the names of the snapshots it must hold.
const EXPORTS_DIR: &str = "snapshots/exports";

#[test]
fn every_example_in_every_export_format_is_snapshotted() {
    let mut settings = insta::Settings::clone_current();
    settings.set_snapshot_path(EXPORTS_DIR);
    settings.set_prepend_module_to_snapshot(false);
    settings.set_omit_expression(true);
    let _guard = settings.bind_to_scope();
    let all = examples::all();
    assert!(all.len() >= 12, "only {} examples", all.len());
    let mut expected = Vec::new();
    for ex in all {
        let mut snap = |format: &str, text: &str| {
            let id = format!("export__{}__{format}", ex.name);
            insta::assert_snapshot!(id.clone(), digest_if_huge(text));
            expected.push(format!("{id}.snap"));
        };
        match &ex.loaded {
            Ok(loaded) => {
                for format in exports::FORMATS {
                    let text = exports::render(ex, loaded, format);
                    check_export(ex, loaded, format, &text);
                    snap(format, &text);
                }
            }
            Err(e) => {
                // `corners region` fails the same way in every format except `spec`.
                assert!(e.starts_with("error: ") && e.contains(&ex.path.display().to_string()));
                snap("spec", &exports::spec(ex));
                snap("error", &format!("{e}\n"));
            }
        }
    }
    // No snapshot of an example or format that no longer exists.
    let dir = root().join("tests/it/clients").join(EXPORTS_DIR);
    let mut found: Vec<String> = std::fs::read_dir(&dir)
        .expect("the snapshot directory")
        .filter_map(Result::ok)
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .filter(|n| n.ends_with(".snap"))
        .collect();
    found.sort();
    expected.sort();
    assert_eq!(
        found,
        expected,
        "stale or missing snapshots in {}",
        dir.display()
    );
    eprintln!(
        "clients: {} export snapshots of {} examples ({} generated)",
        expected.len(),
        all.len(),
        all.iter().filter(|e| e.loaded.is_ok()).count()
    );
}

/// The snapshots hold what the CLI prints: `corners region` run on a numeric and a symbolic
/// example in every format, and on the examples that do not generate.
#[test]
fn the_cli_prints_what_the_export_snapshots_hold() {
    for ex in examples::all() {
        let formats: Vec<&str> = match &ex.loaded {
            Ok(_) if ["figure1", "acasx_symbolic", "xofy"].contains(&ex.name.as_str()) => {
                exports::FORMATS.to_vec()
            }
            Ok(_) => continue,
            Err(_) => vec!["spec", "text"],
        };
        for format in formats {
            let mut args = vec!["region".to_string(), ex.path.display().to_string()];
            args.extend(exports::cli_args(format).iter().map(|a| a.to_string()));
            let out = Command::new(env!("CARGO_BIN_EXE_corners"))
                .args(&args)
                .current_dir(root())
                .output()
                .expect("the corners binary runs");
            let (stdout, stderr) = (
                String::from_utf8_lossy(&out.stdout),
                String::from_utf8_lossy(&out.stderr),
            );
            match (&ex.loaded, format) {
                (Ok(loaded), _) => {
                    assert!(out.status.success(), "corners {args:?}: {stderr}");
                    assert_eq!(
                        stdout,
                        exports::render(ex, loaded, format),
                        "corners {args:?}"
                    );
                }
                (Err(_), "spec") => {
                    assert!(out.status.success(), "corners {args:?}: {stderr}");
                    assert_eq!(stdout, exports::spec(ex), "corners {args:?}");
                }
                (Err(e), _) => {
                    assert_eq!(out.status.code(), Some(1), "corners {args:?}");
                    assert_eq!(stderr.trim_end(), e.trim_end(), "corners {args:?}");
                }
            }
        }
    }
}

#[test]
fn the_json_export_of_every_example_loads_back_losslessly() {
    let dir = scratch("clients_json");
    for ex in examples::all() {
        let Ok(loaded) = &ex.loaded else { continue };
        let file = dir.join(format!("{}.json", ex.name));
        std::fs::write(&file, exports::render(ex, loaded, "json")).expect("write");
        match corners::load::load(&file, &[]) {
            Ok(corners::load::Loaded::Formula(back)) => {
                assert_eq!(back.params, loaded.params(), "{}", ex.name);
                assert_eq!(
                    &back.formula,
                    loaded.formula(),
                    "{}: JSON round trip",
                    ex.name
                );
            }
            Ok(_) => panic!("{}: a .json file loads as a formula", ex.name),
            Err(e) => panic!("{}: the JSON export does not load: {e}", ex.name),
        }
    }
}
