//! Buildings against placed manoeuvres, refined at load by the region generated with the
//! building's own shape (Appendix B, `corners::plan::exact`): a building whose bounding box
//! meets the manoeuvre's region but whose polygon does not is no longer reported; and random
//! convex buildings around random placed manoeuvres against brute force (the vehicle rectangle
//! stepped along the trajectory, polygon intersection decided in exact rational arithmetic;
//! placements up to 5,000 km out):
//! no missed conflict, and no reported one where the stepped clearance exceeds [`STEP_BOUND`].

use corners::detect::checker::{
    Checker, Leg, Manoeuvre, Obstacle, Placement, Plane, Region, Scratch, Vehicle,
};
use corners::detect::program::{Enclosure, Program};
use corners::detect::Vect2;
use corners::expr::Rational;
use corners::plan::exact::exact_verdict;
use nalgebra::Point2;
use num_traits::Zero;

use crate::checker::{convex_distance, rect_at, region, spec_of, TURNS, X_END};
use crate::rng::Rng;

/// Samples of the trajectory's `x` over `[0, X_END]` in the brute force.
const STEPS: usize = 3200;

/// What the stepping may overstate the clearance by: between two samples (0.25 apart in `x`)
/// the vehicle moves at most `|(1, f')| · 0.25 <= 1.7 · 0.25`, so every point of the path is
/// within half that of a sample; plus the f64 rounding of the brute force's own geometry.
const STEP_BOUND: f64 = 0.5 * 1.7 * X_END / STEPS as f64 + 1e-6;

/// The box verdict: the checker alone (the building's frame rectangle through the area region).
fn box_verdict(point: &Program, area: &Program, place: Placement, building: &[Vect2]) -> bool {
    let legs = [Leg::Manoeuvre(Manoeuvre {
        t0: 0.0,
        t1: 10.0,
        place,
        region: point as &dyn Region,
        params: &[],
        area: Some(area as &dyn Region),
    })];
    let obstacles = [Obstacle::Polygon {
        vertices: building,
        z: [0.0, 100.0],
    }];
    let checker = Checker::new(&legs, &[], &obstacles, Vehicle::POINT, 0.1, 1e-3).unwrap();
    let (mut regs, mut reach) = (vec![Enclosure::UNWRITTEN; 4096], vec![false; 8192]);
    let mut scratch = Scratch {
        regs: &mut regs,
        reach: &mut reach,
    };
    let mut hit = false;
    checker.check(&mut scratch, |_| hit = true).unwrap();
    hit
}

type Q2 = (Rational, Rational);

fn q2(p: [f64; 2]) -> Q2 {
    (
        Rational::from_float(p[0]).unwrap(),
        Rational::from_float(p[1]).unwrap(),
    )
}

/// Whether two closed convex counterclockwise polygons meet, exactly: no edge of either has
/// the other strictly on its outer side (separating axes of convex polygons).
fn convex_meet_exact(a: &[[f64; 2]], b: &[[f64; 2]]) -> bool {
    let (a, b): (Vec<Q2>, Vec<Q2>) = (
        a.iter().map(|&p| q2(p)).collect(),
        b.iter().map(|&p| q2(p)).collect(),
    );
    let cross =
        |o: &Q2, p: &Q2, q: &Q2| (&p.0 - &o.0) * (&q.1 - &o.1) - (&p.1 - &o.1) * (&q.0 - &o.0);
    let separates = |p: &[Q2], q: &[Q2]| {
        (0..p.len()).any(|i| {
            let (u, v) = (&p[i], &p[(i + 1) % p.len()]);
            q.iter().all(|w| cross(u, v, w) < Rational::zero())
        })
    };
    !separates(&a, &b) && !separates(&b, &a)
}

/// The least clearance between the vehicle rectangle, stepped along turn `turn` placed at `at`
/// with `heading`, and the convex building `poly` (world): 0 when they meet at a sample
/// (decided exactly where the f64 distance is within rounding of 0).
fn stepped_clearance(turn: usize, at: [f64; 2], heading: f64, poly: &[[f64; 2]]) -> f64 {
    let (c, s) = (heading.cos(), heading.sin());
    let mut least = f64::INFINITY;
    for i in 0..=STEPS {
        let x = X_END * i as f64 / STEPS as f64;
        let y = (TURNS[turn].f)(x);
        let p = [at[0] + c * x - s * y, at[1] + s * x + c * y];
        // The vehicle does not rotate on the manoeuvre: axis-aligned in the frame.
        let veh: Vec<[f64; 2]> = rect_at([0.0, 0.0])
            .iter()
            .map(|q| [p[0] + c * q[0] - s * q[1], p[1] + s * q[0] + c * q[1]])
            .collect();
        let d = convex_distance(&veh, poly);
        if d < 1e-6 && convex_meet_exact(&veh, poly) {
            return 0.0;
        }
        least = least.min(d.max(1e-12));
    }
    least
}

/// A random convex building: `n` points of an ellipse (semi-axes `r`, `r·aspect`, turned by
/// `phi`) about `centre`, counterclockwise.
fn random_building(rng: &mut Rng, centre: [f64; 2]) -> Vec<[f64; 2]> {
    let n = rng.below(4) as usize + 3;
    let r = rng.uniform(10.0, 150.0);
    let aspect = rng.uniform(0.03, 1.0);
    let (phi, phase) = (rng.uniform(0.0, 6.3), rng.uniform(0.0, 6.3));
    (0..n)
        .map(|k| {
            let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
            let (u, v) = (r * a.cos(), r * aspect * a.sin());
            [
                centre[0] + u * phi.cos() - v * phi.sin(),
                centre[1] + u * phi.sin() + v * phi.cos(),
            ]
        })
        .collect()
}

#[test]
fn random_buildings_around_placed_manoeuvres_brute_force() {
    let point: Vec<_> = TURNS.iter().map(|t| region(t.spec, false)).collect();
    let area: Vec<_> = TURNS.iter().map(|t| region(t.spec, true)).collect();
    let progs: Vec<(Program, Program)> = point
        .iter()
        .zip(&area)
        .map(|(p, a)| (p.program().unwrap(), a.program().unwrap()))
        .collect();
    let specs: Vec<_> = TURNS.iter().map(|t| spec_of(t.spec, false)).collect();
    let mut rng = Rng(0xb0c5_0b57_ac1e_0012);
    let (mut boxed, mut exact, mut cleared, mut met) = (0, 0, 0, 0);
    let mut worst = f64::NEG_INFINITY;
    for case in 0..240 {
        let turn = rng.below(2) as usize;
        // One placement in four 5,000 km out (the frame change's products are then large).
        let far = if rng.below(4) == 0 { 5e6 } else { 5e3 };
        let at = [rng.uniform(-far, far), rng.uniform(-far, far)];
        let heading = if rng.below(4) == 0 {
            std::f64::consts::FRAC_PI_2 * rng.below(4) as f64
        } else {
            rng.uniform(-3.2, 3.2)
        };
        let place = Placement::new(
            Point2::from(at),
            heading,
            Plane::Horizontal { z: [40.0, 60.0] },
        );
        // A centre near the path, in the frame, then in the world.
        let u = rng.uniform(-100.0, X_END + 100.0);
        let v = (TURNS[turn].f)(u.clamp(0.0, X_END)) + rng.uniform(-160.0, 160.0);
        let (c, s) = (heading.cos(), heading.sin());
        let centre = [at[0] + c * u - s * v, at[1] + s * u + c * v];
        let poly = random_building(&mut rng, centre);
        let building: Vec<Vect2> = poly.iter().map(|&p| Vect2::from(p)).collect();
        let by_box = box_verdict(&progs[turn].0, &progs[turn].1, place, &building);
        let verdict = by_box && {
            boxed += 1;
            exact_verdict(&specs[turn], &place, &building, 0.0)
                .unwrap_or_else(|e| panic!("case {case}: {e}"))
        };
        let clearance = stepped_clearance(turn, at, heading, &poly);
        if clearance == 0.0 {
            met += 1;
            assert!(
                verdict,
                "case {case}: the vehicle meets {poly:?}, not reported"
            );
        }
        if verdict {
            exact += 1;
            worst = worst.max(clearance);
            assert!(
                clearance <= STEP_BOUND,
                "case {case}: {poly:?} reported at stepped clearance {clearance} > {STEP_BOUND}"
            );
        } else if by_box {
            cleared += 1;
        }
    }
    eprintln!(
        "240 buildings: {boxed} reported by the box test, {exact} kept by the exact region \
         ({met} met at a sample), {cleared} cleared; worst kept clearance {worst:.3e}"
    );
    assert!(
        met > 40 && cleared > 20,
        "the buildings must meet the manoeuvres and their boxes must over-approximate"
    );
}

/// Frame point `(u, v)` of a manoeuvre at `at` with `heading` (degrees), in the world.
fn world(at: [f64; 2], heading: f64, u: f64, v: f64) -> [f64; 2] {
    let (s, c) = heading.to_radians().sin_cos();
    [at[0] + c * u - s * v, at[1] + s * u + c * v]
}

/// A thin slab (4 m thick, 400 m long) tangent to the circle of radius `d` at 30 degrees, in
/// the frame of the UAV turn (an arc of radius 600 about the frame's origin).
fn slab(at: [f64; 2], heading: f64, d: f64) -> Vec<[f64; 2]> {
    let (s, c) = 30f64.to_radians().sin_cos();
    let (n, t) = ([c, s], [-s, c]);
    [(-200.0, -2.0), (200.0, -2.0), (200.0, 2.0), (-200.0, 2.0)]
        .iter()
        .map(|&(a, b)| {
            let r = d + b;
            world(at, heading, r * n[0] + a * t[0], r * n[1] + a * t[1])
        })
        .collect()
}

#[test]
fn a_building_whose_box_meets_the_region_but_not_its_shape_is_cleared() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/missions");
    let (at, heading) = ([1234.5, -678.25], 37.0);
    // The arc's vehicle (a hexagon of circumradius 15) reaches 613 from the origin at 30
    // degrees: the slab at 700 is 85 m clear, its box straddles the arc; the one at 612 meets.
    let clear = slab(at, heading, 700.0);
    let meets = slab(at, heading, 612.0);
    let spec_text = std::fs::read_to_string(dir.join("uav_turn.corners")).unwrap();
    let spec = corners::lang::parse(&spec_text, "uav_turn.corners").unwrap();
    let regions = corners::plan::regions::ManoeuvreRegions::new(&spec).unwrap();
    let (point, area) = (
        regions.point.program().unwrap(),
        regions.area.program().unwrap(),
    );
    let place = Placement::new(
        Point2::from(at),
        heading.to_radians(),
        Plane::Horizontal { z: [90.0, 110.0] },
    );
    let verts = |p: &[[f64; 2]]| p.iter().map(|&q| Vect2::from(q)).collect::<Vec<_>>();
    assert!(
        box_verdict(&point, &area, place, &verts(&clear)),
        "the box test reports the clear slab"
    );
    assert!(box_verdict(&point, &area, place, &verts(&meets)));
    // A 32-gon on the arc: more hull vertices than are generated, so the box verdict stands.
    let round: Vec<[f64; 2]> = (0..32)
        .map(|k| {
            let a = std::f64::consts::TAU * k as f64 / 32.0;
            world(
                at,
                heading,
                600.0 * 0.8 + 30.0 * a.cos(),
                360.0 + 30.0 * a.sin(),
            )
        })
        .collect();
    let plan = serde_json_plan(
        at,
        heading,
        &[("clear", &clear), ("meets", &meets), ("round", &round)],
    );
    let report = corners::plan::run_plan_in(&plan, &dir).unwrap();
    let out = report.to_string();
    assert_eq!(
        out.lines().collect::<Vec<_>>(),
        [
            "leg 1 (manoeuvre), obstacle 2 \"meets\": in the unsafe region, during [0.000, 30.000] (exact obstacle shape)",
            "leg 1 (manoeuvre), obstacle 3 \"round\": in the unsafe region, during [0.000, 30.000] (obstacle box; exact shape failed: the obstacle has 32 hull vertices (at most 24 are generated))",
        ],
        "{out}"
    );
    let json: serde_json::Value = serde_json::from_str(&report.to_json()).unwrap();
    assert_eq!(json["conflicts"][0]["refinement"], "exact", "{json}");
    assert!(json["conflicts"][0].get("refinement_error").is_none());
    assert_eq!(json["conflicts"][1]["refinement"], "box", "{json}");
    assert!(json["conflicts"][1]["refinement_error"]
        .as_str()
        .is_some_and(|e| e.contains("32 hull vertices")));
    // `corners plot` checks the plan the same way: the slab that meets and the 32-gon.
    let (_, conflicts) = corners::plan::mission_or_plan(&plan, &dir).unwrap();
    assert_eq!(
        conflicts.iter().map(|c| c.index).collect::<Vec<_>>(),
        [2, 3]
    );
    // A geodetic plan's margin grows the building: a slab 5 m clear of the vehicle meets it
    // grown by a square of half-side 6 (which holds the disc of radius 6), not ungrown.
    let near = verts(&slab(at, heading, 620.0));
    assert!(!exact_verdict(&spec, &place, &near, 0.0).unwrap());
    assert!(exact_verdict(&spec, &place, &near, 6.0).unwrap());
}

/// A mission of one UAV turn among `buildings` (name, world vertices).
fn serde_json_plan(at: [f64; 2], heading: f64, buildings: &[(&str, &[[f64; 2]])]) -> String {
    let obstacles: Vec<_> = buildings
        .iter()
        .map(|(name, v)| serde_json::json!({"name": name, "vertices": v, "z": [0, 200]}))
        .collect();
    serde_json::json!({
        "legs": [{"spec": "uav_turn.corners", "at": at, "heading": heading, "t0": 0, "t1": 30, "z": [90, 110]}],
        "obstacles": obstacles,
    })
    .to_string()
}
