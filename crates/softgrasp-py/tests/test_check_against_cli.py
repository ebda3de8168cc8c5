"""Scene.check() is the document `softgrasp check --format json` prints,
value for value: both serialise the same report, and JSON numbers read back
exactly. Every scene of the model's fuzz corpus is compared with the
presets: the command's verdicts where it accepts the scene, its one-line
error where it does not."""

import json

import pytest
import softgrasp
from conftest import CORPUS

CORPUS_FILES = sorted(CORPUS.glob("*.json"))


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
