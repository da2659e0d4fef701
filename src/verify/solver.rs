//! Running an SMT solver on a query, with a time limit, and reading its answer and model.

use super::sexpr::value_of;
use super::*;

/// The executable `name` on `PATH`, if any.
pub(super) fn on_path(name: &str) -> Option<PathBuf> {
    let path = std::env::var_os("PATH")?;
    std::env::split_paths(&path)
        .map(|d| d.join(name))
        .find(|p| p.is_file())
}

/// The Python script that drives the `z3` module on an `.smt2` file (argv: file, timeout ms).
pub(super) const Z3_PY: &str = r#"
import sys, z3
s = z3.Then("elim-term-ite", "nlqsat").solver() if sys.argv[3] == "qe" else z3.Solver()
s.set(timeout=int(sys.argv[2]))
s.from_file(sys.argv[1])
r = s.check()
print(r)
if r == z3.sat:
    m = s.model()
    out = []
    for d in m.decls():
        if d.name() in ("xo", "yo", "t"):
            v = m[d]
            if z3.is_algebraic_value(v):
                v = v.approx(30)
            out.append("(%s %s)" % (d.name(), v.as_decimal(30)))
    print("(" + " ".join(out) + ")")
elif r == z3.unknown:
    print(s.reason_unknown())
"#;

/// Whether `z3` can run: an executable on `PATH`, or the Python module.
pub fn z3_available() -> bool {
    z3_command().is_some()
}

pub(super) fn z3_command() -> Option<Vec<String>> {
    if let Some(p) = on_path("z3") {
        if Command::new(&p)
            .arg("-version")
            .stdout(Stdio::null())
            .stderr(Stdio::null())
            .status()
            .is_ok_and(|s| s.success())
        {
            return Some(vec![p.display().to_string()]);
        }
    }
    let ok = Command::new("python3")
        .args(["-c", "import z3"])
        .stdout(Stdio::null())
        .stderr(Stdio::null())
        .status()
        .is_ok_and(|s| s.success());
    ok.then(|| vec!["python3".into(), "-c".into(), Z3_PY.into()])
}

/// Runs a command with a wall-clock limit; `None` when it was killed.
pub(super) fn run_limited(
    mut cmd: Command,
    limit: Duration,
) -> Result<Option<String>, VerifyError> {
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|e| VerifyError::Solver(format!("cannot start {cmd:?}: {e}")))?;
    let start = Instant::now();
    loop {
        match child.try_wait() {
            Ok(Some(_)) => break,
            Ok(None) if start.elapsed() > limit => {
                let _ = child.kill();
                let _ = child.wait();
                return Ok(None);
            }
            Ok(None) => std::thread::sleep(Duration::from_millis(5)),
            Err(e) => return Err(VerifyError::Solver(e.to_string())),
        }
    }
    let mut out = String::new();
    if let Some(mut s) = child.stdout.take() {
        let _ = s.read_to_string(&mut out);
    }
    let mut err = String::new();
    if let Some(mut s) = child.stderr.take() {
        let _ = s.read_to_string(&mut err);
    }
    out.push_str(&err);
    Ok(Some(out))
}

/// Runs `solver` on one query with a time limit and reads its answer.
///
/// z3 runs as `z3 -smt2 -t:MS pp.decimal=true FILE` (or through the Python module), cvc5 as
/// `cvc5 --lang=smt2 --tlimit-per=MS FILE`, yices as `yices-smt2 --timeout=S FILE`; the query
/// goes through a temporary file. The process is killed one second past the limit.
pub fn run_solver(
    query: &SmtQuery,
    solver: Solver,
    timeout: Duration,
) -> Result<SolverAnswer, VerifyError> {
    let dir = std::env::temp_dir().join(format!(
        "corners-verify-{}-{}",
        std::process::id(),
        COUNTER.fetch_add(1, std::sync::atomic::Ordering::Relaxed)
    ));
    // z3's default tactic gives up on the quantified query; nlqsat (after removing
    // term-level ite) decides it.
    let qe = solver == Solver::Z3 && query.kind == QueryKind::Completeness;
    let mut run = query.clone();
    if qe {
        run.smt2 = run.smt2.replace(
            "(check-sat)",
            "(check-sat-using (then elim-term-ite nlqsat))",
        );
    }
    let path = emit(std::slice::from_ref(&run), &dir)?.remove(0);
    let ms = timeout.as_millis().max(1).to_string();
    let secs = timeout.as_secs().max(1).to_string();
    let file = path.display().to_string();
    let cmd = match solver {
        Solver::Z3 => {
            let z3 = z3_command().ok_or_else(|| {
                VerifyError::Solver(
                    "z3 not found: install it (python3 -m pip install z3-solver)".into(),
                )
            })?;
            let mut c = Command::new(&z3[0]);
            if z3.len() == 1 {
                c.args([
                    "-smt2",
                    &format!("-t:{ms}"),
                    "pp.decimal=true",
                    "pp.decimal_precision=30",
                    &file,
                ]);
            } else {
                c.args(&z3[1..])
                    .arg(&file)
                    .arg(&ms)
                    .arg(if qe { "qe" } else { "" });
            }
            c
        }
        Solver::Cvc5 => {
            let p = on_path("cvc5").ok_or_else(|| VerifyError::Solver("cvc5 not found".into()))?;
            let mut c = Command::new(p);
            c.args(["--lang=smt2", &format!("--tlimit-per={ms}"), &file]);
            c
        }
        Solver::Yices => {
            let p = on_path("yices-smt2")
                .ok_or_else(|| VerifyError::Solver("yices-smt2 not found".into()))?;
            let mut c = Command::new(p);
            c.args([format!("--timeout={secs}"), file.clone()]);
            c
        }
    };
    let out = run_limited(cmd, timeout + Duration::from_secs(1));
    let _ = std::fs::remove_dir_all(&dir);
    let Some(out) = out? else {
        return Ok(SolverAnswer::Unknown("timeout".into()));
    };
    Ok(parse_answer(&out))
}

pub(super) static COUNTER: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

/// Reads `sat` / `unsat` / `unknown` and the `get-value` list.
pub(super) fn parse_answer(out: &str) -> SolverAnswer {
    let mut lines = out.lines().map(str::trim).filter(|l| !l.is_empty());
    match lines.next() {
        Some("unsat") => SolverAnswer::Unsat,
        Some("sat") => {
            let rest: String = lines.collect::<Vec<_>>().join(" ");
            let get = |name: &str| value_of(&rest, name).unwrap_or(f64::NAN);
            SolverAnswer::Sat {
                xo: get("xo"),
                yo: get("yo"),
            }
        }
        Some("timeout") => SolverAnswer::Unknown("timeout".into()),
        Some("unknown") => {
            let reason = lines
                .next()
                .unwrap_or("")
                .trim_matches(|c| c == '"' || c == ')');
            let reason = if reason.contains("timeout") || reason.contains("canceled") {
                "timeout".to_string()
            } else if reason.is_empty() || reason.starts_with('(') {
                "the solver said unknown".to_string()
            } else {
                reason.to_string()
            };
            SolverAnswer::Unknown(reason)
        }
        Some(other) => SolverAnswer::Unknown(format!("unexpected solver output: {other}")),
        None => SolverAnswer::Unknown("no solver output".into()),
    }
}
