//! `softgrasp sweep`: the closed-form model over a grid of θ.
//!
//! CSV header: `theta_deg,M,M_r,M_phi,M_h,valid`, then for each contact
//! i = 1..n `delta_r{i},delta_phi{i}_deg,phi{i}_deg,F_r{i},F_phi{i}`.
//! Units: deg, N·mm, mm, N. Rows outside the valid range are printed with
//! `valid = false`; a quantity that is undefined there (the finger centre
//! inside the object, or the shear law singular at the fingertip's base) is
//! an empty cell in CSV and `null` in JSON.

use crate::number::{cell, json};
use softgrasp_model::{Grasp, Regime, hard};
use std::fmt::Write as _;

/// One contact in one row.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepContact {
    /// δ_r \[mm\].
    pub delta_r: f64,
    /// δ_φ \[deg\].
    pub delta_phi_deg: Option<f64>,
    /// φ \[deg\].
    pub phi_deg: Option<f64>,
    /// F_r \[N\].
    pub f_r: Option<f64>,
    /// F_φ \[N\].
    pub f_phi: Option<f64>,
}

/// One row of a sweep.
#[derive(Clone, Debug, PartialEq)]
pub struct SweepRow {
    /// θ \[deg\].
    pub theta_deg: f64,
    /// M \[N·mm\], (25).
    pub m: Option<f64>,
    /// M_r \[N·mm\], (26).
    pub m_r: Option<f64>,
    /// M_φ \[N·mm\], (27).
    pub m_phi: Option<f64>,
    /// M_h \[N·mm\], (6), with the θ = 0 forces held invariant.
    pub m_h: f64,
    /// Whether θ lies inside the valid range.
    pub valid: bool,
    /// Per-contact values.
    pub contacts: Vec<SweepContact>,
}

/// The rows of a sweep over `thetas_deg`.
#[must_use]
pub fn rows(grasp: &Grasp, thetas_deg: &[f64]) -> Vec<SweepRow> {
    let hard_contacts = grasp.hard_contacts();
    thetas_deg
        .iter()
        .map(|&deg| {
            let theta = deg.to_radians();
            let st = grasp.state(theta);
            SweepRow {
                theta_deg: deg,
                m: st.moments.map(|m| m.m),
                m_r: st.moments.map(|m| m.m_r),
                m_phi: st.moments.map(|m| m.m_phi),
                m_h: hard::moment(&hard_contacts, theta),
                valid: st.valid,
                contacts: st
                    .contacts
                    .iter()
                    .map(|c| {
                        let inside = c.regime == Regime::CentreInside;
                        SweepContact {
                            delta_r: c.delta_r,
                            delta_phi_deg: c.delta_phi.map(f64::to_degrees),
                            phi_deg: c.phi.map(f64::to_degrees),
                            f_r: (!inside).then_some(c.f_r),
                            f_phi: c.f_phi,
                        }
                    })
                    .collect(),
            }
        })
        .collect()
}

/// The CSV header for `n` contacts.
#[must_use]
pub fn csv_header(n: usize) -> String {
    let mut h = String::from("theta_deg,M,M_r,M_phi,M_h,valid");
    for i in 1..=n {
        let _ = write!(h, ",delta_r{i},delta_phi{i}_deg,phi{i}_deg,F_r{i},F_phi{i}");
    }
    h
}

/// The sweep as CSV, header first, one line per row.
#[must_use]
pub fn to_csv(rows: &[SweepRow], contacts: usize) -> String {
    let mut out = csv_header(contacts);
    out.push('\n');
    for r in rows {
        let _ = write!(
            out,
            "{},{},{},{},{},{}",
            cell(Some(r.theta_deg)),
            cell(r.m),
            cell(r.m_r),
            cell(r.m_phi),
            cell(Some(r.m_h)),
            r.valid
        );
        for c in &r.contacts {
            let _ = write!(
                out,
                ",{},{},{},{},{}",
                cell(Some(c.delta_r)),
                cell(c.delta_phi_deg),
                cell(c.phi_deg),
                cell(c.f_r),
                cell(c.f_phi)
            );
        }
        out.push('\n');
    }
    out
}

/// The sweep as JSON: `{"scene": name, "units": {...}, "rows": [...]}`.
#[must_use]
pub fn to_json(name: &str, rows: &[SweepRow]) -> serde_json::Value {
    let rows: Vec<serde_json::Value> = rows
        .iter()
        .map(|r| {
            serde_json::json!({
                "theta_deg": json(Some(r.theta_deg)),
                "M": json(r.m),
                "M_r": json(r.m_r),
                "M_phi": json(r.m_phi),
                "M_h": json(Some(r.m_h)),
                "valid": r.valid,
                "contacts": r.contacts.iter().map(|c| serde_json::json!({
                    "delta_r": json(Some(c.delta_r)),
                    "delta_phi_deg": json(c.delta_phi_deg),
                    "phi_deg": json(c.phi_deg),
                    "F_r": json(c.f_r),
                    "F_phi": json(c.f_phi),
                })).collect::<Vec<_>>(),
            })
        })
        .collect();
    serde_json::json!({
        "scene": name,
        "units": {"theta": "deg", "M": "N*mm", "delta_r": "mm", "angles": "deg", "F": "N"},
        "rows": rows,
    })
}
