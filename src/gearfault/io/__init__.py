"""Input and output: netCDF artefacts, configuration, readers and recordings.

This layer is the only one that imports xarray, netCDF4 and yaml.
"""

from gearfault.io.artefacts import read_artefact, write_artefact
from gearfault.io.config import load_yaml, validate_config

__all__ = ["load_yaml", "read_artefact", "validate_config", "write_artefact"]
