//! Geodetic input: WGS-84 latitude, longitude (degrees) and altitude (metres above the
//! ellipsoid) projected to the local east-north frame at a reference point.
//!
//! # The frame
//! A point `(lat, lon, alt)` goes to ECEF (Eq. G1 below), then to east-north-up at the
//! reference `(lat0, lon0)` (Eq. G2, a rotation of the ECEF difference). The plan's world is
//! flat with altitude: `x`, `y` are the **east and north** components of the point's foot on
//! the ellipsoid, `(lat, lon, 0)`, and `z` is its **altitude** `alt` itself, not the ENU "up"
//! (which drops by `d²/2R` away from the reference: 785 m at 100 km), so that floors, ceilings
//! and altitude bands stay exact. Headings stay counterclockwise from the frame's x axis (east),
//! and velocities are given in the frame, in m/s east and north.
//!
//! # The projection's error
//! The map from the ellipsoid to the tangent plane (orthographic) has, at a point within
//! geodesic distance `S` of the reference, local scale factors between `cos(S/R)` and 1 (the
//! surface normal there is tilted by at most `S/R` from the reference's; `R` = the smallest
//! radius of curvature of WGS-84, `a(1 − e²)` = 6 335 439 m). So, for any two points of a plan
//! whose points all lie within `S`:
//! - their plane distance and their geodesic distance `s ≤ 2S` differ by at most
//!   `s (1 − cos(S/R)) ≤ S³/R²`;
//! - a geodesic between them maps to a curve of curvature at most `S/R²` (the normal curvature
//!   `1/R` times the tilt `S/R`), within `S L²/(8R²) ≤ S³/(2R²)` of the straight segment (its
//!   chord, `L ≤ 2S`); flown at constant ground speed it runs ahead or behind the constant
//!   velocity point by at most `L (1 − cos(S/R)) ≤ S³/R²`.
//!
//! The vehicle the checker flies (straight in the plane) is thus within `1.5 S³/R²` of where a
//! vehicle flying the geodesics is mapped, and distances near a conflict are distorted by
//! less; [`projection_error`] states `2 S³/R²` (49.9 m at S = 100 km, 0.05 m at 10 km), with
//! `S` bounded from above from the plane distance `ρ` as `ρ (1 + ρ²/R²)`. The checker adds it to
//! every margin automatically (see `mission.rs`): the vehicle on straight legs is grown by it,
//! every obstacle and cell box evaluated through a manoeuvre's area region too, and a side-view
//! manoeuvre's lateral reach. Plans reaching farther than [`MAX_EXTENT`] are refused.

use super::{as_obj, field_err, kind, vect, vects, Obj, PlanError};
use nalgebra::{Matrix3, Vector3};
use serde::Serialize;
use serde_json::Value;
use std::fmt;

/// WGS-84 semi-major axis, metres.
pub const A: f64 = 6_378_137.0;
/// WGS-84 flattening.
pub const F: f64 = 1.0 / 298.257_223_563;
/// The first eccentricity squared, `f (2 − f)`.
pub const E2: f64 = F * (2.0 - F);
/// The smallest radius of curvature of the ellipsoid (meridional, at the equator): `a (1 − e²)`.
pub const R_MIN: f64 = A * (1.0 - E2);
/// The farthest a geodetic plan's point may be from its reference (plane distance), metres.
pub const MAX_EXTENT: f64 = 300_000.0;

/// Why a geodetic position was refused.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum GeoError {
    /// The latitude is not a number in [-90, 90].
    #[error("latitude {0} is not in [-90, 90] degrees")]
    Latitude(f64),
    /// The longitude is not a number in [-180, 180].
    #[error("longitude {0} is not in [-180, 180] degrees")]
    Longitude(f64),
    /// The altitude is not finite.
    #[error("altitude {0} is not a finite number of metres")]
    Altitude(f64),
}

/// Checks a latitude, longitude (degrees) and altitude (metres).
pub fn check(lat: f64, lon: f64, alt: f64) -> Result<(), GeoError> {
    if !(-90.0..=90.0).contains(&lat) {
        return Err(GeoError::Latitude(lat));
    }
    if !(-180.0..=180.0).contains(&lon) {
        return Err(GeoError::Longitude(lon));
    }
    if !alt.is_finite() {
        return Err(GeoError::Altitude(alt));
    }
    Ok(())
}

/// ECEF coordinates (metres) of a geodetic point (degrees, metres above the ellipsoid):
/// `N = a / sqrt(1 − e² sin²φ)`, `(x, y, z) = ((N + h) cos φ cos λ, (N + h) cos φ sin λ,
/// (N (1 − e²) + h) sin φ)` (Eq. G1).
pub fn geodetic_to_ecef(lat: f64, lon: f64, alt: f64) -> Vector3<f64> {
    let (phi, lam) = (lat.to_radians(), lon.to_radians());
    let (sp, cp) = phi.sin_cos();
    let (sl, cl) = lam.sin_cos();
    let n = A / (1.0 - E2 * sp * sp).sqrt();
    Vector3::new(
        (n + alt) * cp * cl,
        (n + alt) * cp * sl,
        (n * (1.0 - E2) + alt) * sp,
    )
}

/// The geodetic point `(lat, lon, alt)` (degrees, metres) of ECEF coordinates: the latitude
/// by fixed-point iteration of `tan φ = (z + e² N sin φ) / p` (converges to the last bit in a
/// few steps away from the Earth's centre).
pub fn ecef_to_geodetic(v: Vector3<f64>) -> (f64, f64, f64) {
    let p = v.x.hypot(v.y);
    let lon = v.y.atan2(v.x);
    let mut phi = v.z.atan2(p * (1.0 - E2));
    let mut alt = 0.0;
    for _ in 0..20 {
        let sp = phi.sin();
        let n = A / (1.0 - E2 * sp * sp).sqrt();
        alt = if phi.cos().abs() > 1e-3 {
            p / phi.cos() - n
        } else {
            v.z / sp - n * (1.0 - E2)
        };
        let next = v.z.atan2(p * (1.0 - E2 * n / (n + alt)));
        if next == phi {
            break;
        }
        phi = next;
    }
    (phi.to_degrees(), lon.to_degrees(), alt)
}

/// The east-north-up frame at a reference point.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Enu {
    /// The reference latitude, degrees.
    pub lat0: f64,
    /// The reference longitude, degrees.
    pub lon0: f64,
    origin: Vector3<f64>,
    rot: Matrix3<f64>,
}

impl Enu {
    /// The frame at `(lat0, lon0, h0)`.
    pub fn new(lat0: f64, lon0: f64, h0: f64) -> Result<Enu, GeoError> {
        check(lat0, lon0, h0)?;
        let (sp, cp) = lat0.to_radians().sin_cos();
        let (sl, cl) = lon0.to_radians().sin_cos();
        // Rows: east, north, up in ECEF (Eq. G2: enu = rot (ecef − origin)).
        let rot = Matrix3::new(-sl, cl, 0.0, -sp * cl, -sp * sl, cp, cp * cl, cp * sl, sp);
        Ok(Enu {
            lat0,
            lon0,
            origin: geodetic_to_ecef(lat0, lon0, h0),
            rot,
        })
    }

    /// East, north, up of an ECEF point.
    pub fn from_ecef(&self, v: Vector3<f64>) -> Vector3<f64> {
        self.rot * (v - self.origin)
    }

    /// The ECEF point of east, north, up coordinates.
    pub fn to_ecef(&self, enu: Vector3<f64>) -> Vector3<f64> {
        self.rot.transpose() * enu + self.origin
    }

    /// East, north, up of a geodetic point.
    pub fn from_geodetic(&self, lat: f64, lon: f64, alt: f64) -> Vector3<f64> {
        self.from_ecef(geodetic_to_ecef(lat, lon, alt))
    }

    /// The plan's horizontal coordinates of `(lat, lon)`: east and north of its foot on the
    /// ellipsoid.
    pub fn horizontal(&self, lat: f64, lon: f64) -> [f64; 2] {
        let v = self.from_geodetic(lat, lon, 0.0);
        [v.x, v.y]
    }
}

/// The stated projection error (metres) of a plan whose points lie within plane distance
/// `extent` of the reference: `2 S³/R²` with `S = ρ (1 + ρ²/R²)` (module doc), rounded up.
pub fn projection_error(extent: f64) -> f64 {
    let r = extent / R_MIN;
    let s = extent * (1.0 + r * r);
    2.0 * s * (s / R_MIN) * (s / R_MIN) * (1.0 + 8.0 * f64::EPSILON)
}

/// The coordinates a plan is written in: the plane itself, or geodetic around a reference.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum Frame {
    /// `[x, y]`, `[x, y, z]` as given.
    Cartesian,
    /// `[lat, lon]`, `[lat, lon, alt]`, projected by the frame.
    Geodetic(Enu),
}

impl Frame {
    /// The frame of a plan: geodetic when it has a `reference` `{"lat", "lon"}`.
    pub(crate) fn of(top: &Obj<'_>) -> Result<Frame, PlanError> {
        let Some(v) = top.opt("reference") else {
            return Ok(Frame::Cartesian);
        };
        let o = as_obj(v, "reference")?;
        o.only(&["lat", "lon"])?;
        let (lat, lon) = (o.num("lat")?, o.num("lon")?);
        check(lat, lon, 0.0).map_err(|e| {
            let key = if matches!(e, GeoError::Latitude(_)) {
                "lat"
            } else {
                "lon"
            };
            field_err(&o.sub(key), e.to_string())
        })?;
        Enu::new(lat, lon, 0.0)
            .map(Frame::Geodetic)
            .map_err(|e| field_err("reference", e.to_string()))
    }

    /// A horizontal position: `[x, y]`, or `[lat, lon]` projected.
    pub(crate) fn xy(&self, v: &Value, path: &str) -> Result<[f64; 2], PlanError> {
        match self {
            Frame::Cartesian => vect(v, path),
            Frame::Geodetic(enu) => {
                if v.as_array().is_none_or(|a| a.len() != 2) {
                    return Err(field_err(
                        path,
                        format!("expected [lat, lon], found {}", kind(v)),
                    ));
                }
                let [lat, lon] = vect(v, path)?;
                geo_checked(lat, lon, 0.0, path)?;
                Ok(enu.horizontal(lat, lon))
            }
        }
    }

    /// A 3D position: `[x, y, z]`, or `[lat, lon, alt]` projected (`z` = the altitude).
    pub(crate) fn xyz(&self, v: &Value, path: &str) -> Result<[f64; 3], PlanError> {
        match self {
            Frame::Cartesian => super::mission::point3(v, path),
            Frame::Geodetic(enu) => {
                if v.as_array().is_none_or(|a| a.len() != 3) {
                    return Err(field_err(
                        path,
                        format!("expected [lat, lon, alt], found {}", kind(v)),
                    ));
                }
                let [lat, lon, alt] = super::mission::point3(v, path)?;
                geo_checked(lat, lon, alt, path)?;
                let [x, y] = enu.horizontal(lat, lon);
                Ok([x, y, alt])
            }
        }
    }

    /// An array of horizontal positions.
    pub(crate) fn xys(&self, v: &Value, path: &str) -> Result<Vec<[f64; 2]>, PlanError> {
        match self {
            Frame::Cartesian => vects(v, path),
            Frame::Geodetic(_) => v
                .as_array()
                .ok_or_else(|| {
                    field_err(
                        path,
                        format!("expected an array of [lat, lon], found {}", kind(v)),
                    )
                })?
                .iter()
                .enumerate()
                .map(|(i, x)| self.xy(x, &format!("{path}[{i}]")))
                .collect(),
        }
    }
}

/// A geodetic position checked, the error naming the coordinate (`path[0]` the latitude).
fn geo_checked(lat: f64, lon: f64, alt: f64, path: &str) -> Result<(), PlanError> {
    check(lat, lon, alt).map_err(|e| {
        let k = match e {
            GeoError::Latitude(_) => 0,
            GeoError::Longitude(_) => 1,
            GeoError::Altitude(_) => 2,
        };
        field_err(&format!("{path}[{k}]"), e.to_string())
    })
}

/// What a geodetic plan's report states about its frame.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct GeodeticNote {
    /// The reference `[lat, lon]`, degrees.
    pub reference: [f64; 2],
    /// The largest plane distance of the plan's points from the reference, metres.
    pub extent: f64,
    /// [`projection_error`] of that extent, metres: added to every margin.
    pub projection_error: f64,
}

impl fmt::Display for GeodeticNote {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        writeln!(
            f,
            "geodetic frame: ENU at ({}, {}); projection error <= {:.3} m over this plan's extent ({:.1} km), added to every margin",
            self.reference[0],
            self.reference[1],
            (self.projection_error * 1000.0).ceil() / 1000.0,
            self.extent / 1000.0
        )
    }
}
