//! Time of `corners::region::generate` on the rows of Table I of the active-corners paper
//! (Sec. VI-C) and on the other examples. Parsing and instantiation happen once, outside the
//! timed loop; only `generate(&spec)` is measured.
//!
//! Table I rows (group `table1`): "fully numeric" is the numeric example file, "fully symbolic"
//! the symbolic one; "numeric trajectory" instantiates the trajectory parameters of the
//! symbolic file and keeps the polygon symbolic, "numeric hexagon/rectangle" the reverse, with
//! the values of the numeric files (UAV: R = 10, theta = pi/3, r = 2; ACAS X: c = 1/4, b = 2,
//! w = 2, h = 1). Example files not in a row are in group `examples`; group `shapes` has
//! large numeric regular polygons (`regular(100, 1)`, `regular(1000, 1)` on `y = x^2`).
//!
//! Each row is first generated once in a child process (this executable with
//! `CORNERS_BENCH_PROBE=<row>`), which prints its time, stats and peak memory (VmHWM). A row
//! whose generation fails is not benchmarked: its error is printed (`FAILED ...`). A row with
//! no result within `CORNERS_BENCH_LIMIT` seconds (default 120) is killed and printed as
//! `DNF`. A row that takes over 10 s is timed once only unless `CORNERS_BENCH_LONG=1` asks
//! for a criterion measurement (10 samples). Symbolic rows use 10 flat samples.
//!
//!     cargo bench --bench generate

use corners::lang::{parse, parse_expr, Spec};
use corners::region::generate;
use criterion::{black_box, Criterion, SamplingMode};
use std::time::{Duration, Instant};

use Speed::{Fast, Slow};

/// How long one generation takes, which decides the criterion settings.
#[derive(Clone, Copy, PartialEq)]
enum Speed {
    /// Milliseconds or less.
    Fast,
    /// Up to a few seconds.
    Slow,
}

/// Parameters instantiated: (name, value).
type Sets = &'static [(&'static str, &'static str)];

/// A Table I row: name, example file, parameters instantiated, speed.
type Table1Row = (&'static str, &'static str, Sets, Speed);

/// A benchmarked row: group, name, example file (or spec text), parameters instantiated, speed.
type Row = (&'static str, &'static str, Source, Sets, Speed);

/// Where a row's spec comes from.
#[derive(Clone, Copy)]
enum Source {
    /// `examples/<name>.corners`.
    File(&'static str),
    /// The spec text itself.
    Text(&'static str),
}

const TABLE1: &[Table1Row] = &[
    ("uav/fully_numeric", "uav", &[], Fast),
    (
        "uav/numeric_trajectory",
        "uav_symbolic",
        &[("R", "10"), ("theta", "pi/3")],
        Slow,
    ),
    ("uav/numeric_hexagon", "uav_symbolic", &[("r", "2")], Slow),
    ("uav/fully_symbolic", "uav_symbolic", &[], Slow),
    ("dubins/fully_numeric", "dubins", &[], Fast),
    (
        "dubins/fully_symbolic_rectangle",
        "dubins_symbolic",
        &[],
        Slow,
    ),
    (
        "dubins/fully_symbolic_hexagon",
        "dubins_symbolic_hexagon",
        &[],
        Slow,
    ),
    ("acasx/fully_numeric", "acasx", &[], Fast),
    (
        "acasx/numeric_trajectory",
        "acasx_symbolic",
        &[("c", "1/4"), ("b", "2")],
        Fast,
    ),
    (
        "acasx/numeric_rectangle",
        "acasx_symbolic",
        &[("w", "2"), ("h", "1")],
        Fast,
    ),
    ("acasx/fully_symbolic", "acasx_symbolic", &[], Fast),
];

/// The example files not used by a Table I row.
const OTHERS: &[(&str, Speed)] = &[
    ("figure1", Fast),
    ("asymmetric", Fast),
    ("xofy", Fast),
    ("obstacle_area", Fast),
    ("transcendental", Slow),
    ("trig_symbolic", Slow),
    ("exp_symbolic", Slow),
    ("sine_squared", Slow),
    ("quartic_symbolic", Slow),
];

/// Large numeric regular polygons (issue 15, item 4): one notch relation per side at every
/// transition point, about 0.18 N notches of N sides on `y = x^2` over `[0, 1]`.
const SHAPES: &[(&str, &str, Speed)] = &[
    (
        "regular_100",
        "vehicle regular(100, 1)\ntrajectory\n    y = x^2 for 0 <= x <= 1\n",
        Slow,
    ),
    (
        "regular_1000",
        "vehicle regular(1000, 1)\ntrajectory\n    y = x^2 for 0 <= x <= 1\n",
        Slow,
    ),
];

fn load(source: Source, sets: &[(&str, &str)]) -> Spec {
    let (path, src) = match source {
        Source::File(file) => {
            let path = format!("{}/../examples/{file}.corners", env!("CARGO_MANIFEST_DIR"));
            let src = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
            (path, src)
        }
        Source::Text(text) => ("<bench>".to_string(), text.to_string()),
    };
    let spec = parse(&src, &path).unwrap_or_else(|e| panic!("{path}: {e}"));
    let sets: Vec<_> = sets
        .iter()
        .map(|(n, v)| (n.to_string(), parse_expr(v).expect("value")))
        .collect();
    spec.instantiate(&sets)
        .unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// Every row: group, name, example file, parameters instantiated, speed.
fn rows() -> Vec<Row> {
    let mut rows: Vec<_> = TABLE1
        .iter()
        .map(|&(name, file, sets, speed)| ("table1", name, Source::File(file), sets, speed))
        .collect();
    rows.extend(
        OTHERS
            .iter()
            .map(|&(file, speed)| ("examples", file, Source::File(file), &[][..], speed)),
    );
    rows.extend(
        SHAPES
            .iter()
            .map(|&(name, text, speed)| ("shapes", name, Source::Text(text), &[][..], speed)),
    );
    rows
}

/// The child process: generate row `index` once, print its time, stats and peak memory.
fn probe(index: usize) {
    let (group, name, source, sets, _) = rows()[index];
    let spec = load(source, sets);
    let start = Instant::now();
    let result = generate(&spec);
    let once = start.elapsed();
    // Peak resident set size of this process (parse, instantiate, one generation).
    let hwm = std::fs::read_to_string("/proc/self/status")
        .ok()
        .and_then(|s| {
            s.lines()
                .find(|l| l.starts_with("VmHWM"))
                .map(str::to_string)
        })
        .unwrap_or_default();
    match result {
        Ok(region) => {
            let s = region.stats;
            println!(
                "{group}/{name}: one run {once:.3?}; pieces {}, transition points {}, clauses {}, atoms {}, cases {}; {}",
                s.pieces, s.transition_points, s.clauses, s.atoms, s.cases,
                hwm.split_whitespace().collect::<Vec<_>>().join(" ")
            );
        }
        Err(e) => {
            println!("FAILED {group}/{name} after {once:.3?}: {e}");
            std::process::exit(2);
        }
    }
}

/// Run the probe of row `index` in a child process, killed after `limit`. The time of the
/// one run if it succeeded in time.
fn probe_in_child(index: usize, limit: Duration) -> Option<Duration> {
    let (group, name, ..) = rows()[index];
    let exe = std::env::current_exe().expect("current exe");
    let mut child = std::process::Command::new(exe)
        .env("CORNERS_BENCH_PROBE", index.to_string())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("spawn probe");
    let start = Instant::now();
    loop {
        if let Some(status) = child.try_wait().expect("wait probe") {
            let mut out = String::new();
            if let Some(mut o) = child.stdout.take() {
                std::io::Read::read_to_string(&mut o, &mut out).ok();
            }
            eprint!("{out}");
            // A generation error exits 2 and the row is skipped; a panic is the benchmark's
            // own bug (a missing example file, say) and fails the run.
            assert_ne!(
                status.code(),
                Some(101),
                "the probe of {group}/{name} panicked (see above)"
            );
            return status.success().then(|| start.elapsed());
        }
        if start.elapsed() > limit {
            child.kill().ok();
            child.wait().ok();
            eprintln!("DNF {group}/{name}: no result within {limit:?} (probe killed)");
            return None;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
}

fn bench(c: &mut Criterion, filter: Option<&str>) {
    let limit = Duration::from_secs(
        std::env::var("CORNERS_BENCH_LIMIT")
            .ok()
            .and_then(|s| s.parse().ok())
            .unwrap_or(120),
    );
    for (index, (group, name, source, sets, speed)) in rows().into_iter().enumerate() {
        let id = format!("{group}/{name}");
        if filter.is_some_and(|f| !id.contains(f)) {
            continue;
        }
        // One generation in a child first: a failure or a run past the limit is reported,
        // not benchmarked.
        let Some(once) = probe_in_child(index, limit) else {
            continue;
        };
        let long = std::env::var_os("CORNERS_BENCH_LONG").is_some();
        if once > Duration::from_secs(10) && !long {
            eprintln!("{id}: timed once only (CORNERS_BENCH_LONG=1 for criterion)");
            continue;
        }
        let spec = load(source, sets);
        let mut g = c.benchmark_group(group);
        if speed == Fast && once < Duration::from_millis(200) {
            g.warm_up_time(Duration::from_millis(500));
            g.measurement_time(Duration::from_secs(2));
        } else {
            g.sampling_mode(SamplingMode::Flat);
            g.sample_size(10);
            g.warm_up_time(Duration::from_millis(100));
            g.measurement_time(Duration::from_secs(1));
        }
        g.bench_function(name, |b| b.iter(|| generate(black_box(&spec))));
        g.finish();
    }
}

fn main() {
    if let Some(index) = std::env::var("CORNERS_BENCH_PROBE")
        .ok()
        .and_then(|s| s.parse().ok())
    {
        probe(index);
        return;
    }
    // `cargo bench --bench generate -- uav` runs the rows whose id contains `uav`.
    let filter = std::env::args().skip(1).find(|a| !a.starts_with('-'));
    let mut c = Criterion::default().configure_from_args();
    bench(&mut c, filter.as_deref());
    c.final_summary();
}
