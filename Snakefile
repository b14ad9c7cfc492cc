# gearfault: reproduction of the thesis as a Snakemake DAG.
#   make reproduce                         # whole DAG on config/config.yaml
#   snakemake -c2 --configfile .test/config/config.yaml   # seconds-long CI config (merged over the default)
from pathlib import Path

from snakemake.utils import min_version

min_version("9.0")


configfile: str(Path(workflow.basedir) / "config" / "config.yaml")


report: "workflow/report/workflow.rst"


include: "workflow/rules/common.smk"
include: "workflow/rules/verification.smk"
include: "workflow/rules/spur.smk"
include: "workflow/rules/planetary.smk"
include: "workflow/rules/measured.smk"
include: "workflow/rules/fstar.smk"
include: "workflow/rules/diagnosis.smk"
include: "workflow/rules/figures.smk"
include: "workflow/rules/recordings.smk"
include: "workflow/rules/report.smk"


rule all:
    default_target: True
    input:
        all_targets(),


# Under a cluster executor (profiles/slurm), these cheap jobs run on the submitting host: as SLURM jobs, each would
# spend longer starting Snakemake twice (the batch step and the job step, ~3 s of CPU each) than its own work:
# the figures, the tables that gather artefacts (sidebands, comparison, localisation, reproduction), the two
# closed-form verification stages and the Rerun recordings (written from artefacts). `all` and `study` only
# collect targets.
localrules:
    all,
    study,
    reproduction,
    kinematics,
    mesh_phasing,
    spur_comparison,
    planetary_sidebands,
    measured_sidebands,
    diagnosis_localization,
    recording_spur,
    recording_planetary,
    recording_measured,
    figure_gallery,
    figure_modes,
    figure_spur_stiffness,
    figure_spur_case,
    figure_spur_comparison,
    figure_planetary_stiffness,
    figure_planetary_case,
    figure_planetary_comparison,
    figure_planetary_validation,
    figure_measured_recording,
    figure_measured_condition,
    figure_measured_comparison,
    figure_fstar,
    figure_distance,
    figure_detection_study,
