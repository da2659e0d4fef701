//! The generated Rust export of Figure 1 against the paper's Eq. 15 written by hand (issue #5:
//! at most 1.5 times the hand-written cost), on the same points in one run; and the exports'
//! `is_unsafe_conservative` against their `is_unsafe` (issue 11: at most 3 times).

// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use corners_codegen_example::{eq15, figure1, transcendental, uav};
use criterion::{black_box, criterion_group, criterion_main, Criterion};

/// 1024 points in the box `[x0, x0 + w] x [y0, y0 + h]`, a fixed sequence.
fn points_in(x0: f64, w: f64, y0: f64, h: f64) -> Vec<(f64, f64)> {
    let mut s = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..1024)
        .map(|_| (x0 + w * next(), y0 + h * next()))
        .collect()
}

/// 1024 points in the box around Figure 1's region, a fixed sequence.
fn points() -> Vec<(f64, f64)> {
    points_in(-4.0, 20.0, -14.0, 18.0)
}

/// `is_unsafe` against `is_unsafe_conservative` of one export on the same points.
fn plain_vs_conservative(
    c: &mut Criterion,
    group: &str,
    pts: &[(f64, f64)],
    plain: impl Fn(f64, f64) -> bool,
    conservative: impl Fn(f64, f64) -> bool,
) {
    assert!(
        pts.iter().all(|&(x, y)| conservative(x, y) || !plain(x, y)),
        "{group}: conservative safe where plain is unsafe"
    );
    let mut g = c.benchmark_group(group);
    g.bench_function("is_unsafe", |b| {
        b.iter(|| {
            pts.iter()
                .filter(|&&(x, y)| plain(black_box(x), black_box(y)))
                .count()
        })
    });
    g.bench_function("is_unsafe_conservative", |b| {
        b.iter(|| {
            pts.iter()
                .filter(|&&(x, y)| conservative(black_box(x), black_box(y)))
                .count()
        })
    });
    g.finish();
}

fn bench(c: &mut Criterion) {
    let pts = points();
    assert!(
        pts.iter()
            .all(|&(x, y)| eq15(x, y) == figure1::is_unsafe(x, y)),
        "the generated region and Eq. 15 disagree"
    );
    let mut g = c.benchmark_group("figure1_1024_points");
    g.bench_function("eq15_by_hand", |b| {
        b.iter(|| {
            pts.iter()
                .filter(|&&(x, y)| eq15(black_box(x), black_box(y)))
                .count()
        })
    });
    g.bench_function("generated_export", |b| {
        b.iter(|| {
            pts.iter()
                .filter(|&&(x, y)| figure1::is_unsafe(black_box(x), black_box(y)))
                .count()
        })
    });
    g.finish();
    plain_vs_conservative(
        c,
        "figure1_export_modes",
        &pts,
        figure1::is_unsafe,
        figure1::is_unsafe_conservative,
    );
    plain_vs_conservative(
        c,
        "uav_export_modes",
        &points_in(-10.0, 35.0, -5.0, 25.0),
        uav::is_unsafe,
        uav::is_unsafe_conservative,
    );
    plain_vs_conservative(
        c,
        "transcendental_export_modes",
        &points_in(-2.0, 14.0, -4.0, 8.0),
        |x, y| transcendental::is_unsafe(2.0, x, y),
        |x, y| transcendental::is_unsafe_conservative(2.0, x, y),
    );
    // The parameter unknown to the compiler (read at run time, as from a mission file): neither
    // function can fold its parameter-only subexpressions (`acos`, `ln` of `a`) at the call.
    plain_vs_conservative(
        c,
        "transcendental_runtime_parameter_export_modes",
        &points_in(-2.0, 14.0, -4.0, 8.0),
        |x, y| transcendental::is_unsafe(black_box(2.0), x, y),
        |x, y| transcendental::is_unsafe_conservative(black_box(2.0), x, y),
    );
}

criterion_group!(benches, bench);
criterion_main!(benches);
