//! Appendix B at plan load: a static polygon obstacle against a placed horizontal manoeuvre,
//! with the obstacle's own shape instead of its bounding box.
//!
//! The checker ([`corners_detect::checker`]) evaluates a building through the manoeuvre's area
//! region with the building's bounding rectangle in the manoeuvre's frame: sound, but the
//! rectangle's corners are over-approximated. For a (manoeuvre, building) pair that this box
//! test reports, [`exact_verdict`] generates the region of the manoeuvre's spec with
//! `obstacle polygon(...)`, the building as seen from the manoeuvre's frame (Appendix B of the
//! active-corners paper: the vehicle becomes `P ⊕ (−Q)`), compiles it and evaluates it
//! ([`Program::eval_conservative`](crate::detect::program::Program::eval_conservative)) at the
//! obstacle's reference point. Only reported pairs are refined, so the cost is paid at load
//! for the few pairs near a manoeuvre, and never in the checking loop.
//!
//! # Soundness of the frame change
//! The manoeuvre is placed by the stored isometry: frame point `f` is at world `t + R f`, with
//! `R = [[c, −s], [s, c]]` and the stored `f64` values `c`, `s` of the rotation and `t` of the
//! translation. World `p` is then at `R⁻¹ (p − t) = Rᵀ (p − t) / (c² + s²)` in the frame (the
//! stored `(c, s)` is a unit vector only to an ulp or so; the division makes the inverse exact
//! anyway). The rotated vertices are not rounded: [`frame_obstacle`] computes them in exact
//! rational arithmetic from those `f64` inputs (every `f64` is a dyadic rational, and sums,
//! products and quotients of rationals are rationals), so the polygon given to the generator
//! **is** the building in the frame, not an approximation. Its reference point `q` is any
//! `f64` point (the first vertex's rounded frame position) and the offsets `vertex − q` are
//! exact too. The building is replaced by the
//! convex hull of its vertices (exact, also in rationals; equal to it when it is convex, the
//! documented enlargement otherwise: the generator takes convex obstacles), grown by a square of
//! half-side `margin` in the world's axes when the plan has a projection error (every point
//! within `margin` of the building, in any direction, is in the grown hull). So `safe` from
//! the conservative evaluation (a proof over the reals at `q`) proves the vehicle misses the
//! (grown) building everywhere on the manoeuvre. What is left over-approximated is the
//! conservative evaluation's band of a few ulps around the region's boundary, a non-convex
//! building's concavities, and the altitude test (done by the box test: a reported pair has
//! the building's `z` range meeting the vehicle's band).

use crate::compile::compile;
use crate::detect::checker::{Placement, Region, Scratch};
use crate::detect::program::{Enclosure, ProgramError};
use crate::detect::Vect2;
use crate::expr::{Expr, Rational};
use crate::lang::{Shape, Spec};
use nalgebra::Point2;
use num_traits::Zero;

/// The most vertices of the exact obstacle polygon (after the hull and the margin's growth);
/// a larger one keeps the box verdict (generation cost grows with the vertex count).
pub const MAX_EXACT_VERTICES: usize = 24;

/// A building in a manoeuvre's frame: its reference point `at` and its vertices as exact
/// offsets from it, counterclockwise and strictly convex.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameObstacle {
    /// The reference point, in the frame.
    pub at: Point2<f64>,
    /// The vertices minus `at`, exact.
    pub offsets: Vec<(Rational, Rational)>,
}

fn rat(x: f64) -> Result<Rational, String> {
    Rational::from_float(x).ok_or_else(|| format!("{x} is not finite"))
}

/// `(b − a) × (c − a)`, exact.
fn cross(a: &(Rational, Rational), b: &(Rational, Rational), c: &(Rational, Rational)) -> Rational {
    (&b.0 - &a.0) * (&c.1 - &a.1) - (&b.1 - &a.1) * (&c.0 - &a.0)
}

/// The convex hull of `pts`, counterclockwise, without collinear or repeated vertices
/// (monotone chain with exact orientation tests).
fn exact_hull(mut pts: Vec<(Rational, Rational)>) -> Vec<(Rational, Rational)> {
    pts.sort();
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let mut hull: Vec<(Rational, Rational)> = Vec::with_capacity(pts.len() + 1);
    for pass in 0..2 {
        let start = hull.len();
        let mut chain = |p: &(Rational, Rational)| {
            while hull.len() >= start + 2
                && cross(&hull[hull.len() - 2], &hull[hull.len() - 1], p) <= Rational::zero()
            {
                hull.pop();
            }
            hull.push(p.clone());
        };
        if pass == 0 {
            pts.iter().for_each(&mut chain);
        } else {
            pts.iter().rev().for_each(&mut chain);
        }
        hull.pop();
    }
    hull
}

/// The building `vertices` (world, at least 3) in the frame of `place`, exactly: see the
/// module docs. `margin >= 0` grows it by a square of that half-side in the world's axes.
/// Fails on non-finite input or when every vertex is on one line (no area).
pub fn frame_obstacle(
    place: &Placement,
    vertices: &[Vect2],
    margin: f64,
) -> Result<FrameObstacle, String> {
    let first = vertices.first().ok_or("the obstacle has no vertices")?;
    let rot = place.iso.rotation;
    let (c, s) = (rat(rot.re)?, rat(rot.im)?);
    let tv = place.iso.translation.vector;
    let (tx, ty) = (rat(tv.x)?, rat(tv.y)?);
    let n2 = &c * &c + &s * &s;
    let m = rat(margin)?;
    let corners: &[(i32, i32)] = if m.is_zero() {
        &[(0, 0)]
    } else {
        &[(-1, -1), (1, -1), (1, 1), (-1, 1)]
    };
    let mut pts = Vec::with_capacity(vertices.len() * corners.len());
    for v in vertices {
        let (x, y) = (rat(v.x)?, rat(v.y)?);
        for &(a, b) in corners {
            let dx = &x + &m * Rational::from_integer(a.into()) - &tx;
            let dy = &y + &m * Rational::from_integer(b.into()) - &ty;
            // R⁻¹ (p − t) with R = [[c, −s], [s, c]].
            pts.push(((&c * &dx + &s * &dy) / &n2, (&c * &dy - &s * &dx) / &n2));
        }
    }
    let hull = exact_hull(pts);
    if hull.len() < 3 {
        return Err("the obstacle's vertices are all on one line".into());
    }
    let q = place
        .iso
        .inverse_transform_point(&Point2::new(first.x, first.y));
    let (qx, qy) = (rat(q.x)?, rat(q.y)?);
    Ok(FrameObstacle {
        at: q,
        offsets: hull.into_iter().map(|(x, y)| (x - &qx, y - &qy)).collect(),
    })
}

/// `spec` (instantiated, with a point obstacle) with the obstacle polygon of `o`.
pub fn exact_spec(spec: &Spec, o: &FrameObstacle) -> Spec {
    let mut exact = spec.clone();
    exact.obstacle = Shape::Polygon(
        o.offsets
            .iter()
            .map(|(x, y)| (Expr::num(x.clone()), Expr::num(y.clone())))
            .collect(),
    );
    exact
}

/// Whether the exact region (module docs) says the vehicle of `spec`, placed by `place`,
/// meets the building `vertices` grown by `margin`: `Ok(false)` is a proof over the reals that
/// it does not. An undefined region counts as unsafe. `Err` says which step failed (the
/// caller keeps the box verdict).
pub fn exact_verdict(
    spec: &Spec,
    place: &Placement,
    vertices: &[Vect2],
    margin: f64,
) -> Result<bool, String> {
    let o = frame_obstacle(place, vertices, margin)?;
    if o.offsets.len() > MAX_EXACT_VERTICES {
        return Err(format!(
            "the obstacle has {} hull vertices (at most {MAX_EXACT_VERTICES} are generated)",
            o.offsets.len()
        ));
    }
    let r =
        crate::region::generate(&exact_spec(spec, &o)).map_err(|e| format!("generation: {e}"))?;
    if !r.params.is_empty() {
        return Err(format!(
            "generation: the parameters {:?} are left",
            r.params
        ));
    }
    let compiled = compile(&r.formula, &r.params).map_err(|e| format!("compilation: {e}"))?;
    let program = compiled
        .program()
        .map_err(|e| format!("compilation: {e}"))?;
    let len = Region::n_scratch(&program);
    let (mut regs, mut reach) = (vec![Enclosure::UNWRITTEN; len.regs], vec![false; len.reach]);
    let mut scratch = Scratch {
        regs: &mut regs,
        reach: &mut reach,
    };
    match program.is_unsafe(&[], o.at.x, o.at.y, &mut scratch) {
        Ok(u) => Ok(u),
        Err(ProgramError::NoBranch) => Ok(true),
        Err(e) => Err(format!("evaluation: {e}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::detect::checker::Plane;

    #[test]
    fn the_frame_polygon_is_the_rotated_building_exactly() {
        // At scales from millimetres to 10,000 km, and headings whose cos/sin round.
        for (scale, heading) in [
            (1e-3, 0.7),
            (10.0, std::f64::consts::FRAC_PI_2),
            (1e7, -2.3),
        ] {
            let t = [3.1 * scale, -1.7 * scale];
            let place = Placement::new(
                Point2::from(t),
                heading,
                Plane::Horizontal { z: [0.0, 1.0] },
            );
            let square = [[1.0, 1.0], [0.9, 1.0], [0.9, 1.1], [1.0, 1.1]]
                .map(|[x, y]| Vect2::new(t[0] + x * scale, t[1] + y * scale));
            let o = frame_obstacle(&place, &square, 0.0).unwrap();
            assert_eq!(o.offsets.len(), 4);
            // Each offset plus the reference point is R⁻¹(p − t), computed here from the inputs.
            let q = |x: f64| rat(x).unwrap();
            let (c, s) = (q(place.iso.rotation.re), q(place.iso.rotation.im));
            let got: Vec<_> = o
                .offsets
                .iter()
                .map(|(x, y)| (x + q(o.at.x), y + q(o.at.y)))
                .collect();
            for v in &square {
                let (dx, dy) = (q(v.x) - q(t[0]), q(v.y) - q(t[1]));
                let n2 = &c * &c + &s * &s;
                let want = ((&c * &dx + &s * &dy) / &n2, (&c * &dy - &s * &dx) / &n2);
                assert!(got.contains(&want), "{want:?} not in the polygon ({scale})");
            }
            // Counterclockwise, strictly convex.
            let n = o.offsets.len();
            for i in 0..n {
                let (a, b, c) = (
                    &o.offsets[i],
                    &o.offsets[(i + 1) % n],
                    &o.offsets[(i + 2) % n],
                );
                assert!(cross(a, b, c) > Rational::zero());
            }
        }
    }

    #[test]
    fn the_margin_grows_and_collinear_vertices_go() {
        let place = Placement::new(
            Point2::new(0.0, 0.0),
            0.0,
            Plane::Horizontal { z: [0.0, 1.0] },
        );
        // A triangle with a vertex in the middle of an edge; grown by 0.5, a pentagon: one
        // square corner at the right angle, two at each end of the hypotenuse.
        let tri = [[0.0, 0.0], [1.0, 0.0], [2.0, 0.0], [0.0, 2.0]].map(Vect2::from);
        assert_eq!(frame_obstacle(&place, &tri, 0.0).unwrap().offsets.len(), 3);
        assert_eq!(frame_obstacle(&place, &tri, 0.5).unwrap().offsets.len(), 5);
        let line = [[0.0, 0.0], [1.0, 1.0], [2.0, 2.0]].map(Vect2::from);
        assert!(frame_obstacle(&place, &line, 0.0).is_err());
        assert!(frame_obstacle(&place, &[Vect2::new(f64::NAN, 0.0); 3], 0.0).is_err());
    }
}
