//! The interval certificate: a rigorous branch and bound that the formula is the implicit
//! formulation over a window, for the pieces no SMT solver expresses (`sin`, `exp`, `pi`, ...).
//!
//! The implicit formulation (DESIGN.md) is `unsafe(O) <=> exists k, t in dom_k: O - c_k(t) in P`,
//! with `c_k(t) = (t, f_k(t))` for `y = f(x)` and `(f_k(t), t)` for `x = f(y)`, `P` the closed
//! effective polygon. Over a window `W` of obstacle positions, cells are halved (across the
//! longer side) until each is decided or its sides are at most `h = delta / (3 sqrt 2)`:
//!
//! - the **formula** is decided on a cell when its outward-rounded interval evaluation
//!   ([`Formula::eval_interval`]) gives one truth value for every point of the cell;
//! - the **implicit formulation** is decided *unsafe* on a cell `C` when one trajectory point
//!   `c(t0)`, `t0` an `f64` proved inside the piece's domain, has `C - c(t0)` inside `P` (every
//!   edge's cross product bounded below by 0 in interval arithmetic: the cross product is linear
//!   in the point, so the box's enclosure is tight up to rounding), and *safe* when, for every
//!   piece and every `t` of its closed domain that can reach `C`, `C - c(t)` misses `P`: the
//!   `t` range is bisected until each sub-range `T` has a separating axis, an edge of `P` with
//!   `C - c(T)` strictly outside it or a coordinate axis (the separating axis theorem: the box
//!   and `P` are convex, so these axes suffice);
//! - a cell where both are decided and agree is **proved**; where both are decided and differ
//!   it is a **refutation**: every point of the cell is a counterexample, proved by the same
//!   interval arithmetic, so no further confirmation is needed;
//! - a cell of side at most `h` still undecided is **near the boundary** when, on the 3 x 3
//!   grid of points of the cell grown by `h` on every side, two points get different point
//!   verdicts from the formula or from the implicit formulation: a boundary point of one of the
//!   two unsafe sets lies in the grown cell, whose diameter is `3 sqrt(2) h = delta`; it is
//!   **near a seam** when two grid points get different verdicts from one atom (relation) of
//!   the formula: interval evaluation cannot see that two clauses meet without a gap where
//!   their guards change (`xo <= 8 and ..` beside `xo >= 8 and ..`). Otherwise
//!   it is halved further, down to `h / 64`, and what is still undecided there is
//!   **unexplained**.
//!
//! The certificate **passes** when no cell is refuted or unexplained. Its statement: at every
//! point of `W` outside the near-boundary and near-seam cells the formula and the implicit
//! formulation agree, and every such cell lies within `delta` of the boundary of the formula's
//! unsafe set or of the implicit one, or of a seam of the formula (the report counts both). It says nothing outside `W` and nothing finer than `delta`: a wrong
//! formula whose error stays within `delta` of the boundary (a relation made strict, a constant
//! off by much less than `delta`) passes.
//!
//! Rounding: every enclosure is outward-rounded ([`crate::expr::interval`]: one ulp per
//! arithmetic operation, [`crate::expr::interval::LIBM_ULPS`] per transcendental function),
//! the cells' bounds and the witnesses `t0` are exact `f64` values, so each decision above
//! holds over the reals.
//!
//! Scale: no size or tolerance is absolute. Cells stop at `h` and `h / 64` (fractions of
//! `delta`), the trajectory parameter is bisected down to 1e-9 of its reachable range (plus
//! 1e-300, which only keeps that width positive), the witness search steps in fractions of the
//! same range, and rounding is by ulps. `tests/it/certificate_scales.rs` runs the certificate on
//! examples scaled by 1e-6 and 1e6 and moved to (1e7, 1e7), checking its cells against exact
//! arithmetic (it found the generator picking a wrong active corner at scale 1e-6, fixed in
//! `corners_region::active_corners`).

use super::VerifyError;
use crate::expr::{Child, Expr, Formula};
use crate::lang::Spec;
use crate::region::Region;
use std::fmt;
use std::time::Instant;

/// Options of [`certify`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CertificateOptions {
    /// The window `[xmin, xmax, ymin, ymax]` of obstacle positions (default: the plot's window).
    pub window: Option<[f64; 4]>,
    /// The distance to the boundary within which a cell may stay undecided (default: the
    /// window's longer side / 200).
    pub delta: Option<f64>,
    /// The most cells examined before giving up (the certificate then fails).
    pub max_cells: usize,
    /// Keep every proved cell in [`Certificate::proved_cells`] (for a check by exact
    /// arithmetic; off by default: a run proves up to millions of cells).
    pub record: bool,
}

impl Default for CertificateOptions {
    fn default() -> Self {
        CertificateOptions {
            window: None,
            delta: None,
            max_cells: 4_000_000,
            record: false,
        }
    }
}

/// Which way a refuted cell is wrong.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Disagreement {
    /// The formula says safe; the trajectory reaches every point of the cell.
    MissedDetection,
    /// The formula says unsafe; no trajectory point reaches any point of the cell.
    FalseAlarm,
}

/// A cell both sets are decided on (recorded with [`CertificateOptions::record`]).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ProvedCell {
    /// The closed cell `[xmin, xmax, ymin, ymax]`.
    pub cell: [f64; 4],
    /// Whether every point of it is unsafe (else every point is safe).
    pub unsafe_: bool,
    /// For an unsafe cell, the trajectory point that covers it: the piece's index in the spec
    /// and the `f64` value `t0` of its variable (`cell - c_k(t0)` lies inside `P`).
    pub witness: Option<(usize, f64)>,
}

/// The result of [`certify`]; its `Display` starts with the verdict line.
#[derive(Clone, Debug, PartialEq)]
pub struct Certificate {
    /// The window `[xmin, xmax, ymin, ymax]`.
    pub window: [f64; 4],
    /// The stated distance to the boundary.
    pub delta: f64,
    /// Cells where both sets are decided and agree.
    pub proved: usize,
    /// Their share of the window's area.
    pub proved_area: f64,
    /// Small undecided cells within `delta` of the boundary of one of the two unsafe sets.
    pub near_boundary: usize,
    /// Small undecided cells within `delta` of a seam of the formula (where one of its atoms
    /// changes truth value), with no boundary found near them.
    pub near_seam: usize,
    /// The share of the window's area of the cells near a boundary or a seam.
    pub near_area: f64,
    /// Smallest undecided cells with no boundary found near them (at most 16 listed).
    pub unexplained: Vec<[f64; 4]>,
    /// How many unexplained cells there are.
    pub unexplained_count: usize,
    /// A cell every point of which is a counterexample, and which way.
    pub refuted: Option<([f64; 4], Disagreement)>,
    /// For a refuted missed detection, the trajectory point that covers the cell (piece index
    /// and `t0`, as in [`ProvedCell::witness`]).
    pub refuted_witness: Option<(usize, f64)>,
    /// The proved cells, when [`CertificateOptions::record`] asked for them.
    pub proved_cells: Vec<ProvedCell>,
    /// Whether the cell budget ran out.
    pub exhausted: bool,
    /// Cells examined.
    pub cells: usize,
    /// Wall-clock seconds.
    pub seconds: f64,
}

impl Certificate {
    /// Whether the certificate holds: nothing refuted, unexplained or left unexamined.
    pub fn passed(&self) -> bool {
        self.refuted.is_none() && self.unexplained_count == 0 && !self.exhausted
    }

    /// The counterexample point (the centre of the refuted cell).
    pub fn counterexample(&self) -> Option<(f64, f64)> {
        self.refuted
            .map(|(c, _)| (0.5 * (c[0] + c[1]), 0.5 * (c[2] + c[3])))
    }
}

impl fmt::Display for Certificate {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let [x0, x1, y0, y1] = self.window;
        if let (Some((c, kind)), Some((xo, yo))) = (self.refuted, self.counterexample()) {
            let what = match kind {
                Disagreement::MissedDetection => {
                    "missed detection: the formula says safe, the trajectory reaches every point of"
                }
                Disagreement::FalseAlarm => {
                    "false alarm: the formula says unsafe, no trajectory point reaches any point of"
                }
            };
            writeln!(
                f,
                "counterexample: xo={xo:e} yo={yo:e} (proved by interval arithmetic)\n  {what} the cell [{:e}, {:e}] x [{:e}, {:e}]",
                c[0], c[1], c[2], c[3]
            )?;
        } else if self.passed() {
            writeln!(
                f,
                "certified: the formula is the implicit formulation on [{x0}, {x1}] x [{y0}, {y1}] except within delta = {:e} of the boundary or a seam",
                self.delta
            )?;
        } else if self.exhausted {
            writeln!(
                f,
                "unknown (certificate: the budget of {} cells ran out)",
                self.cells
            )?;
        } else {
            writeln!(
                f,
                "unknown (certificate: {} cells undecided with no boundary within delta = {:e})",
                self.unexplained_count, self.delta
            )?;
            for c in &self.unexplained {
                writeln!(
                    f,
                    "  undecided: [{:e}, {:e}] x [{:e}, {:e}]",
                    c[0], c[1], c[2], c[3]
                )?;
            }
        }
        write!(
            f,
            "  interval branch and bound over [{x0}, {x1}] x [{y0}, {y1}]: {} cells proved ({:.2} % of the area), {} within delta of the boundary and {} of a seam ({:.2} %), {} unexplained; {} cells examined in {:.2} s",
            self.proved,
            100.0 * self.proved_area,
            self.near_boundary,
            self.near_seam,
            100.0 * self.near_area,
            self.unexplained_count,
            self.cells,
            self.seconds
        )
    }
}

/// Certifies, by interval branch and bound, that `region.formula` is the implicit formulation
/// of `spec` on a window (see the module documentation for the statement).
pub fn certify(
    spec: &Spec,
    region: &Region,
    opts: &CertificateOptions,
) -> Result<Certificate, VerifyError> {
    let problem = Problem::new(spec, region)?;
    let window = match opts.window {
        Some(w) => w,
        None => crate::plot::default_window(spec, region),
    };
    let [x0, x1, y0, y1] = window;
    if !(window.iter().all(|v| v.is_finite()) && x0 < x1 && y0 < y1) {
        return Err(VerifyError::Certificate(format!(
            "the window {window:?} must be finite with xmin < xmax and ymin < ymax"
        )));
    }
    let delta = opts.delta.unwrap_or_else(|| (x1 - x0).max(y1 - y0) / 200.0);
    if !(delta.is_finite() && delta > 0.0) {
        return Err(VerifyError::Certificate(format!(
            "delta must be positive and finite, not {delta}"
        )));
    }
    let started = Instant::now();
    let h = delta / (3.0 * std::f64::consts::SQRT_2);
    let area = (x1 - x0) * (y1 - y0);
    let mut cert = Certificate {
        window,
        delta,
        proved: 0,
        proved_area: 0.0,
        near_boundary: 0,
        near_seam: 0,
        near_area: 0.0,
        unexplained: Vec::new(),
        unexplained_count: 0,
        refuted: None,
        refuted_witness: None,
        proved_cells: Vec::new(),
        exhausted: false,
        cells: 0,
        seconds: 0.0,
    };
    let mut stack = vec![window];
    while let Some(cell) = stack.pop() {
        cert.cells += 1;
        if cert.cells > opts.max_cells {
            cert.exhausted = true;
            break;
        }
        let share = (cell[1] - cell[0]) * (cell[3] - cell[2]) / area;
        let side = (cell[1] - cell[0]).max(cell[3] - cell[2]);
        let smallest = side <= h;
        let formula = problem.formula_on(cell);
        if formula.is_some() || smallest {
            match (formula, problem.implicit_on(cell, formula)) {
                (Some(a), Some(b)) if a == b.is_unsafe() => {
                    cert.proved += 1;
                    cert.proved_area += share;
                    if opts.record {
                        cert.proved_cells.push(ProvedCell {
                            cell,
                            unsafe_: a,
                            witness: b.witness(),
                        });
                    }
                    continue;
                }
                (Some(a), Some(b)) => {
                    let kind = if a {
                        Disagreement::FalseAlarm
                    } else {
                        Disagreement::MissedDetection
                    };
                    cert.refuted = Some((cell, kind));
                    cert.refuted_witness = b.witness();
                    break;
                }
                _ => {}
            }
        }
        if smallest {
            if problem.boundary_near(cell, h) {
                cert.near_boundary += 1;
                cert.near_area += share;
            } else if problem.seam_near(cell, h) {
                cert.near_seam += 1;
                cert.near_area += share;
            } else if side > h / FINER {
                // No boundary in sight: the cell may still be decided in smaller parts.
                split(cell, &mut stack);
            } else {
                cert.unexplained_count += 1;
                if cert.unexplained.len() < 16 {
                    cert.unexplained.push(cell);
                }
            }
            continue;
        }
        split(cell, &mut stack);
    }
    cert.seconds = started.elapsed().as_secs_f64();
    Ok(cert)
}

/// Pushes the relations of `f`, and the guards of the piecewise expressions in them, onto
/// `atoms`.
fn collect_atoms<'a>(f: &'a Formula, atoms: &mut Vec<&'a Formula>) {
    fn in_expr<'a>(e: &'a Expr, atoms: &mut Vec<&'a Formula>) {
        for c in e.children() {
            match c {
                Child::Expr(e) => in_expr(e, atoms),
                Child::Formula(f) => collect_atoms(f, atoms),
            }
        }
    }
    if matches!(f, Formula::Rel(..)) {
        atoms.push(f);
    }
    for c in f.children() {
        match c {
            Child::Expr(e) => in_expr(e, atoms),
            Child::Formula(f) => collect_atoms(f, atoms),
        }
    }
}

mod problem;
use problem::{split, Problem, FINER};
