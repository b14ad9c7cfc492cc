"""Signal processing: spectra and waveform statistics.

Public API
----------
amplitude_spectrum
    Single-sided amplitude spectrum of a real signal.
harmonic_amplitudes
    Amplitudes at multiples of a fundamental.
waveform_statistics
    RMS, peak, crest factor and kurtosis.
"""

from gearfault.signals.spectra import amplitude_spectrum, harmonic_amplitudes
from gearfault.signals.statistics import WaveformStatistics, waveform_statistics

__all__ = ["WaveformStatistics", "amplitude_spectrum", "harmonic_amplitudes", "waveform_statistics"]
