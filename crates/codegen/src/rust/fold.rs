//! Constant folding for the conservative and certified bodies: a subexpression without
//! symbols is enclosed at generation time and emitted as a literal enclosure, or ball.

use super::emit::{f64_lit, Mode, IV};
use super::{EId, Gen};
use crate::cost::half;
use corners_expr::dag::ENode;
use corners_expr::{Func, Rational};
use corners_interval::{ball, Enclosure};
use num_traits::ToPrimitive;

impl Gen {
    /// The literal of a constant subexpression in the current mode: its enclosure (on
    /// enclosures) or the ball of that enclosure (on balls; a number's own ball, exact where
    /// the `f64` is); `None` in plain mode, for a subexpression with a symbol, and where the
    /// enclosure may be undefined or is unbounded.
    pub(super) fn folded(&self, e: EId) -> Option<String> {
        match self.mode.get() {
            Mode::Plain => None,
            Mode::May | Mode::Tri => self.constant_enclosure(e).map(enclosure_lit),
            Mode::Ball => match self.dag.expr(e) {
                ENode::Num(q) => Some(lit_ball(q)),
                _ => {
                    let c = self.constant_enclosure(e).filter(|c| !c.nan)?;
                    let b = ball::enclosing(c.lo, c.hi);
                    (b.e < f64::INFINITY).then(|| ball_lit(b))
                }
            },
        }
    }

    /// The enclosure of a subexpression without symbols (`sqrt(3)`, `2*pi`), computed now with
    /// the arithmetic the generated module would run (`corners_interval`, on `libm`, whose
    /// error the same widening covers; a root by `corners_interval::root_enclosure`, the
    /// module's own certificate), so the module starts from a literal; `None` for one with a
    /// symbol or a piecewise expression.
    pub(super) fn constant_enclosure(&self, e: EId) -> Option<Enclosure> {
        let c = |e: EId| self.constant_enclosure(e);
        Some(match self.dag.expr(e) {
            ENode::Num(q) => num_enclosure(q),
            ENode::Pi => Enclosure::constant(core::f64::consts::PI),
            ENode::Sym(_) | ENode::Piecewise(_) => return None,
            ENode::Root(cs, index) => {
                let cs: Vec<Enclosure> = cs.iter().map(|&k| c(k)).collect::<Option<_>>()?;
                let roots: corners_interval::RootIsolation = corners_roots::sign_change_roots;
                corners_interval::root_enclosure(&cs, *index, roots)
            }
            ENode::Add(ts) => {
                let mut acc = c(ts[0])?;
                for &t in &ts[1..] {
                    acc = acc + c(t)?;
                }
                acc
            }
            ENode::Mul(fs) => {
                let mut acc = c(fs[0])?;
                for &f in &fs[1..] {
                    acc = acc * c(f)?;
                }
                acc
            }
            ENode::Pow(b, x) => {
                let base = c(*b)?;
                match self.rational(*x) {
                    Some(q) if q.is_integer() => match q.to_integer().to_i32() {
                        Some(n) => base.powi(n),
                        None => base.powf(num_enclosure(q)),
                    },
                    Some(q) if *q == half() => base.sqrt(),
                    Some(q) if !q.denom().bit(0) => base.powf(num_enclosure(q)),
                    Some(q) => base.odd_root(num_enclosure(q), q.numer().bit(0)),
                    None => base.powf(c(*x)?),
                }
            }
            ENode::Func(f, a) => {
                let a = c(*a)?;
                match f {
                    Func::Abs => a.abs(),
                    Func::Sin => a.sin(),
                    Func::Cos => a.cos(),
                    Func::Tan => a.tan(),
                    Func::Asin => a.asin(),
                    Func::Acos => a.acos(),
                    Func::Atan => a.atan(),
                    Func::Exp => a.exp(),
                    Func::Log => a.ln(),
                }
            }
        })
    }
}

/// The enclosure `lit_iv` prints for a rational constant.
fn num_enclosure(q: &Rational) -> Enclosure {
    match f64_of(q) {
        (v, true) => Enclosure::point(v),
        (v, false) => Enclosure::constant(v),
    }
}

/// The nearest `f64` to `q`, and whether it is `q` exactly.
pub(super) fn f64_of(q: &Rational) -> (f64, bool) {
    let v = q.to_f64().unwrap_or(f64::NAN);
    (v, Rational::from_float(v).is_some_and(|r| r == *q))
}

/// An enclosure as a literal of the generated module (its bounds round-trip).
pub(super) fn enclosure_lit(e: Enclosure) -> String {
    if e.lo == e.hi && !e.nan {
        return format!("{IV}Enclosure::point({})", f64_lit(e.lo, false));
    }
    format!(
        "{IV}Enclosure::new({}, {}, {})",
        f64_lit(e.lo, false),
        f64_lit(e.hi, false),
        e.nan
    )
}

/// A ball as a literal of the generated module (value and radius round-trip).
pub(super) fn ball_lit(b: ball::Ball) -> String {
    if b.e == 0.0 {
        return format!("{IV}ball::Ball::exact({})", f64_lit(b.v, false));
    }
    format!(
        "{IV}ball::Ball::new({}, {})",
        f64_lit(b.v, false),
        f64_lit(b.e, false)
    )
}

/// The ball of a rational constant: exact where the `f64` is `q`, else every real that
/// rounds to it.
pub(super) fn lit_ball(q: &Rational) -> String {
    let (v, exact) = f64_of(q);
    let f = if exact { "exact" } else { "constant" };
    format!("{IV}ball::Ball::{f}({})", f64_lit(v, false))
}
