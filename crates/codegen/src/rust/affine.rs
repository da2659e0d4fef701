//! Affine atoms and sums of the certified body: an expression that is, over the reals, `c0 +
//! c1 x1 + ... + cN xN` in exact inputs `x_i` (Add, Mul and negation of inputs and symbol-free
//! constants) is emitted as one `corners_interval::ball::affine` ball, whose midpoints and
//! radii are computed here in exact rational arithmetic (the bound: `ball`'s module docs,
//! "Affine forms"), and an atom whose difference is affine is the sign of that ball.
//!
//! Coefficients are rational intervals: a rational is its own point, any other symbol-free
//! subexpression (`sqrt(3)`, `pi`) its `corners_interval` enclosure from generation time
//! (`constant_enclosure`), and sums and products of them are exact interval operations on
//! the rational bounds, so each coefficient's real value is in its interval. Reassociation
//! is allowed here: the ball encloses the exact value, not plain evaluation's rounding.

use super::emit::{f64_lit, Mode, IV};
use super::fold::{ball_lit, f64_of};
use super::{EId, Gen};
use corners_expr::dag::ENode;
use corners_expr::{Rational, Rel};
use corners_interval::ball::Ball;
use num_traits::{One, Signed, Zero};
use std::collections::BTreeMap;

/// A real interval with rational bounds (`lo <= hi`).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Range {
    lo: Rational,
    hi: Rational,
}

impl Range {
    pub(super) fn point(q: Rational) -> Range {
        Range {
            lo: q.clone(),
            hi: q,
        }
    }

    fn add(&self, o: &Range) -> Range {
        Range {
            lo: &self.lo + &o.lo,
            hi: &self.hi + &o.hi,
        }
    }

    fn mul(&self, o: &Range) -> Range {
        let ps = [
            &self.lo * &o.lo,
            &self.lo * &o.hi,
            &self.hi * &o.lo,
            &self.hi * &o.hi,
        ];
        let lo = ps.iter().min().cloned().unwrap_or_default();
        let hi = ps.iter().max().cloned().unwrap_or_default();
        Range { lo, hi }
    }

    fn is_zero(&self) -> bool {
        self.lo.is_zero() && self.hi.is_zero()
    }
}

/// An affine form: the constant term and the coefficient of each input (by its index in
/// the argument list, so terms are emitted in argument order).
#[derive(Clone, Debug, PartialEq)]
pub(super) struct Form {
    c0: Range,
    cs: BTreeMap<usize, Range>,
}

impl Form {
    fn constant(r: Range) -> Form {
        Form {
            c0: r,
            cs: BTreeMap::new(),
        }
    }

    pub(super) fn add(&self, o: &Form) -> Form {
        let mut cs = self.cs.clone();
        for (&i, c) in &o.cs {
            let sum = cs.get(&i).map_or_else(|| c.clone(), |d| d.add(c));
            cs.insert(i, sum);
        }
        cs.retain(|_, c| !c.is_zero());
        Form {
            c0: self.c0.add(&o.c0),
            cs,
        }
    }

    pub(super) fn scale(&self, k: &Range) -> Form {
        let mut cs: BTreeMap<usize, Range> = self.cs.iter().map(|(&i, c)| (i, c.mul(k))).collect();
        cs.retain(|_, c| !c.is_zero());
        Form {
            c0: self.c0.mul(k),
            cs,
        }
    }

    fn is_constant(&self) -> bool {
        self.cs.is_empty()
    }
}

/// `2^-53` (the unit roundoff) and `2^-1074`, exactly.
fn unit() -> (Rational, Rational) {
    let u = Rational::from_float(f64::EPSILON / 2.0).unwrap_or_default();
    let t = Rational::from_float(f64::from_bits(1)).unwrap_or_default();
    (u, t)
}

/// The smallest `f64` at least `q >= 0`, if finite.
fn up(q: &Rational) -> Option<f64> {
    let (v, exact) = f64_of(q);
    if !v.is_finite() {
        return None;
    }
    let below = !exact && Rational::from_float(v).is_some_and(|r| r < *q);
    // The next `f64` up (`v >= 0` here, so the next bit pattern).
    let v = if below {
        f64::from_bits(v.to_bits() + 1)
    } else {
        v
    };
    v.is_finite().then_some(v)
}

/// A coefficient's `f64` midpoint and its exact distance bound `r` (`|c - m| <= r`).
fn midpoint(c: &Range) -> Option<(f64, Rational, Rational)> {
    let mid = (&c.lo + &c.hi) / Rational::from_integer(2.into());
    let m = f64_of(&mid).0;
    let mq = Rational::from_float(m)?;
    let r = (&c.hi - &mq).max(&mq - &c.lo);
    Some((m, mq, r))
}

/// `(m0, R0)` and `(input, m_i, R_i)` per term.
pub(super) type Radii = ((f64, f64), Vec<(usize, f64, f64)>);

/// The generator's side of `ball::affine`: `(m0, R0)` and `(m_i, R_i)` per input term, the
/// radii rounded up from the exact bound of `ball`'s module docs; `None` where a value is not
/// a finite `f64`. Public to the crate for the bound's unit tests.
pub(super) fn radii(f: &Form) -> Option<Radii> {
    let (u, t) = unit();
    let one = Rational::one();
    let n = Rational::from_integer(f.cs.len().into());
    // gamma_N = N u / (1 - N u), and the run time's lowering (1 - u)^(N+1) of its sum.
    let g = &n * &u / (&one - &n * &u);
    let mut k = one.clone();
    for _ in 0..=f.cs.len() {
        k *= &one - &u;
    }
    let half_t = &t / Rational::from_integer(2.into());
    let (m0, m0q, r0) = midpoint(&f.c0)?;
    let r0 = r0 + &g * m0q.abs() + &n * (&one + &g) * &half_t + &n * &half_t;
    let big_r0 = up(&(r0 / &k))?;
    let slope = &u + &g * (&one + &u);
    let mut terms = Vec::new();
    for (&i, c) in &f.cs {
        let (m, mq, r) = midpoint(c)?;
        terms.push((i, m, up(&((r + &slope * mq.abs()) / &k))?));
    }
    Some(((m0, big_r0), terms))
}

impl Gen {
    /// The affine form of `e` over the inputs, if it has one.
    pub(super) fn affine_form(&self, e: EId) -> Option<Form> {
        if let Some(f) = self.forms.borrow().get(&e) {
            return f.clone();
        }
        let f = self.affine_form_uncached(e);
        self.forms.borrow_mut().insert(e, f.clone());
        f
    }

    fn affine_form_uncached(&self, e: EId) -> Option<Form> {
        match self.dag.expr(e) {
            ENode::Num(q) => Some(Form::constant(Range::point(q.clone()))),
            ENode::Sym(s) => {
                let i = self.names.iter().position(|n| n == s)?;
                let mut cs = BTreeMap::new();
                cs.insert(i, Range::point(Rational::one()));
                Some(Form {
                    c0: Range::point(Rational::zero()),
                    cs,
                })
            }
            ENode::Add(ts) => {
                let mut acc = self.affine_form(ts[0])?;
                for &t in &ts[1..] {
                    acc = acc.add(&self.affine_form(t)?);
                }
                Some(acc)
            }
            ENode::Mul(fs) => {
                let forms: Vec<Form> = fs
                    .iter()
                    .map(|&f| self.affine_form(f))
                    .collect::<Option<_>>()?;
                let mut var: Option<Form> = None;
                let mut k = Range::point(Rational::one());
                for f in forms {
                    if f.is_constant() {
                        k = k.mul(&f.c0);
                    } else if var.is_none() {
                        var = Some(f);
                    } else {
                        return None;
                    }
                }
                Some(match var {
                    Some(v) => v.scale(&k),
                    None => Form::constant(k),
                })
            }
            ENode::Piecewise(_) | ENode::Root(..) => None,
            _ => {
                let c = self.constant_enclosure(e).filter(|c| !c.nan)?;
                let lo = Rational::from_float(c.lo)?;
                let hi = Rational::from_float(c.hi)?;
                (lo <= hi).then(|| Form::constant(Range { lo, hi }))
            }
        }
    }

    /// Whether `e` is emitted as an affine ball on balls (a sum or product with an input
    /// term); such a shared expression is not bound there but emitted at each use.
    pub(super) fn affine_inline(&self, e: EId) -> bool {
        self.mode.get() == Mode::Ball
            && matches!(self.dag.expr(e), ENode::Add(_) | ENode::Mul(_))
            && self.affine_ball(e).is_some()
    }

    /// `e` as one `ball::affine` ball, where it is affine with an input term.
    pub(super) fn affine_ball(&self, e: EId) -> Option<String> {
        self.form_ball(&self.affine_form(e)?)
    }

    /// A form with an input term as a `ball::affine` call.
    pub(super) fn form_ball(&self, f: &Form) -> Option<String> {
        if f.is_constant() {
            return None;
        }
        let ((m0, r0), terms) = radii(f)?;
        let terms: Vec<String> = terms
            .iter()
            .map(|&(i, m, r)| {
                format!(
                    "({}, {}, {})",
                    f64_lit(m, false),
                    f64_lit(r, false),
                    self.ident(&self.names[i])
                )
            })
            .collect();
        Some(format!(
            "{IV}ball::affine({}, {}, [{}])",
            f64_lit(m0, false),
            f64_lit(r0, false),
            terms.join(", ")
        ))
    }

    /// The atom `a REL b` as the sign of one affine ball, where `b - a` is affine in the
    /// inputs: `<`, `<=`, `==`, `!=` on `b - a`, `>`, `>=` as `<`, `<=` on `a - b`.
    pub(super) fn affine_rel(&self, a: EId, r: Rel, b: EId) -> Option<String> {
        let (fa, fb) = (self.affine_form(a)?, self.affine_form(b)?);
        let minus = |f: &Form| f.scale(&Range::point(-Rational::one()));
        let (diff, not, test) = match r {
            Rel::Lt => (fb.add(&minus(&fa)), "", "positive"),
            Rel::Le => (fb.add(&minus(&fa)), "", "nonnegative"),
            Rel::Gt => (fa.add(&minus(&fb)), "", "positive"),
            Rel::Ge => (fa.add(&minus(&fb)), "", "nonnegative"),
            Rel::Eq => (fb.add(&minus(&fa)), "", "zero"),
            Rel::Ne => (fb.add(&minus(&fa)), "!", "zero"),
        };
        Some(format!(
            "{not}{IV}ball::{test}({})?",
            self.form_ball(&diff)?
        ))
    }

    /// The terms of a sum on balls that are affine, as one ball, and the others; `None`
    /// where fewer than two terms, or no term with an input, would be grouped.
    pub(super) fn affine_terms(&self, ts: &[EId]) -> Option<(String, Vec<EId>)> {
        let mut acc: Option<Form> = None;
        let mut grouped = Vec::new();
        let mut rest = Vec::new();
        for &t in ts {
            match self.affine_form(t) {
                Some(f) => {
                    acc = Some(acc.map_or_else(|| f.clone(), |a| a.add(&f)));
                    grouped.push(t);
                }
                None => rest.push(t),
            }
        }
        let acc = acc?;
        // One input or number alone stays an exact `f64` operand (radius 0).
        let lone =
            matches!(grouped[..], [t] if matches!(self.dag.expr(t), ENode::Sym(_) | ENode::Num(_)));
        if lone || (grouped.len() < 2 && acc.is_constant()) {
            return None;
        }
        if acc.is_constant() {
            // Only constants: one folded constant ball.
            let (m, _, r) = midpoint(&acc.c0)?;
            return Some((ball_lit(Ball::new(m, up(&r)?)), rest));
        }
        Some((self.form_ball(&acc)?, rest))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use corners_interval::{ball, Enclosure};
    use num_traits::ToPrimitive;
    use std::cmp::Ordering;

    fn q(x: f64) -> Rational {
        Rational::from_float(x).unwrap()
    }

    /// The sign of `p - q sqrt 3` for rationals `p`, `q`, exactly.
    fn sign_minus_root3(p: &Rational, q: &Rational) -> Ordering {
        let zero = Rational::zero();
        let three = Rational::from_integer(3.into());
        match (p.cmp(&zero), q.cmp(&zero)) {
            (Ordering::Equal, Ordering::Equal) => Ordering::Equal,
            (pc, Ordering::Equal) => pc,
            (Ordering::Equal, qc) => qc.reverse(),
            (Ordering::Greater, Ordering::Less) => Ordering::Greater,
            (Ordering::Less, Ordering::Greater) => Ordering::Less,
            // Same signs: compare p^2 with 3 q^2 (reversed for negative p).
            (pc, _) => {
                let c = (p * p).cmp(&(three * q * q));
                if pc == Ordering::Greater {
                    c
                } else {
                    c.reverse()
                }
            }
        }
    }

    /// The affine atom `y - k - (sqrt 3 - s) x CMP 0` (`s` rational, so the coefficient's
    /// interval is `corners_interval`'s enclosure of `sqrt 3` shifted by `s`), for inputs at
    /// 1e-300, 1e300, near overflow and from 1e-3 to 1e7, on points within a few ulps of the
    /// boundary and across the gap between the coefficient's midpoint and its exact value: each
    /// decided sign (`positive`, `nonnegative`, `zero`) is the exact one. With `s` the nearest
    /// `f64` to `sqrt 3` the coefficient (about 1.2e-16) is mostly its own enclosure's radius.
    #[test]
    fn affine_bound_holds_at_extreme_magnitudes() {
        let root3 = Enclosure::point(3.0).sqrt();
        let (lo3, hi3) = (q(root3.lo), q(root3.hi));
        let mut decided = 0usize;
        let mut undecided = 0usize;
        for (s, k) in [
            (Rational::zero(), Rational::zero()),
            (Rational::zero(), Rational::new(1.into(), 3.into())),
            (q(3f64.sqrt()), Rational::zero()),
            (q(3f64.sqrt()), q(-1e-300)),
        ] {
            // y - k - c x: constant -k, x's coefficient -(sqrt 3 - s), y's 1.
            let mut cs = BTreeMap::new();
            cs.insert(
                0,
                Range {
                    lo: &s - &hi3,
                    hi: &s - &lo3,
                },
            );
            cs.insert(1, Range::point(Rational::one()));
            let f = Form {
                c0: Range::point(-k.clone()),
                cs,
            };
            let ((m0, r0), terms) = radii(&f).unwrap();
            let [(_, mx, rx), (_, my, ry)] = terms[..] else {
                panic!("{terms:?}")
            };
            let c = 3f64.sqrt() - s.to_f64().unwrap_or_default();
            let mut xs = vec![1e-300, -1e-300, 1e300, -1e300, 1.7e308, 5e-324, 1.0];
            let mut seed = 0x9e37_79b9_7f4a_7c15_u64;
            for _ in 0..40 {
                seed ^= seed << 13;
                seed ^= seed >> 7;
                seed ^= seed << 17;
                let u = (seed >> 11) as f64 / (1u64 << 53) as f64;
                xs.push(10f64.powf(-3.0 + 10.0 * u) * if seed & 1 == 0 { 1.0 } else { -1.0 });
            }
            for x in xs {
                let at = k.to_f64().unwrap_or_default() + c * x;
                let mut ys: Vec<f64> = (-40..=40)
                    .map(|j| at + f64::from(j) * f64::EPSILON * at.abs())
                    .collect();
                // Across the midpoint's gap: from 0 to twice the boundary.
                ys.extend((0..=40).map(|j| at * f64::from(j) / 20.0));
                ys.extend([0.0, -at, 1e300, -1e-300]);
                for y in ys {
                    if !y.is_finite() {
                        continue;
                    }
                    let b = ball::affine(m0, r0, [(mx, rx, x), (my, ry, y)]);
                    // exact = (y - k + s x) - x sqrt 3.
                    let exact = sign_minus_root3(&(q(y) - &k + &s * q(x)), &q(x));
                    let tests = [
                        (ball::positive(b), exact == Ordering::Greater),
                        (ball::nonnegative(b), exact != Ordering::Less),
                        (ball::zero(b), exact == Ordering::Equal),
                    ];
                    for (got, want) in tests {
                        match got {
                            Some(v) => {
                                decided += 1;
                                assert_eq!(
                                    v, want,
                                    "s = {s}, k = {k}, x = {x:e}, y = {y:e}: {b:?}"
                                );
                            }
                            None => undecided += 1,
                        }
                    }
                }
            }
        }
        // Both outcomes occur: the test can fail in either direction.
        assert!(
            decided > 10_000 && undecided > 1_000,
            "{decided} {undecided}"
        );
    }

    /// `R_i` covers the coefficient radius, the products' and the sum's rounding.
    #[test]
    fn radii_cover_the_coefficient_and_the_rounding() {
        let third = Rational::new(1.into(), 3.into());
        let mut cs = BTreeMap::new();
        cs.insert(0, Range::point(third.clone()));
        let f = Form {
            c0: Range::point(Rational::zero()),
            cs,
        };
        let ((m0, r0), terms) = radii(&f).unwrap();
        assert_eq!(m0, 0.0);
        // Only the underflow terms: a few 2^-1074.
        assert!(r0 > 0.0 && r0 < 1e-320, "{r0:e}");
        let (_, m, r) = terms[0];
        assert_eq!(m, 1.0 / 3.0);
        let rho = (third - q(m)).abs();
        // At least the coefficient's own radius plus a product's and a sum's rounding.
        assert!(q(r) >= rho + q(f64::EPSILON / 3.0), "{r:e}");
        assert!(r < 1e-15, "{r:e}");
    }
}
