//! Snapshots of every example's generated formula (text) and statistics (issue #4), with the
//! invariants checked first: the formula evaluates, and every notch point is unsafe.

use corners::expr::Expr;

/// Values for the symbolic examples (the papers' numeric instances where they have one).
/// (None since the transition points of `transcendental` have a closed form in `a`.)
const SETS: &[(&str, &[(&str, &str)])] = &[];

fn generate(name: &str) -> corners::region::Region {
    let path = format!("{}/examples/{name}.corners", env!("CARGO_MANIFEST_DIR"));
    let src = std::fs::read_to_string(&path).expect("example exists");
    let mut spec = corners::lang::parse(&src, &path).unwrap_or_else(|e| panic!("{e}"));
    if let Some((_, sets)) = SETS.iter().find(|(n, _)| *n == name) {
        let sets: Vec<(String, Expr)> = sets
            .iter()
            .map(|(k, v)| (k.to_string(), corners::lang::parse_expr(v).expect("value")))
            .collect();
        spec = spec.instantiate(&sets).unwrap_or_else(|e| panic!("{e}"));
    }
    corners::region::generate(&spec).unwrap_or_else(|e| panic!("{name}: {e}"))
}

fn snapshot(name: &str) {
    let region = generate(name);
    let params: Vec<(&str, f64)> = Vec::new();
    assert!(region.stats.atoms > 0);
    if region.params.is_empty() {
        for notch in &region.notches {
            let (x, y) = (
                notch.at.0.eval(params.as_slice()).expect("numeric"),
                notch.at.1.eval(params.as_slice()).expect("numeric"),
            );
            assert!(
                region
                    .formula
                    .eval(&[("xo", x), ("yo", y)])
                    .expect("evaluates"),
                "{name}: the notch point ({x}, {y}) is on the trajectory, so unsafe"
            );
        }
    }
    let s = region.stats;
    let text = format!(
        "pieces: {}\ntransition points: {}\nclauses: {}\natoms: {}\ncases: {}\n\
         transition points at: {}\n\n{}\n",
        s.pieces,
        s.transition_points,
        s.clauses,
        s.atoms,
        s.cases,
        region
            .transition_points
            .iter()
            .map(|t| format!("({}, {})", t.point.0, t.point.1))
            .collect::<Vec<_>>()
            .join(", "),
        region.formula
    );
    insta::assert_snapshot!(name, text);
}

#[test]
fn figure1() {
    snapshot("figure1");
}

#[test]
fn acasx() {
    snapshot("acasx");
}

#[test]
fn uav() {
    snapshot("uav");
}

#[test]
fn dubins() {
    snapshot("dubins");
}

#[test]
fn asymmetric() {
    snapshot("asymmetric");
}

#[test]
fn xofy() {
    snapshot("xofy");
}

#[test]
fn transcendental() {
    snapshot("transcendental");
}

#[test]
fn exp_symbolic() {
    snapshot("exp_symbolic");
}

#[test]
fn obstacle_area() {
    snapshot("obstacle_area");
}

#[test]
fn acasx_symbolic() {
    snapshot("acasx_symbolic");
}

#[test]
fn uav_symbolic() {
    snapshot("uav_symbolic");
}

#[test]
fn dubins_symbolic() {
    snapshot("dubins_symbolic");
}

#[test]
fn dubins_symbolic_hexagon() {
    snapshot("dubins_symbolic_hexagon");
}

#[test]
fn quartic_symbolic() {
    snapshot("quartic_symbolic");
}
