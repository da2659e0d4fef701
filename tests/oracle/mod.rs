//! An independent brute-force oracle of the implicit formulation (DESIGN, "What it computes"):
//!
//! ```text
//! U = { O : there is a point c of the trajectory with O in c + P }
//! ```
//!
//! where `P` is the closed convex effective polygon: the vehicle's vertices, Minkowski-summed
//! with the reflected obstacle `-Q` when the obstacle has area (active-corners paper, App. B).
//!
//! Nothing here uses the region generator's geometry: the polygon, the convex hull, the
//! point-in-polygon test and the enclosures of the trajectory are written from scratch.
//!
//! [`Oracle::classify`] decides a point with a *certified* verdict. Each piece's parameter
//! interval (truncated to the window `|c - O| <= max vertex norm of P`, which holds every `c`
//! that can matter) is bisected adaptively. On a sub-interval the curve is enclosed, with an
//! outward-rounded interval arithmetic over the `Expr` tree (value and derivative, forward
//! mode), in three convex sets: its bounding box, a first-order (mean value) parallelogram
//! along the tangent, and, where the derivative has a fixed sign, the same parallelogram of the
//! inverse function (this one stays thin at vertical tangents). If one of them plus `P` is
//! separated from `O` by more than a margin `delta`, the sub-interval is safe; if the
//! sub-interval's midpoint `c` puts `O` inside `c + P` by more than `delta`, the point is unsafe;
//! otherwise it is bisected, down to a width limit (then that part is uncertain). The verdict is
//! `Unsafe` as soon as one witness is found, `Safe` when every sub-interval of every piece is
//! separated, else `Uncertain` (only points within about `delta` of the boundary).

#![allow(dead_code)]

pub mod random_instances;

use corners::expr::{Expr, Func};
use corners::lang::{Axis, Shape, Spec};
use std::collections::HashMap;
use std::fmt::Write as _;

/// The oracle's decision for one obstacle position.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Verdict {
    /// Certainly in `U` (inside some `c + P` by more than the margin).
    Unsafe,
    /// Certainly outside `U` (farther than the margin from every `c + P`).
    Safe,
    /// Within about the margin of the boundary, or the refinement budget ran out.
    Uncertain,
}

// ---------------------------------------------------------------------------------------------
// Interval arithmetic
// ---------------------------------------------------------------------------------------------

/// A closed interval `[lo, hi]` (possibly with infinite ends).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Iv {
    /// Lower end.
    pub lo: f64,
    /// Upper end.
    pub hi: f64,
}

/// Relative widening applied after every floating-point operation (a few ulps: covers the
/// correctly rounded basic operations and libm's transcendental functions).
const REL: f64 = 8.0 * f64::EPSILON;
/// Absolute widening (covers underflow).
const ABS: f64 = 1e-300;

fn down(x: f64) -> f64 {
    if x.is_nan() {
        f64::NEG_INFINITY
    } else if x.is_infinite() {
        x
    } else {
        x - x.abs() * REL - ABS
    }
}

fn up(x: f64) -> f64 {
    if x.is_nan() {
        f64::INFINITY
    } else if x.is_infinite() {
        x
    } else {
        x + x.abs() * REL + ABS
    }
}

impl Iv {
    /// `[lo, hi]`, widened outward by a few ulps.
    pub fn out(lo: f64, hi: f64) -> Iv {
        Iv {
            lo: down(lo),
            hi: up(hi),
        }
    }

    /// The exact interval `[lo, hi]` (no widening).
    pub fn exact(lo: f64, hi: f64) -> Iv {
        Iv { lo, hi }
    }

    /// The whole real line.
    pub fn entire() -> Iv {
        Iv {
            lo: f64::NEG_INFINITY,
            hi: f64::INFINITY,
        }
    }

    /// The point `x` (exact).
    pub fn point(x: f64) -> Iv {
        Iv { lo: x, hi: x }
    }

    fn is_finite(self) -> bool {
        self.lo.is_finite() && self.hi.is_finite()
    }

    fn contains_zero(self) -> bool {
        self.lo <= 0.0 && self.hi >= 0.0
    }

    fn mid(self) -> f64 {
        0.5 * self.lo + 0.5 * self.hi
    }

    fn rad(self) -> f64 {
        0.5 * self.hi - 0.5 * self.lo
    }

    fn hull(self, o: Iv) -> Iv {
        Iv {
            lo: self.lo.min(o.lo),
            hi: self.hi.max(o.hi),
        }
    }

    fn add(self, o: Iv) -> Iv {
        Iv::out(self.lo + o.lo, self.hi + o.hi)
    }

    fn neg(self) -> Iv {
        Iv {
            lo: -self.hi,
            hi: -self.lo,
        }
    }

    fn mul(self, o: Iv) -> Iv {
        let ps = [
            self.lo * o.lo,
            self.lo * o.hi,
            self.hi * o.lo,
            self.hi * o.hi,
        ];
        if ps.iter().any(|p| p.is_nan()) {
            // 0 * inf: stay sound.
            return Iv::entire();
        }
        let lo = ps.iter().copied().fold(f64::INFINITY, f64::min);
        let hi = ps.iter().copied().fold(f64::NEG_INFINITY, f64::max);
        Iv::out(lo, hi)
    }

    fn recip(self) -> Iv {
        if self.contains_zero() {
            return Iv::entire();
        }
        Iv::out(1.0 / self.hi, 1.0 / self.lo)
    }

    fn abs(self) -> Iv {
        if self.lo >= 0.0 {
            self
        } else if self.hi <= 0.0 {
            self.neg()
        } else {
            Iv {
                lo: 0.0,
                hi: (-self.lo).max(self.hi),
            }
        }
    }

    fn sign(self) -> Iv {
        if self.lo > 0.0 {
            Iv::point(1.0)
        } else if self.hi < 0.0 {
            Iv::point(-1.0)
        } else {
            Iv::exact(-1.0, 1.0)
        }
    }

    fn powi(self, n: i32) -> Iv {
        if n == 0 {
            return Iv::point(1.0);
        }
        if n < 0 {
            return self.powi(-n).recip();
        }
        let (a, b) = (self.lo.powi(n), self.hi.powi(n));
        if n % 2 == 1 || self.lo >= 0.0 {
            Iv::out(a, b)
        } else if self.hi <= 0.0 {
            Iv::out(b, a)
        } else {
            Iv::out(0.0, a.max(b))
        }
    }

    fn sin(self) -> Iv {
        use std::f64::consts::{FRAC_PI_2, TAU};
        if !self.is_finite() || self.hi - self.lo >= TAU {
            return Iv::exact(-1.0, 1.0);
        }
        // Widen the argument a little so that extrema near the ends are not missed.
        let w = 1e-12 * (1.0 + self.lo.abs().max(self.hi.abs()));
        let (lo, hi) = (self.lo - w, self.hi + w);
        let mut r = Iv::out(
            self.lo.sin().min(self.hi.sin()),
            self.lo.sin().max(self.hi.sin()),
        );
        let k = ((lo - FRAC_PI_2) / TAU).ceil();
        if FRAC_PI_2 + k * TAU <= hi {
            r.hi = 1.0;
        }
        let k = ((lo + FRAC_PI_2) / TAU).ceil();
        if -FRAC_PI_2 + k * TAU <= hi {
            r.lo = -1.0;
        }
        Iv {
            lo: r.lo.max(-1.0),
            hi: r.hi.min(1.0),
        }
    }

    fn cos(self) -> Iv {
        self.add(Iv::out(
            std::f64::consts::FRAC_PI_2,
            std::f64::consts::FRAC_PI_2,
        ))
        .sin()
    }
}

// ---------------------------------------------------------------------------------------------
// Compiled functions of one variable
// ---------------------------------------------------------------------------------------------

/// An expression of one variable, compiled for interval evaluation.
#[derive(Clone, Debug)]
enum Node {
    Const(Iv),
    Var,
    Add(Vec<Node>),
    Mul(Vec<Node>),
    /// `base ^ n`, integer `n`.
    Powi(Box<Node>, i32),
    /// `base ^ (p/q)`, `q > 1`, real odd roots of negative bases when `q` is odd.
    Powq(Box<Node>, i64, i64),
    Func(Func, Box<Node>),
}

/// The `f64` value of a constant expression.
fn const_value(e: &Expr, env: &HashMap<String, f64>) -> Result<f64, String> {
    e.eval(env)
        .map_err(|err| format!("cannot evaluate {e:?}: {err}"))
}

/// A rational's numerator and denominator as `i64`, if they fit.
fn ratio_parts(e: &Expr) -> Option<(i64, i64)> {
    let q = e.as_rational()?;
    let n = i64::try_from(q.numer()).ok()?;
    let d = i64::try_from(q.denom()).ok()?;
    Some((n, d))
}

fn compile(e: &Expr, var: &str, env: &HashMap<String, f64>) -> Result<Node, String> {
    let node = match e {
        Expr::Num(_) => {
            let v = const_value(e, env)?;
            Node::Const(Iv::out(v, v))
        }
        Expr::Pi => Node::Const(Iv::out(std::f64::consts::PI, std::f64::consts::PI)),
        Expr::Sym(s) if s == var => Node::Var,
        Expr::Sym(s) => {
            let v = *env
                .get(s)
                .ok_or_else(|| format!("the symbol `{s}` has no value"))?;
            Node::Const(Iv::point(v))
        }
        Expr::Add(ts) => Node::Add(
            ts.iter()
                .map(|t| compile(t, var, env))
                .collect::<Result<_, _>>()?,
        ),
        Expr::Mul(fs) => Node::Mul(
            fs.iter()
                .map(|f| compile(f, var, env))
                .collect::<Result<_, _>>()?,
        ),
        Expr::Pow(b, x) => {
            let base = Box::new(compile(b, var, env)?);
            match ratio_parts(x) {
                Some((n, 1)) if n.abs() <= i32::MAX as i64 => Node::Powi(base, n as i32),
                Some((p, q)) => Node::Powq(base, p, q),
                // b ^ x = exp(x log b) for b > 0.
                None => Node::Func(
                    Func::Exp,
                    Box::new(Node::Mul(vec![
                        compile(x, var, env)?,
                        Node::Func(Func::Log, base),
                    ])),
                ),
            }
        }
        Expr::Func(f, a) => Node::Func(*f, Box::new(compile(a, var, env)?)),
        Expr::Piecewise(_) => {
            return Err("piecewise trajectory functions are not supported by the oracle".into())
        }
        Expr::Root { .. } => {
            return Err("root_k in a trajectory function is not supported by the oracle".into())
        }
    };
    Ok(fold(node))
}

/// Fold constant subtrees into `Const` (evaluated with interval arithmetic).
fn fold(node: Node) -> Node {
    if node.is_const() {
        if let Some((v, _)) = node.eval(Iv::point(0.0)) {
            return Node::Const(v);
        }
    }
    node
}

impl Node {
    fn is_const(&self) -> bool {
        match self {
            Node::Const(_) => true,
            Node::Var => false,
            Node::Add(xs) | Node::Mul(xs) => xs.iter().all(Node::is_const),
            Node::Powi(b, _) | Node::Powq(b, _, _) | Node::Func(_, b) => b.is_const(),
        }
    }

    /// Enclosures of the value and the derivative over `t`; `None` when undefined on all of `t`.
    ///
    /// Where the expression is undefined on part of `t` (`sqrt` of a partly negative argument),
    /// the enclosures cover the part where it is defined.
    fn eval(&self, t: Iv) -> Option<(Iv, Iv)> {
        Some(match self {
            Node::Const(c) => (*c, Iv::point(0.0)),
            Node::Var => (t, Iv::point(1.0)),
            Node::Add(xs) => {
                let mut v = Iv::point(0.0);
                let mut d = Iv::point(0.0);
                for x in xs {
                    let (xv, xd) = x.eval(t)?;
                    v = v.add(xv);
                    d = d.add(xd);
                }
                (v, d)
            }
            Node::Mul(xs) => {
                let mut v = Iv::point(1.0);
                let mut d = Iv::point(0.0);
                for x in xs {
                    let (xv, xd) = x.eval(t)?;
                    d = d.mul(xv).add(v.mul(xd));
                    v = v.mul(xv);
                }
                (v, d)
            }
            Node::Powi(b, n) => {
                let (bv, bd) = b.eval(t)?;
                let v = bv.powi(*n);
                let d = Iv::point(*n as f64).mul(bv.powi(*n - 1)).mul(bd);
                (v, d)
            }
            Node::Powq(b, p, q) => {
                let (bv, bd) = b.eval(t)?;
                let v = powq(bv, *p, *q)?;
                let e = Iv::out(*p as f64 / *q as f64, *p as f64 / *q as f64);
                let dv = powq(bv, *p - *q, *q)?;
                (v, e.mul(dv).mul(bd))
            }
            Node::Func(f, a) => {
                let (av, ad) = a.eval(t)?;
                let (v, dv) = func(*f, av)?;
                (v, dv.mul(ad))
            }
        })
    }

    /// The plain `f64` value at `t` (NaN where undefined); for sampling only.
    fn value(&self, t: f64) -> f64 {
        match self.eval(Iv::point(t)) {
            Some((v, _)) => v.mid(),
            None => f64::NAN,
        }
    }
}

/// `x ^ (p/q)` over `x`, `q > 1` in lowest terms; real odd roots of negative bases for odd `q`.
fn powq(x: Iv, p: i64, q: i64) -> Option<Iv> {
    let e = p as f64 / q as f64;
    // phi is monotone on each half-line.
    let phi = |v: f64| -> f64 {
        let m = v.abs().powf(e);
        if v < 0.0 && p % 2 != 0 {
            -m
        } else {
            m
        }
    };
    if q % 2 == 0 {
        // Defined for x >= 0 only; monotone there (phi(0) = inf when p < 0).
        if x.hi < 0.0 {
            return None;
        }
        let (a, b) = (phi(x.lo.max(0.0)), phi(x.hi));
        return Some(Iv::out(a.min(b), a.max(b)));
    }
    if x.contains_zero() && p < 0 {
        return Some(Iv::entire());
    }
    let (a, b) = (phi(x.lo), phi(x.hi));
    let r = Iv::out(a.min(b), a.max(b));
    Some(if x.contains_zero() {
        r.hull(Iv::point(0.0))
    } else {
        r
    })
}

/// Value and derivative enclosures of `f` over `a`.
fn func(f: Func, a: Iv) -> Option<(Iv, Iv)> {
    use std::f64::consts::{FRAC_PI_2, PI};
    Some(match f {
        Func::Abs => (a.abs(), a.sign()),
        Func::Sin => (a.sin(), a.cos()),
        Func::Cos => (a.cos(), a.sin().neg()),
        Func::Tan => {
            if !a.is_finite() || a.hi - a.lo >= PI {
                return Some((Iv::entire(), Iv::entire()));
            }
            let w = 1e-12 * (1.0 + a.lo.abs().max(a.hi.abs()));
            let k = ((a.lo - w - FRAC_PI_2) / PI).ceil();
            if FRAC_PI_2 + k * PI <= a.hi + w {
                return Some((Iv::entire(), Iv::entire()));
            }
            let v = Iv::out(a.lo.tan(), a.hi.tan());
            (v, Iv::point(1.0).add(v.powi(2)))
        }
        Func::Asin | Func::Acos => {
            if a.hi < -1.0 || a.lo > 1.0 {
                return None;
            }
            let (lo, hi) = (a.lo.max(-1.0), a.hi.min(1.0));
            let inner = Iv::point(1.0).add(Iv::exact(lo, hi).powi(2).neg());
            let d = powq(inner, -1, 2)?;
            if f == Func::Asin {
                (Iv::out(lo.asin(), hi.asin()), d)
            } else {
                (Iv::out(hi.acos(), lo.acos()), d.neg())
            }
        }
        Func::Atan => (
            Iv::out(a.lo.atan(), a.hi.atan()),
            Iv::point(1.0).add(a.powi(2)).recip(),
        ),
        Func::Exp => {
            let v = Iv::out(a.lo.exp(), a.hi.exp());
            (v, v)
        }
        Func::Log => {
            if a.hi <= 0.0 {
                return None;
            }
            let lo = a.lo.max(0.0);
            (Iv::out(lo.ln(), a.hi.ln()), Iv::exact(lo, a.hi).recip())
        }
    })
}

// ---------------------------------------------------------------------------------------------
// Polygons
// ---------------------------------------------------------------------------------------------

/// A point or vector.
pub type Pt = (f64, f64);

fn cross(o: Pt, a: Pt, b: Pt) -> f64 {
    (a.0 - o.0) * (b.1 - o.1) - (a.1 - o.1) * (b.0 - o.0)
}

/// The convex hull, counterclockwise, without collinear points (Andrew's monotone chain).
pub fn convex_hull(points: &[Pt]) -> Vec<Pt> {
    let mut pts: Vec<Pt> = points.to_vec();
    pts.sort_by(|a, b| a.partial_cmp(b).unwrap_or(std::cmp::Ordering::Equal));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut lower: Vec<Pt> = Vec::new();
    for &p in &pts {
        while lower.len() >= 2 && cross(lower[lower.len() - 2], lower[lower.len() - 1], p) <= 0.0 {
            lower.pop();
        }
        lower.push(p);
    }
    let mut upper: Vec<Pt> = Vec::new();
    for &p in pts.iter().rev() {
        while upper.len() >= 2 && cross(upper[upper.len() - 2], upper[upper.len() - 1], p) <= 0.0 {
            upper.pop();
        }
        upper.push(p);
    }
    lower.pop();
    upper.pop();
    lower.extend(upper);
    lower
}

/// The vertex offsets of a shape (not necessarily counterclockwise), numerically.
pub fn shape_points(shape: &Shape, env: &HashMap<String, f64>) -> Result<Vec<Pt>, String> {
    Ok(match shape {
        Shape::Point => vec![(0.0, 0.0)],
        Shape::Rectangle { w, h } => {
            let (w, h) = (const_value(w, env)? / 2.0, const_value(h, env)? / 2.0);
            vec![(w, h), (-w, h), (-w, -h), (w, -h)]
        }
        Shape::Regular { n, r } => {
            let r = const_value(r, env)?;
            (0..*n)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / *n as f64;
                    (r * a.cos(), r * a.sin())
                })
                .collect()
        }
        Shape::Polygon(vs) => vs
            .iter()
            .map(|(x, y)| Ok((const_value(x, env)?, const_value(y, env)?)))
            .collect::<Result<_, String>>()?,
    })
}

/// The effective polygon `P = vehicle + (-obstacle)`, counterclockwise.
pub fn effective_polygon(spec: &Spec, env: &HashMap<String, f64>) -> Result<Vec<Pt>, String> {
    let v = shape_points(&spec.vehicle, env)?;
    let q = shape_points(&spec.obstacle, env)?;
    let mut sums = Vec::new();
    for a in &v {
        for b in &q {
            sums.push((a.0 - b.0, a.1 - b.1));
        }
    }
    let hull = convex_hull(&sums);
    if hull.len() < 3 {
        return Err(format!("the effective polygon is degenerate: {hull:?}"));
    }
    Ok(hull)
}

/// `max_i n_i . p - h_i` over the edges of a ccw convex polygon with unit outward normals: `<= 0`
/// iff `p` is in the polygon; for `p` inside it is minus the distance to the boundary, for `p`
/// outside it is at most the distance.
pub fn polygon_level(poly: &[Pt], p: Pt) -> f64 {
    let n = poly.len();
    let mut m = f64::NEG_INFINITY;
    for i in 0..n {
        let (a, b) = (poly[i], poly[(i + 1) % n]);
        let (ex, ey) = (b.0 - a.0, b.1 - a.1);
        let len = ex.hypot(ey);
        let (nx, ny) = (ey / len, -ex / len);
        m = m.max(nx * (p.0 - a.0) + ny * (p.1 - a.1));
    }
    m
}

// ---------------------------------------------------------------------------------------------
// The oracle
// ---------------------------------------------------------------------------------------------

/// One piece, compiled.
#[derive(Clone, Debug)]
struct OPiece {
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
            let h = polygon
                .iter()
                .map(|v| nx * v.0 + ny * v.1)
                .fold(f64::NEG_INFINITY, f64::max);
            normals.push((nx, ny, h));
        }
        let axis_support = [
            polygon
                .iter()
                .map(|v| v.0)
                .fold(f64::NEG_INFINITY, f64::max),
            polygon
                .iter()
                .map(|v| -v.0)
                .fold(f64::NEG_INFINITY, f64::max),
            polygon
                .iter()
                .map(|v| v.1)
                .fold(f64::NEG_INFINITY, f64::max),
            polygon
                .iter()
                .map(|v| -v.1)
                .fold(f64::NEG_INFINITY, f64::max),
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
    fn support(&self, u: Pt) -> f64 {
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

    fn classify_piece(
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
    fn witness(&self, piece: &OPiece, t: f64, o: Pt, delta: f64) -> bool {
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
    fn examine(&self, piece: &OPiece, a: f64, b: f64, o: Pt, delta: f64) -> Status {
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
    fn gap(&self, k: Enclosure, o: Pt) -> f64 {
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
enum Status {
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
struct Enclosure {
    base: Pt,
    dir: Pt,
    s: Pt,
    r: Pt,
}

impl Enclosure {
    /// From `(t, f)` coordinates to `(x, y)`.
    fn map(self, axis: Axis) -> Enclosure {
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

// ---------------------------------------------------------------------------------------------
// Printing instances as .corners text (our own printer: reproducible failure reports)
// ---------------------------------------------------------------------------------------------

/// An expression in the spec language's syntax, fully parenthesised.
pub fn expr_text(e: &Expr) -> String {
    match e {
        Expr::Num(q) => {
            let s = q.to_string();
            if s.starts_with('-') || s.contains('/') {
                format!("({s})")
            } else {
                s
            }
        }
        Expr::Pi => "pi".into(),
        Expr::Sym(s) => s.clone(),
        Expr::Add(ts) => format!(
            "({})",
            ts.iter().map(expr_text).collect::<Vec<_>>().join(" + ")
        ),
        Expr::Mul(fs) => format!(
            "({})",
            fs.iter().map(expr_text).collect::<Vec<_>>().join(" * ")
        ),
        Expr::Pow(b, x) => match ratio_parts(x) {
            Some((1, 2)) => format!("sqrt({})", expr_text(b)),
            Some((-1, 2)) => format!("(1/sqrt({}))", expr_text(b)),
            Some((n, 1)) if n < 0 => format!("(1/{}^{})", expr_text(b), -n),
            _ => format!("({}^{})", expr_text(b), expr_text(x)),
        },
        Expr::Func(f, a) => format!("{}({})", f.name(), expr_text(a)),
        Expr::Piecewise(bs) => format!("piecewise{bs:?}"),
        Expr::Root { coeffs, index } => format!("root_{index}{coeffs:?}"),
    }
}

fn shape_text(s: &Shape) -> String {
    match s {
        Shape::Point => "point".into(),
        Shape::Rectangle { w, h } => format!("rectangle({}, {})", expr_text(w), expr_text(h)),
        Shape::Regular { n, r } => format!("regular({n}, {})", expr_text(r)),
        Shape::Polygon(vs) => format!(
            "polygon({})",
            vs.iter()
                .map(|(x, y)| format!("({}, {})", expr_text(x), expr_text(y)))
                .collect::<Vec<_>>()
                .join(", ")
        ),
    }
}

/// The spec as `.corners` text.
pub fn spec_text(spec: &Spec) -> String {
    let mut out = String::new();
    for p in &spec.params {
        let _ = writeln!(out, "param {}  # assumptions: {:?}", p.name, p.assumptions);
    }
    let _ = writeln!(out, "vehicle {}", shape_text(&spec.vehicle));
    if spec.obstacle != Shape::Point {
        let _ = writeln!(out, "obstacle {}", shape_text(&spec.obstacle));
    }
    let _ = writeln!(out, "trajectory");
    for p in &spec.pieces {
        let v = p.var.name();
        let dep = p.var.other().name();
        let cond = match (&p.lo, &p.hi) {
            (Some(l), Some(h)) => format!(
                "{} {} {v} {} {}",
                expr_text(&l.value),
                if l.inclusive { "<=" } else { "<" },
                if h.inclusive { "<=" } else { "<" },
                expr_text(&h.value)
            ),
            (Some(l), None) => format!(
                "{v} {} {}",
                if l.inclusive { ">=" } else { ">" },
                expr_text(&l.value)
            ),
            (None, Some(h)) => format!(
                "{v} {} {}",
                if h.inclusive { "<=" } else { "<" },
                expr_text(&h.value)
            ),
            (None, None) => format!("{v} = {v}"),
        };
        let _ = writeln!(out, "    {dep} = {} for {cond}", expr_text(&p.f));
    }
    out
}

// ---------------------------------------------------------------------------------------------
// Building specs by hand
// ---------------------------------------------------------------------------------------------

/// Helpers to build specs as structs (until the parser lands, and for random instances).
pub mod build {
    use corners::expr::Expr;
    use corners::lang::{Axis, Bound, Piece, Shape, Span, Spec};

    /// `x` or `y`.
    pub fn var(axis: Axis) -> Expr {
        Expr::sym(axis.name())
    }

    /// The rational `n / d`.
    pub fn q(n: i64, d: i64) -> Expr {
        Expr::rat(n, d)
    }

    /// A bound.
    pub fn bound(value: Expr, inclusive: bool) -> Option<Bound> {
        Some(Bound { value, inclusive })
    }

    /// A piece `dep = f(var)` for `lo (<|<=) var (<|<=) hi`.
    pub fn piece(axis: Axis, f: Expr, lo: Option<Bound>, hi: Option<Bound>) -> Piece {
        Piece {
            var: axis,
            f,
            lo,
            hi,
            span: Span::default(),
        }
    }

    /// `y = f(x)` for `lo <= x <= hi`.
    pub fn yx(f: Expr, lo: Expr, hi: Expr) -> Piece {
        piece(Axis::X, f, bound(lo, true), bound(hi, true))
    }

    /// A numeric spec.
    pub fn spec(vehicle: Shape, obstacle: Shape, pieces: Vec<Piece>) -> Spec {
        Spec {
            params: Vec::new(),
            vehicle,
            obstacle,
            pieces,
            origin: Default::default(),
        }
    }

    /// `rectangle(w, h)`.
    pub fn rect(w: Expr, h: Expr) -> Shape {
        Shape::Rectangle { w, h }
    }

    /// `polygon(...)` of rational vertices `(n/d, m/d)`.
    pub fn poly(d: i64, vs: &[(i64, i64)]) -> Shape {
        Shape::Polygon(vs.iter().map(|&(x, y)| (q(x, d), q(y, d))).collect())
    }
}

/// A tiny seeded PRNG (xorshift64*), so instances are reproducible without extra dependencies.
#[derive(Clone, Debug)]
pub struct Rng(u64);

impl Rng {
    /// A generator seeded with `seed` (any value).
    pub fn new(seed: u64) -> Rng {
        Rng(seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0xD1B5_4A32_D192_ED03 | 1)
    }

    /// The next 64 random bits.
    pub fn next_u64(&mut self) -> u64 {
        let mut x = self.0;
        x ^= x >> 12;
        x ^= x << 25;
        x ^= x >> 27;
        self.0 = x;
        x.wrapping_mul(0x2545_F491_4F6C_DD1D)
    }

    /// Uniform in `[0, 1)`.
    pub fn unit(&mut self) -> f64 {
        (self.next_u64() >> 11) as f64 / (1u64 << 53) as f64
    }

    /// Uniform in `[a, b)`.
    pub fn range(&mut self, a: f64, b: f64) -> f64 {
        a + (b - a) * self.unit()
    }

    /// Uniform integer in `[a, b]`.
    pub fn int(&mut self, a: i64, b: i64) -> i64 {
        a + (self.next_u64() % ((b - a + 1) as u64)) as i64
    }

    /// True with probability `p`.
    pub fn chance(&mut self, p: f64) -> bool {
        self.unit() < p
    }

    /// Log-uniform in `[a, b]`, `0 < a < b`.
    pub fn log_range(&mut self, a: f64, b: f64) -> f64 {
        (a.ln() + (b.ln() - a.ln()) * self.unit()).exp()
    }
}
