//! The detectors' tests, in one binary: property tests against independent brute force
//! (`oracle`), the proved properties of the paper and of PolyCARP's PVS, adversarial cases,
//! and bad input.

mod adversarial;
mod bad_input;
mod exact;
mod gen;
mod oracle;
mod props_detect;
mod props_encounters;
mod props_exact;
mod props_geometry;
mod pvs;
mod regressions;
