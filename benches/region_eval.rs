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
//!     cargo bench --bench region_eval

// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use corners::compile::compile;
use corners::detect::program::Program;
use corners::expr::Formula;
use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion, Throughput};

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

/// Deterministic points around the unsafe region (splitmix64).
fn points(f: &Formula) -> Vec<(f64, f64)> {
    let mut state = 0x5eed_u64;
    let mut uniform = |lo: f64, hi: f64| {
        state = state.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = state;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        lo + (hi - lo) * (((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64)
    };
    let (mut x0, mut x1, mut y0, mut y1) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for _ in 0..20_000 {
        let (x, y) = (uniform(-40.0, 40.0), uniform(-40.0, 40.0));
        if tree(f, x, y) {
            (x0, x1, y0, y1) = (x0.min(x), x1.max(x), y0.min(y), y1.max(y));
        }
    }
    let (dx, dy) = (0.3 * (x1 - x0), 0.3 * (y1 - y0));
    (0..POINTS)
        .map(|_| (uniform(x0 - dx, x1 + dx), uniform(y0 - dy, y1 + dy)))
        .collect()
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

criterion_group!(benches, region_eval, region_modes);
criterion_main!(benches);
