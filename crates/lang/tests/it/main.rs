//! The integration tests of `corners-lang`, in one test binary (one link instead of one per
//! file). `cargo test -p corners-lang --test it MODULE::` runs one suite.

mod api;
mod corpus;
mod grammar;
mod roundtrip;
