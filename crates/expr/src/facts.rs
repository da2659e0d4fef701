//! The sign engine behind [`crate::Assumptions`]: facts preprocessed once, then one
//! bottom-up pass per question.
//!
//! [`Facts::new`] flattens the facts into relations `d REL 0`, solves the linear ones for each
//! symbol (bounds `s > e`, `s <= e`, ...), and propagates to a fixed point (at most [`ROUNDS`]
//! rounds) a sign set and an interval enclosure per symbol, and a sign set per term of every
//! relation. [`Facts::info`] then answers for an expression in one pass over its tree: every
//! node gets (once) its set of possible signs and an interval enclosure from its children's,
//! refined by the interval's sign, the difference rule (at sums) and exact surd signs. Derived
//! questions (`sin(u) > 0` needs `pi - u > 0`) start a pass over a small new expression, nested
//! at most [`DEPTH`] deep.
//!
//! Sign sets are bit sets `NEG | ZERO | POS`; every set computed is sound: at every point
//! satisfying the facts where the expression is defined, its sign is in the set. The empty set
//! thus means that no such point exists (the facts contradict each other, or the expression is
//! nowhere defined under them); public answers report it as `Unknown`.

use crate::assume::{ALL, NEG, POS, ZERO};
use crate::expr::{Expr, Func};
use crate::formula::{Formula, Rel};
use crate::interval::Interval;
use crate::number::Rational;
use num_traits::{One, Signed, Zero};
use std::cmp::Ordering;
use std::collections::{BTreeSet, HashMap};
use std::sync::{Mutex, MutexGuard, PoisonError};

mod bits;
mod prep;

use bits::{
    interval_bits, is_exact, power_bits, quadratic_surd_sign, rational_bits, refine, unit_part,
};
pub(crate) use bits::{neg_bits, plus_bits, times_bits};
pub(crate) use prep::difference;
use prep::{bounds, relations, Bound};

/// How deep derived sign questions (function arguments shifted by constants) nest.
pub const DEPTH: u32 = 3;

/// The most rounds of bound propagation between symbols.
const ROUNDS: usize = 8;

/// The most trigonometric signs remembered per set of facts.
const MEMO: usize = 4096;

/// The enclosure of a symbol without any bound.
pub(crate) const EVERYTHING: Interval = Interval {
    lo: f64::NEG_INFINITY,
    hi: f64::INFINITY,
};

/// What is known of one symbol.
#[derive(Debug)]
struct Symbol {
    /// Lower bounds from facts linear in the symbol.
    lower: Vec<Bound>,
    /// Upper bounds.
    upper: Vec<Bound>,
    /// Its possible signs.
    bits: u8,
    /// An enclosure (`lo > hi`: the facts contradict each other).
    iv: Interval,
}

/// A term `coef * rest` of a relation.
#[derive(Debug)]
struct Term {
    /// The rational coefficient (nonzero).
    coef: Rational,
    /// `-coef`.
    neg: Rational,
    /// The rest (`1` for the constant term).
    rest: Expr,
    /// The possible signs of `rest`.
    rest_bits: u8,
}

/// A fact `d > 0`, `d >= 0` or `d = 0` with `d` not constant, as its terms.
#[derive(Debug)]
struct Relation {
    /// The possible signs of `d`.
    bits: u8,
    /// The terms of `d`.
    terms: Vec<Term>,
}

/// The rest of a term `c * rest` of an expression being decided, borrowed.
#[derive(Clone, Copy)]
enum Rest<'a> {
    /// The term is a number.
    One,
    /// The term is `c * x` (or `x`).
    Whole(&'a Expr),
    /// The term is `c * x1 * x2 * ...`.
    Factors(&'a [Expr]),
}

impl Rest<'_> {
    /// Whether this is the expression `r`.
    fn is(self, r: &Expr) -> bool {
        match self {
            Rest::One => r.is_one(),
            Rest::Whole(x) => x == r,
            Rest::Factors(fs) => matches!(r, Expr::Mul(gs) if gs.as_slice() == fs),
        }
    }
}

/// A term split as `coefficient * rest` without copying (`None`: the coefficient is 1).
fn split_term(t: &Expr) -> (Option<&Rational>, Rest<'_>) {
    match t {
        Expr::Num(q) => (Some(q), Rest::One),
        Expr::Mul(fs) => match fs.split_first() {
            Some((Expr::Num(q), rest)) if rest.len() == 1 => (Some(q), Rest::Whole(&rest[0])),
            Some((Expr::Num(q), rest)) => (Some(q), Rest::Factors(rest)),
            _ => (None, Rest::Whole(t)),
        },
        t => (None, Rest::Whole(t)),
    }
}

/// What one pass knows of a subexpression.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Info {
    /// Its possible signs.
    pub bits: u8,
    /// An enclosure of its values, where it is defined.
    pub iv: Option<Interval>,
    /// Whether it is free of symbols.
    constant: bool,
}

/// The facts of an [`crate::Assumptions`] value, preprocessed for sign questions.
#[derive(Debug)]
pub(crate) struct Facts {
    /// The facts this was built from.
    pub snapshot: Vec<Formula>,
    /// The symbols, by name.
    index: HashMap<String, usize>,
    /// What is known of each symbol.
    symbols: Vec<Symbol>,
    /// The relations usable by the difference rule.
    relations: Vec<Relation>,
    /// Whether propagation found the facts contradictory.
    pub contradictory: bool,
    /// Signs of `sin`, `cos`, `tan` of arguments already decided, by nesting level.
    memo: Mutex<HashMap<(Func, Expr, u32), u8>>,
}

impl Facts {
    /// Preprocess `facts`.
    pub fn new(facts: &[Formula]) -> Facts {
        let rels = relations(facts);
        let names: BTreeSet<String> = rels.iter().flat_map(|(d, _)| d.free_symbols()).collect();
        let mut index = HashMap::new();
        let mut symbols = Vec::new();
        for name in names {
            let (lower, upper) = bounds(&name, &rels);
            if lower.is_empty() && upper.is_empty() {
                continue;
            }
            index.insert(name, symbols.len());
            symbols.push(Symbol {
                lower,
                upper,
                bits: ALL,
                iv: EVERYTHING,
            });
        }
        let relations = rels
            .into_iter()
            .filter_map(|(d, r)| {
                let bits = match r {
                    Rel::Gt => POS,
                    Rel::Ge => ZERO | POS,
                    Rel::Eq => ZERO,
                    _ => return None,
                };
                if d.is_constant() {
                    return None;
                }
                let terms = match d {
                    Expr::Add(ts) => ts,
                    t => vec![t],
                };
                let terms = terms
                    .into_iter()
                    .map(|t| {
                        let (coef, rest) = t.split_coefficient();
                        Term {
                            neg: -coef.clone(),
                            coef,
                            rest_bits: if rest.is_one() { POS } else { ALL },
                            rest,
                        }
                    })
                    .collect();
                Some(Relation { bits, terms })
            })
            .collect();
        let mut out = Facts {
            snapshot: facts.to_vec(),
            index,
            symbols,
            relations,
            contradictory: false,
            memo: Default::default(),
        };
        out.propagate();
        out
    }

    /// Tighten the symbols' signs and enclosures and the relations' term signs until nothing
    /// changes (at most [`ROUNDS`] rounds). Every value stored is sound at every step.
    fn propagate(&mut self) {
        for _ in 0..ROUNDS {
            let mut changed = false;
            for i in 0..self.symbols.len() {
                let sym = &self.symbols[i];
                let (mut bits, mut iv) = (sym.bits, sym.iv);
                for b in &sym.lower {
                    let v = self.info(&b.value, DEPTH);
                    bits &= bound_signs(v.bits, b.strict, true);
                    if let Some(x) = v.iv {
                        iv.lo = iv.lo.max(x.lo);
                    }
                }
                for b in &sym.upper {
                    let v = self.info(&b.value, DEPTH);
                    bits &= bound_signs(v.bits, b.strict, false);
                    if let Some(x) = v.iv {
                        iv.hi = iv.hi.min(x.hi);
                    }
                }
                if iv.lo > iv.hi || iv.lo.is_nan() || iv.hi.is_nan() {
                    self.contradictory = true;
                } else {
                    bits &= interval_bits(&iv);
                    if let Some(r) = refine(Some(iv), bits) {
                        iv = r;
                    }
                }
                if bits == 0 {
                    self.contradictory = true;
                }
                let sym = &mut self.symbols[i];
                if bits != sym.bits || iv.lo != sym.iv.lo || iv.hi != sym.iv.hi {
                    changed = true;
                    sym.bits = bits;
                    sym.iv = iv;
                }
            }
            for i in 0..self.relations.len() {
                for j in 0..self.relations[i].terms.len() {
                    let t = &self.relations[i].terms[j];
                    if is_exact(t.rest_bits) {
                        continue;
                    }
                    let bits = t.rest_bits & self.info(&t.rest, DEPTH).bits;
                    if bits != t.rest_bits {
                        changed = true;
                        self.relations[i].terms[j].rest_bits = bits;
                    }
                }
            }
            // Signs remembered in this round were decided with weaker facts.
            self.memo
                .get_mut()
                .unwrap_or_else(PoisonError::into_inner)
                .clear();
            if !changed || self.contradictory {
                break;
            }
        }
    }

    /// The enclosure of the symbol `s` (everything when unbounded).
    pub fn symbol_interval(&self, s: &str) -> Interval {
        match self.index.get(s) {
            Some(&i) => self.symbols[i].iv,
            None => EVERYTHING,
        }
    }

    /// The possible signs and an enclosure of `e`, nesting derived questions `level` deep.
    pub fn info(&self, e: &Expr, level: u32) -> Info {
        let mut constant = true;
        let (mut bits, iv) = match e {
            Expr::Num(q) => (rational_bits(q), Interval::of_rational(q)),
            Expr::Pi => (POS, Some(Interval::pi())),
            Expr::Sym(s) => {
                constant = false;
                match self.index.get(s) {
                    Some(&i) => {
                        let sym = &self.symbols[i];
                        (sym.bits, (sym.iv.lo <= sym.iv.hi).then_some(sym.iv))
                    }
                    None => (ALL, Some(EVERYTHING)),
                }
            }
            Expr::Add(ts) => {
                let infos: Vec<Info> = ts.iter().map(|t| self.info(t, level)).collect();
                let mut bits = ZERO;
                let mut iv = Interval::point(0.0);
                for i in &infos {
                    bits = plus_bits(bits, i.bits);
                    iv = match (iv, i.iv) {
                        (Some(a), Some(b)) => a.add(&b),
                        _ => None,
                    };
                    constant &= i.constant;
                }
                if !constant && !is_exact(bits) {
                    bits &= self.difference_bits(ts, &infos);
                }
                (bits, iv)
            }
            Expr::Mul(fs) => {
                let mut bits = POS;
                let mut iv = Interval::point(1.0);
                for f in fs {
                    let i = self.info(f, level);
                    bits = times_bits(bits, i.bits);
                    iv = match (iv, i.iv) {
                        (Some(a), Some(b)) => a.mul(&b),
                        _ => None,
                    };
                    constant &= i.constant;
                }
                (bits, iv)
            }
            Expr::Pow(b, x) => {
                let base = self.info(b, level);
                constant = base.constant;
                match x.as_rational() {
                    Some(r) => (
                        power_bits(base.bits, r),
                        base.iv.and_then(|v| v.pow_rational(r)),
                    ),
                    None => {
                        let exp = self.info(x, level);
                        constant &= exp.constant;
                        let iv = match (base.iv, exp.iv) {
                            (Some(bv), Some(xv)) if bv.lo > 0.0 => {
                                bv.log().and_then(|l| xv.mul(&l)).and_then(|p| p.exp())
                            }
                            _ => None,
                        };
                        (if base.bits == POS { POS } else { ALL }, iv)
                    }
                }
            }
            Expr::Func(f, a) => {
                let arg = self.info(a, level);
                constant = arg.constant;
                let iv = arg.iv.and_then(|x| match f {
                    Func::Abs => Some(x.abs()),
                    Func::Sin => x.sin(),
                    Func::Cos => x.cos(),
                    Func::Tan => x.tan(),
                    // Defined on [-1, 1] only: the enclosure of the defined part (an
                    // argument enclosed in [0, 1 + ulp] still gives acos >= 0, <= pi/2).
                    Func::Asin => unit_part(x).and_then(|u| u.asin()),
                    Func::Acos => unit_part(x).and_then(|u| u.acos()),
                    Func::Atan => x.atan(),
                    Func::Exp => x.exp(),
                    Func::Log => x.log(),
                });
                (self.function_bits(*f, a, &arg, level), iv)
            }
            Expr::Piecewise(bs) => {
                constant = false;
                self.piecewise(bs, level)
            }
            Expr::Root { .. } => {
                // Possibly -infinity (no such root): all signs, unless the verified enclosure
                // under the symbols' intervals says more.
                constant = e.is_constant();
                let env = |name: &str| Some(self.symbol_interval(name));
                (ALL, e.eval_interval(&env))
            }
        };
        if let Some(v) = &iv {
            bits &= interval_bits(v);
        }
        if !is_exact(bits) && constant {
            if let Some(exact) = quadratic_surd_sign(e) {
                bits &= exact;
            }
        }
        Info {
            bits,
            iv: refine(iv, bits),
            constant,
        }
    }

    /// A piecewise expression: some branch applies, so the union of the branches' signs; the
    /// hull of the enclosures of the branches that may apply.
    fn piecewise(&self, bs: &[(Expr, Formula)], level: u32) -> (u8, Option<Interval>) {
        let env = |name: &str| Some(self.symbol_interval(name));
        let mut bits = 0;
        let mut acc: Option<Interval> = None;
        let mut enclosed = true;
        let mut closed = false;
        for (v, c) in bs {
            let i = self.info(v, level);
            bits |= i.bits;
            if !enclosed || closed {
                continue;
            }
            match c.eval_interval(&env) {
                Some(false) => {}
                decided => match i.iv {
                    Some(x) => {
                        acc = Some(acc.map_or(x, |a| a.hull(&x)));
                        closed = decided == Some(true);
                    }
                    None => enclosed = false,
                },
            }
        }
        let bits = if bits == 0 { ALL } else { bits };
        (bits, acc.filter(|_| enclosed && closed))
    }

    /// The possible signs of `f(a)`, where `arg` is what is known of `a`.
    fn function_bits(&self, f: Func, a: &Expr, arg: &Info, level: u32) -> u8 {
        match f {
            Func::Abs => {
                if arg.bits & ZERO == 0 {
                    POS
                } else {
                    ZERO | POS
                }
            }
            Func::Exp => POS,
            Func::Log => {
                // log(a) has the sign of a - 1.
                let quick = arg
                    .iv
                    .and_then(|x| x.sub(&Interval { lo: 1.0, hi: 1.0 }))
                    .map_or(ALL, |x| interval_bits(&x));
                if is_exact(quick) {
                    quick
                } else {
                    quick & self.derived(&(a.clone() - Expr::one()), level)
                }
            }
            Func::Asin | Func::Atan => arg.bits,
            Func::Acos => {
                if self.derived(&(Expr::one() - a.clone()), level) == POS {
                    POS
                } else {
                    ZERO | POS
                }
            }
            Func::Sin | Func::Cos | Func::Tan => {
                if level == 0 {
                    return ALL;
                }
                let key = (f, a.clone(), level);
                if let Some(&b) = self.lock_memo().get(&key) {
                    return b;
                }
                let b = self.half_period_bits(f, a, arg, level);
                let mut memo = self.lock_memo();
                if memo.len() >= MEMO {
                    memo.clear();
                }
                memo.insert(key, b);
                b
            }
        }
    }

    /// The memo of trigonometric signs.
    fn lock_memo(&self) -> MutexGuard<'_, HashMap<(Func, Expr, u32), u8>> {
        self.memo.lock().unwrap_or_else(PoisonError::into_inner)
    }

    /// The possible signs of a derived expression, one level down.
    fn derived(&self, e: &Expr, level: u32) -> u8 {
        if level == 0 {
            ALL
        } else {
            self.info(e, level - 1).bits
        }
    }

    /// The possible signs of `sign * a + k*pi`, from the enclosure of `a` where it decides,
    /// else by a derived question.
    fn shifted_bits(&self, a: &Expr, arg: &Info, sign: i64, k: Rational, level: u32) -> u8 {
        let quick = arg.iv.and_then(|x| {
            let x = if sign < 0 { x.neg() } else { x };
            let kpi = Interval::pi().mul(&Interval::of_rational(&k)?)?;
            x.add(&kpi)
        });
        if let Some(q) = quick {
            let b = interval_bits(&q);
            if is_exact(b) {
                return b;
            }
        }
        if k.is_zero() {
            return if sign < 0 {
                neg_bits(arg.bits)
            } else {
                arg.bits
            };
        }
        let e = Expr::int(sign) * a.clone() + Expr::pi_times(k);
        self.derived(&e, level)
    }

    /// The sign of `sin`, `cos` or `tan` at `a`: with `u = a` (`u = a + pi/2` for `cos`), the
    /// function is positive for `0 < u < hi` and negative for `-hi < u < 0` (`hi = pi`, or
    /// `pi/2` for `tan`).
    fn half_period_bits(&self, f: Func, a: &Expr, arg: &Info, level: u32) -> u8 {
        let half = Rational::new(1.into(), 2.into());
        let (shift, hi) = match f {
            Func::Cos => (half, Rational::one()),
            Func::Tan => (Rational::zero(), half),
            _ => (Rational::zero(), Rational::one()),
        };
        let u = self.shifted_bits(a, arg, 1, shift.clone(), level);
        if u == POS && self.shifted_bits(a, arg, -1, &hi - &shift, level) == POS {
            POS
        } else if u == NEG && self.shifted_bits(a, arg, 1, &shift + &hi, level) == POS {
            NEG
        } else {
            ALL
        }
    }

    /// The sign of the sum of `ts` (of which `infos` are known) from a fact `d REL 0`:
    /// `e = d + (e - d)` and `e = -d + (e + d)`, with `e -+ d` decided termwise.
    fn difference_bits(&self, ts: &[Expr], infos: &[Info]) -> u8 {
        let one = Rational::one();
        let terms: Vec<(&Rational, Rest, u8, u8)> = ts
            .iter()
            .zip(infos)
            .map(|(t, i)| {
                let (c, rest) = split_term(t);
                let c = c.unwrap_or(&one);
                let rest_bits = if c.is_negative() {
                    neg_bits(i.bits)
                } else {
                    i.bits
                };
                (c, rest, i.bits, rest_bits)
            })
            .collect();
        let mut out = ALL;
        let mut matched: Vec<Option<usize>> = vec![None; terms.len()];
        for rel in &self.relations {
            let mut shared = false;
            for (k, (_, rest, _, _)) in terms.iter().enumerate() {
                matched[k] = rel.terms.iter().position(|t| rest.is(&t.rest));
                shared |= matched[k].is_some() && !matches!(rest, Rest::One);
            }
            if !shared {
                continue;
            }
            for minus in [true, false] {
                // The sign of e - d (minus) or e + d.
                let mut acc = ZERO;
                let mut used = 0usize;
                for (k, &(c, _, term_bits, rest_bits)) in terms.iter().enumerate() {
                    let part = match matched[k] {
                        Some(j) => {
                            used += 1;
                            let t = &rel.terms[j];
                            let other = if minus { &t.coef } else { &t.neg };
                            let c_bits = match c.cmp(other) {
                                Ordering::Greater => POS,
                                Ordering::Less => NEG,
                                Ordering::Equal => ZERO,
                            };
                            times_bits(c_bits, rest_bits & t.rest_bits)
                        }
                        None => term_bits,
                    };
                    acc = plus_bits(acc, part);
                    if acc == ALL {
                        break;
                    }
                }
                if acc != ALL && used < rel.terms.len() {
                    for (j, t) in rel.terms.iter().enumerate() {
                        if matched.contains(&Some(j)) {
                            continue;
                        }
                        let c = rational_bits(if minus { &t.neg } else { &t.coef });
                        acc = plus_bits(acc, times_bits(c, t.rest_bits));
                        if acc == ALL {
                            break;
                        }
                    }
                }
                let d = if minus { rel.bits } else { neg_bits(rel.bits) };
                out &= plus_bits(d, acc);
            }
            if matches!(out, POS | NEG) || out == 0 {
                return out;
            }
        }
        out
    }
}

/// The signs a symbol may have under the bound `sym > v` (`lower`; `>=` unless `strict`) or
/// `sym < v` (`<=`), given the signs `v_bits` the bound's value may have: above a value that
/// is never negative is never negative, and positive when the value is never zero or the bound
/// is strict (likewise below, with the signs swapped).
fn bound_signs(v_bits: u8, strict: bool, lower: bool) -> u8 {
    let (beyond, within) = if lower { (NEG, POS) } else { (POS, NEG) };
    if v_bits & beyond != 0 {
        ALL
    } else if strict || v_bits & ZERO == 0 {
        within
    } else {
        within | ZERO
    }
}
