//! Verdicts: whether a condition holds, with the numbers that decided it.

use serde::{Deserialize, Deserializer, Serialize, Serializer};

/// The unit roundoff of `f64`, u = 2⁻⁵³: every correctly rounded operation
/// returns x (1 + δ) with |δ| ≤ u.
pub const UNIT_ROUNDOFF: f64 = f64::EPSILON / 2.0;

/// Whether a condition of the paper holds, carrying the evidence `E` (the
/// numbers that decided it) either way.
///
/// Serialised as `{"verdict": "holds" | "fails" | "at_boundary", "evidence":
/// …}`, with `"rounding_bound"` beside them at the boundary.
#[derive(Clone, Debug, PartialEq)]
pub enum Verdict<E> {
    /// The condition holds.
    Holds(E),
    /// The condition fails.
    Fails(E),
    /// The deciding number lies within rounding of the condition's
    /// threshold: the computation cannot tell whether the condition holds
    /// (it does in exact arithmetic when the inputs put it exactly on the
    /// boundary, as for a grasp built on an exact right triangle).
    AtBoundary {
        /// The numbers that decided it.
        evidence: E,
        /// The bound on the rounding error of the deciding number, in its
        /// unit; its distance from the threshold is at most this.
        rounding_bound: f64,
    },
}

/// One sign test of a verdict: `margin` must be > 0 (or ≥ 0) for the
/// condition to hold, and `bound` bounds its rounding error.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Margin {
    /// The number whose sign decides, oriented so that > 0 holds.
    pub margin: f64,
    /// A bound on the rounding error of `margin`, ≥ 0.
    pub bound: f64,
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

    /// The verdict of several sign tests that must all hold: `Fails` when
    /// one margin is below −bound (or NaN), `AtBoundary` when none fails but
    /// one lies within its bound of 0 (the bound kept is that of the first
    /// such margin, so list them in the order a reader should see them),
    /// `Holds` when every margin exceeds its bound.
    ///
    /// A bound that overflowed to +∞ is taken as `f64::MAX` (so that it
    /// stays a JSON number), a NaN bound as 0.
    pub fn from_margins(margins: &[Margin], evidence: E) -> Self {
        let bound = |m: &Margin| {
            if m.bound.is_nan() {
                0.0
            } else {
                m.bound.min(f64::MAX)
            }
        };
        if margins
            .iter()
            .any(|m| m.margin.is_nan() || m.margin < -bound(m))
        {
            return Verdict::Fails(evidence);
        }
        let at = margins
            .iter()
            .find(|m| m.margin.abs() <= bound(m))
            .map(bound);
        match at {
            Some(rounding_bound) => Verdict::AtBoundary {
                evidence,
                rounding_bound,
            },
            None => Verdict::Holds(evidence),
        }
    }

    /// Whether the condition holds (not at the boundary).
    pub fn holds(&self) -> bool {
        matches!(self, Verdict::Holds(_))
    }

    /// Whether the condition fails (not at the boundary).
    pub fn fails(&self) -> bool {
        matches!(self, Verdict::Fails(_))
    }

    /// The rounding bound when the verdict is at the boundary.
    pub fn at_boundary(&self) -> Option<f64> {
        match self {
            Verdict::AtBoundary { rounding_bound, .. } => Some(*rounding_bound),
            _ => None,
        }
    }

    /// The numbers that decided the verdict.
    pub fn evidence(&self) -> &E {
        match self {
            Verdict::Holds(e) | Verdict::Fails(e) => e,
            Verdict::AtBoundary { evidence, .. } => evidence,
        }
    }

    /// `"holds"`, `"fails"` or `"at the boundary, within rounding"`.
    pub fn word(&self) -> &'static str {
        match self {
            Verdict::Holds(_) => "holds",
            Verdict::Fails(_) => "fails",
            Verdict::AtBoundary { .. } => "at the boundary, within rounding",
        }
    }

    /// [`Self::word`], with the rounding bound at the boundary:
    /// `at the boundary, within rounding (bound 2.1e-15)`.
    pub fn describe(&self) -> String {
        match self {
            Verdict::AtBoundary { rounding_bound, .. } => {
                format!("{} (bound {rounding_bound:.2e})", self.word())
            }
            _ => self.word().to_string(),
        }
    }

    fn tag(&self) -> &'static str {
        match self {
            Verdict::Holds(_) => "holds",
            Verdict::Fails(_) => "fails",
            Verdict::AtBoundary { .. } => "at_boundary",
        }
    }
}

#[derive(Serialize)]
struct VerdictRef<'a, E> {
    verdict: &'static str,
    evidence: &'a E,
    #[serde(skip_serializing_if = "Option::is_none")]
    rounding_bound: Option<f64>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct VerdictOwned<E> {
    verdict: String,
    evidence: E,
    #[serde(default)]
    rounding_bound: Option<f64>,
}

impl<E: Serialize> Serialize for Verdict<E> {
    fn serialize<S: Serializer>(&self, s: S) -> Result<S::Ok, S::Error> {
        VerdictRef {
            verdict: self.tag(),
            evidence: self.evidence(),
            rounding_bound: self.at_boundary(),
        }
        .serialize(s)
    }
}

impl<'de, E: Deserialize<'de>> Deserialize<'de> for Verdict<E> {
    fn deserialize<D: Deserializer<'de>>(d: D) -> Result<Self, D::Error> {
        let v = VerdictOwned::<E>::deserialize(d)?;
        match (v.verdict.as_str(), v.rounding_bound) {
            ("holds", None) => Ok(Verdict::Holds(v.evidence)),
            ("fails", None) => Ok(Verdict::Fails(v.evidence)),
            ("at_boundary", Some(rounding_bound)) => Ok(Verdict::AtBoundary {
                evidence: v.evidence,
                rounding_bound,
            }),
            (other, _) => Err(serde::de::Error::custom(format!(
                "verdict `{other}`: expected `holds` or `fails` without a rounding_bound, \
                 or `at_boundary` with one"
            ))),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn margins_within_their_bound_are_at_the_boundary() {
        let m = |margin, bound| Margin { margin, bound };
        assert!(Verdict::from_margins(&[m(1.0, 0.1), m(2.0, 0.1)], ()).holds());
        let v = Verdict::from_margins(&[m(1.0, 0.1), m(-0.05, 0.1), m(0.0, 0.3)], ());
        assert_eq!(v.at_boundary(), Some(0.1));
        assert_eq!(v.word(), "at the boundary, within rounding");
        assert!(!Verdict::from_margins(&[m(-0.2, 0.1), m(0.0, 0.1)], ()).holds());
        assert!(!Verdict::from_margins(&[m(f64::NAN, 0.1)], ()).holds());
        assert!(
            Verdict::from_margins(&[m(f64::NAN, 0.1)], ())
                .at_boundary()
                .is_none()
        );
        // An overflowed bound stays a number; a NaN one decides by the sign.
        let inf = Verdict::from_margins(&[m(1.0, f64::INFINITY)], ());
        assert_eq!(inf.at_boundary(), Some(f64::MAX));
        assert!(Verdict::from_margins(&[m(1.0, f64::NAN)], ()).holds());
    }

    #[test]
    fn serialises_as_before_and_with_its_bound_at_the_boundary() {
        let v: Verdict<u8> = Verdict::Holds(3);
        assert_eq!(
            serde_json::to_string(&v).unwrap(),
            r#"{"verdict":"holds","evidence":3}"#
        );
        let b: Verdict<u8> = Verdict::AtBoundary {
            evidence: 3,
            rounding_bound: 0.5,
        };
        let s = serde_json::to_string(&b).unwrap();
        assert_eq!(
            s,
            r#"{"verdict":"at_boundary","evidence":3,"rounding_bound":0.5}"#
        );
        assert_eq!(serde_json::from_str::<Verdict<u8>>(&s).unwrap(), b);
        assert!(
            serde_json::from_str::<Verdict<u8>>(r#"{"verdict":"maybe","evidence":3}"#).is_err()
        );
    }
}
