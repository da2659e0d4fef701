//! The `corners` command-line tool (DESIGN.md, "The CLI").

use clap::{Parser, Subcommand};
use corners::load::{load, parse_sets, read_spec, Loaded};
use corners::render::{render, Format};
use std::io::{BufRead, Write};
use std::path::{Path, PathBuf};
use std::process::ExitCode;

/// Exact unsafe regions for convex vehicles on piecewise trajectories, and NASA's detectors.
#[derive(Parser)]
#[command(name = "corners", version, about)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Generate the unsafe region of a spec (Eq. 6).
    Region {
        /// A `.corners` spec or a `.json` formula (`-`: standard input).
        spec: PathBuf,
        /// Instantiate a parameter: NAME=VALUE (VALUE is an expression such as pi/3).
        #[arg(long = "set", value_name = "NAME=VALUE")]
        sets: Vec<String>,
        /// Output format.
        #[arg(long, value_enum, default_value = "text")]
        format: Format,
        /// Print the numbers of pieces, transition points, clauses and atoms (standard error).
        #[arg(long)]
        stats: bool,
        /// LaTeX: a complete document instead of a display-math body.
        #[arg(long)]
        standalone: bool,
        /// Write to FILE instead of standard output.
        #[arg(short, long, value_name = "FILE")]
        output: Option<PathBuf>,
    },
    /// Classify points (one `x y` or `x,y` per line) as `unsafe` or `safe`.
    Check {
        /// A `.corners` spec or a `.json` formula (`-`: standard input).
        spec: PathBuf,
        /// Instantiate a parameter: NAME=VALUE.
        #[arg(long = "set", value_name = "NAME=VALUE")]
        sets: Vec<String>,
        /// Read points from FILE instead of standard input.
        #[arg(long, value_name = "FILE")]
        points: Option<PathBuf>,
        /// Outward-rounded evaluation: `safe` only where the formula is false over the reals
        /// (rounding can only turn safe into unsafe).
        #[arg(long)]
        conservative: bool,
    },
    /// Draw the unsafe region, the trajectory, transition points and notches (SVG or PNG); or a
    /// whole plan in the world frame.
    Plot {
        /// A `.corners` spec, a `.json` formula written by `region --format json`, or a plan
        /// (a `.json` object with `legs` or `waypoints`, docs/plan.md).
        spec: PathBuf,
        /// Instantiate a parameter: NAME=VALUE.
        #[arg(long = "set", value_name = "NAME=VALUE")]
        sets: Vec<String>,
        /// The picture to write: OUT.svg or OUT.png.
        #[arg(short, long, value_name = "OUT")]
        output: PathBuf,
        /// The window shown (default: from the trajectory and the polygon).
        #[arg(long, num_args = 4, value_names = ["XMIN", "XMAX", "YMIN", "YMAX"], allow_negative_numbers = true)]
        window: Option<Vec<f64>>,
        /// Plans only: the time of the cells and the vehicle drawn (default: the first
        /// conflict's start, else the plan's start).
        #[arg(long, value_name = "T", allow_negative_numbers = true)]
        at: Option<f64>,
    },
    /// Check with an SMT solver that the formula equals the implicit formulation.
    Verify {
        /// A `.corners` spec or a `.json` formula written by `region --format json`.
        spec: PathBuf,
        /// Instantiate a parameter: NAME=VALUE.
        #[arg(long = "set", value_name = "NAME=VALUE")]
        sets: Vec<String>,
        /// Write the SMT-LIB queries to DIR (and run no solver).
        #[arg(long, value_name = "DIR")]
        emit: Option<PathBuf>,
        /// Write each SMT-LIB query to DIR with z3's proof of every unsat one beside it, and
        /// DIR/index.tsv (query, direction, case, solver, verdict, proof).
        #[arg(long, value_name = "DIR", conflicts_with_all = ["emit", "certificate"])]
        proofs: Option<PathBuf>,
        /// Check this formula (JSON, as `region --format json` writes it) against the spec's
        /// implicit formulation, instead of the generated one.
        #[arg(long, value_name = "FILE.json")]
        formula: Option<PathBuf>,
        /// The solver to run: z3, cvc5, yices, or all (every installed one).
        #[arg(long, default_value = "z3")]
        solver: String,
        /// Seconds per query (at most 1000000).
        #[arg(long, default_value_t = 60.0, allow_negative_numbers = true)]
        timeout: f64,
        /// Prove by interval branch and bound instead of SMT (the default for specs with
        /// sin, exp, pi, ...).
        #[arg(long)]
        certificate: bool,
        /// Certificate: cells may stay undecided only within this distance of the boundary.
        #[arg(long, value_name = "DELTA", allow_negative_numbers = true)]
        delta: Option<f64>,
        /// Certificate: the window of obstacle positions (default: the plot's).
        #[arg(long, num_args = 4, value_names = ["XMIN", "XMAX", "YMIN", "YMAX"], allow_negative_numbers = true)]
        window: Option<Vec<f64>>,
    },
    /// Check a flight plan of straight segments against moving weather cells.
    Plan {
        /// The plan (see docs/plan.md).
        plan: PathBuf,
        /// Print the report as JSON.
        #[arg(long)]
        json: bool,
    },
    /// Answer JSON calls to the runtime detectors, one object per line.
    Call {
        /// Print every function with its arguments, their meaning and units, and exit.
        #[arg(long)]
        list: bool,
    },
}

fn main() -> ExitCode {
    let cli = Cli::parse();
    match run(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(message) => {
            // Every failure reads `error: ...`, located errors included.
            let message = message.trim_end();
            if message.starts_with("error") {
                eprintln!("{message}");
            } else {
                eprintln!("error: {message}");
            }
            ExitCode::from(1)
        }
    }
}

fn run(command: Command) -> Result<(), String> {
    match command {
        Command::Region {
            spec,
            sets,
            format,
            stats,
            standalone,
            output,
        } => region(&spec, &sets, format, stats, standalone, output.as_deref()),
        Command::Check {
            spec,
            sets,
            points,
            conservative,
        } => check(&spec, &sets, points.as_deref(), conservative),
        Command::Plot {
            spec,
            sets,
            output,
            window,
            at,
        } => {
            let window = window.map(|w| [w[0], w[1], w[2], w[3]]);
            if let Some(text) = plan_text(&spec)? {
                if !sets.is_empty() {
                    return Err(format!(
                        "{}: --set is for specs; a plan's manoeuvres take their values from `set` in the plan",
                        spec.display()
                    ));
                }
                return plot_plan(&spec, &text, &output, at, window);
            }
            if at.is_some() {
                return Err(format!(
                    "{}: --at is for plans (a .json object with `legs` or `waypoints`)",
                    spec.display()
                ));
            }
            let (spec, region) = spec_and_region(&spec, &sets)?;
            corners::plot::plot(&spec, &region, &output, window).map_err(|e| e.to_string())
        }
        Command::Verify {
            spec,
            sets,
            emit: dir,
            proofs,
            formula,
            solver,
            timeout,
            certificate,
            delta,
            window,
        } => {
            let (spec, mut region) = spec_and_region(&spec, &sets)?;
            if let Some(path) = formula {
                region.formula = formula_file(&path, &sets)?;
            }
            let smt_unsupported = matches!(
                corners::verify::smt_queries(&spec, &region),
                Err(corners::verify::VerifyError::Unsupported(_))
            );
            if certificate || (smt_unsupported && dir.is_none() && proofs.is_none()) {
                let opts = corners::verify::CertificateOptions {
                    window: window.map(|w| [w[0], w[1], w[2], w[3]]),
                    delta,
                    ..Default::default()
                };
                let cert =
                    corners::verify::certify(&spec, &region, &opts).map_err(|e| e.to_string())?;
                emit(None, &format!("{cert}\n"))?;
                return if cert.passed() {
                    Ok(())
                } else {
                    Err("not verified: the interval certificate does not hold".into())
                };
            }
            if let Some(dir) = proofs {
                return verify_proofs(&spec, &region, &dir, verify_timeout(timeout)?);
            }
            if let Some(dir) = dir {
                let queries =
                    corners::verify::smt_queries(&spec, &region).map_err(|e| e.to_string())?;
                for path in corners::verify::emit(&queries, &dir).map_err(|e| e.to_string())? {
                    println!("{}", path.display());
                }
                return Ok(());
            }
            let timeout = verify_timeout(timeout)?;
            // Exit 0 only when every query is proved; the report (standard output) says which
            // query was refuted or unknown, and why.
            let (text, proved, failures) = if solver == "all" {
                let r = corners::verify::verify_all(&spec, &region, timeout)
                    .map_err(|e| e.to_string())?;
                (r.to_string(), r.proved(), r.summary())
            } else {
                let solver: corners::verify::Solver = solver.parse()?;
                let r = corners::verify::verify(&spec, &region, solver, timeout)
                    .map_err(|e| e.to_string())?;
                (r.to_string(), r.proved(), r.failures())
            };
            emit(None, &format!("{text}\n"))?;
            if proved {
                Ok(())
            } else {
                Err(format!("not verified: {}", failures.join("; ")))
            }
        }
        Command::Plan { plan, json } => {
            let text = std::fs::read_to_string(&plan)
                .map_err(|e| format!("cannot read {}: {e}", plan.display()))?;
            let base = plan.parent().unwrap_or(std::path::Path::new("."));
            let report = corners::plan::run_plan_in(&text, base)
                .map_err(|e| format!("{}: {e}", plan.display()))?;
            let out = if json {
                report.to_json()
            } else {
                report.to_string()
            };
            emit(None, &format!("{}\n", out.trim_end()))
        }
        Command::Call { list: true } => emit(None, &corners::call::list()),
        Command::Call { list: false } => {
            let stdin = std::io::stdin();
            let stdout = std::io::stdout();
            corners::call::run(stdin.lock(), stdout.lock()).map_err(|e| e.to_string())
        }
    }
}

fn region(
    path: &Path,
    sets: &[String],
    format: Format,
    stats: bool,
    standalone: bool,
    output: Option<&Path>,
) -> Result<(), String> {
    let sets = parse_sets(sets)?;
    corners::render::check_options(format, standalone)?;
    if format == Format::Spec {
        // The spec alone: no need to generate.
        return emit(output, &format!("{}", read_spec(path, &sets)?));
    }
    let loaded = load(path, &sets)?;
    let text = render(&loaded, path, format, standalone)?;
    if stats {
        if let Loaded::Spec { region, .. } = &loaded {
            let s = region.stats;
            eprintln!(
                "pieces: {}\ntransition points: {}\nclauses: {}\natoms: {}\ncases: {}",
                s.pieces, s.transition_points, s.clauses, s.atoms, s.cases
            );
        } else {
            eprintln!("atoms: {}", loaded.formula().atom_count());
        }
    }
    emit(output, &text)
}

/// The formula of a JSON formula file (`verify --formula`), instantiated with the `--set`
/// values of the parameters it has, with no parameter left.
fn formula_file(path: &Path, sets: &[String]) -> Result<corners::expr::Formula, String> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let file: corners::load::FormulaFile = serde_json::from_str(&text)
        .map_err(|e| format!("{}: not a corners formula: {e}", path.display()))?;
    let mut formula = file.formula;
    let mut unset = Vec::new();
    let sets = parse_sets(sets)?;
    for p in &file.params {
        match sets.iter().find(|(n, _)| n == p) {
            Some((_, v)) => formula = formula.subs(p, v).simplify(),
            None => unset.push(p.clone()),
        }
    }
    if !unset.is_empty() {
        return Err(format!(
            "{}: unset parameters: {} (use --set NAME=VALUE)",
            path.display(),
            unset.join(", ")
        ));
    }
    Ok(formula)
}

/// `--timeout` seconds as a `Duration`: positive, finite, at most 1000000 (11.6 days).
/// `verify --proofs DIR`: the queries, z3's proofs and the index; exit 0 only when every
/// query is proved.
fn verify_proofs(
    spec: &corners::lang::Spec,
    region: &corners::region::Region,
    dir: &std::path::Path,
    timeout: std::time::Duration,
) -> Result<(), String> {
    let queries = corners::verify::smt_queries(spec, region).map_err(|e| e.to_string())?;
    let entries =
        corners::verify::write_proofs(&queries, dir, timeout).map_err(|e| e.to_string())?;
    let mut failed = Vec::new();
    for e in &entries {
        println!(
            "{}: {} ({}, {}): {}{}",
            e.query,
            e.verdict,
            e.kind.name(),
            e.case,
            e.solver,
            e.proof
                .as_ref()
                .map_or(String::new(), |p| format!(", proof {p}"))
        );
        if e.proof.is_none() {
            failed.push(format!("{} {}", e.query, e.verdict));
        }
    }
    println!("index: {}", dir.join("index.tsv").display());
    if failed.is_empty() {
        Ok(())
    } else {
        Err(format!("not proved: {}", failed.join("; ")))
    }
}

fn verify_timeout(seconds: f64) -> Result<std::time::Duration, String> {
    const MAX: f64 = 1e6;
    if !(seconds.is_finite() && seconds > 0.0 && seconds <= MAX) {
        return Err(format!(
            "--timeout {seconds}: expected a positive number of seconds, at most {MAX}"
        ));
    }
    Ok(std::time::Duration::from_secs_f64(seconds))
}

/// A spec with its region (subcommands that need the trajectory; a JSON formula through the
/// spec it embeds).
fn spec_and_region(
    path: &Path,
    sets: &[String],
) -> Result<(corners::lang::Spec, corners::region::Region), String> {
    // A JSON formula is read back through the spec it embeds (`region --format json`).
    corners::load::load_spec(path, &parse_sets(sets)?)
}

/// The text of `path` when it is a plan: a `.json` file whose object has `legs` or
/// `waypoints` (a formula file has neither).
fn plan_text(path: &Path) -> Result<Option<String>, String> {
    if path
        .extension()
        .is_none_or(|e| !e.eq_ignore_ascii_case("json"))
    {
        return Ok(None);
    }
    let text = std::fs::read_to_string(path)
        .map_err(|e| format!("cannot read {}: {e}", path.display()))?;
    let is_plan = serde_json::from_str::<serde_json::Value>(&text)
        .ok()
        .and_then(|v| {
            v.as_object()
                .map(|m| m.contains_key("legs") || m.contains_key("waypoints"))
        })
        .unwrap_or(false);
    Ok(is_plan.then_some(text))
}

/// `corners plot PLAN.json`: the plan checked as `corners plan` does, then drawn.
fn plot_plan(
    path: &Path,
    text: &str,
    output: &Path,
    at: Option<f64>,
    window: Option<[f64; 4]>,
) -> Result<(), String> {
    if at.is_some_and(|t| !t.is_finite()) {
        return Err("--at: expected a finite time".to_string());
    }
    let base = path.parent().unwrap_or(Path::new("."));
    let located = |e: corners::plan::PlanError| format!("{}: {e}", path.display());
    let (mission, conflicts) = corners::plan::mission_or_plan(text, base).map_err(located)?;
    let title = path.display().to_string();
    corners::plot::plot_mission(&mission, &conflicts, &title, output, at, window)
        .map_err(|e| e.to_string())
}

fn emit(output: Option<&Path>, text: &str) -> Result<(), String> {
    match output {
        Some(path) => {
            std::fs::write(path, text).map_err(|e| format!("cannot write {}: {e}", path.display()))
        }
        None => {
            let mut out = std::io::stdout().lock();
            out.write_all(text.as_bytes()).map_err(|e| e.to_string())
        }
    }
}

fn check(
    path: &Path,
    sets: &[String],
    points: Option<&Path>,
    conservative: bool,
) -> Result<(), String> {
    let sets = parse_sets(sets)?;
    let loaded = load(path, &sets)?;
    if !loaded.params().is_empty() {
        return Err(format!(
            "{}: unset parameters: {} (use --set NAME=VALUE)",
            path.display(),
            loaded.params().join(", ")
        ));
    }
    // The compiled program: the tree walk's verdicts, 7-31x faster (see BENCHMARKS.md).
    let compiled = corners::compile::compile(loaded.formula(), &[])
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let program = compiled
        .program()
        .map_err(|e| format!("{}: {e}", path.display()))?;
    let mut scratch = vec![0.0; program.n_regs()];
    let mut regs = vec![corners::detect::program::Enclosure::UNWRITTEN; program.n_regs()];
    let mut reach = vec![false; program.conservative_reach_len()];
    let reader: Box<dyn BufRead> = match points {
        Some(p) => Box::new(std::io::BufReader::new(
            std::fs::File::open(p).map_err(|e| format!("cannot read {}: {e}", p.display()))?,
        )),
        None => Box::new(std::io::stdin().lock()),
    };
    let source = points.map_or("<stdin>".to_string(), |p| p.display().to_string());
    let mut out = std::io::BufWriter::new(std::io::stdout().lock());
    for (n, line) in reader.lines().enumerate() {
        let line = line.map_err(|e| e.to_string())?;
        let body = line.split('#').next().unwrap_or("").trim();
        if body.is_empty() {
            continue;
        }
        let (x, y) = parse_point(body).ok_or_else(|| {
            format!(
                "{source}:{}: expected a point `x y` or `x,y` of two finite numbers, got {body:?}",
                n + 1
            )
        })?;
        let verdict = if conservative {
            program.eval_conservative(&[], x, y, &mut regs, &mut reach)
        } else {
            program.eval(&[], x, y, &mut scratch)
        };
        let verdict = verdict.map_err(|e| format!("{source}:{}: {e}", n + 1))?;
        writeln!(out, "{}", if verdict { "unsafe" } else { "safe" }).map_err(|e| e.to_string())?;
    }
    out.flush().map_err(|e| e.to_string())
}

/// `x y` or `x,y` with finite numbers.
fn parse_point(s: &str) -> Option<(f64, f64)> {
    let mut it = s
        .split(|c: char| c == ',' || c.is_whitespace())
        .filter(|t| !t.is_empty());
    let x: f64 = it.next()?.parse().ok()?;
    let y: f64 = it.next()?.parse().ok()?;
    (it.next().is_none() && x.is_finite() && y.is_finite()).then_some((x, y))
}
