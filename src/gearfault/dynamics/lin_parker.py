"""The linear lumped-parameter planetary model of Lin & Parker (1999).

Three central members (carrier c, ring r, sun s) and N planets, each with three
degrees of freedom: two translations and a rotational coordinate ``u = r theta``
(r is the base radius for the sun, ring and planets, and the radius of the
planet-centre circle for the carrier). Planet translations are radial
``zeta_n`` and tangential ``eta_n``. The DOF order is ``[c, r, s, p1 .. pN]``,
``(x, y, u)`` for the central members and ``(zeta, eta, u)`` for the planets.

Each spring is written as a scalar deflection ``delta = b . q`` so that
``K = sum k b b^T``; this is algebraically the block form of Lin & Parker's
K_b + K_m and avoids transcription errors. The sun and ring lines of action tilt
in opposite senses, ``psi_sn = psi_n - alpha_s`` and ``psi_rn = psi_n + alpha_r``.

Units are SI throughout. The thesis's Table 3.1 prints the stiffnesses in N/mm
and k_ru in N m/rad, and omits k_c; Lin & Parker's values are N/m, k_ru acts on
u (N/m), and k_c = 1e8 N/m (docs/ERRATA.md E-LP-1).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import (
    require_in_open_interval,
    require_int,
    require_non_negative,
    require_positive,
    require_real,
)

CENTRAL_MEMBERS = ("carrier", "ring", "sun")


@dataclass(frozen=True, slots=True)
class LinParkerModel:
    """Parameters of the Lin & Parker (1999) planetary model, all SI.

    Masses are > 0; so are the ``I / r**2`` terms (polar moment over the squared radius of the member's rotational
    coordinate u = r theta), the mesh stiffnesses and the planet bearing stiffness. The central members' bearing
    and torsional stiffnesses are >= 0 (0: no such support). The torsional stiffnesses act on u, hence N/m.

    Parameters
    ----------
    n_planets : int
        Number of planets N (>= 3).
    mass_carrier_kg : float
        Carrier mass [kg].
    mass_ring_kg : float
        Ring mass [kg].
    mass_sun_kg : float
        Sun mass [kg].
    mass_planet_kg : float
        Mass of one planet [kg].
    inertia_carrier_kg : float
        Carrier I / r**2, r the planet-centre radius [kg].
    inertia_ring_kg : float
        Ring I / r**2, r its base radius [kg].
    inertia_sun_kg : float
        Sun I / r**2, r its base radius [kg].
    inertia_planet_kg : float
        I / r**2 of one planet, r its base radius [kg].
    mesh_stiffness_sun_n_m : float
        Mean sun-planet mesh stiffness [N/m].
    mesh_stiffness_ring_n_m : float
        Mean ring-planet mesh stiffness [N/m].
    bearing_stiffness_carrier_n_m : float
        Translational bearing stiffness of the carrier, in x and y [N/m].
    bearing_stiffness_ring_n_m : float
        Translational support stiffness of the ring [N/m].
    bearing_stiffness_sun_n_m : float
        Translational bearing stiffness of the sun [N/m].
    bearing_stiffness_planet_n_m : float
        Planet bearing stiffness, radial and tangential [N/m].
    torsional_stiffness_carrier_n_m : float
        Carrier torsional support k_cu on u_c [N/m].
    torsional_stiffness_ring_n_m : float
        Ring torsional support k_ru on u_r [N/m] (large for a fixed ring).
    torsional_stiffness_sun_n_m : float
        Sun torsional support k_su on u_s [N/m].
    pressure_angle_sun_rad : float
        Sun-planet pressure angle alpha_s [rad], in (0, 45 deg).
    pressure_angle_ring_rad : float
        Ring-planet pressure angle alpha_r [rad], in (0, 45 deg).
    planet_angles_rad : tuple of float or None
        Planet positions psi_n [rad]; None for equal spacing 2 pi (n - 1)/N.

    Raises
    ------
    InputError
        If ``n_planets`` is not an integer >= 3, a value breaks the bounds above, a pressure angle is not in
        (0, 45) degrees, or ``planet_angles_rad`` does not have ``n_planets`` entries.
    """

    n_planets: int
    mass_carrier_kg: float
    mass_ring_kg: float
    mass_sun_kg: float
    mass_planet_kg: float
    inertia_carrier_kg: float
    inertia_ring_kg: float
    inertia_sun_kg: float
    inertia_planet_kg: float
    mesh_stiffness_sun_n_m: float
    mesh_stiffness_ring_n_m: float
    bearing_stiffness_carrier_n_m: float
    bearing_stiffness_ring_n_m: float
    bearing_stiffness_sun_n_m: float
    bearing_stiffness_planet_n_m: float
    torsional_stiffness_carrier_n_m: float
    torsional_stiffness_ring_n_m: float
    torsional_stiffness_sun_n_m: float
    pressure_angle_sun_rad: float
    pressure_angle_ring_rad: float
    planet_angles_rad: tuple[float, ...] | None = None

    def __post_init__(self) -> None:
        object.__setattr__(self, "n_planets", require_int(self.n_planets, "n_planets", minimum=3))
        for member in (*CENTRAL_MEMBERS, "planet"):
            for kind in ("mass", "inertia"):
                key = f"{kind}_{member}_kg"
                object.__setattr__(self, key, require_positive(getattr(self, key), key))
        for key in ("mesh_stiffness_sun_n_m", "mesh_stiffness_ring_n_m", "bearing_stiffness_planet_n_m"):
            object.__setattr__(self, key, require_positive(getattr(self, key), key))
        for member in CENTRAL_MEMBERS:
            for kind in ("bearing", "torsional"):
                key = f"{kind}_stiffness_{member}_n_m"
                object.__setattr__(self, key, require_non_negative(getattr(self, key), key))
        for key in ("pressure_angle_sun_rad", "pressure_angle_ring_rad"):
            value = require_real(getattr(self, key), key)
            require_in_open_interval(math.degrees(value), key.replace("_rad", " (deg)"), 0.0, 45.0, unit="deg")
        if self.planet_angles_rad is not None and len(self.planet_angles_rad) != self.n_planets:
            raise InputError(
                f"planet_angles_rad has {len(self.planet_angles_rad)} entries: need n_planets = {self.n_planets}"
            )

    @property
    def n_dof(self) -> int:
        """Number of degrees of freedom, 3 (N + 3)."""
        return 3 * (self.n_planets + 3)

    @property
    def planet_angles(self) -> tuple[float, ...]:
        """Planet angles psi_n (rad)."""
        if self.planet_angles_rad is not None:
            return tuple(float(a) for a in self.planet_angles_rad)
        return tuple(2 * math.pi * k / self.n_planets for k in range(self.n_planets))

    @property
    def dof_labels(self) -> tuple[str, ...]:
        """Labels such as ``"sun.x"`` or ``"planet2.eta"``, in DOF order."""
        labels = [f"{m}.{c}" for m in CENTRAL_MEMBERS for c in ("x", "y", "u")]
        for n in range(1, self.n_planets + 1):
            labels += [f"planet{n}.zeta", f"planet{n}.eta", f"planet{n}.u"]
        return tuple(labels)

    def mass_matrix(self) -> FloatArray:
        """Diagonal mass matrix M (kg).

        Returns
        -------
        ndarray, shape (n_dof, n_dof)
            ``diag(m, m, I/r**2)`` of each member in DOF order [kg].
        """
        diag = []
        for member in CENTRAL_MEMBERS:
            m = getattr(self, f"mass_{member}_kg")
            diag += [m, m, getattr(self, f"inertia_{member}_kg")]
        for _ in range(self.n_planets):
            diag += [self.mass_planet_kg, self.mass_planet_kg, self.inertia_planet_kg]
        return np.diag(np.asarray(diag, dtype=float))

    def springs(self) -> list[tuple[str, float, FloatArray]]:
        """Every spring as (label, stiffness in N/m, deflection vector b), with delta = b . q.

        Supports of zero stiffness are left out.

        Returns
        -------
        list of (str, float, ndarray of shape (n_dof,))
            The spring's label (``"sun.bearing.x"``, ``"planet2.ring_mesh"``, ...), its stiffness [N/m] and its
            deflection vector b [-] (delta [m] = b . q).
        """
        nd = self.n_dof
        c, r, s = 0, 3, 6
        out: list[tuple[str, float, FloatArray]] = []

        def vec(entries: dict[int, float]) -> FloatArray:
            b = np.zeros(nd)
            for i, v in entries.items():
                b[i] += v
            return b

        for base, member in ((c, "carrier"), (r, "ring"), (s, "sun")):
            kb = getattr(self, f"bearing_stiffness_{member}_n_m")
            ku = getattr(self, f"torsional_stiffness_{member}_n_m")
            if kb > 0:
                out.append((f"{member}.bearing.x", kb, vec({base: 1.0})))
                out.append((f"{member}.bearing.y", kb, vec({base + 1: 1.0})))
            if ku > 0:
                out.append((f"{member}.torsion", ku, vec({base + 2: 1.0})))
        a_s, a_r = self.pressure_angle_sun_rad, self.pressure_angle_ring_rad
        kp = self.bearing_stiffness_planet_n_m
        for n, psi in enumerate(self.planet_angles):
            p = 9 + 3 * n
            psi_s, psi_r = psi - a_s, psi + a_r
            # mesh deflection: the member's (x, y, u) along the line of action psi_m, then the planet's
            sun_mesh = vec(
                {s: -math.sin(psi_s), s + 1: math.cos(psi_s), s + 2: 1.0}
                | {p: -math.sin(a_s), p + 1: -math.cos(a_s), p + 2: 1.0}
            )
            ring_mesh = vec(
                {r: -math.sin(psi_r), r + 1: math.cos(psi_r), r + 2: 1.0}
                | {p: math.sin(a_r), p + 1: -math.cos(a_r), p + 2: -1.0}
            )
            out.append((f"planet{n + 1}.sun_mesh", self.mesh_stiffness_sun_n_m, sun_mesh))
            out.append((f"planet{n + 1}.ring_mesh", self.mesh_stiffness_ring_n_m, ring_mesh))
            out.append(
                (
                    f"planet{n + 1}.bearing.radial",
                    kp,
                    vec({c: math.cos(psi), c + 1: math.sin(psi), p: -1.0}),
                )
            )
            out.append(
                (
                    f"planet{n + 1}.bearing.tangential",
                    kp,
                    vec({c: -math.sin(psi), c + 1: math.cos(psi), c + 2: 1.0, p + 1: -1.0}),
                )
            )
        return out

    def stiffness_matrix(self) -> FloatArray:
        """Symmetric stiffness matrix K = K_b + K_m at zero carrier speed (N/m).

        Returns
        -------
        ndarray, shape (n_dof, n_dof)
            ``sum k b b^T`` over :meth:`springs` [N/m].
        """
        k = np.zeros((self.n_dof, self.n_dof))
        for _, kk, b in self.springs():
            k += kk * np.outer(b, b)
        return k


def lin_parker_1999_example(n_planets: int = 3) -> LinParkerModel:
    """The example system of Lin & Parker (1999), Table 1 (thesis Table 3.1, corrected).

    Masses 0.4 / 2.35 / 5.43 / 0.66 kg (sun / ring / carrier / planet), I/r**2
    0.39 / 3.00 / 6.29 / 0.61 kg, mesh stiffnesses 5e8 N/m, bearing stiffnesses
    1e8 N/m (including the carrier's, which the thesis omits), k_ru = 1e9 N/m on
    u, k_su = k_cu = 0, pressure angles 24.6 deg, planets equally spaced.

    Parameters
    ----------
    n_planets : int
        Number of planets (>= 3).

    Returns
    -------
    LinParkerModel
        The example system with ``n_planets`` planets.

    Raises
    ------
    InputError
        If ``n_planets`` is not an integer >= 3.
    """
    return LinParkerModel(
        n_planets=n_planets,
        mass_carrier_kg=5.43,
        mass_ring_kg=2.35,
        mass_sun_kg=0.4,
        mass_planet_kg=0.66,
        inertia_carrier_kg=6.29,
        inertia_ring_kg=3.00,
        inertia_sun_kg=0.39,
        inertia_planet_kg=0.61,
        mesh_stiffness_sun_n_m=5e8,
        mesh_stiffness_ring_n_m=5e8,
        bearing_stiffness_carrier_n_m=1e8,
        bearing_stiffness_ring_n_m=1e8,
        bearing_stiffness_sun_n_m=1e8,
        bearing_stiffness_planet_n_m=1e8,
        torsional_stiffness_carrier_n_m=0.0,
        torsional_stiffness_ring_n_m=1e9,
        torsional_stiffness_sun_n_m=0.0,
        pressure_angle_sun_rad=math.radians(24.6),
        pressure_angle_ring_rad=math.radians(24.6),
    )
