//! Bad input is a typed error: never a panic, never a silent `false`.

use corners_detect::*;

fn sq() -> Vec<Vect2> {
    [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]]
        .map(Vect2::from)
        .to_vec()
}

/// `detect_3d` from `s` at rest with T = 1, altitudes [pmin, 1], no vertical speed and f = 1e-3:
/// the arguments these tests vary are the others.
fn detect_3d_at(
    s: Vect2,
    sz: f64,
    poly: &[Vect2],
    vels: &[Vect2],
    pmin: f64,
    buff: f64,
) -> Result<bool, DetectError> {
    detect_3d(
        1.0,
        s,
        Vect2::ZERO,
        sz,
        0.0,
        poly,
        vels,
        pmin,
        1.0,
        0.0,
        buff,
        1e-3,
    )
}

#[test]
fn nan_and_infinite_values_are_errors() {
    let p = sq();
    let nan = Vect2::new(f64::NAN, 0.0);
    assert_eq!(
        definitely_outside(&p, nan, 0.1),
        Err(DetectError::NonFinite { arg: "s" })
    );
    let mut q = p.clone();
    q[2].y = f64::INFINITY;
    assert_eq!(
        definitely_outside(&q, Vect2::ZERO, 0.1),
        Err(DetectError::NonFinite { arg: "poly" })
    );
    assert_eq!(
        quad_min_le_d(f64::NAN, 0.0, 0.0, 1.0),
        Err(DetectError::NonFinite { arg: "a" })
    );
    assert_eq!(
        near_edge(Vect2::ZERO, Vect2::ZERO, Vect2::ZERO, f64::NAN),
        Err(DetectError::NonFinite { arg: "buff" })
    );
    let z = [Vect2::ZERO; 4];
    assert_eq!(
        detect_3d_at(Vect2::ZERO, f64::NAN, &p, &z, 0.0, 0.1),
        Err(DetectError::NonFinite { arg: "sz" })
    );
    assert_eq!(
        detect_diff_2d(f64::INFINITY, Vect2::ZERO, Vect2::ZERO, &p, &z, 1e-3, 0.1),
        Err(DetectError::NonFinite { arg: "T" })
    );
}

#[test]
fn negative_time_is_an_error() {
    let p = sq();
    assert_eq!(
        detect_same_2d(-1.0, Vect2::ZERO, Vect2::ZERO, &p, Vect2::ZERO, 0.1),
        Err(DetectError::NegativeTime)
    );
    assert_eq!(
        dot_nn_lin(
            -1.0,
            Vect2::ZERO,
            Vect2::ZERO,
            Vect2::ZERO,
            Vect2::ZERO,
            Sign::Plus
        ),
        Err(DetectError::NegativeTime)
    );
    assert_eq!(
        altitude_window(-0.5, 0.0, 0.0, 0.0, 1.0, 0.0),
        Err(DetectError::NegativeTime)
    );
}

#[test]
fn non_positive_buffer_and_fraction_are_errors() {
    let p = sq();
    assert_eq!(
        definitely_outside(&p, Vect2::ZERO, 0.0),
        Err(DetectError::NonPositiveBuffer)
    );
    assert_eq!(
        definitely_inside(&p, Vect2::ZERO, -1.0),
        Err(DetectError::NonPositiveBuffer)
    );
    let z = [Vect2::ZERO; 4];
    assert_eq!(
        detect_diff_2d(1.0, Vect2::ZERO, Vect2::ZERO, &p, &z, 0.0, 0.1),
        Err(DetectError::NonPositiveFraction)
    );
    assert_eq!(well_formed(&p, 0.1, -0.1), Err(DetectError::InvalidAngle));
    assert_eq!(well_formed(&p, 0.1, 4.0), Err(DetectError::InvalidAngle));
}

#[test]
fn too_few_vertices_is_an_error() {
    let p = &sq()[..2];
    assert_eq!(
        definitely_outside(p, Vect2::ZERO, 0.1),
        Err(DetectError::TooFewVertices { found: 2 })
    );
    assert_eq!(
        well_formed(&[], 0.1, 0.0),
        Err(DetectError::TooFewVertices { found: 0 })
    );
    assert_eq!(
        num_cross(p, Vect2::ZERO),
        Err(DetectError::TooFewVertices { found: 2 })
    );
}

#[test]
fn velocity_count_mismatch_is_an_error() {
    let p = sq();
    let z = [Vect2::ZERO; 3];
    assert_eq!(
        detect_diff_2d(1.0, Vect2::ZERO, Vect2::ZERO, &p, &z, 1e-3, 0.1),
        Err(DetectError::VelocityCount {
            vertices: 4,
            velocities: 3
        })
    );
    assert_eq!(
        detect_3d_at(Vect2::ZERO, 0.0, &p, &z, 0.0, 0.1),
        Err(DetectError::VelocityCount {
            vertices: 4,
            velocities: 3
        })
    );
}

#[test]
fn clockwise_and_degenerate_polygons_are_errors() {
    let mut p = sq();
    p.reverse();
    let z = [Vect2::ZERO; 4];
    assert_eq!(
        definitely_outside(&p, Vect2::ZERO, 0.1),
        Err(DetectError::Clockwise)
    );
    assert_eq!(
        detect_same_2d(1.0, Vect2::ZERO, Vect2::ZERO, &p, Vect2::ZERO, 0.1),
        Err(DetectError::Clockwise)
    );
    assert_eq!(
        detect_3d_at(Vect2::ZERO, 0.0, &p, &z, 0.0, 0.1),
        Err(DetectError::Clockwise)
    );
    // well_formed is a predicate: a clockwise polygon is simply not well formed.
    assert_eq!(well_formed(&p, 0.1, 0.0), Ok(false));
    let flat = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0]].map(Vect2::from);
    assert_eq!(
        definitely_outside(&flat, Vect2::ZERO, 0.1),
        Err(DetectError::ZeroArea)
    );
}

#[test]
fn bad_altitude_range_and_ill_formed_polygons_are_errors() {
    let p = sq();
    let z = [Vect2::ZERO; 4];
    assert_eq!(
        detect_3d_at(Vect2::ZERO, 0.0, &p, &z, 2.0, 0.1),
        Err(DetectError::InvalidAltitudeRange)
    );
    // vertices closer than 2·BUFF
    assert!(matches!(
        detect_3d_at(Vect2::ZERO, 0.0, &p, &z, 0.0, 1.5),
        Err(DetectError::NotWellFormed(Defect::CloseVertices { .. }))
    ));
    // a warping polygon whose vertex 2 sweeps through edge 0 within T: a verdict, with the
    // defect as a warning; the strict constructor refuses it
    let vs = [[0.0, 0.0], [0.0, 0.0], [0.0, -3.0], [0.0, 0.0]].map(Vect2::from);
    let det = |s: Vect2| detect_3d_at(s, 0.0, &p, &vs, 0.0, 0.01);
    assert_eq!(det(Vect2::new(1.0, 1.0)), Ok(true));
    assert_eq!(det(Vect2::new(9.0, 9.0)), Ok(false));
    let warp = Polygon3d::new(&p, &vs, 0.0, 1.0, 0.0, 0.01, 1e-3, 1.0).unwrap();
    assert!(matches!(warp.warning(), Some(Defect::SweepsEdge { .. })));
    assert!(matches!(
        Polygon3d::new_strict(&p, &vs, 0.0, 1.0, 0.0, 0.01, 1e-3, 1.0),
        Err(DetectError::NotWellFormed(Defect::SweepsEdge { .. }))
    ));
    assert_eq!(
        Polygon3d::new(&p, &vs, 0.0, 1.0, 0.0, 0.01, 1e-3, 0.1)
            .unwrap()
            .warning(),
        None
    );
    let poly = Polygon3d::new(&p, &z, 0.0, 1.0, 0.0, 0.01, 1e-3, 5.0).unwrap();
    assert_eq!(
        poly.detect_3d(6.0, Vect2::ZERO, Vect2::ZERO, 0.0, 0.0),
        Err(DetectError::HorizonExceeded)
    );
}

#[test]
fn errors_display_what_to_fix() {
    let e = DetectError::VelocityCount {
        vertices: 4,
        velocities: 3,
    };
    assert_eq!(
        e.to_string(),
        "3 velocities given for 4 vertices (need one per vertex)"
    );
    assert!(DetectError::NotWellFormed(Defect::NotCounterclockwise)
        .to_string()
        .contains("counterclockwise"));
}
