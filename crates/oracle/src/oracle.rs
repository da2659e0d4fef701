//! The oracle: certified classification of one obstacle position by adaptive bisection.

use crate::curve::const_value;
use crate::curve::{compile, Node};
use crate::interval::Iv;
use crate::interval::{down, up};
use crate::polygon::{effective_polygon, polygon_level, Pt};
use crate::{Rng, Verdict};
use corners_lang::{Axis, Spec};
use std::collections::HashMap;

/// One piece, compiled.
#[derive(Clone, Debug)]
pub(crate) struct OPiece {
    axis: Axis,
    f: Node,
    lo: f64,
    hi: f64,
}

/// The brute-force oracle of one numeric instance.
#[derive(Clone, Debug)]
pub struct Oracle {
    /// The effective polygon, counterclockwise.
    pub polygon: Vec<Pt>,
    /// Unit outward edge normals and support values `h_i = n_i . v_i`.
    normals: Vec<(f64, f64, f64)>,
    /// Support values of `P` in the directions `+x, -x, +y, -y`.
    axis_support: [f64; 4],
    /// Max vertex norm of `P`.
    pub radius: f64,
    pieces: Vec<OPiece>,
    /// Refinement budget (sub-intervals per piece and query).
    pub max_nodes: usize,
    /// Relative margin: `delta = margin * (1 + |xo| + |yo| + radius)`.
    pub margin: f64,
}

/// Counters of one query (for the curious; `classify_stats`).
#[derive(Clone, Copy, Debug, Default)]
pub struct QueryStats {
    /// Sub-intervals visited.
    pub nodes: usize,
    /// Whether a piece ran out of its refinement budget.
    pub exhausted: bool,
    /// Sub-intervals left undecided at the floating-point width limit.
    pub width_limited: usize,
    /// For an unsafe verdict: the piece index and the parameter `t` of a witness `c`.
    pub witness: Option<(usize, f64)>,
}

impl Oracle {
    /// The oracle of a fully numeric spec.
    pub fn new(spec: &Spec) -> Result<Oracle, String> {
        Oracle::with_params(spec, &[])
    }

    /// The oracle of `spec` with its parameters set to `params`.
    pub fn with_params(spec: &Spec, params: &[(&str, f64)]) -> Result<Oracle, String> {
        let env: HashMap<String, f64> = params.iter().map(|(k, v)| (k.to_string(), *v)).collect();
        for p in &spec.params {
            if !env.contains_key(&p.name) {
                return Err(format!("the parameter `{}` has no value", p.name));
            }
        }
        let polygon = effective_polygon(spec, &env)?;
        let n = polygon.len();
        let mut normals = Vec::with_capacity(n);
        for i in 0..n {
            let (a, b) = (polygon[i], polygon[(i + 1) % n]);
            let (ex, ey) = (b.0 - a.0, b.1 - a.1);
            let len = ex.hypot(ey);
            let (nx, ny) = (ey / len, -ex / len);
            // The support value: the max over all vertices (robust to rounding of the normal).
            normals.push((nx, ny, max_over(&polygon, |v| nx * v.0 + ny * v.1)));
        }
        let axis_support = [
            max_over(&polygon, |v| v.0),
            max_over(&polygon, |v| -v.0),
            max_over(&polygon, |v| v.1),
            max_over(&polygon, |v| -v.1),
        ];
        let radius = polygon.iter().map(|v| v.0.hypot(v.1)).fold(0.0, f64::max);
        let mut pieces = Vec::new();
        for p in &spec.pieces {
            let var = p.var.name();
            let f = compile(&p.f, var, &env)?;
            let lo = match &p.lo {
                Some(b) => const_value(&b.value, &env)?,
                None => f64::NEG_INFINITY,
            };
            let hi = match &p.hi {
                Some(b) => const_value(&b.value, &env)?,
                None => f64::INFINITY,
            };
            if lo > hi {
                return Err(format!("empty piece domain [{lo}, {hi}]"));
            }
            pieces.push(OPiece {
                axis: p.var,
                f,
                lo,
                hi,
            });
        }
        Ok(Oracle {
            polygon,
            normals,
            axis_support,
            radius,
            pieces,
            max_nodes: 20_000,
            margin: 1e-11,
        })
    }

    /// The certification margin at `o`.
    pub fn delta(&self, o: Pt) -> f64 {
        self.margin * (1.0 + o.0.abs() + o.1.abs() + self.radius)
    }

    /// The support value of `P` in the direction `u`.
    pub(crate) fn support(&self, u: Pt) -> f64 {
        self.polygon
            .iter()
            .map(|v| u.0 * v.0 + u.1 * v.1)
            .fold(f64::NEG_INFINITY, f64::max)
    }

    /// Decide whether the obstacle at `o` is in the unsafe region.
    pub fn classify(&self, o: Pt) -> Verdict {
        self.classify_stats(o).0
    }

    /// [`Oracle::classify`] with counters.
    pub fn classify_stats(&self, o: Pt) -> (Verdict, QueryStats) {
        let delta = self.delta(o);
        let mut stats = QueryStats::default();
        let mut verdict = Verdict::Safe;
        // Every relevant c has |c - O| <= radius; pad a little for rounding.
        let reach = self.radius * (1.0 + 1e-9) + delta;
        for (index, piece) in self.pieces.iter().enumerate() {
            let centre = match piece.axis {
                Axis::X => o.0,
                Axis::Y => o.1,
            };
            let lo = piece.lo.max(centre - reach);
            let hi = piece.hi.min(centre + reach);
            if lo > hi {
                continue;
            }
            match self.classify_piece(piece, lo, hi, o, delta, &mut stats) {
                Verdict::Unsafe => {
                    stats.witness = stats.witness.map(|(_, t)| (index, t));
                    return (Verdict::Unsafe, stats);
                }
                Verdict::Uncertain => verdict = Verdict::Uncertain,
                Verdict::Safe => {}
            }
        }
        (verdict, stats)
    }

    pub(crate) fn classify_piece(
        &self,
        piece: &OPiece,
        lo: f64,
        hi: f64,
        o: Pt,
        delta: f64,
        stats: &mut QueryStats,
    ) -> Verdict {
        for t in [lo, hi] {
            if self.witness(piece, t, o, delta) {
                stats.witness = Some((0, t));
                return Verdict::Unsafe;
            }
        }
        let mut uncertain = false;
        let mut stack = vec![(lo, hi)];
        let mut nodes = 0usize;
        while let Some((a, b)) = stack.pop() {
            nodes += 1;
            stats.nodes += 1;
            if nodes > self.max_nodes {
                stats.exhausted = true;
                return Verdict::Uncertain;
            }
            let m = 0.5 * a + 0.5 * b;
            if self.witness(piece, m, o, delta) {
                stats.witness = Some((0, m));
                return Verdict::Unsafe;
            }
            match self.examine(piece, a, b, o, delta) {
                Status::Separated => continue,
                Status::Ambiguous => {
                    uncertain = true;
                    continue;
                }
                Status::Open => {}
            }
            if !(m > a && m < b) || b - a <= 1e-14 * (1.0 + a.abs() + b.abs()) {
                stats.width_limited += 1;
                uncertain = true;
                continue;
            }
            stack.push((m, b));
            stack.push((a, m));
        }
        if uncertain {
            Verdict::Uncertain
        } else {
            Verdict::Safe
        }
    }

    /// Whether the trajectory point at parameter `t` puts `o` inside `c + P` by more than `delta`.
    pub(crate) fn witness(&self, piece: &OPiece, t: f64, o: Pt, delta: f64) -> bool {
        let Some((fv, _)) = piece.f.eval(Iv::point(t)) else {
            return false;
        };
        if !fv.is_finite() {
            return false;
        }
        // c in the box (t, fv) (or swapped): centre and half extents.
        let (cx, cy, rx, ry) = match piece.axis {
            Axis::X => (t, fv.mid(), 0.0, fv.rad()),
            Axis::Y => (fv.mid(), t, fv.rad(), 0.0),
        };
        let (px, py) = (o.0 - cx, o.1 - cy);
        self.normals
            .iter()
            .all(|&(nx, ny, h)| nx * px + ny * py + nx.abs() * rx + ny.abs() * ry - h <= -delta)
    }

    /// What the enclosures of the curve over `[a, b]` say about `o`.
    pub(crate) fn examine(&self, piece: &OPiece, a: f64, b: f64, o: Pt, delta: f64) -> Status {
        let t = Iv::exact(a, b);
        let Some((fv, fd)) = piece.f.eval(t) else {
            // Undefined on all of [a, b]: no trajectory points there.
            return Status::Separated;
        };
        let m = 0.5 * a + 0.5 * b;
        let hw = up((m - a).max(b - m));
        let tight = 0.25 * delta;
        let mut status = Status::Open;
        // 1. The bounding box.
        if fv.is_finite() {
            let e = Enclosure {
                base: (t.mid(), fv.mid()),
                dir: (0.0, 0.0),
                s: (0.0, 0.0),
                r: (up(t.rad()), fv.rad()),
            };
            let g = self.gap(e.map(piece.axis), o);
            if g > delta {
                return Status::Separated;
            }
            if g > -delta && e.r.0 <= tight && e.r.1 <= tight {
                status = Status::Ambiguous;
            }
        }
        let fm = match piece.f.eval(Iv::point(m)) {
            Some((v, _)) if v.is_finite() => v,
            _ => return status,
        };
        // 2. The mean-value parallelogram along (1, f'): every point of its segment is within
        //    `r` of the curve (same t), so a small `r` makes it tight.
        if fd.is_finite() {
            let e = Enclosure {
                base: (m, fm.mid()),
                dir: (1.0, fd.mid()),
                s: (-hw, hw),
                r: (0.0, up(hw * fd.rad() + fm.rad())),
            };
            let g = self.gap(e.map(piece.axis), o);
            if g > delta {
                return Status::Separated;
            }
            if g > -delta && e.r.1 <= tight {
                status = Status::Ambiguous;
            }
        }
        // 3. Where f is strictly monotone: the same for the inverse function, along (g', 1).
        //    (1/[d, inf] = [0, 1/d] and 1/[-inf, -d] = [-1/d, 0] are finite.)
        if (fd.lo > 0.0 || fd.hi < 0.0) && fv.is_finite() {
            let g = fd.recip();
            if g.is_finite() {
                let s = (down(fv.lo - fm.hi), up(fv.hi - fm.lo));
                let smax = s.0.abs().max(s.1.abs());
                let e = Enclosure {
                    base: (m, fm.mid()),
                    dir: (g.mid(), 1.0),
                    s,
                    r: (up(smax * g.rad()), fm.rad()),
                };
                if self.gap(e.map(piece.axis), o) > delta {
                    return Status::Separated;
                }
            }
        }
        status
    }

    /// The largest gap `u . o - h_{K+P}(u)` over the unit edge normals `u` of `K + P` (`K` a
    /// segment plus a box): positive iff `o` is outside `K + P`, and then at most its distance;
    /// a gap above `-delta` rules out any `c` in `K` with `o` `delta`-deep in `c + P` (the
    /// disk of radius `delta` around a `delta`-deep point lies in `c + P`).
    pub(crate) fn gap(&self, k: Enclosure, o: Pt) -> f64 {
        let (bx, by) = k.base;
        let hk = |u: Pt| -> f64 {
            let ud = u.0 * k.dir.0 + u.1 * k.dir.1;
            u.0 * bx
                + u.1 * by
                + (k.s.0 * ud).max(k.s.1 * ud)
                + u.0.abs() * k.r.0
                + u.1.abs() * k.r.1
        };
        let g = |u: Pt, hp: f64| u.0 * o.0 + u.1 * o.1 - hk(u) - hp;
        let mut best = f64::NEG_INFINITY;
        for &(nx, ny, h) in &self.normals {
            best = best.max(g((nx, ny), h));
        }
        let axes = [(1.0, 0.0), (-1.0, 0.0), (0.0, 1.0), (0.0, -1.0)];
        for (u, hp) in axes.iter().zip(self.axis_support) {
            best = best.max(g(*u, hp));
        }
        let len = k.dir.0.hypot(k.dir.1);
        if len > 0.0 && len.is_finite() && k.s.1 > k.s.0 {
            let n = (-k.dir.1 / len, k.dir.0 / len);
            for u in [n, (-n.0, -n.1)] {
                best = best.max(g(u, self.support(u)));
            }
        }
        if best.is_nan() {
            f64::NEG_INFINITY
        } else {
            best
        }
    }

    /// The trajectory point of piece `index` at parameter `t`.
    pub fn trajectory_point(&self, index: usize, t: f64) -> Pt {
        let p = &self.pieces[index];
        let v = p.f.value(t);
        match p.axis {
            Axis::X => (t, v),
            Axis::Y => (v, t),
        }
    }

    /// For an unsafe verdict, the depth of `o` in `c + P` at the witness `c` found.
    pub fn witness_depth(&self, o: Pt) -> Option<f64> {
        let (_, st) = self.classify_stats(o);
        let (i, t) = st.witness?;
        let c = self.trajectory_point(i, t);
        Some(-polygon_level(&self.polygon, (o.0 - c.0, o.1 - c.1)))
    }

    /// A human-readable account of the verdict at `o` (for failure reports).
    pub fn explain(&self, o: Pt) -> String {
        let (v, st) = self.classify_stats(o);
        match st.witness {
            Some((i, t)) => {
                let c = self.trajectory_point(i, t);
                format!(
                    "{v:?}: piece {} at {}={t:.17e} gives c = ({:.17e}, {:.17e}); o - c = ({:.6e}, {:.6e}) is inside P at depth {:.3e}",
                    i + 1,
                    self.pieces[i].axis.name(),
                    c.0,
                    c.1,
                    o.0 - c.0,
                    o.1 - c.1,
                    -polygon_level(&self.polygon, (o.0 - c.0, o.1 - c.1))
                )
            }
            None => format!(
                "{v:?} ({} sub-intervals, budget exhausted: {})",
                st.nodes, st.exhausted
            ),
        }
    }

    /// A point within about `tol` of the boundary on the segment from `a` (unsafe) to `b`
    /// (safe), by bisection; stops early where the oracle is uncertain.
    pub fn boundary_point(&self, a: Pt, b: Pt, tol: f64) -> Pt {
        let (mut a, mut b) = (a, b);
        for _ in 0..200 {
            if (a.0 - b.0).hypot(a.1 - b.1) <= tol {
                break;
            }
            let m = (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1));
            match self.classify(m) {
                Verdict::Unsafe => a = m,
                Verdict::Safe => b = m,
                Verdict::Uncertain => return m,
            }
        }
        (0.5 * (a.0 + b.0), 0.5 * (a.1 + b.1))
    }

    /// About `n` obstacles within 1e-10 to 1e-4 of the unsafe region's boundary, on both
    /// sides: bisect between an unsafe point (a trajectory point plus an interior point of the
    /// polygon) and a safe point on a random ray from it, then step off the boundary.
    pub fn near_boundary_points(&self, rng: &mut Rng, n: usize) -> Vec<Pt> {
        let w = self.window(6.0, 1.0);
        let samples = self.trajectory_samples(64, 6.0);
        let diag = (w.1 - w.0).hypot(w.3 - w.2);
        let mut pts = Vec::with_capacity(n + 10);
        let mut guard = 0;
        while pts.len() < n && guard < 50 * n.max(1) {
            guard += 1;
            let c = samples[rng.int(0, samples.len() as i64 - 1) as usize];
            let (mut ix, mut iy, mut tw) = (0.0, 0.0, 0.0);
            for v in &self.polygon {
                let wgt = rng.unit() + 0.05;
                ix += wgt * v.0;
                iy += wgt * v.1;
                tw += wgt;
            }
            let u = (c.0 + ix / tw, c.1 + iy / tw);
            if self.classify(u) != Verdict::Unsafe {
                continue;
            }
            let th = rng.range(0.0, std::f64::consts::TAU);
            let dir = (th.cos(), th.sin());
            let mut r = 0.25 * self.radius.max(0.1);
            let mut safe = None;
            while r < 2.0 * diag + 4.0 * self.radius {
                let p = (u.0 + r * dir.0, u.1 + r * dir.1);
                if self.classify(p) == Verdict::Safe {
                    safe = Some(p);
                    break;
                }
                r *= 2.0;
            }
            let Some(safe) = safe else { continue };
            let b = self.boundary_point(u, safe, 1e-13);
            for _ in 0..10 {
                let d = rng.log_range(1e-10, 1e-4) * if rng.chance(0.5) { 1.0 } else { -1.0 };
                pts.push((b.0 + d * dir.0, b.1 + d * dir.1));
            }
        }
        pts
    }

    /// Points on the trajectory (for windows and plots): `per_piece` samples of each piece,
    /// unbounded ends truncated to `tail` beyond the finite end (or around 0).
    pub fn trajectory_samples(&self, per_piece: usize, tail: f64) -> Vec<Pt> {
        let mut out = Vec::new();
        for p in &self.pieces {
            let (lo, hi) = match (p.lo.is_finite(), p.hi.is_finite()) {
                (true, true) => (p.lo, p.hi),
                (true, false) => (p.lo, p.lo + tail),
                (false, true) => (p.hi - tail, p.hi),
                (false, false) => (-tail, tail),
            };
            for k in 0..per_piece.max(2) {
                let t = lo + (hi - lo) * k as f64 / (per_piece.max(2) - 1) as f64;
                let v = p.f.value(t);
                if v.is_finite() {
                    out.push(match p.axis {
                        Axis::X => (t, v),
                        Axis::Y => (v, t),
                    });
                }
            }
        }
        out
    }

    /// The bounding box `(xmin, xmax, ymin, ymax)` of the trajectory samples, grown by the
    /// polygon's radius plus `pad`.
    pub fn window(&self, tail: f64, pad: f64) -> (f64, f64, f64, f64) {
        let s = self.trajectory_samples(400, tail);
        let g = self.radius + pad;
        let xmin = s.iter().map(|p| p.0).fold(f64::INFINITY, f64::min) - g;
        let xmax = s.iter().map(|p| p.0).fold(f64::NEG_INFINITY, f64::max) + g;
        let ymin = s.iter().map(|p| p.1).fold(f64::INFINITY, f64::min) - g;
        let ymax = s.iter().map(|p| p.1).fold(f64::NEG_INFINITY, f64::max) + g;
        (xmin, xmax, ymin, ymax)
    }
}

/// What the enclosures of a sub-interval say.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Status {
    /// `o` is farther than `delta` from `c + P` for every `c` of the sub-interval.
    Separated,
    /// No `c` of the sub-interval has `o` `delta`-deep in `c + P`, and a tight enclosure is
    /// within `delta` of `o`: refining cannot decide it (the point is within about `delta` of
    /// the boundary of this part's sweep).
    Ambiguous,
    /// Refine.
    Open,
}

/// A convex enclosure of a piece of curve: `base + s dir + box(r)`, `s` in `[s.0, s.1]`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Enclosure {
    base: Pt,
    dir: Pt,
    s: Pt,
    r: Pt,
}

impl Enclosure {
    /// From `(t, f)` coordinates to `(x, y)`.
    pub(crate) fn map(self, axis: Axis) -> Enclosure {
        match axis {
            Axis::X => self,
            Axis::Y => Enclosure {
                base: (self.base.1, self.base.0),
                dir: (self.dir.1, self.dir.0),
                s: self.s,
                r: (self.r.1, self.r.0),
            },
        }
    }
}

/// The largest `f(v)` over the vertices `v` of `polygon` (a support value).
fn max_over(polygon: &[Pt], f: impl Fn(&Pt) -> f64) -> f64 {
    polygon.iter().map(f).fold(f64::NEG_INFINITY, f64::max)
}
