# The larger detection-study grid (merged over config/config.yaml):
#   snakemake -c8 --configfile config/detection_study_large.yaml results/diagnosis/detection_study.md
# 6 cells x (4 reference + 200 healthy + 3 locations x 6 severities x 32 seeds) = 4 680 records,
# about 40 CPU-minutes (0.5 s per record on the 2-core CI machine); PFA down to 5e-3.
detection_study:
  severities: [0.05, 0.1, 0.175, 0.25, 0.6, 1.2]
  seeds_per_cell: 32
  n_healthy: 200
  snr_db: [30.0, 20.0, 10.0]
  speed_fluctuation: [0.01, 0.05]
  chunk_records: 96
