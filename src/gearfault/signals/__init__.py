"""Signal processing: spectra and waveform statistics.

Public API
----------
amplitude_spectrum
    Single-sided amplitude spectrum of a real signal.
harmonic_amplitudes
    Amplitudes at multiples of a fundamental.
waveform_statistics
    RMS, peak, crest factor and kurtosis.
synchronous_average
    Angle-domain time-synchronous average from tacho pulses or a nominal speed.
order_track
    The record resampled at equal angle steps (computed order tracking).
planet_separation
    McFadden's windowed averages per planet and for the sun.
sideband_lines, line_amplitudes
    The sideband family k f_m + l f_c + p f_s and the amplitude at each line.
gear_indicators
    RMS, kurtosis, crest factor, FM0, FM4, M6A, M8A, NA4 and ER of a synchronous average.
pulse_times_from_tacho
    Tacho waveform to pulse times.
bandpass
    Zero-phase Butterworth band-pass (second-order sections).
cwt_scalogram
    CWT with the bump, Morlet or Morse wavelet (ssqueezepy) and a cone of influence.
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
