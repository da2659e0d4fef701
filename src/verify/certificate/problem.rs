//! The certificate's cells: one problem (the formula, the pieces and the effective polygon,
//! enclosed in intervals) decided on an obstacle cell, the formula's side and the implicit side,
//! with the witness search and the boundary tests that explain an undecided cell.

use super::super::VerifyError;
use super::collect_atoms;
use crate::expr::{Expr, Formula, Interval};
use crate::lang::{Axis, Spec};
use crate::region::Region;

/// How much smaller than `h` an undecided cell with no boundary near it is split before it
/// counts as unexplained.
pub(super) const FINER: f64 = 64.0;

/// Pushes the two halves of `cell` across its longer side.
pub(super) fn split(cell: [f64; 4], stack: &mut Vec<[f64; 4]>) {
    let [a, b, c, d] = cell;
    if b - a >= d - c {
        let m = 0.5 * (a + b);
        stack.push([m, b, c, d]);
        stack.push([a, m, c, d]);
    } else {
        let m = 0.5 * (c + d);
        stack.push([a, b, m, d]);
        stack.push([a, b, c, m]);
    }
}

/// The implicit formulation's verdict on a whole cell.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum Implicit {
    /// Unsafe: piece `k` at `t0` covers the cell.
    Reached(usize, f64),
    /// Safe: no trajectory point reaches the cell.
    Missed,
}

impl Implicit {
    /// Whether a trajectory point reaches the cell.
    pub(super) fn is_unsafe(self) -> bool {
        matches!(self, Implicit::Reached(..))
    }

    /// The piece and parameter that reach the cell, if any.
    pub(super) fn witness(self) -> Option<(usize, f64)> {
        match self {
            Implicit::Reached(k, t0) => Some((k, t0)),
            Implicit::Missed => None,
        }
    }
}

/// A domain end of a piece: its enclosure and whether it belongs to the domain.
#[derive(Clone, Copy, Debug)]
struct End {
    value: Interval,
    inclusive: bool,
}

/// One piece, ready for interval evaluation.
struct PieceIv<'a> {
    var: Axis,
    name: &'static str,
    f: &'a Expr,
    lo: Option<End>,
    hi: Option<End>,
}

/// The spec and formula in the form the branch and bound evaluates.
pub(super) struct Problem<'a> {
    formula: &'a Formula,
    /// The formula's atoms (relations).
    atoms: Vec<&'a Formula>,
    pieces: Vec<PieceIv<'a>>,
    /// The effective polygon's edges, counterclockwise.
    edges: Vec<Edge>,
    /// Its extent `[xmin, xmax, ymin, ymax]`, rounded outward.
    extent: [f64; 4],
    /// The sub-ranges of the trajectory parameter still to examine in [`Problem::safe`]
    /// (one buffer for the whole run).
    t_stack: std::cell::RefCell<Vec<Interval>>,
}

/// An edge of the effective polygon from vertex `a`, for the cross products `e x (q - a)`.
struct Edge {
    /// The start vertex (enclosures).
    a: [Interval; 2],
    /// The edge vector `b - a` (enclosures, computed once).
    e: [Interval; 2],
    /// The midpoints of `a` and `e`, for the unrigorous search of a witness.
    approx: [f64; 4],
}

impl Edge {
    /// The edges of the polygon `poly` (vertex enclosures, in order); `None` when an edge
    /// vector has no enclosure.
    fn all(poly: &[[Interval; 2]]) -> Option<Vec<Edge>> {
        let mid = |i: Interval| 0.5 * (i.lo + i.hi);
        (0..poly.len())
            .map(|i| {
                let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
                let e = [b[0].sub(&a[0])?, b[1].sub(&a[1])?];
                Some(Edge {
                    a,
                    e,
                    approx: [mid(a[0]), mid(a[1]), mid(e[0]), mid(e[1])],
                })
            })
            .collect()
    }
}

/// The most sub-ranges of the trajectory parameter examined for one safe decision.
const T_BUDGET: usize = 2048;
/// Trajectory samples per piece when looking for a witness.
const WITNESS_SAMPLES: usize = 48;

fn iv(lo: f64, hi: f64) -> Interval {
    Interval { lo, hi }
}

impl<'a> Problem<'a> {
    pub(super) fn new(spec: &'a Spec, region: &'a Region) -> Result<Problem<'a>, VerifyError> {
        let free = |e: &Expr| e.free_symbols().into_iter().next();
        let constant = |e: &Expr| -> Result<Interval, VerifyError> {
            if let Some(s) = free(e) {
                return Err(VerifyError::Unset(s));
            }
            e.eval_interval(&|_| None).ok_or_else(|| {
                VerifyError::Certificate(format!("no enclosure of the constant {e}"))
            })
        };
        let mut poly = Vec::with_capacity(region.polygon.len());
        for (x, y) in &region.polygon {
            poly.push([constant(x)?, constant(y)?]);
        }
        if poly.len() < 3 {
            return Err(VerifyError::Certificate(
                "the effective polygon needs at least 3 vertices".into(),
            ));
        }
        // Orientation from the midpoints (the generator gives counterclockwise vertices).
        let mid = |p: &[Interval; 2]| (0.5 * (p[0].lo + p[0].hi), 0.5 * (p[1].lo + p[1].hi));
        let twice_area: f64 = (0..poly.len())
            .map(|i| {
                let (a, b) = (mid(&poly[i]), mid(&poly[(i + 1) % poly.len()]));
                a.0 * b.1 - a.1 * b.0
            })
            .sum();
        if twice_area < 0.0 {
            poly.reverse();
        }
        let extent = [
            poly.iter().map(|p| p[0].lo).fold(f64::INFINITY, f64::min),
            poly.iter()
                .map(|p| p[0].hi)
                .fold(f64::NEG_INFINITY, f64::max),
            poly.iter().map(|p| p[1].lo).fold(f64::INFINITY, f64::min),
            poly.iter()
                .map(|p| p[1].hi)
                .fold(f64::NEG_INFINITY, f64::max),
        ];
        let edges = Edge::all(&poly).ok_or_else(|| {
            VerifyError::Certificate("no enclosure of an edge of the effective polygon".into())
        })?;
        let mut pieces = Vec::with_capacity(spec.pieces.len());
        for p in &spec.pieces {
            let name = p.var.name();
            if let Some(s) = p.f.free_symbols().into_iter().find(|s| s != name) {
                return Err(VerifyError::Unset(s));
            }
            let end = |b: &Option<crate::lang::Bound>| -> Result<Option<End>, VerifyError> {
                b.as_ref()
                    .map(|b| {
                        Ok(End {
                            value: constant(&b.value)?,
                            inclusive: b.inclusive,
                        })
                    })
                    .transpose()
            };
            pieces.push(PieceIv {
                var: p.var,
                name,
                f: &p.f,
                lo: end(&p.lo)?,
                hi: end(&p.hi)?,
            });
        }
        if let Some(s) = region
            .formula
            .free_symbols()
            .into_iter()
            .find(|s| s != "xo" && s != "yo")
        {
            return Err(VerifyError::Unset(s));
        }
        let mut atoms = Vec::new();
        collect_atoms(&region.formula, &mut atoms);
        Ok(Problem {
            formula: &region.formula,
            atoms,
            pieces,
            edges,
            t_stack: std::cell::RefCell::new(Vec::new()),
            extent,
        })
    }

    /// The formula's value on every point of the cell, if one.
    pub(super) fn formula_on(&self, cell: [f64; 4]) -> Option<bool> {
        let (x, y) = (iv(cell[0], cell[1]), iv(cell[2], cell[3]));
        self.formula.eval_interval_where_defined(&|s| match s {
            "xo" => Some(x),
            "yo" => Some(y),
            _ => None,
        })
    }

    /// The implicit formulation's value on every point of the cell, if proved; `hint` (the
    /// formula's value) says which proof to try first.
    pub(super) fn implicit_on(&self, cell: [f64; 4], hint: Option<bool>) -> Option<Implicit> {
        if hint == Some(false) {
            if self.safe(cell) {
                return Some(Implicit::Missed);
            }
            return self.witness(cell);
        }
        if let Some(w) = self.witness(cell) {
            return Some(w);
        }
        self.safe(cell).then_some(Implicit::Missed)
    }

    /// The range of a piece's variable that can bring the polygon over the cell, within the
    /// piece's closed domain (enclosed outward), or `None` when empty.
    fn reach(&self, p: &PieceIv, cell: [f64; 4]) -> Option<Interval> {
        let (c, e) = match p.var {
            Axis::X => (iv(cell[0], cell[1]), iv(self.extent[0], self.extent[1])),
            Axis::Y => (iv(cell[2], cell[3]), iv(self.extent[2], self.extent[3])),
        };
        // t in c - e: from c.lo - e.hi to c.hi - e.lo.
        let mut r = c.sub(&e)?;
        if let Some(lo) = p.lo {
            r.lo = r.lo.max(lo.value.lo);
        }
        if let Some(hi) = p.hi {
            r.hi = r.hi.min(hi.value.hi);
        }
        (r.lo <= r.hi).then_some(r)
    }

    /// `cell - c(t)` for `t` in `t`, as two intervals: over the points of `t` where the piece
    /// is defined (`where_defined`; the others are no trajectory points), or over all of `t`
    /// (`None` unless it is defined everywhere on `t`).
    fn offset(
        &self,
        p: &PieceIv,
        cell: [f64; 4],
        t: Interval,
        where_defined: bool,
    ) -> Option<[Interval; 2]> {
        let env = |s: &str| (s == p.name).then_some(t);
        let v = if where_defined {
            p.f.eval_interval_where_defined(&env, &std::cell::Cell::new(false))?
        } else {
            p.f.eval_interval(&env)?
        };
        let (cx, cy) = match p.var {
            Axis::X => (t, v),
            Axis::Y => (v, t),
        };
        Some([
            iv(cell[0], cell[1]).sub(&cx)?,
            iv(cell[2], cell[3]).sub(&cy)?,
        ])
    }

    /// Enclosures of the edges' cross products `e_i x (q - p_i)` over the box `q` (positive
    /// inside: the polygon is counterclockwise).
    fn crosses(&self, q: &[Interval; 2]) -> impl Iterator<Item = Option<Interval>> + '_ {
        let q = *q;
        self.edges.iter().map(move |edge| {
            let dx = q[0].sub(&edge.a[0])?;
            let dy = q[1].sub(&edge.a[1])?;
            edge.e[0].mul(&dy)?.sub(&edge.e[1].mul(&dx)?)
        })
    }

    /// How deep the point `o - c_p(t)` lies in the polygon (the least cross product, positive
    /// inside), in plain `f64`: only the search for a witness reads it, never a proof.
    fn depth(&self, p: &PieceIv, o: [f64; 2], t: f64) -> f64 {
        let v = p.f.eval(&[(p.name, t)]).unwrap_or(f64::NAN);
        let (cx, cy) = match p.var {
            Axis::X => (t, v),
            Axis::Y => (v, t),
        };
        let (dx, dy) = (o[0] - cx, o[1] - cy);
        let d = self
            .edges
            .iter()
            .map(|e| {
                let [ax, ay, ex, ey] = e.approx;
                ex * (dy - ay) - ey * (dx - ax)
            })
            .fold(f64::INFINITY, f64::min);
        if d.is_nan() {
            f64::NEG_INFINITY
        } else {
            d
        }
    }

    /// Whether every point of the box `q` is in the closed polygon.
    fn inside(&self, q: &[Interval; 2]) -> bool {
        self.crosses(q).all(|c| c.is_some_and(|c| c.lo >= 0.0))
    }

    /// Whether no point of the box `q` is in the closed polygon (a separating axis).
    fn outside(&self, q: &[Interval; 2]) -> bool {
        let e = self.extent;
        q[0].hi < e[0]
            || q[0].lo > e[1]
            || q[1].hi < e[2]
            || q[1].lo > e[3]
            || self.crosses(q).any(|c| c.is_some_and(|c| c.hi < 0.0))
    }

    /// Whether `t0` is proved to lie in the piece's domain.
    fn in_domain(p: &PieceIv, t0: f64) -> bool {
        let above = p.lo.is_none_or(|lo| {
            if lo.inclusive {
                t0 >= lo.value.hi
            } else {
                t0 > lo.value.hi
            }
        });
        let below = p.hi.is_none_or(|hi| {
            if hi.inclusive {
                t0 <= hi.value.lo
            } else {
                t0 < hi.value.lo
            }
        });
        above && below
    }

    /// One trajectory point that puts the polygon over the whole cell (the cell is unsafe).
    fn witness(&self, cell: [f64; 4]) -> Option<Implicit> {
        let centre = [0.5 * (cell[0] + cell[1]), 0.5 * (cell[2] + cell[3])];
        for (k, p) in self.pieces.iter().enumerate() {
            let Some(r) = self.reach(p, cell) else {
                continue;
            };
            // The deepest samples of the cell's centre, refined locally, then proved.
            let depth = |t: f64| self.depth(p, centre, t);
            let n = WITNESS_SAMPLES;
            let mut best = [(0.0, 0.0); WITNESS_SAMPLES + 1];
            for (k, b) in best.iter_mut().enumerate() {
                let t = r.lo + (r.hi - r.lo) * (k as f64) / (n as f64);
                *b = (depth(t), t);
            }
            best.sort_by(|a, b| b.0.total_cmp(&a.0));
            let step = (r.hi - r.lo) / (n as f64);
            for &(_, t) in best.iter().take(3) {
                // Golden-section refinement of the depth around the sample (one new
                // evaluation per step: the inner point of the kept part is reused).
                const G: f64 = 0.381_966_011_250_105_2; // (3 - sqrt 5) / 2
                let (mut a, mut b) = ((t - step).max(r.lo), (t + step).min(r.hi));
                let (mut m1, mut m2) = (a + G * (b - a), b - G * (b - a));
                let (mut d1, mut d2) = (depth(m1), depth(m2));
                for _ in 0..24 {
                    if d1 < d2 {
                        a = m1;
                        (m1, d1) = (m2, d2);
                        m2 = b - G * (b - a);
                        d2 = depth(m2);
                    } else {
                        b = m2;
                        (m2, d2) = (m1, d1);
                        m1 = a + G * (b - a);
                        d1 = depth(m1);
                    }
                }
                for t0 in [0.5 * (a + b), t] {
                    if Self::in_domain(p, t0)
                        && self
                            .offset(p, cell, iv(t0, t0), false)
                            .is_some_and(|q| self.inside(&q))
                    {
                        return Some(Implicit::Reached(k, t0));
                    }
                }
            }
        }
        None
    }

    /// Whether no trajectory point puts the polygon over any point of the cell (it is safe).
    fn safe(&self, cell: [f64; 4]) -> bool {
        let mut budget = T_BUDGET;
        let mut stack = self.t_stack.borrow_mut();
        for p in &self.pieces {
            let Some(r) = self.reach(p, cell) else {
                continue;
            };
            let tmin = (r.hi - r.lo) * 1e-9 + 1e-300;
            stack.clear();
            stack.push(r);
            while let Some(t) = stack.pop() {
                if self
                    .offset(p, cell, t, true)
                    .is_some_and(|q| self.outside(&q))
                {
                    continue;
                }
                let m = 0.5 * (t.lo + t.hi);
                if budget == 0 || t.hi - t.lo <= tmin || !(t.lo < m && m < t.hi) {
                    return false;
                }
                budget -= 1;
                stack.push(iv(m, t.hi));
                stack.push(iv(t.lo, m));
            }
        }
        true
    }

    /// The 3 x 3 grid points of `cell` grown by `h` on every side (its diameter is `delta`
    /// when the cell's sides are at most `h`).
    fn grid(cell: [f64; 4], h: f64) -> [[f64; 4]; 9] {
        let (x0, x1, y0, y1) = (cell[0] - h, cell[1] + h, cell[2] - h, cell[3] + h);
        std::array::from_fn(|k| {
            let x = x0 + (x1 - x0) * ((k / 3) as f64) / 2.0;
            let y = y0 + (y1 - y0) * ((k % 3) as f64) / 2.0;
            [x, x, y, y]
        })
    }

    /// Whether an atom of the formula changes truth value in the grown cell: two grid points
    /// where it is decided differently.
    pub(super) fn seam_near(&self, cell: [f64; 4], h: f64) -> bool {
        let points = Self::grid(cell, h);
        self.atoms.iter().any(|atom| {
            let mut seen = [false; 2];
            for &[x, _, y, _] in &points {
                let (x, y) = (iv(x, x), iv(y, y));
                let env = |s: &str| match s {
                    "xo" => Some(x),
                    "yo" => Some(y),
                    _ => None,
                };
                if let Some(b) = atom.eval_interval_where_defined(&env) {
                    seen[b as usize] = true;
                }
            }
            seen == [true; 2]
        })
    }

    /// Whether a boundary point of the formula's set or of the implicit set lies in the cell
    /// grown by `h` on every side: two of its 3 x 3 grid points get different point verdicts.
    /// The formula's verdicts first: they are cheap, and near the boundary they usually
    /// differ already.
    pub(super) fn boundary_near(&self, cell: [f64; 4], h: f64) -> bool {
        let points = Self::grid(cell, h);
        let differ = |verdict: &dyn Fn([f64; 4]) -> Option<bool>| {
            let mut seen = [false; 2];
            points.iter().any(|&point| {
                if let Some(b) = verdict(point) {
                    seen[b as usize] = true;
                }
                seen == [true; 2]
            })
        };
        differ(&|point| self.formula_on(point))
            || differ(&|point| self.implicit_on(point, None).map(Implicit::is_unsafe))
    }
}
