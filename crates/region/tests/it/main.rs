//! The integration tests of `corners-region`, in one test binary. `cargo test -p corners-region
//! --test it MODULE::` runs one suite.

mod large_polygons;
mod rough_edges;
mod scale;
