//! Conservative evaluation of regions whose transition points are `root_k` nodes
//! (`examples/quartic_symbolic.corners`: roots of the cubic `8 a t^3 - 4 b t`; a quartic under
//! a hexagon: cubics with `sqrt(3)` in their constant coefficients, folded at generation time
//! in the export), through `corners_interval::root_enclosure`: `Program::eval_conservative` and
//! the Rust export's `is_unsafe_conservative` equal plain evaluation away from the boundary,
//! and are never "safe" where the exact verdict or plain evaluation is "unsafe" near it.

use crate::clients::rustc_main;
use crate::program::exact_verdict;
use crate::rng::Rng;
use corners::compile::compile;
use corners::detect::program::{Enclosure, Op};
use std::io::Write;
use std::process::{Command, Stdio};

/// A parameter point and a point `(x, y)`.
type Case = (Vec<f64>, f64, f64);

/// A region with roots, and where to sample it.
struct Subject {
    name: &'static str,
    region: corners::region::Region,
    compiled: corners::compile::CompiledRegion,
    /// A random parameter point.
    params: fn(&mut Rng) -> Vec<f64>,
    /// The sampled box, `[x0, x1] x [y0, y1]`.
    bounds: [f64; 4],
}

/// The points: uniform ones (`away`), then, per parameter point, points at and within 1e-12 ..
/// 1e-6 of the boundary found by bisecting unsafe-safe segments of plain evaluation.
struct Points {
    away: Vec<Case>,
    near: Vec<Case>,
}

/// Plain evaluation at a parameter point and a point (`None`: an error).
type Plain<'a> = dyn FnMut(&[f64], f64, f64) -> Option<bool> + 'a;

fn points(subject: &Subject, eval: &mut Plain, rng: &mut Rng) -> Points {
    let (mut away, mut near) = (Vec::new(), Vec::new());
    let [x0, x1, y0, y1] = subject.bounds;
    for _ in 0..8 {
        let p = (subject.params)(rng);
        let (mut unsafe_pts, mut safe_pts) = (Vec::new(), Vec::new());
        for _ in 0..3000 {
            let (x, y) = (rng.uniform(x0, x1), rng.uniform(y0, y1));
            match eval(&p, x, y) {
                Some(true) => unsafe_pts.push((x, y)),
                Some(false) => safe_pts.push((x, y)),
                None => {}
            }
            away.push((p.clone(), x, y));
        }
        assert!(!unsafe_pts.is_empty() && !safe_pts.is_empty(), "{p:?}");
        for _ in 0..25 {
            let u0 = unsafe_pts[rng.below(unsafe_pts.len() as u64) as usize];
            let s0 = safe_pts[rng.below(safe_pts.len() as u64) as usize];
            let (mut u, mut s) = (u0, s0);
            for _ in 0..200 {
                let m = (0.5 * (u.0 + s.0), 0.5 * (u.1 + s.1));
                if m == u || m == s {
                    break;
                }
                match eval(&p, m.0, m.1) {
                    Some(true) => u = m,
                    Some(false) => s = m,
                    None => break,
                }
            }
            let len = (s0.0 - u0.0).hypot(s0.1 - u0.1);
            let dir = ((s0.0 - u0.0) / len, (s0.1 - u0.1) / len);
            near.push((p.clone(), u.0, u.1));
            near.push((p.clone(), s.0, s.1));
            for k in 0..6 {
                let d = 10f64.powf(rng.uniform(-12.0, -6.0)) * if k % 2 == 0 { 1.0 } else { -1.0 };
                near.push((p.clone(), u.0 + d * dir.0, u.1 + d * dir.1));
            }
        }
    }
    Points { away, near }
}

/// The quartic's region, compiled, with its program's `Op::Root`s checked present.
pub(crate) fn quartic() -> (corners::region::Region, corners::compile::CompiledRegion) {
    let path = format!(
        "{}/examples/quartic_symbolic.corners",
        env!("CARGO_MANIFEST_DIR")
    );
    let src = std::fs::read_to_string(&path).unwrap();
    compile_spec(&src, &path)
}

fn compile_spec(
    src: &str,
    name: &str,
) -> (corners::region::Region, corners::compile::CompiledRegion) {
    let spec = corners::lang::parse(src, name).unwrap();
    let region = corners::region::generate(&spec).unwrap();
    let compiled = compile(&region.formula, &region.params).unwrap();
    assert!(compiled.code.iter().any(|op| matches!(op, Op::Root { .. })));
    (region, compiled)
}

/// The two regions: the symbolic quartic at random `a > 0, b`, and a numeric quartic under a
/// hexagon (region_oracle's `irrational_cubic_transition_equations_have_exact_roots`).
fn subjects() -> [Subject; 2] {
    let (region, compiled) = quartic();
    let quartic = Subject {
        name: "quartic_symbolic",
        region,
        compiled,
        params: |rng| vec![rng.uniform(0.05, 4.0), rng.uniform(-3.0, 6.0)],
        bounds: [-3.0, 3.0, -4.0, 10.0],
    };
    let src = "trajectory\n  y = x^4/20 - x^2/2 + x/3 for -3 <= x <= 3\nvehicle regular(6, 1)\n";
    let (region, compiled) = compile_spec(src, "quartic_hexagon");
    let hexagon = Subject {
        name: "quartic_hexagon",
        region,
        compiled,
        params: |_| Vec::new(),
        bounds: [-5.0, 5.0, -3.0, 4.0],
    };
    [quartic, hexagon]
}

/// Checks the verdicts `(plain, conservative)` of `cases` (`None`: an error, unsafe for the
/// conservative side): conservative never safe where plain or the exact verdict is unsafe;
/// returns how many differ from plain.
fn check(
    what: &str,
    region: &corners::region::Region,
    cases: &[Case],
    verdicts: &[(Option<bool>, bool)],
    exact: bool,
) -> usize {
    let (mut differ, mut exact_safe, mut undecided) = (0, 0, 0);
    for ((p, x, y), &(plain, cons)) in cases.iter().zip(verdicts) {
        let (x, y) = (*x, *y);
        differ += usize::from(plain != Some(cons));
        assert!(
            plain != Some(true) || cons,
            "{what}: conservative safe where plain is unsafe at {p:?} ({x:?}, {y:?})"
        );
        if exact && !cons {
            let v = exact_verdict(&region.formula, &region.params, p, x, y);
            exact_safe += usize::from(v == Some(false));
            undecided += usize::from(v.is_none());
            assert!(
                v != Some(true),
                "{what}: conservative safe where the exact verdict is unsafe at {p:?} ({x:?}, {y:?})"
            );
        }
    }
    println!(
        "{what}: {differ} of {} differ from plain; of the safe ones, {exact_safe} exactly safe, \
         {undecided} undecided exactly",
        cases.len()
    );
    if exact {
        assert!(
            exact_safe > 10 * undecided,
            "{what}: {exact_safe} {undecided}"
        );
    }
    differ
}

/// `Program::eval_conservative` on both regions (the quartic at 8 random parameter points).
#[test]
fn interpreter_encloses_the_roots() {
    for subject in subjects() {
        let program = subject.compiled.program().unwrap();
        let mut scratch = vec![0.0; program.n_regs()];
        let mut regs = vec![Enclosure::UNWRITTEN; program.n_regs()];
        let mut reach = vec![false; program.conservative_reach_len()];
        let mut plain = |p: &[f64], x: f64, y: f64| program.eval(p, x, y, &mut scratch).ok();
        let mut rng = Rng(0x0dd_c0ef);
        let pts = points(&subject, &mut plain, &mut rng);
        let mut verdicts = |cases: &[Case]| -> Vec<(Option<bool>, bool)> {
            cases
                .iter()
                .map(|(p, x, y)| {
                    let cons = program.eval_conservative(p, *x, *y, &mut regs, &mut reach);
                    (plain(p, *x, *y), cons != Ok(false))
                })
                .collect()
        };
        let (away, near) = (verdicts(&pts.away), verdicts(&pts.near));
        let what = format!("{}, interpreter", subject.name);
        let differ = check(&what, &subject.region, &pts.away, &away, false);
        // Before the enclosure, every point whose evaluation reached a root was unsafe.
        assert!(differ * 1000 <= pts.away.len(), "{what}: {differ}");
        check(&what, &subject.region, &pts.near, &near, true);
    }
}

/// The Rust export's `is_unsafe_conservative` (compiled with rustc) on both regions.
#[test]
fn rust_export_encloses_the_roots() {
    let subjects = subjects();
    let dir = crate::clients::scratch("root_enclosure_export");
    let mut main = String::from("use std::io::{BufRead, Write};\n");
    let mut arms = String::new();
    for (k, subject) in subjects.iter().enumerate() {
        let region = &subject.region;
        let module = corners::codegen::rust::module(&region.formula, &region.params, "is_unsafe");
        std::fs::write(dir.join(format!("m{k}.rs")), &module).unwrap();
        main.push_str(&format!("#[path = \"m{k}.rs\"]\nmod m{k};\n"));
        let args: Vec<String> = (0..region.params.len() + 2)
            .map(|i| format!("v[{}]", i + 1))
            .collect();
        let args = args.join(", ");
        arms.push_str(&format!(
            "            {k} => (m{k}::is_unsafe({args}), m{k}::is_unsafe_conservative({args})),\n"
        ));
    }
    // The symbolic quartic's roots are enclosed at run time, the hexagon's folded to literals.
    let m0 = std::fs::read_to_string(dir.join("m0.rs")).unwrap();
    let m1 = std::fs::read_to_string(dir.join("m1.rs")).unwrap();
    assert!(
        m0.contains("corners_interval::root_enclosure(&["),
        "run-time enclosure"
    );
    assert!(
        !m1.contains("corners_interval::root_enclosure(&["),
        "folded enclosures"
    );
    main.push_str(&format!("fn main() {{\n    let mut out = std::io::BufWriter::new(std::io::stdout());\n    for line in std::io::stdin().lock().lines() {{\n        let v: Vec<f64> = line.unwrap().split(' ').map(|s| f64::from_bits(s.parse().unwrap())).collect();\n        let (plain, cons) = match v[0].to_bits() {{\n{arms}            _ => unreachable!(),\n        }};\n        writeln!(out, \"{{}}\", u8::from(plain) + 2 * u8::from(cons)).unwrap();\n    }}\n}}\n"));
    std::fs::write(dir.join("main.rs"), main).unwrap();
    let bin = rustc_main(&dir, &["-O".to_string()]);
    for (k, subject) in subjects.iter().enumerate() {
        let program = subject.compiled.program().unwrap();
        let mut scratch = vec![0.0; program.n_regs()];
        let mut plain = |p: &[f64], x: f64, y: f64| program.eval(p, x, y, &mut scratch).ok();
        let mut rng = Rng(0x0e4_907e);
        let pts = points(subject, &mut plain, &mut rng);
        let mut run = |cases: &[Case]| -> Vec<(Option<bool>, bool)> {
            let mut child = Command::new(&bin)
                .stdin(Stdio::piped())
                .stdout(Stdio::piped())
                .spawn()
                .unwrap();
            let mut input = String::new();
            for (p, x, y) in cases {
                // The subject's index as the bits of the first number.
                let mut line = vec![(k as u64).to_string()];
                line.extend(p.iter().chain([x, y]).map(|v| v.to_bits().to_string()));
                input.push_str(&line.join(" "));
                input.push('\n');
            }
            let mut stdin = child.stdin.take().unwrap();
            stdin.write_all(input.as_bytes()).unwrap();
            drop(stdin);
            let out = child.wait_with_output().unwrap();
            let text = String::from_utf8(out.stdout).unwrap();
            let got: Vec<(Option<bool>, bool)> = text
                .lines()
                .zip(cases)
                .map(|(l, (p, x, y))| {
                    let v: u8 = l.parse().unwrap();
                    // The export's plain verdict is eval's where eval succeeds.
                    if let Some(e) = plain(p, *x, *y) {
                        assert_eq!(e, v & 1 == 1, "export plain at {p:?} ({x:?}, {y:?})");
                    }
                    (Some(v & 1 == 1), v & 2 == 2)
                })
                .collect();
            assert_eq!(got.len(), cases.len());
            got
        };
        let (away, near) = (run(&pts.away), run(&pts.near));
        let what = format!("{}, export", subject.name);
        let differ = check(&what, &subject.region, &pts.away, &away, false);
        assert!(differ * 1000 <= pts.away.len(), "{what}: {differ}");
        check(&what, &subject.region, &pts.near, &near, true);
    }
}
