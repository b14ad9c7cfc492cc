"""Amplitude spectra, the planetary sideband family k f_m + l f_c + p f_s, and the comparison of its lines."""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_int, require_positive


def _signal(x: FloatArray, name: str = "x") -> FloatArray:
    a = np.asarray(x, dtype=float)
    if a.ndim != 1 or a.size < 2:
        raise InputError(f"{name} has shape {a.shape}: need a 1-D signal of at least 2 samples")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name} contains {int(np.sum(~np.isfinite(a)))} NaN or Inf samples")
    return a


WINDOWS = ("rect", "hann", "flattop")


def amplitude_spectrum(x: FloatArray, *, fs_hz: float, window: str = "rect") -> tuple[FloatArray, FloatArray]:
    """Single-sided amplitude spectrum with a rectangular, Hann or flat-top window (amplitude corrected).

    A sine of amplitude A at a bin frequency gives a line of height A. With the
    rectangular window use a record that spans an integer number of periods of
    the lines of interest; the Hann window tolerates lines between bins, and the
    flat-top window (MATLAB ``orderspectrum``'s) reads a line's amplitude within
    0.02 dB wherever it falls, at the price of a main lobe about 4 bins wide.
    The windowed spectra remove the mean first.

    Parameters
    ----------
    x : ndarray, shape (n,)
        Signal (any unit U), at least 2 finite samples.
    fs_hz : float
        Sampling rate [Hz]; samples per revolution [1/rev] gives an order spectrum.
    window : {"rect", "hann", "flattop"}
        One of :data:`WINDOWS`: rectangular (no window, mean kept), Hann or flat-top.

    Returns
    -------
    frequency_hz : ndarray, shape (n // 2 + 1,)
        Bin frequencies [Hz], 0 to fs/2 in steps of fs/n (orders [1/rev] for an order spectrum).
    amplitude : ndarray, shape (n // 2 + 1,)
        Line amplitudes, in U.

    Raises
    ------
    InputError
        When ``x`` is not 1-D, has fewer than 2 samples or holds NaN or Inf, ``fs_hz`` is not positive, or
        ``window`` is not one of :data:`WINDOWS`.

    Examples
    --------
    >>> t = np.arange(1000) / 1000.0
    >>> f, a = amplitude_spectrum(3.0 * np.sin(2 * np.pi * 50 * t), fs_hz=1000.0)
    >>> float(f[np.argmax(a)]), round(float(a.max()), 12)
    (50.0, 3.0)
    """
    a = _signal(x)
    fs = require_positive(fs_hz, "fs_hz")
    n = a.size
    if window not in WINDOWS:
        raise InputError(f"window = {window!r}: must be one of {', '.join(WINDOWS)}")
    if window == "rect":
        amp = np.abs(np.fft.rfft(a)) / n
    else:
        import scipy.signal  # imported where used (docs/CONVENTIONS.md, Imports)

        w = np.hanning(n) if window == "hann" else scipy.signal.windows.flattop(n, sym=False)
        amp = np.abs(np.fft.rfft((a - a.mean()) * w)) / w.sum()
    amp[1 : (n + 1) // 2] *= 2.0
    return np.fft.rfftfreq(n, d=1.0 / fs), amp


@dataclass(frozen=True)
class SidebandLines:
    """Lines ``k f_m + l f_c + p f_s`` around the mesh harmonics, in carrier orders (ring fixed).

    Attributes
    ----------
    k : ndarray of int, shape (n_lines,)
        Mesh harmonic of each line (1, 2, ...).
    l : ndarray of int, shape (n_lines,)
        Carrier-order offset of each line.
    p : ndarray of int, shape (n_lines,)
        Sun-order offset of each line.
    order : ndarray, shape (n_lines,)
        ``k Z_r + l + p (Z_s + Z_r) / Z_s`` carrier orders [1/rev], ascending.
    """

    k: np.ndarray
    l: np.ndarray
    p: np.ndarray
    order: FloatArray

    def labels(self) -> list[str]:
        """Each line as text, e.g. ``2fm-3fc+fs``.

        Returns
        -------
        list of str
            One label per line, in the order of :attr:`order`; a zero term is left out.
        """

        def term(c: int, name: str, first: bool) -> str:
            if c == 0:
                return ""
            sign = "-" if c < 0 else ("" if first else "+")
            mag = "" if abs(c) == 1 else str(abs(c))
            return f"{sign}{mag}{name}"

        return [
            f"{term(int(k), 'fm', True)}{term(int(l), 'fc', False)}{term(int(p), 'fs', False)}"
            for k, l, p in zip(self.k, self.l, self.p, strict=True)
        ]

    def resolved(self, tolerance: float) -> np.ndarray:
        """True for the lines with no other line within two ``tolerance`` (carrier orders): a record long
        enough to read them apart.

        Parameters
        ----------
        tolerance : float
            Half-width (carrier orders) within which a line's amplitude is read (as for
            :func:`line_amplitudes`).

        Returns
        -------
        ndarray of bool, shape (n_lines,)
            True where the nearest other line is more than ``2 tolerance`` away.

        Raises
        ------
        InputError
            When ``tolerance`` is not positive.
        """
        gaps = np.diff(self.order)
        nearest = np.minimum(np.r_[np.inf, gaps], np.r_[gaps, np.inf])  # lines are sorted by order
        return nearest > 2 * require_positive(tolerance, "tolerance")

    def healthy_pattern(self, *, n_teeth_ring: int, n_planets: int) -> np.ndarray:
        """True for the lines a healthy gearbox shows at a ring-mounted sensor: no sun order (p = 0) and
        k Z_r + l a multiple of N (McFadden & Smith 1985).

        Parameters
        ----------
        n_teeth_ring, n_planets : int
            Ring tooth number Z_r and number of planets N (equally spaced), each >= 1.

        Returns
        -------
        ndarray of bool, shape (n_lines,)
            True for the lines of the healthy pattern.

        Raises
        ------
        InputError
            When either number is not an integer >= 1.
        """
        zr = require_int(n_teeth_ring, "n_teeth_ring", minimum=1)
        n = require_int(n_planets, "n_planets", minimum=1)
        return (self.p == 0) & (np.mod(self.k * zr + self.l, n) == 0)


def sideband_lines(
    *, n_teeth_sun: int, n_teeth_ring: int, n_harmonics: int, carrier_orders: int, sun_orders: int = 1
) -> SidebandLines:
    """The sideband family of the thesis (section 3.4, after [63]): ``k f_m + l f_c + p f_s``.

    ``k = 1..n_harmonics``, ``|l| <= carrier_orders``, ``|p| <= sun_orders``; in carrier orders the mesh
    frequency is Z_r and the sun's speed (Z_s + Z_r) / Z_s. Lines are sorted by order.

    Parameters
    ----------
    n_teeth_sun, n_teeth_ring : int
        Tooth numbers Z_s and Z_r, each >= 1 (ring fixed).
    n_harmonics : int
        Mesh harmonics k = 1..n_harmonics, >= 1.
    carrier_orders : int
        Largest carrier-order offset ``|l|``, >= 0.
    sun_orders : int
        Largest sun-order offset ``|p|``, >= 0 (default 1).

    Returns
    -------
    SidebandLines
        The ``n_harmonics (2 carrier_orders + 1) (2 sun_orders + 1)`` lines, sorted by carrier order.

    Raises
    ------
    InputError
        When a count is not an integer in its range.

    Examples
    --------
    >>> s = sideband_lines(n_teeth_sun=23, n_teeth_ring=73, n_harmonics=1, carrier_orders=1, sun_orders=0)
    >>> s.order.tolist(), s.labels()
    ([72.0, 73.0, 74.0], ['fm-fc', 'fm', 'fm+fc'])
    """
    zs = require_int(n_teeth_sun, "n_teeth_sun", minimum=1)
    zr = require_int(n_teeth_ring, "n_teeth_ring", minimum=1)
    kk = require_int(n_harmonics, "n_harmonics", minimum=1)
    lmax = require_int(carrier_orders, "carrier_orders", minimum=0)
    pmax = require_int(sun_orders, "sun_orders", minimum=0)
    k, l, p = np.meshgrid(np.arange(1, kk + 1), np.arange(-lmax, lmax + 1), np.arange(-pmax, pmax + 1), indexing="ij")
    k, l, p = k.ravel(), l.ravel(), p.ravel()
    order = k * zr + l + p * (zs + zr) / zs
    i = np.argsort(order, kind="stable")
    return SidebandLines(k=k[i], l=l[i], p=p[i], order=order[i].astype(float))


def line_amplitudes(
    orders: FloatArray, amplitude: FloatArray, line_orders: FloatArray, *, tolerance: float
) -> FloatArray:
    """Largest amplitude within ``tolerance`` of each line (NaN for a line outside the spectrum).

    Parameters
    ----------
    orders : ndarray, shape (n,)
        The spectrum's axis, ascending (carrier orders [1/rev], or frequencies [Hz]).
    amplitude : ndarray, shape (n,)
        The spectrum's amplitudes (any unit).
    line_orders : ndarray, shape (n_lines,)
        Positions of the lines, on the axis of ``orders`` (e.g. :attr:`SidebandLines.order`).
    tolerance : float
        Half-width of the interval read around each line, on the same axis.

    Returns
    -------
    ndarray, shape (n_lines,)
        The largest amplitude in ``[line - tolerance, line + tolerance]``, in the unit of ``amplitude``; NaN
        where no bin falls inside.

    Raises
    ------
    InputError
        When ``tolerance`` is not positive.
    """
    o = np.asarray(orders, dtype=float)
    amp = np.asarray(amplitude, dtype=float)
    tol = require_positive(tolerance, "tolerance")
    out = np.full(np.size(line_orders), np.nan)
    lo = np.searchsorted(o, np.asarray(line_orders) - tol, side="left")
    hi = np.searchsorted(o, np.asarray(line_orders) + tol, side="right")
    for i, (a, b) in enumerate(zip(lo, hi, strict=True)):
        if b > a:
            out[i] = amp[a:b].max()
    return out


def harmonic_amplitudes(
    frequency_hz: FloatArray, amplitude: FloatArray, *, fundamental_hz: float, n_harmonics: int
) -> FloatArray:
    """Amplitude of the spectral line nearest to each multiple k f_0, k = 1..n_harmonics.

    Parameters
    ----------
    frequency_hz : ndarray, shape (n,)
        Frequency axis [Hz], ascending (as from :func:`amplitude_spectrum`).
    amplitude : ndarray, shape (n,)
        Amplitudes on that axis (any unit).
    fundamental_hz : float
        The fundamental f_0 [Hz], e.g. a mesh frequency.
    n_harmonics : int
        Number of multiples, >= 1.

    Returns
    -------
    ndarray, shape (n_harmonics,)
        The amplitude at the bin nearest to each k f_0, in the unit of ``amplitude``.

    Raises
    ------
    InputError
        When ``fundamental_hz`` is not positive, ``n_harmonics`` is not an integer >= 1, or the last harmonic
        lies above the axis's last frequency (the Nyquist frequency of a spectrum).
    """
    f0 = require_positive(fundamental_hz, "fundamental_hz")
    n = require_int(n_harmonics, "n_harmonics", minimum=1)
    f = np.asarray(frequency_hz, dtype=float)
    if n * f0 > f[-1]:
        raise InputError(
            f"n_harmonics = {n}: harmonic {n} at {n * f0:g} Hz is above the Nyquist frequency {f[-1]:g} Hz"
        )
    idx = [int(np.argmin(np.abs(f - k * f0))) for k in range(1, n + 1)]
    return np.asarray(amplitude, dtype=float)[idx]


@dataclass(frozen=True)
class SidebandComparison:
    """Each record's sideband lines against a reference record's (:func:`sideband_comparison`).

    Attributes
    ----------
    change_db : ndarray, shape (n_records, n_lines)
        20 log10 of each line's amplitude over the reference's [dB]; NaN where a record has no amplitude.
    lines_risen : ndarray of int, shape (n_records,)
        Resolved lines more than ``rise_db`` above the reference.
    median_change_db : ndarray, shape (n_records,)
        Median change of the resolved lines [dB], NaN lines left out.
    """

    change_db: FloatArray
    lines_risen: np.ndarray
    median_change_db: FloatArray


def sideband_comparison(
    amplitude: FloatArray, *, reference: int, resolved: np.ndarray, rise_db: float = 6.0
) -> SidebandComparison:
    """How each record's sideband lines changed against the reference record's (thesis Figs 4.3-4.4).

    Parameters
    ----------
    amplitude : ndarray, shape (n_records, n_lines)
        Line amplitudes (any unit), NaN where a record's spectrum does not reach a line.
    reference : int
        Row of the reference (healthy) record.
    resolved : ndarray of bool, shape (n_lines,)
        The lines the records resolve (:meth:`SidebandLines.resolved`); only they are counted.
    rise_db : float
        A line has risen when it is more than this above the reference [dB] (default 6).

    Returns
    -------
    SidebandComparison
        Changes in dB, with a floor of 1e-12 of the largest amplitude so that an absent line gives a finite value.

    Raises
    ------
    InputError
        When ``amplitude`` is not 2-D or ``reference`` is not one of its rows.
    """
    amp = np.asarray(amplitude, dtype=float)
    if amp.ndim != 2 or not 0 <= int(reference) < amp.shape[0]:
        raise InputError(f"amplitude has shape {amp.shape} and reference = {reference}: need a row per record")
    res = np.asarray(resolved, dtype=bool)
    floor = 1e-12 * np.nanmax(amp)
    change = 20 * np.log10((amp + floor) / (amp[int(reference)] + floor))
    return SidebandComparison(
        change_db=change,
        lines_risen=np.sum(change[:, res] > rise_db, axis=1).astype(np.int32),
        median_change_db=np.nanmedian(change[:, res], axis=1),
    )
