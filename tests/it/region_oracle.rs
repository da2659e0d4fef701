//! The region generator against the independent brute-force oracle of the implicit
//! formulation (issue #4), and the oracle's own self-tests on hand-derived instances.
//!
//! Heavier runs (more points per instance, more instances): `CORNERS_ORACLE_HEAVY=1`.

use corners_oracle as oracle;

use corners::expr::{Expr, Formula};
use corners::lang::{Axis, Shape, Spec};
use oracle::build::{bound, piece, poly, q, rect, spec, yx};
use oracle::random_instances::{instance, instances};
use oracle::{polygon_level, spec_text, Oracle, Pt, Rng, Verdict};
use std::path::Path;
use std::time::Instant;

fn heavy() -> bool {
    std::env::var("CORNERS_ORACLE_HEAVY").is_ok_and(|v| v == "1")
}

fn x() -> Expr {
    Expr::sym("x")
}

fn y() -> Expr {
    Expr::sym("y")
}

// ---------------------------------------------------------------------------------------------
// Hand-derived instances: the unsafe region as a union of convex polygons given by half-planes
// ---------------------------------------------------------------------------------------------

/// Half-plane `a x + b y <= c`.
type Half = (f64, f64, f64);

/// `min over convex parts of max over their half-planes of the normalised excess`: `<= 0` iff
/// in the union; `|level| >= e` implies the point is at least `e` from the union's boundary.
fn union_level(parts: &[Vec<Half>], p: Pt) -> f64 {
    parts
        .iter()
        .map(|hs| {
            hs.iter()
                .map(|&(a, b, c)| (a * p.0 + b * p.1 - c) / a.hypot(b))
                .fold(f64::NEG_INFINITY, f64::max)
        })
        .fold(f64::INFINITY, f64::min)
}

struct Hand {
    name: &'static str,
    spec: Spec,
    truth: Vec<Vec<Half>>,
    window: (f64, f64, f64, f64),
}

fn hand_instances() -> Vec<Hand> {
    let sq = || rect(q(2, 1), q(2, 1));
    vec![
        Hand {
            name: "horizontal segment, square",
            spec: spec(sq(), Shape::Point, vec![yx(q(0, 1), q(0, 1), q(4, 1))]),
            truth: vec![vec![
                (-1.0, 0.0, 1.0),
                (1.0, 0.0, 5.0),
                (0.0, -1.0, 1.0),
                (0.0, 1.0, 1.0),
            ]],
            window: (-3.0, 7.0, -3.0, 3.0),
        },
        Hand {
            name: "diagonal segment parallel to two sides of a diamond",
            spec: spec(
                poly(1, &[(1, 0), (0, 1), (-1, 0), (0, -1)]),
                Shape::Point,
                vec![yx(x(), q(0, 1), q(4, 1))],
            ),
            truth: vec![vec![
                (-1.0, 1.0, 1.0),
                (1.0, -1.0, 1.0),
                (1.0, 1.0, 9.0),
                (-1.0, -1.0, 1.0),
            ]],
            window: (-3.0, 7.0, -3.0, 7.0),
        },
        Hand {
            name: "x = f(y): vertical segment, clockwise rectangle polygon",
            spec: spec(
                poly(1, &[(-1, 2), (1, 2), (1, -2), (-1, -2)]),
                Shape::Point,
                vec![piece(
                    Axis::Y,
                    q(2, 1),
                    bound(q(-1, 1), true),
                    bound(q(3, 1), true),
                )],
            ),
            truth: vec![vec![
                (-1.0, 0.0, -1.0),
                (1.0, 0.0, 3.0),
                (0.0, -1.0, 3.0),
                (0.0, 1.0, 5.0),
            ]],
            window: (-1.0, 5.0, -5.0, 7.0),
        },
        Hand {
            name: "unbounded ray, square",
            spec: spec(
                sq(),
                Shape::Point,
                vec![piece(Axis::X, q(0, 1), bound(q(0, 1), true), None)],
            ),
            truth: vec![vec![(-1.0, 0.0, 1.0), (0.0, -1.0, 1.0), (0.0, 1.0, 1.0)]],
            window: (-3.0, 40.0, -3.0, 3.0),
        },
        Hand {
            name: "two segments with a gap, half-open ends",
            spec: spec(
                rect(q(1, 2), q(1, 2)),
                Shape::Point,
                vec![
                    piece(
                        Axis::X,
                        q(0, 1),
                        bound(q(0, 1), true),
                        bound(q(1, 1), false),
                    ),
                    piece(
                        Axis::X,
                        q(0, 1),
                        bound(q(3, 1), false),
                        bound(q(4, 1), true),
                    ),
                ],
            ),
            truth: vec![
                vec![
                    (-1.0, 0.0, 0.25),
                    (1.0, 0.0, 1.25),
                    (0.0, -1.0, 0.25),
                    (0.0, 1.0, 0.25),
                ],
                vec![
                    (-1.0, 0.0, -2.75),
                    (1.0, 0.0, 4.25),
                    (0.0, -1.0, 0.25),
                    (0.0, 1.0, 0.25),
                ],
            ],
            window: (-1.0, 5.0, -1.0, 1.0),
        },
        Hand {
            // P + (-Q) for the square [-1,1]^2 and Q = triangle (0,0),(1,0),(0,1): the cut corner
            // is at the bottom left (with +Q it would be at the top right).
            name: "obstacle with area (asymmetric triangle)",
            spec: spec(
                sq(),
                poly(1, &[(0, 0), (1, 0), (0, 1)]),
                vec![yx(q(0, 1), q(0, 1), q(4, 1))],
            ),
            truth: vec![vec![
                (-1.0, 0.0, 2.0),
                (1.0, 0.0, 5.0),
                (0.0, -1.0, 2.0),
                (0.0, 1.0, 1.0),
                (-1.0, -1.0, 3.0),
            ]],
            window: (-4.0, 7.0, -4.0, 3.0),
        },
        Hand {
            name: "Figure 1 (w = 2, h = 1) against Eq. 15",
            spec: figure1_spec(q(2, 1), q(1, 1)),
            truth: eq15_parts(2.0, 1.0),
            window: (-6.0, 30.0, -14.0, 18.0),
        },
        Hand {
            name: "Figure 1 shape with w = 1/2, h = 3",
            spec: figure1_spec(q(1, 2), q(3, 1)),
            truth: eq15_parts(0.5, 3.0),
            window: (-6.0, 30.0, -16.0, 20.0),
        },
    ]
}

/// The Figure 1 instance (Sec. II, Eq. 2): a `2w x 2h` rectangle on `y = -2x` for `0 <= x <= 5`
/// and `y = x - 15` for `x > 5` (the paper writes `[5, inf)`; the shared end belongs to the
/// first piece here so that the domains do not overlap).
fn figure1_spec(w: Expr, h: Expr) -> Spec {
    spec(
        rect(Expr::int(2) * w, Expr::int(2) * h),
        Shape::Point,
        vec![
            yx(Expr::int(-2) * x(), q(0, 1), q(5, 1)),
            piece(Axis::X, x() - q(15, 1), bound(q(5, 1), false), None),
        ],
    )
}

/// Appendix A, Eq. 15, transcribed by hand: the unsafe region of Figure 1.
fn eq15(xo: f64, yo: f64, w: f64, h: f64) -> bool {
    ((xo >= -w)
        && (yo <= h)
        && (yo >= -2.0 * xo - 2.0 * w - h)
        && (xo <= 5.0 + w)
        && (yo <= -2.0 * xo + 2.0 * w + h)
        && (yo >= -10.0 - h))
        || ((xo >= 5.0 - w)
            && (yo >= -10.0 - h)
            && (yo <= xo + w + h - 15.0)
            && (yo >= xo - w - h - 15.0))
}

/// Eq. 15's two conjunctions as half-planes `a x + b y <= c` (for distances to the boundary).
fn eq15_parts(w: f64, h: f64) -> Vec<Vec<Half>> {
    vec![
        vec![
            (-1.0, 0.0, w),
            (0.0, 1.0, h),
            (-2.0, -1.0, 2.0 * w + h),
            (1.0, 0.0, 5.0 + w),
            (2.0, 1.0, 2.0 * w + h),
            (0.0, -1.0, 10.0 + h),
        ],
        vec![
            (-1.0, 0.0, w - 5.0),
            (0.0, -1.0, 10.0 + h),
            (-1.0, 1.0, w + h - 15.0),
            (1.0, -1.0, w + h + 15.0),
        ],
    ]
}

fn random_point(rng: &mut Rng, w: (f64, f64, f64, f64)) -> Pt {
    (rng.range(w.0, w.1), rng.range(w.2, w.3))
}

/// Points near the boundary of a region known by `level`: bisect on random segments between an
/// inside and an outside point, then step off the boundary by log-uniform distances.
fn near_points_by_level(
    rng: &mut Rng,
    level: &dyn Fn(Pt) -> f64,
    window: (f64, f64, f64, f64),
    n: usize,
) -> Vec<Pt> {
    let mut out = Vec::new();
    let mut guard = 0;
    while out.len() < n && guard < 100 * n {
        guard += 1;
        let (a, b) = (random_point(rng, window), random_point(rng, window));
        let (la, lb) = (level(a), level(b));
        if (la <= 0.0) == (lb <= 0.0) {
            continue;
        }
        let (mut u, mut s) = if la <= 0.0 { (a, b) } else { (b, a) };
        for _ in 0..80 {
            let m = (0.5 * (u.0 + s.0), 0.5 * (u.1 + s.1));
            if level(m) <= 0.0 {
                u = m;
            } else {
                s = m;
            }
        }
        let len = (b.0 - a.0).hypot(b.1 - a.1);
        let dir = ((b.0 - a.0) / len, (b.1 - a.1) / len);
        for _ in 0..4 {
            let d = rng.log_range(1e-10, 1e-4) * if rng.chance(0.5) { 1.0 } else { -1.0 };
            out.push((u.0 + d * dir.0, u.1 + d * dir.1));
        }
    }
    out
}

/// Check the oracle against a hand-derived region: no certain verdict may be wrong, and every
/// point at least `1e-9` from the boundary must be certified.
fn check_oracle_against_truth(h: &Hand, random: usize, near: usize, seed: u64) -> (usize, usize) {
    let o = Oracle::new(&h.spec).unwrap_or_else(|e| panic!("{}: {e}", h.name));
    let level = |p: Pt| union_level(&h.truth, p);
    let mut rng = Rng::new(seed);
    let mut pts: Vec<Pt> = (0..random)
        .map(|_| random_point(&mut rng, h.window))
        .collect();
    pts.extend(near_points_by_level(&mut rng, &level, h.window, near));
    let (mut wrong, mut uncertain_far, mut uncertain) = (Vec::new(), Vec::new(), 0usize);
    for &p in &pts {
        let l = level(p);
        let v = o.classify(p);
        match v {
            Verdict::Unsafe if l > 1e-12 => wrong.push((p, v, l)),
            Verdict::Safe if l < -1e-12 => wrong.push((p, v, l)),
            Verdict::Uncertain => {
                uncertain += 1;
                if l.abs() >= 1e-9 {
                    uncertain_far.push((p, l));
                }
            }
            _ => {}
        }
    }
    assert!(
        wrong.is_empty(),
        "{}: the oracle is wrong at {} points, e.g. {:?}\n{}",
        h.name,
        wrong.len(),
        &wrong[..wrong.len().min(5)],
        spec_text(&h.spec)
    );
    assert!(
        uncertain_far.is_empty(),
        "{}: the oracle is uncertain at {} points farther than 1e-9 from the boundary, e.g. {:?}",
        h.name,
        uncertain_far.len(),
        &uncertain_far[..uncertain_far.len().min(5)]
    );
    (pts.len(), uncertain)
}

#[test]
fn oracle_matches_hand_derived_regions() {
    let start = Instant::now();
    let (random, near) = if heavy() {
        (20_000, 4_000)
    } else {
        (3_000, 1_000)
    };
    for (i, h) in hand_instances().iter().enumerate() {
        let (n, unc) = check_oracle_against_truth(h, random, near, 1000 + i as u64);
        eprintln!("{}: {n} points, {unc} uncertain", h.name);
    }
    eprintln!("oracle_matches_hand_derived_regions: {:?}", start.elapsed());
}

/// Eq. 15 against the oracle on at least 100,000 points of Figure 1 (w = 2, h = 1).
#[test]
fn figure1_eq15_agrees_with_oracle_on_100k_points() {
    let start = Instant::now();
    let file = examples()
        .into_iter()
        .find(|(n, _)| n == "figure1.corners")
        .expect("examples/figure1.corners exists")
        .1;
    assert_eq!(
        file.without_provenance(),
        figure1_spec(q(2, 1), q(1, 1)),
        "examples/figure1.corners is not the Figure 1 instance"
    );
    let o = Oracle::new(&file).expect("oracle");
    let parts = eq15_parts(2.0, 1.0);
    let mut rng = Rng::new(15);
    let window = (-6.0, 30.0, -14.0, 18.0);
    let (mut disagree, mut uncertain) = (Vec::new(), 0usize);
    let n = 100_000;
    for _ in 0..n {
        let p = random_point(&mut rng, window);
        let e = eq15(p.0, p.1, 2.0, 1.0);
        match o.classify(p) {
            Verdict::Unsafe if !e => {
                disagree.push((p, "oracle unsafe, Eq. 15 safe", union_level(&parts, p)))
            }
            Verdict::Safe if e => {
                disagree.push((p, "oracle safe, Eq. 15 unsafe", union_level(&parts, p)))
            }
            Verdict::Uncertain => uncertain += 1,
            _ => {}
        }
    }
    assert!(
        disagree.is_empty(),
        "{} disagreements, e.g. {:?}",
        disagree.len(),
        &disagree[..disagree.len().min(5)]
    );
    assert!(uncertain <= n / 10_000, "{uncertain} uncertain points");
    eprintln!(
        "figure 1: {n} points, {uncertain} uncertain, {:?}",
        start.elapsed()
    );
}

// ---------------------------------------------------------------------------------------------
// Curved instances: the oracle against naive dense sampling with a Lipschitz bound
// ---------------------------------------------------------------------------------------------

/// A naive, independent classification: sample the curve `c(s)`, `s in [s0, s1]`, uniformly;
/// `|d/ds c| <= lip`. Unsafe if a sample puts `o` in `c + P`; safe if every sample is farther
/// than `lip * step / 2` (in the polygon's half-plane metric, which is 1-Lipschitz).
fn naive(
    poly: &[Pt],
    c: &dyn Fn(f64) -> Pt,
    s0: f64,
    s1: f64,
    lip: f64,
    n: usize,
    o: Pt,
) -> Verdict {
    let step = (s1 - s0) / n as f64;
    let mut best = f64::INFINITY;
    for k in 0..=n {
        let p = c(s0 + step * k as f64);
        let l = polygon_level(poly, (o.0 - p.0, o.1 - p.1));
        if l < -1e-12 {
            return Verdict::Unsafe;
        }
        best = best.min(l);
    }
    if best > lip * step / 2.0 + 1e-12 {
        Verdict::Safe
    } else {
        Verdict::Uncertain
    }
}

#[test]
fn oracle_matches_naive_sampling_on_curves() {
    type Curve = Box<dyn Fn(f64) -> Pt>;
    let start = Instant::now();
    let hexagon = Shape::Regular { n: 6, r: q(2, 1) };
    let skew = poly(4, &[(3, -2), (5, 4), (-2, 5), (-6, -1), (-1, -5)]);
    let cases: Vec<(&str, Spec, Curve, f64, f64, f64)> = vec![
        (
            "parabola y = x^2/4, skew pentagon",
            spec(
                skew.clone(),
                Shape::Point,
                vec![yx(q(1, 4) * x().powi(2), q(-4, 1), q(4, 1))],
            ),
            Box::new(|s| (s, s * s / 4.0)),
            -4.0,
            4.0,
            5f64.sqrt(),
        ),
        (
            "quarter circle y = sqrt(100 - x^2) (vertical tangent at x = 10), hexagon",
            spec(
                hexagon.clone(),
                Shape::Point,
                vec![yx((q(100, 1) - x().powi(2)).sqrt(), q(0, 1), q(10, 1))],
            ),
            Box::new(|s: f64| (10.0 * s.cos(), 10.0 * s.sin())),
            0.0,
            std::f64::consts::FRAC_PI_2,
            10.0,
        ),
        (
            "x = sqrt(100 - y^2) (vertical tangent at y = 0 ... horizontal in x = f(y) form), skew",
            spec(
                skew.clone(),
                Shape::Point,
                vec![piece(
                    Axis::Y,
                    (q(100, 1) - y().powi(2)).sqrt(),
                    bound(q(-10, 1), true),
                    bound(q(6, 1), false),
                )],
            ),
            Box::new(|s: f64| (10.0 * s.cos(), 10.0 * s.sin())),
            -std::f64::consts::FRAC_PI_2,
            0.6f64.asin(),
            10.0,
        ),
        (
            "y = (x^2 - 4)^2/16 + sin(2x)/2 (chain rule through powers and functions)",
            spec(
                skew.clone(),
                Shape::Point,
                vec![yx(
                    q(1, 16) * (x().powi(2) - q(4, 1)).powi(2)
                        + q(1, 2) * (Expr::int(2) * x()).apply(corners::expr::Func::Sin),
                    q(-3, 1),
                    q(3, 1),
                )],
            ),
            Box::new(|s: f64| (s, (s * s - 4.0).powi(2) / 16.0 + (2.0 * s).sin() / 2.0)),
            -3.0,
            3.0,
            5.0,
        ),
        (
            "y = 2 sin(x) + 1 with a triangle obstacle",
            spec(
                rect(q(3, 1), q(1, 1)),
                poly(2, &[(0, 0), (1, 0), (0, 1)]),
                vec![yx(
                    Expr::int(2) * x().apply(corners::expr::Func::Sin) + q(1, 1),
                    q(-3, 1),
                    q(5, 1),
                )],
            ),
            Box::new(|s: f64| (s, 2.0 * s.sin() + 1.0)),
            -3.0,
            5.0,
            5f64.sqrt(),
        ),
    ];
    let n_points = if heavy() { 4_000 } else { 600 };
    for (name, sp, curve, s0, s1, lip) in &cases {
        let o = Oracle::new(sp).expect("oracle");
        let poly = o.polygon.clone();
        let w = o.window(0.0, 1.0);
        let mut rng = Rng::new(77);
        let (mut both, mut unc) = (0, 0);
        for _ in 0..n_points {
            let p = random_point(&mut rng, w);
            let a = o.classify(p);
            let b = naive(&poly, curve.as_ref(), *s0, *s1, *lip, 5_000, p);
            if a != Verdict::Uncertain && b != Verdict::Uncertain {
                assert_eq!(a, b, "{name}: at {p:?}\n{}", spec_text(sp));
                both += 1;
            }
            if a == Verdict::Uncertain {
                unc += 1;
            }
        }
        assert_eq!(unc, 0, "{name}: uncertain oracle verdicts on random points");
        assert!(
            both > n_points * 9 / 10,
            "{name}: only {both} points compared"
        );
    }
    eprintln!(
        "oracle_matches_naive_sampling_on_curves: {:?}",
        start.elapsed()
    );
}

/// A naive classification of a numeric spec straight from its `Expr`s (the expr crate's own
/// evaluator, not the oracle's compiled functions): dense uniform samples of each piece near
/// `o`; unsafe if a sample puts `o` in `c + P`, safe if every sample is farther than the longest
/// chord between consecutive samples (a heuristic bound for these smooth pieces).
fn naive_spec(sp: &Spec, poly: &[Pt], radius: f64, o: Pt, per_piece: usize) -> Verdict {
    let mut best = f64::INFINITY;
    let mut chord: f64 = 0.0;
    for p in &sp.pieces {
        let v = p.var.name();
        let centre = if p.var == Axis::X { o.0 } else { o.1 };
        let lo = p.lo.as_ref().map_or(f64::NEG_INFINITY, |b| {
            b.value.eval(&[("_", 0.0)]).expect("numeric")
        });
        let hi = p.hi.as_ref().map_or(f64::INFINITY, |b| {
            b.value.eval(&[("_", 0.0)]).expect("numeric")
        });
        let (lo, hi) = (lo.max(centre - radius), hi.min(centre + radius));
        if lo > hi {
            continue;
        }
        let mut prev: Option<Pt> = None;
        for k in 0..=per_piece {
            let t = lo + (hi - lo) * k as f64 / per_piece as f64;
            let f = p.f.eval(&[(v, t)]).expect("numeric");
            if !f.is_finite() {
                continue;
            }
            let c = if p.var == Axis::X { (t, f) } else { (f, t) };
            let l = polygon_level(poly, (o.0 - c.0, o.1 - c.1));
            if l < -1e-12 {
                return Verdict::Unsafe;
            }
            best = best.min(l);
            if let Some(q) = prev {
                chord = chord.max((c.0 - q.0).hypot(c.1 - q.1));
            }
            prev = Some(c);
        }
    }
    if best > chord + 1e-12 {
        Verdict::Safe
    } else {
        Verdict::Uncertain
    }
}

/// The oracle against naive sampling on the random instances (every family, `x = f(y)`, gaps,
/// unbounded tails, obstacles with area).
#[test]
fn oracle_matches_naive_sampling_on_random_instances() {
    let start = Instant::now();
    let (n, per) = if heavy() { (250, 200) } else { (60, 40) };
    let (mut compared, mut unc) = (0usize, 0usize);
    for inst in instances(0, n) {
        let o = Oracle::new(&inst.spec).expect("oracle");
        let mut rng = Rng::new(inst.seed + 31);
        let w = o.window(6.0, 1.0);
        for _ in 0..per {
            let p = random_point(&mut rng, w);
            let a = o.classify(p);
            if a == Verdict::Uncertain {
                unc += 1;
                continue;
            }
            let b = naive_spec(&inst.spec, &o.polygon, o.radius, p, 800);
            if b != Verdict::Uncertain {
                assert_eq!(
                    a, b,
                    "seed {} ({:?}): at {p:?}\n{}",
                    inst.seed, inst.families, inst.spec
                );
                compared += 1;
            }
        }
    }
    assert!(
        unc * 1000 <= n * per,
        "{unc} uncertain oracle verdicts on random points"
    );
    assert!(
        compared * 10 >= n * per * 8,
        "only {compared} points compared"
    );
    eprintln!("oracle_matches_naive_sampling_on_random_instances: {compared} compared, {unc} uncertain, {:?}", start.elapsed());
}

/// Near the vertical tangent of `sqrt(100 - x^2)` at `x = 10` with a square, the boundary is known
/// exactly: for `|y| <= 1` it is the vertical line `x = 11` (the square's right side at (10, 0)).
#[test]
fn oracle_certifies_near_a_vertical_tangent() {
    let sp = spec(
        rect(q(2, 1), q(2, 1)),
        Shape::Point,
        vec![yx((q(100, 1) - x().powi(2)).sqrt(), q(0, 1), q(10, 1))],
    );
    let o = Oracle::new(&sp).expect("oracle");
    let mut rng = Rng::new(3);
    for _ in 0..500 {
        let yv = rng.range(-0.9, 0.9);
        let d = rng.log_range(1e-9, 1e-2);
        assert_eq!(
            o.classify((11.0 - d, yv)),
            Verdict::Unsafe,
            "inside at d = {d}, y = {yv}"
        );
        assert_eq!(
            o.classify((11.0 + d, yv)),
            Verdict::Safe,
            "outside at d = {d}, y = {yv}"
        );
    }
}

#[test]
fn random_instances_are_valid_and_reproducible() {
    let all = instances(0, 250);
    for inst in &all {
        let o = Oracle::new(&inst.spec)
            .unwrap_or_else(|e| panic!("seed {}: {e}\n{}", inst.seed, spec_text(&inst.spec)));
        assert!(o.polygon.len() >= 3);
        // Every piece is defined (finite) on its whole domain (sampled, ends included).
        for p in &inst.spec.pieces {
            let end = |b: &Option<corners::lang::Bound>, d: f64| {
                b.as_ref()
                    .map_or(d, |b| b.value.eval(&[("_", 0.0)]).expect("numeric"))
            };
            let (lo, hi) = (
                end(&p.lo, end(&p.hi, 0.0) - 10.0),
                end(&p.hi, end(&p.lo, 0.0) + 10.0),
            );
            for k in 0..=200 {
                let t = lo + (hi - lo) * k as f64 / 200.0;
                let f = p.f.eval(&[(p.var.name(), t)]).expect("numeric");
                assert!(
                    f.is_finite(),
                    "seed {}: {} undefined at {t}\n{}",
                    inst.seed,
                    p.f,
                    inst.spec
                );
            }
        }
        assert_eq!(
            format!("{:?}", instance(inst.seed).spec),
            format!("{:?}", inst.spec)
        );
    }
    let count = |f: &str| {
        all.iter()
            .flat_map(|i| i.families.iter())
            .filter(|g| **g == f)
            .count()
    };
    for f in [
        "constant",
        "linear",
        "polynomial",
        "trigonometric",
        "exponential",
        "radical",
        "circle",
    ] {
        assert!(count(f) >= 10, "family {f}: {}", count(f));
    }
    assert!(all
        .iter()
        .any(|i| i.spec.pieces.iter().any(|p| p.var == Axis::Y)));
    assert!(all.iter().any(|i| i
        .spec
        .pieces
        .iter()
        .any(|p| p.hi.is_none() || p.lo.is_none())));
    assert!(all.iter().any(|i| i
        .spec
        .pieces
        .iter()
        .any(|p| p.hi.is_none() && p.lo.is_none())));
    assert!(all.iter().any(|i| i.spec.obstacle != Shape::Point));
}

// ---------------------------------------------------------------------------------------------
// The examples
// ---------------------------------------------------------------------------------------------

/// Plausible values for the symbolic examples' parameters (the papers' instances where they
/// give them: R = 10, theta = pi/3, p = 3, b = 1 for Dubins; c = 1/4, b = 2 for ACAS X).
const PARAM_VALUES: &[(&str, &str)] = &[
    ("R", "10"),
    ("theta", "pi/3"),
    ("p", "3"),
    ("b", "1"),
    ("c", "1/4"),
    ("w", "2"),
    ("h", "1"),
    ("wo", "1/2"),
    ("ho", "1/4"),
    ("r", "1/2"),
    ("a", "3/2"),
    ("k", "3/2"),
];

/// Per-example overrides of [`PARAM_VALUES`].
fn param_value(file: &str, name: &str) -> Option<&'static str> {
    match (file, name) {
        ("acasx_symbolic.corners", "b") => Some("2"),
        ("uav_symbolic.corners", "r") => Some("2"),
        ("dubins_symbolic.corners", "w") => Some("1"),
        ("dubins_symbolic.corners", "h") => Some("1/2"),
        _ => PARAM_VALUES
            .iter()
            .find(|(n, _)| *n == name)
            .map(|(_, v)| *v),
    }
}

/// Every `examples/*.corners`, parsed, with parameters instantiated: `(file name, spec)`
/// (shared with the plot suite).
pub(crate) fn examples() -> Vec<(String, Spec)> {
    let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("examples");
    let mut files: Vec<_> = std::fs::read_dir(&dir)
        .map(|rd| {
            rd.filter_map(|e| e.ok())
                .map(|e| e.path())
                .filter(|p| p.extension().is_some_and(|x| x == "corners"))
                .collect()
        })
        .unwrap_or_default();
    files.sort();
    let mut out = Vec::new();
    for path in files {
        let name = path
            .file_name()
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_default();
        let src = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{name}: {e}"));
        let sp = corners::lang::parse(&src, &name).unwrap_or_else(|e| panic!("{name}: {e}"));
        let sets: Vec<(String, Expr)> = sp
            .params
            .iter()
            .map(|p| {
                let v = param_value(&name, &p.name).unwrap_or_else(|| {
                    panic!(
                        "{name}: no test value for the parameter `{}`: add one to PARAM_VALUES",
                        p.name
                    )
                });
                (
                    p.name.clone(),
                    corners::lang::parse_expr(v).expect("a value"),
                )
            })
            .collect();
        let sp = if sets.is_empty() {
            sp
        } else {
            sp.instantiate(&sets)
                .unwrap_or_else(|e| panic!("{name}: {e}"))
        };
        out.push((name, sp));
    }
    out
}

/// The oracle runs on every example and is certain almost everywhere (this also measures the
/// cost of the example suite's points).
#[test]
fn oracle_is_certain_on_the_examples() {
    let start = Instant::now();
    let exs = examples();
    assert!(
        exs.iter().any(|(n, _)| n == "figure1.corners"),
        "examples/figure1.corners is missing"
    );
    let (random, near) = if heavy() {
        (10_000, 1_000)
    } else {
        (1_500, 150)
    };
    for (i, (name, sp)) in exs.iter().enumerate() {
        let t0 = Instant::now();
        let o = Oracle::new(sp).unwrap_or_else(|e| panic!("{name}: {e}\n{sp}"));
        let mut rng = Rng::new(9000 + i as u64);
        let pts = test_points(&o, &mut rng, random, near);
        let unc_random = pts[..random]
            .iter()
            .filter(|p| o.classify(**p) == Verdict::Uncertain)
            .count();
        let unc_near = pts[random..]
            .iter()
            .filter(|p| o.classify(**p) == Verdict::Uncertain)
            .count();
        eprintln!(
            "{name}: {} points, uncertain {unc_random} random + {unc_near} near, {:?}",
            pts.len(),
            t0.elapsed()
        );
        assert!(
            pts.len() >= random + near,
            "{name}: only {} near-boundary points found",
            pts.len() - random
        );
        assert!(
            unc_random * 1000 <= random,
            "{name}: {unc_random} uncertain random points"
        );
        assert!(
            unc_near * 3 <= near,
            "{name}: {unc_near} uncertain near-boundary points"
        );
    }
    eprintln!("oracle_is_certain_on_the_examples: {:?}", start.elapsed());
}

/// Random instances print as `.corners` text that the parser accepts (so every instance is a
/// valid spec: convex vehicle, non-overlapping domains) and that means the same trajectory.
#[test]
fn random_instances_print_and_parse_back() {
    for inst in instances(0, 250) {
        let text = inst.spec.to_string();
        let back = corners::lang::parse(&text, "random.corners")
            .unwrap_or_else(|e| panic!("seed {}: {e}\n{text}", inst.seed));
        let (a, b) = (
            Oracle::new(&inst.spec).expect("oracle"),
            Oracle::new(&back).expect("oracle"),
        );
        let mut rng = Rng::new(inst.seed);
        let w = a.window(3.0, 0.5);
        for _ in 0..20 {
            let p = random_point(&mut rng, w);
            let (va, vb) = (a.classify(p), b.classify(p));
            assert!(
                va == vb || va == Verdict::Uncertain || vb == Verdict::Uncertain,
                "seed {}: {va:?} vs {vb:?} at {p:?}\n{text}",
                inst.seed
            );
        }
    }
}

// ---------------------------------------------------------------------------------------------
// The generator against the oracle
// ---------------------------------------------------------------------------------------------

/// Tally of one comparison between a formula and the oracle.
#[derive(Debug, Default)]
struct Tally {
    points: usize,
    uncertain: usize,
    /// Formula safe where the oracle is certain the point is unsafe: the critical failure.
    missed: Vec<(Pt, bool)>,
    /// Formula unsafe where the oracle is certain the point is safe.
    false_alarms: Vec<(Pt, bool)>,
    eval_errors: Vec<(Pt, String)>,
    /// Time spent in the oracle and in formula evaluation.
    oracle_time: std::time::Duration,
    formula_time: std::time::Duration,
}

impl Tally {
    fn ok(&self) -> bool {
        self.missed.is_empty() && self.false_alarms.is_empty() && self.eval_errors.is_empty()
    }

    fn add(&mut self, o: &Tally) {
        self.points += o.points;
        self.uncertain += o.uncertain;
        self.missed.extend(o.missed.iter().cloned());
        self.false_alarms.extend(o.false_alarms.iter().cloned());
        self.eval_errors.extend(o.eval_errors.iter().cloned());
        self.oracle_time += o.oracle_time;
        self.formula_time += o.formula_time;
    }
}

fn formula_unsafe(f: &Formula, p: Pt) -> Result<bool, String> {
    f.eval(&[("xo", p.0), ("yo", p.1)])
        .map_err(|e| e.to_string())
}

fn compare(o: &Oracle, f: &Formula, pts: &[Pt]) -> Tally {
    let mut t = Tally::default();
    for &p in pts {
        t.points += 1;
        let t0 = Instant::now();
        let v = o.classify(p);
        let t1 = Instant::now();
        let fv = formula_unsafe(f, p);
        t.oracle_time += t1 - t0;
        t.formula_time += t1.elapsed();
        let fv = match fv {
            Ok(b) => b,
            Err(e) => {
                t.eval_errors.push((p, e));
                continue;
            }
        };
        match v {
            Verdict::Uncertain => t.uncertain += 1,
            Verdict::Unsafe if !fv => t.missed.push((p, fv)),
            Verdict::Safe if fv => t.false_alarms.push((p, fv)),
            _ => {}
        }
    }
    t
}

/// Random obstacles in the window around the trajectory, plus points near the boundary found by
/// bisection between an unsafe and a safe oracle point.
fn test_points(o: &Oracle, rng: &mut Rng, random: usize, near: usize) -> Vec<Pt> {
    let w = o.window(6.0, 1.0);
    let mut pts: Vec<Pt> = (0..random).map(|_| random_point(rng, w)).collect();
    pts.extend(o.near_boundary_points(rng, near));
    pts
}

/// Print a failure report: the instance as `.corners` text, the points, the verdicts, and the
/// oracle's witness for missed detections.
fn report(name: &str, sp: &Spec, o: &Oracle, t: &Tally) -> String {
    let mut s = format!(
        "{name}: {} points, {} uncertain, {} MISSED DETECTIONS (formula safe, oracle unsafe), {} false alarms (formula unsafe, oracle safe), {} evaluation errors\n--- instance ---\n{sp}--- end ---\n",
        t.points,
        t.uncertain,
        t.missed.len(),
        t.false_alarms.len(),
        t.eval_errors.len(),
    );
    for (p, _) in t.missed.iter().take(5) {
        s += &format!(
            "missed detection at ({:.17e}, {:.17e}): formula safe; oracle {}\n",
            p.0,
            p.1,
            o.explain(*p)
        );
    }
    for (p, _) in t.false_alarms.iter().take(5) {
        s += &format!(
            "false alarm at ({:.17e}, {:.17e}): formula unsafe; oracle {}\n",
            p.0,
            p.1,
            o.explain(*p)
        );
    }
    for (p, e) in t.eval_errors.iter().take(5) {
        s += &format!("evaluation error at ({:.17e}, {:.17e}): {e}\n", p.0, p.1);
    }
    s
}

#[test]
fn generated_regions_match_oracle_on_hand_instances() {
    let mut failures = Vec::new();
    for (i, h) in hand_instances().iter().enumerate() {
        let region = corners::region::generate(&h.spec)
            .unwrap_or_else(|e| panic!("{}: generate failed: {e}\n{}", h.name, spec_text(&h.spec)));
        let o = Oracle::new(&h.spec).expect("oracle");
        let mut rng = Rng::new(500 + i as u64);
        let pts = test_points(&o, &mut rng, 3_000, 500);
        let t = compare(&o, &region.formula, &pts);
        eprintln!("{}: {} points, {} uncertain", h.name, t.points, t.uncertain);
        if !t.ok() {
            failures.push(report(h.name, &h.spec, &o, &t));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// The generated formula for Figure 1 is equivalent to Appendix A, Eq. 15, on 100,000 points.
#[test]
fn figure1_generated_formula_equals_eq15_on_100k_points() {
    let specs: Vec<(String, Spec)> = vec![(
        "Figure 1 (hand-built spec)".into(),
        figure1_spec(q(2, 1), q(1, 1)),
    )];
    // TODO(parser): add examples/figure1.corners parsed with corners::lang::parse once it lands.
    for (name, sp) in specs {
        let region = corners::region::generate(&sp)
            .unwrap_or_else(|e| panic!("{name}: generate failed: {e}"));
        let parts = eq15_parts(2.0, 1.0);
        let mut rng = Rng::new(1515);
        let window = (-6.0, 30.0, -14.0, 18.0);
        let mut bad = Vec::new();
        for _ in 0..100_000 {
            let p = random_point(&mut rng, window);
            if union_level(&parts, p).abs() < 1e-10 {
                continue;
            }
            let f = formula_unsafe(&region.formula, p)
                .unwrap_or_else(|e| panic!("{name}: eval at {p:?}: {e}"));
            if f != eq15(p.0, p.1, 2.0, 1.0) {
                bad.push((p, f));
            }
        }
        assert!(
            bad.is_empty(),
            "{name}: {} disagreements with Eq. 15 (formula verdict shown), e.g. {:?}",
            bad.len(),
            &bad[..bad.len().min(5)]
        );
    }
}

/// Whether the generator's effective polygon (evaluated) is the oracle's: counterclockwise,
/// convex, and with the same corners (near-collinear vertices of either side ignored).
fn polygon_problem(generated: &[(Expr, Expr)], mine: &[Pt]) -> Option<String> {
    let g: Vec<Pt> = generated
        .iter()
        .map(|(x, y)| {
            (
                x.eval(&[("_", 0.0)]).unwrap_or(f64::NAN),
                y.eval(&[("_", 0.0)]).unwrap_or(f64::NAN),
            )
        })
        .collect();
    let n = g.len();
    let turn = |a: Pt, b: Pt, c: Pt| (b.0 - a.0) * (c.1 - a.1) - (b.1 - a.1) * (c.0 - a.0);
    // Convex and counterclockwise: every vertex on the left of (or on) every edge.
    for i in 0..n {
        let (a, b) = (g[i], g[(i + 1) % n]);
        if let Some(w) = g.iter().find(|w| turn(a, b, **w) < -1e-9) {
            return Some(format!(
                "the generator's polygon is not convex counterclockwise: {w:?} is right of the edge {a:?} -> {b:?}; polygon {g:?}"
            ));
        }
    }
    let m = mine.len();
    for i in 0..m {
        let v = mine[i];
        if turn(mine[(i + m - 1) % m], v, mine[(i + 1) % m]).abs() < 1e-9 {
            continue;
        }
        if !g.iter().any(|w| (w.0 - v.0).hypot(w.1 - v.1) < 1e-9) {
            return Some(format!("the corner {v:?} of P = vehicle + (-obstacle) is missing from the generator's polygon {g:?}"));
        }
    }
    for w in &g {
        if polygon_level(mine, *w) > 1e-9 {
            return Some(format!(
                "the generator's polygon has the vertex {w:?} outside P = {mine:?}"
            ));
        }
    }
    None
}

/// Generate and compare the random instances `list`; panics with a report on any failure.
fn check_random_instances(
    list: Vec<oracle::random_instances::Instance>,
    random: usize,
    near: usize,
) {
    let start = Instant::now();
    let n = list.len();
    let mut total = Tally::default();
    let mut failures = Vec::new();
    let mut unsupported = Vec::new();
    let mut summary = Vec::new();
    let (mut gen_time, mut points_time) = (std::time::Duration::ZERO, std::time::Duration::ZERO);
    for inst in list {
        let t0 = Instant::now();
        let generated = corners::region::generate(&inst.spec);
        gen_time += t0.elapsed();
        let region = match generated {
            Ok(r) => r,
            Err(e) => {
                unsupported.push(format!("seed {}: {e}", inst.seed));
                continue;
            }
        };
        let o = Oracle::new(&inst.spec).expect("oracle");
        if let Some(problem) = polygon_problem(&region.polygon, &o.polygon) {
            summary.push(format!("seed {}: {problem}", inst.seed));
        }
        let mut rng = Rng::new(inst.seed ^ 0xABCD);
        let t0 = Instant::now();
        let pts = test_points(&o, &mut rng, random, near);
        points_time += t0.elapsed();
        let t = compare(&o, &region.formula, &pts);
        if !t.ok() {
            let deepest = t
                .missed
                .iter()
                .filter_map(|(p, _)| o.witness_depth(*p))
                .fold(0.0, f64::max);
            summary.push(format!(
                "seed {} ({}): {} missed (deepest witness {deepest:.1e}), {} false alarms, {} eval errors",
                inst.seed,
                inst.families.join(", "),
                t.missed.len(),
                t.false_alarms.len(),
                t.eval_errors.len()
            ));
            failures.push(report(
                &format!("random instance seed {} ({:?})", inst.seed, inst.families),
                &inst.spec,
                &o,
                &t,
            ));
        }
        total.add(&t);
    }
    eprintln!(
        "random instances: {n} ({} unsupported), {} points, {} uncertain, {} missed detections, {} false alarms, {} eval errors, {:?} (generate {gen_time:?}, test points {points_time:?}, oracle {:?}, formula {:?})",
        unsupported.len(),
        total.points,
        total.uncertain,
        total.missed.len(),
        total.false_alarms.len(),
        total.eval_errors.len(),
        start.elapsed(),
        total.oracle_time,
        total.formula_time,
    );
    for u in &unsupported {
        eprintln!("unsupported: {u}");
    }
    assert!(
        failures.is_empty() && summary.is_empty(),
        "{} failing instances (reproduce one with CORNERS_ORACLE_SEED=<seed>):\n{}\n\n{}",
        failures.len(),
        summary.join("\n"),
        failures.join("\n")
    );
    assert!(
        unsupported.len() * 2 <= n,
        "most random instances are unsupported: {}",
        unsupported.join("\n")
    );
}

/// The generated formulas of 200+ random instances against the oracle (1,000 with
/// `CORNERS_ORACLE_HEAVY=1`; `CORNERS_ORACLE_SEED=k` runs the one instance of seed k).
#[test]
fn generated_regions_match_oracle_on_random_instances() {
    let (n, random, near) = if heavy() {
        (1_000, 2_000, 300)
    } else {
        (220, 300, 50)
    };
    let only: Option<u64> = std::env::var("CORNERS_ORACLE_SEED")
        .ok()
        .and_then(|v| v.parse().ok());
    let list = match only {
        Some(k) => vec![instance(k)],
        None => instances(0, n),
    };
    check_random_instances(list, random, near);
}

/// Seeds the heavy run found failing (kept so that they run by default once fixed).
const REGRESSION_SEEDS: &[u64] = &[262, 330, 652];

/// Random instances that failed before: regular heptagons with a rectangular obstacle, where
/// the generator's Minkowski sum came out non-convex (21 vertices instead of 11; exact ties
/// such as cos(6 pi/7) = -cos(pi/7) undetected) and missed detections went 1.7 deep.
#[test]
fn generated_regions_match_oracle_on_regression_seeds() {
    check_random_instances(
        REGRESSION_SEEDS.iter().map(|&k| instance(k)).collect(),
        2_000,
        300,
    );
}

/// The generator's effective polygon against the oracle's for regular vehicles of 3 to 12
/// sides with every kind of obstacle (on a short segment, so generation is quick).
#[test]
fn generated_polygons_are_the_minkowski_sums() {
    let obstacles = [
        Shape::Point,
        rect(q(5, 4), q(9, 8)),
        Shape::Regular { n: 4, r: q(1, 2) },
        Shape::Regular { n: 5, r: q(1, 3) },
        poly(8, &[(0, 0), (5, 1), (1, 4)]),
    ];
    let mut problems = Vec::new();
    for n in 3..=12u32 {
        for (k, ob) in obstacles.iter().enumerate() {
            let sp = spec(
                Shape::Regular { n, r: q(5, 4) },
                ob.clone(),
                vec![yx(q(1, 2) * x(), q(0, 1), q(1, 1))],
            );
            let o = Oracle::new(&sp).expect("oracle");
            match corners::region::generate(&sp) {
                Ok(region) => {
                    if let Some(p) = polygon_problem(&region.polygon, &o.polygon) {
                        problems.push(format!("regular({n}, 5/4) with obstacle #{k} {ob:?}: {p}"));
                    }
                }
                Err(e) => problems.push(format!(
                    "regular({n}, 5/4) with obstacle #{k}: generate failed: {e}"
                )),
            }
        }
    }
    assert!(
        problems.is_empty(),
        "{} of {} polygons wrong:\n{}",
        problems.len(),
        10 * obstacles.len(),
        problems.join("\n")
    );
}

/// Every example (parameters instantiated) against the oracle: 10,000 random obstacles around
/// the trajectory and 1,000 within 1e-4 of the boundary each.
#[test]
fn generated_regions_match_oracle_on_examples() {
    let start = Instant::now();
    let mut failures = Vec::new();
    let mut total = Tally::default();
    for (i, (name, sp)) in examples().iter().enumerate() {
        let region = corners::region::generate(sp)
            .unwrap_or_else(|e| panic!("{name}: generate failed: {e}\n{sp}"));
        let o = Oracle::new(sp).expect("oracle");
        let mut rng = Rng::new(7000 + i as u64);
        let pts = test_points(&o, &mut rng, 10_000, 1_000);
        let t = compare(&o, &region.formula, &pts);
        eprintln!(
            "{name}: {} points, {} uncertain, {} missed, {} false alarms",
            t.points,
            t.uncertain,
            t.missed.len(),
            t.false_alarms.len()
        );
        if !t.ok() {
            failures.push(report(name, sp, &o, &t));
        }
        total.add(&t);
    }
    eprintln!(
        "examples: {} points, {} uncertain, {} missed detections, {} false alarms, {:?} (oracle {:?}, formula {:?})",
        total.points,
        total.uncertain,
        total.missed.len(),
        total.false_alarms.len(),
        start.elapsed(),
        total.oracle_time,
        total.formula_time,
    );
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// Overlapping pieces and pieces sharing an endpoint (issue 15, item 2): the generated formula
/// agrees with the brute-force oracle of the union of the curves.
#[test]
fn generated_regions_match_oracle_on_overlapping_pieces() {
    let specs = [
        (
            "Figure 1, closed intervals",
            "vehicle rectangle(4, 2)\ntrajectory\n    y = -2*x for 0 <= x <= 5\n    y = x - 15 for 5 <= x <= 12\n",
        ),
        (
            "a line and a step over a shared stretch",
            "vehicle rectangle(2, 1)\ntrajectory\n    y = x for 0 <= x <= 2\n    y = 2 for 1 < x < 3\n",
        ),
        (
            "a parabola crossing a line it overlaps",
            "vehicle regular(6, 1)\ntrajectory\n    y = x^2 for -2 <= x <= 2\n    y = 1 - x/2 for -1 <= x <= 3\n",
        ),
    ];
    let mut failures = Vec::new();
    for (i, (name, src)) in specs.iter().enumerate() {
        let sp = corners::lang::parse(src, name).unwrap_or_else(|e| panic!("{name}: {e}"));
        let region = corners::region::generate(&sp)
            .unwrap_or_else(|e| panic!("{name}: generate failed: {e}"));
        let o = Oracle::new(&sp).expect("oracle");
        let mut rng = Rng::new(9100 + i as u64);
        let pts = test_points(&o, &mut rng, 3_000, 500);
        let t = compare(&o, &region.formula, &pts);
        eprintln!("{name}: {} points, {} uncertain", t.points, t.uncertain);
        assert!(
            t.uncertain * 10 < t.points,
            "{name}: the oracle is mostly uncertain"
        );
        if !t.ok() {
            failures.push(report(name, &sp, &o, &t));
        }
    }
    assert!(failures.is_empty(), "{}", failures.join("\n"));
}

/// A quartic trajectory under a hexagon: the transition equations are cubics with `sqrt(3)`
/// in their coefficients. Their roots are exact `root_k` nodes (never bisected floats turned
/// into rationals), and the formula matches the oracle, near the boundary too.
#[test]
fn irrational_cubic_transition_equations_have_exact_roots() {
    let src = "trajectory\n  y = x^4/20 - x^2/2 + x/3 for -3 <= x <= 3\nvehicle regular(6, 1)\n";
    let spec = corners::lang::parse(src, "quartic_hexagon").expect("parses");
    let region = corners::region::generate(&spec).expect("generates");
    let points: Vec<String> = region
        .transition_points
        .iter()
        .map(|tp| tp.t.to_string())
        .collect();
    // Before, these two were bisected floats such as 1081679489759447/562949953421312.
    let irrational_roots = points
        .iter()
        .filter(|t| t.contains("root_") && t.contains("sqrt(3)"))
        .count();
    assert_eq!(irrational_roots, 2, "{points:#?}");
    let o = Oracle::new(&spec).expect("oracle");
    let mut rng = Rng::new(4242);
    let pts = test_points(&o, &mut rng, 4_000, 2_000);
    let t = compare(&o, &region.formula, &pts);
    assert!(t.ok(), "{}", report("quartic_hexagon", &spec, &o, &t));
}
