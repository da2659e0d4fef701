//! ns per call of the runtime detectors on regular polygons of 4, 16 and 64 vertices (a
//! 2 km weather cell, an aircraft at 200 m/s, SI units), against a brute-force baseline in the
//! same run (time stepping at 1 s with an even-odd test).

// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use corners_detect::*;
use criterion::{black_box, criterion_group, criterion_main, BenchmarkId, Criterion};
use std::f64::consts::PI;

fn regular(n: usize, r: f64) -> Vec<Vect2> {
    (0..n)
        .map(|i| {
            let a = 2.0 * PI * i as f64 / n as f64;
            Vect2::new(r * a.cos(), r * a.sin())
        })
        .collect()
}

/// Vertex velocities: a common drift plus a slow expansion (warping).
fn warping(poly: &[Vect2]) -> Vec<Vect2> {
    poly.iter()
        .map(|p| Vect2::new(10.0 + 0.002 * p.x, 0.002 * p.y))
        .collect()
}

const T: f64 = 120.0;
const BUFF: f64 = 0.1;
const F: f64 = 1e-3;

/// The brute-force baseline: step the point and the polygon by 1 s.
fn brute_3d(poly: &[Vect2], vels: &[Vect2], s: Vect2, v: Vect2) -> bool {
    let n = poly.len();
    (0..=T as usize).any(|k| {
        let t = k as f64;
        let p = s.linear(v, t);
        let mut c = false;
        for i in 0..n {
            let a = poly[i].linear(vels[i], t);
            let b = poly[(i + 1) % n].linear(vels[(i + 1) % n], t);
            if (a.y > p.y) != (b.y > p.y) && a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y) > p.x {
                c = !c;
            }
        }
        c
    })
}

fn bench(c: &mut Criterion) {
    // Passing 50 m south of the cell's circumcircle: no conflict, so every edge is examined.
    let s = Vect2::new(-20_000.0, -1050.0);
    let v = Vect2::new(200.0, 0.0);
    let mut g = c.benchmark_group("detectors");
    for n in [4usize, 16, 64] {
        let poly = regular(n, 1000.0);
        let same = vec![Vect2::new(10.0, 0.0); n];
        let warp = warping(&poly);
        let inside = Vect2::new(1.0, 2.0);
        g.bench_with_input(BenchmarkId::new("definitely_outside", n), &n, |b, _| {
            b.iter(|| definitely_outside(black_box(&poly), black_box(inside), BUFF))
        });
        g.bench_with_input(BenchmarkId::new("detect_same_2d", n), &n, |b, _| {
            b.iter(|| detect_same_2d(T, black_box(s), v, black_box(&poly), same[0], BUFF))
        });
        g.bench_with_input(BenchmarkId::new("detect_diff_2d", n), &n, |b, _| {
            b.iter(|| detect_diff_2d(T, black_box(s), v, black_box(&poly), &warp, F, BUFF))
        });
        for (kind, vels) in [("same", &same), ("warping", &warp)] {
            g.bench_with_input(
                BenchmarkId::new(format!("detect_3d/{kind}/checked"), n),
                &n,
                |b, _| {
                    b.iter(|| {
                        detect_3d(
                            T,
                            black_box(s),
                            v,
                            3000.0,
                            0.0,
                            black_box(&poly),
                            vels,
                            0.0,
                            10_000.0,
                            0.0,
                            BUFF,
                            F,
                        )
                    })
                },
            );
            let p3 = Polygon3d::new(&poly, vels, 0.0, 10_000.0, 0.0, BUFF, F, T).unwrap();
            g.bench_with_input(
                BenchmarkId::new(format!("detect_3d/{kind}/prepared"), n),
                &n,
                |b, _| b.iter(|| p3.detect_3d(T, black_box(s), v, 3000.0, 0.0)),
            );
            // Through the cell: entry and exit.
            let s2 = Vect2::new(-2000.0, 100.0);
            g.bench_with_input(
                BenchmarkId::new(format!("conflict_intervals/{kind}/prepared"), n),
                &n,
                |b, _| b.iter(|| p3.conflict_intervals::<8>(T, black_box(s2), v, 3000.0, 0.0)),
            );
            g.bench_with_input(
                BenchmarkId::new(format!("brute_force_1s/{kind}"), n),
                &n,
                |b, _| b.iter(|| brute_3d(black_box(&poly), vels, black_box(s), v)),
            );
        }
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default().warm_up_time(std::time::Duration::from_millis(300)).measurement_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
