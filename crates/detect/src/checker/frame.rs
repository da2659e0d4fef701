//! Placing a manoeuvre in the world: the frame its region was generated in, and what a 3D
//! obstacle looks like from there (a rectangle in the manoeuvre's plane, and the extent across
//! it).

use nalgebra::{Isometry2, Point2};

/// The plane a manoeuvre's region lives in, and the vehicle's extent across it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Plane {
    /// A horizontal manoeuvre (a turn, a Dubins path): the region's `(x, y)` is the
    /// horizontal plane through the placement, and the vehicle stays within the altitudes
    /// `z = [lo, hi]` (its own vertical extent included) during the manoeuvre.
    Horizontal {
        /// The vehicle's altitude range over the manoeuvre.
        z: [f64; 2],
    },
    /// A vertical manoeuvre (the ACAS X climb, a side view): the region's `x` runs along the
    /// heading from the placement's origin, its `y` is the altitude above `z0`, and the
    /// vehicle stays within `half_width` of the vertical plane through the heading.
    Vertical {
        /// The altitude of the region's origin.
        z0: f64,
        /// The vehicle's half-extent across the plane.
        half_width: f64,
    },
}

/// Where a manoeuvre is in the world: the isometry from its frame to the world's horizontal
/// plane (the start point and the heading) and its plane.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Placement {
    /// Manoeuvre frame -> world (horizontal).
    pub iso: Isometry2<f64>,
    /// The plane of the region.
    pub plane: Plane,
}

/// The rectangle, in a manoeuvre's frame, that contains the projection of a set of world
/// points, and the range across the plane: `lo`/`hi` in the frame, `across` across it.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct FrameBox {
    pub(crate) lo: Point2<f64>,
    pub(crate) hi: Point2<f64>,
}

impl Placement {
    /// A placement from a start point and a heading (radians, counterclockwise from the
    /// world's x axis): the region's x axis points along the heading.
    pub fn new(at: Point2<f64>, heading: f64, plane: Plane) -> Self {
        Placement {
            iso: Isometry2::new(at.coords, heading),
            plane,
        }
    }

    /// The vehicle's extent across the plane: altitudes (horizontal) or lateral offsets
    /// (vertical).
    pub(crate) fn across_band(&self) -> [f64; 2] {
        match self.plane {
            Plane::Horizontal { z } => z,
            Plane::Vertical { half_width, .. } => [-half_width, half_width],
        }
    }

    /// The bounding box in the frame, and the range across the plane, of the prism
    /// `{(p, z) : p in hull(pts), z in [z_lo, z_hi]}` (`pts` horizontal world points):
    /// `None` when the range across misses `band`. Rounding is covered: both are widened by
    /// `8·ε·m` (`ε = 2^-52`, `m` the largest coordinate of the points and the translation).
    /// With `u = ε/2`, `d = p − t` rounds by `u|d|` per coordinate, `|d_k| <= 2m`; the frame
    /// coordinate `c·d_x ± s·d_y` adds `γ_2 (|d_x| + |d_y|)`; and the stored `(c, s)` differs
    /// from the exact `(cos θ, sin θ)` by at most `u` each (below one ulp, `|c|, |s| <= 1`),
    /// which moves the exact preimage by `u (|d_x| + |d_y|)`: in all at most
    /// `(2√2 + 8 + 4) u m < 7.5 ε m`.
    pub(crate) fn frame_box(
        &self,
        pts: impl Iterator<Item = Point2<f64>>,
        z: [f64; 2],
    ) -> Option<FrameBox> {
        let (mut lo, mut hi) = ([f64::INFINITY; 2], [f64::NEG_INFINITY; 2]);
        let mut mag = self.iso.translation.vector.abs().max();
        for p in pts {
            mag = mag.max(p.coords.abs().max());
            let q = self.iso.inverse_transform_point(&p);
            for k in 0..2 {
                lo[k] = lo[k].min(q[k]);
                hi[k] = hi[k].max(q[k]);
            }
        }
        let e = 8.0 * f64::EPSILON * mag + f64::MIN_POSITIVE;
        let band = self.across_band();
        let (u, across, v) = match self.plane {
            Plane::Horizontal { .. } => ([lo[0], hi[0]], z, [lo[1], hi[1]]),
            Plane::Vertical { z0, .. } => {
                let ez = 4.0 * f64::EPSILON * (z0.abs() + z[0].abs().max(z[1].abs()));
                (
                    [lo[0], hi[0]],
                    [lo[1], hi[1]],
                    [z[0] - z0 - ez, z[1] - z0 + ez],
                )
            }
        };
        if across[1] + e < band[0] || across[0] - e > band[1] {
            return None;
        }
        Some(FrameBox {
            lo: Point2::new(u[0] - e, v[0] - e),
            hi: Point2::new(u[1] + e, v[1] + e),
        })
    }
}
