//! Expressions of one variable, compiled for interval evaluation of value and derivative.

use crate::interval::Iv;
use corners_expr::{Expr, Func};
use std::collections::HashMap;

/// An expression of one variable, compiled for interval evaluation.
#[derive(Clone, Debug)]
pub(crate) enum Node {
    Const(Iv),
    Var,
    Add(Vec<Node>),
    Mul(Vec<Node>),
    /// `base ^ n`, integer `n`.
    Powi(Box<Node>, i32),
    /// `base ^ (p/q)`, `q > 1`, real odd roots of negative bases when `q` is odd.
    Powq(Box<Node>, i64, i64),
    Func(Func, Box<Node>),
}

/// The `f64` value of a constant expression.
pub(crate) fn const_value(e: &Expr, env: &HashMap<String, f64>) -> Result<f64, String> {
    e.eval(env)
        .map_err(|err| format!("cannot evaluate {e:?}: {err}"))
}

/// A rational's numerator and denominator as `i64`, if they fit.
pub(crate) fn ratio_parts(e: &Expr) -> Option<(i64, i64)> {
    let q = e.as_rational()?;
    let n = i64::try_from(q.numer()).ok()?;
    let d = i64::try_from(q.denom()).ok()?;
    Some((n, d))
}

pub(crate) fn compile(e: &Expr, var: &str, env: &HashMap<String, f64>) -> Result<Node, String> {
    let node = match e {
        Expr::Num(_) => {
            let v = const_value(e, env)?;
            Node::Const(Iv::out(v, v))
        }
        Expr::Pi => Node::Const(Iv::out(std::f64::consts::PI, std::f64::consts::PI)),
        Expr::Sym(s) if s == var => Node::Var,
        Expr::Sym(s) => {
            let v = *env
                .get(s)
                .ok_or_else(|| format!("the symbol `{s}` has no value"))?;
            Node::Const(Iv::point(v))
        }
        Expr::Add(ts) => Node::Add(
            ts.iter()
                .map(|t| compile(t, var, env))
                .collect::<Result<_, _>>()?,
        ),
        Expr::Mul(fs) => Node::Mul(
            fs.iter()
                .map(|f| compile(f, var, env))
                .collect::<Result<_, _>>()?,
        ),
        Expr::Pow(b, x) => {
            let base = Box::new(compile(b, var, env)?);
            match ratio_parts(x) {
                Some((n, 1)) if n.abs() <= i32::MAX as i64 => Node::Powi(base, n as i32),
                Some((p, q)) => Node::Powq(base, p, q),
                // b ^ x = exp(x log b) for b > 0.
                None => Node::Func(
                    Func::Exp,
                    Box::new(Node::Mul(vec![
                        compile(x, var, env)?,
                        Node::Func(Func::Log, base),
                    ])),
                ),
            }
        }
        Expr::Func(f, a) => Node::Func(*f, Box::new(compile(a, var, env)?)),
        Expr::Piecewise(_) => {
            return Err("piecewise trajectory functions are not supported by the oracle".into())
        }
        Expr::Root { .. } => {
            return Err("root_k in a trajectory function is not supported by the oracle".into())
        }
    };
    Ok(fold(node))
}

/// Fold constant subtrees into `Const` (evaluated with interval arithmetic).
pub(crate) fn fold(node: Node) -> Node {
    if node.is_const() {
        if let Some((v, _)) = node.eval(Iv::point(0.0)) {
            return Node::Const(v);
        }
    }
    node
}

impl Node {
    pub(crate) fn is_const(&self) -> bool {
        match self {
            Node::Const(_) => true,
            Node::Var => false,
            Node::Add(xs) | Node::Mul(xs) => xs.iter().all(Node::is_const),
            Node::Powi(b, _) | Node::Powq(b, _, _) | Node::Func(_, b) => b.is_const(),
        }
    }

    /// Enclosures of the value and the derivative over `t`; `None` when undefined on all of `t`.
    ///
    /// Where the expression is undefined on part of `t` (`sqrt` of a partly negative argument),
    /// the enclosures cover the part where it is defined.
    pub(crate) fn eval(&self, t: Iv) -> Option<(Iv, Iv)> {
        Some(match self {
            Node::Const(c) => (*c, Iv::point(0.0)),
            Node::Var => (t, Iv::point(1.0)),
            Node::Add(xs) => {
                let mut v = Iv::point(0.0);
                let mut d = Iv::point(0.0);
                for x in xs {
                    let (xv, xd) = x.eval(t)?;
                    v = v.add(xv);
                    d = d.add(xd);
                }
                (v, d)
            }
            Node::Mul(xs) => {
                let mut v = Iv::point(1.0);
                let mut d = Iv::point(0.0);
                for x in xs {
                    let (xv, xd) = x.eval(t)?;
                    d = d.mul(xv).add(v.mul(xd));
                    v = v.mul(xv);
                }
                (v, d)
            }
            Node::Powi(b, n) => {
                let (bv, bd) = b.eval(t)?;
                let v = bv.powi(*n);
                let d = Iv::point(*n as f64).mul(bv.powi(*n - 1)).mul(bd);
                (v, d)
            }
            Node::Powq(b, p, q) => {
                let (bv, bd) = b.eval(t)?;
                let v = powq(bv, *p, *q)?;
                let e = Iv::out(*p as f64 / *q as f64, *p as f64 / *q as f64);
                let dv = powq(bv, *p - *q, *q)?;
                (v, e.mul(dv).mul(bd))
            }
            Node::Func(f, a) => {
                let (av, ad) = a.eval(t)?;
                let (v, dv) = func(*f, av)?;
                (v, dv.mul(ad))
            }
        })
    }

    /// The plain `f64` value at `t` (NaN where undefined); for sampling only.
    pub(crate) fn value(&self, t: f64) -> f64 {
        match self.eval(Iv::point(t)) {
            Some((v, _)) => v.mid(),
            None => f64::NAN,
        }
    }
}

/// `x ^ (p/q)` over `x`, `q > 1` in lowest terms; real odd roots of negative bases for odd `q`.
pub(crate) fn powq(x: Iv, p: i64, q: i64) -> Option<Iv> {
    let e = p as f64 / q as f64;
    // phi is monotone on each half-line.
    let phi = |v: f64| -> f64 {
        let m = v.abs().powf(e);
        if v < 0.0 && p % 2 != 0 {
            -m
        } else {
            m
        }
    };
    if q % 2 == 0 {
        // Defined for x >= 0 only; monotone there (phi(0) = inf when p < 0).
        if x.hi < 0.0 {
            return None;
        }
        let (a, b) = (phi(x.lo.max(0.0)), phi(x.hi));
        return Some(Iv::out(a.min(b), a.max(b)));
    }
    if x.contains_zero() && p < 0 {
        return Some(Iv::entire());
    }
    let (a, b) = (phi(x.lo), phi(x.hi));
    let r = Iv::out(a.min(b), a.max(b));
    Some(if x.contains_zero() {
        r.hull(Iv::point(0.0))
    } else {
        r
    })
}

/// Value and derivative enclosures of `f` over `a`.
pub(crate) fn func(f: Func, a: Iv) -> Option<(Iv, Iv)> {
    use std::f64::consts::{FRAC_PI_2, PI};
    Some(match f {
        Func::Abs => (a.abs(), a.sign()),
        Func::Sin => (a.sin(), a.cos()),
        Func::Cos => (a.cos(), a.sin().neg()),
        Func::Tan => {
            if !a.is_finite() || a.hi - a.lo >= PI {
                return Some((Iv::entire(), Iv::entire()));
            }
            let w = 1e-12 * (1.0 + a.lo.abs().max(a.hi.abs()));
            let k = ((a.lo - w - FRAC_PI_2) / PI).ceil();
            if FRAC_PI_2 + k * PI <= a.hi + w {
                return Some((Iv::entire(), Iv::entire()));
            }
            let v = Iv::out(a.lo.tan(), a.hi.tan());
            (v, Iv::point(1.0).add(v.powi(2)))
        }
        Func::Asin | Func::Acos => {
            if a.hi < -1.0 || a.lo > 1.0 {
                return None;
            }
            let (lo, hi) = (a.lo.max(-1.0), a.hi.min(1.0));
            let inner = Iv::point(1.0).add(Iv::exact(lo, hi).powi(2).neg());
            let d = powq(inner, -1, 2)?;
            if f == Func::Asin {
                (Iv::out(lo.asin(), hi.asin()), d)
            } else {
                (Iv::out(hi.acos(), lo.acos()), d.neg())
            }
        }
        Func::Atan => (
            Iv::out(a.lo.atan(), a.hi.atan()),
            Iv::point(1.0).add(a.powi(2)).recip(),
        ),
        Func::Exp => {
            let v = Iv::out(a.lo.exp(), a.hi.exp());
            (v, v)
        }
        Func::Log => {
            if a.hi <= 0.0 {
                return None;
            }
            let lo = a.lo.max(0.0);
            (Iv::out(lo.ln(), a.hi.ln()), Iv::exact(lo, a.hi).recip())
        }
    })
}
