"""Time-varying mesh stiffness of a spur pair: Kuang & Yang tooth stiffness, Hertz contact,
series combination of the pairs in contact, and local tooth faults (thesis section 3.2.1.2-3.2.1.4).

Units: the Kuang & Yang fit (eqs 3.27-3.31) gives a stiffness per unit face
width in N/(mm um) = 1e9 N/m**2 (the thesis's "N/(um/mm)" is garbled). Here every
stiffness per unit width is in N/m**2 and every stiffness in N/m.

The crack follows Chondros's cracked-beam spring (eqs 3.46/3.47), with the
tooth compliance of eq 3.48 corrected to ``1/k_C = 1/k_H + d**2 cos**2(a_r)/K_theta``
(the printed ``K_theta / d**2 cos a`` lacks the square and is ambiguous;
docs/ERRATA.md E-DY-12). ``a_r`` is the load angle at the contact radius and
``d = r - r_root``.

The other local faults act on the contact of the faulty tooth (:data:`ToothFault`):

- :class:`SurfaceDamage` takes a part of the face width out of contact over a band of the profile: pitting, or a
  chip at the tip. The pair's stiffness there is that of the remaining width (Hertz, bending and shear scale with
  the loaded width), the area-loss model of Liang, Zuo & Pandey (2014) for pits and of Chen & Shao for a chip;
- :class:`MissingTooth` carries no load at all: the mesh loses that pair for its whole engagement.

An internal gear's tooth (the ring) is given the Kuang & Yang fit of an external tooth with its load position
mirrored about the pitch circle, ``r' = 2 R - r`` (its tip points inwards).
"""

from __future__ import annotations

import math
from dataclasses import dataclass
from typing import Any

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_non_negative, require_positive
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


@dataclass(frozen=True, slots=True)
class SurfaceDamage:
    """Part of one tooth's face width out of contact over a band of its profile: pitting, or a chipped tip.

    Parameters
    ----------
    width_m : float
        Face width out of contact [m]: the pitted width along the face, or the width of the chip; at most the
        face width.
    radius_from_m : float
        Inner end of the damaged band of the tooth's profile, as a radius on that gear [m].
    radius_to_m : float
        Outer end of the band [m] (``> radius_from_m``); the tip radius for a chip.
    tooth : int
        Index of the damaged tooth.

    Raises
    ------
    InputError
        If a length is not positive, the band is empty or ``tooth`` is negative.
    """

    width_m: float
    radius_from_m: float
    radius_to_m: float
    tooth: int = 0

    def __post_init__(self) -> None:
        require_positive(self.width_m, "damage width_m")
        require_positive(self.radius_from_m, "damage radius_from_m")
        if not require_positive(self.radius_to_m, "damage radius_to_m") > self.radius_from_m:
            raise InputError(
                f"damage radius_to_m = {self.radius_to_m * 1e3:.4g} mm: must exceed radius_from_m = "
                f"{self.radius_from_m * 1e3:.4g} mm (the band of the profile that is damaged)"
            )
        require_int(self.tooth, "damage tooth", minimum=0)


@dataclass(frozen=True, slots=True)
class MissingTooth:
    """A tooth that is not there (broken off or ground away): its pair carries no load during its engagement.

    Parameters
    ----------
    tooth : int
        Index of the missing tooth.

    Raises
    ------
    InputError
        If ``tooth`` is negative.
    """

    tooth: int = 0

    def __post_init__(self) -> None:
        require_int(self.tooth, "missing tooth", minimum=0)


#: A local fault on one tooth: a root crack, surface damage (pitting, chipping) or a missing tooth.
ToothFault = ToothCrack | SurfaceDamage | MissingTooth


def faulty_pair_stiffness(pair: SpurPair | Any, s_m: FloatArray, fault: ToothFault, *, gear: int = 1) -> FloatArray:
    """Stiffness of the tooth pair that holds the faulty tooth, in contact at position ``s_m`` on T1T2.

    Parameters
    ----------
    pair : SpurPair or MeshLine
        The gear pair, or any object with the same interface.
    s_m : ndarray
        Contact position(s) on T1T2, from T1 [m].
    fault : ToothCrack, SurfaceDamage or MissingTooth
        The fault of the tooth.
    gear : {1, 2}
        The gear that carries the faulty tooth. A root crack is modelled on gear 1 (an external tooth) only.

    Returns
    -------
    ndarray
        Pair stiffness [N/m], of the shape of ``s_m``.

    Raises
    ------
    InputError
        If ``gear`` is not 1 or 2, a crack is put on gear 2, or surface damage is wider than the face.
    """
    if gear not in (1, 2):
        raise InputError(f"gear = {gear!r}: must be 1 (the pinion) or 2")
    s = np.asarray(s_m, dtype=float)
    if isinstance(fault, MissingTooth):
        return np.zeros_like(s)
    if isinstance(fault, ToothCrack):
        if gear != 1:
            raise InputError("a root crack is modelled on an external tooth (gear 1 of the pair) only")
        return pair_stiffness(pair, s, crack_spring_n_m_rad=fault.rotational_spring_n_m_rad(pair))
    if fault.width_m > pair.face_width_m:
        raise InputError(
            f"damage width_m = {fault.width_m * 1e3:.4g} mm: wider than the face ({pair.face_width_m * 1e3:.4g} mm)"
        )
    r = pair.contact_radii(s)[gear - 1]
    loaded = np.where(
        (r >= fault.radius_from_m) & (r <= fault.radius_to_m), 1.0 - fault.width_m / pair.face_width_m, 1.0
    )
    return loaded * pair_stiffness(pair, s)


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
    faulty_in_contact : ndarray of bool, shape (n,)
        Whether the faulty tooth is in contact.
    mesh_period_rad : float
        Angular pitch of the pinion, 2 pi / Z_1 [rad].
    """

    angle_rad: FloatArray
    stiffness_n_m: FloatArray
    n_in_contact: np.ndarray
    faulty_in_contact: np.ndarray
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
    For an external pair the contact radii are ``r_1 = hypot(r_b1, s)`` and ``r_2 = hypot(r_b2, T1T2 - s)``; an
    internal gear 2 is loaded at ``r_2 = hypot(r_b2, s + T1T2)``, mirrored about its pitch circle for the fit.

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
    if getattr(pair, "internal_gear", False):
        # the ring tooth: the external-tooth fit at the load position mirrored about its pitch circle
        r2 = 2 * pair.pitch_radius(2) - np.hypot(pair.base_radius(2), s + pair.line_of_action_m)
    else:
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
    pair: SpurPair | Any, *, points_per_mesh: int = 256, fault: ToothFault | None = None
) -> MeshStiffnessCurve:
    """Mesh stiffness over one pinion revolution, summing the pairs in contact.

    Parameters
    ----------
    pair : SpurPair
        The gear pair (pinion driving).
    points_per_mesh : int
        Grid points per mesh period (angular pitch), >= 16.
    fault : ToothCrack, SurfaceDamage or MissingTooth, optional
        A local fault on one pinion tooth.

    Returns
    -------
    MeshStiffnessCurve
        The stiffness [N/m] on ``Z_1 * points_per_mesh`` pinion angles, with the pairs in contact and where the
        faulty tooth meshes.

    Raises
    ------
    InputError
        If ``points_per_mesh`` is not an integer >= 16, or the faulty tooth is not below Z_1.

    Examples
    --------
    >>> from gearfault.gears.spur_pair import parey_2006_pair
    >>> c = mesh_stiffness_curve(parey_2006_pair())
    >>> round(float(c.stiffness_n_m.min()) / 1e8, 2), round(float(c.stiffness_n_m.max()) / 1e8, 2)
    (1.78, 3.19)
    """
    points_per_mesh = require_int(points_per_mesh, "points_per_mesh", minimum=16)
    z = pair.n_teeth_pinion
    if fault is not None and fault.tooth >= z:
        raise InputError(f"faulty tooth = {fault.tooth}: must be below the pinion tooth count {z}")
    n = z * points_per_mesh
    theta = np.arange(n) * (2 * math.pi / n)
    s = contact_positions(pair, theta)
    active = (s >= pair.contact_start_m - 1e-15) & (s < pair.contact_end_m)
    k = np.zeros_like(s)
    k[active] = pair_stiffness(pair, s[active])
    faulty = np.zeros(n, dtype=bool)
    if fault is not None and not (isinstance(fault, ToothCrack) and fault.depth_ratio == 0):
        row = active[fault.tooth]
        k[fault.tooth, row] = faulty_pair_stiffness(pair, s[fault.tooth, row], fault)
        faulty = row
    return MeshStiffnessCurve(
        angle_rad=theta,
        stiffness_n_m=k.sum(axis=0),
        n_in_contact=active.sum(axis=0).astype(np.int8),
        faulty_in_contact=faulty,
        mesh_period_rad=2 * math.pi / z,
    )
