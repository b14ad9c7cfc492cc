"""Classical gear condition indicators of a time-synchronous average (Lebold et al. 2000; Zakrajsek et al.).

Definitions, with TSA x, its regular signal y (mesh harmonics and their first sidebands), its difference
signal d = x - y and its residual signal r = x - (mesh harmonics and shaft orders), N samples:

- **FM0** = (max x - min x) / sum_k A_k: peak-to-peak over the sum of the mesh-harmonic amplitudes
  (Stewart 1977); large for heavy wear or a tooth breakage that leaves the harmonics alone.
- **FM4** = N sum (d - mean d)^4 / [sum (d - mean d)^2]^2: the kurtosis of the difference signal (3 for
  Gaussian d; rises with isolated tooth damage).
- **M6A**, **M8A**: the sixth and eighth normalised moments of d (15 and 105 for Gaussian d), more
  sensitive to peaks.
- **NA4** = N sum (r - mean r)^4 / [ (1/M) sum_j sum_i (r_ij - mean r_j)^2 ]^2: the kurtosis of the
  residual normalised by the mean variance of the residuals of the M records so far (the run ensemble,
  in chronological order; M = 1 gives the residual's kurtosis).
- **ER** = RMS(d) / RMS(y): the energy ratio of the difference to the regular signal.

``mesh_order`` is in orders of the averaging period's reference revolution: Z_r for a carrier TSA.
"""

from __future__ import annotations

from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.signals.synchronous_average import SynchronousAverage


def _moment(d: FloatArray, k: int) -> float:
    c = d - d.mean()
    m2 = float(np.mean(c**2))
    if m2 == 0:
        return float("nan")
    return float(np.mean(c**k) / m2 ** (k / 2))


@dataclass(frozen=True)
class GearIndicators:
    """Condition indicators of one TSA (see the module docstring).

    Each ratio is NaN where its denominator is zero.

    Attributes
    ----------
    rms : float
        Root mean square of the TSA x (mean included), in the unit of the signal (e.g. [m/s^2]).
    kurtosis : float
        Fourth normalised moment of x [-] (3 for Gaussian x).
    crest_factor : float
        max |x| / RMS [-].
    fm0 : float
        Peak-to-peak over the sum of the mesh-harmonic amplitudes [-].
    fm4 : float
        Kurtosis of the difference signal d [-]: 3 for Gaussian d, higher with isolated tooth damage.
    m6a : float
        Sixth normalised moment of d [-] (15 for Gaussian d).
    m8a : float
        Eighth normalised moment of d [-] (105 for Gaussian d), the most sensitive to peaks.
    na4 : float
        Kurtosis of the residual r over the run's mean residual variance [-] (see ``history`` of
        :func:`gear_indicators`).
    er : float
        Energy ratio RMS(d) / RMS(y) [-].
    """

    rms: float
    kurtosis: float
    crest_factor: float
    fm0: float
    fm4: float
    m6a: float
    m8a: float
    na4: float
    er: float


def gear_indicators(
    tsa: SynchronousAverage,
    *,
    mesh_order: float,
    n_harmonics: int | None = None,
    n_sidebands: int = 1,
    history: Sequence[FloatArray] = (),
) -> GearIndicators:
    """RMS, kurtosis, crest factor, FM0, FM4, M6A, M8A, NA4 and ER of a synchronous average.

    The mesh-harmonic amplitudes of FM0 are read at the bins of :meth:`SynchronousAverage.order_spectrum`
    nearest to k ``mesh_order``.

    Parameters
    ----------
    tsa : SynchronousAverage
        The average; at least 8 samples, all finite.
    mesh_order : float
        Mesh order per reference revolution [1/rev] (Z_r for a carrier TSA).
    n_harmonics : int, optional
        Mesh harmonics of the regular signal; None (default) takes every one the average holds
        (:meth:`SynchronousAverage.mesh_harmonics`), as the indicators' definitions have it (Lebold et al.
        2000: the shaft orders, the mesh frequency and its harmonics with their first sidebands).
    n_sidebands : int
        Sidebands either side of each harmonic (MATLAB tsaregular's default 1).
    history : sequence of ndarray
        Residual signals of the earlier records of the run (for NA4), oldest first, computed with the same
        settings; empty for the first record.

    Returns
    -------
    GearIndicators
        The nine indicators of ``tsa``.

    Raises
    ------
    InputError
        When the average has fewer than 8 samples or a non-finite one, or ``n_harmonics`` or ``n_sidebands``
        is out of range (:meth:`SynchronousAverage.regular`).
    """
    x = tsa.average
    if x.size < 8 or not np.all(np.isfinite(x)):
        raise InputError(f"TSA of {x.size} samples with non-finite values: need a finite average of 8+ samples")
    reg = tsa.regular(mesh_order=mesh_order, n_harmonics=n_harmonics, n_sidebands=n_sidebands)
    dif = x - reg
    res = tsa.residual(mesh_order=mesh_order, n_harmonics=n_harmonics, n_sidebands=n_sidebands)
    orders, amp = tsa.order_spectrum()
    n_h = tsa.mesh_harmonics(mesh_order, n_harmonics)
    harm = [float(amp[int(np.argmin(np.abs(orders - k * mesh_order)))]) for k in range(1, n_h + 1)]
    rms = float(np.sqrt(np.mean(x**2)))
    var_hist = [float(np.var(np.asarray(r))) for r in history] + [float(np.var(res))]
    mean_var = float(np.mean(var_hist))
    na4 = float(np.mean((res - res.mean()) ** 4) / mean_var**2) if mean_var > 0 else float("nan")
    reg_rms = float(np.sqrt(np.mean(reg**2)))
    return GearIndicators(
        rms=rms,
        kurtosis=_moment(x, 4),
        crest_factor=float(np.max(np.abs(x)) / rms) if rms > 0 else float("nan"),
        fm0=float(np.ptp(x) / sum(harm)) if sum(harm) > 0 else float("nan"),
        fm4=_moment(dif, 4),
        m6a=_moment(dif, 6),
        m8a=_moment(dif, 8),
        na4=na4,
        er=float(np.sqrt(np.mean(dif**2)) / reg_rms) if reg_rms > 0 else float("nan"),
    )
