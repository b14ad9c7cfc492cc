"""Lumped-parameter dynamic models of gear systems and their modal analysis.

Public API
----------
LinParkerModel
    Linear planetary model of Lin & Parker (1999).
lin_parker_1999_example
    Their published example system.
modal_analysis
    Natural frequencies, mass-normalised shapes and mode classification.
ModalResult
    Result of :func:`modal_analysis`.
"""

from gearfault.dynamics.lin_parker import LinParkerModel, lin_parker_1999_example
from gearfault.dynamics.modal import ModalResult, classify_modes, modal_analysis

__all__ = ["LinParkerModel", "ModalResult", "classify_modes", "lin_parker_1999_example", "modal_analysis"]
