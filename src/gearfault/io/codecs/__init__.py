"""Artefact codecs: one record type per artefact kind, one ``to_dataset``/``from_dataset`` pair, one schema.

A stage builds a record from what it computed and writes it with its codec; every reader (a later stage, a figure,
a Rerun recording, the reproduction table) reads the record back through the same codec. Variable and attribute
names therefore stand in one module per family, next to the layout tables that give their units and meaning.
Each family module also re-exports the ``SCHEMA_*`` constants of :mod:`gearfault.io.schemas` it writes. Below,
each entry names an artefact kind's record, its :class:`Codec` and the record <-> dataset pair the codec
bundles.

Any artefact
------------
codec_for
    The codec of a schema name (``gearfault.fstar.model`` or ``gearfault.fstar.model/2``).
read_any
    The record of any gearfault artefact, by its ``gearfault_schema`` attribute.
Codec
    One artefact kind: its schema, its record <-> dataset pair and its title; ``write``, ``read``, ``decode``.
Provenance
    Where a record read from an artefact came from (file, schema, config hash, commit, version).

Every artefact is CF-1.11 complete: each variable and coordinate has a ``long_name`` (recurring index coordinates
get theirs from one table when their codec gives none), udunits ``units``, CF flag attributes on its 0/1 flags,
and time coordinates in elapsed seconds with ``standard_name = "time"`` and ``axis = "T"``. Three encodings stand
in for what udunits cannot say: a level in dB has units ``"1"``, "level in dB" in its long name and
``decibel_reference`` / ``decibel_reference_units`` (what 0 dB is); a variable whose rows have units of their own
(a planetary case's DOFs, the kinematics' printed constants) has no ``units`` but ``units_variable``, the string
variable of each row's units; a time coordinate's units are ``s since 1970-01-01 00:00:00``, a nominal date
(the seconds count from the origin its long name names; the artefacts hold no dates).

Measured-data path (:mod:`~gearfault.io.codecs.measured`)
---------------------------------------------------------
RecordingArtefact, RECORDING, recording_to_dataset, recording_from_dataset
    A condition's record: one channel in SI units and its speed reference.
TsaArtefact, TSA, tsa_to_dataset, tsa_from_dataset
    Carrier TSA over one revolution and the long period, planet and sun averages and residuals.
SpectraArtefact, SPECTRA, spectra_to_dataset, spectra_from_dataset
    Order spectra and the sideband lines k f_m + l f_c + p f_s.
CwtArtefact, CWT, cwt_to_dataset, cwt_from_dataset
    The scalogram of the one-revolution TSA and its cone of influence [Hz].
SidebandsArtefact, SIDEBANDS, sidebands_to_dataset, sidebands_from_dataset
    The sideband table over conditions against the reference [dB].

FS-TAR models (:mod:`~gearfault.io.codecs.fstar`)
-------------------------------------------------
OrderGridArtefact, ORDER_GRID, grid_to_dataset, grid_from_dataset
    The BIC table over (n_a, p_a).
FstarModelArtefact, LongModel, FSTAR_MODEL, model_to_dataset, model_from_dataset
    The APD-refined model of the one-revolution TSA, and the long-average model.
PsdArtefact, PSD, psd_to_dataset, psd_from_dataset
    The frozen-time PSD map [dB] and the mesh harmonics over time.
ModelContext, SIGN_CONVENTION
    What every FS-TAR artefact says about the averages (condition, rate [Hz]), and the AR sign convention.

Diagnosis (:mod:`~gearfault.io.codecs.diagnosis`)
-------------------------------------------------
DistanceArtefact, DISTANCE, distance_to_dataset, distance_from_dataset
    AR(infinity) distance from the reference and the localisation evidence.
LocalizationArtefact, LOCALIZATION, localization_to_dataset, localization_from_dataset
    The localisation decisions over the conditions.
StudyReferenceArtefact, STUDY_REFERENCE, study_reference_to_dataset, study_reference_from_dataset
    A detection-study cell's healthy reference.
CalibrationArtefact, CALIBRATION, calibration_to_dataset, calibration_from_dataset
    The detection calibrated on the healthy recordings: reference, null distributions, thresholds, alignment.
AssessmentArtefact, ASSESSMENT, assessment_to_dataset, assessment_from_dataset
    One condition against the calibration: p-values, decisions, witnesses, location and reasoning.
DetectionArtefact, DETECTION, detection_to_dataset, detection_from_dataset
    Every condition's calibrated detection in one table.
TrendArtefact, TREND, trend_to_dataset, trend_from_dataset
    The calibrated detection over a dated series of recordings, with the first alarm.
BlindTrialArtefact, BLIND_TRIAL, blind_trial_to_dataset, blind_trial_from_dataset
    The blind trial of the calibrated chain: AUC, localisation accuracy and false alarms per (calibration rig,
    record rig) pair, and every record's answer.
StudyJobArtefact, STUDY_JOB, study_job_to_dataset, study_job_from_dataset
    The records of one study job.
StudyArtefact, STUDY, study_to_dataset, study_from_dataset
    The whole detection study: records and detection quality.
StudyCell
    The (SNR [dB], speed fluctuation) cell a study reference or job belongs to.
WITNESS_ATTRS
    The artefact attribute name of each localisation witness.
STATISTIC_LONG_NAMES, WITNESS_LONG_NAMES
    The CF long names of the detection statistics and of the localisation witnesses.

Dynamics (:mod:`~gearfault.io.codecs.dynamics`)
-----------------------------------------------
SpurStiffnessArtefact, SPUR_STIFFNESS, spur_stiffness_to_dataset, spur_stiffness_from_dataset
    Spur mesh stiffness [N/m]: profile shift, Fourier form, tooth crack.
SpurCaseArtefact, SPUR_CASE, spur_case_to_dataset, spur_case_from_dataset
    One spur-pair case's responses and spectra.
SPUR_RESPONSES, SPUR_SPECTRA
    The time responses a spur case stores (with units and long names) and those whose spectra it stores.
SpurConvergenceArtefact, SPUR_CONVERGENCE, spur_convergence_to_dataset, spur_convergence_from_dataset
    Step refinement of the healthy spur case.
SpurComparisonArtefact, SPUR_COMPARISON, spur_comparison_to_dataset, spur_comparison_from_dataset
    Pinion bearing acceleration statistics of every spur case.
PlanetaryCaseArtefact, PLANETARY_CASE, planetary_case_to_dataset, planetary_case_from_dataset
    One planetary simulation: every DOF's acceleration and spectrum, the mesh stiffnesses.
PlanetarySidebandsArtefact, PLANETARY_SIDEBANDS, planetary_sidebands_to_dataset, planetary_sidebands_from_dataset
    The sun-acceleration lines that rise with a fault.
PlanetaryValidationArtefact, PLANETARY_VALIDATION, planetary_validation_to_dataset, planetary_validation_from_dataset
    The 15-DOF model against the rotational model, Lin & Parker and energy conservation.

Verification (:mod:`~gearfault.io.codecs.verification`)
-------------------------------------------------------
KinematicsArtefact, KINEMATICS, kinematics_to_dataset, kinematics_from_dataset
    Kinematics of each gear set beside the constants the thesis prints.
KINEMATIC_QUANTITIES
    The kinematic quantities stored per gear set, with units and long names.
ModalTableArtefact, MODAL_TABLE, modal_to_dataset, modal_from_dataset
    The Lin & Parker (1999) modal table [Hz] and the comparison with the paper.
MeshPhasingArtefact, MESH_PHASING, phasing_to_dataset, phasing_from_dataset
    Mesh phases of each gear set and arrangement (Parker & Lin 2004).
PLANET_PHASES, FLAG
    The per-planet phases stored, with their long names; the CF flag attributes of the 0/1 columns.
"""

from __future__ import annotations

import os
from typing import Any

from gearfault.core.errors import ArtefactError
from gearfault.io.codecs._codec import Codec, Provenance


def _all() -> dict[str, Codec]:
    from gearfault.io.codecs import diagnosis, dynamics, fstar, measured, verification

    out: dict[str, Codec] = {}
    for module in (measured, fstar, diagnosis, dynamics, verification):
        for name in module.__all__:
            obj = getattr(module, name)
            if isinstance(obj, Codec):
                out[obj.schema] = obj
    return out


def codec_for(schema: str) -> Codec:
    """The codec of ``schema`` (with or without its version).

    Parameters
    ----------
    schema : str
        A schema name (``gearfault.fstar.model``) or name and version (``gearfault.fstar.model/2``).

    Returns
    -------
    Codec
        The codec this gearfault writes that schema with.

    Raises
    ------
    ArtefactError
        If no codec has that name, or the version given is not the one this gearfault reads.
    """
    codecs = _all()
    if schema in codecs:
        return codecs[schema]
    by_name = {s.split("/")[0]: c for s, c in codecs.items()}
    name = schema.split("/")[0]
    if name not in by_name:
        raise ArtefactError(f"schema {schema!r} is not one gearfault writes; known: {', '.join(sorted(by_name))}")
    found = by_name[name].schema
    if "/" in schema and schema != found:
        raise ArtefactError(f"schema {schema!r}: this gearfault reads {found}; rerun the stage that writes it")
    return by_name[name]


def read_any(path: str | os.PathLike[str]) -> Any:
    """The record of the artefact at ``path``, whatever its kind.

    Parameters
    ----------
    path : str or path-like
        A gearfault artefact (``.nc``).

    Returns
    -------
    object
        The record of its codec (:class:`~gearfault.io.codecs.measured.TsaArtefact`, ...), with its
        :class:`Provenance`.

    Raises
    ------
    ArtefactError
        If the file is not a readable gearfault artefact, or its schema (name or version) is not one this
        gearfault reads.
    """
    from gearfault.io.artefacts import read_artefact
    from gearfault.io.codecs._codec import provenance_of

    ds = read_artefact(path)
    codec = codec_for(str(ds.attrs["gearfault_schema"]))
    if codec.schema != ds.attrs["gearfault_schema"]:
        raise ArtefactError(
            f"{path}: artefact schema {ds.attrs['gearfault_schema']!r}, this gearfault reads {codec.schema}; rerun "
            "the stage that writes it"
        )
    return codec.from_dataset(ds, provenance_of(ds, path))


__all__ = ["Codec", "Provenance", "codec_for", "read_any"]
