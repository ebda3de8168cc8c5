"""Moment stability of objects grasped by soft fingertips.

The analytic model of "Stability Analysis of Grasped Object by Soft-Fingers
based on Moment Stability", its verdicts, the Appendix B fit and Rapier
simulations, on numpy arrays. Units: mm, N, N*mm, kg, kg*mm^2; angles in
radians unless a name ends in ``_deg``. Bad input raises ``ValueError`` with
a one-line message naming the field, the value and what is allowed. Where
the ``softgrasp`` command warns on standard error (a scene that looks like a
mistake, a simulation that leaves the model's validity, a fit in other
units), the same text comes as a ``UserWarning``.
"""

from ._native import (
    PRESETS,
    Scene,
    __version__,
    fit,
    simulate_release,
    simulate_sweep,
)

__all__ = [
    "PRESETS",
    "Scene",
    "__version__",
    "fit",
    "simulate_release",
    "simulate_sweep",
]
