//! Emitting the Rust text: formulas as `&&`/`||` chains with their `let` blocks, expressions
//! with the fewest parentheses Rust needs, `f64` literals that round-trip.

use super::affine::Range;
use super::fold::{f64_of, lit_ball};
use super::{EId, FId, Gen, SId};
use crate::cost::half;
use corners_expr::dag::{ENode, FNode};
use corners_expr::{Func, Rational, Rel};
use num_traits::{One, Signed, ToPrimitive, Zero};
use std::fmt::Write;

impl Gen {
    // ---- emission -------------------------------------------------------------------------

    fn lets(&self, ids: &[EId], indent: usize) -> String {
        let mut out = String::new();
        for &id in ids {
            let _ = write!(
                out,
                "let {}{} = {};\n{}",
                self.prefix,
                id,
                self.emit_def(id, indent),
                pad(indent)
            );
        }
        out
    }

    /// Wrap `body` in a block with the bindings `ids`, or return it as is.
    fn block(&self, ids: &[EId], body: String, indent: usize) -> String {
        if ids.is_empty() {
            return body;
        }
        format!(
            "({{\n{}{}{}\n{}}})",
            pad(indent + 1),
            self.lets(ids, indent + 1),
            body,
            pad(indent)
        )
    }

    /// The shared expressions bound before child `index` of scope `s` (on enclosures or balls,
    /// not the constant ones, which are literals there).
    fn bindings(&self, s: Option<SId>, index: usize) -> Vec<EId> {
        let mut ids = s
            .and_then(|s| self.at.get(&s))
            .and_then(|g| g.get(&index))
            .cloned()
            .unwrap_or_default();
        if self.mode.get() != Mode::Plain {
            ids.retain(|&id| self.folded(id).is_none() && !self.affine_inline(id));
        }
        ids
    }

    pub(super) fn emit_formula(&self, f: FId, indent: usize) -> String {
        let s = self.f_scope.get(&f).copied();
        match &self.dag.formula(f) {
            FNode::True if self.mode.get() == Mode::Tri => format!("{IV}Truth::of(true)"),
            FNode::False if self.mode.get() == Mode::Tri => format!("{IV}Truth::of(false)"),
            FNode::True => "true".to_string(),
            FNode::False => "false".to_string(),
            FNode::Rel(a, r, b) => {
                let inner = indent + usize::from(!self.bindings(s, 0).is_empty());
                let body = match self.mode.get() {
                    Mode::Plain => format!(
                        "{} {} {}",
                        self.emit_at(*a, inner, P::Cmp),
                        rel_op(*r),
                        self.emit_at(*b, inner, P::Cmp)
                    ),
                    Mode::Ball => match (self.exact_f64(*a), self.exact_f64(*b)) {
                        // Two exact values (inputs, exact numbers): the `f64` comparison is
                        // the exact one (as is a NaN's, which the intervals would also give).
                        (Some(x), Some(y)) => format!("{x} {} {y}", rel_op(*r)),
                        (Some(x), None) if self.bounds(*b).is_some() => {
                            self.exact_against(&x, *r, self.bounds(*b).unwrap_or_default())
                        }
                        (None, Some(y)) if self.bounds(*a).is_some() => {
                            self.exact_against(&y, r.flip(), self.bounds(*a).unwrap_or_default())
                        }
                        (x, y) => match self
                            .affine_rel(*a, *r, *b)
                            .or_else(|| self.sign_rel(*a, *r, *b, inner))
                        {
                            // A difference affine in the inputs: the sign of one ball; a
                            // product against 0: the signs of its factors.
                            Some(atom) => atom,
                            None => match (x, y) {
                                (Some(x), None) => format!(
                                    "{IV}ball::{}({IV}ball::Ball::exact({x}), {})?",
                                    rel_name(*r),
                                    bare(self.emit_at(*b, inner, P::Lowest))
                                ),
                                (None, Some(y)) => format!(
                                    "{IV}ball::{}({}, {IV}ball::Ball::exact({y}))?",
                                    rel_name(*r),
                                    bare(self.emit_at(*a, inner, P::Lowest))
                                ),
                                _ => format!(
                                    "{IV}ball::{}({}, {})?",
                                    rel_name(*r),
                                    bare(self.emit_at(*a, inner, P::Lowest)),
                                    bare(self.emit_at(*b, inner, P::Lowest))
                                ),
                            },
                        },
                    },
                    mode => format!(
                        "{IV}{}({}, {}){}",
                        rel_name(*r),
                        bare(self.emit_at(*a, inner, P::Lowest)),
                        bare(self.emit_at(*b, inner, P::Lowest)),
                        if mode == Mode::May { ".may" } else { "" }
                    ),
                };
                self.block(&self.bindings(s, 0), body, indent)
            }
            FNode::Not(p) => {
                // "May be false" needs the operand's "must be true": a three-valued operand.
                let may = self.mode.get() == Mode::May;
                let inner = if may {
                    self.with_mode(Mode::Tri, || self.emit_formula(*p, indent))
                } else {
                    self.emit_formula(*p, indent)
                };
                let wrapped = inner.starts_with('(') && is_wrapped(&inner);
                let body = match (may, wrapped) {
                    (true, true) => format!("!{inner}.must"),
                    (true, false) => format!("!({inner}).must"),
                    (false, true) => format!("!{inner}"),
                    (false, false) => format!("!({inner})"),
                };
                self.block(&self.bindings(s, 0), body, indent)
            }
            FNode::And(ps) | FNode::Or(ps) => {
                let and = matches!(self.dag.formula(f), FNode::And(_));
                let op = match (self.mode.get(), and) {
                    (Mode::Tri, true) => "&",
                    (Mode::Tri, false) => "|",
                    (_, true) => "&&",
                    (_, false) => "||",
                };
                self.emit_seq(s, ps, op, 0, indent)
            }
        }
    }

    fn emit_seq(&self, s: Option<SId>, ps: &[FId], op: &str, from: usize, indent: usize) -> String {
        let lets = self.bindings(s, from);
        let inner = indent + usize::from(!lets.is_empty());
        let mut parts = Vec::new();
        let mut i = from;
        while i < ps.len() {
            if i > from && !self.bindings(s, i).is_empty() {
                parts.push(self.emit_seq(s, ps, op, i, inner));
                break;
            }
            let child = self.emit_formula(ps[i], inner);
            let needs_parens = matches!(self.dag.formula(ps[i]), FNode::And(_) | FNode::Or(_))
                && !is_wrapped(&child);
            parts.push(if needs_parens {
                format!("({child})")
            } else {
                child
            });
            i += 1;
        }
        let sep = format!("\n{}{} ", pad(inner), op);
        let body = parts.join(&sep);
        if lets.is_empty() {
            if from > 0 {
                format!("({body})")
            } else {
                body
            }
        } else {
            self.block(&lets, body, indent)
        }
    }

    /// The definition of the shared expression `id` (its children may be shared references).
    fn emit_def(&self, id: EId, indent: usize) -> String {
        bare(self.emit_node(id, indent, P::Lowest))
    }

    fn emit_at(&self, e: EId, indent: usize, min: P) -> String {
        if self.shared[e] && self.folded(e).is_none() && !self.affine_inline(e) {
            return format!("{}{}", self.prefix, e);
        }
        self.emit_node(e, indent, min)
    }

    /// `e` as a Rust expression, parenthesised when it binds looser than `min`.
    fn emit_node(&self, e: EId, indent: usize, min: P) -> String {
        // (On enclosures a number keeps its literal, which says whether it is exact.)
        if !(self.interval() && matches!(self.dag.expr(e), ENode::Num(_))) {
            if let Some(lit) = self.folded(e) {
                return lit;
            }
        }
        if self.affine_inline(e) {
            if let Some(b) = self.affine_ball(e) {
                return b;
            }
        }
        let (text, prec) = match &self.dag.expr(e) {
            ENode::Num(q) if self.interval() => (lit_iv(q), P::Atom),
            ENode::Pi if self.interval() => (
                format!("{IV}Enclosure::constant(core::f64::consts::PI)"),
                P::Atom,
            ),
            ENode::Num(q) => {
                let v = q.to_f64().unwrap_or(f64::NAN);
                let t = f64_lit(v, min == P::Method);
                let p = if t.starts_with('-') { P::Neg } else { P::Atom };
                (t, p)
            }
            ENode::Pi => ("core::f64::consts::PI".to_string(), P::Atom),
            ENode::Sym(s) if self.mode.get() == Mode::Ball => {
                (format!("{IV}ball::Ball::exact({})", self.ident(s)), P::Atom)
            }
            ENode::Sym(s) => (self.ident(s), P::Atom),
            ENode::Add(ts) if self.mode.get() == Mode::Ball => (self.sum_ball(ts, indent), P::Sum),
            ENode::Mul(fs) if self.mode.get() == Mode::Ball => {
                match self.product_ball(fs, indent) {
                    (neg, body, true) => {
                        let sign = if neg { "-" } else { "" };
                        (format!("{IV}ball::Ball::exact({sign}{body})"), P::Atom)
                    }
                    (true, body, false) => (format!("-{body}"), P::Product),
                    (false, body, false) => (body, P::Product),
                }
            }
            ENode::Add(ts) => {
                let mut out = String::new();
                let first_is_nonzero_num =
                    matches!(&self.dag.expr(ts[0]), ENode::Num(q) if !q.is_zero());
                if self.zero_sign[e] && !first_is_nonzero_num && self.mode.get() == Mode::Plain {
                    out.push_str("0.0");
                }
                for &t in ts {
                    let (neg, body) = self.term(t, indent);
                    if out.is_empty() {
                        if neg {
                            out.push('-');
                        }
                        out.push_str(&body);
                    } else {
                        out.push_str(if neg { " - " } else { " + " });
                        out.push_str(&body);
                    }
                }
                (out, P::Sum)
            }
            ENode::Mul(fs) => {
                let (neg, body) = self.product(fs, indent);
                if neg {
                    (format!("-{body}"), P::Product)
                } else {
                    (body, P::Product)
                }
            }
            ENode::Pow(b, x) => (self.power(*b, *x, indent), P::Atom),
            ENode::Func(f, a) => {
                let arg = self.emit_at(*a, indent, P::Method);
                // f64's method names are the spec language's, but for the natural logarithm.
                let m = match f {
                    Func::Log => "ln",
                    f => f.name(),
                };
                (format!("{arg}.{m}()"), P::Atom)
            }
            ENode::Piecewise(bs) if self.interval() => {
                (self.piecewise_iv(e, bs, 0, indent), P::Atom)
            }
            ENode::Piecewise(bs) => (
                self.piecewise(e, bs, indent, &|v, ind| self.emit_at(v, ind, P::Lowest)),
                P::Atom,
            ),
            ENode::Root(cs, _) if self.mode.get() == Mode::Ball => {
                let cs: Vec<String> = cs
                    .iter()
                    .map(|&c| bare(self.emit_at(c, indent, P::Lowest)))
                    .collect();
                (format!("{IV}ball::unknown(&[{}])", cs.join(", ")), P::Atom)
            }
            ENode::Root(cs, index) if self.interval() => {
                let cs: Vec<String> = cs
                    .iter()
                    .map(|&c| bare(self.emit_at(c, indent, P::Lowest)))
                    .collect();
                (
                    format!(
                        "{IV}root_enclosure(&[{}], {index}, corners_roots::sign_change_roots)",
                        cs.join(", ")
                    ),
                    P::Atom,
                )
            }
            ENode::Root(cs, index) => {
                let cs: Vec<String> = cs
                    .iter()
                    .map(|&c| self.emit_at(c, indent, P::Lowest))
                    .collect();
                (
                    format!(
                        "corners_roots::sign_change_root(&[{}], {index})",
                        cs.join(", ")
                    ),
                    P::Atom,
                )
            }
        };
        if prec < min {
            format!("({text})")
        } else {
            text
        }
    }

    /// A term of a sum as (negated?, magnitude): `-k * r` is printed `- k * r` (exact in IEEE).
    fn term(&self, t: EId, indent: usize) -> (bool, String) {
        if let Some(lit) = self.folded(t) {
            return (false, lit);
        }
        if !self.shared[t] {
            if let ENode::Mul(fs) = &self.dag.expr(t) {
                let (neg, body) = self.product(fs, indent);
                return (neg, body);
            }
            if let ENode::Num(q) = &self.dag.expr(t) {
                if q.is_negative() {
                    return (true, self.lit(&-q));
                }
            }
        }
        (false, self.emit_at(t, indent, P::Product))
    }

    /// A product as (negated?, magnitude), factors left to right as `eval` multiplies them.
    fn product(&self, fs: &[EId], indent: usize) -> (bool, String) {
        let (neg, m, rest) = self.leading_sign(fs);
        let mut parts: Vec<String> = m.iter().map(|m| self.lit(m)).collect();
        let skipped = fs.len() - rest.len();
        for (i, &f) in rest.iter().enumerate() {
            // Left-associative `*`: a later factor that is itself a product needs parentheses.
            let min = if i + skipped == 0 { P::Product } else { P::Neg };
            parts.push(self.emit_at(f, indent, min));
        }
        if parts.is_empty() {
            parts.push(self.lit(&Rational::one()));
        }
        (neg, parts.join(" * "))
    }

    /// A product's leading negative number as its sign: (negated?, the magnitude unless 1,
    /// the other factors).
    fn leading_sign<'a>(&self, fs: &'a [EId]) -> (bool, Option<Rational>, &'a [EId]) {
        if let Some((&f, rest)) = fs.split_first() {
            if let ENode::Num(q) = self.dag.expr(f) {
                if q.is_negative() {
                    let m = -q;
                    return (true, (!m.is_one()).then_some(m), rest);
                }
            }
        }
        (false, None, fs)
    }

    fn power(&self, b: EId, x: EId, indent: usize) -> String {
        let base = self.emit_at(b, indent, P::Method);
        if self.mode.get() == Mode::Ball {
            // The same cases on balls (`corners_interval::ball::Ball`); odd roots have no rule.
            return match self.rational(x) {
                Some(q) if q.is_integer() => match q.to_integer().to_i32() {
                    Some(n) => format!("{base}.powi({n})"),
                    None => format!("{base}.powf({})", lit_ball(q)),
                },
                Some(q) if *q == half() => format!("{base}.sqrt()"),
                Some(q) if !q.denom().bit(0) => format!("{base}.powf({})", lit_ball(q)),
                Some(_) => format!("{base}.unknown()"),
                None => format!("{base}.powf({})", bare(self.emit_at(x, indent, P::Lowest))),
            };
        }
        if self.interval() {
            // The same cases on enclosures (the methods of `corners_interval::Enclosure`).
            return match self.rational(x) {
                Some(q) if q.is_integer() => match q.to_integer().to_i32() {
                    Some(n) => format!("{base}.powi({n})"),
                    None => format!("{base}.powf({})", lit_iv(q)),
                },
                Some(q) if *q == half() => format!("{base}.sqrt()"),
                Some(q) if !q.denom().bit(0) => format!("{base}.powf({})", lit_iv(q)),
                Some(q) => format!("{base}.odd_root({}, {})", lit_iv(q), q.numer().bit(0)),
                None => format!("{base}.powf({})", bare(self.emit_at(x, indent, P::Lowest))),
            };
        }
        match self.rational(x) {
            Some(q) if q.is_integer() => match q.to_integer().to_i32() {
                Some(n) => format!("{base}.powi({n})"),
                None => format!(
                    "{base}.powf({})",
                    f64_lit(q.to_f64().unwrap_or(f64::NAN), false)
                ),
            },
            Some(q) if *q == half() => format!("{base}.sqrt()"),
            Some(q) if !q.denom().bit(0) => {
                format!(
                    "{base}.powf({})",
                    f64_lit(q.to_f64().unwrap_or(f64::NAN), false)
                )
            }
            Some(q) => {
                // A real odd root, as `eval`: |b|^q, negated for a negative base and odd numerator.
                let e = f64_lit(q.to_f64().unwrap_or(f64::NAN), false);
                let operand = self.emit_at(b, indent, P::Cmp);
                let simple = self.shared[b] || matches!(self.dag.expr(b), ENode::Sym(_));
                if q.numer().bit(0) {
                    if simple {
                        format!("(if {operand} < 0.0 {{ -{base}.abs().powf({e}) }} else {{ {base}.abs().powf({e}) }})")
                    } else {
                        format!(
                            "({{ let b: f64 = {}; let v = b.abs().powf({e}); if b < 0.0 {{ -v }} else {{ v }} }})",
                            bare(operand.clone())
                        )
                    }
                } else {
                    format!("{base}.abs().powf({e})")
                }
            }
            None => format!("{base}.powf({})", bare(self.emit_at(x, indent, P::Lowest))),
        }
    }

    /// A piecewise expression as `if .. else if ..`, each branch's value `v` emitted by
    /// `value(v, indent)`.
    fn piecewise(
        &self,
        e: EId,
        bs: &[(EId, FId)],
        indent: usize,
        value: &dyn Fn(EId, usize) -> String,
    ) -> String {
        // Bindings placed at this piecewise's scope go before the `if` of their first branch.
        let p = self.p_scope.get(&e).copied();
        let mut out = String::new();
        let mut closes = 0;
        let mut total = false;
        for (i, (v, c)) in bs.iter().enumerate() {
            let lets = p.map(|p| {
                let mut ids = self.bindings(Some(p), 2 * i);
                ids.extend(self.bindings(Some(p), 2 * i + 1));
                ids.sort_unstable();
                ids
            });
            let lets = lets.unwrap_or_default();
            let ind = indent + closes + usize::from(i > 0);
            if i > 0 {
                out.push_str(" else ");
                if !lets.is_empty() {
                    let _ = write!(out, "{{\n{}", pad(ind));
                    closes += 1;
                }
            } else if !lets.is_empty() {
                let _ = write!(out, "{{\n{}", pad(ind));
                closes += 1;
            }
            if !lets.is_empty() {
                out.push_str(&self.lets(&lets, ind));
            }
            let cond = bare(self.emit_formula(*c, ind + 1));
            let value = match p.and_then(|_| self.v_scope.get(&(e, i))) {
                Some(&vs) => {
                    let ids = self.bindings(Some(vs), 0);
                    if ids.is_empty() {
                        value(*v, ind + 1)
                    } else {
                        let inner = value(*v, ind + 2);
                        format!(
                            "{{\n{}{}{}\n{}}}",
                            pad(ind + 2),
                            self.lets(&ids, ind + 2),
                            inner,
                            pad(ind + 1)
                        )
                    }
                }
                None => value(*v, ind + 1),
            };
            if matches!(self.dag.formula(*c), FNode::True) {
                // A catch-all branch: no test, and no NaN fallback after it.
                match (i, lets.is_empty()) {
                    (0, true) => out.push_str(&value),
                    (_, true) => {
                        let _ = write!(out, "{{ {} }}", bare(value));
                    }
                    (_, false) => out.push_str(&bare(value)),
                }
                total = true;
                break;
            }
            let _ = write!(out, "if {cond} {{ {} }}", bare(value));
        }
        if !total {
            if self.mode.get() == Mode::Ball {
                let _ = write!(out, " else {{ {IV}ball::Ball::UNKNOWN }}");
            } else {
                out.push_str(" else { f64::NAN }");
            }
        }
        for k in (0..closes).rev() {
            let _ = write!(out, "\n{}}}", pad(indent + k));
        }
        format!("({out})")
    }
}

impl Gen {
    /// Whether expressions are emitted on enclosures (`is_unsafe_conservative`).
    pub(super) fn interval(&self) -> bool {
        matches!(self.mode.get(), Mode::May | Mode::Tri)
    }

    /// `f` with the formula mode set to `mode`.
    pub(super) fn with_mode<T>(&self, mode: Mode, f: impl FnOnce() -> T) -> T {
        let old = self.mode.replace(mode);
        let out = f();
        self.mode.set(old);
        out
    }

    /// The `f64` of an exact value on balls (an argument or an exactly representable
    /// number), as a Rust expression; `None` for any other expression.
    fn exact_f64(&self, e: EId) -> Option<String> {
        match self.dag.expr(e) {
            ENode::Sym(s) if self.names.contains(s) => Some(self.ident(s)),
            ENode::Num(q) => match f64_of(q) {
                (v, true) => Some(f64_lit(v, false)),
                _ => None,
            },
            _ => None,
        }
    }

    /// A sum on balls: inputs and exact numbers as `f64` operands (`Ball + f64` drops the
    /// exact operand's radius terms), the first term a ball where the second is also exact.
    fn sum_ball(&self, ts: &[EId], indent: usize) -> String {
        if let Some(pushed) = self.sum_into_piecewise(ts, indent) {
            return pushed;
        }
        // The affine terms (constants, inputs and their multiples) as one ball, first.
        let (lead, ts) = match self.affine_terms(ts) {
            Some((b, rest)) => (Some(b), rest),
            None => (None, ts.to_vec()),
        };
        let terms: Vec<(bool, String, bool)> = ts
            .iter()
            .map(|&t| match self.dag.expr(t) {
                ENode::Num(q) if q.is_negative() && f64_of(q).1 => {
                    (true, f64_lit(f64_of(&-q).0, false), true)
                }
                ENode::Mul(_) | ENode::Pow(..) | ENode::Func(..) if self.folded(t).is_some() => {
                    (false, self.emit_at(t, indent, P::Product), false)
                }
                ENode::Mul(fs) if !self.shared[t] => self.product_ball(fs, indent),
                _ => match self.exact_f64(t) {
                    Some(x) => (false, x, true),
                    None => (false, self.emit_at(t, indent, P::Product), false),
                },
            })
            .collect();
        let mut out = lead.unwrap_or_default();
        for (i, (neg, body, exact)) in terms.iter().enumerate() {
            if i == 0 && out.is_empty() {
                let sign = if *neg { "-" } else { "" };
                if *exact && terms.get(1).is_some_and(|t| t.2) {
                    let _ = write!(out, "{IV}ball::Ball::exact({sign}{body})");
                } else {
                    let _ = write!(out, "{sign}{body}");
                }
            } else {
                let _ = write!(out, " {} {body}", if *neg { "-" } else { "+" });
            }
        }
        out
    }

    /// `A ± piecewise(v_i if c_i)` on balls, with `A` affine in the inputs (as `yo` in Eq. 6's
    /// `yo - g`), as `piecewise(A ± v_i if c_i)`: each branch whose `v_i` is affine becomes one
    /// affine ball (one error bound instead of the branch's, the difference's and its
    /// rounding), the others `A ± (v_i)`. `None` unless exactly one term is an unshared
    /// piecewise (or its unshared negation) and every other term is affine.
    fn sum_into_piecewise(&self, ts: &[EId], indent: usize) -> Option<String> {
        let mut found: Option<(usize, EId, bool)> = None;
        for (i, &t) in ts.iter().enumerate() {
            let (pw, neg) = match self.dag.expr(t) {
                ENode::Piecewise(_) => (t, false),
                ENode::Mul(fs) if fs.len() == 2 && !self.shared[t] => match self.dag.expr(fs[0]) {
                    ENode::Num(q) if q == &-Rational::one() => (fs[1], true),
                    _ => continue,
                },
                _ => continue,
            };
            // `-1 * yo` (as in `g - yo`) is an affine term, not the piecewise one.
            if !matches!(self.dag.expr(pw), ENode::Piecewise(_)) {
                continue;
            }
            if self.shared[pw] || self.folded(pw).is_some() || found.replace((i, pw, neg)).is_some()
            {
                return None;
            }
        }
        let (i, pw, neg) = found?;
        let ENode::Piecewise(bs) = self.dag.expr(pw) else {
            return None;
        };
        let others: Vec<EId> = ts
            .iter()
            .enumerate()
            .filter_map(|(k, &t)| (k != i).then_some(t))
            .collect();
        let mut rest = self.affine_form(*others.first()?)?;
        for &t in &others[1..] {
            rest = rest.add(&self.affine_form(t)?);
        }
        let k = Range::point(if neg {
            -Rational::one()
        } else {
            Rational::one()
        });
        let op = if neg { "-" } else { "+" };
        let value = |v: EId, ind: usize| -> String {
            let pushed = self
                .affine_form(v)
                .and_then(|f| self.form_ball(&rest.add(&f.scale(&k))));
            pushed.unwrap_or_else(|| {
                format!(
                    "{} {op} ({})",
                    self.sum_ball(&others, ind),
                    bare(self.emit_at(v, ind, P::Lowest))
                )
            })
        };
        Some(self.piecewise(pw, bs, indent, &value))
    }

    /// A product on balls as (negated?, magnitude, an exact `f64`?): exact factors as `f64`
    /// operands, the first factor a ball where the second is also exact.
    fn product_ball(&self, fs: &[EId], indent: usize) -> (bool, String, bool) {
        let (neg, m, rest) = self.leading_sign(fs);
        let mut parts: Vec<(String, bool)> = m
            .iter()
            .map(|m| match f64_of(m) {
                (v, true) => (f64_lit(v, false), true),
                _ => (lit_ball(m), false),
            })
            .collect();
        let skipped = fs.len() - rest.len();
        for (i, &f) in rest.iter().enumerate() {
            let min = if i + skipped == 0 { P::Product } else { P::Neg };
            parts.push(match self.exact_f64(f) {
                Some(x) => (x, true),
                None => (self.emit_at(f, indent, min), false),
            });
        }
        if parts.is_empty() {
            parts.push(("1e0".to_string(), true));
        }
        if parts.len() == 1 {
            let (body, exact) = parts.pop().unwrap_or_default();
            return (neg, body, exact);
        }
        if parts[0].1 && parts[1].1 {
            parts[0].0 = format!("{IV}ball::Ball::exact({})", parts[0].0);
        }
        let body: Vec<String> = parts.into_iter().map(|(p, _)| p).collect();
        (neg, body.join(" * "), false)
    }

    /// `f1 ... fN REL 0` (or `0 REL f1 ... fN`) on balls as the product of the factors'
    /// exact signs (`corners_interval::ball::sign`, "Products against zero"), compared with 0:
    /// no rounding of the product and no bound of its error. `None` unless one side is the
    /// number 0 and the other an unshared product of at least two factors that are not numbers.
    fn sign_rel(&self, a: EId, r: Rel, b: EId, indent: usize) -> Option<String> {
        let is_zero = |e: EId| matches!(self.dag.expr(e), ENode::Num(q) if q.is_zero());
        let (p, r) = if is_zero(b) {
            (a, r)
        } else if is_zero(a) {
            (b, r.flip())
        } else {
            return None;
        };
        let ENode::Mul(fs) = self.dag.expr(p) else {
            return None;
        };
        let numbers = fs
            .iter()
            .filter(|&&f| matches!(self.dag.expr(f), ENode::Num(_)))
            .count();
        if self.shared[p] || self.folded(p).is_some() || fs.len() - numbers < 2 {
            return None;
        }
        let mut parts = Vec::new();
        for &f in fs {
            match self.dag.expr(f) {
                ENode::Num(q) if q.is_negative() => parts.push("-1e0".to_string()),
                ENode::Num(q) if q.is_zero() => parts.push("0e0".to_string()),
                ENode::Num(_) => {}
                _ => parts.push(format!(
                    "{IV}ball::sign({})?",
                    bare(self.emit_at(f, indent, P::Lowest))
                )),
            }
        }
        Some(format!("{} {} 0e0", parts.join(" * "), rel_op(r)))
    }

    /// The bounds of a constant subexpression's enclosure (finite, defined), for comparing an
    /// exact value with it.
    fn bounds(&self, e: EId) -> Option<(f64, f64)> {
        let c = self.constant_enclosure(e)?;
        (!c.nan && c.lo.is_finite() && c.hi.is_finite() && c.lo <= c.hi).then_some((c.lo, c.hi))
    }

    /// `x REL c` for an exact `x` and a constant `c` in `[lo, hi]` (`corners_interval::ball`'s
    /// `below`, `at_most`, `equal`, negated for the complementary relations, which is exact
    /// where they decide).
    fn exact_against(&self, x: &str, r: Rel, (lo, hi): (f64, f64)) -> String {
        let (not, f) = match r {
            Rel::Lt => ("", "below"),
            Rel::Ge => ("!", "below"),
            Rel::Le => ("", "at_most"),
            Rel::Gt => ("!", "at_most"),
            Rel::Eq => ("", "equal"),
            Rel::Ne => ("!", "equal"),
        };
        format!(
            "{not}{IV}ball::{f}({x}, {}, {})?",
            f64_lit(lo, false),
            f64_lit(hi, false)
        )
    }

    /// A number in the current mode: an `f64` literal, or its enclosure.
    fn lit(&self, q: &Rational) -> String {
        match self.mode.get() {
            Mode::Plain => f64_lit(q.to_f64().unwrap_or(f64::NAN), false),
            Mode::Ball => lit_ball(q),
            Mode::May | Mode::Tri => lit_iv(q),
        }
    }

    /// The branches `from..` of a piecewise expression on enclosures: the first branch's value
    /// where its condition must hold, the later branches' where it cannot, the hull of both
    /// where it may (`corners_interval::pick`); no applicable branch is undefined.
    fn piecewise_iv(&self, e: EId, bs: &[(EId, FId)], from: usize, indent: usize) -> String {
        let Some(&(v, c)) = bs.get(from) else {
            return format!("{IV}Enclosure::UNDEFINED");
        };
        let p = self.p_scope.get(&e).copied();
        let mut lets = p.map_or_else(Vec::new, |p| {
            let mut ids = self.bindings(Some(p), 2 * from);
            ids.extend(self.bindings(Some(p), 2 * from + 1));
            ids
        });
        lets.sort_unstable();
        let value = match p.and_then(|_| self.v_scope.get(&(e, from))) {
            Some(&vs) if !self.bindings(Some(vs), 0).is_empty() => format!(
                "{{\n{}{}{}\n{}}}",
                pad(indent + 2),
                self.lets(&self.bindings(Some(vs), 0), indent + 2),
                bare(self.emit_at(v, indent + 2, P::Lowest)),
                pad(indent + 1)
            ),
            _ => bare(self.emit_at(v, indent + 1, P::Lowest)),
        };
        let body = if matches!(self.dag.formula(c), FNode::True) {
            value
        } else {
            let cond = self.with_mode(Mode::Tri, || bare(self.emit_formula(c, indent + 1)));
            let rest = bare(self.piecewise_iv(e, bs, from + 1, indent + 1));
            format!("{IV}pick({cond}, || {value}, || {rest})")
        };
        if lets.is_empty() {
            format!("({body})")
        } else {
            format!(
                "({{\n{}{}{}\n{}}})",
                pad(indent + 1),
                self.lets(&lets, indent + 1),
                body,
                pad(indent)
            )
        }
    }
}

/// The path of the embedded interval arithmetic in generated modules.
pub(super) const IV: &str = "corners_interval::";

/// How formulas are emitted: plain `bool`s, whether a formula on enclosures may hold (`bool`),
/// its three-valued truth (`corners_interval::Truth`: piecewise conditions, negations), or
/// plain `bool`s on balls, each atom decided or `None` (`?`, in `{name}_certified`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(super) enum Mode {
    Plain,
    May,
    Tri,
    Ball,
}

/// The enclosure of a rational constant: the point where the `f64` is exact, else every real
/// that rounds to it.
fn lit_iv(q: &Rational) -> String {
    let (v, exact) = f64_of(q);
    let f = if exact { "point" } else { "constant" };
    format!("{IV}Enclosure::{f}({})", f64_lit(v, false))
}

fn rel_name(r: Rel) -> &'static str {
    match r {
        Rel::Lt => "lt",
        Rel::Le => "le",
        Rel::Eq => "eq",
        Rel::Ne => "ne",
        Rel::Ge => "ge",
        Rel::Gt => "gt",
    }
}

/// Binding strengths of Rust expressions (higher binds tighter).
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord)]
enum P {
    Lowest,
    Cmp,
    Sum,
    Product,
    Neg,
    /// A method receiver: `x.sqrt()` (literals need a type suffix here).
    Method,
    Atom,
}

pub(super) fn pad(indent: usize) -> String {
    "    ".repeat(indent)
}

/// Whether `s` is one parenthesised group `( ... )`.
pub(super) fn is_wrapped(s: &str) -> bool {
    if !s.starts_with('(') || !s.ends_with(')') {
        return false;
    }
    let mut depth = 0i32;
    for (i, c) in s.char_indices() {
        match c {
            '(' => depth += 1,
            ')' => {
                depth -= 1;
                if depth == 0 && i + 1 < s.len() {
                    return false;
                }
            }
            _ => {}
        }
    }
    true
}

/// `s` without one pair of enclosing parentheses (where Rust would call them unnecessary).
pub(super) fn bare(s: String) -> String {
    if is_wrapped(&s) {
        s[1..s.len() - 1].to_string()
    } else {
        s
    }
}

fn rel_op(r: Rel) -> &'static str {
    match r {
        Rel::Lt => "<",
        Rel::Le => "<=",
        Rel::Eq => "==",
        Rel::Ne => "!=",
        Rel::Ge => ">=",
        Rel::Gt => ">",
    }
}

/// An `f64` literal that round-trips (`{:e}`), with `_f64` where it is a method receiver.
pub(super) fn f64_lit(v: f64, receiver: bool) -> String {
    if v.is_nan() {
        return "f64::NAN".to_string();
    }
    if v.is_infinite() {
        return if v > 0.0 {
            "f64::INFINITY".to_string()
        } else {
            "f64::NEG_INFINITY".to_string()
        };
    }
    let t = format!("{v:e}");
    match (receiver, t.starts_with('-')) {
        (true, true) => format!("({t}_f64)"),
        (true, false) => format!("{t}_f64"),
        _ => t,
    }
}

const KEYWORDS: [&str; 39] = [
    "as", "break", "const", "continue", "else", "enum", "extern", "false", "fn", "for", "if",
    "impl", "in", "let", "loop", "match", "mod", "move", "mut", "pub", "ref", "return", "static",
    "struct", "trait", "true", "type", "unsafe", "use", "where", "while", "async", "await", "dyn",
    "abstract", "become", "box", "do", "gen",
];

/// `name` as a Rust identifier: raw for keywords, suffixed for the few that cannot be raw.
pub(super) fn rust_ident(name: &str) -> String {
    match name {
        "self" | "Self" | "super" | "crate" | "_" => format!("{name}_"),
        n if KEYWORDS.contains(&n)
            || [
                "final", "macro", "override", "priv", "try", "typeof", "unsized", "virtual",
                "yield",
            ]
            .contains(&n) =>
        {
            format!("r#{n}")
        }
        n => n.to_string(),
    }
}

pub(super) fn is_snake_case(name: &str) -> bool {
    !name.chars().any(|c| c.is_uppercase())
}
