//! Conservative evaluation (`Program::eval_conservative`, which certifies plain evaluation's
//! "safe" on enclosures) against the exact rational verdict (`compare::decide`), on random
//! and/or/not combinations of lines, discs, hyperbolas, distances (`sqrt`) and
//! `exp(x) + sin(y)` curves at scales from 1e-3 to 1e7: within
//! 1e-12 to 1e-6 (relative) of each atom's boundary it is never "safe" where the exact verdict
//! is "unsafe" (nor where plain evaluation is), and away from the boundaries it is plain
//! evaluation's verdict.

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
    match rng.below(5) {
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

#[test]
fn certified_safe_is_exactly_safe_at_extreme_scales() {
    let mut rng = Rng(0x00c0_ffee_5eed_0011);
    let (mut near, mut exact_unsafe, mut certified_safe) = (0usize, 0usize, 0usize);
    let (mut away, mut away_differ) = (0usize, 0usize);
    for case in 0..400 {
        let s = 10f64.powf(rng.uniform(-3.0, 7.0));
        let (cx, cy) = (s * rng.uniform(-10.0, 10.0), s * rng.uniform(-10.0, 10.0));
        let n = 2 + rng.below(5) as usize;
        let (atoms, boundary): (Vec<Formula>, Vec<(f64, f64)>) =
            (0..n).map(|_| atom(&mut rng, s, cx, cy)).unzip();
        let f = combine(&mut rng, atoms);
        let compiled = compile(&f, &[]).unwrap();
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
        for &(bx, by) in &boundary {
            for k in 0..8 {
                let d = if k == 0 {
                    0.0
                } else {
                    s * 10f64.powf(rng.uniform(-12.0, -6.0))
                };
                let t = rng.uniform(0.0, std::f64::consts::TAU);
                let (x, y) = (bx + d * t.cos(), by + d * t.sin());
                let (plain, cons) = both(x, y);
                let exact = super::program::exact_verdict(&f, &[], &[], x, y);
                near += 1;
                exact_unsafe += usize::from(exact == Some(true));
                certified_safe += usize::from(cons == Ok(false));
                assert!(
                    !(cons == Ok(false) && exact == Some(true)),
                    "case {case}: certified safe where the exact verdict is unsafe at \
                     ({x:?}, {y:?})\nformula: {f}"
                );
                assert!(
                    !(cons == Ok(false) && plain != Ok(false)),
                    "case {case}: certified safe where plain evaluation is not at ({x:?}, {y:?})"
                );
            }
        }
        for _ in 0..16 {
            let (x, y) = (
                cx + s * rng.uniform(-3.0, 3.0),
                cy + s * rng.uniform(-3.0, 3.0),
            );
            let (plain, cons) = both(x, y);
            away += 1;
            away_differ += usize::from(plain != cons);
        }
    }
    println!(
        "near the boundary: {near} points, {exact_unsafe} exactly unsafe, {certified_safe} \
         certified safe; away: {away_differ} of {away} differ from plain evaluation"
    );
    assert!(exact_unsafe * 5 >= near, "too few exactly unsafe points");
    assert!(certified_safe * 5 >= near, "too few certified safe points");
    assert!(
        away_differ * 200 <= away,
        "{away_differ} of {away} points away from the boundary differ from plain evaluation"
    );
}
