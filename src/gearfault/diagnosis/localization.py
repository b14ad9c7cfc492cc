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
model resolves; McFadden planet separation adds a second, independent witness (the planets' separated
averages rise over their healthy ones for a planet fault, the one-revolution TSA's for a ring fault).
:func:`localize` scores each candidate by the share of the distance's periodic energy at its rate and says
which evidence decided.
"""

from __future__ import annotations

from collections.abc import Mapping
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
        In [0, 1] (:attr:`LocalizationDecision.confidence`): by rate, the winner's share of the candidates'
        evidence times the detection strength; by witness, from its margin over the runner-up.
    evidence : dict
        :meth:`LocalizationEvidence.as_dict`: per candidate, the share of the distance's periodic energy
        near its contact rates, and, where given, the long-record share and the witness ratios.
    decided_by : str
        What decided, in words (:func:`explain_location`).
    peak_rate_per_rev : float
        The dominant periodicity of d(tau), cycles per carrier revolution [1/rev].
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
    rate and the combined ring + sun rate.

    Parameters
    ----------
    n_teeth_sun, n_teeth_planet, n_teeth_ring : int
        Tooth counts Z_s, Z_p, Z_r, at least 1.
    n_planets : int
        Number of planets N, at least 1.

    Returns
    -------
    dict of str to tuple of float
        Rates [1/rev]: "planet" (Z_r / Z_p, 2 Z_r / Z_p), "sun" (N Z_r / Z_s,) and "ring" (N,).

    Raises
    ------
    InputError
        If a count is not an integer >= 1.
    """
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
    """Residual energies of the separated averages that :func:`localize` reads as witnesses.

    Attributes
    ----------
    planet_residual_energy : ndarray, shape (n_planets,)
        Sum of squares of each planet's separated residual [(signal unit)^2].
    sun_residual_energy : float
        Mean square of the sun's separated residual [(signal unit)^2].
    one_rev_difference_energy : float
        Mean square of the one-revolution TSA's difference signal [(signal unit)^2].
    """

    planet_residual_energy: FloatArray
    sun_residual_energy: float
    one_rev_difference_energy: float

    def ratios(self, reference: WitnessEnergies) -> dict[str, float]:
        """The witnesses against a healthy reference: the planets' rise, sun and synchronous energy ratios.

        Parameters
        ----------
        reference : WitnessEnergies
            The energies of the cell's healthy reference.

        Returns
        -------
        dict of str to float
            Keyed by :data:`WITNESSES` [-]: "planet" is the largest of each planet's energy over that planet's
            in the reference (a static load-share difference between planets, which the reference has too,
            cancels; a fault on one planet raises its own separated average, and on a gearbox whose structure
            carries the fault to the sensor whichever planet is near, every planet's: both count). "sun" and
            "ring" are the energies over the reference's. Each is NaN where the reference's energy is not
            positive (for the planets: any planet's, or a different number of planets).
        """

        def ratio(a: float, b: float) -> float:
            return a / b if b > 0 else float("nan")

        ref_planets = np.asarray(reference.planet_residual_energy, dtype=float)
        mine = np.asarray(self.planet_residual_energy, dtype=float)
        planet = (
            float(np.max(mine / ref_planets))
            if ref_planets.shape == mine.shape and ref_planets.size and np.all(ref_planets > 0)
            else float("nan")
        )
        return {
            "planet": planet,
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
    difference signal (mesh harmonics k Z_r with +-N carrier orders removed).

    Parameters
    ----------
    planet_residuals : ndarray, shape (n_planets, M)
        Each planet's separated residual (:meth:`~gearfault.signals.PlanetSeparatedAverages.planet_residuals`)
        [signal unit].
    sun_residual : ndarray
        The sun's separated residual [signal unit].
    one_rev : SynchronousAverage
        The one-revolution carrier TSA.
    n_teeth_ring : int
        Z_r, the mesh order of the carrier TSA.
    n_planets : int
        N, the carrier sidebands removed with the mesh harmonics.

    Returns
    -------
    WitnessEnergies
        The planets' sums of squares and the two mean squares.
    """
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
#: The witnesses, each named after the component it testifies for: "planet" is the largest planet-separated residual
#: energy, each taken relative to the same planet's in the healthy reference (a static load-share difference is not a
#: fault), "sun" the sun-separated residual energy over the healthy reference's, and "ring" the energy of the
#: one-revolution TSA's difference signal (carrier-synchronous: a ring fault survives it in full) over the healthy
#: reference's.
WITNESSES = ("planet", "sun", "ring")
_WITNESS_LABELS = {
    "planet": "planet separation (most raised planet residual over its healthy one)",
    "sun": "sun separation (sun residual over the healthy one)",
    "ring": "one-revolution TSA (synchronous difference energy over the healthy one)",
}


@dataclass(frozen=True)
class LocalizationEvidence:
    """What a distance d(tau) and the separated averages say about each candidate (:func:`localization_evidence`).

    Attributes
    ----------
    shares : dict
        Per candidate, the share of d's periodic energy near its contact rates over ``revolutions``.
    revolutions : float
        Carrier revolutions the distance spans.
    long_shares : dict, optional
        The same over the K-revolution (hunting-period) distance.
    long_revolutions : float, optional
        Carrier revolutions the long distance spans (K); None without one.
    witnesses : dict
        The witness ratios given (see :data:`WITNESSES`), NaN where undefined.
    sideband_sun_excess_db : float, optional
        Median change of the sun-order sideband lines less that of the carrier-only lines [dB].
    detection : float
        Peak-to-median ratio of d less 1 (the larger of the two records').
    peak_rate_per_rev : float
        The dominant periodicity of d, cycles per carrier revolution [1/rev] (of the long record when its
        peak stands out more).
    """

    shares: dict[str, float]
    revolutions: float
    long_shares: dict[str, float] | None
    long_revolutions: float | None
    witnesses: dict[str, float]
    sideband_sun_excess_db: float | None
    detection: float
    peak_rate_per_rev: float

    @property
    def share_key(self) -> str:
        """Key of the share in :meth:`as_dict`: ``"one_revolution_share"`` or ``"<K>_revolution_share"``."""
        return "one_revolution_share" if self.revolutions == 1 else f"{self.revolutions:g}_revolution_share"

    def as_dict(self) -> dict[str, dict[str, float]]:
        """Per candidate (and "none"), every number the decision reads.

        Returns
        -------
        dict of str to dict of str to float
            For "planet", "sun" and "ring": the share under :attr:`share_key`, ``"long_record_share"``
            with a long record and ``"<name>_witness_ratio"`` for each witness given; the sun also has
            ``"sideband_sun_excess_db"`` when given. "none" holds ``"detection"``.
        """
        out: dict[str, dict[str, float]] = {k: {self.share_key: v} for k, v in self.shares.items()}
        if self.long_shares is not None:
            for name, v in self.long_shares.items():
                out[name]["long_record_share"] = v
        out["none"] = {"detection": self.detection}
        for name, v in self.witnesses.items():
            out[name][f"{name}_witness_ratio"] = float(v)
        if self.sideband_sun_excess_db is not None:
            out["sun"]["sideband_sun_excess_db"] = float(self.sideband_sun_excess_db)
        return out


def localization_evidence(
    distance: FloatArray,
    *,
    n_teeth_sun: int,
    n_teeth_planet: int,
    n_teeth_ring: int,
    n_planets: int,
    revolutions: float = 1.0,
    long_distance: FloatArray | None = None,
    long_revolutions: float | None = None,
    witnesses: Mapping[str, float] | None = None,
    sideband_sun_excess_db: float | None = None,
) -> LocalizationEvidence:
    """The evidence for each candidate component in a distance d(tau) and the witnesses.

    The kinematic evidence is the share of d's periodic energy at each candidate's contact rate (one
    revolution, and the hunting-period record if given).

    Parameters
    ----------
    distance : ndarray
        d(tau) over ``revolutions`` carrier revolutions (the thesis: one), 1-D with 16 or more finite values.
    n_teeth_sun, n_teeth_planet, n_teeth_ring, n_planets : int
        The gear set, as for :func:`contact_rates`.
    revolutions : float
        Carrier revolutions ``distance`` spans.
    long_distance, long_revolutions : optional
        d(tau) over a K-revolution (hunting-period) record and K; separates planet from ring by rate. Used
        only when both are given.
    witnesses : mapping, optional
        Ratios of the separated averages, keyed by :data:`WITNESSES` (:meth:`WitnessEnergies.ratios`);
        None values are dropped.
    sideband_sun_excess_db : float, optional
        Median change of the sun-order sideband lines less that of the carrier-only lines [dB].

    Returns
    -------
    LocalizationEvidence
        The shares, witnesses, detection strength and dominant rate.

    Raises
    ------
    InputError
        If ``distance`` is not 1-D or has fewer than 16 finite values, ``revolutions`` is not positive, a
        witness name is unknown, or a tooth or planet count is invalid.
    """
    d = np.asarray(distance, dtype=float)
    if d.ndim != 1 or np.sum(np.isfinite(d)) < 16:
        raise InputError(f"distance has shape {d.shape} with {int(np.sum(np.isfinite(d)))} finite values; need 16+")
    revs = float(revolutions)
    if not revs > 0:
        raise InputError(f"revolutions = {revolutions}: must be positive")
    given = dict(witnesses or {})
    unknown = sorted(set(given) - set(WITNESSES))
    if unknown:
        raise InputError(f"witnesses {unknown}: the witnesses are {', '.join(WITNESSES)}")
    rates = contact_rates(
        n_teeth_sun=n_teeth_sun, n_teeth_planet=n_teeth_planet, n_teeth_ring=n_teeth_ring, n_planets=n_planets
    )

    def strength(x: FloatArray) -> float:
        med = float(np.nanmedian(x))
        return float(np.nanmax(x) / med - 1.0) if med > 0 else 0.0

    share1, peak = _band_share(d, revs, rates, half_width=0.6 / revs)
    detection = strength(d)
    long_share = None
    if long_distance is not None and long_revolutions:
        dl = np.asarray(long_distance, dtype=float)
        k = float(long_revolutions)
        long_share, peak_long = _band_share(dl, k, rates, half_width=0.4 / k)
        detection = max(detection, strength(dl))
        if strength(dl) > strength(d):
            peak = peak_long
    return LocalizationEvidence(
        shares=share1,
        revolutions=revs,
        long_shares=long_share,
        long_revolutions=float(long_revolutions) if long_share is not None else None,
        witnesses={k: float(v) for k, v in given.items() if v is not None},
        sideband_sun_excess_db=None if sideband_sun_excess_db is None else float(sideband_sun_excess_db),
        detection=detection,
        peak_rate_per_rev=peak,
    )


@dataclass(frozen=True)
class LocalizationDecision:
    """Which component the evidence points at, how sure, and which rule decided (:func:`decide_location`).

    Attributes
    ----------
    component : str
        The decided component, one of :data:`CANDIDATES`.
    confidence : float
        In [0, 1].
    rule : str
        "not detected", "witness" (a separated average stood out), "kinematics" (the distance's contact rates),
        "sidebands" (the sun-order lines) or "ambiguous" (planet and ring not separable by rate).
    kinematic_component : str
        Where the contact rates alone point.
    calibrated : bool
        Whether detection came from a calibrated decision made elsewhere rather than the peak-to-median rule.
    """

    component: str
    confidence: float
    rule: str
    kinematic_component: str
    calibrated: bool


def decide_location(
    evidence: LocalizationEvidence, *, detection_threshold: float = 0.5, detected: bool | None = None
) -> LocalizationDecision:
    """The component the evidence points at.

    Three witnesses from the separated averages decide where the rates cannot (planet against ring within one
    revolution): whichever of the planet, sun and ring averages rose most over the healthy reference's, if it rose by
    :data:`WITNESS_RATIO` or more. No witness goes first: a strong sun or ring fault also raises the planet-separated
    averages (a sun fault of severity 1.2 on the analytic rig, 3.4 times), and a planet fault the others, each less
    than its own. The sideband table adds a vote for the sun when the sun-order lines rose
    :data:`SIDEBAND_SUN_EXCESS_DB` or more above the carrier-only lines (the thesis's conclusion: combine the spectra
    with the models); it decides only when no finite witness is given.

    Without a long record, a one-revolution distance whose two strongest candidates are the planet and the
    ring is "ambiguous" (confidence halved), unless a witness is given or the sun won.

    Parameters
    ----------
    evidence : LocalizationEvidence
        From :func:`localization_evidence`.
    detection_threshold : float
        Peak-to-median ratio less 1 of d below which the answer is "none", when ``detected`` is not given.
        The default 0.5 is not calibrated; pass ``detected`` from a threshold set on a healthy population at a
        chosen false-alarm probability (:func:`gearfault.diagnosis.threshold_at_pfa`, the detection study).
    detected : bool, optional
        The detection decision made elsewhere (calibrated); overrides ``detection_threshold``.

    Returns
    -------
    LocalizationDecision
        The component, its confidence, the rule that decided and where the rates alone point.
    """
    ev = evidence
    calibrated = detected is not None
    is_detected = ev.detection >= detection_threshold if detected is None else bool(detected)
    score = dict(ev.long_shares if ev.long_shares is not None else ev.shares)
    kin_top = max(score, key=score.get)
    if not is_detected:
        conf = 1.0 if calibrated else float(np.clip(1 - ev.detection / detection_threshold, 0, 1))
        return LocalizationDecision("none", conf, "not detected", kin_top, calibrated)
    given = _finite_witnesses(ev)
    top, rule = kin_top, "kinematics"
    if given:
        w_top = _witness_top(given)
        if given.get(w_top, 0.0) >= WITNESS_RATIO:
            top, rule = w_top, "witness"
    sb = ev.sideband_sun_excess_db
    if sb is not None and np.isfinite(sb) and sb >= SIDEBAND_SUN_EXCESS_DB and top != "sun" and not given:
        top, rule = "sun", "sidebands"
    ranked = sorted(score, key=score.get, reverse=True)
    ambiguous = (
        ev.long_shares is None
        and ev.revolutions == 1
        and set(ranked[:2]) == {"planet", "ring"}
        and not given
        and top != "sun"
    )
    strength_factor = 1.0 if calibrated else min(ev.detection / detection_threshold, 1.0)
    if given and given.get(top, 0.0) >= WITNESS_RATIO:
        # the margin over the runner-up witness (1 when no other rose)
        rest = sorted((v for k, v in given.items() if k != top), reverse=True)
        runner = rest[0] if rest else 1.0
        # how far the winner's witness stands above the runner-up's, on a log scale: 10x apart -> 1
        margin = float(np.clip(np.log10(given[top] / max(runner, 1.0)), 0.0, 1.0))
        confidence = float(np.clip((0.5 + 0.5 * margin) * strength_factor, 0, 1))
    else:
        total = sum(score.values()) or 1.0
        confidence = float(np.clip(score[top] / total * strength_factor, 0, 1))
    if ambiguous:
        confidence *= 0.5
        rule = "ambiguous"
    return LocalizationDecision(top, confidence, rule, kin_top, calibrated)


def _finite_witnesses(ev: LocalizationEvidence) -> dict[str, float]:
    return {k: float(v) for k, v in ev.witnesses.items() if np.isfinite(v)}


def _witness_top(given: Mapping[str, float]) -> str:
    """The witness that rose most over its healthy reference. They are all energy ratios against the same reference,
    and each component's fault raises its own witness most: on the analytic rig a planet fault of severity 1.2 raises
    its planet's average 205 times and the sun's 1.9; a sun fault the sun's 980 times and the planets' 3.4 at most; on
    the dynamic rig, which carries a planet fault to the sensor whichever planet is near, a planet fault of severity 1
    raises every planet's 2.6 to 3.7 times and the sun's and ring's not at all."""
    return max(given, key=given.get)


def explain_location(evidence: LocalizationEvidence, decision: LocalizationDecision) -> str:
    """What decided, in one sentence (clauses separated by semicolons).

    Parameters
    ----------
    evidence : LocalizationEvidence
        What :func:`decide_location` read.
    decision : LocalizationDecision
        What it decided.

    Returns
    -------
    str
        The reasons: the witness that decided (if any), the kinematic evidence and the sideband change.
    """
    ev, dec = evidence, decision
    if dec.rule == "not detected":
        return (
            "not detected (calibrated threshold)"
            if dec.calibrated
            else "no distance peak above the detection threshold"
        )
    if dec.rule == "ambiguous":
        return "the one-revolution rate only: planet and ring are not separable without a long record"
    if ev.long_shares is not None:
        ls = ev.long_shares
        kinematic = (
            f"the {ev.long_revolutions:g}-revolution distance's periodicity (planet {ls['planet']:.2f}, "
            f"ring {ls['ring']:.2f}, sun {ls['sun']:.2f})"
        )
    elif ev.revolutions == 1:
        kinematic = "the rate of the distance peaks within one revolution"
    else:
        s1 = ev.shares
        kinematic = (
            f"the {ev.revolutions:g}-revolution distance's periodicity (planet {s1['planet']:.2f}, "
            f"ring {s1['ring']:.2f}, sun {s1['sun']:.2f})"
        )
    given = _finite_witnesses(ev)
    reasons = []
    if given:
        w_top = _witness_top(given)
        if given.get(w_top, 0.0) >= WITNESS_RATIO:
            others = ", ".join(f"{k} {v:.1f}x" for k, v in sorted(given.items(), key=lambda kv: -kv[1]) if k != w_top)
            reasons.append(f"{_WITNESS_LABELS[w_top]} {given[w_top]:.1f}x" + (f" (then {others})" if others else ""))
            kin = dec.kinematic_component
            reasons.append(f"{kinematic} {'agrees' if kin == dec.component else f'points at {kin}'}")
        else:
            reasons.append(f"{kinematic}; no separated average stands out ({max(given.values()):.1f}x at most)")
    else:
        reasons.append(kinematic)
    sb = ev.sideband_sun_excess_db
    if sb is not None and np.isfinite(sb):
        if dec.rule == "sidebands":
            reasons.append(f"the sun-order sidebands rose {sb:+.1f} dB more than the carrier lines")
        else:
            reasons.append(f"sun-order sidebands {sb:+.1f} dB against the carrier lines")
    return "; ".join(reasons)


def localize(
    distance: FloatArray,
    *,
    detection_threshold: float = 0.5,
    detected: bool | None = None,
    **evidence: object,
) -> Localization:
    """Which component a distance d(tau) points at: :func:`localization_evidence`, then :func:`decide_location`,
    then :func:`explain_location`.

    Parameters
    ----------
    distance : ndarray
        d(tau) over ``revolutions`` carrier revolutions.
    detection_threshold : float
        See :func:`decide_location`.
    detected : bool, optional
        See :func:`decide_location`.
    **evidence
        The keyword arguments of :func:`localization_evidence`: the tooth and planet counts (required),
        ``revolutions``, the long record, the witnesses and the sideband excess.

    Returns
    -------
    Localization
        The decided component, its confidence, the evidence and the reasons in words.
    """
    ev = localization_evidence(distance, **evidence)
    dec = decide_location(ev, detection_threshold=detection_threshold, detected=detected)
    return Localization(
        dec.component, dec.confidence, ev.as_dict(), explain_location(ev, dec), ev.peak_rate_per_rev, ev.detection
    )
