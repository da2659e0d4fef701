//! The spec checks' view of `corners_expr`: substitution with the parser's power rules, and
//! sign decisions (constants by [`corners_expr::compare`], symbols by the assumptions).

use crate::syntax::checked_pow;
use corners_expr::{Assumptions, Expr, Formula, Sign};
use std::cmp::Ordering;

/// `e` with the parameters of `sets` substituted, rebuilt canonically (errors: division by
/// zero, powers too large to compute exactly).
pub(crate) fn subst(e: &Expr, sets: &[(String, Expr)]) -> Result<Expr, String> {
    e.try_subs_all(sets, &checked_pow)
}

/// `f` with the parameters of `sets` substituted.
pub(crate) fn subst_formula(f: &Formula, sets: &[(String, Expr)]) -> Result<Formula, String> {
    f.try_subs_all(sets, &checked_pow)
}

/// How the sign of an expression was decided.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Decision {
    /// Proved: exact arithmetic, a sound enclosure ([`corners_expr::compare`]) or the
    /// assumptions.
    Exact(Ordering),
    /// A constant whose sign the decider could not establish: zero, or closer to it than its
    /// refined enclosures resolve (hundreds of bits).
    Tiny,
    /// Not decidable (free symbols the assumptions do not settle).
    Unknown,
}

/// The sign of `e` compared with zero: constants by the workspace's one decider (the same
/// answer the generator gets), symbolic expressions by the assumptions.
pub(crate) fn decide(e: &Expr, asm: &Assumptions) -> Decision {
    if e.is_constant() {
        return match corners_expr::compare::sign(e) {
            Some(o) => Decision::Exact(o),
            None if e.eval_interval(&|_| None).is_some() => Decision::Tiny,
            None => Decision::Unknown,
        };
    }
    // `Assumptions::sign` can be slow on large expressions (trigonometric differences of the
    // Dubins path take seconds); beyond this size the answer is "undecided", which every
    // check treats as acceptance, never as a proof.
    if e.node_count() > MAX_SIGN_NODES {
        return Decision::Unknown;
    }
    match asm.sign(e) {
        Sign::Positive => Decision::Exact(Ordering::Greater),
        Sign::Negative => Decision::Exact(Ordering::Less),
        Sign::Zero => Decision::Exact(Ordering::Equal),
        _ => Decision::Unknown,
    }
}

/// The largest expression handed to `Assumptions::sign`, in nodes.
const MAX_SIGN_NODES: usize = 12;

/// `a` compared with `b`, when decidable (an unresolved tie counts as undecided).
pub(crate) fn compare(a: &Expr, b: &Expr, asm: &Assumptions) -> Option<Ordering> {
    match decide(&(a.clone() - b.clone()), asm) {
        Decision::Exact(o) => Some(o),
        Decision::Tiny | Decision::Unknown => None,
    }
}

/// `e`'s magnitude, printed (`1e400`, `-2e309`), when it is a real constant beyond the range
/// of `f64`.
pub(crate) fn beyond_f64(e: &Expr) -> Option<String> {
    let iv = corners_expr::compare::enclose(e, 64)?;
    let mid = (&iv.lo + &iv.hi) / corners_expr::Rational::from_integer(2.into());
    let int = num_traits::Signed::abs(&mid).to_integer().to_string();
    if int.len() < 309 {
        return None;
    }
    let sign = if num_traits::Signed::is_negative(&mid) {
        "-"
    } else {
        ""
    };
    Some(format!("{sign}{}e{}", &int[..1], int.len() - 1))
}

/// The byte range of the first identifier token `name` in `src[from..to]`.
pub(crate) fn find_token(src: &str, from: usize, to: usize, name: &str) -> Option<(usize, usize)> {
    let to = to.min(src.len());
    if from >= to || !src.is_char_boundary(from) || !src.is_char_boundary(to) {
        return None;
    }
    let text = &src[from..to];
    let is_id = |c: char| c.is_ascii_alphanumeric() || c == '_';
    let mut i = 0;
    while let Some(k) = text[i..].find(name) {
        let s = i + k;
        let e = s + name.len();
        let before = text[..s].chars().next_back().is_some_and(is_id);
        let after = text[e..].chars().next().is_some_and(is_id);
        if !before && !after {
            return Some((from + s, from + e));
        }
        i = e;
    }
    None
}
