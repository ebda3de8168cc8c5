"""Scene.moments equals `softgrasp sweep` row by row.

Both call the same model functions at the same theta (the command converts
its degrees with one multiplication by pi/180, as numpy's deg2rad does, and
prints each number in the shortest form that reads back exactly), so the
values agree to rounding at most; 1e-12 relative is the bound asked of the
bindings. Undefined quantities are NaN here and empty cells there.
"""

import numpy as np
import pytest
import softgrasp
from conftest import assert_same

GRASP_KEYS = ["M", "M_r", "M_phi", "M_h"]
CONTACT_COLUMNS = [
    ("delta_r", "delta_r{}", False),
    ("delta_phi", "delta_phi{}_deg", True),
    ("phi", "phi{}_deg", True),
    ("F_r", "F_r{}", False),
    ("F_phi", "F_phi{}", False),
]

THREE_CONTACTS = """{
  "name": "three-contacts",
  "finger": {"radius": 10.0, "k_r": 0.377, "k_phi": 0.166},
  "object": {"mass": 0.5, "height": 120.0, "width": 100.0},
  "contacts": [
    {"l": 40.0, "h": 50.0, "phi0_deg": 95.0, "delta_r0": 2.0, "delta_phi0_deg": 8.0, "mu": 0.9},
    {"l": -40.0, "h": 50.0, "phi0_deg": 85.0, "delta_r0": 1.5, "delta_phi0_deg": -8.0,
     "finger": {"radius": 12.0, "k_r": 0.3, "k_phi": 0.2}},
    {"l": 10.0, "h": 60.0, "phi0_deg": 90.0, "delta_r0": 1.0, "delta_phi0_deg": 0.0, "face_deg": 270.0}
  ]
}"""


def compare(cli, scene, source, grid):
    table = cli.csv("sweep", *source, "--theta-deg", grid)
    theta = np.deg2rad(table["theta_deg"])
    got = scene.moments(theta)
    for key in GRASP_KEYS:
        assert_same(got[key], table[key], what=key)
    assert np.array_equal(got["valid"], table["valid"])
    for key, column, degrees in CONTACT_COLUMNS:
        for i in range(scene.n_contacts):
            ours = got[key][i]
            if degrees:
                ours = np.rad2deg(ours)
            assert_same(ours, table[column.format(i + 1)], what=f"{key}[{i}]")
    return table


@pytest.mark.parametrize("name", softgrasp.PRESETS)
def test_presets_equal_the_sweep_inside_and_far_outside_the_valid_range(cli, name):
    scene = softgrasp.Scene.preset(name)
    r = scene.valid_range()
    lo, hi = np.rad2deg(r["lo"]["theta_rad"]), np.rad2deg(r["hi"]["theta_rad"])
    fine = compare(cli, scene, ["--preset", name], f"{lo:.6f}:{hi:.6f}:{(hi - lo) / 200:.6f}")
    assert fine["valid"][1:-1].all()
    # Far out, contacts separate and finger centres pass into the object:
    # the undefined cells must line up with the NaN.
    wide = compare(cli, scene, ["--preset", name], "-170:170:0.5")
    assert np.isnan(wide["M"]).any() and not wide["valid"].all()


def test_a_scene_file_with_three_contacts_equals_the_sweep(cli, tmp_path):
    path = tmp_path / "three.json"
    path.write_text(THREE_CONTACTS)
    scene = softgrasp.Scene.from_json(str(path))
    assert scene.n_contacts == 3
    compare(cli, scene, ["--scene", path], "-30:30:0.05")
