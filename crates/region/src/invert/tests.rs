//! Unit tests of the closed-form inversion of transcendental kernels.

use super::*;
use corners_expr::{Assumptions, Formula, Rational, Rel};
use corners_lang::Axis;

fn x() -> Expr {
    Expr::sym("x")
}

fn a() -> Expr {
    Expr::sym("a")
}

fn piece(phi: &Expr, lo: Option<Expr>, hi: Option<Expr>) -> LocalPiece {
    LocalPiece {
        index: 0,
        var: Axis::X,
        f: phi.clone(),
        df: phi.diff("x"),
        lo,
        hi,
    }
}

/// Sign changes of `phi(x)` (parameters set by `env`) on `(lo, hi)`: the cells of a dense
/// grid whose end values differ in sign.
fn scan(phi: &Expr, env: &[(&str, f64)], lo: f64, hi: f64) -> Vec<(f64, f64)> {
    let n = 20_000;
    let at = |t: f64| {
        let mut e = env.to_vec();
        e.push(("x", t));
        phi.eval(e.as_slice()).unwrap_or(f64::NAN)
    };
    // The last grid point with a nonzero value: a zero value is no sign.
    let mut out = Vec::new();
    let mut prev: Option<(f64, bool)> = None;
    for i in 0..=n {
        let t = lo + (hi - lo) * i as f64 / n as f64;
        let v = at(t);
        if !v.is_finite() || v == 0.0 {
            continue;
        }
        if let Some((t0, positive)) = prev {
            if positive != (v > 0.0) {
                out.push((t0, t));
            }
        }
        prev = Some((t, v > 0.0));
    }
    out
}

/// Every case of `kernel_roots` over the forks (no witnesses): `(guards, candidates)`.
fn cases(p: &LocalPiece, phi: &Expr, facts: &Assumptions) -> Vec<(Vec<Formula>, Vec<Expr>)> {
    let mut out = Vec::new();
    let mut stack = vec![Vec::new()];
    while let Some(script) = stack.pop() {
        let mut d = Decider::symbolic(facts.clone(), script.clone(), None, None);
        let r = kernel_roots(p, phi, &mut d);
        let taken = d.taken().to_vec();
        for k in script.len()..taken.len() {
            let mut alt = taken[..k].to_vec();
            alt.push(!taken[k]);
            stack.push(alt);
        }
        match r {
            Ok(Some(roots)) => out.push((d.guards().to_vec(), roots)),
            Ok(None) => panic!("{phi}: not of the kernel form"),
            Err(RegionError::Infeasible) => {}
            Err(e) => panic!("{phi}: {e}"),
        }
    }
    out
}

/// At each parameter value, every case whose guards hold has a candidate in every sign
/// change cell of the scan, and every candidate inside the domain is a root of `phi`.
fn agrees(phi: &Expr, lo: Option<f64>, hi: Option<f64>, facts: &Assumptions, values: &[f64]) {
    let num = |v: Option<f64>| v.map(|v| Expr::num(Rational::from_float(v).expect("finite")));
    let p = piece(phi, num(lo), num(hi));
    let all = cases(&p, phi, facts);
    let (slo, shi) = (lo.unwrap_or(-30.0), hi.unwrap_or(30.0));
    for &v in values {
        let env = [("a", v)];
        let mut applicable = 0;
        for (guards, roots) in &all {
            if !guards.iter().all(|g| g.eval(&env[..]).unwrap_or(false)) {
                continue;
            }
            applicable += 1;
            let ts: Vec<f64> = roots
                .iter()
                .filter_map(|r| r.eval(&env[..]).ok())
                .filter(|t| t.is_finite() && *t > slo - 1e-9 && *t < shi + 1e-9)
                .collect();
            for (c0, c1) in scan(phi, &env, slo, shi) {
                assert!(
                    ts.iter().any(|t| *t >= c0 - 1e-9 && *t <= c1 + 1e-9),
                    "{phi} at a = {v}: the sign change in [{c0}, {c1}] is missed by {roots:?} \
                     (guards {guards:?})"
                );
            }
            for t in &ts {
                let e = [("a", v), ("x", *t)];
                let r = phi.eval(&e[..]).expect("defined");
                assert!(r.abs() < 1e-7, "{phi} at a = {v}: candidate {t} gives {r}");
            }
        }
        assert!(applicable > 0, "{phi} at a = {v}: no case applies");
    }
}

fn positive_a() -> Assumptions {
    Assumptions::new().with(Formula::rel(a(), Rel::Gt, Expr::zero()))
}

/// Parameter values: a spread, the tangency `a = t` exactly and within 1e-9 of it.
fn values_around(tangency: f64) -> Vec<f64> {
    let mut v: Vec<f64> = (1..60).map(|k| 0.09 * k as f64).collect();
    v.extend([tangency, tangency * (1.0 + 1e-9), tangency * (1.0 - 1e-9)]);
    v
}

#[test]
fn the_kernel_forms_are_recognised() {
    let s = |e: Expr| kernel_form(&e, "x").map(|f| (f.kernel.h, f.m, f.coefficients.len()));
    let sin = x().apply(Func::Sin);
    let cos = x().apply(Func::Cos);
    assert_eq!(
        s(a() * cos.clone() - Expr::int(3).sqrt()),
        Some((Func::Cos, 0, 2))
    );
    assert_eq!(
        s(sin.clone().powi(2) - sin.clone()),
        Some((Func::Sin, 0, 3))
    );
    assert_eq!(
        s(cos.clone().powi(-2) - Expr::int(2)),
        Some((Func::Cos, 2, 3))
    );
    // log(cos(x))' = -sin(x)/cos(x) is read as -tan(x).
    let dlog = cos.clone().apply(Func::Log).diff("x");
    assert_eq!(s(dlog), Some((Func::Tan, 0, 2)));
    let e = (Expr::int(2) * Expr::Pi - x()).apply(Func::Exp) * a();
    assert_eq!(s(e), Some((Func::Exp, 0, 2)));
    // (sin(x)^2)' = 2 sin(x) cos(x) is read as sin(2 x).
    let e = a() * sin.clone().powi(2).diff("x") - Expr::one();
    assert_eq!(s(e), Some((Func::Sin, 0, 2)));
    // Not of the form: t outside the kernel, two kernels, a nonlinear argument, degree 3.
    assert_eq!(s(x() * sin.clone()), None);
    assert_eq!(s(sin.clone() + cos), None);
    assert_eq!(s(x().powi(2).apply(Func::Sin)), None);
    assert_eq!(s(sin.powi(3)), None);
}

#[test]
fn cos_kernel_with_a_symbolic_amplitude_matches_a_scan() {
    // phi = a cos(x) - sqrt(3): roots +-acos(sqrt(3)/a) + 2 pi k iff a >= sqrt(3).
    let phi = a() * x().apply(Func::Cos) - Expr::int(3).sqrt();
    let two_pi = 2.0 * PI;
    agrees(
        &phi,
        Some(0.0),
        Some(two_pi),
        &positive_a(),
        &values_around(3f64.sqrt()),
    );
    // The k range reaches past one period on both sides.
    agrees(
        &phi,
        Some(-7.0),
        Some(13.0),
        &positive_a(),
        &values_around(3f64.sqrt()),
    );
}

#[test]
fn sin_kernel_with_a_phase_matches_a_scan() {
    // phi = sin(x + a) - 1/2 on [-3, 10]: both families asin(w) and pi - asin(w).
    let phi = (x() + a()).apply(Func::Sin) - Expr::rat(1, 2);
    let facts = positive_a().with(Formula::rel(a(), Rel::Lt, Expr::int(6)));
    agrees(&phi, Some(-3.0), Some(10.0), &facts, &values_around(1.0));
    // (a sin(x)^2)' - 1 = 2 a sin(x) cos(x) - 1, read as a sin(2 x) - 1.
    let phi = a() * x().apply(Func::Sin).powi(2).diff("x") - Expr::one();
    agrees(
        &phi,
        Some(-1.0),
        Some(6.0),
        &positive_a(),
        &values_around(1.0),
    );
    // Amplitude against 1: a sin(2 x) - 1 is tangent at a = 1.
    let phi = a() * (Expr::int(2) * x()).apply(Func::Sin) - Expr::one();
    agrees(
        &phi,
        Some(0.0),
        Some(7.0),
        &positive_a(),
        &values_around(1.0),
    );
}

#[test]
fn tan_exp_and_log_kernels_match_a_scan() {
    let facts = positive_a().with(Formula::rel(a(), Rel::Lt, Expr::int(6)));
    // tan(x - 1) - a on (0, 2): poles at 1 +- pi/2 outside.
    let phi = (x() - Expr::one()).apply(Func::Tan) - a();
    agrees(&phi, Some(0.0), Some(2.0), &facts, &values_around(1.0));
    // a exp(a x - 1) - 1 on x <= 1 (unbounded: exp is monotone, one root at most).
    let phi = a() * (a() * x() - Expr::one()).apply(Func::Exp) - Expr::one();
    agrees(&phi, None, Some(1.0), &facts, &values_around(1.0));
    // -exp(2 - x) + a: a root iff a > 0; here a > 0 always, with the root on either side.
    let phi = a() - (Expr::int(2) - x()).apply(Func::Exp);
    agrees(&phi, Some(0.0), None, &facts, &values_around(1.0));
    // log(x) + 1 - a on [1/2, 4].
    let phi = x().apply(Func::Log) + Expr::one() - a();
    agrees(&phi, Some(0.5), Some(4.0), &facts, &values_around(1.0));
}

#[test]
fn quadratic_in_the_kernel_matches_a_scan() {
    // (tan(x)/a)' - 2 = 1/(a cos(x)^2) - 2: cos(x)^2 = 1/(2a) on [-1, 1].
    let phi = (a() * x().apply(Func::Cos).powi(2)).powi(-1) - Expr::int(2);
    agrees(
        &phi,
        Some(-1.0),
        Some(1.0),
        &positive_a(),
        &values_around(0.5),
    );
    // sin(x)^2 - a sin(x) - 1/4 on [0, 7].
    let s = x().apply(Func::Sin);
    let phi = s.clone().powi(2) - a() * s - Expr::rat(1, 4);
    agrees(
        &phi,
        Some(0.0),
        Some(7.0),
        &positive_a(),
        &values_around(0.75),
    );
}

#[test]
fn roots_at_the_domain_ends_and_tangencies_are_exact() {
    let mut d = Decider::numeric();
    // sin(x) on [0, 3 pi]: roots pi k; only pi and 2 pi are interior, found exactly.
    let phi = x().apply(Func::Sin);
    let p = piece(&phi, Some(Expr::zero()), Some(Expr::int(3) * Expr::Pi));
    let roots = kernel_roots(&p, &phi, &mut d).expect("ok").expect("form");
    let mut interior: Vec<Expr> = Vec::new();
    for r in roots {
        if inside(&p, &r, &mut d).expect("ok") && !interior.contains(&r) {
            interior.push(r);
        }
    }
    interior.sort();
    let mut want = vec![Expr::Pi, Expr::int(2) * Expr::Pi];
    want.sort();
    assert_eq!(interior, want);
    // cos(x) - 1 on [-pi, pi]: the tangency w = 1 at x = 0 is kept (harmless).
    let phi = x().apply(Func::Cos) - Expr::one();
    let p = piece(&phi, Some(-Expr::Pi), Some(Expr::Pi));
    let roots = kernel_roots(&p, &phi, &mut d).expect("ok").expect("form");
    assert!(roots.iter().any(|r| r.is_zero()), "{roots:?}");
    // cos(x) - 2: no root.
    let phi = x().apply(Func::Cos) - Expr::int(2);
    let p = piece(&phi, Some(Expr::zero()), Some(Expr::int(9)));
    let roots = kernel_roots(&p, &phi, &mut d).expect("ok").expect("form");
    assert!(roots.is_empty(), "{roots:?}");
}

#[test]
fn unbounded_periodic_pieces_and_inner_poles_are_errors() {
    let mut d = Decider::numeric();
    let half = Expr::rat(1, 2);
    // sin(x) - 1/2 on x >= 0: infinitely many transition points.
    let phi = x().apply(Func::Sin) - half.clone();
    let p = piece(&phi, Some(Expr::zero()), None);
    let e = kernel_roots(&p, &phi, &mut d).expect_err("unbounded");
    assert!(e.to_string().contains("periodic"), "{e}");
    // A numeric piece over more periods than are listed: left to numeric isolation.
    let phi = x().apply(Func::Sin) - half.clone();
    let p = piece(&phi, Some(Expr::zero()), Some(Expr::int(100_000)));
    assert_eq!(kernel_roots(&p, &phi, &mut d), Ok(None));
    // sin(x) + 2 on x >= 0: no root at all, so no bound is needed.
    let phi = x().apply(Func::Sin) + Expr::int(2);
    let p = piece(&phi, Some(Expr::zero()), None);
    assert_eq!(kernel_roots(&p, &phi, &mut d), Ok(Some(Vec::new())));
    // 1/cos(x)^2 - 2 on [0, 2]: the pole pi/2 is inside.
    let phi = x().apply(Func::Cos).powi(-2) - Expr::int(2);
    let p = piece(&phi, Some(Expr::zero()), Some(Expr::int(2)));
    let e = kernel_roots(&p, &phi, &mut d).expect_err("pole");
    assert!(e.to_string().contains("pole"), "{e}");
    // tan(x) - 1/2 on [0, 2]: the pole of tan itself.
    let phi = x().apply(Func::Tan) - half;
    let p = piece(&phi, Some(Expr::zero()), Some(Expr::int(2)));
    let e = kernel_roots(&p, &phi, &mut d).expect_err("pole");
    assert!(e.to_string().contains("pole"), "{e}");
}
