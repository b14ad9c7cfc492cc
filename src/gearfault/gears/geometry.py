"""Involute helper functions shared by the gear-set and mesh models.

All lengths in metres, angles in radians.
"""

from __future__ import annotations

import math

from gearfault.core.errors import InputError


def involute(angle_rad: float) -> float:
    """Involute function ``inv(a) = tan(a) - a``.

    Parameters
    ----------
    angle_rad : float
        Pressure angle ``a`` [rad].

    Returns
    -------
    float
        ``inv(a)`` [rad].
    """
    return math.tan(angle_rad) - angle_rad


def inverse_involute(value: float, *, tol: float = 1e-15) -> float:
    """Angle ``a`` in (0, pi/2) with ``inv(a) = value`` (Newton iteration).

    Parameters
    ----------
    value : float
        Value of the involute function [rad], > 0.
    tol : float
        Absolute tolerance on the Newton step [rad]; at most 60 iterations are made.

    Returns
    -------
    float
        The angle ``a`` [rad], kept within [1e-12, pi/2 - 1e-9].

    Raises
    ------
    InputError
        If ``value`` is not > 0.
    """
    if not value > 0.0:
        raise InputError(f"involute value = {value}: must be > 0")
    # Cheng's approximation as a starting point, then Newton on tan(a) - a - value.
    angle = (3.0 * value) ** (1.0 / 3.0)
    for _ in range(60):
        f = math.tan(angle) - angle - value
        df = math.tan(angle) ** 2
        step = f / df
        angle -= step
        angle = min(max(angle, 1e-12), math.pi / 2 - 1e-9)
        if abs(step) < tol:
            break
    return angle


def roll_length(tip_radius_m: float, base_radius_m: float) -> float:
    """Length of the line of action from the base tangent point to the tip circle, ``sqrt(r_a**2 - r_b**2)``.

    Parameters
    ----------
    tip_radius_m : float
        Tip (addendum) radius r_a; for an internal gear its inner radius [m].
    base_radius_m : float
        Base radius r_b [m].

    Returns
    -------
    float
        The roll length [m].

    Raises
    ------
    InputError
        If the tip radius is below the base radius.
    """
    if tip_radius_m < base_radius_m:
        raise InputError(
            f"tip radius = {tip_radius_m * 1e3:.4f} mm is below the base radius "
            f"{base_radius_m * 1e3:.4f} mm: a tip circle must lie outside the base circle"
        )
    return math.sqrt(tip_radius_m**2 - base_radius_m**2)


def base_pitch(base_radius_m: float, n_teeth: int) -> float:
    """Base pitch ``2 pi r_b / Z``: the distance between successive flanks along the line of action.

    Parameters
    ----------
    base_radius_m : float
        Base radius r_b [m].
    n_teeth : int
        Tooth count Z.

    Returns
    -------
    float
        Base pitch [m].
    """
    return 2.0 * math.pi * base_radius_m / n_teeth


def thickness_at_radius(base_thickness_m: float, base_radius_m: float, radius_m: float) -> float:
    """Circular tooth thickness at ``radius_m`` from the thickness on the base circle.

    ``s(r) = r (s_b / r_b - 2 inv(alpha_r))`` with ``cos alpha_r = r_b / r``.

    Parameters
    ----------
    base_thickness_m : float
        Circular thickness s_b on the base circle [m].
    base_radius_m : float
        Base radius r_b [m].
    radius_m : float
        Radius r at which the thickness is wanted [m], >= r_b.

    Returns
    -------
    float
        Circular thickness s(r) [m]; negative beyond the radius where the tooth comes to a point.
    """
    alpha_r = math.acos(base_radius_m / radius_m)
    return radius_m * (base_thickness_m / base_radius_m - 2.0 * involute(alpha_r))


def base_thickness_from_pitch(pitch_thickness_m: float, pitch_radius_m: float, pressure_angle_rad: float) -> float:
    """Tooth thickness on the base circle from the thickness on a pitch circle.

    ``s_b = r_b (s / R + 2 inv(a))`` with ``r_b = R cos a``: the inverse of :func:`thickness_at_radius`.

    Parameters
    ----------
    pitch_thickness_m : float
        Circular thickness s on the pitch circle [m].
    pitch_radius_m : float
        Radius R of that pitch circle [m].
    pressure_angle_rad : float
        Pressure angle a on that pitch circle [rad].

    Returns
    -------
    float
        Circular thickness s_b on the base circle [m].
    """
    base_radius = pitch_radius_m * math.cos(pressure_angle_rad)
    return base_radius * (pitch_thickness_m / pitch_radius_m + 2.0 * involute(pressure_angle_rad))
