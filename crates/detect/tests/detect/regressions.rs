//! Named regressions: encounters where rounding once decided the verdict (issue 11).

use corners_detect::*;

fn v(a: [f64; 2]) -> Vect2 {
    Vect2::from(a)
}

/// A 58 km relative path against a 4 km triangle with BUFF = 1e-4 m: the division-free
/// quadratic minimum of `segments_close` once compared terms of 1e41 with a bound of 1e26
/// and missed the crossing (brute force: inside for t in about [22.6, 28.4]).
#[test]
fn issue_11_long_relative_path_through_a_triangle_is_detected() {
    let poly = [
        [1814.92115677574, 420.4123244566812],
        [-1095.3536185096366, 530.4848035178732],
        [814.4676361225646, -1722.0077742607823],
    ]
    .map(v);
    let vel = v([-4.169821929695921, 58.89599584617861]);
    let vels = [vel; 3];
    let (s, sv) = (
        v([2281.790429573707, 5516.715815120532]),
        v([-83.13141806864144, -164.0586186864576]),
    );
    let t = 270.4088087019962;
    let got = detect_3d(
        t,
        s,
        sv,
        2016.5527691834209,
        0.0,
        &poly,
        &vels,
        833.7239111335589,
        3296.4226711475762,
        -1.107891925893989,
        0.0001,
        0.001,
    );
    assert_eq!(got, Ok(true));
    // The brute-force witness: at t = 25 the point is inside the moving triangle, and the
    // aircraft's altitude is in the slab.
    let tw = 25.0;
    let p = s.linear(sv, tw);
    let moved: Vec<Vect2> = poly.iter().map(|q| q.linear(vel, tw)).collect();
    assert!(crate::oracle::inside(&moved, p));
    let z = 2016.5527691834209;
    assert!(833.7239111335589 + tw * -1.107891925893989 <= z);
    // The predicate that lost it: the relative path over the altitude window crosses an edge.
    let rel = sv - vel;
    let w = altitude_window(
        t,
        z,
        0.0,
        833.7239111335589,
        3296.4226711475762,
        -1.107891925893989,
    )
    .unwrap();
    let (q0, q1) = (s.linear(rel, w.lo), s.linear(rel, w.hi));
    let crossed =
        (0..3).filter(|&i| segments_close(q0, q1, poly[i], poly[(i + 1) % 3], 0.0001) == Ok(true));
    assert!(crossed.count() >= 1);
}

/// Nearly parallel segments 7,609 apart: `c² − 4ab` cancelled to noise and called them closer
/// than 0.1, which made `well_formed` refuse valid cells.
#[test]
fn issue_11_nearly_parallel_far_segments_are_not_close() {
    let (c, d) = (v([5380.634174, 0.0]), v([0.0, 5380.634173602886]));
    let (e, f) = (v([-5380.634173602855, 1e-12]), v([0.0, -5380.6341736029]));
    assert_eq!(segments_close(c, d, e, f, 0.1), Ok(false));
    // The diamond they bound is well formed, so the detectors accept it.
    let diamond = [c, d, e, f];
    assert_eq!(well_formed(&diamond, 0.1, DEFAULT_KAPPA), Ok(true));
    let vels = [Vect2::ZERO; 4];
    let hit = detect_3d(
        60.0,
        v([-9000.0, 0.0]),
        v([100.0, 0.0]),
        50.0,
        0.0,
        &diamond,
        &vels,
        0.0,
        100.0,
        0.0,
        0.1,
        1e-3,
    );
    assert_eq!(hit, Ok(true));
}

/// A rigid square at 9.3e6 m and a path that touches its vertex 1 exactly at t = 1 (the
/// shrunk case of `vertex_touching_paths_far_out_are_detected`): the rounded relative path
/// `s + t·(v − vel)` was tested against the bare BUFF = 1e-9, below its rounding (ulp(9.3e6)
/// = 1.9e-9), and missed the touch.
#[test]
fn issue_11_vertex_touch_far_out_with_a_tiny_buffer_is_detected() {
    let poly = [
        [9266323.35921687, 9647307.048086645],
        [9266324.744213194, 9647306.906416545],
        [9266324.877609802, 9647308.294902354],
        [9266323.501388652, 9647308.419948965],
    ]
    .map(v);
    let vels = [v([1.0, 0.0]); 4];
    let (s, sv) = (
        v([9266324.30905377, 9647306.549787022]),
        v([1.4351594243198633, 0.3566295225173235]),
    );
    // At t = 1 the point is vertex 1 (the property test checked it in integers).
    assert_eq!(s + sv, poly[1] + vels[1]);
    let t = 1.0004027985127824;
    let got = detect_3d(
        t,
        s,
        sv,
        -1.0,
        0.9997986412971018,
        &poly,
        &vels,
        -1.0,
        1.0,
        0.0,
        1e-9,
        1e-3,
    );
    assert_eq!(got, Ok(true));
    let same = detect_same_2d(t, s, sv, &poly, vels[0], 1e-9);
    assert_eq!(same, Ok(true));
}
