"""Type stubs of softgrasp: the model, its verdicts and the simulations.

Units: lengths in mm, forces in N, moments in N*mm, mass in kg, inertia in
kg*mm^2, stiffness coefficients in N/mm^2. Angles are in radians unless the
name ends in ``_deg`` (scene files use degrees, as the command does).
Every function raises ``ValueError`` on bad input, with one line naming the
field, the value and what is allowed. Scenes that look like a mistake,
simulations that leave the model's validity and fits in other units give
the ``softgrasp`` command's warnings as ``UserWarning``.
"""

import os
from typing import Any, Dict, List, Mapping, Optional, Sequence, Tuple, Union

import numpy as np
import numpy.typing as npt

__version__: str
PRESETS: List[str]
"""Names of the built-in scenes: the paper's examples 1-3 (``"ex1"`` ...)."""

_ArrayLike = npt.ArrayLike
_FloatArray = npt.NDArray[np.float64]


class Scene:
    """A validated scene: the object, its fingertips and contacts.

    The fields and units are those of a scene file: ``finger`` is
    ``{"radius": mm, "k_r": N/mm^2, "k_phi": N/mm^2}``; ``object`` is
    ``{"mass": kg, "height": mm, "width": mm, "polygon": [[x, y], ...] mm,
    "inertia": kg*mm^2}`` (height, width, polygon and inertia optional as in
    the file); each contact is ``{"l": mm, "h": mm, "phi0_deg": deg,
    "delta_r0": mm, "delta_phi0_deg": deg, "face_deg": deg, "face": edge
    index, "finger": {...}, "mu": ...}`` with face_deg or face (one names
    the face; a rectangle's faces are 0 right, 1 top, 2 left, 3 bottom, a
    polygon's edge i runs from vertex i to i + 1), finger and mu optional,
    and h optional where a polygon fixes it. Values may be Python or numpy
    numbers and lists or arrays. A Scene pickles (as its scene file), so it
    can be handed to multiprocessing.
    """

    def __init__(
        self,
        object: Mapping[str, Any],
        contacts: Sequence[Mapping[str, Any]],
        finger: Optional[Mapping[str, Any]] = None,
        name: Optional[str] = None,
    ) -> None: ...
    @staticmethod
    def from_json(path_or_text: Union[str, os.PathLike[str]]) -> "Scene":
        """A scene from JSON text (a str whose first non-blank character is
        ``{``) or from the path of a scene file (any other str or a path)."""
    @staticmethod
    def preset(name: str) -> "Scene":
        """One of the paper's examples: ``"ex1"``, ``"ex2"`` or ``"ex3"``."""
    def to_json(self) -> str:
        """The scene as a scene file, as it was given; ``Scene.from_json``
        reads it back."""
    @property
    def name(self) -> str:
        """The scene's label (``"scene"`` when the file has none)."""
    @property
    def mass(self) -> float:
        """Object mass m [kg]."""
    @property
    def inertia(self) -> float:
        """Moment of inertia about the COM I [kg*mm^2] (given, or of uniform
        density over the outline)."""
    @property
    def n_contacts(self) -> int:
        """Number of contacts k."""
    @property
    def polygon(self) -> _FloatArray:
        """The object's outline, counter-clockwise about the COM at the
        origin [mm], shape (vertices, 2)."""
    def moments(self, theta_rad: _ArrayLike) -> Dict[str, np.ndarray]:
        """The closed form at each object rotation theta [rad]
        (counter-clockwise > 0) of an array of any shape S, including empty
        arrays and scalars (S = ()).

        Keys, each an array of shape S:

        - ``M``: M(theta) = M_r + M_phi [N*mm], (25); counter-clockwise > 0.
        - ``M_r``: moment of the radial forces [N*mm], (26).
        - ``M_phi``: moment of the shear forces [N*mm], (27).
        - ``M_h``: hard-finger moment with the theta = 0 forces held
          invariant [N*mm], (6).
        - ``valid``: bool, whether theta lies inside the valid range.

        Per contact, each an array of shape (k, *S), contact i at index i:

        - ``delta_r``: radial deformation [mm]; negative is a gap.
        - ``delta_phi``: shear deformation [rad].
        - ``phi``: material contact angle [rad].
        - ``F_r``: radial force [N], (13); 0 when separated.
        - ``F_phi``: shear force [N], (14).

        A quantity undefined at some theta (the finger centre inside the
        object, or the shear law singular at the fingertip's base) is NaN
        there, where ``softgrasp sweep`` leaves its cell empty. Every theta
        must be finite: a NaN or infinite input raises ``ValueError`` naming
        its index. Large arrays are evaluated on all cores, without the GIL.
        """
    def valid_range(self) -> Dict[str, Dict[str, Any]]:
        """The open interval of theta around 0 where the model applies:
        ``{"lo": end, "hi": end}``, each end ``{"theta_rad": rad, "bound": name,
        "contact": index from 0}``; bound is one of ``ContactLoss``,
        ``CentreOnFace``, ``FingertipBase``, ``ShearLimit``, ``FaceEnd``."""
    def stiffness(self) -> Optional[float]:
        """K = -dM/dtheta at theta = 0 [N*mm/rad] (> 0 restores), or None
        where undefined."""
    def balance(self, g: float = 9.80665, gravity_deg: float = -90.0) -> Dict[str, Any]:
        """Balanced preloads: the scene whose delta_r0 (second and later
        contacts; the first contact's is the grip) and delta_phi0_deg (every
        contact) make (15)-(16) hold with the weight m*g at theta = 0.

        ``g`` [m/s^2] >= 0 (0 balances the contact forces alone); gravity
        points at ``gravity_deg`` [deg], counter-clockwise from +x in the
        object frame (-90: along -y). Returns ``{"scene": Scene,
        "residual": {"force": {"x", "y"} [N], "moment" [N*mm]},
        "least_change": bool}``; least_change is True for three or more
        contacts, whose preloads change least rather than solve exactly.
        Raises ``ValueError`` naming the contact that would be lost, pushed
        through, sheared past 180 deg or out of its friction cone.
        """
    def check(self) -> Dict[str, Any]:
        """Every condition and verdict with its numbers: the document
        ``softgrasp check --format json`` prints (keys ``scene``,
        ``beta_deg``, ``L_mm`` and ``report``). Each verdict is
        ``{"verdict": "holds" | "fails" | "at_boundary", "evidence": ...}``,
        with ``"rounding_bound"`` at the boundary, within rounding."""

def fit(
    delta_r: _ArrayLike,
    phi_deg: _ArrayLike,
    delta_phi_deg: _ArrayLike,
    F_r: _ArrayLike,
    F_phi: _ArrayLike,
    radius: float,
) -> Dict[str, Any]:
    """The Appendix B least-squares fit of k_r and k_phi of (13)-(14).

    One sample per element (arrays of equal size, any shape): delta_r [mm],
    phi_deg [deg], delta_phi_deg [deg], F_r [N], F_phi [N]; ``radius`` is the
    fingertip radius [mm]. Returns ``softgrasp fit --format json``'s
    document: ``{"radial": {"k", "rms", "r2"}, "shear": {...}, "samples"}``
    with k in N/mm^2 and rms in N. Errors name the sample as ``data[i]``.
    """

def simulate_sweep(
    scene: Scene, theta_deg: _ArrayLike, dt: float = 1e-4
) -> Dict[str, _FloatArray]:
    """Turns the object quasi-statically through each theta [deg] in Rapier
    with the soft-finger plugin (translation locked, time step ``dt`` [s])
    and measures the torque on it, as ``softgrasp simulate --mode sweep``.

    Arrays of the shape of ``theta_deg``: ``theta_deg`` [deg],
    ``torque_sim`` [N*mm] (I dw/dt), ``torque_reported`` [N*mm] (the
    plugin's sum), ``M_model`` [N*mm] (the closed form, NaN where undefined)
    and ``error`` = torque_sim - M_model [N*mm]. Errors name the command's
    options (``--theta-deg``, ``--dt``).
    """

def simulate_release(
    scene: Scene, omega0: float, duration: float, dt: float = 1e-4
) -> Dict[str, Any]:
    """Releases the object at theta = 0 with angular velocity ``omega0``
    [rad/s], translation locked, for ``duration`` [s] in steps of ``dt`` [s],
    as ``softgrasp simulate --mode release``.

    One value per step: ``t`` [s], ``theta_deg`` [deg], ``omega`` [rad/s]
    (each at the step's start), ``torque_sim`` [N*mm] and ``M_model``
    [N*mm] (NaN where undefined). ``summary`` is the command's JSON
    document (period_s, predicted_period_s, theta_min_deg, theta_max_deg,
    energy_drift_rel, ...). Errors name the command's options
    (``--omega0``, ``--duration``, ``--dt``).
    """
