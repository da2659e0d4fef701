//! no_std runtime: the NASA point-versus-moving-polygon detectors.
//!
//! An implementation, from the paper, of A. Narkawicz and G. Hagen, *Algorithms for Collision
//! Detection Between a Point and a Moving Polygon, with Applications to Aircraft Weather
//! Avoidance* (AIAA Aviation 2016), plus the parts of NASA's PolyCARP that the paper does not
//! describe (`definitely_inside`, exit detection for keep-in regions, conflict time
//! intervals), done without its shortcuts: no quadratic term is dropped, the time window is
//! always clamped, the well-formedness check runs on every branch, and the interval endpoints
//! are classified.
//!
//! Every function cites its section of the paper and says whether its answer is exact (over
//! the reals) or conservative, and in which direction: where rounding could flip a verdict,
//! the detectors say "conflict". Bad input is a [`DetectError`], never a panic or a silent
//! `false`. Nothing allocates; polygons are `&[Vect2]`, counterclockwise.
//!
//! ```
//! use corners_detect::{detect_3d, Vect2};
//! // A weather cell, 2 km square, from the ground to 10 km, drifting east at 10 m/s.
//! let cell = [[0.0, 0.0], [2000.0, 0.0], [2000.0, 2000.0], [0.0, 2000.0]].map(Vect2::from);
//! let drift = [Vect2::new(10.0, 0.0); 4];
//! // An aircraft 5 km west of it, flying east at 200 m/s, level at 3 km.
//! let (s, v) = (Vect2::new(-5000.0, 1000.0), Vect2::new(200.0, 0.0));
//! let hit = detect_3d(60.0, s, v, 3000.0, 0.0, &cell, &drift, 0.0, 10000.0, 0.0, 0.1, 1e-3);
//! assert_eq!(hit, Ok(true));
//! ```
#![no_std]

pub mod checker;
mod detect2d;
mod detect3d;
mod dot_nn;
mod edge;
mod edge_detect;
mod error;
mod exact;
mod intervals;
mod polygon;
mod position;
pub mod program;
mod quad;
mod time_interval;
mod vect2;
mod well_formed;

/// Real-root isolation (the `corners-roots` crate), the value of `program`'s `Op::Root`.
pub use corners_roots as roots;
pub use detect2d::{detect_diff_2d, detect_same_2d};
pub use detect3d::{altitude_window, detect_3d, detect_exit_3d, warping_defect, Polygon3d};
pub use dot_nn::{dot_nn, dot_nn_lin, Sign};
pub use edge::{near_edge, segments_close};
pub use edge_detect::{edge_detect, edge_detect_simp};
pub use error::{Defect, DetectError};
pub use intervals::conflict_intervals;
pub use polygon::{buff_perturbation, definitely_inside, definitely_outside, num_cross};
pub use quad::{quad, quad2d, quad_min_box_le_d, quad_min_le_d};
pub use time_interval::{Interval, IntervalList};
pub use vect2::Vect2;
pub use well_formed::{check_well_formed, well_formed, DEFAULT_KAPPA};
