"""Scene.balance gives preloads whose forces at theta = 0 carry the weight
with no net moment, (15)-(16) with gravity, checked here from the forces
that Scene.moments reports for the balanced scene."""

import json
import math

import numpy as np
import pytest
import softgrasp


def net_force_and_moment(scene, weight):
    """Sum of F_r n + F_phi t minus the weight [N], and of l F_r - h F_phi
    [N*mm], at theta = 0 (the model crate's conventions: contact i pushes
    the object with -F_r n - F_phi t at p = h n + l t)."""
    spec = json.loads(scene.to_json())
    st = scene.moments(0.0)
    fx = fy = m = 0.0
    for i, c in enumerate(spec["contacts"]):
        face = math.radians(c.get("face_deg", 0.0 if i == 0 else 180.0))
        n = np.array([math.cos(face), math.sin(face)])
        t = np.array([-n[1], n[0]])
        f_r, f_phi = st["F_r"][i], st["F_phi"][i]
        v = f_r * n + f_phi * t
        fx, fy = fx + v[0], fy + v[1]
        m += c["l"] * f_r - c["h"] * f_phi
    return fx - weight[0], fy - weight[1], m


@pytest.mark.parametrize("name", softgrasp.PRESETS)
@pytest.mark.parametrize("g,deg", [(9.80665, -90.0), (0.0, -90.0), (9.80665, -60.0)])
def test_balanced_preloads_carry_the_weight_without_a_moment(name, g, deg):
    scene = softgrasp.Scene.preset(name)
    out = scene.balance(g=g, gravity_deg=deg)
    balanced = out["scene"]
    assert out["least_change"] is False
    w = scene.mass * g
    weight = (w * math.cos(math.radians(deg)), w * math.sin(math.radians(deg)))
    fx, fy, m = net_force_and_moment(balanced, weight)
    # Forces of a few N pass through square roots and degree conversions:
    # rounding leaves ~1e-14 N; 1e-9 N (and N*mm) is far above it and far
    # below any force of the grasp.
    assert abs(fx) < 1e-9 and abs(fy) < 1e-9 and abs(m) < 1e-9
    r = out["residual"]
    assert abs(r["force"]["x"]) < 1e-9 and abs(r["force"]["y"]) < 1e-9 and abs(r["moment"]) < 1e-9
    # The grip, the first contact's delta_r0, stays as given.
    before = json.loads(scene.to_json())["contacts"][0]["delta_r0"]
    after = json.loads(balanced.to_json())["contacts"][0]["delta_r0"]
    assert after == before


def test_ex1_needs_a_change_to_balance_its_weight():
    scene = softgrasp.Scene.preset("ex1")
    w = (0.0, -scene.mass * 9.80665)
    assert abs(net_force_and_moment(scene, w)[1]) > 1.0
    balanced = scene.balance()["scene"]
    assert abs(net_force_and_moment(balanced, w)[1]) < 1e-9


def test_bad_gravity_and_a_single_contact_name_the_field():
    scene = softgrasp.Scene.preset("ex1")
    with pytest.raises(ValueError, match=r"^g = -1: must be a finite number >= 0 m/s\^2$"):
        scene.balance(g=-1.0)
    with pytest.raises(ValueError, match=r"^gravity_deg = NaN: must be a finite number of degrees$"):
        scene.balance(gravity_deg=float("nan"))
    doc = json.loads(scene.to_json())
    doc["contacts"] = doc["contacts"][:1]
    doc["object"]["width"] = 100.0
    with pytest.raises(ValueError, match=r"^contacts = 1 contact: balance needs at least two contacts"):
        softgrasp.Scene(**doc).balance()
