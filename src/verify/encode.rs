//! Encoding expressions and formulas as SMT-LIB terms: exact numbers, an auxiliary per
//! radical or algebraic root (one per constant for the whole query), and where the terms are
//! defined.

use super::*;
use num_traits::Zero;

/// Terms under construction: symbol names, and the auxiliaries introduced so far.
pub(super) struct Enc<'a> {
    /// Symbols and the SMT names they stand for.
    pub(super) syms: &'a [(&'a str, &'a str)],
    /// Prefix of auxiliary names (so the two scopes never clash).
    pub(super) prefix: &'a str,
    /// Auxiliary names.
    pub(super) aux: Vec<String>,
    /// Their defining constraints.
    pub(super) defs: Vec<String>,
    /// The roots already named: `(base term, degree, name)`, so `sqrt(x)` gets one auxiliary.
    pub(super) roots: Vec<(String, u32, String)>,
    /// The constant radicals and algebraic roots, one auxiliary each for the whole query
    /// (the polygon's `sqrt(3)` and a piece's `sqrt(3)` are one variable).
    pub(super) consts: Consts,
    /// Where the terms encoded so far are defined (and continuous): `(>= base 0.0)` per even
    /// root, `(not (= d 0.0))` per division, `false` for a `piecewise`; read by the
    /// witnesses ([`super::witness`]), which need the pieces continuous on their domains.
    pub(super) guards: Vec<String>,
}

/// Auxiliaries for constants (`sqrt(3)`, `root_2(p)`), declared once at the top of a query.
#[derive(Default)]
pub(super) struct Consts {
    pub(super) aux: Vec<String>,
    pub(super) defs: Vec<String>,
    pub(super) roots: Vec<(String, u32, String)>,
}

impl<'a> Enc<'a> {
    /// An encoder for the symbols `syms` whose auxiliaries are named `prefix...`.
    pub(super) fn new(syms: &'a [(&'a str, &'a str)], prefix: &'a str) -> Enc<'a> {
        Enc {
            syms,
            prefix,
            aux: Vec::new(),
            defs: Vec::new(),
            roots: Vec::new(),
            consts: Consts::default(),
            guards: Vec::new(),
        }
    }
}

impl<'a> Enc<'a> {
    /// Runs `f` with an encoder that also knows `name` as the SMT symbol `smt` (its
    /// auxiliaries named `prefix...`), sharing this one's constants; its auxiliaries and
    /// definitions join this encoder's (existential, at the top of the query).
    pub(super) fn with_symbol<R>(
        &mut self,
        (name, smt): (&str, &str),
        prefix: &str,
        f: impl FnOnce(&mut Enc<'_>) -> R,
    ) -> R {
        let mut syms: Vec<(&str, &str)> = self.syms.to_vec();
        syms.push((name, smt));
        let mut local = Enc::new(&syms, prefix);
        local.consts = std::mem::take(&mut self.consts);
        let out = f(&mut local);
        self.consts = std::mem::take(&mut local.consts);
        self.aux.extend(local.aux);
        self.defs.extend(local.defs);
        self.guards.extend(local.guards);
        out
    }
}

/// An exact real literal: `3.0`, `(/ 1.0 4.0)`, `(- (/ 3.0 4.0))`.
pub(super) fn real(q: &Rational) -> String {
    let n = q.numer().to_string();
    let (neg, n) = match n.strip_prefix('-') {
        Some(m) => (true, m.to_string()),
        None => (false, n),
    };
    let body = if q.is_integer() {
        format!("{n}.0")
    } else {
        format!("(/ {n}.0 {}.0)", q.denom())
    };
    if neg {
        format!("(- {body})")
    } else {
        body
    }
}

/// A small integer's value (`None` when it does not fit).
pub(super) fn small(n: &impl ToString) -> Option<i64> {
    n.to_string().parse().ok()
}

pub(super) fn power(base: &str, n: u32) -> String {
    match n {
        0 => "1.0".into(),
        1 => base.into(),
        2..=8 => format!("(* {})", vec![base; n as usize].join(" ")),
        _ => format!("(^ {base} {n}.0)"),
    }
}

impl Enc<'_> {
    fn fresh(&mut self, what: &str) -> String {
        let name = format!("{}{what}{}", self.prefix, self.aux.len() + 1);
        self.aux.push(name.clone());
        name
    }

    /// `(OP a b ..)` of the encoded operands.
    fn nary(&mut self, op: &str, operands: &[Expr]) -> Result<String, VerifyError> {
        let parts = operands
            .iter()
            .map(|t| self.expr(t))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(format!("({op} {})", parts.join(" ")))
    }

    pub(super) fn expr(&mut self, e: &Expr) -> Result<String, VerifyError> {
        Ok(match e {
            Expr::Num(q) => real(q),
            Expr::Pi => return Err(VerifyError::Unsupported("pi".into())),
            Expr::Sym(s) => match self.syms.iter().find(|(n, _)| n == s) {
                Some((_, smt)) => (*smt).to_string(),
                None => return Err(VerifyError::Unset(s.clone())),
            },
            Expr::Add(ts) => self.nary("+", ts)?,
            Expr::Mul(fs) => self.nary("*", fs)?,
            Expr::Pow(b, x) => {
                let q = x
                    .as_rational()
                    .ok_or_else(|| VerifyError::Unsupported("a non-constant exponent".into()))?;
                let base = self.expr(b)?;
                let too_big = || VerifyError::Unsupported(format!("the power {q}"));
                let p = small(q.numer())
                    .filter(|p| p.abs() <= 64)
                    .ok_or_else(too_big)?;
                let d = small(q.denom()).filter(|&d| d <= 64).ok_or_else(too_big)? as u32;
                let constant = b.is_constant();
                let table = if constant {
                    &self.consts.roots
                } else {
                    &self.roots
                };
                let known = table
                    .iter()
                    .find(|(b, k, _)| *b == base && *k == d)
                    .map(|(_, _, n)| n.clone());
                let sign = || crate::expr::compare::sign(b);
                if d % 2 == 0 && !(constant && sign().is_some_and(|s| s.is_ge())) {
                    self.guards
                        .push(if constant && sign() == Some(std::cmp::Ordering::Less) {
                            "false".into()
                        } else {
                            format!("(>= {base} 0.0)")
                        });
                }
                if p < 0 && !(constant && sign().is_some_and(|s| s.is_ne())) {
                    self.guards.push(format!("(not (= {base} 0.0))"));
                }
                let root = if d == 1 {
                    base
                } else if let Some(r) = known {
                    r
                } else if constant {
                    self.constant_root(b, &base, d)
                } else {
                    let r = self.fresh(if d == 2 { "sqrt" } else { "root" });
                    let def = format!("(= {} {base})", power(&r, d));
                    self.defs.push(if d % 2 == 0 {
                        format!("(=> (>= {base} 0.0) (and (>= {r} 0.0) {def}))")
                    } else {
                        def
                    });
                    self.roots.push((base, d, r.clone()));
                    r
                };
                let pw = power(&root, p.unsigned_abs() as u32);
                if p < 0 {
                    format!("(/ 1.0 {pw})")
                } else {
                    pw
                }
            }
            Expr::Func(Func::Abs, a) => {
                let a = self.expr(a)?;
                format!("(ite (>= {a} 0.0) {a} (- {a}))")
            }
            Expr::Func(f, _) => return Err(VerifyError::Unsupported(f.name().into())),
            Expr::Root { coeffs, index } => self.algebraic(e, coeffs, *index)?,
            Expr::Piecewise(bs) => {
                // Not continuous in general: no witness relies on it.
                self.guards.push("false".into());
                let mut out = match bs.last() {
                    Some((v, Formula::True)) => self.expr(v)?,
                    _ => self.fresh("undef"),
                };
                let take = if matches!(bs.last(), Some((_, Formula::True))) {
                    bs.len() - 1
                } else {
                    bs.len()
                };
                for (v, c) in bs[..take].iter().rev() {
                    let (c, v) = (self.formula(c)?, self.expr(v)?);
                    out = format!("(ite {c} {v} {out})");
                }
                out
            }
        })
    }

    /// The auxiliary `r = base^(1/d)` of a constant `base` (shared by the whole query): for
    /// even `d`, `r > 0` and `r^d = base` when `base > 0` is shown exactly, `r = 0` when
    /// `base = 0`, nothing when `base < 0` (no real value), and the guarded definition when
    /// the sign is not decided.
    fn constant_root(&mut self, b: &Expr, base: &str, d: u32) -> String {
        let r = format!(
            "k_{}{}",
            if d == 2 { "sqrt" } else { "root" },
            self.consts.aux.len() + 1
        );
        self.consts.aux.push(r.clone());
        let def = format!("(= {} {base})", power(&r, d));
        let def = if d % 2 == 1 {
            Some(def)
        } else {
            match crate::expr::compare::sign(b) {
                Some(std::cmp::Ordering::Greater) => Some(format!("(and (> {r} 0.0) {def})")),
                Some(std::cmp::Ordering::Equal) => Some(format!("(= {r} 0.0)")),
                Some(std::cmp::Ordering::Less) => None,
                None => Some(format!("(=> (>= {base} 0.0) (and (>= {r} 0.0) {def}))")),
            }
        };
        self.consts.defs.extend(def);
        self.consts.roots.push((base.to_string(), d, r.clone()));
        r
    }

    /// `root_k(p)` with rational coefficients: the rational itself, or an auxiliary `r` with
    /// `p(r) = 0` and `lo < r < hi`, an isolating interval of the `k`-th sign change of `p`
    /// (exact: `p` has no other root there, so `r` is determined).
    fn algebraic(&mut self, e: &Expr, coeffs: &[Expr], k: u32) -> Result<String, VerifyError> {
        let key = e.to_string();
        if let Some((_, _, name)) = self
            .consts
            .roots
            .iter()
            .find(|(b, d, _)| *b == key && *d == 0)
        {
            return Ok(name.clone());
        }
        let unsupported = || {
            VerifyError::Unsupported(
                "a real algebraic root with symbolic coefficients (root_k, a symbolic transition point)"
                    .into(),
            )
        };
        let p: Vec<Rational> = coeffs
            .iter()
            .map(|c| c.as_rational().cloned())
            .collect::<Option<_>>()
            .ok_or_else(unsupported)?;
        let roots = crate::expr::isolate::odd_roots(&p);
        let r = roots.get(k as usize - 1).ok_or_else(|| {
            VerifyError::Unsupported(format!("{e}: fewer than {k} real roots (-infinity)"))
        })?;
        if let Some(q) = &r.exact {
            return Ok(real(q));
        }
        let name = format!("k_alg{}", self.consts.aux.len() + 1);
        self.consts.aux.push(name.clone());
        let q = crate::expr::isolate::primitive(&crate::expr::isolate::square_free(&p));
        let terms: Vec<String> = q
            .iter()
            .enumerate()
            .filter(|(_, c)| !c.is_zero())
            .map(|(i, c)| match i {
                0 => real(c),
                _ => format!("(* {} {})", real(c), power(&name, i as u32)),
            })
            .collect();
        self.consts.defs.push(format!(
            "(and (= (+ {}) 0.0) (< {} {name}) (< {name} {}))",
            terms.join(" "),
            real(&r.lo),
            real(&r.hi)
        ));
        self.consts.roots.push((key, 0, name.clone()));
        Ok(name)
    }

    pub(super) fn formula(&mut self, f: &Formula) -> Result<String, VerifyError> {
        Ok(match f {
            Formula::True => "true".into(),
            Formula::False => "false".into(),
            Formula::Rel(a, r, b) => {
                let (a, b) = (self.expr(a)?, self.expr(b)?);
                match r {
                    Rel::Lt => format!("(< {a} {b})"),
                    Rel::Le => format!("(<= {a} {b})"),
                    Rel::Eq => format!("(= {a} {b})"),
                    Rel::Ne => format!("(not (= {a} {b}))"),
                    Rel::Ge => format!("(>= {a} {b})"),
                    Rel::Gt => format!("(> {a} {b})"),
                }
            }
            Formula::And(ps) | Formula::Or(ps) => {
                let op = if matches!(f, Formula::And(_)) {
                    "and"
                } else {
                    "or"
                };
                let parts = ps
                    .iter()
                    .map(|p| self.formula(p))
                    .collect::<Result<Vec<_>, _>>()?;
                match parts.len() {
                    0 => (if op == "and" { "true" } else { "false" }).into(),
                    1 => parts.into_iter().next().unwrap_or_default(),
                    _ => format!("({op} {})", parts.join(" ")),
                }
            }
            Formula::Not(p) => format!("(not {})", self.formula(p)?),
        })
    }
}
