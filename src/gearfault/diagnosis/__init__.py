"""Fault detection and localisation (thesis section 7.2).

The AR(infinity) distance d(tau) between a healthy and a record's FS-TAR model (:mod:`gearfault.tsmodels`)
peaks at the faulty tooth's contacts: :mod:`~gearfault.diagnosis.localization` reads their rate and the
separated averages' witnesses, :mod:`~gearfault.diagnosis.detection` measures detection quality against a
healthy population, and the detection study (:mod:`~gearfault.diagnosis.study`, planned by
:mod:`~gearfault.diagnosis.design`) runs the whole chain on the synthetic rig. The sections marked "exported
here" list the names importable from gearfault.diagnosis; the others come from their modules. Exports are lazy (PEP 562): the
workflow plans a detection study from gearfault.diagnosis.design without scipy.stats.

Localisation (gearfault.diagnosis.localization; exported here)
--------------------------------------------------------------
localize, Localization
    The component a distance d(tau) points at, with the evidence and what decided.
contact_rates
    Contacts per carrier revolution [1/rev] of each candidate fault (ring fixed).
witness_energies, WitnessEnergies
    The separated averages' residual energies and their ratios to a healthy reference.
CANDIDATES
    The answers: "planet", "sun", "ring" and "none".

Localisation steps (gearfault.diagnosis.localization)
-----------------------------------------------------
localization_evidence, LocalizationEvidence
    The contact-rate shares of d's periodic energy, the witnesses and the detection strength.
decide_location, LocalizationDecision
    The component the evidence points at, its confidence and the rule that decided.
explain_location
    That decision in one sentence.
WITNESSES, WITNESS_RATIO
    The witness names, and the ratio [-] at which a separated average stands out.
SIDEBAND_SUN_EXCESS_DB
    The sun-order sideband rise over the carrier lines [dB] that votes for the sun.

Detection calibrated on the user's healthy data (gearfault.diagnosis.calibration; exported here)
------------------------------------------------------------------------------------------------
calibrate, Calibration
    The reference and the null distribution of every statistic and witness, from healthy records cut into
    segments of two hunting periods; thresholds and p-values at a false-alarm probability.
assess, Assessment
    One record against the calibration: aligned to the reference, p-values, decisions, and "none",
    "undetermined" or the component, with the reasoning in one sentence.
CALIBRATED_ANSWERS
    The answers of the calibrated localisation.
combined_parts, COMBINED_PARTS
    What the ``combined`` statistic reads of a record or a null: the low-order deviation and each witness.
split_record, hunting_revs, SEGMENT_ANGLE_SAMPLES_PER_REV
    Disjoint segments of whole carrier revolutions; K, the long TSA's revolutions; the angle samples per
    revolution of a segment's carrier reference.
carrier_offset, CarrierOffset, shift_origin
    A record's carrier-angle offset against the reference (cross-correlation of the long TSAs), and the
    record recounted from it.
estimate_sensor_angle
    Where planet 0 passes the sensor, from the mesh band's envelope in a record's one-revolution TSA.

Detection quality (gearfault.diagnosis.detection; exported here)
----------------------------------------------------------------
auc, auc_interval, AUCInterval
    The Mann-Whitney AUC, and with a percentile-bootstrap interval.
roc_curve
    False-alarm and detection rates at every threshold.
threshold_at_pfa, detection_rate, pfa_rank, pfa_rank_size
    The threshold at a false-alarm probability on the healthy population (the p-value rule), the detection rate
    there, the threshold's rank among the healthy values, and how many healthy values a rank needs.
monotonicity, confusion_matrix
    Spearman correlation with severity, and the localisation confusion counts.
log_null_score, log_null_rise
    How far a ratio lies beyond a healthy null of such ratios, in the null's spread on a log scale, and how much it
    rose over the null's median.
combined_score, combined_p_value
    The largest of several statistics' log-scores beyond their healthy nulls: one detector from several; and its
    conformal p-value, each null value scored against the others and the record.

Study design (gearfault.diagnosis.design; StudyDesign exported here)
--------------------------------------------------------------------
StudyDesign
    The grid of a detection study (gearfault.diagnosis.design; the study itself is gearfault.diagnosis.study).
FSTAR_STATISTICS, CLASSICAL_STATISTICS, WITNESS_STATISTICS, SPECTRUM_STATISTICS, STATISTICS
    The FS-TAR statistics, the classical condition indicators, the witnesses' detection statistic, the low-order
    spectrum's, and all of them.
CALIBRATED_STATISTICS, ASSESSED_STATISTICS, COMBINED_STATISTICS, COMBINED_WITNESSES, CONFORMAL_STATISTICS
    The statistics a record has only against a calibration's healthy segments, every statistic of a calibrated
    assessment, the statistics and the witnesses the ``combined`` statistic takes the largest score of, and those
    decided by a conformal p-value rather than a fixed threshold.
LOCATIONS
    The fault locations a study may simulate.

The detection study (gearfault.diagnosis.study)
-----------------------------------------------
average_record, AveragedRecord
    A record's band-pass, carrier TSAs and planet/sun separation.
carrier_reference
    A speed reference carried to the carrier (through the gear set's speed ratio).
healthy_reference, HealthyReference
    A cell's reference: the mean FS-TAR model of its healthy records and their energies.
record_statistics, RecordResult, witness_peak
    Every statistic of one record against the reference, and where it would be localised; the largest witness
    ratio, the witnesses' detection statistic.
low_order_power, low_order_rise
    An average's power at the orders below the first mesh harmonic's sidebands, and its mean rise over the
    reference's, relative to the reference's local level.
low_order_spread, low_order_deviation
    Healthy segments' spread at each of those lines, and a record's mean squared deviation there, each line in
    that spread.

The study's population (gearfault.diagnosis.summary)
----------------------------------------------------
StudyRecords
    The per-record table of a study or of one of its jobs.
summarize_study, StudySummary
    AUCs, detection rates, monotonicity, the confusion matrix and the study's goals.
calibrated_locations
    Each record's location by the witnesses beyond its cell's healthy null: the one that rose most.
"""

from __future__ import annotations

from gearfault.core.lazy import lazy_exports

# Lazy (PEP 562): the workflow plans a detection study from gearfault.diagnosis.design without scipy.stats.
_EXPORTS = {
    **{
        name: "gearfault.diagnosis.detection"
        for name in (
            "AUCInterval",
            "auc",
            "auc_interval",
            "combined_p_value",
            "combined_score",
            "confusion_matrix",
            "detection_rate",
            "log_null_rise",
            "log_null_score",
            "monotonicity",
            "pfa_rank",
            "pfa_rank_size",
            "roc_curve",
            "threshold_at_pfa",
        )
    },
    **{
        name: "gearfault.diagnosis.localization"
        for name in ("CANDIDATES", "Localization", "WitnessEnergies", "contact_rates", "localize", "witness_energies")
    },
    **{
        name: "gearfault.diagnosis.calibration"
        for name in (
            "CALIBRATED_ANSWERS",
            "COMBINED_PARTS",
            "SEGMENT_ANGLE_SAMPLES_PER_REV",
            "Assessment",
            "Calibration",
            "CarrierOffset",
            "assess",
            "calibrate",
            "carrier_offset",
            "combined_parts",
            "estimate_sensor_angle",
            "hunting_revs",
            "shift_origin",
            "split_record",
        )
    },
    "StudyDesign": "gearfault.diagnosis.design",
}
__all__, __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
