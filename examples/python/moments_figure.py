"""Example 1's moments figure: M_r (26), M_phi (27), M (25) and the hard
finger's M_h (6) against theta over the valid range, with the torque the
Rapier plugin applies in a quasi-static sweep as markers.

    python examples/python/moments_figure.py [OUT.png]
"""

import sys

try:
    import matplotlib
except ImportError:
    sys.exit("this example draws with matplotlib: pip install matplotlib")

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import softgrasp  # noqa: E402

out = sys.argv[1] if len(sys.argv) > 1 else "ex1_moments.png"
scene = softgrasp.Scene.preset("ex1")
r = scene.valid_range()
lo, hi = r["lo"]["theta_rad"], r["hi"]["theta_rad"]
theta = np.linspace(lo, hi, 401)[1:-1]  # the range is open [rad]
m = scene.moments(theta)
sim = softgrasp.simulate_sweep(scene, np.rad2deg(np.linspace(lo, hi, 13)[1:-1]) * 0.97)

deg = np.rad2deg(theta)
fig, ax = plt.subplots(figsize=(7, 4.5))
ax.plot(deg, m["M_r"], color="tab:blue", lw=2, label="$M_r$ (26)")
ax.plot(deg, m["M_phi"], color="tab:red", lw=2, label=r"$M_\phi$ (27)")
ax.plot(deg, m["M"], color="tab:green", lw=3, label=r"$M = M_r + M_\phi$ (25)")
ax.plot(deg, 10 * m["M_h"], color="black", lw=2, label=r"$M_h \times 10$ (6), hard finger")
ax.plot(sim["theta_deg"], sim["torque_sim"], "o", color="tab:orange", label="Rapier plugin torque")
ax.axhline(0, color="grey", lw=0.8)
ax.set_xlabel(r"$\theta$ [deg]")
ax.set_ylabel("moment about the COM [N·mm]")
ax.set_title(f"{scene.name}: moments about the COM (K = {scene.stiffness():.4g} N·mm/rad)")
ax.legend(fontsize=9)
fig.tight_layout()
fig.savefig(out, dpi=120)
print(f"wrote {out}")
