"""Time-synchronous averaging in the angle domain.

The record is resampled at equal angle steps of the reference shaft (from tacho
pulses, through the spline of :mod:`gearfault.signals.angle`, or from a nominal
speed), cut into periods of ``revs_per_average`` revolutions and averaged.
``revs_per_average = 1`` is the thesis's one-revolution TSA; for a planet-tooth
fault use the hunting period (24 carrier revolutions for 23/24/73), which keeps
the fault energy that a one-revolution average spreads out.

Interpolation between samples (RMS error on a tone at 51.2 kHz, measured in
``tests/signals/test_synchronous_average.py``):

==============  ==========  ===========  =========================================
method          1 kHz       10 kHz       how
==============  ==========  ===========  =========================================
``linear``      0.1 %       13 %         :func:`numpy.interp`
``cubic``       ~0          0.6 %        not-a-knot :class:`scipy.interpolate.CubicSpline`
``bandlimited`` < 0.01 %    < 0.01 %     4x polyphase windowed-sinc oversampling
                                         (:func:`scipy.signal.resample_poly`, Kaiser
                                         beta 8, 16 zero crossings), then cubic
==============  ==========  ===========  =========================================

``bandlimited`` passes content up to about 0.8 x Nyquist unchanged (the
anti-imaging filter's transition band lies above). Every method works on blocks
of the record, so memory stays bounded on long recordings.
"""

from __future__ import annotations

from dataclasses import dataclass
from functools import cache
from typing import Any, Literal

import numpy as np

from gearfault.core.errors import InputError
from gearfault.core.typing import FloatArray
from gearfault.core.validation import require_choice, require_int, require_positive
from gearfault.signals.speed import SpeedReference

Interpolation = Literal["linear", "cubic", "bandlimited"]
INTERPOLATIONS: tuple[str, ...] = ("linear", "cubic", "bandlimited")
_BLOCK = 1 << 18  # output samples per interpolation block
_MARGIN = 64  # input samples either side of a block (spline end effects and the FIR's half length decay well inside)
_OVERSAMPLE = 4
_HALF_LOBES = 16
#: Most angle-grid points an average may interpolate per sample of the record. Far more only interpolates
#: between the same samples; it comes from a wrong speed reference or angle grid, and would run out of memory.
MAX_GRID_PER_SAMPLE = 64
MAX_SAMPLES_PER_REV = 1 << 24


def check_grid(points: float, n_samples: int, name: str, *, what: str, reference: str) -> None:
    """Refuse an angle grid of more than :data:`MAX_GRID_PER_SAMPLE` points per sample of the record.

    Parameters
    ----------
    points : float
        Angle-grid points the computation would interpolate.
    n_samples : int
        Samples of the record (0 counts as 1).
    name : str
        Name of the recording in the message.
    what : str
        The computation, for the message (``"order tracking"``, ``"planet separation"`` ...).
    reference : str
        The speed reference as :meth:`SpeedReference.describe` gives it, for the message.

    Raises
    ------
    InputError
        When ``points`` exceeds ``MAX_GRID_PER_SAMPLE * n_samples``.
    """
    if points > MAX_GRID_PER_SAMPLE * max(n_samples, 1):
        raise InputError(
            f"{name}: {what} would interpolate {points:.3g} angle-grid points from {n_samples} samples "
            f"({points / max(n_samples, 1):.3g} per sample, limit {MAX_GRID_PER_SAMPLE}; the speed reference is "
            f"{reference}): check the speed reference (pulses_per_rev, nominal_speed_hz) or lower the angle grid "
            "(samples_per_rev, samples_per_tooth)"
        )


def resample_at(x: FloatArray, positions: FloatArray, *, interpolation: Interpolation = "cubic") -> FloatArray:
    """``x`` evaluated at fractional sample ``positions`` (ascending), block by block.

    Parameters
    ----------
    x : ndarray, shape (n,)
        Samples of the record (any unit).
    positions : ndarray, shape (m,)
        Ascending positions in samples, inside ``[0, n - 1]`` (1e-6 of a sample beyond either end is
        tolerated).
    interpolation : {"linear", "cubic", "bandlimited"}
        One of :data:`INTERPOLATIONS` (see the module's table).

    Returns
    -------
    ndarray, shape (m,)
        ``x`` interpolated at ``positions``, in the unit of ``x``.

    Raises
    ------
    InputError
        When ``interpolation`` is not one of :data:`INTERPOLATIONS`, or a position is not finite or lies
        outside the record.
    """
    require_choice(interpolation, INTERPOLATIONS, "interpolation")
    a = np.asarray(x, dtype=float)
    pos = np.asarray(positions, dtype=float)
    if pos.size and not (np.all(np.isfinite(pos)) and pos.min() >= -1e-6 and pos.max() <= a.size - 1 + 1e-6):
        bad = pos[~(np.isfinite(pos) & (pos >= -1e-6) & (pos <= a.size - 1 + 1e-6))][0]
        raise InputError(
            f"resampling position {bad:.6g} lies outside the {a.size}-sample record (0 to {a.size - 1}): the speed "
            "reference does not match the record (pulse times beyond its end, or a wrong pulses_per_rev?)"
        )
    import scipy.interpolate  # imported where used (docs/CONVENTIONS.md, Imports)

    out = np.empty(pos.size)
    for b0 in range(0, pos.size, _BLOCK):
        p = pos[b0 : b0 + _BLOCK]
        i0 = max(int(np.floor(p[0])) - _MARGIN, 0)
        i1 = min(int(np.ceil(p[-1])) + _MARGIN + 1, a.size)
        seg = a[i0:i1]
        if interpolation == "linear":
            out[b0 : b0 + p.size] = np.interp(p - i0, np.arange(seg.size), seg)
        elif interpolation == "cubic":
            out[b0 : b0 + p.size] = scipy.interpolate.CubicSpline(np.arange(seg.size), seg)(p - i0)
        else:
            import scipy.signal  # the band-limited path only

            up = scipy.signal.resample_poly(seg, _OVERSAMPLE, 1, window=_fir())
            grid = np.arange(up.size) / _OVERSAMPLE
            out[b0 : b0 + p.size] = scipy.interpolate.CubicSpline(grid, up)(p - i0)
    return out


@cache
def _fir() -> FloatArray:
    """The band-limited interpolation's 4x oversampling low-pass: 16 lobes each side, Kaiser window (beta 8)."""
    import scipy.signal  # imported where used (docs/CONVENTIONS.md, Imports)

    fir = scipy.signal.firwin(2 * _HALF_LOBES * _OVERSAMPLE + 1, 1.0 / _OVERSAMPLE, window=("kaiser", 8.0))
    fir.flags.writeable = False  # shared by every call
    return fir


@dataclass(frozen=True)
class SynchronousAverage:
    """Result of :func:`synchronous_average`.

    Attributes
    ----------
    average : ndarray, shape (revs_per_average * samples_per_rev,)
        The average over one averaging period, on the angle grid (units of the signal).
    angle_rev : ndarray, same shape
        Reference-shaft angle of each sample [rev], from the first pulse (0 to ``revs_per_average``).
    n_averages : int
        Number of periods averaged.
    samples_per_rev : int
        Angle-grid points per reference revolution [1/rev].
    revs_per_average : int
        Reference revolutions in one averaging period.
    """

    average: FloatArray
    angle_rev: FloatArray
    n_averages: int
    samples_per_rev: int
    revs_per_average: int

    def _keep(self, orders: FloatArray) -> FloatArray:
        """The average with only the given shaft orders (per reference revolution) kept."""
        c = np.fft.rfft(self.average)
        k = np.fft.rfftfreq(self.average.size, d=1.0 / self.samples_per_rev)  # orders per revolution
        # bins are 1 / revs_per_average apart, so an order keeps at most the bin nearest to it (each order's
        # nearest bin, checked, instead of a pass over every bin per order: hundreds of orders with every harmonic)
        o = np.atleast_1d(np.asarray(orders, dtype=float))
        idx = np.rint(o * self.revs_per_average).astype(np.int64)
        ok = (idx >= 0) & (idx < c.size)
        idx, o = idx[ok], o[ok]
        idx = idx[np.abs(k[idx] - o) < 0.5 / self.revs_per_average]
        mask = np.zeros(c.size, dtype=bool)
        mask[idx] = True
        return np.fft.irfft(np.where(mask, c, 0), n=self.average.size)

    def mesh_harmonics(self, mesh_order: float, n_harmonics: int | None = None) -> int:
        """How many mesh harmonics k x mesh_order the regular, residual and difference signals take: every one
        the average holds below its Nyquist order (``samples_per_rev / 2``) when ``n_harmonics`` is None.

        Parameters
        ----------
        mesh_order : float
            Mesh order per reference revolution [1/rev], > 0.
        n_harmonics : int, optional
            A count to use instead, >= 1.

        Returns
        -------
        int
            The count, at least 1.

        Raises
        ------
        InputError
            When ``mesh_order`` is not positive or ``n_harmonics`` is not an integer >= 1.
        """
        m = require_positive(mesh_order, "mesh_order")
        if n_harmonics is not None:
            return require_int(n_harmonics, "n_harmonics", minimum=1)
        return max(1, int(np.floor((self.samples_per_rev / 2) / m)))

    def _line_orders(
        self, mesh_order: float, n_harmonics: int | None, n_sidebands: int
    ) -> tuple[list[float], list[float]]:
        n_harmonics = self.mesh_harmonics(mesh_order, n_harmonics)
        mesh = [h * mesh_order for h in range(1, n_harmonics + 1)]
        shaft = [float(o) for o in range(1, n_sidebands + 1)]
        side = [m + s for m in mesh for s in range(-n_sidebands, n_sidebands + 1) if s != 0]
        return mesh + shaft, side

    def regular(self, *, mesh_order: float, n_harmonics: int | None = None, n_sidebands: int = 1) -> FloatArray:
        """Regular signal: the mesh harmonics k x mesh_order, their +-n_sidebands orders and the first
        n_sidebands shaft orders (MATLAB ``tsaregular``; orders of the reference shaft).

        Each order keeps the spectral bins within half a bin (``0.5 / revs_per_average``) of it.

        Parameters
        ----------
        mesh_order : float
            Mesh order per reference revolution [1/rev] (Z_r for a carrier TSA), > 0.
        n_harmonics : int, optional
            Mesh harmonics k = 1..n_harmonics, >= 1; None (default) takes every harmonic the average holds
            (:meth:`mesh_harmonics`): a band-passed record holds nothing above the band's edge, so that is every
            harmonic below it. A fixed count suits one gearbox: a real one carries many more than three.
        n_sidebands : int
            Sidebands kept either side of each harmonic, and shaft orders 1..n_sidebands kept, >= 0.

        Returns
        -------
        ndarray, shape like :attr:`average`
            The regular signal, in the unit of the average.

        Raises
        ------
        InputError
            When ``mesh_order`` is not positive, or ``n_harmonics`` or ``n_sidebands`` is not an integer in its
            range.
        """
        main, side = self._line_orders(mesh_order, n_harmonics, require_int(n_sidebands, "n_sidebands", minimum=0))
        return self._keep(np.array(main + side))

    def residual(self, *, mesh_order: float, n_harmonics: int | None = None, n_sidebands: int = 1) -> FloatArray:
        """Residual signal: the average less its mesh harmonics and shaft orders (MATLAB ``tsaresidual``).

        Removed are the mesh harmonics k x mesh_order (k = 1..n_harmonics, every one by default) and the shaft orders
        1..n_sidebands, not the sidebands of the harmonics; the mean stays.

        Parameters
        ----------
        mesh_order, n_harmonics, n_sidebands
            As for :meth:`regular`.

        Returns
        -------
        ndarray
            The residual signal, of the shape and unit of :attr:`average`: what a tooth fault adds to the
            gear's regular meshing, with the sidebands and any noise.

        Raises
        ------
        InputError
            As for :meth:`regular`.
        """
        main, _ = self._line_orders(mesh_order, n_harmonics, require_int(n_sidebands, "n_sidebands", minimum=0))
        return self.average - self._keep(np.array(main))

    def difference(self, *, mesh_order: float, n_harmonics: int | None = None, n_sidebands: int = 1) -> FloatArray:
        """Difference signal: the average less the regular signal (MATLAB ``tsadifference``).

        Parameters
        ----------
        mesh_order, n_harmonics, n_sidebands
            Define the regular signal (:meth:`regular`) that is taken away.

        Returns
        -------
        ndarray
            ``average - regular(...)``, shaped like :attr:`average` and in its unit.

        Raises
        ------
        InputError
            When :meth:`regular` refuses the counts.
        """
        return self.average - self.regular(mesh_order=mesh_order, n_harmonics=n_harmonics, n_sidebands=n_sidebands)

    def order_spectrum(self) -> tuple[FloatArray, FloatArray]:
        """Amplitude spectrum against the reference shaft's order (cycles per revolution).

        Rectangular window over the averaging period, single-sided (as
        :func:`~gearfault.signals.spectra.amplitude_spectrum` with ``window="rect"``); the order step is
        ``1 / revs_per_average``.

        Returns
        -------
        order : ndarray, shape (n // 2 + 1,)
            Orders of the reference shaft [1/rev], n being the length of :attr:`average`.
        amplitude : ndarray, shape (n // 2 + 1,)
            Line amplitudes, in the unit of the average.
        """
        n = self.average.size
        amp = np.abs(np.fft.rfft(self.average)) / n
        amp[1 : (n + 1) // 2] *= 2
        return np.fft.rfftfreq(n, d=1.0 / self.samples_per_rev), amp


@dataclass(frozen=True)
class OrderTracked:
    """A record resampled at equal angle steps of the reference shaft (:func:`order_track`).

    Attributes
    ----------
    signal : ndarray, shape (n_revs * samples_per_rev,)
        The record on the angle grid, in the unit of the input signal.
    samples_per_rev : int
        Angle-grid points per reference revolution [1/rev].
    n_revs : int
        Whole revolutions resampled, from the first pulse (or t = 0 at a nominal speed).
    duration_s : float
        Time those revolutions took [s].
    """

    signal: FloatArray
    samples_per_rev: int
    n_revs: int
    duration_s: float

    @property
    def mean_speed_hz(self) -> float:
        """Mean speed of the reference shaft over the tracked revolutions [Hz]."""
        return self.n_revs / self.duration_s


def checked_signal(x: FloatArray, name: str) -> FloatArray:
    """The signal as a 1-D float array of finite samples, or an error naming the recording.

    Parameters
    ----------
    x : ndarray, shape (n,)
        The record (any unit).
    name : str
        Name of the recording in error messages.

    Returns
    -------
    ndarray, shape (n,)
        ``x`` as a float array.

    Raises
    ------
    InputError
        When ``x`` is not 1-D, has fewer than 4 samples, or holds NaN or Inf.
    """
    a = np.asarray(x, dtype=float)
    if a.ndim != 1:
        raise InputError(f"{name}: signal has shape {a.shape}; need a 1-D signal")
    if a.size < 4:
        raise InputError(f"{name}: signal has {a.size} sample(s); an angle-domain average needs far more")
    if not np.all(np.isfinite(a)):
        raise InputError(f"{name}: the signal contains {int(np.sum(~np.isfinite(a)))} NaN or Inf samples")
    return a


def _checked_speed(speed: SpeedReference, name: str) -> SpeedReference:
    if not isinstance(speed, SpeedReference):
        raise InputError(
            f"{name}: speed = {speed!r}: pass a gearfault.signals.SpeedReference (SpeedReference.from_pulses, "
            ".from_nominal_speed or .from_angle)"
        )
    return speed


def _prepared(
    x: FloatArray,
    fs_hz: float,
    samples_per_rev: int,
    interpolation: str,
    speed: SpeedReference,
    max_speed_jump: float,
    name: str,
) -> tuple[FloatArray, float, int, Any, float]:
    """The checked inputs of an angle-domain resampling: (signal, fs, samples per rev, t(r), revolutions)."""
    fs = require_positive(fs_hz, "fs_hz")
    spr = require_int(samples_per_rev, "samples_per_rev", minimum=8, maximum=MAX_SAMPLES_PER_REV)
    require_choice(interpolation, INTERPOLATIONS, "interpolation")
    ref = _checked_speed(speed, name)
    a = checked_signal(x, name)
    t_of_rev, total_revs = ref.revolutions(duration_s=(a.size - 1) / fs, max_speed_jump=max_speed_jump, name=name)
    return a, fs, spr, t_of_rev, total_revs


def order_track(
    x: FloatArray,
    *,
    fs_hz: float,
    speed: SpeedReference,
    samples_per_rev: int = 8192,
    interpolation: Interpolation = "cubic",
    max_speed_jump: float = 0.2,
    name: str = "signal",
) -> OrderTracked:
    """Resample ``x`` at ``samples_per_rev`` equal angle steps per reference revolution (computed order tracking).

    Takes the same speed reference and interpolation as :func:`synchronous_average`; the result's
    spectrum is in shaft orders and keeps the non-synchronous content that averaging removes.

    Parameters
    ----------
    x : ndarray, shape (n,)
        The record.
    fs_hz : float
        Its sampling rate [Hz].
    speed : SpeedReference
        Revolutions of the shaft whose orders the result is in.
    samples_per_rev : int
        Angle-grid points per revolution [1/rev], 8 to :data:`MAX_SAMPLES_PER_REV`.
    interpolation, max_speed_jump, name
        As for :func:`synchronous_average`.

    Returns
    -------
    OrderTracked
        The resampled record, its samples per revolution, whole revolutions and their duration.

    Raises
    ------
    InputError
        When the signal, the speed reference or a setting is refused (as by :func:`synchronous_average`), the
        record covers less than one whole revolution, or the grid has too many points per sample.
    """
    a, fs, spr, t_of_rev, total_revs = _prepared(x, fs_hz, samples_per_rev, interpolation, speed, max_speed_jump, name)
    n_revs = int(np.floor(total_revs + 1e-9))
    ref = speed.describe(a.size / fs)
    if n_revs < 1:
        raise InputError(
            f"{name}: the record covers {total_revs:.2f} revolutions; order tracking needs at least 1 (revolutions "
            f"counted from {ref}): record longer, or check the speed reference"
        )
    check_grid(n_revs * spr, a.size, name, what="order tracking", reference=ref)
    y = resample_at(a, t_of_rev(np.arange(n_revs * spr) / spr) * fs, interpolation=interpolation)
    t0, t1 = t_of_rev(np.array([0.0, float(n_revs)]))
    return OrderTracked(signal=y, samples_per_rev=spr, n_revs=n_revs, duration_s=float(t1 - t0))


def synchronous_average(
    x: FloatArray,
    *,
    fs_hz: float,
    speed: SpeedReference,
    samples_per_rev: int = 8192,
    revs_per_average: int = 1,
    interpolation: Interpolation = "cubic",
    max_speed_jump: float = 0.2,
    name: str = "signal",
) -> SynchronousAverage:
    """Time-synchronous average of ``x`` over periods of ``revs_per_average`` reference revolutions.

    Parameters
    ----------
    x : ndarray, shape (n,)
        Signal sampled at ``fs_hz``.
    fs_hz : float
        Sampling rate [Hz].
    speed : SpeedReference
        Revolutions of the averaged shaft: tacho pulses (carried over with :meth:`SpeedReference.on_shaft` when the
        tacho is on another shaft), a nominal speed (revolution 0 at t = 0) or a sampled angle.
    samples_per_rev : int
        Angle-grid points per revolution [1/rev], 8 to :data:`MAX_SAMPLES_PER_REV` (a power of two >= fs / f_rot
        is advisable).
    revs_per_average : int
        Revolutions per averaging period, >= 1.
    interpolation : {"linear", "cubic", "bandlimited"}
        How the signal is sampled between its samples: cubic keeps the error below 1 % up to fs/5,
        bandlimited below 0.01 % up to 0.4 fs (see the module's table).
    max_speed_jump : float
        Largest relative change between successive pulse intervals [-] (tacho pulses only).
    name : str
        Name of the recording in error messages.

    Returns
    -------
    SynchronousAverage
        The average over ``n_averages`` whole periods, from r = 0; a trailing partial period is dropped.

    Raises
    ------
    InputError
        When a number is out of range, ``speed`` is not a :class:`SpeedReference` or refuses the record
        (:meth:`SpeedReference.revolutions`), the signal is not a finite 1-D array of 4+ samples, the record
        covers fewer than two periods, or the grid exceeds :data:`MAX_GRID_PER_SAMPLE` points per sample.
    """
    k = require_int(revs_per_average, "revs_per_average", minimum=1, maximum=1 << 30)
    a, fs, spr, t_of_rev, total_revs = _prepared(x, fs_hz, samples_per_rev, interpolation, speed, max_speed_jump, name)
    n_avg = int(np.floor(total_revs / k + 1e-9))
    ref = speed.describe(a.size / fs)
    if n_avg < 2:
        raise InputError(
            f"{name}: the record covers {total_revs:.2f} revolutions; averaging over {k} revolution(s) needs at "
            f"least {2 * k} (two periods; revolutions counted from {ref}): record longer, or check the speed "
            "reference"
        )
    check_grid(n_avg * k * spr, a.size, name, what="the synchronous average", reference=ref)
    times = t_of_rev(np.arange(n_avg * k * spr) / spr)
    y = resample_at(a, times * fs, interpolation=interpolation)
    avg = y.reshape(n_avg, k * spr).mean(axis=0)
    return SynchronousAverage(
        average=avg, angle_rev=np.arange(k * spr) / spr, n_averages=n_avg, samples_per_rev=spr, revs_per_average=k
    )
