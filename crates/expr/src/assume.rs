//! Assumptions on symbols and sign determination under them.
//!
//! [`Assumptions::sign`] is sound: every answer other than `Unknown` holds at every point
//! satisfying the facts (where the expression is defined). It combines, for each expression,
//! the answers of independent sound rules by intersection:
//! - structure: numbers, `pi`, sums (a sign algebra over the terms), products, powers (even
//!   powers and even roots are nonnegative), `abs`, `exp`, `log`, the inverse trigonometric
//!   functions, and `sin`/`cos`/`tan` of arguments bounded within a half period (decided
//!   recursively: `sin(theta) > 0` from `theta > 0` and `pi - theta > 0`);
//! - symbols: their lower and upper bounds, from facts `s REL e` (also `e REL s` and linear
//!   facts such as `2*s + 1 > 0`), with the bound's own sign decided recursively;
//! - differences: a fact `a > b` gives `d = a - b > 0`, and `e = d + r` with `r >= 0` is positive;
//! - intervals: outward-rounded [`Interval`] evaluation with every symbol enclosed by its
//!   bounds (so a constant such as `sqrt(3) - 7/4` is decided by its enclosure, and a constant
//!   that is exactly zero, but not syntactically, comes out `Unknown` or `Zero`).
//!
//! Recursion is bounded by [`DEPTH`].

use crate::expr::{Expr, Func};
use crate::formula::{Formula, Rel};
use crate::interval::Interval;
use num_traits::Signed;
use serde::{Deserialize, Serialize};

/// How deep the sign rules recurse through bounds and differences.
pub const DEPTH: u32 = 3;

/// What is known of the sign of an expression; `Unknown` is always a sound answer.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Sign {
    /// `> 0`.
    Positive,
    /// `< 0`.
    Negative,
    /// `= 0`.
    Zero,
    /// `>= 0`.
    NonNegative,
    /// `<= 0`.
    NonPositive,
    /// `!= 0`.
    NonZero,
    /// Nothing is known.
    Unknown,
}

/// Bit of the possible sign set: negative.
const NEG: u8 = 1;
/// Bit of the possible sign set: zero.
const ZERO: u8 = 2;
/// Bit of the possible sign set: positive.
const POS: u8 = 4;
/// Every sign possible.
const ALL: u8 = 7;

impl Sign {
    /// The set of possible signs, as bits `NEG | ZERO | POS`.
    fn bits(self) -> u8 {
        match self {
            Sign::Positive => POS,
            Sign::Negative => NEG,
            Sign::Zero => ZERO,
            Sign::NonNegative => ZERO | POS,
            Sign::NonPositive => NEG | ZERO,
            Sign::NonZero => NEG | POS,
            Sign::Unknown => ALL,
        }
    }

    /// The sign whose possible set is `bits` (`Unknown` for the empty set: facts inconsistent).
    fn from_bits(bits: u8) -> Sign {
        match bits {
            POS => Sign::Positive,
            NEG => Sign::Negative,
            ZERO => Sign::Zero,
            b if b == ZERO | POS => Sign::NonNegative,
            b if b == NEG | ZERO => Sign::NonPositive,
            b if b == NEG | POS => Sign::NonZero,
            _ => Sign::Unknown,
        }
    }

    /// Whether the value is certainly `> 0`.
    pub fn is_positive(self) -> bool {
        self == Sign::Positive
    }

    /// Whether the value is certainly `< 0`.
    pub fn is_negative(self) -> bool {
        self == Sign::Negative
    }

    /// Whether the value is certainly `>= 0`.
    pub fn is_nonnegative(self) -> bool {
        self.bits() & NEG == 0
    }

    /// Whether the value is certainly `<= 0`.
    pub fn is_nonpositive(self) -> bool {
        self.bits() & POS == 0
    }

    /// Whether the value is certainly `!= 0`.
    pub fn is_nonzero(self) -> bool {
        self.bits() & ZERO == 0
    }

    /// The sign of `-x` for `x` of this sign.
    pub fn negate(self) -> Sign {
        let b = self.bits();
        Sign::from_bits((b & ZERO) | ((b & NEG) << 2) | ((b & POS) >> 2))
    }

    /// The sign of `x * y`.
    pub fn times(self, other: Sign) -> Sign {
        let (a, b) = (self.bits(), other.bits());
        let mut out = 0;
        for x in [NEG, ZERO, POS] {
            for y in [NEG, ZERO, POS] {
                if a & x != 0 && b & y != 0 {
                    out |= if x == ZERO || y == ZERO {
                        ZERO
                    } else if x == y {
                        POS
                    } else {
                        NEG
                    };
                }
            }
        }
        Sign::from_bits(out)
    }

    /// The sign of `x + y`.
    pub fn plus(self, other: Sign) -> Sign {
        let (a, b) = (self.bits(), other.bits());
        let mut out = 0;
        for x in [NEG, ZERO, POS] {
            for y in [NEG, ZERO, POS] {
                if a & x != 0 && b & y != 0 {
                    out |= if x == ZERO {
                        y
                    } else if y == ZERO || x == y {
                        x
                    } else {
                        ALL
                    };
                }
            }
        }
        Sign::from_bits(out)
    }

    /// What both signs say (sound when both are); `Unknown` if they contradict.
    pub fn meet(self, other: Sign) -> Sign {
        Sign::from_bits(self.bits() & other.bits())
    }

    /// The sign of a number.
    pub fn of_f64_interval(iv: &Interval) -> Sign {
        if iv.lo > 0.0 {
            Sign::Positive
        } else if iv.hi < 0.0 {
            Sign::Negative
        } else if iv.lo == 0.0 && iv.hi == 0.0 {
            Sign::Zero
        } else if iv.lo >= 0.0 {
            Sign::NonNegative
        } else if iv.hi <= 0.0 {
            Sign::NonPositive
        } else {
            Sign::Unknown
        }
    }
}

/// Facts about symbols: each is a relation such as `c > 0` or `b < p`.
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct Assumptions {
    /// The facts, in the order they were declared.
    pub facts: Vec<Formula>,
}

/// A bound on a symbol: `s > value` (strict) or `s >= value`, or the upper analogues.
#[derive(Clone, Debug)]
struct Bound {
    /// The bounding expression (free of the symbol).
    value: Expr,
    /// Whether the bound excludes `value` itself.
    strict: bool,
}

/// A fact as `d REL 0` with `REL` one of `>`, `>=`, `=`, `!=`.
fn fact_difference(f: &Formula) -> Option<(Expr, Rel)> {
    match f {
        Formula::Rel(a, r, b) => {
            let d = a.clone() - b.clone();
            Some(match r {
                Rel::Gt | Rel::Ge | Rel::Eq | Rel::Ne => (d, *r),
                Rel::Lt => (-d, Rel::Gt),
                Rel::Le => (-d, Rel::Ge),
            })
        }
        _ => None,
    }
}

/// The exact sign of `a + b*sqrt(m)` (rationals `a`, `b`, `m > 0`), decided by comparing
/// `a^2` with `b^2 m` where `a` and `b` have opposite signs; `None` for other forms.
fn quadratic_surd_sign(e: &Expr) -> Option<Sign> {
    use crate::number::Rational;
    use num_traits::{One, Zero};
    fn surd(t: &Expr) -> Option<(Rational, Rational)> {
        let root = |p: &Expr| match p {
            Expr::Pow(m, x) => match (&**m, x.as_rational()) {
                (Expr::Num(m), Some(h))
                    if *h == Rational::new(1.into(), 2.into()) && m.is_positive() =>
                {
                    Some(m.clone())
                }
                _ => None,
            },
            _ => None,
        };
        match t {
            Expr::Mul(fs) if fs.len() == 2 => Some((fs[0].as_rational()?.clone(), root(&fs[1])?)),
            t => Some((Rational::one(), root(t)?)),
        }
    }
    let (a, (b, m)) = match e {
        Expr::Add(ts) if ts.len() == 2 => (ts[0].as_rational()?.clone(), surd(&ts[1])?),
        t => (Rational::zero(), surd(t)?),
    };
    let of = |q: &Rational| {
        if q.is_positive() {
            Sign::Positive
        } else if q.is_negative() {
            Sign::Negative
        } else {
            Sign::Zero
        }
    };
    let (sa, sb) = (of(&a), of(&b));
    if sa == Sign::Zero || sa == sb {
        return Some(if sa == Sign::Zero { sb } else { sa });
    }
    if sb == Sign::Zero {
        return Some(sa);
    }
    let lhs = &a * &a;
    let rhs = &b * &b * m;
    Some(if lhs > rhs {
        sa
    } else if lhs < rhs {
        sb
    } else {
        Sign::Zero
    })
}

impl Assumptions {
    /// No assumptions (every symbol is an unconstrained real).
    pub fn new() -> Assumptions {
        Assumptions::default()
    }

    /// Add the fact `f`.
    pub fn assume(&mut self, f: Formula) {
        self.facts.push(f);
    }

    /// These assumptions with the fact `f` added.
    pub fn with(mut self, f: Formula) -> Assumptions {
        self.assume(f);
        self
    }

    /// The facts as relations, conjunctions flattened (other formulas are ignored).
    fn relations(&self) -> Vec<(Expr, Rel)> {
        fn walk(f: &Formula, out: &mut Vec<(Expr, Rel)>) {
            match f {
                Formula::And(ps) => ps.iter().for_each(|p| walk(p, out)),
                Formula::Not(p) => {
                    if let Formula::Rel(a, r, b) = &**p {
                        walk(&Formula::Rel(a.clone(), r.negate(), b.clone()), out);
                    }
                }
                f => out.extend(fact_difference(f)),
            }
        }
        let mut out = Vec::new();
        self.facts.iter().for_each(|f| walk(f, &mut out));
        out
    }

    /// Lower and upper bounds of the symbol `s` from facts linear in `s`.
    fn bounds(&self, s: &str) -> (Vec<Bound>, Vec<Bound>) {
        let mut lower = Vec::new();
        let mut upper = Vec::new();
        for (d, r) in self.relations() {
            // d = c*s + rest, rest free of s, c a nonzero rational.
            let terms = match &d {
                Expr::Add(ts) => ts.clone(),
                t => vec![t.clone()],
            };
            let mut coefficient = None;
            let mut rest = Vec::new();
            let mut linear = true;
            for t in terms {
                let (c, u) = t.clone().split_coefficient();
                if u == Expr::Sym(s.to_string()) && coefficient.is_none() {
                    coefficient = Some(c);
                } else if t.contains_symbol(s) {
                    linear = false;
                } else {
                    rest.push(t);
                }
            }
            let Some(c) = coefficient.filter(|_| linear) else {
                continue;
            };
            // c*s + rest REL 0  <=>  s REL' -rest/c.
            let value = -Expr::add_all(rest) / Expr::Num(c.clone());
            let positive = c.is_positive();
            match r {
                Rel::Gt | Rel::Ge => {
                    let b = Bound {
                        value,
                        strict: r == Rel::Gt,
                    };
                    if positive {
                        lower.push(b)
                    } else {
                        upper.push(b)
                    }
                }
                Rel::Eq => {
                    lower.push(Bound {
                        value: value.clone(),
                        strict: false,
                    });
                    upper.push(Bound {
                        value,
                        strict: false,
                    });
                }
                _ => {}
            }
        }
        (lower, upper)
    }

    /// An enclosure of the symbol `s` from its bounds (`[-inf, inf]` without any).
    fn symbol_interval(&self, s: &str, depth: u32) -> Interval {
        let mut iv = Interval {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
        };
        if depth == 0 {
            return iv;
        }
        let (lower, upper) = self.bounds(s);
        let env = |name: &str| Some(self.symbol_interval(name, depth - 1));
        for b in lower {
            if let Some(v) = b.value.eval_interval(&env) {
                iv.lo = iv.lo.max(v.lo);
            }
        }
        for b in upper {
            if let Some(v) = b.value.eval_interval(&env) {
                iv.hi = iv.hi.min(v.hi);
            }
        }
        iv
    }

    /// An enclosure of `e` with every symbol enclosed by its bounds, if one can be given.
    pub fn enclosure(&self, e: &Expr) -> Option<Interval> {
        let env = |name: &str| Some(self.symbol_interval(name, DEPTH));
        e.eval_interval(&env)
    }

    /// The sign of `e` under these assumptions.
    pub fn sign(&self, e: &Expr) -> Sign {
        self.sign_at(e, DEPTH)
    }

    /// The sign of `e`, recursing at most `depth` levels through bounds and differences.
    fn sign_at(&self, e: &Expr, depth: u32) -> Sign {
        let structural = self.structural_sign(e, depth);
        if matches!(structural, Sign::Positive | Sign::Negative | Sign::Zero) {
            return structural;
        }
        let mut s = structural;
        if depth > 0 && matches!(e, Expr::Add(_)) && !e.is_constant() {
            s = s.meet(self.difference_sign(e, depth - 1));
            if matches!(s, Sign::Positive | Sign::Negative) {
                return s;
            }
        }
        let env = |name: &str| Some(self.symbol_interval(name, depth.max(1)));
        if let Some(iv) = e.eval_interval(&env) {
            s = s.meet(Sign::of_f64_interval(&iv));
        }
        if !matches!(s, Sign::Positive | Sign::Negative | Sign::Zero) {
            if let Some(exact) = quadratic_surd_sign(e) {
                s = s.meet(exact);
            }
        }
        s
    }

    /// The sign from the structure of `e`, with the signs of its parts.
    fn structural_sign(&self, e: &Expr, depth: u32) -> Sign {
        match e {
            Expr::Num(q) => {
                if q.is_positive() {
                    Sign::Positive
                } else if q.is_negative() {
                    Sign::Negative
                } else {
                    Sign::Zero
                }
            }
            Expr::Pi => Sign::Positive,
            Expr::Sym(s) => self.symbol_sign(s, depth),
            Expr::Add(ts) => ts
                .iter()
                .fold(Sign::Zero, |acc, t| acc.plus(self.sign_at(t, depth))),
            Expr::Mul(fs) => fs
                .iter()
                .fold(Sign::Positive, |acc, f| acc.times(self.sign_at(f, depth))),
            Expr::Pow(b, x) => {
                let sb = self.sign_at(b, depth);
                match x.as_rational() {
                    Some(r) if r.is_integer() && !r.numer().bit(0) => {
                        if sb.is_nonzero() {
                            Sign::Positive
                        } else {
                            Sign::NonNegative
                        }
                    }
                    Some(r) if r.is_integer() => {
                        // Odd integer power (negative ones: the base is nonzero where defined).
                        if r.is_negative() {
                            sb.meet(Sign::NonZero)
                        } else {
                            sb
                        }
                    }
                    Some(r) if !r.denom().bit(0) => {
                        // Even root: nonnegative, positive for a positive base.
                        if sb.is_positive() || r.is_negative() {
                            Sign::Positive
                        } else {
                            Sign::NonNegative
                        }
                    }
                    Some(r) => {
                        // Odd root: the sign of the base, raised to the numerator.
                        let s = if r.numer().bit(0) { sb } else { sb.times(sb) };
                        if r.is_negative() {
                            s.meet(Sign::NonZero)
                        } else {
                            s
                        }
                    }
                    None => {
                        if sb.is_positive() {
                            Sign::Positive
                        } else {
                            Sign::Unknown
                        }
                    }
                }
            }
            Expr::Func(f, a) => self.function_sign(*f, a, depth),
            Expr::Piecewise(bs) => {
                // Some branch applies: the union of the branches' signs.
                let mut bits = 0;
                for (v, _) in bs {
                    bits |= self.sign_at(v, depth).bits();
                }
                if bits == 0 {
                    Sign::Unknown
                } else {
                    Sign::from_bits(bits)
                }
            }
        }
    }

    /// The sign of the symbol `s` from its bounds' signs.
    fn symbol_sign(&self, s: &str, depth: u32) -> Sign {
        if depth == 0 {
            return Sign::Unknown;
        }
        let (lower, upper) = self.bounds(s);
        let mut out = Sign::Unknown;
        for b in lower {
            let sb = self.sign_at(&b.value, depth - 1);
            if sb.is_positive() || (b.strict && sb.is_nonnegative()) {
                out = out.meet(Sign::Positive);
            } else if sb.is_nonnegative() {
                out = out.meet(Sign::NonNegative);
            }
        }
        for b in upper {
            let sb = self.sign_at(&b.value, depth - 1);
            if sb.is_negative() || (b.strict && sb.is_nonpositive()) {
                out = out.meet(Sign::Negative);
            } else if sb.is_nonpositive() {
                out = out.meet(Sign::NonPositive);
            }
        }
        out
    }

    /// The sign of `f(a)`.
    fn function_sign(&self, f: Func, a: &Expr, depth: u32) -> Sign {
        let sa = || self.sign_at(a, depth);
        let half_pi = || Expr::Pi / Expr::int(2);
        match f {
            Func::Abs => {
                if sa().is_nonzero() {
                    Sign::Positive
                } else {
                    Sign::NonNegative
                }
            }
            Func::Exp => Sign::Positive,
            Func::Log => self.sign_at(&(a.clone() - Expr::one()), depth),
            Func::Asin | Func::Atan => sa(),
            Func::Acos => {
                if self
                    .sign_at(&(Expr::one() - a.clone()), depth)
                    .is_positive()
                {
                    Sign::Positive
                } else {
                    Sign::NonNegative
                }
            }
            Func::Sin => self.half_period_sign(a, Expr::zero(), Expr::Pi, depth),
            Func::Cos => {
                self.half_period_sign(&(a.clone() + half_pi()), Expr::zero(), Expr::Pi, depth)
            }
            Func::Tan => self.half_period_sign(a, Expr::zero(), half_pi(), depth),
        }
    }

    /// The sign of a function that is positive on `(lo, hi)` and negative on `(-hi, -lo)`
    /// (`sin` with `hi = pi`, `tan` with `hi = pi/2`), evaluated at `u`.
    fn half_period_sign(&self, u: &Expr, lo: Expr, hi: Expr, depth: u32) -> Sign {
        if depth == 0 {
            return Sign::Unknown;
        }
        let d = depth - 1;
        let above = self.sign_at(&(u.clone() - lo.clone()), d);
        let below = self.sign_at(&(hi.clone() - u.clone()), d);
        if above.is_positive() && below.is_positive() {
            return Sign::Positive;
        }
        let neg_above = self.sign_at(&(u.clone() + hi), d);
        let neg_below = self.sign_at(&(lo - u.clone()), d);
        if neg_above.is_positive() && neg_below.is_positive() {
            return Sign::Negative;
        }
        Sign::Unknown
    }

    /// The sign of `e` from a fact `d REL 0`: `e = d + r` or `e = -d + r` with `r` of known sign.
    fn difference_sign(&self, e: &Expr, depth: u32) -> Sign {
        let mut out = Sign::Unknown;
        for (d, r) in self.relations() {
            let sd = match r {
                Rel::Gt => Sign::Positive,
                Rel::Ge => Sign::NonNegative,
                Rel::Eq => Sign::Zero,
                _ => continue,
            };
            if d.is_constant() {
                continue;
            }
            let plus = self.structural_sign(&(e.clone() - d.clone()), depth);
            out = out.meet(sd.plus(plus));
            let minus = self.structural_sign(&(e.clone() + d.clone()), depth);
            out = out.meet(sd.negate().plus(minus));
            if matches!(out, Sign::Positive | Sign::Negative) {
                return out;
            }
        }
        out
    }

    /// Whether `f` follows from the facts: `Some(true)` if provably true, `Some(false)` if
    /// provably false, `None` when unknown.
    pub fn implies(&self, f: &Formula) -> Option<bool> {
        match f {
            Formula::True => Some(true),
            Formula::False => Some(false),
            Formula::Rel(a, r, b) => {
                if self.facts.contains(f) {
                    return Some(true);
                }
                let s = self.sign(&(a.clone() - b.clone()));
                let bits = s.bits();
                let (yes, no) = match r {
                    Rel::Lt => (NEG, ZERO | POS),
                    Rel::Le => (NEG | ZERO, POS),
                    Rel::Eq => (ZERO, NEG | POS),
                    Rel::Ne => (NEG | POS, ZERO),
                    Rel::Ge => (ZERO | POS, NEG),
                    Rel::Gt => (POS, NEG | ZERO),
                };
                if s == Sign::Unknown {
                    None
                } else if bits & !yes == 0 {
                    Some(true)
                } else if bits & !no == 0 {
                    Some(false)
                } else {
                    None
                }
            }
            Formula::And(ps) => {
                let mut all = Some(true);
                for p in ps {
                    match self.implies(p) {
                        Some(false) => return Some(false),
                        Some(true) => {}
                        None => all = None,
                    }
                }
                all
            }
            Formula::Or(ps) => {
                let mut any = Some(false);
                for p in ps {
                    match self.implies(p) {
                        Some(true) => return Some(true),
                        Some(false) => {}
                        None => any = None,
                    }
                }
                any
            }
            Formula::Not(p) => self.implies(p).map(|b| !b),
        }
    }

    /// Best-effort consistency: `false` when the facts provably contradict each other
    /// (`x > 0, x < 0`; `x > 3, x < 1`; a fact that is `false`); `true` otherwise.
    pub fn is_consistent(&self) -> bool {
        for (i, f) in self.facts.iter().enumerate() {
            if *f == Formula::False {
                return false;
            }
            let others = Assumptions {
                facts: self
                    .facts
                    .iter()
                    .enumerate()
                    .filter(|(j, _)| *j != i)
                    .map(|(_, g)| g.clone())
                    .collect(),
            };
            if others.implies(f) == Some(false) {
                return false;
            }
        }
        for s in self.facts.iter().flat_map(Formula::free_symbols) {
            let iv = self.symbol_interval(&s, DEPTH);
            if iv.lo > iv.hi {
                return false;
            }
        }
        true
    }
}
