"""Time-varying mesh stiffness of a spur pair: Kuang & Yang tooth stiffness, Hertz contact,
series combination of the pairs in contact, and a tooth-root crack (thesis section 3.2.1.2-3.2.1.4).

Units: the Kuang & Yang fit (eqs 3.27-3.31) gives a stiffness per unit face
width in N/(mm um) = 1e9 N/m**2 (the thesis's "N/(um/mm)" is garbled). Here every
stiffness per unit width is in N/m**2 and every stiffness in N/m.

The crack follows Chondros's cracked-beam spring (eqs 3.46/3.47), with the
tooth compliance of eq 3.48 corrected to ``1/k_C = 1/k_H + d**2 cos**2(a_r)/K_theta``
(the printed ``K_theta / d**2 cos a`` lacks the square and is ambiguous;
docs/ERRATA.md E-DY-12). ``a_r`` is the load angle at the contact radius and
``d = r - r_root``.
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_non_negative
from gearfault.gears.spur_pair import SpurPair

#: Unit of the Kuang & Yang fit, N/(mm um), in N/m**2.
KY_UNIT_N_M2 = 1e9


def kuang_yang_coefficients(n_teeth: int) -> tuple[float, float, float, float]:
    """A0..A3 of Kuang & Yang (1992), eqs 3.28-3.31, for a gear with ``n_teeth`` teeth.

    Parameters
    ----------
    n_teeth : int
        Tooth count Z of the gear; each coefficient is a cubic in Z.

    Returns
    -------
    a0, a1, a2, a3 : float
        The coefficients of eq 3.27, in the fit's unit N/(mm um) (multiply by :data:`KY_UNIT_N_M2` for
        [N/m^2]).
    """
    n = float(n_teeth)
    a0 = 3.867 + 1.612 * n - 0.02916 * n**2 + 0.0001553 * n**3
    a1 = 17.06 + 0.7289 * n - 0.01728 * n**2 + 0.0000999 * n**3
    a2 = 2.637 - 1.222 * n + 0.02217 * n**2 - 0.0001179 * n**3
    a3 = -6.330 - 1.033 * n + 0.02068 * n**2 - 0.0001130 * n**3
    return a0, a1, a2, a3


def tooth_stiffness_per_width(
    r_m: FloatArray | float, *, n_teeth: int, pitch_radius_m: float, module_m: float, profile_shift: float = 0.0
) -> FloatArray:
    """Kuang & Yang tooth bending stiffness per unit face width at contact radius ``r_m``, eq 3.27.

    ``k = (A0 + A1 x) + (A2 + A3 x) (r - R) / ((1 + x) m)``, converted from N/(mm um).

    Parameters
    ----------
    r_m : float or ndarray
        Contact radius r [m].
    n_teeth : int
        Tooth count Z, for :func:`kuang_yang_coefficients`.
    pitch_radius_m : float
        Pitch radius R of the gear [m].
    module_m : float
        Module m [m].
    profile_shift : float
        Profile-shift coefficient x [-].

    Returns
    -------
    ndarray
        Stiffness per unit face width [N/m^2], of the shape of ``r_m``.
    """
    a0, a1, a2, a3 = kuang_yang_coefficients(n_teeth)
    x = profile_shift
    ratio = (np.asarray(r_m, dtype=float) - pitch_radius_m) / ((1.0 + x) * module_m)
    return ((a0 + a1 * x) + (a2 + a3 * x) * ratio) * KY_UNIT_N_M2


def hertz_stiffness_per_width(youngs_modulus_pa: float, poisson_ratio: float) -> float:
    """Hertzian contact stiffness per unit width pi E / (4 (1 - nu**2)), eq 3.26.

    Parameters
    ----------
    youngs_modulus_pa : float
        Young's modulus E [Pa].
    poisson_ratio : float
        Poisson's ratio nu [-].

    Returns
    -------
    float
        k_h per unit face width [N/m^2].
    """
    return math.pi * youngs_modulus_pa / (4.0 * (1.0 - poisson_ratio**2))


def chondros_j(depth_ratio: FloatArray | float) -> FloatArray:
    """Chondros's compliance function J(a/h), eq 3.47: a polynomial of degree 10 from the square upwards.

    Parameters
    ----------
    depth_ratio : float or ndarray
        Crack depth over tooth thickness a/h [-]; the fit holds below 0.8.

    Returns
    -------
    ndarray
        J [-], of the shape of ``depth_ratio`` (0-d for a scalar).
    """
    a = np.asarray(depth_ratio, dtype=float)
    c = (1.8624, -3.95, 16.375, -37.226, 76.81, -126.9, 172.0, -143.97, 66.56)
    return sum(ci * a ** (i + 2) for i, ci in enumerate(c))  # type: ignore[return-value]


@dataclass(frozen=True, slots=True)
class ToothCrack:
    """A root crack on one pinion tooth.

    Parameters
    ----------
    depth_ratio : float
        Crack depth over tooth thickness a/h [-], in [0, 0.8).
    tooth : int
        Index of the cracked pinion tooth (0 enters mesh at pinion angle 0).

    Raises
    ------
    InputError
        If ``depth_ratio`` is negative or >= 0.8, or ``tooth`` is not a non-negative integer.
    """

    depth_ratio: float
    tooth: int = 0

    def __post_init__(self) -> None:
        d = require_non_negative(self.depth_ratio, "crack depth_ratio")
        if d >= 0.8:
            raise InputError(
                f"crack depth_ratio = {d:g}: must lie in [0, 0.8) (Chondros's J(a/h) fit is valid below 0.8)"
            )
        require_int(self.tooth, "crack tooth", minimum=0)

    def rotational_spring_n_m_rad(self, pair: SpurPair) -> float:
        """K_theta = E I / (6 (1 - nu**2) h) / J(a/h) (N m/rad), eq 3.46, for the pinion tooth.

        The tooth is a rectangular beam (Fig 3.20) of height h = the tooth
        thickness on the base circle and width = the face width; I = b h**3 / 12.

        Parameters
        ----------
        pair : SpurPair
            The gear pair (or a :class:`~gearfault.gears.mesh_line.MeshLine`): the pinion's base thickness, the
            face width, E and nu.

        Returns
        -------
        float
            K_theta [N m/rad]; inf for an uncracked tooth (``depth_ratio`` 0).
        """
        if self.depth_ratio == 0.0:
            return math.inf
        h = pair.base_thickness(1)
        inertia = pair.face_width_m * h**3 / 12.0
        return (
            pair.youngs_modulus_pa
            * inertia
            / (6.0 * (1.0 - pair.poisson_ratio**2) * h)
            / float(chondros_j(self.depth_ratio))
        )


@dataclass(frozen=True)
class MeshStiffnessCurve:
    """Mesh stiffness over one pinion revolution.

    Attributes
    ----------
    angle_rad : ndarray, shape (n,)
        Pinion angle on a uniform grid over [0, 2 pi) [rad].
    stiffness_n_m : ndarray, shape (n,)
        Mesh stiffness k_m [N/m].
    n_in_contact : ndarray of int, shape (n,)
        Number of tooth pairs in contact.
    cracked_in_contact : ndarray of bool, shape (n,)
        Whether the cracked tooth is in contact.
    mesh_period_rad : float
        Angular pitch of the pinion, 2 pi / Z_1 [rad].
    """

    angle_rad: FloatArray
    stiffness_n_m: FloatArray
    n_in_contact: np.ndarray
    cracked_in_contact: np.ndarray
    mesh_period_rad: float

    def fourier(self, n_harmonics: int) -> FourierStiffness:
        """Fourier series of the stiffness over one *mesh* period (first period of the curve).

        Only meaningful for a curve that is periodic with the mesh period (no crack).

        Parameters
        ----------
        n_harmonics : int
            Number of mesh harmonics to keep, from 1 to (points per mesh period) // 2 - 1.

        Returns
        -------
        FourierStiffness
            Mean and cosine and sine amplitudes of the first ``n_harmonics`` harmonics [N/m].

        Raises
        ------
        InputError
            If ``n_harmonics`` is below 1 or above what the grid resolves.
        """
        n_harmonics = require_int(n_harmonics, "n_harmonics", minimum=1)
        per = self.angle_rad.size // int(round(2 * math.pi / self.mesh_period_rad))
        k = self.stiffness_n_m[:per]
        if n_harmonics > per // 2 - 1:
            raise InputError(f"n_harmonics = {n_harmonics}: at most {per // 2 - 1} at this resolution")
        c = np.fft.rfft(k) / per
        return FourierStiffness(
            mean_n_m=float(c[0].real),
            cos_n_m=2 * c[1 : n_harmonics + 1].real,
            sin_n_m=-2 * c[1 : n_harmonics + 1].imag,
            mesh_period_rad=self.mesh_period_rad,
        )


@dataclass(frozen=True)
class FourierStiffness:
    """``k(theta) = k0 + sum_n a_n cos(n w theta) + b_n sin(n w theta)``, w = 2 pi / mesh period.

    Returned by :meth:`MeshStiffnessCurve.fourier`; calling it with pinion angles [rad] evaluates the series
    [N/m].

    Attributes
    ----------
    mean_n_m : float
        Mean stiffness k0 [N/m].
    cos_n_m : ndarray, shape (n_harmonics,)
        Cosine amplitudes a_1..a_n [N/m].
    sin_n_m : ndarray, shape (n_harmonics,)
        Sine amplitudes b_1..b_n [N/m].
    mesh_period_rad : float
        The mesh period in pinion angle, 2 pi / Z_1 [rad].
    """

    mean_n_m: float
    cos_n_m: FloatArray
    sin_n_m: FloatArray
    mesh_period_rad: float

    def __call__(self, angle_rad: FloatArray | float) -> FloatArray:
        """Evaluate at pinion angles (rad).

        Parameters
        ----------
        angle_rad : float or ndarray
            Pinion angle(s) theta [rad].

        Returns
        -------
        ndarray
            k(theta) [N/m], with the shape of ``angle_rad``.
        """
        th = np.asarray(angle_rad, dtype=float)[..., None]
        n = np.arange(1, self.cos_n_m.size + 1)
        w = 2 * math.pi / self.mesh_period_rad
        return self.mean_n_m + np.sum(self.cos_n_m * np.cos(n * w * th) + self.sin_n_m * np.sin(n * w * th), axis=-1)


def pair_stiffness(pair: SpurPair | Any, s_m: FloatArray, *, crack_spring_n_m_rad: float = math.inf) -> FloatArray:
    """Stiffness of one tooth pair in contact at position ``s_m`` on T1T2 (N/m), eqs 3.32-3.35.

    ``1/k = 1/(k_1(r_1) f) + 1/(k_2(r_2) f) + 1/(k_h f)`` (+ the crack compliance on the pinion tooth).
    The contact radii are those of an external pair, ``r_1 = hypot(r_b1, s)`` and ``r_2 = hypot(r_b2, T1T2 - s)``.

    Parameters
    ----------
    pair : SpurPair or MeshLine
        The gear pair, or any object with the same interface.
    s_m : ndarray
        Contact position(s) on T1T2, from T1 [m].
    crack_spring_n_m_rad : float
        Crack rotational spring K_theta of the pinion tooth [N m/rad] (see
        :meth:`ToothCrack.rotational_spring_n_m_rad`); inf, the default, for no crack.

    Returns
    -------
    ndarray
        Pair stiffness k [N/m], of the shape of ``s_m``.
    """
    s = np.asarray(s_m, dtype=float)
    f = pair.face_width_m
    r1 = np.hypot(pair.base_radius(1), s)
    r2 = np.hypot(pair.base_radius(2), pair.line_of_action_m - s)
    k1 = f * tooth_stiffness_per_width(
        r1,
        n_teeth=pair.n_teeth_pinion,
        pitch_radius_m=pair.pitch_radius(1),
        module_m=pair.module_m,
        profile_shift=pair.profile_shift_pinion,
    )
    k2 = f * tooth_stiffness_per_width(
        r2,
        n_teeth=pair.n_teeth_gear,
        pitch_radius_m=pair.pitch_radius(2),
        module_m=pair.module_m,
        profile_shift=pair.profile_shift_gear,
    )
    kh = f * hertz_stiffness_per_width(pair.youngs_modulus_pa, pair.poisson_ratio)
    compliance = 1.0 / k1 + 1.0 / k2 + 1.0 / kh
    if math.isfinite(crack_spring_n_m_rad):
        d = r1 - pair.root_radius(1)
        cos_a = pair.base_radius(1) / r1
        compliance = compliance + d**2 * cos_a**2 / crack_spring_n_m_rad
    return 1.0 / compliance


def contact_positions(pair: SpurPair | Any, angle_rad: FloatArray) -> FloatArray:
    """Position on T1T2 of every pinion tooth at the given pinion angles, shape (n_teeth, n) (m).

    Tooth k enters contact at pinion angle 2 pi k / Z_1; a position outside
    [contact_start, contact_end] means the tooth is not in contact.

    Parameters
    ----------
    pair : SpurPair or MeshLine
        The gear pair, pinion driving.
    angle_rad : ndarray, shape (n,)
        Pinion angles [rad].

    Returns
    -------
    ndarray, shape (Z_1, n)
        ``contact_start + r_b1 ((theta - 2 pi k / Z_1) mod 2 pi)``: tooth k's position along T1T2 [m].
    """
    z = pair.n_teeth_pinion
    th = np.asarray(angle_rad, dtype=float)
    k = np.arange(z)[:, None]
    rel = np.mod(th[None, :] - 2 * math.pi * k / z, 2 * math.pi)
    return pair.contact_start_m + pair.base_radius(1) * rel


def mesh_stiffness_curve(
    pair: SpurPair | Any, *, points_per_mesh: int = 256, crack: ToothCrack | None = None
) -> MeshStiffnessCurve:
    """Mesh stiffness over one pinion revolution, summing the pairs in contact.

    Parameters
    ----------
    pair : SpurPair
        The gear pair (pinion driving).
    points_per_mesh : int
        Grid points per mesh period (angular pitch), >= 16.
    crack : ToothCrack, optional
        A root crack on one pinion tooth.

    Returns
    -------
    MeshStiffnessCurve
        The stiffness [N/m] on ``Z_1 * points_per_mesh`` pinion angles, with the pairs in contact and where the
        cracked tooth meshes.

    Raises
    ------
    InputError
        If ``points_per_mesh`` is not an integer >= 16, or the crack's tooth is not below Z_1.

    Examples
    --------
    >>> from gearfault.gears.spur_pair import parey_2006_pair
    >>> c = mesh_stiffness_curve(parey_2006_pair())
    >>> round(float(c.stiffness_n_m.min()) / 1e8, 2), round(float(c.stiffness_n_m.max()) / 1e8, 2)
    (1.78, 3.19)
    """
    points_per_mesh = require_int(points_per_mesh, "points_per_mesh", minimum=16)
    z = pair.n_teeth_pinion
    if crack is not None and crack.tooth >= z:
        raise InputError(f"crack tooth = {crack.tooth}: must be below the pinion tooth count {z}")
    n = z * points_per_mesh
    theta = np.arange(n) * (2 * math.pi / n)
    s = contact_positions(pair, theta)
    active = (s >= pair.contact_start_m - 1e-15) & (s < pair.contact_end_m)
    k = np.zeros_like(s)
    k[active] = pair_stiffness(pair, s[active])
    cracked = np.zeros(n, dtype=bool)
    if crack is not None and crack.depth_ratio > 0:
        spring = crack.rotational_spring_n_m_rad(pair)
        row = active[crack.tooth]
        k[crack.tooth, row] = pair_stiffness(pair, s[crack.tooth, row], crack_spring_n_m_rad=spring)
        cracked = row
    return MeshStiffnessCurve(
        angle_rad=theta,
        stiffness_n_m=k.sum(axis=0),
        n_in_contact=active.sum(axis=0).astype(np.int8),
        cracked_in_contact=cracked,
        mesh_period_rad=2 * math.pi / z,
    )
