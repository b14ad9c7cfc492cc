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
from gearfault.signals import SynchronousAverage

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


@dataclass(frozen=True)
class WitnessEnergies:
    """Residual energies of the separated averages that :func:`localize` reads as witnesses."""

    planet_residual_energy: FloatArray
    sun_residual_energy: float
    one_rev_difference_energy: float

    @property
    def planet_contrast(self) -> float:
        """Largest planet residual energy over the median planet's (1-2 healthy)."""
        med = float(np.median(self.planet_residual_energy))
        return float(np.max(self.planet_residual_energy) / med) if med > 0 else float("nan")

    def ratios(self, reference: WitnessEnergies) -> dict[str, float]:
        """The witnesses against a healthy reference: planet contrast, sun and synchronous energy ratios."""

        def ratio(a: float, b: float) -> float:
            return a / b if b > 0 else float("nan")

        return {
            "planet": self.planet_contrast,
            "sun": ratio(self.sun_residual_energy, reference.sun_residual_energy),
            "ring": ratio(self.one_rev_difference_energy, reference.one_rev_difference_energy),
        }


def witness_energies(
    planet_residuals: FloatArray,
    sun_residual: FloatArray,
    one_rev: SynchronousAverage,
    *,
    n_teeth_ring: int,
    n_planets: int,
) -> WitnessEnergies:
    """Energies of the planet residuals (one per planet), the sun residual, and the one-revolution TSA's
    difference signal (mesh harmonics k Z_r with +-N carrier orders removed)."""
    return WitnessEnergies(
        planet_residual_energy=np.sum(np.asarray(planet_residuals, dtype=float) ** 2, axis=1),
        sun_residual_energy=float(np.mean(np.asarray(sun_residual, dtype=float) ** 2)),
        one_rev_difference_energy=float(
            np.mean(one_rev.difference(mesh_order=float(n_teeth_ring), n_sidebands=n_planets) ** 2)
        ),
    )


#: A separated average "stands out" when its residual energy is this many times the healthy reference's.
WITNESS_RATIO = 2.0
#: Sun-order sideband lines risen this many dB more than the carrier-only lines count for the sun.
SIDEBAND_SUN_EXCESS_DB = 3.0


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
    sun_contrast: float | None = None,
    synchronous_contrast: float | None = None,
    sideband_sun_excess_db: float | None = None,
    detection_threshold: float = 0.5,
    detected: bool | None = None,
) -> Localization:
    """Which component a distance d(tau) points at.

    The kinematic evidence is the share of d's periodic energy at each candidate's contact rate (one
    revolution, and the hunting-period record if given). Three witnesses from the separated averages can
    decide where the rates cannot (planet against ring within one revolution): the fault's component is
    the planet if one planet's separated average stands out from the others by :data:`WITNESS_RATIO`
    (a sun or ring fault reaches every planet alike), else the sun or the ring, whichever average stands
    out more against the healthy reference, if it does by :data:`WITNESS_RATIO`. The sideband table adds a vote for the sun when the sun-order lines rose more
    than the carrier-only lines (the thesis's conclusion: combine the spectra with the models).

    Parameters
    ----------
    distance : ndarray
        d(tau) over ``revolutions`` carrier revolutions (the thesis: one).
    n_teeth_sun, n_teeth_planet, n_teeth_ring, n_planets : int
    revolutions : float
        Carrier revolutions ``distance`` spans.
    long_distance, long_revolutions : optional
        d(tau) over a K-revolution (hunting-period) record; separates planet from ring by rate.
    planet_contrast : float, optional
        Largest planet-separated residual energy over the median of the planets' (McFadden); 1-2 healthy.
    sun_contrast : float, optional
        Sun-separated residual energy over the healthy reference's.
    synchronous_contrast : float, optional
        Energy of the one-revolution carrier TSA's difference signal (mesh lines removed) over the healthy
        reference's: a ring fault is carrier-synchronous and survives it in full, a planet or sun fault
        mostly averages out.
    sideband_sun_excess_db : float, optional
        Median change of the sun-order sideband lines less that of the carrier-only lines (dB).
    detection_threshold : float
        Peak-to-median ratio less 1 of d below which the answer is "none", when ``detected`` is not given.
        The default 0.5 is not calibrated; pass ``detected`` from a threshold set on a healthy population at a
        chosen false-alarm probability (:func:`gearfault.diagnosis.threshold_at_pfa`, the detection study).
    detected : bool, optional
        The detection decision made elsewhere (calibrated); overrides ``detection_threshold``.
    """
    d = np.asarray(distance, dtype=float)
    if d.ndim != 1 or np.sum(np.isfinite(d)) < 16:
        raise InputError(f"distance has shape {d.shape} with {int(np.sum(np.isfinite(d)))} finite values; need 16+")
    revs = float(revolutions)
    if not revs > 0:
        raise InputError(f"revolutions = {revolutions}: must be positive")
    rates = contact_rates(
        n_teeth_sun=n_teeth_sun, n_teeth_planet=n_teeth_planet, n_teeth_ring=n_teeth_ring, n_planets=n_planets
    )

    def strength(x: FloatArray) -> float:
        med = float(np.nanmedian(x))
        return float(np.nanmax(x) / med - 1.0) if med > 0 else 0.0

    share1, peak = _band_share(d, revs, rates, half_width=0.6 / revs)
    key1 = "one_revolution_share" if revs == 1 else f"{revs:g}_revolution_share"
    evidence: dict[str, dict[str, float]] = {k: {key1: v} for k, v in share1.items()}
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
    witnesses = {
        "planet": planet_contrast,
        "sun": sun_contrast,
        "ring": synchronous_contrast,
    }
    labels = {
        "planet": "planet separation (largest planet over the median planet)",
        "sun": "sun separation (sun residual over the healthy one)",
        "ring": "one-revolution TSA (synchronous difference energy over the healthy one)",
    }
    for name, v in witnesses.items():
        if v is not None:
            evidence[name][f"{name}_witness_ratio"] = float(v)
    if sideband_sun_excess_db is not None:
        evidence["sun"]["sideband_sun_excess_db"] = float(sideband_sun_excess_db)
    is_detected = detection >= detection_threshold if detected is None else bool(detected)
    if not is_detected:
        why = (
            "no distance peak above the detection threshold"
            if detected is None
            else "not detected (calibrated threshold)"
        )
        conf = float(np.clip(1 - detection / detection_threshold, 0, 1)) if detected is None else 1.0
        return Localization("none", conf, evidence, why, peak, detection)
    score = dict(long_share if long_share is not None else share1)
    if long_share is not None:
        kinematic = (
            f"the {long_revolutions:g}-revolution distance's periodicity (planet {long_share['planet']:.2f}, "
            f"ring {long_share['ring']:.2f}, sun {long_share['sun']:.2f})"
        )
    elif revs == 1:
        kinematic = "the rate of the distance peaks within one revolution"
    else:
        kinematic = (
            f"the {revs:g}-revolution distance's periodicity (planet {share1['planet']:.2f}, "
            f"ring {share1['ring']:.2f}, sun {share1['sun']:.2f})"
        )
    kin_top = max(score, key=score.get)
    given = {k: float(v) for k, v in witnesses.items() if v is not None and np.isfinite(v)}
    reasons = []
    top = kin_top
    if given:
        # One planet standing out is a planet fault's alone: a sun or ring fault reaches every planet alike
        # (planet contrast 1.0-1.3 in the detection study at any severity), while any strong fault lifts the
        # sun and synchronous averages over the healthy ones (a missing planet tooth: 65x and 107x). So the
        # planet witness decides first; the sun and ring witnesses then compare with each other.
        if given.get("planet", 0.0) >= WITNESS_RATIO:
            w_top = "planet"
        else:
            rest = {k: v for k, v in given.items() if k != "planet"}
            w_top = max(rest, key=rest.get) if rest else "planet"
        if given.get(w_top, 0.0) >= WITNESS_RATIO:
            top = w_top
            others = ", ".join(f"{k} {v:.1f}x" for k, v in sorted(given.items(), key=lambda kv: -kv[1]) if k != w_top)
            reasons.append(f"{labels[w_top]} {given[w_top]:.1f}x" + (f" (then {others})" if others else ""))
            reasons.append(f"{kinematic} {'agrees' if kin_top == top else f'points at {kin_top}'}")
        else:
            reasons.append(f"{kinematic}; no separated average stands out ({max(given.values()):.1f}x at most)")
    else:
        reasons.append(kinematic)
    if sideband_sun_excess_db is not None and np.isfinite(sideband_sun_excess_db):
        if sideband_sun_excess_db >= SIDEBAND_SUN_EXCESS_DB and top != "sun" and not given:
            top = "sun"
            reasons.append(f"the sun-order sidebands rose {sideband_sun_excess_db:+.1f} dB more than the carrier lines")
        else:
            reasons.append(f"sun-order sidebands {sideband_sun_excess_db:+.1f} dB against the carrier lines")
    ranked = sorted(score, key=score.get, reverse=True)
    ambiguous = (
        long_share is None and revs == 1 and set(ranked[:2]) == {"planet", "ring"} and not given and top != "sun"
    )
    if ambiguous:
        reasons = ["the one-revolution rate only: planet and ring are not separable without a long record"]
    strength_factor = min(detection / detection_threshold, 1.0) if detected is None else 1.0
    if given and given.get(top, 0.0) >= WITNESS_RATIO:
        # the margin over the runner-up of the same kind: planet against 1 (no planet stands out), sun
        # against ring and ring against sun
        rest = sorted((v for k, v in given.items() if k not in (top, "planet")), reverse=True)
        runner = 1.0 if top == "planet" or not rest else rest[0]
        # how far the winner's witness stands above the runner-up's, on a log scale: 10x apart -> 1
        margin = float(np.clip(np.log10(given[top] / max(runner, 1.0)), 0.0, 1.0))
        confidence = float(np.clip((0.5 + 0.5 * margin) * strength_factor, 0, 1))
    else:
        total = sum(score.values()) or 1.0
        confidence = float(np.clip(score[top] / total * strength_factor, 0, 1))
    if ambiguous:
        confidence *= 0.5
    return Localization(top, confidence, evidence, "; ".join(reasons), peak, detection)
