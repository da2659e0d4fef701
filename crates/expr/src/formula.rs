//! Quantifier-free formulas over expressions: relations, `and`, `or`, `not`.

use crate::expr::{Child, Expr};
use serde::{Deserialize, Serialize};

/// A comparison operator.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Rel {
    /// `<`
    Lt,
    /// `<=`
    Le,
    /// `=`
    Eq,
    /// `!=`
    Ne,
    /// `>=`
    Ge,
    /// `>`
    Gt,
}

impl Rel {
    /// The operator's spelling in the spec language.
    pub fn symbol(self) -> &'static str {
        match self {
            Rel::Lt => "<",
            Rel::Le => "<=",
            Rel::Eq => "=",
            Rel::Ne => "!=",
            Rel::Ge => ">=",
            Rel::Gt => ">",
        }
    }

    /// The relation with its operands swapped: `a < b` iff `b > a`.
    pub fn flip(self) -> Rel {
        match self {
            Rel::Lt => Rel::Gt,
            Rel::Le => Rel::Ge,
            Rel::Eq => Rel::Eq,
            Rel::Ne => Rel::Ne,
            Rel::Ge => Rel::Le,
            Rel::Gt => Rel::Lt,
        }
    }

    /// The negated relation: `not (a < b)` iff `a >= b`.
    pub fn negate(self) -> Rel {
        match self {
            Rel::Lt => Rel::Ge,
            Rel::Le => Rel::Gt,
            Rel::Eq => Rel::Ne,
            Rel::Ne => Rel::Eq,
            Rel::Ge => Rel::Lt,
            Rel::Gt => Rel::Le,
        }
    }

    /// Whether `a REL b` holds for the numbers `a`, `b`.
    pub fn holds<T: PartialOrd>(self, a: T, b: T) -> bool {
        match self {
            Rel::Lt => a < b,
            Rel::Le => a <= b,
            Rel::Eq => a == b,
            Rel::Ne => a != b,
            Rel::Ge => a >= b,
            Rel::Gt => a > b,
        }
    }
}

/// A quantifier-free formula.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Formula {
    /// Always true.
    True,
    /// Always false.
    False,
    /// `lhs REL rhs`.
    Rel(Expr, Rel, Expr),
    /// Conjunction (true when empty).
    And(Vec<Formula>),
    /// Disjunction (false when empty).
    Or(Vec<Formula>),
    /// Negation.
    Not(Box<Formula>),
}

impl Formula {
    /// `lhs REL rhs`, folded to `True`/`False` when both sides are numbers.
    pub fn rel(lhs: Expr, rel: Rel, rhs: Expr) -> Formula {
        if let (Some(a), Some(b)) = (lhs.as_rational(), rhs.as_rational()) {
            return if rel.holds(a, b) {
                Formula::True
            } else {
                Formula::False
            };
        }
        Formula::Rel(lhs, rel, rhs)
    }

    /// The flattened conjunction of `parts`, with `True` dropped and `False` absorbing.
    pub fn and(parts: impl IntoIterator<Item = Formula>) -> Formula {
        Formula::connective(parts, true)
    }

    /// The flattened disjunction of `parts`, with `False` dropped and `True` absorbing.
    pub fn or(parts: impl IntoIterator<Item = Formula>) -> Formula {
        Formula::connective(parts, false)
    }

    /// The flattened `and` (`conj`) or `or` of `parts`: nested parts of the same connective
    /// spliced in, its identity (`True` for `and`) dropped, its absorbing element (`False` for
    /// `and`) absorbing, repeated parts kept once.
    fn connective(parts: impl IntoIterator<Item = Formula>, conj: bool) -> Formula {
        let (identity, absorbing) = if conj {
            (Formula::True, Formula::False)
        } else {
            (Formula::False, Formula::True)
        };
        let mut out = Vec::new();
        for p in parts {
            match p {
                p if p == identity => {}
                p if p == absorbing => return absorbing,
                Formula::And(ps) if conj => out.extend(ps),
                Formula::Or(ps) if !conj => out.extend(ps),
                p => {
                    if !out.contains(&p) {
                        out.push(p)
                    }
                }
            }
        }
        match out.len() {
            0 => identity,
            1 => out.pop().unwrap_or(identity),
            _ if conj => Formula::And(out),
            _ => Formula::Or(out),
        }
    }

    /// The negation, pushed into relations where that is exact.
    #[allow(clippy::should_implement_trait)]
    pub fn not(self) -> Formula {
        match self {
            Formula::True => Formula::False,
            Formula::False => Formula::True,
            Formula::Rel(a, r, b) => Formula::Rel(a, r.negate(), b),
            Formula::Not(f) => *f,
            f => Formula::Not(Box::new(f)),
        }
    }

    /// `self` read as `x REL e`: the relation and the other side when `self` compares `x` with
    /// an expression (flipped when `x` stands on the right), else `None`.
    #[inline]
    pub fn relation_of(&self, x: &Expr) -> Option<(Rel, &Expr)> {
        let Formula::Rel(a, r, b) = self else {
            return None;
        };
        if a == x {
            Some((*r, b))
        } else if b == x {
            Some((r.flip(), a))
        } else {
            None
        }
    }

    /// The number of relations (atoms) in the formula.
    pub fn atom_count(&self) -> usize {
        match self {
            Formula::True | Formula::False => 0,
            Formula::Rel(..) => 1,
            Formula::And(ps) | Formula::Or(ps) => ps.iter().map(Formula::atom_count).sum(),
            Formula::Not(f) => f.atom_count(),
        }
    }
}

impl Formula {
    /// The truth value in Kleene's three-valued logic, given the truth value of each relation
    /// by `rel` (`None`: unknown): `and` is false once a part is false, `or` true once a part is
    /// true (the parts are taken in order and the rest are skipped), otherwise unknown when a
    /// part is.
    pub fn decide_with<F>(&self, rel: &mut F) -> Option<bool>
    where
        F: FnMut(&Expr, Rel, &Expr) -> Option<bool>,
    {
        match self {
            Formula::True => Some(true),
            Formula::False => Some(false),
            Formula::Rel(a, r, b) => rel(a, *r, b),
            Formula::And(ps) => Formula::decide_parts(ps, false, rel),
            Formula::Or(ps) => Formula::decide_parts(ps, true, rel),
            Formula::Not(p) => p.decide_with(rel).map(|b| !b),
        }
    }

    /// [`Formula::decide_with`] of `and` (`decisive = false`) or `or` (`decisive = true`):
    /// `decisive` as soon as a part is, else unknown if a part is, else `!decisive`.
    fn decide_parts<F>(ps: &[Formula], decisive: bool, rel: &mut F) -> Option<bool>
    where
        F: FnMut(&Expr, Rel, &Expr) -> Option<bool>,
    {
        let mut out = Some(!decisive);
        for p in ps {
            match p.decide_with(rel) {
                Some(b) if b == decisive => return Some(decisive),
                Some(_) => {}
                None => out = None,
            }
        }
        out
    }
}

impl Formula {
    /// The direct parts in order: a relation's two sides, the operands of `and`/`or`, the
    /// negated formula.
    pub fn children(&self) -> impl Iterator<Item = Child<'_>> {
        let (sides, parts): (Option<[&Expr; 2]>, &[Formula]) = match self {
            Formula::True | Formula::False => (None, &[]),
            Formula::Rel(a, _, b) => (Some([a, b]), &[]),
            Formula::And(ps) | Formula::Or(ps) => (None, ps),
            Formula::Not(p) => (None, std::slice::from_ref(&**p)),
        };
        sides
            .into_iter()
            .flatten()
            .map(Child::Expr)
            .chain(parts.iter().map(Child::Formula))
    }

    /// The same node with each direct part replaced by `fe` (expressions) or `ff`
    /// (formulas) of it, rebuilt as it is (no folding or flattening).
    pub fn map_children(
        self,
        fe: &mut impl FnMut(Expr) -> Expr,
        ff: &mut impl FnMut(Formula) -> Formula,
    ) -> Formula {
        match self {
            Formula::True | Formula::False => self,
            Formula::Rel(a, r, b) => {
                let a = fe(a);
                Formula::Rel(a, r, fe(b))
            }
            Formula::And(ps) => Formula::And(ps.into_iter().map(ff).collect()),
            Formula::Or(ps) => Formula::Or(ps.into_iter().map(ff).collect()),
            Formula::Not(p) => Formula::Not(Box::new(ff(*p))),
        }
    }
}
