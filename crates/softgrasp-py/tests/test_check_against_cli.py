"""Scene.check() is the document `softgrasp check --format json` prints,
value for value: both serialise the same report, and JSON numbers read back
exactly. Every scene of the model's fuzz corpus is compared with the
presets: the command's verdicts where it accepts the scene, its one-line
error where it does not."""

import json
import math

import pytest
import softgrasp
from conftest import CORPUS

CORPUS_FILES = sorted(CORPUS.glob("*.json"))

# Many corpus scenes look like mistakes on purpose (lengths in metres,
# patches over a vertex); their warnings are the subject of
# test_warnings_as_the_cli.py, not of this comparison.
pytestmark = pytest.mark.filterwarnings("ignore::UserWarning")


def test_the_corpus_holds_accepted_and_rejected_scenes():
    names = [p.name for p in CORPUS_FILES]
    assert sum(n.startswith("lf-valid") for n in names) > 10
    assert sum(n.startswith("lf-error") for n in names) > 10


@pytest.mark.parametrize("name", softgrasp.PRESETS)
def test_every_verdict_of_the_presets_equals_the_command(cli, name):
    ours = softgrasp.Scene.preset(name).check()
    theirs = cli.json("check", "--preset", name, "--format", "json")
    assert ours == theirs
    rep = ours["report"]
    # The verdicts the command reports, all present with their numbers.
    for key in ["moment_stability", "lemma1", "lemma2", "theorem2_condition", "theorem1", "condition10"]:
        assert rep[key], key


@pytest.mark.parametrize("path", CORPUS_FILES, ids=lambda p: p.name)
def test_every_corpus_scene_gets_the_commands_verdicts_or_its_error(cli, path):
    p = cli.run("check", "--scene", path, "--format", "json")
    if p.returncode == 0:
        assert softgrasp.Scene.from_json(str(path)).check() == json.loads(p.stdout)
        return
    line = cli.error_line("check", "--scene", path, "--format", "json")
    with pytest.raises(ValueError) as e:
        softgrasp.Scene.from_json(path)
    assert str(e.value) == line
    text = path.read_bytes().decode("utf-8", errors="replace")
    if text.lstrip().startswith("{") and "\ufffd" not in text:
        # The same text given directly: the same message.
        with pytest.raises(ValueError) as e:
            softgrasp.Scene.from_json(text)
        assert str(e.value) == line


def test_valid_range_and_stiffness_are_the_reports(cli):
    for name in softgrasp.PRESETS:
        scene = softgrasp.Scene.preset(name)
        rep = cli.json("check", "--preset", name, "--format", "json")["report"]
        assert scene.valid_range() == rep["range"]
        assert scene.stiffness() == rep["stiffness"]


def _theorem2_boundary_scene():
    """The symmetric grasp of the command's test
    `theorem2_within_rounding_says_at_the_boundary_with_its_bound_in_text_and_json`:
    at phi(0) = 90 deg the (51) factor at theta = 0 is (pi^2/4)(h - l delta_phi(0)),
    zero for delta_phi(0) = h/l rad, and its slope there vanishes for
    l^2 = b (2b + w r_a) / w, b = r_a + h, w = pi^2/4, r_a = 8 mm, h = 50 mm."""
    h, r_a = 50.0, 8.0
    b, w = r_a + h, math.pi**2 / 4
    l = math.sqrt(b * (2 * b + w * r_a) / w)
    d = math.degrees(h / l)
    contact = lambda sign: {
        "l": sign * l, "h": h, "phi0_deg": 90, "delta_r0": 2, "delta_phi0_deg": sign * d,
    }
    return {
        "finger": {"radius": 10, "k_r": 0.377, "k_phi": 0.166},
        "object": {"mass": 0.3, "height": 140.0, "width": 100.0},
        "contacts": [contact(1), contact(-1)],
    }


def test_a_theorem2_condition_within_rounding_is_at_the_boundary_with_its_bound(cli, tmp_path):
    path = tmp_path / "theorem2-boundary.json"
    # repr-exact floats: json.dumps writes 17 significant digits where needed.
    path.write_text(json.dumps(_theorem2_boundary_scene()))
    ours = softgrasp.Scene.from_json(str(path)).check()
    assert ours == cli.json("check", "--scene", path, "--format", "json")
    rep = ours["report"]
    for v in rep["theorem2_condition"]:
        assert v["verdict"] == "at_boundary"
        assert v["evidence"]["at_theta_rad"] == 0.0
        # The computed factor is rounding (~1e-14 rad^2*mm) and within the
        # bound, which is rounding-sized: well below 1e-10 of terms ~100.
        assert abs(v["evidence"]["min_lhs"]) <= v["rounding_bound"] < 1e-10
    assert rep["theorem2_applies"] is False
    assert rep["theorem2_at_boundary"] is True
    # The paper's examples are far from every boundary.
    for name in softgrasp.PRESETS:
        assert softgrasp.Scene.preset(name).check()["report"]["theorem2_at_boundary"] is False
