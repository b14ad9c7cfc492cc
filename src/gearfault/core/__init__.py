"""Foundation layer: errors, validation helpers, errata, canonical JSON and typing aliases.

Nothing here imports any other gearfault layer. Every other layer raises the errors of
:mod:`gearfault.core.errors` (the package exports them), checks its inputs with
:mod:`gearfault.core.validation`, and the artefact writers use the atomic files, canonical JSON and
errata registry.

Errors
------
GearfaultError
    Base class of every error gearfault raises on purpose.
InputError
    An invalid parameter or array passed to a library function (also a ``ValueError``).
GeometryError
    A gear set violating a geometric condition (an :class:`InputError`).
ConfigError
    An invalid configuration file or value (also a ``ValueError``).
ArtefactError
    A missing, foreign, corrupt or wrong-schema netCDF artefact (also an ``OSError``).

Validation
----------
require_int, require_real, require_bool
    A value as an ``int`` within optional bounds, a finite ``float``, or a genuine ``bool``.
require_positive, require_non_negative, require_in_open_interval
    A finite ``float`` that is > 0, >= 0, or strictly between two bounds.
require_choice
    A string that is one of the allowed values.
float_array
    A value as a float array, with an :class:`InputError` naming it when it is not numeric.
MAX_CONFIG_DEPTH
    The deepest nesting of mappings and lists a config file or ``--params`` may have (16).

Files and serialisation
-----------------------
atomic_path
    Context manager: write to a temporary file beside the target, then fsync and rename it.
temporary_path, remove_stale_temporaries
    The temporary file beside a target, and removal of those left by dead processes of this host.
write_text_atomic
    Write lines of text to a file atomically (UTF-8).
check_output_target, file_kind
    Refuse an output path that is a folder, device or FIFO; what a path is, from its mode, for messages.
library_write_error
    The cause of a write a library refused without an errno (netCDF's "HDF error"): a full disk, a
    file-size limit, a folder without write permission.
canonical_json
    JSON with sorted keys and no whitespace, the form that is hashed into artefacts.

Errata
------
ERRATA
    Id -> summary of every thesis misprint gearfault corrects (anchors of docs/ERRATA.md).
errata_attr
    The text of an artefact's ``errata`` attribute for some ids.

Packages and typing
-------------------
lazy_exports
    ``__all__``, ``__getattr__`` and ``__dir__`` of a package whose exports are imported lazily (PEP 562).
FloatArray, IntArray
    Type aliases of float64 and int64 numpy arrays, for signatures.
"""

from gearfault.core.errors import (
    ArtefactError,
    ConfigError,
    GearfaultError,
    GeometryError,
    InputError,
)

__all__ = ["ArtefactError", "ConfigError", "GearfaultError", "GeometryError", "InputError"]
