"""Fault localisation from the AR(infinity) distance and the planetary kinematics (thesis section 7.2).

A local tooth fault changes the model only around its contacts, so d(tau) between the healthy and the
faulty model peaks at the contact instants. Their rate, in contacts per carrier revolution (ring fixed):

============================  ==========================  ===========================
candidate                     contacts per carrier rev    23/24/73
============================  ==========================  ===========================
planet tooth, ring side       Z_r / Z_p                   3.042
planet tooth, ring + sun      2 Z_r / Z_p (alternating)   6.083
sun tooth                     N Z_r / Z_s                 9.522
ring tooth (planet passes)    N                           3
============================  ==========================  ===========================

Within one carrier revolution a planet fault (3.04) and a ring fault (3) cannot be told apart by rate:
the resolution of a one-revolution record is one cycle per revolution. Over a K-revolution (hunting
period) record they differ by K (Z_r/Z_p - N) cycles, 73 against 72 for K = 24, which the long-average
model resolves; McFadden planet separation adds a second, independent witness (one planet stands out for
a planet fault, none for a ring fault). :func:`localize` scores each candidate by the share of the
distance's periodic energy at its rate and says which evidence decided.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int

CANDIDATES = ("planet", "sun", "ring", "none")


@dataclass(frozen=True)
class Localization:
    """Result of :func:`localize`.

    Attributes
    ----------
    component : str
        "planet", "sun", "ring" or "none".
    confidence : float
        In [0, 1]: the winner's share of the candidates' evidence, times the detection strength.
    evidence : dict
        Per candidate, the share of the distance's periodic energy near its contact rates (one revolution),
        and, where given, the long-record share and the planet-separation contrast.
    decided_by : str
        Which evidence separated the winner from the runner-up.
    peak_rate_per_rev : float
        The dominant periodicity of d(tau), cycles per carrier revolution.
    detection : float
        Peak-to-median ratio of d(tau) less 1 (0 for a flat distance).
    """

    component: str
    confidence: float
    evidence: dict[str, dict[str, float]] = field(default_factory=dict)
    decided_by: str = ""
    peak_rate_per_rev: float = float("nan")
    detection: float = 0.0


def contact_rates(
    *, n_teeth_sun: int, n_teeth_planet: int, n_teeth_ring: int, n_planets: int
) -> dict[str, tuple[float, ...]]:
    """Contacts per carrier revolution of each candidate fault (ring fixed); the planet has its ring-side
    rate and the combined ring + sun rate."""
    zs = require_int(n_teeth_sun, "n_teeth_sun", minimum=1)
    zp = require_int(n_teeth_planet, "n_teeth_planet", minimum=1)
    zr = require_int(n_teeth_ring, "n_teeth_ring", minimum=1)
    n = require_int(n_planets, "n_planets", minimum=1)
    return {"planet": (zr / zp, 2 * zr / zp), "sun": (n * zr / zs,), "ring": (float(n),)}


def _band_share(
    d: FloatArray, revs: float, rates: dict[str, tuple[float, ...]], half_width: float
) -> tuple[dict[str, float], float]:
    """Share of the (mean-removed, Hann-windowed) spectral energy of d near each candidate's rates and
    their first harmonics, and the dominant rate (cycles per revolution)."""
    x = np.nan_to_num(d - np.nanmean(d))
    w = np.hanning(x.size)
    nfft = 1 << int(np.ceil(np.log2(max(16 * x.size, 1024))))
    spec = np.abs(np.fft.rfft(x * w, n=nfft)) ** 2
    cyc = np.fft.rfftfreq(nfft, d=1.0 / x.size) / revs  # cycles per carrier revolution
    total = float(np.sum(spec[cyc > 0.5])) or 1.0
    share = {}
    for name, rs in rates.items():
        mask = np.zeros(cyc.size, dtype=bool)
        for r in rs:
            for h in (1, 2):
                mask |= np.abs(cyc - h * r) <= half_width
        share[name] = float(np.sum(spec[mask]) / total)
    peak = float(cyc[np.argmax(np.where(cyc > 0.5, spec, 0))])
    return share, peak


def localize(
    distance: FloatArray,
    *,
    n_teeth_sun: int,
    n_teeth_planet: int,
    n_teeth_ring: int,
    n_planets: int,
    revolutions: float = 1.0,
    long_distance: FloatArray | None = None,
    long_revolutions: float | None = None,
    planet_contrast: float | None = None,
    detection_threshold: float = 0.5,
) -> Localization:
    """Which component a distance d(tau) points at.

    Parameters
    ----------
    distance : ndarray
        d(tau) over ``revolutions`` carrier revolutions (the thesis: one).
    n_teeth_sun, n_teeth_planet, n_teeth_ring, n_planets : int
    long_distance, long_revolutions : optional
        d(tau) over a K-revolution (hunting-period) record; separates planet from ring.
    planet_contrast : float, optional
        Largest planet-separated residual energy over the median of the planets' (> 2: one planet stands
        out); a second witness for planet against ring.
    detection_threshold : float
        Peak-to-median ratio less 1 (of the stronger of the two distances) below which the answer is "none".
        The default 0.5 is not calibrated against a healthy population; a detection threshold at a set
        false-alarm probability needs the healthy-population study (issue 7).
    """
    d = np.asarray(distance, dtype=float)
    if d.ndim != 1 or np.sum(np.isfinite(d)) < 16:
        raise InputError(f"distance has shape {d.shape} with {int(np.sum(np.isfinite(d)))} finite values; need 16+")
    rates = contact_rates(
        n_teeth_sun=n_teeth_sun, n_teeth_planet=n_teeth_planet, n_teeth_ring=n_teeth_ring, n_planets=n_planets
    )

    def strength(x: FloatArray) -> float:
        med = float(np.nanmedian(x))
        return float(np.nanmax(x) / med - 1.0) if med > 0 else 0.0

    share1, peak = _band_share(d, revolutions, rates, half_width=0.6 / revolutions)
    evidence: dict[str, dict[str, float]] = {k: {"one_revolution_share": v} for k, v in share1.items()}
    detection = strength(d)
    long_share = None
    if long_distance is not None and long_revolutions:
        dl = np.asarray(long_distance, dtype=float)
        k = float(long_revolutions)
        long_share, peak_long = _band_share(dl, k, rates, half_width=0.4 / k)
        for name, v in long_share.items():
            evidence[name]["long_record_share"] = v
        detection = max(detection, strength(dl))
        if strength(dl) > strength(d):
            peak = peak_long
    evidence["none"] = {"detection": detection}
    if planet_contrast is not None:
        evidence["planet"]["planet_separation_contrast"] = float(planet_contrast)
    if detection < detection_threshold:
        return Localization(
            "none",
            float(np.clip(1 - detection / detection_threshold, 0, 1)),
            evidence,
            "no distance peak above the detection threshold",
            peak,
            detection,
        )
    score = dict(long_share if long_share is not None else share1)
    reasons = []
    if long_share is not None:
        reasons.append(
            f"the {long_revolutions:g}-revolution distance's periodicity (planet {long_share['planet']:.2f}, "
            f"ring {long_share['ring']:.2f}, sun {long_share['sun']:.2f})"
        )
    else:
        reasons.append("the rate of the distance peaks within one revolution")
    if planet_contrast is not None and np.isfinite(planet_contrast):
        if planet_contrast > 2.0:
            score["planet"] += 0.25
            reasons.append(f"planet separation (one planet {planet_contrast:.1f}x the median)")
        else:
            reasons.append(f"planet separation (no planet stands out, {planet_contrast:.1f}x)")
    ranked = sorted(score, key=score.get, reverse=True)
    top = ranked[0]
    ambiguous = long_share is None and set(ranked[:2]) == {"planet", "ring"} and planet_contrast is None
    if ambiguous:
        reasons = ["the one-revolution rate only: planet and ring are not separable without a long record"]
    total = sum(score.values()) or 1.0
    confidence = float(np.clip(score[top] / total * min(detection / detection_threshold, 1.0), 0, 1))
    if ambiguous:
        confidence *= 0.5
    return Localization(top, confidence, evidence, "; ".join(reasons), peak, detection)
