//! The effective polygon: the vehicle, Minkowski-summed with the reflected obstacle (App. B).

use crate::decide::Decider;
use crate::exact::{approx, compare};
use crate::{RegionError, XO, YO};
use corners_expr::{Expr, Formula, Rational, Rel, Sign};
use corners_lang::Shape;
use num_traits::Zero;
use std::cmp::Ordering;

/// A point with exact coordinates.
pub type Point = (Expr, Expr);

/// A convex polygon with exact vertices, counterclockwise, no repeated or collinear vertices.
#[derive(Clone, Debug, PartialEq)]
pub struct Polygon {
    /// The vertices (offsets from the reference point), counterclockwise.
    pub vertices: Vec<Point>,
    /// Their `f64` values, for geometric decisions that are far from ties.
    approx: Vec<(f64, f64)>,
    /// The side directions `v[k+1] - v[k]`, without their positive symbolic factors.
    sides: Vec<Point>,
    /// Per side whose coordinates are constants that multiplied out are not numbers: the parts
    /// of its notch relation that do not depend on the notch (see [`Polygon::contains`]).
    irrational: Vec<Option<IrrationalSide>>,
}

impl Polygon {
    /// The convex polygon with these vertices (any order), or an error when it is degenerate.
    pub fn hull(points: Vec<Point>) -> Result<Polygon, RegionError> {
        let mut pts: Vec<(Point, (f64, f64))> = points
            .into_iter()
            .map(|p| {
                let a = (approx(&p.0), approx(&p.1));
                (p, a)
            })
            .collect();
        if pts
            .iter()
            .any(|(_, (x, y))| !x.is_finite() || !y.is_finite())
        {
            return Err(RegionError::Polygon(
                "a vertex has no finite value (are all parameters set?)".into(),
            ));
        }
        // Andrew's monotone chain on the f64 values; near-collinear triples decided exactly.
        // Lexicographic order; `f64` values that round together are compared exactly.
        let coordinate = |a: f64, b: f64, x: &Expr, y: &Expr| match a.partial_cmp(&b) {
            Some(Ordering::Equal) | None => compare(x, y).unwrap_or(Ordering::Equal),
            Some(o) => o,
        };
        pts.sort_by(|a, b| {
            coordinate(a.1 .0, b.1 .0, &a.0 .0, &b.0 .0)
                .then_with(|| coordinate(a.1 .1, b.1 .1, &a.0 .1, &b.0 .1))
        });
        pts.dedup_by(|a, b| same_point(&a.0, &b.0));
        if pts.len() < 3 {
            return Err(RegionError::Polygon(
                "fewer than 3 distinct vertices".into(),
            ));
        }
        let mut hull: Vec<(Point, (f64, f64))> = Vec::new();
        for pass in 0..2 {
            let start = hull.len();
            let iter: Box<dyn Iterator<Item = &(Point, (f64, f64))>> = if pass == 0 {
                Box::new(pts.iter())
            } else {
                Box::new(pts.iter().rev())
            };
            for p in iter {
                while hull.len() >= start + 2 {
                    let n = hull.len();
                    // Undecided (a tie the decider cannot settle, as with cos(pi/7)
                    // identities, so collinear or closer to it than its refined enclosures
                    // resolve): the middle vertex goes; keeping it would leave the hull's
                    // orientation ambiguous.
                    if turn(&hull[n - 2].0, &hull[n - 1].0, &p.0) == Some(Ordering::Greater) {
                        break;
                    }
                    hull.pop();
                }
                hull.push(p.clone());
            }
            hull.pop();
        }
        if hull.len() < 3 {
            return Err(RegionError::Polygon("the vertices are collinear".into()));
        }
        let (vertices, approx) = hull.into_iter().unzip();
        Ok(Polygon::new(vertices, approx, None))
    }

    /// The effective polygon `vehicle + (-obstacle)` (Appendix B).
    pub fn effective(
        vehicle: &Shape,
        obstacle: &Shape,
        d: &mut Decider,
    ) -> Result<Polygon, RegionError> {
        let p = corners_lang::shape::vertices(vehicle);
        let q: Vec<Point> = match obstacle {
            Shape::Point => vec![(Expr::zero(), Expr::zero())],
            s => corners_lang::shape::vertices(s)
                .into_iter()
                .map(|(x, y)| ((-x).simplify(), (-y).simplify()))
                .collect(),
        };
        let numeric = p
            .iter()
            .chain(&q)
            .all(|(x, y)| x.is_constant() && y.is_constant());
        if numeric {
            let mut sums = Vec::with_capacity(p.len() * q.len());
            for (px, py) in &p {
                for (qx, qy) in &q {
                    sums.push((
                        (px.clone() + qx.clone()).simplify(),
                        (py.clone() + qy.clone()).simplify(),
                    ));
                }
            }
            return Polygon::hull(sums);
        }
        let p = convex_ccw(p, d)?;
        let vertices = if q.len() == 1 {
            p
        } else {
            let q = convex_ccw(q, d)?;
            convex_ccw(minkowski(&p, &q, d)?, d)?
        };
        let approx = vec![(f64::NAN, f64::NAN); vertices.len()];
        Ok(Polygon::new(vertices, approx, Some(d)))
    }

    /// The polygon with these counterclockwise vertices; its sides are reduced under the
    /// facts of `d`.
    fn new(vertices: Vec<Point>, approx: Vec<(f64, f64)>, d: Option<&Decider>) -> Polygon {
        let n = vertices.len();
        let sides = (0..n)
            .map(|k| {
                let (a, b) = (&vertices[k], &vertices[(k + 1) % n]);
                let e = (
                    (b.0.clone() - a.0.clone()).simplify(),
                    (b.1.clone() - a.1.clone()).simplify(),
                );
                match d {
                    Some(d) => without_positive_factors(e, d),
                    None => e,
                }
            })
            .collect::<Vec<Point>>();
        let irrational = sides
            .iter()
            .zip(&vertices)
            .map(|((ex, ey), a)| {
                (multiplied_out_irrational(ex) && multiplied_out_irrational(ey)).then(|| {
                    IrrationalSide {
                        neg_ey: -ey.clone(),
                        rhs: ex.clone() * a.1.clone() - ey.clone() * a.0.clone(),
                    }
                })
            })
            .collect();
        Polygon {
            vertices,
            approx,
            sides,
            irrational,
        }
    }

    /// The number of vertices.
    pub fn len(&self) -> usize {
        self.vertices.len()
    }

    /// Always false: a polygon has at least 3 vertices.
    pub fn is_empty(&self) -> bool {
        self.vertices.is_empty()
    }

    /// The `f64` value of vertex `i`.
    pub fn approx(&self, i: usize) -> (f64, f64) {
        self.approx[i]
    }

    /// The exact side directions: `v[k+1] - v[k]` divided by a positive factor (a
    /// `regular(6, r)` side `r (-1/2, sqrt(3)/2)` is `(-1/2, sqrt(3)/2)` when `r > 0`). Every
    /// use (parallelism, signs of dot products, half-planes) is invariant under such scaling.
    pub fn sides(&self) -> &[Point] {
        &self.sides
    }

    /// The vertices farthest along the exact direction `+n` and along `-n`.
    ///
    /// Vertex `i` of a convex counterclockwise polygon is farthest along `n` iff
    /// `n . e(i-1) >= 0 >= n . e(i)` for its incoming and outgoing sides: one sign per side,
    /// each a small expression, instead of comparisons between arbitrary vertices.
    pub fn extremes_exact(
        &self,
        n: &Point,
        d: &mut Decider,
    ) -> Result<(usize, usize), RegionError> {
        let signs = self
            .sides
            .iter()
            .map(|e| d.sign(&(n.0.clone() * e.0.clone() + n.1.clone() * e.1.clone())))
            .collect::<Result<Vec<Ordering>, RegionError>>()?;
        let m = self.len();
        let find = |up: Ordering| {
            (0..m).find(|&i| signs[(i + m - 1) % m] != up.reverse() && signs[i] != up)
        };
        match (find(Ordering::Greater), find(Ordering::Less)) {
            (Some(hi), Some(lo)) => Ok((hi, lo)),
            _ => Err(RegionError::Infeasible),
        }
    }

    /// Whether every vertex has a finite `f64` value (a fully numeric polygon).
    pub fn is_numeric(&self) -> bool {
        self.approx
            .iter()
            .all(|(x, y)| x.is_finite() && y.is_finite())
    }

    /// The vertices farthest along `+n` and along `-n` (ties: the first found).
    pub fn extremes(&self, n: (f64, f64)) -> (usize, usize) {
        let dot = |i: usize| self.approx[i].0 * n.0 + self.approx[i].1 * n.1;
        let (mut hi, mut lo) = (0, 0);
        for i in 1..self.len() {
            if dot(i) > dot(hi) {
                hi = i;
            }
            if dot(i) < dot(lo) {
                lo = i;
            }
        }
        (hi, lo)
    }

    /// The notch: `O in c + P` as one linear inequality per side (Sec. III-C, `in_polygon`).
    pub fn contains(&self, c: &Point, o: &Point) -> Formula {
        let n = self.len();
        // Sides whose coefficients are not numbers, with `O = (xo, yo)` and `c` free of it:
        // `ex*(yo - cy) - ey*(xo - cx) >= ex*ay - ey*ax`, the same half-plane (both are
        // cross(e, O - c - a) >= 0), from two differences made once per notch and a right
        // side made once per polygon. `tidy::relation` would multiply each relation out only
        // to find no numeric coefficient of `yo` or `xo` and return it as it is; this is
        // where a large numeric polygon spent its time (one relation per side at every notch).
        let plain = o.0 == Expr::sym(XO)
            && o.1 == Expr::sym(YO)
            && ![&c.0, &c.1]
                .iter()
                .any(|e| e.contains_symbol(XO) || e.contains_symbol(YO));
        let offset = plain.then(|| (o.0.clone() - c.0.clone(), o.1.clone() - c.1.clone()));
        let relations = (0..n).map(|k| {
            if let (Some((dx, dy)), Some(side)) = (&offset, &self.irrational[k]) {
                // Built as the tree it is, not through the canonicalising constructors: at
                // 1000 sides and 176 notches their rational arithmetic and hashing were the
                // cost. The relation is a leaf of the formula (printed, evaluated, compiled);
                // `simplify` gives its canonical form where one is wanted.
                let lhs = Expr::Add(vec![
                    product(&self.sides[k].0, dy),
                    product(&side.neg_ey, dx),
                ]);
                return Formula::Rel(lhs, Rel::Ge, side.rhs.clone());
            }
            let a = &self.vertices[k];
            let (ex, ey) = self.sides[k].clone();
            // cross(e, O - c - a) >= 0:  ex*yo - ey*xo >= ex*(cy + ay) - ey*(cx + ax).
            let rhs = (ex.clone() * (c.1.clone() + a.1.clone())
                - ey.clone() * (c.0.clone() + a.0.clone()))
            .simplify();
            // Solved for yo (or xo) when the coefficient is a number: readable and cheap.
            let sign = |e: &Expr| e.as_rational().map(|q| q.cmp(&Rational::zero()));
            match (sign(&ex), sign(&ey)) {
                (Some(s), _) if s != Ordering::Equal => {
                    let value = ((ey.clone() * o.0.clone() + rhs) / ex).simplify();
                    let rel = if s == Ordering::Greater {
                        Rel::Ge
                    } else {
                        Rel::Le
                    };
                    Formula::rel(o.1.clone(), rel, value)
                }
                (_, Some(s)) if s != Ordering::Equal => {
                    // ey*xo <= ex*yo - rhs. (The `ex*yo` term was missing: a side with an
                    // irrational `ex` and a rational `ey`, such as the sides of `regular(12)`
                    // at (1, 0), lost its `yo` dependence, a missed detection.)
                    let value = ((ex * o.1.clone() - rhs) / ey).simplify();
                    let rel = if s == Ordering::Greater {
                        Rel::Le
                    } else {
                        Rel::Ge
                    };
                    Formula::rel(o.0.clone(), rel, value)
                }
                _ => crate::tidy::relation(ex * o.1.clone() - ey * o.0.clone(), Rel::Ge, rhs),
            }
        });
        if plain && self.irrational.iter().all(Option::is_some) {
            // Every relation is `ex*dy - ey*dx >= rhs` for a different side vector `(ex, ey)`
            // (a convex polygon has no two equal sides), so none repeats another and none is
            // `true` or `false`: `Formula::and`'s search for duplicates, quadratic in the
            // number of sides, would find nothing.
            return Formula::And(relations.collect());
        }
        Formula::and(relations)
    }
}

/// The product `a*b` as one flat `Mul` (the factors of `a` and `b` that are products
/// spliced in, a numeric coefficient first), without canonicalising.
fn product(a: &Expr, b: &Expr) -> Expr {
    let mut coefficient: Option<Rational> = None;
    let mut factors = Vec::new();
    for f in [a, b] {
        let parts = match f {
            Expr::Mul(fs) => fs.as_slice(),
            f => std::slice::from_ref(f),
        };
        for g in parts {
            match g {
                Expr::Num(q) => {
                    coefficient = Some(coefficient.map_or_else(|| q.clone(), |c| c * q));
                }
                g => factors.push(g.clone()),
            }
        }
    }
    if let Some(c) = coefficient {
        factors.insert(0, Expr::Num(c));
    }
    Expr::Mul(factors)
}

/// What the notch relation of a side with irrational coefficients needs, made once per polygon.
#[derive(Clone, Debug, PartialEq)]
struct IrrationalSide {
    /// `-ey`.
    neg_ey: Expr,
    /// `ex*ay - ey*ax` for the side's first vertex `a`.
    rhs: Expr,
}

/// Whether the constant `e` multiplied out is not a number, so that in `e*yo + rest` (with no
/// other `yo` term) [`crate::tidy::relation`] finds no numeric coefficient of `yo` to solve for.
fn multiplied_out_irrational(e: &Expr) -> bool {
    e.is_constant() && e.clone().expand().as_rational().is_none()
}

/// `e` divided by the symbolic factors common to both coordinates that the facts make positive.
fn without_positive_factors(e: Point, d: &Decider) -> Point {
    let nonzero: Vec<Expr> = [&e.0, &e.1]
        .into_iter()
        .filter(|x| !x.is_zero())
        .cloned()
        .collect();
    let common = Expr::common_factors(&nonzero);
    let positive = Expr::mul_all(
        common
            .into_iter()
            .filter(|f| d.facts().sign(f) == Sign::Positive),
    );
    if positive.is_constant() {
        return e;
    }
    (
        (e.0 / positive.clone()).simplify(),
        (e.1 / positive).simplify(),
    )
}

/// Whether two exact points are equal, or tie where algebra cannot tell (`5 cos(6 pi/7)/4` and
/// `-5 cos(pi/7)/4`, equal but not provably so here: the decider's enclosures contain 0).
fn same_point(a: &Point, b: &Point) -> bool {
    let tie =
        |x: &Expr, y: &Expr| !matches!(compare(x, y), Some(Ordering::Less | Ordering::Greater));
    tie(&a.0, &b.0) && tie(&a.1, &b.1)
}

/// The orientation of `a, b, c`: `Greater` for a left turn, `Equal` when collinear.
fn turn(a: &Point, b: &Point, c: &Point) -> Option<Ordering> {
    let cross = (b.0.clone() - a.0.clone()) * (c.1.clone() - a.1.clone())
        - (b.1.clone() - a.1.clone()) * (c.0.clone() - a.0.clone());
    // Far from collinear (almost always), the enclosure of the cross product decides before
    // anything is multiplied out.
    if let Some(o) = crate::exact::filtered(&cross, &Expr::zero()) {
        return Some(o);
    }
    compare(&cross.expand(), &Expr::zero())
}

/// The cross product `a x b` of two exact vectors.
fn cross(a: &Point, b: &Point) -> Expr {
    a.0.clone() * b.1.clone() - a.1.clone() * b.0.clone()
}

/// Orient `pts` counterclockwise and check convexity under the decider; collinear vertices
/// are dropped.
fn convex_ccw(mut pts: Vec<Point>, d: &mut Decider) -> Result<Vec<Point>, RegionError> {
    let n = pts.len();
    let area2 = Expr::add_all((0..n).map(|k| cross(&pts[k], &pts[(k + 1) % n])));
    match d.sign(&area2)? {
        Ordering::Less => pts.reverse(),
        Ordering::Equal => return Err(RegionError::Polygon("the polygon has no area".into())),
        Ordering::Greater => {}
    }
    let mut k = 0;
    while k < pts.len() && pts.len() >= 3 {
        let m = pts.len();
        let (a, b, c) = (&pts[(k + m - 1) % m], &pts[k], &pts[(k + 1) % m]);
        let e1 = (b.0.clone() - a.0.clone(), b.1.clone() - a.1.clone());
        let e2 = (c.0.clone() - b.0.clone(), c.1.clone() - b.1.clone());
        match d.sign(&cross(&e1, &e2))? {
            Ordering::Greater => k += 1,
            Ordering::Equal => {
                pts.remove(k);
            }
            Ordering::Less => {
                return Err(RegionError::Polygon(format!(
                    "not convex at vertex ({}, {}) under the assumptions",
                    pts[k].0, pts[k].1
                )))
            }
        }
    }
    if pts.len() < 3 {
        return Err(RegionError::Polygon(
            "fewer than 3 distinct vertices".into(),
        ));
    }
    Ok(pts)
}

/// The Minkowski sum of two counterclockwise convex polygons, by merging their edges in angular
/// order from their lowest vertices.
fn minkowski(p: &[Point], q: &[Point], d: &mut Decider) -> Result<Vec<Point>, RegionError> {
    let lowest = |pts: &[Point], d: &mut Decider| -> Result<usize, RegionError> {
        let mut best = 0;
        for i in 1..pts.len() {
            let by_y = d.cmp(&pts[i].1, &pts[best].1)?;
            if by_y == Ordering::Less
                || (by_y == Ordering::Equal && d.cmp(&pts[i].0, &pts[best].0)? == Ordering::Less)
            {
                best = i;
            }
        }
        Ok(best)
    };
    let (i0, j0) = (lowest(p, d)?, lowest(q, d)?);
    let edge = |pts: &[Point], k: usize| {
        let (a, b) = (&pts[k % pts.len()], &pts[(k + 1) % pts.len()]);
        (b.0.clone() - a.0.clone(), b.1.clone() - a.1.clone())
    };
    let (n, m) = (p.len(), q.len());
    let mut cur = (
        p[i0].0.clone() + q[j0].0.clone(),
        p[i0].1.clone() + q[j0].1.clone(),
    );
    let mut out = Vec::with_capacity(n + m);
    let (mut i, mut j) = (0, 0);
    while i < n || j < m {
        out.push((d.simplify(cur.0.clone()), d.simplify(cur.1.clone())));
        let step = if i == n {
            Ordering::Less
        } else if j == m {
            Ordering::Greater
        } else {
            d.sign(&cross(&edge(p, i0 + i), &edge(q, j0 + j)))?
        };
        let mut advance = |e: Point| cur = (cur.0.clone() + e.0, cur.1.clone() + e.1);
        match step {
            Ordering::Greater => {
                advance(edge(p, i0 + i));
                i += 1;
            }
            Ordering::Less => {
                advance(edge(q, j0 + j));
                j += 1;
            }
            Ordering::Equal => {
                advance(edge(p, i0 + i));
                advance(edge(q, j0 + j));
                i += 1;
                j += 1;
            }
        }
    }
    Ok(out)
}
