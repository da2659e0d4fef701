//! Containment of a point in a 2D polygon by ray casting with a buffer: the `BUFF`
//! perturbation (Sec. II.B), `num_cross` (Sec. II.D), `definitely_outside` (Sec. II.E) and
//! PolyCARP's `definitely_inside`.

use crate::edge::near_edge_raw;
use crate::error::{check_buff, finite_v, DetectError};
use crate::exact::orient;
use crate::Vect2;

/// How the vertices of a possibly moving polygon are read at one instant.
#[derive(Clone, Copy, Debug)]
pub(crate) enum Vels<'a> {
    /// The polygon does not move.
    None,
    /// Every vertex has this velocity (a statically shaped polygon, Sec. II.F).
    Same(Vect2),
    /// Vertex `i` has velocity `vels[i]` (a warping polygon, Sec. II.F).
    Each(&'a [Vect2]),
}

/// The polygon `P + t·V` of Sec. II, read vertex by vertex without allocating.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Frame<'a> {
    /// The vertices at time 0.
    pub poly: &'a [Vect2],
    /// Their velocities.
    pub vels: Vels<'a>,
    /// The instant read.
    pub t: f64,
}

impl<'a> Frame<'a> {
    /// The polygon itself, at rest.
    #[inline]
    pub fn fixed(poly: &'a [Vect2]) -> Self {
        Frame {
            poly,
            vels: Vels::None,
            t: 0.0,
        }
    }

    /// The number of vertices.
    #[inline]
    pub fn len(&self) -> usize {
        self.poly.len()
    }

    /// The velocity of vertex `i`.
    #[inline]
    pub fn vel(&self, i: usize) -> Vect2 {
        match self.vels {
            Vels::None => Vect2::ZERO,
            Vels::Same(v) => v,
            Vels::Each(v) => v[i],
        }
    }

    /// Vertex `i` at the instant read.
    #[inline]
    pub fn vertex(&self, i: usize) -> Vect2 {
        match self.vels {
            Vels::None => self.poly[i],
            _ => self.poly[i].linear(self.vel(i), self.t),
        }
    }

    /// The same polygon read at time `t`.
    #[inline]
    pub fn at(self, t: f64) -> Self {
        Frame { t, ..self }
    }
}

/// The orientation of the polygon: `1` counterclockwise, `-1` clockwise, `0` where its area
/// is 0 or (at a spike or degenerate vertex) cannot be told.
///
/// Exact for every simple polygon: twice the signed area by the shoelace formula relative to
/// the first vertex decides where it exceeds its rounding bound (each term `det(p_i − o, p_{i+1}
/// − o)` is off by at most `5u` of `|x y'| + |y x'|` with the rounded differences, the sum by
/// `γ_n` of the terms: `(n + 6)·u` of their total covers both); otherwise the exact orientation
/// ([`orient`]) at the least vertex (least `x`, then least `y`), a strict vertex of the convex
/// hull, where a simple polygon turns the way it is oriented.
pub(crate) fn orientation(poly: &[Vect2]) -> i8 {
    let n = poly.len();
    let o = poly[0];
    let (mut sum, mut mag) = (0.0, 0.0);
    let mut prev = poly[1] - o;
    for &p in &poly[2..] {
        let cur = p - o;
        let (l, r) = (prev.x * cur.y, prev.y * cur.x);
        sum += l - r;
        mag += l.abs() + r.abs();
        prev = cur;
    }
    let bound = (n as f64 + 6.0) * crate::exact::U * mag * (1.0 + 4.0 * f64::EPSILON);
    if mag.is_finite() && sum.abs() > bound + 1e-300 {
        return if sum > 0.0 { 1 } else { -1 };
    }
    let k = (0..n)
        .min_by(|&i, &j| {
            let (a, b) = (poly[i], poly[j]);
            a.x.total_cmp(&b.x).then(a.y.total_cmp(&b.y))
        })
        .unwrap_or(0);
    let (before, after) = (poly[(k + n - 1) % n], poly[(k + 1) % n]);
    orient(before, poly[k], after).unwrap_or(0)
}

/// Checks a polygon argument: at least 3 finite vertices, counterclockwise (positive area, by
/// [`orientation`]: exact, so rounding never refuses a counterclockwise simple polygon).
pub(crate) fn check_polygon(poly: &[Vect2]) -> Result<(), DetectError> {
    if poly.len() < 3 {
        return Err(DetectError::TooFewVertices { found: poly.len() });
    }
    for &p in poly {
        finite_v(p, "poly")?;
    }
    match orientation(poly) {
        1 => Ok(()),
        -1 => Err(DetectError::Clockwise),
        _ => Err(DetectError::ZeroArea),
    }
}

/// The perturbation `P → P*_BUFF` of Sec. II.B, applied to one vertex `p` for the point `s`:
/// a vertex with `p_y ≥ s_y − BUFF` and `|p_x − s_x| ≤ BUFF` moves to `p − (2·BUFF, 0)`, every
/// other vertex stays.
///
/// After it no vertex of `P*` lies within `BUFF` horizontally of the upward ray from `s`
/// (nor just below its base), so the ray meets every edge it crosses away from its ends.
///
/// ```
/// use corners_detect::{buff_perturbation, Vect2};
/// let s = Vect2::new(0.0, 0.0);
/// assert_eq!(buff_perturbation(Vect2::new(0.0625, 3.0), s, 0.125), Vect2::new(-0.1875, 3.0));
/// assert_eq!(buff_perturbation(Vect2::new(0.0625, -3.0), s, 0.125), Vect2::new(0.0625, -3.0));
/// ```
#[inline]
pub fn buff_perturbation(p: Vect2, s: Vect2, buff: f64) -> Vect2 {
    if p.y >= s.y - buff && (p.x - s.x).abs() <= buff {
        Vect2::new(p.x - 2.0 * buff, p.y)
    } else {
        p
    }
}

/// The crossing test of `num_cross` (Sec. II.D) for one edge: does the segment `[a, b]` cross
/// the upward ray `{(s_x, s_y + z) : z ≥ 0}`? The half-open rule (exactly one endpoint with
/// `x ≥ s_x`) counts a vertex on the ray's line once.
///
/// **Exact**: the half-open rule compares floats, and the side of the crossing is the sign of
/// the exact orientation `det(b − a, s − a)` times that of `b_x − a_x` (the crossing is at or
/// above `s` when `s` is on the right of an edge running in `+x`). `None` when the orientation
/// is outside the exact range.
#[inline]
fn crosses(a: Vect2, b: Vect2, s: Vect2) -> Option<bool> {
    if (a.x >= s.x) == (b.x >= s.x) {
        return Some(false);
    }
    // b.x ≠ a.x here. Height ≥ s_y ⇔ (b_x − a_x)·det(b − a, s − a) ≤ 0.
    let o = orient(a, b, s)?;
    Some(if b.x > a.x { o <= 0 } else { o >= 0 })
}

/// The height at which the segment `[a, b]`, known to cross the vertical line `x = s_x`,
/// meets it.
#[inline]
fn crossing_height(a: Vect2, b: Vect2, s: Vect2) -> f64 {
    a.y + (s.x - a.x) * ((b.y - a.y) / (b.x - a.x))
}

/// `num_cross(P, s)` (Sec. II.D): the number of edges of `P` that cross the upward ray from
/// `s`.
///
/// **Exact**, in floating point too, with the half-open rule for vertices on the ray's line
/// (each crossing's side is an exact orientation; the paper assumes `P` already perturbed,
/// Sec. II.B, so that no vertex lies on the ray). Errors on non-finite input or fewer than 3 vertices.
///
/// ```
/// use corners_detect::{num_cross, Vect2};
/// let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(Vect2::from);
/// assert_eq!(num_cross(&sq, Vect2::new(1.0, 1.0)), Ok(1));
/// assert_eq!(num_cross(&sq, Vect2::new(1.0, -1.0)), Ok(2));
/// ```
pub fn num_cross(poly: &[Vect2], s: Vect2) -> Result<usize, DetectError> {
    if poly.len() < 3 {
        return Err(DetectError::TooFewVertices { found: poly.len() });
    }
    for &p in poly {
        finite_v(p, "poly")?;
    }
    finite_v(s, "s")?;
    let n = poly.len();
    Ok((0..n)
        .filter(|&i| crosses(poly[i], poly[(i + 1) % n], s) == Some(true))
        .count())
}

/// What ray casting says about one point, with the buffer.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Containment {
    /// Farther than `BUFF` from `P` and `P*`, and every test agrees it is outside.
    Outside,
    /// Farther than `BUFF` from `P` and `P*`, and every test agrees it is inside.
    Inside,
    /// Near an edge, or the tests disagree: no verdict.
    Unknown,
}

/// Ray casting with the buffer: the common core of `definitely_outside` and
/// `definitely_inside`. One pass over the edges, no allocation.
///
/// Sound in floating point by construction: a verdict needs every edge of `P` to be farther
/// than `BUFF` from `s` (by [`near_edge_raw`], which never says "far" for a near edge), so `s`
/// is off the boundary, and it needs the winding number of `P` about `s` (exact crossings) to
/// be 0 (`Outside`) or 1 (`Inside`). Winding number 0 means outside and 1 inside under both the
/// even-odd and the nonzero rule, simple polygon or not. The perturbed `P*` of the paper only
/// adds `Unknown`s.
pub(crate) fn classify(p: &Frame<'_>, s: Vect2, buff: f64) -> Containment {
    let n = p.len();
    let mut winding: i64 = 0;
    let mut crossings = 0usize;
    // The lowest crossing of P* and whether it runs left to right.
    let mut lowest = f64::INFINITY;
    let mut lowest_left_to_right = false;
    let mut a = p.vertex(0);
    let mut a_star = buff_perturbation(a, s, buff);
    for i in 0..n {
        let b = p.vertex(if i + 1 == n { 0 } else { i + 1 });
        let b_star = buff_perturbation(b, s, buff);
        // Sec. II.E steps 2-3: within BUFF of an edge of P or of P*.
        if near_edge_raw(a, b, s, buff) {
            return Containment::Unknown;
        }
        if (a_star != a || b_star != b) && near_edge_raw(a_star, b_star, s, buff) {
            return Containment::Unknown;
        }
        // The winding number of the original P, by signed crossings of the upward ray
        // (exact: the verdicts rest on it).
        match crosses(a, b, s) {
            Some(true) => winding += if a.x < b.x { -1 } else { 1 },
            Some(false) => {}
            None => return Containment::Unknown,
        }
        // Sec. II.E step 4: crossings of the perturbed P*, and the lowest one (a second
        // opinion: it can only turn a verdict into Unknown).
        if crosses(a_star, b_star, s) != Some(false) {
            crossings += 1;
            let h = crossing_height(a_star, b_star, s);
            if h < lowest {
                lowest = h;
                lowest_left_to_right = a_star.x < b_star.x;
            }
        }
        a = b;
        a_star = b_star;
    }
    let even = crossings % 2 == 0;
    if winding == 0 && even && (crossings == 0 || lowest_left_to_right) {
        Containment::Outside
    } else if winding == 1 && !even && !lowest_left_to_right {
        Containment::Inside
    } else {
        Containment::Unknown
    }
}

/// `definitely_outside(P, s, BUFF)` (Sec. II.E): is `s` certainly outside the closed
/// counterclockwise polygon `P`, and farther than `BUFF` from its edges?
///
/// **Conservative**, in floating point too, by construction: `true` implies that the exact
/// `s` is outside the exact `P` and farther than `BUFF` from every edge (the buffer tests never
/// say "far" for a near edge, and the winding number is counted with exact orientations). `false` means "possibly inside": it happens inside `P`, within `BUFF` of an
/// edge of `P` or of the perturbed `P*` (so within `3·BUFF` of `P`), or where the paper's
/// ray parity, the winding number of `P` and the direction of the lowest crossed edge (the
/// last two from PolyCARP) disagree. For a simple `P` and `s` farther than `3·BUFF` from it,
/// the answer is exact.
///
/// Errors on non-finite input, `BUFF <= 0`, fewer than 3 vertices, or a clockwise polygon.
///
/// ```
/// use corners_detect::{definitely_outside, Vect2};
/// let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(Vect2::from);
/// assert_eq!(definitely_outside(&sq, Vect2::new(1.0, 1.0), 0.001), Ok(false));
/// assert_eq!(definitely_outside(&sq, Vect2::new(3.0, 1.0), 0.001), Ok(true));
/// assert_eq!(definitely_outside(&sq, Vect2::new(2.0005, 1.0), 0.001), Ok(false)); // in the buffer
/// ```
pub fn definitely_outside(poly: &[Vect2], s: Vect2, buff: f64) -> Result<bool, DetectError> {
    check_polygon(poly)?;
    finite_v(s, "s")?;
    check_buff(buff)?;
    Ok(classify(&Frame::fixed(poly), s, buff) == Containment::Outside)
}

/// `definitely_inside(P, s, BUFF)` (PolyCARP; the dual of Sec. II.E): is `s` certainly in
/// the interior of the counterclockwise polygon `P`, farther than `BUFF` from its edges?
///
/// **Conservative**, in floating point too, by construction (as [`definitely_outside`]):
/// `true` implies `s` is in the interior of `P`; `false` means "possibly outside". Never both `definitely_inside` and `definitely_outside`. For a simple `P` and `s`
/// inside, farther than `3·BUFF` from its edges, the answer is exact.
///
/// Errors as [`definitely_outside`].
///
/// ```
/// use corners_detect::{definitely_inside, Vect2};
/// let sq = [[0.0, 0.0], [2.0, 0.0], [2.0, 2.0], [0.0, 2.0]].map(Vect2::from);
/// assert_eq!(definitely_inside(&sq, Vect2::new(1.0, 1.0), 0.001), Ok(true));
/// assert_eq!(definitely_inside(&sq, Vect2::new(1.9995, 1.0), 0.001), Ok(false));
/// ```
pub fn definitely_inside(poly: &[Vect2], s: Vect2, buff: f64) -> Result<bool, DetectError> {
    check_polygon(poly)?;
    finite_v(s, "s")?;
    check_buff(buff)?;
    Ok(classify(&Frame::fixed(poly), s, buff) == Containment::Inside)
}
