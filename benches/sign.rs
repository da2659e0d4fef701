//! Sign determination under assumptions on expressions of the symbolic region generator
//! (UAV turn, Dubins, obstacle with area), with the facts preprocessed once (`cached`) and
//! afresh for every question (`fresh`), plus consistency and simplification under the facts.

#![allow(missing_docs)]

use corners_expr::{Assumptions, Expr, Formula, Func, Rel};
use criterion::{black_box, criterion_group, criterion_main, Criterion};

fn s(n: &str) -> Expr {
    Expr::sym(n)
}
fn n(k: i64) -> Expr {
    Expr::int(k)
}
fn rel(a: Expr, r: Rel, b: Expr) -> Formula {
    Formula::rel(a, r, b)
}
fn facts(fs: Vec<Formula>) -> Assumptions {
    let mut a = Assumptions::new();
    fs.into_iter().for_each(|f| a.assume(f));
    a
}

/// `param R > 0; param theta > 0, theta < pi/2; param r > 0` and the tangent point's guard.
fn uav() -> (Assumptions, Vec<Expr>) {
    let (r, th, hex) = (s("R"), s("theta"), s("r"));
    let tan = || th.clone().apply(Func::Tan);
    let x_t = r.clone() / (tan().powi(2) + n(1)).sqrt();
    let line = |x: Expr| {
        r.clone() * th.clone().apply(Func::Sin)
            - (x - r.clone() * th.clone().apply(Func::Cos)) / tan()
    };
    let a = facts(vec![
        rel(r.clone(), Rel::Gt, n(0)),
        rel(th.clone(), Rel::Gt, n(0)),
        rel(th.clone(), Rel::Lt, Expr::Pi / n(2)),
        rel(hex.clone(), Rel::Gt, n(0)),
        rel(x_t.clone() - hex.clone(), Rel::Le, n(0)),
    ]);
    let corner = hex.clone() * n(3).sqrt() / n(2);
    let es = vec![
        x_t.clone() - r.clone(),
        line(x_t.clone()) - (r.clone().powi(2) - x_t.clone().powi(2)).sqrt(),
        line(x_t.clone() + corner.clone()) - line(x_t.clone() - corner.clone()),
        (r.clone().powi(2) - (x_t.clone() - hex.clone() / n(2)).powi(2)).sqrt() + corner.clone(),
        n(4) * hex.clone().powi(2),
    ];
    (a, es)
}

/// The Dubins parameters: c > 0, b > 0, b < p, w > 0, h > 0, 0 < theta < pi/2.
fn dubins() -> (Assumptions, Vec<Expr>) {
    let (b, p, w, h, c, th) = (s("b"), s("p"), s("w"), s("h"), s("c"), s("theta"));
    let a = facts(vec![
        rel(c.clone(), Rel::Gt, n(0)),
        rel(b.clone(), Rel::Gt, n(0)),
        rel(b.clone(), Rel::Lt, p.clone()),
        rel(w.clone(), Rel::Gt, n(0)),
        rel(h.clone(), Rel::Gt, n(0)),
        rel(th.clone(), Rel::Gt, n(0)),
        rel(th.clone(), Rel::Lt, Expr::Pi / n(2)),
    ]);
    let cos = || th.clone().apply(Func::Cos);
    let es = vec![
        -w.clone() * (n(3) * p.clone() - b.clone())
            / (n(4) * p.clone().powi(2) / cos().powi(2) - (b.clone() - n(3) * p.clone()).powi(2))
                .sqrt(),
        (p.clone() - b.clone()) * c.clone() + h.clone() * th.clone().apply(Func::Sin),
        p.clone() * th.clone().apply(Func::Tan) - b.clone() * cos() + w.clone(),
        (p.clone() - b.clone()).sqrt() * (n(2).sqrt() - Expr::rat(141, 100)) - h.clone(),
    ];
    (a, es)
}

/// The obstacle with area: w, h, wo, ho > 0 and the guard of the first case.
fn obstacle() -> (Assumptions, Vec<Expr>) {
    let (w, h, wo, ho) = (s("w"), s("h"), s("wo"), s("ho"));
    let a = facts(vec![
        rel(w.clone(), Rel::Gt, n(0)),
        rel(h.clone(), Rel::Gt, n(0)),
        rel(wo.clone(), Rel::Gt, n(0)),
        rel(ho.clone(), Rel::Gt, n(0)),
        rel(
            n(2) * h.clone() - n(2) * w.clone() - n(2) * wo.clone() + n(2) * ho.clone(),
            Rel::Le,
            n(0),
        ),
    ]);
    let es = vec![
        n(2) * (h.clone() + ho.clone() + w.clone() + wo.clone()),
        (h.clone() + ho.clone()) * (s("xo") - w.clone() - wo.clone()) / (w.clone() + wo.clone())
            - (h.clone() + ho.clone()).powi(2),
        w.clone() + wo.clone() - h.clone() - ho.clone(),
    ];
    (a, es)
}

/// `k` nested layers `t' = R*sin(t) + (p - b)*t + cos(theta)` (a tree of 2^k leaves).
fn nested(k: usize) -> Expr {
    let mut t = s("theta");
    for _ in 0..k {
        t = t.clone().apply(Func::Sin) * s("R")
            + (s("p") - s("b")) * t
            + s("theta").apply(Func::Cos);
    }
    t.powi(2) + s("p") - s("b")
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("sign");
    let deep = {
        let (mut a, _) = dubins();
        a.assume(rel(s("R"), Rel::Gt, n(0)));
        (a, vec![nested(6)])
    };
    for (name, (a, es)) in [
        ("uav", uav()),
        ("dubins", dubins()),
        ("obstacle", obstacle()),
        ("nested6", deep),
    ] {
        g.bench_function(format!("{name}/cached"), |bch| {
            bch.iter(|| {
                for e in &es {
                    black_box(a.sign(black_box(e)));
                }
            })
        });
        g.bench_function(format!("{name}/fresh"), |bch| {
            bch.iter(|| {
                for e in &es {
                    let mut fresh = Assumptions::new();
                    fresh.facts = a.facts.clone();
                    black_box(fresh.sign(black_box(e)));
                }
            })
        });
        g.bench_function(format!("{name}/is_consistent"), |bch| {
            bch.iter(|| {
                let mut fresh = Assumptions::new();
                fresh.facts = a.facts.clone();
                black_box(fresh.is_consistent())
            })
        });
        let abs: Vec<Expr> = es.iter().map(|e| e.clone().apply(Func::Abs)).collect();
        g.bench_function(format!("{name}/simplify_under"), |bch| {
            bch.iter(|| {
                for e in &abs {
                    black_box(e.simplify_under(&a));
                }
            })
        });
    }
    g.finish();
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(10)
        .warm_up_time(std::time::Duration::from_millis(300))
        .measurement_time(std::time::Duration::from_secs(1));
    targets = bench
}
criterion_main!(benches);
