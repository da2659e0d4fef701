//! The generated `is_unsafe` agrees with `Formula::eval` of the generated region everywhere we
//! look: a grid, random points, and points within a few ulps of the boundary.

use corners_codegen_example::is_unsafe;
use corners_expr::Formula;

fn region() -> Formula {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../acasx.corners");
    let src = std::fs::read_to_string(path).expect("examples/acasx.corners is readable");
    let spec = corners_lang::parse(&src, path).expect("the example parses");
    corners_region::generate(&spec)
        .expect("the example generates")
        .formula
}

fn eval(f: &Formula, x: f64, y: f64) -> Option<bool> {
    f.eval(&[("xo", x), ("yo", y)]).ok()
}

/// A small deterministic generator (xorshift64*), so the test needs no crate.
struct Rng(u64);
impl Rng {
    fn next(&mut self) -> f64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        (self.0.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 11) as f64 / (1u64 << 53) as f64
    }
}

#[test]
fn generated_checker_agrees_with_eval() {
    let f = region();
    let (xmin, xmax, ymin, ymax) = (-6.0, 12.0, -4.0, 14.0);
    let mut points = Vec::new();
    for i in 0..=120 {
        for j in 0..=120 {
            points.push((
                xmin + (xmax - xmin) * f64::from(i) / 120.0,
                ymin + (ymax - ymin) * f64::from(j) / 120.0,
            ));
        }
    }
    let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
    for _ in 0..20_000 {
        points.push((
            xmin + (xmax - xmin) * rng.next(),
            ymin + (ymax - ymin) * rng.next(),
        ));
    }
    // Boundary points: bisect between grid neighbours with different verdicts.
    let mut boundary = Vec::new();
    for w in points.windows(2).take(14_000) {
        let ((x0, y0), (x1, y1)) = (w[0], w[1]);
        let (Some(a), Some(b)) = (eval(&f, x0, y0), eval(&f, x1, y1)) else {
            continue;
        };
        if a == b {
            continue;
        }
        let (mut lo, mut hi) = (0.0f64, 1.0f64);
        for _ in 0..60 {
            let mid = 0.5 * (lo + hi);
            let v = eval(&f, x0 + (x1 - x0) * mid, y0 + (y1 - y0) * mid);
            if v == Some(a) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        for t in [lo, hi] {
            boundary.push((x0 + (x1 - x0) * t, y0 + (y1 - y0) * t));
        }
    }
    assert!(
        boundary.len() > 20,
        "too few boundary points: {}",
        boundary.len()
    );
    points.extend(boundary);
    let mut checked = 0;
    for (x, y) in points {
        if let Some(want) = eval(&f, x, y) {
            assert_eq!(is_unsafe(x, y), want, "at ({x:e}, {y:e})");
            checked += 1;
        }
    }
    assert!(checked > 30_000, "only {checked} points were defined");
}

#[test]
fn figure1_export_equals_eq15() {
    // A 401 x 361 lattice over Figure 1's window, boundary lines included (steps of 1/20).
    let mut disagreements = Vec::new();
    for i in 0..=400 {
        for j in 0..=360 {
            let (x, y) = (-4.0 + i as f64 / 20.0, -14.0 + j as f64 / 20.0);
            if corners_codegen_example::eq15(x, y)
                != corners_codegen_example::figure1::is_unsafe(x, y)
            {
                disagreements.push((x, y));
            }
        }
    }
    assert!(disagreements.is_empty(), "{disagreements:?}");
}
