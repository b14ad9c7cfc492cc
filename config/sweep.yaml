# A parallel sweep: fault location x severity x seed x SNR x speed fluctuation through the synthetic rig, the
# TSAs, the FS-TAR model and the AR(inf) distance, gathered into the detection study. Merged over
# config/config.yaml, so every key not set here keeps its default:
#
#   snakemake -c2 --configfile config/sweep.yaml --directory runs/sweep -- study          # this machine
#   snakemake --profile profiles/slurm --workflow-profile none --configfile config/sweep.yaml --directory runs/sweep -- study
#
# `--directory runs/sweep` keeps the sweep's results (runs/sweep/results/diagnosis/detection_study.{nc,md}, the
# ROC/AUC figures under runs/sweep/results/figures/ch7/) apart from the thesis reproduction in results/; the
# `study` target builds only the study. Add `-n` first to see the jobs: 4 reference jobs (one per SNR x
# fluctuation cell), 196 record jobs of at most `chunk_records` records, the summary and two figures.
#
# Size: 4 cells x (100 healthy + 3 locations x 4 severities x 8 seeds) = 784 records. Each record job reads only
# its cell's reference, so the jobs run in any order and on any node; each record has its own SeedSequence
# (study seed, cell, group, severity, replicate), so the values do not depend on `chunk_records` or the executor.
# Changing a summary-only key (pfa, n_bootstrap, detector, goal_*) reruns only the summary and its figures.
detection_study:
  enabled: true
  locations: [planet, sun, ring]
  severities: [0.05, 0.1, 0.25, 0.6]
  seeds_per_cell: 8
  n_healthy: 100                 # PFA 1e-2 needs 100 healthy records per cell
  snr_db: [20.0, 10.0]
  speed_fluctuation: [0.01, 0.05]
  pfa: 0.01
  chunk_records: 4               # records per job: small jobs for a scheduler to spread (the default study: 64)
  compare: null                  # the default config's second study on the dynamic rig is not part of the sweep
