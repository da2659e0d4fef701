//! Specs that used to be pathologically slow generate correct regions (issue 15, item 9).

use corners_region::generate;

fn region(src: &str) -> corners_region::Region {
    let spec = corners_lang::parse(src, "t.corners").unwrap_or_else(|e| panic!("{e}"));
    generate(&spec).unwrap_or_else(|e| panic!("{e}"))
}

fn unsafe_at(r: &corners_region::Region, env: &[(&str, f64)]) -> bool {
    r.formula.eval(env).expect("evaluates")
}

#[test]
fn unused_parameters_do_not_change_the_region() {
    let mut src: String = (0..300).map(|k| format!("param p{k} > 0\n")).collect();
    src += "vehicle rectangle(2, 1)\ntrajectory\n    y = x for 0 <= x <= 1\n";
    let r = region(&src);
    assert!(unsafe_at(&r, &[("xo", 0.5), ("yo", 0.5)]));
    assert!(!unsafe_at(&r, &[("xo", 5.0), ("yo", -5.0)]));
}

#[test]
fn a_parameter_linked_through_assumptions_still_bounds_the_cases() {
    // `a` is used; `u` is not, but bounds `a` below 1 through `a < u`, `u < 1`.
    let src = "param u > 0, u < 1\nparam a > 0, a < u\nvehicle rectangle(2, 1)\ntrajectory\n    y = a*x for 0 <= x <= 1\n";
    let r = region(src);
    assert!(unsafe_at(&r, &[("a", 0.5), ("xo", 1.0), ("yo", 0.5)]));
    assert!(!unsafe_at(&r, &[("a", 0.5), ("xo", 1.0), ("yo", 3.0)]));
}

#[test]
fn a_bound_below_the_smallest_f64_generates() {
    let r = region("param c > 0, c < 1e-400\nvehicle rectangle(2, 1)\ntrajectory\n    y = c*x^2 for 0 <= x <= 1\n");
    assert!(unsafe_at(&r, &[("c", 0.0), ("xo", 0.5), ("yo", 0.0)]));
}

#[test]
fn a_sum_of_two_thousand_powers_generates() {
    let sum: Vec<String> = (1..=2_000).map(|k| format!("x^{k}")).collect();
    let src = format!(
        "vehicle rectangle(2, 1)\ntrajectory\n    y = {} for 0 <= x <= 1/2\n",
        sum.join(" + ")
    );
    let r = region(&src);
    // At x = 1/2 the sum is 1 - 2^-2000, within rounding of 1.
    assert!(unsafe_at(&r, &[("xo", 0.5), ("yo", 1.0)]));
    assert!(!unsafe_at(&r, &[("xo", 0.5), ("yo", 3.0)]));
}
