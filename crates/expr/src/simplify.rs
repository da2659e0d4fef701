//! Simplification: canonical rebuilding, and rewriting under assumptions.
//!
//! The constructors of [`Expr`] already produce the canonical form (see [`Expr::pow`],
//! [`Expr::func`], [`Expr::add_all`], [`Expr::mul_all`]); [`Expr::simplify`] rebuilds a tree
//! made by other means (variants built directly, deserialised input) through them. Nothing is
//! expanded ([`Expr::expand`] is explicit). Cancellations (`x/x = 1`, `x - x = 0`,
//! `(sqrt(x))^2 = x`) assume the expression is defined.
//!
//! [`Expr::simplify_under`] also uses the sign of subexpressions under [`Assumptions`]:
//! `abs(u) = u` when `u >= 0` (so `sqrt(x^2) = abs(x) = x` when `x >= 0`), `abs(u) = -u` when
//! `u <= 0`, `(a b)^q = a^q b^q` when `a, b >= 0`, and piecewise conditions and relations
//! decided by the assumptions are folded.

use crate::assume::Assumptions;
use crate::expr::{Expr, Func};
use crate::formula::Formula;

impl Expr {
    /// The canonical form.
    pub fn simplify(&self) -> Expr {
        self.map_symbols(&|_| None)
    }

    /// The canonical form, with signs and conditions decided under `facts`.
    pub fn simplify_under(&self, facts: &Assumptions) -> Expr {
        match self {
            Expr::Num(_) | Expr::Pi | Expr::Sym(_) => self.clone(),
            Expr::Add(ts) => Expr::add_all(ts.iter().map(|t| t.simplify_under(facts))),
            Expr::Mul(ts) => Expr::mul_all(ts.iter().map(|t| t.simplify_under(facts))),
            Expr::Pow(b, e) => {
                let (b, e) = (b.simplify_under(facts), e.simplify_under(facts));
                // (a b)^q = a^q b^q for a, b >= 0: sqrt(p^2/cos(t)^2) = p/cos(t) when both are
                // positive.
                if let (Expr::Mul(fs), Some(_)) = (&b, e.as_rational()) {
                    if fs.iter().all(|f| facts.sign(f).is_nonnegative()) {
                        return Expr::mul_all(
                            fs.iter()
                                .map(|f| Expr::pow(f.clone(), e.clone()).simplify_under(facts)),
                        );
                    }
                }
                // (c u + c v)^q = c^q (u + v)^q for a common factor c >= 0:
                // sqrt(R^2 u + R^2 v) = R sqrt(u + v) when R >= 0.
                if let (Expr::Add(ts), Some(_)) = (&b, e.as_rational()) {
                    if let Some((c, rest)) = common_nonnegative_factor(ts, facts) {
                        return Expr::mul_all([
                            Expr::pow(c, e.clone()).simplify_under(facts),
                            Expr::pow(rest, e),
                        ]);
                    }
                }
                let p = Expr::pow(b, e);
                // The power may have become `abs(..)^r` (sqrt(x^2) = abs(x)).
                match p {
                    Expr::Func(Func::Abs, u) => abs_under(*u, facts),
                    Expr::Pow(b, e) => match *b {
                        Expr::Func(Func::Abs, u) => Expr::pow(abs_under(*u, facts), *e),
                        b => Expr::Pow(Box::new(b), e),
                    },
                    p => p,
                }
            }
            Expr::Func(Func::Abs, a) => abs_under(a.simplify_under(facts), facts),
            Expr::Func(f, a) => Expr::func(*f, a.simplify_under(facts)),
            Expr::Piecewise(bs) => Expr::piecewise(
                bs.iter()
                    .map(|(v, c)| (v.simplify_under(facts), c.simplify_under(facts))),
            ),
            Expr::Root { coeffs, index } => Expr::root(
                coeffs.iter().map(|c| c.simplify_under(facts)).collect(),
                *index,
            ),
        }
    }
}

/// The product `c` of the symbolic factors common to every term of `ts` that are nonnegative
/// under `facts`, and the sum divided by it.
fn common_nonnegative_factor(ts: &[Expr], facts: &Assumptions) -> Option<(Expr, Expr)> {
    let mut common = Expr::common_factors(ts);
    common.retain(|f| facts.sign(f).is_nonnegative());
    if common.is_empty() {
        return None;
    }
    let c = Expr::mul_all(common);
    let rest = Expr::add_all(ts.iter().map(|t| t.clone() / c.clone()));
    Some((c, rest))
}

impl Expr {
    /// The non-constant factors common to every one of `terms` (`[R]` for `2 R t` and `R`).
    pub fn common_factors(terms: &[Expr]) -> Vec<Expr> {
        let factors = |t: &Expr| match t {
            Expr::Mul(fs) => fs.clone(),
            t => vec![t.clone()],
        };
        let Some((first, rest)) = terms.split_first() else {
            return Vec::new();
        };
        let mut common = factors(first);
        for t in rest {
            let fs = factors(t);
            common.retain(|f| fs.contains(f));
        }
        common.retain(|f| !f.is_constant());
        common
    }
}

/// `abs(u)` with the sign of `u` decided under `facts` where possible.
fn abs_under(u: Expr, facts: &Assumptions) -> Expr {
    let s = facts.sign(&u);
    if s.is_nonnegative() {
        u
    } else if s.is_nonpositive() {
        -u
    } else {
        Expr::func(Func::Abs, u)
    }
}

impl Formula {
    /// The canonical form: both sides of every relation simplified, connectives folded.
    pub fn simplify(&self) -> Formula {
        self.map_symbols(&|_| None)
    }

    /// The canonical form, with relations that `facts` decide replaced by `true`/`false`.
    pub fn simplify_under(&self, facts: &Assumptions) -> Formula {
        match self {
            Formula::True | Formula::False => self.clone(),
            Formula::Rel(a, r, b) => {
                let rel = Formula::rel(a.simplify_under(facts), *r, b.simplify_under(facts));
                match facts.implies(&rel) {
                    Some(true) => Formula::True,
                    Some(false) => Formula::False,
                    None => rel,
                }
            }
            Formula::And(ps) => Formula::and(ps.iter().map(|p| p.simplify_under(facts))),
            Formula::Or(ps) => Formula::or(ps.iter().map(|p| p.simplify_under(facts))),
            Formula::Not(p) => p.simplify_under(facts).not(),
        }
    }
}
