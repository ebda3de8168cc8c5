"""A scene made from Python values is the scene of the same file, to_json
reads back, and the type stubs describe what the module holds."""

import ast
import inspect
import json
from pathlib import Path

import numpy as np
import softgrasp


def test_a_scene_from_python_values_equals_the_preset():
    preset = softgrasp.Scene.preset("ex2")
    doc = json.loads(preset.to_json())
    built = softgrasp.Scene(**doc)
    assert built.check() == preset.check()
    assert json.loads(built.to_json()) == doc
    theta = np.linspace(-0.05, 0.05, 11)
    for key, value in built.moments(theta).items():
        np.testing.assert_array_equal(value, preset.moments(theta)[key])


def test_numpy_values_are_accepted_in_the_constructor():
    doc = json.loads(softgrasp.Scene.preset("ex1").to_json())
    doc["object"] = {
        "mass": np.float64(0.3),
        "polygon": np.array([[50.0, -60.0], [50.0, 60.0], [-50.0, 60.0], [-50.0, -60.0]]),
    }
    doc["contacts"][0]["h"] = np.int64(50)
    scene = softgrasp.Scene(**doc)
    assert scene.polygon.shape == (4, 2)
    assert scene.check()["report"] == softgrasp.Scene.preset("ex1").check()["report"]


def test_to_json_reads_back_and_properties_carry_the_scene():
    scene = softgrasp.Scene.preset("ex3")
    again = softgrasp.Scene.from_json(scene.to_json())
    assert again.check() == scene.check()
    assert (scene.name, scene.n_contacts, scene.mass) == ("example-3", 2, 0.3)
    assert scene.inertia > 0
    assert "example-3" in repr(scene)


def test_the_stubs_name_exactly_the_public_api():
    stub = Path(softgrasp.__file__).with_name("__init__.pyi")
    assert (stub.parent / "py.typed").exists()
    tree = ast.parse(stub.read_text())
    names = set()
    methods = {}
    for node in tree.body:
        if isinstance(node, (ast.FunctionDef, ast.ClassDef)):
            names.add(node.name)
        elif isinstance(node, ast.AnnAssign):
            names.add(node.target.id)
        if isinstance(node, ast.ClassDef):
            methods[node.name] = {n.name for n in node.body if isinstance(n, ast.FunctionDef)}
    public = {n for n in names if not n.startswith("_") or n == "__version__"}
    assert public == set(softgrasp.__all__)
    runtime = {n for n, _ in inspect.getmembers(softgrasp.Scene) if not n.startswith("_")}
    assert methods["Scene"] - {"__init__"} == runtime


def test_a_scene_pickles_as_its_scene_file_and_compares_by_it():
    import copy
    import pickle
    from concurrent.futures import ProcessPoolExecutor

    scene = softgrasp.Scene.preset("ex2")
    back = pickle.loads(pickle.dumps(scene))
    assert back == scene and back is not scene
    assert back.to_json() == scene.to_json()
    assert copy.deepcopy(scene) == scene
    assert scene != softgrasp.Scene.preset("ex1") and scene != "ex2"
    assert hash(back) == hash(scene) and len({scene, back, softgrasp.Scene.preset("ex1")}) == 2
    theta = np.linspace(-0.01, 0.01, 5)
    # The way a parameter study hands scenes to worker processes.
    with ProcessPoolExecutor(max_workers=2) as pool:
        got = list(pool.map(softgrasp.Scene.stiffness, [scene, softgrasp.Scene.preset("ex1")]))
    assert got == [scene.stiffness(), softgrasp.Scene.preset("ex1").stiffness()]
    np.testing.assert_array_equal(back.moments(theta)["M"], scene.moments(theta)["M"])
