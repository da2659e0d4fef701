//! Region evaluation: nanoseconds per point of the tree walk `Formula::eval` (the baseline)
//! against the compiled register program (`corners::compile` -> `detect::program`), on the
//! generated regions of figure1, uav, dubins and acasx.
//!
//! Each iteration classifies the same 1024 points: uniform in the bounding box of the unsafe
//! region enlarged by 30 % (about half unsafe), so both short-circuit exits are exercised.
//!
//! The group `region_modes` compares, on uav and dubins, plain evaluation (`program`) with
//! conservative evaluation (`Program::eval_conservative`, outward-rounded enclosures) and
//! batch evaluation (`Program::eval_batch`, 64 points per pass), on the same points.
//!
//! The group `batch_vs_export` times, on the same points near the uav region (three sets,
//! see `Uav`; issue 12: the batch path at most 3 times the export per point), scalar `Program::eval`,
//! `Program::eval_batch`, `Program::eval_batch_par` (rayon's global pool) and the build-time
//! Rust export's `uav::is_unsafe` (`corners-codegen-example`).
//!
//!     cargo bench --bench region_eval
//!
//! With `CORNERS_PROFILE=MODE` (`scalar`, `batch` or `export`, then optionally `/SET`)
//! the binary instead runs that mode 10 times over a `batch_vs_export` point set in
//! `profiled_MODE`, for instruction counts:
//!
//!     valgrind --tool=callgrind --collect-atstart=no --toggle-collect='region_eval::profiled_*' \
//!         target/release/deps/region_eval-HASH

// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use corners::compile::compile;
use corners::detect::program::Program;
use corners::expr::Formula;
use criterion::{black_box, criterion_group, BenchmarkId, Criterion, Throughput};

const EXAMPLES: [&str; 4] = ["figure1", "uav", "dubins", "acasx"];
const POINTS: usize = 1024;

fn formula(name: &str) -> Formula {
    let path = format!("{}/../examples/{name}.corners", env!("CARGO_MANIFEST_DIR"));
    let src = std::fs::read_to_string(&path).unwrap();
    let spec = corners::lang::parse(&src, &path).unwrap();
    corners::region::generate(&spec).unwrap().formula
}

fn tree(f: &Formula, x: f64, y: f64) -> bool {
    f.eval(&[("xo", x), ("yo", y)]).unwrap_or(true)
}

/// [`POINTS`] deterministic points around the unsafe region.
fn points(f: &Formula) -> Vec<(f64, f64)> {
    points_n(f, POINTS)
}

/// `n` deterministic points uniform around the unsafe region (splitmix64).
fn points_n(f: &Formula, n: usize) -> Vec<(f64, f64)> {
    let mut uniform = splitmix();
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for _ in 0..20_000 {
        let (x, y) = (uniform(-40.0, 40.0), uniform(-40.0, 40.0));
        if tree(f, x, y) {
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
        }
    }
    let (dx, dy) = (0.3 * (x1 - x0), 0.3 * (y1 - y0));
    (0..n)
        .map(|_| (uniform(x0 - dx, x1 + dx), uniform(y0 - dy, y1 + dy)))
        .collect()
}

/// A deterministic stream of numbers uniform in `[lo, hi)` (splitmix64).
fn splitmix() -> impl FnMut(f64, f64) -> f64 {
    let mut state = 0x5eed_u64;
    move |lo: f64, hi: f64| {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        lo + (hi - lo) * (((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// Plain evaluation of the register program at every point: how many are unsafe (an
/// evaluation error counts as unsafe).
fn plain_unsafe(program: &Program<'_>, pts: &[(f64, f64)], scratch: &mut [f64]) -> usize {
    let mut n = 0usize;
    for &(x, y) in pts {
        let v = program.eval(&[], black_box(x), black_box(y), scratch);
        n += v.unwrap_or(true) as usize;
    }
    n
}

fn region_eval(c: &mut Criterion) {
    let mut group = c.benchmark_group("region_eval");
    group.throughput(Throughput::Elements(POINTS as u64));
    for name in EXAMPLES {
        let f = formula(name);
        let pts = points(&f);
        let compiled = compile(&f, &[]).unwrap();
        let program = compiled.program().unwrap();
        let mut scratch = vec![0.0; program.n_regs()];
        let unsafe_count = pts.iter().filter(|&&(x, y)| tree(&f, x, y)).count();
        eprintln!(
            "{name}: {} instructions, {} registers, {} constants; {unsafe_count}/{POINTS} points unsafe",
            compiled.code.len(),
            compiled.n_regs,
            compiled.consts.len()
        );
        group.bench_function(BenchmarkId::new("tree_walk", name), |b| {
            b.iter(|| {
                let mut n = 0usize;
                for &(x, y) in &pts {
                    n += tree(&f, black_box(x), black_box(y)) as usize;
                }
                n
            })
        });
        group.bench_function(BenchmarkId::new("program", name), |b| {
            b.iter(|| plain_unsafe(&program, &pts, &mut scratch))
        });
    }
    group.finish();
}

fn region_modes(c: &mut Criterion) {
    use corners::detect::program::{Enclosure, Lanes, LANES};
    let mut group = c.benchmark_group("region_modes");
    group.throughput(Throughput::Elements(POINTS as u64));
    for name in ["uav", "dubins"] {
        let f = formula(name);
        let pts = points(&f);
        let (xs, ys): (Vec<f64>, Vec<f64>) = pts.iter().copied().unzip();
        let compiled = compile(&f, &[]).unwrap();
        let program = compiled.program().unwrap();
        let mut scratch = vec![0.0; program.n_regs()];
        let mut regs = vec![Enclosure::UNWRITTEN; program.n_regs()];
        let mut reach = vec![false; program.conservative_reach_len()];
        let mut lanes: Vec<Lanes> = vec![[0.0; LANES]; program.n_regs()];
        let mut masks = vec![0u64; program.batch_reach_len()];
        let mut out = vec![false; POINTS];
        group.bench_function(BenchmarkId::new("program", name), |b| {
            b.iter(|| plain_unsafe(&program, &pts, &mut scratch))
        });
        group.bench_function(BenchmarkId::new("conservative", name), |b| {
            b.iter(|| {
                let mut n = 0usize;
                for &(x, y) in &pts {
                    let v = program.eval_conservative(
                        &[],
                        black_box(x),
                        black_box(y),
                        &mut regs,
                        &mut reach,
                    );
                    n += v.unwrap_or(true) as usize;
                }
                n
            })
        });
        group.bench_function(BenchmarkId::new("batch", name), |b| {
            b.iter(|| {
                program
                    .eval_batch(&[], black_box(&xs), &ys, &mut out, &mut lanes, &mut masks)
                    .unwrap();
                out.iter().filter(|&&v| v).count()
            })
        });
    }
    group.finish();
}

/// Points of `batch_vs_export`: 16 rayon tasks of `PAR_CHUNK`.
const MANY: usize = 16 * corners::detect::program::PAR_CHUNK;

/// The uav region's program and the two `batch_vs_export` point sets: `around`, uniform in
/// the region's bounding box enlarged by 30 % (as `region_eval`), and `eq15_box`, uniform in
/// the box of `eq15`'s `uav_export_modes` (-10..25 x -5..20, another random sequence), where
/// most points are decided by the first comparisons; and `eq15_box_1024`, its first 1024
/// points (as many as `eq15` takes: repeated every iteration, a sequence short enough for the
/// branch predictor to learn much of it, which favours the export's branches). The scalar
/// verdicts are checked against the export's at every point.
struct Uav {
    compiled: corners::compile::CompiledRegion,
    sets: [(&'static str, Vec<f64>, Vec<f64>); 3],
}

impl Uav {
    fn new() -> Self {
        let f = formula("uav");
        let (xs, ys): (Vec<f64>, Vec<f64>) = points_n(&f, MANY).into_iter().unzip();
        let mut uniform = splitmix();
        let (bx, by): (Vec<f64>, Vec<f64>) = (0..MANY)
            .map(|_| (uniform(-10.0, 25.0), uniform(-5.0, 20.0)))
            .unzip();
        let compiled = compile(&f, &[]).unwrap();
        let uav = Uav {
            compiled,
            sets: [
                ("around", xs, ys),
                ("eq15_box_1024", bx[..1024].to_vec(), by[..1024].to_vec()),
                ("eq15_box", bx, by),
            ],
        };
        let program = uav.program();
        let mut scratch = vec![0.0; program.n_regs()];
        for (_, xs, ys) in &uav.sets {
            for (&x, &y) in xs.iter().zip(ys) {
                let v = program.eval(&[], x, y, &mut scratch);
                assert_eq!(
                    v,
                    Ok(uav::is_unsafe(x, y)),
                    "program and export at ({x}, {y})"
                );
            }
        }
        uav
    }

    fn program(&self) -> Program<'_> {
        self.compiled.program().unwrap()
    }
}

use corners_codegen_example::uav;

/// The scratch of `eval_batch`.
fn batch_scratch(p: &Program<'_>) -> (Vec<corners::detect::program::Lanes>, Vec<u64>) {
    use corners::detect::program::LANES;
    (
        vec![[0.0; LANES]; p.n_regs()],
        vec![0u64; p.batch_reach_len()],
    )
}

/// Unsafe points by scalar `eval`.
fn scalar_count(p: &Program<'_>, xs: &[f64], ys: &[f64], scratch: &mut [f64]) -> usize {
    let mut n = 0usize;
    for (&x, &y) in xs.iter().zip(ys) {
        n += p
            .eval(&[], black_box(x), black_box(y), scratch)
            .unwrap_or(true) as usize;
    }
    n
}

/// Unsafe points by `eval_batch`.
fn batch_count(
    p: &Program<'_>,
    xs: &[f64],
    ys: &[f64],
    out: &mut [bool],
    (lanes, masks): &mut (Vec<corners::detect::program::Lanes>, Vec<u64>),
) -> usize {
    p.eval_batch(&[], black_box(xs), ys, out, lanes, masks)
        .unwrap();
    out.iter().filter(|&&v| v).count()
}

/// Unsafe points by the export.
fn export_count(xs: &[f64], ys: &[f64]) -> usize {
    xs.iter()
        .zip(ys)
        .filter(|&(&x, &y)| uav::is_unsafe(black_box(x), black_box(y)))
        .count()
}

fn batch_vs_export(c: &mut Criterion) {
    let uav = Uav::new();
    let p = uav.program();
    let mut scratch = vec![0.0; p.n_regs()];
    let mut batch = batch_scratch(&p);
    let mut out = vec![false; MANY];
    eprintln!(
        "batch_vs_export: uav, {} instructions, {} threads in rayon's pool",
        uav.compiled.code.len(),
        rayon_threads()
    );
    let mut group = c.benchmark_group("batch_vs_export");
    for (set, xs, ys) in &uav.sets {
        let (xs, ys) = (&xs[..], &ys[..]);
        let out = &mut out[..xs.len()];
        group.throughput(Throughput::Elements(xs.len() as u64));
        eprintln!(
            "batch_vs_export/{set}: {} of {} points unsafe",
            export_count(xs, ys),
            xs.len()
        );
        group.bench_function(BenchmarkId::new("eval", set), |b| {
            b.iter(|| scalar_count(&p, xs, ys, &mut scratch))
        });
        group.bench_function(BenchmarkId::new("eval_batch", set), |b| {
            b.iter(|| batch_count(&p, xs, ys, out, &mut batch))
        });
        group.bench_function(BenchmarkId::new("eval_batch_par", set), |b| {
            b.iter(|| {
                p.eval_batch_par(&[], black_box(xs), ys, out).unwrap();
                out.iter().filter(|&&v| v).count()
            })
        });
        group.bench_function(BenchmarkId::new("export_is_unsafe", set), |b| {
            b.iter(|| export_count(xs, ys))
        });
    }
    group.finish();
}

/// The threads `eval_batch_par` spreads over: rayon's global pool (`RAYON_NUM_THREADS`,
/// default one per core).
fn rayon_threads() -> usize {
    std::env::var("RAYON_NUM_THREADS")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or_else(|| std::thread::available_parallelism().map_or(1, usize::from))
}

#[inline(never)]
fn profiled_scalar(p: &Program<'_>, xs: &[f64], ys: &[f64]) -> usize {
    let mut scratch = vec![0.0; p.n_regs()];
    (0..10).map(|_| scalar_count(p, xs, ys, &mut scratch)).sum()
}

#[inline(never)]
fn profiled_batch(p: &Program<'_>, xs: &[f64], ys: &[f64]) -> usize {
    let (mut scratch, mut out) = (batch_scratch(p), vec![false; xs.len()]);
    (0..10)
        .map(|_| batch_count(p, xs, ys, &mut out, &mut scratch))
        .sum()
}

#[inline(never)]
fn profiled_export(xs: &[f64], ys: &[f64]) -> usize {
    (0..10).map(|_| export_count(xs, ys)).sum()
}

/// `CORNERS_PROFILE=MODE` or `MODE/SET`: one mode, 10 passes over a `batch_vs_export` point
/// set (`around` unless `SET` names another).
fn profile(mode: &str) {
    let uav = Uav::new();
    let p = uav.program();
    let (mode, set) = mode.split_once('/').unwrap_or((mode, "around"));
    let Some((_, xs, ys)) = uav.sets.iter().find(|s| s.0 == set) else {
        panic!("CORNERS_PROFILE: no point set {set:?}")
    };
    let n = match mode {
        "scalar" => profiled_scalar(&p, xs, ys),
        "batch" => profiled_batch(&p, xs, ys),
        "export" => profiled_export(xs, ys),
        _ => panic!("CORNERS_PROFILE: scalar, batch or export, not {mode:?}"),
    };
    eprintln!(
        "{mode}/{set}: {n} unsafe verdicts in 10 passes over {} points",
        xs.len()
    );
}

criterion_group!(benches, region_eval, region_modes, batch_vs_export);

fn main() {
    if let Ok(mode) = std::env::var("CORNERS_PROFILE") {
        return profile(&mode);
    }
    benches();
    Criterion::default().configure_from_args().final_summary();
}
