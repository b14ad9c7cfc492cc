"""The grid of a detection study: locations, severities, seeds, SNRs and speed fluctuations, validated.

Kept apart from :mod:`gearfault.diagnosis.study` (which runs it) so that planning a study's jobs, as the workflow
does when it parses the Snakefile, needs numpy only.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.validation import require_int, require_non_negative, require_positive

#: The FS-TAR statistics (the thesis's method and its model-based companion).
FSTAR_STATISTICS = ("fstar_distance_peak", "fstar_distance_mean", "fstar_variance_ratio")
#: Classical statistics of the same average (Lebold et al. 2000; see docs/indicators.md).
CLASSICAL_STATISTICS = ("rms", "kurtosis", "crest_factor", "fm0", "fm4", "na4", "m6a", "m8a", "er")
#: Detection by the localisation witnesses: the largest of the planet, sun and ring witness ratios. Each ratio is a
#: residual energy over the healthy reference's, so a fault of any component raises it, and its null is calibrated
#: like every other statistic's (on the analytic rig it separates faults of severity 0.25 that the FS-TAR distance
#: misses: docs/indicators.md).
WITNESS_STATISTICS = ("witness_peak",)
#: The low-order spectrum of the same average against the healthy reference's: the mean relative power rise at the
#: carrier orders below the first mesh harmonic's sidebands (:func:`gearfault.diagnosis.study.low_order_rise`). A
#: gearbox whose faults modulate the planet-pass rate puts them there rather than beside the mesh harmonics.
SPECTRUM_STATISTICS = ("low_order_rise",)
STATISTICS = FSTAR_STATISTICS + CLASSICAL_STATISTICS + WITNESS_STATISTICS + SPECTRUM_STATISTICS
#: Statistics that a record has only against a calibration (:func:`gearfault.diagnosis.calibrate`), not against a
#: reference alone: each needs the healthy segments' spread. ``low_order_deviation`` standardises each low-order line
#: by the healthy segments' own spread at that line (:func:`gearfault.diagnosis.study.low_order_deviation`). The
#: detection study, whose records are measured against a reference in separate jobs, does not carry them.
#: ``combined`` is the largest of the :data:`COMBINED_STATISTICS`' and :data:`COMBINED_WITNESSES`' log-scores beyond
#: their healthy nulls (:func:`gearfault.diagnosis.detection.combined_score`).
CALIBRATED_STATISTICS = ("low_order_deviation", "combined")
#: The statistics ``combined`` reads besides the witnesses: the low-order deviation, the better detector where the
#: housing carries faults to the planet-pass orders (the dynamic rig's sun faults).
COMBINED_STATISTICS = ("low_order_deviation",)
#: The localisation witnesses ``combined`` reads, each on its own (:data:`gearfault.diagnosis.localization.WITNESSES`):
#: every component's evidence, the better detector where faults lie beside the mesh harmonics (the analytic rig).
#: Each is scored in its own healthy spread, so no witness's healthy scatter hides another's rise: the witness peak,
#: the largest raw ratio, let the planet witness's scatter (healthy ratios up to 1.5) hide ring faults that raise
#: the ring witness less (on the dynamic rig's blind trial, ring faults of 0.6: AUC 0.66 by witness peak and
#: low-order deviation, 0.94 by the witnesses on their own and the deviation, with 40 null segments).
COMBINED_WITNESSES = ("planet", "sun", "ring")
#: Statistics whose decision is a conformal p-value, the null segments scored again with the record
#: (:func:`gearfault.diagnosis.detection.combined_p_value`): no fixed threshold decides them, and the threshold shown
#: (that of the null scored without the record) is a guide only.
CONFORMAL_STATISTICS = ("combined",)
#: Every statistic of a calibrated assessment: the calibration's null, p-values and decisions.
ASSESSED_STATISTICS = STATISTICS + CALIBRATED_STATISTICS
LOCATIONS = ("planet", "sun", "ring")


@dataclass(frozen=True)
class StudyDesign:
    """The grid of a detection study and the processing every record shares (SI units).

    Severity is the impact amplitude relative to the first mesh harmonic (the rig's mild pitting is 0.25,
    severe pitting 0.6, a chipped tooth 1.2). ``n_healthy`` healthy records per (SNR, fluctuation) cell
    set the null distribution: a false-alarm probability p needs at least 1/p of them.

    Parameters
    ----------
    locations : tuple of str
        Fault locations studied, distinct, among :data:`LOCATIONS` (default all three).
    severities : tuple of float
        Fault severities [-], positive and increasing.
    seeds_per_cell : int
        Faulty records per (location, severity) in each cell, at least 2.
    n_healthy : int
        Healthy records per cell, at least 2 and at least 1/pfa.
    snr_db : tuple of float
        Signal-to-noise ratios of the cells [dB].
    speed_fluctuation : tuple of float
        Amplitudes of the carrier-speed fluctuation of the cells, as fractions of the speed [-], in [0, 0.5).
    duration_s : float
        Length of every simulated record [s].
    carrier_speed_hz : float
        Mean carrier speed, revolutions per second [Hz].
    fs_hz : float
        Sampling rate of the records [Hz].
    bandpass_low_hz : float
        Lower edge of the band-pass applied before averaging [Hz].
    bandpass_high_hz : float
        Its upper edge [Hz]: below both fs_hz/2 and the angle grid's Nyquist samples_per_rev *
        carrier_speed_hz / 2.
    samples_per_rev : int
        Samples per carrier revolution of the synchronous averages [1/rev], at least 64.
    long_average_revs : int, optional
        Carrier revolutions K of the long average; None: the hunting period Z_p / gcd(Z_p, Z_r) (24 for
        23/24/73). Not validated here.
    na : int
        AR order of every FS-TAR model, at least 1.
    n_reference : int
        Healthy records whose models make each cell's reference, at least 1.
    pfa : float
        False-alarm probability at which the detection thresholds are set [-], in (0, 1).
    n_bootstrap : int
        Bootstrap resamples of every AUC interval, at least 10.
    detector : str
        The statistic, one of :data:`ASSESSED_STATISTICS`, whose calibrated threshold decides detection before
        localisation (one of :data:`STATISTICS` for a detection study, whose records have no calibration).
    moderate_severity : float
        Severity [-] from which the AUC goal (AUC >= 0.95) is measured, >= 0.
    severe_severity : float
        Severity [-] from which the localisation-accuracy goal (>= 95 %) is measured, >= 0.
    seed : int
        Root of every record's seed (:meth:`record_seed`) and of the study's other random draws.
    rig : {"analytic", "dynamic"}
        Which synthetic rig draws the records: the analytic one (0.2 s a record at 25.6 kHz) or the dynamic one
        (about 2.5 s; its severity multiplies the severe-pitting damage, 7 mm of the face width, on the faulty
        member's tooth).

    Raises
    ------
    InputError
        If a value is out of the ranges above, a location is unknown or repeated, or the severities are not
        increasing and distinct.
    """

    locations: tuple[str, ...] = LOCATIONS
    severities: tuple[float, ...] = (0.1, 0.25, 0.6, 1.2)
    seeds_per_cell: int = 16
    n_healthy: int = 100
    snr_db: tuple[float, ...] = (20.0, 10.0)
    speed_fluctuation: tuple[float, ...] = (0.01, 0.05)
    duration_s: float = 8.2
    carrier_speed_hz: float = 6.0
    fs_hz: float = 25600.0
    bandpass_low_hz: float = 10.0
    bandpass_high_hz: float = 7000.0
    samples_per_rev: int = 2560
    long_average_revs: int | None = None
    na: int = 24
    n_reference: int = 4
    pfa: float = 0.01
    n_bootstrap: int = 1000
    detector: str = "fstar_distance_peak"
    moderate_severity: float = 0.25
    severe_severity: float = 0.6
    seed: int = 20261215
    rig: str = "analytic"

    def __post_init__(self) -> None:
        bad = [loc for loc in self.locations if loc not in LOCATIONS]
        if bad or not self.locations or len(set(self.locations)) != len(self.locations):
            raise InputError(f"locations = {list(self.locations)}: give distinct values among {list(LOCATIONS)}")
        if not self.severities or any(not (s > 0) for s in self.severities):
            raise InputError(f"severities = {list(self.severities)}: give one or more positive severities")
        if list(self.severities) != sorted(set(self.severities)):
            raise InputError(f"severities = {list(self.severities)}: give them increasing and distinct")
        require_int(self.seeds_per_cell, "seeds_per_cell", minimum=2)
        require_int(self.n_healthy, "n_healthy", minimum=2)
        if not 0 < self.pfa < 1:
            raise InputError(f"pfa = {self.pfa}: must be in (0, 1)")
        if self.n_healthy < int(np.ceil(1 / self.pfa - 1e-9)):
            raise InputError(
                f"n_healthy = {self.n_healthy}: a false-alarm probability of {self.pfa:g} needs at least "
                f"{int(np.ceil(1 / self.pfa - 1e-9))} healthy records per cell; raise n_healthy or pfa"
            )
        if not self.snr_db or not self.speed_fluctuation:
            raise InputError("snr_db and speed_fluctuation need one or more values each")
        for f in self.speed_fluctuation:
            if not 0 <= f < 0.5:
                raise InputError(f"speed_fluctuation = {f}: must be in [0, 0.5) (a fraction of the speed)")
        for key in ("duration_s", "carrier_speed_hz", "fs_hz", "bandpass_low_hz", "bandpass_high_hz"):
            require_positive(getattr(self, key), key)
        if self.bandpass_high_hz >= min(self.fs_hz / 2, self.samples_per_rev * self.carrier_speed_hz / 2):
            raise InputError(
                f"bandpass_high_hz = {self.bandpass_high_hz:g} Hz: must be below both the record's Nyquist "
                f"({self.fs_hz / 2:g} Hz) and the angle grid's ({self.samples_per_rev * self.carrier_speed_hz / 2:g}"
                " Hz at the carrier speed), or the TSA aliases; lower it or raise samples_per_rev"
            )
        require_int(self.samples_per_rev, "samples_per_rev", minimum=64)
        require_int(self.na, "na", minimum=1)
        require_int(self.n_reference, "n_reference", minimum=1)
        require_int(self.n_bootstrap, "n_bootstrap", minimum=10)
        if self.detector not in ASSESSED_STATISTICS:
            raise InputError(f"detector = {self.detector!r}: must be one of {list(ASSESSED_STATISTICS)}")
        require_non_negative(self.moderate_severity, "moderate_severity")
        require_non_negative(self.severe_severity, "severe_severity")
        if self.rig not in ("analytic", "dynamic"):
            raise InputError(f"rig = {self.rig!r}: must be 'analytic' or 'dynamic'")

    @property
    def cells(self) -> list[tuple[float, float]]:
        """(SNR dB, speed fluctuation) of each cell, SNR-major."""
        return [(s, f) for s in self.snr_db for f in self.speed_fluctuation]

    @property
    def n_records(self) -> int:
        """Records the study simulates, the references included."""
        per_cell = self.n_reference + self.n_healthy + len(self.locations) * len(self.severities) * self.seeds_per_cell
        return len(self.cells) * per_cell

    def group_size(self, group: str) -> int:
        """Records of one group in each cell: ``n_healthy`` healthy ones, or every severity x seed of a location.

        Parameters
        ----------
        group : str
            "healthy" or a fault location.

        Returns
        -------
        int
            ``n_healthy`` for "healthy"; ``len(severities) * seeds_per_cell`` for any other group.
        """
        return self.n_healthy if group == "healthy" else len(self.severities) * self.seeds_per_cell

    def record_seed(self, cell: int, group: str, severity_index: int, replicate: int) -> np.random.SeedSequence:
        """The seed of one record: independent of how the study is split into jobs.

        Parameters
        ----------
        cell : int
            Index of the record's cell in :attr:`cells`.
        group : str
            "reference", "healthy" or a fault location of :data:`LOCATIONS`.
        severity_index : int
            Index of the record's severity in ``severities`` (0 for reference and healthy records).
        replicate : int
            Number of the record among those of its cell, group and severity.

        Returns
        -------
        numpy.random.SeedSequence
            ``SeedSequence([seed, cell, group number, severity_index, replicate])``.

        Raises
        ------
        ValueError
            If ``group`` is none of those names (from ``tuple.index``; not an :class:`InputError`).
        """
        g = ("reference", "healthy", *LOCATIONS).index(group)
        return np.random.SeedSequence([int(self.seed), int(cell), g, int(severity_index), int(replicate)])
