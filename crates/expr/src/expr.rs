//! The expression tree and its canonicalising constructors.

use crate::formula::Formula;
use crate::number::{serde_rational, Rational};
use num_traits::{One, Signed, Zero};
use serde::{Deserialize, Serialize};

/// Up to this many terms, [`Expr::add_all`] finds like terms by a linear search, beyond it
/// through a hash map.
const LINEAR_COLLECT: usize = 16;

/// An elementary function of one argument (`sqrt` is `Pow(x, 1/2)`).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Func {
    /// Absolute value.
    Abs,
    /// Sine.
    Sin,
    /// Cosine.
    Cos,
    /// Tangent.
    Tan,
    /// Arcsine.
    Asin,
    /// Arccosine.
    Acos,
    /// Arctangent.
    Atan,
    /// Natural exponential.
    Exp,
    /// Natural logarithm.
    Log,
}

impl Func {
    /// Every function, in the order of the spec language's list.
    pub const ALL: [Func; 9] = [
        Func::Abs,
        Func::Sin,
        Func::Cos,
        Func::Tan,
        Func::Asin,
        Func::Acos,
        Func::Atan,
        Func::Exp,
        Func::Log,
    ];

    /// The function's name in the spec language.
    pub fn name(self) -> &'static str {
        match self {
            Func::Abs => "abs",
            Func::Sin => "sin",
            Func::Cos => "cos",
            Func::Tan => "tan",
            Func::Asin => "asin",
            Func::Acos => "acos",
            Func::Atan => "atan",
            Func::Exp => "exp",
            Func::Log => "log",
        }
    }

    /// The function named `name` in the spec language, if any (`sqrt` is not a `Func`).
    pub fn from_name(name: &str) -> Option<Func> {
        Func::ALL.into_iter().find(|f| f.name() == name)
    }
}

/// A real-valued expression in canonical form.
///
/// Invariants kept by the constructors (never build variants directly outside this crate):
/// `Add` and `Mul` have at least two operands, none of them of the same variant (flattened),
/// sorted, with at most one leading `Num`; like terms and like factors are collected; a `Num`
/// coefficient of 0 or 1 in a product and a `Num` 0 in a sum are dropped.
#[derive(Clone, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum Expr {
    /// An exact rational number.
    Num(#[serde(with = "serde_rational")] Rational),
    /// The constant pi.
    Pi,
    /// A real symbol (a parameter, or a coordinate such as `x`, `xo`).
    Sym(String),
    /// A sum of at least two terms.
    Add(Vec<Expr>),
    /// A product of at least two factors.
    Mul(Vec<Expr>),
    /// `base ^ exponent`; `sqrt(e)` is `Pow(e, 1/2)`.
    Pow(Box<Expr>, Box<Expr>),
    /// An elementary function applied to an argument.
    Func(Func, Box<Expr>),
    /// The value of the first branch whose condition holds; undefined when none holds.
    Piecewise(Vec<(Expr, Formula)>),
    /// `root_index(c0 + c1 t + ... + cn t^n)`: the `index`-th smallest (from 1) real root of
    /// odd multiplicity (a sign change) of the polynomial with these coefficients, lowest
    /// degree first, as evaluated (a vanishing leading coefficient lowers the degree);
    /// `-infinity` when there are fewer. Build with [`Expr::root`]; see [`crate::root`].
    Root {
        /// The coefficients, lowest degree first (free of the polynomial's variable).
        coeffs: Vec<Expr>,
        /// Which sign change, counted from the smallest, from 1.
        index: u32,
    },
}

impl Expr {
    /// The rational `n`.
    pub fn int(n: i64) -> Expr {
        Expr::Num(Rational::from_integer(n.into()))
    }

    /// The rational `n / d` (`d != 0`).
    pub fn rat(n: i64, d: i64) -> Expr {
        Expr::Num(Rational::new(n.into(), d.into()))
    }

    /// The exact number `q`.
    pub fn num(q: Rational) -> Expr {
        Expr::Num(q)
    }

    /// Zero.
    pub fn zero() -> Expr {
        Expr::int(0)
    }

    /// One.
    pub fn one() -> Expr {
        Expr::int(1)
    }

    /// The symbol `name`.
    pub fn sym(name: &str) -> Expr {
        Expr::Sym(name.to_string())
    }

    /// The exact rational value, if this is a number.
    pub fn as_rational(&self) -> Option<&Rational> {
        match self {
            Expr::Num(q) => Some(q),
            _ => None,
        }
    }

    /// Whether this is the number 0.
    pub fn is_zero(&self) -> bool {
        matches!(self, Expr::Num(q) if q.is_zero())
    }

    /// Whether this is the number 1.
    pub fn is_one(&self) -> bool {
        matches!(self, Expr::Num(q) if q.is_one())
    }

    /// The canonical sum of `terms`.
    pub fn add_all(terms: impl IntoIterator<Item = Expr>) -> Expr {
        let mut flat = Vec::new();
        let mut constant = Rational::zero();
        for t in terms {
            match t {
                Expr::Num(q) => constant += q,
                Expr::Add(ts) => {
                    for u in ts {
                        match u {
                            Expr::Num(q) => constant += q,
                            u => flat.push(u),
                        }
                    }
                }
                t => flat.push(t),
            }
        }
        // Collect like terms: coefficient * rest. A long sum is hashed (a linear search made a
        // sum of n terms cost n^2, minutes for x + x^2 + ... + x^10000); a short one, nearly
        // every sum built, is searched linearly: hashing a term walks all of it (a rational's
        // hash divides its way through a continued fraction) and clones it into the map,
        // while `==` stops at the first difference. Both keep the first-seen order.
        let mut collected: Vec<(Expr, Rational)> = Vec::new();
        let mut slot_of: Option<std::collections::HashMap<Expr, usize>> =
            (flat.len() > LINEAR_COLLECT).then(std::collections::HashMap::new);
        for t in flat {
            let (c, rest) = t.split_coefficient();
            let slot = match &slot_of {
                Some(map) => map.get(&rest).copied(),
                None => collected.iter().position(|(r, _)| *r == rest),
            };
            match slot {
                Some(k) => collected[k].1 += c,
                None => {
                    if let Some(map) = &mut slot_of {
                        map.insert(rest.clone(), collected.len());
                    }
                    collected.push((rest, c));
                }
            }
        }
        let mut out: Vec<Expr> = collected
            .into_iter()
            .filter(|(_, c)| !c.is_zero())
            .map(|(rest, c)| Expr::mul_all([Expr::Num(c), rest]))
            .collect();
        out.sort();
        if !constant.is_zero() {
            out.insert(0, Expr::Num(constant));
        }
        match out.len() {
            0 => Expr::zero(),
            1 => out.pop().unwrap_or_else(Expr::zero),
            _ => Expr::Add(out),
        }
    }

    /// The canonical product of `factors`.
    pub fn mul_all(factors: impl IntoIterator<Item = Expr>) -> Expr {
        let mut flat = Vec::new();
        let mut constant = Rational::one();
        for f in factors {
            match f {
                Expr::Num(q) => constant *= q,
                Expr::Mul(fs) => absorb_factors(fs, &mut constant, &mut flat),
                Expr::Add(ts) => {
                    // A sum factor is made primitive: 2*a - 2*x is 2*(a - x).
                    let (g, p) = primitive_sum(ts);
                    constant *= g;
                    flat.push(p);
                }
                f => flat.push(f),
            }
        }
        if constant.is_zero() {
            return Expr::zero();
        }
        // Collect like factors: base ^ (sum of exponents).
        let mut collected: Vec<(Expr, Vec<Expr>)> = Vec::new();
        for f in flat {
            let (base, exp) = match f {
                Expr::Pow(b, e) => (*b, *e),
                f => (f, Expr::one()),
            };
            if let Some(slot) = collected.iter_mut().find(|(b, _)| *b == base) {
                slot.1.push(exp);
            } else {
                collected.push((base, vec![exp]));
            }
        }
        let mut out = Vec::new();
        for (base, exps) in collected {
            let e = Expr::add_all(exps);
            match Expr::pow(base, e) {
                Expr::Num(q) => constant *= q,
                Expr::Mul(fs) => absorb_factors(fs, &mut constant, &mut out),
                p => out.push(p),
            }
        }
        out.retain(|f| !f.is_one());
        merge_numeric_radicals(&mut out, &mut constant);
        out.sort();
        if out.is_empty() {
            return Expr::Num(constant);
        }
        // A numeric coefficient times a sum distributes (the canonical choice: `2*(x + 1)` is
        // `2*x + 2`, so that sums cancel termwise).
        if out.len() == 1 && !constant.is_one() && matches!(out[0], Expr::Add(_)) {
            if let Some(Expr::Add(ts)) = out.pop() {
                return Expr::add_all(
                    ts.into_iter()
                        .map(|t| Expr::mul_all([Expr::Num(constant.clone()), t])),
                );
            }
        }
        if !constant.is_one() {
            // A numeric coefficient distributes over nothing; it stays in front.
            out.insert(0, Expr::Num(constant));
        }
        if out.len() == 1 {
            return out.pop().unwrap_or_else(Expr::one);
        }
        Expr::Mul(out)
    }

    /// Split into a rational coefficient and the remaining product.
    pub fn split_coefficient(self) -> (Rational, Expr) {
        match self {
            Expr::Num(q) => (q, Expr::one()),
            Expr::Mul(mut fs) => match fs.first() {
                Some(Expr::Num(_)) => {
                    let c = match fs.remove(0) {
                        Expr::Num(q) => q,
                        _ => Rational::one(),
                    };
                    let rest = if fs.len() == 1 {
                        fs.pop().unwrap_or_else(Expr::one)
                    } else {
                        Expr::Mul(fs)
                    };
                    (c, rest)
                }
                _ => (Rational::one(), Expr::Mul(fs)),
            },
            e => (Rational::one(), e),
        }
    }

    /// The canonical power `base ^ exp`.
    ///
    /// Rational powers of rationals are exact ([`crate::radical`]); `(b^p)^q` combines where
    /// the real-root convention allows (`sqrt(x^2) = abs(x)`, `(x^(1/3))^(1/2) = x^(1/6)`);
    /// an integer power of a product distributes; a rational power of a product distributes
    /// over a positive numeric coefficient (`sqrt(4*x) = 2*sqrt(x)`); `exp(u)^v = exp(u*v)`;
    /// `abs(u)^(2k) = u^(2k)`. `x^0 = 1` and `(x^(1/2))^2 = x` assume the power is defined.
    pub fn pow(base: Expr, exp: Expr) -> Expr {
        if exp.is_zero() {
            return Expr::one();
        }
        if exp.is_one() {
            return base;
        }
        if base.is_one() {
            return Expr::one();
        }
        let r = match &exp {
            Expr::Num(r) => r.clone(),
            _ => {
                return match base {
                    Expr::Func(Func::Exp, u) => Expr::func(Func::Exp, Expr::mul_all([*u, exp])),
                    base => Expr::Pow(Box::new(base), Box::new(exp)),
                }
            }
        };
        match base {
            Expr::Num(b) => match crate::radical::rational_power(&b, &r) {
                Some(v) => v,
                None => Expr::Pow(Box::new(Expr::Num(b)), Box::new(exp)),
            },
            Expr::Pow(b, e1) => match &*e1 {
                Expr::Num(q1) if !r.is_integer() => {
                    let product = Expr::Num(q1 * &r);
                    let q1_odd = q1.denom().bit(0);
                    let r_even = !r.denom().bit(0);
                    let p1_even = !q1.numer().bit(0);
                    if q1_odd && r_even && p1_even {
                        Expr::pow(Expr::func(Func::Abs, *b), product)
                    } else {
                        Expr::pow(*b, product)
                    }
                }
                _ if r.is_integer() => Expr::pow(*b, Expr::mul_all([*e1, exp])),
                _ => Expr::Pow(Box::new(Expr::Pow(b, e1)), Box::new(exp)),
            },
            Expr::Add(ts) => {
                // (g*p)^r = g^r * p^r for the positive content g of the sum.
                let (g, p) = primitive_sum(ts);
                if g.is_one() {
                    Expr::Pow(Box::new(p), Box::new(exp))
                } else {
                    Expr::mul_all([Expr::pow(Expr::Num(g), exp.clone()), Expr::pow(p, exp)])
                }
            }
            Expr::Mul(fs) if r.is_integer() => {
                Expr::mul_all(fs.into_iter().map(|f| Expr::pow(f, exp.clone())))
            }
            Expr::Mul(mut fs) => {
                let splittable = match fs.first() {
                    Some(Expr::Num(c)) => c.is_positive() || r.denom().bit(0),
                    _ => false,
                };
                if splittable {
                    let c = fs.remove(0);
                    let rest = if fs.len() == 1 {
                        fs.pop().unwrap_or_else(Expr::one)
                    } else {
                        Expr::Mul(fs)
                    };
                    Expr::mul_all([Expr::pow(c, exp.clone()), Expr::pow(rest, exp)])
                } else {
                    Expr::Pow(Box::new(Expr::Mul(fs)), Box::new(exp))
                }
            }
            Expr::Func(Func::Exp, u) => Expr::func(Func::Exp, Expr::mul_all([*u, exp])),
            Expr::Func(Func::Abs, u) if r.is_integer() && !r.numer().bit(0) => Expr::pow(*u, exp),
            base => Expr::Pow(Box::new(base), Box::new(exp)),
        }
    }

    /// `sqrt(self)`.
    pub fn sqrt(self) -> Expr {
        Expr::pow(self, Expr::rat(1, 2))
    }

    /// `f(self)`, canonical (see [`Expr::func`]).
    pub fn apply(self, f: Func) -> Expr {
        Expr::func(f, self)
    }

    /// `self ^ n` for an integer `n`.
    pub fn powi(self, n: i64) -> Expr {
        Expr::pow(self, Expr::int(n))
    }
}

/// The positive rational content `g` of a sum (gcd of the numerators of its coefficients over
/// the lcm of their denominators) and the primitive sum `terms / g`.
fn primitive_sum(terms: Vec<Expr>) -> (Rational, Expr) {
    use num_integer::Integer;
    let mut num = num_bigint::BigInt::zero();
    let mut den = num_bigint::BigInt::one();
    for t in &terms {
        let c = match t {
            Expr::Num(q) => q.clone(),
            Expr::Mul(fs) => match fs.first() {
                Some(Expr::Num(q)) => q.clone(),
                _ => Rational::one(),
            },
            _ => Rational::one(),
        };
        num = num.gcd(c.numer());
        den = den.lcm(c.denom());
    }
    if num.is_zero() {
        return (Rational::one(), Expr::Add(terms));
    }
    let g = Rational::new(num, den);
    if g.is_one() {
        return (g, Expr::Add(terms));
    }
    let inv = Expr::Num(g.recip());
    let p = Expr::add_all(terms.into_iter().map(|t| Expr::mul_all([inv.clone(), t])));
    (g, p)
}

/// Merge the numeric radicals `m1^(1/j) * m2^(1/j)` of a product into `(m1 m2)^(1/j)`.
fn merge_numeric_radicals(out: &mut Vec<Expr>, constant: &mut Rational) {
    loop {
        let mut pair = None;
        'search: for i in 0..out.len() {
            for k in (i + 1)..out.len() {
                if let (Some((m1, j1)), Some((m2, j2))) =
                    (numeric_radical(&out[i]), numeric_radical(&out[k]))
                {
                    if j1 == j2 {
                        pair = Some((i, k, m1 * m2, j1));
                        break 'search;
                    }
                }
            }
        }
        let Some((i, k, m, j)) = pair else { return };
        out.remove(k);
        out.remove(i);
        match Expr::pow(Expr::Num(m), Expr::Num(j)) {
            Expr::Num(q) => *constant *= q,
            Expr::Mul(fs) => {
                for g in fs {
                    match g {
                        Expr::Num(q) => *constant *= q,
                        g => out.push(g),
                    }
                }
            }
            p => out.push(p),
        }
    }
}

/// `(m, 1/j)` when `e` is `m^(1/j)` for a positive integer `m` (small enough to merge).
fn numeric_radical(e: &Expr) -> Option<(Rational, Rational)> {
    match e {
        Expr::Pow(b, x) => match (&**b, &**x) {
            (Expr::Num(m), Expr::Num(j))
                if m.is_integer()
                    && m.is_positive()
                    && j.numer().is_one()
                    && m.numer().bits() < 512 =>
            {
                Some((m.clone(), j.clone()))
            }
            _ => None,
        },
        _ => None,
    }
}

/// The factors of a product spliced into `constant * out`: numbers into `constant`, the rest
/// onto `out`.
fn absorb_factors(fs: Vec<Expr>, constant: &mut Rational, out: &mut Vec<Expr>) {
    for g in fs {
        match g {
            Expr::Num(q) => *constant *= q,
            g => out.push(g),
        }
    }
}

/// `impl std::ops::$op for Expr`, `a $op b` being `$value` (built by the folding
/// constructors).
macro_rules! binary_ops {
    ($($op:ident $method:ident |$a:ident, $b:ident| $value:expr;)*) => {$(
        impl std::ops::$op for Expr {
            type Output = Expr;
            fn $method(self, rhs: Expr) -> Expr {
                let ($a, $b) = (self, rhs);
                $value
            }
        }
    )*};
}

binary_ops! {
    Add add |a, b| Expr::add_all([a, b]);
    Sub sub |a, b| Expr::add_all([a, -b]);
    Mul mul |a, b| Expr::mul_all([a, b]);
    Div div |a, b| Expr::mul_all([a, Expr::pow(b, Expr::int(-1))]);
}

impl std::ops::Neg for Expr {
    type Output = Expr;
    fn neg(self) -> Expr {
        Expr::mul_all([Expr::int(-1), self])
    }
}

impl From<i64> for Expr {
    fn from(n: i64) -> Expr {
        Expr::int(n)
    }
}

impl From<Rational> for Expr {
    fn from(q: Rational) -> Expr {
        Expr::Num(q)
    }
}

/// A direct part of an expression or a formula, as [`Expr::children`] and
/// [`Formula::children`] yield them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Child<'a> {
    /// A subexpression.
    Expr(&'a Expr),
    /// A subformula (a piecewise branch's condition, an operand of `and`/`or`/`not`).
    Formula(&'a Formula),
}

/// The iterator of [`Expr::children`].
#[derive(Clone, Debug)]
pub struct Children<'a> {
    expr: &'a Expr,
    next: usize,
}

impl<'a> Iterator for Children<'a> {
    type Item = Child<'a>;
    fn next(&mut self) -> Option<Child<'a>> {
        let i = self.next;
        self.next += 1;
        match self.expr {
            Expr::Num(_) | Expr::Pi | Expr::Sym(_) => None,
            Expr::Add(ts) | Expr::Mul(ts) | Expr::Root { coeffs: ts, .. } => {
                ts.get(i).map(Child::Expr)
            }
            Expr::Pow(b, x) => [&**b, &**x].get(i).map(|e| Child::Expr(e)),
            Expr::Func(_, a) => (i == 0).then_some(Child::Expr(a)),
            Expr::Piecewise(bs) => bs.get(i / 2).map(|(v, c)| {
                if i % 2 == 0 {
                    Child::Formula(c)
                } else {
                    Child::Expr(v)
                }
            }),
        }
    }
}

impl Expr {
    /// The direct parts, in evaluation order: the operands of a sum or product, base then
    /// exponent, the argument, each piecewise branch's condition then value, a root's
    /// coefficients. Numbers, `pi` and symbols have none.
    ///
    /// ```
    /// use corners_expr::{Child, Expr, Formula, Rel};
    /// let x = Expr::sym("x");
    /// let pw = Expr::piecewise([(x.clone(), Formula::rel(x.clone(), Rel::Gt, Expr::zero()))]);
    /// let parts: Vec<Child> = pw.children().collect();
    /// assert!(matches!(parts[..], [Child::Formula(Formula::Rel(..)), Child::Expr(Expr::Sym(_))]));
    /// // Rebuilding with the identity gives the same node.
    /// assert_eq!(pw.clone().map_children(&mut |e| e, &mut |f| f), pw);
    /// ```
    pub fn children(&self) -> Children<'_> {
        Children {
            expr: self,
            next: 0,
        }
    }

    /// The same node with each direct part replaced by `fe` (expressions) or `ff`
    /// (conditions) of it, in the order of [`Expr::children`], rebuilt as it is: no
    /// canonicalisation, so a map that can break the invariants of [`Expr`] (say, one that
    /// substitutes numbers) must rebuild through the constructors instead.
    pub fn map_children(
        self,
        fe: &mut impl FnMut(Expr) -> Expr,
        ff: &mut impl FnMut(Formula) -> Formula,
    ) -> Expr {
        match self {
            Expr::Num(_) | Expr::Pi | Expr::Sym(_) => self,
            Expr::Add(ts) => Expr::Add(ts.into_iter().map(fe).collect()),
            Expr::Mul(fs) => Expr::Mul(fs.into_iter().map(fe).collect()),
            Expr::Pow(b, x) => {
                let b = fe(*b);
                Expr::Pow(Box::new(b), Box::new(fe(*x)))
            }
            Expr::Func(f, a) => Expr::Func(f, Box::new(fe(*a))),
            Expr::Piecewise(bs) => Expr::Piecewise(
                bs.into_iter()
                    .map(|(v, c)| {
                        let c = ff(c);
                        (fe(v), c)
                    })
                    .collect(),
            ),
            Expr::Root { coeffs, index } => Expr::Root {
                coeffs: coeffs.into_iter().map(fe).collect(),
                index,
            },
        }
    }
}
