//! `corners plan`: conflicts on random flight plans against brute-force time stepping with
//! exact geometry, the example plan, and errors that name the bad field, segment or cell.

use corners::plan::{parse_plan, run_plan, Plan, PlanError};
use serde_json::json;

use crate::rng::Rng;

/// A random plan: 2 to 4 segments crossing a region where 1 to 3 cells (regular polygons,
/// translating or expanding) drift, climb or sink.
fn random_plan(rng: &mut Rng) -> serde_json::Value {
    let mut t = rng.uniform(-100.0, 100.0);
    let mut waypoints = Vec::new();
    for _ in 0..rng.below(3) + 3 {
        waypoints.push(json!({
            "t": t,
            "x": rng.uniform(-15000.0, 15000.0),
            "y": rng.uniform(-15000.0, 15000.0),
            "z": rng.uniform(0.0, 9000.0),
        }));
        t += rng.uniform(40.0, 160.0);
    }
    let t0 = waypoints[0]["t"].as_f64().unwrap_or(0.0);
    let mut cells = Vec::new();
    for _ in 0..rng.below(3) + 1 {
        let n = rng.below(6) + 3;
        let r = rng.uniform(1500.0, 6000.0);
        let (cx, cy) = (rng.uniform(-8000.0, 8000.0), rng.uniform(-8000.0, 8000.0));
        let phase = rng.uniform(0.0, std::f64::consts::TAU);
        let drift = [rng.uniform(-20.0, 20.0), rng.uniform(-20.0, 20.0)];
        let grow = if rng.below(2) == 0 {
            0.0
        } else {
            rng.uniform(-0.001, 0.003)
        };
        let mut vertices = Vec::new();
        let mut velocities = Vec::new();
        for k in 0..n {
            let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
            let (ox, oy) = (r * a.cos(), r * a.sin());
            vertices.push(json!([cx + ox, cy + oy]));
            velocities.push(json!([drift[0] + grow * ox, drift[1] + grow * oy]));
        }
        let floor = rng.uniform(0.0, 5000.0);
        cells.push(json!({
            "vertices": vertices,
            "velocities": velocities,
            "floor": floor,
            "ceiling": floor + rng.uniform(1000.0, 6000.0),
            "vertical_speed": rng.uniform(-5.0, 5.0),
            "time": t0 + rng.uniform(-50.0, 50.0),
        }));
    }
    let now = t0 + rng.uniform(-20.0, 60.0);
    json!({
        "now": now,
        "lookahead": rng.uniform(100.0, t - now + 50.0),
        "buff": 0.1,
        "waypoints": waypoints,
        "cells": cells,
    })
}

/// The aircraft's position at `t` on segment `k` (exact linear interpolation).
fn aircraft(plan: &Plan, k: usize, t: f64) -> [f64; 3] {
    let (a, b) = (plan.waypoints[k], plan.waypoints[k + 1]);
    let r = (t - a.t) / (b.t - a.t);
    [
        a.x + r * (b.x - a.x),
        a.y + r * (b.y - a.y),
        a.z + r * (b.z - a.z),
    ]
}

/// Cell `i` at `t`: vertices, floor, ceiling.
fn cell_at(plan: &Plan, i: usize, t: f64) -> (Vec<[f64; 2]>, f64, f64) {
    let c = &plan.cells[i];
    let dt = t - c.time;
    let verts = c
        .vertices
        .iter()
        .zip(&c.velocities)
        .map(|(p, v)| [p[0] + dt * v[0], p[1] + dt * v[1]])
        .collect();
    (
        verts,
        c.floor + dt * c.vertical_speed,
        c.ceiling + dt * c.vertical_speed,
    )
}

/// The horizontal signed distance of `p` to the convex CCW polygon: negative inside (minus
/// the depth), positive outside (an upper bound of the true distance: max over edge lines).
fn signed_distance(poly: &[[f64; 2]], p: [f64; 2]) -> f64 {
    let n = poly.len();
    let mut outside = 0.0f64;
    let mut inside = f64::INFINITY;
    let mut max_line = f64::NEG_INFINITY;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
        let len = ex.hypot(ey);
        let line = (ey * (p[0] - a[0]) - ex * (p[1] - a[1])) / len; // > 0: outside this edge
        max_line = max_line.max(line);
        inside = inside.min(-line);
        // Exact distance to the edge segment.
        let r = (((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / (len * len)).clamp(0.0, 1.0);
        let d = (p[0] - a[0] - r * ex).hypot(p[1] - a[1] - r * ey);
        outside = if i == 0 { d } else { outside.min(d) };
    }
    if max_line <= 0.0 {
        -inside
    } else {
        outside
    }
}

#[test]
fn conflicts_match_brute_force_time_stepping() {
    let mut rng = Rng(0x00c0_ffee_1234_5678);
    let (mut pairs_in_conflict, mut steps) = (0, 0usize);
    for case in 0..60 {
        let text = random_plan(&mut rng).to_string();
        let plan = parse_plan(&text).unwrap_or_else(|e| panic!("case {case}: {e}\n{text}"));
        let report = run_plan(&text).unwrap_or_else(|e| panic!("case {case}: {e}\n{text}"));
        let (now, end) = (plan.now, plan.now + plan.lookahead);
        for k in 0..plan.waypoints.len() - 1 {
            let (start, stop) = (
                plan.waypoints[k].t.max(now),
                plan.waypoints[k + 1].t.min(end),
            );
            for i in 0..plan.cells.len() {
                let reported = report
                    .conflicts
                    .iter()
                    .find(|c| c.segment == k + 1 && c.cell == i + 1)
                    .map(|c| c.intervals.clone())
                    .unwrap_or_default();
                for iv in &reported {
                    assert!(
                        start <= iv[0] && iv[0] <= iv[1] && iv[1] <= stop,
                        "case {case}: interval {iv:?} outside segment {} [{start}, {stop}]",
                        k + 1
                    );
                }
                if !reported.is_empty() {
                    pairs_in_conflict += 1;
                }
                if start > stop {
                    continue;
                }
                let n = ((stop - start) / 0.05).ceil() as usize;
                for s in 0..=n {
                    steps += 1;
                    let t = start + (stop - start) * s as f64 / n.max(1) as f64;
                    let p = aircraft(&plan, k, t);
                    let (poly, floor, ceiling) = cell_at(&plan, i, t);
                    let d = signed_distance(&poly, [p[0], p[1]]);
                    let in_slab = floor <= p[2] && p[2] <= ceiling;
                    let covered = reported.iter().any(|iv| iv[0] <= t && t <= iv[1]);
                    // No missed conflict: a time inside the closed cell is reported.
                    if in_slab && d <= 0.0 {
                        assert!(
                            covered,
                            "case {case}: segment {} cell {} in conflict at t = {t} \
                             (depth {}), reported {reported:?}\n{text}",
                            k + 1,
                            i + 1,
                            -d
                        );
                    }
                    // No wild false alarm: a reported time is near the cell.
                    if covered {
                        let slack = 1e-9 * (1.0 + p[2].abs() + floor.abs() + ceiling.abs());
                        assert!(
                            floor - slack <= p[2] && p[2] <= ceiling + slack && d <= 0.3 + 1e-6,
                            "case {case}: segment {} cell {} reported at t = {t}, but the \
                             aircraft is {d} m away horizontally, z = {} vs [{floor}, {ceiling}]",
                            k + 1,
                            i + 1,
                            p[2]
                        );
                    }
                }
            }
        }
    }
    // The generator must exercise conflicts, not only empty reports.
    assert!(
        pairs_in_conflict >= 20,
        "only {pairs_in_conflict} pairs in conflict"
    );
    assert!(steps > 100_000);
}

#[test]
fn the_example_plan() {
    let text = std::fs::read_to_string("examples/plan.json").expect("examples/plan.json");
    let report = run_plan(&text).expect("the example plan is valid");
    insta::assert_snapshot!(report.to_string(), @r#"
    segment 1 (waypoints 1 -> 2), cell 1 "storm": [147.368, 150.000]
    segment 2 (waypoints 2 -> 3), cell 1 "storm": [150.000, 168.422]
    segment 3 (waypoints 3 -> 4), cell 3 "growing cell": [362.745, 397.960]
    "#);
    // Entry into the drifting storm: -30000 + 200 t = -2000 + 10 t.
    let first = report.conflicts[0].intervals[0][0];
    assert!((first - 28000.0 / 190.0).abs() < 1e-6);
    let json: serde_json::Value = serde_json::from_str(&report.to_json()).expect("JSON");
    assert_eq!(json["conflicts"][2]["cell_name"], "growing cell");
}

#[test]
fn no_conflict_line() {
    let plan = json!({
        "waypoints": [{"t": 0, "x": 0, "y": 100, "z": 50}, {"t": 10, "x": 10, "y": 100, "z": 50}],
        "cells": [{"vertices": [[0, 0], [2, 0], [2, 2], [0, 2]], "floor": 0, "ceiling": 100}]
    });
    assert_eq!(
        run_plan(&plan.to_string()).expect("valid").to_string(),
        "no conflict\n"
    );
}

fn error_of(plan: serde_json::Value) -> String {
    match run_plan(&plan.to_string()) {
        Err(e) => e.to_string(),
        Ok(r) => panic!("accepted a bad plan: {r}"),
    }
}

fn good() -> serde_json::Value {
    json!({
        "waypoints": [
            {"t": 0, "x": 0, "y": 1, "z": 50},
            {"t": 10, "x": 10, "y": 1, "z": 50},
            {"t": 20, "x": 20, "y": 1, "z": 50}
        ],
        "cells": [
            {"name": "a", "vertices": [[0, 0], [2, 0], [2, 2], [0, 2]], "floor": 0, "ceiling": 100}
        ]
    })
}

#[test]
fn malformed_fields_are_named() {
    assert!(run_plan(&good().to_string()).is_ok());

    let mut p = good();
    p["cells"][0]["floor"] = json!("low");
    assert_eq!(
        error_of(p),
        "cells[0].floor: expected a number, found a string"
    );

    let mut p = good();
    p["waypoints"][1]["z"] = json!(null);
    assert_eq!(error_of(p), "waypoints[1].z: expected a number, found null");

    let mut p = good();
    p["waypoints"][2].as_object_mut().map(|o| o.remove("t"));
    assert_eq!(error_of(p), "waypoints[2].t: missing");

    let mut p = good();
    p["cells"][0]["flor"] = json!(0);
    let e = error_of(p);
    assert!(e.starts_with("cells[0]: unknown field `flor`"), "{e}");

    let mut p = good();
    p["cells"][0]["vertices"][2] = json!([2]);
    assert_eq!(
        error_of(p),
        "cells[0].vertices[2]: expected a vector [x, y], found an array"
    );

    let mut p = good();
    p["cells"][0]["velocities"] = json!([[1, 0], [1, 0]]);
    assert_eq!(
        error_of(p),
        "cells[0].velocities: 2 velocities for 4 vertices (need one per vertex)"
    );

    let mut p = good();
    p["cells"][0]["ceiling"] = json!(-1);
    assert_eq!(
        error_of(p),
        "cells[0].floor: the floor 0 is above the ceiling -1"
    );

    let mut p = good();
    p["buff"] = json!(0);
    assert_eq!(error_of(p), "buff: must be > 0");

    let mut p = good();
    p["waypoints"] = json!([{"t": 0, "x": 0, "y": 0, "z": 0}]);
    assert!(error_of(p).starts_with("waypoints: a plan needs at least 2 waypoints"));

    assert!(error_of(json!([1, 2])).starts_with("PLAN.json: expected an object"));
    assert!(matches!(
        run_plan("{\"waypoints\": ["),
        Err(PlanError::Json(_))
    ));
}

#[test]
fn bad_segments_and_cells_are_named() {
    let mut p = good();
    p["waypoints"][2]["t"] = json!(5);
    assert_eq!(
        error_of(p),
        "segment 2 (waypoints 2 -> 3): times must increase strictly, found t = 10 then t = 5"
    );

    let mut p = good();
    p["cells"][0]["vertices"] = json!([[0, 0], [0, 2], [2, 2], [2, 0]]);
    let e = error_of(p);
    assert!(e.starts_with("cell 1 \"a\": "), "{e}");
    assert!(e.contains("clockwise"), "{e}");

    let mut p = good();
    p["cells"][0]["vertices"] = json!([[0, 0], [2, 0], [1, 1e-12]]);
    assert!(error_of(p).starts_with("cell 1 \"a\": "));
}
