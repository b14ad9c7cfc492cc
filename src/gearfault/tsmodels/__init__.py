"""Non-stationary time-series models: FS-TAR and FS-TARMA (thesis chapters 5-7).

Sign convention, once for the package: x[t] + sum_i a_i[t] x[t-i] = w[t] + sum_i c_i[t] w[t-i],
w[t] ~ N(0, sigma^2[t]). statsmodels' AutoReg/ARIMA parameters are the negatives of ``a``.

The coefficients and the innovations variance are functional series over a :class:`Basis`. The order grid
(:func:`select_fstar_order`, stage I) picks na and pa, APD refinement (:func:`refine_basis`, stage II) thins
the bases, and the fitted models are analysed frozen in time (poles, modal parameters, PSD) and compared by
Piccolo's AR(infinity) distance, which :mod:`gearfault.diagnosis` reads for detection and localisation.
Coefficient trajectories are dimensionless; variances are in the signal's unit squared.

Bases
-----
Basis
    A family (thesis eq 7.1, periodic Fourier, Legendre, Chebyshev) and a tuple of indices.
as_basis
    A Basis from a family name and a size, or a Basis passed through.
FAMILIES, MAX_INDEX
    The family names, and the bound of the function indices (4096).

FS-TAR estimation and order selection
-------------------------------------
fit_fstar, FSTARResult
    FS-TAR by least squares (QR) with the variance by OLS then maximum likelihood (Newton/IRLS).
prediction_errors
    A fitted model's one-step errors on another record (model-based detection).
select_fstar_order, OrderGrid
    The BIC order grid over (na, pa): one QR factorisation for the whole grid (or one Gram matrix).
refine_basis, APDRefinement, APDStep
    APD backward elimination against the extended model (eq 5.21 corrected), and one step of its path.
apd
    The averaged percentage deviation of a candidate from the extended model (E-TS-3), as a fraction.

FS-TARMA and simulation
-----------------------
fit_fstarma, FSTARMAResult
    FS-TARMA by two-stage least squares.
simulate_tarma
    A TAR/TARMA process with given coefficient trajectories.

Frozen-time analysis
--------------------
frozen_poles, frozen_unstable
    Roots of the frozen polynomial at every t, and where one is on or outside the unit circle.
modal_parameters
    Natural frequencies [Hz] and damping ratios of the frozen poles.
model_psd
    Frozen-time model PSD S(f, t) [(signal unit)^2/Hz].
harmonic_power, dominant_harmonics
    The PSD at the mesh harmonics, and the strongest harmonic numbers at each t.
FrozenTimeAnalysis
    The poles, stability and modal methods that the fitted models share.

Distance between models
-----------------------
ar_distance, ARDistance
    Piccolo's AR(infinity) distance d(tau), frozen in time.
pi_weights
    The frozen pi-weights of A/C that d(tau) sums.
"""

from gearfault.tsmodels.apd import APDRefinement, APDStep, apd, refine_basis
from gearfault.tsmodels.basis import Basis
from gearfault.tsmodels.distance import ARDistance, ar_distance, pi_weights
from gearfault.tsmodels.frozen import (
    dominant_harmonics,
    frozen_poles,
    frozen_unstable,
    harmonic_power,
    modal_parameters,
    model_psd,
)
from gearfault.tsmodels.fstar import FSTARResult, fit_fstar, prediction_errors
from gearfault.tsmodels.fstarma import FSTARMAResult, fit_fstarma, simulate_tarma
from gearfault.tsmodels.grid import OrderGrid, select_fstar_order

__all__ = [
    "APDRefinement",
    "APDStep",
    "ARDistance",
    "Basis",
    "FSTARMAResult",
    "FSTARResult",
    "OrderGrid",
    "apd",
    "ar_distance",
    "dominant_harmonics",
    "fit_fstar",
    "fit_fstarma",
    "frozen_poles",
    "frozen_unstable",
    "harmonic_power",
    "modal_parameters",
    "model_psd",
    "pi_weights",
    "prediction_errors",
    "refine_basis",
    "select_fstar_order",
    "simulate_tarma",
]
