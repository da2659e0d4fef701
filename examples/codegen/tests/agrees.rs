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

/// An example compiled into this crate: its spec, parameter values, and both exports.
struct Export {
    name: &'static str,
    params: &'static [f64],
    plain: fn(&[f64], f64, f64) -> bool,
    conservative: fn(&[f64], f64, f64) -> bool,
}

/// The examples of `build.rs`, with the parameter values the tests use.
fn exports() -> Vec<Export> {
    use corners_codegen_example as ex;
    vec![
        Export {
            name: "acasx",
            params: &[],
            plain: |_, x, y| ex::is_unsafe(x, y),
            conservative: |_, x, y| ex::is_unsafe_conservative(x, y),
        },
        Export {
            name: "figure1",
            params: &[],
            plain: |_, x, y| ex::figure1::is_unsafe(x, y),
            conservative: |_, x, y| ex::figure1::is_unsafe_conservative(x, y),
        },
        Export {
            name: "acasx_symbolic",
            params: &[0.25, 2.0, 2.0, 1.0],
            plain: |p, x, y| ex::acasx_symbolic::is_unsafe(p[0], p[1], p[2], p[3], x, y),
            conservative: |p, x, y| {
                ex::acasx_symbolic::is_unsafe_conservative(p[0], p[1], p[2], p[3], x, y)
            },
        },
        Export {
            name: "quartic_symbolic",
            params: &[1.0, 1.0],
            plain: |p, x, y| ex::quartic_symbolic::is_unsafe(p[0], p[1], x, y),
            conservative: |p, x, y| ex::quartic_symbolic::is_unsafe_conservative(p[0], p[1], x, y),
        },
        Export {
            name: "uav",
            params: &[],
            plain: |_, x, y| ex::uav::is_unsafe(x, y),
            conservative: |_, x, y| ex::uav::is_unsafe_conservative(x, y),
        },
        Export {
            name: "transcendental",
            params: &[2.0],
            plain: |p, x, y| ex::transcendental::is_unsafe(p[0], x, y),
            conservative: |p, x, y| ex::transcendental::is_unsafe_conservative(p[0], x, y),
        },
    ]
}

/// The example's region, with the parameters of the spec still symbolic.
fn example_region(name: &str) -> corners_region::Region {
    let path = format!("{}/../{name}.corners", env!("CARGO_MANIFEST_DIR"));
    let src = std::fs::read_to_string(&path).expect("the example is readable");
    let spec = corners_lang::parse(&src, &path).expect("the example parses");
    corners_region::generate(&spec).expect("the example generates")
}

/// The verdict at the exact point `(xo, yo)` and parameters (the `f64` values as rationals),
/// decided in rational arithmetic; `None` where undecided.
fn exact_verdict(f: &Formula, params: &[String], values: &[f64], xo: f64, yo: f64) -> Option<bool> {
    use corners_expr::{Expr, Rational};
    let q = |x: f64| Expr::num(Rational::from_float(x).expect("finite"));
    let mut pairs = vec![("xo".to_string(), q(xo)), ("yo".to_string(), q(yo))];
    pairs.extend(params.iter().cloned().zip(values.iter().map(|&v| q(v))));
    corners_expr::compare::decide(&f.subs_all(&pairs))
}

/// `is_unsafe_conservative` of every export: within 1e-12 to 1e-6 of the boundary never "safe"
/// where the exact (rational) verdict or `is_unsafe` is "unsafe"; away from it equal to
/// `is_unsafe` (but where a transition point `root_k`, unknown on intervals, decides); equal to
/// `Program::eval_conservative` of the same region wherever that decides the same atoms (all
/// uniform points; near the boundary the two may differ only towards "unsafe", and rarely).
#[test]
fn conservative_export_never_misses_near_the_boundary() {
    use corners_detect::program::Enclosure;
    let mut rng = Rng(0x5eed_c0de_1234_5678);
    let mut uniform = |lo: f64, hi: f64| lo + (hi - lo) * rng.next();
    for ex in exports() {
        let region = example_region(ex.name);
        let compiled = corners_codegen::compile(&region.formula, &region.params).unwrap();
        let program = compiled.program().unwrap();
        let has_root = region.formula.has_root();
        let mut regs = vec![Enclosure::UNWRITTEN; program.n_regs()];
        let mut reach = vec![false; program.conservative_reach_len()];
        let mut program_cons = |x: f64, y: f64| {
            program.eval_conservative(ex.params, x, y, &mut regs, &mut reach) != Ok(false)
        };
        let plain = |x: f64, y: f64| (ex.plain)(ex.params, x, y);
        let cons = |x: f64, y: f64| (ex.conservative)(ex.params, x, y);
        // Away from the boundary: uniform points.
        let (mut unsafe_pts, mut safe_pts) = (Vec::new(), Vec::new());
        let mut root_differ = 0;
        for _ in 0..20_000 {
            let (x, y) = (uniform(-40.0, 40.0), uniform(-40.0, 40.0));
            let (p, c) = (plain(x, y), cons(x, y));
            assert!(
                c || !p,
                "{}: safe where is_unsafe is not at ({x:?}, {y:?})",
                ex.name
            );
            if has_root {
                root_differ += usize::from(p != c);
            } else {
                assert_eq!(
                    p, c,
                    "{}: differs from is_unsafe at ({x:?}, {y:?})",
                    ex.name
                );
            }
            assert_eq!(
                c,
                program_cons(x, y),
                "{}: differs from eval_conservative at ({x:?}, {y:?})",
                ex.name
            );
            if p {
                unsafe_pts.push((x, y))
            } else {
                safe_pts.push((x, y))
            }
        }
        // root_k is unknown on intervals: where a transition point decides the verdict (for
        // the quartic, almost everywhere) the conservative answer is "unsafe".
        if has_root {
            println!(
                "{}: {root_differ} of 20000 uniform points unsafe only conservatively",
                ex.name
            );
        }
        assert!(
            !unsafe_pts.is_empty() && !safe_pts.is_empty(),
            "{}",
            ex.name
        );
        // Near the boundary: bisect unsafe-safe segments, then step off by 1e-12 .. 1e-6.
        let (mut near, mut exact_unsafe, mut differ_program) = (0, 0, 0);
        for k in 0..60 {
            let mut u = unsafe_pts[(k * 7919) % unsafe_pts.len()];
            let mut s = safe_pts[(k * 104_729) % safe_pts.len()];
            let (u0, s0) = (u, s);
            for _ in 0..200 {
                let m = (0.5 * (u.0 + s.0), 0.5 * (u.1 + s.1));
                if m == u || m == s {
                    break;
                }
                if plain(m.0, m.1) {
                    u = m
                } else {
                    s = m
                }
            }
            let len = (s0.0 - u0.0).hypot(s0.1 - u0.1);
            let dir = ((s0.0 - u0.0) / len, (s0.1 - u0.1) / len);
            let mut pts = vec![u, s];
            pts.extend((0..8).map(|k| {
                let d = 10f64.powf(uniform(-12.0, -6.0)) * if k % 2 == 0 { 1.0 } else { -1.0 };
                (u.0 + d * dir.0, u.1 + d * dir.1)
            }));
            for (x, y) in pts {
                let c = cons(x, y);
                let exact = exact_verdict(&region.formula, &region.params, ex.params, x, y);
                near += 1;
                exact_unsafe += usize::from(exact == Some(true));
                assert!(
                    c || exact != Some(true),
                    "{}: conservative safe where the exact verdict is unsafe at ({x:?}, {y:?})",
                    ex.name
                );
                assert!(
                    c || !plain(x, y),
                    "{}: safe where is_unsafe is not at ({x:?}, {y:?})",
                    ex.name
                );
                differ_program += usize::from(c != program_cons(x, y));
            }
        }
        println!(
            "{}: near the boundary {near} points, {exact_unsafe} exactly unsafe, {differ_program} \
             differ from Program::eval_conservative",
            ex.name
        );
        assert!(
            exact_unsafe * 4 >= near,
            "{}: too few exactly unsafe points",
            ex.name
        );
        assert!(
            differ_program * 10 <= near,
            "{}: {differ_program} of {near} differ from eval_conservative",
            ex.name
        );
    }
}
