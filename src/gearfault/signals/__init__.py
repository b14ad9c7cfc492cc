"""Signal processing: spectra and waveform statistics, angle-domain averaging and condition indicators.

A :class:`Recording` holds one channel and a :class:`SpeedReference` (tacho pulses, a nominal speed or a
sampled angle) that counts the revolutions of one shaft. The angle-domain functions resample the record on
that shaft's angle and average it (time-synchronous average, McFadden planet separation) or keep it whole
(order tracking); spectra, sideband lines and indicators are read from the results. The package sits on
:mod:`gearfault.core` alone; the diagnosis, rig and workflow layers build on it.

Recordings and speed references
-------------------------------
Recording
    One measured or synthetic channel with its sampling rate [Hz], tacho and speed reference.
SpeedReference
    How the revolutions of a shaft are counted over a record; carried to another shaft by a speed ratio.
SpeedKind, SPEED_KINDS
    The kinds of speed reference: ``"pulses"``, ``"nominal"`` and ``"angle"``.
pulse_times_from_tacho
    Tacho waveform to rising-edge pulse times [s].
check_pulses
    Validate tacho pulse times (at least 2, increasing, no jump in speed).
revolution_times
    Cubic spline t(r) [s] through the pulses, with fractional pulses per revolution.

The angle refined from the vibration (gearfault.signals.refinement)
--------------------------------------------------------------------
refine_speed, RefinedSpeed
    The shaft angle from the phase of a strong gear-mesh line, seeded by a tacho or a nominal speed
    (computed order tracking), and its result: the reference, the line, and how much of it was gathered.
BAND_FRACTIONS, STORED_SAMPLES_PER_REV
    The demodulation band of the first and later passes as fractions of the line spacing; angle samples
    per revolution kept in the refined reference.

Angle-domain averaging and order tracking
-----------------------------------------
synchronous_average, SynchronousAverage
    Time-synchronous average over periods of whole reference revolutions, and its result (with regular,
    residual and difference signals and an order spectrum).
order_track, OrderTracked
    The record resampled at equal angle steps (computed order tracking), and its result.
planet_separation, PlanetSeparatedAverages
    McFadden's windowed averages per planet and for the sun, and their result.
planet_separation.planet_pass_angle
    The carrier angle of a planet pass from the mesh band's envelope: ``sensor_angle_rad`` when it is unknown.
Window, planet_separation.WINDOWS
    The planet-separation windows: ``"hann"``, ``"tukey"`` and ``"rectangular"``.
resample_at
    A signal evaluated at fractional sample positions, block by block.
Interpolation, INTERPOLATIONS
    The interpolation methods: ``"linear"``, ``"cubic"`` and ``"bandlimited"``.
check_grid, MAX_GRID_PER_SAMPLE
    Refuse an angle grid of more than 64 points per sample of the record.
MAX_SAMPLES_PER_REV
    Largest angle grid per revolution an average or order tracking accepts [1/rev].
checked_signal
    A record as a finite 1-D float array, or an error naming it.

Spectra and sidebands
---------------------
amplitude_spectrum, spectra.WINDOWS
    Single-sided amplitude spectrum of a real signal; rectangular, Hann or flat-top window.
harmonic_amplitudes
    Amplitudes at multiples of a fundamental [Hz].
sideband_lines, SidebandLines
    The sideband family k f_m + l f_c + p f_s in carrier orders, with labels and healthy pattern.
line_amplitudes
    The largest amplitude within a tolerance of each line.
sideband_comparison, SidebandComparison
    Each record's lines against a reference record's, in dB.

Condition indicators
--------------------
waveform_statistics, WaveformStatistics
    RMS, peak, crest factor and kurtosis of a waveform.
gear_indicators, GearIndicators
    RMS, kurtosis, crest factor, FM0, FM4, M6A, M8A, NA4 and ER of a synchronous average.

Filtering and time-frequency analysis
-------------------------------------
bandpass
    Zero-phase Butterworth band-pass (second-order sections).
cwt_scalogram, Scalogram
    CWT with the bump, Morlet or Morse wavelet (ssqueezepy) and a cone of influence [Hz], and its result.
WaveletName
    The wavelets: ``"bump"``, ``"morlet"`` and ``"gmw"``.
"""

from gearfault.signals.angle import pulse_times_from_tacho
from gearfault.signals.cwt import Scalogram, cwt_scalogram
from gearfault.signals.filtering import bandpass
from gearfault.signals.indicators import GearIndicators, gear_indicators
from gearfault.signals.planet_separation import PlanetSeparatedAverages, planet_separation
from gearfault.signals.recording import Recording
from gearfault.signals.spectra import (
    SidebandComparison,
    SidebandLines,
    amplitude_spectrum,
    harmonic_amplitudes,
    line_amplitudes,
    sideband_comparison,
    sideband_lines,
)
from gearfault.signals.speed import SpeedReference
from gearfault.signals.statistics import WaveformStatistics, waveform_statistics
from gearfault.signals.synchronous_average import (
    OrderTracked,
    SynchronousAverage,
    order_track,
    resample_at,
    synchronous_average,
)

__all__ = [
    "GearIndicators",
    "OrderTracked",
    "PlanetSeparatedAverages",
    "Recording",
    "Scalogram",
    "SidebandComparison",
    "SidebandLines",
    "SpeedReference",
    "SynchronousAverage",
    "WaveformStatistics",
    "amplitude_spectrum",
    "bandpass",
    "cwt_scalogram",
    "gear_indicators",
    "harmonic_amplitudes",
    "line_amplitudes",
    "order_track",
    "planet_separation",
    "pulse_times_from_tacho",
    "resample_at",
    "sideband_comparison",
    "sideband_lines",
    "synchronous_average",
    "waveform_statistics",
]
