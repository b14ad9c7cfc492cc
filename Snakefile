# gearfault: reproduction of the thesis as a Snakemake DAG.
#   make reproduce                         # whole DAG on config/config.yaml
#   snakemake -c2 --configfile .test/config/config.yaml   # seconds-long CI config (merged over the default)
from pathlib import Path

from snakemake.utils import min_version

min_version("9.0")


configfile: str(Path(workflow.basedir) / "config" / "config.yaml")


report: "workflow/report/workflow.rst"


# Cheap jobs (figures, the tables that gather artefacts, the closed-form verification stages, the Rerun recordings)
# carry `localrule: True`: under a cluster executor (profiles/slurm) they run on the submitting host, since as cluster
# jobs each would spend longer starting Snakemake twice (batch step and job step, ~3 s of CPU each) than its work.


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
    localrule: True
    default_target: True
    input:
        all_targets(),


