//! Buildings against horizontal manoeuvres, refined at load by the region of their own shape.

use super::*;
use crate::plan::exact::exact_verdict;

/// Appendix B at load ([`crate::plan::exact`]): a building the box test reports against a
/// horizontal manoeuvre is kept only if the region generated with its own shape (grown by the
/// projection error `margin`) says unsafe; when that region cannot be made, the box verdict stands and the
/// conflict says why.
pub(super) fn refine(
    conflicts: Vec<MissionConflict>,
    legs: &[ParsedLeg],
    obstacles: &[ParsedObstacle],
    margin: f64,
) -> Vec<MissionConflict> {
    let mut kept = Vec::with_capacity(conflicts.len());
    for mut c in conflicts {
        if let (ParsedLeg::Manoeuvre(m), "obstacle") = (&legs[c.leg - 1], c.target) {
            let o = &obstacles[c.index - 1];
            if o.vertices.len() >= 3 && matches!(m.place.plane, Plane::Horizontal { .. }) {
                match exact_verdict(&m.spec, &m.place, &o.vertices, margin) {
                    Ok(false) => continue,
                    Ok(true) => c.refinement = Some("exact"),
                    Err(e) => {
                        c.refinement = Some("box");
                        c.refinement_error = Some(e);
                    }
                }
            }
        }
        kept.push(c);
    }
    kept
}
