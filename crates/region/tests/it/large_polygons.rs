//! Large numeric regular polygons (issue 15, item 4): `regular(1000, 1)` on a parabola makes
//! 176 notches of 1000 sides each; the region must be generated quickly and be exact, which the
//! independent brute-force oracle checks at random points and points near the boundary.

use corners_lang::parse;
use corners_oracle::{Oracle, Pt, Rng, Verdict};
use corners_region::{generate, XO, YO};

/// Generate `vehicle regular(n, 1)` on `y = x^2` over `[0, 1]`, and compare the formula with
/// the oracle at `random` points of the window and about `near` points near the boundary.
/// Returns the number of points with a certain verdict.
fn agrees_with_oracle(n: u32, random: usize, near: usize, seed: u64) -> usize {
    let src = format!("vehicle regular({n}, 1)\ntrajectory\n    y = x^2 for 0 <= x <= 1\n");
    let spec = parse(&src, "<test>").unwrap_or_else(|e| panic!("{e}"));
    let region = generate(&spec).unwrap_or_else(|e| panic!("regular({n}): {e}"));
    let oracle = Oracle::new(&spec).unwrap_or_else(|e| panic!("regular({n}): {e}"));
    let mut rng = Rng::new(seed);
    let w = oracle.window(1.0, 0.5);
    let mut points: Vec<Pt> = (0..random)
        .map(|_| (rng.range(w.0, w.1), rng.range(w.2, w.3)))
        .collect();
    points.extend(oracle.near_boundary_points(&mut rng, near));
    let mut certain = 0;
    for p in points {
        let want = match oracle.classify(p) {
            Verdict::Unsafe => true,
            Verdict::Safe => false,
            Verdict::Uncertain => continue,
        };
        let got = region
            .formula
            .eval(&[(XO, p.0), (YO, p.1)])
            .unwrap_or_else(|e| panic!("regular({n}) at {p:?}: {e}"));
        assert_eq!(
            got, want,
            "regular({n}) at {p:?}: formula {got}, oracle {want}"
        );
        certain += 1;
    }
    certain
}

#[test]
fn regular_1000_generates_and_agrees_with_the_oracle() {
    let certain = agrees_with_oracle(1000, 24, 20, 15);
    assert!(certain >= 30, "only {certain} certain verdicts");
}

#[test]
fn regular_polygons_without_exact_vertices_agree_with_the_oracle() {
    // 7 and 20: angles outside the exact table (cos(2*pi/7), cos(pi/10)), every side on the
    // notch path that skips multiplying out; 12: exact vertices (sqrt(3)/2), the solved path.
    for (n, seed) in [(7, 1), (20, 2), (12, 3)] {
        let certain = agrees_with_oracle(n, 150, 150, seed);
        assert!(
            certain >= 200,
            "regular({n}): only {certain} certain verdicts"
        );
    }
}

/// A side with an irrational `dx` and a rational `dy` (the sides of `regular(12)` at its vertex
/// `(1, 0)`) is solved for `xo` and keeps its `yo` term: the obstacle at `(1.857, 1.401)` is
/// `0.946` from the end point `(1, 1)`, inside the polygon's inradius `cos(15 deg) = 0.966`.
/// The notch once lost the `yo` term and called the point safe.
#[test]
fn a_side_solved_for_xo_keeps_its_yo_term() {
    let src = "vehicle regular(12, 1)\ntrajectory\n    y = x^2 for 0 <= x <= 1\n";
    let region = generate(&parse(src, "<test>").expect("spec")).expect("region");
    let p = (1.8570737826732446, 1.4012307891393774);
    assert!(((p.0 - 1.0f64).hypot(p.1 - 1.0)) < 0.95);
    assert!(
        region.formula.eval(&[(XO, p.0), (YO, p.1)]).expect("value"),
        "the point inside the polygon at the end point is called safe"
    );
}
