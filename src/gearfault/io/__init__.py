"""Input and output: netCDF artefacts, configuration, readers and recordings.

This layer is the only one that imports xarray, netCDF4 and yaml. A stage reads its config
(:mod:`~gearfault.io.config`), builds its models from it (:mod:`~gearfault.io.models`), reads vibration
recordings (:mod:`~gearfault.io.readers`), and writes what it computed as a record through its codec
(:mod:`~gearfault.io.codecs`), which stores it as a netCDF artefact (:mod:`~gearfault.io.artefacts`) under a
versioned schema (:mod:`~gearfault.io.schemas`). Rerun recordings (:mod:`~gearfault.io.recordings`) read the
artefacts back and never feed a stage. ``load_yaml``, ``validate_config``, ``read_artefact`` and
``write_artefact`` are importable from :mod:`gearfault.io` itself, lazily (PEP 562): Snakemake parses the
Snakefile with :mod:`gearfault.io.config` only, so it does not pay for xarray.

Subpackages
-----------
codecs
    One record type, dataset pair and codec per artefact kind, and :func:`~gearfault.io.codecs.read_any`.
readers
    Readers and writers of vibration recordings (CSV/TSV, NPY/NPZ, MAT, WAV, HDF5, netCDF, TDMS).

Artefacts
---------
write_artefact, read_artefact
    Write a dataset as a netCDF artefact, atomically, with CF and provenance attributes; read one back,
    checked to be an unaltered gearfault artefact of the expected schema.
config_sha256
    sha256 of a config's canonical JSON (the ``config_sha256`` attribute).
package_versions, git_commit, source_commit
    Provenance: installed versions of the packages that shape results, and the source tree's commit.
CONVENTIONS, ARTEFACT_FORMAT_VERSION, PROVENANCE_PACKAGES
    The CF version declared, the version of the attribute scheme, the packages whose versions are recorded.

Schemas
-------
schema_name
    A schema without its version (``gearfault.fstar.model/2`` -> ``gearfault.fstar.model``).
SCHEMA_KINEMATICS, SCHEMA_MODAL, SCHEMA_PHASING
    Verification artefacts: kinematics, Lin & Parker modal table, mesh phasing.
SCHEMA_SPUR_STIFFNESS, SCHEMA_SPUR_CASE, SCHEMA_SPUR_CONVERGENCE, SCHEMA_SPUR_COMPARISON
    Spur pair: mesh stiffness study, fault cases, step convergence, Parey comparison.
SCHEMA_PLANETARY_CASE, SCHEMA_PLANETARY_SIDEBANDS, SCHEMA_PLANETARY_VALIDATION
    Planetary simulations: cases, rising sideband lines, validation of the 15-DOF model.
SCHEMA_RIG, SCHEMA_TSA, SCHEMA_SPECTRA, SCHEMA_CWT, SCHEMA_SIDEBANDS
    Measured-data path: recording, synchronous averages, order spectra, CWT, sideband table.
SCHEMA_GRID, SCHEMA_MODEL, SCHEMA_PSD
    FS-TAR: BIC order grid, APD-refined model, frozen-time PSD.
SCHEMA_DISTANCE, SCHEMA_LOCALIZATION, SCHEMA_STUDY_REFERENCE, SCHEMA_STUDY_JOB, SCHEMA_STUDY
    Diagnosis: AR(infinity) distance, localisation, the detection study's references, jobs and summary.
SCHEMA_CALIBRATION, SCHEMA_ASSESSMENT, SCHEMA_DETECTION, SCHEMA_TREND
    Detection calibrated on the healthy recordings: the calibration, each condition's assessment, the table,
    and the table over a dated series.
SCHEMA_BLIND_TRIAL
    The blind trial of that calibrated chain on the synthetic rigs (both rigs, both transfer directions).

Configuration
-------------
load_yaml
    A YAML mapping from a file; errors name the file and line (duplicated or non-text keys, anchors and
    aliases, and nesting deeper than ``MAX_CONFIG_DEPTH`` refused).
validate_config
    A config checked against the schema, defaults filled in, every gear set and model built once.
config_schema, SCHEMA_PATH, MAX_CONFIG_DEPTH
    The config JSON schema (as a dict), the file it is read from, and the deepest nesting a config may have.
check_recording_paths
    Resolve a manifest's recordings and warn about any outside ``measured.data_folders``.
check_manifest_headers
    A manifest's recordings checked from their headers alone before any job runs: channels, rates (one rate
    for all), speed-reference kinds.
config_reference_markdown
    The config reference (docs/config-reference.md), generated from the schema.
log
    The logger of :mod:`gearfault.io.config` (data folders and resolved recording paths).

Models from a config
--------------------
named_gearset, gearset_from_config
    A :class:`~gearfault.gears.planetary.PlanetaryGearSet` by config key and name, or from its entry.
lin_parker_from_config
    The Lin & Parker model (degrees converted to radians).
spur_pair_from_config, spur_model_from_config
    The spur pair (profile shift X_1 = -X_2) and its 6-DOF model of one case.
planetary_model_from_config
    The rotational or 15-DOF planetary model of one case.
dynamic_rig_from_config
    The dynamic rig's parameters from the ``measured`` section.

Rerun recordings
----------------
Recorder
    One ``.rrd`` file, written atomically: series, points, maps, text and provenance.
record_spur, record_planetary, record_measured
    The recording of a spur case, a planetary simulation, or a measured condition from its artefacts.
spur_blueprint, planetary_blueprint, measured_blueprint
    Their default blueprints (one tab per stage).
angle_index, APPLICATION_ID
    Carrier angle [rev] as the millidegrees of the ``carrier_angle`` timeline; the Rerun application id.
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
