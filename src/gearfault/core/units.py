"""Unit conversions. Everything inside gearfault is SI; these are used at the edges."""

from __future__ import annotations

import math


def deg_to_rad(angle_deg: float) -> float:
    """Degrees to radians."""
    return angle_deg * math.pi / 180.0


def rad_to_deg(angle_rad: float) -> float:
    """Radians to degrees."""
    return angle_rad * 180.0 / math.pi


def rpm_to_hz(speed_rpm: float) -> float:
    """Revolutions per minute to revolutions per second (Hz)."""
    return speed_rpm / 60.0


def mm_to_m(length_mm: float) -> float:
    """Millimetres to metres."""
    return length_mm * 1e-3
