//! The mission checker (`corners_detect::checker::Checker::check`) on issue 12's Done-when
//! mission: 20 legs, 5 of them manoeuvres (the papers' UAV turn, a Dubins path and the ACAS X
//! climb, compiled from `examples/missions/*.corners` as `corners plan` compiles them), among
//! 50 warping cells of 16 vertices and 1,000 ground obstacles (masts, and every 20th a
//! building). Target: under 2 ms per whole check.
//!
//! `check/broad_phase` is the checker as shipped; `check/narrow_only` the same mission with the
//! broad phase off (every pair through the detectors or the region), the baseline.
//! `load/exact_*` is the plan-load cost of refining one (manoeuvre, building) pair that the box
//! test reports (`corners::plan::exact::exact_verdict`: generate, compile and evaluate the
//! region with the building's own shape), once per such pair, outside the checking loop.
//!
//!     cargo bench -p corners-benches --bench checker

// criterion_group! defines an undocumented public function.
#![allow(missing_docs)]

use corners::detect::checker::{
    Bounded, Cell, Checker, Leg, Manoeuvre, Obstacle, Placement, Plane, Region, Scratch,
    StraightLeg, Target, Vehicle,
};
use corners::detect::program::Enclosure;
use corners::detect::Vect2;
use corners::plan::exact::exact_verdict;
use corners::plan::regions::ManoeuvreRegions;
use criterion::{black_box, criterion_group, criterion_main, Criterion};
use nalgebra::{Point2, Point3};
use std::f64::consts::PI;

/// Deterministic uniform numbers (splitmix64).
struct Rng(u64);

impl Rng {
    fn uniform(&mut self, lo: f64, hi: f64) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        lo + (hi - lo) * (((z ^ (z >> 31)) >> 11) as f64 / (1u64 << 53) as f64)
    }
}

/// A manoeuvre spec of `examples/missions/`, with its `--set` values, and its regions compiled.
fn regions(file: &str, sets: &[&str]) -> (corners::lang::Spec, ManoeuvreRegions) {
    let path = std::path::PathBuf::from(format!(
        "{}/../examples/missions/{file}",
        env!("CARGO_MANIFEST_DIR")
    ));
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let sets = corners::load::parse_sets(&sets).unwrap();
    let spec = corners::load::read_spec(&path, &sets).unwrap();
    let r = ManoeuvreRegions::new(&spec).unwrap();
    (spec, r)
}

const ALT: f64 = 1500.0;

fn bench_checker(c: &mut Criterion) {
    let dubins_sets = ["R=800", "theta=pi/3", "p=300", "b=100", "w=40", "h=20"];
    let compiled = [
        regions("uav_turn.corners", &[]),
        regions("dubins_path.corners", &dubins_sets),
        regions("acasx_climb.corners", &[]),
    ];
    let programs: Vec<_> = compiled
        .iter()
        .map(|(_, r)| (r.point.program().unwrap(), r.area.program().unwrap()))
        .collect();
    let bounded: Vec<Bounded> = compiled
        .iter()
        .zip(&programs)
        .map(|((_, r), (p, _))| Bounded {
            region: p as &dyn Region,
            rect: r.rect.expect("bounded manoeuvres"),
        })
        .collect();

    // 20 legs eastward: a take-off climb, straight legs of 60 s at about 100 m/s, and a
    // manoeuvre after every third straight leg (UAV turn, Dubins, ACAS X climb, UAV turn,
    // Dubins), the next leg starting past it; the last leg descends.
    let mut rng = Rng(0x00c0_ffee_0012);
    let mut legs = Vec::new();
    let (mut t, mut p) = (0.0, [0.0, 0.0, 0.0]);
    let kinds = [0usize, 1, 2, 0, 1];
    for i in 0..20 {
        if i % 4 == 3 {
            let kind = kinds[i / 4];
            let heading = rng.uniform(-0.3, 0.3);
            let place = match kind {
                2 => Placement::new(
                    Point2::new(p[0], p[1]),
                    heading,
                    Plane::Vertical {
                        z0: p[2],
                        half_width: 15.0,
                    },
                ),
                _ => Placement::new(
                    Point2::new(p[0], p[1]),
                    heading,
                    Plane::Horizontal {
                        z: [p[2] - 10.0, p[2] + 10.0],
                    },
                ),
            };
            let dt = 45.0;
            legs.push(Leg::Manoeuvre(Manoeuvre {
                t0: t,
                t1: t + dt,
                place,
                region: &bounded[kind] as &dyn Region,
                params: &[],
                area: Some(&programs[kind].1 as &dyn Region),
            }));
            t += dt;
            p = [p[0] + 2000.0, p[1] + rng.uniform(-500.0, 500.0), p[2]];
        } else {
            let z = match i {
                0 => ALT,
                19 => 0.0,
                _ => ALT + rng.uniform(-100.0, 100.0),
            };
            let q = [p[0] + 6000.0, p[1] + rng.uniform(-800.0, 800.0), z];
            legs.push(Leg::Straight(StraightLeg {
                t0: t,
                t1: t + 60.0,
                from: Point3::from(p),
                to: Point3::from(q),
            }));
            t += 60.0;
            p = q;
        }
    }
    let east = p[0];

    // 50 warping cells: regular 16-gons of radius 1.5-3 km drifting at 5-15 m/s and growing
    // by 0.05-0.1 %/s about their centres, from the ground to 6-9 km, around the route.
    let n = 16;
    let cell_data: Vec<(Vec<Vect2>, Vec<Vect2>, f64)> = (0..50)
        .map(|_| {
            let centre = [
                rng.uniform(-5000.0, east + 5000.0),
                rng.uniform(-20000.0, 20000.0),
            ];
            let r = rng.uniform(1500.0, 3000.0);
            let (a, s) = (rng.uniform(0.0, 2.0 * PI), rng.uniform(5.0, 15.0));
            let g = rng.uniform(0.0005, 0.001);
            let vs: Vec<Vect2> = (0..n)
                .map(|k| {
                    let th = 2.0 * PI * k as f64 / n as f64;
                    Vect2::new(centre[0] + r * th.cos(), centre[1] + r * th.sin())
                })
                .collect();
            let ws: Vec<Vect2> = vs
                .iter()
                .map(|v| {
                    Vect2::new(
                        s * a.cos() + g * (v.x - centre[0]),
                        s * a.sin() + g * (v.y - centre[1]),
                    )
                })
                .collect();
            (vs, ws, rng.uniform(6000.0, 9000.0))
        })
        .collect();
    let cells: Vec<Cell> = cell_data
        .iter()
        .map(|(vs, ws, top)| Cell {
            vertices: vs,
            velocities: ws,
            floor: 0.0,
            ceiling: *top,
            vertical_speed: 0.0,
            time: 0.0,
        })
        .collect();

    // 1,000 ground obstacles within 5 km of the route: masts up to 300 m, and every 20th a
    // building (a 20-80 m square, 10-60 m tall).
    let buildings: Vec<Vec<Vect2>> = (0..50)
        .map(|_| {
            let (x, y, s) = (
                rng.uniform(0.0, east),
                rng.uniform(-5000.0, 5000.0),
                rng.uniform(20.0, 80.0),
            );
            vec![
                Vect2::new(x, y),
                Vect2::new(x + s, y),
                Vect2::new(x + s, y + s),
                Vect2::new(x, y + s),
            ]
        })
        .collect();
    let obstacles: Vec<Obstacle> = (0..1000)
        .map(|i| {
            if i % 20 == 0 {
                Obstacle::Polygon {
                    vertices: &buildings[i / 20],
                    z: [0.0, rng.uniform(10.0, 60.0)],
                }
            } else {
                Obstacle::Point {
                    at: Point2::new(rng.uniform(0.0, east), rng.uniform(-5000.0, 5000.0)),
                    z: [0.0, rng.uniform(20.0, 300.0)],
                }
            }
        })
        .collect();

    let vehicle_poly =
        [[-15.0, -15.0], [15.0, -15.0], [15.0, 15.0], [-15.0, 15.0]].map(Vect2::from);
    let vehicle = Vehicle {
        polygon: &vehicle_poly,
        below: 5.0,
        above: 5.0,
    };
    let checker = Checker::new(&legs, &cells, &obstacles, vehicle, 0.1, 1e-3).unwrap();
    let mut narrow = checker;
    narrow.broad_phase = false;
    let len = checker.scratch_len();
    let (mut regs, mut reach) = (vec![Enclosure::UNWRITTEN; len.regs], vec![false; len.reach]);
    let mut scratch = Scratch {
        regs: &mut regs,
        reach: &mut reach,
    };
    let count = |ch: &Checker, scratch: &mut Scratch| {
        let mut n = 0usize;
        ch.check(scratch, |_| n += 1).unwrap();
        n
    };
    // The pairs `corners plan` would refine at load: a building against a horizontal manoeuvre.
    let mut refined = 0usize;
    checker
        .check(&mut scratch, |c| {
            let horizontal = matches!(&legs[c.leg], Leg::Manoeuvre(m) if matches!(m.place.plane, Plane::Horizontal { .. }));
            refined += usize::from(horizontal && matches!(c.target, Target::Obstacle(i) if i % 20 == 0));
        })
        .unwrap();
    eprintln!("{refined} (horizontal manoeuvre, building) conflicts to refine at load");
    eprintln!(
        "mission: {} legs, {} cells, {} obstacles; {} conflicts (broad phase), {} (narrow only)",
        legs.len(),
        cells.len(),
        obstacles.len(),
        count(&checker, &mut scratch),
        count(&narrow, &mut scratch)
    );
    let mut group = c.benchmark_group("check");
    group.bench_function("broad_phase", |b| {
        b.iter(|| count(black_box(&checker), &mut scratch))
    });
    group.sample_size(10);
    group.bench_function("narrow_only", |b| {
        b.iter(|| count(black_box(&narrow), &mut scratch))
    });
    group.finish();

    // One building (a 40 m square turned by 30 degrees, 630 m from the frame's origin, by the
    // UAV turn's arc) against a placed UAV turn and a placed Dubins path: the cost per refined
    // pair at plan load.
    let place = Placement::new(
        Point2::new(1000.0, -300.0),
        0.2,
        Plane::Horizontal { z: [0.0, 20.0] },
    );
    let building: Vec<Vect2> = (0..4)
        .map(|k| {
            let a = PI / 6.0 + PI / 2.0 * k as f64;
            let (u, v) = (600.0 + 28.3 * a.cos(), 200.0 + 28.3 * a.sin());
            let w = place.iso.transform_point(&Point2::new(u, v));
            Vect2::new(w.x, w.y)
        })
        .collect();
    let mut group = c.benchmark_group("load");
    group.sample_size(10);
    for (name, (spec, _)) in [
        ("exact_uav_turn", &compiled[0]),
        ("exact_dubins", &compiled[1]),
    ] {
        group.bench_function(name, |b| {
            b.iter(|| exact_verdict(black_box(spec), &place, &building, 0.0).unwrap())
        });
    }
    group.finish();
}

criterion_group!(benches, bench_checker);
criterion_main!(benches);
