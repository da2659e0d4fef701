//! Criterion benchmarks of the workspace (the bench targets are `benches/*.rs`); this library is
//! empty: the crate exists so that criterion stays out of the other crates' test builds.
