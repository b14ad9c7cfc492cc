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
from gearfault.signals.spectra import amplitude_spectrum, harmonic_amplitudes
from gearfault.signals.statistics import WaveformStatistics, waveform_statistics
from gearfault.signals.synchronous_average import SynchronousAverage, synchronous_average

__all__ = [
    "Scalogram",
    "SynchronousAverage",
    "WaveformStatistics",
    "amplitude_spectrum",
    "bandpass",
    "cwt_scalogram",
    "harmonic_amplitudes",
    "pulse_times_from_tacho",
    "synchronous_average",
    "waveform_statistics",
]
