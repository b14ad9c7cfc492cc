"""Schema names and versions of every artefact gearfault writes, in one table.

An artefact's ``gearfault_schema`` attribute is ``<name>/<version>``; the version is bumped when the artefact's content
changes, and each Snakemake rule takes its schema as a parameter, so that a bumped version reruns the rule. This
module holds strings only: the workflow plans the DAG from it without importing xarray. The codecs that write and
read each schema are in :mod:`gearfault.io.codecs`.
"""

from __future__ import annotations

# verification (gearfault.io.codecs.verification)
SCHEMA_KINEMATICS = "gearfault.verification.kinematics/1"
SCHEMA_MODAL = "gearfault.verification.modal_table/1"
SCHEMA_PHASING = "gearfault.verification.mesh_phasing/1"
# spur pair (gearfault.io.codecs.dynamics)
SCHEMA_SPUR_STIFFNESS = "gearfault.spur.mesh_stiffness/1"
SCHEMA_SPUR_CASE = "gearfault.spur.case/1"
SCHEMA_SPUR_CONVERGENCE = "gearfault.spur.convergence/1"
SCHEMA_SPUR_COMPARISON = "gearfault.spur.comparison/1"
# planetary simulations (gearfault.io.codecs.dynamics)
SCHEMA_PLANETARY_CASE = "gearfault.planetary.case/2"
SCHEMA_PLANETARY_SIDEBANDS = "gearfault.planetary.sidebands/2"
SCHEMA_PLANETARY_VALIDATION = "gearfault.planetary.validation/2"
# measured-data path (gearfault.io.codecs.measured)
SCHEMA_RIG = "gearfault.measured.recording/4"
SCHEMA_TSA = "gearfault.measured.tsa/3"
SCHEMA_SPECTRA = "gearfault.measured.spectra/2"
SCHEMA_CWT = "gearfault.measured.cwt/1"
SCHEMA_SIDEBANDS = "gearfault.measured.sidebands/1"
# FS-TAR models (gearfault.io.codecs.fstar)
SCHEMA_GRID = "gearfault.fstar.order_grid/3"
SCHEMA_MODEL = "gearfault.fstar.model/2"
SCHEMA_PSD = "gearfault.fstar.psd/1"
# diagnosis (gearfault.io.codecs.diagnosis)
SCHEMA_DISTANCE = "gearfault.diagnosis.distance/5"
SCHEMA_LOCALIZATION = "gearfault.diagnosis.localization/3"
SCHEMA_STUDY_JOB = "gearfault.diagnosis.study_job/4"
SCHEMA_STUDY = "gearfault.diagnosis.detection_study/4"
SCHEMA_STUDY_REFERENCE = "gearfault.diagnosis.study_reference/2"
SCHEMA_CALIBRATION = "gearfault.diagnosis.calibration/6"
SCHEMA_ASSESSMENT = "gearfault.diagnosis.assessment/6"
SCHEMA_DETECTION = "gearfault.diagnosis.detection/6"
SCHEMA_TREND = "gearfault.diagnosis.trend/6"
SCHEMA_BLIND_TRIAL = "gearfault.diagnosis.blind_trial/6"


def schema_name(schema: str) -> str:
    """The name of a schema without its version: ``gearfault.fstar.model/2`` -> ``gearfault.fstar.model``.

    Parameters
    ----------
    schema : str
        A ``<name>/<version>`` string such as :data:`SCHEMA_MODEL`; a string without ``/`` is returned unchanged.

    Returns
    -------
    str
        The part before the first ``/``.
    """
    return schema.split("/")[0]
