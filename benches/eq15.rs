//! The generated Rust export of Figure 1 against the paper's Eq. 15 written by hand (issue #5:
//! at most 1.5 times the hand-written cost), on the same points in one run.

// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use corners_codegen_example::{eq15, figure1};
use criterion::{black_box, criterion_group, criterion_main, Criterion};

/// 1024 points in the box around Figure 1's region, a fixed sequence.
fn points() -> Vec<(f64, f64)> {
    let mut s = 0x2545_f491_4f6c_dd1d_u64;
    let mut next = move || {
        s ^= s << 13;
        s ^= s >> 7;
        s ^= s << 17;
        (s >> 11) as f64 / (1u64 << 53) as f64
    };
    (0..1024)
        .map(|_| (-4.0 + 20.0 * next(), -14.0 + 18.0 * next()))
        .collect()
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
}

criterion_group!(benches, bench);
criterion_main!(benches);
