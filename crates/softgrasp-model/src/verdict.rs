//! Verdicts: whether a condition holds, with the numbers that decided it.

use serde::{Deserialize, Serialize};

/// Whether a condition of the paper holds, carrying the evidence `E` (the
/// numbers that decided it) either way.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(tag = "verdict", content = "evidence", rename_all = "snake_case")]
pub enum Verdict<E> {
    /// The condition holds.
    Holds(E),
    /// The condition fails.
    Fails(E),
}

impl<E> Verdict<E> {
    /// `Holds(evidence)` if `holds`, else `Fails(evidence)`.
    pub fn from_bool(holds: bool, evidence: E) -> Self {
        if holds {
            Verdict::Holds(evidence)
        } else {
            Verdict::Fails(evidence)
        }
    }

    /// Whether the condition holds.
    pub fn holds(&self) -> bool {
        matches!(self, Verdict::Holds(_))
    }

    /// The numbers that decided the verdict.
    pub fn evidence(&self) -> &E {
        match self {
            Verdict::Holds(e) | Verdict::Fails(e) => e,
        }
    }

    /// `"holds"` or `"fails"`.
    pub fn word(&self) -> &'static str {
        if self.holds() { "holds" } else { "fails" }
    }
}
