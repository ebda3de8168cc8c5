"""The warnings the command prints on standard error reach Python as
``UserWarning``s with the same text (after ``warning: ``): a scene that looks
like a mistake, a release past the valid range, a sweep past it, a step too
coarse, a fit in other units. The paper's examples raise none."""

import warnings

import numpy as np
import pytest
import softgrasp

# Example 1 with every length in metres: the command warns for each.
METRES = (
    '{"finger": {"radius": 0.01, "k_r": 0.377, "k_phi": 0.166}, '
    '"object": {"mass": 0.3, "height": 0.12, "width": 0.1}, '
    '"contacts": [{"l": 0.05, "h": 0.05, "phi0_deg": 90.0, "delta_r0": 0.002, "delta_phi0_deg": 10.0}, '
    '{"l": -0.05, "h": 0.05, "phi0_deg": 90.0, "delta_r0": 0.002, "delta_phi0_deg": -10.0}]}'
)


def cli_warnings(cli, *args):
    p = cli.run(*args)
    assert p.returncode == 0, p.stderr
    return [l[len("warning: ") :] for l in p.stderr.splitlines() if l.startswith("warning: ")]


def caught(fn):
    with warnings.catch_warnings(record=True) as got:
        warnings.simplefilter("always")
        value = fn()
    assert all(issubclass(w.category, UserWarning) for w in got)
    return value, [str(w.message) for w in got]


def test_the_paper_examples_raise_no_warning():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        for name in softgrasp.PRESETS:
            scene = softgrasp.Scene.preset(name)
            scene.moments(np.linspace(-0.01, 0.01, 11))
            softgrasp.simulate_release(scene, 0.5, 0.01)
            softgrasp.simulate_sweep(scene, [0.0, 0.5])


def test_a_scene_in_metres_warns_as_check_does(cli, tmp_path):
    path = tmp_path / "metres.json"
    path.write_text(METRES)
    want = cli_warnings(cli, "check", "--scene", path)
    assert any("contacts[0].h = 0.05" in w for w in want), want
    for make in (lambda: softgrasp.Scene.from_json(str(path)), lambda: softgrasp.Scene.from_json(METRES)):
        _, got = caught(make)
        assert got == want


def test_a_release_past_the_valid_range_warns_as_simulate_does(cli):
    # Example 1 released at 20 rad/s swings past its valid range of +-2.35
    # deg, with an energy drift of about 27 %.
    want = cli_warnings(cli, "simulate", "--preset", "ex1", "--mode", "release", "--omega0", "20", "--duration", "0.1")
    assert any("outside the valid range" in w for w in want) and any("energy drift" in w for w in want), want
    scene = softgrasp.Scene.preset("ex1")
    run, got = caught(lambda: softgrasp.simulate_release(scene, 20.0, 0.1))
    assert got == want
    assert run["summary"]["theta_max_deg"] > scene.valid_range()["hi"]["theta_rad"] * 180 / np.pi


def test_a_sweep_past_the_valid_range_and_a_coarse_step_warn_as_simulate_does(cli):
    want = cli_warnings(
        cli, "simulate", "--preset", "ex1", "--mode", "sweep", "--theta-deg=-3:3:1.5", "--dt", "0.003"
    )
    # omega dt = 234 rad/s * 3 ms = 0.7, above the 0.5 the command allows.
    assert any("outside the valid range" in w for w in want) and any("--dt = 0.003" in w for w in want), want
    _, got = caught(lambda: softgrasp.simulate_sweep(softgrasp.Scene.preset("ex1"), [-3.0, -1.5, 0.0, 1.5, 3.0], dt=3e-3))
    assert got == want


def test_a_fit_of_data_in_metres_warns_of_its_stiffness():
    # Noise-free (13)-(14) with k_r = 0.377, k_phi = 0.166 N/mm^2 and r = 10
    # mm, lengths in metres: the fitted k_r comes out 1e6 times too large.
    k_r, k_phi, r = 0.377, 0.166, 10.0
    dr = np.array([1.0, 2.0, 3.0, 1.5])
    phi = np.array([90.0, 80.0, 70.0, 60.0])
    dphi = np.array([5.0, -8.0, 12.0, 3.0])
    f_r = k_r * np.pi * dr**2
    p = np.radians(phi)
    f_phi = k_phi * (2 / 3) * np.pi * r**3 * np.radians(dphi) / (p * (np.pi - p) * (r - dr))
    fit, got = caught(lambda: softgrasp.fit(dr * 1e-3, phi, dphi, f_r, f_phi, radius=r * 1e-3))
    assert fit["radial"]["k"] > 1e5
    assert any(w.startswith("k_r = ") for w in got), got


def test_a_filter_that_turns_warnings_into_errors_raises():
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        with pytest.raises(UserWarning, match="scene lengths are in mm"):
            softgrasp.Scene.from_json(METRES)


def test_a_gravity_direction_in_radians_warns_as_balance_does(cli, tmp_path):
    p = cli.run("balance", "--preset", "ex1", "--gravity-deg", "-1.5708", "--out", tmp_path / "b.json")
    assert p.returncode == 0, p.stderr
    want = [l[len("warning: ") :].replace("--gravity-deg", "gravity_deg") for l in p.stderr.splitlines() if l.startswith("warning: ")]
    assert want and "radians" in want[0], p.stderr
    _, got = caught(lambda: softgrasp.Scene.preset("ex1").balance(gravity_deg=-1.5708))
    assert got == want
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        softgrasp.Scene.preset("ex1").balance()


def test_a_mass_in_grams_warns_as_check_does(cli, tmp_path):
    text = METRES.replace('"mass": 0.3', '"mass": 300')
    path = tmp_path / "grams.json"
    path.write_text(text)
    want = cli_warnings(cli, "check", "--scene", path)
    assert any(w.startswith("object.mass = 300") for w in want), want
    _, got = caught(lambda: softgrasp.Scene.from_json(text))
    assert got == want
