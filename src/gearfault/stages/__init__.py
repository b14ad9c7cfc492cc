"""One function per workflow step: read inputs, compute, write one artefact.

The CLI (and so every Snakemake rule) calls these; a notebook user can too. The top layer below the CLI: the
stages read artefacts and the config through :mod:`gearfault.io`, compute with the science packages, draw with
:mod:`gearfault.figures`, and write one artefact each (netCDF, with the config as provenance), returning its path.

A stage's ``stage_config`` is the configuration as the workflow passes it (the sections the stage depends on) or
a whole config file; it is validated and defaults are filled in, and an invalid value is a
:class:`~gearfault.core.errors.ConfigError` naming its key. Each stage's docstring says which sections it reads.
An input artefact that is missing, foreign, of another schema or altered is an
:class:`~gearfault.core.errors.ArtefactError`. Every module has its logger, ``log``, where it logs.

Verification (:mod:`gearfault.stages.verification`)
---------------------------------------------------
run_kinematics
    Speeds, mesh and fault frequencies of each gear set, and the check of the thesis's printed constants.
run_modal_table
    Lin & Parker (1999) natural frequencies, mode types and shapes against the paper (thesis Table 3.2).
run_mesh_phasing
    gamma_sn, gamma_rn, gamma_rs of each gear set and arrangement (thesis Tables 3.4-3.6).
THESIS_TABLE_3_6
    The mesh phases thesis Table 3.6 prints; :mod:`~gearfault.stages.reproduction` holds its own copy (its printed
    gamma_rs keyed ``gamma_rs_printed``).

Spur pair (:mod:`gearfault.stages.spur`)
----------------------------------------
run_spur_stiffness
    Mesh stiffness against profile shift and crack depth, and its Fourier form (Figs 3.15-3.17, 3.23).
run_spur_case
    One case (healthy, pitted, cracked) simulated: responses and spectra (Figs 3.24-3.38).
run_spur_convergence
    Step-refinement study of the healthy case.
run_spur_comparison
    The cases' statistics and mesh harmonics, against Parey et al. (2006), as netCDF and markdown.
RESPONSES, SPUR_ERRATA
    The stored responses and the model attributes holding them; the errata ids the artefacts record.

Planetary gear set (:mod:`gearfault.stages.planetary`)
------------------------------------------------------
run_planetary_case
    One model (rotational or 15-DOF) and case (healthy, sun crack, planet crack): accelerations, spectra, mesh
    stiffness.
run_planetary_sidebands
    The sun-acceleration lines k f_m + l f_c + p f_s + r f_m/Z_p a fault raises (Fig 3.55), netCDF and markdown.
run_planetary_validation
    The 15-DOF model against the rotational model, Lin & Parker, and energy conservation (Fig 3.62).
LINEAR_NEWTON_TOL
    Newton tolerance of the rotational model, relative to its largest force [-].
PLANETARY_ERRATA, NONLINEAR_ERRATA
    Errata ids the planetary artefacts record, and those of the 15-DOF model.

Measured data (:mod:`gearfault.stages.measured`)
------------------------------------------------
run_recording
    One condition's recording: the synthetic rig, or a file of the manifest.
run_tsa
    Band-pass, carrier TSA over one revolution and the hunting period, and planet separation.
run_spectra
    Order spectra and the sideband lines k f_m + l f_c + p f_s of one condition.
run_cwt
    CWT scalogram of the one-revolution TSA (Figs 6.1-6.2).
run_sidebands
    Every condition's sideband lines against the reference condition (Figs 4.3-4.4), netCDF and markdown.

FS-TAR models (:mod:`gearfault.stages.fstar`)
---------------------------------------------
run_order_grid
    BIC over the (na, pa) grid of the one-revolution TSA (Fig 7.1).
run_model
    The APD-refined FS-TAR model, its stationary baseline and the long-average model (Fig 7.2).
run_psd
    The frozen-time model PSD and the mesh harmonics' power over time (Figs 6.3-6.4).
long_basis_indices
    The Fourier basis of a K-revolution average's model.
GRID_ERRATA, MODEL_ERRATA
    Errata ids the order-grid and model artefacts record.

Diagnosis (:mod:`gearfault.stages.diagnosis`)
---------------------------------------------
run_distance
    The AR(inf) distance of one condition from the reference, with the localisation evidence (Fig 7.3).
run_localization, localization_markdown
    Every condition's fault location in one table, and that table as markdown.
comparison_caveats, SPEED_MISMATCH
    Why a distance between two averages is not like for like (mean speeds more than ``SPEED_MISMATCH`` apart, a
    nominal-speed record against a measured angle) and what is left of the localisation's confidence.

Calibrated detection (:mod:`gearfault.stages.detection`)
--------------------------------------------------------
reference_conditions
    The healthy conditions the detection is calibrated on.
run_calibration, run_assessment, run_detection_table, detection_markdown
    The calibration of the healthy recordings, one condition against it, and the table over all (markdown).
run_trend, trend_markdown, recording_dates
    The table over a dated series in date order, with the first alarm (markdown and figure); the dates.

Detection study (:mod:`gearfault.stages.study`, planning in :mod:`gearfault.stages.plan`)
-----------------------------------------------------------------------------------------
run_study_reference, cell_reference, read_study_reference
    A cell's healthy reference: the stage, the computation, and reading it back checked against the config.
run_study_job
    One job's records against its cell's reference.
run_study_summary, summary_markdown
    Every job gathered into the detection quality, and its markdown tables.
side_by_side_markdown
    Two studies' headline results (on the two rigs) in one markdown table.
run_study_in_memory
    The whole study in one process, for a notebook.
design_from_config, study_jobs, study_references, reference_of, GROUPS
    Planning without the science: the design from a config, the job names, the reference job names, a job's
    reference, the record groups (Snakemake plans the DAG with these).

Blind trial (:mod:`gearfault.stages.blind`)
-------------------------------------------
run_blind_trial_stage, blind_markdown
    The calibrated detection on both rigs' records, whose sensor angle, start and speed it is not told, every
    (calibration rig, record rig) pair scored; its markdown tables with the goals.
trial_from_config
    The trial, its processing, the gear set, the rigs and the bootstrap size from a config.

Figures (:mod:`gearfault.stages.figures`)
-----------------------------------------
run_figure_modes
    Mode-shape gallery from the modal table.
run_figure_spur_stiffness, run_figure_spur_case, run_figure_spur_comparison
    The spur pair's mesh-stiffness, case and comparison figures.
run_figure_planetary, run_figure_measured, run_figure_fstar, run_figure_study
    The planetary, measured-data, FS-TAR and diagnosis, and detection-study figures, by kind.
run_figure_gallery
    ``results/figures/gallery.md``, every figure with its caption.
write_report_captions
    The Snakemake report's captions (workflow/report/*.rst).

What a run cost (:mod:`gearfault.stages.resources`)
---------------------------------------------------
job_resources, job_resources_markdown, RuleResources
    Time and peak memory per rule from the run's Snakemake benchmark files, and that table as markdown.
MEMORY_BUDGET_MIB
    The peak memory per job the workflow aims at [MiB].

Recordings and the reproduction table
-------------------------------------
run_record
    A Rerun recording (``.rrd``) of one case from its artefacts (:mod:`gearfault.stages.recordings`).
run_reproduction
    ``results/reproduction.{md,html}``: the thesis's values beside the references' and gearfault's
    (:mod:`gearfault.stages.reproduction`).
reproduction_rows, errata_rows, Row
    The table's sections, the errata the artefacts name, and one row (five strings).
data_lines
    The page's statement of whose data chapters 4-7 show: which synthetic rig, or which recordings.
RIG_PHYSICS
    Why each synthetic rig's FS-TAR quantities sit where they do, in words, for the table's explanations.
ERRATA
    Path of docs/ERRATA.md relative to the page, the errata links' target.
"""

from __future__ import annotations

from gearfault.core.lazy import lazy_exports

# Lazy (PEP 562): a workflow job imports the one stage module it runs, not every stage and matplotlib with it
# (that cost 2.7 s per job).
_EXPORTS = {
    "run_figure_modes": "gearfault.stages.figures",
    "run_kinematics": "gearfault.stages.verification",
    "run_mesh_phasing": "gearfault.stages.verification",
    "run_modal_table": "gearfault.stages.verification",
    "run_spur_case": "gearfault.stages.spur",
    "run_spur_comparison": "gearfault.stages.spur",
    "run_spur_convergence": "gearfault.stages.spur",
    "run_spur_stiffness": "gearfault.stages.spur",
}
__all__, __getattr__, __dir__ = lazy_exports(__name__, _EXPORTS)
