"""Foundation layer: errors, validation helpers, errata, canonical JSON and typing aliases.

Nothing here imports any other gearfault layer.
"""

from gearfault.core.errors import (
    ArtefactError,
    ConfigError,
    GearfaultError,
    GeometryError,
    InputError,
)

__all__ = ["ArtefactError", "ConfigError", "GearfaultError", "GeometryError", "InputError"]
