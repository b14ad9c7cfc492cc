"""gearfault: fault detection of planetary gearboxes.

Dynamic models, signal processing and non-stationary time-series models that
reproduce, and go beyond, the thesis *Fault detection of a planetary gear
system based on non-linear dynamic modeling and vibration signals via
non-stationary time series models*.

The public API lives in the sub-packages:

- :mod:`gearfault.gears` -- gear-set geometry, kinematics and mesh phasing;
- :mod:`gearfault.dynamics` -- lumped-parameter models and modal analysis;
- :mod:`gearfault.io` -- netCDF artefacts and configuration;
- :mod:`gearfault.stages` -- one function per workflow step.
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("gearfault")
except PackageNotFoundError:  # pragma: no cover - running from a bare source tree
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
