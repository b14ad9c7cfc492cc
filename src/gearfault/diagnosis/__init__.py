"""Fault detection and localisation (thesis section 7.2).

Public API
----------
localize, Localization, contact_rates
    The component a distance d(tau) points at, with the evidence and what decided.
"""

from gearfault.diagnosis.localize import CANDIDATES, Localization, contact_rates, localize

__all__ = ["CANDIDATES", "Localization", "contact_rates", "localize"]
