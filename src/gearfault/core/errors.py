"""The project's exception types.

Every error a user can provoke with bad input is one of these. Each message names
the offending key or file, the value it got and what would be valid, so that the
command line can print it as one line without a traceback.
"""


class GearfaultError(Exception):
    """Base class of every error gearfault raises on purpose."""


class InputError(GearfaultError, ValueError):
    """A parameter or array passed to a library function is invalid."""


class GeometryError(InputError):
    """A gear set violates a geometric condition (concentricity, assembly, contact ratio)."""


class ConfigError(GearfaultError, ValueError):
    """A configuration file or value is invalid."""


class ArtefactError(GearfaultError, OSError):
    """A netCDF artefact is missing, foreign, corrupt or of the wrong schema."""
