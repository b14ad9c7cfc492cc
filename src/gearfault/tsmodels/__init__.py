"""Non-stationary time-series models: FS-TAR and FS-TARMA (thesis chapters 5-7).

Sign convention, once for the package: x[t] + sum_i a_i[t] x[t-i] = w[t] + sum_i c_i[t] w[t-i],
w[t] ~ N(0, sigma^2[t]). statsmodels' AutoReg/ARIMA parameters are the negatives of ``a``.

Public API
----------
Basis
    A family (thesis eq 7.1, periodic Fourier, Legendre, Chebyshev) and a tuple of indices.
fit_fstar, FSTARResult
    FS-TAR by least squares (QR) with the variance by OLS then IRLS maximum likelihood.
prediction_errors
    A fitted model's one-step errors on another record (model-based detection).
select_fstar_order, OrderGrid
    The BIC order grid over (na, pa): one Gram matrix, one Cholesky per pa.
refine_basis, APDRefinement
    APD backward elimination against the extended model (eq 5.21 corrected).
fit_fstarma, FSTARMAResult
    FS-TARMA by two-stage least squares.
frozen_poles, modal_parameters, model_psd, dominant_harmonics
    Frozen-time analysis.
simulate_tarma
    A TAR/TARMA process with given coefficient trajectories.
ar_distance, pi_weights
    Piccolo's AR(infinity) distance d(tau), frozen in time.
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
