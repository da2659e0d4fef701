//! The active-corners region generator (Khetarpal, Tang & Jeannin).
//!
//! Data flows spec -> [`Region`]: the trajectory's pieces, their transition points, the active
//! corner pairs between them, the notches, and the quantifier-free unsafe formula of Eq. 6.

pub mod active_corners;
pub mod decide;
pub mod exact;
pub mod invert;
pub mod polygon;
pub mod region;
pub mod tidy;
pub mod trajectory;
pub mod transition;
pub mod witness;

pub use region::{generate, Notch, Region, RegionError, Stats, TransitionPoint, XO, YO};
