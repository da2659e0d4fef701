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
        let mut out = Vec::new();
        for p in parts {
            match p {
                Formula::True => {}
                Formula::False => return Formula::False,
                Formula::And(ps) => out.extend(ps),
                p => {
                    if !out.contains(&p) {
                        out.push(p)
                    }
                }
            }
        }
        match out.len() {
            0 => Formula::True,
            1 => out.pop().unwrap_or(Formula::True),
            _ => Formula::And(out),
        }
    }

    /// The flattened disjunction of `parts`, with `False` dropped and `True` absorbing.
    pub fn or(parts: impl IntoIterator<Item = Formula>) -> Formula {
        let mut out = Vec::new();
        for p in parts {
            match p {
                Formula::False => {}
                Formula::True => return Formula::True,
                Formula::Or(ps) => out.extend(ps),
                p => {
                    if !out.contains(&p) {
                        out.push(p)
                    }
                }
            }
        }
        match out.len() {
            0 => Formula::False,
            1 => out.pop().unwrap_or(Formula::False),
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
