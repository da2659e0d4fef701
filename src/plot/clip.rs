//! Clipping segments and polygons to the window, hatching, and thinning polylines.

use super::HATCH_SPACING;

/// Liang–Barsky: the part of segment `a b` inside `[x0, x1] x [y0, y1]`.
pub(super) fn clip_segment(
    a: (f64, f64),
    b: (f64, f64),
    [x0, x1, y0, y1]: [f64; 4],
) -> Option<((f64, f64), (f64, f64))> {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let (mut t0, mut t1) = (0.0_f64, 1.0_f64);
    for (p, q) in [
        (-dx, a.0 - x0),
        (dx, x1 - a.0),
        (-dy, a.1 - y0),
        (dy, y1 - a.1),
    ] {
        if p == 0.0 {
            if q < 0.0 {
                return None;
            }
        } else {
            let r = q / p;
            if p < 0.0 {
                t0 = t0.max(r);
            } else {
                t1 = t1.min(r);
            }
        }
    }
    if t0 > t1 {
        return None;
    }
    let at = |t: f64| {
        if t == 0.0 {
            a
        } else if t == 1.0 {
            b
        } else {
            (a.0 + t * dx, a.1 + t * dy)
        }
    };
    Some((at(t0), at(t1)))
}

/// A sampled line (`None` where it is undefined: the line breaks there) clipped to
/// `bounds`: the polylines of its parts inside.
pub(super) fn clip_polyline(
    samples: &[Option<(f64, f64)>],
    bounds: [f64; 4],
) -> Vec<Vec<(f64, f64)>> {
    let mut lines = Vec::new();
    let mut cur: Vec<(f64, f64)> = Vec::new();
    let mut prev: Option<(f64, f64)> = None;
    for &p in samples {
        let seg = match (prev, p) {
            (Some(a), Some(b)) => clip_segment(a, b, bounds).map(|c| (c, b)),
            _ => None,
        };
        match seg {
            Some(((ca, cb), b)) => {
                if cur.last().is_some_and(|l| *l != ca) {
                    // Re-entered the plot area.
                    lines.push(std::mem::take(&mut cur));
                }
                if cur.is_empty() {
                    cur.push(ca);
                }
                cur.push(cb);
                if cb != b {
                    lines.push(std::mem::take(&mut cur));
                }
            }
            // Outside the plot area, or undefined here: the line breaks.
            None if !cur.is_empty() => lines.push(std::mem::take(&mut cur)),
            None => {}
        }
        prev = p;
    }
    if !cur.is_empty() {
        lines.push(cur);
    }
    lines
}

/// Sutherland–Hodgman: the convex polygon `poly` clipped to `[x0, x1] x [y0, y1]`.
pub(super) fn clip_polygon(poly: &[(f64, f64)], [x0, x1, y0, y1]: [f64; 4]) -> Vec<(f64, f64)> {
    type Inside = fn((f64, f64), f64) -> bool;
    type Cut = fn((f64, f64), (f64, f64), f64) -> (f64, f64);
    let cut_x: Cut = |a, b, x| (x, a.1 + (b.1 - a.1) * (x - a.0) / (b.0 - a.0));
    let cut_y: Cut = |a, b, y| (a.0 + (b.0 - a.0) * (y - a.1) / (b.1 - a.1), y);
    let planes: [(Inside, Cut, f64); 4] = [
        (|p, v| p.0 >= v, cut_x, x0),
        (|p, v| p.0 <= v, cut_x, x1),
        (|p, v| p.1 >= v, cut_y, y0),
        (|p, v| p.1 <= v, cut_y, y1),
    ];
    let mut out = poly.to_vec();
    for (inside, cut, v) in planes {
        let input = std::mem::take(&mut out);
        for i in 0..input.len() {
            let cur = input[i];
            let prev = input[(i + input.len() - 1) % input.len()];
            match (inside(prev, v), inside(cur, v)) {
                (true, true) => out.push(cur),
                (true, false) => out.push(cut(prev, cur, v)),
                (false, true) => {
                    out.push(cut(prev, cur, v));
                    out.push(cur);
                }
                (false, false) => {}
            }
        }
    }
    if out.len() < 3 {
        out.clear();
    }
    out
}

/// Hatch lines `x + y = c` (pixels; `/` on screen) across a convex polygon, `c` on a fixed
/// lattice so that overlapping notches hatch alike.
pub(super) fn hatch(poly: &[(f64, f64)]) -> Vec<[(f64, f64); 2]> {
    if poly.len() < 3 {
        return Vec::new();
    }
    let s = |p: &(f64, f64)| p.0 + p.1;
    let lo = poly.iter().map(s).fold(f64::INFINITY, f64::min);
    let hi = poly.iter().map(s).fold(f64::NEG_INFINITY, f64::max);
    let mut out = Vec::new();
    let mut c = (lo / HATCH_SPACING).floor() * HATCH_SPACING + HATCH_SPACING;
    while c < hi {
        // Points where the polygon's edges cross x + y = c; the line's chord runs between the
        // extreme ones (sorted along the line by x).
        let mut pts: Vec<(f64, f64)> = Vec::new();
        for i in 0..poly.len() {
            let (a, b) = (poly[i], poly[(i + 1) % poly.len()]);
            let (sa, sb) = (s(&a) - c, s(&b) - c);
            if (sa <= 0.0 && sb > 0.0) || (sa > 0.0 && sb <= 0.0) {
                let t = sa / (sa - sb);
                pts.push((a.0 + t * (b.0 - a.0), a.1 + t * (b.1 - a.1)));
            }
        }
        if pts.len() >= 2 {
            let first = pts
                .iter()
                .copied()
                .fold(pts[0], |m, p| if p.0 < m.0 { p } else { m });
            let last = pts
                .iter()
                .copied()
                .fold(pts[0], |m, p| if p.0 > m.0 { p } else { m });
            out.push([first, last]);
        }
        c += HATCH_SPACING;
    }
    out
}

/// Drop points closer than `d` to the last kept one (the last point is always kept).
pub(super) fn thin(line: &[(f64, f64)], d: f64) -> Vec<(f64, f64)> {
    let mut out: Vec<(f64, f64)> = Vec::with_capacity(line.len());
    for (i, &p) in line.iter().enumerate() {
        let keep = match out.last() {
            None => true,
            Some(q) => i + 1 == line.len() || (p.0 - q.0).hypot(p.1 - q.1) >= d,
        };
        if keep {
            out.push(p);
        }
    }
    out
}
