//! The integration tests of `corners-expr`, in one test binary (one link instead of one per
//! file). `cargo test -p corners-expr --test it MODULE::` runs one suite.

mod build;
mod calculus;
mod compare;
mod print;
mod props;
mod root;
mod rules;
mod sign;
mod sign_facts;
