# Small CI configuration: merged over config/config.yaml by
#   snakemake --configfile .test/config/config.yaml
# It keeps every stage but shrinks the work so the DAG runs in seconds.
modal_table:
  n_planets: [3, 4]
figures:
  dpi: 60
spur:
  duration_s: 0.12
  discard_s: 0.06
  time_step_s: 2.0e-6
  output_every: 5
  convergence_steps_s: [4.0e-6, 2.0e-6, 1.0e-6]
planetary:
  carrier_revolutions: 1
  transient_s: 0.02
  points_per_mesh: 32
  rotational_step_s: 2.5e-6     # coarser than the defaults (9 % / 2 % RMS acceleration error): CI runs the chain
  nonlinear_step_s: 2.5e-6
measured:
  conditions: [healthy, severe_pitting]
  duration_s: 1.2
  long_average_revs: 2
  samples_per_rev: 2048
  dynamic_rig: {snr_db: 30.0, random_force_rms_n: 0.0}   # 7 revolutions average too little of the random mesh forces: CI keeps the one-revolution lines clear of them
  compare_rigs: []              # the side-by-side table has its own test (tests/stages/test_reproduction.py)
fstar:
  na_range: [2, 12]
  pa_range: [1, 5]
  extended_basis: 5
  psd_frequencies: 256
  n_harmonics: 10
detection_study:              # 1 cell, 10 healthy records (PFA 0.1), 3 seeds x 1 severity x 3 locations
  severities: [0.6]
  seeds_per_cell: 3
  n_healthy: 10
  pfa: 0.1
  n_bootstrap: 100
  snr_db: [20.0]
  speed_fluctuation: [0.01]
  duration_s: 1.2
  long_average_revs: 2
  chunk_records: 10           # the 10 healthy records in one job: 4 record jobs
  n_reference: 2
  na: 12
  compare: null                # the side-by-side study has its own test (tests/stages/test_study.py)
