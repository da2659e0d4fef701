//! The result of generation and its entry point (Eq. 6).

use crate::active_corners::{active_corners, band, SubInterval};
use crate::decide::{Decider, Memo};
use crate::polygon::Polygon;
use crate::trajectory::LocalPiece;
use crate::transition::transition_points;
use crate::witness::Pool;
use corners_expr::{Assumptions, Expr, Formula};
use corners_lang::Spec;
use serde::{Deserialize, Serialize};
use std::rc::Rc;

/// The symbol of the obstacle's x coordinate in generated formulas.
pub const XO: &str = "xo";
/// The symbol of the obstacle's y coordinate in generated formulas.
pub const YO: &str = "yo";

/// A point of a piece where the tangent is parallel to a polygon side.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct TransitionPoint {
    /// Index of the piece in the spec.
    pub piece: usize,
    /// Value of the piece's independent variable.
    pub t: Expr,
    /// The trajectory point `(x, y)`.
    pub point: (Expr, Expr),
}

/// The polygon placed at a transition point or piece endpoint (Sec. III-C), as a formula.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Notch {
    /// The trajectory point the polygon is placed at.
    pub at: (Expr, Expr),
    /// `O in at + P`, as linear inequalities in `xo`, `yo`.
    pub formula: Formula,
}

/// Sizes of a generated region.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Stats {
    /// Trajectory pieces.
    pub pieces: usize,
    /// Transition points (endpoints excluded).
    pub transition_points: usize,
    /// Top-level disjuncts of the formula.
    pub clauses: usize,
    /// Relations in the formula.
    pub atoms: usize,
    /// Parameter-ordering cases (1 for a numeric instance).
    pub cases: usize,
}

/// A generated unsafe region.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Region {
    /// Parameter names in declaration order (the leading arguments of exports).
    pub params: Vec<String>,
    /// Counterclockwise vertices of the effective polygon (vehicle + reflected obstacle).
    pub polygon: Vec<(Expr, Expr)>,
    /// Transition points of every piece, in order along each piece.
    pub transition_points: Vec<TransitionPoint>,
    /// Notches at transition points and piece endpoints.
    pub notches: Vec<Notch>,
    /// `unsafe(xo, yo)`: Eq. 6, exactly the implicit formulation.
    pub formula: Formula,
    /// Sizes.
    pub stats: Stats,
}

/// Why generation failed.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum RegionError {
    /// The generator does not handle this input.
    #[error("unsupported: {0}")]
    Unsupported(String),
    /// The vehicle or obstacle polygon is degenerate.
    #[error("bad polygon: {0}")]
    Polygon(String),
    /// Too many cases of parameter orderings.
    #[error("too many cases: {0}")]
    TooManyCases(String),
    /// Internal: the guards of a case contradict the assumptions (the case is dropped).
    #[error("the assumptions of this case contradict each other")]
    Infeasible,
    /// A piece is not a finite real number somewhere on its domain.
    #[error("piece {} is undefined at {} (its value is not a finite real number)", .piece + 1, short(*.at))]
    Undefined {
        /// Index of the piece.
        piece: usize,
        /// The value of the independent variable where it is undefined.
        at: f64,
    },
    /// A piece has no finite value at an end its domain excludes (`1/x` for `0 < x`).
    #[error("piece {} has no finite value at {var} = {at}, the open end of its domain: the unsafe region is closed, so each end of a domain must be a point of the curve; move the bound to where the piece is defined", .piece + 1)]
    OpenEnd {
        /// Index of the piece.
        piece: usize,
        /// The independent variable.
        var: String,
        /// The end, printed.
        at: String,
    },
    /// A piece's value is real but beyond the range of `f64`, in which formulas are evaluated.
    #[error("piece {} reaches about {value} at {at}, beyond the range of f64 (about 1.8e308) in which the region is evaluated; rescale the units", .piece + 1)]
    OutOfRange {
        /// Index of the piece.
        piece: usize,
        /// The value of the independent variable, printed.
        at: String,
        /// The piece's value there, printed.
        value: String,
    },
}

/// `x` printed briefly: in scientific notation when very large or small.
pub(crate) fn short(x: f64) -> String {
    if x != 0.0 && x.is_finite() && !(1e-6..1e16).contains(&x.abs()) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// How many runs of the generator (cases, feasible or not) a symbolic spec may take.
const MAX_RUNS: usize = 4096;

/// Generate the unsafe region of `spec` (Eq. 6).
///
/// A numeric spec gives one case. With symbolic parameters every comparison the assumptions
/// do not decide splits the generation into cases (see [`crate::decide`]); the formula is then
/// the disjunction of `guards and formula` over the feasible cases.
pub fn generate(spec: &Spec) -> Result<Region, RegionError> {
    if spec.params.is_empty() {
        let case = generate_case(spec, &mut Decider::numeric())?;
        return Ok(case.into_region(spec, Vec::new()));
    }
    let mut facts = Assumptions::new();
    for p in &spec.params {
        for a in &p.assumptions {
            facts.assume(a.clone());
        }
    }
    let pool = Rc::new(Pool::sample(&relevant_params(spec)));
    let memo = Memo::shared();
    let mut stack: Vec<Vec<bool>> = vec![Vec::new()];
    let mut cases: Vec<(Vec<Formula>, Case)> = Vec::new();
    let mut runs = 0;
    while let Some(script) = stack.pop() {
        runs += 1;
        if runs > MAX_RUNS {
            return Err(RegionError::TooManyCases(format!(
                "more than {MAX_RUNS} orderings of transition points and piece boundaries; add \
                 assumptions or instantiate parameters"
            )));
        }
        let mut d = Decider::symbolic(
            facts.clone(),
            script.clone(),
            Some(pool.clone()),
            Some(memo.clone()),
        );
        let result = generate_case(spec, &mut d);
        let taken = d.taken();
        for k in script.len()..taken.len() {
            let mut alt = taken[..k].to_vec();
            alt.push(!taken[k]);
            stack.push(alt);
        }
        match result {
            Ok(mut case) => {
                // Exact under this case's guards, which the disjunct conjoins with it.
                case.formula = case.formula.simplify_under(d.facts());
                cases.push((d.guards().to_vec(), case));
            }
            Err(RegionError::Infeasible) => {}
            Err(e) => return Err(e),
        }
    }
    let n = cases.len();
    let mut merged: Option<Case> = None;
    let mut disjuncts = Vec::with_capacity(n + 1);
    let mut covered = Vec::with_capacity(n);
    for (guards, case) in cases {
        covered.push(Formula::and(guards.iter().cloned()));
        disjuncts.push(Formula::and(
            guards.into_iter().chain([case.formula.clone()]),
        ));
        merged = Some(match merged {
            None => case,
            Some(mut m) => {
                for t in case.transitions {
                    if !m.transitions.contains(&t) {
                        m.transitions.push(t);
                    }
                }
                for nt in case.notches {
                    if !m.notches.iter().any(|x| x.at == nt.at) {
                        m.notches.push(nt);
                    }
                }
                m
            }
        });
    }
    let mut case = merged.ok_or(RegionError::Infeasible)?;
    // Transition points: simplified under the declared assumptions, multiplied out where
    // that is smaller (`(a/sqrt(q) + b/sqrt(q)) sqrt(q)` is `a + b`).
    let tidy = |e: &Expr| {
        let e = e.simplify_under(&facts);
        let expanded = e.expand().simplify_under(&facts);
        if expanded.node_count() < e.node_count() {
            expanded
        } else {
            e
        }
    };
    for t in &mut case.transitions {
        t.t = tidy(&t.t);
        t.point = (tidy(&t.point.0), tidy(&t.point.1));
    }
    // Parameter values outside every kept case (a case no witness satisfied, or values outside
    // the assumptions): unsafe everywhere, never a silent "safe".
    disjuncts.push(Formula::or(covered).not());
    case.formula = Formula::or(disjuncts);
    let mut region = case.into_region(spec, Vec::new());
    region.stats.cases = n;
    Ok(region)
}

/// The parameters the region can depend on: those in the shapes and pieces, and those linked
/// to them through assumptions (`param u < 1` and `param a < u` bound `a`). Witnesses are drawn
/// for these alone: 2,000 unused parameters made sampling take half a minute.
fn relevant_params(spec: &Spec) -> Vec<corners_lang::Param> {
    use corners_lang::Shape;
    let mut used = std::collections::BTreeSet::new();
    let mut shape = |s: &Shape| match s {
        Shape::Point => {}
        Shape::Rectangle { w, h } => {
            used.extend(w.free_symbols());
            used.extend(h.free_symbols());
        }
        Shape::Regular { r, .. } => used.extend(r.free_symbols()),
        Shape::Polygon(vs) => {
            for (x, y) in vs {
                used.extend(x.free_symbols());
                used.extend(y.free_symbols());
            }
        }
    };
    shape(&spec.vehicle);
    shape(&spec.obstacle);
    for p in &spec.pieces {
        used.extend(p.f.free_symbols());
        for b in [&p.lo, &p.hi].into_iter().flatten() {
            used.extend(b.value.free_symbols());
        }
    }
    loop {
        let before = used.len();
        for p in &spec.params {
            let mentioned: std::collections::BTreeSet<String> = p
                .assumptions
                .iter()
                .flat_map(Formula::free_symbols)
                .collect();
            if used.contains(&p.name) || mentioned.iter().any(|s| used.contains(s)) {
                used.insert(p.name.clone());
                used.extend(mentioned);
            }
        }
        if used.len() == before {
            break;
        }
    }
    spec.params
        .iter()
        .filter(|p| used.contains(&p.name))
        .cloned()
        .collect()
}

/// One case of generation: the region under one ordering of its split points.
struct Case {
    polygon: Vec<(Expr, Expr)>,
    transitions: Vec<TransitionPoint>,
    notches: Vec<Notch>,
    formula: Formula,
}

impl Case {
    fn into_region(self, spec: &Spec, _guards: Vec<Formula>) -> Region {
        let stats = Stats {
            pieces: spec.pieces.len(),
            transition_points: self.transitions.len(),
            clauses: match &self.formula {
                Formula::Or(ps) => ps.len(),
                Formula::False => 0,
                _ => 1,
            },
            atoms: self.formula.atom_count(),
            cases: 1,
        };
        Region {
            params: spec.params.iter().map(|p| p.name.clone()).collect(),
            polygon: self.polygon,
            transition_points: self.transitions,
            notches: self.notches,
            formula: self.formula,
            stats,
        }
    }
}

/// Eq. 6 for one case: bands between consecutive split points, and notches at split points.
fn generate_case(spec: &Spec, d: &mut Decider) -> Result<Case, RegionError> {
    let polygon = Polygon::effective(&spec.vehicle, &spec.obstacle, d)?;
    let o = (Expr::sym(XO), Expr::sym(YO));
    let mut transitions = Vec::new();
    let mut bands = Vec::new();
    let mut notches: Vec<Notch> = Vec::new();
    for (index, piece) in spec.pieces.iter().enumerate() {
        let piece = LocalPiece::new(index, piece)?;
        let inner = transition_points(&piece, &polygon, d)?;
        for t in &inner {
            transitions.push(TransitionPoint {
                piece: index,
                t: t.clone(),
                point: piece.point(t),
            });
        }
        // Split points: the finite domain ends and the transition points, in order.
        let mut ends: Vec<Option<Expr>> = vec![piece.lo.clone()];
        ends.extend(inner.into_iter().map(Some));
        ends.push(piece.hi.clone());
        for t in ends.iter().flatten() {
            let at = piece.point(t);
            if !notches.iter().any(|n| n.at == at) {
                let formula = polygon.contains(&at, &o);
                notches.push(Notch { at, formula });
            }
        }
        for w in ends.windows(2) {
            let (upper, lower) = active_corners(&piece, &polygon, w[0].as_ref(), w[1].as_ref(), d)?;
            let sub = SubInterval {
                t0: w[0].clone(),
                t1: w[1].clone(),
                upper,
                lower,
            };
            bands.push(band(&piece, &polygon, &sub, &o, d)?);
        }
    }
    let clauses: Vec<Formula> = bands
        .into_iter()
        .chain(notches.iter().map(|n| n.formula.clone()))
        .collect();
    Ok(Case {
        polygon: polygon.vertices.clone(),
        transitions,
        notches,
        formula: Formula::or(clauses),
    })
}
