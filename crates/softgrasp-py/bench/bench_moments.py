"""Times Scene.moments over 10^6 angles against a vectorised numpy version of
the same closed form and against the Rust API's own time per angle.

    python bench/bench_moments.py [--n 1000000] [--runs 7] [--scene ex1]

Each figure is the median of --runs runs, all measured in this process, one
after the other in each run, so that the ratios compare like with like.
The numpy version is checked against the bindings first. Targets: the
bindings at least 5x faster than numpy, and within 1.5x of the Rust API's
time per angle (`Grasp::state` and `hard::moment` on one thread, the values
`moments` returns).

numpy's ufuncs do not use BLAS, but OPENBLAS_CORETYPE and OPENBLAS_L2_SIZE,
where a machine sets them, can still select a slow kernel at import: run
this script with both unset (`env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE
python ...`); the header says what was set and which BLAS numpy loaded.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import numpy as np
import softgrasp
from softgrasp import _native


def numpy_moments(spec, theta):
    """(25)-(27), (6), (13)-(14), (17)-(18), (28)-(37) of the model crate's
    docs, written out in numpy the plain way, for scenes with a common
    fingertip."""
    finger = spec["finger"]
    r, k_r, k_phi = finger["radius"], finger["k_r"], finger["k_phi"]
    m_r = np.zeros_like(theta)
    m_phi = np.zeros_like(theta)
    m_h = np.zeros_like(theta)
    out = {k: [] for k in ("delta_r", "delta_phi", "phi", "F_r", "F_phi")}
    for c in spec["contacts"]:
        l, h = c["l"], c["h"]
        phi0 = np.deg2rad(c["phi0_deg"])
        dphi0 = np.deg2rad(c["delta_phi0_deg"])
        face = np.deg2rad(c.get("face_deg", 0.0 if c is spec["contacts"][0] else 180.0))
        d0 = r - c["delta_r0"] + h
        beta = np.arctan2(l, d0)  # (17)
        big_l = np.hypot(d0, l)  # (18)
        a = np.sqrt((big_l - h) / (big_l + h))
        kappa = h / np.sqrt(big_l**2 - h**2)

        def f(t):  # (36)
            x = np.tan((beta - t) / 2)
            return np.log(np.abs((x + a) / (x - a)))

        u = beta - theta
        r_a = big_l * np.cos(u) - h  # (28)
        delta_r = r - r_a  # (29)
        inc = kappa * (f(0.0) - f(theta))  # (37), the state form
        delta_phi = dphi0 + inc
        phi = phi0 + theta + inc  # (35)
        touching = delta_r > 0
        f_r = np.where(touching, k_r * np.pi * delta_r**2, 0.0)  # (13)
        f_phi = np.where(
            touching, k_phi * (2 / 3) * np.pi * r**3 * delta_phi / (phi * (np.pi - phi) * r_a), 0.0
        )  # (14)
        m_r += big_l * np.sin(u) * f_r  # (26)
        m_phi -= h * f_phi  # (27)
        # (6): the theta = 0 forces held at the turned contact point.
        f_r0 = k_r * np.pi * c["delta_r0"] ** 2
        f_phi0 = k_phi * (2 / 3) * np.pi * r**3 * dphi0 / (phi0 * (np.pi - phi0) * (r - c["delta_r0"]))
        n = np.array([np.cos(face), np.sin(face)])
        t = np.array([-n[1], n[0]])
        p = n * h + t * l
        force = -n * f_r0 - t * f_phi0
        cs, sn = np.cos(theta), np.sin(theta)
        px, py = cs * p[0] - sn * p[1], sn * p[0] + cs * p[1]
        m_h += px * force[1] - py * force[0]
        for k, v in zip(out, (delta_r, delta_phi, phi, f_r, f_phi)):
            out[k].append(v)
    res = {"M": m_r + m_phi, "M_r": m_r, "M_phi": m_phi, "M_h": m_h}
    res.update({k: np.stack(v) for k, v in out.items()})
    return res


def median_seconds(fn, runs):
    times = []
    for _ in range(runs):
        t0 = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t0)
    return statistics.median(times)


def blas_info():
    try:
        from threadpoolctl import threadpool_info

        return "; ".join(
            f"{i.get('internal_api')} {i.get('version')} ({i.get('architecture')}, {i.get('num_threads')} threads)"
            for i in threadpool_info()
        ) or "none loaded"
    except ImportError:
        return "threadpoolctl not installed"


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--n", type=int, default=1_000_000)
    ap.add_argument("--runs", type=int, default=7)
    ap.add_argument("--scene", default="ex1")
    ap.add_argument("--ours-only", action="store_true", help=argparse.SUPPRESS)
    args = ap.parse_args()

    scene = softgrasp.Scene.preset(args.scene)
    r = scene.valid_range()
    lo, hi = r["lo"]["theta_rad"], r["hi"]["theta_rad"]
    theta = np.linspace(0.99 * lo, 0.99 * hi, args.n)
    if args.ours_only:
        scene.moments(theta)
        print(median_seconds(lambda: scene.moments(theta), args.runs))
        return

    spec = json.loads(scene.to_json())
    ours = scene.moments(theta)
    ref = numpy_moments(spec, theta)
    # Two formulations of one closed form (the Rust one avoids cancellation
    # in L - h and r_a): they agree to rounding, far below 1e-9 of the scale.
    for key, value in ref.items():
        scale = np.max(np.abs(ours[key]))
        err = np.max(np.abs(value - ours[key]))
        assert err <= 1e-9 * scale, (key, err, scale)

    t_ours = t_np = t_state = t_moment = None
    rows = {"ours": [], "numpy": [], "state": [], "moment": []}
    for _ in range(args.runs):
        rows["ours"].append(median_seconds(lambda: scene.moments(theta), 1))
        rows["numpy"].append(median_seconds(lambda: numpy_moments(spec, theta), 1))
        rows["state"].append(_native._rust_api_seconds(scene, theta, "state"))
        rows["moment"].append(_native._rust_api_seconds(scene, theta, "moment"))
    t_ours, t_np, t_state, t_moment = (statistics.median(rows[k]) for k in ("ours", "numpy", "state", "moment"))
    env = {k: os.environ.get(k) for k in ("OPENBLAS_CORETYPE", "OPENBLAS_L2_SIZE")}
    one = subprocess.run(
        [sys.executable, __file__, "--ours-only", "--n", str(args.n), "--runs", str(args.runs), "--scene", args.scene],
        env={**os.environ, "RAYON_NUM_THREADS": "1"},
        capture_output=True,
        text=True,
        check=True,
    )
    t_one = float(one.stdout)
    ns = 1e9 / args.n
    print(f"scene {args.scene}, {args.n} angles in the valid range, median of {args.runs} runs, {os.cpu_count()} cores")
    print(f"numpy {np.__version__}; BLAS: {blas_info()}; environment: {env}")
    print(f"Scene.moments, all cores:          {t_ours * 1e3:8.2f} ms  {t_ours * ns:7.1f} ns/angle")
    print(f"Scene.moments, one thread:         {t_one * 1e3:8.2f} ms  {t_one * ns:7.1f} ns/angle")
    print(f"numpy closed form:                 {t_np * 1e3:8.2f} ms  {t_np * ns:7.1f} ns/angle")
    print(f"Rust API, Grasp::state + M_h:      {t_state * 1e3:8.2f} ms  {t_state * ns:7.1f} ns/angle (one thread)")
    print(f"Rust API, Grasp::moment alone:     {t_moment * 1e3:8.2f} ms  {t_moment * ns:7.1f} ns/angle (one thread)")
    speedup = t_np / t_ours
    ratio = t_ours / t_state
    print(f"numpy / Scene.moments:             {speedup:6.2f}x  (target >= 5): {'met' if speedup >= 5 else 'NOT met'}")
    print(f"Scene.moments / Rust API (state):  {ratio:6.2f}x  (target <= 1.5): {'met' if ratio <= 1.5 else 'NOT met'}")
    print(f"one thread / Rust API (state):     {t_one / t_state:6.2f}x  (the bindings' own overhead)")
    print(f"Scene.moments / Grasp::moment:     {t_ours / t_moment:6.2f}x  (all ten outputs against M alone)")


if __name__ == "__main__":
    main()
