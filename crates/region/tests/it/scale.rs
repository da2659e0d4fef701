//! Scale does not matter to exact geometry: tiny and huge vehicles generate (issue 15, item 3).

use corners_expr::Expr;
use corners_region::generate;

/// The spec with this vehicle on `y = x` for `0 <= x <= 1`, scaled by `s` in x and y.
fn spec(vehicle: &str, s: &str) -> corners_lang::Spec {
    let src = format!("vehicle {vehicle}\ntrajectory\n    y = x for 0 <= x <= {s}\n");
    corners_lang::parse(&src, "scale.corners").expect("parses")
}

#[test]
fn rectangles_from_1e_minus_12_to_1e155_have_their_four_corners() {
    for s in ["1e-12", "1e-6", "1", "1e155"] {
        let region = generate(&spec(&format!("rectangle({s}, {s})"), s))
            .unwrap_or_else(|e| panic!("rectangle({s}, {s}): {e}"));
        assert_eq!(region.polygon.len(), 4, "{s}");
        let half = corners_lang::parse_expr(s).unwrap() * Expr::rat(1, 2);
        assert!(
            region.polygon.contains(&(half.clone(), half.clone())),
            "{s}: {:?}",
            region.polygon
        );
        // The trajectory's start is unsafe, a point two sizes away is not (exact evaluation
        // would be needed beyond f64; up to 1e155 the values are representable).
        let v: f64 = s.parse().unwrap();
        let at = |x: f64, y: f64| {
            region
                .formula
                .eval(&[("xo", x), ("yo", y)])
                .expect("evaluates")
        };
        assert!(at(0.0, 0.0), "{s}");
        assert!(!at(-3.0 * v, 3.0 * v), "{s}");
    }
}

#[test]
fn a_hexagon_of_radius_1e300_has_six_vertices() {
    let region = generate(&spec("regular(6, 1e300)", "1e300")).expect("generates");
    assert_eq!(region.polygon.len(), 6);
}

#[test]
fn a_tiny_hexagon_has_six_vertices() {
    let region = generate(&spec("regular(6, 1e-100)", "1e-100")).expect("generates");
    assert_eq!(region.polygon.len(), 6);
}
