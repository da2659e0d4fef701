//! The integration tests of the `corners` package, in one test binary (parry's layout: one
//! link of the whole tree instead of one per file). Each module is one suite; `cargo test
//! --test it MODULE::` runs one of them, e.g. `cargo test --test it region_oracle::`.

mod call;
mod certificate;
mod certificate_scales;
mod certify;
mod checker;
mod cli;
mod clients;
mod exact_obstacles;
mod geodetic;
mod plan;
mod plot;
mod program;
mod proofs;
mod readme;
mod region_oracle;
mod region_snapshots;
mod rng;
mod root_enclosure;
mod symbolic;
mod tools;
mod verify;
