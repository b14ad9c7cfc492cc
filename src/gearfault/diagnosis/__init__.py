"""Fault detection and localisation (thesis section 7.2).

Public API
----------
localize, Localization, contact_rates
    The component a distance d(tau) points at, with the evidence and what decided.
witness_energies, WitnessEnergies
    The separated averages' residual energies and their ratios to a healthy reference.
auc, auc_interval, roc_curve, detection_rate, threshold_at_pfa, monotonicity, confusion_matrix
    Detection-quality measures against a healthy population.
StudyDesign
    The grid of a detection study (gearfault.diagnosis.design; the study itself is gearfault.diagnosis.study).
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
            "confusion_matrix",
            "detection_rate",
            "monotonicity",
            "roc_curve",
            "threshold_at_pfa",
        )
    },
    **{
        name: "gearfault.diagnosis.localization"
        for name in ("CANDIDATES", "Localization", "WitnessEnergies", "contact_rates", "localize", "witness_energies")
    },
    "StudyDesign": "gearfault.diagnosis.design",
}
__all__, __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
