//! The register back end: an unsafe-region formula (Eq. 6) compiled to a program for the
//! `no_std` runtime ([`corners_detect::program`]).
//!
//! The compiler walks the formula's [`Dag`] once, its `and`/`or` operands ordered by the
//! [`PROGRAM`] cost model, in the order of the tree walk `Formula::eval`, and emits flat
//! instructions:
//!
//! - **Common subexpressions once**: equal subexpressions are one node of the DAG, and every
//!   instruction is looked up by its operation and operand registers before it is emitted (value
//!   numbering, which also finds `c*x` inside `-c*x`), so they share a register. The table is scoped by dominance: a value computed under
//!   a condition (a later conjunct, a `piecewise` branch) is forgotten when the condition's
//!   scope closes, so no register is read before the path that writes it has run.
//! - **Short-circuit `and`/`or`** through forward jumps (back-patched), with the operands
//!   ordered by estimated cost ([`crate::cost`]: linear bounds before products and radicals). Reordering never
//!   changes the verdict or whether an error occurs: an operand that may fail (a `piecewise`
//!   without a final `true` branch) stays in place and cheaper operands move only between such
//!   barriers.
//! - **`piecewise` as conditional jumps**: first true branch, [`Op::Fail`] when none holds.
//!
//! The arithmetic is `Formula::eval`'s, operation for operation: products fold left from the
//! first factor, sums likewise with a final `+ 0.0` ([`Op::AddZ`]) where the tree walk's `0.0`
//! start could matter, `a + (-c)*x` becomes `a - c*x` (IEEE subtraction is addition of the
//! negation), powers dispatch on the exponent exactly as the tree walk does. So the compiled
//! program returns the same verdict as `Formula::eval` at every point, NaN and signed zeros
//! included, and fails exactly where it fails.
//!
//! ```
//! use corners_codegen::program::compile;
//! use corners_expr::{Expr, Formula, Rel};
//! let (x, y) = (Expr::sym("xo"), Expr::sym("yo"));
//! // xo^2 + yo^2 <= r^2
//! let disc = Formula::rel(x.powi(2) + y.powi(2), Rel::Le, Expr::sym("r").powi(2));
//! let region = compile(&disc, &["r".to_string()]).unwrap();
//! let program = region.program().unwrap();
//! let mut scratch = vec![0.0; program.n_regs()];
//! assert_eq!(program.eval(&[2.0], 1.0, 1.0, &mut scratch), Ok(true));
//! assert_eq!(program.eval(&[2.0], 2.0, 1.0, &mut scratch), Ok(false));
//! ```

use crate::cost::{half, order_by_cost, PROGRAM};
use corners_detect::program::{Cmp, Op, Program, ProgramError, Reg};
use corners_expr::dag::{Dag, ENode, ExprId, FNode, FormulaId};
use corners_expr::{Expr, Formula, Func, Rel};
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// A compiled region: the owned parts of a [`Program`], with the parameter names. Its serde
/// form (see [`CompiledRegion::to_json`]) is what `corners region --format program` prints.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct CompiledRegion {
    /// Parameter names in the order [`Program::eval`] takes their values.
    pub params: Vec<String>,
    /// Number of registers (`xo`, `yo`, the parameters, then temporaries).
    pub n_regs: usize,
    /// Constants read by [`Op::Const`] and [`Op::OddRoot`].
    pub consts: Vec<f64>,
    /// The instructions.
    pub code: Vec<Op>,
}

/// Why a formula could not be compiled.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CompileError {
    /// The formula has a free symbol that is neither `xo`, `yo` nor a parameter: instantiate
    /// it (`--set NAME=VALUE`) or list it among the parameters.
    #[error("the symbol `{0}` is neither xo, yo nor a parameter")]
    UnknownSymbol(String),
    /// More than `u32::MAX` registers, constants or instructions.
    #[error("the formula is too large to compile")]
    TooLarge,
}

impl CompiledRegion {
    /// The validated program view (validation fails only for a hand-edited or corrupted
    /// region, e.g. one read back from JSON).
    pub fn program(&self) -> Result<Program<'_>, ProgramError> {
        Program::new(&self.code, &self.consts, self.n_regs, self.params.len())
    }

    /// The JSON form, one instruction per line:
    /// `{"params": [...], "n_regs": N, "consts": [...], "code": [{"add": {"dst": 3, "a": 0, "b": 2}}, ...]}`.
    /// It reads back with `serde_json::from_str::<CompiledRegion>`. (A non-finite constant,
    /// which only a rational beyond the `f64` range gives, prints as `null` and does not.)
    pub fn to_json(&self) -> String {
        let mut out = String::from("{\n");
        out += &format!("  \"params\": {},\n", json(&self.params));
        out += &format!("  \"n_regs\": {},\n", self.n_regs);
        out += &format!("  \"consts\": {},\n", json(&self.consts));
        out += "  \"code\": [";
        for (i, op) in self.code.iter().enumerate() {
            out += if i == 0 { "\n    " } else { ",\n    " };
            out += &json(op);
        }
        out += "\n  ]\n}\n";
        out
    }
}

fn json<T: Serialize>(v: &T) -> String {
    serde_json::to_string(v).expect("plain data serialises")
}

/// Compile `formula` (in `xo`, `yo` and `params`) to a program; see the module docs.
///
/// Errors: [`CompileError::UnknownSymbol`] for any other free symbol.
pub fn compile(formula: &Formula, params: &[String]) -> Result<CompiledRegion, CompileError> {
    let n_regs = u32::try_from(params.len() + 2).map_err(|_| CompileError::TooLarge)?;
    let dag = Dag::new(&order_by_cost(formula, &PROGRAM));
    let mut c = Compiler {
        dag: &dag,
        params,
        code: Vec::new(),
        consts: Vec::new(),
        const_index: HashMap::new(),
        n_regs,
        memo: HashMap::new(),
        undo: Vec::new(),
    };
    let (t, f) = c.cond(dag.root())?;
    if !t.is_empty() {
        c.patch(&t)?;
        c.code.push(Op::Ret { value: true });
    }
    if !f.is_empty() {
        c.patch(&f)?;
        c.code.push(Op::Ret { value: false });
    }
    u32::try_from(c.code.len()).map_err(|_| CompileError::TooLarge)?;
    Ok(CompiledRegion {
        params: params.to_vec(),
        n_regs: c.n_regs as usize,
        consts: c.consts,
        code: c.code,
    })
}

/// A jump field to fill in once its target is known.
#[derive(Clone, Copy, Debug)]
struct Patch {
    pc: usize,
    slot: Slot,
}

#[derive(Clone, Copy, Debug)]
enum Slot {
    Then,
    Other,
    Jump,
}

/// A hash-consing key: an instruction with its destination blanked, or a `piecewise`
/// expression (whose instructions are spread over branches).
#[derive(Clone, Debug, PartialEq, Eq, Hash)]
enum Key {
    Op(Op),
    Piecewise(ExprId),
    /// A root by its coefficients' registers and index.
    Root(Vec<Reg>, u32),
}

struct Compiler<'f> {
    dag: &'f Dag,
    params: &'f [String],
    code: Vec<Op>,
    consts: Vec<f64>,
    /// Constant index by bit pattern.
    const_index: HashMap<u64, u32>,
    n_regs: u32,
    /// The values available at the current point of the code, by key.
    memo: HashMap<Key, Reg>,
    /// Keys in insertion order, to close scopes.
    undo: Vec<Key>,
}

type Exits = (Vec<Patch>, Vec<Patch>);

const BLANK: Reg = Reg::MAX;

impl<'f> Compiler<'f> {
    fn mark(&self) -> usize {
        self.undo.len()
    }

    /// Forget every value computed since `mark`: they do not dominate what follows.
    fn close(&mut self, mark: usize) {
        for key in self.undo.drain(mark..) {
            self.memo.remove(&key);
        }
    }

    fn remember(&mut self, key: Key, reg: Reg) {
        if self.memo.insert(key.clone(), reg).is_none() {
            self.undo.push(key);
        }
    }

    fn fresh(&mut self) -> Result<Reg, CompileError> {
        let r = self.n_regs;
        self.n_regs = r.checked_add(1).ok_or(CompileError::TooLarge)?;
        if self.n_regs == BLANK {
            return Err(CompileError::TooLarge);
        }
        Ok(r)
    }

    /// The register of `make(dst)`, emitting it unless an equal instruction dominates here.
    fn value(&mut self, make: impl Fn(Reg) -> Op) -> Result<Reg, CompileError> {
        let key = Key::Op(make(BLANK));
        if let Some(&r) = self.memo.get(&key) {
            return Ok(r);
        }
        let dst = self.fresh()?;
        self.code.push(make(dst));
        self.remember(key, dst);
        Ok(dst)
    }

    /// A commutative binary operation: operands in a canonical order for the lookup
    /// (`a + b == b + a` and `a * b == b * a` hold exactly in IEEE arithmetic).
    fn commutative(
        &mut self,
        a: Reg,
        b: Reg,
        make: fn(Reg, Reg, Reg) -> Op,
    ) -> Result<Reg, CompileError> {
        let (a, b) = if a <= b { (a, b) } else { (b, a) };
        self.value(|dst| make(dst, a, b))
    }

    fn constant(&mut self, v: f64) -> Result<Reg, CompileError> {
        let k = self.const_index_of(v)?;
        self.value(|dst| Op::Const { dst, k })
    }

    fn const_index_of(&mut self, v: f64) -> Result<u32, CompileError> {
        if let Some(&k) = self.const_index.get(&v.to_bits()) {
            return Ok(k);
        }
        let k = u32::try_from(self.consts.len()).map_err(|_| CompileError::TooLarge)?;
        self.consts.push(v);
        self.const_index.insert(v.to_bits(), k);
        Ok(k)
    }

    fn emit_jump(&mut self, op: Op) -> usize {
        self.code.push(op);
        self.code.len() - 1
    }

    /// Point every jump in `patches` at the next instruction to be emitted.
    fn patch(&mut self, patches: &[Patch]) -> Result<(), CompileError> {
        let here = u32::try_from(self.code.len()).map_err(|_| CompileError::TooLarge)?;
        for p in patches {
            match (&mut self.code[p.pc], p.slot) {
                (Op::Branch { then, .. }, Slot::Then) => *then = here,
                (Op::Branch { other, .. }, Slot::Other) => *other = here,
                (Op::Jump { to }, Slot::Jump) => *to = here,
                (op, slot) => unreachable!("patch {slot:?} of {op:?}"),
            }
        }
        Ok(())
    }

    /// A constant condition: one jump, taken when it holds (`value`) or when it does not.
    fn constant_exits(&mut self, value: bool) -> Exits {
        let pc = self.emit_jump(Op::Jump { to: 0 });
        let jump = vec![Patch {
            pc,
            slot: Slot::Jump,
        }];
        if value {
            (jump, vec![])
        } else {
            (vec![], jump)
        }
    }

    /// Compile a condition; returns the jumps taken when it holds and when it does not.
    /// On return, the memo holds only values computed on every path through it.
    fn cond(&mut self, f: FormulaId) -> Result<Exits, CompileError> {
        let dag = self.dag;
        Ok(match dag.formula(f) {
            FNode::True => self.constant_exits(true),
            FNode::False => self.constant_exits(false),
            FNode::Rel(a, rel, b) => {
                let a = self.expr(*a)?;
                let b = self.expr(*b)?;
                let cmp = match rel {
                    Rel::Lt => Cmp::Lt,
                    Rel::Le => Cmp::Le,
                    Rel::Eq => Cmp::Eq,
                    Rel::Ne => Cmp::Ne,
                    Rel::Ge => Cmp::Ge,
                    Rel::Gt => Cmp::Gt,
                };
                let pc = self.emit_jump(Op::Branch {
                    a,
                    cmp,
                    b,
                    then: 0,
                    other: 0,
                });
                (
                    vec![Patch {
                        pc,
                        slot: Slot::Then,
                    }],
                    vec![Patch {
                        pc,
                        slot: Slot::Other,
                    }],
                )
            }
            // `not` swaps the exits (not the relation: `not (NaN < 0)` is true).
            FNode::Not(g) => {
                let (t, f) = self.cond(*g)?;
                (f, t)
            }
            FNode::And(ps) => {
                let (last, other) = self.junction(ps, true)?;
                (last, other)
            }
            FNode::Or(ps) => {
                let (last, other) = self.junction(ps, false)?;
                (other, last)
            }
        })
    }

    /// `and` (`is_and`: neutral `true`) or `or` (neutral `false`), operands already ordered by
    /// cost: each operand but the last continues to the next on the neutral value; returns
    /// (exits on neutral from the last operand, exits on the other value from any operand).
    fn junction(&mut self, ps: &'f [FormulaId], is_and: bool) -> Result<Exits, CompileError> {
        let dag = self.dag;
        let ops: Vec<FormulaId> = ps
            .iter()
            .copied()
            .filter(|&p| match dag.formula(p) {
                FNode::True => !is_and,
                FNode::False => is_and,
                _ => true,
            })
            .collect();
        if ops.is_empty() {
            let (t, f) = self.constant_exits(is_and);
            return Ok(if is_and { (t, f) } else { (f, t) });
        }
        let mut decided = Vec::new();
        let mut mark = None;
        let mut cont = Vec::new();
        for (i, &p) in ops.iter().enumerate() {
            if i > 0 {
                self.patch(&cont)?;
            }
            let (t, f) = self.cond(p)?;
            let (on_neutral, on_other) = if is_and { (t, f) } else { (f, t) };
            decided.extend(on_other);
            cont = on_neutral;
            if i == 0 {
                // The first operand always runs: its values dominate what follows.
                mark = Some(self.mark());
            }
        }
        if let Some(m) = mark {
            self.close(m);
        }
        Ok((cont, decided))
    }

    fn expr(&mut self, e: ExprId) -> Result<Reg, CompileError> {
        let dag = self.dag;
        match dag.expr(e) {
            node @ (ENode::Num(_) | ENode::Pi) => self.constant(const_value(node)),
            ENode::Sym(s) => match s.as_str() {
                "xo" => Ok(0),
                "yo" => Ok(1),
                _ => match self.params.iter().position(|p| p == s) {
                    Some(i) => Ok(2 + i as Reg),
                    None => Err(CompileError::UnknownSymbol(s.clone())),
                },
            },
            ENode::Add(ts) => self.sum(ts),
            ENode::Mul(fs) => self.product(fs),
            ENode::Pow(b, x) => self.power(*b, *x),
            ENode::Func(f, a) => {
                let a = self.expr(*a)?;
                let make: fn(Reg, Reg) -> Op = match f {
                    Func::Abs => |dst, a| Op::Abs { dst, a },
                    Func::Sin => |dst, a| Op::Sin { dst, a },
                    Func::Cos => |dst, a| Op::Cos { dst, a },
                    Func::Tan => |dst, a| Op::Tan { dst, a },
                    Func::Asin => |dst, a| Op::Asin { dst, a },
                    Func::Acos => |dst, a| Op::Acos { dst, a },
                    Func::Atan => |dst, a| Op::Atan { dst, a },
                    Func::Exp => |dst, a| Op::Exp { dst, a },
                    Func::Log => |dst, a| Op::Log { dst, a },
                };
                self.value(|dst| make(dst, a))
            }
            ENode::Piecewise(branches) => self.piecewise(e, branches),
            ENode::Root(coeffs, index) => self.root(coeffs, *index),
        }
    }

    /// `root_index(coeffs)`: the coefficients copied into consecutive registers, then
    /// [`Op::Root`] (the tree walk's `sign_change_root` on the same values).
    fn root(&mut self, coeffs: &'f [ExprId], index: u32) -> Result<Reg, CompileError> {
        let regs = coeffs
            .iter()
            .map(|&c| self.expr(c))
            .collect::<Result<Vec<Reg>, _>>()?;
        let key = Key::Root(regs.clone(), index);
        if let Some(&r) = self.memo.get(&key) {
            return Ok(r);
        }
        let n = u32::try_from(regs.len()).map_err(|_| CompileError::TooLarge)?;
        let mut base = None;
        for &c in &regs {
            let dst = self.fresh()?;
            base.get_or_insert(dst);
            self.code.push(Op::Copy { dst, a: c });
        }
        // No coefficient at all: the zero polynomial (one zero coefficient, the same value).
        let a = match base {
            Some(a) => a,
            None => self.constant(0.0)?,
        };
        let n = n.max(1);
        let dst = self.fresh()?;
        self.code.push(Op::Root { dst, a, n, index });
        self.remember(key, dst);
        Ok(dst)
    }

    /// `Formula::eval`'s product: `1.0 * f1 * f2 * ...`, left to right (`1.0 * f1 == f1`).
    fn product(&mut self, fs: &'f [ExprId]) -> Result<Reg, CompileError> {
        let mut acc = self.expr(fs[0])?;
        for &f in &fs[1..] {
            let r = self.expr(f)?;
            acc = self.value(|dst| Op::Mul { dst, a: acc, b: r })?;
        }
        Ok(acc)
    }

    /// A term of a sum as `(register, negated)`: `-c*x*y` (a negative leading coefficient) is
    /// `(c*x*y, true)`, exactly, since `(-c)*x == -(c*x)` in IEEE arithmetic.
    fn term(&mut self, t: ExprId) -> Result<(Reg, bool), CompileError> {
        let dag = self.dag;
        if let ENode::Mul(fs) = dag.expr(t) {
            if let Some(q) = dag.rational(fs[0]) {
                let c = const_value(dag.expr(fs[0]));
                let m = const_value(&ENode::Num(-q.clone()));
                if c < 0.0 && (-m).to_bits() == c.to_bits() {
                    let mut acc = if m == 1.0 {
                        self.expr(fs[1])?
                    } else {
                        let k = self.constant(m)?;
                        let r = self.expr(fs[1])?;
                        self.value(|dst| Op::Mul { dst, a: k, b: r })?
                    };
                    for &f in &fs[2..] {
                        let r = self.expr(f)?;
                        acc = self.value(|dst| Op::Mul { dst, a: acc, b: r })?;
                    }
                    return Ok((acc, true));
                }
            }
        }
        Ok((self.expr(t)?, false))
    }

    /// `Formula::eval`'s sum `0.0 + t1 + t2 + ...`. Starting from `t1` instead changes the
    /// result only when every term is `-0.0` (to `-0.0` instead of `+0.0`), which a final
    /// `+ 0.0` undoes ([`Op::AddZ`]); it is not needed when `t1` is a constant other than `-0.0`.
    fn sum(&mut self, ts: &'f [ExprId]) -> Result<Reg, CompileError> {
        let mut terms = Vec::with_capacity(ts.len());
        for &t in ts {
            terms.push(self.term(t)?);
        }
        let first = self.dag.expr(ts[0]);
        let first_is_const = matches!(first, ENode::Num(_) | ENode::Pi)
            && const_value(first).to_bits() != (-0.0f64).to_bits();
        // `-u + b` is `b - u`: swap the first two terms rather than negate.
        if terms[0].1 && terms.len() > 1 && !terms[1].1 {
            terms.swap(0, 1);
        }
        let (mut acc, neg) = terms[0];
        if neg {
            acc = self.value(|dst| Op::Neg { dst, a: acc })?;
        }
        let n = terms.len();
        for (i, &(r, neg)) in terms.iter().enumerate().skip(1) {
            let last = i + 1 == n && !first_is_const;
            acc = match (neg, last) {
                (false, false) => self.commutative(acc, r, |dst, a, b| Op::Add { dst, a, b })?,
                (false, true) => self.commutative(acc, r, |dst, a, b| Op::AddZ { dst, a, b })?,
                (true, false) => self.value(|dst| Op::Sub { dst, a: acc, b: r })?,
                (true, true) => self.value(|dst| Op::SubZ { dst, a: acc, b: r })?,
            };
        }
        Ok(acc)
    }

    /// `Formula::eval`'s power, dispatched on the exponent in the same way.
    fn power(&mut self, base: ExprId, exponent: ExprId) -> Result<Reg, CompileError> {
        let dag = self.dag;
        let a = self.expr(base)?;
        let Some(q) = dag.rational(exponent) else {
            let b = self.expr(exponent)?;
            return self.value(|dst| Op::Powf { dst, a, b });
        };
        let qf = const_value(dag.expr(exponent));
        if q.is_integer() {
            return match i32::try_from(q.numer()) {
                // `powi(1)` is `1.0 * a` and `powi(2)` is `1.0 * (a * a)`: exactly `a`, `a * a`.
                Ok(1) => Ok(a),
                Ok(2) => self.value(|dst| Op::Mul { dst, a, b: a }),
                Ok(n) => self.value(|dst| Op::Powi { dst, a, n }),
                Err(_) => {
                    let b = self.constant(qf)?;
                    self.value(|dst| Op::Powf { dst, a, b })
                }
            };
        }
        if *q == half() {
            return self.value(|dst| Op::Sqrt { dst, a });
        }
        if !q.denom().bit(0) {
            let b = self.constant(qf)?;
            return self.value(|dst| Op::Powf { dst, a, b });
        }
        let k = self.const_index_of(qf)?;
        let odd = q.numer().bit(0);
        self.value(|dst| Op::OddRoot { dst, a, k, odd })
    }

    /// First branch whose condition holds; [`Op::Fail`] if none does.
    fn piecewise(
        &mut self,
        e: ExprId,
        branches: &'f [(ExprId, FormulaId)],
    ) -> Result<Reg, CompileError> {
        let key = Key::Piecewise(e);
        if let Some(&r) = self.memo.get(&key) {
            return Ok(r);
        }
        let start = self.mark();
        let mut first_cond = None;
        let dst = self.fresh()?;
        let mut joins = Vec::new();
        let mut total = false;
        for &(value, cond) in branches {
            let taken = if *self.dag.formula(cond) == FNode::True {
                total = true;
                None
            } else {
                let (t, f) = self.cond(cond)?;
                self.patch(&t)?;
                Some(f)
            };
            // The first condition always runs: its values dominate the rest.
            first_cond.get_or_insert(self.mark());
            let m = self.mark();
            let r = self.expr(value)?;
            self.code.push(Op::Copy { dst, a: r });
            self.close(m);
            match taken {
                None => break,
                Some(f) => {
                    let pc = self.emit_jump(Op::Jump { to: 0 });
                    joins.push(Patch {
                        pc,
                        slot: Slot::Jump,
                    });
                    self.patch(&f)?;
                }
            }
        }
        if !total {
            self.code.push(Op::Fail);
        }
        self.patch(&joins)?;
        self.close(first_cond.unwrap_or(start));
        self.remember(key, dst);
        Ok(dst)
    }
}

/// The `f64` value `Formula::eval` gives a number or `pi`.
fn const_value(node: &ENode) -> f64 {
    let none: [(&str, f64); 0] = [];
    let e = match node {
        ENode::Num(q) => Expr::Num(q.clone()),
        ENode::Pi => Expr::Pi,
        _ => return f64::NAN,
    };
    e.eval(&none).unwrap_or(f64::NAN)
}

#[cfg(test)]
mod tests {
    use super::*;
    use corners_expr::Env;

    fn env(xo: f64, yo: f64) -> impl Env {
        let mut m = HashMap::new();
        m.insert("xo".to_string(), xo);
        m.insert("yo".to_string(), yo);
        m
    }

    fn agree(f: &Formula, points: &[(f64, f64)]) {
        let region = compile(f, &[]).unwrap();
        let p = region.program().unwrap();
        let mut s = vec![0.0; p.n_regs()];
        for &(x, y) in points {
            let want = f.eval(&env(x, y)).map_err(|_| ());
            let got = p.eval(&[], x, y, &mut s).map_err(|_| ());
            assert_eq!(got, want, "{f} at ({x}, {y})\n{}", region.to_json());
        }
    }

    #[test]
    fn shared_subexpressions_are_computed_once() {
        let x = Expr::sym("xo");
        let y = Expr::sym("yo");
        let s = (x.clone() - y.clone()).sqrt();
        let f = Formula::And(vec![
            Formula::rel(s.clone(), Rel::Le, Expr::int(3)),
            Formula::rel(s.clone() * x.clone(), Rel::Ge, Expr::int(1)),
        ]);
        let region = compile(&f, &[]).unwrap();
        let sqrts = region
            .code
            .iter()
            .filter(|op| matches!(op, Op::Sqrt { .. }))
            .count();
        assert_eq!(sqrts, 1, "{}", region.to_json());
        agree(&f, &[(4.0, 0.0), (10.0, 0.0), (0.0, 1.0), (0.5, 0.25)]);
    }

    #[test]
    fn not_of_nan_is_true_and_no_branch_fails() {
        let x = Expr::sym("xo");
        let f = Formula::Not(Box::new(Formula::rel(
            x.clone().sqrt(),
            Rel::Lt,
            Expr::int(1),
        )));
        agree(&f, &[(-1.0, 0.0), (0.25, 0.0), (4.0, 0.0)]);
        let pw = Expr::Piecewise(vec![(
            x.clone(),
            Formula::rel(x.clone(), Rel::Gt, Expr::zero()),
        )]);
        let f = Formula::Or(vec![
            Formula::rel(Expr::sym("yo"), Rel::Gt, Expr::int(5)),
            Formula::rel(pw, Rel::Lt, Expr::int(2)),
        ]);
        agree(&f, &[(1.0, 0.0), (3.0, 0.0), (-1.0, 0.0), (-1.0, 6.0)]);
    }

    #[test]
    fn unknown_symbols_are_rejected() {
        let f = Formula::rel(Expr::sym("q"), Rel::Lt, Expr::sym("xo"));
        assert_eq!(
            compile(&f, &[]),
            Err(CompileError::UnknownSymbol("q".into()))
        );
    }

    #[test]
    fn json_round_trips() {
        let x = Expr::sym("xo");
        let f = Formula::rel(x.clone().powi(3) + Expr::sym("a"), Rel::Le, Expr::sym("yo"));
        let region = compile(&f, &["a".to_string()]).unwrap();
        let back: CompiledRegion = serde_json::from_str(&region.to_json()).unwrap();
        assert_eq!(back, region);
    }
}
