"""Input and output: netCDF artefacts, configuration, readers and recordings.

This layer is the only one that imports xarray, netCDF4 and yaml.
"""

from __future__ import annotations

from gearfault.core.lazy import lazy_exports

# Lazy (PEP 562): Snakemake parses the Snakefile with gearfault.io.config only, so it does not pay for xarray.
_EXPORTS = {
    "load_yaml": "gearfault.io.config",
    "read_artefact": "gearfault.io.artefacts",
    "validate_config": "gearfault.io.config",
    "write_artefact": "gearfault.io.artefacts",
}
__all__, __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
