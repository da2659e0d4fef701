//! A hash-consed DAG view of a formula, after egg's `RecExpr`: flat vectors of nodes whose
//! children are indices of earlier nodes, equal subexpressions being one node. Code generators
//! (`corners-codegen`) lower this view instead of the tree, so that a subexpression shared by
//! several parts of a formula is seen, and computed, once.
//!
//! Expressions are hash-consed by value; formula nodes are not (each occurrence is its own node,
//! because where a condition stands decides what it may compute). Ids are given in the order a
//! left-to-right walk of the formula first meets each node ([`Expr::children`]' order, except
//! that a piecewise branch's value is met before its condition), so they are deterministic.
//!
//! ```
//! use corners_expr::dag::{Dag, ENode};
//! use corners_expr::{Expr, Formula, Rel};
//! let s = (Expr::sym("xo") + Expr::int(1)).sqrt();
//! let f = Formula::and([
//!     Formula::rel(s.clone(), Rel::Le, Expr::int(3)),
//!     Formula::rel(s.clone() * Expr::sym("yo"), Rel::Ge, Expr::int(1)),
//! ]);
//! let dag = Dag::new(&f);
//! let sqrts = dag.exprs().iter().filter(|n| matches!(n, ENode::Pow(..))).count();
//! assert_eq!(sqrts, 1);
//! ```

use crate::expr::{Expr, Func};
use crate::formula::{Formula, Rel};
use crate::number::Rational;
use std::collections::HashMap;

/// The index of an expression node (children have smaller ids than their parents).
pub type ExprId = usize;
/// The index of a formula node (children have smaller ids than their parents).
pub type FormulaId = usize;

/// An expression node: an [`Expr`] whose children are ids.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum ENode {
    /// An exact rational number.
    Num(Rational),
    /// The constant pi.
    Pi,
    /// A symbol.
    Sym(String),
    /// A sum, terms in order.
    Add(Vec<ExprId>),
    /// A product, factors in order.
    Mul(Vec<ExprId>),
    /// `base ^ exponent`.
    Pow(ExprId, ExprId),
    /// A function applied to an argument.
    Func(Func, ExprId),
    /// `(value, condition)` branches, first true wins.
    Piecewise(Vec<(ExprId, FormulaId)>),
    /// A real root: coefficients (lowest degree first) and index.
    Root(Vec<ExprId>, u32),
}

/// A formula node: a [`Formula`] whose children are ids.
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
pub enum FNode {
    /// Always true.
    True,
    /// Always false.
    False,
    /// `lhs REL rhs`.
    Rel(ExprId, Rel, ExprId),
    /// Conjunction.
    And(Vec<FormulaId>),
    /// Disjunction.
    Or(Vec<FormulaId>),
    /// Negation.
    Not(FormulaId),
}

/// The DAG of one formula; see the module docs.
#[derive(Clone, Debug)]
pub struct Dag {
    exprs: Vec<ENode>,
    forms: Vec<FNode>,
    index: HashMap<Expr, ExprId>,
    root: FormulaId,
}

impl Dag {
    /// The DAG of `formula`.
    pub fn new(formula: &Formula) -> Dag {
        let mut dag = Dag {
            exprs: Vec::new(),
            forms: Vec::new(),
            index: HashMap::new(),
            root: 0,
        };
        dag.root = dag.intern_formula(formula);
        dag
    }

    /// The formula's own node (the last formula node).
    pub fn root(&self) -> FormulaId {
        self.root
    }

    /// The expression nodes, by id.
    pub fn exprs(&self) -> &[ENode] {
        &self.exprs
    }

    /// The formula nodes, by id.
    pub fn formulas(&self) -> &[FNode] {
        &self.forms
    }

    /// The node of expression `id`.
    pub fn expr(&self, id: ExprId) -> &ENode {
        &self.exprs[id]
    }

    /// The node of formula `id`.
    pub fn formula(&self, id: FormulaId) -> &FNode {
        &self.forms[id]
    }

    /// The id of `e`, if it occurs in the formula.
    pub fn id(&self, e: &Expr) -> Option<ExprId> {
        self.index.get(e).copied()
    }

    /// The exact value of expression `id`, if it is a number.
    pub fn rational(&self, id: ExprId) -> Option<&Rational> {
        match &self.exprs[id] {
            ENode::Num(q) => Some(q),
            _ => None,
        }
    }

    fn intern_expr(&mut self, e: &Expr) -> ExprId {
        if let Some(&id) = self.index.get(e) {
            return id;
        }
        let node = match e {
            Expr::Num(q) => ENode::Num(q.clone()),
            Expr::Pi => ENode::Pi,
            Expr::Sym(s) => ENode::Sym(s.clone()),
            Expr::Add(ts) => ENode::Add(ts.iter().map(|t| self.intern_expr(t)).collect()),
            Expr::Mul(fs) => ENode::Mul(fs.iter().map(|f| self.intern_expr(f)).collect()),
            Expr::Pow(b, x) => {
                let b = self.intern_expr(b);
                ENode::Pow(b, self.intern_expr(x))
            }
            Expr::Func(f, a) => ENode::Func(*f, self.intern_expr(a)),
            Expr::Piecewise(bs) => ENode::Piecewise(
                bs.iter()
                    .map(|(v, c)| {
                        let v = self.intern_expr(v);
                        (v, self.intern_formula(c))
                    })
                    .collect(),
            ),
            Expr::Root { coeffs, index } => {
                ENode::Root(coeffs.iter().map(|c| self.intern_expr(c)).collect(), *index)
            }
        };
        let id = self.exprs.len();
        self.exprs.push(node);
        self.index.insert(e.clone(), id);
        id
    }

    fn intern_formula(&mut self, f: &Formula) -> FormulaId {
        let node = match f {
            Formula::True => FNode::True,
            Formula::False => FNode::False,
            Formula::Rel(a, r, b) => {
                let a = self.intern_expr(a);
                FNode::Rel(a, *r, self.intern_expr(b))
            }
            Formula::And(ps) => FNode::And(ps.iter().map(|p| self.intern_formula(p)).collect()),
            Formula::Or(ps) => FNode::Or(ps.iter().map(|p| self.intern_formula(p)).collect()),
            Formula::Not(p) => FNode::Not(self.intern_formula(p)),
        };
        self.forms.push(node);
        self.forms.len() - 1
    }
}
