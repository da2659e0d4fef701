//! Conservative evaluation of regions whose transition points are `root_k` nodes
//! (`examples/quartic_symbolic.corners`: roots of the cubic `8 a t^3 - 4 b t`), through
//! `corners_interval::root_enclosure`: `Program::eval_conservative` and the Rust export's
//! `is_unsafe_conservative` equal plain evaluation away from the boundary, and are never "safe"
//! where the exact verdict or plain evaluation is "unsafe" near it.

use crate::clients::rustc_main;
use crate::program::exact_verdict;
use crate::rng::Rng;
use corners::compile::compile;
use corners::detect::program::{Enclosure, Op};
use std::io::Write;
use std::process::{Command, Stdio};

/// A parameter point `(a, b)` and a point `(x, y)`.
type Case = ([f64; 2], f64, f64);

/// The points: uniform ones (`away`), then, per parameter point, points at and within 1e-12 ..
/// 1e-6 of the boundary found by bisecting unsafe-safe segments of plain evaluation.
struct Points {
    away: Vec<Case>,
    near: Vec<Case>,
}

/// Plain evaluation at a parameter point and a point (`None`: an error).
type Plain<'a> = dyn FnMut(&[f64; 2], f64, f64) -> Option<bool> + 'a;

fn points(eval: &mut Plain, rng: &mut Rng) -> Points {
    let (mut away, mut near) = (Vec::new(), Vec::new());
    for _ in 0..8 {
        let p = [rng.uniform(0.05, 4.0), rng.uniform(-3.0, 6.0)];
        let (mut unsafe_pts, mut safe_pts) = (Vec::new(), Vec::new());
        for _ in 0..3000 {
            let (x, y) = (rng.uniform(-3.0, 3.0), rng.uniform(-4.0, 10.0));
            match eval(&p, x, y) {
                Some(true) => unsafe_pts.push((x, y)),
                Some(false) => safe_pts.push((x, y)),
                None => {}
            }
            away.push((p, x, y));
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
            near.push((p, u.0, u.1));
            near.push((p, s.0, s.1));
            for k in 0..6 {
                let d = 10f64.powf(rng.uniform(-12.0, -6.0)) * if k % 2 == 0 { 1.0 } else { -1.0 };
                near.push((p, u.0 + d * dir.0, u.1 + d * dir.1));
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
    let spec = corners::lang::parse(&src, &path).unwrap();
    let region = corners::region::generate(&spec).unwrap();
    let compiled = compile(&region.formula, &region.params).unwrap();
    assert!(compiled.code.iter().any(|op| matches!(op, Op::Root { .. })));
    (region, compiled)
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
    for (&(p, x, y), &(plain, cons)) in cases.iter().zip(verdicts) {
        differ += usize::from(plain != Some(cons));
        assert!(
            plain != Some(true) || cons,
            "{what}: conservative safe where plain is unsafe at {p:?} ({x:?}, {y:?})"
        );
        if exact && !cons {
            let v = exact_verdict(&region.formula, &region.params, &p, x, y);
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

/// `Program::eval_conservative` on the quartic at 8 random parameter points.
#[test]
fn interpreter_encloses_the_quartic_roots() {
    let (region, compiled) = quartic();
    let program = compiled.program().unwrap();
    let mut scratch = vec![0.0; program.n_regs()];
    let mut regs = vec![Enclosure::UNWRITTEN; program.n_regs()];
    let mut reach = vec![false; program.conservative_reach_len()];
    let mut plain = |p: &[f64; 2], x: f64, y: f64| program.eval(p, x, y, &mut scratch).ok();
    let mut rng = Rng(0x0dd_c0ef);
    let pts = points(&mut plain, &mut rng);
    let mut verdicts = |cases: &[Case]| -> Vec<(Option<bool>, bool)> {
        cases
            .iter()
            .map(|(p, x, y)| {
                let cons = program.eval_conservative(p, *x, *y, &mut regs, &mut reach);
                (plain(p, *x, *y), cons != Ok(false))
            })
            .collect()
    };
    let away = verdicts(&pts.away);
    let near = verdicts(&pts.near);
    let differ = check("interpreter, away", &region, &pts.away, &away, false);
    // Before the enclosure, every point whose evaluation reached a root was unsafe.
    assert!(
        differ * 1000 <= pts.away.len(),
        "{differ} of {}",
        pts.away.len()
    );
    check("interpreter, near", &region, &pts.near, &near, true);
}

/// The Rust export's `is_unsafe_conservative` (compiled with rustc) on the same kind of points.
#[test]
fn rust_export_encloses_the_quartic_roots() {
    let (region, compiled) = quartic();
    let program = compiled.program().unwrap();
    let mut scratch = vec![0.0; program.n_regs()];
    let mut plain = |p: &[f64; 2], x: f64, y: f64| program.eval(p, x, y, &mut scratch).ok();
    let mut rng = Rng(0x0e4_907e);
    let pts = points(&mut plain, &mut rng);
    let dir = crate::clients::scratch("root_enclosure_export");
    let module = corners::codegen::rust::module(&region.formula, &region.params, "is_unsafe");
    assert!(
        module.contains("root_enclosure(&["),
        "the conservative body encloses roots"
    );
    std::fs::write(dir.join("quartic.rs"), &module).unwrap();
    let names: Vec<&str> = region.params.iter().map(String::as_str).collect();
    assert_eq!(names, ["a", "b"]);
    let main = "#[path = \"quartic.rs\"]\nmod quartic;\nuse std::io::{BufRead, Write};\nfn main() {\n    let mut out = std::io::BufWriter::new(std::io::stdout());\n    for line in std::io::stdin().lock().lines() {\n        let v: Vec<f64> = line.unwrap().split(' ').map(|s| f64::from_bits(s.parse().unwrap())).collect();\n        let plain = quartic::is_unsafe(v[0], v[1], v[2], v[3]);\n        let cons = quartic::is_unsafe_conservative(v[0], v[1], v[2], v[3]);\n        writeln!(out, \"{}\", u8::from(plain) + 2 * u8::from(cons)).unwrap();\n    }\n}\n";
    std::fs::write(dir.join("main.rs"), main).unwrap();
    let bin = rustc_main(&dir, &["-O"]);
    let mut run = |cases: &[Case]| -> Vec<(Option<bool>, bool)> {
        let mut child = Command::new(&bin)
            .stdin(Stdio::piped())
            .stdout(Stdio::piped())
            .spawn()
            .unwrap();
        let mut input = String::new();
        for (p, x, y) in cases {
            for v in [p[0], p[1], *x, *y] {
                input.push_str(&v.to_bits().to_string());
                input.push(' ');
            }
            input.pop();
            input.push('\n');
        }
        child
            .stdin
            .take()
            .unwrap()
            .write_all(input.as_bytes())
            .unwrap();
        let out = child.wait_with_output().unwrap();
        let text = String::from_utf8(out.stdout).unwrap();
        let got: Vec<(Option<bool>, bool)> = text
            .lines()
            .zip(cases)
            .map(|(l, (p, x, y))| {
                let v: u8 = l.parse().unwrap();
                // The export's plain verdict is eval's where eval succeeds.
                let eval = plain(p, *x, *y);
                if let Some(e) = eval {
                    assert_eq!(e, v & 1 == 1, "export plain at {p:?} ({x:?}, {y:?})");
                }
                (Some(v & 1 == 1), v & 2 == 2)
            })
            .collect();
        assert_eq!(got.len(), cases.len());
        got
    };
    let away = run(&pts.away);
    let near = run(&pts.near);
    let differ = check("export, away", &region, &pts.away, &away, false);
    assert!(
        differ * 1000 <= pts.away.len(),
        "{differ} of {}",
        pts.away.len()
    );
    check("export, near", &region, &pts.near, &near, true);
}
