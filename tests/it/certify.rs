//! Conservative evaluation (`Program::eval_conservative`, which certifies plain evaluation's
//! "safe" on enclosures) against the exact rational verdict (`compare::decide`), on random
//! and/or/not combinations of lines, discs, hyperbolas, distances (`sqrt`), `exp(x) + sin(y)`
//! curves, `asin`/`acos` of lines, non-integer powers of distances, inputs against
//! irrational constants and lines with irrational coefficients (affine atoms) at scales from
//! 1e-3 to 1e7: within
//! 1e-12 to 1e-6 (relative) of each atom's boundary it is never "safe" where the exact verdict
//! is "unsafe" (nor where plain evaluation is), away from the boundaries it is plain
//! evaluation's verdict, and at points with an infinite or NaN coordinate (no exact verdict)
//! it is never "safe" where plain evaluation is "unsafe".

use super::rng::Rng;
use corners::compile::compile;
use corners::detect::program::Enclosure;
use corners::expr::{Expr, Formula, Func, Rational, Rel};

/// An exact constant: the `f64` itself as a rational.
fn num(x: f64) -> Expr {
    Expr::num(Rational::from_float(x).expect("finite"))
}

/// A random atom around `(cx, cy)` at scale `s`, and a point near its boundary.
fn atom(rng: &mut Rng, s: f64, cx: f64, cy: f64) -> (Formula, (f64, f64)) {
    let (x, y) = (Expr::sym("xo"), Expr::sym("yo"));
    let rel = [Rel::Lt, Rel::Le, Rel::Gt, Rel::Ge][rng.below(4) as usize];
    let (px, py) = (
        cx + s * rng.uniform(-1.0, 1.0),
        cy + s * rng.uniform(-1.0, 1.0),
    );
    let (dx, dy) = (x.clone() - num(px), y.clone() - num(py));
    match rng.below(10) {
        9 => {
            // Eq. 6's notch: `(yo - g1(xo)) (yo - g2(xo)) CMP 0`, each `g` piecewise linear
            // (a break at `px`, slopes through sqrt 3), which generated code decides by its
            // factors' signs, each `yo - g` (or `g - yo`) one affine ball per branch; sometimes times a
            // negative number and a third factor, `xo - px` (decided unless at the break).
            let r3 = Expr::int(3).sqrt();
            let q = [
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
            ];
            let h = s * rng.uniform(0.1, 1.0);
            let g = |c: f64, k1: f64, k2: f64| {
                Expr::Piecewise(vec![
                    (
                        num(py + c) + num(k1) * r3.clone() * dx.clone(),
                        Formula::rel(x.clone(), Rel::Le, num(px)),
                    ),
                    (
                        num(py + c) + num(k2) * r3.clone() * dx.clone(),
                        Formula::True,
                    ),
                ])
            };
            // The first factor sometimes as `g - yo` (the piecewise first, `yo` negated).
            let first = if rng.below(2) == 0 {
                y.clone() - g(0.0, q[0], q[1])
            } else {
                g(0.0, q[0], q[1]) - y.clone()
            };
            let mut notch = first * (y.clone() - g(h, q[1], q[2]));
            if rng.below(3) == 0 {
                notch = num(-rng.uniform(0.5, 2.0)) * notch * dx.clone();
            }
            let w = s * rng.uniform(-1.0, 1.0);
            let k = if w <= 0.0 { q[0] } else { q[1] };
            (
                Formula::rel(notch, rel, Expr::zero()),
                (px + w, py + k * 3f64.sqrt() * w),
            )
        }
        8 => {
            // A line with an irrational slope (`yo CMP py + q sqrt 3 (xo - px)`, or the slope
            // on `yo` and the constant `sqrt 2`), affine in the inputs: the generated code
            // decides it as one `ball::affine` ball.
            let q = rng.uniform(-4.0, 4.0);
            let w = s * rng.uniform(-1.0, 1.0);
            if rng.below(2) == 0 {
                let line = num(py) + num(q) * Expr::int(3).sqrt() * dx;
                (
                    Formula::rel(y, rel, line),
                    (px + w, py + q * 3f64.sqrt() * w),
                )
            } else {
                let lhs = num(q) * Expr::int(2).sqrt() * dy + dx;
                let c = num(s) * Expr::int(2).sqrt();
                let at = py + (s * std::f64::consts::SQRT_2 - w) / (q * std::f64::consts::SQRT_2);
                (Formula::rel(lhs, rel, c), (px + w, at))
            }
        }
        7 => {
            // An input against an irrational constant (`xo CMP p + q sqrt 2`), which generated
            // code decides against the constant's enclosure.
            let q = s * rng.uniform(-1.0, 1.0);
            let c = num(px) + num(q) * Expr::int(2).sqrt();
            let at = px + q * std::f64::consts::SQRT_2;
            if rng.below(2) == 0 {
                (Formula::rel(x, rel, c), (at, py))
            } else {
                (Formula::rel(c, rel, y), (px, at))
            }
        }
        5 => {
            // asin or acos of a scaled line, within its domain: `f(n . d / s) CMP f(u)`.
            let t = rng.uniform(0.0, std::f64::consts::TAU);
            let (nx, ny) = (t.cos(), t.sin());
            let u = rng.uniform(-0.999, 0.999);
            let func = if rng.below(2) == 0 {
                Func::Asin
            } else {
                Func::Acos
            };
            let arg = (num(nx) * dx + num(ny) * dy) * num(1.0 / s);
            let c = if func == Func::Asin {
                u.asin()
            } else {
                u.acos()
            };
            let f = Formula::rel(arg.apply(func), rel, num(c));
            let w = s * rng.uniform(-1.0, 1.0);
            (f, (px + s * u * nx - w * ny, py + s * u * ny + w * nx))
        }
        6 => {
            // A power with a constant non-integer exponent of a squared distance.
            let r = s * rng.uniform(0.1, 1.0);
            let t = rng.uniform(0.0, std::f64::consts::TAU);
            let (p, q) = [(3, 4), (5, 2)][rng.below(2) as usize];
            let d2 = (dx.powi(2) + dy.powi(2)) * num(1.0 / (s * s));
            let c = (r * r / (s * s)).powf(p as f64 / q as f64);
            let f = Formula::rel(Expr::pow(d2, Expr::rat(p, q)), rel, num(c));
            (f, (px + r * t.cos(), py + r * t.sin()))
        }
        3 => {
            // A distance through a square root.
            let r = s * rng.uniform(0.1, 1.0);
            let t = rng.uniform(0.0, std::f64::consts::TAU);
            let f = Formula::rel((dx.powi(2) + dy.powi(2)).sqrt(), rel, num(r));
            (f, (px + r * t.cos(), py + r * t.sin()))
        }
        4 => {
            // exp(dx / s) + sin(dy / s) = c through (px + s u, py + s w).
            let (u, w) = (rng.uniform(-1.0, 0.5), rng.uniform(-1.5, 1.5));
            let c = u.exp() + w.sin();
            let inv = num(1.0 / s);
            let lhs = (dx * inv.clone()).apply(Func::Exp) + (dy * inv).apply(Func::Sin);
            (Formula::rel(lhs, rel, num(c)), (px + s * u, py + s * w))
        }
        0 => {
            let t = rng.uniform(0.0, std::f64::consts::TAU);
            let (nx, ny) = (t.cos(), t.sin());
            let u = s * rng.uniform(-1.0, 1.0);
            let f = Formula::rel(num(nx) * dx + num(ny) * dy, rel, Expr::zero());
            (f, (px - u * ny, py + u * nx))
        }
        1 => {
            let r = s * rng.uniform(0.1, 1.0);
            let t = rng.uniform(0.0, std::f64::consts::TAU);
            let f = Formula::rel(dx.powi(2) + dy.powi(2), rel, num(r).powi(2));
            (f, (px + r * t.cos(), py + r * t.sin()))
        }
        _ => {
            let c = s * s * rng.uniform(-1.0, 1.0);
            let u = s * rng.uniform(0.1, 1.0) * if rng.below(2) == 0 { 1.0 } else { -1.0 };
            let f = Formula::rel(dx * dy, rel, num(c));
            (f, (px + u, py + c / u))
        }
    }
}

/// A random and/or/not tree over `atoms`.
fn combine(rng: &mut Rng, mut atoms: Vec<Formula>) -> Formula {
    while atoms.len() > 1 {
        let k = 2 + rng.below(2.min(atoms.len() as u64 - 1)) as usize;
        let parts: Vec<Formula> = (0..k.min(atoms.len()))
            .map(|_| atoms.swap_remove(rng.below(atoms.len() as u64) as usize))
            .collect();
        let mut f = if rng.below(2) == 0 {
            Formula::and(parts)
        } else {
            Formula::or(parts)
        };
        if rng.below(4) == 0 {
            f = Formula::not(f);
        }
        atoms.push(f);
    }
    atoms.pop().unwrap_or(Formula::False)
}

/// A random case: a formula of 2 to 6 atoms at a scale from 1e-3 to 1e7, `per_atom` points
/// around each atom's boundary point (itself, 1 to 4 ulps off it, then within 1e-12 to 1e-6
/// of the scale) and 16 points away.
struct Case {
    f: Formula,
    near: Vec<(f64, f64)>,
    away: Vec<(f64, f64)>,
}

fn case(rng: &mut Rng, per_atom: usize) -> Case {
    let s = 10f64.powf(rng.uniform(-3.0, 7.0));
    let (cx, cy) = (s * rng.uniform(-10.0, 10.0), s * rng.uniform(-10.0, 10.0));
    let n = 2 + rng.below(5) as usize;
    let (atoms, boundary): (Vec<Formula>, Vec<(f64, f64)>) =
        (0..n).map(|_| atom(rng, s, cx, cy)).unzip();
    let f = combine(rng, atoms);
    let mut near = Vec::new();
    for &(bx, by) in &boundary {
        for k in 0..per_atom {
            if (1..=4).contains(&k) {
                // Within rounding: 1 to 4 ulps off the boundary point in `yo` (where plain
                // evaluation's verdict is often wrong), alternately above and below.
                let mut v = by;
                for _ in 0..k.div_ceil(2) {
                    v = super::program::step(v, k % 2 == 0);
                }
                near.push((bx, v));
                continue;
            }
            let d = if k == 0 {
                0.0
            } else {
                s * 10f64.powf(rng.uniform(-12.0, -6.0))
            };
            let t = rng.uniform(0.0, std::f64::consts::TAU);
            near.push((bx + d * t.cos(), by + d * t.sin()));
        }
    }
    let away = (0..16)
        .map(|_| {
            (
                cx + s * rng.uniform(-3.0, 3.0),
                cy + s * rng.uniform(-3.0, 3.0),
            )
        })
        .collect();
    Case { f, near, away }
}

/// Points with an infinite or NaN coordinate (beside a coordinate 0, ±1 or the case's first
/// near point), which have no exact verdict: there conservative evaluation is never "safe"
/// where plain evaluation is "unsafe".
fn non_finite(c: &Case) -> Vec<(f64, f64)> {
    let (bx, by) = c.near.first().copied().unwrap_or((0.0, 0.0));
    let mut pts = Vec::new();
    for odd in [f64::INFINITY, f64::NEG_INFINITY, f64::NAN] {
        for other in [0.0, -0.0, 1.0, -1.0, bx, by] {
            pts.push((odd, other));
            pts.push((other, odd));
        }
    }
    pts
}

/// Products of bare inputs (each factor an exact ball of radius 0) against 0, one atom per
/// formula (a product two atoms share is bound once and compared as a ball):
/// `!(xo yo <= 0)` and `xo yo != 0`, which `inf * 0 = NaN` makes plain evaluation call unsafe.
fn products_of_inputs() -> Vec<Case> {
    let p = Expr::sym("xo") * Expr::sym("yo");
    [
        Formula::not(Formula::rel(p.clone(), Rel::Le, Expr::int(0))),
        Formula::rel(p, Rel::Ne, Expr::int(0)),
    ]
    .into_iter()
    .map(|f| Case {
        f,
        near: vec![(0.0, 0.0), (1.0, 0.0), (0.0, -1.0), (2.0, 3.0)],
        away: Vec::new(),
    })
    .collect()
}

/// What the near and away points of the cases showed: the counts the tests bound.
#[derive(Default)]
struct Tally {
    near: usize,
    exact_unsafe: usize,
    certified_safe: usize,
    away: usize,
    away_differ: usize,
    non_finite: usize,
}

impl Tally {
    /// One near point: `cons` (conservative) is never safe where the exact verdict or plain
    /// evaluation is unsafe.
    fn near(&mut self, what: &str, c: &Case, (x, y): (f64, f64), plain: bool, cons: bool) {
        let exact = super::program::exact_verdict(&c.f, &[], &[], x, y);
        self.near += 1;
        self.exact_unsafe += usize::from(exact == Some(true));
        self.certified_safe += usize::from(!cons);
        assert!(
            cons || exact != Some(true),
            "{what}: certified safe where the exact verdict is unsafe at ({x:?}, {y:?})\n\
             formula: {}",
            c.f
        );
        assert!(
            cons || !plain,
            "{what}: certified safe where plain evaluation is not at ({x:?}, {y:?})\n\
             formula: {}",
            c.f
        );
    }

    /// One point with a non-finite coordinate: `cons` is never safe where `plain` is unsafe.
    fn non_finite(&mut self, what: &str, c: &Case, (x, y): (f64, f64), plain: bool, cons: bool) {
        self.non_finite += 1;
        assert!(
            cons || !plain,
            "{what}: conservative safe where plain evaluation is unsafe at ({x:?}, {y:?})\n\
             formula: {}",
            c.f
        );
    }

    fn finish(&self, what: &str) {
        println!(
            "{what}: near the boundary: {} points, {} exactly unsafe, {} certified safe; away: \
             {} of {} differ from plain evaluation; {} non-finite points",
            self.near,
            self.exact_unsafe,
            self.certified_safe,
            self.away_differ,
            self.away,
            self.non_finite
        );
        assert!(
            self.exact_unsafe * 5 >= self.near,
            "too few exactly unsafe points"
        );
        assert!(
            self.certified_safe * 5 >= self.near,
            "too few certified safe points"
        );
        assert!(
            self.away_differ * 200 <= self.away,
            "{what}: {} of {} points away from the boundary differ from plain evaluation",
            self.away_differ,
            self.away
        );
    }
}

#[test]
fn certified_safe_is_exactly_safe_at_extreme_scales() {
    let mut rng = Rng(0x00c0_ffee_5eed_0011);
    let mut tally = Tally::default();
    let mut products = products_of_inputs().into_iter();
    for k in 0..402 {
        let c = if k < 400 {
            case(&mut rng, 8)
        } else {
            products.next().expect("two product cases")
        };
        let compiled = compile(&c.f, &[]).unwrap();
        let program = compiled.program().unwrap();
        let mut scratch = vec![0.0; program.n_regs()];
        let mut regs = vec![Enclosure::UNWRITTEN; program.n_regs()];
        let mut reach = vec![false; program.conservative_reach_len()];
        let mut both = |x: f64, y: f64| {
            (
                program.eval(&[], x, y, &mut scratch),
                program.eval_conservative(&[], x, y, &mut regs, &mut reach),
            )
        };
        for &(x, y) in &c.near {
            let (plain, cons) = both(x, y);
            let what = format!("program, case {k}");
            tally.near(&what, &c, (x, y), plain != Ok(false), cons != Ok(false));
        }
        for &(x, y) in &c.away {
            let (plain, cons) = both(x, y);
            tally.away += 1;
            tally.away_differ += usize::from(plain != cons);
        }
        for (x, y) in non_finite(&c) {
            let (plain, cons) = both(x, y);
            let what = format!("program, case {k}");
            tally.non_finite(&what, &c, (x, y), plain != Ok(false), cons != Ok(false));
        }
    }
    tally.finish("program");
}

/// The same for the Rust export (`corners_codegen::rust::module`): its
/// `is_unsafe_conservative`, compiled by rustc, on 100 random cases (32 points near each
/// atom's boundary: the modules' compilation is the cost, not the points).
#[test]
fn generated_conservative_safe_is_exactly_safe_at_extreme_scales() {
    let mut rng = Rng(0x00c0_ffee_5eed_0022);
    let mut cases: Vec<Case> = (0..100).map(|_| case(&mut rng, 32)).collect();
    cases.extend(products_of_inputs());
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("certify_rustc");
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("a scratch directory");
    let mut main = String::new();
    let mut arms = String::new();
    for (k, c) in cases.iter().enumerate() {
        let module = corners::codegen::rust::module(&c.f, &[], "is_unsafe");
        std::fs::write(dir.join(format!("f{k}.rs")), module).expect("write a module");
        main.push_str(&format!("#[path = \"f{k}.rs\"]\nmod f{k};\n"));
        arms.push_str(&format!(
            "            {k} => (f{k}::is_unsafe(x, y), f{k}::is_unsafe_conservative(x, y)),\n"
        ));
    }
    main.push_str(&format!(
        "use std::io::{{BufRead, Write}};\nfn main() {{\n    let mut out = std::io::stdout().lock();\n    \
         for line in std::io::stdin().lock().lines() {{\n        let line = line.unwrap();\n        \
         let v: Vec<u64> = line.split(' ').map(|t| t.parse().unwrap()).collect();\n        \
         let (x, y) = (f64::from_bits(v[1]), f64::from_bits(v[2]));\n        \
         let (p, c) = match v[0] {{\n{arms}            _ => unreachable!(),\n        }};\n        \
         writeln!(out, \"{{}} {{}}\", p, c).unwrap();\n    }}\n}}\n"
    ));
    std::fs::write(dir.join("main.rs"), &main).expect("write main.rs");
    let bin = crate::clients::rustc_main(&dir, &[]);
    let mut input = String::new();
    let mut points = Vec::new();
    for (k, c) in cases.iter().enumerate() {
        for (kind, pts) in [(0, c.near.clone()), (1, c.away.clone()), (2, non_finite(c))] {
            for (x, y) in pts {
                input.push_str(&format!("{k} {} {}\n", x.to_bits(), y.to_bits()));
                points.push((k, kind, x, y));
            }
        }
    }
    let mut child = std::process::Command::new(&bin)
        .stdin(std::process::Stdio::piped())
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("the binary runs");
    let mut stdin = child.stdin.take().expect("piped stdin");
    let writer = std::thread::spawn(move || {
        use std::io::Write;
        stdin.write_all(input.as_bytes())
    });
    let out = child.wait_with_output().expect("the binary finishes");
    writer
        .join()
        .expect("the writer")
        .expect("write the points");
    let out = String::from_utf8(out.stdout).expect("UTF-8");
    let lines: Vec<&str> = out.lines().collect();
    assert_eq!(lines.len(), points.len());
    let mut tally = Tally::default();
    for (&(k, kind, x, y), line) in points.iter().zip(lines) {
        let (plain, cons) = (line.starts_with("true"), line.ends_with("true"));
        let what = format!("export, case {k}");
        match kind {
            0 => tally.near(&what, &cases[k], (x, y), plain, cons),
            1 => {
                tally.away += 1;
                tally.away_differ += usize::from(plain != cons);
            }
            _ => tally.non_finite(&what, &cases[k], (x, y), plain, cons),
        }
    }
    tally.finish("export");
}
