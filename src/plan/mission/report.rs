//! What a mission check reports: its conflicts, by leg and cell or obstacle.

use super::*;

/// What `corners plan` reports: a waypoint plan (the original format) or a mission.
#[derive(Clone, Debug, PartialEq, Serialize)]
#[serde(untagged)]
pub enum Report {
    /// A plan of `"waypoints"`.
    Plan(PlanReport),
    /// A plan of `"legs"`.
    Mission(MissionReport),
}

impl Report {
    /// The report as JSON (full-precision times).
    pub fn to_json(&self) -> String {
        match self {
            Report::Plan(r) => r.to_json(),
            Report::Mission(r) => serde_json::to_string_pretty(r)
                .unwrap_or_else(|e| format!("{{\"error\": \"{e}\"}}")),
        }
    }
}

impl fmt::Display for Report {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Report::Plan(r) => r.fmt(f),
            Report::Mission(r) => r.fmt(f),
        }
    }
}

/// One conflict of a mission.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MissionConflict {
    /// The 1-based leg.
    pub leg: usize,
    /// `"straight"` or `"manoeuvre"`.
    pub leg_kind: &'static str,
    /// `"cell"` or `"obstacle"`.
    pub target: &'static str,
    /// The 1-based cell or obstacle number.
    pub index: usize,
    /// Its name.
    pub name: String,
    /// Straight legs: the conflict intervals; manoeuvres: the manoeuvre's window.
    pub intervals: Vec<[f64; 2]>,
    /// Whether intervals were merged past the capacity.
    pub coarsened: bool,
    /// A building against a horizontal manoeuvre (reported by the box test): `"exact"` when
    /// the region generated with its own shape confirms it, `"box"` when that region could
    /// not be made (the box verdict stands, see `refinement_error`). Absent otherwise.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub refinement: Option<&'static str>,
    /// Why the exact region could not be made.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub refinement_error: Option<String>,
}

/// The result of a mission check.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct MissionReport {
    /// The number of legs.
    pub legs: usize,
    /// The number of cells.
    pub cells: usize,
    /// The number of obstacles.
    pub obstacles: usize,
    /// The conflicts, in leg, then cell, then obstacle order.
    pub conflicts: Vec<MissionConflict>,
    /// A geodetic plan's frame and projection error.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub geodetic: Option<GeodeticNote>,
}

impl fmt::Display for MissionReport {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if let Some(g) = &self.geodetic {
            g.fmt(f)?;
        }
        if self.conflicts.is_empty() {
            return writeln!(f, "no conflict");
        }
        for c in &self.conflicts {
            write!(
                f,
                "leg {} ({}), {} {} {:?}: ",
                c.leg, c.leg_kind, c.target, c.index, c.name
            )?;
            if c.leg_kind == "manoeuvre" {
                let [lo, hi] = c.intervals[0];
                write!(
                    f,
                    "in the unsafe region, during [{}, {}]",
                    millis(lo, -1.0),
                    millis(hi, 1.0)
                )?;
                if c.coarsened {
                    write!(f, " (later intervals merged)")?;
                }
                match (c.refinement, &c.refinement_error) {
                    (Some("exact"), _) => write!(f, " (exact obstacle shape)")?,
                    (Some(_), Some(e)) => write!(f, " (obstacle box; exact shape failed: {e})")?,
                    _ => {}
                }
                writeln!(f)?;
            } else {
                write_intervals(f, &c.intervals, c.coarsened)?;
            }
        }
        Ok(())
    }
}
