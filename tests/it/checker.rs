//! The mission checker (`corners::detect::checker`) against brute force: random missions of
//! straight legs and placed manoeuvres among translating, warping and non-convex cells and
//! ground obstacles, checked by fine time stepping of the vehicle rectangle with polygon
//! intersection (written here, independently of the checker); and the frames: a region placed
//! by an isometry equals the region generated for the moved trajectory.
//!
//! 10,000 missions by default; `CORNERS_HEAVY=1` runs 100,000. Each is also checked under a
//! counting global allocator (installed here, for the whole `it` binary; it counts only on
//! the thread that asks): `Checker::check` allocates nothing.

use corners::compile::{compile, CompiledRegion};
use corners::detect::checker::{
    Bounded, Cell, Checker, Leg, Manoeuvre, Obstacle, Placement, Plane, Region, Scratch,
    StraightLeg, Target, Vehicle,
};
use corners::detect::program::{Enclosure, Program};
use corners::detect::Vect2;
use corners::plan::regions::unsafe_rect;
use corners_alloc_count::{count_allocations, Counting};
use nalgebra::{Point2, Point3};

use crate::rng::Rng;

// Counts this thread's allocations where a test asks (`count_allocations`); elsewhere it is
// the system allocator plus a thread-local flag test per allocation.
#[global_allocator]
static ALLOCATOR: Counting = Counting;

/// The vehicle: a rectangle 40 wide, 20 high (half-sizes 20, 10), reaching 5 below and above.
pub(crate) const HW: f64 = 20.0;
pub(crate) const HH: f64 = 10.0;
const VZ: f64 = 5.0;

/// The manoeuvres' trajectories `y = f(x)` for `0 <= x <= X_END`, from the origin heading +x.
pub(crate) struct Turn {
    pub(crate) spec: &'static str,
    pub(crate) f: fn(f64) -> f64,
}

pub(crate) const X_END: f64 = 800.0;

pub(crate) const TURNS: [Turn; 2] = [
    Turn {
        spec: "y = x^2/2000 for 0 <= x <= 800",
        f: |x| x * x / 2000.0,
    },
    Turn {
        spec: "y = 1000 - sqrt(1000000 - x^2) for 0 <= x <= 800",
        f: |x| 1000.0 - (1e6 - x * x).sqrt(),
    },
];

pub(crate) fn spec_of(trajectory: &str, area: bool) -> corners::lang::Spec {
    let src = format!(
        "{}vehicle rectangle(40, 20)\n{}trajectory\n    {trajectory}\n",
        if area { "param wo > 0, ho > 0\n" } else { "" },
        if area {
            "obstacle rectangle(2*wo, 2*ho)\n"
        } else {
            ""
        },
    );
    corners::lang::parse(&src, "test.corners").expect("spec parses")
}

pub(crate) fn region(trajectory: &str, area: bool) -> CompiledRegion {
    let spec = spec_of(trajectory, area);
    let r = corners::region::generate(&spec).expect("region generates");
    compile(&r.formula, &r.params).expect("region compiles")
}

/// A random convex (regular) or non-convex (star) polygon, counterclockwise, with velocities:
/// translating, or warping (growing about its centre).
fn random_cell(rng: &mut Rng, centre: [f64; 2]) -> (Vec<Vect2>, Vec<Vect2>, bool) {
    let star = rng.below(4) == 0;
    let n = if star { 10 } else { rng.below(5) as usize + 3 };
    let r = rng.uniform(100.0, 900.0);
    let phase = rng.uniform(0.0, std::f64::consts::TAU);
    let drift = [rng.uniform(-15.0, 15.0), rng.uniform(-15.0, 15.0)];
    let grow = if rng.below(2) == 0 {
        0.0
    } else {
        rng.uniform(-0.002, 0.004)
    };
    let mut vs = Vec::new();
    let mut ws = Vec::new();
    for k in 0..n {
        let a = phase + std::f64::consts::TAU * k as f64 / n as f64;
        let rk = if star && k % 2 == 1 { 0.5 * r } else { r };
        let (ox, oy) = (rk * a.cos(), rk * a.sin());
        vs.push(Vect2::new(centre[0] + ox, centre[1] + oy));
        ws.push(Vect2::new(drift[0] + grow * ox, drift[1] + grow * oy));
    }
    (vs, ws, !star)
}

/// A point of a polygon edge list: whether two closed simple polygons intersect (an edge
/// pair crosses or touches, or a vertex of one is inside the other), with a margin: only
/// intersections deeper than `margin` count (robust against rounding in this brute force).
pub(crate) fn polygons_meet(a: &[[f64; 2]], b: &[[f64; 2]], margin: f64) -> bool {
    let inside = |p: [f64; 2], poly: &[[f64; 2]]| -> bool {
        // Winding by crossings, then the point must be at least `margin` from every edge.
        let n = poly.len();
        let mut c = false;
        for i in 0..n {
            let (u, v) = (poly[i], poly[(i + 1) % n]);
            if (u[1] > p[1]) != (v[1] > p[1])
                && p[0] < u[0] + (p[1] - u[1]) * (v[0] - u[0]) / (v[1] - u[1])
            {
                c = !c;
            }
        }
        c && (0..n).all(|i| seg_dist(p, poly[i], poly[(i + 1) % n]) > margin)
    };
    let cross = |p: [f64; 2], q: [f64; 2], r: [f64; 2]| {
        (q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])
    };
    let proper = |p1, p2, q1, q2| {
        let (d1, d2) = (cross(q1, q2, p1), cross(q1, q2, p2));
        let (d3, d4) = (cross(p1, p2, q1), cross(p1, p2, q2));
        let s = margin * 1e3;
        ((d1 > s && d2 < -s) || (d1 < -s && d2 > s)) && ((d3 > s && d4 < -s) || (d3 < -s && d4 > s))
    };
    for i in 0..a.len() {
        for j in 0..b.len() {
            if proper(a[i], a[(i + 1) % a.len()], b[j], b[(j + 1) % b.len()]) {
                return true;
            }
        }
    }
    a.iter().any(|&p| inside(p, b)) || b.iter().any(|&p| inside(p, a))
}

fn seg_dist(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let (ex, ey) = (b[0] - a[0], b[1] - a[1]);
    let l2 = ex * ex + ey * ey;
    let r = if l2 == 0.0 {
        0.0
    } else {
        (((p[0] - a[0]) * ex + (p[1] - a[1]) * ey) / l2).clamp(0.0, 1.0)
    };
    (p[0] - a[0] - r * ex).hypot(p[1] - a[1] - r * ey)
}

/// The convex hull of `p` (monotone chain; plain f64, for the clearance).
fn convex_hull(p: &[[f64; 2]]) -> Vec<[f64; 2]> {
    let mut pts = p.to_vec();
    pts.sort_by(|a, b| a[0].total_cmp(&b[0]).then(a[1].total_cmp(&b[1])));
    pts.dedup();
    if pts.len() < 3 {
        return pts;
    }
    let cross = |o: [f64; 2], a: [f64; 2], b: [f64; 2]| {
        (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    };
    let mut h: Vec<[f64; 2]> = Vec::new();
    for pass in 0..2 {
        let start = h.len();
        let iter: Box<dyn Iterator<Item = &[f64; 2]>> = if pass == 0 {
            Box::new(pts.iter())
        } else {
            Box::new(pts.iter().rev())
        };
        for &q in iter {
            while h.len() >= start + 2 && cross(h[h.len() - 2], h[h.len() - 1], q) <= 0.0 {
                h.pop();
            }
            h.push(q);
        }
        h.pop();
    }
    h
}

/// The distance between two convex polygons (0 when they meet): the least vertex-to-edge
/// distance either way.
pub(crate) fn convex_distance(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    if polygons_meet(a, b, 0.0) {
        return 0.0;
    }
    let one_way = |p: &[[f64; 2]], q: &[[f64; 2]]| {
        p.iter()
            .flat_map(|&v| (0..q.len()).map(move |i| seg_dist(v, q[i], q[(i + 1) % q.len()])))
            .fold(f64::INFINITY, f64::min)
    };
    one_way(a, b).min(one_way(b, a))
}

pub(crate) fn rect_at(c: [f64; 2]) -> [[f64; 2]; 4] {
    [
        [c[0] - HW, c[1] - HH],
        [c[0] + HW, c[1] - HH],
        [c[0] + HW, c[1] + HH],
        [c[0] - HW, c[1] + HH],
    ]
}

pub(crate) fn bbox(p: &[[f64; 2]]) -> [f64; 4] {
    p.iter().fold(
        [
            f64::INFINITY,
            f64::NEG_INFINITY,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ],
        |b, q| {
            [
                b[0].min(q[0]),
                b[1].max(q[0]),
                b[2].min(q[1]),
                b[3].max(q[1]),
            ]
        },
    )
}

fn boxes_apart(a: [f64; 4], b: [f64; 4]) -> bool {
    a[1] < b[0] || b[1] < a[0] || a[3] < b[2] || b[3] < a[2]
}

/// A thing a leg may meet, as the brute force sees it: its polygon and slab at time `t`.
struct Body {
    verts: Vec<Vect2>,
    vels: Vec<Vect2>,
    time: f64,
    z: [f64; 2],
    vsp: f64,
}

impl Body {
    fn at(&self, t: f64) -> (Vec<[f64; 2]>, f64, f64) {
        let d = t - self.time;
        (
            self.verts
                .iter()
                .zip(&self.vels)
                .map(|(p, v)| [p.x + d * v.x, p.y + d * v.y])
                .collect(),
            self.z[0] + d * self.vsp,
            self.z[1] + d * self.vsp,
        )
    }
}

struct Mission {
    legs: Vec<MLeg>,
    bodies: Vec<Body>,
    n_cells: usize,
}

enum MLeg {
    Straight([f64; 2], [f64; 3], [f64; 3]),
    Turn {
        window: [f64; 2],
        turn: usize,
        at: [f64; 2],
        heading: f64,
        z: [f64; 2],
    },
}

fn random_mission(rng: &mut Rng) -> Mission {
    let mut legs = Vec::new();
    let mut t = rng.uniform(0.0, 50.0);
    let mut p = [
        rng.uniform(-3000.0, 0.0),
        rng.uniform(-2000.0, 2000.0),
        rng.uniform(500.0, 3000.0),
    ];
    for _ in 0..rng.below(3) + 2 {
        let dt = rng.uniform(20.0, 80.0);
        if rng.below(2) == 0 {
            let q = [
                p[0] + rng.uniform(-1500.0, 3000.0),
                p[1] + rng.uniform(-2000.0, 2000.0),
                (p[2] + rng.uniform(-800.0, 800.0)).max(0.0),
            ];
            legs.push(MLeg::Straight([t, t + dt], p, q));
            p = q;
        } else {
            let turn = rng.below(2) as usize;
            let heading = if rng.below(3) == 0 {
                std::f64::consts::FRAC_PI_2 * rng.below(4) as f64
            } else {
                rng.uniform(-3.2, 3.2)
            };
            let (c, s) = (heading.cos(), heading.sin());
            let (ex, ey) = (X_END, (TURNS[turn].f)(X_END));
            let z = [p[2] - VZ, p[2] + VZ];
            legs.push(MLeg::Turn {
                window: [t, t + dt],
                turn,
                at: [p[0], p[1]],
                heading,
                z,
            });
            p = [p[0] + c * ex - s * ey, p[1] + s * ex + c * ey, p[2]];
        }
        t += dt + rng.uniform(0.0, 5.0);
    }
    let mut bodies = Vec::new();
    let n_cells = rng.below(3) as usize + 1;
    for _ in 0..n_cells {
        let centre = [rng.uniform(-2000.0, 3000.0), rng.uniform(-2000.0, 2000.0)];
        let (verts, vels, _) = random_cell(rng, centre);
        let floor = rng.uniform(0.0, 2000.0);
        bodies.push(Body {
            verts,
            vels,
            time: rng.uniform(0.0, 100.0),
            z: [floor, floor + rng.uniform(500.0, 4000.0)],
            vsp: rng.uniform(-3.0, 3.0),
        });
    }
    for _ in 0..rng.below(4) {
        let c = [rng.uniform(-3000.0, 4000.0), rng.uniform(-3000.0, 3000.0)];
        let top = rng.uniform(100.0, 3000.0);
        let verts = if rng.below(2) == 0 {
            vec![Vect2::new(c[0], c[1])]
        } else {
            let s = rng.uniform(20.0, 200.0);
            vec![
                Vect2::new(c[0], c[1]),
                Vect2::new(c[0] + s, c[1]),
                Vect2::new(c[0] + s, c[1] + s),
                Vect2::new(c[0], c[1] + s),
            ]
        };
        let vels = vec![Vect2::ZERO; verts.len()];
        bodies.push(Body {
            verts,
            vels,
            time: 0.0,
            z: [0.0, top],
            vsp: 0.0,
        });
    }
    Mission {
        legs,
        bodies,
        n_cells,
    }
}

/// Whether the vehicle (reference point `c`, altitude `z`) meets body `b` at `t`, with the
/// brute force's margin; a one-vertex body is a mast.
fn meets(b: &Body, t: f64, c: [f64; 2], z: [f64; 2]) -> bool {
    let (poly, lo, hi) = b.at(t);
    if z[1] < lo + 1e-6 || z[0] > hi - 1e-6 {
        return false;
    }
    let veh = rect_at(c);
    if boxes_apart(bbox(&veh), bbox(&poly)) {
        return false;
    }
    if poly.len() == 1 {
        let p = poly[0];
        return p[0] > c[0] - HW + 1e-6
            && p[0] < c[0] + HW - 1e-6
            && p[1] > c[1] - HH + 1e-6
            && p[1] < c[1] + HH - 1e-6;
    }
    polygons_meet(&veh, &poly, 1e-6)
}

/// The checker's buffer distance in these missions.
const BUFF: f64 = 0.1;

/// What a warping body's sub-window hulls may add on a straight leg of `dt` (the checker's
/// `warp_growth`, 100 buff, or past its 64 sub-windows the drift of one): 0 when it translates.
fn warp_extra(b: &Body, dt: f64) -> f64 {
    let n = b.vels.len() as f64;
    let mean = b
        .vels
        .iter()
        .fold([0.0, 0.0], |m, v| [m[0] + v.x / n, m[1] + v.y / n]);
    let dev = b
        .vels
        .iter()
        .map(|v| (v.x - mean[0]).hypot(v.y - mean[1]))
        .fold(0.0, f64::max);
    if b.vels.iter().all(|v| *v == b.vels[0]) {
        0.0
    } else {
        (100.0 * BUFF).max(dev * dt / 64.0) + 1e-9 * dev * dt
    }
}

/// The clearance at `t` between the vehicle polygon `veh` (altitudes `z`) and body `b`: the
/// larger of the horizontal distance to the body's convex hull and the vertical gap.
fn clearance(b: &Body, t: f64, veh: &[[f64; 2]], z: [f64; 2]) -> f64 {
    let (poly, lo, hi) = b.at(t);
    let gap_z = (lo - z[1]).max(z[0] - hi).max(0.0);
    convex_distance(veh, &convex_hull(&poly)).max(gap_z)
}

/// The swept bounding box of body `b` over `[t0, t1]` (vertices move linearly).
fn swept_box(b: &Body, t0: f64, t1: f64) -> [f64; 4] {
    let (p0, _, _) = b.at(t0);
    let (p1, _, _) = b.at(t1);
    bbox(&[p0, p1].concat())
}

fn grow(b: [f64; 4], d: f64) -> [f64; 4] {
    [b[0] - d, b[1] + d, b[2] - d, b[3] + d]
}

/// The checker's view of mission `m`: manoeuvres through the bounded point regions and the
/// area regions (indexed by turn).
fn runtime<'a>(
    m: &'a Mission,
    bounded: &'a [Bounded<'a>],
    area_progs: &'a [Program<'a>],
) -> (Vec<Leg<'a>>, Vec<Cell<'a>>, Vec<Obstacle<'a>>) {
    let legs: Vec<Leg> = m
        .legs
        .iter()
        .map(|l| match *l {
            MLeg::Straight(w, a, b) => Leg::Straight(StraightLeg {
                t0: w[0],
                t1: w[1],
                from: Point3::from(a),
                to: Point3::from(b),
            }),
            MLeg::Turn {
                window,
                turn,
                at,
                heading,
                z,
            } => Leg::Manoeuvre(Manoeuvre {
                t0: window[0],
                t1: window[1],
                place: Placement::new(Point2::from(at), heading, Plane::Horizontal { z }),
                region: &bounded[turn] as &dyn Region,
                params: &[],
                area: Some(&area_progs[turn] as &dyn Region),
            }),
        })
        .collect();
    let cells: Vec<Cell> = m.bodies[..m.n_cells]
        .iter()
        .map(|b| Cell {
            vertices: &b.verts,
            velocities: &b.vels,
            floor: b.z[0],
            ceiling: b.z[1],
            vertical_speed: b.vsp,
            time: b.time,
        })
        .collect();
    let obstacles: Vec<Obstacle> = m.bodies[m.n_cells..]
        .iter()
        .map(|b| match b.verts.len() {
            1 => Obstacle::Point {
                at: Point2::new(b.verts[0].x, b.verts[0].y),
                z: b.z,
            },
            _ => Obstacle::Polygon {
                vertices: &b.verts,
                z: b.z,
            },
        })
        .collect();
    (legs, cells, obstacles)
}

#[test]
fn missions_never_miss_a_conflict_brute_force() {
    let heavy = std::env::var("CORNERS_HEAVY").is_ok_and(|v| v == "1");
    let missions = if heavy { 100_000 } else { 10_000 };
    let point: Vec<CompiledRegion> = TURNS.iter().map(|t| region(t.spec, false)).collect();
    let area: Vec<CompiledRegion> = TURNS.iter().map(|t| region(t.spec, true)).collect();
    let progs: Vec<_> = point.iter().map(|r| r.program().unwrap()).collect();
    // The point regions with the bound of their swept vehicle: the broad phase.
    let bounded: Vec<Bounded> = TURNS
        .iter()
        .zip(&progs)
        .map(|(t, p)| Bounded {
            region: p as &dyn Region,
            rect: unsafe_rect(&spec_of(t.spec, false)).expect("a bounded trajectory"),
        })
        .collect();
    let area_progs: Vec<_> = area.iter().map(|r| r.program().unwrap()).collect();
    let vehicle_poly = rect_at([0.0, 0.0]).map(Vect2::from);
    let vehicle = Vehicle {
        polygon: &vehicle_poly,
        below: VZ,
        above: VZ,
    };
    let mut rng = Rng(0x5eed_c0de_0012_0012);
    let (mut reported, mut brute_hits, mut samples) = (0usize, 0usize, 0usize);
    let (mut turn_reported, mut turn_near, mut pruned) = (0usize, 0usize, 0usize);
    let (mut worst_straight, mut worst_turn) = (f64::NEG_INFINITY, f64::NEG_INFINITY);
    let (mut regs, mut reach) = (vec![Enclosure::UNWRITTEN; 4096], vec![false; 8192]);
    let mut scratch = Scratch {
        regs: &mut regs,
        reach: &mut reach,
    };
    for case in 0..missions {
        let m = random_mission(&mut rng);
        let (legs, cells, obstacles) = runtime(&m, &bounded, &area_progs);
        let checker = Checker::new(&legs, &cells, &obstacles, vehicle, BUFF, 1e-3)
            .unwrap_or_else(|e| panic!("case {case}: {e}"));
        let mut found: Vec<(usize, usize, Vec<[f64; 2]>)> = Vec::new();
        checker
            .check(&mut scratch, |c| {
                let body = match c.target {
                    Target::Cell(i) => i,
                    Target::Obstacle(i) => m.n_cells + i,
                };
                found.push((
                    c.leg,
                    body,
                    c.intervals.iter().map(|i| [i.lo, i.hi]).collect(),
                ));
            })
            .unwrap_or_else(|e| panic!("case {case}: {e}"));
        // The checking loop allocates nothing (the counting allocator of this binary).
        let (allocs, counted) = count_allocations(|| {
            let mut n = 0usize;
            checker.check(&mut scratch, |_| n += 1).map(|()| n)
        });
        assert_eq!(
            (allocs, counted),
            (0, Ok(found.len())),
            "case {case}: allocations in Checker::check"
        );
        // Without the broad phase, the narrow phase alone reports at least as much.
        let mut all = checker;
        all.broad_phase = false;
        let mut narrow: Vec<(usize, Target)> = Vec::new();
        all.check(&mut scratch, |c| narrow.push((c.leg, c.target)))
            .unwrap_or_else(|e| panic!("case {case}: {e}"));
        for f in &found {
            let t = if f.1 < m.n_cells {
                Target::Cell(f.1)
            } else {
                Target::Obstacle(f.1 - m.n_cells)
            };
            assert!(
                narrow.contains(&(f.0, t)),
                "case {case}: the broad phase added {f:?}"
            );
        }
        pruned += narrow.len() - found.len();
        reported += found.len();
        for (k, leg) in m.legs.iter().enumerate() {
            for (bi, b) in m.bodies.iter().enumerate() {
                let rep = found.iter().find(|f| f.0 == k && f.1 == bi).map(|f| &f.2);
                match *leg {
                    MLeg::Straight(w, a, e) => {
                        for iv in rep.into_iter().flatten() {
                            assert!(w[0] <= iv[0] && iv[0] <= iv[1] && iv[1] <= w[1]);
                        }
                        // No false alarm beyond the documented over-approximation: at every
                        // reported time (sampled) the vehicle is within 3 buff of the body's
                        // hull, plus a warping cell's sub-window growth, or its slab.
                        let bound = 3.0 * BUFF + warp_extra(b, w[1] - w[0]) + 1e-6;
                        for iv in rep.into_iter().flatten() {
                            for s in 0..=8 {
                                let t = iv[0] + (iv[1] - iv[0]) * s as f64 / 8.0;
                                let r = (t - w[0]) / (w[1] - w[0]);
                                let p: [f64; 3] = std::array::from_fn(|k| a[k] + r * (e[k] - a[k]));
                                let c =
                                    clearance(b, t, &rect_at([p[0], p[1]]), [p[2] - VZ, p[2] + VZ]);
                                worst_straight = worst_straight.max(c - bound + 1e-6);
                                assert!(
                                    c <= bound,
                                    "case {case}: straight leg {k} reports body {bi} at t = {t}, clearance {c} > {bound}"
                                );
                            }
                        }
                        // Chunks of 5 s, skipped when the swept boxes are apart; else 0.02 s steps.
                        let chunks = ((w[1] - w[0]) / 5.0).ceil() as usize;
                        for ch in 0..chunks {
                            let ta = w[0] + (w[1] - w[0]) * ch as f64 / chunks as f64;
                            let tb = w[0] + (w[1] - w[0]) * (ch + 1) as f64 / chunks as f64;
                            let pos = |t: f64| {
                                let r = (t - w[0]) / (w[1] - w[0]);
                                [
                                    a[0] + r * (e[0] - a[0]),
                                    a[1] + r * (e[1] - a[1]),
                                    a[2] + r * (e[2] - a[2]),
                                ]
                            };
                            let (pa, pb) = (pos(ta), pos(tb));
                            let vb =
                                grow(bbox(&[[pa[0], pa[1]], [pb[0], pb[1]]]), HW.max(HH) + 1.0);
                            if boxes_apart(vb, grow(swept_box(b, ta, tb), 1.0)) {
                                continue;
                            }
                            let n = ((tb - ta) / 0.02).ceil() as usize;
                            for s in 0..=n {
                                let t = (ta + (tb - ta) * s as f64 / n as f64).min(w[1]);
                                let p = pos(t);
                                samples += 1;
                                if meets(b, t, [p[0], p[1]], [p[2] - VZ, p[2] + VZ]) {
                                    brute_hits += 1;
                                    let covered = rep.is_some_and(|r| {
                                        r.iter().any(|iv| iv[0] <= t && t <= iv[1])
                                    });
                                    assert!(
                                        covered,
                                        "case {case}: straight leg {k} meets body {bi} at t = {t}, reported {rep:?}"
                                    );
                                }
                            }
                        }
                    }
                    MLeg::Turn {
                        window,
                        turn,
                        at,
                        heading,
                        z,
                    } => {
                        let (c, s) = (heading.cos(), heading.sin());
                        if rep.is_some() {
                            turn_reported += 1;
                            // Nothing can be missed. No false alarm beyond the documented
                            // over-approximation: the frame box of the body's sweep over the
                            // window meets the swept vehicle (its slab the vehicle's band).
                            let (p0, lo0, hi0) = b.at(window[0]);
                            let (p1, lo1, hi1) = b.at(window[1]);
                            let frame: Vec<[f64; 2]> = p0
                                .iter()
                                .chain(&p1)
                                .map(|q| {
                                    let (dx, dy) = (q[0] - at[0], q[1] - at[1]);
                                    [c * dx + s * dy, -s * dx + c * dy]
                                })
                                .collect();
                            let r = bbox(&frame);
                            let gap_z = (lo0.min(lo1) - z[1]).max(z[0] - hi0.max(hi1)).max(0.0);
                            // The swept vehicle sampled every metre of x: the vehicle moves at
                            // most |(1, f')| <= 1.7 per unit of x, so 0.85 off between samples.
                            let near = (0..=800)
                                .map(|i| {
                                    let x = X_END * i as f64 / 800.0;
                                    let y = (TURNS[turn].f)(x);
                                    let dx = (r[0] - (x + HW)).max((x - HW) - r[1]).max(0.0);
                                    let dy = (r[2] - (y + HH)).max((y - HH) - r[3]).max(0.0);
                                    dx.hypot(dy)
                                })
                                .fold(f64::INFINITY, f64::min);
                            let lower = (near - 0.85).max(gap_z);
                            worst_turn = worst_turn.max(lower);
                            assert!(
                                lower <= 1e-6,
                                "case {case}: manoeuvre leg {k} reports body {bi} at clearance {lower}"
                            );
                            continue;
                        }
                        let place = |x: f64| {
                            let y = (TURNS[turn].f)(x);
                            [at[0] + c * x - s * y, at[1] + s * x + c * y]
                        };
                        let sw = swept_box(b, window[0], window[1]);
                        // The manoeuvre's box: its chord points grown by the vehicle and the
                        // sagitta of 1 m steps (well under 1 m here).
                        let pts: Vec<[f64; 2]> =
                            (0..=80).map(|i| place(X_END * i as f64 / 80.0)).collect();
                        if boxes_apart(grow(bbox(&pts), 40.0), grow(sw, 1.0)) {
                            continue;
                        }
                        turn_near += 1;
                        let nt = 24;
                        for it in 0..=nt {
                            let t = window[0] + (window[1] - window[0]) * it as f64 / nt as f64;
                            for ix in 0..=800 {
                                let p = place(X_END * ix as f64 / 800.0);
                                samples += 1;
                                // The vehicle does not rotate: its rectangle is axis-aligned in
                                // the manoeuvre's frame, so rotated in the world's.
                                let veh: Vec<[f64; 2]> = rect_at([0.0, 0.0])
                                    .iter()
                                    .map(|q| {
                                        [p[0] + c * q[0] - s * q[1], p[1] + s * q[0] + c * q[1]]
                                    })
                                    .collect();
                                let (poly, lo, hi) = b.at(t);
                                if z[1] < lo + 1e-6 || z[0] > hi - 1e-6 {
                                    continue;
                                }
                                let hit = if poly.len() == 1 {
                                    let q = poly[0];
                                    let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
                                    let (u, v) = (c * dx + s * dy, -s * dx + c * dy);
                                    u.abs() < HW - 1e-6 && v.abs() < HH - 1e-6
                                } else {
                                    !boxes_apart(bbox(&veh), bbox(&poly))
                                        && polygons_meet(&veh, &poly, 1e-6)
                                };
                                assert!(
                                    !hit,
                                    "case {case}: manoeuvre leg {k} meets body {bi} at t = {t}, x = {}, not reported",
                                    X_END * ix as f64 / 800.0
                                );
                            }
                        }
                    }
                }
            }
        }
    }
    eprintln!(
        "{missions} missions: {reported} conflicts reported ({turn_reported} on manoeuvres), \
         {brute_hits} brute-force hits on straight legs in {samples} samples, \
         {turn_near} unreported manoeuvre pairs near enough to step, \
         {pruned} narrow-phase reports the broad phase removed; \
         worst reported clearance: {worst_straight:.3} past the bound (straight legs), \
         {worst_turn:.3} (manoeuvres, lower bound)"
    );
    assert!(
        brute_hits > 10 * missions
            && reported > missions / 4
            && turn_reported > missions / 20
            && turn_near > missions / 20,
        "the missions must meet things"
    );
}

/// The region of `trajectory` with the vehicle `rectangle(w, h)` (full sizes), compiled.
fn region_with(trajectory: &str, w: u32, h: u32) -> CompiledRegion {
    let src = format!("vehicle rectangle({w}, {h})\ntrajectory\n    {trajectory}\n");
    let spec = corners::lang::parse(&src, "moved.corners").expect("spec parses");
    let r = corners::region::generate(&spec).expect("region generates");
    compile(&r.formula, &r.params).expect("region compiles")
}

/// Whether the checker reports the point obstacle `p` against the manoeuvre placed at `at`
/// with `heading` (with or without the area region).
fn placed_verdict(
    region: &dyn Region,
    area: Option<&dyn Region>,
    at: [f64; 2],
    heading: f64,
    p: [f64; 2],
) -> bool {
    let legs = [Leg::Manoeuvre(Manoeuvre {
        t0: 0.0,
        t1: 10.0,
        place: Placement::new(
            Point2::from(at),
            heading,
            Plane::Horizontal { z: [0.0, 1.0] },
        ),
        region,
        params: &[],
        area,
    })];
    let obstacles = [Obstacle::Point {
        at: Point2::from(p),
        z: [0.0, 1.0],
    }];
    let checker = Checker::new(&legs, &[], &obstacles, Vehicle::POINT, 0.1, 1e-3).unwrap();
    let mut hit = false;
    let (mut regs, mut reach) = (vec![Enclosure::UNWRITTEN; 4096], vec![false; 8192]);
    let mut scratch = Scratch {
        regs: &mut regs,
        reach: &mut reach,
    };
    checker.check(&mut scratch, |_| hit = true).unwrap();
    hit
}

#[test]
fn a_placed_manoeuvre_is_the_region_of_the_moved_trajectory() {
    let base = region("y = x^2/2000 for 0 <= x <= 800", false);
    let base_area = region("y = x^2/2000 for 0 <= x <= 800", true);
    let (prog, area) = (base.program().unwrap(), base_area.program().unwrap());
    let mut rng = Rng(0xf7a3_e5ee_d000_0001);
    let (mut regs, mut reach) = (vec![Enclosure::UNWRITTEN; 4096], vec![false; 8192]);
    let mut scratch = Scratch {
        regs: &mut regs,
        reach: &mut reach,
    };
    let (mut unsafe_points, mut compared) = (0, 0);
    for (a, b) in [(0i32, 0i32), (1500, -700), (-4321, 2500)] {
        // The trajectory turned by k quarter turns about the origin, then moved by (a, b).
        let moved = [
            (
                format!("y = (x - {a})^2/2000 + {b} for {a} <= x <= {}", a + 800),
                40,
                20,
            ),
            (
                format!("x = {a} - (y - {b})^2/2000 for {b} <= y <= {}", b + 800),
                20,
                40,
            ),
            (
                format!("y = {b} - (x - {a})^2/2000 for {} <= x <= {a}", a - 800),
                40,
                20,
            ),
            (
                format!("x = {a} + (y - {b})^2/2000 for {} <= y <= {b}", b - 800),
                20,
                40,
            ),
        ];
        for (k, (traj, w, h)) in moved.iter().enumerate() {
            let exact = region_with(traj, *w, *h);
            let exact = exact.program().unwrap();
            let heading = std::f64::consts::FRAC_PI_2 * k as f64;
            for _ in 0..400 {
                // Points around the moved trajectory (half of them within 40 of it).
                let u = rng.uniform(-100.0, 900.0);
                let v = if rng.below(2) == 0 {
                    u * u / 2000.0 + rng.uniform(-40.0, 40.0)
                } else {
                    rng.uniform(-200.0, 600.0)
                };
                let (c, s) = (heading.cos().round(), heading.sin().round());
                let p = [a as f64 + c * u - s * v, b as f64 + s * u + c * v];
                let truth =
                    |q: [f64; 2], sc: &mut Scratch| exact.is_unsafe(&[], q[0], q[1], sc).unwrap();
                let here = truth(p, &mut scratch);
                unsafe_points += usize::from(here);
                // Near the boundary (within 1e-6), the two may differ by rounding only.
                let near_boundary = [[1e-6, 0.0], [-1e-6, 0.0], [0.0, 1e-6], [0.0, -1e-6]]
                    .iter()
                    .any(|d| truth([p[0] + d[0], p[1] + d[1]], &mut scratch) != here);
                let plain = placed_verdict(&prog, None, [a as f64, b as f64], heading, p);
                let boxed = placed_verdict(&prog, Some(&area), [a as f64, b as f64], heading, p);
                assert!(
                    boxed || !here,
                    "the area path misses {p:?} (quarter turns {k}, at ({a}, {b}))"
                );
                if !near_boundary {
                    compared += 1;
                    assert_eq!(plain, here, "{p:?}, quarter turns {k}, at ({a}, {b})");
                    assert_eq!(
                        boxed, here,
                        "{p:?} through the area region, quarter turns {k}, at ({a}, {b})"
                    );
                }
            }
        }
    }
    assert!(
        unsafe_points > 1000 && compared > 4000,
        "{unsafe_points} unsafe of {compared}"
    );
}

/// The example mission, through the CLI's library entry point: each conflict named by leg
/// and cell or obstacle.
#[test]
fn the_example_mission_reports_its_conflicts() {
    let path =
        std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/missions/mission.json");
    let text = std::fs::read_to_string(&path).unwrap();
    let report = corners::plan::run_plan_in(&text, path.parent().unwrap()).unwrap();
    let out = report.to_string();
    for line in [
        "leg 1 (straight), obstacle 1 \"mast\": [29.849, 30.151]",
        "leg 2 (manoeuvre), obstacle 3 \"tower\": in the unsafe region, during [60.000, 75.000]",
        "leg 3 (straight), cell 1 \"storm\": [98.918, 113.167]",
        "leg 4 (manoeuvre), obstacle 4 \"ridge\": in the unsafe region, during [135.000, 195.000]",
        "leg 5 (manoeuvre), cell 2 \"anvil\": in the unsafe region, during [195.000, 225.000]",
    ] {
        assert!(out.contains(line), "missing {line:?} in\n{out}");
    }
    assert!(!out.contains("hangar"), "{out}");
    assert!(report.to_json().contains("\"leg_kind\": \"manoeuvre\""));
}

/// Bad missions get an error naming the field, never a panic.
#[test]
fn bad_missions_name_the_field() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("examples/missions");
    let straight = r#"{"t0": 0, "t1": 10, "from": [0, 0, 0], "to": [100, 0, 0]}"#;
    let turn = |extra: &str| {
        format!(
            r#"{{"spec": "uav_turn.corners", "at": [0, 0], "heading": 0, "z": [0, 10], "t0": 10, "t1": 20{extra}}}"#
        )
    };
    let cases = [
        (format!(r#"{{"legs": [{straight}, {{"t0": 5, "t1": 8, "from": [0,0,0], "to": [1,1,1]}}]}}"#), "legs[1].t0"),
        (r#"{"legs": [{"t0": 5, "t1": 1, "from": [0,0,0], "to": [1,1,1]}]}"#.to_string(), "legs[0].t1"),
        (r#"{"legs": [{"spec": "nope.corners", "at": [0, 0], "heading": 0, "z": [0, 1], "t0": 0, "t1": 1}]}"#.to_string(), "legs[0].spec"),
        (format!(r#"{{"legs": [{}]}}"#, turn(r#", "set": {"R": 1}"#)), "legs[0].set"),
        (r#"{"legs": [{"t0": 0, "t1": 1, "from": [0, 0], "to": [1, 1, 1]}]}"#.to_string(), "legs[0].from"),
        (format!(r#"{{"legs": [{straight}], "cells": [{{"vertices": [[0,0],[1,0],[1,1]], "velocities": [[0,0]], "floor": 0, "ceiling": 1}}]}}"#), "cells[0].velocities"),
        (format!(r#"{{"legs": [{}]}}"#, turn("").replace(r#""z": [0, 10], "#, "")), "legs[0].z"),
        (format!(r#"{{"legs": [{straight}], "obstacles": [{{"at": [0, 0]}}]}}"#), "obstacles[0].z"),
        (r#"{"legs": [{"t0": NaN, "t1": 1, "from": [0,0,0], "to": [1,1,1]}]}"#.to_string(), "not valid JSON"),
    ];
    for (text, field) in cases {
        let e = corners::plan::run_plan_in(&text, &dir)
            .expect_err(&text)
            .to_string();
        assert!(e.contains(field), "{text}\n -> {e}\n(expected {field})");
    }
    // A spec that does not parse.
    let tmp = std::env::temp_dir().join("corners_bad_mission_spec.corners");
    std::fs::write(
        &tmp,
        "vehicle rectangle(1, 1\ntrajectory\n    y = x for 0 <= x <= 1\n",
    )
    .unwrap();
    let text = format!(
        r#"{{"legs": [{{"spec": {:?}, "at": [0, 0], "heading": 0, "z": [0, 1], "t0": 0, "t1": 1}}]}}"#,
        tmp.display().to_string()
    );
    let e = corners::plan::run_plan_in(&text, &dir)
        .unwrap_err()
        .to_string();
    assert!(e.contains("legs[0].spec"), "{e}");
}

#[test]
fn the_counting_allocator_counts_this_thread() {
    let (n, v) = count_allocations(|| vec![0u8; 8]);
    assert!(n >= 1 && v.len() == 8, "{n} allocations counted");
    let (n, ()) = count_allocations(|| ());
    assert_eq!(n, 0);
}
