"""Bad input raises ValueError with the command's one-line message: the
field, the value and what is allowed. Nothing panics and no NaN comes out
for a NaN put in."""

import json

import numpy as np
import pytest
import softgrasp

EX1 = json.loads(softgrasp.Scene.preset("ex1").to_json())


def with_contact(**change):
    doc = json.loads(json.dumps(EX1))
    doc["contacts"][1].update(change)
    return doc


BAD_CONTACTS = [
    ({"phi0_deg": 190.0}, "contacts[1].phi0_deg = 190: must be in (0, 180)"),
    ({"delta_r0": 12.0}, "contacts[1].delta_r0 = 12: must be in [0, 10) mm, the fingertip radius"),
    ({"delta_phi0_deg": -180.0}, "contacts[1].delta_phi0_deg = -180: must be in (-180, 180)"),
    ({"mu": -0.5}, "contacts[1].mu = -0.5: must be a finite number >= 0"),
]


@pytest.mark.parametrize("change,line", BAD_CONTACTS)
def test_a_bad_scene_file_gets_the_commands_line(cli, tmp_path, change, line):
    path = tmp_path / "bad.json"
    path.write_text(json.dumps(with_contact(**change)))
    assert cli.error_line("check", "--scene", path) == line
    for source in (str(path), path, path.read_text()):
        with pytest.raises(ValueError) as e:
            softgrasp.Scene.from_json(source)
        assert str(e.value) == line


@pytest.mark.parametrize("change,line", BAD_CONTACTS)
def test_the_constructor_names_the_same_field(change, line):
    doc = with_contact(**change)
    with pytest.raises(ValueError) as e:
        softgrasp.Scene(**doc)
    assert str(e.value) == line


def test_json_errors_name_the_field_without_a_text_position_for_python_values():
    doc = json.loads(json.dumps(EX1))
    doc["object"]["colour"] = "red"
    with pytest.raises(ValueError) as e:
        softgrasp.Scene(**doc)
    msg = str(e.value)
    assert msg.startswith("object.colour: unknown field `colour`")
    assert "line" not in msg
    del doc["object"]["colour"]
    del doc["contacts"][0]["h"]
    with pytest.raises(ValueError, match=r"^contacts\[0\]\.h: missing: this field is required$"):
        softgrasp.Scene(**doc)


def test_a_nan_or_a_foreign_type_in_the_constructor_names_its_field():
    doc = json.loads(json.dumps(EX1))
    doc["object"]["mass"] = float("nan")
    with pytest.raises(ValueError, match=r"^object\.mass = NaN: must be a finite number$"):
        softgrasp.Scene(**doc)
    doc["object"]["mass"] = object()
    with pytest.raises(ValueError, match=r"^object\.mass = object: must be a number"):
        softgrasp.Scene(**doc)


def test_an_unknown_preset_lists_the_known_ones(cli):
    line = cli.error_line("check", "--preset", "ex9")
    with pytest.raises(ValueError) as e:
        softgrasp.Scene.preset("ex9")
    assert str(e.value) == line == "--preset = ex9: must be one of ex1, ex2, ex3"


def test_a_missing_file_is_named(cli, tmp_path):
    path = tmp_path / "none.json"
    line = cli.error_line("check", "--scene", path)
    with pytest.raises(ValueError) as e:
        softgrasp.Scene.from_json(path)
    assert str(e.value) == line
    assert str(path) in line


@pytest.mark.parametrize(
    "theta,field",
    [
        ([0.0, float("nan")], "theta_rad[1] = NaN"),
        (np.array([[0.0, 0.01], [np.inf, 0.0]]), "theta_rad[1, 0] = inf"),
        (float("-inf"), "theta_rad = -inf"),
        (np.full((2, 3, 4), 0.01), None),
    ],
)
def test_a_non_finite_angle_is_an_error_naming_its_index(theta, field):
    scene = softgrasp.Scene.preset("ex1")
    if field is None:
        theta = theta.copy()
        theta[1, 2, 3] = np.nan
        field = "theta_rad[1, 2, 3] = NaN"
    with pytest.raises(ValueError) as e:
        scene.moments(theta)
    assert str(e.value) == f"{field}: must be a finite number [rad]"


def test_angles_that_are_not_numbers_are_an_error():
    scene = softgrasp.Scene.preset("ex1")
    with pytest.raises(ValueError, match=r"^theta_rad = str: must be a number or an array of numbers \[rad\]$"):
        scene.moments("abc")


def test_simulation_arguments_get_the_commands_lines(cli):
    scene = softgrasp.Scene.preset("ex1")
    line = cli.error_line(
        "simulate", "--preset", "ex1", "--mode", "release", "--omega0", "500", "--duration", "0.1"
    )
    with pytest.raises(ValueError) as e:
        softgrasp.simulate_release(scene, 500.0, 0.1)
    assert str(e.value) == line
    line = cli.error_line(
        "simulate", "--preset", "ex1", "--mode", "release", "--omega0", "1", "--duration", "0.1", "--dt", "0.5"
    )
    with pytest.raises(ValueError) as e:
        softgrasp.simulate_release(scene, 1.0, 0.1, dt=0.5)
    assert str(e.value) == line
    with pytest.raises(ValueError, match=r"^--theta-deg = 200: every theta of a simulated sweep must be in \[-180, 180\] deg"):
        softgrasp.simulate_sweep(scene, [0.5, 200.0])
    with pytest.raises(ValueError, match=r"^theta_deg\[0\] = NaN: must be a finite number \[deg\]$"):
        softgrasp.simulate_sweep(scene, [float("nan")])


def test_fit_errors_name_the_sample_and_the_array():
    ok = dict(delta_r=[1.0, 2.0], phi_deg=[90.0, 95.0], delta_phi_deg=[5.0, 8.0], F_r=[1.2, 4.8], F_phi=[0.3, 0.5], radius=10.0)
    bad = dict(ok, phi_deg=[90.0, 190.0])
    with pytest.raises(ValueError, match=r"^data\[1\]\.phi = 190: must be in \(0, 180\) deg$"):
        softgrasp.fit(**bad)
    bad = dict(ok, F_phi=[0.3])
    with pytest.raises(ValueError, match=r"^F_phi = 1 values: must hold one value per sample, as delta_r does \(2\)$"):
        softgrasp.fit(**bad)
    bad = dict(ok, F_r=[1.2, float("nan")])
    with pytest.raises(ValueError, match=r"^F_r\[1\] = NaN: must be a finite number \[N\]$"):
        softgrasp.fit(**bad)
    with pytest.raises(ValueError, match=r"^radius = -1: must be a finite number > 0$"):
        softgrasp.fit(**dict(ok, radius=-1.0))
    # The radius has no default: a silent 10 mm would misfit k_phi for any
    # other fingertip.
    no_radius = {k: v for k, v in ok.items() if k != "radius"}
    with pytest.raises(TypeError, match="radius"):
        softgrasp.fit(**no_radius)
