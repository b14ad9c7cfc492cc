"""gearfault: fault detection of planetary gearboxes.

Dynamic models, signal processing and non-stationary time-series models that
reproduce, and go beyond, the thesis *Fault detection of a planetary gear
system based on non-linear dynamic modeling and vibration signals via
non-stationary time series models*.

The public API lives in the subpackages, in layers: cli -> stages -> figures -> io -> rig -> {diagnosis, dynamics}
-> {signals, tsmodels, gears} -> core. A layer imports only the layers after it, and the packages of one braced
group do not import each other (import-linter's contract in pyproject.toml, run by ``make lint``). The science
layers (core, gears, dynamics, signals, tsmodels, diagnosis, rig) never import xarray, rerun, snakemake, matplotlib
or yaml: files, plots and the workflow belong to io, figures and stages. ``__version__`` is the installed
distribution's version.

Subpackages
-----------
core
    Foundation: errors, validation helpers, the errata registry, canonical JSON, atomic writes, lazy exports.
gears
    Gear-set geometry, kinematics, mesh phasing, mesh stiffness and tooth faults.
dynamics
    Lumped-parameter models (Lin & Parker, spur pair, rotational and 15-DOF planetary), integration, modal analysis.
signals
    Spectra, waveform statistics, filtering, synchronous averaging, order tracking, planet separation, CWT.
tsmodels
    Non-stationary time-series models: FS-TAR and FS-TARMA, order selection, APD refinement, PSD, AR distance.
diagnosis
    Fault detection and localisation (thesis section 7.2) and the detection study.
rig
    The built-in synthetic test rigs, analytic and dynamic (driven by the planetary model): recordings labelled
    synthetic.
io
    netCDF artefacts and their codecs, the config schema, models from a config, readers and Rerun recordings.
figures
    Figures drawn from artefacts (matplotlib) and the figure gallery.
stages
    One function per workflow step: read the input artefacts, compute, write one artefact.

Command line (:mod:`gearfault.cli`)
-----------------------------------
main, build_parser
    The ``gearfault`` command (also ``python -m gearfault``) and its argument parser: a sub-command per workflow
    stage, and config and report helpers.
log
    The command's logger (``gearfault.cli``).
"""

from importlib.metadata import PackageNotFoundError, version

try:
    __version__ = version("gearfault")
except PackageNotFoundError:  # pragma: no cover - running from a bare source tree
    __version__ = "0.0.0+unknown"

__all__ = ["__version__"]
