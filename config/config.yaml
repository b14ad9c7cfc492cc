# gearfault — full reproduction of the thesis (default configuration).
#
# SI units, unit-suffixed keys (_m, _hz, _kg, _n_m); angles in degrees where the key ends in _deg.
# Every key is described, with its unit, in workflow/schemas/config.schema.yaml
# and in docs/config-reference.md. Unknown keys are errors.

gearsets:
  thesis_simulation:
    description: "Thesis Table 3.5, 28/36/100 (chapter 3 simulations)"
    n_teeth_sun: 28
    n_teeth_planet: 36
    n_teeth_ring: 100
    n_planets: 3
    fixed_member: ring
    input_member: sun
    input_direction: cw          # planets then turn counter-clockwise, as in thesis section 3.2.2.4
    # (Z_s + Z_r)/N = 128/3 is not an integer: equally spaced planets cannot be
    # assembled. The thesis uses the set anyway (docs/ERRATA.md E-MP-5).
    allow_unassemblable: true
    radii:
      base_radius_sun_m: 0.0255
      base_radius_planet_m: 0.0327
      base_radius_ring_m: 0.0909
      tip_radius_sun_m: 0.0302
      tip_radius_planet_m: 0.0382
      tip_radius_ring_m: 0.0978  # printed as the ring "root" radius; it is its tip radius (E-MP-3)
      pressure_angle_sun_deg: 24.6
      pressure_angle_ring_deg: 24.6
      planet_base_thickness_m: 0.0057072  # as printed; equals the planet base pitch (E-MP-4)
  thesis_rig:
    description: "Thesis Table 4.1, 23/24/73 (Coventry rig, chapters 4-7); profile shifted, module assumed 2 mm"
    n_teeth_sun: 23
    n_teeth_planet: 24
    n_teeth_ring: 73
    n_planets: 3
    fixed_member: ring
    input_member: sun
    input_direction: cw
    module:
      module_m: 0.002
      pressure_angle_deg: 20.0
      centre_distance_m: 0.049   # Z_s + 2 Z_p = 71 != 73: profile shift to a common centre distance (E-K-4)

kinematics:
  gearsets: [thesis_simulation, thesis_rig]
  operating_points:
    thesis_simulation: {sun_speed_hz: 6.0}      # 360 rpm sun (section 3.2.2.7)
    thesis_rig: {carrier_speed_hz: 6.0012}      # from the printed mesh frequency 438.09 Hz / 73
  consistency_rtol: 0.01

modal_table:
  n_planets: [3, 4, 5]
  reference_rtol: 0.001
  model:                      # Lin & Parker (1999) Table 1 = thesis Table 3.1, in SI (E-LP-1)
    mass_carrier_kg: 5.43
    mass_ring_kg: 2.35
    mass_sun_kg: 0.4
    mass_planet_kg: 0.66
    inertia_carrier_kg: 6.29
    inertia_ring_kg: 3.0
    inertia_sun_kg: 0.39
    inertia_planet_kg: 0.61
    mesh_stiffness_sun_n_m: 5.0e+8
    mesh_stiffness_ring_n_m: 5.0e+8
    bearing_stiffness_carrier_n_m: 1.0e+8   # missing from the thesis's table, required
    bearing_stiffness_ring_n_m: 1.0e+8
    bearing_stiffness_sun_n_m: 1.0e+8
    bearing_stiffness_planet_n_m: 1.0e+8
    torsional_stiffness_carrier_n_m: 0.0
    torsional_stiffness_ring_n_m: 1.0e+9    # acts on u = r theta (N/m), not N m/rad
    torsional_stiffness_sun_n_m: 0.0
    pressure_angle_sun_deg: 24.6
    pressure_angle_ring_deg: 24.6

mesh_phasing:
  gearsets: [thesis_simulation, thesis_rig]
  base_pitch: planet

figures:
  dpi: 120
  format: png

recordings:                    # Rerun .rrd per case (results/recordings/): view with `rerun results/recordings/X.rrd`
  enabled: true
  max_raw_samples: 1048576

spur:                          # 6-DOF spur pair of Parey et al. (2006), thesis section 3.2.1 / Table 3.3
  cases: [healthy, pitted, cracked]
  duration_s: 0.42             # 7 pinion revolutions at 1000 rpm
  discard_s: 0.06              # the first revolution is dropped
  time_step_s: 1.0e-6          # RK4; shortest natural period 0.32 ms
  output_every: 10             # 100 kHz output
  n_harmonics_table: 5
  convergence_steps_s: [4.0e-6, 2.0e-6, 1.0e-6, 5.0e-7]
  pair:
    n_teeth_pinion: 20
    n_teeth_gear: 21
    module_m: 0.01
    pressure_angle_deg: 20.0
    face_width_m: 0.015        # pinion 15 mm, gear 30 mm: 15 mm in contact
    addendum_coefficient: 1.0
    dedendum_coefficient: 1.4
    youngs_modulus_pa: 2.06e+11
    poisson_ratio: 0.3
  model:
    mass_pinion_kg: 3.67       # Table 3.3 prints the weight 36 N (E-DY-9)
    mass_gear_kg: 8.15         # 80 N
    inertia_motor_kg_m2: 0.1   # not in the thesis: assumed
    inertia_load_kg_m2: 0.1    # not in the thesis: assumed
    shaft_stiffness_pinion_n_m_rad: 1917.0
    shaft_stiffness_gear_n_m_rad: 3383.0
    shaft_damping_pinion_n_m_s_rad: 0.268881
    shaft_damping_gear_n_m_s_rad: 0.357188
    bearing_stiffness_pinion_n_m: 1.0e+8
    bearing_stiffness_gear_n_m: 1.0e+9
    bearing_damping_pinion_n_s_m: 8740.15
    bearing_damping_gear_n_s_m: 8740.15
    mesh_damping_ratio: 0.07   # assumed
    drive_torque_n_m: 200.0
    pinion_speed_hz: 16.666666666666668   # 1000 rpm
    backlash_m: 1.0e-4         # assumed
    gear_error_m: 2.0e-6       # assumed gear error at the mesh frequency
  pitting:                     # pit on pinion tooth 0 (assumed dimensions)
    radius_m: 0.104
    length_m: 0.001
    width_m: 0.005
    height_m: 5.0e-6
    damping_ratio: 0.1
  crack:
    depth_ratio: 0.3
  stiffness_profile_shifts: [0.3, 0.0, -0.3]
  crack_depth_ratios: [0.0, 0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7]

planetary:                     # thesis sections 3.2.2-3.2.3: fault simulations on the 28/36/100 set
  gearset: thesis_simulation
  models: [rotational, nonlinear]
  cases: [healthy, sun_crack, planet_crack]
  model:                       # the Lin & Parker example parameters (as section 3.1)
    mass_carrier_kg: 5.43
    mass_ring_kg: 2.35
    mass_sun_kg: 0.4
    mass_planet_kg: 0.66
    inertia_carrier_kg: 6.29
    inertia_ring_kg: 3.0
    inertia_sun_kg: 0.39
    inertia_planet_kg: 0.61
    mesh_stiffness_sun_n_m: 5.0e+8
    mesh_stiffness_ring_n_m: 5.0e+8
    bearing_stiffness_carrier_n_m: 1.0e+8
    bearing_stiffness_ring_n_m: 1.0e+8
    bearing_stiffness_sun_n_m: 1.0e+8
    bearing_stiffness_planet_n_m: 1.0e+8
    torsional_stiffness_carrier_n_m: 0.0
    torsional_stiffness_ring_n_m: 1.0e+9
    torsional_stiffness_sun_n_m: 0.0
    pressure_angle_sun_deg: 24.6
    pressure_angle_ring_deg: 24.6
  sun_speed_hz: 6.0            # 360 rpm: f_m = 131.25 Hz (E-K-1)
  input_torque_n_m: 100.0      # not in the thesis: assumed
  damping_model: stiffness     # section 3.2.2.1; E-DY-13
  damping_ratio: 0.02
  damping_reference_hz: 3000.0
  crack_depth_ratio: 0.3
  faulty_sun_tooth: 0
  faulty_planet: 0
  faulty_planet_tooth: 0
  stiffness_form: geometry     # or fourier (thesis: 15 harmonics)
  n_harmonics: 15
  points_per_mesh: 64
  face_width_m: 0.02
  rho_inf: 0.8                 # the thesis's alpha_m = alpha_f = 1/2 is rho_inf = 1 (E-DY-15)
  transient_s: 0.1
  carrier_revolutions: 2
  output_rate_hz: 20000.0
  rotational_step_s: 6.25e-7     # <= 1 % RMS acceleration error on every DOF (docs/user-guide.md)
  nonlinear_step_s: 1.25e-6      # likewise
  newton_tol: 1.0e-7
  sideband_harmonics: 20
  sideband_l_max: 8
  sideband_p_max: 3
  sideband_r_max: 2
  sideband_rise_factor: 1.5

measured:                      # chapters 4-7 data: the built-in synthetic rig (the thesis's recordings are not available)
  source: synthetic            # or "recordings" with the manifest below (see docs/user-guide.md)
  rig: dynamic                 # the planetary model through a ring/bearing/housing path; or "analytic"
  fault_location: planet       # the dynamic rig's faulty tooth: planet, sun or ring
  compare_rigs: null           # null: the FS-TAR chain also runs on the other rig, for the reproduction table
  gearset: thesis_rig
  conditions: [healthy, mild_pitting, severe_pitting, chipped_tooth, missing_tooth]
  seed: 20261214
  duration_s: 8.2              # 49 carrier revolutions: two 24-revolution hunting periods
  carrier_speed_hz: 6.0
  speed_fluctuation: 0.01
  snr_db: 20.0
  recordings: {}
  bandpass_low_hz: 10.0        # thesis section 4.2.1
  bandpass_high_hz: 10000.0
  bandpass_order: 1            # per pass of the zero-phase Butterworth (the thesis gives only the band)
  samples_per_rev: 8192
  max_speed_jump: 0.2          # relative change between pulse intervals above which the tacho is refused
  interpolation: cubic
  long_average_revs: null      # null: the planet-fault hunting period (24 for 23/24/73)
  sideband_harmonics: 3
  sideband_orders: 12
  sideband_sun_orders: 1
  reference_condition: null     # null: the first condition (healthy)
  planet_window: hann           # McFadden planet separation
  planet_window_width_rev: null # null: 1/N carrier revolution
  samples_per_tooth: 64
  cwt_wavelet: bump            # the thesis used MATLAB's bump wavelet
  cwt_voices_per_octave: 16

fstar:                         # chapters 5-7: FS-TAR on each condition's TSA (results/fstar/)
  na_range: [2, 40]            # BIC grid of the thesis (Fig 7.1)
  pa_range: [1, 15]
  ps_grid: pa                  # FS-TAR(na)[pa, pa]: one functional subspace for the AR and the variance (thesis)
  basis: thesis                # eq 7.1 as printed; 'fourier' is the periodic, orthogonal family
  extended_basis: 13           # APD starts from FS-TAR(na)[13,13] (thesis)
  apd_threshold: null          # null: whole path, minimum BIC
  apd_ar_deviation: mean       # eq 5.20 sums the na lags ('sum'): then every variance function goes first (E-TS-3)
  variance: irls
  psd_frequencies: 1024
  psd_time_step: 8
  n_harmonics: 25
  long_average: true

detection_study:               # FS-TAR statistics against classical indicators on the synthetic rig (results/diagnosis/)
  enabled: true
  locations: [planet, sun, ring]
  severities: [0.1, 0.25, 0.6, 1.2]   # impact / first mesh harmonic: barely visible .. chipped tooth
  seeds_per_cell: 16
  n_healthy: 100               # per (SNR, fluctuation) cell: PFA 1e-2 needs 100
  snr_db: [20.0, 10.0]
  speed_fluctuation: [0.01, 0.05]
  duration_s: 8.2              # two 24-revolution hunting periods
  fs_hz: 25600.0
  bandpass_high_hz: 7000.0
  samples_per_rev: 2560
  long_average_revs: null
  na: 24                       # AR order of every record's model
  n_reference: 4               # healthy records averaged into each cell's reference model
  pfa: 0.01
  n_bootstrap: 1000
  seed: 20261215
  rig: analytic                # 0.2 s a record; "dynamic" costs about 2.5 s a record (50 min for this grid)
  # compare: the same study on the dynamic rig, on a grid it can afford, beside this one in detection_study.md
  # (schema default: 1 cell, 20 healthy and 36 faulty records; null for none)
  chunk_records: 64

blind_trial:                   # the calibrated detection on records whose sensor angle, start and speed it is not told
  enabled: false               # one job of about 9 min (Zen 5): `make blind-trial` runs it (results/diagnosis/blind_trial.md)
  rigs: [analytic, dynamic]    # every rig's baseline calibrates; every rig's records are assessed (transfer pairs too)
  severities: [0.25, 0.6]
  seeds_per_severity: 8
  n_healthy: 20
  baseline_segments: 43        # 3 make the reference, 40 the null: PFA 0.1 needs 9, 19 for a threshold that is
                               # not the null's largest value, 39 for its fourth largest (outlying healthy segments)
  baseline_records: 43         # separate healthy recordings (1: one long one; its segments understate the spread
                               # between recordings: 13 of 20 healthy dynamic-rig records were then called faulty)
  n_reference: 3
  pfa: 0.1
  speed_spread: 0.005          # each record's mean speed within +-0.5 % of measured.carrier_speed_hz
  seed: 20261224
