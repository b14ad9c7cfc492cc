# Overrides for the single-node test cluster of scripts/slurm/start_local_slurm.sh, layered over profiles/slurm
# (a later --profile replaces the keys it sets):
#
#   .venv/bin/snakemake --profile profiles/slurm --profile profiles/slurm-local --workflow-profile none
#
# `make reproduce-slurm` and tests/workflow/test_slurm.py run exactly that.

# The test cluster runs without slurmdbd by default, where the plugin's default status command, sacct, never sees
# a job finish and the run waits forever. squeue works because the cluster keeps finished jobs listed for
# MinJobAge=600 s, more than 3 x the 5 s below (the plugin silently goes back to sacct otherwise).
slurm-status-command: squeue
# The jobs take seconds: check their states 5 s after submission instead of 40 s.
slurm-init-seconds-before-status-checks: 5
# One machine, one file system: outputs are there when the job ends.
latency-wait: 5
jobs: 20
