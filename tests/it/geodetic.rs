//! Geodetic plans (src/plan/geodetic.rs): WGS-84 to ECEF against published values, round
//! trips, ENU distances against Vincenty's geodesic distance (written here, independent of
//! the projection), the geodetic example mission against the Cartesian one, the projection
//! error added to the margins, and bad coordinates named.

use corners::plan::geodetic::{
    check, ecef_to_geodetic, geodetic_to_ecef, projection_error, Enu, GeoError, A, F,
};
use corners::plan::{run_plan_in, Report};
use nalgebra::Vector3;
use serde_json::{json, Value};
use std::path::{Path, PathBuf};

use crate::rng::Rng;

fn missions() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/missions")
}

fn close(a: Vector3<f64>, b: [f64; 3], tol: f64) -> bool {
    (0..3).all(|k| (a[k] - b[k]).abs() <= tol)
}

#[test]
fn ecef_matches_published_wgs84_values() {
    // The equator and the pole: a, and b = a (1 - f).
    assert!(close(geodetic_to_ecef(0.0, 0.0, 0.0), [A, 0.0, 0.0], 1e-9));
    assert!(close(geodetic_to_ecef(0.0, 90.0, 0.0), [0.0, A, 0.0], 1e-6));
    assert!(close(
        geodetic_to_ecef(0.0, 180.0, 1000.0),
        [-A - 1000.0, 0.0, 0.0],
        1e-6
    ));
    let b = A * (1.0 - F);
    assert!((b - 6_356_752.314_245).abs() < 1e-6);
    assert!(close(geodetic_to_ecef(90.0, 0.0, 0.0), [0.0, 0.0, b], 1e-6));
    assert!(close(
        geodetic_to_ecef(-90.0, 0.0, 10.0),
        [0.0, 0.0, -b - 10.0],
        1e-6
    ));
    // GeographicLib's CartConvert(1) examples (printed to two decimals: within 1 cm):
    // `echo 33.3 44.4 6000 | CartConvert` => 3816209.60 3737108.55 3485109.57
    assert!(close(
        geodetic_to_ecef(33.3, 44.4, 6000.0),
        [3_816_209.60, 3_737_108.55, 3_485_109.57],
        0.01
    ));
    // `echo 33.3 44.4 6000 | CartConvert -l 33 44 20` => 37288.97 33374.29 5783.64
    let enu = Enu::new(33.0, 44.0, 20.0).unwrap();
    assert!(close(
        enu.from_geodetic(33.3, 44.4, 6000.0),
        [37_288.97, 33_374.29, 5_783.64],
        0.01
    ));
}

#[test]
fn geodetic_ecef_and_enu_round_trip() {
    let mut rng = Rng(0x6e0d);
    for _ in 0..2000 {
        let (lat, lon) = (rng.uniform(-90.0, 90.0), rng.uniform(-180.0, 180.0));
        let alt = rng.uniform(-500.0, 20_000.0);
        let (la, lo, h) = ecef_to_geodetic(geodetic_to_ecef(lat, lon, alt));
        assert!((la - lat).abs() < 1e-9, "{lat} -> {la}");
        // Longitude is undefined at the poles.
        if lat.abs() < 89.999 {
            assert!((lo - lon).abs() < 1e-9, "{lon} -> {lo}");
        }
        assert!((h - alt).abs() < 1e-6, "{alt} -> {h}");
        let enu = Enu::new(rng.uniform(-89.0, 89.0), rng.uniform(-180.0, 180.0), 0.0).unwrap();
        let v = geodetic_to_ecef(lat, lon, alt);
        let back = enu.to_ecef(enu.from_ecef(v));
        assert!((back - v).norm() < 1e-6, "{v} -> {back}");
        // The origin is at (0, 0, 0), its up axis along the surface normal.
        assert!(enu.from_geodetic(enu.lat0, enu.lon0, 0.0).norm() < 1e-6);
        assert!(
            (enu.from_geodetic(enu.lat0, enu.lon0, 1000.0) - Vector3::new(0.0, 0.0, 1000.0)).norm()
                < 1e-6
        );
    }
}

/// Vincenty's inverse formula on WGS-84: the geodesic distance (metres) between two points
/// (T. Vincenty, Survey Review 23 (176), 1975; accurate to well under a millimetre for
/// non-antipodal points).
fn vincenty(lat1: f64, lon1: f64, lat2: f64, lon2: f64) -> f64 {
    let b = A * (1.0 - F);
    let u1 = ((1.0 - F) * lat1.to_radians().tan()).atan();
    let u2 = ((1.0 - F) * lat2.to_radians().tan()).atan();
    let l = (lon2 - lon1).to_radians();
    let (su1, cu1) = u1.sin_cos();
    let (su2, cu2) = u2.sin_cos();
    let mut lambda = l;
    let (mut sigma, mut s_sigma, mut c_sigma, mut cos2a, mut c2sm);
    let mut iter = 0;
    loop {
        let (sl, cl) = lambda.sin_cos();
        s_sigma = ((cu2 * sl).powi(2) + (cu1 * su2 - su1 * cu2 * cl).powi(2)).sqrt();
        if s_sigma == 0.0 {
            return 0.0;
        }
        c_sigma = su1 * su2 + cu1 * cu2 * cl;
        sigma = s_sigma.atan2(c_sigma);
        let sa = cu1 * cu2 * sl / s_sigma;
        cos2a = 1.0 - sa * sa;
        c2sm = if cos2a != 0.0 {
            c_sigma - 2.0 * su1 * su2 / cos2a
        } else {
            0.0
        };
        let c = F / 16.0 * cos2a * (4.0 + F * (4.0 - 3.0 * cos2a));
        let next = l
            + (1.0 - c)
                * F
                * sa
                * (sigma + c * s_sigma * (c2sm + c * c_sigma * (-1.0 + 2.0 * c2sm * c2sm)));
        iter += 1;
        if (next - lambda).abs() < 1e-13 || iter > 200 {
            lambda = next;
            break;
        }
        lambda = next;
    }
    let _ = lambda;
    let u_sq = cos2a * (A * A - b * b) / (b * b);
    let ka = 1.0 + u_sq / 16384.0 * (4096.0 + u_sq * (-768.0 + u_sq * (320.0 - 175.0 * u_sq)));
    let kb = u_sq / 1024.0 * (256.0 + u_sq * (-128.0 + u_sq * (74.0 - 47.0 * u_sq)));
    let ds = kb
        * s_sigma
        * (c2sm
            + kb / 4.0
                * (c_sigma * (-1.0 + 2.0 * c2sm * c2sm)
                    - kb / 6.0
                        * c2sm
                        * (-3.0 + 4.0 * s_sigma * s_sigma)
                        * (-3.0 + 4.0 * c2sm * c2sm)));
    b * ka * (sigma - ds)
}

#[test]
fn vincenty_agrees_with_known_distances() {
    // A degree of longitude on the equator: a * pi / 180.
    let d = vincenty(0.0, 0.0, 0.0, 1.0);
    assert!((d - A * std::f64::consts::PI / 180.0).abs() < 1e-6, "{d}");
    // Pole to equator: the meridian quadrant of WGS-84, 10 001 965.729 m.
    let q = vincenty(0.0, 0.0, 89.999_999_999, 0.0);
    assert!((q - 10_001_965.729).abs() < 0.01, "{q}");
}

#[test]
fn enu_distances_are_within_the_stated_error_of_the_geodesic() {
    let mut rng = Rng(0x9e0d);
    for &reach in &[10e3, 50e3, 100e3] {
        let (mut worst, mut worst_ratio) = (0.0_f64, 0.0_f64);
        for _ in 0..400 {
            let (lat0, lon0) = (rng.uniform(-80.0, 80.0), rng.uniform(-180.0, 180.0));
            let enu = Enu::new(lat0, lon0, 0.0).unwrap();
            // Two points within about `reach` of the reference (degrees of latitude and of
            // longitude scaled by the parallel's radius).
            let m = 1.0 / 111_000.0;
            let pt = |rng: &mut Rng| {
                let (e, n) = (
                    rng.uniform(-0.7, 0.7) * reach,
                    rng.uniform(-0.7, 0.7) * reach,
                );
                (lat0 + n * m, lon0 + e * m / lat0.to_radians().cos())
            };
            let (p, q) = (pt(&mut rng), pt(&mut rng));
            let (a, b) = (enu.horizontal(p.0, p.1), enu.horizontal(q.0, q.1));
            let extent = a[0].hypot(a[1]).max(b[0].hypot(b[1]));
            let plane = (a[0] - b[0]).hypot(a[1] - b[1]);
            let geodesic = vincenty(p.0, p.1, q.0, q.1);
            let err = (plane - geodesic).abs();
            let bound = projection_error(extent);
            assert!(
                err <= bound,
                "reference ({lat0}, {lon0}), {p:?} - {q:?}: plane {plane}, geodesic {geodesic}, error {err} > {bound}"
            );
            worst = worst.max(err);
            worst_ratio = worst_ratio.max(err / bound);
        }
        // The bound is not vacuous: the worst pair uses a fair part of it.
        assert!(
            worst_ratio > 0.05,
            "reach {reach}: worst {worst} m, ratio {worst_ratio}"
        );
    }
    // The figures the docs state.
    assert!(
        (projection_error(100e3) - 49.8).abs() < 0.1,
        "{}",
        projection_error(100e3)
    );
    assert!(projection_error(10e3) < 0.05);
}

fn report(text: &str) -> corners::plan::mission::MissionReport {
    match run_plan_in(text, &missions()) {
        Ok(Report::Mission(r)) => r,
        other => panic!("{other:?}"),
    }
}

#[test]
fn the_geodetic_mission_has_the_cartesian_missions_conflicts() {
    let cart = report(&std::fs::read_to_string(missions().join("mission.json")).unwrap());
    let text = std::fs::read_to_string(missions().join("mission_geodetic.json")).unwrap();
    let geo = report(&text);
    assert!(cart.geodetic.is_none());
    let note = geo.geodetic.expect("a geodetic report");
    assert_eq!(note.reference, [47.45, 8.55]);
    assert!((10e3..13e3).contains(&note.extent), "{}", note.extent);
    assert!(note.projection_error < 0.1, "{}", note.projection_error);
    let key = |r: &corners::plan::mission::MissionReport| {
        r.conflicts
            .iter()
            .map(|c| (c.leg, c.target, c.index))
            .collect::<Vec<_>>()
    };
    assert_eq!(key(&geo), key(&cart));
    assert_eq!(cart.conflicts.len(), 5);
    for (g, c) in geo.conflicts.iter().zip(&cart.conflicts) {
        for (a, b) in g.intervals.iter().zip(&c.intervals) {
            // The example's coordinates are rounded to 1e-11 degrees (a micrometre), and the
            // margin adds under a decimetre at 100 m/s.
            assert!(
                (a[0] - b[0]).abs() < 2e-3 && (a[1] - b[1]).abs() < 2e-3,
                "{a:?} vs {b:?}"
            );
            assert!(
                a[0] <= b[0] + 1e-9 && a[1] >= b[1] - 1e-9,
                "{a:?} within {b:?}"
            );
        }
    }
    let printed = geo.to_string();
    assert!(
        printed.starts_with("geodetic frame: ENU at (47.45, 8.55); projection error <= 0.0"),
        "{printed}"
    );
    assert!(printed.contains("over this plan's extent (12"), "{printed}");
    // The CLI prints the same, and --json carries the note.
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_corners"))
        .args(["plan", "examples/missions/mission_geodetic.json", "--json"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(0));
    let v: Value = serde_json::from_slice(&out.stdout).unwrap();
    assert_eq!(v["geodetic"]["reference"], json!([47.45, 8.55]));
    assert_eq!(v["conflicts"].as_array().unwrap().len(), 5);
}

/// `(e, n)` in the frame of `enu` as `[lat, lon]` (through ECEF and back: the foot of the
/// result is within millimetres of `(e, n)` at these distances).
fn latlon(enu: &Enu, e: f64, n: f64) -> [f64; 2] {
    let (lat, lon, _) = ecef_to_geodetic(enu.to_ecef(Vector3::new(e, n, 0.0)));
    [lat, lon]
}

#[test]
fn the_projection_error_is_added_to_the_margins() {
    // A leg passes 30 m south of a mast at the reference. A far obstacle 100 km east makes
    // the plan's extent 100 km and its projection error about 50 m: the geodetic plan
    // reports the mast; the same plan in the plane (its projected coordinates) does not.
    let enu = Enu::new(47.0, 8.0, 0.0).unwrap();
    let [a, b] = [latlon(&enu, -2000.0, -30.0), latlon(&enu, 2000.0, -30.0)];
    let far = latlon(&enu, 100e3, 0.0);
    let plan = |reference: bool| {
        let (from, to, mast, far_at) = if reference {
            (
                json!([a[0], a[1], 1000]),
                json!([b[0], b[1], 1000]),
                json!([47.0, 8.0]),
                json!(far),
            )
        } else {
            let (pa, pb) = (enu.horizontal(a[0], a[1]), enu.horizontal(b[0], b[1]));
            let pf = enu.horizontal(far[0], far[1]);
            (
                json!([pa[0], pa[1], 1000]),
                json!([pb[0], pb[1], 1000]),
                json!([0, 0]),
                json!(pf),
            )
        };
        let mut p = json!({
            "legs": [{"t0": 0, "t1": 40, "from": from, "to": to}],
            "obstacles": [
                {"name": "mast", "at": mast, "z": [0, 2000]},
                {"name": "far", "at": far_at, "z": [0, 10]}
            ]
        });
        if reference {
            p["reference"] = json!({"lat": 47.0, "lon": 8.0});
        }
        p.to_string()
    };
    let geo = report(&plan(true));
    let note = geo.geodetic.unwrap();
    assert!((note.extent - 100e3).abs() < 50.0, "{}", note.extent);
    assert!((45.0..55.0).contains(&note.projection_error));
    assert_eq!(geo.conflicts.len(), 1, "{geo}");
    assert_eq!(
        (geo.conflicts[0].target, geo.conflicts[0].index),
        ("obstacle", 1)
    );
    let cart = report(&plan(false));
    assert!(cart.conflicts.is_empty(), "{cart}");
}

#[test]
fn bad_coordinates_are_refused_naming_the_field() {
    assert!(matches!(
        check(f64::NAN, 0.0, 0.0),
        Err(GeoError::Latitude(_))
    ));
    assert!(matches!(check(91.0, 0.0, 0.0), Err(GeoError::Latitude(_))));
    assert!(matches!(
        check(0.0, f64::NAN, 0.0),
        Err(GeoError::Longitude(_))
    ));
    assert!(matches!(
        check(0.0, 181.0, 0.0),
        Err(GeoError::Longitude(_))
    ));
    assert!(matches!(
        check(0.0, 0.0, f64::INFINITY),
        Err(GeoError::Altitude(_))
    ));
    assert!(Enu::new(-90.5, 0.0, 0.0).is_err());

    let text = std::fs::read_to_string(missions().join("mission_geodetic.json")).unwrap();
    let base: Value = serde_json::from_str(&text).unwrap();
    let cases: Vec<(&str, Value, &str)> = vec![
        (
            "/reference/lat",
            json!(91),
            "reference.lat: latitude 91 is not in [-90, 90]",
        ),
        (
            "/reference/lon",
            json!(-200),
            "reference.lon: longitude -200 is not in [-180, 180]",
        ),
        (
            "/legs/0/from/0",
            json!(-90.5),
            "legs[0].from[0]: latitude -90.5 is not in [-90, 90]",
        ),
        (
            "/legs/0/from/0",
            json!("NaN"),
            "legs[0].from[0]: expected a number, found a string",
        ),
        (
            "/legs/0/to",
            json!([47.4, 8.5]),
            "legs[0].to: expected [lat, lon, alt], found an array",
        ),
        (
            "/legs/1/at/0",
            json!(123),
            "legs[1].at[0]: latitude 123 is not in [-90, 90]",
        ),
        (
            "/cells/0/vertices/2/0",
            json!(95),
            "cells[0].vertices[2][0]: latitude 95 is not in",
        ),
        (
            "/obstacles/0/at/1",
            json!(500),
            "obstacles[0].at[1]: longitude 500 is not in",
        ),
        (
            "/obstacles/1/vertices/0/0",
            json!(-91),
            "obstacles[1].vertices[0][0]: latitude -91",
        ),
        (
            "/obstacles/0/at",
            json!([0.0, 8.55]),
            "reference: the plan reaches 4677.4 km",
        ),
    ];
    for (pointer, value, want) in cases {
        let mut plan = base.clone();
        *plan
            .pointer_mut(pointer)
            .unwrap_or_else(|| panic!("{pointer}")) = value;
        let err = run_plan_in(&plan.to_string(), &missions())
            .unwrap_err()
            .to_string();
        assert!(err.starts_with(want), "{pointer}: {err}");
    }
    // A reference with a stray field.
    let mut plan = base.clone();
    plan["reference"]["alt"] = json!(0);
    let err = run_plan_in(&plan.to_string(), &missions())
        .unwrap_err()
        .to_string();
    assert!(err.starts_with("reference: unknown field `alt`"), "{err}");
}

#[test]
fn manoeuvres_get_the_margin_too() {
    // The UAV turn placed at the reference, heading east: its region is the arc of radius
    // 600 m from (600, 0), swept by a hexagon of radius 15 m. A mast 40 m east of the arc's
    // start is outside it; within the 50 m projection error of a 100 km plan it is not. The
    // ACAS X climb (side view, 15 m lateral reach) meets a mast 40 m beside its track only
    // with the margin as well.
    let enu = Enu::new(47.0, 8.0, 0.0).unwrap();
    let turn_mast = latlon(&enu, 640.0, 0.0);
    let climb_mast = latlon(&enu, 3000.0, 2040.0);
    let far = latlon(&enu, 0.0, -100e3);
    let geo = |v: [f64; 2], reference: bool| {
        if reference {
            json!(v)
        } else {
            json!(enu.horizontal(v[0], v[1]))
        }
    };
    let plan = |reference: bool| {
        let mut p = json!({
            "legs": [
                {"spec": "uav_turn.corners", "at": geo([47.0, 8.0], reference), "heading": 0,
                 "z": [990, 1010], "t0": 0, "t1": 20},
                {"spec": "acasx_climb.corners", "plane": "vertical",
                 "at": geo(latlon(&enu, 0.0, 2000.0), reference), "heading": 0,
                 "z0": 1000, "half_width": 15, "t0": 20, "t1": 80}
            ],
            "obstacles": [
                {"name": "turn mast", "at": geo(turn_mast, reference), "z": [0, 3000]},
                {"name": "climb mast", "at": geo(climb_mast, reference), "z": [0, 3000]},
                {"name": "far", "at": geo(far, reference), "z": [0, 10]}
            ]
        });
        if reference {
            p["reference"] = json!({"lat": 47.0, "lon": 8.0});
        }
        p.to_string()
    };
    let cart = report(&plan(false));
    assert!(cart.conflicts.is_empty(), "{cart}");
    let geo = report(&plan(true));
    assert!(geo.geodetic.unwrap().projection_error > 45.0);
    let hits: Vec<(usize, &str, usize)> = geo
        .conflicts
        .iter()
        .map(|c| (c.leg, c.target, c.index))
        .collect();
    assert_eq!(hits, [(1, "obstacle", 1), (2, "obstacle", 2)], "{geo}");
}
