//! Free symbols and substitution, for expressions and formulas.

use crate::expr::{Child, Expr};
use crate::formula::Formula;
use std::collections::BTreeSet;

impl Expr {
    /// The symbols occurring in the expression (including in piecewise conditions).
    pub fn free_symbols(&self) -> BTreeSet<String> {
        let mut out = BTreeSet::new();
        self.collect_symbols(&mut out);
        out
    }

    /// Add the symbols of `self` to `out`.
    fn collect_symbols(&self, out: &mut BTreeSet<String>) {
        if let Expr::Sym(s) = self {
            out.insert(s.clone());
        }
        self.children().for_each(|c| c.collect_symbols(out));
    }

    /// Whether the expression has no free symbols.
    pub fn is_constant(&self) -> bool {
        match self {
            Expr::Num(_) | Expr::Pi => true,
            Expr::Sym(_) => false,
            Expr::Add(ts) | Expr::Mul(ts) => ts.iter().all(Expr::is_constant),
            Expr::Pow(b, e) => b.is_constant() && e.is_constant(),
            Expr::Func(_, a) => a.is_constant(),
            Expr::Piecewise(_) => self.free_symbols().is_empty(),
            Expr::Root { coeffs, .. } => coeffs.iter().all(Expr::is_constant),
        }
    }

    /// Whether the symbol `var` occurs in the expression.
    pub fn contains_symbol(&self, var: &str) -> bool {
        match self {
            Expr::Num(_) | Expr::Pi => false,
            Expr::Sym(s) => s == var,
            Expr::Add(ts) | Expr::Mul(ts) => ts.iter().any(|t| t.contains_symbol(var)),
            Expr::Pow(b, e) => b.contains_symbol(var) || e.contains_symbol(var),
            Expr::Func(_, a) => a.contains_symbol(var),
            Expr::Piecewise(_) => self.free_symbols().contains(var),
            Expr::Root { coeffs, .. } => coeffs.iter().any(|c| c.contains_symbol(var)),
        }
    }

    /// `self` with every occurrence of the symbol `var` replaced by `value`, canonicalised.
    pub fn subs(&self, var: &str, value: &Expr) -> Expr {
        self.map_symbols(&|s| if s == var { Some(value.clone()) } else { None })
    }

    /// `self` with the simultaneous substitutions `pairs` (no substitution sees another's result).
    pub fn subs_all(&self, pairs: &[(String, Expr)]) -> Expr {
        self.map_symbols(&|s| pairs.iter().find(|(n, _)| n == s).map(|(_, v)| v.clone()))
    }

    /// [`Expr::subs_all`] with every power built by `pow`, which may refuse one (a front end
    /// rejecting `1/0` or `2^(10^9)` with its own error), e.g. `--set` values.
    pub fn try_subs_all<E>(
        &self,
        pairs: &[(String, Expr)],
        pow: &dyn Fn(Expr, Expr) -> Result<Expr, E>,
    ) -> Result<Expr, E> {
        Ok(match self {
            Expr::Num(_) | Expr::Pi => self.clone(),
            Expr::Sym(s) => pairs
                .iter()
                .find(|(n, _)| n == s)
                .map_or_else(|| self.clone(), |(_, v)| v.clone()),
            Expr::Add(ts) => Expr::add_all(
                ts.iter()
                    .map(|t| t.try_subs_all(pairs, pow))
                    .collect::<Result<Vec<_>, E>>()?,
            ),
            Expr::Mul(ts) => Expr::mul_all(
                ts.iter()
                    .map(|t| t.try_subs_all(pairs, pow))
                    .collect::<Result<Vec<_>, E>>()?,
            ),
            Expr::Pow(b, e) => pow(b.try_subs_all(pairs, pow)?, e.try_subs_all(pairs, pow)?)?,
            Expr::Func(g, a) => Expr::func(*g, a.try_subs_all(pairs, pow)?),
            Expr::Piecewise(bs) => Expr::piecewise(
                bs.iter()
                    .map(|(v, c)| Ok((v.try_subs_all(pairs, pow)?, c.try_subs_all(pairs, pow)?)))
                    .collect::<Result<Vec<_>, E>>()?,
            ),
            Expr::Root { coeffs, index } => Expr::root(
                coeffs
                    .iter()
                    .map(|c| c.try_subs_all(pairs, pow))
                    .collect::<Result<Vec<_>, E>>()?,
                *index,
            ),
        })
    }

    /// The number of nodes of the tree (each shared subtree counted every time it occurs).
    pub fn node_count(&self) -> usize {
        1 + match self {
            Expr::Num(_) | Expr::Pi | Expr::Sym(_) => 0,
            Expr::Add(ts) | Expr::Mul(ts) => ts.iter().map(Expr::node_count).sum(),
            Expr::Pow(b, x) => b.node_count() + x.node_count(),
            Expr::Func(_, a) => a.node_count(),
            Expr::Piecewise(bs) => bs.iter().map(|(v, _)| v.node_count() + 1).sum(),
            Expr::Root { coeffs, .. } => coeffs.iter().map(Expr::node_count).sum(),
        }
    }

    /// Rebuild through the canonical constructors, replacing symbols where `f` says.
    pub(crate) fn map_symbols(&self, f: &dyn Fn(&str) -> Option<Expr>) -> Expr {
        match self {
            Expr::Num(_) | Expr::Pi => self.clone(),
            Expr::Sym(s) => f(s).unwrap_or_else(|| self.clone()),
            Expr::Add(ts) => Expr::add_all(ts.iter().map(|t| t.map_symbols(f))),
            Expr::Mul(ts) => Expr::mul_all(ts.iter().map(|t| t.map_symbols(f))),
            Expr::Pow(b, e) => Expr::pow(b.map_symbols(f), e.map_symbols(f)),
            Expr::Func(g, a) => Expr::func(*g, a.map_symbols(f)),
            Expr::Piecewise(bs) => {
                Expr::piecewise(bs.iter().map(|(v, c)| (v.map_symbols(f), c.map_symbols(f))))
            }
            Expr::Root { coeffs, index } => {
                Expr::root(coeffs.iter().map(|c| c.map_symbols(f)).collect(), *index)
            }
        }
    }
}

impl Formula {
    /// The symbols occurring in the formula.
    pub fn free_symbols(&self) -> BTreeSet<String> {
        let mut out = BTreeSet::new();
        self.collect_symbols(&mut out);
        out
    }

    /// Add the symbols of `self` to `out`.
    fn collect_symbols(&self, out: &mut BTreeSet<String>) {
        self.children().for_each(|c| c.collect_symbols(out));
    }

    /// `self` with every occurrence of the symbol `var` replaced by `value`.
    pub fn subs(&self, var: &str, value: &Expr) -> Formula {
        self.map_symbols(&|s| if s == var { Some(value.clone()) } else { None })
    }

    /// `self` with the simultaneous substitutions `pairs`.
    pub fn subs_all(&self, pairs: &[(String, Expr)]) -> Formula {
        self.map_symbols(&|s| pairs.iter().find(|(n, _)| n == s).map(|(_, v)| v.clone()))
    }

    /// [`Expr::try_subs_all`] for every expression of the formula.
    pub fn try_subs_all<E>(
        &self,
        pairs: &[(String, Expr)],
        pow: &dyn Fn(Expr, Expr) -> Result<Expr, E>,
    ) -> Result<Formula, E> {
        Ok(match self {
            Formula::True | Formula::False => self.clone(),
            Formula::Rel(a, r, b) => {
                Formula::rel(a.try_subs_all(pairs, pow)?, *r, b.try_subs_all(pairs, pow)?)
            }
            Formula::And(ps) => Formula::and(
                ps.iter()
                    .map(|p| p.try_subs_all(pairs, pow))
                    .collect::<Result<Vec<_>, E>>()?,
            ),
            Formula::Or(ps) => Formula::or(
                ps.iter()
                    .map(|p| p.try_subs_all(pairs, pow))
                    .collect::<Result<Vec<_>, E>>()?,
            ),
            Formula::Not(p) => p.try_subs_all(pairs, pow)?.not(),
        })
    }

    /// Rebuild through the canonical constructors, replacing symbols where `f` says.
    pub(crate) fn map_symbols(&self, f: &dyn Fn(&str) -> Option<Expr>) -> Formula {
        match self {
            Formula::True | Formula::False => self.clone(),
            Formula::Rel(a, r, b) => Formula::rel(a.map_symbols(f), *r, b.map_symbols(f)),
            Formula::And(ps) => Formula::and(ps.iter().map(|p| p.map_symbols(f))),
            Formula::Or(ps) => Formula::or(ps.iter().map(|p| p.map_symbols(f))),
            Formula::Not(p) => p.map_symbols(f).not(),
        }
    }
}

impl Child<'_> {
    fn collect_symbols(self, out: &mut BTreeSet<String>) {
        match self {
            Child::Expr(e) => e.collect_symbols(out),
            Child::Formula(f) => f.collect_symbols(out),
        }
    }
}
