# Snakemake profile: gearfault's DAG on a SLURM cluster, through snakemake-executor-plugin-slurm (pinned in
# constraints.txt, installed with the venv). From a login node, in the repository:
#
#   .venv/bin/snakemake --profile profiles/slurm --workflow-profile none
#
# `--workflow-profile none` matters: Snakemake 9 also applies profiles/default/config.yaml to every run, and each
# of its keys replaces the same key of a --profile entirely. Its `cores: 2` would then cap the whole run at two
# CPUs booked at once, and its `default-resources:` would silently drop slurm_account and slurm_partition below.
# This profile therefore repeats the default profile's other settings. Details and common errors:
# docs/cluster.md.
#
# Change for your site:
#   - slurm_account and slurm_partition under default-resources (or omit them to use your default account and the
#     cluster's default partition);
#   - jobs: how many SLURM jobs may be queued or running at once (your site's limit per user);
#   - latency-wait: how long a shared file system may take to show a job's output on the login node.

executor: slurm
jobs: 100
# Rules declared local (figures, gallery, reproduction table) run on the submitting host, on at most this many
# cores; every other job books its rule's `threads` as --cpus-per-task.
local-cores: 2
latency-wait: 60
rerun-incomplete: true
keep-going: false
printshellcmds: false
# as in profiles/default: large artefacts are checksummed too, so touching a file does not rerun its consumers
max-checksum-file-size: 200000000

# Each rule declares mem_mb (-> sbatch --mem, MB) and runtime (-> sbatch -t, minutes); its threads become
# --cpus-per-task. These defaults fill in for a rule that does not declare them. Raise a rule's share with
# set-resources, e.g.
#   set-resources:
#     fstar_model:
#       mem_mb: 8000
#       runtime: 60
default-resources:
  mem_mb: 1000
  runtime: 10
  # slurm_account: my_project
  # slurm_partition: compute

# Options of the executor plugin (`snakemake --help`, section "slurm executor settings"):
# - with slurmdbd (the usual site setup) the default status command, sacct, is right; on a cluster without
#   accounting, add `slurm-status-command: squeue` (profiles/slurm-local does);
# - the first status check comes 40 s after a submission; lower it for short jobs:
# slurm-init-seconds-before-status-checks: 40
# - per-job SLURM logs go to .snakemake/slurm_logs/rule_<rule>/<wildcards>/<jobid>.log and are deleted when the
#   job succeeds; to keep them, or to get a CSV of CPU and memory efficiency at the end (needs sacct):
# slurm-keep-successful-logs: true
# slurm-efficiency-report: true
# - slurm-qos, slurm-reservation, slurm-requeue, slurm-logdir, slurm-partition-config: see docs/cluster.md
