"""Maps moment stability of example 3 (contacts near the top of a slender
object) over a grid of preloads: the radial preload delta_r0 [mm] of both
contacts against the shear preload delta_phi0_deg [deg] (+ on contact 1,
- on contact 2, as in the paper).

For each grasp, numpy tests (5), M(theta) * theta < 0 over the valid range,
on the moments of 2000 angles, and the script compares that with the
verdict of Scene.check(). Prints a map (+ stable, - not, . a preload the
scene rejects, with the reason once); with matplotlib it also draws the
stiffness K = -dM/dtheta at 0 as an image.

    python examples/python/stability_map.py [OUT.png]
"""

import json
import sys

import numpy as np
import softgrasp

base = json.loads(softgrasp.Scene.preset("ex3").to_json())
delta_r0 = np.linspace(0.5, 8.0, 16)  # [mm]
delta_phi0 = np.linspace(-90.0, 90.0, 25)  # [deg]
stable = np.zeros((delta_r0.size, delta_phi0.size), dtype=bool)
stiffness = np.full(stable.shape, np.nan)  # [N*mm/rad]
rejected = np.zeros(stable.shape, dtype=bool)
reasons = set()

for i, dr in enumerate(delta_r0):
    for j, dphi in enumerate(delta_phi0):
        doc = json.loads(json.dumps(base))
        for c, sign in zip(doc["contacts"], (1.0, -1.0)):
            c["delta_r0"], c["delta_phi0_deg"] = dr, sign * dphi
        try:
            scene = softgrasp.Scene(**doc)
        except ValueError as e:
            rejected[i, j] = True
            reasons.add(str(e).split(" = ")[0].split(".")[-1] + ": " + str(e).split(": ", 1)[1])
            continue
        r = scene.valid_range()
        # 1000 angles on each side of 0, inside the open range [rad].
        frac = np.arange(1, 1001) / 1001
        theta = np.concatenate([r["lo"]["theta_rad"] * frac, r["hi"]["theta_rad"] * frac])
        m = scene.moments(theta)["M"]
        stable[i, j] = bool(np.all(m * theta < 0))
        assert stable[i, j] == (scene.check()["report"]["moment_stability"]["verdict"] == "holds")
        stiffness[i, j] = scene.stiffness() or np.nan

print("moment stable (+) over delta_r0 [mm] (rows) and delta_phi0 [deg] (columns)")
print("          " + "".join(f"{d:>4.0f}"[-4:] if k % 4 == 0 else "    " for k, d in enumerate(delta_phi0)))
for dr, row in zip(delta_r0, stable):
    marks = ["   ." if x else ("   +" if s else "   -") for s, x in zip(row, rejected[dr == delta_r0][0])]
    print(f"{dr:6.2f} mm " + "".join(marks))
n = stable.size - rejected.sum()
print(f"{stable.sum()} of {n} grasps are moment stable; K from {np.nanmin(stiffness):.4g} to {np.nanmax(stiffness):.4g} N*mm/rad")
for why in sorted(reasons):
    print(f"rejected: {why}")

if len(sys.argv) > 1:
    try:
        import matplotlib
    except ImportError:
        sys.exit(f"drawing {sys.argv[1]} needs matplotlib (pip install matplotlib); the map above is complete without it")

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=(7, 4.5))
    extent = [delta_phi0[0], delta_phi0[-1], delta_r0[0], delta_r0[-1]]
    im = ax.imshow(stiffness, origin="lower", aspect="auto", extent=extent, cmap="viridis")
    ax.contour(delta_phi0, delta_r0, stable.astype(float), levels=[0.5], colors="white")
    fig.colorbar(im, label="K = -dM/dθ at 0 [N·mm/rad]")
    ax.set_xlabel("δ_φ(0) of contact 1 [deg] (contact 2: the opposite)")
    ax.set_ylabel("δ_r(0) [mm]")
    ax.set_title("example 3: stiffness K; moment stability (5) fails inside the white line", fontsize=10)
    fig.tight_layout()
    fig.savefig(sys.argv[1], dpi=120)
    print(f"wrote {sys.argv[1]}")
