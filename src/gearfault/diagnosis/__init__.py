"""Fault detection and localisation (thesis section 7.2).

Public API
----------
localize, Localization, contact_rates
    The component a distance d(tau) points at, with the evidence and what decided.
witness_energies, WitnessEnergies
    The separated averages' residual energies and their ratios to a healthy reference.
auc, auc_interval, roc_curve, detection_rate, threshold_at_pfa, monotonicity, confusion_matrix
    Detection-quality measures against a healthy population.
"""

from gearfault.diagnosis.detection import (
    AUCInterval,
    auc,
    auc_interval,
    confusion_matrix,
    detection_rate,
    monotonicity,
    roc_curve,
    threshold_at_pfa,
)
from gearfault.diagnosis.localize import (
    CANDIDATES,
    Localization,
    WitnessEnergies,
    contact_rates,
    localize,
    witness_energies,
)

__all__ = [
    "CANDIDATES",
    "AUCInterval",
    "Localization",
    "WitnessEnergies",
    "auc",
    "auc_interval",
    "confusion_matrix",
    "contact_rates",
    "detection_rate",
    "localize",
    "monotonicity",
    "roc_curve",
    "threshold_at_pfa",
    "witness_energies",
]
