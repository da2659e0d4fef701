//! Adversarial cases, each named for what it attacks.

use corners_detect::*;

const BUFF: f64 = 1e-3;
const F: f64 = 1e-3;

fn v(x: f64, y: f64) -> Vect2 {
    Vect2::new(x, y)
}

fn sq() -> Vec<Vect2> {
    vec![v(0.0, 0.0), v(2.0, 0.0), v(2.0, 2.0), v(0.0, 2.0)]
}

/// All three 2D views of one static case: same-velocity, warping (with equal velocities given
/// per vertex, through the diff detector), and 3D.
fn all_2d(t: f64, s: Vect2, vel: Vect2, poly: &[Vect2], pv: Vect2) -> [bool; 3] {
    let vs = vec![pv; poly.len()];
    [
        detect_same_2d(t, s, vel, poly, pv, BUFF).unwrap(),
        detect_diff_2d(t, s, vel, poly, &vs, F, BUFF).unwrap(),
        detect_3d(t, s, vel, 0.0, 0.0, poly, &vs, -1.0, 1.0, 0.0, BUFF, F).unwrap(),
    ]
}

fn intervals(t: f64, s: Vect2, vel: Vect2, poly: &[Vect2], vs: &[Vect2]) -> IntervalList<8> {
    conflict_intervals(t, s, vel, 0.0, 0.0, poly, vs, -1.0, 1.0, 0.0, BUFF, F).unwrap()
}

#[test]
fn passing_exactly_through_a_vertex() {
    // x + y = 4 touches the square at its corner (2, 2) only, at t = 2.
    let (s, vel) = (v(4.0, 0.0), v(-1.0, 1.0));
    assert_eq!(all_2d(10.0, s, vel, &sq(), Vect2::ZERO), [true; 3]);
    let l = intervals(10.0, s, vel, &sq(), &[Vect2::ZERO; 4]);
    assert!(l.contains(2.0), "{:?}", l);
    // And through the vertex into the interior, along the diagonal.
    assert_eq!(
        all_2d(10.0, v(4.0, 4.0), v(-1.0, -1.0), &sq(), Vect2::ZERO),
        [true; 3]
    );
    // Passing the corner at a distance 10·BUFF: no detection.
    let d = 10.0 * BUFF * std::f64::consts::SQRT_2;
    assert_eq!(
        all_2d(10.0, v(4.0 + d, 0.0 + d), vel, &sq(), Vect2::ZERO),
        [false; 3]
    );
}

#[test]
fn sliding_along_an_edge() {
    // Along the bottom edge, through both its vertices.
    assert_eq!(
        all_2d(4.0, v(-1.0, 0.0), v(1.0, 0.0), &sq(), Vect2::ZERO),
        [true; 3]
    );
    let l = intervals(4.0, v(-1.0, 0.0), v(1.0, 0.0), &sq(), &[Vect2::ZERO; 4]);
    assert!(
        l.contains(1.0) && l.contains(2.0) && l.contains(3.0),
        "{:?}",
        l
    );
    // Along the edge's line beyond it: never within the buffer.
    assert_eq!(
        all_2d(2.0, v(3.0, 0.0), v(1.0, 0.0), &sq(), Vect2::ZERO),
        [false; 3]
    );
    // A moving polygon sliding along a static point: the top edge slides past (1, 2).
    assert_eq!(
        all_2d(4.0, v(1.0, 2.0), Vect2::ZERO, &sq(), v(1.0, 0.0)),
        [true; 3]
    );
}

/// The triangle A(t), C, B(t) whose edge A(t)B(t) turns about the origin region; the point
/// `P(t) = (0.5 − 0.5·t, y0)` meets the edge's line where `(t − 1)² = k`.
fn turning_triangle() -> (Vec<Vect2>, Vec<Vect2>) {
    (
        vec![v(-1.0, 1.0), v(0.0, -4.0), v(1.0, -1.0)],
        vec![v(0.0, -1.0), v(0.0, 0.0), v(0.0, 1.0)],
    )
}

#[test]
fn grazing_tangentially() {
    // k = 0: the point touches the warping edge at t = 1, at (0, 0), from outside only.
    let (p, vs) = turning_triangle();
    let (s, vel) = (v(0.5, 0.0), v(-0.5, 0.0));
    assert!(edge_detect(3.0, s, vel, p[2], p[0], vs[2], vs[0], F).unwrap());
    assert!(detect_diff_2d(3.0, s, vel, &p, &vs, F, BUFF).unwrap());
    assert!(detect_3d(3.0, s, vel, 0.0, 0.0, &p, &vs, -1.0, 1.0, 0.0, BUFF, F).unwrap());
    let l = intervals(3.0, s, vel, &p, &vs);
    assert!(l.contains(1.0), "{:?}", l);
    // Before the touch: nothing.
    assert!(!detect_3d(0.9, s, vel, 0.0, 0.0, &p, &vs, -1.0, 1.0, 0.0, BUFF, F).unwrap());
}

#[test]
fn a_warping_edge_met_twice() {
    // The paper's Figure 2. k = 1/4: the point crosses the warping edge at t = 0.5 (in) and
    // t = 1.5 (out).
    let (p, vs) = turning_triangle();
    let (s, vel) = (v(0.5, -0.125), v(-0.5, 0.0));
    let l = intervals(3.0, s, vel, &p, &vs);
    assert_eq!(l.len(), 1, "{:?}", l);
    let i = l.as_slice()[0];
    assert!(
        (i.lo - 0.5).abs() < 1e-9 && (i.hi - 1.5).abs() < 1e-9,
        "{:?}",
        i
    );
    assert!(detect_diff_2d(3.0, s, vel, &p, &vs, F, BUFF).unwrap());
    // Windows before the entry and after the exit (the point climbs into the slab [0, 100]
    // at t = 1.6): no conflict; a window around the middle: conflict.
    assert!(!detect_3d(0.45, s, vel, 0.0, 0.0, &p, &vs, -1.0, 1.0, 0.0, BUFF, F).unwrap());
    assert!(!detect_3d(3.0, s, vel, -16.0, 10.0, &p, &vs, 0.0, 100.0, 0.0, BUFF, F).unwrap());
    assert!(detect_3d(3.0, s, vel, -10.0, 10.0, &p, &vs, 0.0, 100.0, 0.0, BUFF, F).unwrap());
    // Keep-in: a point inside at t = 1 leaves by t = 1.5 + ...
    let s1 = s.linear(vel, 1.0);
    let p1: Vec<Vect2> = p.iter().zip(&vs).map(|(a, w)| a.linear(*w, 1.0)).collect();
    assert!(detect_exit_3d(1.0, s1, vel, 0.0, 0.0, &p1, &vs, -1.0, 1.0, 0.0, BUFF, F).unwrap());
    assert!(!detect_exit_3d(0.3, s1, vel, 0.0, 0.0, &p1, &vs, -1.0, 1.0, 0.0, BUFF, F).unwrap());
}

#[test]
fn starting_on_an_edge() {
    let (s, vel) = (v(1.0, 0.0), v(0.0, -1.0)); // on the bottom edge, leaving
    assert_eq!(all_2d(5.0, s, vel, &sq(), Vect2::ZERO), [true; 3]);
    assert_eq!(definitely_outside(&sq(), s, BUFF), Ok(false));
    assert_eq!(definitely_inside(&sq(), s, BUFF), Ok(false));
    let l = intervals(5.0, s, vel, &sq(), &[Vect2::ZERO; 4]);
    // PolyCARP's midpoint classification gives nothing here; the endpoint is classified.
    assert!(l.contains(0.0), "{:?}", l);
    assert!(!l.contains(1.0), "{:?}", l);
}

#[test]
fn zero_velocities() {
    let z = Vect2::ZERO;
    assert_eq!(all_2d(5.0, v(1.0, 1.0), z, &sq(), z), [true; 3]);
    assert_eq!(all_2d(5.0, v(3.0, 1.0), z, &sq(), z), [false; 3]);
    let l = intervals(5.0, v(1.0, 1.0), z, &sq(), &[z; 4]);
    assert_eq!(l.as_slice(), &[Interval::new(0.0, 5.0)]);
    assert!(intervals(5.0, v(3.0, 1.0), z, &sq(), &[z; 4]).is_empty());
}

#[test]
fn lookahead_zero() {
    let z = Vect2::ZERO;
    assert_eq!(all_2d(0.0, v(1.0, 1.0), v(5.0, 0.0), &sq(), z), [true; 3]);
    assert_eq!(all_2d(0.0, v(-1.0, 1.0), v(5.0, 0.0), &sq(), z), [false; 3]);
    assert_eq!(all_2d(0.0, v(0.0, 1.0), v(5.0, 0.0), &sq(), z), [true; 3]); // on the edge
                                                                            // edge_detect with T = 0 (the paper's empty interval (T, 0) would be [0, 0] here).
    assert!(edge_detect(0.0, v(1.0, 0.0), z, v(0.0, 0.0), v(2.0, 0.0), z, z, F).unwrap());
    assert!(!edge_detect(0.0, v(1.0, 0.5), z, v(0.0, 0.0), v(2.0, 0.0), z, z, F).unwrap());
    let l = intervals(0.0, v(1.0, 1.0), z, &sq(), &[z; 4]);
    assert_eq!(l.as_slice(), &[Interval::new(0.0, 0.0)]);
}

#[test]
fn entering_exactly_at_t() {
    let z = Vect2::ZERO;
    // Horizontally: reaches the left side at exactly T = 5.
    assert_eq!(all_2d(5.0, v(-5.0, 1.0), v(1.0, 0.0), &sq(), z), [true; 3]);
    // Vertically: climbing at 0.1 from 0 into a slab from 11 (0.1 is not a binary fraction,
    // so the crossing time rounds).
    let vs = [z; 4];
    for k in 1..200 {
        let t = k as f64 * 0.55;
        let vz = 0.1;
        let pmin = t * vz; // the slab's floor, reached exactly at t (in the rounded data)
        let w = altitude_window(t, 0.0, vz, pmin, pmin + 10.0, 0.0).unwrap();
        assert!(w.contains(t), "window {:?} misses T = {}", w, t);
        assert!(detect_3d(
            t,
            v(1.0, 1.0),
            z,
            0.0,
            vz,
            &sq(),
            &vs,
            pmin,
            pmin + 10.0,
            0.0,
            BUFF,
            F
        )
        .unwrap());
    }
}

#[test]
fn equal_vertical_speeds() {
    let z = Vect2::ZERO;
    let vs = [z; 4];
    let inside = v(1.0, 1.0);
    for (sz, expect) in [
        (5.0, true),
        (0.0, true),
        (10.0, true),
        (-0.001, false),
        (10.001, false),
    ] {
        // The point and the slab [0, 10] both climb at 3.
        let w = altitude_window(7.0, sz, 3.0, 0.0, 10.0, 3.0).unwrap();
        assert_eq!(!w.is_empty(), expect, "sz = {sz}");
        assert_eq!(
            detect_3d(7.0, inside, z, sz, 3.0, &sq(), &vs, 0.0, 10.0, 3.0, BUFF, F),
            Ok(expect)
        );
        assert_eq!(
            detect_exit_3d(7.0, inside, z, sz, 3.0, &sq(), &vs, 0.0, 10.0, 3.0, BUFF, F),
            Ok(!expect)
        );
    }
}

#[test]
fn a_vertex_straight_above_the_point_on_the_ray() {
    // A diamond whose top vertex (0, 2) and bottom vertex (0, -2) lie on the vertical line of s.
    let d = [v(0.0, -2.0), v(2.0, 0.0), v(0.0, 2.0), v(-2.0, 0.0)];
    assert_eq!(definitely_inside(&d, v(0.0, 0.0), BUFF), Ok(true));
    assert_eq!(definitely_outside(&d, v(0.0, 0.0), BUFF), Ok(false));
    assert_eq!(definitely_outside(&d, v(0.0, -3.0), BUFF), Ok(true));
    assert_eq!(definitely_outside(&d, v(0.0, 3.0), BUFF), Ok(true));
    assert_eq!(num_cross(&d, v(0.0, 0.0)), Ok(1));
    assert_eq!(num_cross(&d, v(0.0, -3.0)), Ok(2));
    // A vertex within BUFF of the ray, not on it: the perturbation moves it off.
    let e = [v(0.0, -2.0), v(2.0, 0.0), v(0.0005, 2.0), v(-2.0, 0.0)];
    assert_eq!(definitely_inside(&e, v(0.0, 0.0), BUFF), Ok(true));
    assert_eq!(definitely_outside(&e, v(0.0, -3.0), BUFF), Ok(true));
    // A square's side on the ray's line (a vertical edge above the point).
    assert_eq!(definitely_outside(&sq(), v(0.0, -1.0), BUFF), Ok(true));
    assert_eq!(definitely_outside(&sq(), v(2.0, -1.0), BUFF), Ok(true));
}
