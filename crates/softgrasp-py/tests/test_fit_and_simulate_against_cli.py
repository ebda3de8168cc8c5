"""fit, simulate_sweep and simulate_release equal the command's output for
the same inputs: the same functions run on the same numbers (the data file
holds the exact shortest form of each float), and Rapier's serial pipeline
is deterministic, so each value agrees to 1e-12 relative."""

import json
import math

import numpy as np
import pytest
import softgrasp
from conftest import assert_same, read_csv


def samples(n=40, r=10.0, k_r=0.377, k_phi=0.166):
    """Forces by (13)-(14) with a deterministic 2 % ripple."""
    rows = []
    for i in range(n):
        dr = 0.5 + 2.5 * i / n
        phi = 60.0 + 60.0 * ((7 * i) % n) / n
        dphi = -10.0 + 20.0 * ((3 * i) % n) / n
        p, d = math.radians(phi), math.radians(dphi)
        f_r = k_r * math.pi * dr * dr * (1 + 0.02 * math.sin(i))
        f_phi = k_phi * (2 / 3) * math.pi * r**3 * d / (p * (math.pi - p) * (r - dr)) * (1 + 0.02 * math.cos(i))
        rows.append((dr, phi, dphi, f_r, f_phi))
    return rows


def test_fit_equals_the_commands_json(cli, tmp_path):
    rows = samples()
    path = tmp_path / "data.csv"
    path.write_text(
        "delta_r,phi_deg,delta_phi_deg,F_r,F_phi\n" + "".join(",".join(repr(v) for v in r) + "\n" for r in rows)
    )
    theirs = cli.json("fit", "--data", path, "--radius", "10", "--format", "json")
    cols = [np.array(c) for c in zip(*rows)]
    ours = softgrasp.fit(*cols, radius=10.0)
    assert ours == theirs
    # The ripple is small: the fit finds the coefficients it was made with.
    assert abs(ours["radial"]["k"] / 0.377 - 1) < 0.02
    assert abs(ours["shear"]["k"] / 0.166 - 1) < 0.02
    # Any shape of the same size holds the same samples.
    assert softgrasp.fit(*[c.reshape(4, 10) for c in cols], radius=10.0) == theirs


def test_simulated_sweep_equals_the_commands_table(cli):
    scene = softgrasp.Scene.preset("ex1")
    table = cli.csv("simulate", "--preset", "ex1", "--mode", "sweep", "--theta-deg", "-1:1:0.5", "--format", "csv")
    got = softgrasp.simulate_sweep(scene, table["theta_deg"])
    for key in ["theta_deg", "torque_sim", "M_model", "error"]:
        assert_same(got[key], table[key], what=key)
    # The plugin's own sum of its torques is the torque Rapier applied,
    # up to the f32 rounding of the build's SI units (1e-4 relative).
    np.testing.assert_allclose(got["torque_reported"], got["torque_sim"], rtol=1e-4, atol=1e-3)
    # Angles of any shape keep their shape.
    grid = softgrasp.simulate_sweep(scene, table["theta_deg"][:4].reshape(2, 2))
    assert grid["torque_sim"].shape == (2, 2)


def test_simulated_release_equals_the_commands_summary_and_series(cli, tmp_path):
    scene = softgrasp.Scene.preset("ex1")
    series = tmp_path / "series.csv"
    summary = cli.json(
        "simulate", "--preset", "ex1", "--mode", "release", "--omega0", "0.5", "--duration", "0.03", "--series", series
    )
    got = softgrasp.simulate_release(scene, 0.5, 0.03)
    assert got["summary"] == summary
    table = read_csv(series.read_text())
    assert got["t"].shape == (summary["steps"],)
    for key in ["t", "theta_deg", "omega", "torque_sim", "M_model"]:
        assert_same(got[key], table[key], what=key)
