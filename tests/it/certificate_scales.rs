//! The interval certificate (src/verify/certificate.rs) at extreme scales: the examples
//! `figure1`, `uav` and `transcendental` written scaled by 1e-6 and 1e6 and translated to a
//! centre at (1e7, 1e7), certified with delta and window scaled alike. Every proved cell is
//! checked against arithmetic that does not share the certificate's `f64` enclosures:
//! - the formula at the cell's four corners, decided exactly ([`compare::decide`]: exact
//!   rationals and algebra, rational enclosures);
//! - an unsafe cell: the recorded witness `t0` (an `f64`, read as the exact rational it is)
//!   lies in its piece's domain and puts each corner inside `c_k(t0) + P`, every edge's cross
//!   product's sign decided exactly; and the independent brute-force oracle (crates/oracle)
//!   says unsafe at the centre;
//! - a safe cell: the oracle says safe at the centre and never unsafe at a corner.
//!
//! And a mutant, the formula moved down by `2 delta` plus a relative 1e-9 of the scale, is
//! refuted: a point in the middle of the strip between the two sets is farther than `delta`
//! from both boundaries, so the certificate may not excuse it; the counterexample cell is then
//! checked the same way.

use corners::expr::compare::{compare, decide, sign};
use corners::expr::{Expr, Formula, Rational};
use corners::lang::{Axis, Spec};
use corners::region::Region;
use corners::verify::{certify, Certificate, CertificateOptions, Disagreement, ProvedCell};
use corners_oracle::{Oracle, Verdict};
use std::cmp::Ordering;

/// A placement: the scale `s` (spec text and `f64`) and the centre `(X, Y)`.
struct Placement {
    s: &'static str,
    sf: f64,
    centre: (i64, i64),
}

const PLACEMENTS: [Placement; 4] = [
    Placement {
        s: "1",
        sf: 1.0,
        centre: (0, 0),
    },
    Placement {
        s: "(1/1000000)",
        sf: 1e-6,
        centre: (0, 0),
    },
    Placement {
        s: "1000000",
        sf: 1e6,
        centre: (0, 0),
    },
    Placement {
        s: "1",
        sf: 1.0,
        centre: (10_000_000, 10_000_000),
    },
];

/// An example written at a placement: `s` the scale, `(X, Y)` the centre; the natural example
/// is `s = 1` at the origin (examples/NAME.corners, `a = 1` for transcendental).
fn scaled(name: &str, s: &str, (x0, y0): (i64, i64)) -> String {
    match name {
        "figure1" => format!(
            "vehicle rectangle(4*{s}, 2*{s})\n\
             trajectory\n\
             \x20   y = -2*(x - {x0}) + {y0}         for {x0} <= x <= {x0} + 5*{s}\n\
             \x20   y = (x - {x0}) - 15*{s} + {y0}   for x > {x0} + 5*{s}\n"
        ),
        "uav" => format!(
            "vehicle regular(6, 2*{s})\n\
             trajectory\n\
             \x20   y = sqrt(100*{s}^2 - (x - {x0})^2) + {y0}   for {x0} + 5*{s} < x <= {x0} + 10*{s}\n\
             \x20   y = -sqrt(3)*(x - {x0} - 5*{s})/3 + 5*sqrt(3)*{s} + {y0}   for x <= {x0} + 5*{s}\n"
        ),
        "transcendental" => format!(
            "vehicle regular(6, {s}/2)\n\
             trajectory\n\
             \x20   y = {s}*sin((x - {x0})/{s}) + {y0}   for {x0} <= x <= {x0} + 2*pi*{s}\n\
             \x20   y = {s}*(1 - exp(2*pi - (x - {x0})/{s})) + {y0}   for x > {x0} + 2*pi*{s}\n"
        ),
        _ => unreachable!("no scaled text for {name}"),
    }
}

const NAMES: [&str; 3] = ["figure1", "uav", "transcendental"];

fn load(text: &str) -> (Spec, Region) {
    let spec = corners::lang::parse(text, "scaled.corners").expect("the scaled spec parses");
    let region = corners::region::generate(&spec).expect("generates");
    (spec, region)
}

/// The window and delta of a placement: the natural example's default window and delta
/// (longer side / 200), mapped by `p -> s p + centre`.
fn window_and_delta(name: &str, at: &Placement) -> ([f64; 4], f64) {
    let (spec, region) = load(&scaled(name, "1", (0, 0)));
    let w = corners::plot::default_window(&spec, &region);
    let (cx, cy) = (at.centre.0 as f64, at.centre.1 as f64);
    let window = [
        at.sf * w[0] + cx,
        at.sf * w[1] + cx,
        at.sf * w[2] + cy,
        at.sf * w[3] + cy,
    ];
    let delta = at.sf * (w[1] - w[0]).max(w[3] - w[2]) / 200.0;
    (window, delta)
}

fn exact(v: f64) -> Expr {
    Expr::num(Rational::from_float(v).expect("a finite f64"))
}

/// The formula's exact value at the `f64` point `(x, y)` (`None`: a tie left undecided).
fn formula_at(formula: &Formula, x: f64, y: f64) -> Option<bool> {
    decide(&formula.subs_all(&[("xo".to_string(), exact(x)), ("yo".to_string(), exact(y))]))
}

/// Whether piece `k` at exactly `t0` puts `(x, y)` in `c_k(t0) + P`, decided exactly: `t0`
/// in the domain and every edge's cross product of the same weak sign (`P` is convex and
/// non-degenerate, so the signed sum of the cross products, twice its area, is not 0).
fn covers(spec: &Spec, region: &Region, (k, t0): (usize, f64), x: f64, y: f64) -> Option<bool> {
    let piece = &spec.pieces[k];
    let t = exact(t0);
    let in_lo = piece.lo.as_ref().map_or(Some(true), |b| {
        let o = compare(&t, &b.value)?;
        Some(o == Ordering::Greater || (b.inclusive && o == Ordering::Equal))
    })?;
    let in_hi = piece.hi.as_ref().map_or(Some(true), |b| {
        let o = compare(&t, &b.value)?;
        Some(o == Ordering::Less || (b.inclusive && o == Ordering::Equal))
    })?;
    if !(in_lo && in_hi) {
        return Some(false);
    }
    let ft = piece
        .f
        .subs_all(&[(piece.var.name().to_string(), t.clone())]);
    let (cx, cy) = match piece.var {
        Axis::X => (t, ft),
        Axis::Y => (ft, t),
    };
    let (dx, dy) = (exact(x) - cx, exact(y) - cy);
    let n = region.polygon.len();
    let (mut pos, mut neg) = (false, false);
    for i in 0..n {
        let (a, b) = (&region.polygon[i], &region.polygon[(i + 1) % n]);
        let cross = (b.0.clone() - a.0.clone()) * (dy.clone() - a.1.clone())
            - (b.1.clone() - a.1.clone()) * (dx.clone() - a.0.clone());
        match sign(&cross)? {
            Ordering::Greater => pos = true,
            Ordering::Less => neg = true,
            Ordering::Equal => {}
        }
    }
    Some(!(pos && neg))
}

fn corners_of(c: &[f64; 4]) -> [(f64, f64); 4] {
    [(c[0], c[2]), (c[0], c[3]), (c[1], c[2]), (c[1], c[3])]
}

fn centre_of(c: &[f64; 4]) -> (f64, f64) {
    (0.5 * (c[0] + c[1]), 0.5 * (c[2] + c[3]))
}

/// The oracle of a scaled spec, its margin scaled too (its default margin is relative to
/// `1 + |O| + radius`, too coarse for a vehicle a micrometre wide).
fn oracle(spec: &Spec, at: &Placement) -> Oracle {
    let mut o = Oracle::new(spec).expect("a numeric spec");
    o.margin *= at.sf.min(1.0);
    o
}

/// Checks one proved cell (see the module documentation); `what` names it in failures.
fn check_cell(spec: &Spec, region: &Region, oracle: &Oracle, c: &ProvedCell, what: &str) {
    for (x, y) in corners_of(&c.cell) {
        assert_eq!(
            formula_at(&region.formula, x, y),
            Some(c.unsafe_),
            "{what}: the formula's exact value at the corner ({x:e}, {y:e}) of {c:?}"
        );
        if c.unsafe_ {
            let w = c.witness.expect("an unsafe cell has a witness");
            assert_eq!(
                covers(spec, region, w, x, y),
                Some(true),
                "{what}: the witness does not cover the corner ({x:e}, {y:e}) of {c:?} exactly"
            );
        } else {
            assert_ne!(
                oracle.classify((x, y)),
                Verdict::Unsafe,
                "{what}: the oracle reaches the corner ({x:e}, {y:e}) of the safe {c:?}"
            );
        }
    }
    let expected = if c.unsafe_ {
        Verdict::Unsafe
    } else {
        Verdict::Safe
    };
    assert_eq!(
        oracle.classify(centre_of(&c.cell)),
        expected,
        "{what}: the oracle at the centre of {c:?}"
    );
}

fn run(spec: &Spec, region: &Region, window: [f64; 4], delta: f64) -> Certificate {
    let opts = CertificateOptions {
        window: Some(window),
        delta: Some(delta),
        record: true,
        ..Default::default()
    };
    certify(spec, region, &opts).expect("runs")
}

/// At most this many proved cells of each run are checked (evenly spread over the run).
const CHECKED: usize = 60;

#[test]
fn the_certificate_holds_at_extreme_scales_by_exact_arithmetic() {
    for name in NAMES {
        let mut natural_cells = 0;
        for at in &PLACEMENTS {
            let what = format!("{name} at scale {} centre {:?}", at.s, at.centre);
            let (spec, region) = load(&scaled(name, at.s, at.centre));
            let (window, delta) = window_and_delta(name, at);
            let cert = run(&spec, &region, window, delta);
            assert!(cert.passed(), "{what}: {cert}");
            assert!(cert.proved_area > 0.97, "{what}: {cert}");
            assert!(cert.near_boundary > 0, "{what}: {cert}");
            assert_eq!(cert.proved, cert.proved_cells.len(), "{what}");
            // The work does not depend on the scale (no fixed cell size or tolerance).
            if at.sf == 1.0 && at.centre == (0, 0) {
                natural_cells = cert.cells;
            } else {
                let ratio = cert.cells as f64 / natural_cells as f64;
                assert!(
                    (0.5..2.0).contains(&ratio),
                    "{what}: {} cells, {natural_cells} at the natural scale",
                    cert.cells
                );
            }
            let oracle = oracle(&spec, at);
            let step = cert.proved_cells.len().div_ceil(CHECKED).max(1);
            let (mut inside, mut outside) = (0, 0);
            for c in cert.proved_cells.iter().step_by(step) {
                check_cell(&spec, &region, &oracle, c, &what);
                if c.unsafe_ {
                    inside += 1;
                } else {
                    outside += 1;
                }
            }
            assert!(
                inside > 0 && outside > 0,
                "{what}: {inside} unsafe, {outside} safe cells checked"
            );
        }
    }
}

#[test]
fn a_mutant_beyond_twice_delta_is_refuted_at_extreme_scales() {
    for name in NAMES {
        for at in &PLACEMENTS[1..] {
            let what = format!("{name} at scale {} centre {:?}", at.s, at.centre);
            let (spec, region) = load(&scaled(name, at.s, at.centre));
            let (window, delta) = window_and_delta(name, at);
            let scale = (window[1] - window[0]).max(window[3] - window[2]);
            let d = 2.0 * delta + 1e-9 * scale;
            // The formula's unsafe set moved down by d.
            let moved = region
                .formula
                .subs_all(&[("yo".to_string(), Expr::sym("yo") + exact(d))]);
            let wrong = Region {
                formula: moved.clone(),
                ..region.clone()
            };
            let cert = run(&spec, &wrong, window, delta);
            let Some((cell, kind)) = cert.refuted else {
                panic!("{what}: the mutant moved by {d:e} is not refuted: {cert}");
            };
            assert!(!cert.passed(), "{what}");
            let oracle = oracle(&spec, at);
            let says_unsafe = kind == Disagreement::FalseAlarm;
            for (x, y) in corners_of(&cell) {
                assert_eq!(
                    formula_at(&moved, x, y),
                    Some(says_unsafe),
                    "{what}: the mutant at the corner ({x:e}, {y:e}) of the refuted {cell:?}"
                );
                if says_unsafe {
                    assert_ne!(oracle.classify((x, y)), Verdict::Unsafe, "{what}: {cell:?}");
                } else {
                    let w = cert
                        .refuted_witness
                        .expect("a missed detection has a witness");
                    assert_eq!(
                        covers(&spec, &region, w, x, y),
                        Some(true),
                        "{what}: {cell:?}"
                    );
                }
            }
            let expected = if says_unsafe {
                Verdict::Safe
            } else {
                Verdict::Unsafe
            };
            assert_eq!(
                oracle.classify(centre_of(&cell)),
                expected,
                "{what}: the oracle at the centre of the refuted {cell:?}"
            );
        }
    }
}

/// The generator's formula at every placement agrees with the oracle of the natural example
/// at the mapped points of a grid over the window (where the oracle is certain): the cheap
/// form of the missed detection the certificate found at scale 1e-6 (a wrong active corner
/// on the unbounded `exp` piece, where the generator sampled the slope at fixed steps 1..128).
#[test]
fn the_generated_formula_at_every_placement_matches_the_oracle() {
    for name in NAMES {
        let (natural, _) = load(&scaled(name, "1", (0, 0)));
        let natural_oracle = Oracle::new(&natural).expect("numeric");
        for at in &PLACEMENTS[1..] {
            let what = format!("{name} at scale {} centre {:?}", at.s, at.centre);
            let (_, region) = load(&scaled(name, at.s, at.centre));
            let (w, _) = window_and_delta(name, &PLACEMENTS[0]);
            let (cx, cy) = (at.centre.0 as f64, at.centre.1 as f64);
            let mut checked = 0;
            for i in 0..=48 {
                for j in 0..=24 {
                    let x = w[0] + (w[1] - w[0]) * i as f64 / 48.0;
                    let y = w[2] + (w[3] - w[2]) * j as f64 / 24.0;
                    let truth = match natural_oracle.classify((x, y)) {
                        Verdict::Unsafe => true,
                        Verdict::Safe => false,
                        Verdict::Uncertain => continue,
                    };
                    let (xs, ys) = (at.sf * x + cx, at.sf * y + cy);
                    // The oracle is certain only farther than its margin (1e-11 relative) from
                    // the boundary, far beyond the rounding of the mapped point and of f64
                    // evaluation.
                    let says = region
                        .formula
                        .eval(&[("xo", xs), ("yo", ys)])
                        .expect("numeric formula");
                    assert_eq!(
                        says, truth,
                        "{what}: at ({xs:e}, {ys:e}), natural ({x}, {y})"
                    );
                    checked += 1;
                }
            }
            assert!(checked > 1000, "{what}: {checked} points");
        }
    }
}
