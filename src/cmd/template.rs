//! `softgrasp template`: a scene file to edit, every field commented with
//! its unit, so that writing a scene needs no other documentation.

use crate::error::CliError;
use clap::Args;

/// Arguments of `softgrasp template` (none).
#[derive(Debug, Args)]
pub(crate) struct TemplateArgs {}

/// The template: example 1 of the paper with every field explained in `//`
/// comments, which the scene reader skips. Optional fields stand commented
/// out; remove the `//` to use one.
pub(crate) const TEMPLATE: &str = r#"// A softgrasp scene file: JSON, with // comments to the end of a line.
// Units: lengths mm, mass kg, stiffness N/mm^2, angles deg, inertia kg*mm^2.
// The object frame has the COM at the origin, x to the right, y up.
// Check it with: softgrasp check --scene FILE
{
  // A label for reports (optional).
  "name": "my-grasp",
  // The fingertip shared by every contact that does not give its own:
  //   radius r [mm] > 0; k_r, k_phi [N/mm^2] > 0, the stiffness of (13) and (14).
  "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166},
  "object": {
    // m [kg] > 0.
    "mass": 0.3,
    // A rectangle about the COM: height along y [mm], width along x [mm] ...
    "height": 120.0,
    "width": 100.0
    // ... or instead of height and width an outline: counter-clockwise
    // vertices [x, y] [mm] relative to the COM, e.g.
    // "polygon": [[50, -60], [50, 60], [-50, 60], [-50, -60]],
    // Moment of inertia about the COM [kg*mm^2] (optional; default: uniform
    // density over the outline), e.g.
    // "inertia": 610.0
  },
  // At least one contact; each lies on a face of the object.
  "contacts": [
    {
      // The face: face_deg, the direction of its outward normal [deg]
      // (0 right, 90 top, 180 left, 270 bottom), or "face": k, edge k of the
      // outline from vertex k to k+1 (a rectangle: 0 right, 1 top, 2 left,
      // 3 bottom). Default 0 for the first contact, 180 for the second.
      "face_deg": 0.0,
      // l [mm]: offset of the contact from the COM along the face tangent
      // t (the normal turned by +90 deg; on the right face t = +y).
      "l": 50.0,
      // h [mm] > 0: distance of the face from the COM along its normal
      // (may be left out where the outline fixes it).
      "h": 50.0,
      // phi0_deg [deg] in (0, 180): contact angle on the fingertip at
      // theta = 0; 90 is the fingertip's tip.
      "phi0_deg": 90.0,
      // delta_r0 [mm] in [0, r): radial preload deformation; the grip
      // (0 touches without force, which the command warns about).
      "delta_r0": 2.0,
      // delta_phi0_deg [deg] in (-180, 180): shear preload deformation.
      "delta_phi0_deg": 10.0
      // Optional: "mu": friction coefficient >= 0 (enables (12) and the
      // friction cone (1)), and "finger": {"radius": ..., "k_r": ...,
      // "k_phi": ...} for this contact's own fingertip, e.g.
      // , "mu": 1.0
    },
    {
      "face_deg": 180.0,
      // On the left face t = -y, so a contact above the COM has l < 0.
      "l": -50.0,
      "h": 50.0,
      "phi0_deg": 90.0,
      "delta_r0": 2.0,
      "delta_phi0_deg": -10.0
    }
  ]
}
"#;

/// The template, for standard output.
pub(crate) fn run(_: &TemplateArgs) -> Result<String, CliError> {
    Ok(TEMPLATE.to_string())
}
