//! The cost model of the lowering: an estimate, in rough units of one addition, of evaluating
//! a formula, and the order of `and`/`or` operands it gives (cheap linear bounds before
//! products, radicals, transcendental functions and roots), so that short-circuiting skips
//! the expensive tests where a cheap one decides.
//!
//! One function, [`formula_cost`], weighted by a [`CostModel`]: each back end has its own
//! weights ([`PROGRAM`], [`RUST`]), which fix the order of its output. Reordering is exact in
//! both: the generated Rust cannot fail, and the register program keeps an operand that may
//! fail ([`may_fail`]) in place.

use corners_expr::{Child, Expr, Formula, Func, Rational};

/// The weights of [`formula_cost`].
#[derive(Clone, Copy, Debug)]
pub struct CostModel {
    /// The operations charged for a sum or product of `n` operands.
    pub nary: fn(u64) -> u64,
    /// The cost of raising to an integer power `q`.
    pub int_pow: fn(&Rational) -> u64,
    /// An elementary function other than `abs`.
    pub func: u64,
    /// The own cost of each piecewise branch (its test and jump).
    pub branch: u64,
    /// Whether an operand that may fail is a barrier: cheaper operands move only between two
    /// such operands (the first failure of the tree walk is met first).
    pub keep_failing: bool,
}

/// The weights of the register program (`corners region --format program`).
pub const PROGRAM: CostModel = CostModel {
    nary: |n| n,
    int_pow: |_| 3,
    func: 30,
    branch: 1,
    keep_failing: true,
};

/// The weights of the Rust module (`corners region --format rust`).
pub const RUST: CostModel = CostModel {
    nary: |n| n - 1,
    int_pow: |q| 2 + q.to_integer().bits(),
    func: 40,
    branch: 0,
    keep_failing: false,
};

/// The rational 1/2 (the exponent of `sqrt`).
pub(crate) fn half() -> Rational {
    Rational::new(1.into(), 2.into())
}

/// The estimated cost of evaluating `f`: relations cost one plus their sides; `and`/`or`/`not`
/// the sum of their operands.
pub fn formula_cost(f: &Formula, m: &CostModel) -> u64 {
    let own = u64::from(matches!(f, Formula::Rel(..)));
    own.saturating_add(children_cost(f.children(), m))
}

/// The estimated cost of evaluating `e` (see [`CostModel`]).
pub fn expr_cost(e: &Expr, m: &CostModel) -> u64 {
    let own = match e {
        Expr::Num(_) | Expr::Pi | Expr::Sym(_) => 0,
        Expr::Add(ts) | Expr::Mul(ts) => (m.nary)(ts.len() as u64),
        Expr::Pow(_, x) => match x.as_rational() {
            Some(q) if q.is_integer() => (m.int_pow)(q),
            Some(q) if *q == half() => 8,
            _ => 40,
        },
        Expr::Func(Func::Abs, _) => 1,
        Expr::Func(..) => m.func,
        // Conditions run until one holds; then one value: count them all, once.
        Expr::Piecewise(bs) => m.branch * bs.len() as u64,
        // Recursive isolation and bisection: hundreds of polynomial evaluations.
        Expr::Root { .. } => 2000,
    };
    own.saturating_add(children_cost(e.children(), m))
}

fn children_cost<'a>(cs: impl Iterator<Item = Child<'a>>, m: &CostModel) -> u64 {
    cs.map(|c| match c {
        Child::Expr(e) => expr_cost(e, m),
        Child::Formula(f) => formula_cost(f, m),
    })
    .fold(0, u64::saturating_add)
}

/// Whether evaluating `f` may fail (`Formula::eval`'s `NoBranch`): it holds a `piecewise`
/// without a final `true` branch.
pub fn may_fail(f: &Formula) -> bool {
    f.children().any(child_may_fail)
}

fn child_may_fail(c: Child<'_>) -> bool {
    match c {
        Child::Formula(f) => may_fail(f),
        Child::Expr(e) => {
            matches!(e, Expr::Piecewise(bs) if bs.last().is_none_or(|(_, c)| *c != Formula::True))
                || e.children().any(child_may_fail)
        }
    }
}

/// `f` with the operands of every `and`/`or` stably sorted by [`formula_cost`], recursively
/// (inside piecewise conditions too; piecewise branches keep their order). With
/// [`CostModel::keep_failing`], an operand that [`may_fail`] keeps its place.
pub fn order_by_cost(f: &Formula, m: &CostModel) -> Formula {
    match f {
        Formula::And(ps) | Formula::Or(ps) => {
            let mut ps: Vec<(u64, Formula)> = ps
                .iter()
                .map(|p| (formula_cost(p, m), order_by_cost(p, m)))
                .collect();
            let mut start = 0;
            for i in 0..=ps.len() {
                if i == ps.len() || (m.keep_failing && may_fail(&ps[i].1)) {
                    ps[start..i].sort_by_key(|(c, _)| *c);
                    start = i + 1;
                }
            }
            let ps = ps.into_iter().map(|(_, p)| p).collect();
            if matches!(f, Formula::And(_)) {
                Formula::And(ps)
            } else {
                Formula::Or(ps)
            }
        }
        f => f
            .clone()
            .map_children(&mut |e| order_expr(&e, m), &mut |p| order_by_cost(&p, m)),
    }
}

fn order_expr(e: &Expr, m: &CostModel) -> Expr {
    e.clone()
        .map_children(&mut |e| order_expr(&e, m), &mut |c| order_by_cost(&c, m))
}

#[cfg(test)]
mod tests {
    use super::*;
    use corners_expr::Rel;

    #[test]
    fn linear_bounds_go_first_and_a_failing_operand_stays() {
        let x = Expr::sym("xo");
        let dear = Formula::rel(x.clone().sqrt(), Rel::Le, Expr::int(2));
        let cheap = Formula::rel(x.clone(), Rel::Ge, Expr::int(1));
        let failing = Formula::rel(
            Expr::Piecewise(vec![(
                x.clone(),
                Formula::rel(x.clone(), Rel::Gt, Expr::zero()),
            )]),
            Rel::Lt,
            Expr::int(3),
        );
        let f = Formula::And(vec![
            dear.clone(),
            failing.clone(),
            dear.clone(),
            cheap.clone(),
        ]);
        let want = Formula::And(vec![
            dear.clone(),
            failing.clone(),
            cheap.clone(),
            dear.clone(),
        ]);
        assert_eq!(order_by_cost(&f, &PROGRAM), want);
        let want = Formula::And(vec![cheap, failing, dear.clone(), dear]);
        assert_eq!(order_by_cost(&f, &RUST), want);
    }
}
